//! One function per output of the contract, named after the variable (`stats.sampleCount` is
//! [`stats_sample_count`]). `build.rs` generates the enums at the end of this file from the
//! contract, one variant per output, each evaluated by its function here: adding an output is
//! its `ScalarVariable` and its function.
//!
//! A "state" output is linear in the model's state and the road, so evaluated on the time
//! derivatives of both it gives the output's derivative, and on a unit road with no state its
//! direct feedthrough of `zg`.

use super::comfort::{WkFilter, WK_STATES};
use super::covariance::StationaryRms;
use super::parameters::SuspensionParameters;
use super::statistics::Statistics;
use super::suspension::{
    BODY_DISPLACEMENT, BODY_VELOCITY, STATES, WHEEL_DISPLACEMENT, WHEEL_VELOCITY,
};

/// What the "state" outputs are computed from: the suspension state, the comfort filter's
/// states and the road, at one instant (or their time derivatives).
#[derive(Debug, Clone, Copy)]
pub struct View<'a> {
    /// The suspension parameters.
    pub suspension: &'a SuspensionParameters,
    /// The ISO 2631-1 Wk filter.
    pub wk: &'a WkFilter,
    /// `[z2', z2, z1', z1]`, m/s and m.
    pub x: [f64; STATES],
    /// The Wk filter's states.
    pub w: [f64; WK_STATES],
    /// The road displacement `zg` under the tire, m.
    pub road_m: f64,
    /// `road.offset` plus the distance travelled, m.
    pub road_position_m: f64,
    /// The actuator force between body and wheel, N.
    pub actuator_n: f64,
    /// Whether the sprung mass is this FMU's (false with an external body, whose
    /// accelerations are not this FMU's to know: those outputs read 0).
    pub body_outputs: bool,
    /// With the tire in flight, its dynamic load: the static load in a view of values, 0 in
    /// a view of derivatives (it is constant in flight). `None` on the road.
    pub flight_load_n: Option<f64>,
}

impl View<'_> {
    /// This view as one of time derivatives or directions (the constant flight load is 0
    /// there).
    pub fn of_derivatives(self) -> Self {
        Self {
            flight_load_n: self.flight_load_n.map(|_| 0.0),
            ..self
        }
    }
}

/// `z2''`, m/s²: the strut's force over the sprung mass (0 with an external body).
pub fn body_acceleration(view: &View) -> f64 {
    if !view.body_outputs {
        return 0.0;
    }
    strut_force(view) / view.suspension.sprung_mass_kg
}

/// The strut's dynamic force on the body, upward, N: `-ks (z_top - z1) - c (v_top - v1) + u`.
pub fn strut_force(view: &View) -> f64 {
    view.suspension.strut_force(&view.x, view.actuator_n)
}

/// Displacement of the strut's top mount, m (the body's `z2` with the own body).
pub fn strut_top_displacement(view: &View) -> f64 {
    view.x[BODY_DISPLACEMENT]
}

/// `z2 - z1`, m.
pub fn suspension_deflection(view: &View) -> f64 {
    view.suspension.suspension_deflection(&view.x)
}

/// `kw (z1 - zg)` on the road, the static load in flight, N.
pub fn tire_dynamic_load(view: &View) -> f64 {
    view.flight_load_n
        .unwrap_or_else(|| view.suspension.tire_dynamic_load(&view.x, view.road_m))
}

/// The `zg` in effect, m.
pub fn road_displacement(view: &View) -> f64 {
    view.road_m
}

/// Wheel displacement, m.
pub fn z1(view: &View) -> f64 {
    view.x[WHEEL_DISPLACEMENT]
}

/// Body displacement, m.
pub fn z2(view: &View) -> f64 {
    view.x[BODY_DISPLACEMENT]
}

/// Wheel velocity, m/s.
pub fn v1(view: &View) -> f64 {
    view.x[WHEEL_VELOCITY]
}

/// Body velocity, m/s.
pub fn v2(view: &View) -> f64 {
    view.x[BODY_VELOCITY]
}

/// `road.offset` plus the distance travelled, m.
pub fn road_position(view: &View) -> f64 {
    view.road_position_m
}

/// Wk-weighted body acceleration, m/s² (0 with an external body).
pub fn comfort_weighted_acceleration(view: &View) -> f64 {
    if !view.body_outputs {
        return 0.0;
    }
    view.wk.output(&view.w)
}

/// Mean of |body acceleration| over the samples, m/s².
pub fn stats_body_acceleration_mean(statistics: &Statistics) -> f64 {
    statistics.body_acceleration.mean_abs()
}

