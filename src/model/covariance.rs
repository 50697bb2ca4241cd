//! Stationary covariance of the quarter car on the generated road (bump off), from theory:
//! the continuous Lyapunov equation for continuous white noise, and the exact discrete one for
//! the noise held over cells (what the generator produces). Long simulations are checked
//! against these; the continuous values are the textbook stationary RMS.
//!
//! State `q = [z2', z2, z1', z1, zn, w]`, `q' = F q + g ξ` with `zn' = -2π n1 u zn + β u ξ`
//! and `w` the ISO 2631-1 Wk filter driven by the body acceleration.

use super::comfort::{WkFilter, WK_STATES};
use super::parameters::{RoadParameters, SuspensionParameters};
use super::road::RoadProfile;
use super::suspension::{BODY_ACCELERATION_ROW, SUSPENSION_DEFLECTION_ROW, TIRE_DYNAMIC_LOAD_ROW};
use nalgebra::{DMatrix, DVector, SMatrix, SVector};

const ROAD: usize = 4;
const WK: usize = 5;
const STATES: usize = 5 + WK_STATES;
const WITH_NOISE: usize = STATES + 1;

/// Covariance of `q = [z2', z2, z1', z1, zn, w]`.
pub type Covariance = SMatrix<f64, STATES, STATES>;

/// The stationary RMS of the outputs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StationaryRms {
    /// Body acceleration, m/s².
    pub body_acceleration: f64,
    /// Suspension deflection, m.
    pub suspension_deflection: f64,
    /// Tire dynamic load, N.
    pub tire_dynamic_load: f64,
    /// Road displacement, m.
    pub road_displacement: f64,
    /// Wk-weighted body acceleration, m/s².
    pub weighted_acceleration: f64,
}

/// The linear system of suspension and road filter at one speed.
#[derive(Debug, Clone)]
pub struct RoadResponse {
    suspension: SuspensionParameters,
    profile: RoadProfile,
    speed_m_per_s: f64,
    /// `F`.
    pub system: SMatrix<f64, STATES, STATES>,
}

impl RoadResponse {
    /// The system for these parameters at `speed_m_per_s` > 0.
    pub fn new(suspension: SuspensionParameters, road: RoadParameters, speed_m_per_s: f64) -> Self {
        let profile = RoadProfile::new(road);
        let mut system = SMatrix::<f64, STATES, STATES>::zeros();
        suspension.write_augmented_rows(&mut system, &[(ROAD, 1.0)], None);
        system[(ROAD, ROAD)] = -profile.decay_per_m * speed_m_per_s;
        WkFilter::iso_2631().write_rows(&mut system, WK, &suspension.body_acceleration_row(None));
        Self {
            suspension,
            profile,
            speed_m_per_s,
            system,
        }
    }

    /// Row vectors giving `[a, d, F, zg, aw]` from `q`.
    pub fn output_rows(&self) -> [SVector<f64, STATES>; 5] {
        // The suspension outputs are the state space's `C` and `D`: one place for each equation.
        let space = self.suspension.state_space();
        let suspension_row = |output: usize| {
            let mut row = SVector::zeros();
            for (j, coefficient) in space.c.row(output).iter().enumerate() {
                row[j] = *coefficient;
            }
            row[ROAD] = space.d[output];
            row
        };
        let acceleration = suspension_row(BODY_ACCELERATION_ROW);
        let deflection = suspension_row(SUSPENSION_DEFLECTION_ROW);
        let load = suspension_row(TIRE_DYNAMIC_LOAD_ROW);
        let mut road = SVector::zeros();
        road[ROAD] = 1.0;
        let mut weighted = SVector::zeros();
        let wk = WkFilter::iso_2631();
        for i in 0..WK_STATES {
            weighted[WK + i] = wk.c[i];
        }
        [acceleration, deflection, load, road, weighted]
    }

