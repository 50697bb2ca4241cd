//! How a quarter car steps: the step scheduled on the clock (its samples, its pieces), each
//! piece advanced by the drive in its modes (`switches/`), the samples taken where they fall.

use super::car::{needs_ports, Simulation};
use super::dispatch::{with_drive, Drive};
use super::drive::RoadDrive;
use super::observe::{observe, sample_of, take_samples_within, KeptSamples};
use super::switches::SwitchAdvance;
use super::values::Inputs;
use crate::model::clock::ClockStep;
use crate::model::parameters::Shown;
use crate::model::statistics::Events;

/// The most (noise jump, sample) pairs one piece of a step superposes; see
/// `Simulation::sub_steps`.
const MAX_JUMP_SAMPLE_PAIRS: f64 = 1024.0;

/// Whether every value is finite: `v * 0` is 0 for a finite `v` and NaN otherwise, summed in
/// four lanes without branches (one sum would be a chain of dependent additions as long as the
/// state, which the step waits for).
#[inline]
fn all_finite(values: &[f64]) -> bool {
    let mut lanes = [0.0f64; 4];
    let mut chunks = values.chunks_exact(4);
    for chunk in &mut chunks {
        for (lane, v) in lanes.iter_mut().zip(chunk) {
            *lane += v * 0.0;
        }
    }
    for (lane, v) in lanes.iter_mut().zip(chunks.remainder()) {
        *lane += v * 0.0;
    }
    (lanes[0] + lanes[1]) + (lanes[2] + lanes[3]) == 0.0
}

impl Simulation {
    /// Advances by `step_s` with the speed held; for the external road `zg` follows `input`. Samples
    /// on the statistics grid inside the step are taken at their times; returns the results
    /// beyond what the model promises (the events it handles go to the journal).
    pub fn step(&mut self, step_s: f64, speed_m_per_s: f64, input: Inputs) -> Events {
        self.port_for(&input);
        self.step_ported(step_s, speed_m_per_s, input)
    }

    /// The drive in the ported layout if `input` needs the ports' chains.
    fn port_for(&mut self, input: &Inputs) {
        if needs_ports(input) && !self.drive.is_ported() {
            self.drive = self.drive.ported();
        }
    }

    /// [`Self::step`] after [`Self::port_for`].
    pub(super) fn step_ported(&mut self, step_s: f64, speed_m_per_s: f64, input: Inputs) -> Events {
        let pieces = self.sub_steps(step_s, speed_m_per_s);
        if pieces <= 1 {
            return self.step_whole(step_s, speed_m_per_s, input);
        }
        // Equal pieces share one cached transition; each starts where the ramped inputs are.
        let piece_s = step_s / pieces as f64;
        let mut events = Events::default();
        for k in 0..pieces {
            let piece = self.step_whole(piece_s, speed_m_per_s, input.at(k as f64 * piece_s));
            events = events.or(piece);
        }
        events
    }

    /// [`Self::step`] (on a measured road, its pieces: `measured.rs`), refused (with the state kept) where it would take the state or the
    /// statistics beyond the range of floating point, or hold more samples than one step may
    /// ([`super::clock::MOST_SAMPLES_PER_STEP`]): every state a run reaches is one a saved
    /// state can hold, and no step runs for minutes. The inputs' declared ranges keep ordinary
    /// steps far inside; what is left is a step of absurd length.
    pub fn checked_step(
        &mut self,
        step_s: f64,
        speed_m_per_s: f64,
        input: Inputs,
    ) -> Result<Events, String> {
        if self.measured.is_some() {
            return self.checked_step_on_track(step_s, speed_m_per_s, input);
        }
        self.kept_unless_finite(step_s, &input, |simulation| {
            simulation.step_ported(step_s, speed_m_per_s, input)
        })
    }

