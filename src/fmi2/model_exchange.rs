//! Model Exchange: the calls an importer's solver makes between events (time, states,
//! derivatives, event indicators) and at them (the event iteration). The rules are here, once,
//! and checked before a model sees a call; the values are each model's ([`Model`]'s
//! continuous-time primitives).

use super::failure::{CallResult, Failure};
use super::instance::Instance;
use super::model::Model;
use super::state::FmiState;
use super::types::{fmi2Boolean, fmi2EventInfo, fmi2Status, FMI2_FALSE, FMI2_TRUE};
use crate::contract::Variable;
use crate::model::parameters::Shown;

/// The most continuous states a model may have (the layer's buffers; a test checks every
/// contract against it).
pub const MAX_STATES: usize = 64;

impl<M: Model> Instance<M> {
    /// The array of `given` values a call passes for `count` of `what`, refused if it has
    /// another length.
    fn check_length(given: usize, count: usize, what: &str) -> Result<(), Failure> {
        if given == count {
            Ok(())
        } else {
            Err(Failure::error(format!(
                "{given} {what} given; the model has {count} (numberOfEventIndicators and ModelStructure/Derivatives say so)"
            )))
        }
    }

    fn initialized_simulation(&mut self) -> Result<&mut M::Simulation, Failure> {
        self.core
            .simulation
            .as_mut()
            .ok_or_else(|| Failure::error("not initialized"))
    }

    /// `fmi2SetTime`: finite and not before the last event, whose discrete state belongs to
    /// the time after it (a solver may evaluate past the stop time, to interpolate back to
    /// it). Refused with the time kept.
    pub fn set_time(&mut self, time_s: f64) -> CallResult {
        let last_s = self.core.event_time_s;
        let slack_s = 1e-12 * (last_s.abs() + 1.0);
        if !(time_s.is_finite() && time_s >= last_s - slack_s) {
            return Err(Failure::error(format!(
                "time = {} s refused: it must be finite and not before the last event at {} s (time may not go back past an event); the time is kept",
                Shown(time_s),
                Shown(last_s)
            )));
        }
        M::set_time(self.initialized_simulation()?, time_s).map_err(Failure::error)?;
        self.core.time_s = time_s;
        Ok(fmi2Status::fmi2OK)
    }

    /// `fmi2SetContinuousStates`: all finite, or none taken.
    pub fn set_continuous_states(&mut self, x: &[f64]) -> CallResult {
        Self::check_length(x.len(), M::CONTRACT.states.len(), "continuous states")?;
        if let Some(i) = x.iter().position(|v| !v.is_finite()) {
            return Err(self.not_a_state(i, x[i]));
        }
        M::set_continuous_states(self.initialized_simulation()?, x).map_err(Failure::error)?;
        Ok(fmi2Status::fmi2OK)
    }

    /// Why a continuous state that is not finite is refused (out of line).
    #[cold]
    #[inline(never)]
    fn not_a_state(&self, index: usize, value: f64) -> Failure {
        let name = M::CONTRACT
            .variable(M::CONTRACT.states[index])
            .map_or("a continuous state", |v| v.name);
        Failure::error(format!(
            "{name} = {value} refused: a continuous state must be finite (the solver has diverged); the states are kept"
        ))
    }

    /// `fmi2GetContinuousStates` (in initialization mode: the initial states the values set
    /// so far give).
    pub fn get_continuous_states(&mut self, x: &mut [f64]) -> CallResult {
        Self::check_length(x.len(), M::CONTRACT.states.len(), "continuous states")?;
        let (simulation, settings) = self.current_simulation()?;
        M::continuous_states(simulation, settings, x);
        Ok(fmi2Status::fmi2OK)
    }

    /// `fmi2GetNominalsOfContinuousStates`.
    pub fn nominals(&mut self, nominals: &mut [f64]) -> CallResult {
        Self::check_length(nominals.len(), M::CONTRACT.states.len(), "nominals")?;
        nominals.copy_from_slice(M::nominals());
        Ok(fmi2Status::fmi2OK)
    }

