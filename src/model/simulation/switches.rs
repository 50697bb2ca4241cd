//! The corner's switches in an exact step: the asymmetric damper's stroke, the unilateral
//! tire's contact and the bump and rebound stops. Each combination of modes is a linear system
//! of its own, so a drive advances exactly within one; where a switching function changes sign
//! inside an advance, the time of the change is located on the exact trajectory (each trial
//! re-advances the drive from the start, `e^{M τ}` in closed form, read from the mode's table
//! over the advance: [`RoadDrive::set_table_span`]) to a few units in the last place of the
//! advance, the drive continues from it in the other mode, and so on. Every switch is continuous in the state:
//! the damper force `c v` is 0 at a change of stroke in both strokes, the tire's force is 0
//! at lift-off and landing, a stop's force is 0 at its clearance. No state jumps.

use super::super::comfort::WkFilter;
use super::super::journal::{Happening, Journal, Occurrence};
use super::super::parameters::SuspensionParameters;
use super::super::suspension::{
    BODY_DISPLACEMENT, BODY_VELOCITY, WHEEL_DISPLACEMENT, WHEEL_VELOCITY,
};
use super::drive::RoadDrive;

/// The most mode changes one advance locates per second of it (a vehicle's deflection rate
/// changes sign tens of times a second), beyond [`MOST_CHANGES`]: a guard against a search
/// without end where a switching function grazes 0. Past it the rest of the advance keeps
/// its modes.
const MOST_CHANGES_PER_S: f64 = 1e5;

/// The mode changes any advance may locate, however short.
const MOST_CHANGES: f64 = 1e4;

/// The finest time a change is located to, s: below it the rounding of each trial's matrix
/// exponential (about 1e-15 m/s of deflection rate, at rates of change near 1 m/s²) decides
/// the side, not the trajectory.
const TIME_RESOLUTION_S: f64 = 1e-14;

/// The most trials that locate one change (Newton's steps need a handful; bisection alone
/// would reach the tolerance within about 60).
const MOST_TRIALS: usize = 100;

/// A switch between two of the corner's modes, with its switching function.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Switch {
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
const SWITCHES: [Switch; 4] = [
    Switch::Contact,
    Switch::BumpStop,
    Switch::ReboundStop,
    Switch::Stroke,
];

/// A switching function at one instant, signed by its mode: >= 0 while the mode holds.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Level {
    /// The function times the mode's sign.
    value: f64,
    /// Its time derivative, per second.
    rate: f64,
}

/// Every switching function at one instant of a change's search, with the rounding of each
/// value (in its unit): below its rounding no trial can tell a function's sides apart.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Probe {
    levels: Levels,
    roundings: [f64; SWITCHES.len()],
}

impl Probe {
    /// Whether the instant is past a change: a function is ([`Level::is_past`]).
    fn past_change(&self) -> bool {
        self.levels.iter().any(Level::is_past)
    }

