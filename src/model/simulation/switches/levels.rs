//! The switching functions of the corner's switches and their levels (value and rate, signed
//! by the mode: >= 0 while it holds), read from the corner's forms; the test that the modes hold
//! between two instants.

use super::super::drive::RoadDrive;
use super::hermite::{cannot_dip, hermite_dip};
use crate::model::parameters::{SuspensionParameters, TwoModes};
use crate::model::suspension::{
    BODY_DISPLACEMENT, BODY_VELOCITY, WHEEL_DISPLACEMENT, WHEEL_VELOCITY,
};

/// A switch between two of the corner's modes, with its switching function.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Switch {
    /// The damper's stroke: the deflection rate `z2' - z1'`, m/s.
    Stroke,
    /// The tire's contact: the linear tire's force `tire.staticLoad - kw (z1 - zg)`, N.
    Contact,
    /// The bump stop: its clearance left, `z2 - z1 + travelLimit`, m.
    BumpStop,
    /// The rebound stop: its clearance left, `reboundLimit - (z2 - z1)`, m.
    ReboundStop,
}

/// Every switch, in the order a mode change is entered (the contact and the stops first: they
/// change the accelerations, which the stroke's rate sees).
pub(super) const SWITCHES: [Switch; 4] = [
    Switch::Contact,
    Switch::BumpStop,
    Switch::ReboundStop,
    Switch::Stroke,
];

/// A switching function at one instant, signed by its mode: >= 0 while the mode holds.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Level {
    /// The function times the mode's sign.
    pub(super) value: f64,
    /// Its time derivative, per second.
    pub(super) rate: f64,
}

/// Every switching function at one instant of a change's search, with the rounding of each
/// value (in its unit): below its rounding no trial can tell a function's sides apart.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Probe {
    pub(super) levels: Levels,
    pub(super) roundings: [f64; SWITCHES.len()],
}

impl Probe {
    /// Whether the instant is past a change: a function is ([`Level::is_past`]).
    pub(super) fn past_change(&self) -> bool {
        self.levels.iter().any(Level::is_past)
    }

    /// The switch that changes first between this instant, before any change, and `later`,
    /// past one: of the functions past their change at `later`, the one whose straight line
    /// through both values reaches 0 first. (Each function in its own unit: newtons for the
    /// contact, metres for the stops; only its own values and rates locate its change.)
    pub(super) fn first_change(&self, later: &Probe) -> usize {
        let mut first = (0, f64::INFINITY);
        for (i, (before, after)) in self.levels.iter().zip(&later.levels).enumerate() {
            if after.is_past() {
                let drop = before.value - after.value;
                let s = if drop > 0.0 { before.value / drop } else { 0.0 };
                if s < first.1 {
                    first = (i, s);
                }
            }
        }
        first.0
    }
}

impl Switch {
    /// Whether the switch can change its mode in this corner.
    pub(super) fn active(self, suspension: &SuspensionParameters) -> bool {
        match self {
            Switch::Stroke => suspension.is_asymmetric(),
            Switch::Contact => suspension.unilateral_tire,
            Switch::BumpStop => suspension.has_bump_stop(),
            Switch::ReboundStop => suspension.has_rebound_stop(),
        }
    }

    /// The parameters in the other mode of this switch.
    pub(super) fn flipped(self, suspension: &SuspensionParameters) -> SuspensionParameters {
        match self {
            Switch::Stroke => suspension.in_stroke(suspension.modes.stroke.other()),
            Switch::Contact => suspension.in_contact(suspension.modes.contact.other()),
            Switch::BumpStop => suspension.in_bump_stop(suspension.modes.bump_stop.other()),
            Switch::ReboundStop => {
                suspension.in_rebound_stop(suspension.modes.rebound_stop.other())
            }
        }
    }

