//! Where the wheel is on the generated road: the noise cell it is in, how far into it, and
//! where it stands to the bump. The one walk over the road's events (cell boundaries, bump
//! edges) that the exact stepper and the live speed both take, with its codec. (Model
//! Exchange follows the solver's position instead: `continuous/road.rs` says why.)

use super::super::codec::{Reader, Writer};
use super::super::parameters::{BumpParameters, RoadParameters};
use super::super::road::{RoadProfile, RoadWalker};
use super::layout::GENERATED_ROAD_STATES;
use std::f64::consts::TAU;

/// Where the wheel is relative to the bump (in Co-Simulation's cursor and in Model Exchange's
/// road alike).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum BumpZone {
    /// Before its start (in Model Exchange also where there is no bump).
    Before,
    /// On it.
    Inside,
    /// Past its end (in Co-Simulation also where there is no bump).
    After,
}

impl BumpZone {
    /// The byte a saved state holds.
    pub(super) fn code(self) -> u8 {
        match self {
            BumpZone::Before => 0,
            BumpZone::Inside => 1,
            BumpZone::After => 2,
        }
    }

    /// The zone of a saved byte.
    pub(super) fn from_code(code: u8) -> Result<Self, String> {
        match code {
            0 => Ok(BumpZone::Before),
            1 => Ok(BumpZone::Inside),
            2 => Ok(BumpZone::After),
            other => Err(format!(
                "bump zone {other} is none of before (0), on (1), after (2) (corrupt)"
            )),
        }
    }
}

/// How a step meets the road's events.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum StepShape {
    /// It stays inside the current cell, away from the bump's edges.
    InsideCell,
    /// It crosses cell boundaries inside it, and no bump edge.
    CrossesCells,
    /// It ends on a cell boundary (within rounding), and meets no bump edge.
    EndsOnBoundary,
    /// A bump edge is inside it or at its end.
    MeetsBumpEdge,
}

/// The cells a travel crossed ([`RoadCursor::walk_cells`]).
#[derive(Debug, Clone, Copy)]
pub(super) struct CellWalk {
    /// Cell boundaries crossed inside the travel.
    pub(super) crossings: u64,
    /// Whether the travel ends on the next boundary (within rounding).
    pub(super) ends_on_boundary: bool,
}

/// The bump's states `(hb, bc, bs)` after an edge: entering at phase 0, or leaving.
pub(super) type BumpStates = (f64, f64, f64);

/// Where the cursor is, to go back there ([`RoadCursor::mark`], [`RoadCursor::return_to`]).
#[derive(Debug, Clone, Copy)]
pub(super) struct CursorMark {
    cell: i64,
    z_start_m: f64,
    xi: f64,
    shadow_m: f64,
    s_m: f64,
    zone: BumpZone,
}

/// The wheel's place on the generated road.
#[derive(Debug, Clone)]
pub(super) struct RoadCursor {
    pub(super) profile: RoadProfile,
    pub(super) bump: BumpParameters,
    pub(super) walker: RoadWalker,
    /// The bump's phase rate per metre travelled, `2π / bump.length`, rad/m (0 with no bump).
    pub(super) bump_phase_per_m: f64,
    /// How far into the current cell the wheel is, m.
    s_m: f64,
    zone: BumpZone,
}

impl RoadCursor {
    /// The wheel at `road.offset` (a position within rounding of a cell's end is the next
    /// cell's start), with the road's states `[zn, bc, bs, ξ, hb]` there.
    pub(super) fn locate(
        road: RoadParameters,
        bump: BumpParameters,
    ) -> (Self, [f64; GENERATED_ROAD_STATES]) {
        let profile = RoadProfile::new(road);
        let dx = road.cell_length_m;
        let tolerance = event_tolerance_m(dx);
        let (mut cell, mut s) = profile.locate(road.offset_m);
        if s > dx - tolerance {
            cell += 1;
            s = 0.0;
        }
        let walker = RoadWalker::at_cell(&profile, cell);
        let position = cell as f64 * dx + s;
        let noise = profile.value_in_cell(walker.z_start_m, walker.xi, s);
        let (mut half, mut bc, mut bs) = (0.0, 0.0, 0.0);
        let zone = if !bump.is_active() || position >= bump.start_m + bump.length_m - tolerance {
            BumpZone::After
        } else if position >= bump.start_m - tolerance {
            half = 0.5 * bump.height_m;
            let phase = TAU * (position - bump.start_m).max(0.0) / bump.length_m;
            bc = half * phase.cos();
            bs = half * phase.sin();
            BumpZone::Inside
        } else {
            BumpZone::Before
        };
        let xi = walker.xi;
        let cursor = Self {
            profile,
            bump,
            walker,
            bump_phase_per_m: if bump.is_active() {
                TAU / bump.length_m
            } else {
                0.0
            },
            s_m: s,
            zone,
        };
        (cursor, [noise, bc, bs, xi, half])
    }

