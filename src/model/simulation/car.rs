//! A running quarter car: the suspension and its road (a drive, `dispatch.rs`), the Wk
//! filter, the distance travelled and the sampled clock; how it starts, what it shows and what
//! it saves. How it steps is `step.rs`.

use super::continuous::{ContinuousInputs, Equations, CONTINUOUS_STATES};
use super::dispatch::{with_drive, Drive};
use super::drive::RoadDrive;
use super::external::{PlainExternal, PortedExternal};
use super::generated::{PlainGenerated, PortedGenerated};
use super::layout::{view_in, with_ports};
use super::observe::{observe, rebind};
use super::values::{Coupling, Inputs, Outputs, Ramp, RoadSource};
use crate::model::clock::{ClockLabels, SampledClock};
use crate::model::codec::{Reader, Writer};
use crate::model::comfort::WkFilter;
use crate::model::journal::{Journal, Occurrence};
use crate::model::outputs::View;
use crate::model::parameters::{BumpParameters, RoadParameters, SuspensionParameters};
use crate::model::statistics::{Events, SamplingPlan, Statistics};
use crate::model::suspension::BODY_VELOCITY;
use crate::model::track::TrackProfile;
use std::sync::Arc;

/// What the quarter car's saved clock calls its values.
const CLOCK_LABELS: ClockLabels = ClockLabels {
    time: "the time",
    compensation: "the time compensation",
    sample: "sample",
};

/// The road a quarter car drives on, and how it is coupled: what a [`Simulation`] starts from.
#[derive(Debug, Clone, PartialEq)]
pub enum Track {
    /// The external road (`zg`, or the integral of `road.velocity` from `zg0`), its own or an
    /// external body as `coupling` says, the wheel at `offset_m` along the road.
    External {
        /// `zg` at the start, m.
        zg0_m: f64,
        /// `road.offset`, m.
        offset_m: f64,
        /// Which inputs drive it.
        coupling: Coupling,
    },
    /// The generated road with its bump, under an external body when `external_body`.
    Generated {
        /// The road's parameters (its offset among them).
        road: RoadParameters,
        /// The bump.
        bump: BumpParameters,
        /// `body.source = 2`.
        external_body: bool,
    },
    /// A measured road: one track of an OpenCRG file, the wheel at `offset_m` along it
    /// (its `u`), under an external body when `external_body`.
    Measured {
        /// The track's heights.
        profile: Arc<TrackProfile>,
        /// `road.offset`: the track's `u` at the start, m.
        offset_m: f64,
        /// `body.source = 2`.
        external_body: bool,
    },
}

/// A quarter car in motion: the Wk filter, where the wheel is along the road, the clock with
/// the statistics, and the drive (the suspension with its road).
#[derive(Debug, Clone)]
pub struct Simulation {
    pub(super) wk: WkFilter,
    pub(super) offset_m: f64,
    pub(super) distance_m: f64,
    pub(super) clock: SampledClock,
    pub(super) drive: Drive,
    /// The measured road the external drive's `zg` follows (`roadSource` 4), if any: shared,
    /// never changed, by every copy of the simulation.
    pub(super) measured: Option<Arc<TrackProfile>>,
    /// While a measured road's step is taken piece by piece, the step's length: its pieces
    /// read that step's tables (`step.rs`) instead of an exponential of each one-off length.
    pub(super) table_step_s: Option<f64>,
    /// The events and warnings of the current step, for the log (not saved: each step's are
    /// taken after it).
    pub(super) journal: Journal,
}
impl Simulation {
    /// A quarter car on `track`, in static equilibrium on the road under it, at `start_s`.
    pub fn new(
        suspension: SuspensionParameters,
        track: Track,
        start_s: f64,
        sampling: SamplingPlan,
    ) -> Self {
        let mut measured = None;
        let (drive, offset_m) = match track {
            Track::Measured {
                profile,
                offset_m,
                external_body,
            } => {
                let zg0_m = profile.height_m(offset_m);
                measured = Some(profile);
                let coupling = Coupling {
                    road_velocity_input: false,
                    external_body,
                };
                let drive = if external_body {
                    Drive::ExternalPorted(Box::new(PortedExternal::new(
                        suspension, zg0_m, coupling,
                    )))
                } else {
                    Drive::External(PlainExternal::new(suspension, zg0_m))
                };
                (drive, offset_m)
            }
            Track::External {
                zg0_m,
                offset_m,
                coupling,
            } if coupling == Coupling::default() => (
                Drive::External(PlainExternal::new(suspension, zg0_m)),
                offset_m,
            ),
            Track::External {
                zg0_m,
                offset_m,
                coupling,
            } => (
                Drive::ExternalPorted(Box::new(PortedExternal::new(suspension, zg0_m, coupling))),
                offset_m,
            ),
            Track::Generated {
                road,
                bump,
                external_body: false,
            } => (
                Drive::Generated(Box::new(PlainGenerated::new(suspension, road, bump))),
                road.offset_m,
            ),
            Track::Generated {
                road,
                bump,
                external_body: true,
            } => (
                Drive::GeneratedPorted(Box::new(PortedGenerated::new(
                    suspension, road, bump, true,
                ))),
                road.offset_m,
            ),
        };
        let mut simulation = Self {
            wk: WkFilter::iso_2631(),
            offset_m,
            distance_m: 0.0,
            clock: SampledClock::new(sampling, start_s),
            drive,
            measured,
            table_step_s: None,
            journal: Journal::default(),
        };
        if simulation.clock.sample_due_now() {
            simulation.take_sample(&mut Events::default());
        }
        simulation
    }

