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

use super::super::exact::{structured_exp, ColumnTable};
use nalgebra::{Complex, SMatrix, SVector};
use std::ops::{Add, Div, Mul, Sub};

/// Plant states: the suspension `X` and the Wk filter.
const P: usize = 12;
/// The plant with the road as one held input (index 4): `[X, zg, w]`.
const AUGMENTED: usize = P + 1;
/// The road input's index in the augmented plant.
const INPUT: usize = 4;
/// The generated road's plain layout: `[X, zn, bc, bs, ξ, hb, w]`.
const LAYOUT: usize = 9 + 8;
/// `|s - μ| h` below this for an eigenvalue `μ` of `A`: the exponential is taken instead.
const SEPARATION: f64 = 1e-4;

type Matrix = SMatrix<f64, P, P>;
type Vector = SVector<f64, P>;

/// The generated-road state index of plant state `i` (`X` stays, the Wk filter follows the
/// five road states).
fn layout_index(i: usize) -> usize {
    if i < 4 {
        i
    } else {
        i + 5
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
pub(crate) struct Plant {
    a: Matrix,
    b: Vector,
    /// `A` by rows, for the solves.
    rows: [[f64; P]; P],
    /// Whether `A` has the block structure the solves rely on (else every step takes the
    /// exponential).
    usable: bool,
    eigenvalues: [Complex<f64>; P],
    step: Option<Box<PlantStep>>,
}

/// What a step length `h` needs, speed independent.
#[derive(Debug, Clone)]
struct PlantStep {
    key: u64,
    h: f64,
    phi: Matrix,
    gamma_b: Vector,
    phi_b: Vector,
    /// `e^{G σ} e_input` of the augmented plant `G`, `0 ≤ σ ≤ h`: `Γ(σ) b` (None: too stiff
    /// for a table; crossings then take the exponential).
    jump: Option<ColumnTable<AUGMENTED>>,
}

impl Plant {
    /// The plant of the generated road's generator `m` (plain layout; any speed).
    pub(super) fn new(m: &SMatrix<f64, LAYOUT, LAYOUT>) -> Self {
        let a = Matrix::from_fn(|r, c| m[(layout_index(r), layout_index(c))]);
        // zg = zn + hb - bc enters through the column of zn (index 4).
        let b = Vector::from_fn(|r, _| m[(layout_index(r), 4)]);
        let rows = std::array::from_fn(|r| std::array::from_fn(|c| a[(r, c)]));
        let mut eigenvalues = [Complex::new(0.0, 0.0); P];
        for (slot, value) in eigenvalues.iter_mut().zip(a.complex_eigenvalues().iter()) {
            *slot = *value;
        }
        Self {
            a,
            b,
            rows,
            usable: solvable_structure(&a),
            eigenvalues,
            step: None,
        }
    }

    /// Whether `s` keeps clear of every eigenvalue of `A` over a span of `h`.
    fn separated(&self, s: Complex<f64>, h: f64) -> bool {
        let least = (SEPARATION / h) * (SEPARATION / h);
        self.eigenvalues
            .iter()
            .all(|mu| (s - mu).norm_sqr() >= least)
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
    fn build_step(&self, h: f64) -> PlantStep {
        let mut g = SMatrix::<f64, AUGMENTED, AUGMENTED>::zeros();
        for r in 0..P {
            for c in 0..P {
                g[(augmented_index(r), augmented_index(c))] = self.a[(r, c)];
            }
            g[(augmented_index(r), INPUT)] = self.b[r];
        }
        // The exponential of the whole augmented plant: Φ(h) and Γ(h) b in one, the leading
        // block [X, zg] on its own (the filter's norm costs the suspension no accuracy).
        let t = structured_exp(&(g * h), INPUT, INPUT + 1);
        let phi = Matrix::from_fn(|r, c| t[(augmented_index(r), augmented_index(c))]);
        let gamma_b = Vector::from_fn(|r, _| t[(augmented_index(r), INPUT)]);
        let phi_b = phi * self.b;
        PlantStep {
            key: h.to_bits(),
            h,
            phi,
            gamma_b,
            phi_b,
            jump: ColumnTable::new(&g, INPUT, h),
        }
    }

    /// Advances the generated road's state `y` (plain layout) by `h`: the plant exactly, the
    /// noise with rate `lambda` (1/s) towards `level_m` (z∞ of the noise held at the start),
    /// the bump's phasor at `omega` (rad/s), with the noise jumps `(σ before the end, Δz)`.
    /// False, with nothing done, where the resolvent would lose digits.
    pub(super) fn advance(
        &mut self,
        y: &mut SVector<f64, LAYOUT>,
        h: f64,
        lambda: f64,
        level_m: f64,
        omega: f64,
        jumps: &[(f64, f64)],
    ) -> bool {
        if !self.usable {
            return false;
        }
        let s = -lambda;
        let phasor = Complex::new(y[5], y[6]);
        let bumping = phasor != Complex::new(0.0, 0.0);
        if !self.separated(Complex::new(s, 0.0), h)
            || (bumping && !self.separated(Complex::new(0.0, omega), h))
        {
            return false;
        }
        self.ensure_step(h);
        let this = &*self;
        let (a, b) = (&this.a, &this.b);
        let step = this.step.as_deref().expect("ensured just above");
        if !jumps.is_empty() && step.jump.is_none() {
            return false;
        }
        let x0 = Vector::from_fn(|r, _| y[layout_index(r)]);
        let transient = y[4] - level_m;
        let decay = (s * h).exp();
        // Every solve first: `y` changes only once all have succeeded.
        let rhs = *b * decay - step.phi_b;
        let Some(noise_response) = this.solve(s, rhs.into()) else {
            return false;
        };
        let mut x = step.phi * x0
            + step.gamma_b * (level_m + y[8])
            + Vector::from(noise_response) * transient;
        let mut turned = phasor;
        if bumping {
            let rotation = Complex::new(0.0, omega * step.h).exp();
            let rhs: [Complex<f64>; P] = std::array::from_fn(|i| {
                Complex::from(b[i]) * rotation - Complex::from(step.phi_b[i])
            });
            let Some(e) = this.solve(Complex::new(0.0, omega), rhs) else {
                return false;
            };
            // -Re[β E(iω, h)].
            for (x, e) in x.iter_mut().zip(e) {
                *x -= (phasor * e).re;
            }
            turned = phasor * rotation;
        }
        let mut noise_end = level_m + transient * decay;
        if let Some(table) = &step.jump {
            for &(sigma, jump) in jumps {
                // Γ(σ) b from the table, Φ(σ) b = b + A Γ(σ) b.
                let mut column = SVector::<f64, AUGMENTED>::zeros();
                table.add_column(sigma, 1.0, &mut column);
                let gamma = Vector::from_fn(|r, _| column[augmented_index(r)]);
                let phi_b = *b + *a * gamma;
                let rhs = *b * (s * sigma).exp() - phi_b;
                let Some(e) = this.solve(s, rhs.into()) else {
                    return false;
                };
                x += (gamma - Vector::from(e)) * jump;
                noise_end += jump * (1.0 - (s * sigma).exp());
            }
        }
        for r in 0..P {
            y[layout_index(r)] = x[r];
        }
        y[4] = noise_end;
        y[5] = turned.re;
        y[6] = turned.im;
        true
    }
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

/// The diagonal blocks of the plant's `A`: the suspension `X`, then the Wk filter's four
/// second-order sections; `A` is block lower triangular over them.
const BLOCKS: [usize; 6] = [0, 4, 6, 8, 10, 12];

/// Whether `A` has the structure the solves rely on: block lower triangular over [`BLOCKS`]
/// (nothing drives back), and the suspension's rows 1 and 3 the kinematics `z2' = v2`,
/// `z1' = v1` of `X = [v2, z2, v1, z1]`.
fn solvable_structure(a: &Matrix) -> bool {
    let lower = BLOCKS.windows(2).all(|block| {
        let (first, end) = (block[0], block[1]);
        (first..end).all(|r| (end..P).all(|c| a[(r, c)] == 0.0))
    });
    let kinematics = (0..P).all(|c| {
        a[(1, c)] == f64::from(u8::from(c == 0)) && a[(3, c)] == f64::from(u8::from(c == 2))
    });
    lower && kinematics
}

impl Plant {
    /// `(s I - A)^{-1} w` by forward substitution over [`BLOCKS`], each block by Cramer's
    /// rule (its determinant is the product of `s` less the block's eigenvalues, kept clear of
    /// 0 by [`Self::separated`]); None if a determinant vanishes.
    #[inline]
    fn solve<T: Scalar>(&self, s: T, w: [T; P]) -> Option<[T; P]> {
        let rows = &self.rows;
        let mut z = w;
        // X: rows 1 and 3 say z0 = s z1 - w1 and z2 = s z3 - w3 (X = [z2', z2, z1', z1]);
        // rows 0 and 2 are then two equations in z1 and z3, by Cramer's rule with the
        // characteristic polynomial of the suspension as determinant.
        let a = |r: usize, c: usize| T::from(rows[r][c]);
        let p11 = (s - a(0, 0)) * s - a(0, 1);
        let p13 = T::from(0.0) - a(0, 2) * s - a(0, 3);
        let p31 = T::from(0.0) - a(2, 0) * s - a(2, 1);
        let p33 = (s - a(2, 2)) * s - a(2, 3);
        let q1 = w[0] + (s - a(0, 0)) * w[1] - a(0, 2) * w[3];
        let q3 = w[2] - a(2, 0) * w[1] + (s - a(2, 2)) * w[3];
        let determinant = p11 * p33 - p13 * p31;
        if determinant.size() == 0.0 {
            return None;
        }
        z[1] = (q1 * p33 - p13 * q3) / determinant;
        z[3] = (p11 * q3 - q1 * p31) / determinant;
        z[0] = s * z[1] - w[1];
        z[2] = s * z[3] - w[3];
        for first in (4..P).step_by(2) {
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
