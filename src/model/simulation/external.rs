//! The external road: `zg` is the FMU input (`roadSource` 1), or the integral of the input
//! `road.velocity` (`roadSource` 3); each input held over the step, or ramped and quadratic
//! when its derivatives are given.

use super::super::codec::{Reader, Writer};
use super::super::comfort::{WkFilter, WK_STATES};
use super::super::exact::{TransitionCache, TransitionTable};
use super::super::outputs::View;
use super::super::parameters::SuspensionParameters;
use super::super::suspension::{Ports, BODY_DISPLACEMENT, STATES, WHEEL_DISPLACEMENT};
use super::drive::{keyed, set_ports, view_in, with_ports, Keyed, RoadDrive};
use super::{Coupling, Inputs, RoadSource};
use nalgebra::{SMatrix, SVector};
use std::sync::Arc;

/// `y = [X, zg, zg', zg'', zg''', u, u', u'', a_top, j_top, w]`: the road and the actuator
/// force `u` held, ramped or quadratic over the step, the top mount's acceleration and jerk
/// (external body), and `w` the ISO 2631-1 Wk filter states.
const EXTERNAL_STATES: usize = 13 + WK_STATES;
const EXTERNAL_ROAD: usize = 4;
const EXTERNAL_ROAD_RATE: usize = 5;
const EXTERNAL_ROAD_ACCELERATION: usize = 6;
const EXTERNAL_ROAD_JERK: usize = 7;
const EXTERNAL_ACTUATOR: usize = 8;
const EXTERNAL_TOP_ACCELERATION: usize = 11;
const EXTERNAL_WK: usize = 13;

/// [`TransitionTable`] of the external-road system.
type ExternalTable = TransitionTable<EXTERNAL_STATES, STATES, EXTERNAL_WK>;

/// The quarter car on the external road.
#[derive(Debug, Clone)]
pub(crate) struct ExternalDrive {
    coupling: Coupling,
    y: SVector<f64, EXTERNAL_STATES>,
    cache: TransitionCache<EXTERNAL_STATES>,
    /// `e^{M σ}` within a step, for samples inside steps, for the last (step, speed) keyed.
    sample_table: Keyed<ExternalTable>,
    /// The start state of a step with samples inside, with its table.
    sampled_step: Option<(SVector<f64, EXTERNAL_STATES>, Arc<ExternalTable>)>,
}

impl ExternalDrive {
    /// In static equilibrium on `zg0_m`.
    pub(super) fn new(zg0_m: f64, coupling: Coupling) -> Self {
        let mut y = SVector::zeros();
        y[BODY_DISPLACEMENT] = zg0_m;
        y[WHEEL_DISPLACEMENT] = zg0_m;
        y[EXTERNAL_ROAD] = zg0_m;
        Self {
            coupling,
            y,
            cache: TransitionCache::default(),
            sample_table: None,
            sampled_step: None,
        }
    }
}

/// Where the ports sit in the external-road state.
fn ports(coupling: Coupling) -> Ports {
    Ports {
        actuator: EXTERNAL_ACTUATOR,
        top_acceleration: EXTERNAL_TOP_ACCELERATION,
        external_body: coupling.external_body,
    }
}

/// The generator of the external-road system.
fn external_generator(
    suspension: &SuspensionParameters,
    wk: &WkFilter,
    coupling: Coupling,
) -> SMatrix<f64, EXTERNAL_STATES, EXTERNAL_STATES> {
    let mut m = SMatrix::zeros();
    let ports = ports(coupling);
    suspension.write_augmented_rows(&mut m, &[(EXTERNAL_ROAD, 1.0)], Some(&ports));
    m[(EXTERNAL_ROAD, EXTERNAL_ROAD_RATE)] = 1.0;
    m[(EXTERNAL_ROAD_RATE, EXTERNAL_ROAD_ACCELERATION)] = 1.0;
    m[(EXTERNAL_ROAD_ACCELERATION, EXTERNAL_ROAD_JERK)] = 1.0;
    let acceleration_row = suspension.body_acceleration_row(Some(&ports));
    wk.write_rows(&mut m, EXTERNAL_WK, &acceleration_row);
    m
}

