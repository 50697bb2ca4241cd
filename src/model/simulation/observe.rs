//! What is read of a quarter car's state: the outputs of a view, each by its function in
//! `model/outputs.rs`, and what the statistics sample of them.

use super::super::clock::ClockStep;
use super::super::comfort::WkFilter;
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
/// left for the end), with `outputs_at(σ)` the outputs `σ` into it.
pub(super) fn take_samples_within(
    statistics: &mut Statistics,
    events: &mut Events,
    step: &ClockStep,
    outputs_at: impl Fn(f64) -> Outputs,
) {
    loop {
        let sample_s = statistics.next_time_s();
        if step.end_s - sample_s <= step.tolerance_s {
            return;
        }
        statistics.take(sample_of(&outputs_at(sample_s - step.start_s)), events);
    }
}
