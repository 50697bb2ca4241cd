//! A measured road surface from an ASAM OpenCRG file (`.crg`), read by ASAM's own C library
//! (`vendor/opencrg`, Apache 2.0, built by `build.rs`): heights `z(u, v)` over the reference
//! line's length `u` and the lateral position `v`, with the file's modifiers and options applied
//! as the library applies them (its `crgEvaluv2z`); the default modifiers put z = 0 where the
//! reference line starts.
//!
//! The library keeps its data sets in process-wide tables and reports through one process-wide
//! message callback, so every call into it holds [`LIBRARY`]; its messages are collected while
//! the lock is held and returned with a refusal. It reads a damaged binary block without
//! complaint (a file whose line endings were converted reads as heights of ±2.5e38 m) and an
//! unknown data format as another, so those are checked here first: the format one of the four,
//! the binary block whole 80-byte records with values for the grid and the last record's rest
//! padded with NaN, as the format prescribes.

use crate::model::track::{Beyond, TrackProfile};
use std::cell::RefCell;
use std::ffi::{c_char, c_int, CStr, CString};
use std::path::Path;
use std::sync::Mutex;

/// Held for every call into the library.
static LIBRARY: Mutex<()> = Mutex::new(());

thread_local! {
    /// The library's messages while this thread holds [`LIBRARY`].
    static MESSAGES: RefCell<Vec<String>> = const { RefCell::new(Vec::new()) };
}

/// The library's fatal errors and warnings (`dCrgMsgLevelWarn`), not its notices.
const MESSAGE_LEVEL_WARN: c_int = 2;
/// Modifiers of a data set: the reference point's lateral position, absolute (m) or as a fraction
/// of the road's width.
const MODIFIER_REF_POINT_V: u32 = 29;
const MODIFIER_REF_POINT_V_FRACTION: u32 = 30;
/// The other modifiers that place the reference point (`dCrgModRefPointU`, `...UFrac`, `...X`,
/// `...Y`, `...Z`, `...Phi`): with any of them set the library moves the surface by its
/// reference point.
const MODIFIERS_REF_POINT_ELSE: [u32; 6] = [32, 33, 35, 36, 37, 38];
/// Option of a contact point: what happens beyond the data in `u` / in `v`.
const OPTION_BORDER_MODE_U: u32 = 1;
const OPTION_BORDER_MODE_V: u32 = 2;
/// Options of a contact point: the height added beyond the data in `u`, and the lengths over
/// which the data blend in and out at the borders.
const OPTION_BORDER_OFFSET_U: u32 = 5;
const OPTION_SMOOTH_U_BEGIN: u32 = 7;
const OPTION_SMOOTH_U_END: u32 = 8;

extern "C" {
    fn crgMsgSetLevel(level: c_int);
    fn crgMsgSetCallback(callback: extern "C" fn(c_int, *mut c_char) -> c_int);
    fn crgLoaderReadFile(filename: *const c_char) -> c_int;
    fn crgCheck(data_set: c_int) -> c_int;
    fn crgDataSetModifiersApply(data_set: c_int);
    fn crgDataSetModifierSetDouble(data_set: c_int, modifier: u32, value: f64) -> c_int;
    fn crgDataSetModifierGetDouble(data_set: c_int, modifier: u32, value: *mut f64) -> c_int;
    fn crgDataSetRelease(data_set: c_int) -> c_int;
    fn crgDataSetGetURange(data_set: c_int, u_min: *mut f64, u_max: *mut f64) -> c_int;
    fn crgDataSetGetVRange(data_set: c_int, v_min: *mut f64, v_max: *mut f64) -> c_int;
    fn crgDataSetGetIncrements(data_set: c_int, u_inc: *mut f64, v_inc: *mut f64) -> c_int;
    fn crgContactPointCreate(data_set: c_int) -> c_int;
    fn crgContactPointDelete(contact_point: c_int) -> c_int;
    fn crgContactPointOptionSetInt(contact_point: c_int, option: u32, value: c_int) -> c_int;
    fn crgContactPointOptionGetInt(contact_point: c_int, option: u32, value: *mut c_int) -> c_int;
    fn crgContactPointOptionGetDouble(contact_point: c_int, option: u32, value: *mut f64) -> c_int;
    fn crgEvaluv2z(contact_point: c_int, u: f64, v: f64, z: *mut f64) -> c_int;
}

