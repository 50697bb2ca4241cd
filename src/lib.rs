//! QuarterCar.fmu: an FMI 2.0 Co-Simulation unit of the two-degree-of-freedom quarter-car model
//! of Li et al., "Simulation of Vibration Characteristics of the Front MacPherson Suspension of a
//! Sightseeing Vehicle".
//!
//! - [`contract`]: the variable table generated from `modelDescription/modelDescription.xml`.
//! - [`fmi2`]: the C ABI (all `unsafe` lives there).
//! - [`model`]: the physics in pure Rust, usable and testable without an FMU.

pub mod contract;
pub mod fmi2;
pub mod model;
