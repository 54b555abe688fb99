//! Time and distance: arc-length parameterisation, easing, frame sampling.

mod common;

use std::f64::consts::PI;

use common::{assert_all_close, floats, start};
use serde_json::{Value, json};

fn rows(v: &Value) -> Vec<Vec<f64>> {
    v.as_array().unwrap().iter().map(floats).collect()
}

fn control(points: &[[f64; 2]]) -> Vec<Value> {
    points.iter().map(|p| json!({"value": p})).collect()
}

#[tokio::test]
async fn uneven_bezier_line_comes_back_evenly_spaced() {
    let s = start().await;
    // A straight line with bunched control points: its speed is far from constant.
    let keys = control(&[[0.0, 0.0], [0.05, 0.0], [0.3, 0.0], [1.0, 0.0]]);
    let timed = s
        .sample(&json!({"method": "bezier", "keyframes": keys, "samples": {"count": 11}}))
        .await;
    let x_timed: Vec<f64> = rows(&timed["values"]).iter().map(|p| p[0]).collect();
    assert!(
        (x_timed[1] - 0.1).abs() > 0.05,
        "the time parameterisation is uneven"
    );
    let r = s
        .sample(&json!({"method": "bezier", "keyframes": keys, "samples": {"count": 11}, "parameterization": "arc_length"}))
        .await;
    assert!((r["length"].as_f64().unwrap() - 1.0).abs() < 1e-12);
    for (k, p) in rows(&r["values"]).iter().enumerate() {
        assert!((p[0] - k as f64 / 10.0).abs() < 1e-12, "{k}: {p:?}");
        assert_eq!(p[1], 0.0);
        assert!((r["arc_length"][k].as_f64().unwrap() - k as f64 / 10.0).abs() < 1e-15);
    }
    // t reports the curve parameter each sample maps to: strictly increasing, from 0 to 1.
    let t = floats(&r["t"]);
    assert_eq!((t[0], t[10]), (0.0, 1.0));
    assert!(t.windows(2).all(|w| w[1] > w[0]));
}

/// x = u, y = u^2 on [0, 1] (a quadratic Bezier) has s(x) = (x sqrt(1 + 4x^2) + asinh(2x)/2) / 2.
fn parabola_s(x: f64) -> f64 {
    (x * (1.0 + 4.0 * x * x).sqrt() + (2.0 * x).asinh() / 2.0) / 2.0
}

#[tokio::test]
async fn parabola_length_matches_its_closed_form() {
    let s = start().await;
    let keys = control(&[[0.0, 0.0], [0.5, 0.0], [1.0, 1.0]]);
    let r = s
        .sample(&json!({"method": "bezier", "keyframes": keys, "samples": {"count": 21}, "parameterization": "arc_length"}))
        .await;
    let length = r["length"].as_f64().unwrap();
    let exact = parabola_s(1.0);
    assert!(
        (length - exact).abs() <= 1e-9 * exact,
        "{length} vs {exact}"
    );
    for (k, p) in rows(&r["values"]).iter().enumerate() {
        let want = exact * k as f64 / 20.0;
        assert!(
            (parabola_s(p[0]) - want).abs() <= 1e-9 * exact,
            "sample {k}"
        );
        assert!((p[1] - p[0] * p[0]).abs() < 1e-12);
    }
    // Large coordinates are measured also where their squares leave f64
    // (speeds are scaled first, as hypot does).
    let big = |x: f64| {
        json!({"method": "linear", "keyframes": [{"t": 0, "value": [0, 0]}, {"t": 1, "value": [3.0 * x, 4.0 * x]}],
                              "samples": {"count": 2}, "include_arc_length": true})
    };
    for x in [1e150, 1e160, 1e300] {
        let r = s.sample(&big(x)).await;
        assert!(
            (r["length"].as_f64().unwrap() - 5.0 * x).abs() <= 1e-12 * 5.0 * x,
            "{x}"
        );
    }
    // Extended samples integrate the end pieces: signed distance from the start.
    let line = json!({"method": "linear", "keyframes": [{"t": 0, "value": [0, 0]}, {"t": 1, "value": [3, 4]}],
                      "samples": {"t": [-1, 0.5, 2]}, "extrapolate": "extend", "include_arc_length": true});
    let r = s.sample(&line).await;
    let d = floats(&r["arc_length"]);
    assert!(
        (d[0] + 5.0).abs() < 1e-12 && (d[1] - 2.5).abs() < 1e-12 && (d[2] - 10.0).abs() < 1e-12,
        "{d:?}"
    );
    // include_arc_length on a time grid: the distance at each t.
    let r = s
        .sample(&json!({"method": "bezier", "keyframes": keys, "samples": {"count": 5}, "include_arc_length": true}))
        .await;
    for (k, d) in floats(&r["arc_length"]).iter().enumerate() {
        let x = k as f64 / 4.0;
        assert!(
            (d - parabola_s(x)).abs() <= 1e-9 * exact,
            "{d} vs {}",
            parabola_s(x)
        );
    }
    assert!((r["length"].as_f64().unwrap() - exact).abs() <= 1e-9 * exact);
}

