//! A running quarter car: the suspension stepped exactly together with its road. This file
//! schedules a step (its samples, its pieces, the clock) and keeps the statistics; each road
//! source is a drive behind one interface (`drive::RoadDrive`): the external input `zg`
//! (`external.rs`) and the generated ISO 8608 road with the bump (`generated.rs`).

mod drive;
mod external;
mod generated;
mod generated_start;
mod live_speed;
mod plant;
mod values;

use super::codec::{Reader, Writer};
use super::comfort::WkFilter;
use super::outputs::{self, View};
use super::parameters::{BumpParameters, RoadParameters, SuspensionParameters};
use super::statistics::{Events, Sample, SamplingPlan, Statistics};
use super::suspension::BODY_VELOCITY;
use drive::{view_in, with_drive, with_ports, Drive, RoadDrive};
use external::{PlainExternal, PortedExternal};
use generated::{PlainGenerated, PortedGenerated};
pub use values::{Coupling, Inputs, Outputs, Ramp};

/// Where the road displacement under the tire comes from (`roadSource`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RoadSource {
    /// 1: the input `zg`.
    External,
    /// 2: the internal generator.
    Generated,
}

impl RoadSource {
    /// The source's `roadSource` value, also its tag in a saved state.
    pub fn code(self) -> u8 {
        match self {
            RoadSource::External => 1,
            RoadSource::Generated => 2,
        }
    }
}

/// The most (noise jump, sample) pairs one piece of a step superposes; see
/// `Simulation::sub_steps`.
const MAX_JUMP_SAMPLE_PAIRS: f64 = 1024.0;

/// A quarter car in motion.
#[derive(Debug, Clone)]
pub struct Simulation {
    suspension: SuspensionParameters,
    wk: WkFilter,
    offset_m: f64,
    distance_m: f64,
    time_s: f64,
    /// Kahan compensation of `time_s`: a sum of millions of steps stays on the sample grid.
    time_compensation_s: f64,
    statistics: Statistics,
    drive: Drive,
}

impl Simulation {
    /// A quarter car on the external road, in static equilibrium on `zg0`, at `start_s`.
    pub fn external(
        suspension: SuspensionParameters,
        offset_m: f64,
        zg0_m: f64,
        start_s: f64,
        sampling: SamplingPlan,
    ) -> Self {
        Self::external_coupled(
            suspension,
            offset_m,
            zg0_m,
            start_s,
            sampling,
            Coupling::default(),
        )
    }

    /// A quarter car on the external road (`zg` or the integral of `road.velocity`, from
    /// `zg0`), with its own or an external body as `coupling` says, in static equilibrium on
    /// `zg0`, at `start_s`.
    pub fn external_coupled(
        suspension: SuspensionParameters,
        offset_m: f64,
        zg0_m: f64,
        start_s: f64,
        sampling: SamplingPlan,
        coupling: Coupling,
    ) -> Self {
        let drive = if coupling == Coupling::default() {
            Drive::External(PlainExternal::new(zg0_m))
        } else {
            Drive::ExternalPorted(Box::new(PortedExternal::new(zg0_m, coupling)))
        };
        Self::start(suspension, offset_m, start_s, sampling, drive)
    }

    /// A quarter car on the generated road, in static equilibrium on the road under it, at
    /// `start_s`.
    pub fn generated(
        suspension: SuspensionParameters,
        road: RoadParameters,
        bump: BumpParameters,
        start_s: f64,
        sampling: SamplingPlan,
    ) -> Self {
        Self::generated_coupled(suspension, road, bump, start_s, sampling, false)
    }

    /// [`Self::generated`], under an external body when `external_body`.
    pub fn generated_coupled(
        suspension: SuspensionParameters,
        road: RoadParameters,
        bump: BumpParameters,
        start_s: f64,
        sampling: SamplingPlan,
        external_body: bool,
    ) -> Self {
        let drive = if external_body {
            Drive::GeneratedPorted(Box::new(PortedGenerated::new(road, bump, true)))
        } else {
            Drive::Generated(Box::new(PlainGenerated::new(road, bump)))
        };
        Self::start(suspension, road.offset_m, start_s, sampling, drive)
    }

