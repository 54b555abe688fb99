//! Arc-length sampling cost: a 1000-key 3-D centripetal Catmull-Rom path,
//! 100000 samples evenly in distance (table + inversions + evaluation).
//!
//! Run: `cargo bench --bench arc_length`

use std::hint::black_box;
use std::time::{Duration, Instant};

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use inbetween::api::SampleRequest;
use inbetween::compute::{Deadline, Limits, sample};
use serde_json::json;

fn request(parameterization: &str) -> SampleRequest {
    let keys: Vec<_> = (0..1000)
        .map(|i| {
            let t = i as f64 * 0.1;
            json!({"t": t, "value": [t.sin() * 5.0, (t * 0.7).cos() * 3.0, t]})
        })
        .collect();
    serde_json::from_value(json!({
        "method": "catmull_rom", "params": {"alpha": 0.5}, "keyframes": keys,
        "samples": {"count": 100_000}, "parameterization": parameterization
    }))
    .expect("a valid request")
}

fn bench(c: &mut Criterion) {
    let mut group = c.benchmark_group("sample_1000_keys_100k_points_3d");
    group.sample_size(10);
    group.throughput(Throughput::Elements(100_000));
    let deadline = || Deadline {
        at: Instant::now() + Duration::from_secs(3600),
        limit_ms: 3_600_000,
    };
    for parameterization in ["arc_length", "time"] {
        let req = request(parameterization);
        group.bench_function(parameterization, |b| {
            b.iter(|| {
                black_box(
                    sample(req.clone(), &Limits::default(), deadline()).map(|s| s.samples.len()),
                )
            })
        });
    }
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