    /// RMS of the outputs for covariance `p`.
    pub fn rms(&self, p: &Covariance) -> StationaryRms {
        let [a, d, f, z, w] = self.output_rows();
        let rms = |row: &SVector<f64, STATES>| (row.transpose() * p * row)[(0, 0)].max(0.0).sqrt();
        StationaryRms {
            body_acceleration: rms(&a),
            suspension_deflection: rms(&d),
            tire_dynamic_load: rms(&f),
            road_displacement: rms(&z),
            weighted_acceleration: rms(&w),
        }
    }

    /// Stationary covariance for continuous white noise:
    /// `F P + P Fᵀ + ½ (2π n0)² Gq u e eᵀ = 0`.
    pub fn continuous_covariance(&self) -> Covariance {
        let road = &self.profile.parameters;
        let intensity = 0.5
            * (std::f64::consts::TAU * road.reference_frequency_per_m).powi(2)
            * road.gq_m3()
            * self.speed_m_per_s;
        let mut q = Covariance::zeros();
        q[(ROAD, ROAD)] = intensity;
        solve_continuous_lyapunov(&self.system, &q)
    }

    /// Transition over `duration_s` within one cell: `q(τ) = Φ q(0) + Γ ξ`.
    fn cell_transition(&self, duration_s: f64) -> (Covariance, SVector<f64, STATES>) {
        let mut m = SMatrix::<f64, WITH_NOISE, WITH_NOISE>::zeros();
        for r in 0..STATES {
            for c in 0..STATES {
                m[(r, c)] = self.system[(r, c)];
            }
        }
        m[(ROAD, STATES)] = self.profile.noise_gain * self.speed_m_per_s;
        let e = (m * duration_s).exp();
        let phi = e.fixed_view::<STATES, STATES>(0, 0).into_owned();
        let gamma = e.fixed_view::<STATES, 1>(0, STATES).into_owned();
        (phi, gamma)
    }

    /// Exact stationary covariance of the held-noise system at the start of a cell:
    /// `P0 = Φ P0 Φᵀ + Γ Γᵀ` over one cell of duration `dx / u`.
    pub fn held_covariance_at_cell_start(&self) -> Covariance {
        let cell_s = self.profile.parameters.cell_length_m / self.speed_m_per_s;
        let (phi, gamma) = self.cell_transition(cell_s);
        solve_discrete_lyapunov(&phi, &(gamma * gamma.transpose()))
    }

    /// Held-noise covariance averaged over the phases (seconds into a cell) that the samples
    /// visit.
    pub fn held_covariance_over_phases(&self, phases_s: &[f64]) -> Covariance {
        let p0 = self.held_covariance_at_cell_start();
        let mut sum = Covariance::zeros();
        for &phase in phases_s {
            let (phi, gamma) = self.cell_transition(phase);
            sum += phi * p0 * phi.transpose() + gamma * gamma.transpose();
        }
        sum / phases_s.len().max(1) as f64
    }
}

/// Solves `A P + P Aᵀ + Q = 0` for a symmetric `Q` (stable `A`) by vectorization over the
/// `N (N + 1) / 2` entries of `P` on and above the diagonal: `P` is symmetric, so the equation's
/// entries above the diagonal are all of it, and the linear system is a sixth of the size
/// (and cost) of the Kronecker one over every entry.
pub fn solve_continuous_lyapunov<const N: usize>(
    a: &SMatrix<f64, N, N>,
    q: &SMatrix<f64, N, N>,
) -> SMatrix<f64, N, N> {
    // The unknown of entry (i, j) of `P`, either way round.
    let unknown = |i: usize, j: usize| {
        let (low, high) = if i <= j { (i, j) } else { (j, i) };
        low * N - low * (low + 1) / 2 + high
    };
    let unknowns = N * (N + 1) / 2;
    let mut system = DMatrix::<f64>::zeros(unknowns, unknowns);
    let mut rhs = DVector::<f64>::zeros(unknowns);
    for i in 0..N {
        for j in i..N {
            // (A P + P Aᵀ)_ij = Σ_k A_ik P_kj + P_ik A_jk.
            let row = unknown(i, j);
            for k in 0..N {
                system[(row, unknown(k, j))] += a[(i, k)];
                system[(row, unknown(i, k))] += a[(j, k)];
            }
            rhs[row] = -0.5 * (q[(i, j)] + q[(j, i)]);
        }
    }
    let solution = system
        .lu()
        .solve(&rhs)
        .unwrap_or_else(|| DVector::from_element(unknowns, f64::NAN));
    SMatrix::<f64, N, N>::from_fn(|i, j| solution[unknown(i, j)])
}