    /// Checks a step of `step_s` with `input`, ports the drive as the input needs, runs
    /// `advance` and keeps what it did only if the state, the statistics and the distance stay
    /// finite; else puts everything back and refuses the step (see [`Self::checked_step`]).
    pub(super) fn kept_unless_finite(
        &mut self,
        step_s: f64,
        input: &Inputs,
        advance: impl FnOnce(&mut Self) -> Events,
    ) -> Result<Events, String> {
        self.clock.check_step(step_s)?;
        self.port_for(input);
        // What the step may change, copied (the statistics only if it reaches a sample).
        let (distance_m, time_mark) = (self.distance_m, self.clock.time_mark());
        let statistics = self
            .clock
            .reaches_a_sample(step_s)
            .then_some(self.clock.statistics);
        with_drive!(&mut self.drive, d => d.remember());
        let events = advance(self);
        let state_finite = with_drive!(&self.drive, d => all_finite(d.state()));
        let statistics_finite = statistics.is_none() || self.clock.statistics.is_finite();
        if state_finite && statistics_finite && self.distance_m.is_finite() {
            return Ok(events);
        }
        self.distance_m = distance_m;
        self.clock.rewind(time_mark);
        if let Some(statistics) = statistics {
            self.clock.statistics = statistics;
        }
        with_drive!(&mut self.drive, d => d.undo());
        // The events of a step undone did not happen.
        self.journal.take();
        Err(format!(
            "a step of {} s from t = {} s would take the quarter car's state or statistics beyond the range of floating point; the step is refused and the state kept",
            Shown(step_s),
            Shown(self.clock.time_s())
        ))
    }

    /// How many equal pieces a step is taken in. Each sample inside a step on the generated
    /// road adds the response to every noise jump before it, so one step's work grows with
    /// (cells crossed) x (samples inside): a 60 s step at 20 m/s would cost 12,000 x 12,000
    /// responses. Past [`MAX_JUMP_SAMPLE_PAIRS`] the step is taken in one piece per sample
    /// interval: a step that starts and ends on the sampling grid then reads every sample at
    /// the end of a piece, as a run in steps of `stats.interval` does.
    fn sub_steps(&self, step_s: f64, speed_m_per_s: f64) -> u64 {
        // Most steps on a fine grid hold no sample: decided before any division.
        let ahead_s = self.clock.ahead_s(step_s);
        if ahead_s <= 0.0 {
            return 1;
        }
        let cells = with_drive!(&self.drive, d => d.cells_in(step_s, speed_m_per_s));
        if cells == 0.0 {
            return 1;
        }
        let interval_s = self.clock.statistics.plan.interval_s;
        let samples = (ahead_s / interval_s + 1e-9).floor() + 1.0;
        if cells * samples <= MAX_JUMP_SAMPLE_PAIRS {
            return 1;
        }
        // The work stays linear in the step; the cap only keeps the count an integer.
        samples.min(1e12) as u64
    }

    /// [`Self::step`] in one piece.
    fn step_whole(&mut self, step_s: f64, speed_m_per_s: f64, input: Inputs) -> Events {
        with_drive!(&mut self.drive, d => d.set_input(&input));
        let mut events = Events::default();
        let step = self.clock.begin(step_s);
        let sample_s = self.clock.next_sample_s();
        if step.end_s - sample_s <= step.tolerance_s {
            // No sample inside the step. One due within rounding of its end is taken at the
            // end: the whole step is integrated, no sliver of time is skipped or added.
            self.advance(step.start_s, step_s, step_s, speed_m_per_s);
            if sample_s <= step.end_s + step.tolerance_s {
                self.clock.set_time(step.end_s);
                self.take_sample(&mut events);
            }
        } else if !self.step_sampling_within(step_s, speed_m_per_s, &step, &mut events) {
            self.step_in_pieces(step_s, speed_m_per_s, &step, &mut events);
        }
        self.clock.finish(&step);
        self.distance_m += speed_m_per_s * step_s;
        events
    }

