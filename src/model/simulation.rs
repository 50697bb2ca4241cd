//! A running quarter car: the suspension stepped exactly together with its road, either the
//! external input `zg` (held, or ramped when its rate is given) or the generated ISO 8608 road
//! with the bump.

use super::codec::{Reader, Writer};
use super::comfort::{WkFilter, WK_STATES};
use super::exact::{JumpResponse, TransitionCache, TransitionTable};
use super::outputs::{self, View};
use super::parameters::{BumpParameters, RoadParameters, SuspensionParameters};
use super::road::{RoadProfile, RoadWalker};
use super::statistics::{Events, Sample, SamplingPlan, Statistics};
use super::suspension::{BODY_DISPLACEMENT, STATES, WHEEL_DISPLACEMENT};
use nalgebra::{SMatrix, SVector};
use std::f64::consts::TAU;
use std::sync::Arc;

/// Where the road displacement under the tire comes from (`roadSource`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RoadSource {
    /// 1: the input `zg`.
    External,
    /// 2: the internal generator.
    Generated,
}

/// What the statistics sample, and a snapshot for tests: the "state" outputs at one instant
/// (each computed by its function in [`super::outputs`]).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Outputs {
    /// `z2''`, m/s².
    pub body_acceleration: f64,
    /// `z2 - z1`, m.
    pub suspension_deflection: f64,
    /// `kw (z1 - zg)`, N.
    pub tire_dynamic_load: f64,
    /// The `zg` in effect, m.
    pub road_displacement: f64,
    /// Wheel displacement, m.
    pub z1: f64,
    /// Body displacement, m.
    pub z2: f64,
    /// Wheel velocity, m/s.
    pub v1: f64,
    /// Body velocity, m/s.
    pub v2: f64,
    /// `road.offset` plus the distance travelled, m.
    pub road_position: f64,
    /// Wk-weighted body acceleration, m/s².
    pub weighted_acceleration: f64,
}

/// External road: `y = [X, zg, zg', zg'', w]`, the input held, ramped or quadratic over the
/// step, `w` the ISO 2631-1 Wk filter states.
const EXTERNAL_STATES: usize = 7 + WK_STATES;
const EXTERNAL_ROAD: usize = 4;
const EXTERNAL_ROAD_RATE: usize = 5;
const EXTERNAL_ROAD_ACCELERATION: usize = 6;
const EXTERNAL_WK: usize = 7;

/// The external road input over one step: `zg(t) = zg + zg' t + zg'' t² / 2`.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct RoadInput {
    /// `zg` at the start of the step, m.
    pub displacement_m: f64,
    /// `zg'`, m/s (0: held).
    pub rate_m_per_s: f64,
    /// `zg''`, m/s².
    pub acceleration_m_per_s2: f64,
}

impl RoadInput {
    /// `zg` held over the step.
    pub fn held(displacement_m: f64) -> Self {
        Self {
            displacement_m,
            ..Self::default()
        }
    }
}

/// Generated road: `y = [X, zn, bc, bs, ξ, hb, w]`; `zg = zn + hb - bc`, with `zn` the filtered
/// noise, `(bc, bs) = hb (cos θ, sin θ)` the bump's phase `θ = 2π (x - start) / L`, `ξ` the
/// held noise, `hb` half the bump height (0 outside the bump) and `w` the Wk filter states.
const GENERATED_STATES: usize = 9 + WK_STATES;
const GENERATED_WK: usize = 9;
const ROAD_NOISE: usize = 4;
const BUMP_COS: usize = 5;
const BUMP_SIN: usize = 6;
const NOISE_INPUT: usize = 7;
const BUMP_HALF_HEIGHT: usize = 8;

/// The most (noise jump, sample) pairs one piece of a step superposes; see
/// `Simulation::sub_steps`.
const MAX_JUMP_SAMPLE_PAIRS: f64 = 1024.0;

/// Where the wheel is relative to the bump.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum BumpZone {
    Before,
    Inside,
    After,
}