    /// The switch that changes first between this instant, before any change, and `later`,
    /// past one: of the functions past their change at `later`, the one whose straight line
    /// through both values reaches 0 first. (Each function in its own unit: newtons for the
    /// contact, metres for the stops; only its own values and rates locate its change.)
    fn first_change(&self, later: &Probe) -> usize {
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
    fn active(self, suspension: &SuspensionParameters) -> bool {
        match self {
            Switch::Stroke => suspension.is_asymmetric(),
            Switch::Contact => suspension.unilateral_tire,
            Switch::BumpStop => suspension.has_bump_stop(),
            Switch::ReboundStop => suspension.has_rebound_stop(),
        }
    }

    /// The parameters in the other mode of this switch.
    fn flipped(self, suspension: &SuspensionParameters) -> SuspensionParameters {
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
    fn rounding_of<D: RoadDrive>(self, d: &D, y: &[f64]) -> f64 {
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
fn deflection_rates<D: RoadDrive>(d: &D, y: &[f64]) -> (f64, f64) {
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
pub(super) type Levels = [Level; SWITCHES.len()];

impl Level {
    /// Whether its function is past a change: below 0, or at 0 and falling (the mode ahead
    /// follows its rate; at 0 and at rest, a corner at rest before the road moves it, it is
    /// not yet).
    #[inline]
    fn is_past(&self) -> bool {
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
fn levels<D: RoadDrive>(d: &D, speed_m_per_s: f64) -> Levels {
    levels_at(d, d.state(), speed_m_per_s)
}

/// The levels of an augmented state `y` of the drive, in its current modes: its corner's
/// [`super::corner::SwitchForms`] applied to the state and the road.
#[inline(always)]
fn levels_at<D: RoadDrive>(d: &D, y: &[f64], speed_m_per_s: f64) -> Levels {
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
fn holds_between(before: &Levels, after: &Levels, span_s: f64) -> bool {
    all_positive(after) && earliest_dip(before, after, span_s).is_none()
}

/// Where on `s` in (0, 1) of an interval `span_s` long the first of the functions whose levels
/// at its ends are `before` and `after` dips below 0 on the cubic through its values and
/// rates, if one does: a change and a change back inside. (An inactive switch's infinite
/// levels have no dip.)
#[inline]
fn earliest_dip(before: &Levels, after: &Levels, span_s: f64) -> Option<f64> {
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
fn probe<D: RoadDrive>(d: &D, speed_m_per_s: f64) -> Probe {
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
fn any_negative(levels: &Levels) -> bool {
    let mut negative = false;
    for level in levels {
        negative |= level.value < 0.0;
    }
    negative
}

/// What the modes did in one advance: for the statistics and the drive's layout.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub(super) struct Switched {
    /// Lift-offs (the tire leaving the road).
    pub lift_offs: u32,
    /// Time the wheel spent in flight, s.
    pub flight_s: f64,
    /// Mode changes entered (at the start, inside, at the end), each switch counted.
    pub changes: u32,
    /// Engagements of a stop (bump or rebound).
    pub stop_hits: u32,
    /// What is left of the advance where the corner entered a mode with a constant force
    /// (flight, a stop) in a layout without the unit state it needs, s (0 when the advance
    /// is complete): the caller ports the drive and advances the rest.
    pub left_s: f64,
}

/// Puts the drive in the modes its state is about to move in: each active switch whose
/// function is below 0 (or at 0 and falling) takes its other mode. Counts a lift-off or a
/// stop's engagement in `switched`, and notes each change `at_s` into the advance in
/// `journal`.
fn enter_modes_ahead<D: RoadDrive>(
    d: &mut D,
    speed_m_per_s: f64,
    at_s: f64,
    switched: &mut Switched,
    journal: &mut Journal,
) {
    // A change of contact changes the wheel's acceleration, which the stroke's rate sees: the
    // switches are entered in order, each on the modes the ones before it left.
    for (i, switch) in SWITCHES.into_iter().enumerate() {
        if !switch.active(d.suspension()) {
            continue;
        }
        let level = levels(d, speed_m_per_s)[i];
        let leading = if level.value != 0.0 {
            level.value
        } else {
            level.rate
        };
        if leading >= 0.0 {
            continue;
        }
        let flipped = switch.flipped(d.suspension());
        switched.changes += 1;
        for happening in Happening::changes(d.suspension().modes, flipped.modes) {
            match happening {
                Happening::LiftOff => switched.lift_offs += 1,
                Happening::BumpStopEngaged | Happening::ReboundStopEngaged => {
                    switched.stop_hits += 1
                }
                _ => {}
            }
            if journal.is_listening() {
                journal.note_at(occurrence(d, happening, at_s));
            }
        }
        d.set_suspension(flipped);
    }
}

/// `happening` at the drive's state now, `at_s` into the advance, with the corner's values.
#[cold]
fn occurrence<D: RoadDrive>(d: &D, happening: Happening, at_s: f64) -> Occurrence {
    let y = d.state();
    Occurrence {
        time_s: at_s,
        happening,
        deflection_m: y[BODY_DISPLACEMENT] - y[WHEEL_DISPLACEMENT],
        deflection_rate_m_per_s: Some(y[BODY_VELOCITY] - y[WHEEL_VELOCITY]),
        tire_dynamic_load_n: d.suspension().tire_dynamic_load(y, d.road_of(y)),
    }
}

/// Every drive advances with its switches (methods, so that a boxed drive calls them too).
pub(super) trait SwitchAdvance: RoadDrive {
    /// [`RoadDrive::advance`] by `duration_s`, a piece of a step of `step_s`, changing the
    /// corner's modes wherever a switching function changes sign on the way; each change is
    /// noted in `journal` (its time an offset into the advance).
    fn advance_with_switches(
        &mut self,
        wk: &WkFilter,
        duration_s: f64,
        step_s: f64,
        speed_m_per_s: f64,
        journal: &mut Journal,
    ) -> Switched;

    /// [`RoadDrive::advance`] by `duration_s` where the modes ahead hold all the way, as the
    /// check of [`Self::advance_with_switches`] over one advance finds: true if they do (the
    /// common step, far from any switch, at the cost of the check alone); else false, with the
    /// drive as it was, for [`Self::advance_with_switches`].
    ///
    /// A piece shorter than its step of `step_s` reads the step's tables
    /// ([`RoadDrive::set_table_span`]), as the search does: the pieces of a step split at its
    /// samples have one-off lengths.
    fn advance_holding_modes(
        &mut self,
        wk: &WkFilter,
        duration_s: f64,
        step_s: f64,
        speed_m_per_s: f64,
    ) -> bool;

    /// The switching functions' levels at the drive's state now, in its modes.
    fn switch_levels(&self, speed_m_per_s: f64) -> Levels;

    /// After [`RoadDrive::advance_sampled`] of a step of `step_s` from a state whose levels
    /// were `start`: whether the modes held over it, checked between each two of the start,
    /// the states `sample_offsets_s` into the step (increasing) and the end, as an advance
    /// with switches checks its ends. Only then do the samples read from one propagation
    /// stand; each state the check reads is handed to `each_sample` with its offset, for them.
    #[allow(clippy::too_many_arguments)]
    fn modes_hold_within(
        &self,
        sampled: &Self::Sampled,
        wk: &WkFilter,
        speed_m_per_s: f64,
        start: Levels,
        sample_offsets_s: impl Iterator<Item = f64>,
        step_s: f64,
        each_sample: impl FnMut(f64, &[f64]),
    ) -> bool;
}

impl<D: RoadDrive> SwitchAdvance for D {
    fn advance_holding_modes(
        &mut self,
        wk: &WkFilter,
        duration_s: f64,
        step_s: f64,
        speed_m_per_s: f64,
    ) -> bool {
        // (A mode with a constant force has the unit state: the drive is ported on entering it.)
        if self.suspension().has_constant_force() && self.ports().is_none() {
            return false;
        }
        // The modes at the start must be those ahead.
        let starts = levels(self, speed_m_per_s);
        if !all_positive(&starts) {
            return false;
        }
        let start = self.mark();
        let piece = duration_s < step_s;
        if piece {
            self.set_table_span(Some(step_s));
        }
        self.advance(wk, duration_s, speed_m_per_s);
        if piece {
            self.set_table_span(None);
        }
        if holds_between(&starts, &levels(self, speed_m_per_s), duration_s) {
            return true;
        }
        self.return_to(&start);
        false
    }

    fn switch_levels(&self, speed_m_per_s: f64) -> Levels {
        levels(self, speed_m_per_s)
    }

    fn modes_hold_within(
        &self,
        sampled: &Self::Sampled,
        wk: &WkFilter,
        speed_m_per_s: f64,
        start: Levels,
        sample_offsets_s: impl Iterator<Item = f64>,
        step_s: f64,
        mut each_sample: impl FnMut(f64, &[f64]),
    ) -> bool {
        let (mut before, mut before_s) = (start, 0.0);
        for sigma_s in sample_offsets_s {
            let after = self.with_state_within(sampled, wk, sigma_s, |y| {
                each_sample(sigma_s, y);
                levels_at(self, y, speed_m_per_s)
            });
            if !holds_between(&before, &after, sigma_s - before_s) {
                return false;
            }
            (before, before_s) = (after, sigma_s);
        }
        holds_between(&before, &levels(self, speed_m_per_s), step_s - before_s)
    }

    fn advance_with_switches(
        &mut self,
        wk: &WkFilter,
        duration_s: f64,
        step_s: f64,
        speed_m_per_s: f64,
        journal: &mut Journal,
    ) -> Switched {
        // The search reads the tables over the whole step, which its pieces share with each
        // other and with the step's samples. (The tables are functions of the mode, the span
        // and the speed alone, so a state restored without them steps in the same bits.)
        debug_assert!(duration_s <= step_s);
        self.set_table_span(Some(step_s));
        let switched = advance_with_switches(self, wk, duration_s, speed_m_per_s, journal);
        self.set_table_span(None);
        switched
    }
}

/// [`SwitchAdvance::advance_with_switches`] of a drive.
fn advance_with_switches<D: RoadDrive>(
    d: &mut D,
    wk: &WkFilter,
    duration_s: f64,
    speed_m_per_s: f64,
    journal: &mut Journal,
) -> Switched {
    let speed = speed_m_per_s;
    let mut switched = Switched::default();
    let mut left_s = duration_s;
    let most_searches = MOST_CHANGES + MOST_CHANGES_PER_S * duration_s;
    let mut searches = 0.0;
    // The flight time of an advance of `span_s` in the drive's current contact.
    let flown = |d: &D, span_s: f64| {
        if d.suspension().in_flight() {
            span_s
        } else {
            0.0
        }
    };
    // (Called for a corner with switches: one at least is active.)
    debug_assert!(d.suspension().switches());
    // The levels where the last advance ended: its modes are those ahead unless one is <= 0.
    let mut ahead: Option<Levels> = None;
    loop {
        // Each active switch's level at the start (each >= 0 in its mode once the modes ahead
        // are entered; where every one is > 0 they are already, and the levels stand).
        let mut starts = levels(d, speed);
        if !all_positive(&starts) {
            enter_modes_ahead(d, speed, duration_s - left_s, &mut switched, journal);
            starts = levels(d, speed);
        }
        if d.suspension().has_constant_force() && d.ports().is_none() {
            // A constant force (flight, a stop) needs the unit state: the caller ports the
            // drive.
            switched.left_s = left_s;
            return switched;
        }
        if searches >= most_searches {
            switched.flight_s += flown(d, left_s);
            d.advance(wk, left_s, speed);
            return switched;
        }
        searches += 1.0;
        let start = d.mark();
        d.advance(wk, left_s, speed);
        let ends = levels(d, speed);
        let change_before_s = if any_negative(&ends) {
            Some(left_s)
        } else {
            // Every function ends in its mode: a change and a change back inside the
            // advance would show as a dip of the cubic through a function's values and
            // rates at both ends. Look at the first such dip.
            earliest_dip(&starts, &ends, left_s).and_then(|s| {
                let end_mark = d.mark();
                let probe_s = s * left_s;
                d.return_to(&start);
                d.advance(wk, probe_s, speed);
                if any_negative(&levels(d, speed)) {
                    Some(probe_s)
                } else {
                    d.return_to(&end_mark);
                    None
                }
            })
        };
        let Some(upper_s) = change_before_s else {
            switched.flight_s += flown(d, left_s);
            ahead = Some(ends);
            break;
        };
        let hi_s = locate(d, wk, speed, &start, upper_s, duration_s);
        switched.flight_s += flown(d, hi_s);
        left_s -= hi_s;
        if left_s <= 0.0 {
            break;
        }
    }
    // The modes the state moves in next (a change located at the advance's very end).
    if !ahead.is_some_and(|levels| all_positive(&levels)) {
        enter_modes_ahead(d, speed, duration_s, &mut switched, journal);
    }
    switched
}

/// Whether every active switch's function is above 0: no mode changes here, the modes ahead
/// are the modes held.
#[inline]
pub(super) fn all_positive(levels: &Levels) -> bool {
    let mut positive = true;
    for level in levels {
        positive &= level.value > 0.0;
    }
    positive
}

/// Locates the first change in `(0, upper_s)` of an advance from `start` (where every active
/// function is >= 0; at `upper_s`, where the drive is, one is past its change), and leaves
/// the drive at the first trial found past it; returns that trial's time into the advance, s.
///
/// The function that changes first, `F`, is >= 0 before the change and < 0 past it. Newton's
/// steps on `F` from the bracket's end nearer its root (each trial gives `F` and its rate),
/// bisection where one would leave the bracket or did not halve it; to a few units in the last
/// place of the advance `duration_s`, or the time resolution. Each trial sorts the bracket by
/// every function (one that changes earlier than `F` takes its place).
fn locate<D: RoadDrive>(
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
fn hermite_first_root(p0: f64, m0: f64, p1: f64, m1: f64) -> Option<f64> {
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
fn hermite_dip(p0: f64, m0: f64, p1: f64, m1: f64) -> Option<f64> {
    if cannot_dip(p0, m0, p1, m1) {
        return None;
    }
    hermite_lowest(p0, m0, p1, m1)
}

/// Whether the cubic Hermite interpolant of [`hermite_dip`] surely stays above 0.
#[inline(always)]
fn cannot_dip(p0: f64, m0: f64, p1: f64, m1: f64) -> bool {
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
