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

/// The mantissa bits a step length's base keeps (see `TransitionCache::transition`): lengths
/// within 2^-31 (5e-10) of one another share a base.
const BASE_BITS: u32 = 30;

/// The largest `‖M δ‖` (infinity norm) whose third-order Taylor series is exact in floating
/// point: its first omitted term is below 1e-21.
const TAYLOR_NORM: f64 = 1e-5;

/// `τ` (> 0) rounded to the nearest value with [`BASE_BITS`] mantissa bits.
fn rounded_to_base(duration_s: f64) -> f64 {
    let dropped = 52 - BASE_BITS;
    let half = 1u64 << (dropped - 1);
    f64::from_bits(((duration_s.to_bits() + half) >> dropped) << dropped)
}

/// The span a table for steps of `τ` (> 0) covers: `τ` rounded up to `BASE_BITS` mantissa
/// bits. Steps within 2^-30 of one another share it, and the table is a function of the span
/// alone, whichever of them built it (a restored state reads the same bits).
pub fn covering_span(duration_s: f64) -> f64 {
    let dropped = 52 - BASE_BITS;
    let below = (1u64 << dropped) - 1;
    f64::from_bits(((duration_s.to_bits() + below) >> dropped) << dropped)
}

/// A small cache of transition matrices `e^{M τ}`, keyed by the bits of `τ` and of the speed.
///
/// An entry that has been used again (the run's step length) outlives the ones used once (the
/// pieces of a step split at its samples, which would otherwise flush it):
/// a full cache replaces the oldest entry never used again, and only where every entry has
/// been, the oldest.
#[derive(Debug, Clone)]
pub struct TransitionCache<const N: usize> {
    entries: Vec<(u64, u64, SMatrix<f64, N, N>)>,
    /// Whether each entry has been used since it was stored.
    reused: [bool; CAPACITY],
    next_slot: usize,
    /// The slot used by the last propagation.
    last_slot: usize,
}