#[tokio::test]
async fn circles_measure_two_pi_r() {
    let s = start().await;
    // Full NURBS circle of radius 2: 9 points, weights 1, sqrt(2)/2 alternating.
    let w = std::f64::consts::FRAC_1_SQRT_2;
    let r0 = 2.0;
    let pts = [
        [1.0, 0.0],
        [1.0, 1.0],
        [0.0, 1.0],
        [-1.0, 1.0],
        [-1.0, 0.0],
        [-1.0, -1.0],
        [0.0, -1.0],
        [1.0, -1.0],
        [1.0, 0.0],
    ];
    let keys: Vec<Value> = pts
        .iter()
        .map(|p| json!({"value": [p[0] * r0, p[1] * r0]}))
        .collect();
    let body = json!({"method": "bspline", "keyframes": keys, "params": {
        "degree": 2, "weights": [1, w, 1, w, 1, w, 1, w, 1],
        "knots": [0, 0, 0, 0.25, 0.25, 0.5, 0.5, 0.75, 0.75, 1, 1, 1]},
        "samples": {"count": 9}, "parameterization": "arc_length"});
    let r = s.sample(&body).await;
    let length = r["length"].as_f64().unwrap();
    assert!(
        (length - 2.0 * PI * r0).abs() <= 1e-9 * 2.0 * PI * r0,
        "{length}"
    );
    // Evenly in distance on a circle: evenly in angle.
    for (k, p) in rows(&r["values"]).iter().enumerate() {
        let angle = 2.0 * PI * k as f64 / 8.0;
        assert!(
            (p[0] - r0 * angle.cos()).abs() < 1e-9 && (p[1] - r0 * angle.sin()).abs() < 1e-9,
            "{k}: {p:?}"
        );
    }
    // A dense closed Catmull-Rom through 64 points of the unit circle is
    // close to 2 pi: not equal, the spline is not the circle (it is 7.3e-6
    // short, the interpolant's own error at this spacing), so this checks
    // the order of magnitude; the closed forms above check the arc length
    // itself to 1e-9.
    let keys: Vec<Value> = (0..=64)
        .map(|k| {
            let a = 2.0 * PI * (k % 64) as f64 / 64.0;
            json!({"t": k, "value": [a.cos(), a.sin()]})
        })
        .collect();
    let r = s
        .sample(&json!({"method": "catmull_rom", "params": {"closed": true}, "keyframes": keys, "include_arc_length": true}))
        .await;
    assert!((r["length"].as_f64().unwrap() - 2.0 * PI).abs() < 1e-5);
}

