//! The 34 `fmi2*` functions of the FMI 2.0 common and Co-Simulation interfaces. Each one
//! enters through `boundary.rs`; none lets a panic out.

use super::boundary::{
    input_slice, live_instance, live_saved_state, output_slice, output_value, with_instance,
};
use super::capabilities::SavedState;
use super::instance::{Failure, Instance};
use super::logging::{log_to, sanitize, Category, Logger};
use super::state::Function;
use super::types::*;
use crate::contract::{self, ValueType};
use std::ffi::CStr;
use std::os::raw::c_char;
use std::panic::{catch_unwind, AssertUnwindSafe};

/// A C string argument as UTF-8, refusing NULL.
///
/// # Safety
/// A non-NULL `text` must be NUL-terminated.
unsafe fn string_argument(text: fmi2String, what: &str) -> Result<String, String> {
    if text.is_null() {
        return Err(format!("{what} is a NULL pointer"));
    }
    // SAFETY: non-NULL and, by the caller's contract, NUL-terminated.
    Ok(unsafe { CStr::from_ptr(text) }
        .to_string_lossy()
        .into_owned())
}

/// `fmi2GetTypesPlatform`.
#[no_mangle]
pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

/// `fmi2GetVersion`.
#[no_mangle]
pub extern "C" fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}

/// `fmi2Instantiate`: NULL (with a logged reason) for a wrong GUID, a wrong `fmuType`, or
/// missing arguments.
///
/// # Safety
/// Pointer arguments must be NULL or valid as FMI 2.0 describes them.
#[no_mangle]
pub unsafe extern "C" fn fmi2Instantiate(
    instance_name: fmi2String,
    fmu_type: fmi2Type,
    fmu_guid: fmi2String,
    // The model reads no resources.
    _fmu_resource_location: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    let outcome = catch_unwind(AssertUnwindSafe(|| {
        if functions.is_null() || !functions.is_aligned() {
            return std::ptr::null_mut();
        }
        // SAFETY: non-NULL, aligned, and by the standard a valid callback struct; copied.
        let functions = unsafe { *functions };
        let early_error = |name: &str, message: &str| {
            log_to(
                functions.logger,
                functions.component_environment,
                &sanitize(name),
                fmi2Status::fmi2Error,
                Category::Error,
                message,
            );
            std::ptr::null_mut()
        };
        // SAFETY: by the standard these are NUL-terminated strings or NULL.
        let name = match unsafe { string_argument(instance_name, "instanceName") } {
            Ok(name) => name,
            Err(e) => return early_error("", &format!("fmi2Instantiate: {e}")),
        };
        if fmu_type != FMI2_CO_SIMULATION {
            return early_error(
                &name,
                &format!(
                    "fmi2Instantiate: fmuType = {fmu_type} refused: QuarterCar is a Co-Simulation FMU only (fmi2CoSimulation = 1)"
                ),
            );
        }
        // SAFETY: as above.
        match unsafe { string_argument(fmu_guid, "fmuGUID") } {
            Ok(guid) if guid == contract::GUID => {}
            Ok(guid) => {
                return early_error(
                    &name,
                    &format!(
                        "fmi2Instantiate: fmuGUID {guid} does not match this binary's {}: the modelDescription.xml is from another build",
                        contract::GUID
                    ),
                )
            }
            Err(e) => return early_error(&name, &format!("fmi2Instantiate: {e}")),
        }
        let logger = Logger::new(
            functions.logger,
            functions.component_environment,
            &name,
            logging_on != FMI2_FALSE,
        );
        let instance = Box::new(Instance::new(logger));
        instance.info(&format!(
            "fmi2Instantiate: instance {name} of QuarterCar {} created",
            contract::GUID
        ));
        Box::into_raw(instance) as fmi2Component
    }));
    outcome.unwrap_or(std::ptr::null_mut())
}

/// `fmi2FreeInstance`: a NULL or unknown pointer is ignored.
///
/// # Safety
/// `c` must be NULL or a pointer returned by `fmi2Instantiate`.
#[no_mangle]
pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
    let _ = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: `c` came from fmi2Instantiate (or is refused by the mark check).
        if let Some(pointer) = unsafe { live_instance(c) } {
            // SAFETY: live; clear the mark so a second free or a later call is refused, then
            // reclaim the box made by fmi2Instantiate.
            unsafe {
                (*pointer).magic = 0;
                drop(Box::from_raw(pointer));
            }
        }
    }));
}