    /// `fmi2GetDerivatives`: refused (the array as given) if one is not finite.
    pub fn get_derivatives(&mut self, derivatives: &mut [f64]) -> CallResult {
        Self::check_length(
            derivatives.len(),
            M::CONTRACT.derivatives.len(),
            "derivatives",
        )?;
        let (simulation, settings) = self.current_simulation()?;
        let mut computed = [0.0; MAX_STATES];
        let computed = &mut computed[..derivatives.len()];
        M::derivatives(simulation, settings, computed);
        if let Some(i) = computed.iter().position(|v| !v.is_finite()) {
            return Err(self.not_finite(M::CONTRACT.derivatives[i], computed[i]));
        }
        derivatives.copy_from_slice(computed);
        Ok(fmi2Status::fmi2OK)
    }

    /// `fmi2GetEventIndicators`.
    pub fn get_event_indicators(&mut self, indicators: &mut [f64]) -> CallResult {
        Self::check_length(
            indicators.len(),
            M::CONTRACT.event_indicators,
            "event indicators",
        )?;
        let (simulation, settings) = self.current_simulation()?;
        M::event_indicators(simulation, settings, indicators);
        Ok(fmi2Status::fmi2OK)
    }

    /// `fmi2EnterEventMode`.
    pub fn enter_event_mode(&mut self) -> CallResult {
        self.core.state = FmiState::EventMode;
        Ok(fmi2Status::fmi2OK)
    }

    /// `fmi2NewDiscreteStates`: the event at the current time; one iteration settles it
    /// (the discrete state follows the continuous one, which does not jump).
    pub fn new_discrete_states(&mut self, info: &mut fmi2EventInfo) -> CallResult {
        let simulation = self
            .core
            .simulation
            .as_mut()
            .ok_or_else(|| Failure::error("not initialized"))?;
        M::listen(simulation, self.logger.hears_the_model());
        let update = M::event(simulation, &self.core.settings).map_err(Failure::error)?;
        self.core.event_time_s = self.core.time_s;
        if let Some(note) = &update.note {
            self.info(&format!("fmi2NewDiscreteStates: {note}"));
        }
        *info = fmi2EventInfo {
            new_discrete_states_needed: FMI2_FALSE,
            terminate_simulation: FMI2_FALSE,
            nominals_of_continuous_states_changed: FMI2_FALSE,
            values_of_continuous_states_changed: FMI2_FALSE,
            next_event_time_defined: if update.next_time_s.is_some() {
                FMI2_TRUE
            } else {
                FMI2_FALSE
            },
            next_event_time: update.next_time_s.unwrap_or(0.0),
        };
        Ok(self.report(update.events))
    }

    /// `fmi2EnterContinuousTimeMode`.
    pub fn enter_continuous_time_mode(&mut self) -> CallResult {
        self.core.state = FmiState::ContinuousTimeMode;
        Ok(fmi2Status::fmi2OK)
    }

    /// `fmi2CompletedIntegratorStep`: no step events, and the FMU never asks to stop.
    pub fn completed_integrator_step(
        &mut self,
        enter_event_mode: &mut fmi2Boolean,
        terminate_simulation: &mut fmi2Boolean,
    ) -> CallResult {
        *enter_event_mode = FMI2_FALSE;
        *terminate_simulation = FMI2_FALSE;
        Ok(fmi2Status::fmi2OK)
    }

    /// The value of a continuous state or a derivative (`None`: `variable` is neither); a
    /// Co-Simulation instance reports them of its exact state.
    pub(super) fn continuous_value(&mut self, variable: &Variable) -> Result<Option<f64>, Failure> {
        let reference = variable.value_reference;
        let contract = M::CONTRACT;
        let state = contract.states.iter().position(|&s| s == reference);
        let derivative = contract.derivatives.iter().position(|&d| d == reference);
        if state.is_none() && derivative.is_none() {
            return Ok(None);
        }
        let count = contract.states.len();
        let mut values = [0.0; MAX_STATES];
        let (simulation, settings) = self.current_simulation()?;
        if let Some(i) = state {
            M::continuous_states(simulation, settings, &mut values[..count]);
            return Ok(Some(values[i]));
        }
        M::derivatives(simulation, settings, &mut values[..count]);
        Ok(derivative.map(|i| values[i]))
    }
}