#[tokio::test]
async fn consecutive_distances_agree() {
    let s = start().await;
    let wavy = json!([
        {"t": 0, "value": [0, 0, 0]}, {"t": 1, "value": [1, 2, 0]}, {"t": 2.5, "value": [3, 1, 1]},
        {"t": 3, "value": [3, -1, 2]}, {"t": 4, "value": [0, 0, 0.5]}
    ]);
    // Rising in every coordinate: the monotone cubic's speed never vanishes. (On
    // the wavy keys it stops dead at a key where every coordinate turns, and
    // leaves it in another direction: a real corner, where a chord is shorter
    // than the arc it spans.)
    let rising = json!([
        {"t": 0, "value": [0, 0, 0]}, {"t": 1, "value": [1, 2, 0.5]}, {"t": 2.5, "value": [3, 2.5, 1]},
        {"t": 3, "value": [3.5, 4, 2]}, {"t": 4, "value": [5, 4.5, 4]}
    ]);
    for (method, keys) in [
        ("catmull_rom", &wavy),
        ("cubic_spline", &wavy),
        ("kochanek_bartels", &wavy),
        (
            "bezier",
            &json!([{"value": [0, 0, 0]}, {"value": [1, 2, 0]}, {"value": [3, 1, 1]}, {"value": [3, -1, 2]}]),
        ),
        ("monotone_cubic", &rising),
    ] {
        let n = 20001;
        let r = s
            .sample(
                &json!({"method": method, "keyframes": keys, "samples": {"count": n},
                            "parameterization": "arc_length", "derivatives": 2}),
            )
            .await;
        let step = r["length"].as_f64().unwrap() / (n - 1) as f64;
        let (p, d1, d2) = (
            rows(&r["values"]),
            rows(&r["derivatives"]),
            rows(&r["second_derivatives"]),
        );
        let curvature = |i: usize| {
            let (a, b) = (&d1[i], &d2[i]);
            let cross = [
                a[1] * b[2] - a[2] * b[1],
                a[2] * b[0] - a[0] * b[2],
                a[0] * b[1] - a[1] * b[0],
            ];
            let norm = |v: &[f64]| v.iter().map(|x| x * x).sum::<f64>().sqrt();
            norm(&cross) / norm(a).powi(3)
        };
        for k in 0..n - 1 {
            let (a, b) = (&p[k], &p[k + 1]);
            let chord =
                ((b[0] - a[0]).powi(2) + (b[1] - a[1]).powi(2) + (b[2] - a[2]).powi(2)).sqrt();
            // An arc of length h and curvature kappa spans a chord shorter by
            // (kappa h)^2 / 24 relative (to O(h^4)): add that back, then compare.
            let kappa = 0.5 * (curvature(k) + curvature(k + 1));
            let arc = chord * (1.0 + (kappa * chord).powi(2) / 24.0);
            assert!(
                (arc - step).abs() <= 1e-6 * step,
                "{method} step {k}: {arc} vs {step}"
            );
        }
    }
}

#[tokio::test]
async fn arc_length_with_fps_step_and_easing() {
    let s = start().await;
    let keys =
        json!([{"t": 0, "value": [0, 0]}, {"t": 1, "value": [3, 0]}, {"t": 2, "value": [3, 4]}]);
    // 2 s at 30 fps: 61 frames covering the whole path (length 7) evenly.
    let r = s
        .sample(&json!({"method": "linear", "keyframes": keys, "samples": {"fps": 30, "duration": 2}, "parameterization": "arc_length"}))
        .await;
    assert_eq!(r["count"], 61);
    let d = floats(&r["arc_length"]);
    for (k, dk) in d.iter().enumerate() {
        assert!((dk - 7.0 * k as f64 / 60.0).abs() < 1e-12, "{k}");
    }
    // A step in distance: 0, 2, 4, 6, then the end 7.
    let r = s
        .sample(&json!({"method": "linear", "keyframes": keys, "samples": {"step": 2}, "parameterization": "arc_length"}))
        .await;
    assert_eq!(floats(&r["arc_length"]), vec![0.0, 2.0, 4.0, 6.0, 7.0]);
    assert_all_close(&r["values"][2], &[3.0, 1.0]);
    // Ease in along the path: distance = L x^2.
    let r = s
        .sample(
            &json!({"method": "linear", "keyframes": keys, "samples": {"count": 5},
                        "parameterization": "arc_length", "easing": "ease_in_quad"}),
        )
        .await;
    let want: Vec<f64> = (0..5).map(|k| 7.0 * (k as f64 / 4.0).powi(2)).collect();
    for (a, b) in floats(&r["arc_length"]).iter().zip(&want) {
        assert!((a - b).abs() < 1e-12);
    }
    // Easing on time: t = t0 + span * ease(x).
    let r = s
        .sample(&json!({"method": "linear", "keyframes": keys, "samples": {"count": 5}, "easing": {"cubic_bezier": [0.42, 0, 0.58, 1]}}))
        .await;
    let t = floats(&r["t"]);
    assert_eq!((t[0], t[4]), (0.0, 2.0));
    assert!(
        (t[2] - 1.0).abs() < 1e-12,
        "ease-in-out is symmetric: {t:?}"
    );
    assert!(t[1] < 0.5 && t[3] > 1.5);
    // Steps on a time grid: steps(2, end) holds the first half at 0.
    let r = s
        .sample(&json!({"method": "linear", "keyframes": keys, "samples": {"count": 5}, "easing": {"steps": {"count": 2}}}))
        .await;
    assert_eq!(floats(&r["t"]), vec![0.0, 0.0, 1.0, 1.0, 2.0]);
    // A zero-length path falls back to time.
    let r = s
        .sample(&json!({"method": "step", "keyframes": [{"t": 0, "value": 1}, {"t": 1, "value": 1}], "samples": {"count": 3}, "parameterization": "arc_length"}))
        .await;
    assert_eq!(floats(&r["t"]), vec![0.0, 0.5, 1.0]);
    assert_eq!(r["length"], 0.0);
}

