//! The one boundary between C and Rust: every exported function enters through here. It
//! finds the instance behind the importer's pointer (by its mark, `pointers.rs`), checks the
//! call's state, turns a refused call into its status and a logged message, and catches any
//! panic (returning `fmi2Fatal`) so that none crosses into the importer. No panic hook is
//! installed: that would be process-wide.

use super::component::Component;
use super::failure::{CallResult, Failure};
use super::instance::Instance;
use super::logging::Category;
use super::model::Model;
use super::models::first_model_where;
use super::pointers::carries_mark;
use super::state::{FmiState, Function, Interface};
use super::types::{fmi2Component, fmi2Status};
use std::any::Any;
use std::panic::{catch_unwind, AssertUnwindSafe};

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

/// The live instance behind `component`, or `None` for NULL, a misaligned pointer, or memory
/// that does not carry an instance's mark. The mark says which model the instance is of: the
/// one place where the models are told apart.
///
/// # Safety
/// `component` must be NULL or point to readable memory of at least 8 bytes.
pub unsafe fn live_instance(component: fmi2Component) -> Option<*mut dyn Component> {
    // SAFETY: forwarded contract (each check reads the same first 8 bytes).
    unsafe {
        first_model_where!(
            M: carries_mark(component, M::INSTANCE_MAGIC)
                => Some(component as *mut Instance<M> as *mut dyn Component);
            else None
        )
    }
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
        first_model_where!(
            M: carries_mark(component, M::INSTANCE_MAGIC)
                => enter(component as *mut Instance<M>, function, body);
            else fmi2Status::fmi2Error
        )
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
        if let Some(interface) = function.interface() {
            if interface != instance.core.interface {
                return Err(refuse_interface(function, instance.core.interface));
            }
        }
        let state = instance.core.state;
        if !function.allowed_in().contains(state) {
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

/// A call of the other interface's.
#[cold]
#[inline(never)]
fn refuse_interface(function: Function, interface: Interface) -> Failure {
    Failure::error(format!(
        "{} is not a function of {}, which this instance was instantiated for; nothing changed",
        function.name(),
        interface.name()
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