    /// [`Self::new`] on the external road `zg`, own body, starting on `zg0_m`.
    pub fn external(
        suspension: SuspensionParameters,
        offset_m: f64,
        zg0_m: f64,
        start_s: f64,
        sampling: SamplingPlan,
    ) -> Self {
        let track = Track::External {
            zg0_m,
            offset_m,
            coupling: Coupling::default(),
        };
        Self::new(suspension, track, start_s, sampling)
    }

    /// [`Self::new`] on the generated road, own body.
    pub fn generated(
        suspension: SuspensionParameters,
        road: RoadParameters,
        bump: BumpParameters,
        start_s: f64,
        sampling: SamplingPlan,
    ) -> Self {
        let track = Track::Generated {
            road,
            bump,
            external_body: false,
        };
        Self::new(suspension, track, start_s, sampling)
    }

    /// Whether a speed changed since the last step may be stepped without the matrix
    /// exponential of that speed (the default; both are exact, see `plant.rs`). Off, every new
    /// speed takes its exponential: for tests and benchmarks.
    pub fn set_live_speed(&mut self, enabled: bool) {
        self.drive.set_live_speed(enabled);
    }

    /// Which road drives the tire.
    pub fn road_source(&self) -> RoadSource {
        if self.measured.is_some() {
            RoadSource::Measured
        } else {
            self.drive.source()
        }
    }

    /// `inputs` with the measured road's `zg` from the wheel's place on, ahead of it (its
    /// height and rate at `speed_m_per_s`), on a measured road; `inputs` elsewhere.
    fn with_measured_road(&self, inputs: &Inputs, speed_m_per_s: f64) -> Inputs {
        match &self.measured {
            Some(track) => {
                let piece = track.piece_from(self.offset_m + self.distance_m);
                Inputs {
                    zg_m: Ramp {
                        value: piece.start_height_m,
                        rate: piece.slope * speed_m_per_s,
                        ..Ramp::default()
                    },
                    ..*inputs
                }
            }
            None => *inputs,
        }
    }

    /// The suspension parameters in use.
    pub fn suspension(&self) -> &SuspensionParameters {
        with_drive!(&self.drive, d => d.suspension())
    }

    /// The simulation time, s.
    pub fn time_s(&self) -> f64 {
        self.clock.time_s()
    }

    /// The running statistics.
    pub fn statistics(&self) -> &Statistics {
        &self.clock.statistics
    }

    /// Changes the (validated) suspension parameters between steps; the state is kept.
    /// The modes (the damper's stroke, the tire's contact, the stops) are the run's: they are kept.
    pub fn set_suspension(&mut self, suspension: SuspensionParameters) {
        self.clock.statistics.plan.static_load_n = suspension.static_tire_load_n();
        let suspension = suspension.in_modes(self.suspension().modes);
        with_drive!(&mut self.drive, d => d.set_suspension(suspension));
    }

