//! The FMI 2.0 Co-Simulation C ABI: the exported functions, the instance and its state
//! machine, logging through the importer's callback, and the one boundary (`boundary.rs`)
//! that checks pointers and catches panics. All `unsafe` code of the crate lives here.

pub mod boundary;
pub mod capabilities;
pub mod exports;
pub mod instance;
pub mod logging;
pub mod settings;
pub mod state;
pub mod types;