#[derive(Debug, Clone)]
struct ExternalDrive {
    y: SVector<f64, EXTERNAL_STATES>,
    cache: TransitionCache<EXTERNAL_STATES>,
    /// `e^{M σ}` within a step, for samples inside steps, for the last (step, speed) keyed.
    sample_table: Keyed<ExternalTable>,
}

/// [`TransitionTable`] of the external-road system.
type ExternalTable = TransitionTable<EXTERNAL_STATES, STATES, EXTERNAL_WK>;
/// [`JumpResponse`] of the generated-road system.
type GeneratedJumpResponse = JumpResponse<GENERATED_STATES, STATES, GENERATED_WK>;
/// [`TransitionTable`] of the generated-road system.
type GeneratedTable = TransitionTable<GENERATED_STATES, STATES, GENERATED_WK>;

#[derive(Debug, Clone)]
struct GeneratedDrive {
    profile: RoadProfile,
    bump: BumpParameters,
    walker: RoadWalker,
    /// How far into the current cell the wheel is, m.
    s_m: f64,
    zone: BumpZone,
    y: SVector<f64, GENERATED_STATES>,
    cache: TransitionCache<GENERATED_STATES>,
    /// The response to a noise jump within a step, for the last (step, speed) that split.
    noise_response: Keyed<GeneratedJumpResponse>,
    /// The noise jumps inside the last step: (time into the step, s; Δξ).
    jumps: Vec<(f64, f64)>,
    /// `e^{M σ}` within a step, for samples inside steps, for the last (step, speed) keyed.
    sample_table: Keyed<GeneratedTable>,
}

/// A step's start state, with the table that carries it to times inside the step.
enum StepStart {
    External(SVector<f64, EXTERNAL_STATES>, Arc<ExternalTable>),
    Generated(SVector<f64, GENERATED_STATES>, Arc<GeneratedTable>),
}

