//! Sample modes, derivatives and extrapolation, through HTTP.

mod common;

use common::{assert_all_close, assert_close, close, floats, start};
use serde_json::{Value, json};

fn line() -> Value {
    json!([{"t": 1, "value": [0, 10]}, {"t": 3, "value": [4, 0]}])
}

fn first(rows: &Value) -> Vec<f64> {
    rows.as_array()
        .unwrap()
        .iter()
        .map(|r| r[0].as_f64().unwrap())
        .collect()
}

#[tokio::test]
async fn count_mode_spans_the_domain() {
    let s = start().await;
    let r = s
        .sample(&json!({"method": "linear", "keyframes": line(), "samples": {"count": 5}}))
        .await;
    assert_eq!(r["method"], "linear");
    assert_eq!(r["dimension"], 2);
    assert_all_close(&r["domain"], &[1.0, 3.0]);
    assert_eq!(r["count"], 5);
    assert_eq!(floats(&r["t"]), vec![1.0, 1.5, 2.0, 2.5, 3.0]);
    assert_all_close(&r["values"][1], &[1.0, 7.5]);
    assert_all_close(&r["values"][4], &[4.0, 0.0]);
    assert!(r.get("derivatives").is_none() && r.get("second_derivatives").is_none());
    // The default is 100 points.
    let r = s
        .sample(&json!({"method": "linear", "keyframes": line()}))
        .await;
    assert_eq!(r["count"], 100);
    assert_eq!(r["t"][99], 3.0);
    // 1-D values still come as arrays of one number.
    let r = s
        .sample(&json!({"method": "linear", "keyframes": [{"t": 0, "value": 1}, {"t": 1, "value": 3}], "samples": {"count": 3}}))
        .await;
    assert_eq!(r["values"], json!([[1.0], [2.0], [3.0]]));
}

#[tokio::test]
async fn fps_mode() {
    let s = start().await;
    // Domain [1, 3] at 4 fps: 1, 1.25, ..., 3 (9 frames, the end lands on the grid).
    let r = s
        .sample(&json!({"method": "linear", "keyframes": line(), "samples": {"fps": 4}}))
        .await;
    assert_eq!(
        floats(&r["t"]),
        (0..9).map(|k| 1.0 + k as f64 / 4.0).collect::<Vec<_>>()
    );
    // 3 fps: 1, 4/3, 5/3, 2, 7/3, 8/3, 3: on the grid too (to the tolerance).
    let r = s
        .sample(&json!({"method": "linear", "keyframes": line(), "samples": {"fps": 3}}))
        .await;
    let t = floats(&r["t"]);
    assert_eq!(t.len(), 7);
    assert_eq!(t[6], 3.0);
    // 0.8 fps: 1, 2.25, then the last key's time 3 is appended.
    let r = s
        .sample(&json!({"method": "linear", "keyframes": line(), "samples": {"fps": 0.8}}))
        .await;
    assert_eq!(floats(&r["t"]), vec![1.0, 2.25, 3.0]);
    // With a duration, nothing is appended, and frames past the end are clamped.
    let r = s
        .sample(&json!({"method": "linear", "keyframes": line(), "samples": {"fps": 0.8, "duration": 3}}))
        .await;
    assert_eq!(floats(&r["t"]), vec![1.0, 2.25, 3.5]);
    assert_all_close(&r["values"][2], &[4.0, 0.0]);
    // Duration without fps: 24 fps.
    let r = s
        .sample(&json!({"method": "linear", "keyframes": line(), "samples": {"duration": 0.5}}))
        .await;
    assert_eq!(r["count"], 13);
    assert_eq!(r["t"][12], 1.5);
}

