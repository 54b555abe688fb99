//! Curves for paths through HTTP: Catmull-Rom, TCB, Bezier, composite Bezier,
//! B-splines and NURBS, transforms. Seed examples 6, 7 and 8.

mod common;

use common::{Server, assert_all_close, close, floats, start};
use serde_json::{Value, json};

fn rows(v: &Value) -> Vec<Vec<f64>> {
    v.as_array().unwrap().iter().map(floats).collect()
}

/// Local Hermite coefficients, highest power first: [a, b, c, d] from h0..h3.
fn hermite_desc(h0: f64, h1: f64, h2: f64, h3: f64) -> [f64; 4] {
    [
        2.0 * h0 - 2.0 * h1 + h2 + h3,
        -3.0 * h0 + 3.0 * h1 - 2.0 * h2 - h3,
        h2,
        h0,
    ]
}

/// 6. Catmull-Rom: on even keys the segment's Hermite data are P0, P1,
/// (P1 - P-1)/2, (P2 - P0)/2 in the local parameter; passes every key; C1.
#[tokio::test]
async fn seed_example_6_catmull_rom_tangents() {
    let s = start().await;
    let p = [[0.0, 0.0], [1.0, 2.0], [3.0, 3.0], [4.0, 0.0], [6.0, 1.0]];
    for (times, params) in [
        (vec![0.0, 1.0, 2.0, 3.0, 4.0], json!({})),
        (
            vec![0.0, 1.0, 2.0, 3.0, 4.0],
            json!({"alpha": 0, "tension": 0}),
        ),
        // alpha 0 spaces the knots evenly whatever the times: the same local data.
        (vec![0.0, 0.5, 2.0, 2.5, 4.0], json!({"alpha": 0})),
    ] {
        let keys: Vec<Value> = times
            .iter()
            .zip(&p)
            .map(|(t, v)| json!({"t": t, "value": v}))
            .collect();
        let c = s
            .coefficients(&json!({"method": "catmull_rom", "params": params, "keyframes": keys}))
            .await;
        for i in 1..3 {
            for d in 0..2 {
                let want = hermite_desc(
                    p[i][d],
                    p[i + 1][d],
                    (p[i + 1][d] - p[i - 1][d]) / 2.0,
                    (p[i + 2][d] - p[i][d]) / 2.0,
                );
                assert_all_close(&c["segments"][i]["coefficients"][d], &want);
            }
        }
        // Through every key.
        let r = s
            .sample(&json!({"method": "catmull_rom", "params": params, "keyframes": keys, "samples": {"t": times}, "derivatives": 1}))
            .await;
        for (got, want) in rows(&r["values"]).iter().zip(&p) {
            assert!(close(got[0], want[0]) && close(got[1], want[1]));
        }
    }
    // C1 in t at the keys (knots at the times, uneven): one-sided slopes agree.
    let times = [0.0, 0.7, 1.1, 2.9, 4.0];
    let keys: Vec<Value> = times
        .iter()
        .zip(&p)
        .map(|(t, v)| json!({"t": t, "value": v}))
        .collect();
    let c = s
        .coefficients(&json!({"method": "catmull_rom", "keyframes": keys, "variable": "shifted"}))
        .await;
    for i in 1..4 {
        let (left, right) = (&c["segments"][i - 1], &c["segments"][i]);
        let h = times[i] - times[i - 1];
        for d in 0..2 {
            let l = floats(&left["coefficients"][d]);
            let r = floats(&right["coefficients"][d]);
            let slope_left = 3.0 * l[0] * h * h + 2.0 * l[1] * h + l[2];
            assert!(
                (slope_left - r[2]).abs() < 1e-12 * (1.0 + r[2].abs()),
                "C1 at key {i}"
            );
        }
    }
}

#[tokio::test]
async fn centripetal_and_chordal_agree_with_the_barry_goldman_pyramid() {
    let fixture: Value = serde_json::from_str(include_str!("fixtures/catmull_rom.json")).unwrap();
    let s = start().await;
    for case in fixture["cases"].as_array().unwrap() {
        let r = s
            .sample(
                &json!({"method": "catmull_rom", "params": {"alpha": case["alpha"]},
                            "keyframes": case["keyframes"], "samples": {"t": case["t"]}}),
            )
            .await;
        for (got, want) in rows(&r["values"]).iter().zip(rows(&case["values"])) {
            for (g, w) in got.iter().zip(&want) {
                // Two exact formulations of one cubic, in different operation orders.
                assert!(
                    (g - w).abs() < 1e-12 * (1.0 + w.abs()),
                    "alpha {}: {g} vs {w}",
                    case["alpha"]
                );
            }
        }
    }
}

