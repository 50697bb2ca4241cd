//! A speed changed every step, on the generated road, without a matrix exponential per speed.
//!
//! The speed only scales the road's own dynamics; the plant (suspension and Wk filter, 12
//! states in the plain layout) does not depend on it. Within a noise cell the road under the
//! wheel is a sum of exponentials in time: `zg(t) = z∞ + hb + (zn0 - z∞) e^{-λ t} - Re[β e^{iωt}]`
//! with `λ = a u` the noise filter's rate, `z∞ = (g / a) ξ` its level for the held noise, and
//! `β = bc + i bs` the bump's phasor at `ω = 2π u / L`. The plant's exact response is then
//!
//! ```text
//! x(h) = Φ(h) x0 + Γ(h) b (z∞ + hb) + (zn0 - z∞) E(-λ, h) - Re[β E(iω, h)],
//! E(s, σ) = (s I - A)^{-1} (e^{sσ} b - Φ(σ) b),
//! ```
//!
//! with `Φ(h) = e^{A h}` and `Γ(h) b = ∫0^h e^{A r} b dr` cached per step length (speed
//! independent), and one solve with `sI - A` per step: `A` is block lower triangular (the
//! suspension drives the Wk filter's cascade of second-order sections, nothing drives back),
//! so the solve is a forward substitution over blocks of at most four states. A noise jump `Δz` at `σ` before the step's end adds
//! `Δz (Γ(σ) b - E(-λ, σ))`, with `Γ(σ) b` from a table of the step. Where `s` comes within
//! rounding's reach of an eigenvalue of `A` (the resolvent would cancel digits) the caller
//! takes the matrix exponential instead.

use super::super::exact::{structured_exp, ColumnTable, TransitionTable};
use super::super::suspension::STATES;
use super::layout::{
    BUMP_COS, BUMP_HALF_HEIGHT, BUMP_SIN, GENERATED_ROAD_STATES, NOISE_INPUT, ROAD_NOISE,
};
use nalgebra::{Complex, Const, DMatrix, DimMin, SMatrix, SVector};
use std::ops::{Add, Div, Mul, Sub};

/// The road input's index in the augmented plant `[X, zg, chains, w]`.
const INPUT: usize = 4;
/// The Wk filter's states, last in the plant.
const WK: usize = 8;
/// `|s - μ| h` below this for an eigenvalue `μ` of `A`: the exponential is taken instead.
const SEPARATION: f64 = 1e-4;

/// The plain layout's plant, `[X, w]` (and its augmented form).
pub(super) type PlainPlant = Plant<12, 13, 4>;
/// The ported layout's plant, `[X, u, u', u'', a_top, j_top, 1, w]`.
pub(super) type PortedPlant = Plant<18, 19, 10>;

/// The plant of a generated-road drive, for the drive (its size is the drive's layout's).
pub(crate) trait LivePlant: std::fmt::Debug + Send + Sync {
    /// [`Plant::ready`].
    fn ready(&mut self, h: f64, lambda: f64, omega: f64, bumping: bool, crossing: bool) -> bool;

    /// [`Plant::advance`].
    fn advance(&self, y: &mut [f64], road: &LiveRoad) -> bool;

    /// [`Plant::prepare_samples`].
    fn prepare_samples(&mut self) -> bool;

    /// [`Plant::sample`].
    fn sample(&self, y0: &[f64], sigma_s: f64, road: &LiveRoad, y: &mut [f64]) -> bool;

    /// A copy (saved states copy their drive).
    fn boxed_clone(&self) -> Box<dyn LivePlant>;
}

impl Clone for Box<dyn LivePlant> {
    fn clone(&self) -> Self {
        self.boxed_clone()
    }
}

impl<const P: usize, const AUG: usize, const CH: usize> LivePlant for Plant<P, AUG, CH>
where
    Const<P>: DimMin<Const<P>, Output = Const<P>>,
    Const<AUG>: DimMin<Const<AUG>, Output = Const<AUG>>,
{
    fn ready(&mut self, h: f64, lambda: f64, omega: f64, bumping: bool, crossing: bool) -> bool {
        Plant::ready(self, h, lambda, omega, bumping, crossing)
    }

    fn advance(&self, y: &mut [f64], road: &LiveRoad) -> bool {
        Plant::advance(self, y, road)
    }

    fn prepare_samples(&mut self) -> bool {
        Plant::prepare_samples(self)
    }

    fn sample(&self, y0: &[f64], sigma_s: f64, road: &LiveRoad, y: &mut [f64]) -> bool {
        Plant::sample(self, y0, sigma_s, road, y)
    }

    fn boxed_clone(&self) -> Box<dyn LivePlant> {
        Box::new(self.clone())
    }
}