/// Standard deviation of |body acceleration|, m/s².
pub fn stats_body_acceleration_std(statistics: &Statistics) -> f64 {
    statistics.body_acceleration.std_abs()
}

/// Maximum of |body acceleration|, m/s².
pub fn stats_body_acceleration_max(statistics: &Statistics) -> f64 {
    statistics.body_acceleration.max_abs()
}

/// RMS of the body acceleration, m/s².
pub fn stats_body_acceleration_rms(statistics: &Statistics) -> f64 {
    statistics.body_acceleration.rms()
}

/// Mean of |suspension deflection|, m.
pub fn stats_suspension_deflection_mean(statistics: &Statistics) -> f64 {
    statistics.suspension_deflection.mean_abs()
}

/// Standard deviation of |suspension deflection|, m.
pub fn stats_suspension_deflection_std(statistics: &Statistics) -> f64 {
    statistics.suspension_deflection.std_abs()
}

/// Maximum of |suspension deflection|, m.
pub fn stats_suspension_deflection_max(statistics: &Statistics) -> f64 {
    statistics.suspension_deflection.max_abs()
}

/// RMS of the suspension deflection, m.
pub fn stats_suspension_deflection_rms(statistics: &Statistics) -> f64 {
    statistics.suspension_deflection.rms()
}

/// Mean of |tire dynamic load|, N.
pub fn stats_tire_dynamic_load_mean(statistics: &Statistics) -> f64 {
    statistics.tire_dynamic_load.mean_abs()
}

/// Standard deviation of |tire dynamic load|, N.
pub fn stats_tire_dynamic_load_std(statistics: &Statistics) -> f64 {
    statistics.tire_dynamic_load.std_abs()
}

/// Maximum of |tire dynamic load|, N.
pub fn stats_tire_dynamic_load_max(statistics: &Statistics) -> f64 {
    statistics.tire_dynamic_load.max_abs()
}

/// RMS of the tire dynamic load, N.
pub fn stats_tire_dynamic_load_rms(statistics: &Statistics) -> f64 {
    statistics.tire_dynamic_load.rms()
}

/// Samples taken so far (saturating at `i32::MAX`).
pub fn stats_sample_count(statistics: &Statistics) -> i32 {
    i32::try_from(statistics.sample_count()).unwrap_or(i32::MAX)
}

/// ISO 2631-1 weighted RMS `aw`, m/s².
pub fn comfort_weighted_rms(statistics: &Statistics) -> f64 {
    statistics.weighted_rms()
}

/// ISO 2631-1 vibration dose value, m/s^1.75.
pub fn comfort_vdv(statistics: &Statistics) -> f64 {
    statistics.vibration_dose_value()
}

/// ISO 2631-1 Annex C comfort band of `aw`, 1 to 6 (0 with an external body).
pub fn comfort_class(statistics: &Statistics) -> i32 {
    if !statistics.plan.body_outputs {
        return 0;
    }
    statistics.comfort_class()
}

/// Episodes of the tire leaving the road.
pub fn tire_lift_off_count(statistics: &Statistics) -> i32 {
    statistics.lift_off_count
}

/// Time the wheel spent in flight, s.
pub fn tire_flight_time(statistics: &Statistics) -> f64 {
    statistics.flight_time_s
}

/// Episodes of the suspension travel limit exceeded.
pub fn suspension_limit_hits(statistics: &Statistics) -> i32 {
    statistics.limit_hits
}

/// Stationary RMS body acceleration, m/s².
pub fn analytic_body_acceleration_rms(rms: &StationaryRms) -> f64 {
    rms.body_acceleration
}

/// Stationary RMS suspension deflection, m.
pub fn analytic_suspension_deflection_rms(rms: &StationaryRms) -> f64 {
    rms.suspension_deflection
}

/// Stationary RMS tire dynamic load, N.
pub fn analytic_tire_dynamic_load_rms(rms: &StationaryRms) -> f64 {
    rms.tire_dynamic_load
}

/// Stationary RMS road displacement, m.
pub fn analytic_road_rms(rms: &StationaryRms) -> f64 {
    rms.road_displacement
}

/// Stationary Wk-weighted RMS acceleration, m/s².
pub fn analytic_weighted_rms(rms: &StationaryRms) -> f64 {
    rms.weighted_acceleration
}

include!(concat!(env!("OUT_DIR"), "/QuarterCar/outputs.rs"));
