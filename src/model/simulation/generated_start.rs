//! Where a generated-road drive starts: in static equilibrium on the road under the wheel,
//! in the plain or the ported layout, and the plain layout's ported copy (when the first
//! actuator force comes).

use super::super::exact::TransitionCache;
use super::super::parameters::{BumpParameters, RoadParameters};
use super::super::road::{RoadProfile, RoadWalker};
use super::super::suspension::{Ports, BODY_DISPLACEMENT, WHEEL_DISPLACEMENT};
use super::generated::{
    event_tolerance_m, generated_road, BumpZone, ComingStep, GeneratedDrive, PlainGenerated,
    PortedGenerated, BUMP_COS, BUMP_HALF_HEIGHT, BUMP_SIN, GENERATED_ACTUATOR,
    GENERATED_TOP_ACCELERATION, NOISE_INPUT, ROAD_NOISE,
};
use nalgebra::{Const, DimMin, SVector};
use std::f64::consts::TAU;

impl PlainGenerated {
    /// In static equilibrium on the road under the wheel at `road.offset`, own body.
    pub(super) fn new(road: RoadParameters, bump: BumpParameters) -> Self {
        Self::at_rest(road, bump, None)
    }

    /// The same state in the ported layout (the ports' chains 0).
    pub(super) fn ported(&self) -> PortedGenerated {
        let y = self.y.as_slice();
        let mut ported = PortedGenerated::assemble(
            self.profile.clone(),
            self.bump,
            self.walker.clone(),
            (self.s_m, self.zone),
            PortedGenerated::layout(false),
        );
        ported.live_speed = self.live_speed;
        ported.y.as_mut_slice()[..GENERATED_ACTUATOR].copy_from_slice(&y[..GENERATED_ACTUATOR]);
        ported.y.as_mut_slice()[14..].copy_from_slice(&y[9..]);
        ported
    }
}

impl PortedGenerated {
    /// In static equilibrium on the road under the wheel at `road.offset`, under an external
    /// body when `external_body`.
    pub(super) fn new(road: RoadParameters, bump: BumpParameters, external_body: bool) -> Self {
        Self::at_rest(road, bump, Self::layout(external_body))
    }

    fn layout(external_body: bool) -> Option<Ports> {
        Some(Ports {
            actuator: GENERATED_ACTUATOR,
            top_acceleration: GENERATED_TOP_ACCELERATION,
            external_body,
        })
    }
}

impl<const N: usize, const WK: usize> GeneratedDrive<N, WK>
where
    Const<N>: DimMin<Const<N>, Output = Const<N>>,
{
    /// In static equilibrium on the road under the wheel at `road.offset`.
    fn at_rest(road: RoadParameters, bump: BumpParameters, ports: Option<Ports>) -> Self {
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
        let mut y = SVector::<f64, N>::zeros();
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
        let mut drive = Self::assemble(profile, bump, walker, (s, zone), ports);
        drive.y = y;
        drive
    }

    /// A drive at `position` (in the cell, m; zone) with a zero state and empty tables.
    fn assemble(
        profile: RoadProfile,
        bump: BumpParameters,
        walker: RoadWalker,
        position: (f64, BumpZone),
        ports: Option<Ports>,
    ) -> Self {
        Self {
            ports,
            profile,
            bump,
            walker,
            s_m: position.0,
            zone: position.1,
            y: SVector::zeros(),
            cache: TransitionCache::default(),
            noise_response: None,
            jumps: Vec::with_capacity(8),
            sample_table: None,
            sampled_step: None,
            plant: None,
            last_speed_bits: 0,
            coming: ComingStep::Unsampled,
            live_sampled: None,
            live_speed: true,
        }
    }
}