#[tokio::test]
async fn catmull_rom_options() {
    let s = start().await;
    // Coincident consecutive points with alpha > 0: finite, through the keys.
    let keys = json!([
        {"t": 0, "value": [0, 0]}, {"t": 1, "value": [1, 1]}, {"t": 2, "value": [1, 1]}, {"t": 3, "value": [2, 0]}
    ]);
    for alpha in [0.5, 1.0] {
        let r = s
            .sample(&json!({"method": "catmull_rom", "params": {"alpha": alpha}, "keyframes": keys, "derivatives": 2, "samples": {"count": 31}}))
            .await;
        assert!(rows(&r["values"]).iter().flatten().all(|x| x.is_finite()));
        assert_all_close(&r["values"][10], &[1.0, 1.0]);
    }
    // Tension 1: zero tangents, each segment eases in and out (P'(key) = 0).
    let r = s
        .sample(&json!({"method": "catmull_rom", "params": {"tension": 1}, "keyframes": keys, "derivatives": 1, "samples": {"t": [1, 3]}}))
        .await;
    assert_eq!(
        rows(&r["derivatives"]),
        vec![vec![0.0, 0.0], vec![0.0, 0.0]]
    );
    // Closed: the last key repeats the first; C1 across the join.
    let square = json!([
        {"t": 0, "value": [0, 0]}, {"t": 1, "value": [1, 0]}, {"t": 2, "value": [1, 1]},
        {"t": 3, "value": [0, 1]}, {"t": 4, "value": [0, 0]}
    ]);
    for params in [
        json!({"closed": true}),
        json!({"closed": true, "alpha": 0.5}),
    ] {
        let r = s
            .sample(&json!({"method": "catmull_rom", "params": params, "keyframes": square, "derivatives": 1, "samples": {"t": [0, 4]}}))
            .await;
        let d = rows(&r["derivatives"]);
        assert!(
            close(d[0][0], d[1][0]) && close(d[0][1], d[1][1]),
            "{params}: {d:?}"
        );
        // The wrapped neighbours: at (0, 0) between (0, 1) and (1, 0): (P1 - P_{-1}) / 2 = (0.5, -0.5).
        if params.get("alpha").is_none() {
            assert_all_close(&r["derivatives"][0], &[0.5, -0.5]);
        }
    }
    let open =
        json!([{"t": 0, "value": [0, 0]}, {"t": 1, "value": [1, 0]}, {"t": 2, "value": [1, 1]}]);
    let r = s
        .post(
            "/v1/sample",
            &json!({"method": "catmull_rom", "params": {"closed": true}, "keyframes": open}),
        )
        .await;
    r.assert_problem(422, Some("/keyframes/2/value"));
    // Clamped ends: the phantom is the end point itself; the end tangent is half the secant.
    let r = s
        .sample(&json!({"method": "catmull_rom", "params": {"ends": "clamp"}, "keyframes": open, "derivatives": 1, "samples": {"t": [0]}}))
        .await;
    assert_all_close(&r["derivatives"][0], &[0.5, 0.0]);
    let r = s
        .sample(&json!({"method": "catmull_rom", "keyframes": open, "derivatives": 1, "samples": {"t": [0]}}))
        .await;
    assert_all_close(&r["derivatives"][0], &[1.0, 0.0]);
    for (params, pointer) in [
        (json!({"alpha": 1.5}), "/params/alpha"),
        (json!({"tension": -0.1}), "/params/tension"),
    ] {
        let r = s
            .post(
                "/v1/sample",
                &json!({"method": "catmull_rom", "params": params, "keyframes": open}),
            )
            .await;
        r.assert_problem(422, Some(pointer));
    }
}

