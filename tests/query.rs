//! `/v1/query` through HTTP: animation_curve's Bezier segments in (time,
//! value) answered in their own variable and checked against `/v1/sample`
//! on a dense grid; eased segments refused for the queries that need
//! polynomial pieces, served for the others.

mod common;

use common::start;
use serde_json::{Value, json};

fn numbers(v: &Value) -> Vec<f64> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}

#[tokio::test]
async fn animation_curve_bezier_segments_against_a_dense_grid() {
    let s = start().await;
    // Auto handles (overshooting between keys), a free handle, a constant
    // and a linear segment; in 2-D, times uneven.
    let curve = json!({
        "method": "animation_curve",
        "keyframes": [
            {"t": 0, "value": [0, 1], "handle_type": "auto"},
            {"t": 1, "value": [3, 0], "handle_type": "auto"},
            {"t": 1.7, "value": [1, 5], "handle_type": "free",
             "left_handle": {"t": 1.5, "value": [2, 6]}, "right_handle": {"t": 2.2, "value": [-1, 6]}},
            {"t": 4, "value": [2, -3], "interpolation": "constant"},
            {"t": 4.5, "value": [0, 0], "interpolation": "linear"},
            {"t": 5, "value": [1, 1]}
        ]
    });
    let point = [1.2, 2.0];
    let mut body = curve.clone();
    body["queries"] = json!([{"bounds": {}}, {"extrema": {}}, {"nearest": {"point": point}},
                             {"length": {}}, {"at_length": {"s": [3.0]}}]);
    let r = s.post("/v1/query", &body).await;
    assert_eq!(r.status, 200, "{}", r.text);
    let answers = r.json()["answers"].clone();
    let n = 100_001;
    let mut body = curve.clone();
    body["samples"] = json!({"count": n});
    body["include_arc_length"] = json!(true);
    let sampled = s.sample(&body).await;
    let t = numbers(&sampled["t"]);
    let values: Vec<Vec<f64>> = sampled["values"]
        .as_array()
        .unwrap()
        .iter()
        .map(numbers)
        .collect();
    let bounds = &answers[0]["bounds"];
    for d in 0..2 {
        let lo = values.iter().map(|v| v[d]).fold(f64::INFINITY, f64::min);
        let hi = values
            .iter()
            .map(|v| v[d])
            .fold(f64::NEG_INFINITY, f64::max);
        let (min, max) = (numbers(&bounds["min"])[d], numbers(&bounds["max"])[d]);
        // The box holds every sample; the samples' own extremes, 1e-5 of the
        // domain apart, fall short of the true ones by at most the curve's
        // second derivative times that spacing squared over 8 (under 1e-6).
        assert!(min <= lo && lo - min < 1e-6, "dimension {d}: {min} vs {lo}");
        assert!(max >= hi && max - hi < 1e-6, "dimension {d}: {max} vs {hi}");
        // Every turn of the grid is an extremum of the answer (and no more).
        // (The held stretch and the jump at its end are left out: a jump
        // is no root of the derivative.)
        let turns: Vec<f64> = (1..n - 1)
            .filter(|&k| {
                (values[k][d] - values[k - 1][d]) * (values[k + 1][d] - values[k][d]) < 0.0
            })
            .map(|k| t[k])
            .filter(|&x| !(4.0..=4.5).contains(&x))
            .collect();
        let extrema = answers[1]["extrema"]["dimensions"][d].as_array().unwrap();
        let interior: Vec<f64> = extrema
            .iter()
            .map(|e| e["t"].as_f64().unwrap())
            .filter(|&x| !(4.0..=4.5).contains(&x))
            .collect();
        assert_eq!(
            turns.len(),
            interior.len(),
            "dimension {d}: {turns:?} vs {extrema:?}"
        );
        for (a, b) in turns.iter().zip(&interior) {
            // A turn of the grid is found to within its spacing, and a flat
            // extremum's t is ill-conditioned (its value is what the box
            // checks): 1e-3 pairs the two lists up.
            assert!((a - b).abs() < 1e-3, "dimension {d}: {a} vs {b}");
        }
    }
    let nearest = &answers[2]["nearest"];
    let brute = values
        .iter()
        .map(|v| ((v[0] - point[0]).powi(2) + (v[1] - point[1]).powi(2)).sqrt())
        .fold(f64::INFINITY, f64::min);
    let got = nearest["distance"].as_f64().unwrap();
    // Never farther than the nearest sample; nearer by at most what the
    // grid's spacing leaves between samples (the exact nearest point lies
    // between two of them).
    assert!(
        got <= brute + 1e-12 && got > brute - 1e-4,
        "{nearest} vs {brute}"
    );
    let length = sampled["length"].as_f64().unwrap();
    assert!((answers[3]["length"]["length"].as_f64().unwrap() - length).abs() < 1e-9 * length);
    // at_length agrees with the grid's arc length where it passes 3.
    let s_grid = numbers(&sampled["arc_length"]);
    let k = s_grid.partition_point(|&s| s < 3.0);
    let at = numbers(&answers[4]["at_length"]["t"])[0];
    assert!(
        t[k - 1] <= at && at <= t[k],
        "{at} vs [{}, {}]",
        t[k - 1],
        t[k]
    );
}

