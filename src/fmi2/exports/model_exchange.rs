//! The ten functions of FMI 2.0 for Model Exchange. Each enters through `boundary.rs`, which
//! refuses them for a Co-Simulation instance.

use crate::fmi2::boundary::with_instance;
use crate::fmi2::component::Component;
use crate::fmi2::pointers::{input_slice, output_slice, output_value};
use crate::fmi2::state::Function;
use crate::fmi2::types::*;

/// `fmi2EnterEventMode`.
///
/// # Safety
/// `c` must be NULL or a pointer returned by `fmi2Instantiate`.
#[no_mangle]
pub unsafe extern "C" fn fmi2EnterEventMode(c: fmi2Component) -> fmi2Status {
    let body = |instance: &mut dyn Component| instance.enter_event_mode();
    // SAFETY: `c` is NULL or the instance fmi2Instantiate returned (see with_instance).
    unsafe { with_instance(c, Function::EnterEventMode, body) }
}

/// `fmi2NewDiscreteStates`: one iteration settles each event.
///
/// # Safety
/// `event_info` must be writable.
#[no_mangle]
pub unsafe extern "C" fn fmi2NewDiscreteStates(
    c: fmi2Component,
    event_info: *mut fmi2EventInfo,
) -> fmi2Status {
    let body = |instance: &mut dyn Component| {
        // SAFETY: the importer's writable event info.
        let info = unsafe { output_value(event_info, "fmi2eventInfo")? };
        instance.new_discrete_states(info)
    };
    // SAFETY: `c` is NULL or the instance fmi2Instantiate returned (see with_instance).
    unsafe { with_instance(c, Function::NewDiscreteStates, body) }
}

/// `fmi2EnterContinuousTimeMode`.
///
/// # Safety
/// `c` must be NULL or a pointer returned by `fmi2Instantiate`.
#[no_mangle]
pub unsafe extern "C" fn fmi2EnterContinuousTimeMode(c: fmi2Component) -> fmi2Status {
    let body = |instance: &mut dyn Component| instance.enter_continuous_time_mode();
    // SAFETY: `c` is NULL or the instance fmi2Instantiate returned (see with_instance).
    unsafe { with_instance(c, Function::EnterContinuousTimeMode, body) }
}

/// `fmi2CompletedIntegratorStep`: never asks for an event or to stop.
///
/// # Safety
/// `enter_event_mode` and `terminate_simulation` must be writable.
#[no_mangle]
pub unsafe extern "C" fn fmi2CompletedIntegratorStep(
    c: fmi2Component,
    _no_set_fmu_state_prior_to_current_point: fmi2Boolean,
    enter_event_mode: *mut fmi2Boolean,
    terminate_simulation: *mut fmi2Boolean,
) -> fmi2Status {
    let body = |instance: &mut dyn Component| {
        // SAFETY: the importer's writable flags.
        let (enter, terminate) = unsafe {
            (
                output_value(enter_event_mode, "enterEventMode")?,
                output_value(terminate_simulation, "terminateSimulation")?,
            )
        };
        instance.completed_integrator_step(enter, terminate)
    };
    // SAFETY: `c` is NULL or the instance fmi2Instantiate returned (see with_instance).
    unsafe { with_instance(c, Function::CompletedIntegratorStep, body) }
}

/// `fmi2SetTime`.
///
/// # Safety
/// `c` must be NULL or a pointer returned by `fmi2Instantiate`.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetTime(c: fmi2Component, time: fmi2Real) -> fmi2Status {
    let body = |instance: &mut dyn Component| instance.set_time(time);
    // SAFETY: `c` is NULL or the instance fmi2Instantiate returned (see with_instance).
    unsafe { with_instance(c, Function::SetTime, body) }
}

/// `fmi2SetContinuousStates`.
///
/// # Safety
/// `x` must hold `nx` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetContinuousStates(
    c: fmi2Component,
    x: *const fmi2Real,
    nx: usize,
) -> fmi2Status {
    let body = |instance: &mut dyn Component| {
        // SAFETY: the importer's array of nx elements.
        let x = unsafe { input_slice(x, nx, "x")? };
        instance.set_continuous_states(x)
    };
    // SAFETY: `c` is NULL or the instance fmi2Instantiate returned (see with_instance).
    unsafe { with_instance(c, Function::SetContinuousStates, body) }
}

/// `fmi2GetDerivatives`.
///
/// # Safety
/// `derivatives` must hold `nx` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetDerivatives(
    c: fmi2Component,
    derivatives: *mut fmi2Real,
    nx: usize,
) -> fmi2Status {
    let body = |instance: &mut dyn Component| {
        // SAFETY: the importer's array of nx elements.
        let derivatives = unsafe { output_slice(derivatives, nx, "derivatives")? };
        instance.get_derivatives(derivatives)
    };
    // SAFETY: `c` is NULL or the instance fmi2Instantiate returned (see with_instance).
    unsafe { with_instance(c, Function::GetDerivatives, body) }
}

/// `fmi2GetEventIndicators`.
///
/// # Safety
/// `event_indicators` must hold `ni` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetEventIndicators(
    c: fmi2Component,
    event_indicators: *mut fmi2Real,
    ni: usize,
) -> fmi2Status {
    let body = |instance: &mut dyn Component| {
        // SAFETY: the importer's array of ni elements.
        let indicators = unsafe { output_slice(event_indicators, ni, "eventIndicators")? };
        instance.get_event_indicators(indicators)
    };
    // SAFETY: `c` is NULL or the instance fmi2Instantiate returned (see with_instance).
    unsafe { with_instance(c, Function::GetEventIndicators, body) }
}

/// `fmi2GetContinuousStates`.
///
/// # Safety
/// `x` must hold `nx` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetContinuousStates(
    c: fmi2Component,
    x: *mut fmi2Real,
    nx: usize,
) -> fmi2Status {
    let body = |instance: &mut dyn Component| {
        // SAFETY: the importer's array of nx elements.
        let x = unsafe { output_slice(x, nx, "x")? };
        instance.get_continuous_states(x)
    };
    // SAFETY: `c` is NULL or the instance fmi2Instantiate returned (see with_instance).
    unsafe { with_instance(c, Function::GetContinuousStates, body) }
}

/// `fmi2GetNominalsOfContinuousStates`.
///
/// # Safety
/// `x_nominal` must hold `nx` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetNominalsOfContinuousStates(
    c: fmi2Component,
    x_nominal: *mut fmi2Real,
    nx: usize,
) -> fmi2Status {
    let body = |instance: &mut dyn Component| {
        // SAFETY: the importer's array of nx elements.
        let nominals = unsafe { output_slice(x_nominal, nx, "x_nominal")? };
        instance.nominals(nominals)
    };
    // SAFETY: `c` is NULL or the instance fmi2Instantiate returned (see with_instance).
    unsafe { with_instance(c, Function::GetNominalsOfContinuousStates, body) }
}