/// `fmi2SetDebugLogging`.
///
/// # Safety
/// `categories` must hold `n_categories` NUL-terminated strings.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: fmi2Component,
    logging_on: fmi2Boolean,
    n_categories: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    with_instance(c, Function::SetDebugLogging, |instance| {
        // SAFETY: the importer's array of n_categories strings.
        let pointers = unsafe { input_slice(categories, n_categories, "categories")? };
        let mut names = Vec::with_capacity(pointers.len());
        for &pointer in pointers {
            // SAFETY: each entry a NUL-terminated string, or NULL (refused).
            names.push(unsafe { string_argument(pointer, "a category") }.map_err(Failure::error)?);
        }
        instance
            .logger
            .set_debug_logging(logging_on != FMI2_FALSE, &names)
            .map_err(Failure::error)?;
        Ok(fmi2Status::fmi2OK)
    })
}

/// `fmi2SetupExperiment` (the tolerance is irrelevant: steps are exact).
#[no_mangle]
pub extern "C" fn fmi2SetupExperiment(
    c: fmi2Component,
    _tolerance_defined: fmi2Boolean,
    _tolerance: fmi2Real,
    start_time: fmi2Real,
    stop_time_defined: fmi2Boolean,
    stop_time: fmi2Real,
) -> fmi2Status {
    with_instance(c, Function::SetupExperiment, |instance| {
        let stop = (stop_time_defined != FMI2_FALSE).then_some(stop_time);
        instance.setup_experiment(start_time, stop)
    })
}

/// `fmi2EnterInitializationMode`.
#[no_mangle]
pub extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
    with_instance(
        c,
        Function::EnterInitializationMode,
        Instance::enter_initialization_mode,
    )
}

/// `fmi2ExitInitializationMode`.
#[no_mangle]
pub extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
    with_instance(
        c,
        Function::ExitInitializationMode,
        Instance::exit_initialization_mode,
    )
}

/// `fmi2Terminate`.
#[no_mangle]
pub extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
    with_instance(c, Function::Terminate, Instance::terminate)
}

/// `fmi2Reset`.
#[no_mangle]
pub extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
    with_instance(c, Function::Reset, Instance::reset)
}

/// `fmi2GetReal`.
///
/// # Safety
/// `vr` and `value` must hold `nvr` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    with_instance(c, Function::GetReal, |instance| {
        // SAFETY: the importer's arrays of nvr elements.
        let (vr, value) = unsafe {
            (
                input_slice(vr, nvr, "vr")?,
                output_slice(value, nvr, "value")?,
            )
        };
        instance.get_real(vr, value)
    })
}

/// `fmi2GetInteger`.
///
/// # Safety
/// `vr` and `value` must hold `nvr` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Integer,
) -> fmi2Status {
    with_instance(c, Function::GetInteger, |instance| {
        // SAFETY: the importer's arrays of nvr elements.
        let (vr, value) = unsafe {
            (
                input_slice(vr, nvr, "vr")?,
                output_slice(value, nvr, "value")?,
            )
        };
        instance.get_integer(vr, value)
    })
}

/// `fmi2GetBoolean`: the contract has no Boolean variables.
///
/// # Safety
/// `vr` and `value` must hold `nvr` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    with_instance(c, Function::GetBoolean, |instance| {
        // SAFETY: the importer's arrays of nvr elements.
        let (vr, _) = unsafe {
            (
                input_slice(vr, nvr, "vr")?,
                output_slice(value, nvr, "value")?,
            )
        };
        instance.set_none(ValueType::Boolean, vr)
    })
}

/// `fmi2GetString`: the contract has no String variables.
///
/// # Safety
/// `vr` and `value` must hold `nvr` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    with_instance(c, Function::GetString, |instance| {
        // SAFETY: the importer's arrays of nvr elements.
        let (vr, _) = unsafe {
            (
                input_slice(vr, nvr, "vr")?,
                output_slice(value, nvr, "value")?,
            )
        };
        instance.set_none(ValueType::String, vr)
    })
}

/// `fmi2SetReal`.
///
/// # Safety
/// `vr` and `value` must hold `nvr` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    with_instance(c, Function::SetReal, |instance| {
        // SAFETY: the importer's arrays of nvr elements.
        let (vr, value) = unsafe {
            (
                input_slice(vr, nvr, "vr")?,
                input_slice(value, nvr, "value")?,
            )
        };
        instance.set_real(vr, value)
    })
}

