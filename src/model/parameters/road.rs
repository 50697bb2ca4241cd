//! The road's parameters: the ISO 8608 class, the generator's band and seed, the bump.

use super::validation::{
    refuse, require_at_least, require_between, require_finite, require_non_negative,
    require_positive, ParameterError,
};

/// ISO 8608:2016 road classes with their geometric-mean roughness `Gq(n0)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum RoadClass {
    /// A class A to H, by its letter's position: 1 is A, 8 is H.
    Iso(u8),
    /// A custom `Gq(n0)` in m³.
    Custom(f64),
}

impl RoadClass {
    /// Geometric-mean `Gq(n0)` of classes A..H, m³ (ISO 8608:2016, n0 = 0.1 m⁻¹).
    pub const ISO_GQ_M3: [f64; 8] = [
        16e-6, 64e-6, 256e-6, 1024e-6, 4096e-6, 16384e-6, 65536e-6, 262144e-6,
    ];

    /// The class for the contract's selector (`road.class` 1..8 = A..H, 9 = custom).
    pub fn from_selector(selector: i32, custom_gq_m3: f64) -> Option<RoadClass> {
        match selector {
            1..=8 => Some(RoadClass::Iso(selector as u8)),
            9 => Some(RoadClass::Custom(custom_gq_m3)),
            _ => None,
        }
    }

    /// `Gq(n0)` in effect, m³.
    pub fn gq_m3(&self) -> f64 {
        match *self {
            RoadClass::Iso(n) => Self::ISO_GQ_M3[(n.clamp(1, 8) - 1) as usize],
            RoadClass::Custom(gq) => gq,
        }
    }
}

/// The paper's pulse: a raised-cosine bump `h (1 - cos(2π s/L)) / 2` along the road.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BumpParameters {
    /// `bump.height`, m (0.01 m by default: our assumption, the paper gives none).
    pub height_m: f64,
    /// `bump.start`: position along the road where it begins, m.
    pub start_m: f64,
    /// `bump.length`, m (0 means no bump).
    pub length_m: f64,
}

impl BumpParameters {
    /// The paper's pulse from 1.0 s to 1.5 s at 20 m/s, with our assumed height.
    pub const PAPER: BumpParameters = BumpParameters {
        height_m: 0.01,
        start_m: 20.0,
        length_m: 10.0,
    };

    /// No bump at all.
    pub const NONE: BumpParameters = BumpParameters {
        height_m: 0.0,
        start_m: 0.0,
        length_m: 0.0,
    };

    /// All finite, length >= 0.
    pub fn validate(&self) -> Result<(), ParameterError> {
        require_finite("bump.height", self.height_m)?;
        require_finite("bump.start", self.start_m)?;
        require_non_negative("bump.length", self.length_m)?;
        if self.length_m > 0.0 && self.length_m < Self::MIN_LENGTH_M {
            return Err(refuse(
                "bump.length",
                self.length_m,
                format!(
                    "must be 0 (no bump) or at least {} m: a shorter bump's rate 2 pi speed / length leaves the range the exact stepping handles",
                    Self::MIN_LENGTH_M
                ),
            ));
        }
        Ok(())
    }

    /// The shortest bump, m.
    pub const MIN_LENGTH_M: f64 = 1e-3;

    /// Whether the bump has any effect.
    pub fn is_active(&self) -> bool {
        self.height_m != 0.0 && self.length_m > 0.0
    }
}

/// The generated road (docs/DESIGN.md, "The road generator").
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RoadParameters {
    /// `road.class` / `road.GqCustom`.
    pub class: RoadClass,
    /// `road.n0`: reference spatial frequency, 1/m.
    pub reference_frequency_per_m: f64,
    /// `road.n1`: lower cut-off spatial frequency, 1/m.
    pub cutoff_frequency_per_m: f64,
    /// `road.dx`: length of one white-noise cell, m.
    pub cell_length_m: f64,
    /// `road.seed`: the realization.
    pub seed: i32,
    /// `road.offset`: where the wheel is on the road at the start, m.
    pub offset_m: f64,
    /// `road.v`: the wheel's lateral position on the road, m (0: the road's reference track;
    /// elsewhere a track coherent with it, `road.rs`'s `LateralNoise`).
    pub lateral_m: f64,
}

impl RoadParameters {
    /// Below this cut-off the road's memory (`37 / (2π n1)`) exceeds 6 km.
    pub const MIN_CUTOFF_PER_M: f64 = 0.001;
    /// Most cells the road may need to rebuild its state (bounds instantiation time).
    pub const MAX_REBUILD_CELLS: f64 = 20.0e6;

    /// The paper's class B road, as docs/DESIGN.md defaults it.
    pub const PAPER: RoadParameters = RoadParameters {
        class: RoadClass::Iso(2),
        reference_frequency_per_m: 0.1,
        cutoff_frequency_per_m: 0.01,
        cell_length_m: 0.1,
        seed: 1,
        offset_m: 0.0,
        lateral_m: 0.0,
    };

    /// `Gq(n0)` in effect, m³.
    pub fn gq_m3(&self) -> f64 {
        self.class.gq_m3()
    }

    /// Each value in its own domain.
    pub fn validate(&self) -> Result<(), ParameterError> {
        if let RoadClass::Custom(gq) = self.class {
            require_non_negative("road.GqCustom", gq)?;
        }
        require_positive("road.n0", self.reference_frequency_per_m)?;
        require_at_least(
            "road.n1",
            self.cutoff_frequency_per_m,
            Self::MIN_CUTOFF_PER_M,
            "below it the road's memory 37/(2 pi n1) would exceed 6 km",
        )?;
        require_between(
            "road.n1",
            self.cutoff_frequency_per_m,
            (Self::MIN_CUTOFF_PER_M, Self::MAX_CUTOFF_PER_M),
            "a cut-off above road waves of 10 cm; above it the road's rates leave the range the exact stepping handles",
        )?;
        require_positive("road.dx", self.cell_length_m)?;
        require_between(
            "road.v",
            self.lateral_m,
            Self::LATERAL_RANGE_M,
            "a lateral position on a road, in metres from its reference track",
        )?;
        require_between(
            "road.offset",
            self.offset_m,
            Self::OFFSET_RANGE_M,
            "a million kilometres either way; beyond it the road's cell numbers would overflow",
        )
    }

    /// The highest `road.n1`, 1/m (ISO 8608 uses 0.011).
    pub const MAX_CUTOFF_PER_M: f64 = 10.0;

    /// Where a wheel may start along the road, m.
    pub const OFFSET_RANGE_M: (f64, f64) = (-1e9, 1e9);

    /// Where a wheel may be across the road, m.
    pub const LATERAL_RANGE_M: (f64, f64) = (-1e3, 1e3);

    /// The cross-check of `road.n1` and `road.dx`: the road state is rebuilt from at most
    /// [`Self::MAX_REBUILD_CELLS`] cells (bounds the time to initialize).
    pub fn validate_rebuild_length(&self) -> Result<(), ParameterError> {
        let cells =
            37.0 / (std::f64::consts::TAU * self.cutoff_frequency_per_m) / self.cell_length_m;
        if cells > Self::MAX_REBUILD_CELLS {
            return Err(refuse(
                "road.dx",
                self.cell_length_m,
                format!(
                    "with road.n1 = {} the road state would be rebuilt from {cells:.0} cells, more than {}; use a longer cell",
                    self.cutoff_frequency_per_m,
                    Self::MAX_REBUILD_CELLS
                ),
            ));
        }
        Ok(())
    }
}
