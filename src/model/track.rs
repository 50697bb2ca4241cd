//! A measured road along one track: the heights of a grid's rows at one lateral position,
//! linear between the rows (what a grid interpolated bilinearly is along a line of constant
//! `v`), and the road beyond the rows as OpenCRG's border modes define it. Between two rows the
//! road is a ramp in the distance travelled, so a step across rows is exact piece by piece.

use super::parameters::Shown;

/// What the road is beyond the grid's first and last rows.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Beyond {
    /// Height 0 (plus the offset).
    Zero,
    /// The height of the nearest border row (plus the offset).
    Keep,
    /// The rows repeated, the last row followed by the second (the first and last rows are one
    /// place of the period).
    Repeat,
    /// The rows mirrored at each border.
    Reflect,
}

/// One track of a measured road.
#[derive(Debug, Clone, PartialEq)]
pub struct TrackProfile {
    first_u_m: f64,
    spacing_m: f64,
    heights_m: Vec<f64>,
    beyond: Beyond,
    /// Added to the height beyond the rows with `Zero` and `Keep` (OpenCRG's `BORDER_OFFSET_U`;
    /// repeated and mirrored rows are the data again, without it), m.
    offset_beyond_m: f64,
    /// [`Self::fingerprint`], computed once: the track never changes.
    fingerprint: u64,
}

/// A piece of the track where its height is linear in `u`: from `start_u_m` (its height there
/// `start_height_m`) to `end_u_m`, with slope `slope` (m/m).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Piece {
    /// Where the piece starts, m.
    pub start_u_m: f64,
    /// Where it ends (the next row, or infinity), m.
    pub end_u_m: f64,
    /// The height at its start, m.
    pub start_height_m: f64,
    /// dz/du along it.
    pub slope: f64,
}

impl TrackProfile {
    /// The track whose rows are `heights_m` at `first_u_m + k spacing_m`; refused unless there are
    /// two rows at least, the spacing is positive and every value finite.
    pub fn new(
        first_u_m: f64,
        spacing_m: f64,
        heights_m: Vec<f64>,
        beyond: Beyond,
        offset_beyond_m: f64,
    ) -> Result<Self, String> {
        if heights_m.len() < 2 {
            return Err(format!(
                "a measured track needs two rows at least; it has {}",
                heights_m.len()
            ));
        }
        if !(spacing_m > 0.0 && spacing_m.is_finite() && first_u_m.is_finite()) {
            return Err(format!(
                "a measured track's rows must be spaced by a positive length from a finite start; they start at {} m, spaced by {} m",
                Shown(first_u_m),
                Shown(spacing_m)
            ));
        }
        if let Some(k) = heights_m.iter().position(|z| !z.is_finite()) {
            return Err(format!(
                "a measured track's height at row {k} is {}",
                Shown(heights_m[k])
            ));
        }
        if !offset_beyond_m.is_finite() {
            return Err(format!(
                "a measured track's offset beyond its rows is {}",
                Shown(offset_beyond_m)
            ));
        }
        let mut track = Self {
            first_u_m,
            spacing_m,
            heights_m,
            beyond,
            offset_beyond_m,
            fingerprint: 0,
        };
        track.fingerprint = track.digest();
        Ok(track)
    }

    /// The last row's `u`, m.
    pub fn last_u_m(&self) -> f64 {
        self.first_u_m + self.spacing_m * (self.heights_m.len() - 1) as f64
    }

    /// A digest of the rows, their place and the border mode (FNV-1a over their bits): what a
    /// saved state records of the road it was saved on, so that a state is not restored onto
    /// another road under the same file name.
    pub fn fingerprint(&self) -> u64 {
        self.fingerprint
    }

    /// The digest [`Self::fingerprint`] returns.
    fn digest(&self) -> u64 {
        let beyond = match self.beyond {
            Beyond::Zero => 1u64,
            Beyond::Keep => 2,
            Beyond::Repeat => 3,
            Beyond::Reflect => 4,
        };
        let words = [
            self.first_u_m.to_bits(),
            self.spacing_m.to_bits(),
            self.offset_beyond_m.to_bits(),
            beyond,
        ];
        let mut hash = 0xcbf2_9ce4_8422_2325_u64;
        for word in words
            .into_iter()
            .chain(self.heights_m.iter().map(|z| z.to_bits()))
        {
            for byte in word.to_le_bytes() {
                hash = (hash ^ u64::from(byte)).wrapping_mul(0x0000_0100_0000_01b3);
            }
        }
        hash
    }