#[tokio::test]
async fn timing_errors() {
    let s = start().await;
    let keys = json!([{"t": 0, "value": 0}, {"t": 1, "value": 1}]);
    let cases = [
        (
            json!({"samples": {"t": [0.5]}, "parameterization": "arc_length"}),
            422,
            "/parameterization",
        ),
        (
            json!({"samples": {"t": [0.5]}, "easing": "ease_in_quad"}),
            422,
            "/easing",
        ),
        (json!({"easing": "ease_in_wobble"}), 400, "/easing"),
        (json!({"easing": 3}), 400, "/easing"),
        (
            json!({"easing": {"cubic_bezier": [2, 0, 0.5, 1]}}),
            422,
            "/easing/cubic_bezier/0",
        ),
        (
            json!({"easing": {"cubic_bezier": [0.5, 0, 0.5]}}),
            400,
            "/easing/cubic_bezier",
        ),
        (
            json!({"easing": {"steps": {"count": 0}}}),
            422,
            "/easing/steps/count",
        ),
        (
            json!({"easing": {"steps": {"count": 1, "position": "none"}}}),
            422,
            "/easing/steps/count",
        ),
        (
            json!({"easing": {"steps": {"count": 2, "position": "middle"}}}),
            400,
            "/easing/steps/position",
        ),
        (
            json!({"easing": {"steps": {"count": 2, "jump": "end"}}}),
            400,
            "/easing/steps/jump",
        ),
        (
            json!({"parameterization": "distance"}),
            400,
            "/parameterization",
        ),
    ];
    for (extra, status, pointer) in cases {
        let mut body = json!({"method": "linear", "keyframes": keys});
        for (k, v) in extra.as_object().unwrap() {
            body[k] = v.clone();
        }
        let r = s.post("/v1/sample", &body).await;
        r.assert_problem(status, Some(pointer));
    }
    let r = s
        .post("/v1/easing", &json!({"easing": "linear", "count": 1}))
        .await;
    r.assert_problem(422, Some("/count"));
    let r = s
        .post(
            "/v1/easing",
            &json!({"easing": "linear", "count": 2_000_000}),
        )
        .await;
    r.assert_problem(413, Some("/count"));
    let r = s.post("/v1/easing", &json!({"name": "linear"})).await;
    r.assert_problem(400, Some("/name"));
}

