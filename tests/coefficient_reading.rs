//! A `/v1/coefficients` answer says everything needed to evaluate the curve
//! as `/v1/sample` does (issue 32, part 3, the client's local evaluator):
//! `jumps` where a constant piece's curve takes another value at a break
//! (step's keys, an animation_curve key after a constant segment),
//! `extrapolate` echoed when it is not clamp, and under extend the
//! `end_slopes` of a curve that extends linearly rather than by its end
//! pieces. Values checked by hand from the keys.

mod common;

use common::start;
use serde_json::{Value, json};

fn keys() -> Value {
    json!([{"t": 0, "value": 1}, {"t": 1, "value": 2}, {"t": 3, "value": 5}])
}

#[tokio::test]
async fn a_step_curve_reports_the_key_values_no_piece_holds() {
    let s = start().await;
    // hold previous: pieces [0,1) 1 and [1,3] 2; the curve is 5 at t = 3.
    let previous = s
        .coefficients(&json!({"method": "step", "keyframes": keys()}))
        .await;
    assert_eq!(previous["jumps"], json!([{"t": 3.0, "value": [5.0]}]));
    // hold next: pieces 2 and 5, the curve equal to key i at t_i.
    for basis in ["monomial", "bernstein"] {
        let next = s
            .coefficients(&json!({"method": "step", "params": {"hold": "next"},
                "keyframes": keys(), "basis": basis}))
            .await;
        assert_eq!(
            next["jumps"],
            json!([{"t": 0.0, "value": [1.0]}, {"t": 1.0, "value": [2.0]}]),
            "{basis}"
        );
    }
    let sampled = s
        .sample(
            &json!({"method": "step", "params": {"hold": "next"}, "keyframes": keys(),
            "samples": {"t": [0, 0.5, 1, 2, 3]}}),
        )
        .await;
    assert_eq!(
        sampled["values"],
        json!([[1.0], [2.0], [2.0], [5.0], [5.0]])
    );
}

#[tokio::test]
async fn continuous_curves_have_no_jumps_and_clamp_is_not_echoed() {
    let s = start().await;
    for method in ["linear", "cubic_spline", "lagrange", "catmull_rom"] {
        let answer = s
            .coefficients(&json!({"method": method, "keyframes": keys()}))
            .await;
        let fields: Vec<&String> = answer.as_object().unwrap().keys().collect();
        assert_eq!(
            fields,
            ["dimension", "method", "order", "segments", "variable"],
            "{method}"
        );
        let periodic = s
            .coefficients(
                &json!({"method": method, "keyframes": keys(), "extrapolate": "periodic"}),
            )
            .await;
        assert_eq!(periodic["extrapolate"], "periodic");
        assert_eq!(periodic["segments"], answer["segments"], "{method}");
    }
}

#[tokio::test]
async fn an_animation_curve_under_extend_reports_its_linear_ends() {
    let s = start().await;
    // Linear from 0 to 2, then constant until the last key, 5 at t = 2.
    let curve = json!([
        {"t": 0, "value": 0, "interpolation": "linear"},
        {"t": 1, "value": 2, "interpolation": "constant"},
        {"t": 2, "value": 5}]);
    let extended = s
        .coefficients(&json!({"method": "animation_curve", "keyframes": curve,
            "basis": "bernstein", "extrapolate": "extend"}))
        .await;
    assert_eq!(extended["extrapolate"], "extend");
    assert_eq!(extended["jumps"], json!([{"t": 2.0, "value": [5.0]}]));
    let slopes = extended["end_slopes"].as_array().unwrap();
    // Before the start: the first segment's slope, 2; past the end: Blender's
    // rule for the last key's automatic handle, along the chord from the
    // key before, (5 - 2) / (2 - 1) = 3 (to rounding of the handle).
    assert_eq!(slopes[0], json!([2.0]));
    let after = slopes[1][0].as_f64().unwrap();
    assert!((after - 3.0).abs() < 1e-14, "{after}");
    let sampled = s
        .sample(&json!({"method": "animation_curve", "keyframes": curve,
            "samples": {"t": [-1.5, 3.0]}, "extrapolate": "extend", "derivatives": 1}))
        .await;
    assert_eq!(sampled["values"][0], json!([-3.0]));
    assert_eq!(sampled["values"][1], json!([5.0 + after]));
    assert_eq!(sampled["derivatives"], json!([[2.0], [after]]));
    // Clamp answers carry no slopes: nothing past the ends moves.
    let clamped = s
        .coefficients(
            &json!({"method": "animation_curve", "keyframes": curve, "basis": "bernstein"}),
        )
        .await;
    assert!(clamped.get("end_slopes").is_none() && clamped.get("extrapolate").is_none());
}

/// Pieces that only look constant are no jumps (the review's cases): a
/// monomial 1 + u (coefficients equal but not constant) and a Bernstein
/// 1 - u (control values 1, 0).
#[tokio::test]
async fn pieces_that_only_look_constant_have_no_jumps() {
    let s = start().await;
    for (keys, basis) in [
        (
            json!([{"t": 0, "value": 1}, {"t": 1, "value": 2}]),
            "monomial",
        ),
        (
            json!([{"t": 0, "value": 1}, {"t": 1, "value": 0}]),
            "bernstein",
        ),
        (
            json!([{"t": 0, "value": 1}, {"t": 1, "value": 0}]),
            "monomial",
        ),
    ] {
        for variable in ["local", "shifted", "global"] {
            if basis == "bernstein" && variable != "local" {
                continue;
            }
            let answer = s
                .coefficients(
                    &json!({"method": "linear", "keyframes": keys, "basis": basis,
                    "variable": variable, "extrapolate": "extend"}),
                )
                .await;
            assert!(
                answer.get("jumps").is_none(),
                "{keys} {basis} {variable}: {answer}"
            );
        }
    }
}
