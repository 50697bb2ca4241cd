//! Which steps on the generated road take the speed-independent plant (`plant.rs`) instead of
//! the matrix exponential of their speed: a speed changed since the last step, a step that
//! stays in a cell or crosses cells, no samples inside; in either layout.

use super::super::comfort::WkFilter;
use super::super::parameters::SuspensionParameters;
use super::generated::{
    event_tolerance_m, GeneratedDrive, PlainGenerated, PortedGenerated, StepShape, NOISE_INPUT,
    ROAD_NOISE,
};
use super::plant::{LivePlant, PlainPlant, PortedPlant};
use nalgebra::{Const, DimMin};
use std::f64::consts::TAU;

/// A step at a speed changed since the last one, without the matrix exponential of that speed.
pub(crate) trait LiveSpeed {
    /// Takes the step from the speed-independent plant if it can (the speed changed, no table
    /// of this (step, speed) is cached, the step stays in a cell or crosses cells, no samples
    /// inside); true if it did.
    fn try_live_speed(
        &mut self,
        suspension: &SuspensionParameters,
        wk: &WkFilter,
        speed: f64,
        step_s: f64,
    ) -> bool;
}

impl<const N: usize, const WK: usize> LiveSpeed for GeneratedDrive<N, WK>
where
    Const<N>: DimMin<Const<N>, Output = Const<N>>,
    Self: PlantOf,
{
    fn try_live_speed(
        &mut self,
        suspension: &SuspensionParameters,
        wk: &WkFilter,
        speed: f64,
        step_s: f64,
    ) -> bool {
        // The path depends on the state alone (the speed of the last step is saved with it), so
        // a restored state continues bit for bit.
        let changed =
            std::mem::replace(&mut self.last_speed_bits, speed.to_bits()) != speed.to_bits();
        let prepared = std::mem::take(&mut self.prepared);
        if !changed || prepared || !self.live_speed || speed <= 0.0 {
            return false;
        }
        if !matches!(
            self.shape(speed, step_s),
            StepShape::InsideCell | StepShape::CrossesCells
        ) {
            return false;
        }
        let (profile, bump, ports) = (&self.profile, &self.bump, &self.ports);
        let plant = self.plant.get_or_insert_with(|| {
            let generator = Self::generator(profile, bump, ports, suspension, wk, 0.0);
            Self::plant(|r, c| generator[(r, c)])
        });
        // The road's rates at this speed, and the noise jumps of the cells crossed.
        let dx = profile.parameters.cell_length_m;
        let tolerance = event_tolerance_m(dx);
        let lambda = profile.decay_per_m * speed;
        let level_per_xi = profile.noise_gain / profile.decay_per_m;
        let omega = if bump.is_active() {
            TAU * speed / bump.length_m
        } else {
            0.0
        };
        let travel = speed * step_s;
        let mut crossing = dx - self.s_m;
        // A copy of the walker for the cells crossed (the step may still fall back), only if
        // the step crosses any.
        let mut walker = (crossing <= travel - tolerance).then(|| self.walker.clone());
        let mut jumps = Vec::new();
        let mut crossings = 0u64;
        let ends_on_boundary = loop {
            if crossing > travel - tolerance {
                break crossing <= travel + tolerance;
            }
            let Some(walker) = walker.as_mut() else {
                return false;
            };
            let old_xi = walker.xi;
            walker.advance(profile);
            crossings += 1;
            let at_s = crossing / speed;
            jumps.push((
                (step_s - at_s).max(0.0),
                (walker.xi - old_xi) * level_per_xi,
            ));
            crossing += dx;
        };
        let level = level_per_xi * self.y[NOISE_INPUT];
        if !plant.advance(self.y.as_mut_slice(), step_s, lambda, level, omega, &jumps) {
            return false;
        }
        if let Some(walker) = walker {
            self.walker = walker;
        }
        if ends_on_boundary {
            self.walker.advance(profile);
            self.s_m = 0.0;
            self.y[ROAD_NOISE] = self.walker.z_start_m;
        } else {
            self.s_m = (self.s_m + travel - crossings as f64 * dx).clamp(0.0, dx);
        }
        self.y[NOISE_INPUT] = self.walker.xi;
        true
    }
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
