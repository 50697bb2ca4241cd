//! The rigid body's parameters and its generalized coordinates (heave, pitch, roll): what the
//! body's motion and its outputs are written in.

use super::super::parameters::{require_between, require_finite, require_positive, ParameterError};

/// The four corners, in the order of the contract's `frontLeft`, `frontRight`, `rearLeft`,
/// `rearRight`.
pub const CORNERS: usize = 4;

/// Heave, pitch, roll.
pub const DEGREES_OF_FREEDOM: usize = 3;

/// A generalized vector: heave (m, N, ...), pitch (rad, N.m, ...), roll (rad, N.m, ...).
pub type Generalized = [f64; DEGREES_OF_FREEDOM];

/// The body's parameters (the contract's names in refusals).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BodyParameters {
    /// `mass`, kg.
    pub mass_kg: f64,
    /// `inertia.pitch`, kg m².
    pub pitch_inertia_kg_m2: f64,
    /// `inertia.roll`, kg m².
    pub roll_inertia_kg_m2: f64,
    /// `cg.toFrontAxle` (a), m.
    pub cg_to_front_axle_m: f64,
    /// `wheelbase` (L), m.
    pub wheelbase_m: f64,
    /// `track.front`, m.
    pub front_track_m: f64,
    /// `track.rear`, m.
    pub rear_track_m: f64,
    /// `seat.x`, m.
    pub seat_x_m: f64,
    /// `seat.y`, m.
    pub seat_y_m: f64,
}

impl BodyParameters {
    /// The paper's vehicle, fully loaded (the contract's start values).
    pub const PAPER: Self = Self {
        mass_kg: 1450.0,
        pitch_inertia_kg_m2: 1761.75,
        roll_inertia_kg_m2: 600.0,
        cg_to_front_axle_m: 0.9,
        wheelbase_m: 2.25,
        front_track_m: 1.32,
        rear_track_m: 1.37,
        seat_x_m: 0.0,
        seat_y_m: 0.0,
    };

    /// Every parameter in its domain.
    pub fn validate(&self) -> Result<(), ParameterError> {
        require_positive("mass", self.mass_kg)?;
        require_positive("inertia.pitch", self.pitch_inertia_kg_m2)?;
        require_positive("inertia.roll", self.roll_inertia_kg_m2)?;
        require_positive("wheelbase", self.wheelbase_m)?;
        require_between(
            "cg.toFrontAxle",
            self.cg_to_front_axle_m,
            (0.0, self.wheelbase_m),
            "the centre of gravity lies between the axles (0 to wheelbase)",
        )?;
        require_positive("track.front", self.front_track_m)?;
        require_positive("track.rear", self.rear_track_m)?;
        require_finite("seat.x", self.seat_x_m)?;
        require_finite("seat.y", self.seat_y_m)
    }

    /// Where each strut meets the body, `(x, y)` from the centre of gravity, m.
    pub fn corner_positions(&self) -> [(f64, f64); CORNERS] {
        let front = self.cg_to_front_axle_m;
        let rear = front - self.wheelbase_m;
        let (half_front, half_rear) = (0.5 * self.front_track_m, 0.5 * self.rear_track_m);
        [
            (front, half_front),
            (front, -half_front),
            (rear, half_rear),
            (rear, -half_rear),
        ]
    }

    /// The row that gives a point's vertical motion from the generalized one: `[1, x, y]`.
    pub fn point_row((x, y): (f64, f64)) -> Generalized {
        [1.0, x, y]
    }

    /// The seat's row.
    pub fn seat_row(&self) -> Generalized {
        Self::point_row((self.seat_x_m, self.seat_y_m))
    }

    /// The generalized accelerations (heave m/s², pitch and roll rad/s²) of upward corner
    /// forces `forces_n`: the force and its moments over the mass and the inertias.
    pub fn accelerations(&self, forces_n: &[f64; CORNERS]) -> Generalized {
        let mut generalized = [0.0; DEGREES_OF_FREEDOM];
        for (&force, position) in forces_n.iter().zip(self.corner_positions()) {
            for (g, r) in generalized.iter_mut().zip(Self::point_row(position)) {
                *g += r * force;
            }
        }
        [
            generalized[0] / self.mass_kg,
            generalized[1] / self.pitch_inertia_kg_m2,
            generalized[2] / self.roll_inertia_kg_m2,
        ]
    }

    /// Each front corner's share of the mass, `m (L - a) / (2 L)`, kg.
    pub fn front_corner_mass_kg(&self) -> f64 {
        self.mass_kg * (self.wheelbase_m - self.cg_to_front_axle_m) / (2.0 * self.wheelbase_m)
    }

    /// Each rear corner's share of the mass, `m a / (2 L)`, kg.
    pub fn rear_corner_mass_kg(&self) -> f64 {
        self.mass_kg * self.cg_to_front_axle_m / (2.0 * self.wheelbase_m)
    }
}

/// `Σ row_i v_i`.
pub fn dot(row: &Generalized, v: &Generalized) -> f64 {
    row.iter().zip(v).map(|(r, v)| r * v).sum()
}