#[tokio::test]
async fn kochanek_bartels() {
    let s = start().await;
    let p = [0.0, 1.0, 3.0, 2.0, 5.0];
    let keys: Vec<Value> = p
        .iter()
        .enumerate()
        .map(|(i, v)| json!({"t": i, "value": v}))
        .collect();
    // All zero: Catmull-Rom on even keys.
    let kb = s
        .coefficients(&json!({"method": "kochanek_bartels", "keyframes": keys}))
        .await;
    let cr = s
        .coefficients(&json!({"method": "catmull_rom", "keyframes": keys}))
        .await;
    for i in 1..3 {
        assert_all_close(
            &kb["segments"][i]["coefficients"][0],
            &floats(&cr["segments"][i]["coefficients"][0]),
        );
    }
    // Key 2 with continuity -1 (box corners): the leaving tangent is the
    // outgoing difference, the arriving one the incoming difference; with
    // continuity 1 (inverted corners) the other way round (Kochanek and
    // Bartels 1984: source (1 + c)/2 on the incoming difference, (1 - c)/2 on
    // the outgoing; destination the c's swapped).
    for (c, leaving, arriving) in [
        (-1, p[3] - p[2], p[2] - p[1]),
        (1, p[2] - p[1], p[3] - p[2]),
    ] {
        let mut with_tcb = keys.clone();
        with_tcb[2]["tcb"] = json!([0, c, 0]);
        let r = s
            .sample(&json!({"method": "kochanek_bartels", "keyframes": with_tcb, "derivatives": 1, "samples": {"t": [2, 1.999999999999]}}))
            .await;
        let d = rows(&r["derivatives"]);
        assert!(close(d[0][0], leaving), "c = {c}: leaving {d:?}");
        // 1e-12 before the key the slope is within about 1e-11 of the
        // arriving tangent (the second derivative is a few units): 1e-9.
        assert!((d[1][0] - arriving).abs() < 1e-9, "c = {c}: arriving {d:?}");
    }
    // Tension 1 everywhere: flat at every key.
    let r = s
        .sample(&json!({"method": "kochanek_bartels", "params": {"tension": 1}, "keyframes": keys, "derivatives": 1, "samples": {"t": [0, 1, 2, 3, 4]}}))
        .await;
    assert!(rows(&r["derivatives"]).iter().all(|d| d[0] == 0.0));
    let r = s
        .post(
            "/v1/sample",
            &json!({"method": "kochanek_bartels", "params": {"bias": 2}, "keyframes": keys}),
        )
        .await;
    r.assert_problem(422, Some("/params/bias"));
    let mut bad = keys.clone();
    bad[1]["tcb"] = json!([0, 0, -1.5]);
    let r = s
        .post(
            "/v1/sample",
            &json!({"method": "kochanek_bartels", "keyframes": bad}),
        )
        .await;
    r.assert_problem(422, Some("/keyframes/1/tcb/2"));
    let mut with_tcb = keys.clone();
    with_tcb[2]["tcb"] = json!([0, 1, 0]);
    let r = s
        .post(
            "/v1/sample",
            &json!({"method": "catmull_rom", "keyframes": with_tcb}),
        )
        .await;
    r.assert_problem(422, Some("/keyframes/2/tcb"));
}

fn bernstein_sum(control: &[[f64; 2]], u: f64) -> [f64; 2] {
    let n = control.len() - 1;
    let mut out = [0.0; 2];
    let mut binom = 1.0;
    for (i, p) in control.iter().enumerate() {
        let w = binom * u.powi(i as i32) * (1.0 - u).powi((n - i) as i32);
        out[0] += w * p[0];
        out[1] += w * p[1];
        binom = binom * (n - i) as f64 / (i + 1) as f64;
    }
    out
}

fn control(points: &[[f64; 2]]) -> Vec<Value> {
    points.iter().map(|p| json!({"value": p})).collect()
}

/// 7. Cubic Bezier: end points, end tangents, convex hull; Bernstein weights of any degree.
#[tokio::test]
async fn seed_example_7_bezier() {
    let s = start().await;
    let pts = [[0.0, 0.0], [1.0, 3.0], [4.0, 3.0], [5.0, 0.5]];
    let us: Vec<f64> = (0..=50).map(|k| k as f64 / 50.0).collect();
    let r = s
        .sample(&json!({"method": "bezier", "keyframes": control(&pts), "samples": {"t": us}, "derivatives": 1}))
        .await;
    let v = rows(&r["values"]);
    let d = rows(&r["derivatives"]);
    assert_eq!(v[0], vec![0.0, 0.0]);
    assert_eq!(v[50], vec![5.0, 0.5]);
    assert_all_close(
        &r["derivatives"][0],
        &[3.0 * (pts[1][0] - pts[0][0]), 3.0 * (pts[1][1] - pts[0][1])],
    );
    assert_all_close(
        &r["derivatives"][50],
        &[3.0 * (pts[3][0] - pts[2][0]), 3.0 * (pts[3][1] - pts[2][1])],
    );
    assert!(d.iter().all(|x| x.iter().all(|c| c.is_finite())));
    // Convex hull (the quadrilateral is convex, counter-clockwise: 0, 3, 2, 1 order).
    let hull = [pts[0], pts[3], pts[2], pts[1]];
    for (k, p) in v.iter().enumerate() {
        let want = bernstein_sum(&pts, us[k]);
        assert!(close(p[0], want[0]) && close(p[1], want[1]));
        for e in 0..4 {
            let (a, b) = (hull[e], hull[(e + 1) % 4]);
            let cross = (b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0]);
            assert!(cross >= -1e-12, "sample {k} outside the hull");
        }
    }
    // Degrees 1, 2 and 6 against the Bernstein sum.
    for pts in [
        vec![[0.0, 1.0], [2.0, -1.0]],
        vec![[0.0, 0.0], [1.0, 2.0], [2.0, 0.0]],
        vec![
            [0.0, 0.0],
            [1.0, 2.0],
            [2.0, -1.0],
            [3.0, 4.0],
            [4.0, 0.0],
            [5.0, 1.0],
            [6.0, -2.0],
        ],
    ] {
        let r = s
            .sample(&json!({"method": "bezier", "keyframes": control(&pts), "samples": {"t": us}}))
            .await;
        for (k, p) in rows(&r["values"]).iter().enumerate() {
            let want = bernstein_sum(&pts, us[k]);
            assert!(
                close(p[0], want[0]) && close(p[1], want[1]),
                "degree {}",
                pts.len() - 1
            );
        }
        let c = s
            .coefficients(
                &json!({"method": "bezier", "keyframes": control(&pts), "basis": "bernstein"}),
            )
            .await;
        assert_eq!(c["segments"][0]["degree"], pts.len() - 1);
        assert_eq!(
            floats(&c["segments"][0]["coefficients"][1]),
            pts.iter().map(|p| p[1]).collect::<Vec<_>>()
        );
    }
}

