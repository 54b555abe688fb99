//! Properties of the spline methods on pseudo-random data (the maths as a
//! library, no server): interpolation, continuity, shape preservation.
// Loops index keys, values and segments in parallel: ranges read clearer.
#![allow(clippy::needless_range_loop)]

use inbetween::curve::cubic_spline::{BoundaryCondition, cubic_spline};
use inbetween::curve::monotone::{MonotoneVariant, monotone_cubic};
use inbetween::curve::quadratic::{QuadraticStart, quadratic_spline};
use inbetween::curve::{Curve, Order, Point};

/// A small deterministic generator (64-bit LCG, Knuth's constants).
struct Lcg(u64);

impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
}

fn data(seed: u64, n: usize, dim: usize, monotone: bool) -> (Vec<f64>, Vec<Point>) {
    let mut g = Lcg(seed);
    let mut t = Vec::with_capacity(n);
    let mut acc = [0.0; 4];
    let mut values = Vec::with_capacity(n);
    let mut time = g.next() * 3.0 - 1.0;
    for i in 0..n {
        time += 0.05 + g.next() * 2.0;
        t.push(time);
        let mut p = [0.0; 4];
        for d in 0..dim {
            if monotone {
                // Rising, with flat runs now and then.
                if g.next() > 0.25 || i == 0 {
                    acc[d] += g.next() * 5.0;
                }
                p[d] = acc[d];
            } else {
                p[d] = g.next() * 10.0 - 5.0;
            }
        }
        values.push(p);
    }
    (t, values)
}

fn curves(t: &[f64], v: &[Point], dim: usize) -> Vec<(String, Box<dyn Curve>, bool)> {
    let mut out: Vec<(String, Box<dyn Curve>, bool)> = Vec::new();
    for bc in [
        BoundaryCondition::NotAKnot,
        BoundaryCondition::Natural,
        BoundaryCondition::Clamped([0.3; 4], [-1.2; 4]),
    ] {
        out.push((
            format!("cubic {bc:?}"),
            Box::new(cubic_spline(t, v, dim, bc)),
            true,
        ));
    }
    out.push((
        "quadratic".into(),
        Box::new(quadratic_spline(t, v, dim, QuadraticStart::Linear)),
        false,
    ));
    for variant in [
        MonotoneVariant::Pchip,
        MonotoneVariant::FritschCarlson,
        MonotoneVariant::Steffen,
        MonotoneVariant::Akima,
        MonotoneVariant::Makima,
    ] {
        out.push((
            format!("{variant:?}"),
            Box::new(monotone_cubic(t, v, dim, variant)),
            false,
        ));
    }
    out
}

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol * (1.0 + b.abs())
}

#[test]
fn pass_through_every_key_and_join_smoothly() {
    for seed in 0..20u64 {
        let n = 2 + (seed as usize * 7) % 40;
        let dim = 1 + seed as usize % 4;
        let (t, v) = data(seed, n, dim, false);
        for (name, c, c2) in curves(&t, &v, dim) {
            for i in 0..n {
                let seg = i.min(n - 2);
                let j = c.evaluate(seg, t[i], Order::Value);
                for d in 0..dim {
                    assert!(
                        close(j.value[d], v[i][d], 1e-12),
                        "{name} seed {seed}: key {i}"
                    );
                }
            }
            for i in 1..n - 1 {
                let left = c.evaluate(i - 1, t[i], Order::Second);
                let right = c.evaluate(i, t[i], Order::Second);
                for d in 0..dim {
                    assert!(
                        close(left.value[d], right.value[d], 1e-12),
                        "{name}: C0 at {i}"
                    );
                    assert!(
                        close(left.d1[d], right.d1[d], 1e-9),
                        "{name} seed {seed}: C1 at {i}"
                    );
                    if c2 {
                        assert!(
                            close(left.d2[d], right.d2[d], 1e-9),
                            "{name} seed {seed}: C2 at {i}: {} vs {}",
                            left.d2[d],
                            right.d2[d]
                        );
                    }
                }
            }
        }
    }
}

#[test]
fn periodic_spline_is_c2_across_the_wrap() {
    for seed in 0..10u64 {
        let n = 4 + seed as usize * 3;
        let (t, mut v) = data(seed + 100, n, 2, false);
        v[n - 1] = v[0];
        let c = cubic_spline(&t, &v, 2, BoundaryCondition::Periodic);
        let start = c.evaluate(0, t[0], Order::Second);
        let end = c.evaluate(n - 2, t[n - 1], Order::Second);
        for d in 0..2 {
            assert!(close(start.d1[d], end.d1[d], 1e-9), "seed {seed}");
            assert!(close(start.d2[d], end.d2[d], 1e-9), "seed {seed}");
        }
    }
}

#[test]
fn monotone_variants_never_overshoot_monotone_data() {
    for seed in 0..20u64 {
        let n = 2 + (seed as usize * 5) % 30;
        let (t, v) = data(seed + 1000, n, 3, true);
        for variant in [
            MonotoneVariant::Pchip,
            MonotoneVariant::FritschCarlson,
            MonotoneVariant::Steffen,
        ] {
            let c = monotone_cubic(&t, &v, 3, variant);
            for seg in 0..n - 1 {
                for k in 0..=64 {
                    let time = t[seg] + (t[seg + 1] - t[seg]) * k as f64 / 64.0;
                    let j = c.evaluate(seg, time, Order::Value);
                    for d in 0..3 {
                        let (lo, hi) = (v[seg][d].min(v[seg + 1][d]), v[seg][d].max(v[seg + 1][d]));
                        let slack = 1e-12 * (1.0 + hi.abs());
                        assert!(
                            j.value[d] >= lo - slack && j.value[d] <= hi + slack,
                            "{variant:?} seed {seed} seg {seg}: {} outside [{lo}, {hi}]",
                            j.value[d]
                        );
                        if lo == hi {
                            assert!(
                                (j.value[d] - lo).abs() <= slack,
                                "{variant:?}: flat run not flat"
                            );
                        }
                    }
                }
            }
        }
    }
}