#[tokio::test]
async fn eased_segments_refuse_what_needs_polynomials() {
    let s = start().await;
    let curve = json!({
        "method": "animation_curve",
        "keyframes": [
            {"t": 0, "value": 0},
            {"t": 1, "value": 1, "interpolation": "elastic"},
            {"t": 2, "value": 0}
        ]
    });
    for (i, query) in ["bounds", "extrema", "nearest"].iter().enumerate() {
        let mut body = curve.clone();
        let q = if *query == "nearest" {
            json!({"nearest": {"point": 0.5}})
        } else {
            json!({*query: {}})
        };
        body["queries"] = json!([{"length": {}}, q]);
        let r = s.post("/v1/query", &body).await;
        let problem = r.assert_problem(422, Some(&format!("/queries/1/{query}")));
        let detail = problem["detail"].as_str().unwrap();
        assert!(
            detail.contains("segment 1") && detail.contains("elastic"),
            "{i}: {detail}"
        );
    }
    let mut body = curve.clone();
    body["queries"] = json!([{"length": {}}, {"at_length": {"s": [0.5]}}]);
    let r = s.post("/v1/query", &body).await;
    assert_eq!(r.status, 200, "{}", r.text);
}

/// `at_length` on an eased `animation_curve`: a 1-D curve's arc length is
/// its total variation, so on monotone eased segments (0 -> 3 quad in,
/// 3 -> 5 cubic out, 5 -> 2 expo in_out) the point at distance s has the
/// value s up to 5 and 10 - s after: closed forms, to the contract's 1e-9
/// of the length. The `length` query from the start to each answered t
/// agrees too.
#[tokio::test]
async fn at_length_on_eased_curves_lands_at_its_distance() {
    let s = start().await;
    let curve = json!({"method": "animation_curve", "keyframes": [
        {"t": 0, "value": 0, "interpolation": "quad", "easing": "in"},
        {"t": 1, "value": 3, "interpolation": "cubic", "easing": "out"},
        {"t": 2, "value": 5, "interpolation": "expo", "easing": "in_out"},
        {"t": 3, "value": 2}]});
    let distances = [0.0, 0.7, 1.5, 3.0, 4.2, 5.0, 6.5, 7.9, 8.0];
    let mut body = curve.clone();
    body["queries"] = json!([{"at_length": {"s": distances}}, {"length": {}}]);
    let r = s.post("/v1/query", &body).await;
    assert_eq!(r.status, 200, "{}", r.text);
    let answers = r.json()["answers"].clone();
    let total = answers[1]["length"]["length"].as_f64().unwrap();
    assert!((total - 8.0).abs() <= 1e-9 * 8.0, "{total}");
    let at = &answers[0]["at_length"];
    let ts: Vec<f64> = at["t"]
        .as_array()
        .unwrap()
        .iter()
        .map(|t| t.as_f64().unwrap())
        .collect();
    for (k, &d) in distances.iter().enumerate() {
        let want = if d <= 5.0 { d } else { 10.0 - d };
        let value = at["values"][k][0].as_f64().unwrap();
        assert!(
            (value - want).abs() <= 1e-9 * 8.0,
            "s = {d}: value {value}, not {want}"
        );
        // The curve itself at that t, and the length up to it.
        let mut sample = curve.clone();
        sample["samples"] = json!({"t": [ts[k]]});
        let sampled = s.sample(&sample).await["values"][0][0].as_f64().unwrap();
        assert!(
            (sampled - want).abs() <= 1e-9 * 8.0,
            "s = {d}: sampled {sampled}"
        );
        if ts[k] > 0.0 {
            let mut length = curve.clone();
            length["queries"] = json!([{"length": {"t": [0.0, ts[k]]}}]);
            let up_to = s.post("/v1/query", &length).await.json()["answers"][0]["length"]["length"]
                .as_f64()
                .unwrap();
            assert!(
                (up_to - d).abs() <= 1e-9 * 8.0,
                "s = {d}: length to t {} is {up_to}",
                ts[k]
            );
        }
    }
}
