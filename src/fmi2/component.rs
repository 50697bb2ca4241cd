//! What the C ABI sees of an instance, whatever its model: [`Component`], an object-safe face
//! of [`Instance`] that the boundary hands to each export. The exports are written once; which
//! model answers is decided by the instance's mark (see `boundary.rs`).

use super::failure::CallResult;
use super::fmu_state;
use super::instance::Instance;
use super::logging::Logger;
use super::model::{Model, Text};
use super::state::{FmiState, Interface};
use super::types::{fmi2Boolean, fmi2Byte, fmi2EventInfo, fmi2FMUstate};

/// An instance of some model, as the exports call it.
pub trait Component {
    /// The instance's logger.
    fn logger(&mut self) -> &mut Logger;
    /// The instance's state in the FMI state machine.
    fn fmi_state(&self) -> FmiState;
    /// The interface the instance was instantiated for.
    fn interface(&self) -> Interface;
    /// `fmi2SetTime`.
    fn set_time(&mut self, time_s: f64) -> CallResult;
    /// `fmi2SetContinuousStates`.
    fn set_continuous_states(&mut self, x: &[f64]) -> CallResult;
    /// `fmi2GetContinuousStates`.
    fn get_continuous_states(&mut self, x: &mut [f64]) -> CallResult;
    /// `fmi2GetNominalsOfContinuousStates`.
    fn nominals(&mut self, nominals: &mut [f64]) -> CallResult;
    /// `fmi2GetDerivatives`.
    fn get_derivatives(&mut self, derivatives: &mut [f64]) -> CallResult;
    /// `fmi2GetEventIndicators`.
    fn get_event_indicators(&mut self, indicators: &mut [f64]) -> CallResult;
    /// `fmi2EnterEventMode`.
    fn enter_event_mode(&mut self) -> CallResult;
    /// `fmi2NewDiscreteStates`.
    fn new_discrete_states(&mut self, info: &mut fmi2EventInfo) -> CallResult;
    /// `fmi2EnterContinuousTimeMode`.
    fn enter_continuous_time_mode(&mut self) -> CallResult;
    /// `fmi2CompletedIntegratorStep`.
    fn completed_integrator_step(
        &mut self,
        enter_event_mode: &mut fmi2Boolean,
        terminate_simulation: &mut fmi2Boolean,
    ) -> CallResult;
    /// Puts the instance in the fatal state (a panic was caught).
    fn set_fatal(&mut self);
    /// Clears the instance's mark before it is freed.
    fn clear_mark(&mut self);
    /// The instance's current time, s.
    fn time(&self) -> f64;
    /// Logs an informational message in `logCalls`.
    fn info(&self, message: &str);
    /// `fmi2SetupExperiment`.
    fn setup_experiment(&mut self, start_s: f64, stop_s: Option<f64>) -> CallResult;
    /// `fmi2EnterInitializationMode`.
    fn enter_initialization_mode(&mut self) -> CallResult;
    /// `fmi2ExitInitializationMode`.
    fn exit_initialization_mode(&mut self) -> CallResult;
    /// `fmi2Terminate`.
    fn terminate(&mut self) -> CallResult;
    /// `fmi2Reset`.
    fn reset(&mut self) -> CallResult;
    /// `fmi2DoStep`.
    fn do_step(&mut self, communication_point_s: f64, step_s: f64) -> CallResult;
    /// `fmi2GetReal`.
    fn get_real(&mut self, value_references: &[u32], values: &mut [f64]) -> CallResult;
    /// `fmi2GetInteger`.
    fn get_integer(&mut self, value_references: &[u32], values: &mut [i32]) -> CallResult;
    /// `fmi2SetReal`.
    fn set_real(&mut self, value_references: &[u32], values: &[f64]) -> CallResult;
    /// `fmi2SetInteger`.
    fn set_integer(&mut self, value_references: &[u32], values: &[i32]) -> CallResult;
    /// `fmi2GetBoolean`.
    fn get_boolean(&mut self, value_references: &[u32], values: &mut [i32]) -> CallResult;
    /// `fmi2SetBoolean`.
    fn set_boolean(&mut self, value_references: &[u32], values: &[i32]) -> CallResult;
    /// `fmi2GetString`.
    fn get_string(
        &mut self,
        value_references: &[u32],
        values: &mut [*const std::ffi::c_char],
    ) -> CallResult;
    /// `fmi2SetString`.
    fn set_string(&mut self, value_references: &[u32], values: &[Text]) -> CallResult;
    /// `fmi2SetRealInputDerivatives`.
    fn set_input_derivatives(
        &mut self,
        value_references: &[u32],
        orders: &[i32],
        values: &[f64],
    ) -> CallResult;
    /// `fmi2GetRealOutputDerivatives`.
    fn output_derivatives(
        &mut self,
        value_references: &[u32],
        orders: &[i32],
        values: &mut [f64],
    ) -> CallResult;
    /// `fmi2GetDirectionalDerivative`.
    fn directional_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        sensitivity: &mut [f64],
    ) -> CallResult;
    /// `fmi2GetFMUstate`.
    ///
    /// # Safety
    /// `state` must point to an `fmi2FMUstate` (NULL or a previous state).
    unsafe fn get_fmu_state(&mut self, state: *mut fmi2FMUstate) -> CallResult;
    /// `fmi2SetFMUstate`.
    ///
    /// # Safety
    /// `state` must be NULL or point to at least 8 readable bytes.
    unsafe fn set_fmu_state(&mut self, state: fmi2FMUstate) -> CallResult;
    /// `fmi2FreeFMUstate`.
    ///
    /// # Safety
    /// `state` must point to an `fmi2FMUstate`.
    unsafe fn free_fmu_state(&mut self, state: *mut fmi2FMUstate) -> CallResult;
    /// `fmi2SerializedFMUstateSize`.
    ///
    /// # Safety
    /// `state` must be a saved state; `size` writable.
    unsafe fn serialized_size(&mut self, state: fmi2FMUstate, size: *mut usize) -> CallResult;
    /// `fmi2SerializeFMUstate`.
    ///
    /// # Safety
    /// `state` must be a saved state; `bytes` must hold `size` bytes.
    unsafe fn serialize(
        &mut self,
        state: fmi2FMUstate,
        bytes: *mut fmi2Byte,
        size: usize,
    ) -> CallResult;
    /// `fmi2DeSerializeFMUstate`.
    ///
    /// # Safety
    /// `bytes` must hold `size` bytes; `state` must point to an `fmi2FMUstate`.
    unsafe fn deserialize(
        &mut self,
        bytes: *const fmi2Byte,
        size: usize,
        state: *mut fmi2FMUstate,
    ) -> CallResult;
}

