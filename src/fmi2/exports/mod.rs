//! The 34 `fmi2*` functions of the FMI 2.0 common and Co-Simulation interfaces. Each one
//! enters through `boundary.rs`; none lets a panic out. The instance's life and its steps are
//! here; values, FMU state and derivatives in the submodules.

mod derivatives;
mod fmu_state;
mod model_exchange;
mod values;

pub use derivatives::*;
pub use fmu_state::*;
pub use model_exchange::*;
pub use values::*;

use super::boundary::{live_instance, with_instance};
use super::component::Component;
use super::failure::Failure;
use super::instance::Instance;
use super::logging::{log_to, sanitize, Category, Logger};
use super::model::{Environment, Model};
use super::models::{first_model_where, model_guids};
use super::pointers::{input_slice, output_value};
use super::state::{Function, Interface};
use super::types::*;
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

/// A new instance of model `M` for `interface`, as the importer's opaque pointer; NULL, with
/// the reason logged, for Model Exchange of a model that does not declare it.
fn instantiate<M: Model>(
    logger: Logger,
    name: &str,
    interface: Interface,
    environment: Environment,
) -> fmi2Component {
    if interface == Interface::ModelExchange && !M::CONTRACT.model_exchange {
        logger.log(
            fmi2Status::fmi2Error,
            Category::Error,
            &format!(
                "fmi2Instantiate: {} is a Co-Simulation FMU only: fmuType = fmi2ModelExchange refused",
                M::CONTRACT.model_identifier
            ),
        );
        return std::ptr::null_mut();
    }
    let instance = Box::new(Instance::<M>::new(logger, interface, environment));
    instance.info(&format!(
        "fmi2Instantiate: instance {name} of {} {} created for {}",
        M::CONTRACT.model_identifier,
        M::CONTRACT.guid,
        interface.name()
    ));
    Box::into_raw(instance) as fmi2Component
}

/// `fmi2Instantiate`: an instance of the model whose GUID the importer passes (this library
/// serves QuarterCar and VehicleBody); NULL, with a logged reason, for another GUID, a wrong
/// `fmuType`, or missing arguments.
///
/// # Safety
/// Pointer arguments must be NULL or valid as FMI 2.0 describes them.
#[no_mangle]
pub unsafe extern "C" fn fmi2Instantiate(
    instance_name: fmi2String,
    fmu_type: fmi2Type,
    fmu_guid: fmi2String,
    fmu_resource_location: fmi2String,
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
        let interface = match fmu_type {
            FMI2_CO_SIMULATION => Interface::CoSimulation,
            FMI2_MODEL_EXCHANGE => Interface::ModelExchange,
            _ => {
                return early_error(
                    &name,
                    &format!(
                        "fmi2Instantiate: fmuType = {fmu_type} refused: it is fmi2ModelExchange = 0 or fmi2CoSimulation = 1"
                    ),
                )
            }
        };
        // SAFETY: as above.
        let guid = match unsafe { string_argument(fmu_guid, "fmuGUID") } {
            Ok(guid) => guid,
            Err(e) => return early_error(&name, &format!("fmi2Instantiate: {e}")),
        };
        // SAFETY: as above. (NULL or unreadable: the instance knows no resources folder.)
        let location =
            unsafe { string_argument(fmu_resource_location, "fmuResourceLocation") }.ok();
        let environment = Environment::from_resource_location(location.as_deref());
        let logger = || {
            Logger::new(
                functions.logger,
                functions.component_environment,
                &name,
                logging_on != FMI2_FALSE,
            )
        };
        first_model_where!(
            M: guid == M::CONTRACT.guid => instantiate::<M>(logger(), &name, interface, environment.clone());
            else early_error(
                &name,
                &format!(
                    "fmi2Instantiate: fmuGUID {guid} does not match this binary's ({}): the modelDescription.xml is from another build",
                    model_guids()
                ),
            )
        )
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
            // SAFETY: live; reclaim the box made by fmi2Instantiate. The mark is cleared first
            // so that a second free or a later call is *likely* refused: a heuristic, since
            // checking it reads memory already freed (the allocator may have reused it). The
            // standard forbids such calls; this only makes the common mistake fail loudly.
            unsafe {
                (*pointer).clear_mark();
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
    let body = |instance: &mut dyn Component| {
        // SAFETY: the importer's array of n_categories strings.
        let pointers = unsafe { input_slice(categories, n_categories, "categories")? };
        let mut names = Vec::with_capacity(pointers.len());
        for &pointer in pointers {
            // SAFETY: each entry a NUL-terminated string, or NULL (refused).
            names.push(unsafe { string_argument(pointer, "a category") }.map_err(Failure::error)?);
        }
        instance
            .logger()
            .set_debug_logging(logging_on != FMI2_FALSE, &names)
            .map_err(Failure::error)?;
        Ok(fmi2Status::fmi2OK)
    };
    // SAFETY: `c` is NULL or the instance fmi2Instantiate returned (see with_instance).
    unsafe { with_instance(c, Function::SetDebugLogging, body) }
}

/// `fmi2SetupExperiment` (the tolerance is irrelevant: steps are exact).
///
/// # Safety
/// `c` must be NULL or a pointer returned by `fmi2Instantiate`.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetupExperiment(
    c: fmi2Component,
    _tolerance_defined: fmi2Boolean,
    _tolerance: fmi2Real,
    start_time: fmi2Real,
    stop_time_defined: fmi2Boolean,
    stop_time: fmi2Real,
) -> fmi2Status {
    let body = |instance: &mut dyn Component| {
        let stop = (stop_time_defined != FMI2_FALSE).then_some(stop_time);
        instance.setup_experiment(start_time, stop)
    };
    // SAFETY: `c` is NULL or the instance fmi2Instantiate returned (see with_instance).
    unsafe { with_instance(c, Function::SetupExperiment, body) }
}

