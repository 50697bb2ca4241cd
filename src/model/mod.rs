//! The physics, in pure Rust with no FFI. The quarter car (QuarterCar.fmu) is the files here:
//! validated parameters, its state space, exact stepping by matrix exponential, and the ISO 8608
//! road generator. The vehicle's rigid body (VehicleBody.fmu) is `vehicle_body/`; it shares the
//! comfort filter, the clock with its statistics, the input ramps and the codec.

#![forbid(unsafe_code)]

pub mod clock;
pub mod codec;
pub mod comfort;
pub mod covariance;
pub mod exact;
pub mod journal;
pub mod outputs;
pub mod parameters;
pub mod ramp;
pub mod rest;
pub mod road;
pub mod simulation;
pub mod statistics;
pub mod suspension;
pub mod track;
pub mod vehicle_body;

pub use journal::{Happening, Journal, Occurrence};
pub use outputs::View;
pub use parameters::{
    BumpParameters, ParameterError, RoadClass, RoadParameters, StopParameters, SuspensionParameters,
};
pub use road::{NoiseStream, RoadProfile, RoadWalker};
pub use simulation::{Coupling, Inputs, Outputs, Ramp, RoadSource, Simulation, Track};
pub use statistics::{Events, SamplingPlan, Statistics};