    /// A step with samples inside, in one propagation: each sample reads `e^{M σ} y(0)`
    /// (plus the responses to the noise jumps before it) from what the drive prepared. False,
    /// with nothing done, where the step needs pieces: a bump edge inside it, or a corner with
    /// switches whose modes may change inside it (samples read inside one propagation need
    /// one linear system over the step) or that flies (its flight time is the pieces' to add).
    /// A corner's modes hold where its switching functions pass, at every sample and at the
    /// end, the test an advance with switches makes over each piece.
    #[inline(never)]
    fn step_sampling_within(
        &mut self,
        step_s: f64,
        speed_m_per_s: f64,
        step: &ClockStep,
        events: &mut Events,
    ) -> bool {
        let Self {
            wk,
            clock,
            drive,
            journal,
            table_step_s,
            ..
        } = self;
        let table_step_s = *table_step_s;
        let stepped = with_drive!(drive, d => {
            // A corner with switches: its modes at the start must be those ahead, and on the
            // ground (a flight's time is the pieces' to add).
            let start = if d.corner().forms().any() {
                let levels = d.switch_levels(speed_m_per_s);
                if d.suspension().in_flight() || !super::switches::all_positive(&levels) {
                    return false;
                }
                Some((levels, d.mark()))
            } else {
                None
            };
            // (A measured road's piece: the tables of the whole step it belongs to.)
            let table_step_s = table_step_s.unwrap_or(step_s);
            match d.prepare_samples_within(wk, table_step_s, speed_m_per_s) {
                None => false,
                Some(prepared) => {
                    let spanned = table_step_s > step_s;
                    if spanned {
                        d.set_table_span(Some(table_step_s));
                    }
                    let sampled = d.advance_sampled(wk, step_s, speed_m_per_s, prepared);
                    if spanned {
                        d.set_table_span(None);
                    }
                    // The samples the check of the modes reads, for the statistics: each
                    // sample's state is computed once.
                    let mut kept = KeptSamples::default();
                    if let Some((levels, mark)) = start {
                        let plan = clock.statistics.plan;
                        let offsets_s = (clock.statistics.next_index()..)
                            .map(|index| plan.sample_time_s(index))
                            .take_while(|sample_s| step.end_s - sample_s > step.tolerance_s)
                            .map(|sample_s| sample_s - step.start_s);
                        let keep = |sigma_s: f64, y: &[f64]| {
                            kept.keep(sigma_s, sample_of(&observe(&d.view_of_state(wk, y))));
                        };
                        if !d.modes_hold_within(&sampled, wk, speed_m_per_s, levels, offsets_s, step_s, keep) {
                            d.return_to(&mark);
                            return false;
                        }
                    }
                    let statistics = &mut clock.statistics;
                    take_samples_within(statistics, events, journal, step, |sigma| {
                        kept.take(sigma).unwrap_or_else(|| {
                            sample_of(&observe(&d.view_within(&sampled, wk, sigma)))
                        })
                    });
                    true
                }
            }
        });
        if !stepped {
            return false;
        }
        // A sample due at the step's end (within rounding) is read from the end state.
        self.clock.set_time(step.end_s);
        if self.clock.next_sample_s() <= step.end_s + step.tolerance_s {
            self.take_sample(events);
        }
        true
    }

    /// A step split at the samples inside it, each piece propagated on its own.
    #[inline(never)]
    fn step_in_pieces(
        &mut self,
        step_s: f64,
        speed_m_per_s: f64,
        step: &ClockStep,
        events: &mut Events,
    ) {
        // Durations are taken from `step_s` itself where possible, so that the common step
        // reuses its cached transition matrix bit for bit.
        let mut elapsed_s = 0.0;
        loop {
            let sample_s = self.clock.next_sample_s();
            if sample_s > step.end_s + step.tolerance_s {
                self.advance(
                    step.start_s + elapsed_s,
                    step_s - elapsed_s,
                    step_s,
                    speed_m_per_s,
                );
                break;
            }
            let at_end = step.end_s - sample_s <= step.tolerance_s;
            let piece_s = if at_end {
                step_s - elapsed_s
            } else {
                (sample_s - step.start_s) - elapsed_s
            };
            self.advance(step.start_s + elapsed_s, piece_s, step_s, speed_m_per_s);
            elapsed_s += piece_s;
            self.clock
                .set_time(if at_end { step.end_s } else { sample_s });
            self.take_sample(events);
            if at_end {
                break;
            }
        }
    }