#[derive(Debug, Clone)]
enum Drive {
    External(ExternalDrive),
    Generated(Box<GeneratedDrive>),
}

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
        let mut y = SVector::zeros();
        y[BODY_DISPLACEMENT] = zg0_m;
        y[WHEEL_DISPLACEMENT] = zg0_m;
        y[EXTERNAL_ROAD] = zg0_m;
        Self::start(
            suspension,
            offset_m,
            start_s,
            sampling,
            Drive::External(ExternalDrive {
                y,
                cache: TransitionCache::default(),
                sample_table: None,
            }),
        )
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
        let profile = RoadProfile::new(road);
        let dx = road.cell_length_m;
        let tolerance = event_tolerance_m(dx);
        let (mut cell, mut s) = profile.locate(road.offset_m);
        if s > dx - tolerance {
            cell += 1;
            s = 0.0;
        }
        let walker = RoadWalker::at_cell(&profile, cell);
        let position = cell as f64 * dx + s;
        let mut y = SVector::<f64, GENERATED_STATES>::zeros();
        y[ROAD_NOISE] = profile.value_in_cell(walker.z_start_m, walker.xi, s);
        y[NOISE_INPUT] = walker.xi;
        let zone = if !bump.is_active() || position >= bump.start_m + bump.length_m - tolerance {
            BumpZone::After
        } else if position >= bump.start_m - tolerance {
            let half = 0.5 * bump.height_m;
            let phase = TAU * (position - bump.start_m).max(0.0) / bump.length_m;
            y[BUMP_HALF_HEIGHT] = half;
            y[BUMP_COS] = half * phase.cos();
            y[BUMP_SIN] = half * phase.sin();
            BumpZone::Inside
        } else {
            BumpZone::Before
        };
        let zg0 = generated_road(y.as_slice());
        y[BODY_DISPLACEMENT] = zg0;
        y[WHEEL_DISPLACEMENT] = zg0;
        Self::start(
            suspension,
            road.offset_m,
            start_s,
            sampling,
            Drive::Generated(Box::new(GeneratedDrive {
                profile,
                bump,
                walker,
                s_m: s,
                zone,
                y,
                cache: TransitionCache::default(),
                noise_response: None,
                jumps: Vec::with_capacity(8),
                sample_table: None,
            })),
        )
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

    /// Which road drives the tire.
    pub fn road_source(&self) -> RoadSource {
        match self.drive {
            Drive::External(_) => RoadSource::External,
            Drive::Generated(_) => RoadSource::Generated,
        }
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
        match &mut self.drive {
            Drive::External(d) => {
                d.cache.clear();
                d.sample_table = None;
            }
            Drive::Generated(d) => {
                d.cache.clear();
                d.noise_response = None;
                d.sample_table = None;
            }
        }
    }

    /// Advances by `step_s` with the speed held; for the external road `zg` follows `input`. Samples
    /// on the statistics grid inside the step are taken at their times; returns first lift-off
    /// or limit hits.
    pub fn step(&mut self, step_s: f64, speed_m_per_s: f64, input: RoadInput) -> Events {
        let pieces = self.sub_steps(step_s, speed_m_per_s);
        if pieces <= 1 {
            return self.step_whole(step_s, speed_m_per_s, input);
        }
        // Equal pieces share one cached transition; the generated road needs no input.
        let piece_s = step_s / pieces as f64;
        let mut events = Events::default();
        for _ in 0..pieces {
            let piece = self.step_whole(piece_s, speed_m_per_s, input);
            events.first_lift_off_s = events.first_lift_off_s.or(piece.first_lift_off_s);
            events.first_limit_hit_s = events.first_limit_hit_s.or(piece.first_limit_hit_s);
        }
        events
    }

    /// How many equal pieces a step on the generated road is taken in. Each sample inside a
    /// step adds the response to every noise jump before it, so one step's work grows with
    /// (cells crossed) x (samples inside): a 60 s step at 20 m/s would cost 12,000 x 12,000
    /// responses. Past [`MAX_JUMP_SAMPLE_PAIRS`] the step is taken in one piece per sample
    /// interval: a step that starts and ends on the sampling grid then reads every sample at
    /// the end of a piece, as a run in steps of `stats.interval` does.
    fn sub_steps(&self, step_s: f64, speed_m_per_s: f64) -> u64 {
        let Drive::Generated(d) = &self.drive else {
            return 1;
        };
        // Most steps on a fine grid hold no sample: decided before any division.
        let ahead_s = self.time_s + step_s - self.statistics.next_time_s();
        if ahead_s <= 0.0 {
            return 1;
        }
        let cells = speed_m_per_s * step_s / d.profile.parameters.cell_length_m;
        let interval_s = self.statistics.plan.interval_s;
        let samples = (ahead_s / interval_s + 1e-9).floor() + 1.0;
        if cells * samples <= MAX_JUMP_SAMPLE_PAIRS {
            return 1;
        }
        // The work stays linear in the step; the cap only keeps the count an integer.
        samples.min(1e12) as u64
    }

    /// [`Self::step`] in one piece.
    fn step_whole(&mut self, step_s: f64, speed_m_per_s: f64, input: RoadInput) -> Events {
        if let Drive::External(d) = &mut self.drive {
            d.y[EXTERNAL_ROAD] = input.displacement_m;
            d.y[EXTERNAL_ROAD_RATE] = input.rate_m_per_s;
            d.y[EXTERNAL_ROAD_ACCELERATION] = input.acceleration_m_per_s2;
        }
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

    /// A step with samples inside it, in one propagation: each sample reads `e^{M σ} y(0)`
    /// (plus the responses to the noise jumps before it) from a [`TransitionTable`]. False,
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
        let key = (step_s.to_bits(), speed_m_per_s.to_bits());
        let (suspension, wk) = (&self.suspension, &self.wk);
        // The state at the step's start, and the table that carries it to the samples.
        let start = match &mut self.drive {
            Drive::External(d) => StepStart::External(
                d.y,
                Arc::clone(keyed(&mut d.sample_table, key, || {
                    TransitionTable::new(&external_generator(suspension, wk), step_s)
                })),
            ),
            Drive::Generated(d) => {
                if d.shape(speed_m_per_s, step_s) == StepShape::MeetsBumpEdge {
                    return false;
                }
                let (profile, bump) = (&d.profile, &d.bump);
                StepStart::Generated(
                    d.y,
                    Arc::clone(keyed(&mut d.sample_table, key, || {
                        let generator =
                            GeneratedDrive::generator(profile, bump, suspension, wk, speed_m_per_s);
                        TransitionTable::new(&generator, step_s)
                    })),
                )
            }
        };
        self.advance(step_s, speed_m_per_s);
        let Self {
            suspension,
            wk,
            statistics,
            drive,
            ..
        } = self;
        match start {
            StepStart::External(y0, table) => {
                take_samples_within(statistics, events, start_s, end_s, tolerance, |sigma| {
                    let y = table.apply(sigma, &y0);
                    observe_in(suspension, wk, y.as_slice(), EXTERNAL_WK, y[EXTERNAL_ROAD])
                });
            }
            StepStart::Generated(y0, table) => {
                // The jumps of this step, with the response they were superposed with.
                let jumps = match drive {
                    Drive::Generated(d) => d
                        .noise_response
                        .as_ref()
                        .map(|(_, response)| (d.jumps.as_slice(), &**response)),
                    Drive::External(_) => None,
                };
                take_samples_within(statistics, events, start_s, end_s, tolerance, |sigma| {
                    let mut y = table.apply(sigma, &y0);
                    if let Some((jumps, response)) = jumps {
                        for &(at_s, jump) in jumps.iter().filter(|(at_s, _)| *at_s < sigma) {
                            response.add_column(sigma - at_s, jump, &mut y);
                        }
                    }
                    observe_in(
                        suspension,
                        wk,
                        y.as_slice(),
                        GENERATED_WK,
                        generated_road(y.as_slice()),
                    )
                });
            }
        }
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
        let suspension = self.suspension;
        let wk = &self.wk;
        match &mut self.drive {
            Drive::External(d) => {
                d.cache
                    .propagate::<STATES, EXTERNAL_WK>(&mut d.y, duration_s, 0.0, || {
                        external_generator(&suspension, wk)
                    })
            }
            Drive::Generated(d) => d.advance(&suspension, wk, speed_m_per_s, duration_s),
        }
    }

    fn take_sample(&mut self, events: &mut Events) {
        let o = self.observe_state();
        self.statistics.take(sample_of(&o), events);
    }

    fn state(&self) -> &[f64] {
        match &self.drive {
            Drive::External(d) => d.y.as_slice(),
            Drive::Generated(d) => d.y.as_slice(),
        }
    }

    /// The road displacement `zg` of an augmented state `y` (or of its time derivative).
    fn road_of(&self, y: &[f64]) -> f64 {
        match &self.drive {
            Drive::External(_) => y[EXTERNAL_ROAD],
            Drive::Generated(_) => generated_road(y),
        }
    }

    /// The linear outputs of an augmented state `y` (or of its time derivative) on the road
    /// displacement `zg` (or its derivative).
    #[inline]
    fn observe(&self, y: &[f64], zg: f64) -> Outputs {
        let wk_first = match &self.drive {
            Drive::External(_) => EXTERNAL_WK,
            Drive::Generated(_) => GENERATED_WK,
        };
        observe_in(&self.suspension, &self.wk, y, wk_first, zg)
    }

    /// The linear outputs of the current state.
    fn observe_state(&self) -> Outputs {
        let y = self.state();
        self.observe(y, self.road_of(y))
    }

    /// Overwrites the suspension state `[z2', z2, z1', z1]` (to start from a displacement).
    pub fn set_suspension_state(&mut self, x: [f64; 4]) {
        let y: &mut [f64] = match &mut self.drive {
            Drive::External(d) => d.y.as_mut_slice(),
            Drive::Generated(d) => d.y.as_mut_slice(),
        };
        y[..4].copy_from_slice(&x);
    }

    /// The ISO 2631-1 Wk-weighted body acceleration now, m/s².
    pub fn weighted_acceleration(&self) -> f64 {
        self.observe_state().weighted_acceleration
    }

    /// The state outputs now, for [`super::outputs`]; for the external road `zg_input_m` is
    /// the current input.
    #[inline]
    pub fn view(&self, zg_input_m: f64) -> View<'_> {
        let (y, wk_first, road) = match &self.drive {
            Drive::External(d) => (d.y.as_slice(), EXTERNAL_WK, zg_input_m),
            Drive::Generated(d) => (d.y.as_slice(), GENERATED_WK, generated_road(d.y.as_slice())),
        };
        let position = self.offset_m + self.distance_m;
        view_in(&self.suspension, &self.wk, y, wk_first, road, position)
    }

    /// The outputs now; `zg_input_m` is the current input (used by the external road only).
    pub fn outputs(&self, zg_input_m: f64) -> Outputs {
        let y = self.state();
        let road = match &self.drive {
            Drive::External(_) => zg_input_m,
            Drive::Generated(_) => generated_road(y),
        };
        Outputs {
            road_position: self.offset_m + self.distance_m,
            ..self.observe(y, road)
        }
    }

    /// Views of the exact first and second time derivatives of the state now, for the interval
    /// ahead (right-sided): at `speed_m_per_s`, with the external road following `input` and
    /// the generated road in its current cell. The state outputs evaluated on them are their
    /// derivatives.
    pub fn derivative_views(&self, speed_m_per_s: f64, input: RoadInput) -> (View<'_>, View<'_>) {
        let (p, wk) = (&self.suspension, &self.wk);
        match &self.drive {
            Drive::External(d) => {
                let mut y = d.y;
                y[EXTERNAL_ROAD] = input.displacement_m;
                y[EXTERNAL_ROAD_RATE] = input.rate_m_per_s;
                y[EXTERNAL_ROAD_ACCELERATION] = input.acceleration_m_per_s2;
                let m = external_generator(p, wk);
                let first = m * y;
                let second = m * first;
                (
                    view_in(
                        p,
                        wk,
                        first.as_slice(),
                        EXTERNAL_WK,
                        first[EXTERNAL_ROAD],
                        speed_m_per_s,
                    ),
                    view_in(
                        p,
                        wk,
                        second.as_slice(),
                        EXTERNAL_WK,
                        second[EXTERNAL_ROAD],
                        0.0,
                    ),
                )
            }
            Drive::Generated(d) => {
                let m = GeneratedDrive::generator(&d.profile, &d.bump, p, wk, speed_m_per_s);
                let first = m * d.y;
                let second = m * first;
                (
                    view_in(
                        p,
                        wk,
                        first.as_slice(),
                        GENERATED_WK,
                        generated_road(first.as_slice()),
                        speed_m_per_s,
                    ),
                    view_in(
                        p,
                        wk,
                        second.as_slice(),
                        GENERATED_WK,
                        generated_road(second.as_slice()),
                        0.0,
                    ),
                )
            }
        }
    }

    /// Writes the whole dynamic state (the parameters are the caller's to save).
    pub fn encode(&self, w: &mut Writer) {
        w.f64s(&[self.distance_m, self.time_s, self.time_compensation_s]);
        self.statistics.encode(w);
        match &self.drive {
            Drive::External(d) => {
                w.u8(1);
                w.f64s(d.y.as_slice());
            }
            Drive::Generated(d) => {
                w.u8(2);
                w.f64s(d.y.as_slice());
                w.i64(d.walker.cell);
                w.f64s(&[d.walker.z_start_m, d.walker.xi, d.walker.shadow_m(), d.s_m]);
                w.u8(match d.zone {
                    BumpZone::Before => 0,
                    BumpZone::Inside => 1,
                    BumpZone::After => 2,
                });
            }
        }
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
        let mut drive = self.drive.clone();
        match (&mut drive, tag) {
            (Drive::External(d), 1) => r.finite_into(d.y.as_mut_slice(), "a state")?,
            (Drive::Generated(d), 2) => {
                r.finite_into(d.y.as_mut_slice(), "a state")?;
                let cell = r.i64("the road cell")?;
                let mut values = [0.0; 4];
                r.finite_into(&mut values, "the road state")?;
                let [z_start, xi, shadow, s] = values;
                if !(0.0..=d.profile.parameters.cell_length_m).contains(&s) {
                    return Err(format!(
                        "the position in the cell, {s} m, is outside the cell"
                    ));
                }
                // The cell and the position in it are where the distance travelled puts the
                // wheel (up to rounding of the two running sums).
                let dx = d.profile.parameters.cell_length_m;
                let position = self.offset_m + distance;
                let placed = cell as f64 * dx + s;
                if (placed - position).abs() > 1e-3 * dx + 1e-9 * position.abs() {
                    return Err(format!(
                        "the road cell {cell} and position {s} m in it put the wheel at {placed} m, but the distance travelled puts it at {position} m (corrupt)"
                    ));
                }
                d.walker = RoadWalker::restore(&d.profile, cell, z_start, xi, shadow);
                d.s_m = s;
                d.zone = match r.u8("the bump zone")? {
                    0 => BumpZone::Before,
                    1 => BumpZone::Inside,
                    2 => BumpZone::After,
                    other => return Err(format!("bump zone {other} is unknown")),
                };
                d.cache.clear();
                d.noise_response = None;
                d.sample_table = None;
            }
            (_, other) => {
                return Err(format!(
                    "the state is for road source {other}, this instance's is {}",
                    match self.road_source() {
                        RoadSource::External => 1,
                        RoadSource::Generated => 2,
                    }
                ))
            }
        }
        self.distance_m = distance;
        self.time_s = time;
        self.time_compensation_s = compensation;
        self.statistics = statistics;
        self.drive = drive;
        Ok(())
    }
}

