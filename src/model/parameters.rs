//! Model parameters with their validity rules. Names in errors are the contract's names
//! (`m1`, `road.n1`, ...), which are also the paper's symbols.

use std::fmt;

/// A refused parameter value: which parameter, the value, and why.
#[derive(Debug, Clone, PartialEq)]
pub struct ParameterError {
    /// The parameter's name in the variable contract.
    pub name: &'static str,
    /// The refused value.
    pub value: f64,
    /// What the value must be.
    pub requirement: String,
}

/// A number as messages show it: huge and tiny values in exponent form (-1e300, not three
/// hundred digits), the others as Rust prints them.
#[derive(Debug, Clone, Copy)]
pub struct Shown(pub f64);

impl fmt::Display for Shown {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let magnitude = self.0.abs();
        if magnitude.is_finite() && magnitude != 0.0 && !(1e-5..1e16).contains(&magnitude) {
            write!(f, "{:e}", self.0)
        } else {
            write!(f, "{}", self.0)
        }
    }
}

impl fmt::Display for ParameterError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{} = {} refused: {}",
            self.name,
            Shown(self.value),
            self.requirement
        )
    }
}

impl std::error::Error for ParameterError {}

fn refuse(name: &'static str, value: f64, requirement: impl Into<String>) -> ParameterError {
    ParameterError {
        name,
        value,
        requirement: requirement.into(),
    }
}

/// `value` must be finite.
pub fn require_finite(name: &'static str, value: f64) -> Result<(), ParameterError> {
    if value.is_finite() {
        Ok(())
    } else {
        Err(refuse(name, value, "must be a finite number"))
    }
}

/// `value` must be finite and > 0.
pub fn require_positive(name: &'static str, value: f64) -> Result<(), ParameterError> {
    require_finite(name, value)?;
    if value > 0.0 {
        Ok(())
    } else {
        Err(refuse(name, value, "must be greater than 0"))
    }
}

/// `value` must be finite and >= 0.
pub fn require_non_negative(name: &'static str, value: f64) -> Result<(), ParameterError> {
    require_finite(name, value)?;
    if value >= 0.0 {
        Ok(())
    } else {
        Err(refuse(name, value, "must be at least 0"))
    }
}

/// `value` must be finite and within `[minimum, maximum]`.
pub fn require_between(
    name: &'static str,
    value: f64,
    (minimum, maximum): (f64, f64),
    why: &str,
) -> Result<(), ParameterError> {
    require_finite(name, value)?;
    if (minimum..=maximum).contains(&value) {
        Ok(())
    } else {
        Err(refuse(
            name,
            value,
            format!("must be from {minimum} to {maximum} ({why})"),
        ))
    }
}

/// Masses from a gram to a thousand tonnes, kg. With stiffnesses up to
/// [`STIFFNESS_RANGE_N_PER_M`] and damping up to [`DAMPING_RANGE_N_S_PER_M`] the system's
/// fastest rate stays below 1e10 1/s: any vehicle is far inside (a wheel hops near 12 Hz), and
/// the exact stepping's matrix exponentials stay cheap and accurate. A mass of 1e-84 kg made
/// one exponential take minutes.
pub const MASS_RANGE_KG: (f64, f64) = (1e-3, 1e6);
/// Stiffnesses, N/m (see [`MASS_RANGE_KG`]).
pub const STIFFNESS_RANGE_N_PER_M: (f64, f64) = (f64::MIN_POSITIVE, 1e9);
/// Damping, N.s/m (see [`MASS_RANGE_KG`]).
pub const DAMPING_RANGE_N_S_PER_M: (f64, f64) = (0.0, 1e7);

/// `value` must be finite and >= `minimum`.
pub fn require_at_least(
    name: &'static str,
    value: f64,
    minimum: f64,
    why: &str,
) -> Result<(), ParameterError> {
    require_finite(name, value)?;
    if value >= minimum {
        Ok(())
    } else {
        Err(refuse(
            name,
            value,
            format!("must be at least {minimum} ({why})"),
        ))
    }
}

