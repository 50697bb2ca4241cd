//! Tables derived from the bits of (step length, speed), one kept per slot for the last key
//! asked for: the drives' sample tables and jump responses; and the tables of the modes a
//! corner has left.

use super::super::exact::{covering_span, TransitionTable};
use super::super::parameters::Modes;
use super::super::suspension::STATES;
use nalgebra::{Const, DimMin, SVector};
use std::sync::Arc;

/// A table derived from the bits of (step length, speed), kept for the last key asked for;
/// shared, not copied, by saved states (it follows from the parameters).
pub(super) type Keyed<T> = Option<((u64, u64), Arc<T>)>;

/// The table of `slot` for steps of `step_s` at the speed of `speed_bits`, built by `build`
/// (out of line) over the span it is given if the slot holds another: the step's
/// [`covering_span`], which its neighbours in the last bits share (masters that keep their
/// time in integer nanoseconds pass such steps).
#[inline]
pub(super) fn keyed<T>(
    slot: &mut Keyed<T>,
    step_s: f64,
    speed_bits: u64,
    build: impl FnOnce(f64) -> T,
) -> &Arc<T> {
    let span_s = covering_span(step_s);
    let key = (span_s.to_bits(), speed_bits);
    if slot.as_ref().is_some_and(|(held, _)| *held != key) {
        *slot = None;
    }
    &slot
        .get_or_insert_with(|| (key, Arc::new(out_of_line(|| build(span_s)))))
        .1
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

/// How many modes' tables a drive keeps beyond its current modes' (a corner on a rough road
/// moves among a handful: on the road or in flight, a stop engaged or not, the stroke).
const MODES_KEPT: usize = 6;

/// The tables of the modes a corner has left, kept for its return: each mode is a linear
/// system of its own whose tables follow from the parameters and the modes alone, so coming
/// back to one costs no exponential, and what a run computes does not depend on what is kept.
/// Shared, not copied, by saved states (`fmi2GetFMUstate` copies the simulation).
#[derive(Debug, Clone)]
pub(super) struct ModeTables<T> {
    /// Each left mode's tables, the longest left first.
    kept: Vec<(Modes, Arc<T>)>,
}

impl<T> Default for ModeTables<T> {
    fn default() -> Self {
        Self { kept: Vec::new() }
    }
}

impl<T: Default + Clone> ModeTables<T> {
    /// Keeps `tables` for the modes `left`, and hands back those kept for `entered` (empty
    /// tables where none are).
    pub(super) fn exchange(&mut self, left: Modes, tables: T, entered: Modes) -> T {
        let found = self
            .kept
            .iter()
            .position(|(modes, _)| *modes == entered)
            .map(|i| Arc::unwrap_or_clone(self.kept.remove(i).1));
        if self.kept.len() == MODES_KEPT {
            self.kept.remove(0);
        }
        self.kept.push((left, Arc::new(tables)));
        found.unwrap_or_default()
    }

    /// Forgets every mode's tables (a parameter changed).
    pub(super) fn clear(&mut self) {
        self.kept.clear();
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::parameters::TireContact;

    fn in_contact(contact: TireContact) -> Modes {
        Modes {
            contact,
            ..Modes::default()
        }
    }

    #[test]
    fn a_mode_left_gets_its_tables_back_and_a_new_one_starts_empty() {
        let (road, flight) = (
            in_contact(TireContact::Road),
            in_contact(TireContact::Flight),
        );
        let mut kept = ModeTables::<Vec<u32>>::default();
        // Into flight for the first time: no tables yet; the road's are kept.
        assert_eq!(kept.exchange(road, vec![1], flight), Vec::<u32>::new());
        // Back on the road: its tables again; flight's kept.
        assert_eq!(kept.exchange(flight, vec![2], road), vec![1]);
        assert_eq!(kept.exchange(road, vec![3], flight), vec![2]);
        kept.clear();
        assert_eq!(kept.exchange(flight, vec![4], road), Vec::<u32>::new());
    }

    #[test]
    fn the_mode_left_longest_ago_is_forgotten_first() {
        use crate::model::parameters::{DamperStroke, StopContact};
        let mut modes = Vec::new();
        for stroke in [DamperStroke::Compression, DamperStroke::Rebound] {
            for contact in [TireContact::Road, TireContact::Flight] {
                for bump_stop in [StopContact::Free, StopContact::Engaged] {
                    modes.push(Modes {
                        stroke,
                        contact,
                        bump_stop,
                        rebound_stop: StopContact::Free,
                    });
                }
            }
        }
        let mut kept = ModeTables::<Vec<usize>>::default();
        // Through MODES_KEPT + 1 modes, each left with its index as its tables.
        for i in 0..=MODES_KEPT {
            kept.exchange(modes[i], vec![i], modes[i + 1]);
        }
        // The first left is gone, and leaving the last makes room by forgetting the second;
        // the third is kept.
        let last = modes[MODES_KEPT + 1];
        assert_eq!(kept.exchange(last, vec![99], modes[0]), Vec::<usize>::new());
        assert_eq!(kept.exchange(modes[0], vec![0], modes[2]), vec![2]);
        assert_eq!(
            kept.exchange(modes[2], vec![2], modes[1]),
            Vec::<usize>::new()
        );
    }
}
