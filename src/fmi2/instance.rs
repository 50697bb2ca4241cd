//! One FMU instance of any [`Model`]: its state machine, settings and simulation. Everything
//! here is safe Rust; the C ABI in `exports/` reaches it only through `boundary.rs`.

use super::failure::{CallResult, Failure};
use super::logging::{Category, Logger};
use super::model::{Environment, InputDerivatives, Model, ModelSettings, Notice, Source, Text};
use super::state::{FmiState, Interface};
use super::types::fmi2Status;
use crate::contract::{Causality, ValueType, Variability, Variable};

/// One instance of model `M`. `repr(C)` keeps the mark (the model's
/// [`Model::INSTANCE_MAGIC`]) first, where a check of a stray pointer reads it and where the
/// boundary tells the models apart.
#[derive(Debug)]
#[repr(C)]
pub struct Instance<M: Model> {
    pub(crate) magic: u64,
    pub(crate) logger: Logger,
    /// Everything that determines the future: what a saved state holds.
    pub(crate) core: Core<M>,
    /// Values of the settings alone, computed when first read after they changed.
    cache: M::Cache,
    /// Where the instance runs (its resources), as fmi2Instantiate said: kept by fmi2Reset
    /// and fmi2SetFMUstate.
    pub(crate) environment: Environment,
}

/// What determines an instance's future, whatever its interface: its place in the state
/// machine, its settings, its simulation and its clock. `fmi2GetFMUstate` copies it whole,
/// `fmi2SetFMUstate` puts a copy back and `fmi2Reset` starts it anew; the logger and the caches
/// stay outside it.
#[derive(Debug, Clone)]
pub struct Core<M: Model> {
    pub(crate) interface: Interface,
    pub(crate) state: FmiState,
    pub(crate) settings: M::Settings,
    /// Built at fmi2ExitInitializationMode; in initialization mode built on demand to answer
    /// fmi2Get* and rebuilt when a value changes.
    pub(crate) simulation: Option<M::Simulation>,
    pub(crate) simulation_is_stale: bool,
    pub(crate) time_s: f64,
    /// Model Exchange: the time of the last event (the end of initialization, then each
    /// fmi2NewDiscreteStates); fmi2SetTime may not go back before it.
    pub(crate) event_time_s: f64,
    pub(crate) start_time_s: f64,
    pub(crate) stop_time_s: Option<f64>,
    /// The inputs' derivatives for the next step (fmi2SetRealInputDerivatives); cleared by
    /// each step.
    pub(crate) input_derivatives: InputDerivatives,
}

impl<M: Model> Core<M> {
    /// A just-instantiated instance's, for `interface`.
    pub fn new(interface: Interface) -> Self {
        Self {
            interface,
            state: FmiState::Instantiated,
            settings: M::Settings::default(),
            simulation: None,
            simulation_is_stale: true,
            time_s: 0.0,
            event_time_s: 0.0,
            start_time_s: 0.0,
            stop_time_s: None,
            input_derivatives: InputDerivatives::default(),
        }
    }
}

impl<M: Model> Instance<M> {
    /// A just-instantiated instance for `interface`.
    pub fn new(logger: Logger, interface: Interface, environment: Environment) -> Self {
        Self {
            magic: M::INSTANCE_MAGIC,
            logger,
            core: Core::new(interface),
            cache: M::Cache::default(),
            environment,
        }
    }

    /// The instance's current time, s.
    pub fn time(&self) -> f64 {
        self.core.time_s
    }

    /// Logs an informational message in `logCalls`.
    pub fn info(&self, message: &str) {
        self.logger
            .log(fmi2Status::fmi2OK, Category::Calls, message);
    }

    /// `fmi2Reset`: back to the just-instantiated state; logging settings are kept.
    pub fn reset(&mut self) -> CallResult {
        self.core = Core::new(self.core.interface);
        self.info("fmi2Reset: back to the instantiated state with the start values");
        Ok(fmi2Status::fmi2OK)
    }

    /// `fmi2SetupExperiment`.
    pub fn setup_experiment(&mut self, start_s: f64, stop_s: Option<f64>) -> CallResult {
        if !start_s.is_finite() {
            return Err(Failure::error(format!(
                "startTime = {start_s} refused: must be a finite number"
            )));
        }
        if let Some(stop) = stop_s {
            if !(stop.is_finite() && stop >= start_s) {
                return Err(Failure::error(format!(
                    "stopTime = {stop} refused: must be finite and at least startTime = {start_s}"
                )));
            }
        }
        self.core.start_time_s = start_s;
        self.core.stop_time_s = stop_s;
        self.core.time_s = start_s;
        self.core.event_time_s = start_s;
        Ok(fmi2Status::fmi2OK)
    }