#[tokio::test]
async fn bezier_degree_64_split_and_domain() {
    let s = start().await;
    // Degree 64 with control points evenly on a line: the curve is the line itself (linear precision).
    let pts: Vec<[f64; 2]> = (0..=64)
        .map(|i| [i as f64 / 64.0, 2.0 * i as f64 / 64.0 - 1.0])
        .collect();
    let us: Vec<f64> = (0..=40).map(|k| k as f64 / 40.0).collect();
    let r = s
        .sample(&json!({"method": "bezier", "keyframes": control(&pts), "samples": {"t": us}, "derivatives": 2}))
        .await;
    for (k, p) in rows(&r["values"]).iter().enumerate() {
        assert!(
            (p[0] - us[k]).abs() < 1e-12 && (p[1] - (2.0 * us[k] - 1.0)).abs() < 1e-12,
            "{p:?}"
        );
    }
    for dd in rows(&r["derivatives"]) {
        assert!(
            (dd[0] - 1.0).abs() < 1e-10 && (dd[1] - 2.0).abs() < 1e-10,
            "{dd:?}"
        );
    }
    // Split at 0.25: two segments whose ends meet at P(0.25), on the domain [0, 2].
    let pts = [[0.0, 0.0], [1.0, 3.0], [4.0, 3.0], [5.0, 0.5]];
    let c = s
        .coefficients(
            &json!({"method": "bezier", "params": {"split_at": 0.25, "domain": [0, 2]},
                              "keyframes": control(&pts), "basis": "bernstein"}),
        )
        .await;
    let segs = c["segments"].as_array().unwrap();
    assert_eq!(segs.len(), 2);
    assert_all_close(&segs[0]["interval"], &[0.0, 0.5]);
    assert_all_close(&segs[1]["interval"], &[0.5, 2.0]);
    let mid = bernstein_sum(&pts, 0.25);
    for d in 0..2 {
        let left = floats(&segs[0]["coefficients"][d]);
        let right = floats(&segs[1]["coefficients"][d]);
        assert_eq!(left[0], pts[0][d]);
        assert_eq!(right[3], pts[3][d]);
        assert!(close(left[3], mid[d]) && close(right[0], mid[d]));
    }
    // On the domain [0, 2] the same curve is reached at t = 2u; dP/dt halves.
    let r = s
        .sample(&json!({"method": "bezier", "params": {"domain": [0, 2]}, "keyframes": control(&pts), "samples": {"t": [0.5, 0]}, "derivatives": 1}))
        .await;
    assert_all_close(&r["values"][0], &mid);
    assert_all_close(&r["derivatives"][1], &[1.5, 4.5]);
    let r = s
        .post(
            "/v1/sample",
            &json!({"method": "bezier", "keyframes": [{"t": 0, "value": 1}, {"value": 2}]}),
        )
        .await;
    r.assert_problem(422, Some("/keyframes/0/t"));
    let r = s
        .post(
            "/v1/sample",
            &json!({"method": "bezier", "params": {"split_at": 1}, "keyframes": control(&pts)}),
        )
        .await;
    r.assert_problem(422, Some("/params/split_at"));
    let r = s
        .post(
            "/v1/sample",
            &json!({"method": "bezier", "params": {"domain": [1, 1]}, "keyframes": control(&pts)}),
        )
        .await;
    r.assert_problem(422, Some("/params/domain"));
}

