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
        *y = self.entries[slot].2 * *y;
    }
}