impl<const N: usize> Default for TransitionCache<N> {
    fn default() -> Self {
        Self {
            entries: Vec::with_capacity(CAPACITY),
            reused: [false; CAPACITY],
            next_slot: 0,
            last_slot: 0,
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
        self.reused = [false; CAPACITY];
        self.next_slot = 0;
        self.last_slot = 0;
    }

    /// `y ← e^{M τ} y`, with `M = generator()` built only when `(τ, speed)` is not cached.
    /// The states come in three blocks: the first `A` (the suspension) may depend on every
    /// state up to `L`; states `A..L` (the road, its inputs) only on one another; states
    /// `L..N` (the comfort filter) on everything, and nothing depends on them.
    #[inline]
    pub fn propagate<const A: usize, const L: usize>(
        &mut self,
        y: &mut SVector<f64, N>,
        duration_s: f64,
        speed_m_per_s: f64,
        generator: impl FnOnce() -> SMatrix<f64, N, N>,
    ) {
        if duration_s <= 0.0 {
            return;
        }
        let key = (duration_s.to_bits(), speed_m_per_s.to_bits());
        // A run steps with one (τ, speed) most of the time: try the last one first.
        let slot = match self.entries.get(self.last_slot) {
            Some(&(t, s, _)) if (t, s) == key => self.last_slot,
            _ => match self.entries.iter().position(|(t, s, _)| (*t, *s) == key) {
                Some(slot) => slot,
                None => {
                    let slot = self.insert(key, duration_s, A, L, generator);
                    self.last_slot = slot;
                    multiply_block_lower::<N, A, L>(&self.entries[slot].2, y);
                    return;
                }
            },
        };
        self.reused[slot] = true;
        self.last_slot = slot;
        multiply_block_lower::<N, A, L>(&self.entries[slot].2, y);
    }

    /// Computes and caches `e^{M τ}` (kept out of line: its workspace would otherwise
    /// enlarge the stack frame of every step).
    #[cold]
    #[inline(never)]
    fn insert(
        &mut self,
        key: (u64, u64),
        duration_s: f64,
        driven: usize,
        leading: usize,
        generator: impl FnOnce() -> SMatrix<f64, N, N>,
    ) -> usize {
        let transition = self.transition(key.1, duration_s, driven, leading, generator());
        self.store(key, transition)
    }

    /// `e^{M τ}` for `τ = duration_s`, a function of `M` and `τ` alone (whatever the cache
    /// holds, so that a restored state steps in the same bits as the run it was saved from).
    ///
    /// Masters that keep their time in integer nanoseconds (libcosim), and steps split at
    /// samples or events, give step lengths that differ in the last bits: each is taken as
    /// `e^{M τc} e^{M δ}` from the length `τc` of `τ` rounded to [`BASE_BITS`] bits (cached: the
    /// neighbours share it) and the Taylor series of the tiny `δ = τ - τc` to the third power,
    /// exact in floating point where `‖M δ‖` is below [`TAYLOR_NORM`]; else, and where `τ` is
    /// its own `τc`, one exponential. The product keeps the structure's zeros exactly.
    #[cold]
    #[inline(never)]
    fn transition(
        &mut self,
        speed_bits: u64,
        duration_s: f64,
        driven: usize,
        leading: usize,
        generator: SMatrix<f64, N, N>,
    ) -> SMatrix<f64, N, N> {
        let exp = |scaled: &SMatrix<f64, N, N>| structured_exp(scaled, driven, leading);
        let base_s = rounded_to_base(duration_s);
        let small = generator * (duration_s - base_s);
        if base_s == duration_s || infinity_norm(&small) > TAYLOR_NORM {
            return exp(&(generator * duration_s));
        }
        let base_key = (base_s.to_bits(), speed_bits);
        let base = self.cached(base_key).unwrap_or_else(|| {
            let base = exp(&(generator * base_s));
            self.store(base_key, base);
            base
        });
        let square = small * small;
        base * (SMatrix::identity() + small + square / 2.0 + square * small / 6.0)
    }

    /// The matrix cached under `key`, if one is.
    fn cached(&self, key: (u64, u64)) -> Option<SMatrix<f64, N, N>> {
        self.entries
            .iter()
            .find(|(t, s, _)| (*t, *s) == key)
            .map(|(_, _, cached)| *cached)
    }

    /// Keeps `transition` under `key`, in a free slot or in place of the oldest; its slot.
    fn store(&mut self, key: (u64, u64), transition: SMatrix<f64, N, N>) -> usize {
        let slot = if self.entries.len() < CAPACITY {
            self.entries.push((key.0, key.1, transition));
            self.entries.len() - 1
        } else {
            let slot = (0..CAPACITY)
                .map(|i| (self.next_slot + i) % CAPACITY)
                .find(|&slot| !self.reused[slot])
                .unwrap_or(self.next_slot);
            self.entries[slot] = (key.0, key.1, transition);
            self.next_slot = (slot + 1) % CAPACITY;
            slot
        };
        self.reused[slot] = false;
        slot
    }
}

/// `e^{S}` for a scaled generator `S = M τ` with the block structure of
/// [`TransitionCache::propagate`] (`A = driven` suspension states, `L = leading`): the leading
/// block is exponentiated on its own, and the entries the structure makes zero are exactly 0.
pub(crate) fn structured_exp<const N: usize>(
    scaled: &SMatrix<f64, N, N>,
    driven: usize,
    leading: usize,
) -> SMatrix<f64, N, N>
where
    Const<N>: DimMin<Const<N>, Output = Const<N>>,
{
    let mut transition = scaled.exp();
    let block = DMatrix::from_fn(leading, leading, |r, c| scaled[(r, c)]).exp();
    for r in 0..leading {
        for c in 0..leading {
            transition[(r, c)] = block[(r, c)];
        }
    }
    // Exactly zero where the structure says so (rounding in exp() may leave dust).
    for r in 0..leading {
        for c in leading..N {
            transition[(r, c)] = 0.0;
        }
    }
    for r in driven..leading {
        for c in 0..driven {
            transition[(r, c)] = 0.0;
        }
    }
    transition
}

/// `e^{M σ} y` at any `0 ≤ σ ≤ span`, for the statistics samples that fall inside a step,
/// without a matrix exponential per sample: `σ = j δ + r` with `j δ` the knot nearest `σ`,
/// `e^{M j δ}` from the binary powers `e^{M 2^i δ}` (each computed once, when the table is
/// built), then `e^{M r}` as a Taylor series with `‖M‖ |r| ≤ 1/4` (`TAYLOR_TERMS` terms, below
/// rounding). The nearest knot, not the one below: a table's span is the step rounded up
/// ([`covering_span`]), so a sample at a simple fraction of the step falls a hair below its
/// knot, and the knot below would take more powers (7 for 8) and the widest rest.
/// `M` has the block structure of [`TransitionCache::propagate`] with `A` and `L`.
#[derive(Debug, Clone)]
pub struct TransitionTable<const N: usize, const A: usize, const L: usize> {
    generator: SMatrix<f64, N, N>,
    knot_spacing_s: f64,
    knots: usize,
    /// `powers[i] = e^{M 2^i δ}`.
    powers: Vec<SMatrix<f64, N, N>>,
}

impl<const N: usize, const A: usize, const L: usize> TransitionTable<N, A, L>
where
    Const<N>: DimMin<Const<N>, Output = Const<N>>,
{
    /// The table of `e^{M σ}` over `[0, span_s]`.
    pub fn new(generator: &SMatrix<f64, N, N>, span_s: f64) -> Self {
        let norm = infinity_norm(generator);
        let mut knots = 1usize;
        while norm * span_s / knots as f64 > KNOT_NORM_SPAN && knots < 1 << 40 {
            knots *= 2;
        }
        let knot_spacing_s = span_s / knots as f64;
        // Each power is its own exponential: repeated squaring from the small knot spacing
        // would double the relative error at every square (`knots` times rounding in all).
        let mut powers = Vec::new();
        let mut power_s = knot_spacing_s;
        while 1usize << powers.len() <= knots {
            powers.push(structured_exp(&(generator * power_s), A, L));
            power_s *= 2.0;
        }
        Self {
            generator: *generator,
            knot_spacing_s,
            knots,
            powers,
        }
    }

    /// `e^{M σ} y` for `0 ≤ σ ≤ span`.
    pub fn apply(&self, sigma_s: f64, y: &SVector<f64, N>) -> SVector<f64, N> {
        let (knot, r) = nearest_knot_and_rest(sigma_s, self.knot_spacing_s, self.knots);
        let mut v = *y;
        for (i, power) in self.powers.iter().enumerate() {
            if knot & (1 << i) != 0 {
                multiply_block_lower::<N, A, L>(power, &mut v);
            }
        }
        // e^{M r} v, the terms (M r)^k v / k! summed from the first.
        let mut term = v;
        let mut sum = v;
        for k in 1..TAYLOR_TERMS {
            multiply_block_lower::<N, A, L>(&self.generator, &mut term);
            term *= r / k as f64;
            sum += term;
        }
        sum
    }
}

/// The response `e^{M σ} e_col` to a jump of the held input `col`, `0 ≤ σ ≤ span`: from a
/// [`ColumnTable`] where one fits in [`MAX_KNOTS`] (tens of nanoseconds a jump), else from a
/// [`TransitionTable`] (a microsecond; long steps of a stiff system).
#[derive(Debug, Clone)]
pub enum JumpResponse<const N: usize, const A: usize, const L: usize> {
    /// Taylor-tabulated at knots.
    Tabulated(ColumnTable<N>),
    /// From binary powers of the transition matrix.
    Powers {
        /// The table over the span.
        table: Box<TransitionTable<N, A, L>>,
        /// The input's index.
        col: usize,
    },
}

impl<const N: usize, const A: usize, const L: usize> JumpResponse<N, A, L>
where
    Const<N>: DimMin<Const<N>, Output = Const<N>>,
{
    /// The response to a jump of input `col` of `M` over `[0, span_s]`.
    pub fn new(generator: &SMatrix<f64, N, N>, col: usize, span_s: f64) -> Self {
        match ColumnTable::new(generator, col, span_s) {
            Some(table) => Self::Tabulated(table),
            None => Self::Powers {
                table: Box::new(TransitionTable::new(generator, span_s)),
                col,
            },
        }
    }

    /// `y ← y + e^{M σ} e_col weight`.
    pub fn add_column(&self, sigma_s: f64, weight: f64, y: &mut SVector<f64, N>) {
        match self {
            Self::Tabulated(table) => table.add_column(sigma_s, weight, y),
            Self::Powers { table, col } => {
                let mut unit = SVector::<f64, N>::zeros();
                unit[*col] = 1.0;
                *y += table.apply(sigma_s, &unit) * weight;
            }
        }
    }
}

/// The knot `j ≤ last` at or below `σ` on a grid of spacing `δ`, and the rest `σ - j δ`.
fn knot_and_rest(sigma_s: f64, knot_spacing_s: f64, last: usize) -> (usize, f64) {
    let knot = ((sigma_s / knot_spacing_s).floor().max(0.0) as usize).min(last);
    (knot, sigma_s - knot as f64 * knot_spacing_s)
}

/// The knot `j ≤ last` nearest `σ` on a grid of spacing `δ`, and the rest `σ - j δ` (of
/// either sign, at most `δ / 2` but at the grid's ends).
fn nearest_knot_and_rest(sigma_s: f64, knot_spacing_s: f64, last: usize) -> (usize, f64) {
    let knot = ((sigma_s / knot_spacing_s).round().max(0.0) as usize).min(last);
    (knot, sigma_s - knot as f64 * knot_spacing_s)
}

/// The largest absolute row sum.
fn infinity_norm<const N: usize>(m: &SMatrix<f64, N, N>) -> f64 {
    (0..N)
        .map(|r| (0..N).map(|c| m[(r, c)].abs()).sum::<f64>())
        .fold(0.0, f64::max)
}

/// `y ← m y` for a transition matrix with the block structure of
/// [`TransitionCache::propagate`], as a sum of columns (column-major storage: each term is a
/// contiguous axpy that the compiler vectorizes). Each column touches only the rows it can
/// reach, and columns whose weight is zero (an inactive bump, a held input) are skipped.
#[multiversion::multiversion(targets("x86_64+avx"))]
pub fn multiply_block_lower<const N: usize, const A: usize, const L: usize>(
    m: &SMatrix<f64, N, N>,
    y: &mut SVector<f64, N>,
) {
    let mut out = [0.0f64; N];
    let data = m.as_slice();
    // Suspension columns: the suspension and comfort rows.
    for c in 0..A {
        let weight = y[c];
        if weight != 0.0 {
            let column = &data[c * N..(c + 1) * N];
            for r in 0..A {
                out[r] += column[r] * weight;
            }
            for r in L..N {
                out[r] += column[r] * weight;
            }
        }
    }
    // Road columns: every row.
    for c in A..L {
        let weight = y[c];
        if weight != 0.0 {
            let column = &data[c * N..(c + 1) * N];
            for r in 0..N {
                out[r] += column[r] * weight;
            }
        }
    }
    // Comfort columns: the comfort rows.
    for c in L..N {
        let weight = y[c];
        let column = &data[c * N + L..(c + 1) * N];
        for r in 0..N - L {
            out[L + r] += column[r] * weight;
        }
    }
    *y = SVector::from(out);
}

/// How many Taylor terms a [`ColumnTable`] keeps: with `‖M‖ r ≤ 1/2` the terms left out sum
/// to less than `2.4e-17 ‖c‖` (`(1/2)^15 / 15!` and a geometric tail), below rounding.
const TAYLOR_TERMS: usize = 15;
/// The largest `‖M‖ δ` between knots.
const KNOT_NORM_SPAN: f64 = 0.5;
/// Most knots a [`ColumnTable`] may have (beyond that the caller integrates piece by piece).
pub const MAX_KNOTS: usize = 512;

/// One column of the transition matrix as a function of time, `c(σ) = e^{M σ} e_col` for
/// `0 ≤ σ ≤ h`, evaluated exactly to rounding at any `σ` without a matrix exponential: a
/// Taylor expansion about knots `j δ`, `c(j δ + r) = Σ_k r^k M^k c(j δ) / k!`, with
/// `‖M‖ δ ≤ 1/2`. This is the response to a jump of the held input `col` at `h - σ`.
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
        let norm = infinity_norm(generator);
        let knots = ((norm * span_s / KNOT_NORM_SPAN).ceil() as usize).max(1);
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
                let mut term = terms[k - 1];
                multiply_block_lower::<N, 0, N>(generator, &mut term);
                terms[k] = term / k as f64;
            }
            coefficients.push(terms);
            multiply_block_lower::<N, 0, N>(&step, &mut column);
        }
        Some(Self {
            knot_spacing_s,
            coefficients,
        })
    }

    /// `y ← y + c(σ) weight` for `0 ≤ σ ≤ span`.
    pub fn add_column(&self, sigma_s: f64, weight: f64, y: &mut SVector<f64, N>) {
        let last = self.coefficients.len() - 1;
        let (knot, r) = knot_and_rest(sigma_s, self.knot_spacing_s, last);
        add_taylor_series(&self.coefficients[knot], r, weight, y);
    }
}