/// The mechanical parameters of the quarter car (paper, Table 1 and section 3).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SuspensionParameters {
    /// `m1`: unsprung (wheel) mass, kg.
    pub unsprung_mass_kg: f64,
    /// `m2`: sprung (body) mass, kg.
    pub sprung_mass_kg: f64,
    /// `kw`: tire stiffness, N/m.
    pub tire_stiffness_n_per_m: f64,
    /// `ks`: suspension stiffness, N/m.
    pub suspension_stiffness_n_per_m: f64,
    /// `c`: damper coefficient, N·s/m.
    pub damping_n_s_per_m: f64,
    /// `c.compressionFactor`: the damper's coefficient in compression (the wheel moving up
    /// toward the body) is `c` times this.
    pub compression_damping_factor: f64,
    /// `c.reboundFactor`: the damper's coefficient in rebound (the wheel moving away from the
    /// body) is `c` times this.
    pub rebound_damping_factor: f64,
    /// `tire.contact` = 1: the road pushes the tire and never pulls it, so the wheel flies
    /// where the linear tire's force would turn negative; false (`tire.contact` = 2) is the
    /// paper's linear tire, which holds the wheel to the road.
    pub unilateral_tire: bool,
    /// The bump and rebound stops: where they engage and how stiff they are.
    pub stops: StopParameters,
    /// Which stroke and which contact are in effect: states of the run, not parameters. The
    /// linear system in effect (and every table a drive derives from it) is that of these
    /// modes.
    pub modes: Modes,
}

/// The bump stop (in compression) and the rebound stop: each a linear spring of its own
/// stiffness, in parallel with `ks`, beyond a clearance from the static deflection.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StopParameters {
    /// `suspension.travelLimit`: the compression `z1 - z2` at which the bump stop engages, m.
    pub compression_clearance_m: f64,
    /// `suspension.reboundLimit`: the extension `z2 - z1` at which the rebound stop engages, m.
    pub rebound_clearance_m: f64,
    /// `bumpStop.stiffness`, N/m (0: no bump stop).
    pub bump_stiffness_n_per_m: f64,
    /// `reboundStop.stiffness`, N/m (0: no rebound stop).
    pub rebound_stiffness_n_per_m: f64,
}

impl StopParameters {
    /// Our assumption, the contract's start values: 0.08 m of travel each way, then stops of
    /// 200 kN/m (about 12 times `ks`).
    pub const ASSUMED: StopParameters = StopParameters {
        compression_clearance_m: 0.08,
        rebound_clearance_m: 0.08,
        bump_stiffness_n_per_m: 200_000.0,
        rebound_stiffness_n_per_m: 200_000.0,
    };

    /// No stops (the paper's corner), the clearances our 0.08 m.
    pub const NONE: StopParameters = StopParameters {
        compression_clearance_m: 0.08,
        rebound_clearance_m: 0.08,
        bump_stiffness_n_per_m: 0.0,
        rebound_stiffness_n_per_m: 0.0,
    };
}

/// Whether one of the stops touches: the stop's switching function is its clearance left,
/// `d + travelLimit` for the bump stop and `reboundLimit - d` for the rebound stop (`d` the
/// deflection `z2 - z1`): >= 0 free, <= 0 engaged.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum StopContact {
    /// Clear of the stop: no force from it.
    #[default]
    Free,
    /// On the stop: its stiffness times the clearance overrun pushes back.
    Engaged,
}

impl StopContact {
    /// The other contact.
    pub fn other(self) -> Self {
        match self {
            StopContact::Free => StopContact::Engaged,
            StopContact::Engaged => StopContact::Free,
        }
    }

    /// +1 where the switching function is >= 0 in this contact, -1 where it is <= 0.
    pub fn sign(self) -> f64 {
        match self {
            StopContact::Free => 1.0,
            StopContact::Engaged => -1.0,
        }
    }

