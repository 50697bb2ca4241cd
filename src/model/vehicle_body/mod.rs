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

pub mod body;
pub mod outputs;
pub mod tilt;

use super::clock::{ClockLabels, SampledClock};
use super::codec::{Reader, Writer};
use super::comfort::{WkFilter, WK_STATES};
use super::exact::TransitionCache;
use super::ramp::Ramp;
use super::statistics::{Events, Sample, SamplingPlan, Statistics};
use nalgebra::{SMatrix, SVector};
use tilt::{past_small_angles, Tilt, TiltLog};

pub use body::{dot, BodyParameters, Generalized, CORNERS, DEGREES_OF_FREEDOM};
pub use outputs::View;

/// The continuous states of Model Exchange: heave, pitch, roll, their rates, the seat's Wk
/// filter.
pub const CONTINUOUS_STATES: usize = 2 * DEGREES_OF_FREEDOM + WK_STATES;

/// The states' nominal magnitudes, in their order: centimetres and centiradians, and their
/// rates per second; the filter's states at the size of a weighted acceleration.
pub const NOMINALS: [f64; CONTINUOUS_STATES] = [
    0.01, 0.01, 0.01, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1,
];

/// The seat acceleration's chain `[a, a', a'']` over a step.
const CHAIN: usize = 3;

/// The chain, then the Wk filter it drives.
const AUGMENTED: usize = CHAIN + WK_STATES;

/// The seat's Wk filter driven by the seat acceleration, a polynomial of degree 2 over the
/// step: `[a; a'; a''; w]` with `a -> a' -> a''` (its third derivative 0) and `w' = A w + B a`.
/// The chain leads and depends only on itself, the block structure the shared
/// [`TransitionCache`] steps exactly (cached per step length, near steps included).
fn augmented_generator(wk: &WkFilter) -> SMatrix<f64, AUGMENTED, AUGMENTED> {
    let mut generator = SMatrix::<f64, AUGMENTED, AUGMENTED>::zeros();
    generator[(0, 1)] = 1.0;
    generator[(1, 2)] = 1.0;
    wk.write_rows(&mut generator, CHAIN, &[(0, 1.0)]);
    generator
}

/// What of the body changes as it moves: everything a step may change, so that a step the
/// body cannot take is undone by restoring one copy.
#[derive(Debug, Clone, Copy)]
struct Motion {
    /// The time, kept as the exact sum of the steps so that it meets the sample grid
    /// `start + k interval` within its tolerance over any run, and the comfort statistics.
    clock: SampledClock,
    /// Heave (m), pitch and roll (rad).
    position: Generalized,
    /// Their rates.
    velocity: Generalized,
    /// The seat's Wk filter states.
    w: SVector<f64, WK_STATES>,
    /// Whether pitch or roll was past the small angles where last checked (an episode).
    tilted: bool,
}

impl Motion {
    /// Whether every value is finite (what a saved state can hold).
    fn is_finite(&self) -> bool {
        self.position
            .iter()
            .chain(&self.velocity)
            .chain(self.w.iter())
            .all(|v| v.is_finite())
            && self.clock.is_finite()
    }
}