    /// The length of a noise cell, m.
    #[inline]
    pub(super) fn cell_length_m(&self) -> f64 {
        self.profile.parameters.cell_length_m
    }

    /// Positions closer than this to an event count as on it.
    #[inline]
    pub(super) fn tolerance_m(&self) -> f64 {
        event_tolerance_m(self.cell_length_m())
    }

    /// Where the wheel is along the road, m.
    fn position_m(&self) -> f64 {
        self.walker.cell as f64 * self.cell_length_m() + self.s_m
    }

    /// How far the next cell boundary is, m.
    #[inline]
    pub(super) fn to_cell_m(&self) -> f64 {
        self.cell_length_m() - self.s_m
    }

    /// How far the next bump edge is, m (0 if it is due, infinite after the bump).
    pub(super) fn to_bump_edge_m(&self) -> f64 {
        match self.zone {
            BumpZone::Before => (self.bump.start_m - self.position_m()).max(0.0),
            BumpZone::Inside => {
                (self.bump.start_m + self.bump.length_m - self.position_m()).max(0.0)
            }
            BumpZone::After => f64::INFINITY,
        }
    }

    /// How a step of `step_s` at `speed` meets the cell boundaries and the bump's edges.
    pub(super) fn shape(&self, speed: f64, step_s: f64) -> StepShape {
        let tolerance = self.tolerance_m();
        let travel = speed * step_s;
        let to_cell = self.to_cell_m();
        if self.to_bump_edge_m() <= travel + tolerance {
            StepShape::MeetsBumpEdge
        } else if travel < to_cell - tolerance {
            StepShape::InsideCell
        } else if speed > 0.0 && travel > to_cell + tolerance {
            StepShape::CrossesCells
        } else {
            StepShape::EndsOnBoundary
        }
    }

    /// Whether a travel of `travel_m` crosses a cell boundary before its end.
    #[inline]
    pub(super) fn crosses_cell(&self, travel_m: f64) -> bool {
        self.to_cell_m() <= travel_m - self.tolerance_m()
    }

    /// Walks the cursor's walker over the cell boundaries that a travel of `travel_m` from
    /// here crosses before its end (the travel meets no bump edge), calling `jump(at_m, Δξ)`
    /// at each with its distance from here; [`Self::settle`] then moves the wheel.
    pub(super) fn walk_cells(&mut self, travel_m: f64, jump: impl FnMut(f64, f64)) -> CellWalk {
        let from_m = self.to_cell_m();
        walk(&self.profile, &mut self.walker, from_m, travel_m, jump)
    }

    /// [`Self::walk_cells`] on a copy of the cursor's walker, for a step that may still be
    /// taken another way.
    pub(super) fn walk_cells_on(
        &self,
        walker: &mut RoadWalker,
        travel_m: f64,
        jump: impl FnMut(f64, f64),
    ) -> CellWalk {
        walk(&self.profile, walker, self.to_cell_m(), travel_m, jump)
    }

    /// Moves the wheel by `travel_m` after [`Self::walk_cells`] walked `walker` over it:
    /// `walker` becomes the cursor's, and a travel that ends on a boundary starts the next
    /// cell. The noise's value at the new cell's start if it did.
    pub(super) fn settle(
        &mut self,
        walker: Option<RoadWalker>,
        walk: CellWalk,
        travel_m: f64,
    ) -> Option<f64> {
        if let Some(walker) = walker {
            self.walker = walker;
        }
        if walk.ends_on_boundary {
            self.walker.advance(&self.profile);
            self.s_m = 0.0;
            Some(self.walker.z_start_m)
        } else {
            let dx = self.cell_length_m();
            self.s_m = (self.s_m + travel_m - walk.crossings as f64 * dx).clamp(0.0, dx);
            None
        }
    }