/// A table derived from the bits of (step length, speed), kept for the last key asked for;
/// shared, not copied, by saved states (it follows from the parameters).
type Keyed<T> = Option<((u64, u64), Arc<T>)>;

/// The table of `slot` for `key`, built by `build` (out of line) if the slot holds another.
#[inline]
fn keyed<T>(slot: &mut Keyed<T>, key: (u64, u64), build: impl FnOnce() -> T) -> &Arc<T> {
    if slot.as_ref().is_some_and(|(held, _)| *held != key) {
        *slot = None;
    }
    &slot
        .get_or_insert_with(|| (key, Arc::new(out_of_line(build))))
        .1
}

/// Runs `build` in a frame of its own, so that its workspace (matrix exponentials) does not
/// enlarge the stack frame of every step.
#[cold]
#[inline(never)]
fn out_of_line<T>(build: impl FnOnce() -> T) -> T {
    build()
}

/// The generated road `zg = zn + hb - bc` of a generated-road state (or its derivative).
fn generated_road(y: &[f64]) -> f64 {
    y[ROAD_NOISE] + y[BUMP_HALF_HEIGHT] - y[BUMP_COS]
}

/// How a step meets the road's events.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum StepShape {
    /// It stays inside the current cell, away from the bump's edges.
    InsideCell,
    /// It crosses cell boundaries inside it, and no bump edge.
    CrossesCells,
    /// It ends on a cell boundary (within rounding), and meets no bump edge.
    EndsOnBoundary,
    /// A bump edge is inside it or at its end.
    MeetsBumpEdge,
}

