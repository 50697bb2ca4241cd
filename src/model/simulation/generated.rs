//! The generated road: ISO 8608 noise, held over cells of `road.dx` and filtered, plus the
//! bump, stepped exactly with events at cell boundaries and bump edges.

use super::super::codec::{Reader, Writer};
use super::super::comfort::{WkFilter, WK_STATES};
use super::super::exact::{JumpResponse, TransitionCache, TransitionTable};
use super::super::outputs::View;
use super::super::parameters::{BumpParameters, SuspensionParameters};
use super::super::road::{RoadProfile, RoadWalker};
use super::super::suspension::{Ports, STATES};
use super::drive::{keyed, set_ports, view_in, with_ports, Keyed, RoadDrive};
use super::live_speed::{LivePlan, PlantOf};
use super::plant::{LivePlant, LiveRoad};
use super::Inputs;
use nalgebra::{Const, DimMin, SMatrix, SVector};
use std::f64::consts::TAU;
use std::sync::Arc;

/// `y = [X, zn, bc, bs, ξ, hb, u, u', u'', a_top, j_top, w]`; `zg = zn + hb - bc`, with `zn`
/// the filtered noise, `(bc, bs) = hb (cos θ, sin θ)` the bump's phase
/// `θ = 2π (x - start) / L`, `ξ` the held noise, `hb` half the bump height (0 outside the
/// bump), `u` the actuator force's chain, `a_top`, `j_top` the top mount's (external body)
/// and `w` the Wk filter states.
///
/// The plain layout, without the ports' chains, is `[X, zn, bc, bs, ξ, hb, w]`: a run starts
/// plain unless its body is external, and becomes ported the first time an actuator force is
/// given, so the common step stays small.
pub(crate) type PlainGenerated = GeneratedDrive<{ 9 + WK_STATES }, 9>;
/// The ported layout.
pub(crate) type PortedGenerated = GeneratedDrive<{ 14 + WK_STATES }, 14>;
pub(super) const GENERATED_ACTUATOR: usize = 9;
pub(super) const GENERATED_TOP_ACCELERATION: usize = 12;
pub(super) const ROAD_NOISE: usize = 4;
pub(super) const BUMP_COS: usize = 5;
pub(super) const BUMP_SIN: usize = 6;
pub(super) const NOISE_INPUT: usize = 7;
pub(super) const BUMP_HALF_HEIGHT: usize = 8;

/// Where the wheel is relative to the bump.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum BumpZone {
    Before,
    Inside,
    After,
}

/// The quarter car on the generated road.
#[derive(Debug, Clone)]
pub(crate) struct GeneratedDrive<const N: usize, const WK: usize> {
    pub(super) profile: RoadProfile,
    pub(super) bump: BumpParameters,
    pub(super) walker: RoadWalker,
    /// How far into the current cell the wheel is, m.
    pub(super) s_m: f64,
    pub(super) zone: BumpZone,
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
    /// The start state of a step with samples inside, with its table.
    pub(super) sampled_step: Option<(SVector<f64, N>, Arc<TransitionTable<N, STATES, WK>>)>,
    /// The speed-independent plant, for steps at a speed just changed (plain layout).
    pub(super) plant: Option<Box<dyn LivePlant>>,
    /// The bits of the speed of the last step.
    pub(super) last_speed_bits: u64,
    /// What the coming step's samples inside it were prepared for.
    pub(super) coming: ComingStep,
    /// The start state and road of the last step the plant took, for samples inside it.
    pub(super) live_sampled: Option<Box<(SVector<f64, N>, LiveRoad)>>,
    /// Whether a changed speed may take the plant's resolvent (else its own exponential).
    pub(super) live_speed: bool,
}

/// How the coming step's samples inside it are read.
#[derive(Debug, Clone)]
pub(crate) enum ComingStep {
    /// It has none (or they were not prepared).
    Unsampled,
    /// From the tables of the exponential of its (step, speed).
    Tables,
    /// From the plant, which takes the step as planned.
    Live(Box<LivePlan>),
}

/// The generated road `zg = zn + hb - bc` of a generated-road state (or its derivative).
pub(super) fn generated_road(y: &[f64]) -> f64 {
    y[ROAD_NOISE] + y[BUMP_HALF_HEIGHT] - y[BUMP_COS]
}

/// How a step meets the road's events.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum StepShape {
    /// It stays inside the current cell, away from the bump's edges.
    InsideCell,
    /// It crosses cell boundaries inside it, and no bump edge.
    CrossesCells,
    /// It ends on a cell boundary (within rounding), and meets no bump edge.
    EndsOnBoundary,
    /// A bump edge is inside it or at its end.
    MeetsBumpEdge,
}

