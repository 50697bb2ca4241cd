//! Where a quarter car starts: at rest in static equilibrium on the road under its wheel.
//!
//! With its own body the whole corner rides on the road: `z2 = z1 = zg(0)`, no spring, stop or
//! tire carries more than its static load. Under an external body (`body.source` = 2) the top
//! mount is the body FMU's, which starts in its own static equilibrium at 0: the mount starts at
//! `z2 = 0` and the wheel where the strut and the tire balance on the initial road, so that the
//! strut's deflection is the body's displacement at the mount minus the wheel's from the first
//! instant, and the strut force the body feels at `t = 0` is the one that holds the wheel there.

use super::parameters::{StopContact, SuspensionParameters, TireContact};
use super::suspension::{BODY_DISPLACEMENT, STATES, WHEEL_DISPLACEMENT};

/// The most mode changes the search for the wheel's rest may make: each stop and the contact
/// change at most once on the way from the free modes (the balance is monotonic in `z1`).
const MOST_MODE_CHANGES: usize = 8;

/// A corner at rest: its suspension state `[z2', z2, z1', z1]` and the parameters in the modes
/// that state is in (an engaged stop, a tire in flight).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rest {
    /// `[z2', z2, z1', z1]`, m/s and m.
    pub x: [f64; STATES],
    /// The parameters in the modes of `x`.
    pub suspension: SuspensionParameters,
}

/// The corner at rest on a road at `zg0_m`: with its own body on it; under an external body
/// (`external_body`) with the top mount at 0 and the wheel where the strut and the tire
/// balance (`suspension`'s modes are the start's: the stroke is kept, the contact and the
/// stops follow the wheel).
pub fn at_rest(suspension: SuspensionParameters, zg0_m: f64, external_body: bool) -> Rest {
    let mut x = [0.0; STATES];
    if !external_body {
        x[BODY_DISPLACEMENT] = zg0_m;
        x[WHEEL_DISPLACEMENT] = zg0_m;
        return Rest { x, suspension };
    }
    let mut corner = suspension;
    for _ in 0..MOST_MODE_CHANGES {
        x[WHEEL_DISPLACEMENT] = balanced_wheel_m(&corner, zg0_m);
        let modes = modes_of(&corner, &x, zg0_m);
        if modes == corner {
            break;
        }
        corner = modes;
    }
    Rest {
        x,
        suspension: corner,
    }
}

/// How the wheel's rest under an external body moves with the road, `d z1 / d zg(0)`, in the
/// modes of `suspension` (the modes [`at_rest`] found): `kw / (ks + kw)` on the road with the
/// stops free, less with a stop engaged, 0 in flight.
pub fn wheel_rest_sensitivity(suspension: &SuspensionParameters) -> f64 {
    // The balance F(z1, zg) is affine in both: d z1 / d zg = -(dF/dzg) / (dF/dz1).
    let base = wheel_force_n(suspension, 0.0, 0.0);
    let per_wheel = wheel_force_n(suspension, 1.0, 0.0) - base;
    let per_road = wheel_force_n(suspension, 0.0, 1.0) - base;
    if per_wheel == 0.0 {
        0.0
    } else {
        -per_road / per_wheel
    }
}

/// The dynamic force on the wheel at rest with the top mount at 0 and the wheel at `z1_m`, N
/// (upward): the strut's, reversed, and the tire's in the corner's modes.
fn wheel_force_n(suspension: &SuspensionParameters, z1_m: f64, zg0_m: f64) -> f64 {
    let mut x = [0.0; STATES];
    x[WHEEL_DISPLACEMENT] = z1_m;
    -suspension.strut_force(&x, 0.0) - suspension.contact_dynamic_load(&x, zg0_m)
}

/// Where the wheel balances in the corner's current modes, m: each mode's force is affine in
/// `z1`, so its root is one secant through two points.
fn balanced_wheel_m(suspension: &SuspensionParameters, zg0_m: f64) -> f64 {
    // Two points a metre apart around the road: the force's slope is -(ks + stops + kw).
    let at_road = wheel_force_n(suspension, zg0_m, zg0_m);
    let slope = wheel_force_n(suspension, zg0_m + 1.0, zg0_m) - at_road;
    if slope == 0.0 {
        // In flight with no spring: the wheel hangs where it is (cannot happen with ks > 0).
        return zg0_m;
    }
    zg0_m - at_road / slope
}