/// The generated-road state index of plant state `i` (`X` stays, the rest follows the road's
/// states).
fn layout_index(i: usize) -> usize {
    if i < STATES {
        i
    } else {
        i + GENERATED_ROAD_STATES
    }
}

/// The augmented-plant index of plant state `i`.
fn augmented_index(i: usize) -> usize {
    if i < INPUT {
        i
    } else {
        i + 1
    }
}

/// The plant of one parameter set, with the tables of the last step length.
#[derive(Debug, Clone)]
pub(crate) struct Plant<const P: usize, const AUG: usize, const CH: usize> {
    a: SMatrix<f64, P, P>,
    b: SVector<f64, P>,
    /// `A` by rows, for the solves.
    rows: [[f64; P]; P],
    /// Whether `A` has the block structure the solves rely on (else every step takes the
    /// exponential).
    usable: bool,
    eigenvalues: Vec<Complex<f64>>,
    step: Option<Box<PlantStep<P, AUG, CH>>>,
}

/// What a step length `h` needs, speed independent.
#[derive(Debug, Clone)]
struct PlantStep<const P: usize, const AUG: usize, const CH: usize> {
    key: u64,
    h: f64,
    phi: SMatrix<f64, P, P>,
    gamma_b: SVector<f64, P>,
    phi_b: SVector<f64, P>,
    /// `e^{G σ} e_input` of the augmented plant `G`, `0 ≤ σ ≤ h`: `Γ(σ) b` (None: too stiff
    /// for a table; crossings then take the exponential).
    jump: Option<ColumnTable<AUG>>,
    /// The eigenvalues of `A` whose imaginary part is within the separation of the real axis
    /// (those a real `s` may come near), and those whose real part is within it of the
    /// imaginary axis (for the bump's `iω`).
    near_real: Vec<Complex<f64>>,
    near_imaginary: Vec<Complex<f64>>,
    /// `e^{A σ}` for samples inside the step, built when a step first has one.
    samples: Option<Box<TransitionTable<P, 4, CH>>>,
}

