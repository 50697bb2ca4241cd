//! Model Exchange's view of a measured road ([`crate::model::track`]): the linear piece of the
//! track under the wheel since the last event, followed to the wheel's place at each event.
//!
//! Between events the road is that piece, extended: linear in the position the solver
//! integrates, so the equations are smooth for the solver, and each row of the grid is an event
//! (its indicator the distance to the piece's end, a time event predicted from the speed). A
//! repeated track's period ends with a jump of `zg`, at an event too. Co-Simulation steps the
//! same pieces exactly (`super::super::measured`).

use crate::model::codec::{Reader, Writer};
use crate::model::track::{Piece, TrackProfile};
use std::sync::Arc;

/// The measured road's discrete state: the track, and the piece the wheel is on.
#[derive(Debug, Clone)]
pub(super) struct MeasuredRoad {
    track: Arc<TrackProfile>,
    piece: Piece,
}

impl MeasuredRoad {
    /// The road under a wheel at `position_m`.
    pub(super) fn at(track: Arc<TrackProfile>, position_m: f64) -> Self {
        let piece = track.piece_from(position_m);
        let mut road = Self { track, piece };
        road.follow(position_m);
        road
    }

    /// `zg` at `position_m` on the current piece, m, and its slope along the road.
    pub(super) fn height_m(&self, position_m: f64) -> (f64, f64) {
        let piece = &self.piece;
        (
            piece.start_height_m + piece.slope * (position_m - piece.start_u_m),
            piece.slope,
        )
    }

    /// Where the current piece ends (the next row), m; infinite where the road is constant to
    /// the end.
    pub(super) fn piece_end_m(&self) -> f64 {
        self.piece.end_u_m
    }

    /// Positions closer than this to a row count as on it, m: the solver integrates the
    /// distance, so at a predicted time event it lands on the row within rounding.
    fn tolerance_m(&self, row_m: f64) -> f64 {
        1e-9 * (self.piece.end_u_m - self.piece.start_u_m).min(1.0)
            + 8.0 * f64::EPSILON * row_m.abs()
    }

    /// Moves to the piece under the wheel at `position_m`: the rows reached, counted.
    pub(super) fn follow(&mut self, position_m: f64) -> u32 {
        let mut rows = 0;
        while self.piece.end_u_m.is_finite()
            && position_m >= self.piece.end_u_m - self.tolerance_m(self.piece.end_u_m)
        {
            self.piece = self.track.piece_from(self.piece.end_u_m);
            rows += 1;
        }
        rows
    }

    /// Writes the discrete state: where the piece starts (the piece follows from it) and the
    /// track's fingerprint.
    pub(super) fn encode(&self, w: &mut Writer) {
        w.u64(self.track.fingerprint());
        w.f64(self.piece.start_u_m);
    }

    /// Reads what [`Self::encode`] wrote, for a wheel at `position_m`: the road there, or why
    /// the bytes cannot be it.
    pub(super) fn decoded(&self, r: &mut Reader, position_m: f64) -> Result<Self, String> {
        let saved = r.u64("the measured road's fingerprint")?;
        if saved != self.track.fingerprint() {
            return Err(format!(
                "the state was saved on another measured road (fingerprint {saved:016x}; road.file now reads as {:016x})",
                self.track.fingerprint()
            ));
        }
        let start_u_m = r.finite("the measured road's piece")?;
        let piece = self.track.piece_from(start_u_m);
        let tolerance_m = self.tolerance_m(piece.end_u_m.min(start_u_m.abs() + 1.0));
        if !(start_u_m - tolerance_m..=piece.end_u_m + tolerance_m).contains(&position_m) {
            return Err(format!(
                "the state's piece of the measured road, from u = {start_u_m} m to {} m, does not hold its road position {position_m} m (corrupt)",
                piece.end_u_m
            ));
        }
        Ok(Self {
            track: self.track.clone(),
            piece,
        })
    }
}