/// Solves `P = Φ P Φᵀ + Q` by doubling (spectral radius of `Φ` below 1).
pub fn solve_discrete_lyapunov<const N: usize>(
    phi: &SMatrix<f64, N, N>,
    q: &SMatrix<f64, N, N>,
) -> SMatrix<f64, N, N> {
    let mut p = *q;
    let mut power = *phi;
    for _ in 0..64 {
        let next = p + power * p * power.transpose();
        power = power * power;
        let change = (next - p).norm();
        p = next;
        if change <= 1e-16 * p.norm() {
            break;
        }
    }
    (p + p.transpose()) * 0.5
}

/// The stationary RMS on the generated road (no bump) at `speed_m_per_s` for continuous
/// white noise (what the `analytic.*` outputs report); all zero at speed 0 (a standing
/// vehicle sees a constant road).
pub fn analytic_rms(
    suspension: &SuspensionParameters,
    road: &RoadParameters,
    speed_m_per_s: f64,
) -> StationaryRms {
    if speed_m_per_s <= 0.0 {
        return StationaryRms {
            body_acceleration: 0.0,
            suspension_deflection: 0.0,
            tire_dynamic_load: 0.0,
            road_displacement: 0.0,
            weighted_acceleration: 0.0,
        };
    }
    let response = RoadResponse::new(*suspension, *road, speed_m_per_s);
    response.rms(&response.continuous_covariance())
}

/// The derivative of [`analytic_rms`] with respect to the speed, per (m/s), from the
/// sensitivity of the Lyapunov equation: `F dP + dP Fᵀ + (dF P + P dFᵀ + dQ) = 0`; `None` at
/// speed 0, where the RMS grows like the square root of the speed and has no derivative.
pub fn analytic_rms_speed_derivative(
    suspension: &SuspensionParameters,
    road: &RoadParameters,
    speed_m_per_s: f64,
) -> Option<StationaryRms> {
    if speed_m_per_s <= 0.0 {
        return None;
    }
    let response = RoadResponse::new(*suspension, *road, speed_m_per_s);
    let p = response.continuous_covariance();
    let mut d_system = Covariance::zeros();
    d_system[(ROAD, ROAD)] = -response.profile.decay_per_m;
    let intensity =
        0.5 * (std::f64::consts::TAU * road.reference_frequency_per_m).powi(2) * road.gq_m3();
    let mut d_q = Covariance::zeros();
    d_q[(ROAD, ROAD)] = intensity;
    let forcing = d_system * p + p * d_system.transpose() + d_q;
    let dp = solve_continuous_lyapunov(&response.system, &forcing);
    let rows = response.output_rows();
    let derivative = |row: &SVector<f64, STATES>| {
        let variance = (row.transpose() * p * row)[(0, 0)];
        if variance <= 0.0 {
            0.0
        } else {
            (row.transpose() * dp * row)[(0, 0)] / (2.0 * variance.sqrt())
        }
    };
    Some(StationaryRms {
        body_acceleration: derivative(&rows[0]),
        suspension_deflection: derivative(&rows[1]),
        tire_dynamic_load: derivative(&rows[2]),
        road_displacement: derivative(&rows[3]),
        weighted_acceleration: derivative(&rows[4]),
    })
}