/// 8. Joining and transforming Bezier curves.
#[tokio::test]
async fn seed_example_8_joins_and_transforms() {
    let s = start().await;
    // Mirrored handles at the middle key: C1; only collinear: G1; else C0.
    let joined = |in_handle: [f64; 2], out_handle: [f64; 2]| {
        json!({"method": "composite_bezier", "keyframes": [
            {"t": 0, "value": [0, 0], "out_handle": [0, 1]},
            {"t": 1, "value": [2, 2], "in_handle": in_handle, "out_handle": out_handle},
            {"t": 2, "value": [4, 0], "in_handle": [4, 1]}
        ]})
    };
    for (inh, outh, want) in [
        ([1.0, 2.0], [3.0, 2.0], "C1"),
        ([1.0, 2.0], [4.0, 2.0], "G1"),
        ([1.0, 2.0], [3.0, 3.0], "C0"),
    ] {
        let mut body = joined(inh, outh);
        body["samples"] = json!({"t": [0.999999999, 1.0, 2.0]});
        body["derivatives"] = json!(1);
        let r = s.sample(&body).await;
        assert_eq!(r["continuity"], json!([want]));
        // C0 always: the pieces share the key.
        assert_all_close(&r["values"][1], &[2.0, 2.0]);
        let d = rows(&r["derivatives"]);
        // Leaving the key: 3 (H_out - P) / h.
        assert!(close(d[1][0], 3.0 * (outh[0] - 2.0)) && close(d[1][1], 3.0 * (outh[1] - 2.0)));
        // Arriving: 3 (P - H_in) / h, sampled 1e-9 before the key, where
        // the derivative differs by that times the second (a few units).
        assert!((d[0][0] - 3.0 * (2.0 - inh[0])).abs() < 1e-7);
        let c = s
            .coefficients(&{
                let mut b = joined(inh, outh);
                b["basis"] = json!("bernstein");
                b
            })
            .await;
        assert_eq!(c["continuity"], json!([want]));
        assert_eq!(
            floats(&c["segments"][0]["coefficients"][0]),
            vec![0.0, 0.0, inh[0], 2.0]
        );
        assert_eq!(
            floats(&c["segments"][1]["coefficients"][0]),
            vec![2.0, outh[0], 4.0, 4.0]
        );
    }
    // Tangents as derivatives: handles at P +/- h m / 3.
    let r = s
        .coefficients(
            &json!({"method": "composite_bezier", "basis": "bernstein", "keyframes": [
            {"t": 0, "value": 0, "out_tangent": 3}, {"t": 2, "value": 1, "in_tangent": 1.5}]}),
        )
        .await;
    assert_all_close(&r["segments"][0]["coefficients"][0], &[0.0, 2.0, 0.0, 1.0]);
    // Affine map of the control points == the same map of the samples.
    let pts = [[0.0, 0.0], [1.0, 3.0], [4.0, 3.0], [5.0, 0.5], [6.0, 2.0]];
    let (angle, sc, tr) = (0.7_f64, [2.0, 0.5], [1.0, -3.0]);
    let map = |p: &[f64]| {
        let (x, y) = (p[0] * sc[0], p[1] * sc[1]);
        [
            x * angle.cos() - y * angle.sin() + tr[0],
            x * angle.sin() + y * angle.cos() + tr[1],
        ]
    };
    let moved: Vec<[f64; 2]> = pts.iter().map(|p| map(p)).collect();
    let ask = |keys: Vec<Value>, transform: Value| {
        let mut b = json!({"method": "bezier", "keyframes": keys, "samples": {"count": 17}, "derivatives": 1});
        if !transform.is_null() {
            b["transform"] = transform;
        }
        b
    };
    let plain = s.sample(&ask(control(&pts), Value::Null)).await;
    let of_keys = s.sample(&ask(control(&moved), Value::Null)).await;
    let of_curve = s
        .sample(&ask(
            control(&pts),
            json!({"translate": tr, "rotate": angle, "scale": sc}),
        ))
        .await;
    let matrix = json!({"matrix": [
        [sc[0] * angle.cos(), -sc[1] * angle.sin(), tr[0]],
        [sc[0] * angle.sin(), sc[1] * angle.cos(), tr[1]],
        [0, 0, 1]]});
    let of_matrix = s.sample(&ask(control(&pts), matrix)).await;
    // A 2-D angle given as a one-element array, as the schema allows.
    let of_array = s
        .sample(&ask(
            control(&pts),
            json!({"translate": tr, "rotate": [angle], "scale": sc}),
        ))
        .await;
    assert_eq!(of_array["values"], of_curve["values"]);
    for k in 0..17 {
        let want = map(&floats(&plain["values"][k]));
        for got in [&of_keys, &of_curve, &of_matrix] {
            let g = floats(&got["values"][k]);
            assert!(
                (g[0] - want[0]).abs() < 1e-12 * 10.0 && (g[1] - want[1]).abs() < 1e-12 * 10.0,
                "{g:?} vs {want:?}"
            );
        }
    }
}

