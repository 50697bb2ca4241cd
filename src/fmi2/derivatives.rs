//! The derivatives of an instance: interpolated inputs (`fmi2SetRealInputDerivatives`), exact
//! output derivatives and directional derivatives of the outputs with respect to the inputs.

use super::instance::{CallResult, Failure, Instance, INTERPOLATED_INPUTS};
use super::state::FmiState;
use super::types::fmi2Status;
use crate::contract::{self, vr, Causality, Quantity, ValueType};
use crate::model::comfort::{WkFilter, WK_STATES};
use crate::model::covariance::analytic_rms_speed_derivative;
use crate::model::{Inputs, RoadSource, View};

impl Instance {
    /// `fmi2SetRealInputDerivatives`: the first (order 1) and second (order 2) time
    /// derivatives of `zg`, `road.velocity`, `strut.topVelocity` or `actuator.force` for the
    /// next step, which then ramps the input exactly.
    pub fn set_input_derivatives(
        &mut self,
        value_references: &[u32],
        orders: &[i32],
        values: &[f64],
    ) -> CallResult {
        let mut derivatives = self.input_derivatives;
        for ((&value_reference, &order), &value) in value_references.iter().zip(orders).zip(values)
        {
            let variable = self.variable(value_reference, ValueType::Real)?;
            if value_reference == vr::SPEED {
                return Err(Failure::error(
                    "a derivative of speed is refused: the speed is held over each step (a ramp in speed has no closed-form exact step)",
                ));
            }
            let Some(slot) = INTERPOLATED_INPUTS
                .iter()
                .position(|&input| input == value_reference)
            else {
                return Err(Failure::error(format!(
                    "{} is not an input that can be interpolated (zg, road.velocity, strut.topVelocity and actuator.force are)",
                    variable.name
                )));
            };
            if !(1..=2).contains(&order) {
                return Err(Failure::error(format!(
                    "order {order} of the derivative of {} is refused: orders 1 and 2 are supported",
                    variable.name
                )));
            }
            if !value.is_finite() {
                return Err(Failure::error(format!(
                    "derivative of order {order} of {} = {value} refused: must be finite",
                    variable.name
                )));
            }
            derivatives[slot][(order - 1) as usize] = value;
        }
        self.input_derivatives = derivatives;
        Ok(fmi2Status::fmi2OK)
    }

    /// `fmi2GetRealOutputDerivatives`: exact, right-sided (for the interval ahead).
    pub fn output_derivatives(
        &mut self,
        value_references: &[u32],
        orders: &[i32],
        values: &mut [f64],
    ) -> CallResult {
        let speed = self.settings.speed_m_per_s;
        let input = self.step_inputs();
        let simulation = self
            .simulation
            .as_ref()
            .ok_or_else(|| Failure::error("no outputs before initialization"))?;
        let (first, second) = simulation.derivative_views(speed, &input);
        for ((&value_reference, &order), value) in
            value_references.iter().zip(orders).zip(values.iter_mut())
        {
            let variable = self.variable(value_reference, ValueType::Real)?;
            if variable.causality != Causality::Output {
                return Err(Failure::error(format!(
                    "{} is not an output",
                    variable.name
                )));
            }
            if !(1..=2).contains(&order) {
                return Err(Failure::error(format!(
                    "order {order} of the derivative of {} is refused: maxOutputDerivativeOrder is 2",
                    variable.name
                )));
            }
            let derivatives = if order == 1 { &first } else { &second };
            // Statistics change only at samples and the analytic values only with the
            // parameters and the speed: zero between them.
            *value = match contract::quantity(value_reference) {
                Some(Quantity::State(signal)) => signal.of(derivatives),
                _ => 0.0,
            };
        }
        Ok(fmi2Status::fmi2OK)
    }