#[tokio::test]
async fn step_mode() {
    let s = start().await;
    let r = s
        .sample(&json!({"method": "linear", "keyframes": line(), "samples": {"step": 0.5}}))
        .await;
    assert_eq!(floats(&r["t"]), vec![1.0, 1.5, 2.0, 2.5, 3.0]);
    let r = s
        .sample(&json!({"method": "linear", "keyframes": line(), "samples": {"step": 0.75}}))
        .await;
    assert_eq!(floats(&r["t"]), vec![1.0, 1.75, 2.5, 3.0]);
    // 0.2 * 10 misses 2 in f64 by a rounding error: that counts as on the grid.
    let r = s
        .sample(&json!({"method": "linear", "keyframes": line(), "samples": {"step": 0.2}}))
        .await;
    let t = floats(&r["t"]);
    assert_eq!(t.len(), 11);
    assert_eq!(t[10], 3.0);
    // A step longer than the domain: both ends.
    let r = s
        .sample(&json!({"method": "linear", "keyframes": line(), "samples": {"step": 10}}))
        .await;
    assert_eq!(floats(&r["t"]), vec![1.0, 3.0]);
}

#[tokio::test]
async fn explicit_t_keeps_order_and_duplicates() {
    let s = start().await;
    let r = s
        .sample(&json!({"method": "linear", "keyframes": line(), "samples": {"t": [2.5, 1, 2.5, 3, 1.5]}}))
        .await;
    assert_eq!(floats(&r["t"]), vec![2.5, 1.0, 2.5, 3.0, 1.5]);
    assert_eq!(first(&r["values"]), vec![3.0, 0.0, 3.0, 4.0, 1.0]);
}

/// Derivatives of one Hermite segment against the closed form.
#[tokio::test]
async fn hermite_derivatives_match_the_closed_form() {
    let s = start().await;
    // On [t0, t1] = [2, 5] (h = 3): p0 = 1, p1 = -2, m0 = 0.5, m1 = 4 (per unit t).
    let (t0, t1, p0, p1, m0, m1) = (2.0_f64, 5.0_f64, 1.0_f64, -2.0_f64, 0.5_f64, 4.0_f64);
    let keys = json!([
        {"t": t0, "value": [p0, 0], "tangent": [m0, 0]},
        {"t": t1, "value": [p1, 1], "tangent": [m1, 0]},
    ]);
    let ts: Vec<f64> = (0..=12).map(|k| t0 + (t1 - t0) * k as f64 / 12.0).collect();
    let r = s
        .sample(&json!({"method": "hermite", "keyframes": keys, "samples": {"t": ts}, "derivatives": 2}))
        .await;
    let h = t1 - t0;
    for (i, &t) in ts.iter().enumerate() {
        let u: f64 = (t - t0) / h;
        let (h00, h10, h01, h11) = (
            2.0 * u.powi(3) - 3.0 * u * u + 1.0,
            u.powi(3) - 2.0 * u * u + u,
            -2.0 * u.powi(3) + 3.0 * u * u,
            u.powi(3) - u * u,
        );
        let p = h00 * p0 + h10 * h * m0 + h01 * p1 + h11 * h * m1;
        let dp = ((6.0 * u * u - 6.0 * u) * p0
            + (3.0 * u * u - 4.0 * u + 1.0) * h * m0
            + (-6.0 * u * u + 6.0 * u) * p1
            + (3.0 * u * u - 2.0 * u) * h * m1)
            / h;
        let ddp = ((12.0 * u - 6.0) * p0
            + (6.0 * u - 4.0) * h * m0
            + (-12.0 * u + 6.0) * p1
            + (6.0 * u - 2.0) * h * m1)
            / (h * h);
        assert!(close(r["values"][i][0].as_f64().unwrap(), p), "p at {t}");
        assert!(
            close(r["derivatives"][i][0].as_f64().unwrap(), dp),
            "dp at {t}"
        );
        assert!(
            close(r["second_derivatives"][i][0].as_f64().unwrap(), ddp),
            "ddp at {t}"
        );
    }
    // End tangents are the given dP/dt.
    assert_close(&r["derivatives"][0][0], m0);
    assert_close(&r["derivatives"][12][0], m1);
    assert_close(&r["values"][12][1], 1.0);
}

