//! The fuzz corpus (`fuzz/corpus/requests`, with every input that ever
//! crashed the target kept there), replayed through the fuzz target's own
//! checks as an ordinary test: no panic, no non-finite number in an answer.

#[path = "../fuzz/check.rs"]
mod check;

#[test]
fn the_fuzz_corpus_replays_clean() {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/fuzz/corpus/requests");
    let mut inputs: Vec<_> = std::fs::read_dir(dir)
        .expect("the corpus folder")
        .map(|e| e.expect("a corpus entry").path())
        .collect();
    inputs.sort();
    assert!(inputs.len() >= 8, "only {} corpus inputs", inputs.len());
    for path in &inputs {
        let body = std::fs::read(path).expect("a corpus input");
        let replayed = std::panic::catch_unwind(|| check::check(&body));
        assert!(replayed.is_ok(), "{} fails the fuzz checks", path.display());
    }
}
