//! ISO 2631-1:1997 frequency weighting Wk (vertical, seated) as a linear state-space filter,
//! so that the weighted acceleration is stepped exactly with the rest of the model.
//!
//! Wk is the product of four second-order sections (`p = jω`, `ωi = 2π fi`): a high-pass
//! `p² / (p² + p ω1/Q1 + ω1²)`, a low-pass `ω2² / (p² + p ω2/Q2 + ω2²)`, the
//! acceleration–velocity transition `(1 + p/ω3) / (1 + p/(Q4 ω4) + p²/ω4²)` and the upward step
//! `(f5/f6)² (1 + p/(Q5 ω5) + p²/ω5²) / (1 + p/(Q6 ω6) + p²/ω6²)`.

use nalgebra::{DMatrix, SMatrix, SVector};
use std::f64::consts::TAU;

/// Number of filter states (four second-order sections).
pub const WK_STATES: usize = 8;

/// Comfort bands of ISO 2631-1 Annex C, cut at their upper limits, m/s²: class `i + 1` is
/// below `COMFORT_LIMITS[i]`; class 6 ("extremely uncomfortable") at or above the last.
pub const COMFORT_LIMITS: [f64; 5] = [0.315, 0.63, 1.0, 1.6, 2.5];

/// The Annex C band (1..6) of a weighted RMS acceleration.
pub fn comfort_class(weighted_rms: f64) -> i32 {
    1 + COMFORT_LIMITS
        .iter()
        .take_while(|&&limit| weighted_rms >= limit)
        .count() as i32
}

/// The Wk filter `w' = A w + B a`, `aw = C w` (strictly proper overall).
#[derive(Debug, Clone, PartialEq)]
pub struct WkFilter {
    /// State matrix, 1/s.
    pub a: SMatrix<f64, WK_STATES, WK_STATES>,
    /// Input column.
    pub b: SVector<f64, WK_STATES>,
    /// Output row.
    pub c: SVector<f64, WK_STATES>,
}

/// A second-order section `(n2 p² + n1 p + n0) / (p² + (ω0/Q) p + ω0²)`.
struct Section {
    numerator: [f64; 3],
    natural_frequency: f64,
    quality: f64,
}

impl Section {
    /// A realization scaled by the section's own frequency, `x1 = ω0² ξ1`, `x2 = ω0 ξ2` of the
    /// controllable form `ξ1' = ξ2`: every entry is of order `ω0` or 1, which keeps the
    /// augmented generator well scaled.
    fn state_space(&self) -> (DMatrix<f64>, DMatrix<f64>, DMatrix<f64>, f64) {
        let [n2, n1, n0] = self.numerator;
        let (w, q) = (self.natural_frequency, self.quality);
        let a = DMatrix::from_row_slice(2, 2, &[0.0, w, -w, -w / q]);
        let b = DMatrix::from_row_slice(2, 1, &[0.0, w]);
        let c =
            DMatrix::from_row_slice(1, 2, &[(n0 - n2 * w * w) / (w * w), (n1 - n2 * w / q) / w]);
        (a, b, c, n2)
    }
}

impl WkFilter {
    /// The weighting of ISO 2631-1:1997, Table A.2 parameters.
    pub fn iso_2631() -> Self {
        let w = |f: f64| TAU * f;
        let (w1, w2, w3, w4, w5, w6) = (w(0.4), w(100.0), w(12.5), w(12.5), w(2.37), w(3.35));
        let (q1, q2, q4, q5, q6) = (
            std::f64::consts::FRAC_1_SQRT_2,
            std::f64::consts::FRAC_1_SQRT_2,
            0.63,
            0.91,
            0.91,
        );
        let sections = [
            Section {
                numerator: [1.0, 0.0, 0.0],
                natural_frequency: w1,
                quality: q1,
            },
            Section {
                numerator: [0.0, 0.0, w2 * w2],
                natural_frequency: w2,
                quality: q2,
            },
            Section {
                numerator: [0.0, w4 * w4 / w3, w4 * w4],
                natural_frequency: w4,
                quality: q4,
            },
            // (f5/f6)² (ω6/ω5)² = 1, so the upward step has unit leading coefficients.
            Section {
                numerator: [1.0, w5 / q5, w5 * w5],
                natural_frequency: w6,
                quality: q6,
            },
        ];
        // Cascade: x = [x1; x2], A = [[A1, 0], [B2 C1, A2]], B = [B1; B2 D1],
        // C = [D2 C1, C2], D = D2 D1.
        let (mut a, mut b, mut c, mut d) = sections[0].state_space();
        for section in &sections[1..] {
            let (a2, b2, c2, d2) = section.state_space();
            let n = a.nrows();
            let mut a_next = DMatrix::zeros(n + 2, n + 2);
            a_next.view_mut((0, 0), (n, n)).copy_from(&a);
            a_next.view_mut((n, 0), (2, n)).copy_from(&(&b2 * &c));
            a_next.view_mut((n, n), (2, 2)).copy_from(&a2);
            let mut b_next = DMatrix::zeros(n + 2, 1);
            b_next.view_mut((0, 0), (n, 1)).copy_from(&b);
            b_next.view_mut((n, 0), (2, 1)).copy_from(&(&b2 * d));
            let mut c_next = DMatrix::zeros(1, n + 2);
            c_next.view_mut((0, 0), (1, n)).copy_from(&(&c * d2));
            c_next.view_mut((0, n), (1, 2)).copy_from(&c2);
            (a, b, c, d) = (a_next, b_next, c_next, d * d2);
        }
        debug_assert_eq!(d, 0.0, "Wk is strictly proper");
        Self {
            a: SMatrix::from_iterator(a.iter().copied()),
            b: SVector::from_iterator(b.iter().copied()),
            c: SVector::from_iterator(c.iter().copied()),
        }
    }

    /// |Wk| at frequency `f_hz`.
    pub fn magnitude(&self, f_hz: f64) -> f64 {
        use nalgebra::Complex;
        let jw = Complex::new(0.0, TAU * f_hz);
        let a = self.a.map(|x| Complex::new(x, 0.0));
        let system = SMatrix::<Complex<f64>, WK_STATES, WK_STATES>::identity() * jw - a;
        let b = self.b.map(|x| Complex::new(x, 0.0));
        let x = system.lu().solve(&b).unwrap_or_else(SVector::zeros);
        self.c
            .iter()
            .zip(x.iter())
            .fold(Complex::new(0.0, 0.0), |acc, (c, x)| acc + x * *c)
            .norm()
    }

    /// Writes the filter rows (states from `first`) of an augmented generator: the filter is
    /// driven by the body acceleration, `Σ coefficient · y[index]` over `acceleration_row`
    /// ([`super::SuspensionParameters::body_acceleration_row`]).
    pub fn write_rows<const N: usize>(
        &self,
        generator: &mut SMatrix<f64, N, N>,
        first: usize,
        acceleration_row: &[(usize, f64)],
    ) {
        for i in 0..WK_STATES {
            for j in 0..WK_STATES {
                generator[(first + i, first + j)] = self.a[(i, j)];
            }
            for &(j, coefficient) in acceleration_row {
                generator[(first + i, j)] += self.b[i] * coefficient;
            }
        }
    }

    /// The weighted acceleration for filter states `w`.
    pub fn output(&self, w: &[f64]) -> f64 {
        self.c.iter().zip(w).map(|(c, w)| c * w).sum()
    }
}