/// The Penner formulas (easings.net), written out here independently.
fn penner(name: &str, x: f64) -> f64 {
    let (c1, c3) = (1.70158, 2.70158);
    let c2 = c1 * 1.525;
    let (c4, c5) = (2.0 * PI / 3.0, 2.0 * PI / 4.5);
    let bounce_out = |x: f64| {
        let (n1, d1) = (7.5625, 2.75);
        if x < 1.0 / d1 {
            n1 * x * x
        } else if x < 2.0 / d1 {
            n1 * (x - 1.5 / d1).powi(2) + 0.75
        } else if x < 2.5 / d1 {
            n1 * (x - 2.25 / d1).powi(2) + 0.9375
        } else {
            n1 * (x - 2.625 / d1).powi(2) + 0.984375
        }
    };
    let lo = x < 0.5;
    match name {
        "linear" => x,
        "ease_in_quad" => x * x,
        "ease_out_quad" => 1.0 - (1.0 - x) * (1.0 - x),
        "ease_in_out_quad" => {
            if lo {
                2.0 * x * x
            } else {
                1.0 - (-2.0 * x + 2.0).powi(2) / 2.0
            }
        }
        "ease_in_cubic" => x * x * x,
        "ease_out_cubic" => 1.0 - (1.0 - x).powi(3),
        "ease_in_out_cubic" => {
            if lo {
                4.0 * x * x * x
            } else {
                1.0 - (-2.0 * x + 2.0).powi(3) / 2.0
            }
        }
        "ease_in_quart" => x.powi(4),
        "ease_out_quart" => 1.0 - (1.0 - x).powi(4),
        "ease_in_out_quart" => {
            if lo {
                8.0 * x.powi(4)
            } else {
                1.0 - (-2.0 * x + 2.0).powi(4) / 2.0
            }
        }
        "ease_in_quint" => x.powi(5),
        "ease_out_quint" => 1.0 - (1.0 - x).powi(5),
        "ease_in_out_quint" => {
            if lo {
                16.0 * x.powi(5)
            } else {
                1.0 - (-2.0 * x + 2.0).powi(5) / 2.0
            }
        }
        "ease_in_sine" => 1.0 - (x * PI / 2.0).cos(),
        "ease_out_sine" => (x * PI / 2.0).sin(),
        "ease_in_out_sine" => -((PI * x).cos() - 1.0) / 2.0,
        "ease_in_expo" => 2f64.powf(10.0 * x - 10.0),
        "ease_out_expo" => 1.0 - 2f64.powf(-10.0 * x),
        "ease_in_out_expo" => {
            if lo {
                2f64.powf(20.0 * x - 10.0) / 2.0
            } else {
                (2.0 - 2f64.powf(-20.0 * x + 10.0)) / 2.0
            }
        }
        "ease_in_circ" => 1.0 - (1.0 - x * x).sqrt(),
        "ease_out_circ" => (1.0 - (x - 1.0).powi(2)).sqrt(),
        "ease_in_out_circ" => {
            if lo {
                (1.0 - (1.0 - (2.0 * x).powi(2)).sqrt()) / 2.0
            } else {
                ((1.0 - (-2.0 * x + 2.0).powi(2)).sqrt() + 1.0) / 2.0
            }
        }
        "ease_in_back" => c3 * x.powi(3) - c1 * x * x,
        "ease_out_back" => 1.0 + c3 * (x - 1.0).powi(3) + c1 * (x - 1.0).powi(2),
        "ease_in_out_back" => {
            if lo {
                (2.0 * x).powi(2) * ((c2 + 1.0) * 2.0 * x - c2) / 2.0
            } else {
                ((2.0 * x - 2.0).powi(2) * ((c2 + 1.0) * (x * 2.0 - 2.0) + c2) + 2.0) / 2.0
            }
        }
        "ease_in_elastic" => -(2f64.powf(10.0 * x - 10.0)) * ((x * 10.0 - 10.75) * c4).sin(),
        "ease_out_elastic" => 2f64.powf(-10.0 * x) * ((x * 10.0 - 0.75) * c4).sin() + 1.0,
        "ease_in_out_elastic" => {
            if lo {
                -(2f64.powf(20.0 * x - 10.0) * ((20.0 * x - 11.125) * c5).sin()) / 2.0
            } else {
                2f64.powf(-20.0 * x + 10.0) * ((20.0 * x - 11.125) * c5).sin() / 2.0 + 1.0
            }
        }
        "ease_in_bounce" => 1.0 - bounce_out(1.0 - x),
        "ease_out_bounce" => bounce_out(x),
        "ease_in_out_bounce" => {
            if lo {
                (1.0 - bounce_out(1.0 - 2.0 * x)) / 2.0
            } else {
                (1.0 + bounce_out(2.0 * x - 1.0)) / 2.0
            }
        }
        other => panic!("no formula for {other}"),
    }
}

#[tokio::test]
async fn penner_functions_match_their_formulas() {
    let s = start().await;
    let mut names = vec!["linear".to_string()];
    for family in [
        "quad", "cubic", "quart", "quint", "sine", "expo", "circ", "back", "elastic", "bounce",
    ] {
        for mode in ["ease_in_", "ease_out_", "ease_in_out_"] {
            names.push(format!("{mode}{family}"));
        }
    }
    assert_eq!(names.len(), 31);
    for name in &names {
        // count 11: x = 0, 0.1, ..., 1 (both ends and 9 interior points; 0.5 is the in-out seam).
        let r = s
            .post("/v1/easing", &json!({"easing": name, "count": 11}))
            .await;
        assert_eq!(r.status, 200, "{name}: {}", r.text);
        let r = r.json();
        assert_eq!(r["easing"], json!(name));
        let (x, y) = (floats(&r["x"]), floats(&r["y"]));
        assert_eq!((y[0], y[10]), (0.0, 1.0), "{name} at the ends");
        for k in 1..10 {
            let want = penner(name, x[k]);
            assert!(
                (y[k] - want).abs() <= 1e-12 * (1.0 + want.abs()),
                "{name}({}) = {} vs {want}",
                x[k],
                y[k]
            );
        }
    }
}

