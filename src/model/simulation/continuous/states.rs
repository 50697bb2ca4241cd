//! The layout of Model Exchange's continuous states and event indicators, and the inputs at
//! one instant.

use crate::model::comfort::WK_STATES;
use crate::model::suspension::STATES;

/// `state.roadNoise`: the generated road's filtered noise `zn`, m.
pub const ROAD_NOISE: usize = STATES;
/// `state.roadDisplacement`: `∫ road.velocity dt` from `zg` (`roadSource` 3), m.
pub const ROAD_DISPLACEMENT: usize = STATES + 1;
/// `state.roadPosition`: `road.offset` plus the distance travelled, m.
pub const ROAD_POSITION: usize = STATES + 2;
/// Where the Wk filter's states begin.
pub const WK_FIRST: usize = STATES + 3;
/// The number of continuous states.
pub const CONTINUOUS_STATES: usize = WK_FIRST + WK_STATES;
/// The number of event indicators: the next cell boundary, the next bump edge, the
/// deflection rate (the asymmetric damper's change of stroke), the linear tire's force (the
/// unilateral tire's lift-off and landing), and the bump and rebound stops' clearances left
/// (their engagement and release).
pub const EVENT_INDICATORS: usize = 6;

/// The states' nominal magnitudes, in their order: the size of each in a vehicle's run
/// (millimetres for displacements, centimetres per second for velocities), for a solver's
/// error weights.
pub const NOMINALS: [f64; CONTINUOUS_STATES] = [
    0.1, 0.01, 0.1, 0.01, 0.01, 0.01, 100.0, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1,
];

/// The inputs at one instant (no ramps: the solver sets them where it evaluates).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct ContinuousInputs {
    /// `zg`, m (`roadSource` 1).
    pub zg_m: f64,
    /// `road.velocity`, m/s (`roadSource` 3).
    pub road_velocity_m_per_s: f64,
    /// `strut.topVelocity`, m/s (`body.source` 2).
    pub top_velocity_m_per_s: f64,
    /// `actuator.force`, N.
    pub actuator_force_n: f64,
    /// `speed`, m/s.
    pub speed_m_per_s: f64,
}
