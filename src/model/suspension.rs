//! The quarter-car equations of motion (docs/DESIGN.md, "The model"), with the paper's typos
//! corrected:
//!
//! ```text
//! m1 z1'' = c (z2' - z1') + ks (z2 - z1) - kw (z1 - zg)
//! m2 z2'' = -c (z2' - z1') - ks (z2 - z1)
//! ```
//!
//! State `X = [z2', z2, z1', z1]` as in the paper, section 2.2.

use super::parameters::SuspensionParameters;
use nalgebra::{SMatrix, SVector};

/// Index of the body velocity `z2'` in the state.
pub const BODY_VELOCITY: usize = 0;
/// Index of the body displacement `z2`.
pub const BODY_DISPLACEMENT: usize = 1;
/// Index of the wheel velocity `z1'`.
pub const WHEEL_VELOCITY: usize = 2;
/// Index of the wheel displacement `z1`.
pub const WHEEL_DISPLACEMENT: usize = 3;
/// Number of suspension states.
pub const STATES: usize = 4;

/// Row of the body acceleration `z2''` in [`StateSpace::c`].
pub const BODY_ACCELERATION_ROW: usize = 0;
/// Row of the suspension deflection `z2 - z1`.
pub const SUSPENSION_DEFLECTION_ROW: usize = 1;
/// Row of the tire dynamic load `kw (z1 - zg)`.
pub const TIRE_DYNAMIC_LOAD_ROW: usize = 2;

/// Where the physical ports sit in an augmented state: the actuator force's chain
/// `[u, u', u'']` from `actuator`, and (for an external body) the top mount's acceleration and
/// jerk `[a, j]` from `top_acceleration`, its velocity and displacement taking the places of
/// `z2'` and `z2` in `X`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Ports {
    /// Index of `u`, N.
    pub actuator: usize,
    /// Index of a state held at 1: the column of the modes' constant forces (flight, the
    /// stops' preload).
    pub unit: usize,
    /// Index of the top mount's acceleration, m/s².
    pub top_acceleration: usize,
    /// Whether an external body moves the top mount (`body.source` = 2).
    pub external_body: bool,
}

/// `X' = A X + B zg + E`, `Y = C X + D zg + F` with `Y = [z2'', z2 - z1, tire dynamic load]`:
/// on the road with the stops free (the paper's linear system) `E` and `F` are 0; in flight the
/// tire's force `kw (zg - z1)` leaves `A` and `B`, and the static load it carried is `E` and
/// `F`; an engaged stop adds its stiffness to `ks` and its preload to `E` and `F`.
#[derive(Debug, Clone, PartialEq)]
pub struct StateSpace {
    /// System matrix, 1/s and 1/s².
    pub a: SMatrix<f64, 4, 4>,
    /// Road input matrix.
    pub b: SVector<f64, 4>,
    /// Output matrix.
    pub c: SMatrix<f64, 3, 4>,
    /// Feedthrough of `zg` into the outputs.
    pub d: SVector<f64, 3>,
    /// Constant rates (the wheel's weight in flight, the stops' preload), m/s².
    pub e: SVector<f64, 4>,
    /// Constant outputs (the stops' preload on the body, the tire's static load in flight).
    pub f: SVector<f64, 3>,
}