/// `fmi2EnterInitializationMode`.
///
/// # Safety
/// `c` must be NULL or a pointer returned by `fmi2Instantiate`.
#[no_mangle]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
    let body = |instance: &mut dyn Component| instance.enter_initialization_mode();
    // SAFETY: `c` is NULL or the instance fmi2Instantiate returned (see with_instance).
    unsafe { with_instance(c, Function::EnterInitializationMode, body) }
}

/// `fmi2ExitInitializationMode`.
///
/// # Safety
/// `c` must be NULL or a pointer returned by `fmi2Instantiate`.
#[no_mangle]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
    let body = |instance: &mut dyn Component| instance.exit_initialization_mode();
    // SAFETY: `c` is NULL or the instance fmi2Instantiate returned (see with_instance).
    unsafe { with_instance(c, Function::ExitInitializationMode, body) }
}

/// `fmi2Terminate`.
///
/// # Safety
/// `c` must be NULL or a pointer returned by `fmi2Instantiate`.
#[no_mangle]
pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
    let body = |instance: &mut dyn Component| instance.terminate();
    // SAFETY: `c` is NULL or the instance fmi2Instantiate returned (see with_instance).
    unsafe { with_instance(c, Function::Terminate, body) }
}

/// `fmi2Reset`.
///
/// # Safety
/// `c` must be NULL or a pointer returned by `fmi2Instantiate`.
#[no_mangle]
pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
    let body = |instance: &mut dyn Component| instance.reset();
    // SAFETY: `c` is NULL or the instance fmi2Instantiate returned (see with_instance).
    unsafe { with_instance(c, Function::Reset, body) }
}

/// `fmi2DoStep`: completes synchronously.
///
/// # Safety
/// `c` must be NULL or a pointer returned by `fmi2Instantiate`.
#[no_mangle]
pub unsafe extern "C" fn fmi2DoStep(
    c: fmi2Component,
    current_communication_point: fmi2Real,
    communication_step_size: fmi2Real,
    _no_set_fmu_state_prior_to_current_point: fmi2Boolean,
) -> fmi2Status {
    let body = |instance: &mut dyn Component| {
        instance.do_step(current_communication_point, communication_step_size)
    };
    // SAFETY: `c` is NULL or the instance fmi2Instantiate returned (see with_instance).
    unsafe { with_instance(c, Function::DoStep, body) }
}

/// `fmi2CancelStep`: steps complete synchronously, so there is never one to cancel.
///
/// # Safety
/// `c` must be NULL or a pointer returned by `fmi2Instantiate`.
#[no_mangle]
pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
    let body = |_: &mut dyn Component| Ok(fmi2Status::fmi2OK);
    // SAFETY: `c` is NULL or the instance fmi2Instantiate returned (see with_instance).
    unsafe { with_instance(c, Function::CancelStep, body) }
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
    let body = |_: &mut dyn Component| {
        // SAFETY: the importer's writable value.
        let _ = unsafe { output_value(value, "value")? };
        Err(Failure::discard(format!(
            "status kind {kind} is not available: steps complete synchronously, none is pending"
        )))
    };
    // SAFETY: `c` is NULL or the instance fmi2Instantiate returned (see with_instance).
    unsafe { with_instance(c, Function::GetStatus, body) }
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
    let body = |instance: &mut dyn Component| {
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
    };
    // SAFETY: `c` is NULL or the instance fmi2Instantiate returned (see with_instance).
    unsafe { with_instance(c, Function::GetRealStatus, body) }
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
    let body = |_: &mut dyn Component| {
        // SAFETY: the importer's writable value.
        let _ = unsafe { output_value(value, "value")? };
        Err(Failure::discard(format!(
            "status kind {kind} is not available: FMI 2.0 defines no Integer status"
        )))
    };
    // SAFETY: `c` is NULL or the instance fmi2Instantiate returned (see with_instance).
    unsafe { with_instance(c, Function::GetIntegerStatus, body) }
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
    let body = |_: &mut dyn Component| {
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
    };
    // SAFETY: `c` is NULL or the instance fmi2Instantiate returned (see with_instance).
    unsafe { with_instance(c, Function::GetBooleanStatus, body) }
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
    let body = |_: &mut dyn Component| {
        // SAFETY: the importer's writable value.
        let _ = unsafe { output_value(value, "value")? };
        Err(Failure::discard(format!(
            "status kind {kind} is not available: no step is ever pending"
        )))
    };
    // SAFETY: `c` is NULL or the instance fmi2Instantiate returned (see with_instance).
    unsafe { with_instance(c, Function::GetStringStatus, body) }
}
