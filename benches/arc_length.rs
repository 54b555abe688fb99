//! Arc-length sampling cost: a 3-D centripetal Catmull-Rom path of 1000 keys
//! sampled 100000 times, and of 100000 keys (the keyframe limit) sampled
//! 1000000 times (the sample limit), evenly in distance (table + inversions
//! + evaluation) against evenly in time.
//!
//! Run: `cargo bench --bench arc_length`

use std::hint::black_box;
use std::time::{Duration, Instant};

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use inbetween::api::SampleRequest;
use inbetween::compute::sample;
use inbetween::limits::{Deadline, Limits};
use serde_json::json;

/// The service's allocator (`src/main.rs`), as in the service.
#[global_allocator]
static ALLOCATOR: mimalloc::MiMalloc = mimalloc::MiMalloc;

fn request(parameterization: &str, keys: usize, samples: usize) -> SampleRequest {
    let keys: Vec<_> = (0..keys)
        .map(|i| {
            let t = i as f64 * 0.1;
            json!({"t": t, "value": [t.sin() * 5.0, (t * 0.7).cos() * 3.0, t]})
        })
        .collect();
    serde_json::from_value(json!({
        "method": "catmull_rom", "params": {"alpha": 0.5}, "keyframes": keys,
        "samples": {"count": samples}, "parameterization": parameterization
    }))
    .expect("a valid request")
}

fn bench(c: &mut Criterion) {
    let deadline = || Deadline {
        at: Instant::now() + Duration::from_secs(3600),
        limit_ms: 3_600_000,
    };
    for (keys, samples) in [(1000, 100_000), (100_000, 1_000_000)] {
        let name = format!("sample_{keys}_keys_{samples}_points_3d");
        let mut group = c.benchmark_group(name);
        group.sample_size(10);
        group.throughput(Throughput::Elements(samples as u64));
        for parameterization in ["arc_length", "time"] {
            let req = request(parameterization, keys, samples);
            group.bench_function(parameterization, |b| {
                b.iter(|| {
                    black_box(
                        sample(req.clone(), &Limits::default(), deadline())
                            .map(|s| s.samples.len()),
                    )
                })
            });
        }
        group.finish();
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
