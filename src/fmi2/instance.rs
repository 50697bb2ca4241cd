//! One FMU instance: its state machine, settings and simulation. Everything here is safe
//! Rust; the C ABI in `exports.rs` reaches it only through `boundary.rs`.

use super::logging::{Category, Logger};
use super::settings::{check_input, Settings};
use super::state::FmiState;
use super::types::fmi2Status;
use crate::contract::{self, vr, Causality, Quantity, ValueType, Variability, Variable};
use crate::model::covariance::{analytic_rms, StationaryRms as AnalyticRms};
use crate::model::{Events, Inputs, RoadParameters, Simulation, SuspensionParameters};

/// The analytic stationary RMS, with the inputs it was computed for.
type AnalyticCache = Option<((SuspensionParameters, RoadParameters, u64), AnalyticRms)>;

/// A refused or failed call: the status to return and the message to log.
#[derive(Debug, Clone, PartialEq)]
pub struct Failure {
    /// `fmi2Error`, `fmi2Discard` or `fmi2Fatal`.
    pub status: fmi2Status,
    /// What went wrong, naming the variable and the value where there is one.
    pub message: String,
}

impl Failure {
    /// An `fmi2Error`.
    pub fn error(message: impl Into<String>) -> Self {
        Self {
            status: fmi2Status::fmi2Error,
            message: message.into(),
        }
    }

    /// An `fmi2Discard`.
    pub fn discard(message: impl Into<String>) -> Self {
        Self {
            status: fmi2Status::fmi2Discard,
            message: message.into(),
        }
    }
}

/// What an instance call returns.
pub type CallResult = Result<fmi2Status, Failure>;

/// The inputs that take derivatives (`fmi2SetRealInputDerivatives`), in the order of
/// [`Instance::input_derivatives`].
pub(super) const INTERPOLATED_INPUTS: [u32; 4] = [
    vr::ZG,
    vr::ROAD_VELOCITY,
    vr::STRUT_TOP_VELOCITY,
    vr::ACTUATOR_FORCE,
];

/// First and second time derivatives of each of [`INTERPOLATED_INPUTS`] for the next step.
pub(super) type InputDerivatives = [[f64; 2]; INTERPOLATED_INPUTS.len()];

/// Marks a live instance, so that a stray pointer is refused rather than used.
pub const MAGIC: u64 = 0x5143_4152_464d_5532;

/// One instance of QuarterCar. `repr(C)` keeps the mark first, where a check of a stray
/// pointer reads it.
#[derive(Debug)]
#[repr(C)]
pub struct Instance {
    pub(crate) magic: u64,
    pub(crate) logger: Logger,
    pub(crate) state: FmiState,
    pub(super) settings: Settings,
    /// Built at fmi2ExitInitializationMode; in initialization mode built on demand to answer
    /// fmi2Get* and rebuilt when a value changes.
    pub(super) simulation: Option<Simulation>,
    pub(super) simulation_is_stale: bool,
    /// Computed when first read after a parameter or the speed changed.
    analytic: AnalyticCache,
    pub(super) time_s: f64,
    pub(super) start_time_s: f64,
    pub(super) stop_time_s: Option<f64>,
    /// The inputs' derivatives for the next step (fmi2SetRealInputDerivatives); cleared by
    /// each step.
    pub(super) input_derivatives: InputDerivatives,
}

impl Instance {
    /// A just-instantiated instance.
    pub fn new(logger: Logger) -> Self {
        Self {
            magic: MAGIC,
            logger,
            state: FmiState::Instantiated,
            settings: Settings::default(),
            simulation: None,
            simulation_is_stale: true,
            analytic: None,
            time_s: 0.0,
            start_time_s: 0.0,
            stop_time_s: None,
            input_derivatives: [[0.0; 2]; INTERPOLATED_INPUTS.len()],
        }
    }

    /// The instance's current time, s.
    pub fn time(&self) -> f64 {
        self.time_s
    }

    /// Logs an informational message in `logCalls`.
    pub fn info(&self, message: &str) {
        self.logger
            .log(fmi2Status::fmi2OK, Category::Calls, message);
    }

    /// `fmi2Reset`: back to the just-instantiated state; logging settings are kept.
    pub fn reset(&mut self) -> CallResult {
        self.state = FmiState::Instantiated;
        self.settings = Settings::default();
        self.simulation = None;
        self.simulation_is_stale = true;
        self.time_s = 0.0;
        self.start_time_s = 0.0;
        self.stop_time_s = None;
        self.input_derivatives = [[0.0; 2]; INTERPOLATED_INPUTS.len()];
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
        self.start_time_s = start_s;
        self.stop_time_s = stop_s;
        self.time_s = start_s;
        Ok(fmi2Status::fmi2OK)
    }

