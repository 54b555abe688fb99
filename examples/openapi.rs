//! Writes the generated part of `openapi.yaml` (everything after the marker
//! line in `components.schemas`) from the types and the method registry.
//!
//! Run: `cargo run --example openapi` (then commit the file; a test fails
//! while the committed document differs from what this writes).

use std::process::ExitCode;

fn main() -> ExitCode {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/openapi.yaml");
    let current = match std::fs::read_to_string(path) {
        Ok(text) => text,
        Err(e) => {
            eprintln!("cannot read {path}: {e}");
            return ExitCode::FAILURE;
        }
    };
    let Some(next) = inbetween::openapi::regenerate(&current) else {
        eprintln!(
            "{path} has no marker line: {:?}",
            inbetween::openapi::MARKER
        );
        return ExitCode::FAILURE;
    };
    if next == current {
        println!("{path} is up to date");
        return ExitCode::SUCCESS;
    }
    if let Err(e) = std::fs::write(path, next) {
        eprintln!("cannot write {path}: {e}");
        return ExitCode::FAILURE;
    }
    println!("{path} rewritten");
    ExitCode::SUCCESS
}