    /// The byte a saved state holds.
    pub fn code(self) -> u8 {
        match self {
            StopContact::Free => 0,
            StopContact::Engaged => 1,
        }
    }

    /// The contact of a saved byte (`what` names the stop).
    pub fn from_code(code: u8, what: &str) -> Result<Self, String> {
        match code {
            0 => Ok(StopContact::Free),
            1 => Ok(StopContact::Engaged),
            other => Err(format!(
                "{what} {other} is neither free (0) nor engaged (1) (corrupt)"
            )),
        }
    }
}

/// The mode a switching function moves in from an instant where it is `value` with the rate
/// `rate`: `[where it is >= 0, where it is <= 0]` by the sign of `value`, or of `rate` where
/// `value` is 0; `current` where both are 0 (at rest either holds). The one rule of every
/// switch, in Co-Simulation and in Model Exchange.
pub fn mode_ahead<M: Copy>(value: f64, rate: f64, [positive, negative]: [M; 2], current: M) -> M {
    let leading = if value != 0.0 { value } else { rate };
    if leading > 0.0 {
        positive
    } else if leading < 0.0 {
        negative
    } else {
        current
    }
}

/// The modes of a run's piecewise-linear corner: each is a linear system of its own, and a
/// switch between them is an event located exactly.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Modes {
    /// Which damper coefficient acts.
    pub stroke: DamperStroke,
    /// Whether the tire touches the road.
    pub contact: TireContact,
    /// Whether the bump stop touches.
    pub bump_stop: StopContact,
    /// Whether the rebound stop touches.
    pub rebound_stop: StopContact,
}

impl Modes {
    /// What each byte of [`Self::codes`] holds, for messages.
    pub const LABELS: [&'static str; 4] = [
        "the damper stroke",
        "the tire contact",
        "the bump stop",
        "the rebound stop",
    ];

    /// The bytes a saved state holds: the stroke's code, the contact's, the bump stop's, the
    /// rebound stop's.
    pub fn codes(self) -> [u8; 4] {
        [
            self.stroke.code(),
            self.contact.code(),
            self.bump_stop.code(),
            self.rebound_stop.code(),
        ]
    }

    /// The modes of the saved bytes.
    pub fn from_codes([stroke, contact, bump, rebound]: [u8; 4]) -> Result<Self, String> {
        Ok(Self {
            stroke: DamperStroke::from_code(stroke)?,
            contact: TireContact::from_code(contact)?,
            bump_stop: StopContact::from_code(bump, "bump stop")?,
            rebound_stop: StopContact::from_code(rebound, "rebound stop")?,
        })
    }
}

/// Whether the tire touches the road. The switching function is the linear tire's force
/// `tire.staticLoad - kw (z1 - zg)`: >= 0 on the road (where it is the contact force), <= 0 in
/// flight (where it is minus the gap to the road times `kw`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum TireContact {
    /// On the road: the tire's force is `tire.staticLoad - kw (z1 - zg)`.
    #[default]
    Road,
    /// In flight: no force from the road (gravity and the strut alone move the wheel).
    Flight,
}

impl TireContact {
    /// The other contact.
    pub fn other(self) -> Self {
        match self {
            TireContact::Road => TireContact::Flight,
            TireContact::Flight => TireContact::Road,
        }
    }

    /// +1 where the switching function is >= 0 in this contact, -1 where it is <= 0.
    pub fn sign(self) -> f64 {
        match self {
            TireContact::Road => 1.0,
            TireContact::Flight => -1.0,
        }
    }

    /// The byte a saved state holds.
    pub fn code(self) -> u8 {
        match self {
            TireContact::Road => 0,
            TireContact::Flight => 1,
        }
    }

    /// The contact of a saved byte.
    pub fn from_code(code: u8) -> Result<Self, String> {
        match code {
            0 => Ok(TireContact::Road),
            1 => Ok(TireContact::Flight),
            other => Err(format!(
                "tire contact {other} is neither on the road (0) nor in flight (1) (corrupt)"
            )),
        }
    }
}

