//! FMU state operations of an instance of a known model, on the importer's pointers: get,
//! set, free, serialize and deserialize. The exports (`exports/fmu_state.rs`) reach them
//! through [`super::component::Component`]; the byte format is `saved_state.rs`'s.

use super::failure::{CallResult, Failure};
use super::instance::Instance;
use super::model::{Environment, Model};
use super::pointers::{carries_mark, input_slice, output_slice, output_value};
use super::saved_state::SavedState;
use super::state::Interface;
use super::types::*;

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

/// Stores `saved` where `state` points: over a live saved state there, else in a new one.
///
/// # Safety
/// `state` must be a valid pointer to an `fmi2FMUstate` (checked non-NULL by the caller).
unsafe fn store_state<M: Model>(state: *mut fmi2FMUstate, saved: SavedState<M>) {
    // SAFETY: `state` is writable; a previous value is reused only if it carries the mark.
    unsafe {
        match live_saved_state::<M>(*state) {
            Some(existing) => *existing = saved,
            None => *state = Box::into_raw(Box::new(saved)) as fmi2FMUstate,
        }
    }
}

/// The live saved state of model `M` behind `state`, or a refusal.
///
/// # Safety
/// As for `live_saved_state`.
unsafe fn saved_state<'a, M: Model>(state: fmi2FMUstate) -> Result<&'a SavedState<M>, Failure> {
    // SAFETY: forwarded contract; the mark is checked first.
    match unsafe { live_saved_state::<M>(state) } {
        // SAFETY: a live state of ours, not freed while the importer holds it.
        Some(pointer) => Ok(unsafe { &*pointer }),
        None => Err(Failure::error(format!(
            "the FMU state is NULL or not one made by this FMU's {} (fmi2GetFMUstate or fmi2DeSerializeFMUstate)",
            M::CONTRACT.model_identifier
        ))),
    }
}

/// `fmi2GetFMUstate` of an instance of `M`.
///
/// # Safety
/// `state` must point to an `fmi2FMUstate` (NULL or a previous state).
pub(crate) unsafe fn get<M: Model>(instance: &Instance<M>, state: *mut fmi2FMUstate) -> CallResult {
    // SAFETY: the importer's writable pointer.
    let _ = unsafe { output_value(state, "FMUstate")? };
    // SAFETY: checked non-NULL above.
    unsafe { store_state(state, instance.save()) };
    Ok(fmi2Status::fmi2OK)
}

/// `fmi2SetFMUstate` of an instance of `M`.
///
/// # Safety
/// `state` must be NULL or point to at least 8 readable bytes.
pub(crate) unsafe fn set<M: Model>(instance: &mut Instance<M>, state: fmi2FMUstate) -> CallResult {
    // SAFETY: the importer's state pointer, mark-checked.
    let saved = unsafe { saved_state::<M>(state)? }.clone();
    instance.restore(&saved)
}

/// `fmi2FreeFMUstate` of a state of `M`.
///
/// # Safety
/// `state` must point to an `fmi2FMUstate`.
pub(crate) unsafe fn free<M: Model>(state: *mut fmi2FMUstate) -> CallResult {
    // SAFETY: the importer's writable pointer.
    let slot = unsafe { output_value(state, "FMUstate")? };
    if slot.is_null() {
        return Ok(fmi2Status::fmi2OK);
    }
    // SAFETY: the importer's state pointer, mark-checked.
    match unsafe { live_saved_state::<M>(*slot) } {
        // SAFETY: a live state of ours: the mark is cleared before its box is dropped.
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
}

/// `fmi2SerializedFMUstateSize` of a state of `M`.
///
/// # Safety
/// `state` must be a saved state; `size` writable.
pub(crate) unsafe fn serialized_size<M: Model>(
    state: fmi2FMUstate,
    size: *mut usize,
) -> CallResult {
    // SAFETY: the importer's pointers, checked.
    let (saved, size) = unsafe { (saved_state::<M>(state)?, output_value(size, "size")?) };
    *size = saved.serialize().len();
    Ok(fmi2Status::fmi2OK)
}

/// `fmi2SerializeFMUstate` of a state of `M`.
///
/// # Safety
/// `state` must be a saved state; `bytes` must hold `size` bytes.
pub(crate) unsafe fn serialize<M: Model>(
    state: fmi2FMUstate,
    bytes: *mut fmi2Byte,
    size: usize,
) -> CallResult {
    // SAFETY: the importer's state pointer, mark-checked.
    let serialized = unsafe { saved_state::<M>(state)? }.serialize();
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
}

/// `fmi2DeSerializeFMUstate` into a state of `M`.
///
/// # Safety
/// `bytes` must hold `size` bytes; `state` must point to an `fmi2FMUstate`.
pub(crate) unsafe fn deserialize<M: Model>(
    bytes: *const fmi2Byte,
    size: usize,
    state: *mut fmi2FMUstate,
    interface: Interface,
    environment: &Environment,
) -> CallResult {
    // SAFETY: the importer's buffer and writable state pointer.
    let (input, _) = unsafe {
        (
            input_slice(bytes as *const u8, size, "serializedState")?,
            output_value(state, "FMUstate")?,
        )
    };
    let saved = SavedState::<M>::deserialize(input, interface, environment)
        .map_err(|e| Failure::error(format!("{e}; nothing changed")))?;
    // SAFETY: checked non-NULL above.
    unsafe { store_state(state, saved) };
    Ok(fmi2Status::fmi2OK)
}
