//! The generated road: ISO 8608 noise, held over cells of `road.dx` and filtered, plus the
//! bump, stepped exactly with events at cell boundaries and bump edges. The wheel's place on
//! the road is the [`RoadCursor`]'s; a step at a speed just changed may take the
//! [`LiveSpeed`]'s plant instead of the exponential of its speed. How a step meets the
//! road's events (cell boundaries, the bump's edges) is `generated_events.rs`.

use super::super::codec::{Reader, Writer};
use super::super::comfort::WkFilter;
use super::super::exact::{JumpResponse, TransitionCache, TransitionTable};
use super::super::outputs::View;
use super::super::parameters::{BumpParameters, Modes, RoadParameters, SuspensionParameters};
use super::super::rest;
use super::super::suspension::{Ports, STATES};
use super::corner::Corner;
use super::cursor::{CursorMark, RoadCursor, StepShape};
use super::drive::RoadDrive;
use super::layout::{
    check_unit, generated_road, set_ports, view_in, with_ports, BUMP_COS, BUMP_HALF_HEIGHT,
    BUMP_SIN, GENERATED_ACTUATOR, GENERATED_TOP_ACCELERATION, GENERATED_UNIT, NOISE_INPUT,
    PLAIN_GENERATED_STATES, PLAIN_GENERATED_WK, PORTED_GENERATED_STATES, PORTED_GENERATED_WK,
    ROAD_NOISE,
};
use super::live_speed::{LivePlan, LiveSpeed, LiveStep, PlantOf};
use super::plant::LivePlant;
use super::tables::{keyed, Keyed, ModeTables, TableStart};
use super::values::Inputs;
use nalgebra::{Const, DimMin, SMatrix, SVector};
use std::f64::consts::TAU;
use std::sync::Arc;

/// The plain layout `[X, zn, bc, bs, ξ, hb, w]` (see `layout.rs`): a run starts plain unless
/// its body is external, and becomes ported the first time an actuator force is given, so the
/// common step stays small.
pub(super) type PlainGenerated = GeneratedDrive<PLAIN_GENERATED_STATES, PLAIN_GENERATED_WK>;
/// The ported layout `[X, zn, bc, bs, ξ, hb, u, u', u'', a_top, j_top, 1, w]`.
pub(super) type PortedGenerated = GeneratedDrive<PORTED_GENERATED_STATES, PORTED_GENERATED_WK>;

/// A generated drive's tables of one mode: the transitions, the noise jump's response, the
/// sample table, the live speed's plant.
type GeneratedTables<const N: usize, const WK: usize> = (
    TransitionCache<N>,
    Keyed<JumpResponse<N, STATES, WK>>,
    Keyed<TransitionTable<N, STATES, WK>>,
    Option<Box<dyn LivePlant>>,
);

/// The quarter car on the generated road, in a layout of `N` states whose Wk filter states
/// begin at `WK`.
#[derive(Debug, Clone)]
pub(super) struct GeneratedDrive<const N: usize, const WK: usize> {
    pub(super) suspension: Corner,
    pub(super) cursor: RoadCursor,
    /// Where the ports sit (`None` in the plain layout).
    pub(super) ports: Option<Ports>,
    pub(super) y: SVector<f64, N>,
    pub(super) cache: TransitionCache<N>,
    /// The response to a noise jump within a step, for the last (step, speed) that split.
    pub(super) noise_response: Keyed<JumpResponse<N, STATES, WK>>,
    /// The noise jumps inside the last step: (time into the step, s; Δξ).
    pub(super) jumps: Vec<(f64, f64)>,
    /// `e^{M σ}` within a step, for samples inside steps, for the last (step, speed) keyed.
    pub(super) sample_table: Keyed<TransitionTable<N, STATES, WK>>,
    pub(super) live: LiveSpeed<N>,
    /// The tables of the modes the corner left.
    pub(super) left_modes: ModeTables<GeneratedTables<N, WK>>,
    /// What [`RoadDrive::remember`] kept: the state, the wheel's place, the last speed, the
    /// modes.
    pub(super) before: (SVector<f64, N>, CursorMark, u64, Modes),
    /// The span of the table every advance reads while set, s ([`RoadDrive::set_table_span`]).
    pub(super) table_span_s: Option<f64>,
}

