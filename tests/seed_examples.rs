//! The worked examples of the course notes (`shared/seed-examples.md`),
//! through HTTP, to 1e-12 relative.

mod common;

use common::{assert_all_close, assert_close, floats, start};
use serde_json::json;

/// 1. Cubic Hermite: P(0)=1, P(1)=1, P'(0)=0, P'(1)=1 gives t^3 - t^2 + 1.
#[tokio::test]
async fn example_1_cubic_hermite() {
    let s = start().await;
    let keys = json!([{"t": 0, "value": 1, "tangent": 0}, {"t": 1, "value": 1, "tangent": 1}]);
    let c = s
        .coefficients(&json!({"method": "hermite", "keyframes": keys}))
        .await;
    assert_eq!(c["order"], "descending");
    assert_eq!(c["variable"], "local");
    let seg = &c["segments"][0];
    assert_eq!(seg["degree"], 3);
    assert_all_close(&seg["interval"], &[0.0, 1.0]);
    assert_all_close(&seg["coefficients"][0], &[1.0, -1.0, 0.0, 1.0]);

    // Basis check: each basis function H0..H3 is the curve of one unit datum,
    // and their coefficients are the columns of the Hermite basis matrix.
    let basis = [
        (1.0, 0.0, 0.0, 0.0, [2.0, -3.0, 0.0, 1.0]),
        (0.0, 1.0, 0.0, 0.0, [-2.0, 3.0, 0.0, 0.0]),
        (0.0, 0.0, 1.0, 0.0, [1.0, -2.0, 1.0, 0.0]),
        (0.0, 0.0, 0.0, 1.0, [1.0, -1.0, 0.0, 0.0]),
    ];
    for (h0, h1, h2, h3, want) in basis {
        let keys =
            json!([{"t": 0, "value": h0, "tangent": h2}, {"t": 1, "value": h1, "tangent": h3}]);
        let c = s
            .coefficients(&json!({"method": "hermite", "keyframes": keys}))
            .await;
        assert_all_close(&c["segments"][0]["coefficients"][0], &want);
    }

    // And the samples are the polynomial: P(0.5) = 0.875, P'(0.5) = -0.25, P'' = 1.
    let r = s
        .sample(&json!({"method": "hermite", "keyframes": keys, "samples": {"t": [0.5]}, "derivatives": 2}))
        .await;
    assert_close(&r["values"][0][0], 0.875);
    assert_close(&r["derivatives"][0][0], -0.25);
    assert_close(&r["second_derivatives"][0][0], 1.0);
}

/// 2. Lagrange through (1, 1), (2, 1/2), (3, 1/3): x^2/6 - x + 11/6, 17/24 at 1.5.
#[tokio::test]
async fn example_2_lagrange_three_points() {
    let s = start().await;
    let keys = json!([{"t": 1, "value": 1}, {"t": 2, "value": 0.5}, {"t": 3, "value": 1.0 / 3.0}]);
    let c = s
        .coefficients(&json!({"method": "lagrange", "keyframes": keys, "variable": "global"}))
        .await;
    assert_eq!(c["segments"].as_array().unwrap().len(), 1);
    assert_eq!(c["segments"][0]["degree"], 2);
    assert_all_close(&c["segments"][0]["interval"], &[1.0, 3.0]);
    assert_all_close(
        &c["segments"][0]["coefficients"][0],
        &[1.0 / 6.0, -1.0, 11.0 / 6.0],
    );
    let r = s
        .sample(&json!({"method": "lagrange", "keyframes": keys, "samples": {"t": [1.5]}}))
        .await;
    assert_close(&r["values"][0][0], 17.0 / 24.0);
    // ... while 1/x is 2/3 there: the interpolant is not the function.
    assert!((r["values"][0][0].as_f64().unwrap() - 2.0 / 3.0).abs() > 0.04);
}

/// 3. Lagrange through (-9, 5), (-4, 2), (-1, -2), (7, 9).
#[tokio::test]
async fn example_3_lagrange_four_points() {
    let s = start().await;
    let keys = json!([
        {"t": -9, "value": 5}, {"t": -4, "value": 2}, {"t": -1, "value": -2}, {"t": 7, "value": 9}
    ]);
    let c = s
        .coefficients(&json!({"method": "lagrange", "keyframes": keys, "variable": "global"}))
        .await;
    assert_all_close(
        &c["segments"][0]["coefficients"][0],
        &[
            223.0 / 10560.0,
            359.0 / 1760.0,
            -7993.0 / 10560.0,
            -2587.0 / 880.0,
        ],
    );
    // The samples pass through every key exactly and follow the polynomial between.
    let r = s
        .sample(
            &json!({"method": "lagrange", "keyframes": keys, "samples": {"t": [-9, -4, -1, 7, 0]}}),
        )
        .await;
    let v: Vec<f64> = r["values"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x[0].as_f64().unwrap())
        .collect();
    assert_eq!(&v[..4], &[5.0, 2.0, -2.0, 9.0]);
    assert!(common::close(v[4], -2587.0 / 880.0));
}

/// 4. Linear spline of 1/x at 1, 2, 4.
#[tokio::test]
async fn example_4_linear_spline() {
    let s = start().await;
    let keys = json!([{"t": 1, "value": 1}, {"t": 2, "value": 0.5}, {"t": 4, "value": 0.25}]);
    let c = s
        .coefficients(&json!({"method": "linear", "keyframes": keys, "variable": "global"}))
        .await;
    let segs = c["segments"].as_array().unwrap();
    assert_eq!(segs.len(), 2);
    assert_all_close(&segs[0]["interval"], &[1.0, 2.0]);
    assert_all_close(&segs[0]["coefficients"][0], &[-0.5, 1.5]);
    assert_all_close(&segs[1]["interval"], &[2.0, 4.0]);
    assert_all_close(&segs[1]["coefficients"][0], &[-0.125, 0.75]);
    assert_eq!(segs[1]["degree"], 1);
}

/// 9. Video needs 24 fps: over t in [0, 2], 49 frames at t = k/24.
#[tokio::test]
async fn example_9_frame_rate() {
    let s = start().await;
    let keys = json!([{"t": 0, "value": [0, 0]}, {"t": 2, "value": [2, 4]}]);
    let r = s
        .sample(&json!({"method": "linear", "keyframes": keys, "samples": {"fps": 24}}))
        .await;
    assert_eq!(r["count"], 49);
    let t = floats(&r["t"]);
    assert_eq!(t.len(), 49);
    for (k, tk) in t.iter().enumerate() {
        assert_eq!(*tk, k as f64 / 24.0);
    }
    assert_all_close(&r["values"][48], &[2.0, 4.0]);
    assert_all_close(&r["values"][12], &[0.5, 1.0]);
}