/// `fmi2SetInteger`.
///
/// # Safety
/// `vr` and `value` must hold `nvr` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Integer,
) -> fmi2Status {
    with_instance(c, Function::SetInteger, |instance| {
        // SAFETY: the importer's arrays of nvr elements.
        let (vr, value) = unsafe {
            (
                input_slice(vr, nvr, "vr")?,
                input_slice(value, nvr, "value")?,
            )
        };
        instance.set_integer(vr, value)
    })
}

/// `fmi2SetBoolean`: the contract has no Boolean variables.
///
/// # Safety
/// `vr` and `value` must hold `nvr` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Boolean,
) -> fmi2Status {
    with_instance(c, Function::SetBoolean, |instance| {
        // SAFETY: the importer's arrays of nvr elements.
        let (vr, _) = unsafe {
            (
                input_slice(vr, nvr, "vr")?,
                input_slice(value, nvr, "value")?,
            )
        };
        instance.set_none(ValueType::Boolean, vr)
    })
}

/// `fmi2SetString`: the contract has no String variables.
///
/// # Safety
/// `vr` and `value` must hold `nvr` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> fmi2Status {
    with_instance(c, Function::SetString, |instance| {
        // SAFETY: the importer's arrays of nvr elements.
        let (vr, _) = unsafe {
            (
                input_slice(vr, nvr, "vr")?,
                input_slice(value, nvr, "value")?,
            )
        };
        instance.set_none(ValueType::String, vr)
    })
}

/// Stores `saved` where `state` points: over a live saved state there, else in a new one.
///
/// # Safety
/// `state` must be a valid pointer to an `fmi2FMUstate` (checked non-NULL by the caller).
unsafe fn store_state(state: *mut fmi2FMUstate, saved: SavedState) {
    // SAFETY: `state` is writable; a previous value is reused only if it carries the mark.
    unsafe {
        match live_saved_state(*state) {
            Some(existing) => *existing = saved,
            None => *state = Box::into_raw(Box::new(saved)) as fmi2FMUstate,
        }
    }
}

/// The live saved state behind `state`, or a refusal.
///
/// # Safety
/// As for `live_saved_state`.
unsafe fn saved_state<'a>(state: fmi2FMUstate) -> Result<&'a SavedState, Failure> {
    // SAFETY: forwarded contract; the mark is checked first.
    match unsafe { live_saved_state(state) } {
        Some(pointer) => Ok(unsafe { &*pointer }),
        None => Err(Failure::error(
            "the FMU state is NULL or not one made by this FMU (fmi2GetFMUstate or fmi2DeSerializeFMUstate)",
        )),
    }
}

/// `fmi2GetFMUstate`: saves everything that determines the future.
///
/// # Safety
/// `state` must point to an `fmi2FMUstate` (NULL or a previous state).
#[no_mangle]
pub unsafe extern "C" fn fmi2GetFMUstate(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    with_instance(c, Function::GetFMUstate, |instance| {
        // SAFETY: the importer's writable pointer.
        let _ = unsafe { output_value(state, "FMUstate")? };
        // SAFETY: checked non-NULL above.
        unsafe { store_state(state, instance.save()) };
        Ok(fmi2Status::fmi2OK)
    })
}

/// `fmi2SetFMUstate`: restores a saved state, bit for bit.
///
/// # Safety
/// `state` must be a state from `fmi2GetFMUstate` or `fmi2DeSerializeFMUstate`.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetFMUstate(c: fmi2Component, state: fmi2FMUstate) -> fmi2Status {
    with_instance(c, Function::SetFMUstate, |instance| {
        // SAFETY: the importer's state pointer, mark-checked.
        let saved = unsafe { saved_state(state)? }.clone();
        instance.restore(&saved)
    })
}

/// `fmi2FreeFMUstate`: frees a saved state and sets the pointer to NULL.
///
/// # Safety
/// `state` must point to an `fmi2FMUstate`.
#[no_mangle]
pub unsafe extern "C" fn fmi2FreeFMUstate(
    c: fmi2Component,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    with_instance(c, Function::FreeFMUstate, |_| {
        // SAFETY: the importer's writable pointer.
        let slot = unsafe { output_value(state, "FMUstate")? };
        if slot.is_null() {
            return Ok(fmi2Status::fmi2OK);
        }
        // SAFETY: mark-checked; the mark is cleared before the box made by us is dropped.
        match unsafe { live_saved_state(*slot) } {
            Some(pointer) => unsafe {
                (*pointer).magic = 0;
                drop(Box::from_raw(pointer));
            },
            None => {
                return Err(Failure::error(
                    "the FMU state to free is not one made by this FMU",
                ))
            }
        }
        *slot = std::ptr::null_mut();
        Ok(fmi2Status::fmi2OK)
    })
}