/// Collects a message of the library's (called by it, under [`LIBRARY`]).
extern "C" fn collect_message(_level: c_int, message: *mut c_char) -> c_int {
    if message.is_null() {
        return 0;
    }
    // SAFETY: the library passes its own NUL-terminated buffer of at most 1024 bytes.
    let text = unsafe { CStr::from_ptr(message) }.to_string_lossy();
    let text = text.trim().to_string();
    // (A panic must not unwind into C: `try_with` and `try_borrow_mut` do not panic.)
    let _ = MESSAGES.try_with(|messages| {
        if let Ok(mut messages) = messages.try_borrow_mut() {
            messages.push(text);
        }
    });
    0
}

/// Runs `f` with the library to itself and its messages collected; returns what `f` returns
/// and the messages.
fn with_library<T>(f: impl FnOnce() -> T) -> (T, Vec<String>) {
    // A panic while the lock was held left no half-made data set behind: the tables are the
    // library's, each call complete or refused.
    let _guard = LIBRARY
        .lock()
        .unwrap_or_else(|poisoned| poisoned.into_inner());
    MESSAGES.with(|messages| messages.borrow_mut().clear());
    // SAFETY: plain setters of the library's message level and callback, called with the lock
    // held; the callback is a function of this module that never unwinds.
    unsafe {
        crgMsgSetLevel(MESSAGE_LEVEL_WARN);
        crgMsgSetCallback(collect_message);
    }
    let value = f();
    let messages = MESSAGES.with(|messages| std::mem::take(&mut *messages.borrow_mut()));
    (value, messages)
}

/// What happens to the surface beyond the data, in `u` or in `v` (OpenCRG's border modes).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BorderMode {
    /// Height 0 beyond the data.
    Zero = 1,
    /// The height at the border, kept.
    Keep = 2,
    /// The data repeated.
    Repeat = 3,
    /// The data mirrored at each border.
    Reflect = 4,
}

impl BorderMode {
    /// The mode of OpenCRG's code (`road.border`'s 1 to 4), `None` for another.
    pub fn from_code(code: i32) -> Option<Self> {
        match code {
            1 => Some(BorderMode::Zero),
            2 => Some(BorderMode::Keep),
            3 => Some(BorderMode::Repeat),
            4 => Some(BorderMode::Reflect),
            _ => None,
        }
    }
}

/// A road surface read from an OpenCRG file.
#[derive(Debug)]
pub struct RoadSurface {
    data_set: c_int,
    contact_point: c_int,
    /// The reference line's length coordinate covered by the data, m.
    pub u_range_m: (f64, f64),
    /// The lateral positions covered by the data (right negative), m.
    pub v_range_m: (f64, f64),
    /// The grid's spacing in `u` and in `v`, m.
    pub increments_m: (f64, f64),
}

