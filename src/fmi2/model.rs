//! What the FMI layer needs of a model. The instance, its state machine, the saved-state format,
//! the refusal rules and the C ABI are written once, generic over [`Model`]; each model binds its
//! physics to them in its own module (`quarter_car/`, `vehicle_body.rs`).

use super::instance::Failure;
use crate::contract::{Contract, Start, Variable};
use crate::model::ParameterError;
use std::fmt::Debug;

/// The most inputs a model may interpolate (`fmi2SetRealInputDerivatives`).
pub const MAX_INTERPOLATED_INPUTS: usize = 4;

/// First and second time derivatives of each interpolated input for the next step, in the order
/// of [`Model::INTERPOLATED_INPUTS`] (unused slots stay 0).
pub type InputDerivatives = [[f64; 2]; MAX_INTERPOLATED_INPUTS];

/// Where the value of a Real or Integer comes from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Source {
    /// The simulation's state or statistics (an output of quantity "state" or "sampled").
    Simulation,
    /// The parameters and inputs alone, through the model's cache (quantity "analytic").
    Derived,
    /// A parameter, an input or a calculated parameter.
    Settings,
}

/// The values an importer sets, with the rules of each.
pub trait ModelSettings: Copy + PartialEq + Debug + Default {
    /// The settable or calculated Real `value_reference`, if it is one.
    fn real(&self, value_reference: u32) -> Option<f64>;
    /// The settable Integer `value_reference`, if it is one.
    fn integer(&self, value_reference: u32) -> Option<i32>;
    /// Stores a Real without checking it; false if it is not a settable Real.
    fn set_real(&mut self, value_reference: u32, value: f64) -> bool;
    /// Stores an Integer without checking it; false if it is not a settable Integer.
    fn set_integer(&mut self, value_reference: u32, value: i32) -> bool;
    /// Every value in its own domain (what a single `fmi2Set*` may refuse).
    fn validate_values(&self) -> Result<(), ParameterError>;
    /// Everything, including the checks across values (done at fmi2ExitInitializationMode).
    fn validate_all(&self) -> Result<(), ParameterError> {
        self.validate_values()
    }
    /// The rule of one input (a Real).
    fn check_input(input: &Variable, value: f64) -> Result<(), ParameterError>;
}

/// `settings` with every start value of `contract` stored.
pub fn with_start_values<S: ModelSettings>(mut settings: S, contract: &Contract) -> S {
    for variable in contract.variables {
        match variable.start {
            Some(Start::Real(value)) => {
                settings.set_real(variable.value_reference, value);
            }
            Some(Start::Integer(value)) => {
                settings.set_integer(variable.value_reference, value);
            }
            _ => {}
        }
    }
    settings
}

/// A model served by the FMI layer.
pub trait Model: 'static {
    /// The generated variable contract.
    const CONTRACT: &'static Contract;
    /// Marks a live instance of this model (the first field of its instance).
    const INSTANCE_MAGIC: u64;
    /// Marks a live saved state of this model.
    const STATE_MAGIC: u64;
    /// The first bytes of a serialized state.
    const SERIAL_MAGIC: &'static [u8; 8];
    /// The version of the serialized layout; bumped whenever the payload changes.
    const SERIAL_FORMAT_VERSION: u32;
    /// The inputs that take derivatives.
    const INTERPOLATED_INPUTS: &'static [u32];

    /// The parameters and inputs.
    type Settings: ModelSettings;
    /// The model in motion.
    type Simulation: Clone + Debug;
    /// Values computed from the settings alone, kept until they change.
    type Cache: Default + Clone + Debug;
    /// What a step reports beyond success (first occurrences worth a warning).
    type Events: Copy + Default + PartialEq + Debug;

    /// The simulation `settings` describe (validated with `validate_all`), from `start_s`.
    fn build(settings: &Self::Settings, start_s: f64) -> Self::Simulation;
    /// Whether a change from `old` to `new` before initialization ends changes the initial
    /// state (parameters always do; inputs only if the model starts from them).
    fn changes_initial_state(old: &Self::Settings, new: &Self::Settings) -> bool;
    /// Tunable parameters changed between steps: the simulation takes them on.
    fn retune(simulation: &mut Self::Simulation, old: &Self::Settings, new: &Self::Settings);
    /// What fmi2ExitInitializationMode logs: the information, and a warning if any.
    fn initialized(settings: &Self::Settings, time_s: f64) -> (String, Option<&'static str>);

    /// One exact step of `step_s` with the inputs as set and `derivatives` for them.
    fn step(
        simulation: &mut Self::Simulation,
        settings: &Self::Settings,
        step_s: f64,
        derivatives: &InputDerivatives,
    ) -> Self::Events;
    /// The warnings `events` call for.
    fn warnings(events: Self::Events, settings: &Self::Settings) -> Vec<String>;

    /// Where the value of `value_reference` comes from.
    fn source(value_reference: u32) -> Source;
    /// The "state" outputs among `value_references` into `values`, all at once (the call a
    /// master makes every step); false if one is not a state output or not finite.
    fn state_outputs(
        simulation: &Self::Simulation,
        settings: &Self::Settings,
        value_references: &[u32],
        values: &mut [f64],
    ) -> bool;
    /// A Real of [`Source::Simulation`].
    fn simulated_real(
        simulation: &Self::Simulation,
        settings: &Self::Settings,
        value_reference: u32,
    ) -> f64;
    /// An Integer of [`Source::Simulation`].
    fn simulated_integer(simulation: &Self::Simulation, value_reference: u32) -> i32;
    /// A Real of [`Source::Derived`].
    fn derived_real(
        cache: &mut Self::Cache,
        settings: &Self::Settings,
        value_reference: u32,
    ) -> f64;

    /// Why `value_reference`, an input not among [`Self::INTERPOLATED_INPUTS`], takes no
    /// derivative, if there is more to say than that.
    fn why_not_interpolated(_value_reference: u32) -> Option<&'static str> {
        None
    }
    /// The exact right-sided time derivatives of order 1 and 2 of the outputs
    /// `value_references` (checked to be outputs, orders 1 or 2).
    fn output_derivatives(
        simulation: &Self::Simulation,
        settings: &Self::Settings,
        derivatives: &InputDerivatives,
        value_references: &[u32],
        orders: &[i32],
        values: &mut [f64],
    );
    /// `dv_unknown = J dv_known`: the exact partial derivatives of the `unknowns` (checked to
    /// be outputs, or calculated parameters in initialization mode) with respect to the
    /// inputs `knowns` (checked to be inputs), times `seed`.
    fn directional_derivative(
        settings: &Self::Settings,
        initializing: bool,
        knowns: &[u32],
        seed: &[f64],
        unknowns: &[u32],
        sensitivity: &mut [f64],
    ) -> Result<(), Failure>;

    /// Writes the simulation's state (what follows from the settings is not written).
    fn encode(simulation: &Self::Simulation, w: &mut crate::model::codec::Writer);
    /// Reads what [`Self::encode`] wrote into `simulation`, built from the saved settings.
    fn decode(
        simulation: &mut Self::Simulation,
        r: &mut crate::model::codec::Reader,
    ) -> Result<(), String>;
}
