//! `/v1/coefficients` says how many digits its numbers lose when evaluated
//! (`digits_lost`), and warns when a variable makes them useless: a cubic
//! spline keyed at Unix times, a Bezier over [1e9, 1e9 + 2], in `global`.

mod common;

use common::{Server, floats, start};
use serde_json::{Value, json};

async fn coefficients(s: &Server, body: &Value) -> Value {
    let r = s.post("/v1/coefficients", body).await;
    assert_eq!(r.status, 200, "{}", r.text);
    r.json()
}

/// Horner in f64 of coefficients given highest power first.
fn horner(c: &[f64], x: f64) -> f64 {
    c.iter().fold(0.0, |p, c| p * x + c)
}

fn spline_at_unix_times() -> Value {
    let t0 = 1.7e9;
    json!([{"t": t0, "value": 0.3}, {"t": t0 + 1.0, "value": -0.725},
           {"t": t0 + 3.0, "value": 0.5}, {"t": t0 + 4.0, "value": 1.0}])
}

/// Hand-checkable figures: t^3 - t^2 + 1 in u has sum |c_k| = 3 over a
/// largest value of 1 (0.5 digits); x^2/6 - x + 11/6 over [1, 3] in t has
/// (11/6 + 3 + 9/6) / 1 = 6.33 (0.8).
#[tokio::test]
async fn digits_lost_is_the_terms_over_the_values() {
    let s = start().await;
    let hermite = json!({"method": "hermite", "keyframes": [{"t": 0, "value": 1, "tangent": 0}, {"t": 1, "value": 1, "tangent": 1}]});
    let r = coefficients(&s, &hermite).await;
    assert_eq!(r["segments"][0]["digits_lost"], json!(0.5));
    assert!(r.get("warnings").is_none(), "{r}");
    let lagrange = json!({"method": "lagrange", "variable": "global", "keyframes": [
        {"t": 1, "value": 1}, {"t": 2, "value": 0.5}, {"t": 3, "value": 0.3333333333333333}]});
    let r = coefficients(&s, &lagrange).await;
    assert_eq!(r["segments"][0]["digits_lost"], json!(0.8));
}

/// Keys near t = 1.7e9: the global coefficients are exact and lose about 28
/// digits, so evaluating them is off by far more than the curve's size;
/// the answer warns and names the variables that work. Shifted and local
/// lose under one digit and evaluate to the samples within the bound the
/// figure gives (2 n eps 10^digits of the curve's size).
#[tokio::test]
async fn global_coefficients_far_from_zero_warn() {
    let s = start().await;
    let keys = spline_at_unix_times();
    let times: Vec<f64> = (0..=40).map(|k| 1.7e9 + 4.0 * k as f64 / 40.0).collect();
    let samples = s
        .sample(&json!({"method": "cubic_spline", "keyframes": keys, "samples": {"t": times}}))
        .await;
    let want: Vec<f64> = samples["values"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v[0].as_f64().unwrap())
        .collect();
    let size = 1.0; // the largest key value
    for variable in ["global", "shifted", "local"] {
        let r = coefficients(
            &s,
            &json!({"method": "cubic_spline", "variable": variable, "keyframes": keys}),
        )
        .await;
        let segments = r["segments"].as_array().unwrap();
        let digits: Vec<f64> = segments
            .iter()
            .map(|g| g["digits_lost"].as_f64().unwrap())
            .collect();
        let mut worst_error: f64 = 0.0;
        for (t, w) in times.iter().zip(&want) {
            let i = segments
                .iter()
                .position(|g| t <= &floats(&g["interval"])[1])
                .unwrap();
            let [t0, t1] = [
                floats(&segments[i]["interval"])[0],
                floats(&segments[i]["interval"])[1],
            ];
            let x = match variable {
                "global" => *t,
                "shifted" => t - t0,
                _ => (t - t0) / (t1 - t0),
            };
            let got = horner(&floats(&segments[i]["coefficients"][0]), x);
            let error = (got - w).abs();
            worst_error = worst_error.max(error);
            if variable != "global" {
                let bound = 2.0 * 4.0 * f64::EPSILON * 10f64.powf(digits[i] + 0.05) * size;
                // The local variable's u itself rounds (1 ulp of u, times the slope).
                assert!(
                    error <= bound + 1e-15,
                    "{variable} at {t}: {error:e} over {bound:e}"
                );
            }
        }
        if variable == "global" {
            assert!(digits.iter().all(|&d| d > 20.0), "{digits:?}");
            assert!(
                worst_error > 1.0,
                "global coefficients evaluate within {worst_error}"
            );
            let w = &r["warnings"][0];
            assert_eq!(w["code"], "ill_conditioned_variable");
            assert_eq!(w["segments"], json!([0, 1, 2]));
            assert!(w["detail"].as_str().unwrap().contains("\"shifted\""), "{w}");
        } else {
            assert!(digits.iter().all(|&d| d < 1.5), "{variable}: {digits:?}");
            assert!(r.get("warnings").is_none(), "{variable}: {r}");
        }
    }
    // A Bezier over [1e9, 1e9 + 2] in global warns too; in local, none.
    let bezier = |variable: &str| {
        json!({"method": "bezier", "variable": variable, "params": {"domain": [1e9, 1e9 + 2.0]},
                                        "keyframes": [{"value": 0}, {"value": 2}, {"value": -1}, {"value": 1}]})
    };
    let r = coefficients(&s, &bezier("global")).await;
    assert_eq!(r["warnings"][0]["segments"], json!([0]), "{r}");
    let r = coefficients(&s, &bezier("local")).await;
    assert!(r.get("warnings").is_none(), "{r}");
}