/// The body in motion: its state, the seat's comfort filter and statistics.
#[derive(Debug, Clone)]
pub struct BodySimulation {
    /// The parameters.
    pub body: BodyParameters,
    wk: WkFilter,
    motion: Motion,
    /// `e^{M τ}` of the seat's filter augmented with its input's chain, per step length.
    transitions: TransitionCache<AUGMENTED>,
    /// The episodes past the small angles begun since last taken (not saved).
    tilts: TiltLog,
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
            motion: Motion {
                clock: SampledClock::new(plan, start_s),
                position: [0.0; DEGREES_OF_FREEDOM],
                velocity: [0.0; DEGREES_OF_FREEDOM],
                w: SVector::zeros(),
                tilted: false,
            },
            transitions: TransitionCache::default(),
            tilts: TiltLog::default(),
        };
        if simulation.motion.clock.sample_due_now() {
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
            rebound_limit_m: f64::INFINITY,
            stops: [false, false],
            body_outputs: true,
            unilateral_tire: false,
        }
    }

    /// The time, s.
    pub fn time_s(&self) -> f64 {
        self.motion.clock.time_s()
    }

    /// The comfort statistics of the seat (its acceleration is the statistics' body
    /// acceleration).
    pub fn statistics(&self) -> &Statistics {
        &self.motion.clock.statistics
    }

    /// One exact step of `step_s` under corner forces ramped as `forces`, with the comfort
    /// sampled at every sample time the step reaches. A step whose motion or comfort would
    /// leave the range of floating point (forces or a step beyond any vehicle's) is refused
    /// and the state kept, so that every state stays one a saved state can hold.
    /// Returns the time an episode past the small angles began at the step's end, if one did.
    pub fn step(&mut self, step_s: f64, forces: &[Ramp; CORNERS]) -> Result<Option<f64>, String> {
        self.motion.clock.check_step(step_s)?;
        let before = self.motion;
        self.step_unchecked(step_s, forces);
        if self.motion.is_finite() {
            return Ok(self.check_angles());
        }
        self.motion = before;
        Err(format!(
            "a step of {step_s} s from t = {} s under corner forces {:?} N would take the body's motion or comfort beyond the range of floating point; the step is refused and the state kept",
            self.motion.clock.time_s(),
            forces.map(|f| f.value)
        ))
    }

    fn step_unchecked(&mut self, step_s: f64, forces: &[Ramp; CORNERS]) {
        let step = self.motion.clock.begin(step_s);
        let (end_s, tolerance) = (step.end_s, step.tolerance_s);
        let mut forces = *forces;
        // What is left of the step, kept as a length (not as end - now, which rounds): a step
        // with no sample inside advances by exactly `step_s`, whose exponential is cached.
        let mut remaining_s = step_s;
        loop {
            let sample_s = self.motion.clock.next_sample_s();
            if sample_s > end_s + tolerance {
                break;
            }
            // A sample within rounding of the step's end is the end's: no sliver of a piece
            // (each new length would cost an exponential).
            let piece = if sample_s >= end_s - tolerance {
                remaining_s
            } else {
                (sample_s - self.motion.clock.time_s()).clamp(0.0, remaining_s)
            };
            self.advance(piece, &forces);
            forces = forces.map(|f| f.at(piece));
            remaining_s -= piece;
            self.motion
                .clock
                .set_time(if remaining_s == 0.0 { end_s } else { sample_s });
            self.take_sample(&forces.map(|f| f.value));
        }
        self.advance(remaining_s, &forces);
        self.motion.clock.finish(&step);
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
            self.motion.position[i] += self.motion.velocity[i] * t
                + a0[i] * t * t / 2.0
                + a1[i] * t * t * t / 6.0
                + a2[i] * t * t * t * t / 24.0;
            self.motion.velocity[i] += a0[i] * t + a1[i] * t * t / 2.0 + a2[i] * t * t * t / 6.0;
        }
        let seat = self.body.seat_row();
        let mut y = SVector::<f64, AUGMENTED>::zeros();
        y[0] = dot(&seat, &a0);
        y[1] = dot(&seat, &a1);
        y[2] = dot(&seat, &a2);
        y.fixed_rows_mut::<WK_STATES>(CHAIN)
            .copy_from(&self.motion.w);
        let wk = &self.wk;
        self.transitions
            .propagate::<0, CHAIN>(&mut y, t, 0.0, || augmented_generator(wk));
        self.motion.w = y.fixed_rows::<WK_STATES>(CHAIN).into_owned();
    }

    fn take_sample(&mut self, forces_n: &[f64; CORNERS]) {
        let seat_acceleration = dot(&self.body.seat_row(), &self.body.accelerations(forces_n));
        let sample = Sample {
            body_acceleration: seat_acceleration,
            suspension_deflection: 0.0,
            tire_dynamic_load: 0.0,
            weighted_acceleration: self.wk.output(self.motion.w.as_slice()),
        };
        // The body's samples have no deflection or tire load: they begin no warning.
        let _none = self
            .motion
            .clock
            .statistics
            .take(sample, &mut Events::default());
    }

    /// The outputs' view now, under forces `forces_n`.
    pub fn view(&self, forces_n: &[f64; CORNERS]) -> View<'_> {
        View {
            body: &self.body,
            wk: &self.wk,
            position: self.motion.position,
            velocity: self.motion.velocity,
            acceleration: self.body.accelerations(forces_n),
            w: self.motion.w.into(),
        }
    }

    /// The views of the first and second time derivatives, right-sided, under `forces`.
    pub fn derivative_views(&self, forces: &[Ramp; CORNERS]) -> (View<'_>, View<'_>) {
        let [a0, a1, a2] = self.polynomial(forces);
        let seat = self.body.seat_row();
        let (a, b) = (&self.wk.a, &self.wk.b);
        let w1 = a * self.motion.w + b * dot(&seat, &a0);
        let w2 = a * w1 + b * dot(&seat, &a1);
        let view = |position, velocity, acceleration, w: SVector<f64, WK_STATES>| View {
            body: &self.body,
            wk: &self.wk,
            position,
            velocity,
            acceleration,
            w: w.into(),
        };
        (view(self.motion.velocity, a0, a1, w1), view(a0, a1, a2, w2))
    }

    /// Model Exchange: the continuous states, `[heave, pitch, roll, their rates, w]`.
    pub fn continuous_states(&self) -> [f64; CONTINUOUS_STATES] {
        let mut x = [0.0; CONTINUOUS_STATES];
        x[..DEGREES_OF_FREEDOM].copy_from_slice(&self.motion.position);
        x[DEGREES_OF_FREEDOM..2 * DEGREES_OF_FREEDOM].copy_from_slice(&self.motion.velocity);
        x[2 * DEGREES_OF_FREEDOM..].copy_from_slice(self.motion.w.as_slice());
        x
    }

    /// Model Exchange: sets the continuous states (finite: the FMI layer refuses others).
    pub fn set_continuous_states(&mut self, x: &[f64; CONTINUOUS_STATES]) {
        let (position, rest) = x.split_at(DEGREES_OF_FREEDOM);
        let (velocity, w) = rest.split_at(DEGREES_OF_FREEDOM);
        self.motion.position.copy_from_slice(position);
        self.motion.velocity.copy_from_slice(velocity);
        self.motion.w.copy_from_slice(w);
    }

    /// Model Exchange: the time derivatives of the states `x` under corner forces `forces_n`:
    /// linear, so along a direction (`dx`, `dforces_n`) the same function gives the
    /// directional derivative.
    pub fn rates(
        &self,
        x: &[f64; CONTINUOUS_STATES],
        forces_n: &[f64; CORNERS],
    ) -> [f64; CONTINUOUS_STATES] {
        let accelerations = self.body.accelerations(forces_n);
        let seat = dot(&self.body.seat_row(), &accelerations);
        let w = SVector::<f64, WK_STATES>::from_column_slice(&x[2 * DEGREES_OF_FREEDOM..]);
        let w_rate = self.wk.a * w + self.wk.b * seat;
        let mut rates = [0.0; CONTINUOUS_STATES];
        rates[..DEGREES_OF_FREEDOM].copy_from_slice(&x[DEGREES_OF_FREEDOM..2 * DEGREES_OF_FREEDOM]);
        rates[DEGREES_OF_FREEDOM..2 * DEGREES_OF_FREEDOM].copy_from_slice(&accelerations);
        rates[2 * DEGREES_OF_FREEDOM..].copy_from_slice(w_rate.as_slice());
        rates
    }

    /// Model Exchange: sets the time (finite, and not before the last event: the FMI layer
    /// checks both).
    pub fn set_time(&mut self, time_s: f64) {
        self.motion.clock.set_time(time_s);
    }

    /// Model Exchange: an event now, under `forces_n`: the comfort samples due are taken and
    /// the angles checked. Returns the next sample's time (the next time event), and the time
    /// an episode past the small angles began, if one did.
    pub fn event(&mut self, forces_n: &[f64; CORNERS]) -> (f64, Option<f64>) {
        while self.motion.clock.sample_due_now() {
            self.take_sample(forces_n);
        }
        (self.motion.clock.next_sample_s(), self.check_angles())
    }

    /// Whether an episode past the small angles begins now (its time, noted for the log).
    fn check_angles(&mut self) -> Option<f64> {
        let [_, pitch_rad, roll_rad] = self.motion.position;
        let past = past_small_angles(pitch_rad, roll_rad);
        let began = past && !self.motion.tilted;
        self.motion.tilted = past;
        if !began {
            return None;
        }
        let time_s = self.motion.clock.time_s();
        self.tilts.note(Tilt {
            time_s,
            pitch_rad,
            roll_rad,
        });
        Some(time_s)
    }

    /// Records the episodes past the small angles from now on for [`Self::take_tilts`].
    pub fn listen(&mut self, on: bool) {
        self.tilts.listen(on);
    }

    /// Whether episodes past the small angles were recorded since the last
    /// [`Self::take_tilts`].
    #[inline]
    pub fn has_tilts(&self) -> bool {
        !self.tilts.is_empty()
    }

    /// The episodes past the small angles recorded since the last call.
    pub fn take_tilts(&mut self) -> Vec<Tilt> {
        self.tilts.take()
    }

    /// The view of a direction: positions, rates and filter states of `dx`, accelerations of
    /// the forces `dforces_n` (the outputs are linear in the view).
    pub fn view_along(
        &self,
        dx: &[f64; CONTINUOUS_STATES],
        dforces_n: &[f64; CORNERS],
    ) -> View<'_> {
        View {
            body: &self.body,
            wk: &self.wk,
            position: std::array::from_fn(|i| dx[i]),
            velocity: std::array::from_fn(|i| dx[DEGREES_OF_FREEDOM + i]),
            acceleration: self.body.accelerations(dforces_n),
            w: std::array::from_fn(|i| dx[2 * DEGREES_OF_FREEDOM + i]),
        }
    }

    /// Writes the state (the parameters follow from the settings).
    pub fn encode(&self, w: &mut Writer) {
        self.motion.clock.encode(w);
        w.f64s(&self.motion.position);
        w.f64s(&self.motion.velocity);
        w.f64s(self.motion.w.as_slice());
        w.u8(u8::from(self.motion.tilted));
    }

    /// Reads what [`Self::encode`] wrote into a simulation built from the same settings (it
    /// changes only if every field reads back).
    pub fn decode(&mut self, r: &mut Reader) -> Result<(), String> {
        let mut motion = self.motion;
        motion.clock = SampledClock::decode(motion.clock.statistics.plan, r, &CLOCK_LABELS)?;
        r.finite_into(&mut motion.position, "the body's position")?;
        r.finite_into(&mut motion.velocity, "the body's velocity")?;
        r.finite_into(motion.w.as_mut_slice(), "a comfort filter state")?;
        motion.tilted = r.bool("the flag of the body past the small angles")?;
        self.motion = motion;
        Ok(())
    }
}

/// What the body's saved clock calls its values.
const CLOCK_LABELS: ClockLabels = ClockLabels {
    time: "the body's time",
    compensation: "the body's time compensation",
    sample: "comfort sample",
};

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