    /// The rounding of the switching function's value at an augmented state `y` of the drive:
    /// units in the last place of what it is the difference of, times what a propagation adds.
    /// (Only a change's search needs it, never the check that no change happened.)
    pub(super) fn rounding_of<D: RoadDrive>(self, d: &D, y: &[f64]) -> f64 {
        let suspension = d.suspension();
        let magnitude = match self {
            Switch::Stroke => y[BODY_VELOCITY].abs() + y[WHEEL_VELOCITY].abs(),
            Switch::Contact => {
                suspension.tire_stiffness_n_per_m
                    * (y[WHEEL_DISPLACEMENT].abs() + d.road_of(y).abs())
                    + suspension.static_tire_load_n()
            }
            Switch::BumpStop | Switch::ReboundStop => {
                let clearance = if self == Switch::BumpStop {
                    suspension.stops.compression_clearance_m
                } else {
                    suspension.stops.rebound_clearance_m
                };
                y[BODY_DISPLACEMENT].abs() + y[WHEEL_DISPLACEMENT].abs() + clearance
            }
        };
        1024.0 * f64::EPSILON * magnitude
    }
}

/// The deflection rate `z2' - z1'`, m/s, and its own rate `z2'' - z1''`, m/s², of an
/// augmented state `y` of the drive in its current modes.
pub(super) fn deflection_rates<D: RoadDrive>(d: &D, y: &[f64]) -> (f64, f64) {
    let suspension = d.suspension();
    let ports = d.ports();
    let rate = y[BODY_VELOCITY] - y[WHEEL_VELOCITY];
    let actuator_n = ports.map_or(0.0, |p| y[p.actuator]);
    // The strut's force on the body; the wheel feels it reversed, and the tire's.
    let strut_n = suspension.strut_force(y, actuator_n);
    let tire_n = suspension.contact_dynamic_load(y, d.road_of(y));
    let wheel_acceleration = (-strut_n - tire_n) / suspension.unsprung_mass_kg;
    let body_acceleration = match ports {
        Some(p) if p.external_body => y[p.top_acceleration],
        _ => strut_n / suspension.sprung_mass_kg,
    };
    (rate, body_acceleration - wheel_acceleration)
}

/// Each switch's level, in the order of [`SWITCHES`]; [`Level::INACTIVE`] where the switch is
/// not active (above 0 for ever: it never counts as a change, never as the lowest).
pub(crate) type Levels = [Level; SWITCHES.len()];

impl Level {
    /// Whether its function is past a change: below 0, or at 0 and falling (the mode ahead
    /// follows its rate; at 0 and at rest, a corner at rest before the road moves it, it is
    /// not yet).
    #[inline]
    pub(super) fn is_past(&self) -> bool {
        self.value < 0.0 || (self.value == 0.0 && self.rate < 0.0)
    }

    /// The level of a switch the corner does not have.
    const INACTIVE: Level = Level {
        value: f64::INFINITY,
        rate: 0.0,
    };
}

/// The levels of the drive's state now.
#[inline]
pub(super) fn levels<D: RoadDrive>(d: &D, speed_m_per_s: f64) -> Levels {
    levels_at(d, d.state(), speed_m_per_s)
}