    /// `fmi2EnterInitializationMode`.
    pub fn enter_initialization_mode(&mut self) -> CallResult {
        self.time_s = self.start_time_s;
        self.state = FmiState::InitializationMode;
        self.simulation_is_stale = true;
        Ok(fmi2Status::fmi2OK)
    }

    /// `fmi2ExitInitializationMode`: checks every value together, then starts the model in
    /// static equilibrium on the road under the wheel.
    pub fn exit_initialization_mode(&mut self) -> CallResult {
        self.settings
            .validate_all()
            .map_err(|e| Failure::error(format!("{e}; still in initialization mode")))?;
        self.simulation = Some(self.settings.build_simulation(self.time_s));
        self.simulation_is_stale = false;
        self.state = FmiState::StepComplete;
        self.info(&format!(
            "fmi2ExitInitializationMode: initialized at t = {} s on the {} road",
            self.time_s,
            match self.settings.road_source {
                1 => "external (zg)",
                3 => "external (road.velocity)",
                _ => "generated",
            }
        ));
        if self.settings.coupling().external_body {
            self.logger.log(
                fmi2Status::fmi2Warning,
                Category::Warning,
                "fmi2ExitInitializationMode: body.source = 2: the body is another FMU's, so bodyAcceleration, comfort.*, stats.bodyAcceleration.* and analytic.* read 0 here; the body FMU knows them",
            );
        }
        Ok(fmi2Status::fmi2OK)
    }

    /// `fmi2Terminate`.
    pub fn terminate(&mut self) -> CallResult {
        self.state = FmiState::Terminated;
        Ok(fmi2Status::fmi2OK)
    }