    /// The rows' span, m.
    fn period_m(&self) -> f64 {
        self.spacing_m * (self.heights_m.len() - 1) as f64
    }

    /// `u` brought into the rows' span by the border mode, or `None` beyond them where the
    /// road is constant (`Zero`, `Keep`).
    fn inside(&self, u_m: f64) -> Option<f64> {
        let (first, last, period) = (self.first_u_m, self.last_u_m(), self.period_m());
        if (first..=last).contains(&u_m) {
            return Some(u_m);
        }
        match self.beyond {
            Beyond::Zero | Beyond::Keep => None,
            Beyond::Repeat => Some(first + (u_m - first).rem_euclid(period)),
            Beyond::Reflect => {
                let folded = (u_m - first).rem_euclid(2.0 * period);
                Some(
                    first
                        + if folded <= period {
                            folded
                        } else {
                            2.0 * period - folded
                        },
                )
            }
        }
    }

    /// The height at `u_m`, m.
    pub fn height_m(&self, u_m: f64) -> f64 {
        match self.inside(u_m) {
            Some(u) => {
                let (k, fraction) = self.row_and_fraction(u);
                let (a, b) = (self.heights_m[k], self.heights_m[k + 1]);
                a + fraction * (b - a)
            }
            None => self.constant_beyond(u_m),
        }
    }

    /// The height beyond the rows where it is constant.
    fn constant_beyond(&self, u_m: f64) -> f64 {
        let border = if u_m < self.first_u_m {
            self.heights_m[0]
        } else {
            self.heights_m[self.heights_m.len() - 1]
        };
        let base = if self.beyond == Beyond::Keep {
            border
        } else {
            0.0
        };
        base + self.offset_beyond_m
    }

    /// The row at or before `u` (inside the span) and the fraction of the way to the next.
    fn row_and_fraction(&self, u_m: f64) -> (usize, f64) {
        let position = ((u_m - self.first_u_m) / self.spacing_m).max(0.0);
        let last = self.heights_m.len() - 2;
        let k = (position.floor() as usize).min(last);
        (k, (position - k as f64).min(1.0))
    }