#[tokio::test]
async fn hermite_tangents_may_break_at_a_key() {
    let s = start().await;
    let keys = json!([
        {"t": 0, "value": 0, "out_tangent": 1},
        {"t": 1, "value": 1, "in_tangent": 1, "out_tangent": -2},
        {"t": 2, "value": 0, "in_tangent": 0},
    ]);
    let r = s
        .sample(&json!({"method": "hermite", "keyframes": keys, "samples": {"t": [0, 0.999999999, 1, 2]}, "derivatives": 1}))
        .await;
    assert_eq!(first(&r["values"])[2], 1.0);
    let d = first(&r["derivatives"]);
    // Sampled 1e-9 before the key: the slope there differs from the
    // arriving one by that times the second derivative (under 10 here).
    assert!((d[1] - 1.0).abs() < 1e-7, "arriving slope {}", d[1]);
    assert!(close(d[2], -2.0));
    assert!(close(d[3], 0.0));
}

#[tokio::test]
async fn extrapolation_modes() {
    let s = start().await;
    let keys = json!([{"t": 0, "value": 0}, {"t": 1, "value": 1}, {"t": 2, "value": 3}]);
    let ts = json!([-1, 0.5, 2, 3, 4.5]);
    let ask = |mode: &str| json!({"method": "linear", "keyframes": keys, "samples": {"t": ts}, "extrapolate": mode, "derivatives": 1});
    let r = s.sample(&ask("clamp")).await;
    assert_eq!(floats(&r["t"]), vec![-1.0, 0.5, 2.0, 3.0, 4.5]);
    assert_eq!(first(&r["values"]), vec![0.0, 0.5, 3.0, 3.0, 3.0]);
    assert_eq!(first(&r["derivatives"]), vec![0.0, 1.0, 2.0, 0.0, 0.0]);
    let r = s.sample(&ask("extend")).await;
    assert_eq!(first(&r["values"]), vec![-1.0, 0.5, 3.0, 5.0, 8.0]);
    assert_eq!(first(&r["derivatives"]), vec![1.0, 1.0, 2.0, 2.0, 2.0]);
    let r = s.sample(&ask("periodic")).await;
    // -1 wraps to 1, 3 to 1, 4.5 to 0.5; the asked-for t is reported (the
    // contract: rows line up with the client's clock).
    assert_eq!(floats(&r["t"]), vec![-1.0, 0.5, 2.0, 3.0, 4.5]);
    assert_eq!(first(&r["values"]), vec![1.0, 0.5, 3.0, 1.0, 0.5]);
    let r = s
        .sample(&json!({"method": "linear", "keyframes": keys, "samples": {"t": [-0.5, 0.5, 2.5, 3.5]}, "extrapolate": "periodic"}))
        .await;
    assert_eq!(floats(&r["t"]), vec![-0.5, 0.5, 2.5, 3.5]);
    assert_eq!(first(&r["values"]), vec![2.0, 0.5, 0.5, 2.0]);
    let r = s.post("/v1/sample", &ask("error")).await;
    r.assert_problem(422, Some("/samples/t/0"));
    // Inside the domain, "error" is no error.
    let r = s
        .sample(&json!({"method": "linear", "keyframes": keys, "samples": {"t": [0, 2]}, "extrapolate": "error"}))
        .await;
    assert_eq!(first(&r["values"]), vec![0.0, 3.0]);
    // A parameter a hair from a node (1e-310 from 0) is that node, not a NaN.
    let r = s
        .sample(&json!({"method": "lagrange", "keyframes": keys, "samples": {"t": [1e-310]}, "derivatives": 2}))
        .await;
    assert_eq!(first(&r["values"]), vec![0.0]);
    // Lagrange extends its one polynomial: through (0,0), (1,1), (2,3) it is (t^2 + t)/2.
    let r = s
        .sample(&json!({"method": "lagrange", "keyframes": keys, "samples": {"t": [3, -2]}, "extrapolate": "extend"}))
        .await;
    let v = first(&r["values"]);
    assert!(close(v[0], 6.0) && close(v[1], 1.0), "{v:?}");
}

