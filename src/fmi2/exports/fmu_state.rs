//! FMU state: get, set, free, serialize and deserialize. Each export reaches the instance's
//! model through [`Component`] (the operations are `fmi2/fmu_state.rs`).

use crate::fmi2::boundary::with_instance;
use crate::fmi2::component::Component;
use crate::fmi2::state::Function;
use crate::fmi2::types::*;

/// `fmi2GetFMUstate`: saves everything that determines the future.
///
/// # Safety
/// `state` must point to an `fmi2FMUstate` (NULL or a previous state).
#[no_mangle]
pub unsafe extern "C" fn fmi2GetFMUstate(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    // SAFETY: forwarded contract.
    let body = |instance: &mut dyn Component| unsafe { instance.get_fmu_state(state) };
    // SAFETY: `c` is NULL or the instance fmi2Instantiate returned (see with_instance).
    unsafe { with_instance(c, Function::GetFMUstate, body) }
}

/// `fmi2SetFMUstate`: restores a saved state, bit for bit.
///
/// # Safety
/// `state` must be a state from `fmi2GetFMUstate` or `fmi2DeSerializeFMUstate`.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetFMUstate(c: fmi2Component, state: fmi2FMUstate) -> fmi2Status {
    // SAFETY: forwarded contract.
    let body = |instance: &mut dyn Component| unsafe { instance.set_fmu_state(state) };
    // SAFETY: `c` is NULL or the instance fmi2Instantiate returned (see with_instance).
    unsafe { with_instance(c, Function::SetFMUstate, body) }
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
    // SAFETY: forwarded contract.
    let body = |instance: &mut dyn Component| unsafe { instance.free_fmu_state(state) };
    // SAFETY: `c` is NULL or the instance fmi2Instantiate returned (see with_instance).
    unsafe { with_instance(c, Function::FreeFMUstate, body) }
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
    // SAFETY: forwarded contract.
    let body = |instance: &mut dyn Component| unsafe { instance.serialized_size(state, size) };
    // SAFETY: `c` is NULL or the instance fmi2Instantiate returned (see with_instance).
    unsafe { with_instance(c, Function::SerializedFMUstateSize, body) }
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
    // SAFETY: forwarded contract.
    let body = |instance: &mut dyn Component| unsafe { instance.serialize(state, bytes, size) };
    // SAFETY: `c` is NULL or the instance fmi2Instantiate returned (see with_instance).
    unsafe { with_instance(c, Function::SerializeFMUstate, body) }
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
    // SAFETY: forwarded contract.
    let body = |instance: &mut dyn Component| unsafe { instance.deserialize(bytes, size, state) };
    // SAFETY: `c` is NULL or the instance fmi2Instantiate returned (see with_instance).
    unsafe { with_instance(c, Function::DeSerializeFMUstate, body) }
}
