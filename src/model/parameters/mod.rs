//! Model parameters with their validity rules. Names in errors are the contract's names
//! (`m1`, `road.n1`, ...), which are also the paper's symbols.
//!
//! `validation.rs` holds the rules and the refusal they give; `suspension.rs` the corner's
//! parameters, `road.rs` the road's and the bump's; `modes.rs` the corner's modes, which are
//! states of a run, not parameters, but are carried with the suspension they select.

mod modes;
mod road;
mod suspension;
mod validation;

pub use modes::{DamperStroke, Modes, StopContact, TireContact, TwoModes};
pub use road::{BumpParameters, RoadClass, RoadParameters};
pub use suspension::{StopParameters, SuspensionParameters};
pub use validation::*;