    /// `fmi2EnterInitializationMode`.
    pub fn enter_initialization_mode(&mut self) -> CallResult {
        self.core.time_s = self.core.start_time_s;
        self.core.state = FmiState::InitializationMode;
        self.core.simulation_is_stale = true;
        Ok(fmi2Status::fmi2OK)
    }

    /// `fmi2ExitInitializationMode`: checks every value together, then starts the model in
    /// static equilibrium on the road under the wheel.
    pub fn exit_initialization_mode(&mut self) -> CallResult {
        self.core
            .settings
            .validate_all()
            .map_err(|e| Failure::error(format!("{e}; still in initialization mode")))?;
        let simulation = M::build(
            &self.core.settings,
            self.core.time_s,
            self.core.interface,
            &self.environment,
        )
        .map_err(|e| Failure::error(format!("{e}; still in initialization mode")))?;
        self.core.simulation = Some(simulation);
        self.core.simulation_is_stale = false;
        self.core.event_time_s = self.core.time_s;
        // Model Exchange begins with an event (FMI 2.0, section 3.2.3).
        self.core.state = match self.core.interface {
            Interface::ModelExchange => FmiState::EventMode,
            Interface::CoSimulation => FmiState::StepComplete,
        };
        let information = M::initialized(&self.core.settings, self.core.time_s);
        self.info(&format!("fmi2ExitInitializationMode: {information}"));
        Ok(fmi2Status::fmi2OK)
    }

    /// `fmi2Terminate`.
    pub fn terminate(&mut self) -> CallResult {
        self.core.state = FmiState::Terminated;
        Ok(fmi2Status::fmi2OK)
    }

