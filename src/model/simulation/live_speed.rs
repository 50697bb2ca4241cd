//! Which steps on the generated road take the speed-independent plant (`plant.rs`) instead of
//! the matrix exponential of their speed: a speed changed since the last step, a step that
//! stays in a cell or crosses cells (no bump edge); samples inside it are read from the plant
//! too. In either layout: [`LiveSpeed`] takes the road's cursor and the drive's state.

use super::super::road::RoadWalker;
use super::cursor::{CellWalk, RoadCursor, StepShape};
use super::layout::{
    BUMP_COS, BUMP_SIN, NOISE_INPUT, PLAIN_GENERATED_STATES, PORTED_GENERATED_STATES, ROAD_NOISE,
};
use super::plant::{LivePlant, LiveRoad, PlainPlant, PortedPlant};
use nalgebra::SVector;
use std::f64::consts::TAU;

/// A step the plant will take: its road, and where the road walker will be.
#[derive(Debug, Clone)]
pub(super) struct LivePlan {
    road: LiveRoad,
    /// The walker after the cells crossed (None: no cell crossed; boxed, so that the plan of
    /// the common step stays small).
    walker: Option<Box<RoadWalker>>,
    walk: CellWalk,
}

/// The start state and road of a step the plant took, for the samples inside it.
#[derive(Debug, Clone)]
pub(super) struct LiveStep<const N: usize> {
    pub(super) start: SVector<f64, N>,
    pub(super) road: LiveRoad,
}

/// The live speed of a generated-road drive with `N` states: the plant of its layout, built
/// on the first changed speed, and the speed of the last step.
#[derive(Debug, Clone)]
pub(super) struct LiveSpeed<const N: usize> {
    /// Whether a changed speed may take the plant's resolvent (else its own exponential).
    pub(super) enabled: bool,
    plant: Option<Box<dyn LivePlant>>,
    /// The bits of the speed of the last step.
    last_speed_bits: u64,
}

/// The plant of a layout of `N` states.
pub(super) trait PlantOf {
    /// The plant of the generator `m(row, column)` in this layout.
    fn plant(m: impl Fn(usize, usize) -> f64) -> Box<dyn LivePlant>;
}

impl PlantOf for LiveSpeed<PLAIN_GENERATED_STATES> {
    fn plant(m: impl Fn(usize, usize) -> f64) -> Box<dyn LivePlant> {
        Box::new(PlainPlant::new(m))
    }
}

impl PlantOf for LiveSpeed<PORTED_GENERATED_STATES> {
    fn plant(m: impl Fn(usize, usize) -> f64) -> Box<dyn LivePlant> {
        Box::new(PortedPlant::new(m))
    }
}

impl<const N: usize> Default for LiveSpeed<N> {
    fn default() -> Self {
        Self {
            enabled: true,
            plant: None,
            last_speed_bits: 0,
        }
    }
}

