//! The vehicle's sprung body as a rigid body: heave, pitch and roll about the centre of
//! gravity (small angles, linear), driven by the dynamic forces of its four struts. With four
//! QuarterCar corners (`body.source` = 2) it makes the seven-degree-of-freedom vehicle the
//! paper names but did not build.
//!
//! Axes: x forward of the centre of gravity, y to the left, z up. A point's vertical
//! displacement is `heave + x pitch + y roll` (pitch nose up, roll left side up). States are
//! deviations from static equilibrium: the forces are the struts' dynamic forces, gravity and
//! the static loads excluded.
//!
//! The principal axes are taken through the centre of gravity, so the mass matrix is diagonal
//! and each degree of freedom is a double integrator of its generalized force. With forces
//! that are polynomials of degree 2 over a step (held, or ramped by their derivatives), the
//! motion is a polynomial: the step is exact in closed form. The seat's ISO 2631-1 Wk filter
//! is driven by the seat acceleration, itself such a polynomial, and is stepped exactly by the
//! exponential of the filter augmented with the polynomial's chain.

pub mod outputs;

use super::codec::{Reader, Writer};
use super::comfort::{WkFilter, WK_STATES};
use super::parameters::{require_between, require_finite, require_positive, ParameterError};
use super::simulation::Ramp;
use super::statistics::{Events, Sample, SamplingPlan, Statistics};
use nalgebra::{SMatrix, SVector};

pub use outputs::View;

/// The four corners, in the order of the contract's `frontLeft`, `frontRight`, `rearLeft`,
/// `rearRight`.
pub const CORNERS: usize = 4;

/// Heave, pitch, roll.
pub const DEGREES_OF_FREEDOM: usize = 3;

/// The Wk filter augmented with the seat acceleration's chain `[a, a', a'']`.
const AUGMENTED: usize = WK_STATES + 3;

/// How many step lengths' transition matrices are kept.
const CACHED_LENGTHS: usize = 4;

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

/// The body in motion: its state, the seat's comfort filter and statistics.
#[derive(Debug, Clone)]
pub struct BodySimulation {
    /// The parameters.
    pub body: BodyParameters,
    wk: WkFilter,
    time_s: f64,
    /// What the sum of the steps lost to rounding (Kahan): the time stays the exact sum of the
    /// steps, so that it meets the sample grid `start + k interval` within its tolerance over
    /// any run (plain sums drift by 1e-7 s in a million steps of 1 ms).
    time_compensation_s: f64,
    /// Heave (m), pitch and roll (rad).
    position: Generalized,
    /// Their rates.
    velocity: Generalized,
    /// The seat's Wk filter states.
    w: SVector<f64, WK_STATES>,
    statistics: Statistics,
    /// `e^{M τ}` of the augmented filter, by the bits of `τ`.
    transitions: Vec<(u64, SMatrix<f64, AUGMENTED, AUGMENTED>)>,
}

impl BodySimulation {
    /// At rest in static equilibrium at `start_s`, the comfort sampled from `plan` (with
    /// `forces_n` acting if a sample is due at the start).
    pub fn new(
        body: BodyParameters,
        plan: SamplingPlan,
        start_s: f64,
        forces_n: &[f64; CORNERS],
    ) -> Self {
        let mut simulation = Self {
            body,
            wk: WkFilter::iso_2631(),
            time_s: start_s,
            time_compensation_s: 0.0,
            position: [0.0; DEGREES_OF_FREEDOM],
            velocity: [0.0; DEGREES_OF_FREEDOM],
            w: SVector::zeros(),
            statistics: Statistics::new(plan),
            transitions: Vec::with_capacity(CACHED_LENGTHS),
        };
        simulation.statistics.skip_before(start_s);
        if simulation.statistics.next_time_s() <= start_s + simulation.statistics.tolerance_s() {
            simulation.take_sample(forces_n);
        }
        simulation
    }

    /// The sampling plan of the seat's comfort (no tire and no travel limit here).
    pub fn plan(start_s: f64, interval_s: f64) -> SamplingPlan {
        SamplingPlan {
            start_s,
            interval_s,
            static_load_n: f64::INFINITY,
            travel_limit_m: f64::INFINITY,
            body_outputs: true,
        }
    }

    /// The time, s.
    pub fn time_s(&self) -> f64 {
        self.time_s
    }

    /// The comfort statistics of the seat (its acceleration is the statistics' body
    /// acceleration).
    pub fn statistics(&self) -> &Statistics {
        &self.statistics
    }

