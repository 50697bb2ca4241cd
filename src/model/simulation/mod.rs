//! A running quarter car: the suspension stepped exactly together with its road.
//!
//! How a step flows, room by room: `car.rs` holds the running car (the drive, the Wk filter,
//! the clock); `step.rs` schedules a step on the clock (its samples, its pieces); each piece
//! goes to the drive (`drive::RoadDrive`, dispatched in `dispatch.rs`: the external input `zg`
//! or `road.velocity` in `external.rs`, the generated ISO 8608 road with the bump in
//! `generated.rs` on the road's `cursor.rs`), which advances in its modes across the corner's
//! switches (`switches/`: the levels, the advance, the search, the cubic); `observe.rs`
//! reads the outputs and samples. Model Exchange's equations of the same car are
//! `continuous/`.

mod car;
pub mod continuous;
mod corner;
mod cursor;
mod dispatch;
mod drive;
mod external;
mod generated;
mod generated_events;
mod layout;
mod live_speed;
mod measured;
mod observe;
mod plant;
mod step;
mod switches;
mod tables;
mod values;

pub use car::{Simulation, Track};
pub use values::{Coupling, Inputs, Outputs, Ramp, RoadSource};
