//! Any bytes as the body of every computing route: parsing and computing
//! must never panic, hang or produce a non-finite number in an answer
//! (the checks: `../check.rs`, which `cargo test` also runs over the corpus).
//!
//! Run (nightly): `cargo +nightly fuzz run requests fuzz/corpus/requests`
//! from the repository root; see the README.

#![no_main]

#[path = "../check.rs"]
mod check;

use libfuzzer_sys::fuzz_target;

fuzz_target!(|body: &[u8]| check::check(body));
