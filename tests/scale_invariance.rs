//! Scaling every value of a request (keys, tangents, handles, slopes) by `s`
//! scales the curve by `s`: every method, `s` from 1e-150 to 1e150, to 1e-12
//! of the curve's size. Times are never scaled. Catmull-Rom with `alpha` on
//! small and nearly coincident keys, in closed form.

mod common;

use common::{Server, assert_all_close, floats, start};
use serde_json::{Value, json};

/// Fields whose numbers are in the units of the values.
const VALUE_FIELDS: &[&str] = &[
    "value",
    "tangent",
    "in_tangent",
    "out_tangent",
    "in_handle",
    "out_handle",
    "slope",
    "clamped",
];

/// `request` with every number under a value field multiplied by `s`.
fn scaled(request: &Value, s: f64) -> Value {
    fn times(v: &Value, s: f64) -> Value {
        match v {
            Value::Number(x) => json!(x.as_f64().unwrap() * s),
            Value::Array(a) => Value::Array(a.iter().map(|x| times(x, s)).collect()),
            Value::Object(o) => {
                Value::Object(o.iter().map(|(k, x)| (k.clone(), times(x, s))).collect())
            }
            other => other.clone(),
        }
    }
    match request {
        Value::Object(o) => Value::Object(
            o.iter()
                .map(|(k, v)| {
                    let v = if VALUE_FIELDS.contains(&k.as_str()) {
                        times(v, s)
                    } else {
                        scaled(v, s)
                    };
                    (k.clone(), v)
                })
                .collect(),
        ),
        Value::Array(a) => Value::Array(a.iter().map(|x| scaled(x, s)).collect()),
        other => other.clone(),
    }
}

/// A 2-D walk with uneven steps, one of them short (a tenth of the others).
const WALK: [[f64; 2]; 6] = [
    [0.0, 0.0],
    [1.0, 2.0],
    [1.1, 2.05],
    [4.0, 0.5],
    [4.5, -1.5],
    [7.0, 1.0],
];
const TIMES: [f64; 6] = [0.0, 0.4, 1.5, 2.0, 3.1, 4.0];

fn timed_keys() -> Vec<Value> {
    TIMES
        .iter()
        .zip(WALK)
        .map(|(t, v)| json!({"t": t, "value": v}))
        .collect()
}

/// One request per method and variant, each with its value-unit fields.
fn requests() -> Vec<Value> {
    let keys = timed_keys();
    let untimed: Vec<Value> = WALK.iter().map(|v| json!({"value": v})).collect();
    let mut hermite = keys.clone();
    for (i, k) in hermite.iter_mut().enumerate() {
        k["tangent"] = json!([1.0 - i as f64, 0.5 * i as f64]);
    }
    let mut handles = keys.clone();
    handles[2]["out_handle"] = json!([2.0, 3.0]);
    let mut blender = keys.clone();
    for k in &mut blender {
        k["interpolation"] = json!("bezier");
        k["handle_type"] = json!("auto_clamped");
    }
    blender[3]["handle_type"] = json!("free");
    blender[3]["left_handle"] = json!({"t": 1.8, "value": [3.0, 1.0]});
    blender[3]["right_handle"] = json!({"t": 2.4, "value": [4.5, 0.0]});
    blender[4]["handle_type"] = json!("auto");
    let mut out = vec![
        json!({"method": "step", "keyframes": keys}),
        json!({"method": "linear", "keyframes": keys}),
        json!({"method": "lagrange", "keyframes": keys}),
        json!({"method": "hermite", "keyframes": hermite}),
        json!({"method": "quadratic_spline", "keyframes": keys}),
        json!({"method": "quadratic_spline", "params": {"start": {"slope": [1.0, -2.0]}}, "keyframes": keys}),
        json!({"method": "cubic_spline", "keyframes": keys}),
        json!({"method": "cubic_spline", "params": {"bc": "natural"}, "keyframes": keys}),
        json!({"method": "cubic_spline", "params": {"bc": {"clamped": [[0.0, 1.0], [2.0, 0.0]]}}, "keyframes": keys}),
        json!({"method": "kochanek_bartels", "params": {"tension": 0.2, "continuity": -0.3, "bias": 0.4}, "keyframes": keys}),
        json!({"method": "bezier", "keyframes": untimed}),
        json!({"method": "composite_bezier", "keyframes": handles}),
        json!({"method": "composite_bezier", "params": {"auto": "clamped"}, "keyframes": keys}),
        json!({"method": "bspline", "params": {"degree": 3}, "keyframes": untimed}),
        json!({"method": "bspline", "params": {"degree": 2, "weights": [1, 2, 0.5, 1, 3, 1]}, "keyframes": untimed}),
        json!({"method": "animation_curve", "keyframes": blender}),
    ];
    for variant in ["pchip", "fritsch_carlson", "steffen", "akima", "makima"] {
        out.push(
            json!({"method": "monotone_cubic", "params": {"variant": variant}, "keyframes": keys}),
        );
    }
    for alpha in [None, Some(0.0), Some(0.5), Some(1.0)] {
        for ends in ["reflect", "clamp"] {
            let mut params = json!({"ends": ends});
            if let Some(a) = alpha {
                params["alpha"] = json!(a);
            }
            out.push(json!({"method": "catmull_rom", "params": params, "keyframes": keys}));
        }
    }
    out
}

