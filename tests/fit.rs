//! `/v1/fit` through HTTP. Every answer is posted back: its keyframes to
//! `/v1/sample` at the points' t (or to `/v1/query` `nearest` for the
//! distance measure), and the errors the fit reported are checked against
//! that curve's to 1e-12. The point sets are `tests/fixtures/fit/points.json`
//! (made by `make_points.py` beside it): a recorded 3-D path, a noisy one,
//! strokes with and without corners, a baked F-curve and a 1-D channel.

mod common;

use clap::Parser;
use common::start_with;

/// A server whose request time limit cannot fire by accident: a fit of the
/// test sets in a debug build on 2 shared cores took up to 10 s (the
/// default limit) while other builds ran. The time limit itself is tested
/// below with a limit of 1 ms.
async fn unhurried() -> common::Server {
    start_with(config(&["--request-timeout-ms", "600000"])).await
}

/// The server's configuration with `args`.
fn config(args: &[&str]) -> Config {
    Config::parse_from(std::iter::once("inbetween").chain(args.iter().copied()))
}
use inbetween::Config;
use serde_json::{Value, json};

const FITTING: [&str; 7] = [
    "linear",
    "cubic_spline",
    "catmull_rom",
    "hermite",
    "composite_bezier",
    "animation_curve",
    "bspline",
];

fn sets() -> Value {
    let fixture: Value = serde_json::from_str(include_str!("fixtures/fit/points.json")).unwrap();
    fixture["sets"].clone()
}

fn row(v: &Value) -> Vec<f64> {
    match v {
        Value::Array(xs) => xs.iter().map(|x| x.as_f64().unwrap()).collect(),
        x => vec![x.as_f64().unwrap()],
    }
}

fn euclid(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y) * (x - y))
        .sum::<f64>()
        .sqrt()
}

/// Each point's error from the fitted curve, measured by the service's
/// other endpoints: `/v1/sample` at the points' t, or `/v1/query` nearest.
async fn measured(s: &common::Server, fit: &Value, points: &[Value]) -> Vec<f64> {
    let curve =
        json!({"method": fit["method"], "params": fit["params"], "keyframes": fit["keyframes"]});
    let values: Vec<Vec<f64>> = points.iter().map(|p| row(&p["value"])).collect();
    if fit["error"] == "at_time" {
        let mut body = curve.clone();
        body["samples"] = json!({"t": points.iter().map(|p| p["t"].clone()).collect::<Vec<_>>()});
        let sampled = s.sample(&body).await;
        let rows = sampled["values"].as_array().unwrap();
        return rows
            .iter()
            .zip(&values)
            .map(|(r, p)| euclid(&row(r), p))
            .collect();
    }
    let mut errors = Vec::new();
    for chunk in values.chunks(1000) {
        let mut body = curve.clone();
        body["queries"] = chunk
            .iter()
            .map(|p| json!({"nearest": {"point": p}}))
            .collect();
        let r = s.post("/v1/query", &body).await;
        assert_eq!(r.status, 200, "{}", r.text);
        errors.extend(
            r.json()["answers"]
                .as_array()
                .unwrap()
                .iter()
                .map(|a| a["nearest"]["distance"].as_f64().unwrap()),
        );
    }
    errors
}

/// Fits, and checks the answer's own figures against the curve it gives.
async fn fit_and_check(s: &common::Server, body: &Value) -> Value {
    let r = s.post("/v1/fit", body).await;
    assert_eq!(r.status, 200, "{}: {}", body["method"], r.text);
    let fit = r.json();
    let points = body["points"].as_array().unwrap();
    let errors = measured(s, &fit, points).await;
    let max = errors.iter().cloned().fold(0.0, f64::max);
    let rms = (errors.iter().map(|e| e * e).sum::<f64>() / errors.len() as f64).sqrt();
    let scale = max.max(1e-300);
    let what = format!("{} tolerance {}", fit["method"], body["tolerance"]);
    let reported = fit["max_error"].as_f64().unwrap();
    // The service's norm scales before it squares: the same number to an ulp or two.
    assert!(
        (reported - max).abs() <= 1e-12 * scale,
        "{what}: max_error {reported} measured {max}"
    );
    let index = fit["max_error_index"].as_u64().unwrap() as usize;
    assert!(
        (errors[index] - max).abs() <= 1e-12 * scale,
        "{what}: max_error_index {index}"
    );
    let reported_rms = fit["rms_error"].as_f64().unwrap();
    assert!(
        (reported_rms - rms).abs() <= 1e-12 * scale,
        "{what}: rms {reported_rms} measured {rms}"
    );
    assert_eq!(fit["points"], points.len());
    assert_eq!(fit["keys"], fit["keyframes"].as_array().unwrap().len());
    assert!(fit["keys"].as_u64().unwrap() <= points.len() as u64);
    if let Some(tol) = body["tolerance"].as_f64() {
        assert_eq!(fit["tolerance_met"], max <= tol, "{what}");
    }
    fit
}