/// How a step with samples inside it will be read.
#[derive(Debug)]
pub(super) enum GeneratedPrepared<const N: usize, const WK: usize> {
    /// From the tables of the exponential of its (step, speed).
    Tables(TableStart<N, WK>),
    /// From the plant, which takes the step as planned.
    Live(Box<LivePlan>),
}

/// A step taken with samples inside it, to read them from.
#[derive(Debug)]
pub(super) enum GeneratedSampled<const N: usize, const WK: usize> {
    /// Its start and table, with the noise jumps the step recorded.
    Tables(TableStart<N, WK>),
    /// Its start and road as the plant took it, at this speed.
    Live(Box<LiveStep<N>>, f64),
}

impl PlainGenerated {
    /// In static equilibrium on the road under the wheel at `road.offset`, own body.
    pub(super) fn new(
        suspension: SuspensionParameters,
        road: RoadParameters,
        bump: BumpParameters,
    ) -> Self {
        Self::at_rest(suspension, road, bump, None)
    }

    /// The same state in the ported layout (the ports' chains 0, no tables yet), with what
    /// [`RoadDrive::remember`] kept.
    pub(super) fn ported(&self) -> PortedGenerated {
        let mut ported = PortedGenerated::assemble(
            *self.suspension,
            self.cursor.clone(),
            PortedGenerated::layout(false),
        );
        ported.live = self.live.for_layout();
        ported.y = Self::ported_state(&self.y);
        let (y, cursor, speed_bits, modes) = self.before;
        ported.before = (Self::ported_state(&y), cursor, speed_bits, modes);
        ported
    }

    /// A plain layout's state in the ported layout: the ports' chains 0, the unit state 1.
    fn ported_state(
        y: &SVector<f64, PLAIN_GENERATED_STATES>,
    ) -> SVector<f64, PORTED_GENERATED_STATES> {
        let mut ported = SVector::<f64, PORTED_GENERATED_STATES>::zeros();
        ported.as_mut_slice()[..GENERATED_ACTUATOR]
            .copy_from_slice(&y.as_slice()[..GENERATED_ACTUATOR]);
        ported.as_mut_slice()[PORTED_GENERATED_WK..]
            .copy_from_slice(&y.as_slice()[PLAIN_GENERATED_WK..]);
        ported[GENERATED_UNIT] = 1.0;
        ported
    }
}

impl PortedGenerated {
    /// In static equilibrium on the road under the wheel at `road.offset`, under an external
    /// body when `external_body`.
    pub(super) fn new(
        suspension: SuspensionParameters,
        road: RoadParameters,
        bump: BumpParameters,
        external_body: bool,
    ) -> Self {
        Self::at_rest(suspension, road, bump, Self::layout(external_body))
    }

    fn layout(external_body: bool) -> Option<Ports> {
        Some(Ports {
            actuator: GENERATED_ACTUATOR,
            top_acceleration: GENERATED_TOP_ACCELERATION,
            unit: GENERATED_UNIT,
            external_body,
        })
    }
}

