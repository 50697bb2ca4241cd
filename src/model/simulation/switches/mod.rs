//! The corner's switches in an exact step: the asymmetric damper's stroke, the unilateral
//! tire's contact and the bump and rebound stops. Each combination of modes is a linear system
//! of its own, so a drive advances exactly within one; where a switching function changes sign
//! inside an advance, the time of the change is located on the exact trajectory (each trial
//! re-advances the drive from the start, `e^{M τ}` in closed form, read from the mode's table
//! over the advance: [`RoadDrive::set_table_span`]) to a few units in the last place of the
//! advance, the drive continues from it in the other mode, and so on. Every switch is continuous in the state:
//! the damper force `c v` is 0 at a change of stroke in both strokes, the tire's force is 0
//! at lift-off and landing, a stop's force is 0 at its clearance. No state jumps.
//!
//! The rooms, in the order a step meets them: `levels.rs`, the switching functions and their
//! forms (the test that the modes hold over an advance); `advance.rs`, the advance across
//! changes; `locate.rs`, the search that locates one change; `hermite.rs`, the cubic through
//! a function's values and rates at both ends of an interval, which both of them read.

mod advance;
mod hermite;
mod levels;
mod locate;

pub(super) use advance::SwitchAdvance;
pub(super) use levels::all_positive;
