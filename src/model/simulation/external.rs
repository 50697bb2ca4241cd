//! The external road: `zg` is the FMU input (`roadSource` 1), or the integral of the input
//! `road.velocity` (`roadSource` 3); each input held over the step, or ramped and quadratic
//! when its derivatives are given.
//!
//! Two layouts of one drive: the plain quarter car `[X, zg, zg', zg'', w]`, and the ported one
//! `[X, zg, zg', zg'', zg''', u, u', u'', a_top, j_top, 1, w]` with the actuator force `u`, the
//! top mount's acceleration and jerk (external body), the road's third derivative
//! (`road.velocity` ramped) and the unit state of the modes' constant forces (flight, the
//! stops). A run starts plain unless its coupling needs the ports, and
//! becomes ported the first time an actuator force is given: the common step stays small.

use super::super::codec::{Reader, Writer};
use super::super::comfort::{WkFilter, WK_STATES};
use super::super::exact::{TransitionCache, TransitionTable};
use super::super::outputs::View;
use super::super::parameters::{Modes, SuspensionParameters};
use super::super::rest;
use super::super::suspension::{Ports, STATES};
use super::corner::Corner;
use super::drive::RoadDrive;
use super::layout::{check_unit, set_ports, view_in, with_ports};
use super::tables::{keyed, Keyed, ModeTables, TableStart};
use super::values::{Coupling, Inputs, RoadSource};
use nalgebra::{Const, DimMin, SMatrix, SVector};
use std::sync::Arc;

const ROAD: usize = 4;
const ROAD_RATE: usize = 5;
const ROAD_ACCELERATION: usize = 6;
/// Ported layout only.
const ROAD_JERK: usize = 7;
const ACTUATOR: usize = 8;
const TOP_ACCELERATION: usize = 11;
const UNIT: usize = 13;

/// The plain layout: `[X, zg, zg', zg'', w]`.
pub(super) type PlainExternal = ExternalDrive<{ 7 + WK_STATES }, 7>;
/// The ported layout, with the actuator's and the top mount's chains.
pub(super) type PortedExternal = ExternalDrive<{ 14 + WK_STATES }, 14>;

/// An external drive's tables of one mode: the transitions, the sample table.
type ExternalTables<const N: usize, const WK: usize> =
    (TransitionCache<N>, Keyed<TransitionTable<N, STATES, WK>>);

/// The quarter car on the external road, in a layout of `N` states whose Wk filter states
/// begin at `WK`.
#[derive(Debug, Clone)]
pub(super) struct ExternalDrive<const N: usize, const WK: usize> {
    suspension: Corner,
    coupling: Coupling,
    y: SVector<f64, N>,
    cache: TransitionCache<N>,
    /// `e^{M σ}` within a step, for samples inside steps, for the last step length keyed.
    sample_table: Keyed<TransitionTable<N, STATES, WK>>,
    /// The tables of the modes the corner left.
    left_modes: ModeTables<ExternalTables<N, WK>>,
    /// The state [`RoadDrive::remember`] kept.
    before: (SVector<f64, N>, Modes),
    /// The span of the table every advance reads while set, s ([`RoadDrive::set_table_span`]).
    table_span_s: Option<f64>,
}

impl PlainExternal {
    /// In static equilibrium on `zg0_m`, for a coupling that needs no ports.
    pub(super) fn new(suspension: SuspensionParameters, zg0_m: f64) -> Self {
        Self::at_rest(suspension, zg0_m, Coupling::default())
    }

    /// The same state in the ported layout (the ports' chains 0), with what
    /// [`RoadDrive::remember`] kept.
    pub(super) fn ported(&self) -> PortedExternal {
        let mut ported = PortedExternal::at_rest(*self.suspension, 0.0, self.coupling);
        ported.y = Self::ported_state(&self.y);
        ported.before = (Self::ported_state(&self.before.0), self.before.1);
        ported
    }

    /// A plain layout's state in the ported layout: the ports' chains 0, the unit state 1.
    fn ported_state(y: &SVector<f64, { 7 + WK_STATES }>) -> SVector<f64, { 14 + WK_STATES }> {
        let mut ported = SVector::<f64, { 14 + WK_STATES }>::zeros();
        ported.as_mut_slice()[..ROAD_JERK].copy_from_slice(&y.as_slice()[..ROAD_JERK]);
        ported.as_mut_slice()[14..].copy_from_slice(&y.as_slice()[7..]);
        ported[UNIT] = 1.0;
        ported
    }
}

