//! The equations of the continuous states: the derivatives Model Exchange integrates, and
//! their directional derivatives.

use super::super::values::RoadSource;
use super::states::{
    ContinuousInputs, CONTINUOUS_STATES, ROAD_DISPLACEMENT, ROAD_NOISE, ROAD_POSITION, WK_FIRST,
};
use crate::model::comfort::{WkFilter, WK_STATES};
use crate::model::parameters::SuspensionParameters;
use crate::model::suspension::{
    StateSpace, BODY_DISPLACEMENT, BODY_VELOCITY, STATES, WHEEL_DISPLACEMENT, WHEEL_VELOCITY,
};

/// The equations of the continuous states, for parameters and a coupling: what Model
/// Exchange integrates, and what a Co-Simulation instance reports of the same states.
#[derive(Debug, Clone, Copy)]
pub struct Equations<'a> {
    /// The suspension parameters.
    pub suspension: &'a SuspensionParameters,
    /// Their state space.
    pub space: &'a StateSpace,
    /// The Wk filter.
    pub wk: &'a WkFilter,
    /// Which road drives the tire.
    pub source: RoadSource,
    /// Whether the top mount is an external body's (`body.source` = 2).
    pub external_body: bool,
}

impl Equations<'_> {
    /// The suspension's rates and the Wk filter's for the suspension state `x` (top mount's
    /// velocity in place), road `zg`, actuator force `u` and filter state `w`: linear, so
    /// the same function gives the derivatives and their directional derivatives.
    pub(super) fn linear_rates(
        &self,
        x: [f64; STATES],
        zg: f64,
        actuator_n: f64,
        w: &[f64],
        out: &mut [f64; CONTINUOUS_STATES],
    ) {
        let rates = self.space.a * nalgebra::Vector4::from(x) + self.space.b * zg;
        out[..STATES].copy_from_slice(rates.as_slice());
        out[WHEEL_VELOCITY] -= actuator_n / self.suspension.unsprung_mass_kg;
        let body_acceleration = if self.external_body {
            // The top mount moves with its input; the body's motion is another FMU's.
            out[BODY_VELOCITY] = 0.0;
            0.0
        } else {
            out[BODY_VELOCITY] += actuator_n / self.suspension.sprung_mass_kg;
            out[BODY_VELOCITY]
        };
        let w = nalgebra::SVector::<f64, WK_STATES>::from_column_slice(w);
        let rates = self.wk.a * w + self.wk.b * body_acceleration;
        out[WK_FIRST..].copy_from_slice(rates.as_slice());
    }

    /// The suspension state with the top mount's velocity in place: the body's own, or the
    /// external body's input.
    pub(super) fn suspension_state(
        &self,
        x: &[f64; CONTINUOUS_STATES],
        inputs: &ContinuousInputs,
    ) -> [f64; STATES] {
        [
            if self.external_body {
                inputs.top_velocity_m_per_s
            } else {
                x[BODY_VELOCITY]
            },
            x[BODY_DISPLACEMENT],
            x[WHEEL_VELOCITY],
            x[WHEEL_DISPLACEMENT],
        ]
    }

    /// The time derivatives of the states `x` under the road `zg_m`, with `noise_rate` the
    /// generated road's `zn'` (0 elsewhere).
    pub fn rates(
        &self,
        x: &[f64; CONTINUOUS_STATES],
        zg_m: f64,
        noise_rate: f64,
        inputs: &ContinuousInputs,
        out: &mut [f64; CONTINUOUS_STATES],
    ) {
        let suspension = self.suspension_state(x, inputs);
        self.linear_rates(
            suspension,
            zg_m,
            inputs.actuator_force_n,
            &x[WK_FIRST..],
            out,
        );
        // The modes' constant forces (the static load a tire in flight no longer carries).
        for (rate, constant) in out[..STATES].iter_mut().zip(self.space.e.iter()) {
            *rate += constant;
        }
        out[ROAD_NOISE] = noise_rate;
        out[ROAD_DISPLACEMENT] = if self.source == RoadSource::RoadVelocity {
            inputs.road_velocity_m_per_s
        } else {
            0.0
        };
        out[ROAD_POSITION] = inputs.speed_m_per_s;
    }
}