/// The damper's stroke: which coefficient acts. Compression while the deflection `z2 - z1`
/// shrinks (its rate `z2' - z1'` < 0), rebound while it grows.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum DamperStroke {
    /// `z2' - z1' < 0`: `c · c.compressionFactor`.
    Compression,
    /// `z2' - z1' > 0`: `c · c.reboundFactor` (also at rest, where either gives the same force).
    #[default]
    Rebound,
}

impl DamperStroke {
    /// The stroke for the interval ahead of a deflection rate `rate_m_per_s` whose own rate is
    /// `acceleration_m_per_s2`; `current` where both are 0 (at rest either acts).
    pub fn ahead(rate_m_per_s: f64, acceleration_m_per_s2: f64, current: DamperStroke) -> Self {
        mode_ahead(
            rate_m_per_s,
            acceleration_m_per_s2,
            [DamperStroke::Rebound, DamperStroke::Compression],
            current,
        )
    }

    /// The other stroke.
    pub fn other(self) -> Self {
        match self {
            DamperStroke::Compression => DamperStroke::Rebound,
            DamperStroke::Rebound => DamperStroke::Compression,
        }
    }

    /// +1 where the deflection rate is >= 0 in this stroke, -1 where it is <= 0.
    pub fn sign(self) -> f64 {
        match self {
            DamperStroke::Compression => -1.0,
            DamperStroke::Rebound => 1.0,
        }
    }

    /// The byte a saved state holds.
    pub fn code(self) -> u8 {
        match self {
            DamperStroke::Compression => 0,
            DamperStroke::Rebound => 1,
        }
    }

    /// The stroke of a saved byte.
    pub fn from_code(code: u8) -> Result<Self, String> {
        match code {
            0 => Ok(DamperStroke::Compression),
            1 => Ok(DamperStroke::Rebound),
            other => Err(format!(
                "damper stroke {other} is neither compression (0) nor rebound (1) (corrupt)"
            )),
        }
    }
}

impl SuspensionParameters {
    /// The paper's front quarter, fully loaded.
    pub const PAPER: SuspensionParameters = SuspensionParameters {
        unsprung_mass_kg: 32.5,
        sprung_mass_kg: 435.0,
        tire_stiffness_n_per_m: 192_000.0,
        suspension_stiffness_n_per_m: 17_155.7,
        damping_n_s_per_m: 2_165.5,
        compression_damping_factor: 1.0,
        rebound_damping_factor: 1.0,
        unilateral_tire: false,
        stops: StopParameters::NONE,
        modes: Modes {
            stroke: DamperStroke::Rebound,
            contact: TireContact::Road,
            bump_stop: StopContact::Free,
            rebound_stop: StopContact::Free,
        },
    };

    /// The damper coefficient of the current stroke, N·s/m.
    #[inline]
    pub fn stroke_damping_n_s_per_m(&self) -> f64 {
        self.damping_n_s_per_m
            * match self.modes.stroke {
                DamperStroke::Compression => self.compression_damping_factor,
                DamperStroke::Rebound => self.rebound_damping_factor,
            }
    }

    /// Whether compression and rebound damp differently: only then is the stroke an event.
    #[inline]
    pub fn is_asymmetric(&self) -> bool {
        self.compression_damping_factor != self.rebound_damping_factor
    }

    /// Whether the corner is piecewise linear: an asymmetric damper, a unilateral tire or a
    /// stop, whose switches are events inside a step.
    #[inline]
    pub fn switches(&self) -> bool {
        self.is_asymmetric()
            || self.unilateral_tire
            || self.has_bump_stop()
            || self.has_rebound_stop()
    }

    /// Whether the wheel is off the road now.
    #[inline]
    pub fn in_flight(&self) -> bool {
        self.modes.contact == TireContact::Flight
    }

    /// Whether there is a bump stop (`bumpStop.stiffness` > 0).
    #[inline]
    pub fn has_bump_stop(&self) -> bool {
        self.stops.bump_stiffness_n_per_m > 0.0
    }