impl PortedExternal {
    /// In static equilibrium on `zg0_m`, coupled as `coupling` says.
    pub(super) fn new(suspension: SuspensionParameters, zg0_m: f64, coupling: Coupling) -> Self {
        Self::at_rest(suspension, zg0_m, coupling)
    }
}

impl<const N: usize, const WK: usize> ExternalDrive<N, WK>
where
    Const<N>: DimMin<Const<N>, Output = Const<N>>,
{
    /// Whether this layout has the ports' chains.
    const PORTED: bool = WK > ROAD_JERK;

    /// At rest on `zg0_m` ([`rest::at_rest`]: under an external body the wheel balances
    /// between the strut and the tire, the top mount at 0).
    fn at_rest(suspension: SuspensionParameters, zg0_m: f64, coupling: Coupling) -> Self {
        let rest = rest::at_rest(suspension, zg0_m, coupling.external_body);
        let suspension = rest.suspension;
        let mut y = SVector::<f64, N>::zeros();
        y.as_mut_slice()[..STATES].copy_from_slice(&rest.x);
        y[ROAD] = zg0_m;
        if Self::PORTED {
            y[UNIT] = 1.0;
        }
        Self {
            suspension: Corner::new(suspension),
            coupling,
            y,
            cache: TransitionCache::default(),
            sample_table: None,
            left_modes: ModeTables::default(),
            before: (y, suspension.modes),
            table_span_s: None,
        }
    }

    /// Which external source the drive follows: `zg`, or the integral of `road.velocity`.
    pub(super) fn source(&self) -> RoadSource {
        if self.coupling.road_velocity_input {
            RoadSource::RoadVelocity
        } else {
            RoadSource::External
        }
    }

    /// Where the ports sit, in the ported layout.
    fn port_layout(coupling: Coupling) -> Option<Ports> {
        Self::PORTED.then_some(Ports {
            actuator: ACTUATOR,
            top_acceleration: TOP_ACCELERATION,
            unit: UNIT,
            external_body: coupling.external_body,
        })
    }

    /// The generator of the external-road system.
    fn generator(
        suspension: &SuspensionParameters,
        wk: &WkFilter,
        coupling: Coupling,
    ) -> SMatrix<f64, N, N> {
        let mut m = SMatrix::zeros();
        let ports = Self::port_layout(coupling);
        suspension.write_augmented_rows(&mut m, &[(ROAD, 1.0)], ports.as_ref());
        m[(ROAD, ROAD_RATE)] = 1.0;
        m[(ROAD_RATE, ROAD_ACCELERATION)] = 1.0;
        if Self::PORTED {
            m[(ROAD_ACCELERATION, ROAD_JERK)] = 1.0;
        }
        let acceleration_row = suspension.body_acceleration_row(ports.as_ref());
        wk.write_rows(&mut m, WK, &acceleration_row);
        m
    }

    /// Puts the step's inputs into the state: the road (`zg`, or `road.velocity` whose
    /// integral `zg` is), the actuator force and the top mount's motion (external body).
    fn set_chains(y: &mut SVector<f64, N>, coupling: Coupling, inputs: &Inputs) {
        let (road, first) = if coupling.road_velocity_input {
            (&inputs.road_velocity_m_per_s, ROAD_RATE)
        } else {
            if Self::PORTED {
                y[ROAD_JERK] = 0.0;
            }
            (&inputs.zg_m, ROAD)
        };
        y[first] = road.value;
        y[first + 1] = road.rate;
        y[first + 2] = road.acceleration;
        if let Some(ports) = Self::port_layout(coupling) {
            set_ports(y.as_mut_slice(), &ports, inputs);
        }
    }
}

