//! What the request benches and `examples/harness.rs` share: the
//! yardstick's small body of benches/yardstick (20 keys, 3-D natural cubic
//! spline) at any sample count, a deadline that never passes, and its plan.

use std::time::{Duration, Instant};

use inbetween::api::{SampleRequest, parse};
use inbetween::compute::SamplePlan;
use inbetween::limits::{Deadline, Limits};
use serde_json::json;

/// The yardstick's keys and method with `samples` samples.
pub fn body(samples: u64) -> Vec<u8> {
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

/// An hour from now.
pub fn deadline() -> Deadline {
    Deadline {
        at: Instant::now() + Duration::from_secs(3600),
        limit_ms: 3_600_000,
    }
}

/// `body` parsed and planned.
pub fn plan(body: &[u8]) -> SamplePlan {
    let req: SampleRequest = parse::from_slice(body).expect("a valid body");
    SamplePlan::new(req, &Limits::default(), deadline()).expect("a servable body")
}
