//! Replays the committed fuzz corpora (`fuzz/corpus/<target>/`) through the fuzz targets'
//! bodies on the stable toolchain, against the packaged library: a regression check of every
//! input the fuzzer kept, not a campaign (`./scripts/fuzz` runs those).

mod common;
mod fuzzing;

use std::path::PathBuf;

fn replay(target: &str, body: fn(&[u8])) {
    let folder = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("fuzz")
        .join("corpus")
        .join(target);
    let mut inputs: Vec<PathBuf> = std::fs::read_dir(&folder)
        .unwrap_or_else(|e| panic!("{}: {e}", folder.display()))
        .map(|entry| entry.expect("a corpus entry").path())
        .collect();
    inputs.sort();
    assert!(
        !inputs.is_empty(),
        "{} holds no inputs: the corpus is committed with the targets",
        folder.display()
    );
    for input in &inputs {
        let data = std::fs::read(input).expect("read a corpus input");
        let outcome = std::panic::catch_unwind(|| body(&data));
        assert!(
            outcome.is_ok(),
            "{target}: the input {} fails (reproduce: cargo +nightly fuzz run {target} {})",
            input.display(),
            input.display()
        );
    }
    eprintln!("{target}: {} inputs replayed", inputs.len());
}

#[test]
fn deserialize_state_corpus_replays() {
    replay("deserialize_state", fuzzing::deserialize_state);
}

#[test]
fn call_sequence_corpus_replays() {
    replay("call_sequence", fuzzing::call_sequence);
}

#[test]
fn contract_checker_corpus_replays() {
    replay("contract_checker", fuzzing::contract_checker);
}

#[test]
fn body_calls_corpus_replays() {
    replay("body_calls", fuzzing::body_calls);
}

#[test]
fn model_exchange_calls_corpus_replays() {
    replay("model_exchange_calls", fuzzing::model_exchange_calls);
}