    /// One exact step of `step_s` under corner forces ramped as `forces`, with the comfort
    /// sampled at every sample time the step reaches. A step whose motion or comfort would
    /// leave the range of floating point (forces or a step beyond any vehicle's) is refused
    /// and the state kept, so that every state stays one a saved state can hold.
    pub fn step(&mut self, step_s: f64, forces: &[Ramp; CORNERS]) -> Result<(), String> {
        let before = (
            self.time_s,
            self.time_compensation_s,
            self.position,
            self.velocity,
            self.w,
            self.statistics,
        );
        self.step_unchecked(step_s, forces);
        let finite = self.time_s.is_finite()
            && self
                .position
                .iter()
                .chain(&self.velocity)
                .all(|v| v.is_finite())
            && self.w.iter().all(|v| v.is_finite())
            && self.statistics.is_finite();
        if finite {
            return Ok(());
        }
        (
            self.time_s,
            self.time_compensation_s,
            self.position,
            self.velocity,
            self.w,
            self.statistics,
        ) = before;
        Err(format!(
            "a step of {step_s} s from t = {} s under corner forces {:?} N would take the body's motion or comfort beyond the range of floating point; the step is refused and the state kept",
            self.time_s,
            forces.map(|f| f.value)
        ))
    }

    fn step_unchecked(&mut self, step_s: f64, forces: &[Ramp; CORNERS]) {
        let corrected_step = step_s - self.time_compensation_s;
        let end_s = self.time_s + corrected_step;
        let compensation = (end_s - self.time_s) - corrected_step;
        let tolerance = self
            .statistics
            .tolerance_s()
            .max(4.0 * f64::EPSILON * end_s.abs());
        let mut forces = *forces;
        // What is left of the step, kept as a length (not as end - now, which rounds): a step
        // with no sample inside advances by exactly `step_s`, whose exponential is cached.
        let mut remaining_s = step_s;
        loop {
            let sample_s = self.statistics.next_time_s();
            if sample_s > end_s + tolerance {
                break;
            }
            // A sample within rounding of the step's end is the end's: no sliver of a piece
            // (each new length would cost an exponential).
            let piece = if sample_s >= end_s - tolerance {
                remaining_s
            } else {
                (sample_s - self.time_s).clamp(0.0, remaining_s)
            };
            self.advance(piece, &forces);
            forces = forces.map(|f| f.at(piece));
            remaining_s -= piece;
            self.time_s = if remaining_s == 0.0 { end_s } else { sample_s };
            self.take_sample(&forces.map(|f| f.value));
        }
        self.advance(remaining_s, &forces);
        self.time_s = end_s;
        self.time_compensation_s = compensation;
    }

    /// The generalized accelerations of the forces' value, rate and acceleration.
    fn polynomial(&self, forces: &[Ramp; CORNERS]) -> [Generalized; 3] {
        [
            self.body.accelerations(&forces.map(|f| f.value)),
            self.body.accelerations(&forces.map(|f| f.rate)),
            self.body.accelerations(&forces.map(|f| f.acceleration)),
        ]
    }

    /// Moves the state `duration_s` on: the rigid body in closed form, the filter by the
    /// exponential of its augmented generator.
    fn advance(&mut self, duration_s: f64, forces: &[Ramp; CORNERS]) {
        if duration_s <= 0.0 {
            return;
        }
        let t = duration_s;
        let [a0, a1, a2] = self.polynomial(forces);
        for i in 0..DEGREES_OF_FREEDOM {
            self.position[i] += self.velocity[i] * t
                + a0[i] * t * t / 2.0
                + a1[i] * t * t * t / 6.0
                + a2[i] * t * t * t * t / 24.0;
            self.velocity[i] += a0[i] * t + a1[i] * t * t / 2.0 + a2[i] * t * t * t / 6.0;
        }
        let seat = self.body.seat_row();
        let mut y = SVector::<f64, AUGMENTED>::zeros();
        y.fixed_rows_mut::<WK_STATES>(0).copy_from(&self.w);
        y[WK_STATES] = dot(&seat, &a0);
        y[WK_STATES + 1] = dot(&seat, &a1);
        y[WK_STATES + 2] = dot(&seat, &a2);
        let slot = self.transition(t);
        let y = self.transitions[slot].1 * y;
        self.w = y.fixed_rows::<WK_STATES>(0).into_owned();
    }

    /// The augmented filter's generator: `[w; a; a'; a'']` with `w' = A w + B a` and the
    /// acceleration's chain `a -> a' -> a''` (its third derivative 0).
    fn generator(&self) -> SMatrix<f64, AUGMENTED, AUGMENTED> {
        let mut generator = SMatrix::<f64, AUGMENTED, AUGMENTED>::zeros();
        self.wk.write_rows(&mut generator, 0, &[(WK_STATES, 1.0)]);
        generator[(WK_STATES, WK_STATES + 1)] = 1.0;
        generator[(WK_STATES + 1, WK_STATES + 2)] = 1.0;
        generator
    }