    /// Records the events and warnings of the steps from now on for
    /// [`Self::take_occurrences`] (`true`), or not (the default).
    #[inline]
    pub fn listen(&mut self, on: bool) {
        self.journal.listen(on);
    }

    /// Whether events or warnings were recorded since the last [`Self::take_occurrences`].
    #[inline]
    pub fn has_occurrences(&self) -> bool {
        !self.journal.is_empty()
    }

    /// The events and warnings recorded since the last call, in time order.
    pub fn take_occurrences(&mut self) -> Vec<Occurrence> {
        self.journal.take()
    }

    /// The linear outputs of the current state (the road as in the state).
    pub(super) fn observe_state(&self) -> Outputs {
        with_drive!(&self.drive, d => {
            let y = d.state();
            let view = view_in(d.suspension(), &self.wk, y, d.wk_first(), d.road_of(y), 0.0);
            observe(&with_ports(view, y, d.ports().as_ref()))
        })
    }

    /// Overwrites the suspension state `[z2', z2, z1', z1]` (to start from a displacement).
    pub fn set_suspension_state(&mut self, x: [f64; 4]) {
        with_drive!(&mut self.drive, d => d.state_mut()[..4].copy_from_slice(&x));
    }

    /// The ISO 2631-1 Wk-weighted body acceleration now, m/s².
    pub fn weighted_acceleration(&self) -> f64 {
        self.observe_state().weighted_acceleration
    }