    fn start(
        suspension: SuspensionParameters,
        offset_m: f64,
        start_s: f64,
        sampling: SamplingPlan,
        drive: Drive,
    ) -> Self {
        let mut simulation = Self {
            suspension,
            wk: WkFilter::iso_2631(),
            offset_m,
            distance_m: 0.0,
            time_s: start_s,
            time_compensation_s: 0.0,
            statistics: Statistics::new(sampling),
            drive,
        };
        simulation.statistics.skip_before(start_s);
        if simulation.statistics.next_time_s() <= start_s + simulation.statistics.tolerance_s() {
            simulation.take_sample(&mut Events::default());
        }
        simulation
    }

    /// Whether a speed changed since the last step may be stepped without the matrix
    /// exponential of that speed (the default; both are exact, see `plant.rs`). Off, every new
    /// speed takes its exponential: for tests and benchmarks.
    pub fn set_live_speed(&mut self, enabled: bool) {
        match &mut self.drive {
            Drive::Generated(d) => d.live_speed = enabled,
            Drive::GeneratedPorted(d) => d.live_speed = enabled,
            Drive::External(_) | Drive::ExternalPorted(_) => {}
        }
    }

    /// Which road drives the tire.
    pub fn road_source(&self) -> RoadSource {
        self.drive.source()
    }

    /// The suspension parameters in use.
    pub fn suspension(&self) -> &SuspensionParameters {
        &self.suspension
    }

    /// The simulation time, s.
    pub fn time_s(&self) -> f64 {
        self.time_s
    }

    /// The running statistics.
    pub fn statistics(&self) -> &Statistics {
        &self.statistics
    }

    /// Changes the (validated) suspension parameters between steps; the state is kept.
    pub fn set_suspension(&mut self, suspension: SuspensionParameters) {
        if suspension == self.suspension {
            return;
        }
        self.suspension = suspension;
        self.statistics.plan.static_load_n = suspension.static_tire_load_n();
        with_drive!(&mut self.drive, d => d.forget_tables());
    }

    /// Advances by `step_s` with the speed held; for the external road `zg` follows `input`. Samples
    /// on the statistics grid inside the step are taken at their times; returns first lift-off
    /// or limit hits.
    pub fn step(&mut self, step_s: f64, speed_m_per_s: f64, input: Inputs) -> Events {
        if needs_ports(&input) && !self.drive.is_ported() {
            self.drive = self.drive.ported();
        }
        let pieces = self.sub_steps(step_s, speed_m_per_s);
        if pieces <= 1 {
            return self.step_whole(step_s, speed_m_per_s, input);
        }
        // Equal pieces share one cached transition; each starts where the ramped inputs are.
        let piece_s = step_s / pieces as f64;
        let mut events = Events::default();
        for k in 0..pieces {
            let piece = self.step_whole(piece_s, speed_m_per_s, input.at(k as f64 * piece_s));
            events.first_lift_off_s = events.first_lift_off_s.or(piece.first_lift_off_s);
            events.first_limit_hit_s = events.first_limit_hit_s.or(piece.first_limit_hit_s);
        }
        events
    }

