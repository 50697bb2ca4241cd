//! Which steps on the generated road take the speed-independent plant (`plant.rs`) instead of
//! the matrix exponential of their speed: a speed changed since the last step, a step that
//! stays in a cell or crosses cells (no bump edge); samples inside it are read from the plant
//! too. In either layout.

use super::super::comfort::WkFilter;
use super::super::parameters::SuspensionParameters;
use super::super::road::RoadWalker;
use super::generated::{
    event_tolerance_m, GeneratedDrive, PlainGenerated, PortedGenerated, StepShape, NOISE_INPUT,
    ROAD_NOISE,
};
use super::plant::{LivePlant, LiveRoad, PlainPlant, PortedPlant};
use nalgebra::{Const, DimMin, SVector};
use std::f64::consts::TAU;

/// A step the plant will take: its road, and where the road walker will be.
#[derive(Debug, Clone)]
pub(crate) struct LivePlan {
    road: LiveRoad,
    /// The walker after the cells crossed (None: no cell crossed; boxed, so that the plan of
    /// the common step stays small).
    walker: Option<Box<RoadWalker>>,
    crossings: u64,
    ends_on_boundary: bool,
}

/// The plant of a drive's layout.
pub(crate) trait PlantOf {
    /// The plant of the generator `m(row, column)` in this layout.
    fn plant(m: impl Fn(usize, usize) -> f64) -> Box<dyn LivePlant>;
}

impl PlantOf for PlainGenerated {
    fn plant(m: impl Fn(usize, usize) -> f64) -> Box<dyn LivePlant> {
        Box::new(PlainPlant::new(m))
    }
}

impl PlantOf for PortedGenerated {
    fn plant(m: impl Fn(usize, usize) -> f64) -> Box<dyn LivePlant> {
        Box::new(PortedPlant::new(m))
    }
}

impl<const N: usize, const WK: usize> GeneratedDrive<N, WK>
where
    Const<N>: DimMin<Const<N>, Output = Const<N>>,
    Self: PlantOf,
{
    /// The plan of a step of `step_s` at `speed` if the plant can take it: the speed changed
    /// since the last step (the path depends on the state alone, and the last speed is saved
    /// with it, so a restored state continues bit for bit), the step meets no bump edge, and
    /// the road's rates keep clear of the plant's eigenvalues. With `samples` the plant also
    /// readies its table for states inside the step.
    pub(super) fn plan_live(
        &mut self,
        suspension: &SuspensionParameters,
        wk: &WkFilter,
        speed: f64,
        step_s: f64,
        samples: bool,
    ) -> Option<LivePlan> {
        let changed = self.last_speed_bits != speed.to_bits();
        if !changed || !self.live_speed || speed <= 0.0 {
            return None;
        }
        if !matches!(
            self.shape(speed, step_s),
            StepShape::InsideCell | StepShape::CrossesCells
        ) {
            return None;
        }
        let (profile, bump, ports) = (&self.profile, &self.bump, &self.ports);
        let plant = self.plant.get_or_insert_with(|| {
            let generator = Self::generator(profile, bump, ports, suspension, wk, 0.0);
            Self::plant(|r, c| generator[(r, c)])
        });
        let dx = profile.parameters.cell_length_m;
        let tolerance = event_tolerance_m(dx);
        let mut road = LiveRoad {
            lambda: profile.decay_per_m * speed,
            level_per_xi: profile.noise_gain / profile.decay_per_m,
            omega: if bump.is_active() {
                TAU * speed / bump.length_m
            } else {
                0.0
            },
            ..LiveRoad::default()
        };
        road.level_m = road.level_per_xi * self.y[NOISE_INPUT];
        // The cells crossed, on a copy of the walker (the step may still fall back).
        let travel = speed * step_s;
        let mut crossing = dx - self.s_m;
        let mut walker = (crossing <= travel - tolerance).then(|| Box::new(self.walker.clone()));
        let mut crossings = 0u64;
        let ends_on_boundary = loop {
            if crossing > travel - tolerance {
                break crossing <= travel + tolerance;
            }
            let walker = walker.as_mut()?;
            let old_xi = walker.xi;
            walker.advance(profile);
            crossings += 1;
            road.jumps.push((crossing / speed, walker.xi - old_xi));
            crossing += dx;
        };
        let bumping = self.y[5] != 0.0 || self.y[6] != 0.0;
        if !plant.ready(step_s, road.lambda, road.omega, bumping, crossings > 0) {
            return None;
        }
        if samples && !plant.prepare_samples() {
            return None;
        }
        Some(LivePlan {
            road,
            walker,
            crossings,
            ends_on_boundary,
        })
    }

    /// Takes the step of `plan` (of `step_s` at `speed`), keeping its start for the samples
    /// inside it when `sampled`; false, with nothing done, if the plant's solves failed.
    pub(super) fn take_live(
        &mut self,
        plan: LivePlan,
        speed: f64,
        step_s: f64,
        sampled: bool,
    ) -> bool {
        let y0 = sampled.then_some(self.y);
        let Some(plant) = &self.plant else {
            return false;
        };
        if !plant.advance(self.y.as_mut_slice(), &plan.road) {
            return false;
        }
        if let Some(walker) = plan.walker {
            self.walker = *walker;
        }
        if plan.ends_on_boundary {
            self.walker.advance(&self.profile);
            self.s_m = 0.0;
            self.y[ROAD_NOISE] = self.walker.z_start_m;
        } else {
            let dx = self.profile.parameters.cell_length_m;
            let travel = speed * step_s;
            self.s_m = (self.s_m + travel - plan.crossings as f64 * dx).clamp(0.0, dx);
        }
        self.y[NOISE_INPUT] = self.walker.xi;
        if let Some(y0) = y0 {
            self.live_sampled = Some(Box::new((y0, plan.road)));
        }
        true
    }

    /// The state `sigma_s` into a step the plant took (see [`Self::take_live`]).
    pub(super) fn live_state_at(&self, sigma_s: f64) -> Option<SVector<f64, N>> {
        let (y0, road) = self.live_sampled.as_deref()?;
        let plant = self.plant.as_ref()?;
        let mut y = *y0;
        // The solves of this step's rates succeeded for its end: they do inside it too.
        plant
            .sample(y0.as_slice(), sigma_s, road, y.as_mut_slice())
            .then_some(y)
    }
}
