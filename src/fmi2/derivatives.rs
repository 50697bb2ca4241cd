//! The derivatives of an instance: interpolated inputs (`fmi2SetRealInputDerivatives`), exact
//! output derivatives and directional derivatives of the outputs with respect to the inputs.
//! The rules are here, once; the values are each model's.

use super::failure::{CallResult, Failure};
use super::instance::Instance;
use super::model::Model;
use super::state::{FmiState, Interface};
use super::types::fmi2Status;
use crate::contract::{Causality, ValueType};

impl<M: Model> Instance<M> {
    /// `fmi2SetRealInputDerivatives`: the first (order 1) and second (order 2) time
    /// derivatives of an interpolated input for the next step, which then ramps it exactly.
    pub fn set_input_derivatives(
        &mut self,
        value_references: &[u32],
        orders: &[i32],
        values: &[f64],
    ) -> CallResult {
        let mut derivatives = self.core.input_derivatives;
        for ((&value_reference, &order), &value) in value_references.iter().zip(orders).zip(values)
        {
            let variable = self.variable(value_reference, ValueType::Real)?;
            if let Some(why) = M::why_not_interpolated(value_reference) {
                return Err(Failure::error(why));
            }
            let Some(slot) = M::INTERPOLATED_INPUTS
                .iter()
                .position(|&input| input == value_reference)
            else {
                let names: Vec<&str> = M::INTERPOLATED_INPUTS
                    .iter()
                    .filter_map(|&input| M::CONTRACT.variable(input).map(|v| v.name))
                    .collect();
                return Err(Failure::error(format!(
                    "{} is not an input that can be interpolated ({} are)",
                    variable.name,
                    names.join(", ")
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
        self.core.input_derivatives = derivatives;
        Ok(fmi2Status::fmi2OK)
    }

    /// `fmi2GetRealOutputDerivatives`: exact, right-sided (for the interval ahead).
    pub fn output_derivatives(
        &mut self,
        value_references: &[u32],
        orders: &[i32],
        values: &mut [f64],
    ) -> CallResult {
        let simulation = self
            .core
            .simulation
            .as_ref()
            .ok_or_else(|| Failure::error("no outputs before initialization"))?;
        for (&value_reference, &order) in value_references.iter().zip(orders) {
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
        }
        M::output_derivatives(
            simulation,
            &self.core.settings,
            &self.core.input_derivatives,
            value_references,
            orders,
            values,
        );
        Ok(fmi2Status::fmi2OK)
    }

    /// `fmi2GetDirectionalDerivative`: `dv_unknown = J dv_known` with `J` the exact partial
    /// derivatives of the outputs (in initialization mode: the initial unknowns) with respect
    /// to the inputs; in Model Exchange after initialization also of the state derivatives, and
    /// with respect to the continuous states.
    pub fn directional_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        sensitivity: &mut [f64],
    ) -> CallResult {
        let contract = M::CONTRACT;
        let initializing = self.core.state == FmiState::InitializationMode;
        let continuous = self.core.interface == Interface::ModelExchange && !initializing;
        for &known in knowns {
            let variable = contract.find(known, ValueType::Real);
            let allowed = variable.is_some_and(|v| v.causality == Causality::Input)
                || (continuous && contract.states.contains(&known));
            if !allowed {
                let name = contract
                    .variable(known)
                    .map_or(format!("value reference {known}"), |v| v.name.to_string());
                let inputs: Vec<&str> = contract
                    .variables
                    .iter()
                    .filter(|v| v.causality == Causality::Input)
                    .map(|v| v.name)
                    .collect();
                let states = if continuous {
                    " and the continuous states"
                } else {
                    ""
                };
                return Err(Failure::error(format!(
                    "{name} is not a known here: directional derivatives are with respect to the inputs ({}){states}",
                    inputs.join(", ")
                )));
            }
        }
        for &unknown in unknowns {
            let variable = self.variable(unknown, ValueType::Real)?;
            let allowed = variable.causality == Causality::Output
                || (initializing && variable.causality == Causality::CalculatedParameter)
                || (continuous && contract.derivatives.contains(&unknown));
            if !allowed {
                let what = if continuous {
                    "an output or a state derivative"
                } else {
                    "an output, or in initialization mode a calculatedParameter"
                };
                return Err(Failure::error(format!(
                    "{} is not an unknown here ({what})",
                    variable.name
                )));
            }
        }
        if continuous {
            let simulation = self
                .core
                .simulation
                .as_ref()
                .ok_or_else(|| Failure::error("not initialized"))?;
            M::continuous_directional_derivative(
                simulation,
                &self.core.settings,
                knowns,
                seed,
                unknowns,
                sensitivity,
            )?;
        } else {
            M::directional_derivative(
                self.core.simulation.as_ref(),
                &self.core.settings,
                initializing,
                knowns,
                seed,
                unknowns,
                sensitivity,
            )?;
        }
        Ok(fmi2Status::fmi2OK)
    }
}