    /// The slot of `e^{M τ}` of the augmented filter, cached by the bits of `τ`. Masters that keep their
    /// time in integer nanoseconds (libcosim) pass steps that differ in the last bits: such a
    /// step is a cached one times `e^{M δ}` for the tiny difference `δ`, whose Taylor series
    /// to the third power is exact in floating point (`|M δ|` is below 1e-6), so no step pays
    /// for a new exponential because of rounding.
    fn transition(&mut self, duration_s: f64) -> usize {
        let key = duration_s.to_bits();
        if let Some(slot) = self.transitions.iter().position(|(k, _)| *k == key) {
            return slot;
        }
        let generator = self.generator();
        let near = self
            .transitions
            .iter()
            .find(|(k, _)| (f64::from_bits(*k) - duration_s).abs() <= 1e-9 * duration_s);
        let matrix = match near {
            Some((k, cached)) => {
                let small = generator * (duration_s - f64::from_bits(*k));
                let square = small * small;
                cached * (SMatrix::identity() + small + square / 2.0 + square * small / 6.0)
            }
            None => (generator * duration_s).exp(),
        };
        if self.transitions.len() == CACHED_LENGTHS {
            self.transitions.remove(0);
        }
        self.transitions.push((key, matrix));
        self.transitions.len() - 1
    }

    fn take_sample(&mut self, forces_n: &[f64; CORNERS]) {
        let seat_acceleration = dot(&self.body.seat_row(), &self.body.accelerations(forces_n));
        let sample = Sample {
            body_acceleration: seat_acceleration,
            suspension_deflection: 0.0,
            tire_dynamic_load: 0.0,
            weighted_acceleration: self.wk.output(self.w.as_slice()),
        };
        self.statistics.take(sample, &mut Events::default());
    }

    /// The outputs' view now, under forces `forces_n`.
    pub fn view(&self, forces_n: &[f64; CORNERS]) -> View<'_> {
        View {
            body: &self.body,
            wk: &self.wk,
            position: self.position,
            velocity: self.velocity,
            acceleration: self.body.accelerations(forces_n),
            w: self.w.into(),
        }
    }

    /// The views of the first and second time derivatives, right-sided, under `forces`.
    pub fn derivative_views(&self, forces: &[Ramp; CORNERS]) -> (View<'_>, View<'_>) {
        let [a0, a1, a2] = self.polynomial(forces);
        let seat = self.body.seat_row();
        let (a, b) = (&self.wk.a, &self.wk.b);
        let w1 = a * self.w + b * dot(&seat, &a0);
        let w2 = a * w1 + b * dot(&seat, &a1);
        let view = |position, velocity, acceleration, w: SVector<f64, WK_STATES>| View {
            body: &self.body,
            wk: &self.wk,
            position,
            velocity,
            acceleration,
            w: w.into(),
        };
        (view(self.velocity, a0, a1, w1), view(a0, a1, a2, w2))
    }

    /// Writes the state (the parameters follow from the settings).
    pub fn encode(&self, w: &mut Writer) {
        w.f64s(&[self.time_s, self.time_compensation_s]);
        w.f64s(&self.position);
        w.f64s(&self.velocity);
        w.f64s(self.w.as_slice());
        self.statistics.encode(w);
    }

    /// Reads what [`Self::encode`] wrote into a simulation built from the same settings.
    pub fn decode(&mut self, r: &mut Reader) -> Result<(), String> {
        let time = r.finite("the body's time")?;
        let compensation = r.finite("the body's time compensation")?;
        r.finite_into(&mut self.position, "the body's position")?;
        r.finite_into(&mut self.velocity, "the body's velocity")?;
        r.finite_into(self.w.as_mut_slice(), "a comfort filter state")?;
        let statistics = Statistics::decode(self.statistics.plan, r)?;
        // The next sample is the first one not yet taken: not before now, and (once sampling
        // has begun) at most one interval ahead. Otherwise the next step would take samples
        // that were never due, or billions of them.
        let next_s = statistics.next_time_s();
        let interval = statistics.plan.interval_s;
        let slack = statistics
            .tolerance_s()
            .max(4.0 * f64::EPSILON * time.abs())
            + 1e-9 * interval;
        let behind = next_s < time - slack;
        let ahead = statistics.next_index() > 0 && next_s - interval > time + slack;
        if behind || ahead || compensation.abs() > 1e-6 * (time.abs() + 1.0) {
            return Err(format!(
                "the state's time {time} s (compensation {compensation} s) does not fit its next comfort sample at {next_s} s (corrupt)"
            ));
        }
        self.time_s = time;
        self.time_compensation_s = compensation;
        self.statistics = statistics;
        Ok(())
    }
}

/// A view of the directional derivative: the accelerations of corner forces `seed_n` alone.
pub fn seed_view<'a>(
    body: &'a BodyParameters,
    wk: &'a WkFilter,
    seed_n: &[f64; CORNERS],
) -> View<'a> {
    View {
        body,
        wk,
        position: [0.0; DEGREES_OF_FREEDOM],
        velocity: [0.0; DEGREES_OF_FREEDOM],
        acceleration: body.accelerations(seed_n),
        w: [0.0; WK_STATES],
    }
}
