//! The generated drive's step over the road's events: inside one cell, one exponential; across
//! cell boundaries alone, one exponential with the noise jumps superposed; at a boundary or a
//! bump edge, piece by piece with the road's states changed at each.

use super::super::comfort::WkFilter;
use super::super::exact::JumpResponse;
use super::cursor::StepShape;
use super::generated::GeneratedDrive;
use super::layout::{BUMP_COS, BUMP_HALF_HEIGHT, BUMP_SIN, NOISE_INPUT, ROAD_NOISE};
use super::live_speed::{LiveSpeed, PlantOf};
use super::tables::keyed;
use nalgebra::{Const, DimMin};

impl<const N: usize, const WK: usize> GeneratedDrive<N, WK>
where
    Const<N>: DimMin<Const<N>, Output = Const<N>>,
    LiveSpeed<N>: PlantOf,
{
    /// Steps `step_s` at `speed` by the exponential of its speed, split at cell boundaries
    /// and bump edges.
    pub(super) fn step_over_events(&mut self, wk: &WkFilter, speed: f64, step_s: f64) {
        match self.cursor.shape(speed, step_s) {
            StepShape::InsideCell => {
                self.propagate(wk, step_s, speed);
                self.cursor.move_within_cell(speed * step_s);
                return;
            }
            StepShape::CrossesCells => {
                self.advance_by_superposition(wk, speed, step_s);
                return;
            }
            StepShape::EndsOnBoundary | StepShape::MeetsBumpEdge => {}
        }
        let tolerance = self.cursor.tolerance_m();
        let mut remaining = step_s;
        loop {
            let travel = speed * remaining;
            let to_cell = self.cursor.to_cell_m();
            let to_bump = self.cursor.to_bump_edge_m();
            let to_event = to_cell.min(to_bump);
            if travel < to_event - tolerance {
                self.propagate(wk, remaining, speed);
                self.cursor.move_within_cell(travel);
                return;
            }
            let last = travel <= to_event + tolerance;
            let duration = if last { remaining } else { to_event / speed };
            self.propagate(wk, duration, speed);
            if to_cell <= to_event + tolerance {
                self.y[ROAD_NOISE] = self.cursor.enter_next_cell();
                self.y[NOISE_INPUT] = self.cursor.walker.xi;
            } else {
                self.cursor.move_within_cell(to_event);
            }
            if to_bump <= to_event + tolerance {
                if let Some((half, cos, sin)) = self.cursor.cross_bump_edge() {
                    self.y[BUMP_HALF_HEIGHT] = half;
                    self.y[BUMP_COS] = cos;
                    self.y[BUMP_SIN] = sin;
                }
            }
            if last {
                return;
            }
            remaining -= duration;
        }
    }

    /// A step that crosses cell boundaries (but no bump edge) in one go: the system is linear,
    /// so `y(h) = e^{M h} y(0) + Σ_j e^{M (h - τ_j)} e_ξ Δξ_j` over the noise jumps `Δξ_j` at
    /// `τ_j`, with the jump response read from a [`JumpResponse`] instead of a matrix
    /// exponential per split. For steps of [`StepShape::CrossesCells`].
    fn advance_by_superposition(&mut self, wk: &WkFilter, speed: f64, step_s: f64) {
        let travel = speed * step_s;
        self.propagate(wk, step_s, speed);
        let (cursor, ports, suspension) = (&self.cursor, &self.ports, &self.suspension);
        // (While a table span is set, the response over that span serves every piece of it.)
        let response = keyed(
            &mut self.noise_response,
            self.table_span_s.unwrap_or(step_s),
            speed.to_bits(),
            |span_s| {
                let generator = Self::generator(cursor, ports, suspension, wk, speed);
                JumpResponse::new(&generator, NOISE_INPUT, span_s)
            },
        );
        let (y, jumps) = (&mut self.y, &mut self.jumps);
        let walk = self.cursor.walk_cells(travel, |at_m, jump| {
            let at_s = at_m / speed;
            response.add_column((step_s - at_s).max(0.0), jump, y);
            jumps.push((at_s, jump));
        });
        if let Some(z_start) = self.cursor.settle(None, walk, travel) {
            self.y[ROAD_NOISE] = z_start;
        }
        self.y[NOISE_INPUT] = self.cursor.walker.xi;
    }
}