    /// How many equal pieces a step is taken in. Each sample inside a step on the generated
    /// road adds the response to every noise jump before it, so one step's work grows with
    /// (cells crossed) x (samples inside): a 60 s step at 20 m/s would cost 12,000 x 12,000
    /// responses. Past [`MAX_JUMP_SAMPLE_PAIRS`] the step is taken in one piece per sample
    /// interval: a step that starts and ends on the sampling grid then reads every sample at
    /// the end of a piece, as a run in steps of `stats.interval` does.
    fn sub_steps(&self, step_s: f64, speed_m_per_s: f64) -> u64 {
        // Most steps on a fine grid hold no sample: decided before any division.
        let ahead_s = self.time_s + step_s - self.statistics.next_time_s();
        if ahead_s <= 0.0 {
            return 1;
        }
        let cells = with_drive!(&self.drive, d => d.cells_in(step_s, speed_m_per_s));
        if cells == 0.0 {
            return 1;
        }
        let interval_s = self.statistics.plan.interval_s;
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
        let start_s = self.time_s;
        let corrected_step = step_s - self.time_compensation_s;
        let end_s = start_s + corrected_step;
        let compensation = (end_s - start_s) - corrected_step;
        let tolerance = self.sample_tolerance_s(end_s);
        let sample_s = self.statistics.next_time_s();
        if end_s - sample_s <= tolerance {
            // No sample inside the step. One due within rounding of its end is taken at the
            // end: the whole step is integrated, no sliver of time is skipped or added.
            self.advance(step_s, speed_m_per_s);
            if sample_s <= end_s + tolerance {
                self.time_s = end_s;
                self.take_sample(&mut events);
            }
        } else if !self.step_sampling_within(
            step_s,
            speed_m_per_s,
            start_s,
            end_s,
            tolerance,
            &mut events,
        ) {
            self.step_in_pieces(
                step_s,
                speed_m_per_s,
                start_s,
                end_s,
                tolerance,
                &mut events,
            );
        }
        self.time_s = end_s;
        self.time_compensation_s = compensation;
        self.distance_m += speed_m_per_s * step_s;
        events
    }

