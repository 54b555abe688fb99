//! Arc length where the speed is infinite or jumps: animation_curve keys
//! eased by circ (a vertical tangent at an end or the middle), bounce (the
//! velocity jumps at each contact), elastic and back, against mpmath's
//! tanh-sinh quadrature (`tests/fixtures/make_rough_arc_length_fixture.py`),
//! and on straight monotone segments against the closed form: the distance
//! travelled is the distance from the start.
//!
//! The contract promises 1e-9 of the total length; these assert 1e-11, the
//! margin the contract keeps for rounding in longer curves.

mod common;

use common::{Server, floats, start};
use serde_json::{Value, json};

const WITHIN: f64 = 1e-11;

fn fixture() -> Vec<Value> {
    let f: Value = serde_json::from_str(include_str!("fixtures/rough_arc_length.json")).unwrap();
    f["cases"].as_array().unwrap().clone()
}

fn name(case: &Value) -> String {
    let k = &case["keyframes"][0];
    format!(
        "{} {} {}",
        k["interpolation"], k["easing"], case["keyframes"]
    )
}

/// Whether the case's path runs straight and never turns back, so that
/// the distance along it is the distance from its start.
fn straight_and_monotone(case: &Value) -> bool {
    let family = case["keyframes"][0]["interpolation"].as_str().unwrap();
    !["back", "bounce", "elastic"].contains(&family)
}

async fn length(s: &Server, keyframes: &Value) -> f64 {
    let r = s
        .post(
            "/v1/query",
            &json!({"method": "animation_curve", "keyframes": keyframes, "queries": [{"length": {}}]}),
        )
        .await;
    assert_eq!(r.status, 200, "{}", r.text);
    r.json()["answers"][0]["length"]["length"].as_f64().unwrap()
}

fn distance(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y) * (x - y))
        .sum::<f64>()
        .sqrt()
}

#[tokio::test]
async fn lengths_match_a_high_precision_quadrature() {
    let s = start().await;
    for case in fixture() {
        let want = case["length"].as_f64().unwrap();
        let got = length(&s, &case["keyframes"]).await;
        assert!(
            (got - want).abs() <= WITHIN * want,
            "{}: {got} vs {want}",
            name(&case)
        );
    }
}

/// `include_arc_length` at every sample, on the straight monotone cases:
/// the distance from the start, to 1e-11 of the length; no 422 at circ's
/// infinite speed.
#[tokio::test]
async fn distances_at_samples_are_distances_from_the_start() {
    let s = start().await;
    for case in fixture().iter().filter(|c| straight_and_monotone(c)) {
        let total = case["length"].as_f64().unwrap();
        let r = s
            .post(
                "/v1/sample",
                &json!({"method": "animation_curve", "keyframes": case["keyframes"],
                        "samples": {"count": 41}, "include_arc_length": true}),
            )
            .await;
        assert_eq!(r.status, 200, "{}: {}", name(case), r.text);
        let r = r.json();
        let values: Vec<Vec<f64>> = r["values"].as_array().unwrap().iter().map(floats).collect();
        let arc = floats(&r["arc_length"]);
        for (i, (v, s)) in values.iter().zip(&arc).enumerate() {
            let want = distance(v, &values[0]);
            assert!(
                (s - want).abs() <= WITHIN * total,
                "{} sample {i}: {s} vs {want}",
                name(case)
            );
        }
    }
}