impl SuspensionParameters {
    /// The continuous-time state space of the quarter car.
    pub fn state_space(&self) -> StateSpace {
        let (m1, m2) = (self.unsprung_mass_kg, self.sprung_mass_kg);
        // In flight the road does not touch the tire: no stiffness between wheel and road. An
        // engaged stop acts in parallel with the spring.
        let (kw, ks, c) = (
            self.contact_stiffness_n_per_m(),
            self.suspension_stiffness_n_per_m + self.stop_stiffness_n_per_m(),
            self.stroke_damping_n_s_per_m(),
        );
        #[rustfmt::skip]
        let a = SMatrix::<f64, 4, 4>::new(
            -c / m2, -ks / m2,  c / m2,         ks / m2,
            1.0,      0.0,      0.0,            0.0,
            c / m1,   ks / m1, -c / m1,        -(ks + kw) / m1,
            0.0,      0.0,      1.0,            0.0,
        );
        let b = SVector::<f64, 4>::new(0.0, 0.0, kw / m1, 0.0);
        #[rustfmt::skip]
        let c_out = SMatrix::<f64, 3, 4>::new(
            -c / m2, -ks / m2, c / m2, ks / m2,
            0.0,      1.0,     0.0,   -1.0,
            0.0,      0.0,     0.0,    kw,
        );
        let d = SVector::<f64, 3>::new(0.0, 0.0, -kw);
        let mut e = SVector::<f64, 4>::zeros();
        let mut f = SVector::<f64, 3>::zeros();
        if self.in_flight() {
            // The road no longer carries the static load: the wheel's share of it, the
            // weight of both masses, pulls the wheel down (the body's weight stays balanced
            // by the strut's static force, which rides on the wheel).
            e[WHEEL_VELOCITY] = -self.static_tire_load_n() / m1;
            f[TIRE_DYNAMIC_LOAD_ROW] = self.static_tire_load_n();
        }
        let preload_n = self.stop_preload_n();
        if preload_n != 0.0 {
            // The stops push body and wheel apart (or together) as the actuator does.
            e[BODY_VELOCITY] += preload_n / m2;
            e[WHEEL_VELOCITY] -= preload_n / m1;
            f[BODY_ACCELERATION_ROW] = preload_n / m2;
        }
        StateSpace {
            a,
            b,
            c: c_out,
            d,
            e,
            f,
        }
    }

    /// The tire's stiffness against the road in the current contact, N/m: `kw` on the road,
    /// 0 in flight.
    #[inline]
    pub fn contact_stiffness_n_per_m(&self) -> f64 {
        if self.in_flight() {
            0.0
        } else {
            self.tire_stiffness_n_per_m
        }
    }

    /// Writes the suspension rows of an augmented generator matrix whose first four states
    /// are `X`; the road displacement is `zg = Σ weight · y[index]` over `road_terms`. With
    /// `ports`, the actuator force acts between body and wheel, and an external body replaces
    /// the sprung mass by the strut's top mount, moved by its own input chain.
    pub fn write_augmented_rows<const N: usize>(
        &self,
        generator: &mut SMatrix<f64, N, N>,
        road_terms: &[(usize, f64)],
        ports: Option<&Ports>,
    ) {
        let space = self.state_space();
        for row in 0..STATES {
            for col in 0..STATES {
                generator[(row, col)] = space.a[(row, col)];
            }
        }
        for &(index, weight) in road_terms {
            generator[(WHEEL_VELOCITY, index)] += space.b[WHEEL_VELOCITY] * weight;
        }
        let Some(ports) = ports else {
            debug_assert!(
                space.e.iter().all(|v| *v == 0.0),
                "a mode with a constant force needs ports"
            );
            return;
        };
        for row in 0..STATES {
            generator[(row, ports.unit)] = space.e[row];
        }
        // The actuator pushes body and wheel apart: +u on the body, -u on the wheel.
        generator[(WHEEL_VELOCITY, ports.actuator)] = -1.0 / self.unsprung_mass_kg;
        generator[(ports.actuator, ports.actuator + 1)] = 1.0;
        generator[(ports.actuator + 1, ports.actuator + 2)] = 1.0;
        if ports.external_body {
            // The top mount follows its input: v' = a, a' = j (held or ramped by the master).
            for col in 0..STATES {
                generator[(BODY_VELOCITY, col)] = 0.0;
            }
            generator[(BODY_VELOCITY, ports.unit)] = 0.0;
            generator[(BODY_VELOCITY, ports.top_acceleration)] = 1.0;
            generator[(ports.top_acceleration, ports.top_acceleration + 1)] = 1.0;
        } else {
            generator[(BODY_VELOCITY, ports.actuator)] = 1.0 / self.sprung_mass_kg;
        }
    }