    /// The linear piece that the road takes from `u_m` on (in the direction of travel, `u`
    /// increasing): it starts at `u_m` itself with the height just after it (repeated rows jump
    /// from the last row's height to the first's where a period ends) and ends at the next row,
    /// at the border beyond which the road is constant, or never.
    pub fn piece_from(&self, u_m: f64) -> Piece {
        let (first, last, spacing) = (self.first_u_m, self.last_u_m(), self.spacing_m);
        let constant = |end_u_m: f64| Piece {
            start_u_m: u_m,
            end_u_m,
            start_height_m: self.constant_beyond(u_m),
            slope: 0.0,
        };
        match self.beyond {
            Beyond::Zero | Beyond::Keep if u_m < first => return constant(first),
            Beyond::Zero | Beyond::Keep if u_m >= last => return constant(f64::INFINITY),
            _ => {}
        }
        // The rows' spacing holds beyond the span too (a period is whole rows): the piece lies
        // between two neighbouring rows of the unfolded road, and its middle says which rows of
        // the span they are, and (reflected) in which direction.
        let mut row = ((u_m - first) / spacing).floor();
        if first + (row + 1.0) * spacing <= u_m {
            row += 1.0;
        }
        let start_row_u_m = first + row * spacing;
        let middle_m = start_row_u_m + 0.5 * spacing;
        let period = self.period_m();
        let reversed =
            self.beyond == Beyond::Reflect && (middle_m - first).rem_euclid(2.0 * period) > period;
        let mapped = self.inside(middle_m).unwrap_or(middle_m);
        let k = (((mapped - first) / spacing).floor() as usize).min(self.heights_m.len() - 2);
        let (from, to) = if reversed {
            (self.heights_m[k + 1], self.heights_m[k])
        } else {
            (self.heights_m[k], self.heights_m[k + 1])
        };
        let slope = (to - from) / spacing;
        Piece {
            start_u_m: u_m,
            // (As the test above computes it: past `u_m` whatever the rounding.)
            end_u_m: first + (row + 1.0) * spacing,
            start_height_m: from + (u_m - start_row_u_m) * slope,
            slope,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn track(beyond: Beyond) -> TrackProfile {
        TrackProfile::new(10.0, 0.5, vec![0.0, 0.02, -0.01, 0.03], beyond, 0.0).unwrap()
    }

    #[test]
    fn heights_are_linear_between_rows_and_pieces_end_at_the_next_row() {
        let t = track(Beyond::Keep);
        assert_eq!(t.height_m(10.0), 0.0);
        assert!((t.height_m(10.25) - 0.01).abs() < 1e-15);
        assert!((t.height_m(11.25) - 0.01).abs() < 1e-15);
        let piece = t.piece_from(10.6);
        assert_eq!(piece.end_u_m, 11.0);
        assert!((piece.slope - (-0.06)).abs() < 1e-12);
        assert!((piece.start_height_m - (0.02 - 0.006)).abs() < 1e-15);
        // Beyond: constant, no further rows.
        assert_eq!(t.height_m(20.0), 0.03);
        assert_eq!(t.piece_from(11.5).end_u_m, f64::INFINITY);
        assert_eq!(t.piece_from(3.0).end_u_m, 10.0);
    }

    #[test]
    fn repeat_and_reflect_continue_the_rows() {
        let repeat = track(Beyond::Repeat);
        let reflect = track(Beyond::Reflect);
        // The period ends with a jump from the last row (0.03) to the first (0).
        assert_eq!(repeat.piece_from(11.5).start_height_m, 0.0);
        assert!((repeat.piece_from(11.5).slope - 0.04).abs() < 1e-12);
        for u in [10.1, 10.7, 11.3] {
            // Each piece gives the height along it.
            for t in [repeat.clone(), reflect.clone()] {
                for shift in [-3.0, 0.0, 1.5, 4.5] {
                    let piece = t.piece_from(u + shift);
                    let along = piece.start_height_m + 0.1 * piece.slope;
                    assert!(
                        (along - t.height_m(u + shift + 0.1)).abs() < 1e-12,
                        "{:?}",
                        t.beyond
                    );
                }
            }
            assert!((repeat.height_m(u + 1.5) - repeat.height_m(u)).abs() < 1e-15);
            assert!((repeat.height_m(u - 3.0) - repeat.height_m(u)).abs() < 1e-15);
            assert!((reflect.height_m(11.5 + (11.5 - u)) - reflect.height_m(u)).abs() < 1e-15);
            assert!((reflect.height_m(10.0 - (u - 10.0)) - reflect.height_m(u)).abs() < 1e-15);
        }
        assert_eq!(repeat.piece_from(12.2).end_u_m, 12.5);
        let mirrored = reflect.piece_from(11.6);
        assert_eq!(mirrored.end_u_m, 12.0);
        assert!((mirrored.slope - (-0.01 - 0.03) / 0.5).abs() < 1e-12);
    }

    #[test]
    fn zero_beyond_adds_only_the_offset() {
        let t = TrackProfile::new(0.0, 1.0, vec![0.1, 0.2], Beyond::Zero, 0.005).unwrap();
        assert_eq!(t.height_m(-1.0), 0.005);
        assert_eq!(t.height_m(2.5), 0.005);
        assert!((t.height_m(0.5) - 0.15).abs() < 1e-15);
    }

    #[test]
    fn a_track_without_two_finite_rows_is_refused() {
        assert!(TrackProfile::new(0.0, 1.0, vec![0.1], Beyond::Keep, 0.0).is_err());
        assert!(TrackProfile::new(0.0, 0.0, vec![0.1, 0.2], Beyond::Keep, 0.0).is_err());
        let e = TrackProfile::new(0.0, 1.0, vec![0.1, f64::NAN], Beyond::Keep, 0.0).unwrap_err();
        assert!(e.contains("row 1 is NaN"), "{e}");
    }
}
