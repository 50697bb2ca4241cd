//! Tables derived from the bits of (step length, speed), one kept per slot for the last key
//! asked for: the drives' sample tables and jump responses.

use super::super::exact::{near_step, TransitionTable};
use super::super::suspension::STATES;
use nalgebra::{Const, DimMin, SVector};
use std::sync::Arc;

/// A table derived from the bits of (step length, speed), kept for the last key asked for;
/// shared, not copied, by saved states (it follows from the parameters).
pub(super) type Keyed<T> = Option<((u64, u64), Arc<T>)>;

/// The table of `slot` for `key`, built by `build` (out of line) if the slot holds another.
#[inline]
pub(super) fn keyed<T>(slot: &mut Keyed<T>, key: (u64, u64), build: impl FnOnce() -> T) -> &Arc<T> {
    if slot
        .as_ref()
        .is_some_and(|(held, _)| !same_step(*held, key))
    {
        *slot = None;
    }
    &slot
        .get_or_insert_with(|| (key, Arc::new(out_of_line(build))))
        .1
}

/// Whether a table built for `held` serves `key`: the same speed and a step length near it
/// ([`near_step`]). The tables hold `e^{M σ}` exactly at any `σ` up to their span and a hair
/// beyond (the last knot's Taylor series), so such a step needs no new table.
fn same_step(held: (u64, u64), key: (u64, u64)) -> bool {
    held == key || (held.1 == key.1 && near_step(f64::from_bits(held.0), f64::from_bits(key.0)))
}

/// Runs `build` in a frame of its own, so that its workspace (matrix exponentials) does not
/// enlarge the stack frame of every step.
#[cold]
#[inline(never)]
fn out_of_line<T>(build: impl FnOnce() -> T) -> T {
    build()
}

/// The start of a step with samples inside it, with the table that carries it to any time
/// inside the step: what [`super::drive::RoadDrive::view_within`] reads after the step.
#[derive(Debug, Clone)]
pub(super) struct TableStart<const N: usize, const WK: usize> {
    /// The state at the step's start, inputs set.
    pub(super) start: SVector<f64, N>,
    /// `e^{M σ}` over the step.
    pub(super) table: Arc<TransitionTable<N, STATES, WK>>,
}

impl<const N: usize, const WK: usize> TableStart<N, WK>
where
    Const<N>: DimMin<Const<N>, Output = Const<N>>,
{
    /// `e^{M σ} y(0)`: the state `sigma_s` into the step.
    #[inline]
    pub(super) fn state_at(&self, sigma_s: f64) -> SVector<f64, N> {
        self.table.apply(sigma_s, &self.start)
    }
}