async fn values(s: &Server, request: &Value) -> Vec<Vec<f64>> {
    let mut body = request.clone();
    body["samples"] = json!({"count": 81});
    let r = s.sample(&body).await;
    r["values"].as_array().unwrap().iter().map(floats).collect()
}

#[tokio::test]
async fn every_method_scales_with_its_values() {
    let s = start().await;
    let requests = requests();
    let methods: std::collections::BTreeSet<&str> = requests
        .iter()
        .map(|r| r["method"].as_str().unwrap())
        .collect();
    let catalogue = s.get("/v1/methods").await.json();
    assert_eq!(
        methods.len(),
        catalogue["methods"].as_array().unwrap().len(),
        "a method is missing here"
    );
    for request in &requests {
        let unit = values(&s, request).await;
        let size = unit.iter().flatten().fold(0.0f64, |m, x| m.max(x.abs()));
        for k in (-150..=150).step_by(25) {
            let scale = 10f64.powi(k);
            let got = values(&s, &scaled(request, scale)).await;
            for (row, want) in got.iter().zip(&unit) {
                for (x, w) in row.iter().zip(want) {
                    // 1e-12 of the curve's size: each scaled key is rounded
                    // once, which moves a well-conditioned curve by a few ulps.
                    let err = (x / scale - w).abs();
                    assert!(
                        err <= 1e-12 * size,
                        "{request} at scale 1e{k}: {x} vs {} (error {err:e} of {size})",
                        w * scale
                    );
                }
            }
        }
    }
}

/// The keys of the issue: a spacing of 5e-5 used to be replaced by 1 (an
/// absolute guard), which threw the middle segment 400 times its length off.
/// The chordal knots are 2, 0.5, 2 (× 1e-4) with phantoms 2 and 2, so the
/// middle segment's tangents are both its chord: the straight line.
#[tokio::test]
async fn chordal_at_a_small_scale_is_the_line_through_its_keys() {
    let s = start().await;
    for (scale, want) in [
        (1.0, [2.125, 2.25, 2.375]),
        (1e-4, [2.125e-4, 2.25e-4, 2.375e-4]),
    ] {
        let keys: Vec<Value> = [0.0, 2.0, 2.5, 4.5]
            .iter()
            .enumerate()
            .map(|(t, v)| json!({"t": t, "value": v * scale}))
            .collect();
        let r = s
            .sample(
                &json!({"method": "catmull_rom", "params": {"alpha": 1}, "keyframes": keys,
                            "samples": {"t": [1.25, 1.5, 1.75]}}),
            )
            .await;
        let got: Vec<f64> = r["values"]
            .as_array()
            .unwrap()
            .iter()
            .map(|v| v[0].as_f64().unwrap())
            .collect();
        assert_all_close(&json!(got), &want);
    }
}

/// Nearly coincident keys (1e-9 of the path apart) and exactly coincident
/// ones: the short segment is the line between its keys, and no sample of the
/// neighbouring segments leaves the keys' bounding box by more than the
/// curve without the short segment does (here: none at all).
#[tokio::test]
async fn nearly_coincident_keys_stay_on_their_segment() {
    let s = start().await;
    for gap in [1e-9, 0.0] {
        for alpha in [0.5, 1.0] {
            let keys = json!([
                {"t": 0, "value": [0, 0]}, {"t": 1, "value": [1, 0]},
                {"t": 2, "value": [1.0 + gap, 0]}, {"t": 3, "value": [2, 0]}
            ]);
            let r = s
                .sample(
                    &json!({"method": "catmull_rom", "params": {"alpha": alpha}, "keyframes": keys,
                                "samples": {"count": 301}, "derivatives": 1}),
                )
                .await;
            let rows: Vec<Vec<f64>> = r["values"].as_array().unwrap().iter().map(floats).collect();
            for (i, p) in rows.iter().enumerate() {
                assert!(p.iter().all(|x| x.is_finite()), "{gap} {alpha}: {p:?}");
                // A path on the x axis stays on it, inside [0, 2].
                assert_eq!(p[1], 0.0, "{gap} {alpha} sample {i}");
                assert!(
                    (0.0..=2.0).contains(&p[0]),
                    "{gap} {alpha} sample {i}: {p:?}"
                );
                // The short segment (t in [1, 2]) is its chord.
                if (100..=200).contains(&i) {
                    let u = (i - 100) as f64 / 100.0;
                    let want = 1.0 + u * gap;
                    assert!(
                        (p[0] - want).abs() <= 1e-15,
                        "{gap} {alpha} sample {i}: {} vs {want}",
                        p[0]
                    );
                }
            }
        }
    }
}