/// The view of an external-road state (or of its time derivative).
fn view_of<'a>(
    suspension: &'a SuspensionParameters,
    wk: &'a WkFilter,
    coupling: Coupling,
    y: &SVector<f64, EXTERNAL_STATES>,
) -> View<'a> {
    let view = view_in(
        suspension,
        wk,
        y.as_slice(),
        EXTERNAL_WK,
        y[EXTERNAL_ROAD],
        0.0,
    );
    with_ports(view, y.as_slice(), &ports(coupling))
}

/// Puts the step's inputs into the state: the road (`zg`, or `road.velocity` whose integral
/// `zg` is), the actuator force and the top mount's motion (external body).
fn set_chains(y: &mut SVector<f64, EXTERNAL_STATES>, coupling: Coupling, inputs: &Inputs) {
    let (road, first) = if coupling.road_velocity_input {
        (&inputs.road_velocity_m_per_s, EXTERNAL_ROAD_RATE)
    } else {
        y[EXTERNAL_ROAD_JERK] = 0.0;
        (&inputs.zg_m, EXTERNAL_ROAD)
    };
    y[first] = road.value;
    y[first + 1] = road.rate;
    y[first + 2] = road.acceleration;
    set_ports(y.as_mut_slice(), &ports(coupling), inputs);
}

impl RoadDrive for ExternalDrive {
    const SOURCE: RoadSource = RoadSource::External;

    fn state(&self) -> &[f64] {
        self.y.as_slice()
    }

    fn state_mut(&mut self) -> &mut [f64] {
        self.y.as_mut_slice()
    }

    fn wk_first(&self) -> usize {
        EXTERNAL_WK
    }

    fn road_of(&self, y: &[f64]) -> f64 {
        y[EXTERNAL_ROAD]
    }

    fn ports(&self) -> Ports {
        ports(self.coupling)
    }

    fn road_now(&self, inputs: &Inputs) -> f64 {
        if self.coupling.road_velocity_input {
            self.y[EXTERNAL_ROAD]
        } else {
            inputs.zg_m.value
        }
    }

    fn set_input(&mut self, inputs: &Inputs) {
        set_chains(&mut self.y, self.coupling, inputs);
    }

    fn advance(
        &mut self,
        suspension: &SuspensionParameters,
        wk: &WkFilter,
        duration_s: f64,
        _speed_m_per_s: f64,
    ) {
        let coupling = self.coupling;
        self.cache
            .propagate::<STATES, EXTERNAL_WK>(&mut self.y, duration_s, 0.0, || {
                external_generator(suspension, wk, coupling)
            })
    }

    fn forget_tables(&mut self) {
        self.cache.clear();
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
        let key = (step_s.to_bits(), speed_m_per_s.to_bits());
        let coupling = self.coupling;
        let table = Arc::clone(keyed(&mut self.sample_table, key, || {
            TransitionTable::new(&external_generator(suspension, wk, coupling), step_s)
        }));
        self.sampled_step = Some((self.y, table));
        true
    }

    fn view_within<'a>(
        &self,
        suspension: &'a SuspensionParameters,
        wk: &'a WkFilter,
        sigma_s: f64,
    ) -> View<'a> {
        let (y0, table) = self
            .sampled_step
            .as_ref()
            .expect("prepare_samples_within came first");
        view_of(suspension, wk, self.coupling, &table.apply(sigma_s, y0))
    }

    fn derivative_views<'a>(
        &self,
        suspension: &'a SuspensionParameters,
        wk: &'a WkFilter,
        _speed_m_per_s: f64,
        inputs: &Inputs,
    ) -> (View<'a>, View<'a>) {
        let mut y = self.y;
        set_chains(&mut y, self.coupling, inputs);
        let m = external_generator(suspension, wk, self.coupling);
        let first = m * y;
        let second = m * first;
        (
            view_of(suspension, wk, self.coupling, &first),
            view_of(suspension, wk, self.coupling, &second),
        )
    }

    fn encode(&self, w: &mut Writer) {
        w.f64s(self.y.as_slice());
    }

    fn decode(&mut self, r: &mut Reader, _position_m: f64) -> Result<(), String> {
        r.finite_into(self.y.as_mut_slice(), "a state")
    }
}