#[tokio::test]
async fn step_holds() {
    let s = start().await;
    let keys = json!([{"t": 0, "value": 1}, {"t": 1, "value": 2}, {"t": 2, "value": 3}]);
    let ts = json!([-1, 0, 0.5, 1, 1.5, 2, 3]);
    let r = s
        .sample(&json!({"method": "step", "keyframes": keys, "samples": {"t": ts}, "derivatives": 2, "extrapolate": "extend"}))
        .await;
    assert_eq!(first(&r["values"]), vec![1.0, 1.0, 1.0, 2.0, 2.0, 3.0, 3.0]);
    assert!(first(&r["derivatives"]).iter().all(|&d| d == 0.0));
    let r = s
        .sample(&json!({"method": "step", "params": {"hold": "next"}, "keyframes": keys, "samples": {"t": ts}}))
        .await;
    assert_eq!(first(&r["values"]), vec![1.0, 1.0, 2.0, 2.0, 3.0, 3.0, 3.0]);
    let c = s
        .coefficients(&json!({"method": "step", "params": {"hold": "next"}, "keyframes": keys}))
        .await;
    assert_eq!(c["segments"][0]["degree"], 0);
    assert_eq!(c["segments"][0]["coefficients"], json!([[2.0]]));
    assert_eq!(c["segments"][1]["coefficients"], json!([[3.0]]));
    // One key: a constant on [t0, t0].
    let r = s
        .sample(&json!({"method": "step", "keyframes": [{"t": 5, "value": [1, 2, 3, 4]}], "samples": {"count": 3}}))
        .await;
    assert_eq!(
        r["values"],
        json!([
            [1.0, 2.0, 3.0, 4.0],
            [1.0, 2.0, 3.0, 4.0],
            [1.0, 2.0, 3.0, 4.0]
        ])
    );
    assert_eq!(r["domain"], json!([5.0, 5.0]));
    let c = s
        .coefficients(&json!({"method": "lagrange", "keyframes": [{"t": 5, "value": 7}]}))
        .await;
    assert_eq!(
        c["segments"],
        json!([{"interval": [5.0, 5.0], "degree": 0, "coefficients": [[7.0]], "digits_lost": 0.0}])
    );
}

#[tokio::test]
async fn coefficient_variables_and_bases_agree() {
    let s = start().await;
    // One Hermite segment on [2, 4]: P(u) = u^3 - u^2 + 1 in local u = (t - 2)/2
    // (tangents per unit t are halved: P'(u=1) = 1 -> dP/dt = 0.5).
    let keys = json!([{"t": 2, "value": 1, "tangent": 0}, {"t": 4, "value": 1, "tangent": 0.5}]);
    let ask = |extra: Value| {
        let mut b = json!({"method": "hermite", "keyframes": keys});
        for (k, v) in extra.as_object().unwrap() {
            b[k] = v.clone();
        }
        b
    };
    let local = s.coefficients(&ask(json!({}))).await;
    assert_all_close(
        &local["segments"][0]["coefficients"][0],
        &[1.0, -1.0, 0.0, 1.0],
    );
    // Shifted x = t - 2 = 2u: x^3/8 - x^2/4 + 1.
    let shifted = s.coefficients(&ask(json!({"variable": "shifted"}))).await;
    assert_eq!(shifted["variable"], "shifted");
    assert_all_close(
        &shifted["segments"][0]["coefficients"][0],
        &[0.125, -0.25, 0.0, 1.0],
    );
    // Global: (t-2)^3/8 = t^3/8 - 3t^2/4 + 3t/2 - 1 and -(t-2)^2/4 = -t^2/4 + t - 1,
    // so with the + 1: t^3/8 - t^2 + 5t/2 - 1.
    let global = s.coefficients(&ask(json!({"variable": "global"}))).await;
    assert_all_close(
        &global["segments"][0]["coefficients"][0],
        &[0.125, -1.0, 2.5, -1.0],
    );
    // Bernstein control values of u^3 - u^2 + 1: 1, 1, 2/3, 1.
    let bern = s.coefficients(&ask(json!({"basis": "bernstein"}))).await;
    assert_eq!(bern["order"], "control_points");
    assert_all_close(
        &bern["segments"][0]["coefficients"][0],
        &[1.0, 1.0, 2.0 / 3.0, 1.0],
    );
}

