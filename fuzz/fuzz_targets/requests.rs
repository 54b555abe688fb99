//! Any bytes as the body of every computing route: parsing and computing
//! must never panic, hang or produce a non-finite number in an answer.
//!
//! Run (nightly): `cargo +nightly fuzz run requests fuzz/corpus/requests`
//! from the repository root; see the README.

#![no_main]

use std::time::{Duration, Instant};

use inbetween::api::{CameraRequest, CoefficientsRequest, EasingRequest, SampleRequest, parse};
use inbetween::compute;
use inbetween::limits::{Deadline, Limits};
use libfuzzer_sys::fuzz_target;

fn finite(xs: &[f64]) {
    assert!(xs.iter().all(|x| x.is_finite()), "a non-finite number in an answer");
}

fuzz_target!(|body: &[u8]| {
    // Small limits keep each input fast; the server's own are larger.
    let limits = Limits {
        max_keyframes: 2_000,
        max_samples: 20_000,
    };
    let deadline = Deadline {
        at: Instant::now() + Duration::from_secs(2),
        limit_ms: 2_000,
    };
    if let Ok(req) = parse::from_slice_limited::<SampleRequest>(body, limits.max_keyframes) {
        if let Ok(sampled) = compute::sample(req, &limits, deadline) {
            let s = &sampled.samples;
            for column in [&s.t, &s.values, &s.d1, &s.d2, &s.arc_length] {
                finite(column);
            }
        }
    }
    if let Ok(req) = parse::from_slice_limited::<CoefficientsRequest>(body, limits.max_keyframes) {
        if let Ok(c) = compute::coefficients(req, &limits) {
            for segment in &c.segments {
                segment.coefficients.iter().for_each(|c| finite(c));
            }
        }
    }
    if let Ok(req) = parse::from_slice_limited::<CameraRequest>(body, limits.max_keyframes) {
        let plan = compute::camera::CameraPlan::new(req, &limits, deadline);
        let mut cursors = compute::camera::CameraCursors::default();
        if let Ok(frames) = plan.and_then(|p| p.chunk(0..p.len(), &mut cursors, deadline.at)) {
            for f in &frames {
                finite(&f.position);
                finite(&f.orientation);
                finite(&[f.fov, f.t]);
            }
        }
    }
    if let Ok(req) = parse::from_slice_limited::<EasingRequest>(body, limits.max_keyframes) {
        if let Ok((x, y)) = compute::easing::easing_samples(&req, &limits) {
            finite(&x);
            finite(&y);
        }
    }
});
