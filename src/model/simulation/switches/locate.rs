//! The search that locates the first change of a mode inside an advance, on the exact
//! trajectory: Newton's steps on the switching function that changes first, bisection where
//! they stall.

use super::super::drive::RoadDrive;
use super::hermite::hermite_first_root;
use super::levels::{probe, Level};
use crate::model::comfort::WkFilter;

/// The finest time a change is located to, s: below it the rounding of each trial's matrix
/// exponential (about 1e-15 m/s of deflection rate, at rates of change near 1 m/s²) decides
/// the side, not the trajectory.
const TIME_RESOLUTION_S: f64 = 1e-14;

/// The most trials that locate one change (Newton's steps need a handful; bisection alone
/// would reach the tolerance within about 60).
const MOST_TRIALS: usize = 100;

/// Locates the first change in `(0, upper_s)` of an advance from `start` (where every active
/// function is >= 0; at `upper_s`, where the drive is, one is past its change), and leaves
/// the drive at the first trial found past it; returns that trial's time into the advance, s.
///
/// The function that changes first, `F`, is >= 0 before the change and < 0 past it. Newton's
/// steps on `F` from the bracket's end nearer its root (each trial gives `F` and its rate),
/// bisection where one would leave the bracket or did not halve it; to a few units in the last
/// place of the advance `duration_s`, or the time resolution. Each trial sorts the bracket by
/// every function (one that changes earlier than `F` takes its place).
pub(super) fn locate<D: RoadDrive>(
    d: &mut D,
    wk: &WkFilter,
    speed: f64,
    start: &D::Mark,
    upper_s: f64,
    duration_s: f64,
) -> f64 {
    let tolerance_s = (4.0 * f64::EPSILON * duration_s).max(TIME_RESOLUTION_S);
    let mut hi = (upper_s, probe(d, speed));
    // The drive's state at `hi`.
    let mut past_change = d.mark();
    d.return_to(start);
    let mut lo = (0.0, probe(d, speed));
    let mut last_width_s = f64::INFINITY;
    let mut stalls = 0;
    let newton = |(t, level): (f64, Level)| t - level.value / level.rate;
    for _ in 0..MOST_TRIALS {
        if hi.0 - lo.0 <= tolerance_s {
            break;
        }
        let changing = lo.1.first_change(&hi.1);
        let before = (lo.0, lo.1.levels[changing]);
        let after = (hi.0, hi.1.levels[changing]);
        // Newton's correction at the end past the change: below the tolerance, that end is
        // the change to within it. Where the function there is down to its rounding, no
        // trial can tell the sides apart any better.
        let rounding = hi.1.roundings[changing];
        if (newton(after) - hi.0).abs() <= tolerance_s
            || -after.1.value <= rounding
            || hi.0 - lo.0 <= 2.0 * rounding / after.1.rate.abs()
        {
            break;
        }
        let nearer = if after.1.value.abs() < before.1.value.abs() {
            after
        } else {
            before
        };
        let inside = |t: f64| t > lo.0 && t < hi.0;
        let width_s = hi.0 - lo.0;
        let newton_s = newton(nearer);
        let before_s = (newton(before) - lo.0).abs();
        let approaching = before.1.value <= lo.1.roundings[changing] || before_s <= tolerance_s;
        let just_past = approaching && before.1.rate < 0.0;
        // The first trial: the root of the cubic through both ends' values and rates, which
        // sees a function that turns inside the bracket, where Newton's line from an end
        // does not.
        let cubic_s = (last_width_s == f64::INFINITY)
            .then(|| {
                hermite_first_root(
                    before.1.value,
                    before.1.rate * width_s,
                    after.1.value,
                    after.1.rate * width_s,
                )
            })
            .flatten()
            .map(|s| lo.0 + s * width_s);
        let trial_s = if just_past {
            // Converged from before the change: just past it, for a state in the other mode.
            // (A function resting at 0 is not approaching: bisection finds where it leaves.)
            (lo.0 + 2.0 * before_s.max(tolerance_s)).min(0.5 * (lo.0 + hi.0))
        } else if let Some(cubic_s) = cubic_s.filter(|&t| inside(t)) {
            cubic_s
        } else if (width_s <= 0.5 * last_width_s || stalls < 2) && inside(newton_s) {
            newton_s
        } else {
            // Newton's step leaves the bracket, or two trials in a row did not halve it
            // (noise in the last digits): bisection shrinks it.
            0.5 * (lo.0 + hi.0)
        };
        stalls = if width_s <= 0.5 * last_width_s {
            0
        } else {
            stalls + 1
        };
        last_width_s = width_s;
        if !inside(trial_s) {
            break;
        }
        // (Each trial reads the mode's table over the advance: no exponential of its own.)
        d.return_to(start);
        d.advance(wk, trial_s, speed);
        let found = probe(d, speed);
        if found.past_change() {
            hi = (trial_s, found);
            past_change = d.mark();
        } else {
            lo = (trial_s, found);
        }
    }
    d.return_to(&past_change);
    hi.0
}