    /// The state outputs now, for [`super::outputs`], with the inputs as currently set: the
    /// external road's `zg`, the actuator force and an external body's top velocity feed
    /// through directly.
    #[inline]
    pub fn view(&self, inputs: &Inputs) -> View<'_> {
        let position = self.offset_m + self.distance_m;
        with_drive!(&self.drive, d => {
            let y = d.state();
            let road = match &self.measured {
                Some(track) => track.height_m(position),
                None => d.road_now(inputs),
            };
            let mut view = view_in(d.suspension(), &self.wk, y, d.wk_first(), road, position);
            let external_body = d.ports().is_some_and(|ports| ports.external_body);
            view.actuator_n = inputs.actuator_force_n.value;
            view.body_outputs = !external_body;
            if external_body {
                view.x[BODY_VELOCITY] = inputs.top_velocity_m_per_s.value;
            }
            view
        })
    }

    /// The Model Exchange form of the current state (the contract's `state.*`, see
    /// [`continuous`]) and its time derivatives, with the inputs as set: what a
    /// Co-Simulation instance reports of those variables.
    pub fn continuous_values(
        &self,
        inputs: &ContinuousInputs,
    ) -> ([f64; CONTINUOUS_STATES], [f64; CONTINUOUS_STATES]) {
        let held = Inputs {
            zg_m: Ramp::held(inputs.zg_m),
            road_velocity_m_per_s: Ramp::held(inputs.road_velocity_m_per_s),
            top_velocity_m_per_s: Ramp::held(inputs.top_velocity_m_per_s),
            actuator_force_n: Ramp::held(inputs.actuator_force_n),
        };
        let view = self.view(&held);
        let source = self.road_source();
        let external_body = !view.body_outputs;
        let mut x = [0.0; CONTINUOUS_STATES];
        x[..4].copy_from_slice(&view.x);
        if external_body {
            // Model Exchange holds this state unused: the top mount moves with its input.
            x[BODY_VELOCITY] = 0.0;
        }
        let noise = with_drive!(&self.drive, d => d.road_noise());
        if let Some((zn, _)) = noise {
            x[super::continuous::ROAD_NOISE] = zn;
        }
        if source == RoadSource::RoadVelocity {
            x[super::continuous::ROAD_DISPLACEMENT] = view.road_m;
        }
        x[super::continuous::ROAD_POSITION] = view.road_position_m;
        x[super::continuous::WK_FIRST..].copy_from_slice(&view.w);
        let space = self.suspension().state_space();
        let equations = Equations {
            suspension: self.suspension(),
            space: &space,
            wk: &self.wk,
            source,
            external_body,
        };
        let noise_rate = noise.map_or(0.0, |(_, per_speed)| inputs.speed_m_per_s * per_speed);
        let mut rates = [0.0; CONTINUOUS_STATES];
        equations.rates(&x, view.road_m, noise_rate, inputs, &mut rates);
        (x, rates)
    }

    /// The outputs now with `zg_input_m` the current `zg` and every other input 0.
    pub fn outputs(&self, zg_input_m: f64) -> Outputs {
        Outputs {
            road_position: self.offset_m + self.distance_m,
            ..observe(&self.view(&Inputs::held(zg_input_m)))
        }
    }

    /// Views of the exact first and second time derivatives of the state now, for the interval
    /// ahead (right-sided): at `speed_m_per_s`, with the external road following `input` and
    /// the generated road in its current cell. The state outputs evaluated on them are their
    /// derivatives.
    pub fn derivative_views(&self, speed_m_per_s: f64, input: &Inputs) -> (View<'_>, View<'_>) {
        let wk = &self.wk;
        let measured_input = self.with_measured_road(input, speed_m_per_s);
        let input = &measured_input;
        let (first, second) = if needs_ports(input) && !self.drive.is_ported() {
            // An actuator force given since the last step: the derivatives see it, from the
            // same state in the ported layout (the views keep only numbers of it).
            let ported = self.drive.ported();
            let (first, second) =
                with_drive!(&ported, d => d.derivative_views(wk, speed_m_per_s, input));
            (
                rebind(first, self.suspension(), wk),
                rebind(second, self.suspension(), wk),
            )
        } else {
            with_drive!(&self.drive, d => d.derivative_views(wk, speed_m_per_s, input))
        };
        (
            View {
                road_position_m: speed_m_per_s,
                ..first
            },
            second,
        )
    }

    /// Writes the whole dynamic state (the parameters are the caller's to save).
    pub fn encode(&self, w: &mut Writer) {
        w.f64(self.distance_m);
        self.clock.encode(w);
        w.u8(self.road_source().code());
        w.u8(u8::from(self.drive.is_ported()));
        for code in self.suspension().modes.codes() {
            w.u8(code);
        }
        if let Some(track) = &self.measured {
            w.u64(track.fingerprint());
        }
        with_drive!(&self.drive, d => d.encode(w));
    }

    /// Reads what [`Self::encode`] wrote into a simulation built from the same parameters
    /// (`self` supplies them and is overwritten only if every field reads back).
    pub fn decode(&mut self, r: &mut Reader) -> Result<(), String> {
        let distance = r.finite("the distance travelled")?;
        let clock = SampledClock::decode(self.clock.statistics.plan, r, &CLOCK_LABELS)?;
        let tag = r.u8("the road source")?;
        let source = self.road_source();
        if tag != source.code() {
            return Err(format!(
                "the state is for road source {tag}, this instance's is {}",
                source.code()
            ));
        }
        // Read into a copy: `self` changes only if every field reads back.
        let mut drive = match (r.bool("the layout flag")?, self.drive.is_ported()) {
            (true, _) => self.drive.ported(),
            (false, false) => self.drive.clone(),
            (false, true) => {
                return Err(
                    "the state has no ports, but this instance's coupling needs them (corrupt)"
                        .into(),
                )
            }
        };
        let modes = super::layout::read_modes(r, self.suspension(), drive.is_ported())?;
        if let Some(track) = &self.measured {
            let saved = r.u64("the measured road's fingerprint")?;
            if saved != track.fingerprint() {
                return Err(format!(
                    "the state was saved on another measured road (fingerprint {saved:016x}; road.file now reads as {:016x})",
                    track.fingerprint()
                ));
            }
        }
        let suspension = self.suspension().in_modes(modes);
        with_drive!(&mut drive, d => d.set_suspension(suspension));
        let position_m = self.offset_m + distance;
        with_drive!(&mut drive, d => d.decode(r, position_m))?;
        self.distance_m = distance;
        self.clock = clock;
        self.drive = drive;
        Ok(())
    }
}

/// Whether the inputs need the ports' chains: an actuator force (an external body or the road
/// velocity is known from the start, and their drives are ported from it).
#[inline]
pub(super) fn needs_ports(inputs: &Inputs) -> bool {
    inputs.actuator_force_n != Ramp::default()
}
