//! The corner's mechanical parameters: the masses, the spring, the asymmetric damper, the
//! tire, the stops, and the modes they are in.

use super::modes::{DamperStroke, Modes, StopContact, TireContact};
use super::validation::{
    refuse, require_between, require_non_negative, require_positive, ParameterError, Shown,
    DAMPING_RANGE_N_S_PER_M, MASS_RANGE_KG, STIFFNESS_RANGE_N_PER_M,
};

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
