//! Splines through HTTP: the course's quadratic example, scipy fixtures,
//! scipy's few-key special cases, large inputs and bad params.

mod common;

use common::{assert_all_close, start};
use serde_json::{Value, json};

/// scipy solves its banded systems by LU with pivoting, we by elimination
/// without (on a diagonally dominant reduction): the rounding differs, and the
/// issue asks for agreement to 1e-10.
const FIXTURE_TOLERANCE: f64 = 1e-10;

#[tokio::test]
async fn seed_example_5_quadratic_spline() {
    let s = start().await;
    let keys = json!([
        {"t": 3, "value": 2.5}, {"t": 4.5, "value": 1}, {"t": 7, "value": 2.5}, {"t": 9, "value": 0.5}
    ]);
    let c = s
        .coefficients(&json!({"method": "quadratic_spline", "params": {"start": "linear"}, "keyframes": keys, "variable": "global"}))
        .await;
    let segs = c["segments"].as_array().unwrap();
    assert_eq!(segs.len(), 3);
    assert_eq!(segs[0]["degree"], 2);
    assert_all_close(&segs[0]["interval"], &[3.0, 4.5]);
    assert_all_close(&segs[0]["coefficients"][0], &[0.0, -1.0, 5.5]);
    assert_all_close(&segs[1]["coefficients"][0], &[0.64, -6.76, 18.46]);
    assert_all_close(&segs[2]["coefficients"][0], &[-1.6, 24.6, -91.3]);
    // C1 at the joins: s'(4.5) = -1, s'(7) = 2.2 (the default start is "linear").
    let r = s
        .sample(&json!({"method": "quadratic_spline", "keyframes": keys, "samples": {"t": [4.5, 7]}, "derivatives": 1}))
        .await;
    assert_all_close(&r["derivatives"][0], &[-1.0]);
    assert_all_close(&r["derivatives"][1], &[2.2]);
    // {"slope": s} sets the first slope: with s = -1 it is the same spline.
    let c2 = s
        .coefficients(&json!({"method": "quadratic_spline", "params": {"start": {"slope": -1}}, "keyframes": keys, "variable": "global"}))
        .await;
    assert_all_close(&c2["segments"][1]["coefficients"][0], &[0.64, -6.76, 18.46]);
}

fn close_rows(got: &Value, want: &Value, what: &str) {
    let (g, w) = (got.as_array().unwrap(), want.as_array().unwrap());
    assert_eq!(g.len(), w.len(), "{what}: row count");
    for (i, (gr, wr)) in g.iter().zip(w).enumerate() {
        for (a, b) in gr.as_array().unwrap().iter().zip(wr.as_array().unwrap()) {
            let (a, b) = (a.as_f64().unwrap(), b.as_f64().unwrap());
            assert!(
                (a - b).abs() <= FIXTURE_TOLERANCE * (1.0 + b.abs()),
                "{what} row {i}: {a} vs scipy {b}"
            );
        }
    }
}

#[tokio::test]
async fn agrees_with_scipy_fixtures() {
    let fixture: Value = serde_json::from_str(include_str!("fixtures/splines.json")).unwrap();
    let s = start().await;
    let cases = fixture["cases"].as_array().unwrap();
    assert!(cases.len() >= 40);
    for case in cases {
        let name = case["name"].as_str().unwrap();
        let mut req = case["request"].clone();
        req["samples"] = json!({"t": case["t"]});
        req["derivatives"] = json!(2);
        let r = s.post("/v1/sample", &req).await;
        assert_eq!(r.status, 200, "{name}: {}", r.text);
        let r = r.json();
        close_rows(&r["values"], &case["values"], &format!("{name} values"));
        close_rows(&r["derivatives"], &case["d1"], &format!("{name} d1"));
        close_rows(&r["second_derivatives"], &case["d2"], &format!("{name} d2"));
    }
}

