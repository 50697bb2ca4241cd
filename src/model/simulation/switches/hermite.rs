//! The cubic Hermite interpolant of a switching function's values and rates at both ends of an
//! interval: whether it can dip below 0 inside (a change and a change back), where it first
//! crosses 0, and where it is lowest.

/// The coefficients `(a, b)` of `s²` and `s³` of the cubic Hermite interpolant
/// `p(s) = p0 + m0 s + a s² + b s³` of the values `p0`, `p1` and the slopes `m0`, `m1` (per
/// unit `s`) at `s` = 0 and 1.
#[inline]
fn hermite_coefficients(p0: f64, m0: f64, p1: f64, m1: f64) -> (f64, f64) {
    (
        -3.0 * p0 - 2.0 * m0 + 3.0 * p1 - m1,
        2.0 * p0 + m0 - 2.0 * p1 + m1,
    )
}

/// That interpolant as a function of `s`.
#[inline]
fn hermite_cubic(p0: f64, m0: f64, p1: f64, m1: f64) -> impl Fn(f64) -> f64 {
    let (a, b) = hermite_coefficients(p0, m0, p1, m1);
    move |s| p0 + s * (m0 + s * (a + s * b))
}

/// Where on `s` in (0, 1) the cubic Hermite interpolant of the values `p0 >= 0`, `p1 < 0` and
/// the slopes `m0`, `m1` (per unit `s`) at its ends first falls below 0, to about 1e-12
/// (`None` if it does not inside: a value not finite).
pub(super) fn hermite_first_root(p0: f64, m0: f64, p1: f64, m1: f64) -> Option<f64> {
    let value = hermite_cubic(p0, m0, p1, m1);
    // The first of 16 intervals it falls below 0 in (the cubic turns at most twice), then
    // bisection inside it.
    const INTERVALS: u32 = 16;
    let (mut lo, mut hi) = (0.0, 1.0);
    for k in 1..=INTERVALS {
        let s = f64::from(k) / f64::from(INTERVALS);
        if value(s) < 0.0 {
            (lo, hi) = (f64::from(k - 1) / f64::from(INTERVALS), s);
            break;
        }
    }
    if value(hi) >= 0.0 || value(hi).is_nan() {
        return None;
    }
    for _ in 0..40 {
        let mid = 0.5 * (lo + hi);
        if value(mid) < 0.0 {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    Some(0.5 * (lo + hi))
}

/// Where on `s` in (0, 1) the cubic Hermite interpolant of the values `p0`, `p1` and the
/// slopes `m0`, `m1` (per unit `s`) at its ends dips below 0, if it does: its lowest point.
#[inline]
pub(super) fn hermite_dip(p0: f64, m0: f64, p1: f64, m1: f64) -> Option<f64> {
    if cannot_dip(p0, m0, p1, m1) {
        return None;
    }
    hermite_lowest(p0, m0, p1, m1)
}

/// Whether the cubic Hermite interpolant of [`hermite_dip`] surely stays above 0.
#[inline(always)]
pub(super) fn cannot_dip(p0: f64, m0: f64, p1: f64, m1: f64) -> bool {
    // p(s) = h00 p0 + h01 p1 + h10 m0 + h11 m1 with h00 + h01 = 1 (both in [0, 1]),
    // 0 <= h10 <= 4/27 and -4/27 <= h11 <= 0: a cubic that cannot reach 0 needs no roots
    // (the common case, a step far from any switch).
    p0.min(p1) > 4.0 / 27.0 * ((-m0).max(0.0) + m1.max(0.0))
}

/// [`hermite_dip`] where the bound cannot rule a dip out: the cubic's lowest point below 0.
#[inline(never)]
fn hermite_lowest(p0: f64, m0: f64, p1: f64, m1: f64) -> Option<f64> {
    let (a, b) = hermite_coefficients(p0, m0, p1, m1);
    let value = hermite_cubic(p0, m0, p1, m1);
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

    #[test]
    fn the_cubic_through_both_ends_gives_its_first_root() {
        // Symmetric from 1 to -1 with flat ends: the root is the middle.
        let s = hermite_first_root(1.0, 0.0, -1.0, 0.0).expect("a root");
        assert!((s - 0.5).abs() < 1e-11, "{s}");
        // A straight line from 0.3 to -0.7: the root at 0.3.
        let s = hermite_first_root(0.3, -1.0, -0.7, -1.0).expect("a root");
        assert!((s - 0.3).abs() < 1e-11, "{s}");
        // Below 0 early, back above, below again at the end: the first crossing.
        let (p0, m0, p1, m1) = (0.05, -2.0, -0.1, -3.0);
        let s = hermite_first_root(p0, m0, p1, m1).expect("a root");
        let p = hermite_cubic(p0, m0, p1, m1);
        assert!(p(s - 1e-9) > 0.0 && p(s + 1e-9) < 0.0, "{s}");
        assert!((0..1000).all(|k| p(k as f64 * s / 1000.0) >= 0.0));
        assert!((1..1000).any(|k| p(s + k as f64 * (1.0 - s) / 1000.0) > 0.0));
        assert_eq!(hermite_first_root(f64::NAN, 0.0, -1.0, 0.0), None);
    }
}