#[tokio::test]
async fn css_timing_functions() {
    let s = start().await;
    // CSS `ease` at x = 0.5.
    let r = s
        .post(
            "/v1/easing",
            &json!({"easing": {"cubic_bezier": [0.25, 0.1, 0.25, 1]}, "count": 3}),
        )
        .await
        .json();
    // To 1e-14, as the easing unit test says why.
    assert!((r["y"][1].as_f64().unwrap() - 0.802403387584857).abs() < 1e-14);
    // Steep and flat control points, and y outside [0, 1], still solve.
    for p in [
        [0.0, 0.0, 0.0, 1.0],
        [1.0, 0.0, 1.0, 1.0],
        [0.68, -0.55, 0.265, 1.55],
        [0.0, 2.0, 1.0, -1.0],
    ] {
        let r = s
            .post(
                "/v1/easing",
                &json!({"easing": {"cubic_bezier": p}, "count": 101}),
            )
            .await
            .json();
        let y = floats(&r["y"]);
        assert!(y.iter().all(|v| v.is_finite()));
        assert_eq!((y[0], y[100]), (0.0, 1.0));
    }
    // CSS steps() with 4 steps, by the spec's algorithm, at x = 0, 0.1, 0.25, 0.5, 0.74, 0.75, 0.99, 1.
    let x: [f64; 8] = [0.0, 0.1, 0.25, 0.5, 0.74, 0.75, 0.99, 1.0];
    let want = [
        ("end", [0.0, 0.0, 0.25, 0.5, 0.5, 0.75, 0.75, 1.0]),
        ("start", [0.25, 0.25, 0.5, 0.75, 0.75, 1.0, 1.0, 1.0]),
        (
            "none",
            [0.0, 0.0, 1.0 / 3.0, 2.0 / 3.0, 2.0 / 3.0, 1.0, 1.0, 1.0],
        ),
        ("both", [0.2, 0.2, 0.4, 0.6, 0.6, 0.8, 0.8, 1.0]),
    ];
    for (position, want) in want {
        let e = s
            .post(
                "/v1/easing",
                &json!({"easing": {"steps": {"count": 4, "position": position}}, "count": 101}),
            )
            .await
            .json();
        let y = floats(&e["y"]);
        for (xi, wi) in x.iter().zip(want) {
            let got = y[(xi * 100.0).round() as usize];
            assert!(
                (got - wi).abs() < 1e-15,
                "steps(4, {position}) at {xi}: {got} vs {wi}"
            );
        }
    }
}

#[tokio::test]
async fn keys_in_unix_seconds_measure_as_the_same_keys_from_zero() {
    // A track keyed in Unix seconds (t0 = 1.7e9, where an ulp of t is
    // 2.4e-7) has the length of the same keys from t = 0: the arc-length
    // table evaluates each segment at offsets from its start, never at t
    // itself. (At t, 2000 such keys were 1.9e-11 off with catmull_rom and
    // 8.7e-11 with animation_curve, and took 5 to 20 times as long.) The
    // samples' own times are t0 plus their offsets, rounded to t's grid, so
    // their distances agree only to what that rounding moves (the speed,
    // about 1, times 2.4e-7).
    let s = start().await;
    for method in [
        "catmull_rom",
        "cubic_spline",
        "composite_bezier",
        "animation_curve",
    ] {
        let answer = |t0: f64| {
            let keys: Vec<Value> = (0..200)
                .map(|i| {
                    let x = 0.1 * i as f64;
                    json!({"t": t0 + i as f64, "value": [5.0 * x.sin(), 3.0 * (0.7 * x).cos()]})
                })
                .collect();
            json!({"method": method, "keyframes": keys, "samples": {"count": 101},
                   "parameterization": "arc_length", "include_arc_length": true})
        };
        let near = s.sample(&answer(0.0)).await;
        let far = s.sample(&answer(1.7e9)).await;
        let (a, b) = (
            near["length"].as_f64().unwrap(),
            far["length"].as_f64().unwrap(),
        );
        assert!((a - b).abs() <= 1e-12 * a, "{method}: {a} vs {b}");
        let (ta, tb) = (floats(&near["t"]), floats(&far["t"]));
        for (x, y) in ta.iter().zip(&tb) {
            assert!((y - 1.7e9 - x).abs() <= 4.8e-7, "{method}: t {x} vs {y}");
        }
    }
    // A B-spline over a domain in Unix seconds likewise (its knots' own
    // parameter is computed from the offset; 9e-13 apart, and 15 times as
    // slow, at t).
    let bspline = |t0: f64| {
        let keys: Vec<Value> = (0..200)
            .map(|i| {
                let x = 0.1 * i as f64;
                json!({"value": [5.0 * x.sin(), 3.0 * (0.7 * x).cos()]})
            })
            .collect();
        json!({"method": "bspline", "params": {"domain": [t0, t0 + 200.0]}, "keyframes": keys,
               "samples": {"count": 11}, "parameterization": "arc_length"})
    };
    let a = s.sample(&bspline(0.0)).await["length"].as_f64().unwrap();
    let b = s.sample(&bspline(1.7e9)).await["length"].as_f64().unwrap();
    assert!((a - b).abs() <= 1e-13 * a, "bspline: {a} vs {b}");
}

