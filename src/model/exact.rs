//! Exact stepping of a linear time-invariant system with inputs held as states:
//! `y(t + τ) = e^{M τ} y(t)` for an augmented generator `M` whose input rows are zero (held
//! inputs) or integrate one another (a ramp). The transition matrices are cached per step
//! length and speed; the owner clears the cache when a parameter changes.
//!
//! The generators here are block lower-triangular: the leading block (suspension and road)
//! drives the trailing one (the comfort filter, with poles up to 100 Hz) and is not driven by
//! it. The leading block of `e^{M τ}` is then `e^{M11 τ}`, computed on its own so that the
//! filter's large norm does not cost the suspension any accuracy.

use nalgebra::{Const, DMatrix, DimMin, SMatrix, SVector};

/// How many (step length, speed) transition matrices are kept.
const CAPACITY: usize = 4;

/// A small cache of transition matrices `e^{M τ}`, keyed by the bits of `τ` and of the speed.
#[derive(Debug, Clone)]
pub struct TransitionCache<const N: usize> {
    entries: Vec<(u64, u64, SMatrix<f64, N, N>)>,
    next_slot: usize,
}

impl<const N: usize> Default for TransitionCache<N> {
    fn default() -> Self {
        Self {
            entries: Vec::with_capacity(CAPACITY),
            next_slot: 0,
        }
    }
}

impl<const N: usize> TransitionCache<N>
where
    Const<N>: DimMin<Const<N>, Output = Const<N>>,
{
    /// Forgets every matrix (a parameter changed).
    pub fn clear(&mut self) {
        self.entries.clear();
        self.next_slot = 0;
    }

    /// `y ← e^{M τ} y`, with `M = generator()` built only when `(τ, speed)` is not cached;
    /// the first `leading` states must not depend on the others.
    pub fn propagate(
        &mut self,
        y: &mut SVector<f64, N>,
        duration_s: f64,
        speed_m_per_s: f64,
        leading: usize,
        generator: impl FnOnce() -> SMatrix<f64, N, N>,
    ) {
        if duration_s <= 0.0 {
            return;
        }
        let key = (duration_s.to_bits(), speed_m_per_s.to_bits());
        let slot = match self.entries.iter().position(|(t, s, _)| (*t, *s) == key) {
            Some(slot) => slot,
            None => {
                let scaled = generator() * duration_s;
                let mut transition = scaled.exp();
                let block = DMatrix::from_fn(leading, leading, |r, c| scaled[(r, c)]).exp();
                for r in 0..leading {
                    for c in 0..leading {
                        transition[(r, c)] = block[(r, c)];
                    }
                }
                if self.entries.len() < CAPACITY {
                    self.entries.push((key.0, key.1, transition));
                    self.entries.len() - 1
                } else {
                    let slot = self.next_slot;
                    self.entries[slot] = (key.0, key.1, transition);
                    self.next_slot = (slot + 1) % CAPACITY;
                    slot
                }
            }
        };
        *y = multiply(&self.entries[slot].2, y);
    }
}

/// `m y` as a sum of columns (column-major storage: each term is a contiguous axpy that
/// the compiler vectorizes; measurably faster than the generic product for these sizes).
#[inline]
pub fn multiply<const N: usize>(m: &SMatrix<f64, N, N>, y: &SVector<f64, N>) -> SVector<f64, N> {
    let mut out = [0.0f64; N];
    let data = m.as_slice();
    for (column, &weight) in data.chunks_exact(N).zip(y.iter()) {
        if weight != 0.0 {
            for (o, &entry) in out.iter_mut().zip(column) {
                *o += entry * weight;
            }
        }
    }
    SVector::from(out)
}

/// How many Taylor terms a [`ColumnTable`] keeps: with `‖M‖ r ≤ 1/4` the next term is below
/// 1e-21 of the leading one.
const TAYLOR_TERMS: usize = 15;
/// Most knots a [`ColumnTable`] may have (beyond that the caller integrates piece by piece).
pub const MAX_KNOTS: usize = 512;

/// One column of the transition matrix as a function of time, `c(σ) = e^{M σ} e_col` for
/// `0 ≤ σ ≤ h`, evaluated exactly to rounding at any `σ` without a matrix exponential: a
/// Taylor expansion about knots `j δ`, `c(j δ + r) = Σ_k r^k M^k c(j δ) / k!`, with
/// `‖M‖ δ ≤ 1/4`. This is the response to a jump of the held input `col` at `h - σ`.
#[derive(Debug, Clone)]
pub struct ColumnTable<const N: usize> {
    knot_spacing_s: f64,
    /// `coefficients[j][k] = M^k c(j δ) / k!`.
    coefficients: Vec<[SVector<f64, N>; TAYLOR_TERMS]>,
}

impl<const N: usize> ColumnTable<N>
where
    Const<N>: DimMin<Const<N>, Output = Const<N>>,
{
    /// The table of column `col` of `e^{M σ}` over `[0, span_s]`, or `None` if that would
    /// take more than [`MAX_KNOTS`] knots.
    pub fn new(generator: &SMatrix<f64, N, N>, col: usize, span_s: f64) -> Option<Self> {
        let norm = (0..N)
            .map(|r| (0..N).map(|c| generator[(r, c)].abs()).sum::<f64>())
            .fold(0.0, f64::max);
        let knots = ((norm * span_s / 0.25).ceil() as usize).max(1);
        if knots > MAX_KNOTS {
            return None;
        }
        let knot_spacing_s = span_s / knots as f64;
        let step = (generator * knot_spacing_s).exp();
        let mut column = SVector::<f64, N>::zeros();
        column[col] = 1.0;
        let mut coefficients = Vec::with_capacity(knots + 1);
        for _ in 0..=knots {
            let mut terms = [SVector::<f64, N>::zeros(); TAYLOR_TERMS];
            terms[0] = column;
            for k in 1..TAYLOR_TERMS {
                terms[k] = generator * terms[k - 1] / k as f64;
            }
            coefficients.push(terms);
            column = step * column;
        }
        Some(Self {
            knot_spacing_s,
            coefficients,
        })
    }

    /// `c(σ)` for `0 ≤ σ ≤ span`.
    pub fn column(&self, sigma_s: f64) -> SVector<f64, N> {
        let last = self.coefficients.len() - 1;
        let knot = ((sigma_s / self.knot_spacing_s).floor().max(0.0) as usize).min(last);
        let r = sigma_s - knot as f64 * self.knot_spacing_s;
        let terms = &self.coefficients[knot];
        let mut value = terms[TAYLOR_TERMS - 1];
        for term in terms[..TAYLOR_TERMS - 1].iter().rev() {
            value = value * r + term;
        }
        value
    }
}
