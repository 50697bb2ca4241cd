//! A step on a measured track ([`crate::model::track`], a simulation built on
//! [`super::car::Track::Measured`]): the external road's `zg` follows the
//! track's linear pieces, the step split where the wheel passes a row of the grid, each piece
//! exact (a ramp of `zg`, as the external road steps one), a jump where a repeated track's
//! period ends. The wheel is at the simulation's position along the road (`road.offset` plus
//! the distance travelled), the track's `u`.

use super::car::Simulation;
use super::values::Inputs;
use crate::model::ramp::Ramp;
use crate::model::statistics::Events;
use crate::model::track::{Piece, TrackProfile};

impl Simulation {
    /// [`Self::checked_step`] on the simulation's measured road, `zg` from it whatever
    /// `input.zg_m` says, the speed held: refused as a whole, the state kept, if any piece of
    /// it would leave floating point.
    pub(super) fn checked_step_on_track(
        &mut self,
        step_s: f64,
        speed_m_per_s: f64,
        input: Inputs,
    ) -> Result<Events, String> {
        self.kept_unless_finite(step_s, &input, |simulation| {
            simulation.step_on_track(step_s, speed_m_per_s, input)
        })
    }

    /// The piece of the measured road that starts at `u_m`, and the piece after it where the
    /// wheel is within `rounding_s` of its end at `speed_m_per_s`.
    fn piece_ahead(&self, u_m: f64, speed_m_per_s: f64, rounding_s: f64) -> Piece {
        let track: &TrackProfile = self
            .measured
            .as_deref()
            .expect("a step on a track is taken only on a measured road");
        let piece = track.piece_from(u_m);
        if to_row_s(&piece, u_m, speed_m_per_s) <= rounding_s {
            track.piece_from(piece.end_u_m)
        } else {
            piece
        }
    }

    /// The pieces of one step on the measured road.
    fn step_on_track(&mut self, step_s: f64, speed_m_per_s: f64, input: Inputs) -> Events {
        let mut events = Events::default();
        let mut done_s = 0.0;
        self.table_step_s = Some(step_s);
        loop {
            let left_s = step_s - done_s;
            let u_m = self.offset_m + self.distance_m;
            // A wheel within rounding of a row takes the piece after it; a rest within rounding
            // of the step's end joins the piece.
            let rounding_s = 1e-12 * step_s;
            let piece = self.piece_ahead(u_m, speed_m_per_s, rounding_s);
            let to_row = to_row_s(&piece, u_m, speed_m_per_s);
            let piece_s = if to_row >= left_s - rounding_s {
                left_s
            } else {
                to_row
            };

            let mut on_track = input.at(done_s);
            on_track.zg_m = Ramp {
                value: piece.start_height_m,
                rate: piece.slope * speed_m_per_s,
                ..Ramp::default()
            };
            events = events.or(self.step_ported(piece_s, speed_m_per_s, on_track));
            // (The last piece ends the step: counting up to it in floating point might not.)
            if piece_s == left_s {
                break;
            }
            done_s += piece_s;
        }
        self.table_step_s = None;
        events
    }
}

/// The time to the end of `piece` from `u_m` at `speed_m_per_s`, s (a standing wheel, or one
/// beyond the last row of a kept road, stays on its piece: infinite).
fn to_row_s(piece: &Piece, u_m: f64, speed_m_per_s: f64) -> f64 {
    if speed_m_per_s > 0.0 {
        (piece.end_u_m - u_m) / speed_m_per_s
    } else {
        f64::INFINITY
    }
}