impl<const P: usize, const AUG: usize, const CH: usize> Plant<P, AUG, CH>
where
    Const<P>: DimMin<Const<P>, Output = Const<P>>,
    Const<AUG>: DimMin<Const<AUG>, Output = Const<AUG>>,
{
    /// The states of the ports' chains, between `X` and the Wk filter.
    const CHAINS: std::ops::Range<usize> = 4..P - WK;

    /// The plant of a generated-road generator `m(row, column)` at any speed, in the layout
    /// `[X, zn, bc, bs, ξ, hb, chains, w]`.
    pub(super) fn new(m: impl Fn(usize, usize) -> f64) -> Self {
        let a = SMatrix::<f64, P, P>::from_fn(|r, c| m(layout_index(r), layout_index(c)));
        // zg = zn + hb - bc enters through the column of zn (index 4).
        let b = SVector::<f64, P>::from_fn(|r, _| m(layout_index(r), 4));
        let rows = std::array::from_fn(|r| std::array::from_fn(|c| a[(r, c)]));
        let eigenvalues = DMatrix::from_fn(P, P, |r, c| a[(r, c)])
            .complex_eigenvalues()
            .iter()
            .copied()
            .collect();
        Self {
            a,
            b,
            rows,
            usable: solvable_structure(&rows, Self::CHAINS),
            eigenvalues,
            step: None,
        }
    }

    /// Whether `s` keeps clear of every eigenvalue of `A` over a span of `h`, checked against
    /// the eigenvalues the step marked as near the axis of `s` (the others are far by their
    /// other part alone).
    fn separated(&self, s: Complex<f64>, near: &[Complex<f64>], h: f64) -> bool {
        let least = (SEPARATION / h) * (SEPARATION / h);
        near.iter().all(|mu| (s - mu).norm_sqr() >= least)
    }

    /// The tables of step length `h`, built if the last step had another.
    fn ensure_step(&mut self, h: f64) {
        if self
            .step
            .as_ref()
            .is_none_or(|step| step.key != h.to_bits())
        {
            self.step = Some(Box::new(self.build_step(h)));
        }
    }

    #[cold]
    #[inline(never)]
    fn build_step(&self, h: f64) -> PlantStep<P, AUG, CH> {
        let mut g = SMatrix::<f64, AUG, AUG>::zeros();
        for r in 0..P {
            for c in 0..P {
                g[(augmented_index(r), augmented_index(c))] = self.a[(r, c)];
            }
            g[(augmented_index(r), INPUT)] = self.b[r];
        }
        // The exponential of the whole augmented plant: Φ(h) and Γ(h) b in one, the leading
        // block [X, zg] on its own (the filter's norm costs the suspension no accuracy).
        // (The chains drive X and are driven by nothing: they lead with the road input.)
        let t = structured_exp(&(g * h), INPUT, AUG - WK);
        let phi = SMatrix::<f64, P, P>::from_fn(|r, c| t[(augmented_index(r), augmented_index(c))]);
        let gamma_b = SVector::<f64, P>::from_fn(|r, _| t[(augmented_index(r), INPUT)]);
        let phi_b = phi * self.b;
        PlantStep {
            key: h.to_bits(),
            h,
            phi,
            gamma_b,
            phi_b,
            jump: ColumnTable::new(&g, INPUT, h),
            near_real: self
                .eigenvalues
                .iter()
                .filter(|mu| mu.im.abs() * h < SEPARATION)
                .copied()
                .collect(),
            near_imaginary: self
                .eigenvalues
                .iter()
                .filter(|mu| mu.re.abs() * h < SEPARATION)
                .copied()
                .collect(),
            samples: None,
        }
    }

    /// Whether a step of `h` with the road's rate `lambda`, the bump at `omega` (when
    /// `bumping`) and noise jumps (when `crossing`) can be taken here without losing digits;
    /// builds the tables of `h`.
    pub(super) fn ready(
        &mut self,
        h: f64,
        lambda: f64,
        omega: f64,
        bumping: bool,
        crossing: bool,
    ) -> bool {
        if !self.usable {
            return false;
        }
        self.ensure_step(h);
        let step = self.step.as_deref().expect("ensured just above");
        if !self.separated(Complex::new(-lambda, 0.0), &step.near_real, h)
            || (bumping && !self.separated(Complex::new(0.0, omega), &step.near_imaginary, h))
        {
            return false;
        }
        !crossing || step.jump.is_some()
    }

    /// Advances the generated road's state `y` (layout `[X, zn, bc, bs, ξ, hb, chains, w]`) by
    /// the step `h` of the last [`Self::ready`] that said yes; false (nothing done) if a solve
    /// failed.
    pub(super) fn advance(&self, y: &mut [f64], road: &LiveRoad) -> bool {
        let step = self.step.as_deref().expect("ready came first");
        let x0 = SVector::<f64, P>::from_fn(|r, _| y[layout_index(r)]);
        self.evaluate(y, step.h, step.phi * x0, step.gamma_b, step.phi_b, road)
    }

    /// Readies the table of `e^{A σ}` over the step of the last [`Self::ready`], for the
    /// samples inside it; false if the step has no tables.
    pub(super) fn prepare_samples(&mut self) -> bool {
        let a = self.a;
        let Some(step) = self.step.as_deref_mut() else {
            return false;
        };
        if step.samples.is_none() {
            step.samples = Some(Box::new(TransitionTable::new(&a, step.h)));
        }
        step.jump.is_some()
    }

    /// The state `sigma_s` into the step from `y0` (the step of the last [`Self::ready`] and
    /// [`Self::prepare_samples`]), into `y`; false if a table or a solve failed.
    pub(super) fn sample(&self, y0: &[f64], sigma_s: f64, road: &LiveRoad, y: &mut [f64]) -> bool {
        let Some(step) = self.step.as_deref() else {
            return false;
        };
        let (Some(jump), Some(table)) = (&step.jump, &step.samples) else {
            return false;
        };
        let x0 = SVector::<f64, P>::from_fn(|r, _| y0[layout_index(r)]);
        let phi_x0 = table.apply(sigma_s, &x0);
        let gamma_b = gamma_at(jump, sigma_s);
        let phi_b = self.b + self.a * gamma_b;
        y.copy_from_slice(y0);
        self.evaluate(y, sigma_s, phi_x0, gamma_b, phi_b, road)
    }

    /// `y` (the step's start state) becomes the state `sigma_s` into the step, given
    /// `Φ(σ) x0`, `Γ(σ) b` and `Φ(σ) b`; every solve first, so `y` changes only if all succeed.
    fn evaluate(
        &self,
        y: &mut [f64],
        sigma_s: f64,
        phi_x0: SVector<f64, P>,
        gamma_b: SVector<f64, P>,
        phi_b: SVector<f64, P>,
        road: &LiveRoad,
    ) -> bool {
        let (a, b) = (&self.a, &self.b);
        let s = -road.lambda;
        let phasor = Complex::new(y[BUMP_COS], y[BUMP_SIN]);
        let transient = y[ROAD_NOISE] - road.level_m;
        let decay = (s * sigma_s).exp();
        let rhs = *b * decay - phi_b;
        let Some(noise_response) = self.solve(s, rhs.into()) else {
            return false;
        };
        let mut x = phi_x0
            + gamma_b * (road.level_m + y[BUMP_HALF_HEIGHT])
            + SVector::<f64, P>::from(noise_response) * transient;
        let mut turned = phasor;
        if phasor != Complex::new(0.0, 0.0) {
            let rotation = Complex::new(0.0, road.omega * sigma_s).exp();
            let rhs: [Complex<f64>; P] =
                std::array::from_fn(|i| Complex::from(b[i]) * rotation - Complex::from(phi_b[i]));
            let Some(e) = self.solve(Complex::new(0.0, road.omega), rhs) else {
                return false;
            };
            // -Re[β E(iω, σ)].
            for (x, e) in x.iter_mut().zip(e) {
                *x -= (phasor * e).re;
            }
            turned = phasor * rotation;
        }
        let mut noise = road.level_m + transient * decay;
        let mut xi = y[NOISE_INPUT];
        for &(at_s, xi_jump) in road.jumps.iter().filter(|(at_s, _)| *at_s < sigma_s) {
            let Some(table) = &self.step.as_deref().and_then(|step| step.jump.as_ref()) else {
                return false;
            };
            // A jump Δz of the noise's level at τ: Δz (Γ(σ - τ) b - E(s, σ - τ)).
            let since = sigma_s - at_s;
            let jump = xi_jump * road.level_per_xi;
            let gamma = gamma_at(table, since);
            let rhs = *b * (s * since).exp() - (*b + *a * gamma);
            let Some(e) = self.solve(s, rhs.into()) else {
                return false;
            };
            x += (gamma - SVector::<f64, P>::from(e)) * jump;
            noise += jump * (1.0 - (s * since).exp());
            xi += xi_jump;
        }
        for r in 0..P {
            y[layout_index(r)] = x[r];
        }
        y[ROAD_NOISE] = noise;
        y[BUMP_COS] = turned.re;
        y[BUMP_SIN] = turned.im;
        y[NOISE_INPUT] = xi;
        true
    }
}

