//! Where things sit in the drives' augmented states, and the views of such a state: the
//! suspension's four states first, the road's after them, the ports' chains (actuator force,
//! an external body's top mount) where the layout has them, the Wk filter's states last.

use super::super::codec::Reader;
use super::super::comfort::{WkFilter, WK_STATES};
use super::super::outputs::View;
use super::super::parameters::{Modes, StopContact, SuspensionParameters, TireContact};
use super::super::suspension::{Ports, BODY_VELOCITY, STATES};
use super::values::Inputs;

/// The generated road's states after the suspension's: `[zn, bc, bs, ξ, hb]`, with `zn` the
/// filtered noise, `(bc, bs) = hb (cos θ, sin θ)` the bump's phase
/// `θ = 2π (x - start) / L`, `ξ` the held noise and `hb` half the bump height (0 outside the
/// bump); `zg = zn + hb - bc`.
pub(super) const GENERATED_ROAD_STATES: usize = 5;
/// `zn`.
pub(super) const ROAD_NOISE: usize = STATES;
/// `bc`.
pub(super) const BUMP_COS: usize = STATES + 1;
/// `bs`.
pub(super) const BUMP_SIN: usize = STATES + 2;
/// `ξ`.
pub(super) const NOISE_INPUT: usize = STATES + 3;
/// `hb`.
pub(super) const BUMP_HALF_HEIGHT: usize = STATES + 4;
/// The plain generated layout `[X, zn, bc, bs, ξ, hb, w]`: where its Wk filter begins.
pub(super) const PLAIN_GENERATED_WK: usize = STATES + GENERATED_ROAD_STATES;
/// The ported generated layout `[X, zn, bc, bs, ξ, hb, u, u', u'', a_top, j_top, 1, w]`: the
/// actuator force's chain `u` first, the unit state (see [`Ports::unit`]) last.
pub(super) const GENERATED_ACTUATOR: usize = PLAIN_GENERATED_WK;
/// The top mount's acceleration and jerk (external body), after the actuator's chain.
pub(super) const GENERATED_TOP_ACCELERATION: usize = GENERATED_ACTUATOR + 3;
/// The state held at 1 (the modes' constant forces), after the top mount's chain.
pub(super) const GENERATED_UNIT: usize = GENERATED_TOP_ACCELERATION + 2;
/// Where the ported generated layout's Wk filter begins.
pub(super) const PORTED_GENERATED_WK: usize = GENERATED_UNIT + 1;
/// The plain generated layout's size.
pub(super) const PLAIN_GENERATED_STATES: usize = PLAIN_GENERATED_WK + WK_STATES;
/// The ported generated layout's size.
pub(super) const PORTED_GENERATED_STATES: usize = PORTED_GENERATED_WK + WK_STATES;

/// The generated road `zg = zn + hb - bc` of a generated-road state (or its derivative).
#[inline]
pub(super) fn generated_road(y: &[f64]) -> f64 {
    y[ROAD_NOISE] + y[BUMP_HALF_HEIGHT] - y[BUMP_COS]
}

/// The view of an augmented state `y` (or of its time derivative) on the road displacement
/// `zg`, with the comfort filter's states from `wk_first`.
#[inline]
pub(super) fn view_in<'a>(
    suspension: &'a SuspensionParameters,
    wk: &'a WkFilter,
    y: &[f64],
    wk_first: usize,
    zg: f64,
    road_position_m: f64,
) -> View<'a> {
    View {
        suspension,
        wk,
        x: std::array::from_fn(|i| y[i]),
        w: std::array::from_fn(|i: usize| y[wk_first + i]),
        road_m: zg,
        road_position_m,
        actuator_n: 0.0,
        body_outputs: true,
        flight_load_n: suspension.flight_load_n(),
    }
}

/// Puts the actuator force's chain and, with an external body, the top mount's velocity and
/// its derivatives into an augmented state laid out with `ports`.
#[inline]
pub(super) fn set_ports(y: &mut [f64], ports: &Ports, inputs: &Inputs) {
    let u = &inputs.actuator_force_n;
    y[ports.actuator] = u.value;
    y[ports.actuator + 1] = u.rate;
    y[ports.actuator + 2] = u.acceleration;
    if ports.external_body {
        let v = &inputs.top_velocity_m_per_s;
        y[BODY_VELOCITY] = v.value;
        y[ports.top_acceleration] = v.rate;
        y[ports.top_acceleration + 1] = v.acceleration;
    }
}

/// `view` of the augmented state `y` (or its derivative) with the actuator force of `y`.
#[inline]
pub(super) fn with_ports<'a>(mut view: View<'a>, y: &[f64], ports: Option<&Ports>) -> View<'a> {
    if let Some(ports) = ports {
        view.actuator_n = y[ports.actuator];
        view.body_outputs = !ports.external_body;
    }
    view
}

/// Reads the modes a saved state holds and checks them against the instance's corner: a
/// switch it does not have cannot be in its other mode, and a mode with a constant force needs
/// a layout with the unit state (`has_unit`).
pub(super) fn read_modes(
    r: &mut Reader,
    suspension: &SuspensionParameters,
    has_unit: bool,
) -> Result<Modes, String> {
    let mut codes = [0u8; 4];
    for (code, label) in codes.iter_mut().zip(Modes::LABELS) {
        *code = r.u8(label)?;
    }
    let modes = Modes::from_codes(codes)?;
    let refusal = if modes.contact == TireContact::Flight && !suspension.unilateral_tire {
        Some("the tire in flight, but this instance's tire is linear (tire.contact = 2)")
    } else if modes.bump_stop == StopContact::Engaged && !suspension.has_bump_stop() {
        Some("the bump stop engaged, but this instance has none (bumpStop.stiffness = 0)")
    } else if modes.rebound_stop == StopContact::Engaged && !suspension.has_rebound_stop() {
        Some("the rebound stop engaged, but this instance has none (reboundStop.stiffness = 0)")
    } else if suspension.in_modes(modes).has_constant_force() && !has_unit {
        Some("a mode with a constant force (flight or a stop), but no unit state")
    } else {
        None
    };
    match refusal {
        Some(what) => Err(format!("the state has {what} (corrupt)")),
        None => Ok(modes),
    }
}

/// A saved state's unit state (see [`Ports::unit`]) must read back as 1: any other value would
/// scale the modes' constant forces.
pub(super) fn check_unit(value: f64) -> Result<(), String> {
    if value == 1.0 {
        Ok(())
    } else {
        Err(format!(
            "the state's unit state is {value}, not 1 (corrupt)"
        ))
    }
}