    /// Whether there is a rebound stop (`reboundStop.stiffness` > 0).
    #[inline]
    pub fn has_rebound_stop(&self) -> bool {
        self.stops.rebound_stiffness_n_per_m > 0.0
    }

    /// The stiffness the engaged stops add to `ks`, N/m.
    #[inline]
    pub fn stop_stiffness_n_per_m(&self) -> f64 {
        let mut stiffness = 0.0;
        if self.modes.bump_stop == StopContact::Engaged {
            stiffness += self.stops.bump_stiffness_n_per_m;
        }
        if self.modes.rebound_stop == StopContact::Engaged {
            stiffness += self.stops.rebound_stiffness_n_per_m;
        }
        stiffness
    }

    /// The engaged stops' force on the body at zero deflection, N: with the stiffness term
    /// `-k d` it makes `-k_bump (d + travelLimit)` and `-k_rebound (d - reboundLimit)`, 0 at
    /// each stop's clearance.
    #[inline]
    pub fn stop_preload_n(&self) -> f64 {
        let mut preload = 0.0;
        if self.modes.bump_stop == StopContact::Engaged {
            preload -= self.stops.bump_stiffness_n_per_m * self.stops.compression_clearance_m;
        }
        if self.modes.rebound_stop == StopContact::Engaged {
            preload += self.stops.rebound_stiffness_n_per_m * self.stops.rebound_clearance_m;
        }
        preload
    }

    /// Whether a stop touches now.
    #[inline]
    pub fn on_a_stop(&self) -> bool {
        self.modes.bump_stop == StopContact::Engaged
            || self.modes.rebound_stop == StopContact::Engaged
    }

    /// Whether a mode holds a constant force (the wheel's weight in flight, a stop's
    /// preload): its linear system then needs the unit state of a ported layout.
    #[inline]
    pub fn has_constant_force(&self) -> bool {
        self.in_flight() || self.on_a_stop()
    }

    /// In flight, the tire's dynamic load: the static load it no longer carries (the road's
    /// force is 0). `None` on the road.
    #[inline]
    pub fn flight_load_n(&self) -> Option<f64> {
        self.in_flight().then(|| self.static_tire_load_n())
    }

    /// The bump stop's switching function `d + travelLimit`, m, of the state `x`.
    #[inline]
    pub fn bump_stop_clearance_m(&self, x: &[f64]) -> f64 {
        self.suspension_deflection(x) + self.stops.compression_clearance_m
    }

    /// The rebound stop's switching function `reboundLimit - d`, m, of the state `x`.
    #[inline]
    pub fn rebound_stop_clearance_m(&self, x: &[f64]) -> f64 {
        self.stops.rebound_clearance_m - self.suspension_deflection(x)
    }

    /// The same parameters in `modes`.
    pub fn in_modes(self, modes: Modes) -> Self {
        Self { modes, ..self }
    }

    /// The same parameters in `stroke`.
    pub fn in_stroke(self, stroke: DamperStroke) -> Self {
        self.in_modes(Modes {
            stroke,
            ..self.modes
        })
    }

    /// The same parameters in `contact`.
    pub fn in_contact(self, contact: TireContact) -> Self {
        self.in_modes(Modes {
            contact,
            ..self.modes
        })
    }

    /// The same parameters with the bump stop in `contact`.
    pub fn in_bump_stop(self, contact: StopContact) -> Self {
        self.in_modes(Modes {
            bump_stop: contact,
            ..self.modes
        })
    }

    /// The same parameters with the rebound stop in `contact`.
    pub fn in_rebound_stop(self, contact: StopContact) -> Self {
        self.in_modes(Modes {
            rebound_stop: contact,
            ..self.modes
        })
    }

    /// Standard gravity, m/s² (for the static tire load).
    pub const GRAVITY_M_PER_S2: f64 = 9.80665;

