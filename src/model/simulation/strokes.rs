//! The asymmetric damper in an exact step. Each stroke (compression, rebound) is a linear
//! system of its own, so a drive advances exactly within one; where the deflection rate
//! `z2' - z1'` changes sign inside an advance, the time of the change is located on the exact
//! trajectory (each trial re-advances the drive from the start, `e^{M τ}` in closed form) to
//! a few units in the last place of the advance, the drive continues from it in the other
//! stroke, and so on. The damper force `c v` is 0 at the change in both strokes: no state
//! jumps, and the rates agree there.

use super::super::comfort::WkFilter;
use super::super::parameters::DamperStroke;
use super::super::suspension::{BODY_VELOCITY, WHEEL_VELOCITY};
use super::drive::RoadDrive;

/// The most stroke changes one advance locates per second of it (a vehicle's deflection
/// rate changes sign tens of times a second), beyond [`MOST_STROKE_CHANGES`]: a guard against
/// a search without end where the rate grazes 0. Past it the rest of the advance keeps its
/// stroke; both strokes' damper forces are then near 0.
const MOST_STROKE_CHANGES_PER_S: f64 = 1e5;

/// The stroke changes any advance may locate, however short.
const MOST_STROKE_CHANGES: f64 = 1e4;

/// The finest time a change is located to, s: below it the rounding of each trial's matrix
/// exponential (about 1e-15 m/s of deflection rate, at rates of change near 1 m/s²) decides
/// the side, not the trajectory.
const TIME_RESOLUTION_S: f64 = 1e-14;

/// The most trials that locate one change (Newton's steps need a handful; bisection alone
/// would reach the tolerance within about 60).
const MOST_TRIALS: usize = 100;

/// The deflection rate `z2' - z1'`, m/s, and its own rate `z2'' - z1''`, m/s², of the drive's
/// state in its current stroke.
pub(super) fn deflection_rates<D: RoadDrive>(d: &D) -> (f64, f64) {
    let y = d.state();
    let suspension = d.suspension();
    let ports = d.ports();
    let rate = y[BODY_VELOCITY] - y[WHEEL_VELOCITY];
    let actuator_n = ports.map_or(0.0, |p| y[p.actuator]);
    // The strut's force on the body; the wheel feels it reversed, and the tire.
    let strut_n = suspension.strut_force(y, actuator_n);
    let tire_n = suspension.tire_dynamic_load(y, d.road_of(y));
    let wheel_acceleration = (-strut_n - tire_n) / suspension.unsprung_mass_kg;
    let body_acceleration = match ports {
        Some(p) if p.external_body => y[p.top_acceleration],
        _ => strut_n / suspension.sprung_mass_kg,
    };
    (rate, body_acceleration - wheel_acceleration)
}

/// The rounding of the deflection rate `z2' - z1'` of the drive's state, m/s: units in the
/// last place of the velocities it is the difference of, times what a propagation adds.
fn rounding_m_per_s<D: RoadDrive>(d: &D) -> f64 {
    let y = d.state();
    1024.0 * f64::EPSILON * (y[BODY_VELOCITY].abs() + y[WHEEL_VELOCITY].abs())
}

/// Puts the drive in the stroke its state is about to move in (the sign of the deflection
/// rate, or of its rate where the first is 0); returns the rates in that stroke.
fn enter_stroke_ahead<D: RoadDrive>(d: &mut D) -> (f64, f64) {
    let rates = deflection_rates(d);
    let current = d.suspension().stroke;
    let ahead = DamperStroke::ahead(rates.0, rates.1, current);
    if ahead == current {
        return rates;
    }
    let suspension = d.suspension().in_stroke(ahead);
    d.set_suspension(suspension);
    deflection_rates(d)
}

/// Every drive advances with strokes (a method, so that a boxed drive calls it too).
pub(super) trait StrokeAdvance {
    /// [`RoadDrive::advance`] by `duration_s`, changing the damper's stroke wherever the
    /// deflection rate changes sign on the way.
    fn advance_with_strokes(&mut self, wk: &WkFilter, duration_s: f64, speed_m_per_s: f64);
}

impl<D: RoadDrive> StrokeAdvance for D {
    fn advance_with_strokes(&mut self, wk: &WkFilter, duration_s: f64, speed_m_per_s: f64) {
        if advance_with_strokes(self, wk, duration_s, speed_m_per_s) {
            // The search's transitions (trials, probes, the rest after a change) must not
            // become the base of a later step's (the cache makes a near step from a cached
            // one): a state restored here, without them, would step in other bits.
            self.forget_tables();
        }
    }
}

