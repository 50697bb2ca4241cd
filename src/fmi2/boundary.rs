//! The one boundary between C and Rust: every exported function enters through here. It
//! checks the instance pointer and the call's state, turns a refused call into its status and
//! a logged message, and catches any panic (returning `fmi2Fatal`) so that none crosses into
//! the importer. No panic hook is installed: that would be process-wide.

use super::component::Component;
use super::instance::{CallResult, Failure, Instance};
use super::logging::Category;
use super::model::Model;
use super::quarter_car::QuarterCar;
use super::saved_state::SavedState;
use super::state::{FmiState, Function};
use super::types::{fmi2Component, fmi2Status};
use super::vehicle_body::VehicleBody;
use std::any::Any;
use std::panic::{catch_unwind, AssertUnwindSafe};

/// More elements than this in one array argument is taken as a corrupt count.
const MAX_ARRAY_LENGTH: usize = 1 << 24;

/// The text of a caught panic.
pub fn panic_message(payload: &(dyn Any + Send)) -> String {
    if let Some(text) = payload.downcast_ref::<&str>() {
        (*text).to_string()
    } else if let Some(text) = payload.downcast_ref::<String>() {
        text.clone()
    } else {
        "a panic without a message".to_string()
    }
}

/// Whether `pointer` is non-NULL, aligned, and starts with `mark`: instances and saved states
/// are `repr(C)` with their mark as the first field, so a stray pointer is refused before
/// anything else in it is trusted. For a pointer already freed this is a heuristic: the mark
/// was cleared before the free, but the memory may since hold anything.
///
/// # Safety
/// `pointer` must be NULL or point to at least 8 readable bytes.
unsafe fn carries_mark(pointer: *mut std::ffi::c_void, mark: u64) -> bool {
    let first = pointer as *const u64;
    // SAFETY: non-NULL and aligned are checked first; the caller promises readable memory.
    !first.is_null() && first.is_aligned() && unsafe { *first } == mark
}

/// The live instance behind `component`, or `None` for NULL, a misaligned pointer, or memory
/// that does not carry an instance's mark. The mark says which model the instance is of: the
/// one place where the models are told apart.
///
/// # Safety
/// `component` must be NULL or point to readable memory of at least 8 bytes.
pub unsafe fn live_instance(component: fmi2Component) -> Option<*mut dyn Component> {
    // SAFETY: forwarded contract (each check reads the same first 8 bytes).
    unsafe {
        if carries_mark(component, QuarterCar::INSTANCE_MAGIC) {
            Some(component as *mut Instance<QuarterCar> as *mut dyn Component)
        } else if carries_mark(component, VehicleBody::INSTANCE_MAGIC) {
            Some(component as *mut Instance<VehicleBody> as *mut dyn Component)
        } else {
            None
        }
    }
}

/// The saved state of model `M` behind `state`, or `None` for NULL, a misaligned pointer, or
/// memory that does not carry the mark of a saved state of `M`.
///
/// # Safety
/// `state` must be NULL or point to readable memory of at least 8 bytes.
pub unsafe fn live_saved_state<M: Model>(
    state: *mut std::ffi::c_void,
) -> Option<*mut SavedState<M>> {
    // SAFETY: forwarded contract.
    unsafe { carries_mark(state, M::STATE_MAGIC) }.then_some(state as *mut SavedState<M>)
}

/// Runs `body` on the instance behind `component` if `function` is allowed in its state;
/// logs any refusal and maps it to its status; catches panics.
///
/// The instance's mark says its model, and each model has its own branch here: `body` sees
/// the instance as a [`Component`] of a known type in each, so once inlined into an export
/// its calls are direct (the per-step calls inline each model's fast path, as if the layer
/// were written for that model alone).
///
/// # Safety
/// `component` must be NULL or a pointer returned by `fmi2Instantiate` (one freed since is
/// refused by its cleared mark, a heuristic: see [`carries_mark`]).
#[inline(always)]
pub(crate) unsafe fn with_instance(
    component: fmi2Component,
    function: Function,
    body: impl FnOnce(&mut dyn Component) -> CallResult,
) -> fmi2Status {
    // SAFETY: forwarded contract; each check reads the same first 8 bytes, and NULL and
    // unmarked pointers are refused.
    unsafe {
        if carries_mark(component, QuarterCar::INSTANCE_MAGIC) {
            enter(component as *mut Instance<QuarterCar>, function, body)
        } else if carries_mark(component, VehicleBody::INSTANCE_MAGIC) {
            enter(component as *mut Instance<VehicleBody>, function, body)
        } else {
            fmi2Status::fmi2Error
        }
    }
}

