//! Model Exchange's view of where the wheel is on the generated road: the discrete state (the
//! noise cell, the bump zone) that follows the position the importer's solver integrates.
//!
//! Co-Simulation's view of the same road is `cursor.rs`, and the two are different views on
//! purpose. The exact step moves the wheel by a travel it knows in advance, so its cursor
//! keeps the position inside the cell itself and walks the crossings of a step before taking
//! it. In Model Exchange the position is a continuous state (`x' = speed`) that the solver
//! integrates and hands back, so this road only follows it, a crossing being an event the
//! solver located to its own rounding (hence its tolerance grows with the position). They
//! share the road itself (`RoadProfile`, `NoiseStream`) and the bump's zones (`BumpZone`).

use super::super::cursor::BumpZone;
use crate::model::codec::{Reader, Writer};
use crate::model::parameters::{BumpParameters, RoadParameters};
use crate::model::road::{NoiseStream, RoadProfile};
use std::f64::consts::TAU;

/// What the road's discrete state did at an event.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct RoadEvents {
    /// Noise cells entered.
    pub cells_entered: u32,
    /// Bump edges reached (its start, its end).
    pub bump_edges: u32,
    /// The noise cell under the wheel after the event.
    pub cell: i64,
}

/// The generated road's discrete state: the cell under the wheel with its noise, and where
/// the wheel is with respect to the bump.
#[derive(Debug, Clone)]
pub(super) struct GeneratedRoad {
    pub(super) profile: RoadProfile,
    pub(super) bump: BumpParameters,
    pub(super) noise: NoiseStream,
    pub(super) cell: i64,
    pub(super) xi: f64,
    pub(super) zone: BumpZone,
}

impl GeneratedRoad {
    /// The road under a wheel at `position_m`.
    pub(super) fn at(road: RoadParameters, bump: BumpParameters, position_m: f64) -> Self {
        let profile = RoadProfile::new(road);
        let (cell, _) = profile.locate(position_m);
        let mut noise = NoiseStream::for_road(&road);
        let xi = noise.normal(cell);
        let zone = if !bump.is_active() || position_m < bump.start_m {
            BumpZone::Before
        } else if position_m < bump.start_m + bump.length_m {
            BumpZone::Inside
        } else {
            BumpZone::After
        };
        Self {
            profile,
            bump,
            noise,
            cell,
            xi,
            zone,
        }
    }

    /// Where the current cell ends, m.
    pub(super) fn cell_end_m(&self) -> f64 {
        (self.cell + 1) as f64 * self.profile.parameters.cell_length_m
    }

    /// The next bump edge ahead of the wheel, m (`None`: no bump, or past it).
    pub(super) fn next_edge_m(&self) -> Option<f64> {
        match self.zone {
            _ if !self.bump.is_active() => None,
            BumpZone::Before => Some(self.bump.start_m),
            BumpZone::Inside => Some(self.bump.start_m + self.bump.length_m),
            BumpZone::After => None,
        }
    }

    /// Positions closer than this to an edge count as on it, m: the solver integrates the
    /// distance, so at a predicted time event it lands on the edge within rounding.
    pub(super) fn tolerance_m(&self, edge_m: f64) -> f64 {
        1e-9 * self.profile.parameters.cell_length_m + 8.0 * f64::EPSILON * edge_m.abs()
    }

    /// The bump's term of `zg` at `position_m` and its slope along the road (0 off the bump).
    pub(super) fn bump_m(&self, position_m: f64) -> (f64, f64) {
        if self.zone != BumpZone::Inside {
            return (0.0, 0.0);
        }
        let half_height = 0.5 * self.bump.height_m;
        let rate = TAU / self.bump.length_m;
        let phase = rate * (position_m - self.bump.start_m);
        (
            half_height * (1.0 - phase.cos()),
            half_height * rate * phase.sin(),
        )
    }

    /// Moves the discrete state to the wheel's place: the cells and the bump edges it has
    /// reached, counted.
    pub(super) fn follow(&mut self, position_m: f64) -> RoadEvents {
        let mut crossed = RoadEvents::default();
        while position_m >= self.cell_end_m() - self.tolerance_m(self.cell_end_m()) {
            self.cell += 1;
            self.xi = self.noise.normal(self.cell);
            crossed.cells_entered += 1;
        }
        // The start puts the wheel on the bump, the end takes it off (both in one event if
        // the bump is shorter than the solver's step).
        while let Some(edge) = self.next_edge_m() {
            if position_m < edge - self.tolerance_m(edge) {
                break;
            }
            self.zone = match self.zone {
                BumpZone::Before => BumpZone::Inside,
                _ => BumpZone::After,
            };
            crossed.bump_edges += 1;
        }
        crossed.cell = self.cell;
        crossed
    }

    /// Writes the discrete state: the cell and the bump zone (the noise follows from them).
    pub(super) fn encode(&self, w: &mut Writer) {
        w.i64(self.cell);
        w.u8(self.zone.code());
    }

    /// Reads what [`Self::encode`] wrote, for a wheel at `position_m`: the road there, or why
    /// the bytes cannot be it.
    pub(super) fn decoded(&self, r: &mut Reader, position_m: f64) -> Result<Self, String> {
        let mut road = self.clone();
        let cell = r.i64("the noise cell")?;
        let zone = BumpZone::from_code(r.u8("the bump zone")?)?;
        let dx = road.profile.parameters.cell_length_m;
        // The cell the wheel is in, or the one it is about to leave at an event.
        let start = cell as f64 * dx;
        if !(start - road.tolerance_m(start)..=start + dx + road.tolerance_m(start + dx))
            .contains(&position_m)
        {
            return Err(format!(
                "the state's noise cell {cell} does not hold its road position {position_m} m (corrupt)"
            ));
        }
        if zone != BumpZone::Before && !road.bump.is_active() {
            return Err(
                "the state is on or past a bump this instance does not have (corrupt)".into(),
            );
        }
        road.cell = cell;
        road.xi = road.noise.normal(cell);
        road.zone = zone;
        Ok(road)
    }
}
