//! What is read of a quarter car's state: the outputs of a view, each by its function in
//! `model/outputs.rs`, and what the statistics sample of them.

use super::super::clock::ClockStep;
use super::super::comfort::WkFilter;
use super::super::journal::Journal;
use super::super::outputs::{self, View};
use super::super::parameters::SuspensionParameters;
use super::super::statistics::{Events, Sample, Statistics};
use super::values::Outputs;

/// A view borrowed from a temporary drive, borrowing the simulation's parameters instead (the
/// same values).
pub(super) fn rebind<'a>(
    view: View<'_>,
    suspension: &'a SuspensionParameters,
    wk: &'a WkFilter,
) -> View<'a> {
    View {
        suspension,
        wk,
        x: view.x,
        w: view.w,
        road_m: view.road_m,
        road_position_m: view.road_position_m,
        actuator_n: view.actuator_n,
        body_outputs: view.body_outputs,
        flight_load_n: view.flight_load_n,
    }
}

/// The linear outputs of a view, each by its function in [`super::outputs`].
#[inline]
pub(super) fn observe(view: &View) -> Outputs {
    Outputs {
        body_acceleration: outputs::body_acceleration(view),
        suspension_deflection: outputs::suspension_deflection(view),
        tire_dynamic_load: outputs::tire_dynamic_load(view),
        road_displacement: outputs::road_displacement(view),
        z1: outputs::z1(view),
        z2: outputs::z2(view),
        v1: outputs::v1(view),
        v2: outputs::v2(view),
        weighted_acceleration: outputs::comfort_weighted_acceleration(view),
        road_position: 0.0,
    }
}

/// What the statistics take of the outputs.
pub(super) fn sample_of(o: &Outputs) -> Sample {
    Sample {
        body_acceleration: o.body_acceleration,
        suspension_deflection: o.suspension_deflection,
        tire_dynamic_load: o.tire_dynamic_load,
        weighted_acceleration: o.weighted_acceleration,
    }
}

/// Takes the samples due strictly inside `step` (one due within its tolerance of the end is
/// left for the end), with `sample_at(σ)` the sample `σ` into it.
pub(super) fn take_samples_within(
    statistics: &mut Statistics,
    events: &mut Events,
    journal: &mut Journal,
    step: &ClockStep,
    mut sample_at: impl FnMut(f64) -> Sample,
) {
    loop {
        let sample_s = statistics.next_time_s();
        if step.end_s - sample_s <= step.tolerance_s {
            return;
        }
        let sample = sample_at(sample_s - step.start_s);
        let warnings = statistics.take(sample, events);
        journal.note_sample(sample_s, &sample, warnings);
    }
}

/// How many samples inside one step [`KeptSamples`] holds (beyond them, a sample's state is
/// computed again).
const SAMPLES_KEPT: usize = 8;

/// The samples a step's check of its modes read at its sample times (`σ` into the step, in
/// order), for the statistics to take once the check passes: each sample's state is computed
/// once.
#[derive(Debug, Clone, Copy, Default)]
pub(super) struct KeptSamples {
    kept: [(f64, Sample); SAMPLES_KEPT],
    count: usize,
    next: usize,
}

impl KeptSamples {
    /// Keeps the sample `sigma_s` into the step (the first [`SAMPLES_KEPT`]).
    pub(super) fn keep(&mut self, sigma_s: f64, sample: Sample) {
        if self.count < SAMPLES_KEPT {
            self.kept[self.count] = (sigma_s, sample);
            self.count += 1;
        }
    }

    /// The next kept sample, if it is the one `sigma_s` into the step; else `None` (the caller
    /// computes it).
    pub(super) fn take(&mut self, sigma_s: f64) -> Option<Sample> {
        let (kept_s, sample) = *self.kept[..self.count].get(self.next)?;
        self.next += 1;
        (kept_s == sigma_s).then_some(sample)
    }
}