/// The road over a step at one speed: the noise filter's rate `lambda` (1/s) towards
/// `level_m` (z∞ of the noise held at the start), the bump's rate `omega` (rad/s), and the
/// noise jumps `(time into the step, s; Δξ)` with `level_per_xi` from `Δξ` to `Δz∞`.
#[derive(Debug, Clone, Default)]
pub(crate) struct LiveRoad {
    pub(crate) lambda: f64,
    pub(crate) level_m: f64,
    pub(crate) omega: f64,
    pub(crate) level_per_xi: f64,
    pub(crate) jumps: Vec<(f64, f64)>,
}

/// `Γ(σ) b` from the table of the augmented plant's input column.
fn gamma_at<const P: usize, const AUG: usize>(
    table: &ColumnTable<AUG>,
    sigma_s: f64,
) -> SVector<f64, P>
where
    Const<AUG>: DimMin<Const<AUG>, Output = Const<AUG>>,
{
    let mut column = SVector::<f64, AUG>::zeros();
    table.add_column(sigma_s, 1.0, &mut column);
    SVector::<f64, P>::from_fn(|r, _| column[augmented_index(r)])
}

/// A real or complex number, with a size to choose pivots by.
trait Scalar:
    Copy + From<f64> + Add<Output = Self> + Sub<Output = Self> + Mul<Output = Self> + Div<Output = Self>
{
    /// `|x|`, or `|re| + |im|`: comparable sizes without a square root.
    fn size(self) -> f64;
}

impl Scalar for f64 {
    fn size(self) -> f64 {
        self.abs()
    }
}

impl Scalar for Complex<f64> {
    fn size(self) -> f64 {
        self.re.abs() + self.im.abs()
    }
}