    /// Advances the drive by `duration_s` from `start_s` (the run's time, s), a piece of a step
    /// of `step_s`, its modes switching on the way; the tire's flights go to the statistics.
    fn advance(&mut self, start_s: f64, duration_s: f64, step_s: f64, speed_m_per_s: f64) {
        if duration_s <= 0.0 {
            return;
        }
        let wk = &self.wk;
        // A measured road's piece reads the tables of the whole step it belongs to (its own
        // length is a one-off).
        let (step_s, spanned) = match self.table_step_s {
            Some(table_step_s) => (table_step_s, table_step_s > duration_s),
            None => (step_s, false),
        };
        // The common advances in one dispatch and a small frame: the linear corner's (one
        // comparison for its modes) and a switching corner's far from any switch.
        let done = with_drive!(&mut self.drive, d => {
            if !d.corner().forms().any() {
                if spanned {
                    d.set_table_span(Some(step_s));
                    d.advance(wk, duration_s, speed_m_per_s);
                    d.set_table_span(None);
                } else {
                    d.advance(wk, duration_s, speed_m_per_s);
                }
                true
            } else if d.advance_holding_modes(wk, duration_s, step_s, speed_m_per_s) {
                if d.suspension().in_flight() {
                    self.clock.statistics.record_flights(0, duration_s);
                }
                true
            } else {
                false
            }
        });
        if !done {
            self.advance_locating_changes(start_s, duration_s, step_s, speed_m_per_s);
        }
    }

    /// [`Self::advance`] where a mode may change inside (the check that the modes hold failed):
    /// the changes located, the drive ported where a mode needs the unit state and the rest
    /// advanced the same way.
    #[inline(never)]
    fn advance_locating_changes(
        &mut self,
        start_s: f64,
        duration_s: f64,
        step_s: f64,
        speed_m_per_s: f64,
    ) {
        let mut left_s = duration_s;
        while left_s > 0.0 {
            let wk = &self.wk;
            let journal = &mut self.journal;
            journal.set_origin(start_s + (duration_s - left_s));
            let switched = with_drive!(&mut self.drive, d => {
                d.advance_with_switches(wk, left_s, step_s, speed_m_per_s, journal)
            });
            self.clock
                .statistics
                .record_flights(switched.lift_offs, switched.flight_s);
            self.clock.statistics.record_stop_hits(switched.stop_hits);
            if switched.left_s > 0.0 {
                // The tire left the road or a stop engaged: the mode's constant force needs
                // the ported layout's unit state.
                self.drive = self.drive.ported();
            }
            left_s = switched.left_s;
        }
    }

    pub(super) fn take_sample(&mut self, events: &mut Events) {
        let sample = sample_of(&self.observe_state());
        let time_s = self.clock.statistics.next_time_s();
        let warnings = self.clock.statistics.take(sample, events);
        self.journal.note_sample(time_s, &sample, warnings);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn all_finite_finds_a_nan_or_an_infinity_in_any_lane() {
        for length in 0..19 {
            let mut values: Vec<f64> = (0..length).map(|i| 1e300 * (i as f64 - 7.5)).collect();
            assert!(all_finite(&values), "{length}");
            for at in 0..length {
                for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
                    let kept = values[at];
                    values[at] = bad;
                    assert!(!all_finite(&values), "{length} {at} {bad}");
                    values[at] = kept;
                }
            }
        }
    }
}