impl<const N: usize> LiveSpeed<N>
where
    Self: PlantOf,
{
    /// The same live speed for another layout: the last speed kept, the plant rebuilt for it.
    pub(super) fn for_layout<const M: usize>(&self) -> LiveSpeed<M> {
        LiveSpeed {
            enabled: self.enabled,
            plant: None,
            last_speed_bits: self.last_speed_bits,
        }
    }

    /// The speed of the last step, as bits (saved with a state: the path of the next step
    /// depends on it).
    pub(super) fn last_speed_bits(&self) -> u64 {
        self.last_speed_bits
    }

    /// Restores [`Self::last_speed_bits`].
    pub(super) fn set_last_speed_bits(&mut self, bits: u64) {
        self.last_speed_bits = bits;
    }

    /// A step at `speed` is being taken.
    pub(super) fn record_speed(&mut self, speed: f64) {
        self.last_speed_bits = speed.to_bits();
    }

    /// Forgets the plant (the parameters it was built from changed).
    pub(super) fn forget_plant(&mut self) {
        self.plant = None;
    }

    /// Hands the plant over (to be kept for the modes the corner leaves).
    pub(super) fn take_plant(&mut self) -> Option<Box<dyn LivePlant>> {
        self.plant.take()
    }

    /// Takes a plant built for the current parameters (or none).
    pub(super) fn put_plant(&mut self, plant: Option<Box<dyn LivePlant>>) {
        self.plant = plant;
    }

    /// The plan of a step of `step_s` at `speed` from the state `y` at `cursor`, if the
    /// plant can take it: the speed changed since the last step (the path depends on the
    /// state alone, and the last speed is saved with it, so a restored state continues bit for
    /// bit), the step meets no bump edge, and the road's rates keep clear of the plant's
    /// eigenvalues. `generator(speed)` is the drive's; with `samples` the plant also readies
    /// its table for states inside the step.
    pub(super) fn plan(
        &mut self,
        cursor: &RoadCursor,
        y: &SVector<f64, N>,
        speed: f64,
        step_s: f64,
        samples: bool,
        generator: impl FnOnce() -> nalgebra::SMatrix<f64, N, N>,
    ) -> Option<LivePlan> {
        let changed = self.last_speed_bits != speed.to_bits();
        if !changed || !self.enabled || speed <= 0.0 {
            return None;
        }
        if !matches!(
            cursor.shape(speed, step_s),
            StepShape::InsideCell | StepShape::CrossesCells
        ) {
            return None;
        }
        let plant = self.plant.get_or_insert_with(|| {
            let m = generator();
            Self::plant(|r, c| m[(r, c)])
        });
        let (profile, bump) = (&cursor.profile, &cursor.bump);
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
        road.level_m = road.level_per_xi * y[NOISE_INPUT];
        // The cells crossed, on a copy of the walker (the step may still fall back).
        let travel = speed * step_s;
        let mut walker = cursor
            .crosses_cell(travel)
            .then(|| Box::new(cursor.walker.clone()));
        let walk = match walker.as_deref_mut() {
            Some(walker) => cursor.walk_cells_on(walker, travel, |at_m, jump| {
                road.jumps.push((at_m / speed, jump));
            }),
            None => CellWalk {
                crossings: 0,
                ends_on_boundary: cursor.to_cell_m() <= travel + cursor.tolerance_m(),
            },
        };
        let bumping = y[BUMP_COS] != 0.0 || y[BUMP_SIN] != 0.0;
        if !plant.ready(step_s, road.lambda, road.omega, bumping, walk.crossings > 0) {
            return None;
        }
        if samples && !plant.prepare_samples() {
            return None;
        }
        Some(LivePlan { road, walker, walk })
    }

    /// Takes the step of `plan` (of `step_s` at `speed`) on `y` and `cursor`, returning the
    /// road it took (for the samples inside it); `None`, with nothing done, if the plant's
    /// solves failed.
    pub(super) fn take(
        &self,
        plan: LivePlan,
        cursor: &mut RoadCursor,
        y: &mut SVector<f64, N>,
        speed: f64,
        step_s: f64,
    ) -> Option<LiveRoad> {
        let plant = self.plant.as_ref()?;
        if !plant.advance(y.as_mut_slice(), &plan.road) {
            return None;
        }
        if let Some(z_start) = cursor.settle(plan.walker.map(|w| *w), plan.walk, speed * step_s) {
            y[ROAD_NOISE] = z_start;
        }
        y[NOISE_INPUT] = cursor.walker.xi;
        Some(plan.road)
    }

    /// The state `sigma_s` into a step the plant took (see [`Self::take`]); `None` if a
    /// solve failed.
    pub(super) fn state_at(&self, step: &LiveStep<N>, sigma_s: f64) -> Option<SVector<f64, N>> {
        let plant = self.plant.as_ref()?;
        let mut y = step.start;
        plant
            .sample(step.start.as_slice(), sigma_s, &step.road, y.as_mut_slice())
            .then_some(y)
    }
}