/// [`with_instance`] for an instance of a known model.
///
/// # Safety
/// `pointer` must be a live instance.
#[inline(always)]
unsafe fn enter<M: Model>(
    pointer: *mut Instance<M>,
    function: Function,
    body: impl FnOnce(&mut dyn Component) -> CallResult,
) -> fmi2Status {
    let outcome = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: `pointer` is a live instance; the importer does not call one instance from
        // two threads at once (FMI 2.0, section 2.1.5).
        let instance = unsafe { &mut *pointer };
        let state = instance.state;
        if !function.allowed_in().contains(&state) {
            return Err(refuse_state(function, state));
        }
        body(instance)
    }));
    match outcome {
        Ok(Ok(status)) => status,
        Ok(Err(failure)) => {
            // SAFETY: as above; the closure's borrow has ended.
            report_failure(unsafe { &mut *pointer }, function, failure)
        }
        Err(payload) => {
            // SAFETY: as above; the closure's borrow has ended.
            report_panic(unsafe { &mut *pointer }, function, payload)
        }
    }
}

/// A call made in a state that does not allow it.
#[cold]
#[inline(never)]
fn refuse_state(function: Function, state: FmiState) -> Failure {
    Failure::error(format!(
        "{} is not allowed in the {} state; nothing changed",
        function.name(),
        state.name()
    ))
}

/// Logs a refused call and returns its status (out of line: the calls that succeed stay
/// small).
#[cold]
#[inline(never)]
fn report_failure(
    instance: &mut dyn Component,
    function: Function,
    failure: Failure,
) -> fmi2Status {
    let category = if failure.status >= fmi2Status::fmi2Error {
        Category::Error
    } else {
        Category::Warning
    };
    // Every refusal reads "<the C function>: <why>", whichever check fired.
    let message = format!("{}: {}", function.name(), failure.message);
    instance.logger().log(failure.status, category, &message);
    failure.status
}

/// Logs a caught panic, leaves the instance in the fatal state and returns `fmi2Fatal`.
#[cold]
#[inline(never)]
fn report_panic(
    instance: &mut dyn Component,
    function: Function,
    payload: Box<dyn Any + Send>,
) -> fmi2Status {
    instance.set_fatal();
    instance.logger().log(
        fmi2Status::fmi2Fatal,
        Category::Error,
        &format!(
            "{}: internal error ({}); the instance can only be reset or freed",
            function.name(),
            panic_message(payload.as_ref())
        ),
    );
    fmi2Status::fmi2Fatal
}

fn check_array<T>(pointer: *const T, length: usize, what: &str) -> Result<(), Failure> {
    if length > MAX_ARRAY_LENGTH || pointer.is_null() || !pointer.is_aligned() {
        return Err(refuse_array(pointer, length, what));
    }
    Ok(())
}

/// Why an array argument is refused (out of line, like every failure).
#[cold]
#[inline(never)]
fn refuse_array<T>(pointer: *const T, length: usize, what: &str) -> Failure {
    if length > MAX_ARRAY_LENGTH {
        Failure::error(format!(
            "{what}: a length of {length} is not believable; nothing changed"
        ))
    } else if pointer.is_null() {
        Failure::error(format!(
            "{what} is a NULL pointer with {length} elements; nothing changed"
        ))
    } else {
        Failure::error(format!("{what} is a misaligned pointer"))
    }
}

/// The importer's array `pointer[0..length]` (empty when `length` is 0, whatever `pointer`).
///
/// # Safety
/// A non-NULL `pointer` must point to `length` readable elements.
pub unsafe fn input_slice<'a, T>(
    pointer: *const T,
    length: usize,
    what: &str,
) -> Result<&'a [T], Failure> {
    if length == 0 {
        return Ok(&[]);
    }
    check_array(pointer, length, what)?;
    // SAFETY: checked non-NULL and aligned; the caller vouches for the length.
    Ok(unsafe { std::slice::from_raw_parts(pointer, length) })
}

/// The importer's writable array `pointer[0..length]`.
///
/// # Safety
/// A non-NULL `pointer` must point to `length` writable elements.
pub unsafe fn output_slice<'a, T>(
    pointer: *mut T,
    length: usize,
    what: &str,
) -> Result<&'a mut [T], Failure> {
    if length == 0 {
        return Ok(&mut []);
    }
    check_array(pointer, length, what)?;
    // SAFETY: as for `input_slice`, and writable.
    Ok(unsafe { std::slice::from_raw_parts_mut(pointer, length) })
}

/// A required output pointer to one value.
///
/// # Safety
/// A non-NULL `pointer` must be writable.
pub unsafe fn output_value<'a, T>(pointer: *mut T, what: &str) -> Result<&'a mut T, Failure> {
    // SAFETY: forwarded contract.
    let slice = unsafe { output_slice(pointer, 1, what)? };
    Ok(&mut slice[0])
}