#[tokio::test]
async fn coefficients_in_every_variable_and_basis() {
    let s = start().await;
    let keys = json!([{"t": 0, "value": 0}, {"t": 1, "value": 1}, {"t": 3, "value": 0}, {"t": 4, "value": 2}]);
    for method in ["quadratic_spline", "cubic_spline", "monotone_cubic"] {
        let local = s
            .coefficients(&json!({"method": method, "keyframes": keys}))
            .await;
        let bern = s
            .coefficients(&json!({"method": method, "keyframes": keys, "basis": "bernstein"}))
            .await;
        let global = s
            .coefficients(&json!({"method": method, "keyframes": keys, "variable": "global"}))
            .await;
        let shifted = s
            .coefficients(&json!({"method": method, "keyframes": keys, "variable": "shifted"}))
            .await;
        for seg in 0..3 {
            let [t0, t1] = [0, 1].map(|k| local["segments"][seg]["interval"][k].as_f64().unwrap());
            let poly = |c: &Value, x: f64| {
                c.as_array()
                    .unwrap()
                    .iter()
                    .fold(0.0, |acc, k| acc * x + k.as_f64().unwrap())
            };
            let ctrl: Vec<f64> = common::floats(&bern["segments"][seg]["coefficients"][0]);
            let n = ctrl.len() - 1;
            // Bernstein control values: first and last are the end values.
            let lc = &local["segments"][seg]["coefficients"][0];
            assert!(common::close(ctrl[0], poly(lc, 0.0)) && common::close(ctrl[n], poly(lc, 1.0)));
            for k in 0..=4 {
                let u = k as f64 / 4.0;
                let t = t0 + u * (t1 - t0);
                let v = poly(lc, u);
                let de_casteljau = {
                    let mut b = ctrl.clone();
                    for r in 1..=n {
                        for i in 0..=n - r {
                            b[i] = (1.0 - u) * b[i] + u * b[i + 1];
                        }
                    }
                    b[0]
                };
                let g = poly(&global["segments"][seg]["coefficients"][0], t);
                let sh = poly(&shifted["segments"][seg]["coefficients"][0], t - t0);
                for (other, what) in [(de_casteljau, "bernstein"), (g, "global"), (sh, "shifted")] {
                    assert!(
                        (other - v).abs() < 1e-12 * (1.0 + v.abs()),
                        "{method} {what} seg {seg} u {u}"
                    );
                }
            }
        }
    }
}

#[tokio::test]
async fn a_hundred_thousand_keys() {
    let s = start().await;
    let n = 100_000;
    let keys: Vec<Value> = (0..n)
        .map(|i| {
            let t = i as f64 * 0.01 + ((i * 7919) % 13) as f64 * 1e-4;
            json!({"t": t, "value": (t * 0.37).sin()})
        })
        .collect();
    let last_t = keys[n - 1]["t"].as_f64().unwrap();
    for bc in ["not_a_knot", "natural", "periodic"] {
        let mut keys = keys.clone();
        if bc == "periodic" {
            keys[n - 1]["value"] = keys[0]["value"].clone();
        }
        let r = s
            .sample(
                &json!({"method": "cubic_spline", "params": {"bc": bc}, "keyframes": keys,
                            "samples": {"t": [0.0, 500.0, last_t]}}),
            )
            .await;
        assert_eq!(r["count"], 3, "{bc}");
        let v = common::floats(&r["values"][1]);
        // Far from the ends, every bc interpolates sin(0.37 t) to spline accuracy.
        assert!(
            (v[0] - (500.0_f64 * 0.37).sin()).abs() < 1e-6,
            "{bc}: {v:?}"
        );
    }
}

#[tokio::test]
async fn bad_spline_params() {
    let s = start().await;
    let keys =
        json!([{"t": 0, "value": [0, 1]}, {"t": 1, "value": [1, 1]}, {"t": 2, "value": [0, 2]}]);
    let cases = [
        (json!({"bc": "periodic"}), 422, "/keyframes/2/value"),
        (
            json!({"bc": {"clamped": [1, [1, 2, 3]]}}),
            422,
            "/params/bc/clamped/1",
        ),
        (json!({"bc": {"clamped": [1]}}), 400, "/params/bc/clamped"),
        (json!({"bc": "quintic"}), 400, "/params/bc"),
        (json!({"tension": 1}), 400, "/params/tension"),
    ];
    for (params, status, pointer) in cases {
        let r = s
            .post(
                "/v1/sample",
                &json!({"method": "cubic_spline", "params": params, "keyframes": keys}),
            )
            .await;
        r.assert_problem(status, Some(pointer));
    }
    let r = s
        .post("/v1/sample", &json!({"method": "quadratic_spline", "params": {"start": {"slope": [1, 2, 3]}}, "keyframes": keys}))
        .await;
    r.assert_problem(422, Some("/params/start/slope"));
    let r = s
        .post(
            "/v1/sample",
            &json!({"method": "monotone_cubic", "params": {"variant": "hyman"}, "keyframes": keys}),
        )
        .await;
    r.assert_problem(400, Some("/params/variant"));
    let r = s
        .post(
            "/v1/sample",
            &json!({"method": "monotone_cubic", "keyframes": [{"t": 0, "value": 1}]}),
        )
        .await;
    r.assert_problem(422, Some("/keyframes"));
    // Per-dimension clamped slopes are accepted.
    let r = s
        .post("/v1/sample", &json!({"method": "cubic_spline", "params": {"bc": {"clamped": [[1, 0], 0]}}, "keyframes": keys, "derivatives": 1}))
        .await;
    assert_eq!(r.status, 200, "{}", r.text);
    assert_all_close(&r.json()["derivatives"][0], &[1.0, 0.0]);
}
