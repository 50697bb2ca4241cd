//! One function per output of VehicleBody's contract, named after the variable
//! (`frontLeft.velocity` is [`front_left_velocity`]). `build.rs` generates the enums at the
//! end of this file from the contract, each variant evaluated by its function here.
//!
//! Every "state" output is linear in (position, velocity, acceleration, filter states), so
//! evaluated on their time derivatives it gives the output's derivative, and on the
//! accelerations of a force seed alone its direct feedthrough of the forces.

use super::body::{dot, BodyParameters, Generalized, CORNERS};
use crate::model::comfort::{WkFilter, WK_STATES};
// VehicleBody has no analytic output: its (empty) enum is still evaluated on this type.
use crate::model::covariance::StationaryRms;
use crate::model::statistics::Statistics;

/// What the "state" outputs are computed from, at one instant (or their time derivatives).
#[derive(Debug, Clone, Copy)]
pub struct View<'a> {
    /// The body's parameters.
    pub body: &'a BodyParameters,
    /// The ISO 2631-1 Wk filter.
    pub wk: &'a WkFilter,
    /// Heave (m), pitch and roll (rad).
    pub position: Generalized,
    /// Their rates.
    pub velocity: Generalized,
    /// Their accelerations (of the corner forces).
    pub acceleration: Generalized,
    /// The seat's Wk filter states.
    pub w: [f64; WK_STATES],
}

/// The row of corner `corner` (0..4: front left, front right, rear left, rear right).
fn corner(view: &View, corner: usize) -> Generalized {
    debug_assert!(corner < CORNERS);
    BodyParameters::point_row(view.body.corner_positions()[corner])
}

/// Velocity at the front left top mount, m/s.
pub fn front_left_velocity(view: &View) -> f64 {
    dot(&corner(view, 0), &view.velocity)
}

/// Velocity at the front right top mount, m/s.
pub fn front_right_velocity(view: &View) -> f64 {
    dot(&corner(view, 1), &view.velocity)
}

/// Velocity at the rear left top mount, m/s.
pub fn rear_left_velocity(view: &View) -> f64 {
    dot(&corner(view, 2), &view.velocity)
}

/// Velocity at the rear right top mount, m/s.
pub fn rear_right_velocity(view: &View) -> f64 {
    dot(&corner(view, 3), &view.velocity)
}

/// Displacement at the front left top mount, m.
pub fn front_left_displacement(view: &View) -> f64 {
    dot(&corner(view, 0), &view.position)
}

/// Displacement at the front right top mount, m.
pub fn front_right_displacement(view: &View) -> f64 {
    dot(&corner(view, 1), &view.position)
}

/// Displacement at the rear left top mount, m.
pub fn rear_left_displacement(view: &View) -> f64 {
    dot(&corner(view, 2), &view.position)
}

/// Displacement at the rear right top mount, m.
pub fn rear_right_displacement(view: &View) -> f64 {
    dot(&corner(view, 3), &view.position)
}

/// Heave, m.
pub fn heave(view: &View) -> f64 {
    view.position[0]
}

/// Pitch, rad.
pub fn pitch(view: &View) -> f64 {
    view.position[1]
}

/// Roll, rad.
pub fn roll(view: &View) -> f64 {
    view.position[2]
}

/// Heave velocity, m/s.
pub fn heave_velocity(view: &View) -> f64 {
    view.velocity[0]
}

/// Pitch rate, rad/s.
pub fn pitch_rate(view: &View) -> f64 {
    view.velocity[1]
}

/// Roll rate, rad/s.
pub fn roll_rate(view: &View) -> f64 {
    view.velocity[2]
}

/// Heave acceleration, m/s².
pub fn heave_acceleration(view: &View) -> f64 {
    view.acceleration[0]
}

/// Pitch acceleration, rad/s².
pub fn pitch_acceleration(view: &View) -> f64 {
    view.acceleration[1]
}

/// Roll acceleration, rad/s².
pub fn roll_acceleration(view: &View) -> f64 {
    view.acceleration[2]
}

/// Vertical acceleration at the seat, m/s².
pub fn seat_acceleration(view: &View) -> f64 {
    dot(&view.body.seat_row(), &view.acceleration)
}

/// The seat acceleration weighted by Wk, m/s².
pub fn comfort_weighted_acceleration(view: &View) -> f64 {
    view.wk.output(&view.w)
}

/// aw, m/s².
pub fn comfort_weighted_rms(statistics: &Statistics) -> f64 {
    statistics.weighted_rms()
}

/// VDV, m/s^1.75.
pub fn comfort_vdv(statistics: &Statistics) -> f64 {
    statistics.vibration_dose_value()
}

/// The Annex C band of aw (1..6).
pub fn comfort_class(statistics: &Statistics) -> i32 {
    statistics.comfort_class()
}

/// Samples taken.
pub fn stats_sample_count(statistics: &Statistics) -> i32 {
    i32::try_from(statistics.sample_count()).unwrap_or(i32::MAX)
}

include!(concat!(env!("OUT_DIR"), "/VehicleBody/outputs.rs"));