/// `parameterization: "arc_length"` spaces the samples evenly in distance,
/// and `at_length` finds the point at a distance, on the straight monotone
/// cases.
#[tokio::test]
async fn samples_by_distance_are_evenly_spaced() {
    let s = start().await;
    for case in fixture().iter().filter(|c| straight_and_monotone(c)) {
        let total = case["length"].as_f64().unwrap();
        let n = 25;
        let r = s
            .sample(
                &json!({"method": "animation_curve", "keyframes": case["keyframes"],
                            "samples": {"count": n}, "parameterization": "arc_length"}),
            )
            .await;
        let values: Vec<Vec<f64>> = r["values"].as_array().unwrap().iter().map(floats).collect();
        for (k, v) in values.iter().enumerate() {
            let want = total * k as f64 / (n - 1) as f64;
            let got = distance(v, &values[0]);
            assert!(
                (got - want).abs() <= WITHIN * total,
                "{} sample {k}: {got} vs {want}",
                name(case)
            );
        }
        let targets: Vec<f64> = [0.1, 0.5, 0.9, 0.999].iter().map(|f| f * total).collect();
        let q = s
            .post(
                "/v1/query",
                &json!({"method": "animation_curve", "keyframes": case["keyframes"],
                        "queries": [{"at_length": {"s": targets}}]}),
            )
            .await;
        assert_eq!(q.status, 200, "{}: {}", name(case), q.text);
        let q = q.json();
        let points = q["answers"][0]["at_length"]["values"].as_array().unwrap();
        for (d, point) in targets.iter().zip(points) {
            let got = distance(&floats(point), &values[0]);
            assert!(
                (got - d).abs() <= WITHIN * total,
                "{} at_length {d}: {got}",
                name(case)
            );
        }
    }
}

/// A camera flying a circ-eased straight key by distance: its frames are
/// evenly spaced along the line.
#[tokio::test]
async fn a_camera_by_distance_through_circ() {
    let s = start().await;
    for easing in ["in", "out", "in_out"] {
        let body = json!({"keyframes": [
            {"t": 0, "position": [0, 0, 0], "interpolation": "circ", "easing": easing},
            {"t": 2, "position": [2, 1, -2]}
        ], "position_method": "animation_curve", "orientation": "follow", "fps": 12,
           "parameterization": "arc_length"});
        let r = s.post("/v1/camera-path", &body).await;
        assert_eq!(r.status, 200, "{easing}: {}", r.text);
        let frames = r.json()["frames"].as_array().unwrap().clone();
        assert_eq!(frames.len(), 25);
        for (k, f) in frames.iter().enumerate() {
            let p = floats(&f["position"]);
            // |(2, 1, -2)| = 3 over 24 frame intervals.
            let want = 3.0 * k as f64 / 24.0;
            let got = distance(&p, &[0.0, 0.0, 0.0]);
            assert!(
                (got - want).abs() <= WITHIN * 3.0,
                "{easing} frame {k}: {got} vs {want}"
            );
        }
    }
}

/// A cubic Bezier under the request-level `ease_in_out_circ`: by time, the
/// distance at each eased time; by distance, the points at the eased
/// fractions of the length; both against mpmath.
#[tokio::test]
async fn a_curved_path_under_a_request_easing() {
    let s = start().await;
    let f: Value = serde_json::from_str(include_str!("fixtures/rough_arc_length.json")).unwrap();
    let curved = &f["curved"];
    let total = curved["length"].as_f64().unwrap();
    let r = s.sample(&curved["request"]).await;
    let (t, arc) = (floats(&r["t"]), floats(&r["arc_length"]));
    // The eased times themselves are the easing's closed form (to 1e-15).
    for (got, want) in t.iter().zip(floats(&curved["by_time"]["t"])) {
        assert!((got - want).abs() <= 1e-15, "t {got} vs {want}");
    }
    for (got, want) in arc.iter().zip(floats(&curved["by_time"]["arc_length"])) {
        assert!(
            (got - want).abs() <= WITHIN * total,
            "distance {got} vs {want}"
        );
    }
    let mut by_distance = curved["request"].clone();
    by_distance["parameterization"] = json!("arc_length");
    let r = s.sample(&by_distance).await;
    let values: Vec<Vec<f64>> = r["values"].as_array().unwrap().iter().map(floats).collect();
    for (k, (got, want)) in values
        .iter()
        .zip(curved["by_distance"].as_array().unwrap())
        .enumerate()
    {
        let want = floats(want);
        assert!(
            distance(got, &want) <= WITHIN * total,
            "point {k}: {got:?} vs {want:?}"
        );
    }
}