/// `fmi2SerializedFMUstateSize`.
///
/// # Safety
/// `state` must be a saved state; `size` writable.
#[no_mangle]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: fmi2Component,
    state: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    with_instance(c, Function::SerializedFMUstateSize, |_| {
        // SAFETY: the importer's pointers, checked.
        let (saved, size) = unsafe { (saved_state(state)?, output_value(size, "size")?) };
        *size = saved.serialize().len();
        Ok(fmi2Status::fmi2OK)
    })
}

/// `fmi2SerializeFMUstate`: the versioned, checksummed bytes of a saved state.
///
/// # Safety
/// `state` must be a saved state; `bytes` must hold `size` bytes.
#[no_mangle]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: fmi2Component,
    state: fmi2FMUstate,
    bytes: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    with_instance(c, Function::SerializeFMUstate, |_| {
        // SAFETY: the importer's state pointer, mark-checked.
        let serialized = unsafe { saved_state(state)? }.serialize();
        if size < serialized.len() {
            return Err(Failure::error(format!(
                "size = {size} refused: the state needs {} bytes (fmi2SerializedFMUstateSize)",
                serialized.len()
            )));
        }
        // SAFETY: the importer's buffer of `size` bytes.
        let out = unsafe { output_slice(bytes as *mut u8, serialized.len(), "serializedState")? };
        out.copy_from_slice(&serialized);
        Ok(fmi2Status::fmi2OK)
    })
}

/// `fmi2DeSerializeFMUstate`: checks the bytes (magic, version, GUID, length, checksum,
/// every value) and makes a saved state of them; refused bytes change nothing.
///
/// # Safety
/// `bytes` must hold `size` bytes; `state` must point to an `fmi2FMUstate`.
#[no_mangle]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: fmi2Component,
    bytes: *const fmi2Byte,
    size: usize,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    with_instance(c, Function::DeSerializeFMUstate, |_| {
        // SAFETY: the importer's buffer and writable state pointer.
        let (input, _) = unsafe {
            (
                input_slice(bytes as *const u8, size, "serializedState")?,
                output_value(state, "FMUstate")?,
            )
        };
        let saved = SavedState::deserialize(input)
            .map_err(|e| Failure::error(format!("{e}; nothing changed")))?;
        // SAFETY: checked non-NULL above.
        unsafe { store_state(state, saved) };
        Ok(fmi2Status::fmi2OK)
    })
}

/// `fmi2GetDirectionalDerivative`: exact partial derivatives of outputs with respect to the
/// inputs `zg` and `speed`, times the seed.
///
/// # Safety
/// The arrays must hold the given numbers of elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
    c: fmi2Component,
    unknowns: *const fmi2ValueReference,
    n_unknowns: usize,
    knowns: *const fmi2ValueReference,
    n_knowns: usize,
    seed: *const fmi2Real,
    sensitivity: *mut fmi2Real,
) -> fmi2Status {
    with_instance(c, Function::GetDirectionalDerivative, |instance| {
        // SAFETY: the importer's arrays.
        let (unknowns, knowns, seed, sensitivity) = unsafe {
            (
                input_slice(unknowns, n_unknowns, "vUnknown_ref")?,
                input_slice(knowns, n_knowns, "vKnown_ref")?,
                input_slice(seed, n_knowns, "dvKnown")?,
                output_slice(sensitivity, n_unknowns, "dvUnknown")?,
            )
        };
        instance.directional_derivative(unknowns, knowns, seed, sensitivity)
    })
}

/// `fmi2SetRealInputDerivatives`: `zg'` (order 1) and `zg''` (order 2) for the next step.
///
/// # Safety
/// The arrays must hold `nvr` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    order: *const fmi2Integer,
    value: *const fmi2Real,
) -> fmi2Status {
    with_instance(c, Function::SetRealInputDerivatives, |instance| {
        // SAFETY: the importer's arrays.
        let (vr, order, value) = unsafe {
            (
                input_slice(vr, nvr, "vr")?,
                input_slice(order, nvr, "order")?,
                input_slice(value, nvr, "value")?,
            )
        };
        instance.set_input_derivatives(vr, order, value)
    })
}

