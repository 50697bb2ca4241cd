//! A quarter car in motion, for either interface: stepped exactly (Co-Simulation) or
//! integrated by the importer's solver (Model Exchange). Both answer the outputs through the
//! same view, so every output function serves both.

use super::settings::Settings;
use crate::model::codec::{Reader, Writer};
use crate::model::simulation::continuous::{ContinuousInputs, ContinuousQuarterCar};
use crate::model::{Occurrence, Simulation, Statistics, SuspensionParameters, View};

/// The quarter car of one instance. Both variants are kept inline: the instance is allocated
/// once, and each per-call path reads its variant without a second indirection.
#[allow(clippy::large_enum_variant)]
#[derive(Debug, Clone)]
pub enum Run {
    /// Co-Simulation: exact steps.
    Exact(Simulation),
    /// Model Exchange: the importer integrates the continuous states.
    Integrated(ContinuousQuarterCar),
}

/// The inputs as set, at this instant.
pub fn continuous_inputs(settings: &Settings) -> ContinuousInputs {
    ContinuousInputs {
        zg_m: settings.zg_m,
        road_velocity_m_per_s: settings.road_velocity_m_per_s,
        top_velocity_m_per_s: settings.top_velocity_m_per_s,
        actuator_force_n: settings.actuator_force_n,
        speed_m_per_s: settings.speed_m_per_s,
    }
}

impl Run {
    /// The outputs' view now, with the inputs as set.
    #[inline]
    pub fn view(&self, settings: &Settings) -> View<'_> {
        match self {
            Run::Exact(simulation) => simulation.view(&settings.inputs()),
            Run::Integrated(model) => model.view(&continuous_inputs(settings)),
        }
    }

    /// Records the events and warnings of the calls from now on (`true`), or not.
    #[inline]
    pub fn listen(&mut self, on: bool) {
        match self {
            Run::Exact(simulation) => simulation.listen(on),
            Run::Integrated(model) => model.listen(on),
        }
    }

    /// Whether events or warnings were recorded since the last [`Self::take_occurrences`].
    #[inline]
    pub fn has_occurrences(&self) -> bool {
        match self {
            Run::Exact(simulation) => simulation.has_occurrences(),
            Run::Integrated(model) => model.has_occurrences(),
        }
    }

    /// The events and warnings recorded since the last call, in time order.
    pub fn take_occurrences(&mut self) -> Vec<Occurrence> {
        match self {
            Run::Exact(simulation) => simulation.take_occurrences(),
            Run::Integrated(model) => model.take_occurrences(),
        }
    }

    /// The running statistics.
    pub fn statistics(&self) -> &Statistics {
        match self {
            Run::Exact(simulation) => simulation.statistics(),
            Run::Integrated(model) => model.statistics(),
        }
    }

    /// The suspension parameters in use, with the run's modes.
    pub fn suspension(&self) -> &SuspensionParameters {
        match self {
            Run::Exact(simulation) => simulation.suspension(),
            Run::Integrated(model) => model.suspension(),
        }
    }

    /// Takes new (validated) suspension parameters between steps or at an event, keeping
    /// the run's modes.
    pub fn set_suspension(&mut self, suspension: SuspensionParameters) {
        match self {
            Run::Exact(simulation) => simulation.set_suspension(suspension),
            Run::Integrated(model) => model.set_suspension(suspension),
        }
    }

    /// Writes the dynamic state (the interface is the caller's to save).
    pub fn encode(&self, w: &mut Writer) {
        match self {
            Run::Exact(simulation) => simulation.encode(w),
            Run::Integrated(model) => model.encode(w),
        }
    }

    /// Reads what [`Self::encode`] wrote into a run built from the same settings.
    pub fn decode(&mut self, r: &mut Reader) -> Result<(), String> {
        match self {
            Run::Exact(simulation) => simulation.decode(r),
            Run::Integrated(model) => model.decode(r),
        }
    }
}