/// Length, the point at a distance, the nearest point and a grid by
/// distance hold from 1e-300 to 1e300: the same t and the lengths scaled
/// (to 1e-12), where squared distances once underflowed to 0 (length 0 at
/// 1e-170) or overflowed (a 422 beyond 1e154).
#[tokio::test]
async fn measuring_holds_at_every_scale() {
    let s = start().await;
    let request = |scale: f64| {
        let p = |x: f64, y: f64| json!({"value": [x * scale, y * scale]});
        json!({"method": "bezier", "keyframes": [p(0.0, 0.0), p(1.0, 1.0), p(3.0, 0.0), p(2.0, -2.0)],
               "queries": [{"length": {}}, {"at_length": {"s": [0.7 * scale, 2.1 * scale]}},
                           {"nearest": {"point": [1.5 * scale, 0.5 * scale]}}]})
    };
    let answers = |r: &Value| {
        let a = &r["answers"];
        let length = a[0]["length"]["length"].as_f64().unwrap();
        let at = floats(&a[1]["at_length"]["t"]);
        let near = a[2]["nearest"]["t"].as_f64().unwrap();
        let distance = a[2]["nearest"]["distance"].as_f64().unwrap();
        (length, at, near, distance)
    };
    let unit = answers(&s.post("/v1/query", &request(1.0)).await.json());
    assert!(unit.0 > 3.0 && unit.3 > 0.0, "{unit:?}");
    let close = |a: f64, b: f64| (a - b).abs() <= 1e-12 * b.abs();
    for k in [-300, -250, -170, -100, 100, 160, 250, 300] {
        let scale = 10f64.powi(k);
        let r = s.post("/v1/query", &request(scale)).await;
        assert_eq!(r.status, 200, "1e{k}: {}", r.text);
        let (length, at, near, distance) = answers(&r.json());
        assert!(close(length / scale, unit.0), "1e{k}: length {length}");
        assert!(
            at.iter().zip(&unit.1).all(|(a, b)| close(*a, *b)),
            "1e{k}: at_length {at:?}"
        );
        assert!(close(near, unit.2), "1e{k}: nearest t {near} vs {}", unit.2);
        assert!(
            close(distance / scale, unit.3),
            "1e{k}: distance {distance}"
        );
        let mut grid = request(scale);
        grid.as_object_mut().unwrap().remove("queries");
        grid["samples"] = json!({"count": 5});
        grid["parameterization"] = json!("arc_length");
        grid["include_arc_length"] = json!(true);
        let g = s.sample(&grid).await;
        let arc = floats(&g["arc_length"]);
        for (i, d) in arc.iter().enumerate() {
            assert!(
                close(d / scale, unit.0 * i as f64 / 4.0),
                "1e{k}: arc_length {arc:?}"
            );
        }
    }
}

/// An exactly symmetric Bezier has two nearest points to a point on its
/// axis; their distances come out a few ulps apart, and the documented tie
/// rule takes the smaller t.
#[tokio::test]
async fn a_symmetric_tie_takes_the_smaller_t() {
    let s = start().await;
    let keys = json!([{"value": [0, 0]}, {"value": [3, 3]}, {"value": [-1, 3]}, {"value": [2, 0]}]);
    let r = s
        .post("/v1/query", &json!({"method": "bezier", "keyframes": keys, "queries": [{"nearest": {"point": [1, 0.5]}}]}))
        .await
        .json();
    let t = r["answers"][0]["nearest"]["t"].as_f64().unwrap();
    let d = r["answers"][0]["nearest"]["distance"].as_f64().unwrap();
    assert!(t < 0.5, "t = {t}");
    // The mirror point (x -> 2 - x about x = 1) at 1 - t is as near.
    let m = s
        .sample(&json!({"method": "bezier", "keyframes": keys, "samples": {"t": [1.0 - t]}}))
        .await;
    let p = floats(&m["values"][0]);
    let mirror = ((p[0] - 1.0).powi(2) + (p[1] - 0.5).powi(2)).sqrt();
    assert!((mirror - d).abs() <= 1e-14, "{mirror} vs {d}");
}
