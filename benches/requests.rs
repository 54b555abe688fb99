//! A request without HTTP: the small request of ../shared/bench (20 keys,
//! 3-D natural cubic spline, 240 samples) from its body to the JSON answer,
//! its parts, and row formatting of the large one (200000 samples) in every
//! representation.
//!
//! Run: `cargo bench --bench requests`

use std::hint::black_box;
use std::time::{Duration, Instant};

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use inbetween::api::{SampleRequest, parse};
use inbetween::compute::{Deadline, Limits, SamplePlan};
use inbetween::http::pieces::{RowPieces, SampleJson, SampleRows};
use inbetween::http::represent::Representation;
use inbetween::http::stream::Pieces;
use serde_json::json;

/// The service's allocator (`src/main.rs`): large answers reuse freed
/// memory, as in the service, instead of faulting in new pages each time.
#[global_allocator]
static ALLOCATOR: mimalloc::MiMalloc = mimalloc::MiMalloc;

fn body(samples: u64) -> Vec<u8> {
    let keys: Vec<_> = (0..20)
        .map(|i| {
            let i = i as f64;
            json!({"t": i * 0.5, "value": [i.sin() * 5.0, (i * 0.7).cos() * 3.0, i * 0.4]})
        })
        .collect();
    json!({"method": "cubic_spline", "params": {"bc": "natural"}, "keyframes": keys,
           "samples": {"count": samples}})
    .to_string()
    .into_bytes()
}

fn deadline() -> Deadline {
    Deadline {
        at: Instant::now() + Duration::from_secs(3600),
        limit_ms: 3_600_000,
    }
}

fn plan(body: &[u8]) -> SamplePlan {
    let req: SampleRequest = parse::from_slice(body).unwrap();
    SamplePlan::new(req, &Limits::default(), deadline()).unwrap()
}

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