/// `fmi2GetRealOutputDerivatives`: exact, right-sided time derivatives (orders 1 and 2).
///
/// # Safety
/// The arrays must hold `nvr` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    order: *const fmi2Integer,
    value: *mut fmi2Real,
) -> fmi2Status {
    with_instance(c, Function::GetRealOutputDerivatives, |instance| {
        // SAFETY: the importer's arrays.
        let (vr, order, value) = unsafe {
            (
                input_slice(vr, nvr, "vr")?,
                input_slice(order, nvr, "order")?,
                output_slice(value, nvr, "value")?,
            )
        };
        instance.output_derivatives(vr, order, value)
    })
}

/// `fmi2DoStep`: completes synchronously.
#[no_mangle]
pub extern "C" fn fmi2DoStep(
    c: fmi2Component,
    current_communication_point: fmi2Real,
    communication_step_size: fmi2Real,
    _no_set_fmu_state_prior_to_current_point: fmi2Boolean,
) -> fmi2Status {
    with_instance(c, Function::DoStep, |instance| {
        instance.do_step(current_communication_point, communication_step_size)
    })
}

/// `fmi2CancelStep`: steps complete synchronously, so there is never one to cancel.
#[no_mangle]
pub extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
    with_instance(c, Function::CancelStep, |_| Ok(fmi2Status::fmi2OK))
}

/// `fmi2GetStatus`: no step is ever pending, so there is no `fmi2DoStepStatus` to report.
///
/// # Safety
/// `value` must be writable.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetStatus(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Status,
) -> fmi2Status {
    with_instance(c, Function::GetStatus, |_| {
        // SAFETY: the importer's writable value.
        let _ = unsafe { output_value(value, "value")? };
        Err(Failure::discard(format!(
            "status kind {kind} is not available: steps complete synchronously, none is pending"
        )))
    })
}

/// `fmi2GetRealStatus`: answers `fmi2LastSuccessfulTime`.
///
/// # Safety
/// `value` must be writable.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealStatus(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Real,
) -> fmi2Status {
    with_instance(c, Function::GetRealStatus, |instance| {
        // SAFETY: the importer's writable value.
        let value = unsafe { output_value(value, "value")? };
        if kind == FMI2_LAST_SUCCESSFUL_TIME {
            *value = instance.time();
            Ok(fmi2Status::fmi2OK)
        } else {
            Err(Failure::discard(format!(
                "status kind {kind} is not a Real status (only fmi2LastSuccessfulTime = {FMI2_LAST_SUCCESSFUL_TIME} is)"
            )))
        }
    })
}

/// `fmi2GetIntegerStatus`: there is no Integer status.
///
/// # Safety
/// `value` must be writable.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetIntegerStatus(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Integer,
) -> fmi2Status {
    with_instance(c, Function::GetIntegerStatus, |_| {
        // SAFETY: the importer's writable value.
        let _ = unsafe { output_value(value, "value")? };
        Err(Failure::discard(format!(
            "status kind {kind} is not available: FMI 2.0 defines no Integer status"
        )))
    })
}

/// `fmi2GetBooleanStatus`: answers `fmi2Terminated` (the FMU never asks to stop).
///
/// # Safety
/// `value` must be writable.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetBooleanStatus(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    with_instance(c, Function::GetBooleanStatus, |_| {
        // SAFETY: the importer's writable value.
        let value = unsafe { output_value(value, "value")? };
        if kind == FMI2_TERMINATED {
            *value = FMI2_FALSE;
            Ok(fmi2Status::fmi2OK)
        } else {
            Err(Failure::discard(format!(
                "status kind {kind} is not a Boolean status (only fmi2Terminated = {FMI2_TERMINATED} is)"
            )))
        }
    })
}

/// `fmi2GetStringStatus`: there is never a pending step to describe.
///
/// # Safety
/// `value` must be writable.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetStringStatus(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2String,
) -> fmi2Status {
    with_instance(c, Function::GetStringStatus, |_| {
        // SAFETY: the importer's writable value.
        let _ = unsafe { output_value(value, "value")? };
        Err(Failure::discard(format!(
            "status kind {kind} is not available: no step is ever pending"
        )))
    })
}