#[tokio::test]
async fn composite_bezier_auto_handles() {
    let s = start().await;
    let keys = json!([
        {"t": 0, "value": 0}, {"t": 1, "value": 1}, {"t": 2, "value": 1.1}, {"t": 3, "value": 3}, {"t": 4, "value": 0}
    ]);
    let ts: Vec<f64> = (0..=400).map(|k| k as f64 / 100.0).collect();
    let smooth = s
        .sample(&json!({"method": "composite_bezier", "keyframes": keys, "samples": {"t": ts}}))
        .await;
    assert_eq!(smooth["continuity"], json!(["C1", "C1", "C1"]));
    let clamped = s
        .sample(&json!({"method": "composite_bezier", "params": {"auto": "clamped"}, "keyframes": keys, "samples": {"t": ts}}))
        .await;
    let v: Vec<f64> = rows(&clamped["values"]).iter().map(|r| r[0]).collect();
    let key_values: [f64; 5] = [0.0, 1.0, 1.1, 3.0, 0.0];
    for (k, x) in v.iter().enumerate() {
        let seg = (k / 100).min(3);
        let (lo, hi) = (
            key_values[seg].min(key_values[seg + 1]),
            key_values[seg].max(key_values[seg + 1]),
        );
        assert!(
            *x >= lo - 1e-12 && *x <= hi + 1e-12,
            "clamped overshoots at t = {}: {x}",
            ts[k]
        );
    }
    // The smooth one leaves [1, 1.1] on the nearly flat second segment.
    let sv: Vec<f64> = rows(&smooth["values"]).iter().map(|r| r[0]).collect();
    assert!(
        sv[100..200]
            .iter()
            .any(|&x| !(1.0 - 1e-6..=1.1 + 1e-6).contains(&x))
    );
    let r = s
        .post(
            "/v1/sample",
            &json!({"method": "composite_bezier", "keyframes": [
            {"t": 0, "value": 0, "out_tangent": 1, "out_handle": 0.3}, {"t": 1, "value": 1}]}),
        )
        .await;
    r.assert_problem(422, Some("/keyframes/0/out_handle"));
}

async fn bspline(
    s: &Server,
    params: Value,
    pts: &[[f64; 2]],
    ts: &[f64],
    derivatives: u8,
) -> Value {
    s.sample(&json!({"method": "bspline", "params": params, "keyframes": control(pts), "samples": {"t": ts}, "derivatives": derivatives}))
        .await
}

#[tokio::test]
async fn bsplines_and_nurbs() {
    let s = start().await;
    let pts = [
        [0.0, 0.0],
        [1.0, 2.0],
        [3.0, 3.0],
        [4.0, 0.0],
        [6.0, 1.0],
        [7.0, -1.0],
    ];
    // Clamped (default): through the first and last control point.
    for degree in 1..=5 {
        let r = bspline(&s, json!({"degree": degree}), &pts, &[0.0, 1.0], 0).await;
        assert_eq!(
            rows(&r["values"]),
            vec![vec![0.0, 0.0], vec![7.0, -1.0]],
            "degree {degree}"
        );
    }
    // NURBS quarter circle: degree 2, weights 1, sqrt(2)/2, 1: radius 1 everywhere.
    let w = std::f64::consts::FRAC_1_SQRT_2;
    let ts: Vec<f64> = (0..=100).map(|k| k as f64 / 100.0).collect();
    let r = s
        .sample(&json!({"method": "bspline", "params": {"degree": 2, "weights": [1, w, 1]},
                        "keyframes": control(&[[1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]), "samples": {"t": ts}, "derivatives": 2}))
        .await;
    for (k, p) in rows(&r["values"]).iter().enumerate() {
        let radius = p[0].hypot(p[1]);
        assert!((radius - 1.0).abs() < 1e-12, "radius {radius} at {}", ts[k]);
    }
    // Velocity is tangent to the circle: P . P' = 0.
    for (p, d) in rows(&r["values"]).iter().zip(rows(&r["derivatives"])) {
        assert!((p[0] * d[0] + p[1] * d[1]).abs() < 1e-12);
    }
    let c = s
        .post("/v1/coefficients", &json!({"method": "bspline", "params": {"degree": 2, "weights": [1, w, 1]},
                                          "keyframes": control(&[[1.0, 0.0], [1.0, 1.0], [0.0, 1.0]])}))
        .await;
    c.assert_problem(422, Some("/params/weights"));
    // Uniform cubic: at the knots, (P[i-1] + 4 P[i] + P[i+1]) / 6.
    let r = bspline(
        &s,
        json!({"knots": "uniform"}),
        &pts,
        &[0.0, 1.0 / 3.0, 2.0 / 3.0, 1.0],
        0,
    )
    .await;
    for (k, got) in rows(&r["values"]).iter().enumerate() {
        for d in 0..2 {
            let want = (pts[k][d] + 4.0 * pts[k + 1][d] + pts[k + 2][d]) / 6.0;
            assert!(close(got[d], want), "knot {k}: {got:?}");
        }
    }
    // Explicit knots equal to the clamped ones give the same curve; one polynomial per span.
    let knots = json!([0, 0, 0, 0, 1.0 / 3.0, 2.0 / 3.0, 1, 1, 1, 1]);
    let a = bspline(&s, json!({"knots": knots}), &pts, &ts, 2).await;
    let b = bspline(&s, json!({}), &pts, &ts, 2).await;
    assert_eq!(a["values"], b["values"]);
    let c = s
        .coefficients(&json!({"method": "bspline", "keyframes": control(&pts)}))
        .await;
    let segs = c["segments"].as_array().unwrap();
    assert_eq!(segs.len(), 3);
    assert_all_close(&segs[1]["interval"], &[1.0 / 3.0, 2.0 / 3.0]);
    // The pieces reproduce the samples (C2 cubic).
    for (k, &t) in ts.iter().enumerate() {
        let seg = ((t * 3.0).floor() as usize).min(2);
        let [t0, t1] = [0, 1].map(|j| segs[seg]["interval"][j].as_f64().unwrap());
        let u = (t - t0) / (t1 - t0);
        for d in 0..2 {
            let v = floats(&segs[seg]["coefficients"][d])
                .iter()
                .fold(0.0, |acc, c| acc * u + c);
            let want = b["values"][k][d].as_f64().unwrap();
            assert!((v - want).abs() < 1e-12 * (1.0 + want.abs()), "t {t}");
        }
    }
    // Closed: periodic, the keys end by repeating the first point (dropped
    // before the polygon wraps); value and slopes meet at the ends.
    let square = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0], [0.0, 0.0]];
    let r = bspline(&s, json!({"closed": true}), &square, &[0.0, 1.0], 2).await;
    let (v, d1, d2) = (
        rows(&r["values"]),
        rows(&r["derivatives"]),
        rows(&r["second_derivatives"]),
    );
    for k in 0..2 {
        assert!(close(v[0][k], v[1][k]) && close(d1[0][k], d1[1][k]) && close(d2[0][k], d2[1][k]));
    }
    // At the start knot of a uniform cubic: (P0 + 4 P1 + P2) / 6.
    assert_all_close(&r["values"][0], &[5.0 / 6.0, 1.0 / 6.0]);
}