    /// Static load of the strut, `m2 g`, N: what a body that includes gravity adds to the
    /// strut's dynamic force.
    pub fn static_strut_force_n(&self) -> f64 {
        self.sprung_mass_kg * Self::GRAVITY_M_PER_S2
    }

    /// Static tire load `(m1 + m2) g`, N.
    pub fn static_tire_load_n(&self) -> f64 {
        (self.unsprung_mass_kg + self.sprung_mass_kg) * Self::GRAVITY_M_PER_S2
    }

    /// Masses and stiffnesses > 0, damping >= 0, all finite.
    pub fn validate(&self) -> Result<(), ParameterError> {
        let physical =
            "a physical vehicle's range, which keeps the exact stepping fast and accurate";
        require_positive("m1", self.unsprung_mass_kg)?;
        require_between("m1", self.unsprung_mass_kg, MASS_RANGE_KG, physical)?;
        require_positive("m2", self.sprung_mass_kg)?;
        require_between("m2", self.sprung_mass_kg, MASS_RANGE_KG, physical)?;
        require_positive("kw", self.tire_stiffness_n_per_m)?;
        require_between(
            "kw",
            self.tire_stiffness_n_per_m,
            STIFFNESS_RANGE_N_PER_M,
            physical,
        )?;
        require_positive("ks", self.suspension_stiffness_n_per_m)?;
        require_between(
            "ks",
            self.suspension_stiffness_n_per_m,
            STIFFNESS_RANGE_N_PER_M,
            physical,
        )?;
        require_non_negative("c", self.damping_n_s_per_m)?;
        require_between(
            "c",
            self.damping_n_s_per_m,
            DAMPING_RANGE_N_S_PER_M,
            physical,
        )?;
        for (name, factor) in [
            ("c.compressionFactor", self.compression_damping_factor),
            ("c.reboundFactor", self.rebound_damping_factor),
        ] {
            require_non_negative(name, factor)?;
            // The stroke's coefficient stays in the range `c` has.
            let limit = DAMPING_RANGE_N_S_PER_M.1;
            if self.damping_n_s_per_m * factor > limit {
                return Err(refuse(
                    name,
                    factor,
                    format!(
                        "c times it must be at most {limit} N.s/m ({physical}); c = {}",
                        Shown(self.damping_n_s_per_m)
                    ),
                ));
            }
        }
        self.stops.validate(physical)
    }
}

impl StopParameters {
    /// Clearances >= 0 and at most 10 m, stiffnesses >= 0 (0: no stop) in the range of `ks`.
    pub fn validate(&self, physical: &str) -> Result<(), ParameterError> {
        for (name, clearance) in [
            ("suspension.travelLimit", self.compression_clearance_m),
            ("suspension.reboundLimit", self.rebound_clearance_m),
        ] {
            require_non_negative(name, clearance)?;
            require_between(name, clearance, (0.0, 10.0), physical)?;
        }
        for (name, stiffness) in [
            ("bumpStop.stiffness", self.bump_stiffness_n_per_m),
            ("reboundStop.stiffness", self.rebound_stiffness_n_per_m),
        ] {
            require_non_negative(name, stiffness)?;
            require_between(name, stiffness, (0.0, STIFFNESS_RANGE_N_PER_M.1), physical)?;
        }
        Ok(())
    }
}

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

/// The statistics' grid `stats.start + k stats.interval`: the interval at least a
/// microsecond, the start from a million intervals before time 0 to 1e9 s. A start further
/// back puts the first sample after time 0 at `start + k interval` with a rounding error above
/// the grid's tolerance (1e-9 interval), and a start of -1e300 s made the first step take
/// samples without end.
pub fn require_sampling(start_s: f64, interval_s: f64) -> Result<(), ParameterError> {
    require_at_least(
        "stats.interval",
        interval_s,
        1e-6,
        "a microsecond; shorter intervals would take millions of samples a second",
    )?;
    require_between(
        "stats.start",
        start_s,
        (-1e6 * interval_s, 1e9),
        "from a million stats.interval before time 0, where the sample times stay exact, to 1e9 s",
    )
}