impl RoadSurface {
    /// Reads the file at `path` (any of OpenCRG's four data formats) and applies its modifiers;
    /// a file that cannot be read, or that the library refuses, or whose binary block is
    /// damaged, is refused with a message naming it and what is wrong.
    pub fn open(path: &Path) -> Result<Self, String> {
        let shown = path.display();
        let bytes =
            std::fs::read(path).map_err(|e| format!("cannot read the road file {shown}: {e}"))?;
        check_data_block(&bytes)
            .map_err(|why| format!("the road file {shown} is refused: {why}"))?;
        let name = CString::new(path.as_os_str().to_string_lossy().as_bytes())
            .map_err(|_| format!("the road file's path {shown} contains a NUL character"))?;
        let (opened, messages) = with_library(|| {
            // SAFETY: `name` is NUL-terminated and outlives the call; the lock is held.
            let data_set = unsafe { crgLoaderReadFile(name.as_ptr()) };
            if data_set <= 0 {
                return Err("the OpenCRG library could not read it");
            }
            // SAFETY: `data_set` is the data set just read; the out-value is valid; the lock is
            // held.
            unsafe {
                // The reference point, which the modifiers move to z = 0, on the reference line
                // (v = 0) where the modifiers place it but not in v: the library's check would
                // otherwise put it at the road's right edge (fraction 0), which its own
                // documentation and pycrg (whose sequence skips the check) do not. Where no
                // modifier places it (a file's own $ROAD_CRG_MODS without one), the surface is
                // not moved by it, and nothing is added.
                let mut placed = 0.0;
                let mut is_set = |modifier: u32| {
                    crgDataSetModifierGetDouble(data_set, modifier, &mut placed) != 0
                };
                let placed_in_v =
                    is_set(MODIFIER_REF_POINT_V) || is_set(MODIFIER_REF_POINT_V_FRACTION);
                let placed_else = MODIFIERS_REF_POINT_ELSE.into_iter().any(&mut is_set);
                if placed_else && !placed_in_v {
                    crgDataSetModifierSetDouble(data_set, MODIFIER_REF_POINT_V, 0.0);
                }
                if crgCheck(data_set) == 0 {
                    crgDataSetRelease(data_set);
                    return Err("the OpenCRG library found its data inconsistent");
                }
                crgDataSetModifiersApply(data_set);
                let contact_point = crgContactPointCreate(data_set);
                if contact_point < 0 {
                    crgDataSetRelease(data_set);
                    return Err("the OpenCRG library could not evaluate it");
                }
                let (mut u_min, mut u_max, mut v_min, mut v_max) = (0.0, 0.0, 0.0, 0.0);
                let (mut u_inc, mut v_inc) = (0.0, 0.0);
                crgDataSetGetURange(data_set, &mut u_min, &mut u_max);
                crgDataSetGetVRange(data_set, &mut v_min, &mut v_max);
                crgDataSetGetIncrements(data_set, &mut u_inc, &mut v_inc);
                Ok(Self {
                    data_set,
                    contact_point,
                    u_range_m: (u_min, u_max),
                    v_range_m: (v_min, v_max),
                    increments_m: (u_inc, v_inc),
                })
            }
        });
        opened.map_err(|why| {
            let said = if messages.is_empty() {
                String::new()
            } else {
                format!(" (it says: {})", messages.join("; "))
            };
            format!("the road file {shown} is refused: {why}{said}")
        })
    }

    /// Sets what the surface is beyond the data in `u` and in `v` (overriding the file's
    /// `$ROAD_CRG_OPTS`).
    pub fn set_border_modes(&mut self, u: BorderMode, v: BorderMode) {
        self.set_options(&[(OPTION_BORDER_MODE_U, u), (OPTION_BORDER_MODE_V, v)]);
    }

    /// Sets what the surface is beyond the data in `u` (overriding the file's
    /// `$ROAD_CRG_OPTS`; its mode in `v` stays).
    pub fn set_border_mode_u(&mut self, u: BorderMode) {
        self.set_options(&[(OPTION_BORDER_MODE_U, u)]);
    }

    /// Sets the contact point's border-mode `options`, in one hold of the library.
    fn set_options(&mut self, options: &[(u32, BorderMode)]) {
        let contact_point = self.contact_point;
        with_library(|| {
            for &(option, mode) in options {
                // SAFETY: the contact point is this surface's; the lock is held.
                unsafe {
                    crgContactPointOptionSetInt(contact_point, option, mode as c_int);
                }
            }
        });
    }

    /// The height at `(u, v)`, m, as the library evaluates it (bilinear in the grid, the
    /// reference line's slope and banking and the border modes applied); an error where the
    /// library declines (beyond the data with no border mode).
    pub fn height_m(&self, u_m: f64, v_m: f64) -> Result<f64, String> {
        self.heights_m(&[(u_m, v_m)]).map(|heights| heights[0])
    }