    /// A step with samples inside, in one propagation: each sample reads `e^{M σ} y(0)`
    /// (plus the responses to the noise jumps before it) from a table of the drive. False,
    /// with nothing done, where the step needs pieces (a bump edge inside it).
    #[inline(never)]
    fn step_sampling_within(
        &mut self,
        step_s: f64,
        speed_m_per_s: f64,
        start_s: f64,
        end_s: f64,
        tolerance: f64,
        events: &mut Events,
    ) -> bool {
        let (suspension, wk) = (&self.suspension, &self.wk);
        let prepared = with_drive!(&mut self.drive, d => {
            d.prepare_samples_within(suspension, wk, step_s, speed_m_per_s)
        });
        if !prepared {
            return false;
        }
        self.advance(step_s, speed_m_per_s);
        let Self {
            suspension,
            wk,
            statistics,
            drive,
            ..
        } = self;
        with_drive!(&*drive, d => {
            take_samples_within(statistics, events, start_s, end_s, tolerance, |sigma| {
                observe(&d.view_within(suspension, wk, sigma))
            })
        });
        // A sample due at the step's end (within rounding) is read from the end state.
        self.time_s = end_s;
        if self.statistics.next_time_s() <= end_s + tolerance {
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
        start_s: f64,
        end_s: f64,
        tolerance: f64,
        events: &mut Events,
    ) {
        // Durations are taken from `step_s` itself where possible, so that the common step
        // reuses its cached transition matrix bit for bit.
        let mut elapsed_s = 0.0;
        loop {
            let sample_s = self.statistics.next_time_s();
            if sample_s > end_s + tolerance {
                self.advance(step_s - elapsed_s, speed_m_per_s);
                break;
            }
            let at_end = end_s - sample_s <= tolerance;
            let piece_s = if at_end {
                step_s - elapsed_s
            } else {
                (sample_s - start_s) - elapsed_s
            };
            self.advance(piece_s, speed_m_per_s);
            elapsed_s += piece_s;
            self.time_s = if at_end { end_s } else { sample_s };
            self.take_sample(events);
            if at_end {
                break;
            }
        }
    }

    /// Sample times closer than this to a step's end (at `end_s`) count as at its end.
    fn sample_tolerance_s(&self, end_s: f64) -> f64 {
        self.statistics
            .tolerance_s()
            .max(4.0 * f64::EPSILON * end_s.abs())
    }

    fn advance(&mut self, duration_s: f64, speed_m_per_s: f64) {
        if duration_s <= 0.0 {
            return;
        }
        let (suspension, wk) = (&self.suspension, &self.wk);
        with_drive!(&mut self.drive, d => d.advance(suspension, wk, duration_s, speed_m_per_s));
    }

    fn take_sample(&mut self, events: &mut Events) {
        let o = self.observe_state();
        self.statistics.take(sample_of(&o), events);
    }

    /// The linear outputs of the current state (the road as in the state).
    fn observe_state(&self) -> Outputs {
        with_drive!(&self.drive, d => {
            let y = d.state();
            let view = view_in(&self.suspension, &self.wk, y, d.wk_first(), d.road_of(y), 0.0);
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
            let mut view = view_in(&self.suspension, &self.wk, y, d.wk_first(), road, position);
            let external_body = d.ports().is_some_and(|ports| ports.external_body);
            view.actuator_n = inputs.actuator_force_n.value;
            view.body_outputs = !external_body;
            if external_body {
                view.x[BODY_VELOCITY] = inputs.top_velocity_m_per_s.value;
            }
            view
        })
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
        let (p, wk) = (&self.suspension, &self.wk);
        let (first, second) = if needs_ports(input) && !self.drive.is_ported() {
            // An actuator force given since the last step: the derivatives see it.
            let ported = self.drive.ported();
            with_drive!(&ported, d => d.derivative_views(p, wk, speed_m_per_s, input))
        } else {
            with_drive!(&self.drive, d => d.derivative_views(p, wk, speed_m_per_s, input))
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
        w.f64s(&[self.distance_m, self.time_s, self.time_compensation_s]);
        self.statistics.encode(w);
        w.u8(self.road_source().code());
        w.u8(u8::from(self.drive.is_ported()));
        with_drive!(&self.drive, d => d.encode(w));
    }

    /// Reads what [`Self::encode`] wrote into a simulation built from the same parameters
    /// (`self` supplies them and is overwritten only if every field reads back).
    pub fn decode(&mut self, r: &mut Reader) -> Result<(), String> {
        let distance = r.finite("the distance travelled")?;
        let time = r.finite("the time")?;
        let compensation = r.finite("the time compensation")?;
        let statistics = Statistics::decode(self.statistics.plan, r)?;
        // The next sample is the first one not yet taken: not before now, and (once sampling
        // has begun) at most one interval ahead. Otherwise the next step would take samples
        // that were never due, or billions of them.
        let next_s = statistics.next_time_s();
        let slack = self.sample_tolerance_s(time) + 1e-9 * statistics.plan.interval_s;
        let behind = next_s < time - slack;
        let ahead =
            statistics.next_index() > 0 && next_s - statistics.plan.interval_s > time + slack;
        if behind || ahead || compensation.abs() > 1e-6 * (time.abs() + 1.0) {
            return Err(format!(
                "the state's time {time} s (compensation {compensation} s) does not fit its next sample at {next_s} s (corrupt)"
            ));
        }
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
        let position_m = self.offset_m + distance;
        with_drive!(&mut drive, d => d.decode(r, position_m))?;
        self.distance_m = distance;
        self.time_s = time;
        self.time_compensation_s = compensation;
        self.statistics = statistics;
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

/// The linear outputs of a view, each by its function in [`super::outputs`].
#[inline]
fn observe(view: &View) -> Outputs {
    Outputs {
        body_acceleration: outputs::body_acceleration(view),
        suspension_deflection: outputs::suspension_deflection(view),
        tire_dynamic_load: outputs::tire_dynamic_load(view),
        road_displacement: outputs::road_displacement(view),
        z1: outputs::z1(view),
        z2: outputs::z2(view),
        v1: outputs::v1(view),
        v2: outputs::v2(view),
        weighted_acceleration: outputs::comfort_weighted_acceleration(view),
        road_position: 0.0,
    }
}

/// What the statistics take of the outputs.
fn sample_of(o: &Outputs) -> Sample {
    Sample {
        body_acceleration: o.body_acceleration,
        suspension_deflection: o.suspension_deflection,
        tire_dynamic_load: o.tire_dynamic_load,
        weighted_acceleration: o.weighted_acceleration,
    }
}

/// Takes the samples due strictly inside the step from `start_s` to `end_s` (one due within
/// `tolerance` of the end is left for the end), with `outputs_at(σ)` the outputs `σ` into it.
fn take_samples_within(
    statistics: &mut Statistics,
    events: &mut Events,
    start_s: f64,
    end_s: f64,
    tolerance: f64,
    outputs_at: impl Fn(f64) -> Outputs,
) {
    loop {
        let sample_s = statistics.next_time_s();
        if end_s - sample_s <= tolerance {
            return;
        }
        statistics.take(sample_of(&outputs_at(sample_s - start_s)), events);
    }
}