/// CSS's own keywords are easings, with CSS's definitions (CSS Easing
/// Functions Level 1: `ease` is cubic-bezier(0.25, 0.1, 0.25, 1), ...,
/// `step-start` steps(1, jump-start), `step-end` steps(1, jump-end)).
#[tokio::test]
async fn css_keywords_are_the_easings_they_stand_for() {
    let s = start().await;
    let y = |easing: Value| {
        let s = &s;
        async move {
            let r = s
                .post("/v1/easing", &json!({"easing": easing, "count": 5}))
                .await;
            assert_eq!(r.status, 200, "{}", r.text);
            r.json()["y"].clone()
        }
    };
    let ease = y(json!("ease")).await;
    assert!(
        (ease[2].as_f64().unwrap() - 0.802403387584857).abs() < 1e-14,
        "{ease}"
    );
    for (keyword, definition) in [
        ("ease", json!({"cubic_bezier": [0.25, 0.1, 0.25, 1]})),
        ("ease-in", json!({"cubic_bezier": [0.42, 0, 1, 1]})),
        ("ease-out", json!({"cubic_bezier": [0, 0, 0.58, 1]})),
        ("ease-in-out", json!({"cubic_bezier": [0.42, 0, 0.58, 1]})),
        (
            "step-start",
            json!({"steps": {"count": 1, "position": "start"}}),
        ),
        (
            "step-end",
            json!({"steps": {"count": 1, "position": "end"}}),
        ),
    ] {
        assert_eq!(y(json!(keyword)).await, y(definition).await, "{keyword}");
    }
    // One step: all the way up at once, at the start or at the end.
    assert_eq!(
        y(json!("step-start")).await,
        json!([1.0, 1.0, 1.0, 1.0, 1.0])
    );
    assert_eq!(y(json!("step-end")).await, json!([0.0, 0.0, 0.0, 0.0, 1.0]));
}