    /// [`Self::height_m`] at each of `points` (u, v), in one hold of the library.
    fn heights_m(&self, points: &[(f64, f64)]) -> Result<Vec<f64>, String> {
        let contact_point = self.contact_point;
        let (evaluated, messages) = with_library(|| {
            points
                .iter()
                .map(|&(u_m, v_m)| {
                    let mut z = 0.0;
                    // SAFETY: the contact point is this surface's; `z` is a valid f64; the
                    // lock is held.
                    let evaluated = unsafe { crgEvaluv2z(contact_point, u_m, v_m, &mut z) };
                    if evaluated == 0 {
                        Err((u_m, v_m))
                    } else {
                        Ok(z)
                    }
                })
                .collect::<Result<Vec<f64>, (f64, f64)>>()
        });
        evaluated.map_err(|(u_m, v_m)| {
            format!(
                "the road surface has no height at u = {u_m} m, v = {v_m} m{}",
                if messages.is_empty() {
                    String::new()
                } else {
                    format!(" ({})", messages.join("; "))
                }
            )
        })
    }
}

impl RoadSurface {
    /// The track at the lateral position `v_m`: the heights of the grid's rows there (with the
    /// reference line's slope and banking and the modifiers, as the library evaluates them),
    /// linear between the rows as the library's bilinear interpolation is along a constant `v`,
    /// and the border mode and offset in `u` of the file's options (or of
    /// [`Self::set_border_modes`]). Refused for a `v` outside the road's width and for smoothing
    /// zones at the borders (heights there are not linear between rows).
    pub fn track(&self, v_m: f64) -> Result<TrackProfile, String> {
        let (right, left) = self.v_range_m;
        if !(right..=left).contains(&v_m) {
            return Err(format!(
                "the lateral position v = {v_m} m is outside the road's width, {right} to {left} m"
            ));
        }
        let contact_point = self.contact_point;
        let ((mode, offset_m, smoothing_m), _) = with_library(|| {
            let (mut mode, mut offset_m) = (BorderMode::Keep as c_int, 0.0);
            let (mut begin_m, mut end_m) = (0.0, 0.0);
            // SAFETY: the contact point is this surface's; the out-values are valid; the lock
            // is held. An option never set keeps the value given (the library's defaults).
            unsafe {
                crgContactPointOptionGetInt(contact_point, OPTION_BORDER_MODE_U, &mut mode);
                crgContactPointOptionGetDouble(
                    contact_point,
                    OPTION_BORDER_OFFSET_U,
                    &mut offset_m,
                );
                crgContactPointOptionGetDouble(contact_point, OPTION_SMOOTH_U_BEGIN, &mut begin_m);
                crgContactPointOptionGetDouble(contact_point, OPTION_SMOOTH_U_END, &mut end_m);
            }
            (mode, offset_m, begin_m.abs() + end_m.abs())
        });
        if smoothing_m > 0.0 {
            return Err(format!(
                "its options blend the heights in and out over {smoothing_m} m at the borders, which this FMU does not follow"
            ));
        }
        let beyond = match mode {
            1 => Beyond::Zero,
            2 => Beyond::Keep,
            3 => Beyond::Repeat,
            4 => Beyond::Reflect,
            other => {
                return Err(format!(
                    "its border mode in u is {other} (no height beyond the data), where the road must go on"
                ))
            }
        };
        let (first_u_m, last_u_m) = self.u_range_m;
        let spacing_m = self.increments_m.0;
        let rows = ((last_u_m - first_u_m) / spacing_m).round() as usize + 1;
        let points: Vec<(f64, f64)> = (0..rows)
            .map(|k| {
                let u_m = if k + 1 == rows {
                    last_u_m
                } else {
                    first_u_m + k as f64 * spacing_m
                };
                (u_m, v_m)
            })
            .collect();
        let heights_m = self.heights_m(&points)?;
        TrackProfile::new(first_u_m, spacing_m, heights_m, beyond, offset_m)
    }
}

impl Drop for RoadSurface {
    fn drop(&mut self) {
        let (contact_point, data_set) = (self.contact_point, self.data_set);
        with_library(|| {
            // SAFETY: both are this surface's and released once, here; the lock is held.
            unsafe {
                crgContactPointDelete(contact_point);
                crgDataSetRelease(data_set);
            }
        });
    }
}

