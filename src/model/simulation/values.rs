//! The values that cross a step: the inputs over it (each a polynomial of degree 2 in time,
//! a [`Ramp`]), where the road comes from and how the quarter car is coupled, and the outputs
//! the statistics sample.

pub use super::super::ramp::Ramp;

/// What the statistics sample, and a snapshot for tests: the "state" outputs at one instant
/// (each computed by its function in [`super::super::outputs`]).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Outputs {
    /// `z2''`, m/s².
    pub body_acceleration: f64,
    /// `z2 - z1`, m.
    pub suspension_deflection: f64,
    /// `kw (z1 - zg)`, N.
    pub tire_dynamic_load: f64,
    /// The `zg` in effect, m.
    pub road_displacement: f64,
    /// Wheel displacement, m.
    pub z1: f64,
    /// Body displacement, m.
    pub z2: f64,
    /// Wheel velocity, m/s.
    pub v1: f64,
    /// Body velocity, m/s.
    pub v2: f64,
    /// `road.offset` plus the distance travelled, m.
    pub road_position: f64,
    /// Wk-weighted body acceleration, m/s².
    pub weighted_acceleration: f64,
}

/// The inputs over one step; each drive reads those of its coupling.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Inputs {
    /// `zg`, m (`roadSource` 1).
    pub zg_m: Ramp,
    /// `road.velocity`, m/s (`roadSource` 3).
    pub road_velocity_m_per_s: Ramp,
    /// `strut.topVelocity`, m/s (`body.source` 2).
    pub top_velocity_m_per_s: Ramp,
    /// `actuator.force`, N.
    pub actuator_force_n: Ramp,
}

impl Inputs {
    /// The same inputs seen from `t_s` into the step.
    pub fn at(&self, t_s: f64) -> Self {
        Self {
            zg_m: self.zg_m.at(t_s),
            road_velocity_m_per_s: self.road_velocity_m_per_s.at(t_s),
            top_velocity_m_per_s: self.top_velocity_m_per_s.at(t_s),
            actuator_force_n: self.actuator_force_n.at(t_s),
        }
    }

    /// `zg` held over the step, every other input 0.
    pub fn held(zg_m: f64) -> Self {
        Self {
            zg_m: Ramp::held(zg_m),
            ..Self::default()
        }
    }
}

/// How the quarter car couples with its surroundings, beyond the road source.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Coupling {
    /// The external road is the integral of `road.velocity` (`roadSource` 3), not `zg`.
    pub road_velocity_input: bool,
    /// An external body moves the strut's top mount (`body.source` 2).
    pub external_body: bool,
}

/// Where the road displacement under the tire comes from (`roadSource`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RoadSource {
    /// 1: the input `zg`.
    External,
    /// 2: the internal generator.
    Generated,
    /// 3: the integral of the input `road.velocity`.
    RoadVelocity,
    /// 4: a measured road, one track of an OpenCRG file.
    Measured,
}

impl RoadSource {
    /// The source's `roadSource` value, also its tag in a saved state.
    pub fn code(self) -> u8 {
        match self {
            RoadSource::External => 1,
            RoadSource::Generated => 2,
            RoadSource::RoadVelocity => 3,
            RoadSource::Measured => 4,
        }
    }

    /// The source of a `roadSource` value (`None` for a value the contract does not define).
    pub fn from_code(code: i32) -> Option<Self> {
        match code {
            1 => Some(RoadSource::External),
            2 => Some(RoadSource::Generated),
            3 => Some(RoadSource::RoadVelocity),
            4 => Some(RoadSource::Measured),
            _ => None,
        }
    }

    /// The source's name in messages.
    pub fn name(self) -> &'static str {
        match self {
            RoadSource::External => "external (zg)",
            RoadSource::Generated => "generated",
            RoadSource::RoadVelocity => "external (road.velocity)",
            RoadSource::Measured => "measured (road.file)",
        }
    }

    /// Whether the road is the external one (`zg` or `road.velocity`).
    pub fn is_external(self) -> bool {
        matches!(self, RoadSource::External | RoadSource::RoadVelocity)
    }
}