/// The levels of an augmented state `y` of the drive, in its current modes: its corner's
/// [`super::corner::SwitchForms`] applied to the state and the road.
#[inline(always)]
pub(super) fn levels_at<D: RoadDrive>(d: &D, y: &[f64], speed_m_per_s: f64) -> Levels {
    let forms = d.corner().forms();
    let road = d.road_of(y);
    let road_rate = d.road_rate_of(y, speed_m_per_s);
    let deflection = y[BODY_DISPLACEMENT] - y[WHEEL_DISPLACEMENT];
    let deflection_rate = y[BODY_VELOCITY] - y[WHEEL_VELOCITY];
    // `sign · (staticLoad - kw (z1 - zg))` and its rate `-sign · kw (z1' - zg')`.
    let contact = Level {
        value: forms.contact_static_n
            - forms.contact_stiffness_n_per_m * (y[WHEEL_DISPLACEMENT] - road),
        rate: -forms.contact_stiffness_n_per_m * (y[WHEEL_VELOCITY] - road_rate),
    };
    // `sign · (d + travelLimit)` and `sign · (reboundLimit - d)`, with their rates.
    let bump_stop = Level {
        value: forms.bump_sign * (deflection + forms.bump_clearance_m) + forms.bump_absent,
        rate: forms.bump_sign * deflection_rate,
    };
    let rebound_stop = Level {
        value: forms.rebound_sign * (forms.rebound_clearance_m - deflection) + forms.rebound_absent,
        rate: -forms.rebound_sign * deflection_rate,
    };
    // `sign · (z2' - z1')` and its rate `sign · (z2'' - z1'')`.
    let stroke = if forms.stroke {
        let (rate, acceleration) = deflection_rates(d, y);
        let sign = d.suspension().modes.stroke.sign();
        Level {
            value: sign * rate,
            rate: sign * acceleration,
        }
    } else {
        Level::INACTIVE
    };
    debug_assert_eq!(
        SWITCHES,
        [
            Switch::Contact,
            Switch::BumpStop,
            Switch::ReboundStop,
            Switch::Stroke
        ]
    );
    [contact, bump_stop, rebound_stop, stroke]
}

/// Whether the modes hold between two instants `span_s` apart whose levels are `before` and
/// `after`: every function above 0 at the later, and no dip of the cubic through both (the
/// test [`SwitchAdvance::advance_with_switches`] makes over each of its advances). The earlier
/// instant's levels are the caller's to have checked.
#[inline]
pub(super) fn holds_between(before: &Levels, after: &Levels, span_s: f64) -> bool {
    all_positive(after) && earliest_dip(before, after, span_s).is_none()
}

/// Where on `s` in (0, 1) of an interval `span_s` long the first of the functions whose levels
/// at its ends are `before` and `after` dips below 0 on the cubic through its values and
/// rates, if one does: a change and a change back inside. (An inactive switch's infinite
/// levels have no dip.)
#[inline]
pub(super) fn earliest_dip(before: &Levels, after: &Levels, span_s: f64) -> Option<f64> {
    // The common case, every function far from 0 for its rates, in one pass without branches.
    let mut may_dip = false;
    for (b, a) in before.iter().zip(after) {
        may_dip |= !cannot_dip(b.value, b.rate * span_s, a.value, a.rate * span_s);
    }
    if may_dip {
        earliest_dip_among(before, after, span_s)
    } else {
        None
    }
}

/// [`earliest_dip`] where a function may dip.
#[inline(never)]
fn earliest_dip_among(before: &Levels, after: &Levels, span_s: f64) -> Option<f64> {
    let mut earliest: Option<f64> = None;
    for (b, a) in before.iter().zip(after) {
        if let Some(s) = hermite_dip(b.value, b.rate * span_s, a.value, a.rate * span_s) {
            earliest = Some(earliest.map_or(s, |e| e.min(s)));
        }
    }
    earliest
}

/// The switching functions of the drive's state now, with their roundings.
pub(super) fn probe<D: RoadDrive>(d: &D, speed_m_per_s: f64) -> Probe {
    let y = d.state();
    let levels = levels_at(d, y, speed_m_per_s);
    let mut roundings = [0.0; SWITCHES.len()];
    for ((rounding, switch), level) in roundings.iter_mut().zip(SWITCHES).zip(&levels) {
        if level.value.is_finite() {
            *rounding = switch.rounding_of(d, y);
        }
    }
    Probe { levels, roundings }
}

/// Whether any function is below 0: a change happened before this instant.
#[inline]
pub(super) fn any_negative(levels: &Levels) -> bool {
    let mut negative = false;
    for level in levels {
        negative |= level.value < 0.0;
    }
    negative
}