    pub(super) fn variable(
        &self,
        value_reference: u32,
        value_type: ValueType,
    ) -> Result<&'static Variable, Failure> {
        if let Some(variable) = M::CONTRACT.find(value_reference, value_type) {
            return Ok(variable);
        }
        Err(Failure::error(
            match M::CONTRACT.variable(value_reference) {
                Some(other) => format!(
                    "value reference {value_reference} is {} of type {:?}, not {value_type:?}",
                    other.name, other.value_type
                ),
                None => format!(
                    "unknown value reference {value_reference} for a {value_type:?} variable"
                ),
            },
        ))
    }

    /// Whether `variable` may be set now (FMI 2.0: fixed parameters only before initialization
    /// ends; tunable parameters and inputs also between steps and at events; in
    /// continuous-time mode continuous inputs only).
    fn check_settable(&self, variable: &Variable) -> Result<(), Failure> {
        let refused = |why: &str| {
            Err(Failure::error(format!(
                "{} cannot be set {why}",
                variable.name
            )))
        };
        match variable.causality {
            Causality::Parameter | Causality::Input => {}
            Causality::CalculatedParameter => return refused("(it is a calculatedParameter)"),
            Causality::Output => return refused("(it is an output)"),
            _ => return refused("(it is not a parameter or an input)"),
        }
        let before_initialized = matches!(
            self.core.state,
            FmiState::Instantiated | FmiState::InitializationMode
        );
        let input = variable.causality == Causality::Input;
        if self.core.state == FmiState::ContinuousTimeMode {
            return if input && variable.variability == Variability::Continuous {
                Ok(())
            } else {
                refused("in continuous-time mode: only continuous inputs may change there; set it in event mode (fmi2EnterEventMode)")
            };
        }
        let between_steps = input || variable.variability == Variability::Tunable;
        if before_initialized || between_steps {
            Ok(())
        } else {
            refused(&format!(
                "in the {} state: it is a fixed parameter, set it before fmi2ExitInitializationMode",
                self.core.state.name()
            ))
        }
    }

    /// Accepts `candidate` as the new settings, keeping the simulation in step; parameters
    /// and inputs set before initialization ends change the initial outputs.
    fn commit(&mut self, candidate: M::Settings, parameters_changed: bool) {
        let old = std::mem::replace(&mut self.core.settings, candidate);
        let new = &self.core.settings;
        match self.core.state {
            FmiState::Instantiated | FmiState::InitializationMode => {
                if parameters_changed || M::changes_initial_state(&old, new) {
                    self.core.simulation_is_stale = true;
                }
            }
            _ => {
                if parameters_changed {
                    if let Some(simulation) = &mut self.core.simulation {
                        M::retune(simulation, &old, new);
                    }
                }
            }
        }
    }

    /// `fmi2SetReal`: all values are checked before any is taken.
    #[inline]
    pub fn set_real(&mut self, value_references: &[u32], values: &[f64]) -> CallResult {
        // The call a master makes every step: one valid input between steps.
        if let (
            [reference],
            [value],
            FmiState::StepComplete | FmiState::EventMode | FmiState::ContinuousTimeMode,
        ) = (value_references, values, self.core.state)
        {
            let input = M::CONTRACT
                .find(*reference, ValueType::Real)
                .filter(|variable| {
                    variable.causality == Causality::Input
                        && variable.variability == Variability::Continuous
                });
            if input.is_some_and(|input| M::Settings::check_input(input, *value).is_ok()) {
                self.core.settings.set_real(*reference, *value);
                return Ok(fmi2Status::fmi2OK);
            }
        }
        self.set_real_checked(value_references, values)
    }

    /// `fmi2SetReal` in general, with every rule checked and explained.
    #[inline(never)]
    fn set_real_checked(&mut self, value_references: &[u32], values: &[f64]) -> CallResult {
        let mut candidate = self.core.settings.clone();
        let mut parameters_changed = false;
        for (&value_reference, &value) in value_references.iter().zip(values) {
            let variable = self.variable(value_reference, ValueType::Real)?;
            self.check_settable(variable)?;
            if variable.causality == Causality::Input {
                // The inputs' own rules; checked here so that the common per-step call does
                // not re-check every parameter.
                M::Settings::check_input(variable, value)
                    .map_err(|e| Failure::error(format!("{e}; the previous value is kept")))?;
            } else {
                parameters_changed = true;
            }
            candidate.set_real(value_reference, value);
        }
        if parameters_changed {
            candidate
                .validate_values()
                .map_err(|e| Failure::error(format!("{e}; the previous value is kept")))?;
        }
        self.commit(candidate, parameters_changed);
        Ok(fmi2Status::fmi2OK)
    }

    /// `fmi2SetInteger`: all values are checked before any is taken.
    pub fn set_integer(&mut self, value_references: &[u32], values: &[i32]) -> CallResult {
        self.set_parameters(
            ValueType::Integer,
            value_references,
            values,
            |s, v, value| {
                s.set_integer(v.value_reference, value);
                Ok(())
            },
        )
    }

    /// `fmi2SetBoolean`: all values are checked before any is taken; each is `fmi2True` (1)
    /// or `fmi2False` (0).
    pub fn set_boolean(&mut self, value_references: &[u32], values: &[i32]) -> CallResult {
        self.set_parameters(ValueType::Boolean, value_references, values, |s, v, value| {
            let value = match value {
                0 => false,
                1 => true,
                other => {
                    return Err(Failure::error(format!(
                        "{} = {other} refused: an fmi2Boolean is fmi2True (1) or fmi2False (0); the previous value is kept",
                        v.name
                    )))
                }
            };
            s.set_boolean(v.value_reference, value);
            Ok(())
        })
    }

    /// `fmi2SetInteger`, `fmi2SetBoolean` and `fmi2SetString` (parameters alone in these types): each value
    /// checked as settable and `store`d into a candidate, then all validated together before
    /// any is taken.
    fn set_parameters<T: Clone>(
        &mut self,
        value_type: ValueType,
        value_references: &[u32],
        values: &[T],
        store: impl Fn(&mut M::Settings, &Variable, T) -> Result<(), Failure>,
    ) -> CallResult {
        let mut candidate = self.core.settings.clone();
        for (&value_reference, value) in value_references.iter().zip(values) {
            let variable = self.variable(value_reference, value_type)?;
            self.check_settable(variable)?;
            store(&mut candidate, variable, value.clone())?;
        }
        candidate
            .validate_values()
            .map_err(|e| Failure::error(format!("{e}; the previous value is kept")))?;
        self.commit(candidate, !value_references.is_empty());
        Ok(fmi2Status::fmi2OK)
    }

    /// `fmi2GetBoolean`.
    pub fn get_boolean(&mut self, value_references: &[u32], values: &mut [i32]) -> CallResult {
        self.get_settings(ValueType::Boolean, value_references, values, |s, vr| {
            s.boolean(vr).map(i32::from)
        })
    }

    /// `fmi2GetBoolean` and `fmi2GetString` (parameters alone in these types): each value as
    /// `read` gives it from the settings.
    fn get_settings<T>(
        &self,
        value_type: ValueType,
        value_references: &[u32],
        values: &mut [T],
        read: impl Fn(&M::Settings, u32) -> Option<T>,
    ) -> CallResult {
        for (&value_reference, value) in value_references.iter().zip(values.iter_mut()) {
            let variable = self.variable(value_reference, value_type)?;
            *value = read(&self.core.settings, value_reference)
                .ok_or_else(|| Failure::error(format!("{} has no value here", variable.name)))?;
        }
        Ok(fmi2Status::fmi2OK)
    }

    /// `fmi2GetString`: each value a pointer into the settings' own copy, valid until the
    /// value is next set (FMI 2.0: until the next call that changes it).
    pub fn get_string(
        &mut self,
        value_references: &[u32],
        values: &mut [*const std::ffi::c_char],
    ) -> CallResult {
        self.get_settings(ValueType::String, value_references, values, |s, vr| {
            s.string(vr).map(|text| text.as_ptr())
        })
    }

    /// `fmi2SetString`: all values are checked before any is taken (the importer's strings,
    /// read by the export, are copied).
    pub fn set_string(&mut self, value_references: &[u32], values: &[Text]) -> CallResult {
        self.set_parameters(
            ValueType::String,
            value_references,
            values,
            |s, v, value| {
                s.set_string(v.value_reference, value);
                Ok(())
            },
        )
    }

    /// The simulation whose outputs are current: in initialization mode it is rebuilt when a
    /// value changed since it was built.
    pub(super) fn current_simulation(&mut self) -> Result<(&M::Simulation, &M::Settings), Failure> {
        if self.core.state == FmiState::InitializationMode && self.core.simulation_is_stale {
            self.core.settings.validate_all().map_err(|e| {
                Failure::error(format!("the initial outputs cannot be computed: {e}"))
            })?;
            let simulation = M::build(
                &self.core.settings,
                self.core.time_s,
                self.core.interface,
                &self.environment,
            )
            .map_err(|e| Failure::error(format!("the initial outputs cannot be computed: {e}")))?;
            self.core.simulation = Some(simulation);
            self.core.simulation_is_stale = false;
        }
        let simulation = self
            .core
            .simulation
            .as_ref()
            .ok_or_else(|| Failure::error("no outputs before initialization mode"))?;
        Ok((simulation, &self.core.settings))
    }

    /// `fmi2GetReal`.
    #[inline]
    pub fn get_real(&mut self, value_references: &[u32], values: &mut [f64]) -> CallResult {
        // The call a master makes every step: state outputs after a step.
        if let (
            FmiState::StepComplete | FmiState::EventMode | FmiState::ContinuousTimeMode,
            Some(simulation),
        ) = (self.core.state, &self.core.simulation)
        {
            if M::state_outputs(simulation, &self.core.settings, value_references, values) {
                return Ok(fmi2Status::fmi2OK);
            }
        }
        self.get_real_checked(value_references, values)
    }

    /// `fmi2GetReal` in general.
    #[inline(never)]
    fn get_real_checked(&mut self, value_references: &[u32], values: &mut [f64]) -> CallResult {
        for (&value_reference, value) in value_references.iter().zip(values.iter_mut()) {
            let variable = self.variable(value_reference, ValueType::Real)?;
            if let Some(computed) = self.continuous_value(variable)? {
                *value = computed;
                continue;
            }
            let computed = match M::source(value_reference) {
                Source::Simulation => {
                    let (simulation, settings) = self.current_simulation()?;
                    M::simulated_real(simulation, settings, value_reference)
                }
                Source::Derived => {
                    M::derived_real(&mut self.cache, &self.core.settings, value_reference)
                }
                Source::Settings => self.core.settings.real(value_reference).ok_or_else(|| {
                    Failure::error(format!("{} has no value here", variable.name))
                })?,
            };
            // Refused, never reported; the array keeps what the importer gave for it.
            if !computed.is_finite() {
                return Err(self.not_finite(value_reference, computed));
            }
            *value = computed;
        }
        Ok(fmi2Status::fmi2OK)
    }

    /// Why a value that is not finite is refused rather than reported.
    #[cold]
    #[inline(never)]
    pub(super) fn not_finite(&self, value_reference: u32, value: f64) -> Failure {
        let name = M::CONTRACT
            .find(value_reference, ValueType::Real)
            .map_or("a Real", |v| v.name);
        Failure::error(format!(
            "{name} = {value} is not finite: the model's state has left the range of floating point (a restored state with extreme contents, or extreme inputs); reset the instance or restore a valid state"
        ))
    }

    /// `fmi2GetInteger`.
    pub fn get_integer(&mut self, value_references: &[u32], values: &mut [i32]) -> CallResult {
        for (&value_reference, value) in value_references.iter().zip(values.iter_mut()) {
            let variable = self.variable(value_reference, ValueType::Integer)?;
            *value = match M::source(value_reference) {
                Source::Simulation => {
                    M::simulated_integer(self.current_simulation()?.0, value_reference)
                }
                _ => self.core.settings.integer(value_reference).ok_or_else(|| {
                    Failure::error(format!("{} has no value here", variable.name))
                })?,
            };
        }
        Ok(fmi2Status::fmi2OK)
    }

    /// `fmi2DoStep`: one exact step with the inputs held.
    pub fn do_step(&mut self, communication_point_s: f64, step_s: f64) -> CallResult {
        // Masters accumulate their time in floating point: allow for that drift, refuse more.
        let tolerance = 1e-9 * (self.core.time_s.abs() + 1.0) + 1e-6 * step_s;
        let end_s = communication_point_s + step_s;
        let valid = step_s.is_finite()
            && step_s > 0.0
            && end_s.is_finite()
            && (communication_point_s - self.core.time_s)
                .abs()
                .le(&tolerance)
            && self
                .core
                .stop_time_s
                .is_none_or(|stop_s| end_s <= stop_s + tolerance);
        if !valid {
            return Err(self.refuse_step(communication_point_s, step_s, tolerance));
        }
        let simulation = self
            .core
            .simulation
            .as_mut()
            .ok_or_else(|| Failure::error("not initialized"))?;
        M::listen(simulation, self.logger.hears_the_model());
        let events = M::step(
            simulation,
            &self.core.settings,
            step_s,
            &self.core.input_derivatives,
        )
        .map_err(Failure::error)?;
        self.core.time_s = end_s;
        // Input derivatives hold for one step: without new ones the next step holds the inputs.
        self.core.input_derivatives = InputDerivatives::default();
        Ok(self.report(events))
    }

    /// The status of a step or an event that had `events`, its events and warnings logged:
    /// fmi2OK, the result being what the FMU promises or a warning logged, unless the model
    /// asks for fmi2Warning returns (QuarterCar's `returnWarnings`).
    #[inline]
    pub(super) fn report(&mut self, events: M::Events) -> fmi2Status {
        if let Some(simulation) = &mut self.core.simulation {
            if M::has_notices(simulation) {
                let notices = M::notices(simulation, &self.core.settings);
                self.log_notices(notices);
            }
        }
        if events == M::Events::default() || !M::returns_warnings(&self.core.settings) {
            fmi2Status::fmi2OK
        } else {
            fmi2Status::fmi2Warning
        }
    }

    /// Why `fmi2DoStep(communication_point_s, step_s)` is refused (out of line: the steps
    /// that go ahead stay small).
    #[cold]
    #[inline(never)]
    fn refuse_step(&self, communication_point_s: f64, step_s: f64, tolerance: f64) -> Failure {
        Failure::error(if !(step_s.is_finite() && step_s > 0.0) {
            format!(
                "communicationStepSize = {step_s} refused: must be a finite number greater than 0"
            )
        } else if !(communication_point_s - self.core.time_s)
            .abs()
            .le(&tolerance)
        {
            format!(
                "currentCommunicationPoint = {communication_point_s} s does not match the FMU's time {} s",
                self.core.time_s
            )
        } else if !(communication_point_s + step_s).is_finite() {
            format!(
                "a step of {step_s} s from {communication_point_s} s would end beyond the range of floating point"
            )
        } else {
            format!(
                "a step of {step_s} s from {communication_point_s} s would pass stopTime = {} s",
                self.core.stop_time_s.unwrap_or(f64::NAN)
            )
        })
    }

    /// Logs a call's events (`logEvents`) and warnings (`logStatusWarning`, with status
    /// fmi2Warning whatever the call returns).
    #[cold]
    #[inline(never)]
    fn log_notices(&self, notices: Vec<Notice>) {
        for notice in notices {
            let (status, category) = if notice.warning {
                (fmi2Status::fmi2Warning, Category::Warning)
            } else {
                (fmi2Status::fmi2OK, Category::Events)
            };
            self.logger.log(status, category, &notice.message);
        }
    }
}