#[tokio::test]
async fn every_fit_is_within_its_tolerance_as_the_service_measures_it() {
    let s = unhurried().await;
    let sets = sets();
    // Tolerances of each set, in its values' units: coarse and fine.
    let cases: [(&str, &[f64]); 7] = [
        ("recorded_path", &[0.05, 0.005]),
        ("noisy", &[0.08]),
        ("stroke", &[1.0]),
        ("square", &[2.0]),
        ("zigzag", &[0.5]),
        ("baked_fcurve", &[1e-3]),
        ("channel", &[0.1, 0.01]),
    ];
    for (name, tolerances) in cases {
        let points = &sets[name];
        for &tolerance in tolerances {
            for method in FITTING {
                let body = json!({"method": method, "points": points, "tolerance": tolerance});
                let fit = fit_and_check(&s, &body).await;
                assert_eq!(fit["tolerance_met"], true, "{name} {method} {tolerance}");
                let timed = points[0].get("t").is_some();
                assert_eq!(fit["error"], if timed { "at_time" } else { "distance" });
            }
        }
    }
    // The distance measure asked for on points with t, and params passed on.
    for method in ["catmull_rom", "cubic_spline"] {
        let params = if method == "catmull_rom" {
            json!({"alpha": 0.5})
        } else {
            json!({"bc": "not_a_knot"})
        };
        let body = json!({"method": method, "params": params, "points": sets["recorded_path"],
                          "tolerance": 0.05, "error": "distance"});
        let fit = fit_and_check(&s, &body).await;
        assert_eq!(
            (fit["error"].as_str(), &fit["params"]),
            (Some("distance"), &params)
        );
        assert_eq!(fit["tolerance_met"], true);
    }
}

#[tokio::test]
async fn points_on_a_line_need_two_keys_and_keys_keep_the_points_values() {
    let s = unhurried().await;
    let points: Vec<Value> = (0..40)
        .map(|i| {
            let t = i as f64 * 0.25 + if i % 3 == 0 { 0.01 } else { 0.0 };
            json!({"t": t, "value": [1.0 + 2.0 * t, 4.0 - 0.5 * t]})
        })
        .collect();
    for method in FITTING.into_iter().filter(|&m| m != "bspline") {
        let fit = fit_and_check(
            &s,
            &json!({"method": method, "points": points, "tolerance": 1e-9}),
        )
        .await;
        assert_eq!(fit["keys"], 2, "{method}: {fit}");
        let keys = fit["keyframes"].as_array().unwrap();
        assert_eq!(
            (&keys[0]["t"], &keys[0]["value"]),
            (&points[0]["t"], &points[0]["value"])
        );
        assert_eq!(
            (&keys[1]["t"], &keys[1]["value"]),
            (&points[39]["t"], &points[39]["value"])
        );
    }
    // A B-spline needs degree + 1 control points: two for a line of degree
    // 1 (its ends), four of degree 3 (on the line, a third apart in t).
    for (degree, keys) in [(1, 2), (3, 4)] {
        let body = json!({"method": "bspline", "params": {"degree": degree}, "points": points, "tolerance": 1e-9});
        let fit = fit_and_check(&s, &body).await;
        assert_eq!(fit["keys"], keys, "{fit}");
        assert_eq!(fit["params"]["degree"], degree);
        let knots = fit["params"]["knots"].as_array().unwrap();
        assert_eq!(
            (knots.len(), &knots[0], &knots[knots.len() - 1]),
            (2 * degree + 2, &points[0]["t"], &points[39]["t"])
        );
    }
    // Two points: two keys, whatever is asked.
    let two = json!([{"value": 1.5}, {"value": -2.0}]);
    let fit = fit_and_check(
        &s,
        &json!({"method": "hermite", "points": two, "max_keys": 5}),
    )
    .await;
    assert_eq!(
        (fit["keys"].as_u64(), fit["max_error"].as_f64()),
        (Some(2), Some(0.0))
    );
    // Bare numbers in, bare numbers out; t assigned over [0, 1].
    assert_eq!(fit["keyframes"][0]["value"], 1.5);
    assert_eq!(
        (
            fit["keyframes"][0]["t"].as_f64(),
            fit["keyframes"][1]["t"].as_f64()
        ),
        (Some(0.0), Some(1.0))
    );
}

/// Ramer–Douglas–Peucker as simplify-js writes it (the distance to each
/// part's chord), for the count the fit must not exceed.
fn douglas_peucker(points: &[Vec<f64>], tol: f64) -> usize {
    fn to_segment(p: &[f64], a: &[f64], b: &[f64]) -> f64 {
        let ab: Vec<f64> = a.iter().zip(b).map(|(x, y)| y - x).collect();
        let len2: f64 = ab.iter().map(|x| x * x).sum();
        let s = if len2 > 0.0 {
            (p.iter()
                .zip(a)
                .zip(&ab)
                .map(|((p, a), d)| (p - a) * d)
                .sum::<f64>()
                / len2)
                .clamp(0.0, 1.0)
        } else {
            0.0
        };
        let foot: Vec<f64> = a.iter().zip(&ab).map(|(a, d)| a + s * d).collect();
        euclid(p, &foot)
    }
    let mut keep = vec![false; points.len()];
    let last = points.len() - 1;
    keep[0] = true;
    keep[last] = true;
    let mut stack = vec![(0, last)];
    while let Some((a, b)) = stack.pop() {
        let far = (a + 1..b)
            .map(|k| (to_segment(&points[k], &points[a], &points[b]), k))
            .fold((0.0, 0), |m, x| if x.0 > m.0 { x } else { m });
        if far.0 > tol {
            keep[far.1] = true;
            stack.push((a, far.1));
            stack.push((far.1, b));
        }
    }
    keep.iter().filter(|&&k| k).count()
}