impl<M: Model> Component for Instance<M> {
    fn logger(&mut self) -> &mut Logger {
        &mut self.logger
    }
    fn fmi_state(&self) -> FmiState {
        self.core.state
    }
    fn interface(&self) -> Interface {
        self.core.interface
    }
    fn set_time(&mut self, time_s: f64) -> CallResult {
        Instance::set_time(self, time_s)
    }
    #[inline(always)]
    fn set_continuous_states(&mut self, x: &[f64]) -> CallResult {
        Instance::set_continuous_states(self, x)
    }
    fn get_continuous_states(&mut self, x: &mut [f64]) -> CallResult {
        Instance::get_continuous_states(self, x)
    }
    fn nominals(&mut self, nominals: &mut [f64]) -> CallResult {
        Instance::nominals(self, nominals)
    }
    #[inline(always)]
    fn get_derivatives(&mut self, derivatives: &mut [f64]) -> CallResult {
        Instance::get_derivatives(self, derivatives)
    }
    fn get_event_indicators(&mut self, indicators: &mut [f64]) -> CallResult {
        Instance::get_event_indicators(self, indicators)
    }
    fn enter_event_mode(&mut self) -> CallResult {
        Instance::enter_event_mode(self)
    }
    fn new_discrete_states(&mut self, info: &mut fmi2EventInfo) -> CallResult {
        Instance::new_discrete_states(self, info)
    }
    fn enter_continuous_time_mode(&mut self) -> CallResult {
        Instance::enter_continuous_time_mode(self)
    }
    fn completed_integrator_step(
        &mut self,
        enter_event_mode: &mut fmi2Boolean,
        terminate_simulation: &mut fmi2Boolean,
    ) -> CallResult {
        Instance::completed_integrator_step(self, enter_event_mode, terminate_simulation)
    }
    fn set_fatal(&mut self) {
        self.core.state = FmiState::Fatal;
    }
    fn clear_mark(&mut self) {
        self.magic = 0;
    }
    fn time(&self) -> f64 {
        Instance::time(self)
    }
    fn info(&self, message: &str) {
        Instance::info(self, message)
    }
    fn setup_experiment(&mut self, start_s: f64, stop_s: Option<f64>) -> CallResult {
        Instance::setup_experiment(self, start_s, stop_s)
    }
    fn enter_initialization_mode(&mut self) -> CallResult {
        Instance::enter_initialization_mode(self)
    }
    fn exit_initialization_mode(&mut self) -> CallResult {
        Instance::exit_initialization_mode(self)
    }
    fn terminate(&mut self) -> CallResult {
        Instance::terminate(self)
    }
    fn reset(&mut self) -> CallResult {
        Instance::reset(self)
    }
    // The per-step calls: inlined into their exports, as the fast paths are into them.
    #[inline(always)]
    fn do_step(&mut self, communication_point_s: f64, step_s: f64) -> CallResult {
        Instance::do_step(self, communication_point_s, step_s)
    }
    // The per-step calls: inlined into their exports, as the fast paths are into them.
    #[inline(always)]
    fn get_real(&mut self, value_references: &[u32], values: &mut [f64]) -> CallResult {
        Instance::get_real(self, value_references, values)
    }
    fn get_integer(&mut self, value_references: &[u32], values: &mut [i32]) -> CallResult {
        Instance::get_integer(self, value_references, values)
    }
    // The per-step calls: inlined into their exports, as the fast paths are into them.
    #[inline(always)]
    fn set_real(&mut self, value_references: &[u32], values: &[f64]) -> CallResult {
        Instance::set_real(self, value_references, values)
    }
    fn set_integer(&mut self, value_references: &[u32], values: &[i32]) -> CallResult {
        Instance::set_integer(self, value_references, values)
    }
    fn get_boolean(&mut self, value_references: &[u32], values: &mut [i32]) -> CallResult {
        Instance::get_boolean(self, value_references, values)
    }
    fn set_boolean(&mut self, value_references: &[u32], values: &[i32]) -> CallResult {
        Instance::set_boolean(self, value_references, values)
    }
    fn get_string(
        &mut self,
        value_references: &[u32],
        values: &mut [*const std::ffi::c_char],
    ) -> CallResult {
        Instance::get_string(self, value_references, values)
    }
    fn set_string(&mut self, value_references: &[u32], values: &[Text]) -> CallResult {
        Instance::set_string(self, value_references, values)
    }
    fn set_input_derivatives(
        &mut self,
        value_references: &[u32],
        orders: &[i32],
        values: &[f64],
    ) -> CallResult {
        Instance::set_input_derivatives(self, value_references, orders, values)
    }
    fn output_derivatives(
        &mut self,
        value_references: &[u32],
        orders: &[i32],
        values: &mut [f64],
    ) -> CallResult {
        Instance::output_derivatives(self, value_references, orders, values)
    }
    fn directional_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        sensitivity: &mut [f64],
    ) -> CallResult {
        Instance::directional_derivative(self, unknowns, knowns, seed, sensitivity)
    }
    unsafe fn get_fmu_state(&mut self, state: *mut fmi2FMUstate) -> CallResult {
        // SAFETY: forwarded contract.
        unsafe { fmu_state::get(self, state) }
    }
    unsafe fn set_fmu_state(&mut self, state: fmi2FMUstate) -> CallResult {
        // SAFETY: forwarded contract.
        unsafe { fmu_state::set(self, state) }
    }
    unsafe fn free_fmu_state(&mut self, state: *mut fmi2FMUstate) -> CallResult {
        // SAFETY: forwarded contract.
        unsafe { fmu_state::free::<M>(state) }
    }
    unsafe fn serialized_size(&mut self, state: fmi2FMUstate, size: *mut usize) -> CallResult {
        // SAFETY: forwarded contract.
        unsafe { fmu_state::serialized_size::<M>(state, size) }
    }
    unsafe fn serialize(
        &mut self,
        state: fmi2FMUstate,
        bytes: *mut fmi2Byte,
        size: usize,
    ) -> CallResult {
        // SAFETY: forwarded contract.
        unsafe { fmu_state::serialize::<M>(state, bytes, size) }
    }
    unsafe fn deserialize(
        &mut self,
        bytes: *const fmi2Byte,
        size: usize,
        state: *mut fmi2FMUstate,
    ) -> CallResult {
        // SAFETY: forwarded contract.
        unsafe {
            fmu_state::deserialize::<M>(bytes, size, state, self.core.interface, &self.environment)
        }
    }
}