#[tokio::test]
async fn bad_bspline_and_transform_params() {
    let s = start().await;
    let pts = control(&[[0.0, 0.0], [1.0, 2.0], [3.0, 3.0], [4.0, 0.0]]);
    let cases = [
        (json!({"degree": 11}), "/params/degree"),
        (json!({"degree": 0}), "/params/degree"),
        (json!({"degree": 4}), "/keyframes"),
        (json!({"knots": [0, 0, 0, 0, 1, 1, 1]}), "/params/knots"),
        (
            json!({"knots": [0, 0, 0, 0, 1, 1, 0.5, 1]}),
            "/params/knots/6",
        ),
        (
            json!({"knots": [0, 0, 0, 0, 0, 1, 1, 1]}),
            "/params/knots/4",
        ),
        (json!({"weights": [1, 1, 0, 1]}), "/params/weights/2"),
        (json!({"weights": [1, 1]}), "/params/weights"),
        (
            json!({"closed": true, "knots": "uniform", "degree": 2}),
            "/params/knots",
        ),
        // The former rule (first point not repeated) states the rule.
        (json!({"closed": true, "degree": 2}), "/keyframes/3/value"),
    ];
    for (params, pointer) in cases {
        let r = s
            .post(
                "/v1/sample",
                &json!({"method": "bspline", "params": params, "keyframes": pts}),
            )
            .await;
        r.assert_problem(422, Some(pointer));
    }
    let r = s
        .post(
            "/v1/sample",
            &json!({"method": "bspline", "params": {"knots": "open"}, "keyframes": pts}),
        )
        .await;
    r.assert_problem(400, Some("/params/knots"));
    let two = json!([{"t": 0, "value": [0, 0]}, {"t": 1, "value": [1, 1]}]);
    for (transform, pointer) in [
        (json!({"translate": [1, 2, 3]}), "/transform/translate"),
        (json!({"rotate": [0, 0, 0, 1]}), "/transform/rotate"),
        (json!({"matrix": [[1, 0], [0, 1]]}), "/transform/matrix"),
        (
            json!({"matrix": [[1, 0, 0], [0, 1], [0, 0, 1]]}),
            "/transform/matrix/1",
        ),
        (
            json!({"matrix": [[1, 0, 0], [0, 1, 0], [0, 1, 1]]}),
            "/transform/matrix/2",
        ),
        (
            json!({"matrix": [[1, 0, 0], [0, 1, 0], [0, 0, 1]], "scale": 2}),
            "/transform/matrix",
        ),
    ] {
        let r = s
            .post(
                "/v1/sample",
                &json!({"method": "linear", "keyframes": two, "transform": transform}),
            )
            .await;
        r.assert_problem(422, Some(pointer));
    }
    let r = s
        .post(
            "/v1/sample",
            &json!({"method": "linear", "keyframes": two, "transform": {"shear": 1}}),
        )
        .await;
    r.assert_problem(400, Some("/transform/shear"));
    // A 3-D rotation by quaternion: 90 degrees about z maps x to y; coefficients move too.
    let h = std::f64::consts::FRAC_1_SQRT_2;
    let body = json!({"method": "linear", "keyframes": [{"t": 0, "value": [0, 0, 0]}, {"t": 1, "value": [1, 0, 0]}],
                      "transform": {"rotate": [0, 0, h, h], "translate": [0, 0, 5]}, "samples": {"t": [1]}, "derivatives": 1});
    let r = s.sample(&body).await;
    let v = floats(&r["values"][0]);
    assert!(
        v[0].abs() < 1e-15 && close(v[1], 1.0) && close(v[2], 5.0),
        "{v:?}"
    );
    let mut body = body;
    body.as_object_mut().unwrap().remove("samples");
    body.as_object_mut().unwrap().remove("derivatives");
    let c = s.coefficients(&body).await;
    let y = floats(&c["segments"][0]["coefficients"][1]);
    assert!(close(y[0], 1.0) && y[1].abs() < 1e-15);
    assert_all_close(&c["segments"][0]["coefficients"][2], &[0.0, 5.0]);
}

