//! The advance across changes: a drive advances in its modes; where a switching function
//! changes sign on the way, the change is located (`locate.rs`), the modes ahead are entered
//! and the drive goes on from there.

use super::super::drive::RoadDrive;
use super::levels::{
    all_positive, any_negative, earliest_dip, holds_between, levels, levels_at, Levels, SWITCHES,
};
use super::locate::locate;
use crate::model::comfort::WkFilter;
use crate::model::journal::{Happening, Journal, Occurrence};
use crate::model::suspension::{
    BODY_DISPLACEMENT, BODY_VELOCITY, WHEEL_DISPLACEMENT, WHEEL_VELOCITY,
};

/// The most mode changes one advance locates per second of it (a vehicle's deflection rate
/// changes sign tens of times a second), beyond [`MOST_CHANGES`]: a guard against a search
/// without end where a switching function grazes 0. Past it the rest of the advance keeps
/// its modes.
const MOST_CHANGES_PER_S: f64 = 1e5;

/// The mode changes any advance may locate, however short.
const MOST_CHANGES: f64 = 1e4;

/// What the modes did in one advance: for the statistics and the drive's layout.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub(crate) struct Switched {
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
pub(crate) trait SwitchAdvance: RoadDrive {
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