/// Where arc length or an easing re-times the grid, each sample carries the
/// clock time it is shown at (`time`) beside the curve parameter (`t`), in
/// every representation; where nothing re-times it, `t` is the clock and
/// no `time` is written (issue 34, part 5).
#[tokio::test]
async fn a_retimed_grid_carries_its_clock() {
    let s = start().await;
    // Two legs, 3 then 1 long, over t in [0, 2]: at constant speed the
    // distance 2 is reached at clock 1, t = 2/3 on the first leg.
    let keys =
        json!([{"t": 0, "value": [0, 0]}, {"t": 1, "value": [3, 0]}, {"t": 2, "value": [3, 1]}]);
    let body = json!({"method": "linear", "keyframes": keys, "samples": {"fps": 4}, "parameterization": "arc_length"});
    let r = s.sample(&body).await;
    let time = floats(&r["time"]);
    let want: Vec<f64> = (0..9).map(|k| k as f64 / 4.0).collect();
    assert_eq!(time, want);
    let t = floats(&r["t"]);
    assert!((t[4] - 2.0 / 3.0).abs() < 1e-15, "{t:?}");
    // An easing: the clock is the grid's time before easing.
    let eased = s
        .sample(&json!({"method": "linear", "keyframes": keys, "samples": {"count": 5}, "easing": "ease_in_quad"}))
        .await;
    assert_eq!(floats(&eased["time"]), [0.0, 0.5, 1.0, 1.5, 2.0]);
    assert_eq!(floats(&eased["t"]), [0.0, 0.125, 0.5, 1.125, 2.0]);
    // Nothing re-times it: no time column.
    let plain = s
        .sample(&json!({"method": "linear", "keyframes": keys, "samples": {"count": 5}}))
        .await;
    assert!(plain.get("time").is_none(), "{plain}");
    // CSV, NDJSON and f32 rows carry it after t.
    let ask = |accept: &'static str| {
        let (s, body) = (&s, &body);
        async move {
            let r = s
                .client
                .post(s.url("/v1/sample"))
                .header("accept", accept)
                .json(body)
                .send()
                .await
                .unwrap();
            let columns = r
                .headers()
                .get("x-columns")
                .map(|v| v.to_str().unwrap().to_string());
            (columns, r.bytes().await.unwrap())
        }
    };
    let (_, csv) = ask("text/csv").await;
    let csv = String::from_utf8(csv.to_vec()).unwrap();
    let mut lines = csv.lines();
    // (arc length carries the distance, s, too)
    assert_eq!(lines.next(), Some("t,time,x,y,s"));
    let row4: Vec<f64> = lines
        .nth(4)
        .unwrap()
        .split(',')
        .map(|x| x.parse().unwrap())
        .collect();
    assert_eq!(row4[1], 1.0);
    assert_eq!(row4[0], t[4]);
    let (_, ndjson) = ask("application/x-ndjson").await;
    let line: Value =
        serde_json::from_slice(ndjson.split(|&b| b == b'\n').nth(4).unwrap()).unwrap();
    assert_eq!(line["time"], 1.0);
    let (columns, rows) = ask("application/octet-stream").await;
    assert_eq!(columns.as_deref(), Some("t,time,x,y,s"));
    let f: Vec<f32> = rows
        .chunks_exact(4)
        .map(|b| f32::from_le_bytes([b[0], b[1], b[2], b[3]]))
        .collect();
    assert_eq!(f.len(), 9 * 5);
    assert_eq!(f[4 * 5 + 1], 1.0);
    // A camera flown at constant speed: its frames carry their clock too.
    let camera = json!({"keyframes": [
        {"t": 0, "position": [0, 0, 0], "look_at": [0, 0, -1]},
        {"t": 1, "position": [3, 0, 0], "look_at": [0, 0, -1]},
        {"t": 2, "position": [3, 1, 0], "look_at": [0, 0, -1]}],
        "position_method": "linear", "fps": 4, "parameterization": "arc_length"});
    let frames = s.post("/v1/camera-path", &camera).await.json();
    assert_eq!(frames["frames"][4]["time"], 1.0);
    assert!((frames["frames"][4]["t"].as_f64().unwrap() - 2.0 / 3.0).abs() < 1e-15);
    let r = s
        .client
        .post(s.url("/v1/camera-path"))
        .header("accept", "text/csv")
        .json(&camera)
        .send()
        .await
        .unwrap();
    let text = r.text().await.unwrap();
    assert!(text.starts_with("t,time,x,y,z,"), "{text}");
}

/// An easing whose y runs far past [0, 1] over a domain near f64's range
/// carries the grid past f64: a 422 at the easing in every representation,
/// never a non-finite t written (schemathesis found it, in a debug build,
/// as a connection closed without an answer).
#[tokio::test]
async fn an_easing_that_carries_the_grid_past_f64_is_refused() {
    let s = start().await;
    let body = json!({"keyframes": [{"t": -1e300, "value": 0}, {"t": 1e300, "value": 1}],
        "method": "catmull_rom", "easing": {"cubic_bezier": [0.0, 0.0, 0.0, 9412397798881832.0]},
        "samples": {"count": 5}});
    for accept in [
        "application/json",
        "text/csv",
        "application/x-ndjson",
        "application/octet-stream",
    ] {
        let r = s
            .reply(
                s.client
                    .post(s.url("/v1/sample"))
                    .header("accept", accept)
                    .json(&body),
            )
            .await;
        r.assert_problem(422, Some("/easing"));
    }
}
