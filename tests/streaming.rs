//! Large JSON answers are streamed: the document is byte for byte the one
//! the buffered writer makes, and an error mid-way leaves a body that does
//! not look complete.

mod common;

use common::start;
use inbetween::api::{SampleRequest, parse};
use inbetween::compute;
use inbetween::http::handlers::sample_json;
use inbetween::limits::{Deadline, Limits};
use serde_json::{Value, json};
use std::time::{Duration, Instant};

/// The buffered writer's document for `body`.
fn buffered(body: &Value) -> Vec<u8> {
    let req: SampleRequest = parse::from_slice(body.to_string().as_bytes()).unwrap();
    let deadline = Deadline {
        at: Instant::now() + Duration::from_secs(600),
        limit_ms: 600_000,
    };
    sample_json(&compute::sample(req, &Limits::default(), deadline).unwrap()).unwrap()
}

#[tokio::test]
async fn streamed_json_is_byte_identical_to_the_buffered_document() {
    let s = start().await;
    let keys: Vec<Value> = (0..50)
        .map(|i| {
            let t = i as f64 * 0.37;
            json!({"t": t, "value": [t.sin() * 3.0, (0.7 * t).cos(), t * 0.1]})
        })
        .collect();
    let bodies = [
        json!({"method": "cubic_spline", "keyframes": keys, "samples": {"count": 30_001}, "derivatives": 2}),
        json!({"method": "catmull_rom", "params": {"alpha": 0.5}, "keyframes": keys, "samples": {"count": 20_000},
               "parameterization": "arc_length", "derivatives": 1, "easing": "ease_in_out_cubic"}),
        json!({"method": "composite_bezier", "keyframes": keys, "samples": {"fps": 2000}, "include_arc_length": true}),
        json!({"method": "bspline", "keyframes": keys.iter().map(|k| json!({"value": k["value"]})).collect::<Vec<_>>(),
               "samples": {"count": 12_345}, "derivatives": 2}),
        json!({"method": "linear", "keyframes": [{"t": 0, "value": 0}, {"t": 1, "value": 1}], "samples": {"count": 9}}),
        json!({"method": "linear", "keyframes": [{"t": 0, "value": 0}, {"t": 1, "value": 1}], "samples": {"count": 9},
               "easing": "ease_in_quad", "derivatives": 1}),
    ];
    for body in &bodies {
        let want = buffered(body);
        let got = s
            .client
            .post(s.url("/v1/sample"))
            .json(body)
            .send()
            .await
            .unwrap()
            .bytes()
            .await
            .unwrap();
        assert!(got.len() > 100, "{body}");
        assert!(
            got.as_ref() == want.as_slice(),
            "{} of {} bytes differ for {}",
            got.iter().zip(&want).filter(|(a, b)| a != b).count(),
            want.len(),
            body["method"]
        );
    }
}

#[tokio::test]
async fn an_error_mid_way_cuts_the_json_body() {
    let s = start().await;
    // The last time extends a polynomial to an overflow, far past the first
    // pieces already sent.
    let mut ts: Vec<f64> = (0..300_000).map(|i| i as f64 * 1e-5).collect();
    ts.push(1e300);
    let body = json!({"method": "lagrange", "keyframes": [{"t": 0, "value": 0}, {"t": 1, "value": 1}, {"t": 2, "value": 5}],
                      "samples": {"t": ts}, "extrapolate": "extend"});
    let raw = reqwest::Client::builder()
        .no_proxy()
        .no_gzip()
        .build()
        .unwrap();
    let r = raw
        .post(s.url("/v1/sample"))
        .json(&body)
        .send()
        .await
        .unwrap();
    assert_eq!(r.status(), 200, "the error must come after the status");
    let outcome = r.bytes().await;
    assert!(outcome.is_err(), "the body ended cleanly");
}
