//! Lagrange's interpolant where f64 is tested: queries on a few dozen keys
//! (the box holds every key, every interior extremum is found) and its
//! values beside a tiny gap between keys (against mpmath,
//! `tests/fixtures/make_lagrange_fixture.py`).

mod common;

use common::{Server, floats, start};
use serde_json::{Value, json};
use std::f64::consts::PI;

fn keys(ts: &[f64]) -> Vec<Value> {
    ts.iter()
        .map(|&t| json!({"t": t, "value": (t / 2.0).sin()}))
        .collect()
}

async fn query(s: &Server, keys: &[Value]) -> Value {
    query_mapped(s, keys, Value::Null).await
}

/// The bounds and extrema of the Lagrange curve through `keys`, after
/// `transform` (none when null).
async fn query_mapped(s: &Server, keys: &[Value], transform: Value) -> Value {
    let mut body = json!({"method": "lagrange", "keyframes": keys, "queries": [{"bounds": {}}, {"extrema": {}}]});
    if !transform.is_null() {
        body["transform"] = transform;
    }
    let r = s.post("/v1/query", &body).await;
    assert_eq!(r.status, 200, "{}", r.text);
    r.json()
}

/// sin(t/2) through 46 keys at t = 0..45, and through 64 Chebyshev points of
/// [0, 45]: the interpolant has an extremum near each odd multiple of pi
/// (7 of them), the box holds every key, and each extremum is a point of the
/// curve where its slope vanishes (by `/v1/sample`).
#[tokio::test]
async fn queries_on_dozens_of_keys_find_every_extremum() {
    let s = start().await;
    let even: Vec<f64> = (0..46).map(f64::from).collect();
    let chebyshev: Vec<f64> = (0..64)
        .map(|j| 22.5 - 22.5 * (PI * (j as f64 + 0.5) / 64.0).cos())
        .collect();
    // How near the interpolant's extrema are to sin's: equispaced keys
    // interpolate sin(t/2) to 2e-10 near the ends (Runge), Chebyshev ones
    // to 1e-15, and a slope error e moves a root by e / |P''| = 4 e.
    for (ts, near) in [(even, 1e-8), (chebyshev, 1e-10)] {
        let keys = keys(&ts);
        let a = query(&s, &keys).await;
        let bounds = &a["answers"][0]["bounds"];
        let (lo, hi) = (
            bounds["min"][0].as_f64().unwrap(),
            bounds["max"][0].as_f64().unwrap(),
        );
        for k in &keys {
            let v = k["value"].as_f64().unwrap();
            assert!(
                lo <= v && v <= hi,
                "{} keys: key {k} outside [{lo}, {hi}]",
                ts.len()
            );
        }
        let extrema = a["answers"][1]["extrema"]["dimensions"][0]
            .as_array()
            .unwrap()
            .clone();
        let t: Vec<f64> = extrema.iter().map(|e| e["t"].as_f64().unwrap()).collect();
        assert_eq!(t.len(), 7, "{} keys: {extrema:?}", ts.len());
        for (i, (e, t)) in extrema.iter().zip(&t).enumerate() {
            let want = PI * (2 * i + 1) as f64;
            assert!(
                (t - want).abs() < near,
                "{} keys: extremum {i} at {t}, want {want}",
                ts.len()
            );
            let kind = if i % 2 == 0 { "max" } else { "min" };
            assert_eq!(e["kind"], kind);
        }
        let r = s
            .sample(&json!({"method": "lagrange", "keyframes": keys, "samples": {"t": t}, "derivatives": 1}))
            .await;
        for (i, e) in extrema.iter().enumerate() {
            assert_eq!(
                r["values"][i][0],
                e["value"],
                "{} keys: extremum {i}",
                ts.len()
            );
            // The slope there: 1/2 cos(t/2) vanishes; the interpolant's within
            // its own slope error (2e-8 for equispaced keys near the ends).
            let slope = r["derivatives"][i][0].as_f64().unwrap();
            assert!(
                slope.abs() < near,
                "{} keys: slope {slope} at extremum {i}",
                ts.len()
            );
        }
    }
}

/// The same through a transform (x -> 2x + 1): the mapped curve is cut at
/// its keys too, so the box holds every mapped key and the 7 extrema stay.
#[tokio::test]
async fn queries_after_a_transform_cut_at_the_keys_too() {
    let s = start().await;
    let even: Vec<f64> = (0..46).map(f64::from).collect();
    let keys = keys(&even);
    let a = query_mapped(&s, &keys, json!({"translate": [1.0], "scale": [2.0]})).await;
    let bounds = &a["answers"][0]["bounds"];
    let (lo, hi) = (
        bounds["min"][0].as_f64().unwrap(),
        bounds["max"][0].as_f64().unwrap(),
    );
    for k in &keys {
        let v = 2.0 * k["value"].as_f64().unwrap() + 1.0;
        assert!(lo <= v && v <= hi, "mapped key {v} outside [{lo}, {hi}]");
    }
    let extrema = a["answers"][1]["extrema"]["dimensions"][0]
        .as_array()
        .unwrap();
    assert_eq!(extrema.len(), 7, "{extrema:?}");
}

/// t = [0, 1e-9, 1, 2]: the values at 42 times to 1e-15 relative (the
/// second barycentric form was off by 6.4e-8 at t = 0.49246).
#[tokio::test]
async fn values_beside_a_tiny_gap() {
    let s = start().await;
    let f: Value = serde_json::from_str(include_str!("fixtures/lagrange.json")).unwrap();
    let keys: Vec<Value> = floats(&f["times"])
        .iter()
        .zip(floats(&f["values"]))
        .map(|(t, v)| json!({"t": t, "value": v}))
        .collect();
    let r = s
        .sample(&json!({"method": "lagrange", "keyframes": keys, "samples": {"t": f["t"]}}))
        .await;
    for (got, want) in r["values"].as_array().unwrap().iter().zip(floats(&f["p"])) {
        let got = got[0].as_f64().unwrap();
        assert!(
            (got - want).abs() <= 4.0 * f64::EPSILON * want.abs(),
            "{got} vs {want}"
        );
    }
}