/// [`StrokeAdvance::advance_with_strokes`] of a drive; whether it searched (a probe or a
/// change).
fn advance_with_strokes<D: RoadDrive>(
    d: &mut D,
    wk: &WkFilter,
    duration_s: f64,
    speed_m_per_s: f64,
) -> bool {
    let mut searched = false;
    let mut left_s = duration_s;
    let most_changes = MOST_STROKE_CHANGES + MOST_STROKE_CHANGES_PER_S * duration_s;
    let mut changes = 0.0;
    loop {
        if changes >= most_changes {
            d.advance(wk, left_s, speed_m_per_s);
            return searched;
        }
        changes += 1.0;
        let (rate, acceleration) = enter_stroke_ahead(d);
        let stroke = d.suspension().stroke;
        // `h = sign · rate` is >= 0 while the stroke holds.
        let h = |d: &D| {
            let (rate, acceleration) = deflection_rates(d);
            (stroke.sign() * rate, stroke.sign() * acceleration)
        };
        let start = d.mark();
        let (h0, dh0) = (stroke.sign() * rate, stroke.sign() * acceleration);
        d.advance(wk, left_s, speed_m_per_s);
        let (h1, dh1) = h(d);
        let change_before_s = if h1 < 0.0 {
            Some((left_s, h1, dh1))
        } else {
            // Both ends in the stroke: a change and a change back inside the advance would
            // show as a dip of the cubic through both ends' values and rates. Look there.
            hermite_dip(h0, dh0 * left_s, h1, dh1 * left_s).and_then(|s| {
                searched = true;
                let end = d.mark();
                let probe_s = s * left_s;
                d.return_to(&start);
                d.advance(wk, probe_s, speed_m_per_s);
                let (value, rate) = h(d);
                if value < 0.0 {
                    Some((probe_s, value, rate))
                } else {
                    d.return_to(&end);
                    None
                }
            })
        };
        let Some((upper_s, h_upper, dh_upper)) = change_before_s else {
            return searched;
        };
        searched = true;
        // h(0) >= 0 > h(upper): the change is in between. Newton's steps from the bracket's
        // end nearer the root (each trial gives h and its rate), bisection where one would
        // leave the bracket or did not halve it; to a few units in the last place of the
        // advance, or the time resolution.
        let tolerance_s = (4.0 * f64::EPSILON * duration_s).max(TIME_RESOLUTION_S);
        let mut lo = (0.0, h0, dh0);
        let mut hi = (upper_s, h_upper, dh_upper);
        let mut past_change = d.mark();
        let mut last_width_s = f64::INFINITY;
        let mut stalls = 0;
        for _ in 0..MOST_TRIALS {
            if hi.0 - lo.0 <= tolerance_s {
                break;
            }
            let newton = |(t, value, rate): (f64, f64, f64)| t - value / rate;
            // Newton's correction at the end past the change: below the tolerance, that end
            // is the change to within it. Where the deflection rate there is down to the
            // rounding of its two velocities, no trial can tell the sides apart any better.
            let rounding = rounding_m_per_s(d);
            if (newton(hi) - hi.0).abs() <= tolerance_s
                || -hi.1 <= rounding
                || hi.0 - lo.0 <= 2.0 * rounding / hi.2.abs()
            {
                break;
            }
            let nearer = if hi.1.abs() < lo.1.abs() { hi } else { lo };
            let inside = |t: f64| t > lo.0 && t < hi.0;
            let width_s = hi.0 - lo.0;
            // Bisection where Newton's step leaves the bracket, or where two trials in a row
            // did not halve it (noise in the last digits): the bracket then shrinks.
            let newton_s = newton(nearer);
            let before_s = (newton(lo) - lo.0).abs();
            let trial_s = if lo.1 <= rounding || before_s <= tolerance_s {
                // Converged from before the change: just past it, for a state in the other
                // stroke.
                (lo.0 + 2.0 * before_s.max(tolerance_s)).min(0.5 * (lo.0 + hi.0))
            } else if (width_s <= 0.5 * last_width_s || stalls < 2) && inside(newton_s) {
                newton_s
            } else {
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
            d.return_to(&start);
            d.advance(wk, trial_s, speed_m_per_s);
            let (value, rate) = h(d);
            // (A rate of exactly 0 is the change itself: the stroke ahead follows its rate.)
            if value <= 0.0 {
                hi = (trial_s, value, rate);
                past_change = d.mark();
            } else {
                lo = (trial_s, value, rate);
            }
        }
        // Continue from the first time found past the change, in the other stroke.
        d.return_to(&past_change);
        let hi_s = hi.0;
        let other = d.suspension().in_stroke(stroke.other());
        d.set_suspension(other);
        left_s -= hi_s;
        if left_s <= 0.0 {
            return searched;
        }
    }
}

/// Where on `s` in (0, 1) the cubic Hermite interpolant of the values `p0`, `p1` and the
/// slopes `m0`, `m1` (per unit `s`) at its ends dips below 0, if it does: its lowest point.
fn hermite_dip(p0: f64, m0: f64, p1: f64, m1: f64) -> Option<f64> {
    // p(s) = p0 + m0 s + a s² + b s³.
    let a = -3.0 * p0 - 2.0 * m0 + 3.0 * p1 - m1;
    let b = 2.0 * p0 + m0 - 2.0 * p1 + m1;
    let value = |s: f64| p0 + s * (m0 + s * (a + s * b));
    // p'(s) = m0 + 2 a s + 3 b s².
    let mut lowest: Option<(f64, f64)> = None;
    let mut consider = |s: f64| {
        if s > 0.0 && s < 1.0 {
            let v = value(s);
            if v < 0.0 && lowest.is_none_or(|(_, low)| v < low) {
                lowest = Some((s, v));
            }
        }
    };
    if b == 0.0 {
        if a != 0.0 {
            consider(-m0 / (2.0 * a));
        }
    } else {
        let discriminant = a * a - 3.0 * b * m0;
        if discriminant >= 0.0 {
            let root = discriminant.sqrt();
            consider((-a + root) / (3.0 * b));
            consider((-a - root) / (3.0 * b));
        }
    }
    lowest.map(|(s, _)| s)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_cubic_that_stays_above_zero_has_no_dip_and_one_that_crosses_twice_has() {
        // Positive at both ends, rising then falling: never below 0.
        assert_eq!(hermite_dip(1.0, 1.0, 1.0, -1.0), None);
        // Positive at both ends, falling steeply then rising: below 0 in between.
        let s = hermite_dip(0.1, -2.0, 0.1, 2.0).expect("a dip");
        assert!((s - 0.5).abs() < 1e-12, "{s}");
        // A straight line from 1 to 2.
        assert_eq!(hermite_dip(1.0, 1.0, 2.0, 1.0), None);
    }
}
