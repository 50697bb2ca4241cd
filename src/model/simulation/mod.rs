//! A running quarter car: the suspension stepped exactly together with its road. This file
//! schedules a step (its samples, its pieces) on the clock and keeps the distance travelled;
//! each road source is a drive behind one interface (`drive::RoadDrive`, dispatched in
//! `dispatch.rs`): the external input `zg` or `road.velocity` (`external.rs`) and the
//! generated ISO 8608 road with the bump (`generated.rs`, on the road's `cursor.rs`).

pub mod continuous;
mod corner;
mod cursor;
mod dispatch;
mod drive;
mod external;
mod generated;
mod layout;
mod live_speed;
mod observe;
mod plant;
mod switches;
mod tables;
mod values;

use super::clock::{ClockLabels, ClockStep, SampledClock};
use super::codec::{Reader, Writer};
use super::comfort::WkFilter;
use super::journal::{Journal, Occurrence};
use super::outputs::View;
use super::parameters::{BumpParameters, RoadParameters, Shown, SuspensionParameters};
use super::statistics::{Events, SamplingPlan, Statistics};
use super::suspension::BODY_VELOCITY;
use continuous::{ContinuousInputs, Equations, CONTINUOUS_STATES};
use dispatch::{with_drive, Drive};
use drive::RoadDrive;
use external::{PlainExternal, PortedExternal};
use generated::{PlainGenerated, PortedGenerated};
use layout::{view_in, with_ports};
use observe::{observe, rebind, sample_of, take_samples_within, KeptSamples};
use switches::SwitchAdvance;
pub use values::{Coupling, Inputs, Outputs, Ramp, RoadSource};

/// The most (noise jump, sample) pairs one piece of a step superposes; see
/// `Simulation::sub_steps`.
const MAX_JUMP_SAMPLE_PAIRS: f64 = 1024.0;

/// What the quarter car's saved clock calls its values.
const CLOCK_LABELS: ClockLabels = ClockLabels {
    time: "the time",
    compensation: "the time compensation",
    sample: "sample",
};

/// The road a quarter car drives on, and how it is coupled: what a [`Simulation`] starts from.
#[derive(Debug, Clone, Copy, PartialEq)]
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
}

/// A quarter car in motion: the Wk filter, where the wheel is along the road, the clock with
/// the statistics, and the drive (the suspension with its road).
#[derive(Debug, Clone)]
pub struct Simulation {
    wk: WkFilter,
    offset_m: f64,
    distance_m: f64,
    clock: SampledClock,
    drive: Drive,
    /// The events and warnings of the current step, for the log (not saved: each step's are
    /// taken after it).
    journal: Journal,
}

