//! The clock of a model in motion: its time, kept as a compensated sum so that millions of
//! steps stay on the sampling grid, and the statistics sampled on that grid, with the samples
//! a step reaches and their codec. QuarterCar and VehicleBody keep time the same way.

use super::codec::{Reader, Writer};
use super::parameters::Shown;
use super::statistics::{SamplingPlan, Statistics};

/// The most samples one step may hold: each is read on its own, so a step holding more would
/// run for minutes (1e8 samples is more than five days at the paper's 5 ms).
pub const MOST_SAMPLES_PER_STEP: f64 = 1e8;

/// What a clock's messages call its values (each model names its own).
#[derive(Debug, Clone, Copy)]
pub struct ClockLabels {
    /// The time, e.g. "the time".
    pub time: &'static str,
    /// The compensation, e.g. "the time compensation".
    pub compensation: &'static str,
    /// The samples, e.g. "sample".
    pub sample: &'static str,
}

/// The time and the statistics sampled on their grid.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SampledClock {
    time_s: f64,
    /// Kahan compensation of `time_s`: a sum of millions of steps stays on the sample grid.
    compensation_s: f64,
    /// The statistics, sampled at their plan's times.
    pub statistics: Statistics,
}

/// One step of the clock, from [`SampledClock::begin`].
#[derive(Debug, Clone, Copy)]
pub struct ClockStep {
    /// Where the step starts, s.
    pub start_s: f64,
    /// Where it ends (compensated), s.
    pub end_s: f64,
    /// The compensation after it.
    compensation_s: f64,
    /// Sample times closer than this to the step's end count as at its end, s.
    pub tolerance_s: f64,
}

impl SampledClock {
    /// At `start_s`, the samples before it skipped.
    pub fn new(plan: SamplingPlan, start_s: f64) -> Self {
        let mut statistics = Statistics::new(plan);
        statistics.skip_before(start_s);
        Self {
            time_s: start_s,
            compensation_s: 0.0,
            statistics,
        }
    }

    /// Whether a sample is due now (at the start: taken before the first step).
    pub fn sample_due_now(&self) -> bool {
        self.statistics.next_time_s() <= self.time_s + self.statistics.tolerance_s()
    }

    /// The time, s.
    #[inline]
    pub fn time_s(&self) -> f64 {
        self.time_s
    }

    /// The time of the next sample, s.
    #[inline]
    pub fn next_sample_s(&self) -> f64 {
        self.statistics.next_time_s()
    }

    /// Sample times closer than this to a step's end at `end_s` count as at its end.
    #[inline]
    pub fn tolerance_at(&self, end_s: f64) -> f64 {
        self.statistics
            .tolerance_s()
            .max(4.0 * f64::EPSILON * end_s.abs())
    }

    /// The step of `step_s` ahead: its start, its compensated end and the tolerance there.
    #[inline]
    pub fn begin(&self, step_s: f64) -> ClockStep {
        let start_s = self.time_s;
        let corrected_step = step_s - self.compensation_s;
        let end_s = start_s + corrected_step;
        ClockStep {
            start_s,
            end_s,
            compensation_s: (end_s - start_s) - corrected_step,
            tolerance_s: self.tolerance_at(end_s),
        }
    }

    /// Whether a step of `step_s` may be taken: it holds at most [`MOST_SAMPLES_PER_STEP`]
    /// samples (the reason it may not, otherwise).
    #[inline]
    pub fn check_step(&self, step_s: f64) -> Result<(), String> {
        let ahead_s = self.ahead_s(step_s);
        if ahead_s <= MOST_SAMPLES_PER_STEP * self.statistics.plan.interval_s {
            return Ok(());
        }
        self.refuse_step(step_s, ahead_s)
    }

    /// Why a step holding `ahead_s / interval` samples is refused (out of line).
    #[cold]
    #[inline(never)]
    fn refuse_step(&self, step_s: f64, ahead_s: f64) -> Result<(), String> {
        let samples = ahead_s / self.statistics.plan.interval_s;
        Err(format!(
            "a step of {} s from t = {} s holds {samples:.3e} samples of the statistics (stats.interval = {} s), more than the {MOST_SAMPLES_PER_STEP:e} one step may hold: take it in shorter steps; the step is refused and the state kept",
            Shown(step_s),
            Shown(self.time_s),
            Shown(self.statistics.plan.interval_s)
        ))
    }

    /// How far a step of `step_s` reaches past the next sample, s (negative: it ends before).
    #[inline]
    pub fn ahead_s(&self, step_s: f64) -> f64 {
        self.time_s + step_s - self.next_sample_s()
    }

    /// Whether a step of `step_s` may reach a sample (and so change the statistics).
    #[inline]
    pub fn reaches_a_sample(&self, step_s: f64) -> bool {
        self.ahead_s(step_s) >= -self.tolerance_at(self.time_s + step_s)
    }

    /// The time and its compensation, to go back to ([`Self::rewind`]).
    #[inline]
    pub fn time_mark(&self) -> (f64, f64) {
        (self.time_s, self.compensation_s)
    }

    /// Back to a [`Self::time_mark`].
    pub fn rewind(&mut self, (time_s, compensation_s): (f64, f64)) {
        self.time_s = time_s;
        self.compensation_s = compensation_s;
    }

    /// Moves the time to a sample's inside the step (the compensation waits for its end).
    #[inline]
    pub fn set_time(&mut self, time_s: f64) {
        self.time_s = time_s;
    }

    /// Ends `step`: the time is its end.
    #[inline]
    pub fn finish(&mut self, step: &ClockStep) {
        self.time_s = step.end_s;
        self.compensation_s = step.compensation_s;
    }

    /// Whether every value is finite (what a saved state can hold).
    pub fn is_finite(&self) -> bool {
        self.time_s.is_finite() && self.compensation_s.is_finite() && self.statistics.is_finite()
    }

    /// Writes the time, the compensation and the statistics.
    pub fn encode(&self, w: &mut Writer) {
        w.f64s(&[self.time_s, self.compensation_s]);
        self.statistics.encode(w);
    }

    /// Reads what [`Self::encode`] wrote, for statistics of `plan`. The next sample must be
    /// the first one not yet taken: not before now, and (once sampling has begun) at most one
    /// interval ahead; otherwise the next step would take samples that were never due, or
    /// billions of them.
    pub fn decode(
        plan: SamplingPlan,
        r: &mut Reader,
        labels: &ClockLabels,
    ) -> Result<Self, String> {
        let time = r.finite(labels.time)?;
        let compensation = r.finite(labels.compensation)?;
        let statistics = Statistics::decode(plan, r)?;
        let clock = Self {
            time_s: time,
            compensation_s: compensation,
            statistics,
        };
        let next_s = statistics.next_time_s();
        let interval = statistics.plan.interval_s;
        let slack = clock.tolerance_at(time) + 1e-9 * interval;
        let behind = next_s < time - slack;
        let ahead = statistics.next_index() > 0 && next_s - interval > time + slack;
        if behind || ahead || compensation.abs() > 1e-6 * (time.abs() + 1.0) {
            return Err(format!(
                "the state's time {time} s (compensation {compensation} s) does not fit its next {} at {next_s} s (corrupt)",
                labels.sample
            ));
        }
        Ok(clock)
    }
}
