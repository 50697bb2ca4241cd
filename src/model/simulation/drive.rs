//! The interface every road drive implements: how the road under the tire enters the
//! augmented state, how that state is advanced, sampled inside a step, differentiated and
//! saved. [`Drive`] holds one of them; [`with_drive!`] is the one place that dispatches.

use super::super::codec::{Reader, Writer};
use super::super::comfort::WkFilter;
use super::super::outputs::View;
use super::super::parameters::SuspensionParameters;
use super::super::suspension::{Ports, BODY_VELOCITY};
use super::external::{PlainExternal, PortedExternal};
use super::generated::{PlainGenerated, PortedGenerated};
use super::{Inputs, RoadSource};
use std::sync::Arc;

/// A road drive: the suspension coupled with one source of the road displacement `zg`, as one
/// augmented linear system `y' = M y` whose first four states are the suspension's.
pub(super) trait RoadDrive {
    /// The augmented state.
    fn state(&self) -> &[f64];

    /// The augmented state, to overwrite.
    fn state_mut(&mut self) -> &mut [f64];

    /// Where the Wk filter's states begin in the augmented state.
    fn wk_first(&self) -> usize;

    /// The road displacement `zg` of an augmented state (or of its time derivative).
    fn road_of(&self, y: &[f64]) -> f64;

    /// Where the actuator and the top mount sit in the state (`None`: a layout without them).
    fn ports(&self) -> Option<Ports>;

    /// The road displacement reported now: the external road's current input `zg`, or the
    /// road in the state.
    fn road_now(&self, inputs: &Inputs) -> f64 {
        let _ = inputs;
        self.road_of(self.state())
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
    fn advance(
        &mut self,
        suspension: &SuspensionParameters,
        wk: &WkFilter,
        duration_s: f64,
        speed_m_per_s: f64,
    );

    /// Forgets every table derived from the suspension parameters (they changed).
    fn forget_tables(&mut self);

    /// Before a step of `step_s` with samples inside it: keeps the start state and the table
    /// that carries it to times inside the step. False, with nothing done, where the step must
    /// instead be split at its samples.
    fn prepare_samples_within(
        &mut self,
        suspension: &SuspensionParameters,
        wk: &WkFilter,
        step_s: f64,
        speed_m_per_s: f64,
    ) -> bool;

    /// After [`Self::advance`] of a prepared step: the state `sigma_s` into it.
    fn view_within<'a>(
        &self,
        suspension: &'a SuspensionParameters,
        wk: &'a WkFilter,
        sigma_s: f64,
    ) -> View<'a>;

    /// Views of the exact first and second time derivatives of the state now, for the
    /// interval ahead (`road_position_m` is left 0 for the caller).
    fn derivative_views<'a>(
        &self,
        suspension: &'a SuspensionParameters,
        wk: &'a WkFilter,
        speed_m_per_s: f64,
        inputs: &Inputs,
    ) -> (View<'a>, View<'a>);

    /// Writes the drive's dynamic state.
    fn encode(&self, w: &mut Writer);

    /// Reads what [`Self::encode`] wrote, for a wheel at `position_m` along the road.
    fn decode(&mut self, r: &mut Reader, position_m: f64) -> Result<(), String>;
}

/// One drive of each kind and layout. The plain external drive stays inline (its step is the
/// fastest path and there is one drive per instance); the others are boxed.
#[derive(Debug, Clone)]
#[allow(clippy::large_enum_variant)]
pub(super) enum Drive {
    /// `roadSource` 1, no ports.
    External(PlainExternal),
    /// `roadSource` 1 or 3, with the ports.
    ExternalPorted(Box<PortedExternal>),
    /// `roadSource` 2, no ports.
    Generated(Box<PlainGenerated>),
    /// `roadSource` 2, with the ports.
    GeneratedPorted(Box<PortedGenerated>),
}

