//! The FMI 2.0 Co-Simulation C ABI, written once for every model of the library: the exported
//! functions, the instance and its state machine, logging through the importer's callback, and
//! the one boundary (`boundary.rs`) that every export enters (its pointers checked by
//! `pointers.rs`, panics caught). All `unsafe` code of the crate lives here. Each model binds
//! its physics to the layer through [`model::Model`] (`quarter_car/`, `vehicle_body.rs`), and
//! `models.rs` lists the models once. Imports run from the exports down to the leaves
//! (`model.rs`, `state.rs`, `pointers.rs`, `failure.rs`, `logging.rs`, `types.rs`); see
//! docs/DESIGN.md.
//!
//! The rule for exports: a function that takes a pointer from the importer (an instance, a
//! state, an array, a string) is `unsafe extern "C"`, with its safety contract in a comment;
//! only `fmi2GetTypesPlatform` and `fmi2GetVersion` are safe.

#![deny(unsafe_op_in_unsafe_fn, clippy::undocumented_unsafe_blocks)]

pub mod boundary;
pub mod component;
pub mod derivatives;
pub mod exports;
pub mod failure;
pub mod fmu_state;
pub mod instance;
pub mod logging;
pub mod model;
pub mod model_exchange;
pub mod models;
pub mod pointers;
pub mod quarter_car;
pub mod road_surface;
pub mod saved_state;
pub mod state;
pub mod types;
pub mod vehicle_body;