impl Simulation {
    /// A quarter car on `track`, in static equilibrium on the road under it, at `start_s`.
    pub fn new(
        suspension: SuspensionParameters,
        track: Track,
        start_s: f64,
        sampling: SamplingPlan,
    ) -> Self {
        let (drive, offset_m) = match track {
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
        self.drive.source()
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

    /// Advances by `step_s` with the speed held; for the external road `zg` follows `input`. Samples
    /// on the statistics grid inside the step are taken at their times; returns the results
    /// beyond what the model promises (the events it handles go to the journal).
    pub fn step(&mut self, step_s: f64, speed_m_per_s: f64, input: Inputs) -> Events {
        self.port_for(&input);
        self.step_ported(step_s, speed_m_per_s, input)
    }

    /// The drive in the ported layout if `input` needs the ports' chains.
    fn port_for(&mut self, input: &Inputs) {
        if needs_ports(input) && !self.drive.is_ported() {
            self.drive = self.drive.ported();
        }
    }

    /// [`Self::step`] after [`Self::port_for`].
    fn step_ported(&mut self, step_s: f64, speed_m_per_s: f64, input: Inputs) -> Events {
        let pieces = self.sub_steps(step_s, speed_m_per_s);
        if pieces <= 1 {
            return self.step_whole(step_s, speed_m_per_s, input);
        }
        // Equal pieces share one cached transition; each starts where the ramped inputs are.
        let piece_s = step_s / pieces as f64;
        let mut events = Events::default();
        for k in 0..pieces {
            let piece = self.step_whole(piece_s, speed_m_per_s, input.at(k as f64 * piece_s));
            events = events.or(piece);
        }
        events
    }

    /// [`Self::step`], refused (with the state kept) where it would take the state or the
    /// statistics beyond the range of floating point, or hold more samples than one step may
    /// ([`super::clock::MOST_SAMPLES_PER_STEP`]): every state a run reaches is one a saved
    /// state can hold, and no step runs for minutes. The inputs' declared ranges keep ordinary
    /// steps far inside; what is left is a step of absurd length.
    pub fn checked_step(
        &mut self,
        step_s: f64,
        speed_m_per_s: f64,
        input: Inputs,
    ) -> Result<Events, String> {
        self.clock.check_step(step_s)?;
        self.port_for(&input);
        // What the step may change, copied (the statistics only if it reaches a sample).
        let (distance_m, time_mark) = (self.distance_m, self.clock.time_mark());
        let statistics = self
            .clock
            .reaches_a_sample(step_s)
            .then_some(self.clock.statistics);
        with_drive!(&mut self.drive, d => d.remember());
        let events = self.step_ported(step_s, speed_m_per_s, input);
        // v * 0 is 0 for a finite v and NaN otherwise: one pass without branches.
        let state_finite = with_drive!(&self.drive, d => {
            d.state().iter().fold(0.0, |sum, v| sum + v * 0.0) == 0.0
        });
        let statistics_finite = statistics.is_none() || self.clock.statistics.is_finite();
        if state_finite && statistics_finite && self.distance_m.is_finite() {
            return Ok(events);
        }
        self.distance_m = distance_m;
        self.clock.rewind(time_mark);
        if let Some(statistics) = statistics {
            self.clock.statistics = statistics;
        }
        with_drive!(&mut self.drive, d => d.undo());
        // The events of a step undone did not happen.
        self.journal.take();
        Err(format!(
            "a step of {} s from t = {} s would take the quarter car's state or statistics beyond the range of floating point; the step is refused and the state kept",
            Shown(step_s),
            Shown(self.clock.time_s())
        ))
    }

    /// How many equal pieces a step is taken in. Each sample inside a step on the generated
    /// road adds the response to every noise jump before it, so one step's work grows with
    /// (cells crossed) x (samples inside): a 60 s step at 20 m/s would cost 12,000 x 12,000
    /// responses. Past [`MAX_JUMP_SAMPLE_PAIRS`] the step is taken in one piece per sample
    /// interval: a step that starts and ends on the sampling grid then reads every sample at
    /// the end of a piece, as a run in steps of `stats.interval` does.
    fn sub_steps(&self, step_s: f64, speed_m_per_s: f64) -> u64 {
        // Most steps on a fine grid hold no sample: decided before any division.
        let ahead_s = self.clock.ahead_s(step_s);
        if ahead_s <= 0.0 {
            return 1;
        }
        let cells = with_drive!(&self.drive, d => d.cells_in(step_s, speed_m_per_s));
        if cells == 0.0 {
            return 1;
        }
        let interval_s = self.clock.statistics.plan.interval_s;
        let samples = (ahead_s / interval_s + 1e-9).floor() + 1.0;
        if cells * samples <= MAX_JUMP_SAMPLE_PAIRS {
            return 1;
        }
        // The work stays linear in the step; the cap only keeps the count an integer.
        samples.min(1e12) as u64
    }

    /// [`Self::step`] in one piece.
    fn step_whole(&mut self, step_s: f64, speed_m_per_s: f64, input: Inputs) -> Events {
        with_drive!(&mut self.drive, d => d.set_input(&input));
        let mut events = Events::default();
        let step = self.clock.begin(step_s);
        let sample_s = self.clock.next_sample_s();
        if step.end_s - sample_s <= step.tolerance_s {
            // No sample inside the step. One due within rounding of its end is taken at the
            // end: the whole step is integrated, no sliver of time is skipped or added.
            self.advance(step.start_s, step_s, step_s, speed_m_per_s);
            if sample_s <= step.end_s + step.tolerance_s {
                self.clock.set_time(step.end_s);
                self.take_sample(&mut events);
            }
        } else if !self.step_sampling_within(step_s, speed_m_per_s, &step, &mut events) {
            self.step_in_pieces(step_s, speed_m_per_s, &step, &mut events);
        }
        self.clock.finish(&step);
        self.distance_m += speed_m_per_s * step_s;
        events
    }

    /// A step with samples inside, in one propagation: each sample reads `e^{M σ} y(0)`
    /// (plus the responses to the noise jumps before it) from what the drive prepared. False,
    /// with nothing done, where the step needs pieces: a bump edge inside it, or a corner with
    /// switches whose modes may change inside it (samples read inside one propagation need
    /// one linear system over the step) or that flies (its flight time is the pieces' to add).
    /// A corner's modes hold where its switching functions pass, at every sample and at the
    /// end, the test an advance with switches makes over each piece.
    #[inline(never)]
    fn step_sampling_within(
        &mut self,
        step_s: f64,
        speed_m_per_s: f64,
        step: &ClockStep,
        events: &mut Events,
    ) -> bool {
        let Self {
            wk,
            clock,
            drive,
            journal,
            ..
        } = self;
        let stepped = with_drive!(drive, d => {
            // A corner with switches: its modes at the start must be those ahead, and on the
            // ground (a flight's time is the pieces' to add).
            let start = if d.corner().forms().any() {
                let levels = d.switch_levels(speed_m_per_s);
                if d.suspension().in_flight() || !switches::all_positive(&levels) {
                    return false;
                }
                Some((levels, d.mark()))
            } else {
                None
            };
            match d.prepare_samples_within(wk, step_s, speed_m_per_s) {
                None => false,
                Some(prepared) => {
                    let sampled = d.advance_sampled(wk, step_s, speed_m_per_s, prepared);
                    // The samples the check of the modes reads, for the statistics: each
                    // sample's state is computed once.
                    let mut kept = KeptSamples::default();
                    if let Some((levels, mark)) = start {
                        let plan = clock.statistics.plan;
                        let offsets_s = (clock.statistics.next_index()..)
                            .map(|index| plan.sample_time_s(index))
                            .take_while(|sample_s| step.end_s - sample_s > step.tolerance_s)
                            .map(|sample_s| sample_s - step.start_s);
                        let keep = |sigma_s: f64, y: &[f64]| {
                            kept.keep(sigma_s, sample_of(&observe(&d.view_of_state(wk, y))));
                        };
                        if !d.modes_hold_within(&sampled, wk, speed_m_per_s, levels, offsets_s, step_s, keep) {
                            d.return_to(&mark);
                            return false;
                        }
                    }
                    let statistics = &mut clock.statistics;
                    take_samples_within(statistics, events, journal, step, |sigma| {
                        kept.take(sigma).unwrap_or_else(|| {
                            sample_of(&observe(&d.view_within(&sampled, wk, sigma)))
                        })
                    });
                    true
                }
            }
        });
        if !stepped {
            return false;
        }
        // A sample due at the step's end (within rounding) is read from the end state.
        self.clock.set_time(step.end_s);
        if self.clock.next_sample_s() <= step.end_s + step.tolerance_s {
            self.take_sample(events);
        }
        true
    }

    /// A step split at the samples inside it, each piece propagated on its own.
    #[inline(never)]
    fn step_in_pieces(
        &mut self,
        step_s: f64,
        speed_m_per_s: f64,
        step: &ClockStep,
        events: &mut Events,
    ) {
        // Durations are taken from `step_s` itself where possible, so that the common step
        // reuses its cached transition matrix bit for bit.
        let mut elapsed_s = 0.0;
        loop {
            let sample_s = self.clock.next_sample_s();
            if sample_s > step.end_s + step.tolerance_s {
                self.advance(
                    step.start_s + elapsed_s,
                    step_s - elapsed_s,
                    step_s,
                    speed_m_per_s,
                );
                break;
            }
            let at_end = step.end_s - sample_s <= step.tolerance_s;
            let piece_s = if at_end {
                step_s - elapsed_s
            } else {
                (sample_s - step.start_s) - elapsed_s
            };
            self.advance(step.start_s + elapsed_s, piece_s, step_s, speed_m_per_s);
            elapsed_s += piece_s;
            self.clock
                .set_time(if at_end { step.end_s } else { sample_s });
            self.take_sample(events);
            if at_end {
                break;
            }
        }
    }

    /// Advances the drive by `duration_s` from `start_s` (the run's time, s), a piece of a step
    /// of `step_s`, its modes switching on the way; the tire's flights go to the statistics.
    fn advance(&mut self, start_s: f64, duration_s: f64, step_s: f64, speed_m_per_s: f64) {
        if duration_s <= 0.0 {
            return;
        }
        let wk = &self.wk;
        // The common advances in one dispatch and a small frame: the linear corner's (one
        // comparison for its modes) and a switching corner's far from any switch.
        let done = with_drive!(&mut self.drive, d => {
            if !d.corner().forms().any() {
                d.advance(wk, duration_s, speed_m_per_s);
                true
            } else if d.advance_holding_modes(wk, duration_s, step_s, speed_m_per_s) {
                if d.suspension().in_flight() {
                    self.clock.statistics.record_flights(0, duration_s);
                }
                true
            } else {
                false
            }
        });
        if !done {
            self.advance_locating_changes(start_s, duration_s, step_s, speed_m_per_s);
        }
    }

    /// [`Self::advance`] where a mode may change inside (the check that the modes hold failed):
    /// the changes located, the drive ported where a mode needs the unit state and the rest
    /// advanced the same way.
    #[inline(never)]
    fn advance_locating_changes(
        &mut self,
        start_s: f64,
        duration_s: f64,
        step_s: f64,
        speed_m_per_s: f64,
    ) {
        let mut left_s = duration_s;
        while left_s > 0.0 {
            let wk = &self.wk;
            let journal = &mut self.journal;
            journal.set_origin(start_s + (duration_s - left_s));
            let switched = with_drive!(&mut self.drive, d => {
                d.advance_with_switches(wk, left_s, step_s, speed_m_per_s, journal)
            });
            self.clock
                .statistics
                .record_flights(switched.lift_offs, switched.flight_s);
            self.clock.statistics.record_stop_hits(switched.stop_hits);
            if switched.left_s > 0.0 {
                // The tire left the road or a stop engaged: the mode's constant force needs
                // the ported layout's unit state.
                self.drive = self.drive.ported();
            }
            left_s = switched.left_s;
        }
    }

    fn take_sample(&mut self, events: &mut Events) {
        let sample = sample_of(&self.observe_state());
        let time_s = self.clock.statistics.next_time_s();
        let warnings = self.clock.statistics.take(sample, events);
        self.journal.note_sample(time_s, &sample, warnings);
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
    fn observe_state(&self) -> Outputs {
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
            let road = d.road_now(inputs);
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
            x[continuous::ROAD_NOISE] = zn;
        }
        if source == RoadSource::RoadVelocity {
            x[continuous::ROAD_DISPLACEMENT] = view.road_m;
        }
        x[continuous::ROAD_POSITION] = view.road_position_m;
        x[continuous::WK_FIRST..].copy_from_slice(&view.w);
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
        let modes = layout::read_modes(r, self.suspension(), drive.is_ported())?;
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
fn needs_ports(inputs: &Inputs) -> bool {
    inputs.actuator_force_n != Ramp::default()
}