/// Runs `$body` with `$d` bound to the drive inside `$drive` (a `Drive`, `&Drive` or
/// `&mut Drive`): the one dispatch over the kinds of drive, resolved statically.
macro_rules! with_drive {
    ($drive:expr, $d:ident => $body:expr) => {
        match $drive {
            Drive::External($d) => $body,
            Drive::ExternalPorted($d) => $body,
            Drive::Generated($d) => $body,
            Drive::GeneratedPorted($d) => $body,
        }
    };
}
pub(super) use with_drive;

impl Drive {
    /// Which source the drive is.
    pub(super) fn source(&self) -> RoadSource {
        match self {
            Drive::External(_) | Drive::ExternalPorted(_) => RoadSource::External,
            Drive::Generated(_) | Drive::GeneratedPorted(_) => RoadSource::Generated,
        }
    }

    /// Whether the drive has the ports' chains.
    pub(super) fn is_ported(&self) -> bool {
        matches!(self, Drive::ExternalPorted(_) | Drive::GeneratedPorted(_))
    }

    /// The same drive in the ported layout (itself if it is).
    pub(super) fn ported(&self) -> Drive {
        match self {
            Drive::External(d) => Drive::ExternalPorted(Box::new(d.ported())),
            Drive::Generated(d) => Drive::GeneratedPorted(Box::new(d.ported())),
            ported => ported.clone(),
        }
    }
}

/// The view of an augmented state `y` (or of its time derivative) on the road displacement
/// `zg`, with the comfort filter's states from `wk_first`.
#[inline]
pub(super) fn view_in<'a>(
    suspension: &'a SuspensionParameters,
    wk: &'a WkFilter,
    y: &[f64],
    wk_first: usize,
    zg: f64,
    road_position_m: f64,
) -> View<'a> {
    View {
        suspension,
        wk,
        x: std::array::from_fn(|i| y[i]),
        w: std::array::from_fn(|i: usize| y[wk_first + i]),
        road_m: zg,
        road_position_m,
        actuator_n: 0.0,
        body_outputs: true,
    }
}

/// Puts the actuator force's chain and, with an external body, the top mount's velocity and
/// its derivatives into an augmented state laid out with `ports`.
pub(super) fn set_ports(y: &mut [f64], ports: &Ports, inputs: &Inputs) {
    let u = &inputs.actuator_force_n;
    y[ports.actuator] = u.value;
    y[ports.actuator + 1] = u.rate;
    y[ports.actuator + 2] = u.acceleration;
    if ports.external_body {
        let v = &inputs.top_velocity_m_per_s;
        y[BODY_VELOCITY] = v.value;
        y[ports.top_acceleration] = v.rate;
        y[ports.top_acceleration + 1] = v.acceleration;
    }
}

/// `view` of the augmented state `y` (or its derivative) with the actuator force of `y`.
pub(super) fn with_ports<'a>(mut view: View<'a>, y: &[f64], ports: Option<&Ports>) -> View<'a> {
    if let Some(ports) = ports {
        view.actuator_n = y[ports.actuator];
        view.body_outputs = !ports.external_body;
    }
    view
}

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

/// Whether a table built for `held` serves `key`: the same speed and a step length equal to
/// within 1e-9 of it. Masters that keep their time in integer nanoseconds (libcosim) pass
/// steps that differ in the last bits; the tables hold `e^{M σ}` exactly at any `σ` up to their
/// span and a hair beyond (the last knot's Taylor series), so such a step needs no new table.
fn same_step(held: (u64, u64), key: (u64, u64)) -> bool {
    let (held_s, key_s) = (f64::from_bits(held.0), f64::from_bits(key.0));
    held == key || (held.1 == key.1 && (held_s - key_s).abs() <= 1e-9 * key_s)
}

/// Runs `build` in a frame of its own, so that its workspace (matrix exponentials) does not
/// enlarge the stack frame of every step.
#[cold]
#[inline(never)]
fn out_of_line<T>(build: impl FnOnce() -> T) -> T {
    build()
}