    /// `fmi2GetDirectionalDerivative`: `dv_unknown = J dv_known` with `J` the exact partial
    /// derivatives of the outputs (in initialization mode: the initial unknowns) with respect
    /// to the inputs `zg` and `speed`.
    pub fn directional_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        sensitivity: &mut [f64],
    ) -> CallResult {
        let mut seeds = Inputs::default();
        let mut speed_seed = 0.0;
        for (&known, &direction) in knowns.iter().zip(seed) {
            let slot = match known {
                vr::ZG => &mut seeds.zg_m.value,
                vr::ROAD_VELOCITY => &mut seeds.road_velocity_m_per_s.value,
                vr::STRUT_TOP_VELOCITY => &mut seeds.top_velocity_m_per_s.value,
                vr::ACTUATOR_FORCE => &mut seeds.actuator_force_n.value,
                vr::SPEED => &mut speed_seed,
                other => {
                    let name = contract::VARIABLES
                        .iter()
                        .find(|v| v.value_reference == other)
                        .map_or(format!("value reference {other}"), |v| v.name.to_string());
                    return Err(Failure::error(format!(
                        "{name} is not a known here: directional derivatives are with respect to the inputs (zg, road.velocity, strut.topVelocity, actuator.force, speed)"
                    )));
                }
            };
            *slot += direction;
        }
        let initializing = self.state == FmiState::InitializationMode;
        let coupling = self.settings.coupling();
        let external_road = self.settings.road_source() == RoadSource::External;
        // The state outputs are linear in (state, inputs): their directional derivative is the
        // output evaluated on the seed. `zg` feeds through the road `zg` in effect (roadSource
        // 1), and in initialization mode the equilibrium start z1 = z2 = zg (roadSource 1 and 3);
        // the top velocity is the top mount's (external body); `road.velocity` only moves
        // integrated states and feeds through nothing.
        let zg_road = external_road && (initializing || !coupling.road_velocity_input);
        let zg_start = if external_road && initializing {
            seeds.zg_m.value
        } else {
            0.0
        };
        let wk = WkFilter::iso_2631();
        let seed_view = View {
            suspension: &self.settings.suspension,
            wk: &wk,
            x: [
                if coupling.external_body {
                    seeds.top_velocity_m_per_s.value
                } else {
                    0.0
                },
                zg_start,
                0.0,
                zg_start,
            ],
            w: [0.0; WK_STATES],
            road_m: if zg_road { seeds.zg_m.value } else { 0.0 },
            road_position_m: 0.0,
            actuator_n: seeds.actuator_force_n.value,
            body_outputs: !coupling.external_body,
        };
        let speed_derivative = if speed_seed != 0.0 && !coupling.external_body {
            analytic_rms_speed_derivative(
                &self.settings.suspension,
                &self.settings.road(),
                self.settings.speed_m_per_s,
            )
        } else {
            None
        };
        for (&unknown, out) in unknowns.iter().zip(sensitivity.iter_mut()) {
            let variable = self.variable(unknown, ValueType::Real)?;
            let allowed = variable.causality == Causality::Output
                || (initializing && variable.causality == Causality::CalculatedParameter);
            if !allowed {
                return Err(Failure::error(format!(
                    "{} is not an unknown here (an output, or in initialization mode a calculatedParameter)",
                    variable.name
                )));
            }
            *out = match contract::quantity(unknown) {
                Some(Quantity::State(signal)) => signal.of(&seed_view),
                Some(Quantity::Analytic(_)) if coupling.external_body => 0.0,
                Some(Quantity::Analytic(analytic)) if speed_seed != 0.0 => {
                    let d = speed_derivative.ok_or_else(|| {
                        Failure::error(format!(
                            "d {}/d speed does not exist at speed 0 (the RMS grows like the square root of the speed)",
                            variable.name
                        ))
                    })?;
                    analytic.of(&d) * speed_seed
                }
                _ => 0.0,
            };
        }
        Ok(fmi2Status::fmi2OK)
    }
}
