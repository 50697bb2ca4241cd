//! The external road: `zg` is the FMU input, held over the step, or ramped and quadratic when
//! its derivatives are given.

use super::super::codec::{Reader, Writer};
use super::super::comfort::{WkFilter, WK_STATES};
use super::super::exact::{TransitionCache, TransitionTable};
use super::super::outputs::View;
use super::super::parameters::SuspensionParameters;
use super::super::suspension::{BODY_DISPLACEMENT, STATES, WHEEL_DISPLACEMENT};
use super::drive::{keyed, view_in, Keyed, RoadDrive};
use super::{RoadInput, RoadSource};
use nalgebra::{SMatrix, SVector};
use std::sync::Arc;

/// `y = [X, zg, zg', zg'', w]`: the input held, ramped or quadratic over the step, `w` the
/// ISO 2631-1 Wk filter states.
const EXTERNAL_STATES: usize = 7 + WK_STATES;
const EXTERNAL_ROAD: usize = 4;
const EXTERNAL_ROAD_RATE: usize = 5;
const EXTERNAL_ROAD_ACCELERATION: usize = 6;
const EXTERNAL_WK: usize = 7;

/// [`TransitionTable`] of the external-road system.
type ExternalTable = TransitionTable<EXTERNAL_STATES, STATES, EXTERNAL_WK>;

/// The quarter car on the external road.
#[derive(Debug, Clone)]
pub(crate) struct ExternalDrive {
    y: SVector<f64, EXTERNAL_STATES>,
    cache: TransitionCache<EXTERNAL_STATES>,
    /// `e^{M σ}` within a step, for samples inside steps, for the last (step, speed) keyed.
    sample_table: Keyed<ExternalTable>,
    /// The start state of a step with samples inside, with its table.
    sampled_step: Option<(SVector<f64, EXTERNAL_STATES>, Arc<ExternalTable>)>,
}

impl ExternalDrive {
    /// In static equilibrium on `zg0_m`.
    pub(super) fn new(zg0_m: f64) -> Self {
        let mut y = SVector::zeros();
        y[BODY_DISPLACEMENT] = zg0_m;
        y[WHEEL_DISPLACEMENT] = zg0_m;
        y[EXTERNAL_ROAD] = zg0_m;
        Self {
            y,
            cache: TransitionCache::default(),
            sample_table: None,
            sampled_step: None,
        }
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

    fn road_now(&self, zg_input_m: f64) -> f64 {
        zg_input_m
    }

    fn set_input(&mut self, input: RoadInput) {
        self.y[EXTERNAL_ROAD] = input.displacement_m;
        self.y[EXTERNAL_ROAD_RATE] = input.rate_m_per_s;
        self.y[EXTERNAL_ROAD_ACCELERATION] = input.acceleration_m_per_s2;
    }

    fn advance(
        &mut self,
        suspension: &SuspensionParameters,
        wk: &WkFilter,
        duration_s: f64,
        _speed_m_per_s: f64,
    ) {
        self.cache
            .propagate::<STATES, EXTERNAL_WK>(&mut self.y, duration_s, 0.0, || {
                external_generator(suspension, wk)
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
        let table = Arc::clone(keyed(&mut self.sample_table, key, || {
            TransitionTable::new(&external_generator(suspension, wk), step_s)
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
        let y = table.apply(sigma_s, y0);
        view_in(
            suspension,
            wk,
            y.as_slice(),
            EXTERNAL_WK,
            y[EXTERNAL_ROAD],
            0.0,
        )
    }

    fn derivative_views<'a>(
        &self,
        suspension: &'a SuspensionParameters,
        wk: &'a WkFilter,
        _speed_m_per_s: f64,
        input: RoadInput,
    ) -> (View<'a>, View<'a>) {
        let mut y = self.y;
        y[EXTERNAL_ROAD] = input.displacement_m;
        y[EXTERNAL_ROAD_RATE] = input.rate_m_per_s;
        y[EXTERNAL_ROAD_ACCELERATION] = input.acceleration_m_per_s2;
        let m = external_generator(suspension, wk);
        let first = m * y;
        let second = m * first;
        let view = |y: &SVector<f64, EXTERNAL_STATES>| {
            view_in(
                suspension,
                wk,
                y.as_slice(),
                EXTERNAL_WK,
                y[EXTERNAL_ROAD],
                0.0,
            )
        };
        (view(&first), view(&second))
    }

    fn encode(&self, w: &mut Writer) {
        w.f64s(self.y.as_slice());
    }

    fn decode(&mut self, r: &mut Reader, _position_m: f64) -> Result<(), String> {
        r.finite_into(self.y.as_mut_slice(), "a state")
    }
}