#[tokio::test]
async fn every_method_passes_through_its_keys_in_every_dimension() {
    let s = start().await;
    for dim in 1..=4usize {
        let keys: Vec<Value> = (0..6)
            .map(|i| {
                let t = i as f64 * 0.7 + (i * i) as f64 * 0.05;
                let v: Vec<f64> = (0..dim)
                    .map(|d| ((i + 1) * (d + 2)) as f64 * 0.37 - 1.0)
                    .collect();
                json!({"t": t, "value": v, "tangent": 0.5})
            })
            .collect();
        let ts: Vec<f64> = keys.iter().map(|k| k["t"].as_f64().unwrap()).collect();
        for (method, params) in [
            ("step", json!({})),
            ("linear", json!({})),
            ("lagrange", json!({})),
            ("hermite", json!({})),
            ("quadratic_spline", json!({})),
            ("cubic_spline", json!({"bc": "natural"})),
            ("cubic_spline", json!({})),
            ("monotone_cubic", json!({"variant": "steffen"})),
            ("monotone_cubic", json!({"variant": "makima"})),
            ("catmull_rom", json!({})),
            ("catmull_rom", json!({"alpha": 0.5, "tension": 0.3})),
            (
                "kochanek_bartels",
                json!({"tension": 0.2, "continuity": -0.4, "bias": 0.5}),
            ),
            ("composite_bezier", json!({"auto": "clamped"})),
        ] {
            let keys: Vec<Value> = keys
                .iter()
                .map(|k| {
                    let mut k = k.clone();
                    if method != "hermite" {
                        k.as_object_mut().unwrap().remove("tangent");
                    }
                    k
                })
                .collect();
            let r = s
                .sample(&json!({"method": method, "params": params, "keyframes": keys, "samples": {"t": ts}}))
                .await;
            assert_eq!(r["dimension"], dim);
            for (i, k) in keys.iter().enumerate() {
                let want: Vec<f64> = floats(&k["value"]);
                let got = floats(&r["values"][i]);
                for (g, w) in got.iter().zip(&want) {
                    assert!(close(*g, *w), "{method} dim {dim} key {i}: {g} vs {w}");
                }
            }
        }
    }
}

/// At Unix times t's own grid is coarse (2.4e-7 s at 1.7e9): a step grid
/// never writes a time twice (its last point rounding onto the end), and a
/// grid by distance reports the distance at the t it returns (checked by
/// `/v1/query` `length` up to that t), not the target t was rounded from.
#[tokio::test]
async fn unix_times_write_each_time_once_and_honest_distances() {
    let s = start().await;
    let t0 = 1.7e9;
    for ulps in 1..40 {
        let end = t0 + ulps as f64 * 3e-7 + 1e-7;
        let keys = json!([{"t": t0, "value": 0}, {"t": end, "value": 1}]);
        for step in [3e-7, 5e-7, 1.3e-6] {
            let r = s
                .sample(&json!({"method": "linear", "keyframes": keys, "samples": {"step": step}}))
                .await;
            let t = floats(&r["t"]);
            assert!(
                t.windows(2).all(|w| w[0] < w[1]),
                "end {end:?} step {step}: {t:?}"
            );
            assert_eq!(*t.last().unwrap(), end);
        }
    }
    let keys = json!([
        {"t": t0, "value": [0, 0]}, {"t": t0 + 3.0, "value": [2, 3]},
        {"t": t0 + 7.0, "value": [5, -1]}, {"t": t0 + 10.0, "value": [9, 2]}
    ]);
    let r = s
        .sample(
            &json!({"method": "cubic_spline", "keyframes": keys, "samples": {"count": 41},
                        "parameterization": "arc_length", "include_arc_length": true}),
        )
        .await;
    let (t, arc) = (floats(&r["t"]), floats(&r["arc_length"]));
    let queries: Vec<Value> = t
        .iter()
        .map(|&tk| json!({"length": {"t": [t0, tk]}}))
        .collect();
    let q = s
        .post(
            "/v1/query",
            &json!({"method": "cubic_spline", "keyframes": keys, "queries": queries}),
        )
        .await
        .json();
    let total = *arc.last().unwrap();
    for (k, d) in arc.iter().enumerate() {
        let want = q["answers"][k]["length"]["length"].as_f64().unwrap();
        assert!(
            (d - want).abs() <= 1e-12 * total,
            "sample {k} at t = {}: {d} vs {want}",
            t[k]
        );
    }
}