/// The binary formats' record: 80 bytes of 20 big-endian f32 (KRBI) or 10 f64 (KDBI).
const RECORD_BYTES: usize = 80;

/// Checks the data format the header names (the library reads an unknown one as some other)
/// and the data block of a binary file (KRBI, KDBI) against its header: whole records, values
/// for every grid row of every channel, the rest of the last record NaN. The text formats'
/// (LRFI, LDFI) data are the library's to check.
fn check_data_block(bytes: &[u8]) -> Result<(), String> {
    let Some(separator) = find_line_starting(bytes, b"$$$$") else {
        return Ok(()); // no data block: the library says what is missing
    };
    let header = String::from_utf8_lossy(&bytes[..separator]);
    let format = header
        .lines()
        .find_map(|line| line.trim_start().strip_prefix("#:"))
        .map(|rest| {
            rest.split_whitespace()
                .next()
                .unwrap_or("")
                .to_ascii_uppercase()
        });
    // (KRBI is the format's default where the header names none.)
    let value_bytes = match format.as_deref().unwrap_or("KRBI") {
        "KRBI" => 4,
        "KDBI" => 8,
        "LRFI" | "LDFI" => return Ok(()),
        unknown => {
            return Err(format!(
                "its data format #:{unknown} is none of OpenCRG's LRFI, LDFI, KRBI and KDBI"
            ))
        }
    };
    let block_start = bytes[separator..]
        .iter()
        .position(|&b| b == b'\n')
        .map_or(bytes.len(), |at| separator + at + 1);
    let block = &bytes[block_start..];
    if !block.len().is_multiple_of(RECORD_BYTES) {
        return Err(format!(
            "its binary block is {} bytes, not a whole number of {RECORD_BYTES}-byte records (cut short, or converted as text)",
            block.len()
        ));
    }
    let channels = header
        .lines()
        .filter(|line| line.trim_start().starts_with("D:"))
        .count();
    let rows = grid_rows(&header);
    let values = block.len() / value_bytes;
    if let Some(rows) = rows {
        let needed = rows * channels;
        if values < needed {
            return Err(format!(
                "its binary block holds {values} values, fewer than the {needed} of {rows} rows of {channels} channels"
            ));
        }
        let per_record = RECORD_BYTES / value_bytes;
        if values - needed >= per_record {
            return Err(format!(
                "its binary block holds {values} values, more records than the {needed} of {rows} rows of {channels} channels fill"
            ));
        }
        let padding = &block[needed * value_bytes..];
        let all_nan = padding.chunks_exact(value_bytes).all(|value| {
            if value_bytes == 4 {
                f32::from_be_bytes([value[0], value[1], value[2], value[3]]).is_nan()
            } else {
                let mut eight = [0u8; 8];
                eight.copy_from_slice(value);
                f64::from_be_bytes(eight).is_nan()
            }
        });
        if !all_nan {
            return Err("the rest of its last binary record is not padded with NaN".to_string());
        }
    }
    Ok(())
}

/// The number of grid rows the header's `u` range and increment give (`None` where it does
/// not say: the library then counts them from the data).
fn grid_rows(header: &str) -> Option<usize> {
    let value = |key: &str| {
        header.lines().find_map(|line| {
            let line = line.split('!').next()?;
            let (name, value) = line.split_once('=')?;
            name.trim()
                .eq_ignore_ascii_case(key)
                .then(|| value.trim().parse::<f64>().ok())
                .flatten()
        })
    };
    let (start, end, increment) = (
        value("REFERENCE_LINE_START_U")?,
        value("REFERENCE_LINE_END_U")?,
        value("REFERENCE_LINE_INCREMENT")?,
    );
    let rows = ((end - start) / increment).round() + 1.0;
    (rows.is_finite() && rows >= 1.0).then_some(rows as usize)
}

/// Where the first line that starts with `prefix` begins.
fn find_line_starting(bytes: &[u8], prefix: &[u8]) -> Option<usize> {
    let mut at = 0;
    while at < bytes.len() {
        if bytes[at..].starts_with(prefix) {
            return Some(at);
        }
        at += bytes[at..].iter().position(|&b| b == b'\n')? + 1;
    }
    None
}