#[tokio::test]
async fn linear_needs_no_more_keys_than_douglas_peucker() {
    let s = unhurried().await;
    let sets = sets();
    for (name, tolerances) in [
        ("stroke", [0.2, 1.0, 4.0]),
        ("square", [0.5, 2.0, 6.0]),
        ("zigzag", [0.1, 0.5, 3.0]),
    ] {
        let points = sets[name].as_array().unwrap();
        let values: Vec<Vec<f64>> = points.iter().map(|p| row(&p["value"])).collect();
        for tol in tolerances {
            let fit = fit_and_check(
                &s,
                &json!({"method": "linear", "points": points, "tolerance": tol}),
            )
            .await;
            let rdp = douglas_peucker(&values, tol);
            assert!(
                fit["keys"].as_u64().unwrap() as usize <= rdp,
                "{name} {tol}: {} keys, RDP {rdp}",
                fit["keys"]
            );
        }
    }
}

/// The fewest keys that keeping every n-th point (and the last) needs to
/// be within `tol` at the points' times, by the service's own sampling.
async fn every_nth_keys(s: &common::Server, method: &str, points: &[Value], tol: f64) -> usize {
    let ts: Vec<Value> = points.iter().map(|p| p["t"].clone()).collect();
    let values: Vec<Vec<f64>> = points.iter().map(|p| row(&p["value"])).collect();
    let mut best = points.len();
    for n in 2..points.len() / 2 {
        let mut keys: Vec<Value> = points.iter().step_by(n).cloned().collect();
        if !(points.len() - 1).is_multiple_of(n) {
            keys.push(points[points.len() - 1].clone());
        }
        let sampled = s
            .sample(&json!({"method": method, "keyframes": keys, "samples": {"t": ts}}))
            .await;
        let rows = sampled["values"].as_array().unwrap();
        if rows
            .iter()
            .zip(&values)
            .all(|(r, p)| euclid(&row(r), p) <= tol)
        {
            best = best.min(keys.len());
        }
    }
    best
}

#[tokio::test]
async fn splines_need_fewer_keys_than_every_nth_point() {
    let s = unhurried().await;
    let sets = sets();
    for (name, tolerances) in [("channel", [0.5, 0.05]), ("baked_fcurve", [1e-2, 1e-4])] {
        let points = sets[name].as_array().unwrap();
        for tol in tolerances {
            for method in ["cubic_spline", "catmull_rom"] {
                let fit = fit_and_check(
                    &s,
                    &json!({"method": method, "points": points, "tolerance": tol}),
                )
                .await;
                let nth = every_nth_keys(&s, method, points, tol).await;
                assert!(
                    fit["keys"].as_u64().unwrap() < nth as u64,
                    "{name} {method} {tol}: {} keys, every n-th {nth}",
                    fit["keys"]
                );
            }
        }
    }
}

#[tokio::test]
async fn max_keys_bounds_the_answer() {
    let s = unhurried().await;
    let points = &sets()["channel"];
    // The tolerance cannot be met with 6 keys: the best found with 6.
    let fit = fit_and_check(
        &s,
        &json!({"method": "cubic_spline", "points": points, "tolerance": 0.01, "max_keys": 6}),
    )
    .await;
    assert_eq!(
        (fit["keys"].as_u64(), &fit["tolerance_met"]),
        (Some(6), &json!(false))
    );
    // max_keys alone: no tolerance to meet, none said.
    for method in FITTING {
        let fit = fit_and_check(
            &s,
            &json!({"method": method, "points": points, "max_keys": 12}),
        )
        .await;
        assert!(fit["keys"].as_u64().unwrap() <= 12, "{method}");
        assert!(fit.get("tolerance_met").is_none());
    }
    // More keys allowed than needed: the tolerance decides.
    let few = fit_and_check(
        &s,
        &json!({"method": "linear", "points": points, "tolerance": 1.0}),
    )
    .await;
    let capped = fit_and_check(
        &s,
        &json!({"method": "linear", "points": points, "tolerance": 1.0, "max_keys": 200}),
    )
    .await;
    assert_eq!(few["keyframes"], capped["keyframes"]);
}