/// The corner in the modes its state `x` on the road `zg0_m` is in: the tire in contact while
/// the linear tire's force is at least 0, each stop engaged past its clearance.
fn modes_of(
    suspension: &SuspensionParameters,
    x: &[f64; STATES],
    zg0_m: f64,
) -> SuspensionParameters {
    let mut corner = *suspension;
    if suspension.unilateral_tire {
        corner = corner.in_contact(if suspension.linear_tire_force_n(x, zg0_m) >= 0.0 {
            TireContact::Road
        } else {
            TireContact::Flight
        });
    }
    let engaged = |clearance_m: f64| {
        if clearance_m < 0.0 {
            StopContact::Engaged
        } else {
            StopContact::Free
        }
    };
    if suspension.has_bump_stop() {
        corner = corner.in_bump_stop(engaged(suspension.bump_stop_clearance_m(x)));
    }
    if suspension.has_rebound_stop() {
        corner = corner.in_rebound_stop(engaged(suspension.rebound_stop_clearance_m(x)));
    }
    corner
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::parameters::StopParameters;

    fn corner() -> SuspensionParameters {
        SuspensionParameters {
            stops: StopParameters::ASSUMED,
            unilateral_tire: true,
            ..SuspensionParameters::PAPER
        }
    }

    #[test]
    fn own_body_rides_on_the_road() {
        let rest = at_rest(corner(), 0.012, false);
        assert_eq!(rest.x, [0.0, 0.012, 0.0, 0.012]);
        assert_eq!(rest.suspension, corner());
    }

    #[test]
    fn under_an_external_body_the_wheel_balances_spring_and_tire() {
        // The closed form of the linear corner: ks z1 = kw (zg - z1).
        let p = corner();
        let (ks, kw) = (p.suspension_stiffness_n_per_m, p.tire_stiffness_n_per_m);
        for zg in [0.0, 0.01, -0.01, 0.0735] {
            let rest = at_rest(p, zg, true);
            let expected = kw * zg / (ks + kw);
            assert_eq!(rest.x[BODY_DISPLACEMENT], 0.0);
            assert!(
                (rest.x[WHEEL_DISPLACEMENT] - expected).abs() <= 1e-15 * (1.0 + expected.abs()),
                "{zg}: {} vs {expected}",
                rest.x[WHEEL_DISPLACEMENT]
            );
            assert_eq!(rest.suspension.modes, p.modes);
            let sensitivity = wheel_rest_sensitivity(&rest.suspension);
            assert!(
                (sensitivity - kw / (ks + kw)).abs() < 1e-15,
                "{sensitivity}"
            );
        }
    }

    #[test]
    fn a_road_far_above_the_mount_engages_the_bump_stop() {
        // Compression d = -z1 beyond 0.08 m: ks z1 + kb (z1 - 0.08) = kw (zg - z1).
        let p = corner();
        let (ks, kw) = (p.suspension_stiffness_n_per_m, p.tire_stiffness_n_per_m);
        let (kb, travel) = (
            p.stops.bump_stiffness_n_per_m,
            p.stops.compression_clearance_m,
        );
        let zg = 0.2;
        let rest = at_rest(p, zg, true);
        let expected = (kw * zg + kb * travel) / (ks + kb + kw);
        assert!((rest.x[WHEEL_DISPLACEMENT] - expected).abs() < 1e-15);
        assert!(expected > travel);
        assert_eq!(rest.suspension.modes.bump_stop, StopContact::Engaged);
        let sensitivity = wheel_rest_sensitivity(&rest.suspension);
        assert!(
            (sensitivity - kw / (ks + kb + kw)).abs() < 1e-15,
            "{sensitivity}"
        );
        // The balance holds in the modes found.
        let force = wheel_force_n(&rest.suspension, rest.x[WHEEL_DISPLACEMENT], zg);
        assert!(force.abs() < 1e-9, "{force}");
    }

    #[test]
    fn a_road_far_below_the_mount_leaves_the_wheel_hanging_on_the_strut() {
        // In flight the wheel hangs on the spring and the rebound stop: its dynamic load is
        // the static tire load it no longer carries.
        let p = corner();
        let zg = -0.6;
        let rest = at_rest(p, zg, true);
        assert_eq!(rest.suspension.modes.contact, TireContact::Flight);
        let force = wheel_force_n(&rest.suspension, rest.x[WHEEL_DISPLACEMENT], zg);
        assert!(force.abs() < 1e-9, "{force}");
        assert!(rest.suspension.linear_tire_force_n(&rest.x, zg) < 0.0);
        assert_eq!(wheel_rest_sensitivity(&rest.suspension), 0.0);
    }
}