    /// Moves the wheel by `travel_m` inside its cell.
    #[inline]
    pub(super) fn move_within_cell(&mut self, travel_m: f64) {
        self.s_m += travel_m;
    }

    /// Moves the wheel onto the next cell's start: the noise's value there.
    pub(super) fn enter_next_cell(&mut self) -> f64 {
        self.walker.advance(&self.profile);
        self.s_m = 0.0;
        self.walker.z_start_m
    }

    /// Crosses the bump edge the wheel is at: the bump's new states, if there was an edge.
    pub(super) fn cross_bump_edge(&mut self) -> Option<BumpStates> {
        match self.zone {
            BumpZone::Before => {
                let half = 0.5 * self.bump.height_m;
                self.zone = BumpZone::Inside;
                Some((half, half, 0.0))
            }
            BumpZone::Inside => {
                self.zone = BumpZone::After;
                Some((0.0, 0.0, 0.0))
            }
            BumpZone::After => None,
        }
    }

    /// Where the cursor is now.
    #[inline]
    pub(super) fn mark(&self) -> CursorMark {
        CursorMark {
            cell: self.walker.cell,
            z_start_m: self.walker.z_start_m,
            xi: self.walker.xi,
            shadow_m: self.walker.shadow_m(),
            s_m: self.s_m,
            zone: self.zone,
        }
    }

    /// Back to `mark` (the noise stream seeks to its cell).
    pub(super) fn return_to(&mut self, mark: &CursorMark) {
        self.walker
            .move_to(mark.cell, mark.z_start_m, mark.xi, mark.shadow_m);
        self.s_m = mark.s_m;
        self.zone = mark.zone;
    }

    /// Writes the cursor.
    pub(super) fn encode(&self, w: &mut Writer) {
        w.i64(self.walker.cell);
        w.f64s(&[
            self.walker.z_start_m,
            self.walker.xi,
            self.walker.shadow_m(),
            self.s_m,
        ]);
        w.u8(self.zone.code());
    }

    /// Reads what [`Self::encode`] wrote, for a wheel at `position_m` along the road (the
    /// cursor changes only if every field reads back and fits).
    pub(super) fn decode(&mut self, r: &mut Reader, position_m: f64) -> Result<(), String> {
        let cell = r.i64("the road cell")?;
        let mut values = [0.0; 4];
        r.finite_into(&mut values, "the road state")?;
        let [z_start, xi, shadow, s] = values;
        let dx = self.cell_length_m();
        if !(0.0..=dx).contains(&s) {
            return Err(format!(
                "the position in the cell, {s} m, is outside the cell"
            ));
        }
        // The cell and the position in it are where the distance travelled puts the wheel
        // (up to rounding of the two running sums).
        let placed = cell as f64 * dx + s;
        if (placed - position_m).abs() > 1e-3 * dx + 1e-9 * position_m.abs() {
            return Err(format!(
                "the road cell {cell} and position {s} m in it put the wheel at {placed} m, but the distance travelled puts it at {position_m} m (corrupt)"
            ));
        }
        let zone = BumpZone::from_code(r.u8("the bump zone")?)?;
        self.walker.move_to(cell, z_start, xi, shadow);
        self.s_m = s;
        self.zone = zone;
        Ok(())
    }
}

/// Walks `walker` over the cell boundaries from `first_crossing_m` on, every cell length,
/// that a travel of `travel_m` crosses before its end: the one walk of the crossings.
fn walk(
    profile: &RoadProfile,
    walker: &mut RoadWalker,
    first_crossing_m: f64,
    travel_m: f64,
    mut jump: impl FnMut(f64, f64),
) -> CellWalk {
    let dx = profile.parameters.cell_length_m;
    let tolerance = event_tolerance_m(dx);
    let mut crossing = first_crossing_m;
    let mut crossings = 0u64;
    let ends_on_boundary = loop {
        if crossing > travel_m - tolerance {
            break crossing <= travel_m + tolerance;
        }
        let old_xi = walker.xi;
        walker.advance(profile);
        crossings += 1;
        jump(crossing, walker.xi - old_xi);
        crossing += dx;
    };
    CellWalk {
        crossings,
        ends_on_boundary,
    }
}

/// Positions closer than this to a cell boundary or bump edge count as on it (rounding of the
/// accumulated position is far smaller; a sliver step would only cost a matrix exponential).
fn event_tolerance_m(cell_length_m: f64) -> f64 {
    1e-9 * cell_length_m
}