#[tokio::test]
async fn bad_points_and_goals_are_refused_with_their_pointer() {
    let s = unhurried().await;
    let good =
        json!([{"t": 0, "value": [0, 0]}, {"t": 1, "value": [1, 0]}, {"t": 2, "value": [1, 1]}]);
    let cases = [
        (
            json!({"method": "linear", "points": [{"t": 0, "value": 0}, {"t": 0, "value": 1}], "tolerance": 1}),
            422,
            "/points/1/t",
        ),
        (
            json!({"method": "linear", "points": [{"t": 0, "value": 0}, {"t": 2, "value": 1}, {"t": 1, "value": 1}], "tolerance": 1}),
            422,
            "/points/2/t",
        ),
        (
            json!({"method": "linear", "points": [{"t": 0, "value": [0, 0]}, {"t": 1, "value": [1, 0, 0]}], "tolerance": 1}),
            422,
            "/points/1/value",
        ),
        (
            json!({"method": "linear", "points": [{"t": 0, "value": 0}, {"value": 1}], "tolerance": 1}),
            422,
            "/points/1/t",
        ),
        (
            json!({"method": "linear", "points": [{"value": 0}, {"value": 1}], "tolerance": 1, "error": "at_time"}),
            422,
            "/error",
        ),
        (
            json!({"method": "linear", "points": [{"value": 0}, {"t": 1, "value": 1}], "tolerance": 1}),
            422,
            "/points/1/t",
        ),
        (
            json!({"method": "linear", "points": [{"value": 0}, {"value": 0}, {"value": 1}], "tolerance": 1}),
            422,
            "/points/1/value",
        ),
        (
            json!({"method": "linear", "points": [{"t": 0, "value": 0}], "tolerance": 1}),
            422,
            "/points",
        ),
        (
            json!({"method": "linear", "points": good, "tolerance": 0}),
            422,
            "/tolerance",
        ),
        (
            json!({"method": "linear", "points": good, "tolerance": -1}),
            422,
            "/tolerance",
        ),
        (
            json!({"method": "linear", "points": good, "max_keys": 1}),
            422,
            "/max_keys",
        ),
        (
            json!({"method": "linear", "points": good}),
            422,
            "/tolerance",
        ),
        (
            json!({"method": "linear", "points": good, "tolerance": 1, "parameterize": "chord"}),
            422,
            "/parameterize",
        ),
        (
            json!({"method": "bspline", "params": {"knots": "uniform"}, "points": good, "tolerance": 1}),
            422,
            "/params/knots",
        ),
        (
            json!({"method": "bspline", "params": {"degree": 3}, "points": good, "tolerance": 1}),
            422,
            "/points",
        ),
        (
            json!({"method": "lagrange", "points": good, "tolerance": 1}),
            422,
            "/method",
        ),
        (
            json!({"method": "spline9", "points": good, "tolerance": 1}),
            400,
            "/method",
        ),
        (
            json!({"method": "catmull_rom", "params": {"alpha": 7}, "points": good, "tolerance": 1}),
            422,
            "/params/alpha",
        ),
        (
            json!({"method": "linear", "points": good, "tolerance": 1, "error": "nearest"}),
            400,
            "/error",
        ),
        (
            json!({"method": "linear", "points": [{"t": 0, "value": 0, "tangent": 1}], "tolerance": 1}),
            400,
            "/points/0/tangent",
        ),
    ];
    for (body, status, pointer) in cases {
        let r = s.post("/v1/fit", &body).await;
        r.assert_problem(status, Some(pointer));
    }
    // A number beyond f64 is refused as it is in keyframes.
    let r = s.post_raw("/v1/fit", "application/json", r#"{"method":"linear","tolerance":1,"points":[{"t":0,"value":1e400},{"t":1,"value":0}]}"#).await;
    r.assert_problem(400, Some("/points/0/value"));
    let lagrange = s
        .post(
            "/v1/fit",
            &json!({"method": "lagrange", "points": good, "tolerance": 1}),
        )
        .await;
    assert!(
        lagrange.json()["detail"]
            .as_str()
            .unwrap()
            .contains("linear, "),
        "{}",
        lagrange.text
    );
}

#[tokio::test]
async fn points_count_against_the_keyframe_limit_and_fits_against_the_time_limit() {
    let s = start_with(config(&["--max-keyframes", "50"])).await;
    let points: Vec<Value> = (0..51)
        .map(|i| json!({"t": i, "value": (i as f64).sin()}))
        .collect();
    let r = s
        .post(
            "/v1/fit",
            &json!({"method": "linear", "points": points, "tolerance": 0.1}),
        )
        .await;
    r.assert_problem(413, Some("/points"));
    let r = s
        .post(
            "/v1/fit",
            &json!({"method": "linear", "points": &points[..50], "tolerance": 0.1}),
        )
        .await;
    assert_eq!(r.status, 200, "{}", r.text);
    // A body larger than the memory budget can hold is a 413 that says so
    // (not one about samples).
    let s = start_with(config(&["--memory-budget-bytes", "100000"])).await;
    let points: Vec<Value> = (0..1000)
        .map(|i| json!({"t": i, "value": [(i as f64).sin(), 0.5]}))
        .collect();
    let r = s
        .post(
            "/v1/fit",
            &json!({"method": "linear", "points": points, "tolerance": 0.1}),
        )
        .await;
    let problem = r.assert_problem(413, None);
    assert!(
        problem["detail"].as_str().unwrap().contains("a body of"),
        "{problem}"
    );
    // 90000 points cannot be fitted in 1 ms: a 503, not a late answer.
    let s = start_with(config(&["--request-timeout-ms", "1"])).await;
    let points: Vec<Value> = (0..90_000)
        .map(|i| json!({"t": i, "value": [(i as f64 * 0.01).sin(), 0.5]}))
        .collect();
    let r = s
        .post(
            "/v1/fit",
            &json!({"method": "cubic_spline", "points": points, "tolerance": 1e-9}),
        )
        .await;
    r.assert_problem(503, None);
}

#[tokio::test]
async fn a_closed_loop_and_errors_near_the_end_of_f64() {
    let s = unhurried().await;
    // A closed catmull_rom needs 3 keys: the fit starts from 3, and its
    // loop returns to the first point.
    let points: Vec<Value> = (0..=40)
        .map(|i| {
            let a = i as f64 / 40.0 * std::f64::consts::TAU;
            // The last point is the first, as a closed curve's keys end.
            let (x, y) = if i == 40 {
                (1.0, 0.0)
            } else {
                (a.cos(), a.sin())
            };
            json!({"t": i as f64 * 0.1, "value": [x, y]})
        })
        .collect();
    let body = json!({"method": "catmull_rom", "params": {"closed": true}, "points": points, "tolerance": 0.01});
    let fit = fit_and_check(&s, &body).await;
    assert_eq!(fit["tolerance_met"], true);
    assert!(fit["keys"].as_u64().unwrap() >= 3);
    // Errors of 1e200: their squares pass f64, their root mean square does not.
    let body = json!({"method": "linear", "points": [{"t": 0, "value": 0}, {"t": 1, "value": 1e200}, {"t": 2, "value": 0}], "max_keys": 2});
    let fit = s.post("/v1/fit", &body).await.json();
    assert_eq!(
        (fit["max_error"].as_f64(), fit["max_error_index"].as_u64()),
        (Some(1e200), Some(1))
    );
    let rms = fit["rms_error"].as_f64().unwrap();
    assert!((rms - 1e200 / 3f64.sqrt()).abs() <= 1e-15 * rms, "{fit}");
}

/// A Blender F-curve of 5 Bezier keys with free handles on whole frames,
/// baked at 24 fps (tests/fixtures/fit/make_points.py): animation_curve
/// finds its keys again, at its frames, within 1e-6 of the value range.
#[tokio::test]
async fn animation_curve_recovers_a_baked_fcurves_keys() {
    let s = unhurried().await;
    let fixture: Value = serde_json::from_str(include_str!("fixtures/fit/points.json")).unwrap();
    let points = &fixture["sets"]["baked_fcurve"];
    let values: Vec<f64> = points
        .as_array()
        .unwrap()
        .iter()
        .map(|p| p["value"].as_f64().unwrap())
        .collect();
    let range = values.iter().cloned().fold(f64::MIN, f64::max)
        - values.iter().cloned().fold(f64::MAX, f64::min);
    for tolerance in [1e-6 * range, 1e-9 * range] {
        let body = json!({"method": "animation_curve", "points": points, "tolerance": tolerance});
        let fit = fit_and_check(&s, &body).await;
        assert_eq!(fit["tolerance_met"], true);
        assert!(
            fit["keys"].as_u64().unwrap() <= fixture["baked_fcurve_keys"].as_u64().unwrap(),
            "{fit}"
        );
        let frames: Vec<f64> = fit["keyframes"]
            .as_array()
            .unwrap()
            .iter()
            .map(|k| k["t"].as_f64().unwrap() * 24.0 + 1.0)
            .collect();
        for (got, want) in frames.iter().zip([1.0, 25.0, 49.0, 73.0, 97.0]) {
            assert!((got - want).abs() < 1e-9, "{frames:?}");
        }
        assert!(
            fit["keyframes"]
                .as_array()
                .unwrap()
                .iter()
                .all(|k| k["handle_type"] == "free")
        );
    }
}

/// `curve` (method, params, keyframes) sampled by /v1/sample at `ts`, and
/// its method's fit of those points within 1e-9, checked: the fit and its
/// keys' times.
async fn fit_of_samples(s: &common::Server, mut curve: Value, ts: &[f64]) -> (Value, Vec<f64>) {
    curve["samples"] = json!({"t": ts});
    let sampled = s.sample(&curve).await;
    let points: Vec<Value> = ts
        .iter()
        .zip(sampled["values"].as_array().unwrap())
        .map(|(t, v)| json!({"t": t, "value": v}))
        .collect();
    let mut body = json!({"method": curve["method"], "points": points, "tolerance": 1e-9});
    if let Some(params) = curve.get("params") {
        body["params"] = params.clone();
    }
    let fit = fit_and_check(s, &body).await;
    assert_eq!(fit["tolerance_met"], true);
    let times = fit["keyframes"]
        .as_array()
        .unwrap()
        .iter()
        .map(|k| k["t"].as_f64().unwrap())
        .collect();
    (fit, times)
}

/// A composite Bezier of 4 keys with broken tangents, sampled densely by
/// /v1/sample: its fit at time gives the 4 keys back, at their times.
#[tokio::test]
async fn composite_bezier_recovers_a_curve_of_its_own_kind() {
    let s = unhurried().await;
    let keyframes = json!([
        {"t": 0, "value": [0, 0], "out_tangent": [1, 2]},
        {"t": 1, "value": [1, 1], "in_tangent": [2, 0], "out_tangent": [0, -1]},
        {"t": 2.5, "value": [3, 0], "in_tangent": [1, 1], "out_tangent": [1, -2]},
        {"t": 4, "value": [2, 2], "in_tangent": [-1, 0]}
    ]);
    let ts: Vec<f64> = (0..=120).map(|k| k as f64 / 30.0).collect();
    let curve = json!({"method": "composite_bezier", "keyframes": keyframes});
    let (fit, times) = fit_of_samples(&s, curve, &ts).await;
    assert_eq!(times, [0.0, 1.0, 2.5, 4.0], "{fit}");
}

/// Cubic splines of 6 keys at uneven times (natural, not-a-knot), sampled
/// at every 0.05 by /v1/sample: each fit needs no more than its 6 keys,
/// the natural one's at their times.
#[tokio::test]
async fn cubic_spline_recovers_a_curve_of_its_own_kind() {
    let s = unhurried().await;
    let keyframes = json!([
        {"t": 0, "value": [0, 1]}, {"t": 0.8, "value": [2, -1]}, {"t": 1.5, "value": [1, 3]},
        {"t": 2.75, "value": [-2, 0]}, {"t": 3.6, "value": [0.5, 0.5]}, {"t": 5, "value": [3, 2]}
    ]);
    let ts: Vec<f64> = (0..=100).map(|k| k as f64 / 20.0).collect();
    for bc in ["natural", "not_a_knot"] {
        let curve = json!({"method": "cubic_spline", "params": {"bc": bc}, "keyframes": keyframes});
        let (fit, times) = fit_of_samples(&s, curve, &ts).await;
        if bc == "natural" {
            assert_eq!(times, [0.0, 0.8, 1.5, 2.75, 3.6, 5.0], "{bc}: {fit}");
        } else {
            // Not-a-knot: the pieces do not break at the second key or the
            // one before the last, so any point of theirs serves as that key.
            assert!(
                times.len() <= 6 && times.contains(&1.5) && times.contains(&2.75),
                "{bc}: {fit}"
            );
        }
    }
}

#[tokio::test]
async fn the_catalogue_says_which_methods_fit() {
    let s = unhurried().await;
    let methods = s.get("/v1/methods").await.json();
    for m in methods["methods"].as_array().unwrap() {
        let name = m["name"].as_str().unwrap();
        assert_eq!(m["fits"], FITTING.contains(&name), "{name}");
    }
}

#[tokio::test]
async fn no_more_keys_than_fit_curve_and_simplify_js_on_strokes() {
    // tests/fixtures/fit/anchor_counts.json: fit-curve (Schneider's
    // algorithm) and simplify-js (Douglas–Peucker) on the same strokes at
    // the same tolerances, by make_anchor_counts.mjs.
    let anchors: Value =
        serde_json::from_str(include_str!("fixtures/fit/anchor_counts.json")).unwrap();
    let s = unhurried().await;
    let sets = sets();
    for anchor in anchors["counts"].as_array().unwrap() {
        let (name, tol) = (
            anchor["set"].as_str().unwrap(),
            anchor["tolerance"].as_f64().unwrap(),
        );
        let points = &sets[name];
        for (method, most) in [
            ("linear", &anchor["simplify_js"]),
            ("composite_bezier", &anchor["fit_curve"]),
            ("hermite", &anchor["fit_curve"]),
        ] {
            let fit = fit_and_check(
                &s,
                &json!({"method": method, "points": points, "tolerance": tol}),
            )
            .await;
            assert_eq!(fit["tolerance_met"], true);
            assert!(
                fit["keys"].as_u64() <= most.as_u64(),
                "{name} {tol} {method}: {} keys, the anchor {most}",
                fit["keys"]
            );
        }
    }
}

/// The noisy set's path without its jitter (make_points.py's `noisy`).
fn noiseless(t: f64) -> [f64; 2] {
    let r = 2.0 + 0.5 * (1.7 * t).sin();
    [(0.6 * t).cos() * r, (0.6 * t).sin() * r]
}

#[tokio::test]
async fn smoothing_auto_is_scipys_smoothing_spline() {
    // tests/fixtures/fit/smoothing.json: scipy's make_smoothing_spline
    // (lam=None) of each coordinate, by make_smoothing_fixture.py. A fit
    // within 1e-9 of the smoothed points is that curve at them.
    let fixture: Value = serde_json::from_str(include_str!("fixtures/fit/smoothing.json")).unwrap();
    let s = unhurried().await;
    let sets = sets();
    for name in ["noisy", "channel"] {
        let points = sets[name].as_array().unwrap();
        let body =
            json!({"method": "linear", "points": points, "tolerance": 1e-9, "smoothing": "auto"});
        let r = s.post("/v1/fit", &body).await;
        assert_eq!(r.status, 200, "{}", r.text);
        let fit = r.json();
        let scipy = &fixture["sets"][name];
        for (ours, theirs) in fit["smoothing"]["lambda"]
            .as_array()
            .unwrap()
            .iter()
            .zip(scipy["lambda"].as_array().unwrap())
        {
            let (ours, theirs) = (ours.as_f64().unwrap(), theirs.as_f64().unwrap());
            // GCV is flat at its minimum: lambdas to 1e-5, the curves far closer.
            assert!(
                (ours - theirs).abs() <= 1e-5 * theirs,
                "{name}: lambda {ours}, scipy {theirs}"
            );
        }
        let ts: Vec<Value> = points.iter().map(|p| p["t"].clone()).collect();
        let sampled = s
            .sample(
                &json!({"method": "linear", "keyframes": fit["keyframes"], "samples": {"t": ts}}),
            )
            .await;
        let smoothed: Vec<Vec<f64>> = scipy["smoothed"]
            .as_array()
            .unwrap()
            .iter()
            .map(row)
            .collect();
        for d in 0..smoothed[0].len() {
            let column: Vec<f64> = smoothed.iter().map(|r| r[d]).collect();
            let range = column.iter().cloned().fold(f64::MIN, f64::max)
                - column.iter().cloned().fold(f64::MAX, f64::min);
            for (k, (v, want)) in sampled["values"]
                .as_array()
                .unwrap()
                .iter()
                .zip(&column)
                .enumerate()
            {
                let got = row(v)[d];
                assert!(
                    (got - want).abs() <= 1e-6 * range + 1e-9,
                    "{name} point {k} dim {d}: {got} scipy {want}"
                );
            }
        }
        // The errors against the points as recorded are the curve's own.
        let measured: Vec<f64> = sampled["values"]
            .as_array()
            .unwrap()
            .iter()
            .zip(points)
            .map(|(v, p)| euclid(&row(v), &row(&p["value"])))
            .collect();
        let max = measured.iter().cloned().fold(0.0, f64::max);
        let reported = fit["smoothing"]["max_error"].as_f64().unwrap();
        assert!(
            (reported - max).abs() <= 1e-12 * max,
            "{name}: {reported} measured {max}"
        );
    }
}

#[tokio::test]
async fn a_smoothed_fit_keeps_the_shape_with_few_keys() {
    let s = unhurried().await;
    let points = sets()["noisy"].clone();
    // Unsmoothed, within the noise's 3 sigma (0.06): the jitter is fitted.
    let raw = fit_and_check(
        &s,
        &json!({"method": "cubic_spline", "points": points, "tolerance": 0.06}),
    )
    .await;
    // Smoothed, within 0.01 of the smoothing spline.
    let body =
        json!({"method": "cubic_spline", "points": points, "tolerance": 0.01, "smoothing": "auto"});
    let r = s.post("/v1/fit", &body).await;
    assert_eq!(r.status, 200, "{}", r.text);
    let smooth = r.json();
    let (few, many) = (
        smooth["keys"].as_u64().unwrap(),
        raw["keys"].as_u64().unwrap(),
    );
    assert!(few * 5 < many, "smoothed {few} keys, unsmoothed {many}");
    assert_eq!(smooth["tolerance_met"], true);
    // Its curve keeps the path the jitter was added to: within 0.03 (the
    // jitter's sigma is 0.02) of it at every point.
    let ts: Vec<Value> = points
        .as_array()
        .unwrap()
        .iter()
        .map(|p| p["t"].clone())
        .collect();
    let sampled = s.sample(&json!({"method": "cubic_spline", "keyframes": smooth["keyframes"], "samples": {"t": ts}})).await;
    for (v, t) in sampled["values"].as_array().unwrap().iter().zip(&ts) {
        let truth = noiseless(t.as_f64().unwrap());
        assert!(
            euclid(&row(v), &truth) < 0.03,
            "at t = {t}: {v} against {truth:?}"
        );
    }
    // A given lambda is used as given.
    let body =
        json!({"method": "linear", "points": points, "max_keys": 20, "smoothing": {"lambda": 0.5}});
    let given = s.post("/v1/fit", &body).await.json();
    assert_eq!(given["smoothing"]["lambda"], json!([0.5, 0.5]));
    for (body, status, pointer) in [
        (
            json!({"method": "linear", "points": &points.as_array().unwrap()[..4], "tolerance": 1, "smoothing": "auto"}),
            422,
            "/smoothing",
        ),
        (
            json!({"method": "linear", "points": points, "tolerance": 1, "smoothing": {"lambda": -1}}),
            422,
            "/smoothing/lambda",
        ),
        (
            json!({"method": "linear", "points": points, "tolerance": 1, "smoothing": "manual"}),
            400,
            "/smoothing",
        ),
    ] {
        s.post("/v1/fit", &body)
            .await
            .assert_problem(status, Some(pointer));
    }
}

#[tokio::test]
async fn bspline_needs_no_more_control_points_than_fitpack() {
    // tests/fixtures/fit/fitpack_counts.json: FITPACK's smoothing spline
    // (scipy's make_splrep / make_splprep) with the smoothing factor that
    // keeps the same largest error, by make_fitpack_counts.py.
    let anchors: Value =
        serde_json::from_str(include_str!("fixtures/fit/fitpack_counts.json")).unwrap();
    let s = unhurried().await;
    let sets = sets();
    for anchor in anchors["counts"].as_array().unwrap() {
        let (name, tol) = (
            anchor["set"].as_str().unwrap(),
            anchor["tolerance"].as_f64().unwrap(),
        );
        let body = json!({"method": "bspline", "points": sets[name], "tolerance": tol});
        let fit = fit_and_check(&s, &body).await;
        assert_eq!(fit["tolerance_met"], true);
        let most = anchor["fitpack"].as_u64().unwrap();
        assert!(
            fit["keys"].as_u64().unwrap() <= most,
            "{name} {tol}: {} control points, FITPACK {most}",
            fit["keys"]
        );
    }
}

/// The distance from `p` to the polyline through `points`.
fn to_polyline(p: &[f64], points: &[Vec<f64>]) -> f64 {
    points
        .windows(2)
        .map(|w| {
            let d: Vec<f64> = w[1].iter().zip(&w[0]).map(|(b, a)| b - a).collect();
            let len2: f64 = d.iter().map(|x| x * x).sum();
            let s = if len2 > 0.0 {
                (p.iter()
                    .zip(&w[0])
                    .zip(&d)
                    .map(|((p, a), d)| (p - a) * d)
                    .sum::<f64>()
                    / len2)
                    .clamp(0.0, 1.0)
            } else {
                0.0
            };
            let foot: Vec<f64> = w[0].iter().zip(&d).map(|(a, d)| a + s * d).collect();
            euclid(p, &foot)
        })
        .fold(f64::INFINITY, f64::min)
}

/// The cosine of the turn at a 2-D key between the way it arrives and the
/// way it leaves: its in and out tangents, or (an F-curve key) from its
/// left handle to it and from it to its right handle.
fn turn_cosine(key: &Value) -> f64 {
    let side = |field: &str, handle: &str, sign: f64| -> Vec<f64> {
        match key.get(field) {
            Some(m) => row(m),
            None => row(&key[handle]["value"])
                .iter()
                .zip(row(&key["value"]))
                .map(|(h, p)| sign * (h - p))
                .collect(),
        }
    };
    let (a, b) = (
        side("in_tangent", "left_handle", -1.0),
        side("out_tangent", "right_handle", 1.0),
    );
    a.iter().zip(&b).map(|(a, b)| a * b).sum::<f64>()
        / (euclid(&a, &[0.0, 0.0]) * euclid(&b, &[0.0, 0.0]))
}
#[tokio::test]
async fn corners_break_the_tangents_and_nothing_rings_beside_them() {
    let s = unhurried().await;
    let sets = sets();
    // The freehand square's corners are points 100, 200 and 300 (and its
    // ends at the fourth); the zig-zag turns every 30 points.
    for (name, tol, corners) in [
        ("square", 2.0, vec![100, 200, 300]),
        ("zigzag", 0.5, vec![30, 60, 90, 120, 150, 180]),
    ] {
        let points = sets[name].as_array().unwrap();
        let values: Vec<Vec<f64>> = points.iter().map(|p| row(&p["value"])).collect();
        for method in ["composite_bezier", "hermite", "animation_curve"] {
            let body = json!({"method": method, "points": points, "tolerance": tol, "corners": {"angle": 60}});
            let fit = fit_and_check(&s, &body).await;
            assert_eq!(fit["tolerance_met"], true);
            let keys = fit["keyframes"].as_array().unwrap();
            for &k in &corners {
                // A key at the corner, whose tangent breaks by more than 60
                // degrees (an F-curve key's: from its left handle to it, and
                // from it to its right handle).
                let key = keys
                    .iter()
                    .find(|key| row(&key["value"]) == values[k])
                    .unwrap_or_else(|| panic!("{name} {method}: no key at point {k}: {fit}"));
                let cos = turn_cosine(key);
                assert!(
                    cos < 0.5,
                    "{name} {method}: the tangent at point {k} turns by {} degrees",
                    cos.acos().to_degrees()
                );
            }
            // No ringing: the whole curve stays within the tolerance of the
            // stroke as drawn, not only at its points.
            let sampled = s.sample(&json!({"method": method, "keyframes": fit["keyframes"], "samples": {"count": 4000}})).await;
            let far = sampled["values"]
                .as_array()
                .unwrap()
                .iter()
                .map(|v| to_polyline(&row(v), &values))
                .fold(0.0, f64::max);
            assert!(
                far <= tol,
                "{name} {method}: the curve passes {far} from the stroke"
            );
        }
    }
    // At time too: the zig-zag drawn at 100 points a second, each method's
    // key at a corner arriving and leaving by tangents of its own.
    let zigzag = sets["zigzag"].as_array().unwrap();
    let timed: Vec<Value> = zigzag
        .iter()
        .enumerate()
        .map(|(i, p)| json!({"t": i as f64 / 100.0, "value": p["value"]}))
        .collect();
    for method in ["hermite", "composite_bezier", "animation_curve"] {
        let body =
            json!({"method": method, "points": timed, "tolerance": 0.5, "corners": {"angle": 60}});
        let fit = fit_and_check(&s, &body).await;
        assert_eq!(
            (fit["tolerance_met"].as_bool(), fit["error"].as_str()),
            (Some(true), Some("at_time"))
        );
        for k in [30, 60, 90, 120, 150, 180] {
            let key = fit["keyframes"]
                .as_array()
                .unwrap()
                .iter()
                .find(|key| key["t"].as_f64() == Some(k as f64 / 100.0))
                .unwrap_or_else(|| panic!("{method}: no key at point {k}: {fit}"));
            let cos = turn_cosine(key);
            assert!(
                cos < 0.5,
                "{method} at time: the tangent at point {k} turns by {} degrees",
                cos.acos().to_degrees()
            );
        }
    }
    // Corners are for methods with per-key tangents.
    let spline = json!({"method": "cubic_spline", "points": sets["channel"], "tolerance": 0.1, "corners": {"angle": 60}});
    s.post("/v1/fit", &spline)
        .await
        .assert_problem(422, Some("/corners"));
    let linear = json!({"method": "linear", "points": sets["square"], "tolerance": 1, "corners": {"angle": 60}});
    s.post("/v1/fit", &linear)
        .await
        .assert_problem(422, Some("/corners"));
    let flat = json!({"method": "hermite", "points": sets["square"], "tolerance": 1, "corners": {"angle": 180}});
    s.post("/v1/fit", &flat)
        .await
        .assert_problem(422, Some("/corners/angle"));
}