    pub(super) fn variable(
        &self,
        value_reference: u32,
        value_type: ValueType,
    ) -> Result<&'static Variable, Failure> {
        if let Some(variable) = contract::find(value_reference, value_type) {
            return Ok(variable);
        }
        Err(Failure::error(
            match contract::VARIABLES
                .iter()
                .find(|v| v.value_reference == value_reference)
            {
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

    /// Whether `variable` may be set now (FMI 2.0 CS: fixed parameters only before
    /// initialization ends; tunable parameters and inputs also between steps).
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
            self.state,
            FmiState::Instantiated | FmiState::InitializationMode
        );
        let between_steps =
            variable.causality == Causality::Input || variable.variability == Variability::Tunable;
        if before_initialized || between_steps {
            Ok(())
        } else {
            refused(&format!(
                "in the {} state: it is a fixed parameter, set it before fmi2ExitInitializationMode",
                self.state.name()
            ))
        }
    }

    /// Accepts `candidate` as the new settings, keeping the simulation in step; parameters
    /// and inputs set before initialization ends change the initial outputs.
    fn commit(&mut self, candidate: Settings, parameters_changed: bool) {
        let suspension_changed = candidate.suspension != self.settings.suspension;
        let zg_changed = candidate.zg_m != self.settings.zg_m;
        self.settings = candidate;
        match self.state {
            FmiState::Instantiated | FmiState::InitializationMode => {
                if parameters_changed || zg_changed {
                    self.simulation_is_stale = true;
                }
            }
            _ => {
                if suspension_changed {
                    if let Some(simulation) = &mut self.simulation {
                        simulation.set_suspension(candidate.suspension);
                    }
                }
            }
        }
    }

    /// `fmi2SetReal`: all values are checked before any is taken.
    #[inline]
    pub fn set_real(&mut self, value_references: &[u32], values: &[f64]) -> CallResult {
        // The call a master makes every step: one valid input between steps.
        if let ([reference], [value], FmiState::StepComplete) =
            (value_references, values, self.state)
        {
            let input = contract::find(*reference, ValueType::Real)
                .filter(|variable| variable.causality == Causality::Input);
            if input.is_some_and(|input| check_input(input, *value).is_ok()) {
                self.settings.set_real(*reference, *value);
                return Ok(fmi2Status::fmi2OK);
            }
        }
        self.set_real_checked(value_references, values)
    }

    /// `fmi2SetReal` in general, with every rule checked and explained.
    #[inline(never)]
    fn set_real_checked(&mut self, value_references: &[u32], values: &[f64]) -> CallResult {
        let mut candidate = self.settings;
        let mut parameters_changed = false;
        for (&value_reference, &value) in value_references.iter().zip(values) {
            let variable = self.variable(value_reference, ValueType::Real)?;
            self.check_settable(variable)?;
            if variable.causality == Causality::Input {
                // The inputs' own rules; checked here so that the common per-step call does
                // not re-check every parameter.
                check_input(variable, value)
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
        let mut candidate = self.settings;
        for (&value_reference, &value) in value_references.iter().zip(values) {
            let variable = self.variable(value_reference, ValueType::Integer)?;
            self.check_settable(variable)?;
            candidate.set_integer(value_reference, value);
        }
        candidate
            .validate_values()
            .map_err(|e| Failure::error(format!("{e}; the previous value is kept")))?;
        self.commit(candidate, !value_references.is_empty());
        Ok(fmi2Status::fmi2OK)
    }

    /// `fmi2SetBoolean` / `fmi2SetString`: the contract has no such variables.
    pub fn set_none(&mut self, value_type: ValueType, value_references: &[u32]) -> CallResult {
        match value_references.first() {
            None => Ok(fmi2Status::fmi2OK),
            Some(&value_reference) => self
                .variable(value_reference, value_type)
                .map(|_| fmi2Status::fmi2OK),
        }
    }

    /// The simulation whose outputs are current: in initialization mode it is rebuilt when a
    /// value changed since it was built.
    pub(super) fn current_simulation(&mut self) -> Result<&Simulation, Failure> {
        if self.state == FmiState::InitializationMode && self.simulation_is_stale {
            self.settings.validate_all().map_err(|e| {
                Failure::error(format!("the initial outputs cannot be computed: {e}"))
            })?;
            self.simulation = Some(self.settings.build_simulation(self.time_s));
            self.simulation_is_stale = false;
        }
        self.simulation
            .as_ref()
            .ok_or_else(|| Failure::error("no outputs before initialization mode"))
    }

    /// The analytic stationary RMS for the current parameters and speed (cached).
    fn analytic(&mut self) -> AnalyticRms {
        // With an external body the sprung mass is another FMU's: no stationary body response
        // here, the values of speed 0 (all 0).
        let speed = if self.settings.coupling().external_body {
            0.0
        } else {
            self.settings.speed_m_per_s
        };
        let key = (
            self.settings.suspension,
            self.settings.road(),
            speed.to_bits(),
        );
        match &self.analytic {
            Some((cached, rms)) if *cached == key => *rms,
            _ => {
                let rms = analytic_rms(&key.0, &key.1, speed);
                self.analytic = Some((key, rms));
                rms
            }
        }
    }

    /// `fmi2GetReal`.
    #[inline]
    pub fn get_real(&mut self, value_references: &[u32], values: &mut [f64]) -> CallResult {
        // The call a master makes every step: state outputs after a step.
        if let (FmiState::StepComplete, Some(simulation)) = (self.state, &self.simulation) {
            let view = simulation.view(&self.settings.inputs());
            let mut all = true;
            for (&value_reference, value) in value_references.iter().zip(values.iter_mut()) {
                match contract::quantity(value_reference) {
                    Some(Quantity::State(signal)) => {
                        *value = signal.of(&view);
                        // A value that is not finite is refused, by the general path.
                        all &= value.is_finite();
                    }
                    _ => {
                        all = false;
                        break;
                    }
                }
            }
            if all {
                return Ok(fmi2Status::fmi2OK);
            }
        }
        self.get_real_checked(value_references, values)
    }

    /// `fmi2GetReal` in general.
    #[inline(never)]
    fn get_real_checked(&mut self, value_references: &[u32], values: &mut [f64]) -> CallResult {
        for (&value_reference, value) in value_references.iter().zip(values.iter_mut()) {
            *value = match contract::quantity(value_reference) {
                Some(Quantity::State(signal)) => {
                    let inputs = self.settings.inputs();
                    signal.of(&self.current_simulation()?.view(&inputs))
                }
                Some(Quantity::SampledReal(sampled)) => {
                    sampled.of(self.current_simulation()?.statistics())
                }
                Some(Quantity::Analytic(analytic)) => analytic.of(&self.analytic()),
                Some(Quantity::SampledInteger(_)) | None => {
                    let variable = self.variable(value_reference, ValueType::Real)?;
                    self.settings.real(value_reference).ok_or_else(|| {
                        Failure::error(format!("{} has no value here", variable.name))
                    })?
                }
            };
        }
        match value_references
            .iter()
            .zip(values.iter())
            .find(|(_, value)| !value.is_finite())
        {
            Some((&value_reference, &value)) => Err(self.not_finite(value_reference, value)),
            None => Ok(fmi2Status::fmi2OK),
        }
    }

    /// Why a value that is not finite is refused rather than reported.
    #[cold]
    #[inline(never)]
    fn not_finite(&self, value_reference: u32, value: f64) -> Failure {
        let name = contract::find(value_reference, ValueType::Real).map_or("a Real", |v| v.name);
        Failure::error(format!(
            "{name} = {value} is not finite: the model's state has left the range of floating point (a restored state with extreme contents, or extreme inputs); reset the instance or restore a valid state"
        ))
    }

    /// `fmi2GetInteger`.
    pub fn get_integer(&mut self, value_references: &[u32], values: &mut [i32]) -> CallResult {
        for (&value_reference, value) in value_references.iter().zip(values.iter_mut()) {
            *value = match contract::quantity(value_reference) {
                Some(Quantity::SampledInteger(sampled)) => {
                    sampled.of(self.current_simulation()?.statistics())
                }
                _ => {
                    let variable = self.variable(value_reference, ValueType::Integer)?;
                    self.settings.integer(value_reference).ok_or_else(|| {
                        Failure::error(format!("{} has no value here", variable.name))
                    })?
                }
            };
        }
        Ok(fmi2Status::fmi2OK)
    }

    /// The inputs over the next step: as set, with the derivatives set for them.
    pub(super) fn step_inputs(&self) -> Inputs {
        let mut inputs = self.settings.inputs();
        let ramps = [
            &mut inputs.zg_m,
            &mut inputs.road_velocity_m_per_s,
            &mut inputs.top_velocity_m_per_s,
            &mut inputs.actuator_force_n,
        ];
        for (ramp, [rate, acceleration]) in ramps.into_iter().zip(self.input_derivatives) {
            ramp.rate = rate;
            ramp.acceleration = acceleration;
        }
        inputs
    }

    /// `fmi2DoStep`: one exact step with the inputs held.
    pub fn do_step(&mut self, communication_point_s: f64, step_s: f64) -> CallResult {
        // Masters accumulate their time in floating point: allow for that drift, refuse more.
        let tolerance = 1e-9 * (self.time_s.abs() + 1.0) + 1e-6 * step_s;
        let end_s = communication_point_s + step_s;
        let valid = step_s.is_finite()
            && step_s > 0.0
            && (communication_point_s - self.time_s).abs().le(&tolerance)
            && self
                .stop_time_s
                .is_none_or(|stop_s| end_s <= stop_s + tolerance);
        if !valid {
            return Err(self.refuse_step(communication_point_s, step_s, tolerance));
        }
        let input = self.step_inputs();
        let simulation = self
            .simulation
            .as_mut()
            .ok_or_else(|| Failure::error("not initialized"))?;
        let events = simulation.step(step_s, self.settings.speed_m_per_s, input);
        if events != Events::default() {
            self.warn_about(events);
        }
        self.time_s = end_s;
        // Input derivatives hold for one step: without new ones the next step holds zg.
        self.input_derivatives = [[0.0; 2]; INTERPOLATED_INPUTS.len()];
        Ok(if events == Events::default() {
            fmi2Status::fmi2OK
        } else {
            fmi2Status::fmi2Warning
        })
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
        } else if !(communication_point_s - self.time_s).abs().le(&tolerance) {
            format!(
                "currentCommunicationPoint = {communication_point_s} s does not match the FMU's time {} s",
                self.time_s
            )
        } else {
            format!(
                "a step of {step_s} s from {communication_point_s} s would pass stopTime = {} s",
                self.stop_time_s.unwrap_or(f64::NAN)
            )
        })
    }

    /// Logs the first lift-off and the first limit hit.
    #[cold]
    fn warn_about(&self, events: Events) {
        let settings = &self.settings;
        let status = fmi2Status::fmi2Warning;
        if let Some(at) = events.first_lift_off_s {
            self.logger.log(status, Category::Warning, &format!(
                "at t = {at} s the tire left the road for the first time: tireDynamicLoad exceeded tire.staticLoad = {} N, so the contact force would be negative and the linear model (paper assumption 3) no longer holds; tire.liftOffCount counts such episodes",
                settings.suspension.static_tire_load_n()
            ));
        }
        if let Some(at) = events.first_limit_hit_s {
            self.logger.log(status, Category::Warning, &format!(
                "at t = {at} s |suspensionDeflection| exceeded suspension.travelLimit = {} m for the first time; suspension.limitHits counts such episodes",
                settings.travel_limit_m
            ));
        }
    }
}
