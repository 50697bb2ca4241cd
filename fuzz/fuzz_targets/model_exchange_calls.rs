//! Fuzz target `model_exchange_calls`: the body and its invariants are `tests/fuzzing/mod.rs`.
#![no_main]

#[path = "../../tests/common/mod.rs"]
mod common;
#[path = "../../tests/fuzzing/mod.rs"]
mod fuzzing;

libfuzzer_sys::fuzz_target!(|data: &[u8]| fuzzing::model_exchange_calls(data));
