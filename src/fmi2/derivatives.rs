//! The derivatives of an instance: interpolated inputs (`fmi2SetRealInputDerivatives`), exact
//! output derivatives and directional derivatives of the outputs with respect to the inputs.

use super::instance::{CallResult, Failure, Instance};
use super::state::FmiState;
use super::types::fmi2Status;
use crate::contract::{self, vr, Causality, Quantity, ValueType};
use crate::model::comfort::{WkFilter, WK_STATES};
use crate::model::covariance::analytic_rms_speed_derivative;
use crate::model::{RoadSource, View};

impl Instance {
    /// `fmi2SetRealInputDerivatives`: `zg'` (order 1) and `zg''` (order 2) for the next step.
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
            if value_reference != vr::ZG {
                return Err(Failure::error(format!(
                    "{} is not an input that can be interpolated (only zg is)",
                    variable.name
                )));
            }
            if !(1..=2).contains(&order) {
                return Err(Failure::error(format!(
                    "order {order} of the derivative of zg is refused: orders 1 and 2 are supported"
                )));
            }
            if !value.is_finite() {
                return Err(Failure::error(format!(
                    "derivative of order {order} of zg = {value} refused: must be finite"
                )));
            }
            derivatives[(order - 1) as usize] = value;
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
        let input = self.road_input();
        let simulation = self
            .simulation
            .as_ref()
            .ok_or_else(|| Failure::error("no outputs before initialization"))?;
        let (first, second) = simulation.derivative_views(speed, input);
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
        let mut zg_seed = 0.0;
        let mut speed_seed = 0.0;
        for (&known, &direction) in knowns.iter().zip(seed) {
            match known {
                vr::ZG => zg_seed += direction,
                vr::SPEED => speed_seed += direction,
                other => {
                    let name = contract::VARIABLES
                        .iter()
                        .find(|v| v.value_reference == other)
                        .map_or(format!("value reference {other}"), |v| v.name.to_string());
                    return Err(Failure::error(format!(
                        "{name} is not a known here: directional derivatives are with respect to the inputs zg and speed"
                    )));
                }
            }
        }
        let initializing = self.state == FmiState::InitializationMode;
        let external = self.settings.road_source() == RoadSource::External;
        let wk = WkFilter::iso_2631();
        let speed_derivative = if speed_seed != 0.0 {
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
            let quantity = contract::quantity(unknown);
            // d/d zg: the external road's feedthrough, a state output evaluated on a unit
            // road; in initialization mode the equilibrium start (z1 = z2 = zg) follows it too.
            let d_zg = match quantity {
                Some(Quantity::State(signal)) if external => {
                    let start = if initializing { 1.0 } else { 0.0 };
                    signal.of(&View {
                        suspension: &self.settings.suspension,
                        wk: &wk,
                        x: [0.0, start, 0.0, start],
                        w: [0.0; WK_STATES],
                        road_m: 1.0,
                        road_position_m: 0.0,
                    })
                }
                _ => 0.0,
            };
            let d_speed = match quantity {
                Some(Quantity::Analytic(analytic)) if speed_seed != 0.0 => {
                    let d = speed_derivative.ok_or_else(|| {
                        Failure::error(format!(
                            "d {}/d speed does not exist at speed 0 (the RMS grows like the square root of the speed)",
                            variable.name
                        ))
                    })?;
                    analytic.of(&d)
                }
                _ => 0.0,
            };
            *out = d_zg * zg_seed + d_speed * speed_seed;
        }
        Ok(fmi2Status::fmi2OK)
    }
}
