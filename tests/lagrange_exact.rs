//! Lagrange's coefficients are the f64 nearest to the exact ones (issue
//! 36.3), in every variable and as control values: against Python's exact
//! Fractions rounded by `float()` (tests/fixtures/make_lagrange_exact_fixture.py),
//! bit for bit. Before, 64 Chebyshev nodes came out off by 6e29 (local)
//! and 46 keys of sin(t/2) by far more than their values.

mod common;

use common::start;
use serde_json::{Value, json};

#[tokio::test]
async fn every_coefficient_is_the_nearest_f64_to_the_exact_one() {
    let fixture: Value =
        serde_json::from_str(include_str!("fixtures/lagrange_exact.json")).unwrap();
    let s = start().await;
    let mut checked = 0;
    for case in fixture["cases"].as_array().unwrap() {
        let name = case["name"].as_str().unwrap();
        let keyframes: Vec<Value> = case["t"]
            .as_array()
            .unwrap()
            .iter()
            .zip(case["values"].as_array().unwrap())
            .map(|(t, v)| json!({"t": t, "value": v}))
            .collect();
        for (form, request) in [
            ("local", json!({"variable": "local"})),
            ("shifted", json!({"variable": "shifted"})),
            ("global", json!({"variable": "global"})),
            ("bernstein", json!({"basis": "bernstein"})),
        ] {
            let mut body = json!({"method": "lagrange", "keyframes": keyframes});
            body.as_object_mut()
                .unwrap()
                .extend(request.as_object().unwrap().clone());
            let answer = s.coefficients(&body).await;
            let got = &answer["segments"][0]["coefficients"][0];
            let want = &case[form];
            let (got, want) = (got.as_array().unwrap(), want.as_array().unwrap());
            assert_eq!(got.len(), want.len(), "{name} {form}");
            for (k, (g, w)) in got.iter().zip(want).enumerate() {
                let (g, w) = (g.as_f64().unwrap(), w.as_f64().unwrap());
                assert!(
                    g.to_bits() == w.to_bits() || (g == 0.0 && w == 0.0),
                    "{name} {form}: coefficient {k} is {g:e}, the nearest f64 to the exact one {w:e}"
                );
                checked += 1;
            }
        }
    }
    assert!(checked > 600, "{checked} coefficients");
}

/// Exact data that is a polynomial of low degree: the higher coefficients
/// are exactly 0 (written 0.0, not -0.0), the others exact, in t and as
/// control values (2t + 1 at t = 0..63: control values 1, 3, 5, ...).
#[tokio::test]
async fn a_line_through_64_keys_is_a_line() {
    let s = start().await;
    let keyframes: Vec<Value> = (0..64)
        .map(|i| json!({"t": i, "value": 2 * i + 1}))
        .collect();
    let global = s
        .coefficients(&json!({"method": "lagrange", "keyframes": keyframes, "variable": "global"}))
        .await;
    let c = global["segments"][0]["coefficients"][0]
        .as_array()
        .unwrap()
        .clone();
    let mut want = vec![json!(0.0); 62];
    want.extend([json!(2.0), json!(1.0)]);
    assert_eq!(c, want);
    let control = s
        .coefficients(&json!({"method": "lagrange", "keyframes": keyframes, "basis": "bernstein"}))
        .await;
    let p: Vec<f64> = control["segments"][0]["coefficients"][0]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_f64().unwrap())
        .collect();
    assert_eq!(
        p,
        (0..64)
            .map(|j| 1.0 + 2.0 * 63.0 * j as f64 / 63.0)
            .collect::<Vec<_>>()
    );
}

/// Keys whose times span beyond 2^192 of their finest spacing would make
/// the exact terms cost seconds: refused, never guessed (the review's case:
/// 5e-324 beside 1e300).
#[tokio::test]
async fn keys_too_far_apart_in_scale_are_refused() {
    let s = start().await;
    let keyframes =
        json!([{"t": 0.0, "value": 1}, {"t": 5e-324, "value": 2}, {"t": 1e300, "value": 3}]);
    let r = s
        .post(
            "/v1/coefficients",
            &json!({"method": "lagrange", "keyframes": keyframes, "basis": "bernstein"}),
        )
        .await;
    let p = r.assert_problem(422, Some("/keyframes"));
    assert!(
        p["detail"]
            .as_str()
            .unwrap()
            .contains("orders of magnitude"),
        "{p}"
    );
}
