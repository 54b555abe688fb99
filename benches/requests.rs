//! A request without HTTP: the small request of benches/yardstick (20 keys,
//! 3-D natural cubic spline, 240 samples) from its body to the JSON answer,
//! its parts, and row formatting of the large one (200000 samples) in every
//! representation.
//!
//! Run: `cargo bench --bench requests`

mod common;

use std::hint::black_box;

use common::{body, deadline, plan};
use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use inbetween::api::{SampleRequest, parse};
use inbetween::http::negotiate::Representation;
use inbetween::http::pieces::{RowPieces, SampleJson, SampleRows};
use inbetween::http::stream::Pieces;

/// The service's allocator (`src/main.rs`): large answers reuse freed
/// memory, as in the service, instead of faulting in new pages each time.
#[global_allocator]
static ALLOCATOR: mimalloc::MiMalloc = mimalloc::MiMalloc;

/// All the pieces of an answer, as one body.
fn write(mut pieces: impl Pieces, capacity: usize) -> Vec<u8> {
    let mut out = Vec::with_capacity(capacity);
    let at = deadline().at;
    while pieces.next(at, &mut out).unwrap() {}
    out
}

fn bench(c: &mut Criterion) {
    let small = body(240);
    let mut group = c.benchmark_group("small_request_240_samples_3d");
    group.bench_function("parse", |b| {
        b.iter(|| black_box(parse::from_slice::<SampleRequest>(&small).unwrap()))
    });
    group.bench_function("parse_and_plan", |b| {
        b.iter(|| black_box(plan(&small).len()))
    });
    group.bench_function("body_to_json_answer", |b| {
        b.iter(|| black_box(write(SampleJson::new(plan(&small)), 32 * 1024).len()))
    });
    group.finish();

    let large = body(200_000);
    let mut group = c.benchmark_group("rows_200k_samples_3d");
    group.sample_size(10);
    group.throughput(Throughput::Elements(200_000));
    group.bench_function("json", |b| {
        b.iter(|| black_box(write(SampleJson::new(plan(&large)), 1 << 20).len()))
    });
    for (name, representation) in [
        ("csv", Representation::Csv),
        ("ndjson", Representation::Ndjson),
        ("f32", Representation::Binary),
    ] {
        group.bench_function(name, |b| {
            b.iter(|| {
                let rows = SampleRows {
                    plan: plan(&large),
                    cursors: Default::default(),
                };
                black_box(
                    write(
                        RowPieces::new(rows, representation, Vec::new(), b""),
                        1 << 20,
                    )
                    .len(),
                )
            })
        });
    }
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
