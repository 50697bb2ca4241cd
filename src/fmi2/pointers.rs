//! The importer's pointers, checked before anything behind them is trusted: instances and
//! saved states by their mark, arrays by their length and alignment. Each check maps a bad
//! pointer to a [`Failure`] with the argument's name.

use super::failure::Failure;

/// More elements than this in one array argument is taken as a corrupt count.
const MAX_ARRAY_LENGTH: usize = 1 << 24;

/// Whether `pointer` is non-NULL, aligned, and starts with `mark`: instances and saved states
/// are `repr(C)` with their mark as the first field, so a stray pointer is refused before
/// anything else in it is trusted. For a pointer already freed this is a heuristic: the mark
/// was cleared before the free, but the memory may since hold anything.
///
/// # Safety
/// `pointer` must be NULL or point to at least 8 readable bytes.
pub unsafe fn carries_mark(pointer: *mut std::ffi::c_void, mark: u64) -> bool {
    let first = pointer as *const u64;
    // SAFETY: non-NULL and aligned are checked first; the caller promises readable memory.
    !first.is_null() && first.is_aligned() && unsafe { *first } == mark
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