/// `y ← y + weight Σ_k terms[k] r^k` by Horner's rule.
#[multiversion::multiversion(targets("x86_64+avx"))]
fn add_taylor_series<const N: usize>(
    terms: &[SVector<f64, N>; TAYLOR_TERMS],
    r: f64,
    weight: f64,
    y: &mut SVector<f64, N>,
) {
    // Four interleaved Horner chains in r⁴ (terms k ≡ j mod 4), a quarter of the latency of
    // one chain: c = p0 + r (p1 + r (p2 + r p3)).
    let r4 = (r * r) * (r * r);
    let mut chains = [[0.0f64; N]; 4];
    for quad in (0..TAYLOR_TERMS.div_ceil(4)).rev() {
        for (j, chain) in chains.iter_mut().enumerate() {
            let k = 4 * quad + j;
            if k < TAYLOR_TERMS {
                for (v, t) in chain.iter_mut().zip(terms[k].iter()) {
                    *v = *v * r4 + t;
                }
            }
        }
    }
    let [p0, p1, p2, p3] = chains;
    for i in 0..N {
        y[i] += (p0[i] + r * (p1[i] + r * (p2[i] + r * p3[i]))) * weight;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A 2-state oscillator's generator, counting how often the cache asks for it (a miss).
    fn counted(calls: &std::cell::Cell<u32>) -> impl FnOnce() -> SMatrix<f64, 2, 2> + '_ {
        move || {
            calls.set(calls.get() + 1);
            SMatrix::<f64, 2, 2>::new(0.0, 1.0, -100.0, -1.0)
        }
    }

    #[test]
    fn the_step_length_in_use_outlives_many_one_off_lengths() {
        let calls = std::cell::Cell::new(0);
        let mut cache = TransitionCache::<2>::default();
        let mut y = SVector::<f64, 2>::new(1.0, 0.0);
        let step_s = 1e-3;
        cache.propagate::<2, 2>(&mut y, step_s, 20.0, counted(&calls));
        cache.propagate::<2, 2>(&mut y, step_s, 20.0, counted(&calls));
        assert_eq!(calls.get(), 1, "the second step finds the first's matrix");
        // Pieces of one-off lengths, each used once.
        for k in 1..=20 {
            cache.propagate::<2, 2>(&mut y, step_s * k as f64 / 37.0, 20.0, counted(&calls));
        }
        assert_eq!(calls.get(), 21);
        cache.propagate::<2, 2>(&mut y, step_s, 20.0, counted(&calls));
        assert_eq!(calls.get(), 21, "the step's matrix is still cached");
    }

    #[test]
    fn a_full_cache_of_lengths_used_again_replaces_the_oldest() {
        let calls = std::cell::Cell::new(0);
        let mut cache = TransitionCache::<2>::default();
        let mut y = SVector::<f64, 2>::new(1.0, 0.0);
        // Lengths with 30 mantissa bits are their own bases: one entry each.
        let lengths: Vec<f64> = (1..=CAPACITY + 1).map(|k| k as f64 / 1024.0).collect();
        for &length in &lengths[..CAPACITY] {
            cache.propagate::<2, 2>(&mut y, length, 0.0, counted(&calls));
            cache.propagate::<2, 2>(&mut y, length, 0.0, counted(&calls));
        }
        assert_eq!(calls.get(), CAPACITY as u32);
        cache.propagate::<2, 2>(&mut y, lengths[CAPACITY], 0.0, counted(&calls));
        // The oldest went; the others are kept.
        for &length in &lengths[1..] {
            cache.propagate::<2, 2>(&mut y, length, 0.0, counted(&calls));
        }
        assert_eq!(calls.get(), CAPACITY as u32 + 1);
        cache.propagate::<2, 2>(&mut y, lengths[0], 0.0, counted(&calls));
        assert_eq!(calls.get(), CAPACITY as u32 + 2);
    }
}