/// Whether every active switch's function is above 0: no mode changes here, the modes ahead
/// are the modes held.
#[inline]
pub(crate) fn all_positive(levels: &Levels) -> bool {
    let mut positive = true;
    for level in levels {
        positive &= level.value > 0.0;
    }
    positive
}
#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::parameters::{DamperStroke, Modes, StopContact, StopParameters, TireContact};

    /// `yes` where `on`, else `no`.
    fn either<T>(on: bool, yes: T, no: T) -> T {
        if on {
            yes
        } else {
            no
        }
    }

    /// Each mode of each switch, with the switch present or absent.
    fn every_corner() -> Vec<SuspensionParameters> {
        let bit = |set: u32, i: u32| set & (1 << i) != 0;
        let mut corners = Vec::new();
        for present in 0..16u32 {
            for modes in 0..16u32 {
                let mut stops = StopParameters::ASSUMED;
                if !bit(present, 2) {
                    stops.bump_stiffness_n_per_m = 0.0;
                }
                if !bit(present, 3) {
                    stops.rebound_stiffness_n_per_m = 0.0;
                }
                let pick = |i: u32| bit(modes, i);
                corners.push(SuspensionParameters {
                    unilateral_tire: bit(present, 0),
                    compression_damping_factor: either(bit(present, 1), 0.5, 1.0),
                    stops,
                    modes: Modes {
                        stroke: either(pick(0), DamperStroke::Compression, DamperStroke::Rebound),
                        contact: either(pick(1), TireContact::Flight, TireContact::Road),
                        bump_stop: either(pick(2), StopContact::Engaged, StopContact::Free),
                        rebound_stop: either(pick(3), StopContact::Engaged, StopContact::Free),
                    },
                    ..SuspensionParameters::PAPER
                });
            }
        }
        corners
    }

    #[test]
    fn the_corners_forms_give_each_switching_function_in_the_bits_written_out() {
        use crate::model::simulation::external::PortedExternal;
        use crate::model::simulation::values::Coupling;
        // A state off equilibrium: the stops' clearances, the tire's force and the rates all
        // away from 0 and of both signs across the corners.
        let y = [0.31, -0.012, -0.47, 0.025, 0.004, 0.2];
        for corner in every_corner() {
            let mut d = PortedExternal::new(corner, 0.0, Coupling::default());
            d.state_mut()[..6].copy_from_slice(&y);
            let levels = levels(&d, 20.0);
            let state = d.state();
            let (road, road_rate) = (d.road_of(state), d.road_rate_of(state, 20.0));
            let modes = corner.modes;
            let or_absent =
                |present: bool, level: Level| if present { level } else { Level::INACTIVE };
            let contact = or_absent(
                corner.unilateral_tire,
                Level {
                    value: modes.contact.sign() * corner.linear_tire_force_n(state, road),
                    rate: -modes.contact.sign()
                        * corner.tire_stiffness_n_per_m
                        * (state[WHEEL_VELOCITY] - road_rate),
                },
            );
            let deflection_rate = state[BODY_VELOCITY] - state[WHEEL_VELOCITY];
            let bump = or_absent(
                corner.has_bump_stop(),
                Level {
                    value: modes.bump_stop.sign() * corner.bump_stop_clearance_m(state),
                    rate: modes.bump_stop.sign() * deflection_rate,
                },
            );
            let rebound = or_absent(
                corner.has_rebound_stop(),
                Level {
                    value: modes.rebound_stop.sign() * corner.rebound_stop_clearance_m(state),
                    rate: -modes.rebound_stop.sign() * deflection_rate,
                },
            );
            let (rate, acceleration) = deflection_rates(&d, state);
            let stroke = or_absent(
                corner.is_asymmetric(),
                Level {
                    value: modes.stroke.sign() * rate,
                    rate: modes.stroke.sign() * acceleration,
                },
            );
            let bits = |l: &Level| (l.value.to_bits(), (l.rate + 0.0).to_bits());
            let expected = [contact, bump, rebound, stroke];
            assert_eq!(
                levels.map(|l| bits(&l)),
                expected.map(|l| bits(&l)),
                "{corner:?}"
            );
        }
    }
}