impl<const N: usize, const WK: usize> RoadDrive for ExternalDrive<N, WK>
where
    Const<N>: DimMin<Const<N>, Output = Const<N>>,
{
    type Prepared = TableStart<N, WK>;
    type Sampled = TableStart<N, WK>;

    fn corner(&self) -> &Corner {
        &self.suspension
    }

    fn corner_mut(&mut self) -> &mut Corner {
        &mut self.suspension
    }

    fn forget_tables(&mut self) {
        self.cache.clear();
        self.sample_table = None;
        self.left_modes.clear();
    }

    fn change_modes(&mut self, modes: Modes) {
        let left = self.suspension.modes;
        self.suspension.set_modes(modes);
        let tables = (std::mem::take(&mut self.cache), self.sample_table.take());
        (self.cache, self.sample_table) = self.left_modes.exchange(left, tables, modes);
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
        y[ROAD]
    }

    fn road_rate_of(&self, y: &[f64], _speed_m_per_s: f64) -> f64 {
        y[ROAD_RATE]
    }

    fn ports(&self) -> Option<Ports> {
        Self::port_layout(self.coupling)
    }

    fn road_now(&self, inputs: &Inputs) -> f64 {
        if self.coupling.road_velocity_input {
            self.y[ROAD]
        } else {
            inputs.zg_m.value
        }
    }

    fn set_input(&mut self, inputs: &Inputs) {
        Self::set_chains(&mut self.y, self.coupling, inputs);
    }

    fn set_table_span(&mut self, span_s: Option<f64>) {
        self.table_span_s = span_s;
    }

    fn advance(&mut self, wk: &WkFilter, duration_s: f64, _speed_m_per_s: f64) {
        let (suspension, coupling) = (&self.suspension, self.coupling);
        let generator = || Self::generator(suspension, wk, coupling);
        match self.table_span_s {
            Some(span_s) if duration_s > 0.0 => {
                // (The external road's dynamics do not depend on the speed.)
                let table = keyed(&mut self.sample_table, span_s, 0, |span_s| {
                    TransitionTable::new(&generator(), span_s)
                });
                self.y = table.apply(duration_s, &self.y);
            }
            _ => self
                .cache
                .propagate::<STATES, WK>(&mut self.y, duration_s, 0.0, generator),
        }
    }

    fn prepare_samples_within(
        &mut self,
        wk: &WkFilter,
        step_s: f64,
        speed_m_per_s: f64,
    ) -> Option<TableStart<N, WK>> {
        // The external road's dynamics do not depend on the speed: one table for every speed.
        let _ = speed_m_per_s;
        let (suspension, coupling) = (&self.suspension, self.coupling);
        let table = Arc::clone(keyed(&mut self.sample_table, step_s, 0, |span_s| {
            TransitionTable::new(&Self::generator(suspension, wk, coupling), span_s)
        }));
        Some(TableStart {
            start: self.y,
            table,
        })
    }

    fn advance_sampled(
        &mut self,
        wk: &WkFilter,
        step_s: f64,
        speed_m_per_s: f64,
        prepared: TableStart<N, WK>,
    ) -> TableStart<N, WK> {
        self.advance(wk, step_s, speed_m_per_s);
        prepared
    }

    fn with_state_within<R>(
        &self,
        sampled: &TableStart<N, WK>,
        _wk: &WkFilter,
        sigma_s: f64,
        f: impl FnOnce(&[f64]) -> R,
    ) -> R {
        f(sampled.state_at(sigma_s).as_slice())
    }

    fn view_of_state<'a>(&'a self, wk: &'a WkFilter, y: &[f64]) -> View<'a> {
        let view = view_in(&self.suspension, wk, y, WK, y[ROAD], 0.0);
        with_ports(view, y, Self::port_layout(self.coupling).as_ref())
    }

    fn derivative_views<'a>(
        &'a self,
        wk: &'a WkFilter,
        _speed_m_per_s: f64,
        inputs: &Inputs,
    ) -> (View<'a>, View<'a>) {
        let mut y = self.y;
        Self::set_chains(&mut y, self.coupling, inputs);
        let m = Self::generator(&self.suspension, wk, self.coupling);
        let first = m * y;
        let second = m * first;
        (
            self.view_of_state(wk, first.as_slice()).of_derivatives(),
            self.view_of_state(wk, second.as_slice()).of_derivatives(),
        )
    }

    type Mark = (SVector<f64, N>, Modes);

    fn mark(&self) -> Self::Mark {
        (self.y, self.suspension.modes)
    }

    fn return_to(&mut self, mark: &Self::Mark) {
        let (y, modes) = *mark;
        self.y = y;
        self.set_suspension(self.suspension.in_modes(modes));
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
    }

    fn decode(&mut self, r: &mut Reader, _position_m: f64) -> Result<(), String> {
        r.finite_into(self.y.as_mut_slice(), "a state")?;
        if Self::PORTED {
            check_unit(self.y[UNIT])?;
        }
        Ok(())
    }
}
