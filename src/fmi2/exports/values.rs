//! `fmi2Get*` and `fmi2Set*` of the four base types.

use crate::fmi2::boundary::with_instance;
use crate::fmi2::component::Component;
use crate::fmi2::failure::Failure;
use crate::fmi2::model::Text;
use crate::fmi2::pointers::{input_slice, output_slice};
use crate::fmi2::state::Function;
use crate::fmi2::types::*;
use std::ffi::CStr;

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
    let body = |instance: &mut dyn Component| {
        // SAFETY: the importer's arrays of nvr elements.
        let (vr, value) = unsafe {
            (
                input_slice(vr, nvr, "vr")?,
                output_slice(value, nvr, "value")?,
            )
        };
        instance.get_real(vr, value)
    };
    // SAFETY: `c` is NULL or the instance fmi2Instantiate returned (see with_instance).
    unsafe { with_instance(c, Function::GetReal, body) }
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
    let body = |instance: &mut dyn Component| {
        // SAFETY: the importer's arrays of nvr elements.
        let (vr, value) = unsafe {
            (
                input_slice(vr, nvr, "vr")?,
                output_slice(value, nvr, "value")?,
            )
        };
        instance.get_integer(vr, value)
    };
    // SAFETY: `c` is NULL or the instance fmi2Instantiate returned (see with_instance).
    unsafe { with_instance(c, Function::GetInteger, body) }
}

/// `fmi2GetBoolean`.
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
    let body = |instance: &mut dyn Component| {
        // SAFETY: the importer's arrays of nvr elements.
        let (vr, value) = unsafe {
            (
                input_slice(vr, nvr, "vr")?,
                output_slice(value, nvr, "value")?,
            )
        };
        instance.get_boolean(vr, value)
    };
    // SAFETY: `c` is NULL or the instance fmi2Instantiate returned (see with_instance).
    unsafe { with_instance(c, Function::GetBoolean, body) }
}

/// `fmi2GetString`: pointers into the instance's own copies, valid until the values change.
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
    let body = |instance: &mut dyn Component| {
        // SAFETY: the importer's arrays of nvr elements.
        let (vr, value) = unsafe {
            (
                input_slice(vr, nvr, "vr")?,
                output_slice(value, nvr, "value")?,
            )
        };
        instance.get_string(vr, value)
    };
    // SAFETY: `c` is NULL or the instance fmi2Instantiate returned (see with_instance).
    unsafe { with_instance(c, Function::GetString, body) }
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
    let body = |instance: &mut dyn Component| {
        // SAFETY: the importer's arrays of nvr elements.
        let (vr, value) = unsafe {
            (
                input_slice(vr, nvr, "vr")?,
                input_slice(value, nvr, "value")?,
            )
        };
        instance.set_real(vr, value)
    };
    // SAFETY: `c` is NULL or the instance fmi2Instantiate returned (see with_instance).
    unsafe { with_instance(c, Function::SetReal, body) }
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
    let body = |instance: &mut dyn Component| {
        // SAFETY: the importer's arrays of nvr elements.
        let (vr, value) = unsafe {
            (
                input_slice(vr, nvr, "vr")?,
                input_slice(value, nvr, "value")?,
            )
        };
        instance.set_integer(vr, value)
    };
    // SAFETY: `c` is NULL or the instance fmi2Instantiate returned (see with_instance).
    unsafe { with_instance(c, Function::SetInteger, body) }
}

/// `fmi2SetBoolean`.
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
    let body = |instance: &mut dyn Component| {
        // SAFETY: the importer's arrays of nvr elements.
        let (vr, value) = unsafe {
            (
                input_slice(vr, nvr, "vr")?,
                input_slice(value, nvr, "value")?,
            )
        };
        instance.set_boolean(vr, value)
    };
    // SAFETY: `c` is NULL or the instance fmi2Instantiate returned (see with_instance).
    unsafe { with_instance(c, Function::SetBoolean, body) }
}

/// `fmi2SetString`: each string copied; a NULL pointer among them is refused, with nothing
/// taken.
///
/// # Safety
/// `vr` and `value` must hold `nvr` elements, each value NULL or NUL-terminated.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> fmi2Status {
    let body = |instance: &mut dyn Component| {
        // SAFETY: the importer's arrays of nvr elements.
        let (vr, value) = unsafe {
            (
                input_slice(vr, nvr, "vr")?,
                input_slice(value, nvr, "value")?,
            )
        };
        // SAFETY: each non-NULL value is NUL-terminated, by the standard.
        let texts = unsafe { texts(value)? };
        instance.set_string(vr, &texts)
    };
    // SAFETY: `c` is NULL or the instance fmi2Instantiate returned (see with_instance).
    unsafe { with_instance(c, Function::SetString, body) }
}

/// The importer's strings, copied.
///
/// # Safety
/// Each non-NULL pointer must be NUL-terminated.
unsafe fn texts(values: &[fmi2String]) -> Result<Vec<Text>, Failure> {
    values
        .iter()
        .enumerate()
        .map(|(k, &pointer)| {
            if pointer.is_null() {
                return Err(Failure::error(format!(
                    "value[{k}] is a NULL pointer, not a string; nothing is taken"
                )));
            }
            // SAFETY: non-NULL and NUL-terminated (the caller's contract).
            Ok(Text::from(unsafe { CStr::from_ptr(pointer) }))
        })
        .collect()
}
