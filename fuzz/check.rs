//! The checks of one fuzz input, shared by the fuzz target
//! (`fuzz_targets/requests.rs`) and the corpus replay that `cargo test`
//! runs (`tests/fuzz_corpus.rs`): any bytes as the body of every computing
//! route; parsing and computing must never panic, hang or produce a
//! non-finite number in an answer.

use std::time::{Duration, Instant};

use inbetween::api::clip::AnimationRequest;
use inbetween::api::{CameraRequest, CoefficientsRequest, EasingRequest, SampleRequest, parse};
use inbetween::compute;
use inbetween::compute::clip::ClipPlan;
use inbetween::limits::{Deadline, Limits};

fn finite(xs: &[f64]) {
    assert!(
        xs.iter().all(|x| x.is_finite()),
        "a non-finite number in an answer"
    );
}

/// Runs `body` through every computing route's parse and compute.
pub fn check(body: &[u8]) {
    // Small limits keep each input fast; the server's own are larger.
    let limits = Limits {
        max_keyframes: 2_000,
        max_samples: 20_000,
        max_queries: 100,
        max_tracks: 20,
    };
    let deadline = Deadline {
        at: Instant::now() + Duration::from_secs(2),
        limit_ms: 2_000,
    };
    let most = limits.max_keyframes;
    if let Ok(req) = parse::from_slice_limited::<SampleRequest>(body, most)
        && let Ok(sampled) = compute::sample(req, &limits, deadline)
    {
        let s = &sampled.samples;
        for column in [&s.t, &s.time, &s.values, &s.d1, &s.d2, &s.arc_length] {
            finite(column);
        }
    }
    if let Ok(req) = parse::from_slice_limited::<CoefficientsRequest>(body, most)
        && let Ok(c) = compute::coefficients(req, &limits)
    {
        for segment in &c.segments {
            segment.coefficients.iter().for_each(|c| finite(c));
        }
    }
    if let Ok(req) = parse::from_slice_limited::<CameraRequest>(body, most) {
        let plan = compute::camera::CameraPlan::new(req, &limits, deadline);
        let mut cursors = compute::camera::CameraCursors::default();
        if let Ok(frames) = plan.and_then(|p| p.chunk(0..p.len(), &mut cursors, deadline.at)) {
            for f in &frames {
                finite(&f.position);
                finite(&f.orientation);
                finite(&[f.fov, f.t, f.time.unwrap_or(0.0)]);
            }
        }
    }
    if let Ok(req) = parse::from_slice_limited::<AnimationRequest>(body, most)
        && let Ok(clip) = ClipPlan::new(req, &limits, deadline).and_then(|plan| plan.run())
    {
        finite(&clip.times);
        for track in &clip.tracks {
            for column in [&track.values, &track.d1, &track.d2] {
                finite(column);
            }
        }
    }
    if let Ok(req) = parse::from_slice_limited::<EasingRequest>(body, most)
        && let Ok((x, y)) = compute::easing::easing_samples(&req, &limits)
    {
        finite(&x);
        finite(&y);
    }
}