/// The view of an augmented state `y` (or of its time derivative) on the road displacement
/// `zg`, with the comfort filter's states from `wk_first`.
#[inline]
fn view_in<'a>(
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
        w: std::array::from_fn(|i| y[wk_first + i]),
        road_m: zg,
        road_position_m,
    }
}

/// The linear outputs of an augmented state `y` (see [`view_in`]).
#[inline]
fn observe_in(
    p: &SuspensionParameters,
    wk: &WkFilter,
    y: &[f64],
    wk_first: usize,
    zg: f64,
) -> Outputs {
    let view = view_in(p, wk, y, wk_first, zg, 0.0);
    Outputs {
        body_acceleration: outputs::body_acceleration(&view),
        suspension_deflection: outputs::suspension_deflection(&view),
        tire_dynamic_load: outputs::tire_dynamic_load(&view),
        road_displacement: outputs::road_displacement(&view),
        z1: outputs::z1(&view),
        z2: outputs::z2(&view),
        v1: outputs::v1(&view),
        v2: outputs::v2(&view),
        weighted_acceleration: outputs::comfort_weighted_acceleration(&view),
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

/// The generator of the external-road system `[X, zg, zg', zg'', w]`.
fn external_generator(
    suspension: &SuspensionParameters,
    wk: &WkFilter,
) -> SMatrix<f64, EXTERNAL_STATES, EXTERNAL_STATES> {
    let mut m = SMatrix::zeros();
    suspension.write_augmented_rows(&mut m, &[(EXTERNAL_ROAD, 1.0)]);
    m[(EXTERNAL_ROAD, EXTERNAL_ROAD_RATE)] = 1.0;
    m[(EXTERNAL_ROAD_RATE, EXTERNAL_ROAD_ACCELERATION)] = 1.0;
    wk.write_rows(&mut m, EXTERNAL_WK, suspension);
    m
}

/// Positions closer than this to a cell boundary or bump edge count as on it (rounding of the
/// accumulated position is far smaller; a sliver step would only cost a matrix exponential).
fn event_tolerance_m(cell_length_m: f64) -> f64 {
    1e-9 * cell_length_m
}

impl GeneratedDrive {
    fn position_m(&self) -> f64 {
        self.walker.cell as f64 * self.profile.parameters.cell_length_m + self.s_m
    }

    /// The generator matrix of suspension, road filter and bump phase at `speed`.
    fn generator(
        profile: &RoadProfile,
        bump: &BumpParameters,
        suspension: &SuspensionParameters,
        wk: &WkFilter,
        speed: f64,
    ) -> SMatrix<f64, GENERATED_STATES, GENERATED_STATES> {
        let mut m = SMatrix::zeros();
        suspension.write_augmented_rows(
            &mut m,
            &[(ROAD_NOISE, 1.0), (BUMP_HALF_HEIGHT, 1.0), (BUMP_COS, -1.0)],
        );
        wk.write_rows(&mut m, GENERATED_WK, suspension);
        // Along the road at speed u: d/dt = u d/dx.
        m[(ROAD_NOISE, ROAD_NOISE)] = -profile.decay_per_m * speed;
        m[(ROAD_NOISE, NOISE_INPUT)] = profile.noise_gain * speed;
        if bump.is_active() {
            let angular_rate = TAU * speed / bump.length_m;
            m[(BUMP_COS, BUMP_SIN)] = -angular_rate;
            m[(BUMP_SIN, BUMP_COS)] = angular_rate;
        }
        m
    }

    fn propagate(
        &mut self,
        suspension: &SuspensionParameters,
        wk: &WkFilter,
        duration_s: f64,
        speed: f64,
    ) {
        let (profile, bump) = (&self.profile, &self.bump);
        self.cache
            .propagate::<STATES, GENERATED_WK>(&mut self.y, duration_s, speed, || {
                Self::generator(profile, bump, suspension, wk, speed)
            });
    }

    /// How a step of `step_s` at `speed` meets the cell boundaries and the bump's edges.
    fn shape(&self, speed: f64, step_s: f64) -> StepShape {
        let dx = self.profile.parameters.cell_length_m;
        let tolerance = event_tolerance_m(dx);
        let travel = speed * step_s;
        let to_cell = dx - self.s_m;
        if self.to_bump_edge_m() <= travel + tolerance {
            StepShape::MeetsBumpEdge
        } else if travel < to_cell - tolerance {
            StepShape::InsideCell
        } else if speed > 0.0 && travel > to_cell + tolerance {
            StepShape::CrossesCells
        } else {
            StepShape::EndsOnBoundary
        }
    }

    /// How far the next bump edge is, m (0 if it is due, infinite after the bump).
    fn to_bump_edge_m(&self) -> f64 {
        match self.zone {
            BumpZone::Before => (self.bump.start_m - self.position_m()).max(0.0),
            BumpZone::Inside => {
                (self.bump.start_m + self.bump.length_m - self.position_m()).max(0.0)
            }
            BumpZone::After => f64::INFINITY,
        }
    }

    /// Steps `step_s` at `speed`, split at cell boundaries and bump edges.
    fn advance(
        &mut self,
        suspension: &SuspensionParameters,
        wk: &WkFilter,
        speed: f64,
        step_s: f64,
    ) {
        self.jumps.clear();
        match self.shape(speed, step_s) {
            StepShape::InsideCell => {
                self.propagate(suspension, wk, step_s, speed);
                self.s_m += speed * step_s;
                return;
            }
            StepShape::CrossesCells => {
                self.advance_by_superposition(suspension, wk, speed, step_s);
                return;
            }
            StepShape::EndsOnBoundary | StepShape::MeetsBumpEdge => {}
        }
        let dx = self.profile.parameters.cell_length_m;
        let tolerance = event_tolerance_m(dx);
        let mut remaining = step_s;
        loop {
            let travel = speed * remaining;
            let to_cell = dx - self.s_m;
            let to_bump = self.to_bump_edge_m();
            let to_event = to_cell.min(to_bump);
            if travel < to_event - tolerance {
                self.propagate(suspension, wk, remaining, speed);
                self.s_m += travel;
                return;
            }
            let last = travel <= to_event + tolerance;
            let duration = if last { remaining } else { to_event / speed };
            self.propagate(suspension, wk, duration, speed);
            if to_cell <= to_event + tolerance {
                self.walker.advance(&self.profile);
                self.s_m = 0.0;
                self.y[ROAD_NOISE] = self.walker.z_start_m;
                self.y[NOISE_INPUT] = self.walker.xi;
            } else {
                self.s_m += to_event;
            }
            if to_bump <= to_event + tolerance {
                self.cross_bump_edge();
            }
            if last {
                return;
            }
            remaining -= duration;
        }
    }

    /// A step that crosses cell boundaries (but no bump edge) in one go: the system is linear,
    /// so `y(h) = e^{M h} y(0) + Σ_j e^{M (h - τ_j)} e_ξ Δξ_j` over the noise jumps `Δξ_j` at
    /// `τ_j`, with the jump response read from a [`JumpResponse`] instead of a matrix
    /// exponential per split. For steps of [`StepShape::CrossesCells`].
    fn advance_by_superposition(
        &mut self,
        suspension: &SuspensionParameters,
        wk: &WkFilter,
        speed: f64,
        step_s: f64,
    ) {
        let dx = self.profile.parameters.cell_length_m;
        let tolerance = event_tolerance_m(dx);
        let travel = speed * step_s;
        let to_cell = dx - self.s_m;
        self.propagate(suspension, wk, step_s, speed);
        let (profile, bump) = (&self.profile, &self.bump);
        let response = keyed(
            &mut self.noise_response,
            (step_s.to_bits(), speed.to_bits()),
            || {
                let generator = Self::generator(profile, bump, suspension, wk, speed);
                JumpResponse::new(&generator, NOISE_INPUT, step_s)
            },
        );
        let mut crossing = to_cell;
        let mut crossings = 0u64;
        let ends_on_boundary = loop {
            if crossing > travel - tolerance {
                break crossing <= travel + tolerance;
            }
            let old_xi = self.walker.xi;
            self.walker.advance(&self.profile);
            crossings += 1;
            let at_s = crossing / speed;
            let jump = self.walker.xi - old_xi;
            response.add_column((step_s - at_s).max(0.0), jump, &mut self.y);
            self.jumps.push((at_s, jump));
            crossing += dx;
        };
        if ends_on_boundary {
            self.walker.advance(&self.profile);
            self.s_m = 0.0;
            self.y[ROAD_NOISE] = self.walker.z_start_m;
        } else {
            self.s_m = (self.s_m + travel - crossings as f64 * dx).clamp(0.0, dx);
        }
        self.y[NOISE_INPUT] = self.walker.xi;
    }

    fn cross_bump_edge(&mut self) {
        match self.zone {
            BumpZone::Before => {
                let half = 0.5 * self.bump.height_m;
                self.y[BUMP_HALF_HEIGHT] = half;
                self.y[BUMP_COS] = half;
                self.y[BUMP_SIN] = 0.0;
                self.zone = BumpZone::Inside;
            }
            BumpZone::Inside => {
                self.y[BUMP_HALF_HEIGHT] = 0.0;
                self.y[BUMP_COS] = 0.0;
                self.y[BUMP_SIN] = 0.0;
                self.zone = BumpZone::After;
            }
            BumpZone::After => {}
        }
    }
}
