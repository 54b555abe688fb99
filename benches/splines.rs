//! Build + evaluate throughput of the spline methods: 100000 keys, 1000000
//! sorted samples (the forward sweep), values and both derivatives.
//!
//! Run: `cargo bench --bench splines`

use std::hint::black_box;
use std::time::{Duration, Instant};

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use inbetween::curve::cubic_spline::{BoundaryCondition, cubic_spline};
use inbetween::curve::monotone::{MonotoneVariant, monotone_cubic};
use inbetween::curve::quadratic::{QuadraticStart, quadratic_spline};
use inbetween::curve::sampling::{Extrapolate, count_grid, evaluate};
use inbetween::curve::{Curve, Order, Point};

/// The service's allocator (`src/main.rs`), so that the figures are the
/// service's: large answers reuse freed memory instead of faulting in new
/// pages each time.
#[global_allocator]
static ALLOCATOR: mimalloc::MiMalloc = mimalloc::MiMalloc;

const KEYS: usize = 100_000;
const SAMPLES: usize = 1_000_000;

fn keys() -> (Vec<f64>, Vec<Point>) {
    let t: Vec<f64> = (0..KEYS)
        .map(|i| i as f64 * 0.01 + (i % 7) as f64 * 1e-4)
        .collect();
    let v = t
        .iter()
        .map(|&x| [(x * 0.37).sin(), (x * 0.11).cos(), x * 0.01, 0.0])
        .collect();
    (t, v)
}

/// A named way to build a curve.
type Builder<'a> = (&'static str, Box<dyn Fn() -> Box<dyn Curve> + 'a>);

fn bench(c: &mut Criterion) {
    let (t, v) = keys();
    let grid = count_grid(t[0], t[KEYS - 1], SAMPLES);
    let mut group = c.benchmark_group("build_and_evaluate_100k_keys_1m_samples_3d");
    group.sample_size(10);
    group.throughput(Throughput::Elements(SAMPLES as u64));
    let methods: Vec<Builder> = vec![
        (
            "cubic_spline_not_a_knot",
            Box::new(|| Box::new(cubic_spline(&t, &v, 3, BoundaryCondition::NotAKnot))),
        ),
        (
            "cubic_spline_natural",
            Box::new(|| Box::new(cubic_spline(&t, &v, 3, BoundaryCondition::Natural))),
        ),
        (
            "quadratic_spline",
            Box::new(|| Box::new(quadratic_spline(&t, &v, 3, QuadraticStart::Linear))),
        ),
        (
            "monotone_pchip",
            Box::new(|| Box::new(monotone_cubic(&t, &v, 3, MonotoneVariant::Pchip))),
        ),
        (
            "monotone_makima",
            Box::new(|| Box::new(monotone_cubic(&t, &v, 3, MonotoneVariant::Makima))),
        ),
    ];
    for (name, build) in &methods {
        group.bench_function(*name, |b| {
            b.iter(|| {
                let curve = build();
                let out = evaluate(
                    curve.as_ref(),
                    grid.clone(),
                    Order::Second,
                    Extrapolate::Clamp,
                    Instant::now() + Duration::from_secs(3600),
                );
                black_box(out.map(|s| s.values.len()).unwrap_or(0))
            })
        });
    }
    group.finish();

    let mut group = c.benchmark_group("build_only_100k_keys_3d");
    group.sample_size(10);
    group.throughput(Throughput::Elements(KEYS as u64));
    for (name, build) in &methods {
        group.bench_function(*name, |b| b.iter(|| black_box(build().segment_count())));
    }
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