    /// The body-acceleration row of an augmented state laid out with `ports`: `C`'s first row
    /// over `X`, the actuator's `1 / m2`, the stops' preload in the unit column, or nothing for
    /// an external body.
    pub fn body_acceleration_row(&self, ports: Option<&Ports>) -> [(usize, f64); 6] {
        let space = self.state_space();
        let row = space.c.row(BODY_ACCELERATION_ROW);
        let constant = space.f[BODY_ACCELERATION_ROW];
        match ports {
            Some(ports) if ports.external_body => [(0, 0.0); 6],
            _ => {
                debug_assert!(
                    ports.is_some() || constant == 0.0,
                    "a mode with a constant force needs ports"
                );
                [
                    (0, row[0]),
                    (1, row[1]),
                    (2, row[2]),
                    (3, row[3]),
                    ports.map_or((0, 0.0), |p| (p.actuator, 1.0 / self.sprung_mass_kg)),
                    ports.map_or((0, 0.0), |p| (p.unit, constant)),
                ]
            }
        }
    }

    /// The strut's force on the body (upward), N: spring, damper and engaged stops on the
    /// relative motion of top mount and wheel, plus the actuator force `actuator_n`.
    pub fn strut_force(&self, x: &[f64], actuator_n: f64) -> f64 {
        self.passive_strut_force_n(x) + actuator_n
    }

    /// Body acceleration `z2''`, m/s², for state `x` (without an actuator).
    pub fn body_acceleration(&self, x: &[f64]) -> f64 {
        self.passive_strut_force_n(x) / self.sprung_mass_kg
    }

    /// The strut's force on the body without the actuator, N (the stops' preload added last,
    /// so that without stops the sum is the paper's in the same bits).
    fn passive_strut_force_n(&self, x: &[f64]) -> f64 {
        let relative_velocity = x[BODY_VELOCITY] - x[WHEEL_VELOCITY];
        let deflection = x[BODY_DISPLACEMENT] - x[WHEEL_DISPLACEMENT];
        let linear = -(self.stroke_damping_n_s_per_m() * relative_velocity
            + self.suspension_stiffness_n_per_m * deflection);
        if !self.on_a_stop() {
            linear
        } else {
            linear - self.stop_stiffness_n_per_m() * deflection + self.stop_preload_n()
        }
    }

    /// Suspension deflection `z2 - z1`, m.
    pub fn suspension_deflection(&self, x: &[f64]) -> f64 {
        x[BODY_DISPLACEMENT] - x[WHEEL_DISPLACEMENT]
    }

    /// The linear tire's dynamic load `kw (z1 - zg)`, N (whatever the contact).
    pub fn tire_dynamic_load(&self, x: &[f64], road_displacement_m: f64) -> f64 {
        self.tire_stiffness_n_per_m * (x[WHEEL_DISPLACEMENT] - road_displacement_m)
    }

    /// The tire's dynamic load in the current contact, N: `kw (z1 - zg)` on the road, the
    /// static load in flight (the road's force on the tire is then 0).
    pub fn contact_dynamic_load(&self, x: &[f64], road_displacement_m: f64) -> f64 {
        self.flight_load_n()
            .unwrap_or_else(|| self.tire_dynamic_load(x, road_displacement_m))
    }

    /// The switching function of the tire's contact, N: the linear tire's force on the wheel,
    /// `tire.staticLoad - kw (z1 - zg)`. On the road it is the contact force (the wheel
    /// leaves where it reaches 0); in flight, minus `kw` times the gap (the wheel lands
    /// where it reaches 0).
    pub fn linear_tire_force_n(&self, x: &[f64], road_displacement_m: f64) -> f64 {
        self.static_tire_load_n() - self.tire_dynamic_load(x, road_displacement_m)
    }
}