/// Positions closer than this to a cell boundary or bump edge count as on it (rounding of the
/// accumulated position is far smaller; a sliver step would only cost a matrix exponential).
pub(super) fn event_tolerance_m(cell_length_m: f64) -> f64 {
    1e-9 * cell_length_m
}

impl<const N: usize, const WK: usize> GeneratedDrive<N, WK>
where
    Const<N>: DimMin<Const<N>, Output = Const<N>>,
    Self: PlantOf,
{
    /// The table that carries this state to the samples inside a step of `step_s` at `speed`.
    fn build_sample_table(
        &mut self,
        suspension: &SuspensionParameters,
        wk: &WkFilter,
        step_s: f64,
        speed: f64,
    ) {
        let key = (step_s.to_bits(), speed.to_bits());
        let (profile, bump, ports) = (&self.profile, &self.bump, &self.ports);
        let table = Arc::clone(keyed(&mut self.sample_table, key, || {
            let generator = Self::generator(profile, bump, ports, suspension, wk, speed);
            TransitionTable::new(&generator, step_s)
        }));
        self.sampled_step = Some((self.y, table));
    }
}

impl<const N: usize, const WK: usize> GeneratedDrive<N, WK>
where
    Const<N>: DimMin<Const<N>, Output = Const<N>>,
    Self: PlantOf,
{
    /// The view of a generated-road state (or of its time derivative).
    fn view_of<'a>(
        &self,
        suspension: &'a SuspensionParameters,
        wk: &'a WkFilter,
        y: &SVector<f64, N>,
    ) -> View<'a> {
        let road = generated_road(y.as_slice());
        let view = view_in(suspension, wk, y.as_slice(), WK, road, 0.0);
        with_ports(view, y.as_slice(), self.ports.as_ref())
    }

    fn position_m(&self) -> f64 {
        self.walker.cell as f64 * self.profile.parameters.cell_length_m + self.s_m
    }

    /// The generator matrix of suspension, road filter and bump phase at `speed`.
    pub(super) fn generator(
        profile: &RoadProfile,
        bump: &BumpParameters,
        ports: &Option<Ports>,
        suspension: &SuspensionParameters,
        wk: &WkFilter,
        speed: f64,
    ) -> SMatrix<f64, N, N> {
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

    fn propagate(
        &mut self,
        suspension: &SuspensionParameters,
        wk: &WkFilter,
        duration_s: f64,
        speed: f64,
    ) {
        let (profile, bump, ports) = (&self.profile, &self.bump, &self.ports);
        self.cache
            .propagate::<STATES, WK>(&mut self.y, duration_s, speed, || {
                Self::generator(profile, bump, ports, suspension, wk, speed)
            });
    }

    /// How a step of `step_s` at `speed` meets the cell boundaries and the bump's edges.
    pub(super) fn shape(&self, speed: f64, step_s: f64) -> StepShape {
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
    fn advance_at(
        &mut self,
        suspension: &SuspensionParameters,
        wk: &WkFilter,
        speed: f64,
        step_s: f64,
    ) {
        self.jumps.clear();
        self.live_sampled = None;
        let coming = std::mem::replace(&mut self.coming, ComingStep::Unsampled);
        let sampled = matches!(coming, ComingStep::Live(_));
        let plan = match coming {
            ComingStep::Live(plan) => Some(*plan),
            ComingStep::Unsampled => self.plan_live(suspension, wk, speed, step_s, false),
            ComingStep::Tables => None,
        };
        self.last_speed_bits = speed.to_bits();
        if let Some(plan) = plan {
            if self.take_live(plan, speed, step_s, sampled) {
                return;
            }
            if sampled {
                // The plant could not after all: the samples come from the tables of the
                // exponential, as for any other speed.
                self.build_sample_table(suspension, wk, step_s, speed);
            }
        }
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
        let (profile, bump, ports) = (&self.profile, &self.bump, &self.ports);
        let response = keyed(
            &mut self.noise_response,
            (step_s.to_bits(), speed.to_bits()),
            || {
                let generator = Self::generator(profile, bump, ports, suspension, wk, speed);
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

impl<const N: usize, const WK: usize> RoadDrive for GeneratedDrive<N, WK>
where
    Const<N>: DimMin<Const<N>, Output = Const<N>>,
    Self: PlantOf,
{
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

    fn set_input(&mut self, inputs: &Inputs) {
        if let Some(ports) = &self.ports {
            set_ports(self.y.as_mut_slice(), ports, inputs);
        }
    }

    fn cells_in(&self, step_s: f64, speed_m_per_s: f64) -> f64 {
        speed_m_per_s * step_s / self.profile.parameters.cell_length_m
    }

    fn advance(
        &mut self,
        suspension: &SuspensionParameters,
        wk: &WkFilter,
        duration_s: f64,
        speed_m_per_s: f64,
    ) {
        self.advance_at(suspension, wk, speed_m_per_s, duration_s);
    }

    fn forget_tables(&mut self) {
        self.plant = None;
        self.cache.clear();
        self.noise_response = None;
        self.sample_table = None;
        self.sampled_step = None;
    }

    fn prepare_samples_within(
        &mut self,
        suspension: &SuspensionParameters,
        wk: &WkFilter,
        step_s: f64,
        speed_m_per_s: f64,
    ) -> bool {
        if self.shape(speed_m_per_s, step_s) == StepShape::MeetsBumpEdge {
            return false;
        }
        if let Some(plan) = self.plan_live(suspension, wk, speed_m_per_s, step_s, true) {
            // The plant takes the step and reads its samples: no table of this speed.
            self.coming = ComingStep::Live(Box::new(plan));
            self.sampled_step = None;
            return true;
        }
        self.build_sample_table(suspension, wk, step_s, speed_m_per_s);
        self.coming = ComingStep::Tables;
        true
    }

    fn view_within<'a>(
        &self,
        suspension: &'a SuspensionParameters,
        wk: &'a WkFilter,
        sigma_s: f64,
    ) -> View<'a> {
        if self.live_sampled.is_some() {
            if let Some(y) = self.live_state_at(sigma_s) {
                return self.view_of(suspension, wk, &y);
            }
        }
        let (y0, table) = self
            .sampled_step
            .as_ref()
            .expect("prepare_samples_within came first");
        let mut y = table.apply(sigma_s, y0);
        // The jumps of this step, with the response they were superposed with.
        if let Some((_, response)) = &self.noise_response {
            for &(at_s, jump) in self.jumps.iter().filter(|(at_s, _)| *at_s < sigma_s) {
                response.add_column(sigma_s - at_s, jump, &mut y);
            }
        }
        self.view_of(suspension, wk, &y)
    }

    fn derivative_views<'a>(
        &self,
        suspension: &'a SuspensionParameters,
        wk: &'a WkFilter,
        speed_m_per_s: f64,
        inputs: &Inputs,
    ) -> (View<'a>, View<'a>) {
        let m = Self::generator(
            &self.profile,
            &self.bump,
            &self.ports,
            suspension,
            wk,
            speed_m_per_s,
        );
        let mut y = self.y;
        if let Some(ports) = &self.ports {
            set_ports(y.as_mut_slice(), ports, inputs);
        }
        let first = m * y;
        let second = m * first;
        (
            self.view_of(suspension, wk, &first),
            self.view_of(suspension, wk, &second),
        )
    }

    fn encode(&self, w: &mut Writer) {
        w.f64s(self.y.as_slice());
        w.i64(self.walker.cell);
        w.f64s(&[
            self.walker.z_start_m,
            self.walker.xi,
            self.walker.shadow_m(),
            self.s_m,
        ]);
        w.i64(self.last_speed_bits as i64);
        w.u8(match self.zone {
            BumpZone::Before => 0,
            BumpZone::Inside => 1,
            BumpZone::After => 2,
        });
    }

    fn decode(&mut self, r: &mut Reader, position_m: f64) -> Result<(), String> {
        let d = self;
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
        let position = position_m;
        let placed = cell as f64 * dx + s;
        if (placed - position).abs() > 1e-3 * dx + 1e-9 * position.abs() {
            return Err(format!(
                "the road cell {cell} and position {s} m in it put the wheel at {placed} m, but the distance travelled puts it at {position} m (corrupt)"
            ));
        }
        d.walker = RoadWalker::restore(&d.profile, cell, z_start, xi, shadow);
        d.s_m = s;
        d.last_speed_bits = r.i64("the speed of the last step")? as u64;
        d.zone = match r.u8("the bump zone")? {
            0 => BumpZone::Before,
            1 => BumpZone::Inside,
            2 => BumpZone::After,
            other => return Err(format!("bump zone {other} is unknown")),
        };
        d.forget_tables();
        Ok(())
    }
}
