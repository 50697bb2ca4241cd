//! The interface every road drive implements: how the road under the tire enters the
//! augmented state, how that state is advanced, sampled inside a step, differentiated and
//! saved. A drive owns its suspension parameters and every table it derives from them, so
//! that new parameters and stale tables cannot meet.

use super::super::codec::{Reader, Writer};
use super::super::comfort::WkFilter;
use super::super::outputs::View;
use super::super::parameters::{Modes, SuspensionParameters};
use super::super::suspension::Ports;
use super::corner::Corner;
use super::values::Inputs;

/// A road drive: the suspension coupled with one source of the road displacement `zg`, as one
/// augmented linear system `y' = M y` whose first four states are the suspension's.
pub(super) trait RoadDrive {
    /// What [`Self::prepare_samples_within`] readies for a step with samples inside it.
    type Prepared;
    /// What [`Self::advance_sampled`] leaves to read those samples from.
    type Sampled;

    /// The suspension parameters in use, with their switches' forms.
    fn corner(&self) -> &Corner;

    /// The corner, to overwrite (only [`Self::set_suspension`] and
    /// [`Self::change_modes`] do).
    fn corner_mut(&mut self) -> &mut Corner;

    /// The suspension parameters in use.
    #[inline]
    fn suspension(&self) -> &SuspensionParameters {
        self.corner()
    }

    /// Forgets every table derived from the parameters, every mode's (only
    /// [`Self::set_suspension`] and decoding call it).
    fn forget_tables(&mut self);

    /// Takes new (validated) suspension parameters, and forgets the tables of the old ones;
    /// where only the modes change, [`Self::change_modes`].
    fn set_suspension(&mut self, suspension: SuspensionParameters) {
        let current = *self.suspension();
        if suspension == current {
            return;
        }
        if suspension == current.in_modes(suspension.modes) {
            self.change_modes(suspension.modes);
        } else {
            self.corner_mut().set(suspension);
            self.forget_tables();
        }
    }

    /// Takes the parameters in `modes`, keeping the tables of the modes left for a return
    /// and taking back those kept for `modes` (only [`Self::set_suspension`] calls it).
    fn change_modes(&mut self, modes: Modes);

    /// The augmented state.
    fn state(&self) -> &[f64];

    /// The augmented state, to overwrite.
    fn state_mut(&mut self) -> &mut [f64];

    /// Where the Wk filter's states begin in the augmented state.
    fn wk_first(&self) -> usize;

    /// The road displacement `zg` of an augmented state (or of its time derivative).
    fn road_of(&self, y: &[f64]) -> f64;

    /// The road's rate `zg'`, m/s, of an augmented state at `speed_m_per_s` (in the interval
    /// ahead).
    fn road_rate_of(&self, y: &[f64], speed_m_per_s: f64) -> f64;

    /// Where the actuator and the top mount sit in the state (`None`: a layout without them).
    fn ports(&self) -> Option<Ports>;

    /// The road displacement reported now: the external road's current input `zg`, or the
    /// road in the state.
    fn road_now(&self, inputs: &Inputs) -> f64 {
        let _ = inputs;
        self.road_of(self.state())
    }

    /// The generated road's filtered noise `zn` and its rate per unit speed, `zn' / speed`
    /// (`None`: a road without noise).
    fn road_noise(&self) -> Option<(f64, f64)> {
        None
    }

    /// Takes the inputs for the step ahead.
    fn set_input(&mut self, inputs: &Inputs);

    /// Noise cells crossed in a step of `step_s` at `speed_m_per_s` (0 for roads without
    /// noise jumps): what makes samples inside a step costly.
    fn cells_in(&self, step_s: f64, speed_m_per_s: f64) -> f64 {
        let _ = (step_s, speed_m_per_s);
        0.0
    }

    /// Advances the state by `duration_s` at `speed_m_per_s`.
    fn advance(&mut self, wk: &WkFilter, duration_s: f64, speed_m_per_s: f64);

    /// While `Some(span_s)`, [`Self::advance`] takes each length (at most `span_s`) from the
    /// mode's table of `e^{M σ}` over `span_s` (binary powers and a short Taylor series, the
    /// table samples inside steps use) instead of an exponential of its own: for a search for
    /// mode changes and for the pieces of a step split at its samples, whose one-off lengths
    /// would otherwise each cost one.
    fn set_table_span(&mut self, span_s: Option<f64>);

    /// Before a step of `step_s` with samples inside it: the start state and what carries it
    /// to times inside the step. `None`, with nothing done, where the step must instead be
    /// split at its samples.
    fn prepare_samples_within(
        &mut self,
        wk: &WkFilter,
        step_s: f64,
        speed_m_per_s: f64,
    ) -> Option<Self::Prepared>;

    /// [`Self::advance`] of a step that [`Self::prepare_samples_within`] prepared.
    fn advance_sampled(
        &mut self,
        wk: &WkFilter,
        step_s: f64,
        speed_m_per_s: f64,
        prepared: Self::Prepared,
    ) -> Self::Sampled;

    /// After [`Self::advance_sampled`]: the augmented state `sigma_s` into the step, handed to
    /// `f`.
    fn with_state_within<R>(
        &self,
        sampled: &Self::Sampled,
        wk: &WkFilter,
        sigma_s: f64,
        f: impl FnOnce(&[f64]) -> R,
    ) -> R;

    /// The view of an augmented state `y` of the drive (as [`Self::with_state_within`] hands
    /// one over).
    fn view_of_state<'a>(&'a self, wk: &'a WkFilter, y: &[f64]) -> View<'a>;

    /// After [`Self::advance_sampled`]: the state `sigma_s` into the step.
    fn view_within<'a>(
        &'a self,
        sampled: &Self::Sampled,
        wk: &'a WkFilter,
        sigma_s: f64,
    ) -> View<'a> {
        self.with_state_within(sampled, wk, sigma_s, |y| self.view_of_state(wk, y))
    }

    /// Views of the exact first and second time derivatives of the state now, for the
    /// interval ahead (`road_position_m` is left 0 for the caller).
    fn derivative_views<'a>(
        &'a self,
        wk: &'a WkFilter,
        speed_m_per_s: f64,
        inputs: &Inputs,
    ) -> (View<'a>, View<'a>);

    /// What a step changes (the state, the wheel's place, the corner's modes), as a value.
    type Mark: Copy;

    /// The drive's [`Self::Mark`] now.
    fn mark(&self) -> Self::Mark;

    /// Back to a [`Self::mark`] of this drive (in this layout).
    fn return_to(&mut self, mark: &Self::Mark);

    /// Keeps what a step changes, for [`Self::undo`] (the checked step's one copy; an event
    /// search inside the step keeps its own [`Self::mark`]).
    fn remember(&mut self);

    /// Back to what [`Self::remember`] kept (in this layout).
    fn undo(&mut self);

    /// Writes the drive's dynamic state.
    fn encode(&self, w: &mut Writer);

    /// Reads what [`Self::encode`] wrote, for a wheel at `position_m` along the road.
    fn decode(&mut self, r: &mut Reader, position_m: f64) -> Result<(), String>;
}