impl<const N: usize, const WK: usize> GeneratedDrive<N, WK>
where
    Const<N>: DimMin<Const<N>, Output = Const<N>>,
    LiveSpeed<N>: PlantOf,
{
    /// In static equilibrium on the road under the wheel at `road.offset`.
    fn at_rest(
        suspension: SuspensionParameters,
        road: RoadParameters,
        bump: BumpParameters,
        ports: Option<Ports>,
    ) -> Self {
        let (cursor, road_states) = RoadCursor::locate(road, bump);
        let mut drive = Self::assemble(suspension, cursor, ports);
        drive.y.as_mut_slice()[STATES..STATES + road_states.len()].copy_from_slice(&road_states);
        let zg0 = generated_road(drive.y.as_slice());
        let external_body = drive.ports.is_some_and(|ports| ports.external_body);
        let rest = rest::at_rest(suspension, zg0, external_body);
        drive.y.as_mut_slice()[..STATES].copy_from_slice(&rest.x);
        drive.suspension = Corner::new(rest.suspension);
        drive.before.3 = rest.suspension.modes;
        drive
    }

    /// A drive at `cursor` with a zero state and empty tables.
    fn assemble(
        suspension: SuspensionParameters,
        cursor: RoadCursor,
        ports: Option<Ports>,
    ) -> Self {
        let mut y = SVector::zeros();
        if let Some(ports) = &ports {
            y[ports.unit] = 1.0;
        }
        let before = (y, cursor.mark(), 0, suspension.modes);
        Self {
            suspension: Corner::new(suspension),
            cursor,
            ports,
            before,
            y,
            cache: TransitionCache::default(),
            noise_response: None,
            jumps: Vec::with_capacity(8),
            sample_table: None,
            live: LiveSpeed::default(),
            left_modes: ModeTables::default(),
            table_span_s: None,
        }
    }

    /// Whether a changed speed may take the live plant (the default) or its own exponential.
    pub(super) fn set_live_speed(&mut self, enabled: bool) {
        self.live.enabled = enabled;
    }

    /// The generator matrix of suspension, road filter and bump phase at `speed`.
    pub(super) fn generator(
        cursor: &RoadCursor,
        ports: &Option<Ports>,
        suspension: &SuspensionParameters,
        wk: &WkFilter,
        speed: f64,
    ) -> SMatrix<f64, N, N> {
        let (profile, bump) = (&cursor.profile, &cursor.bump);
        let mut m = SMatrix::zeros();
        suspension.write_augmented_rows(
            &mut m,
            &[(ROAD_NOISE, 1.0), (BUMP_HALF_HEIGHT, 1.0), (BUMP_COS, -1.0)],
            ports.as_ref(),
        );
        let acceleration_row = suspension.body_acceleration_row(ports.as_ref());
        wk.write_rows(&mut m, WK, &acceleration_row);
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

    /// The generator of this drive at `speed`.
    fn generator_at(&self, wk: &WkFilter, speed: f64) -> SMatrix<f64, N, N> {
        Self::generator(&self.cursor, &self.ports, &self.suspension, wk, speed)
    }

    pub(super) fn propagate(&mut self, wk: &WkFilter, duration_s: f64, speed: f64) {
        let (cursor, ports, suspension) = (&self.cursor, &self.ports, &self.suspension);
        let generator = || Self::generator(cursor, ports, suspension, wk, speed);
        match self.table_span_s {
            Some(span_s) if duration_s > 0.0 => {
                let table = keyed(&mut self.sample_table, span_s, speed.to_bits(), |span_s| {
                    TransitionTable::new(&generator(), span_s)
                });
                self.y = table.apply(duration_s, &self.y);
            }
            _ => self
                .cache
                .propagate::<STATES, WK>(&mut self.y, duration_s, speed, generator),
        }
    }

    /// The live plant's plan for a step of `step_s` at `speed`, if it can take it.
    fn plan_live(
        &mut self,
        wk: &WkFilter,
        speed: f64,
        step_s: f64,
        samples: bool,
    ) -> Option<LivePlan> {
        let (cursor, ports, suspension) = (&self.cursor, &self.ports, &self.suspension);
        self.live.plan(cursor, &self.y, speed, step_s, samples, || {
            Self::generator(cursor, ports, suspension, wk, 0.0)
        })
    }

    /// The plant takes the step of `plan`: its start and road, or `None` (nothing done) if
    /// its solves failed.
    fn take_live(&mut self, plan: LivePlan, speed: f64, step_s: f64) -> Option<LiveStep<N>> {
        let start = self.y;
        let road = self
            .live
            .take(plan, &mut self.cursor, &mut self.y, speed, step_s)?;
        Some(LiveStep { start, road })
    }

    /// The table that carries the current state to the samples inside a step of `step_s` at
    /// `speed`.
    fn table_start(&mut self, wk: &WkFilter, step_s: f64, speed: f64) -> TableStart<N, WK> {
        let (cursor, ports, suspension) = (&self.cursor, &self.ports, &self.suspension);
        let table = Arc::clone(keyed(
            &mut self.sample_table,
            step_s,
            speed.to_bits(),
            |span_s| {
                TransitionTable::new(
                    &Self::generator(cursor, ports, suspension, wk, speed),
                    span_s,
                )
            },
        ));
        TableStart {
            start: self.y,
            table,
        }
    }

    /// The state `sigma_s` into a step the plant took, by the exponential of its speed: for
    /// the case (not met in practice) where a solve that succeeded for the step's end fails
    /// inside it.
    #[cold]
    fn exact_state_at(
        &self,
        wk: &WkFilter,
        step: &LiveStep<N>,
        speed: f64,
        sigma_s: f64,
    ) -> SVector<f64, N> {
        let m = self.generator_at(wk, speed);
        let mut y = (m * sigma_s).exp() * step.start;
        for &(at_s, jump) in step.road.jumps.iter().filter(|(at_s, _)| *at_s < sigma_s) {
            y += (m * (sigma_s - at_s)).exp().column(NOISE_INPUT) * jump;
        }
        y
    }
}

impl<const N: usize, const WK: usize> RoadDrive for GeneratedDrive<N, WK>
where
    Const<N>: DimMin<Const<N>, Output = Const<N>>,
    LiveSpeed<N>: PlantOf,
{
    type Prepared = GeneratedPrepared<N, WK>;
    type Sampled = GeneratedSampled<N, WK>;

    fn corner(&self) -> &Corner {
        &self.suspension
    }

    fn corner_mut(&mut self) -> &mut Corner {
        &mut self.suspension
    }

    fn forget_tables(&mut self) {
        self.live.forget_plant();
        self.cache.clear();
        self.noise_response = None;
        self.sample_table = None;
        self.left_modes.clear();
    }

    fn change_modes(&mut self, modes: Modes) {
        let left = self.suspension.modes;
        self.suspension.set_modes(modes);
        let tables = (
            std::mem::take(&mut self.cache),
            self.noise_response.take(),
            self.sample_table.take(),
            self.live.take_plant(),
        );
        let plant;
        (self.cache, self.noise_response, self.sample_table, plant) =
            self.left_modes.exchange(left, tables, modes);
        self.live.put_plant(plant);
    }

    fn state(&self) -> &[f64] {
        self.y.as_slice()
    }

    fn state_mut(&mut self) -> &mut [f64] {
        self.y.as_mut_slice()
    }

    fn wk_first(&self) -> usize {
        WK
    }

    fn road_of(&self, y: &[f64]) -> f64 {
        generated_road(y)
    }

    fn ports(&self) -> Option<Ports> {
        self.ports
    }

    fn road_rate_of(&self, y: &[f64], speed_m_per_s: f64) -> f64 {
        // zg = zn + hb - bc: the noise filter's rate, and the bump's phase turning.
        let profile = &self.cursor.profile;
        let noise_rate = -profile.decay_per_m * y[ROAD_NOISE] + profile.noise_gain * y[NOISE_INPUT];
        let bump_rate = self.cursor.bump_phase_per_m * y[BUMP_SIN];
        speed_m_per_s * (noise_rate + bump_rate)
    }

    fn road_noise(&self) -> Option<(f64, f64)> {
        let profile = &self.cursor.profile;
        let noise = self.y[ROAD_NOISE];
        Some((
            noise,
            -profile.decay_per_m * noise + profile.noise_gain * self.y[NOISE_INPUT],
        ))
    }

    fn set_input(&mut self, inputs: &Inputs) {
        if let Some(ports) = &self.ports {
            set_ports(self.y.as_mut_slice(), ports, inputs);
        }
    }

    fn cells_in(&self, step_s: f64, speed_m_per_s: f64) -> f64 {
        speed_m_per_s * step_s / self.cursor.cell_length_m()
    }

    fn set_table_span(&mut self, span_s: Option<f64>) {
        self.table_span_s = span_s;
    }

    fn advance(&mut self, wk: &WkFilter, duration_s: f64, speed_m_per_s: f64) {
        let speed = speed_m_per_s;
        self.jumps.clear();
        let plan = self.plan_live(wk, speed, duration_s, false);
        self.live.record_speed(speed);
        if let Some(plan) = plan {
            let (cursor, y) = (&mut self.cursor, &mut self.y);
            if self.live.take(plan, cursor, y, speed, duration_s).is_some() {
                return;
            }
        }
        self.step_over_events(wk, speed, duration_s);
    }

    fn prepare_samples_within(
        &mut self,
        wk: &WkFilter,
        step_s: f64,
        speed_m_per_s: f64,
    ) -> Option<Self::Prepared> {
        if self.cursor.shape(speed_m_per_s, step_s) == StepShape::MeetsBumpEdge {
            return None;
        }
        if let Some(plan) = self.plan_live(wk, speed_m_per_s, step_s, true) {
            // The plant takes the step and reads its samples: no table of this speed.
            return Some(GeneratedPrepared::Live(Box::new(plan)));
        }
        Some(GeneratedPrepared::Tables(self.table_start(
            wk,
            step_s,
            speed_m_per_s,
        )))
    }

    fn advance_sampled(
        &mut self,
        wk: &WkFilter,
        step_s: f64,
        speed_m_per_s: f64,
        prepared: Self::Prepared,
    ) -> Self::Sampled {
        let speed = speed_m_per_s;
        self.jumps.clear();
        self.live.record_speed(speed);
        let tables = match prepared {
            GeneratedPrepared::Tables(tables) => tables,
            GeneratedPrepared::Live(plan) => match self.take_live(*plan, speed, step_s) {
                Some(step) => return GeneratedSampled::Live(Box::new(step), speed),
                // The plant could not after all: the samples come from the tables of the
                // exponential, as for any other speed.
                None => self.table_start(wk, step_s, speed),
            },
        };
        self.step_over_events(wk, speed, step_s);
        GeneratedSampled::Tables(tables)
    }

    fn with_state_within<R>(
        &self,
        sampled: &Self::Sampled,
        wk: &WkFilter,
        sigma_s: f64,
        f: impl FnOnce(&[f64]) -> R,
    ) -> R {
        f(self.state_within(sampled, wk, sigma_s).as_slice())
    }

    fn view_of_state<'a>(&'a self, wk: &'a WkFilter, y: &[f64]) -> View<'a> {
        let road = generated_road(y);
        let view = view_in(&self.suspension, wk, y, WK, road, 0.0);
        with_ports(view, y, self.ports.as_ref())
    }

    fn derivative_views<'a>(
        &'a self,
        wk: &'a WkFilter,
        speed_m_per_s: f64,
        inputs: &Inputs,
    ) -> (View<'a>, View<'a>) {
        let m = self.generator_at(wk, speed_m_per_s);
        let mut y = self.y;
        if let Some(ports) = &self.ports {
            set_ports(y.as_mut_slice(), ports, inputs);
        }
        let first = m * y;
        let second = m * first;
        (
            self.view_of_state(wk, first.as_slice()).of_derivatives(),
            self.view_of_state(wk, second.as_slice()).of_derivatives(),
        )
    }

    type Mark = (SVector<f64, N>, CursorMark, u64, Modes);

    fn mark(&self) -> Self::Mark {
        let speed_bits = self.live.last_speed_bits();
        (
            self.y,
            self.cursor.mark(),
            speed_bits,
            self.suspension.modes,
        )
    }

    fn return_to(&mut self, mark: &Self::Mark) {
        let (y, cursor, speed_bits, modes) = mark;
        self.y = *y;
        self.cursor.return_to(cursor);
        self.live.set_last_speed_bits(*speed_bits);
        self.set_suspension(self.suspension.in_modes(*modes));
    }

    fn remember(&mut self) {
        self.before = self.mark();
    }

    fn undo(&mut self) {
        let before = self.before;
        self.return_to(&before);
    }

    fn encode(&self, w: &mut Writer) {
        w.f64s(self.y.as_slice());
        self.cursor.encode(w);
        w.i64(self.live.last_speed_bits() as i64);
    }

    fn decode(&mut self, r: &mut Reader, position_m: f64) -> Result<(), String> {
        r.finite_into(self.y.as_mut_slice(), "a state")?;
        if let Some(ports) = &self.ports {
            check_unit(self.y[ports.unit])?;
        }
        self.cursor.decode(r, position_m)?;
        self.live
            .set_last_speed_bits(r.i64("the speed of the last step")? as u64);
        self.forget_tables();
        Ok(())
    }
}

impl<const N: usize, const WK: usize> GeneratedDrive<N, WK>
where
    Const<N>: DimMin<Const<N>, Output = Const<N>>,
    LiveSpeed<N>: PlantOf,
{
    /// After [`RoadDrive::advance_sampled`]: the augmented state `sigma_s` into the step.
    fn state_within(
        &self,
        sampled: &GeneratedSampled<N, WK>,
        wk: &WkFilter,
        sigma_s: f64,
    ) -> SVector<f64, N> {
        match sampled {
            GeneratedSampled::Live(step, speed) => self
                .live
                .state_at(step, sigma_s)
                .unwrap_or_else(|| self.exact_state_at(wk, step, *speed, sigma_s)),
            GeneratedSampled::Tables(tables) => {
                let mut y = tables.state_at(sigma_s);
                // The jumps of this step, with the response they were superposed with.
                if let Some((_, response)) = &self.noise_response {
                    for &(at_s, jump) in self.jumps.iter().filter(|(at_s, _)| *at_s < sigma_s) {
                        response.add_column(sigma_s - at_s, jump, &mut y);
                    }
                }
                y
            }
        }
    }
}
