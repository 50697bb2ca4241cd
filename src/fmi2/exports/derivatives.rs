//! Directional derivatives, interpolated inputs and output derivatives.

use crate::fmi2::boundary::with_instance;
use crate::fmi2::component::Component;
use crate::fmi2::pointers::{input_slice, output_slice};
use crate::fmi2::state::Function;
use crate::fmi2::types::*;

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
    let body = |instance: &mut dyn Component| {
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
    };
    // SAFETY: `c` is NULL or the instance fmi2Instantiate returned (see with_instance).
    unsafe { with_instance(c, Function::GetDirectionalDerivative, body) }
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
    let body = |instance: &mut dyn Component| {
        // SAFETY: the importer's arrays.
        let (vr, order, value) = unsafe {
            (
                input_slice(vr, nvr, "vr")?,
                input_slice(order, nvr, "order")?,
                input_slice(value, nvr, "value")?,
            )
        };
        instance.set_input_derivatives(vr, order, value)
    };
    // SAFETY: `c` is NULL or the instance fmi2Instantiate returned (see with_instance).
    unsafe { with_instance(c, Function::SetRealInputDerivatives, body) }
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
    let body = |instance: &mut dyn Component| {
        // SAFETY: the importer's arrays.
        let (vr, order, value) = unsafe {
            (
                input_slice(vr, nvr, "vr")?,
                input_slice(order, nvr, "order")?,
                output_slice(value, nvr, "value")?,
            )
        };
        instance.output_derivatives(vr, order, value)
    };
    // SAFETY: `c` is NULL or the instance fmi2Instantiate returned (see with_instance).
    unsafe { with_instance(c, Function::GetRealOutputDerivatives, body) }
}