/// Whether `A` has the structure the solves rely on, solved in the order chains, `X`, then the
/// Wk filter's four second-order sections: the chains strictly upper triangular and driven by
/// nothing else; `X` driven by itself and the chains, its rows 1 and 3 the kinematics
/// `z2' = v2`, `z1' = v1` of `X = [v2, z2, v1, z1]`; each section by what comes before it.
fn solvable_structure<const P: usize>(
    rows: &[[f64; P]; P],
    chains: std::ops::Range<usize>,
) -> bool {
    let chained = chains
        .clone()
        .all(|r| (0..P).all(|c| rows[r][c] == 0.0 || (chains.contains(&c) && c > r)));
    let suspension = (0..4).all(|r| (chains.end..P).all(|c| rows[r][c] == 0.0));
    let kinematics = (0..P).all(|c| {
        rows[1][c] == f64::from(u8::from(c == 0)) && rows[3][c] == f64::from(u8::from(c == 2))
    });
    let sections = (chains.end..P)
        .step_by(2)
        .all(|first| (first..first + 2).all(|r| (first + 2..P).all(|c| rows[r][c] == 0.0)));
    P == chains.end + WK && chained && suspension && kinematics && sections
}

impl<const P: usize, const AUG: usize, const CH: usize> Plant<P, AUG, CH>
where
    Const<P>: DimMin<Const<P>, Output = Const<P>>,
    Const<AUG>: DimMin<Const<AUG>, Output = Const<AUG>>,
{
    /// `(s I - A)^{-1} w` by substitution over the blocks of [`solvable_structure`]: the
    /// chains backwards (their diagonal is `s`), `X` and each section by Cramer's rule (the
    /// determinants are products of `s` less the blocks' eigenvalues, kept clear of 0 by
    /// [`Self::separated`]); None if one vanishes.
    #[inline]
    fn solve<T: Scalar>(&self, s: T, w: [T; P]) -> Option<[T; P]> {
        let rows = &self.rows;
        let mut z = w;
        if !Self::CHAINS.is_empty() && s.size() == 0.0 {
            return None;
        }
        for r in Self::CHAINS.rev() {
            let mut sum = w[r];
            for c in r + 1..Self::CHAINS.end {
                sum = sum + T::from(rows[r][c]) * z[c];
            }
            z[r] = sum / s;
        }
        // What the chains give the suspension's rows 0 and 2.
        let (mut w0, mut w2) = (w[0], w[2]);
        for c in Self::CHAINS {
            w0 = w0 + T::from(rows[0][c]) * z[c];
            w2 = w2 + T::from(rows[2][c]) * z[c];
        }
        // X: rows 1 and 3 say z0 = s z1 - w1 and z2 = s z3 - w3 (X = [z2', z2, z1', z1]);
        // rows 0 and 2 are then two equations in z1 and z3, by Cramer's rule with the
        // characteristic polynomial of the suspension as determinant.
        let a = |r: usize, c: usize| T::from(rows[r][c]);
        let p11 = (s - a(0, 0)) * s - a(0, 1);
        let p13 = T::from(0.0) - a(0, 2) * s - a(0, 3);
        let p31 = T::from(0.0) - a(2, 0) * s - a(2, 1);
        let p33 = (s - a(2, 2)) * s - a(2, 3);
        let q1 = w0 + (s - a(0, 0)) * w[1] - a(0, 2) * w[3];
        let q3 = w2 - a(2, 0) * w[1] + (s - a(2, 2)) * w[3];
        let determinant = p11 * p33 - p13 * p31;
        if determinant.size() == 0.0 {
            return None;
        }
        z[1] = (q1 * p33 - p13 * q3) / determinant;
        z[3] = (p11 * q3 - q1 * p31) / determinant;
        z[0] = s * z[1] - w[1];
        z[2] = s * z[3] - w[3];
        for first in (Self::CHAINS.end..P).step_by(2) {
            let (mut v0, mut v1) = (z[first], z[first + 1]);
            for c in 0..first {
                v0 = v0 + T::from(rows[first][c]) * z[c];
                v1 = v1 + T::from(rows[first + 1][c]) * z[c];
            }
            let a = s - T::from(rows[first][first]);
            let b = T::from(-rows[first][first + 1]);
            let c = T::from(-rows[first + 1][first]);
            let d = s - T::from(rows[first + 1][first + 1]);
            let determinant = a * d - b * c;
            if determinant.size() == 0.0 {
                return None;
            }
            z[first] = (d * v0 - b * v1) / determinant;
            z[first + 1] = (a * v1 - c * v0) / determinant;
        }
        Some(z)
    }
}