#[tokio::test]
async fn explicit_knots_keep_their_own_domain() {
    let s = start().await;
    let pts = control(&[[0.0, 0.0], [1.0, 2.0], [3.0, 3.0], [4.0, 0.0], [6.0, 1.0]]);
    let knots = json!([0, 0, 0, 0, 2, 4, 4, 4, 4]);
    let r = s
        .sample(&json!({"method": "bspline", "params": {"knots": knots}, "keyframes": pts, "samples": {"count": 3}}))
        .await;
    assert_eq!(r["domain"], json!([0.0, 4.0]));
    assert_eq!(floats(&r["t"]), vec![0.0, 2.0, 4.0]);
    assert_eq!(floats(&r["values"][2]), vec![6.0, 1.0]);
    let c = s
        .coefficients(&json!({"method": "bspline", "params": {"knots": knots}, "keyframes": pts}))
        .await;
    assert_eq!(c["segments"][0]["interval"], json!([0.0, 2.0]));
    assert_eq!(c["segments"][1]["interval"], json!([2.0, 4.0]));
    // A domain given with them still rescales.
    let r = s
        .sample(&json!({"method": "bspline", "params": {"knots": knots, "domain": [0, 1]}, "keyframes": pts, "samples": {"count": 3}}))
        .await;
    assert_eq!(r["domain"], json!([0.0, 1.0]));
}

/// The automatic handles are the rule the docs state, written here: a key's
/// slope dP/dt is `(P[i+1] - P[i-1]) / (t[i+1] - t[i-1])` (smooth), the
/// ends' their secant's; clamped makes it 0 at a local extremum and else
/// limits it to `3 |dP| / h` of either side. Keys chosen so that clamped
/// limits keys 1 and 2 and flattens key 3. The handles are the Bernstein
/// coefficients `P_i + h m_i / 3` and `P_{i+1} - h m_{i+1} / 3`.
#[tokio::test]
async fn composite_bezier_auto_handles_are_the_stated_rule() {
    let s = start().await;
    let t = [0.0, 1.0, 3.0, 3.2, 5.0];
    let p = [0.0, 2.0, 2.2, 4.0, 1.0];
    let keys: Vec<Value> = t
        .iter()
        .zip(&p)
        .map(|(t, p)| json!({"t": t, "value": p}))
        .collect();
    let secant = |i: usize, j: usize| (p[j] - p[i]) / (t[j] - t[i]);
    let smooth: Vec<f64> = (0..5)
        .map(|i| match i {
            0 => secant(0, 1),
            4 => secant(3, 4),
            _ => secant(i - 1, i + 1),
        })
        .collect();
    let clamped: Vec<f64> = (0..5)
        .map(|i| {
            if i == 0 || i == 4 {
                return smooth[i];
            }
            let (into, out) = (p[i] - p[i - 1], p[i + 1] - p[i]);
            if into * out <= 0.0 {
                return 0.0;
            }
            let limit =
                (3.0 * into.abs() / (t[i] - t[i - 1])).min(3.0 * out.abs() / (t[i + 1] - t[i]));
            smooth[i].signum() * smooth[i].abs().min(limit)
        })
        .collect();
    assert!(clamped[1] < smooth[1] && clamped[2] < smooth[2] && clamped[3] == 0.0);
    for (auto, slopes) in [("smooth", &smooth), ("clamped", &clamped)] {
        let c = s
            .coefficients(
                &json!({"method": "composite_bezier", "params": {"auto": auto},
                                  "keyframes": keys, "basis": "bernstein"}),
            )
            .await;
        let segments = c["segments"].as_array().unwrap();
        assert_eq!(segments.len(), 4);
        for (i, seg) in segments.iter().enumerate() {
            let h = t[i + 1] - t[i];
            let want = [
                p[i],
                p[i] + h * slopes[i] / 3.0,
                p[i + 1] - h * slopes[i + 1] / 3.0,
                p[i + 1],
            ];
            let got = floats(&seg["coefficients"][0]);
            for k in 0..4 {
                assert!(
                    (got[k] - want[k]).abs() <= 1e-15 * 4.0,
                    "{auto} segment {i}: {got:?} vs {want:?}"
                );
            }
        }
    }
}
