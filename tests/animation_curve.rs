//! `animation_curve` through HTTP: Blender 3.4's own F-curve evaluation
//! (fixtures made by `tests/fixtures/make_blender_fixtures.py`), the
//! properties the issue names, coefficients and bad keys.

mod common;

use common::start;
use serde_json::{Value, json};

/// Blender stores keys, handles and times in f32 and computes in f32
/// (about 6e-8 relative per operation, a few dozen operations deep in the
/// handle and easing formulas, the root of x(u) = t rounded to f32): 1e-6
/// of the case's value scale is what its own precision supports. Where the
/// curve is steep (circ and elastic near their ends) f32 time itself moves
/// the value more: there the test also allows what the curve changes over
/// one f32 ulp of t either side (2^-23 |t|), off the keys' own times.
const BLENDER_TOLERANCE: f64 = 1e-6;

#[tokio::test]
async fn agrees_with_blender_fcurves() {
    let fixture: Value =
        serde_json::from_str(include_str!("fixtures/blender_fcurves.json")).unwrap();
    assert_eq!(fixture["auto_smoothing"], "NONE");
    let cases = fixture["cases"].as_array().unwrap();
    assert!(cases.len() >= 140, "{} cases", cases.len());
    let s = start().await;
    let mut worst = (0.0, String::new());
    for case in cases {
        let name = case["name"].as_str().unwrap();
        let times = floats(&case["request"]["samples"]["t"]);
        let key_times = floats(&Value::Array(
            case["request"]["keyframes"]
                .as_array()
                .unwrap()
                .iter()
                .map(|k| k["t"].clone())
                .collect(),
        ));
        // Each time with its neighbours one f32 ulp away.
        let mut req = case["request"].clone();
        let spread: Vec<f64> = times
            .iter()
            .flat_map(|&t| {
                let h = t.abs().max(1.0) * 2f64.powi(-23);
                [t, t - h, t + h]
            })
            .collect();
        req["samples"] = json!({"t": spread});
        let r = s.post("/v1/sample", &req).await;
        assert_eq!(r.status, 200, "{name}: {}", r.text);
        let got = r.json();
        let rows = got["values"].as_array().unwrap();
        let want = case["values"].as_array().unwrap();
        assert_eq!(rows.len(), 3 * want.len(), "{name}");
        let scale = want
            .iter()
            .flat_map(floats)
            .fold(1.0_f64, |m, v| m.max(v.abs()));
        for (i, w) in want.iter().enumerate() {
            let [at, before, after] = [0, 1, 2].map(|j| floats(&rows[3 * i + j]));
            let on_key = key_times.contains(&times[i]);
            for (d, b) in floats(w).into_iter().enumerate() {
                let a = at[d];
                let steep = if on_key {
                    0.0
                } else {
                    (before[d] - a).abs().max((after[d] - a).abs())
                };
                let err = (a - b).abs();
                let allowed = BLENDER_TOLERANCE * scale + steep;
                if err / allowed > worst.0 {
                    worst = (
                        err / allowed,
                        format!("{name} at t = {}: {a} vs {b}", times[i]),
                    );
                }
                assert!(
                    err <= allowed,
                    "{name} at t = {}: {a} vs Blender {b} (allowed {allowed:e})",
                    times[i]
                );
            }
        }
    }
    eprintln!(
        "worst difference from Blender, as a share of the allowed: {:.3} ({})",
        worst.0, worst.1
    );
}

/// Every number of a JSON array, rows flattened (values of dimension 1 are
/// one-element rows).
fn floats(v: &Value) -> Vec<f64> {
    match v {
        Value::Array(items) => items.iter().flat_map(floats).collect(),
        Value::Number(n) => vec![n.as_f64().unwrap()],
        other => panic!("not a number or array: {other}"),
    }
}

/// A deterministic generator for the property tests (xorshift64*).
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 11) as f64 / (1u64 << 53) as f64
    }

    fn range(&mut self, a: f64, b: f64) -> f64 {
        a + (b - a) * self.next()
    }
}

fn random_keys(rng: &mut Rng, n: usize) -> Vec<(f64, f64)> {
    let mut t = rng.range(-2.0, 2.0);
    (0..n)
        .map(|_| {
            t += rng.range(0.05, 3.0);
            (t, rng.range(-5.0, 5.0))
        })
        .collect()
}

#[tokio::test]
async fn auto_clamped_never_overshoots_its_neighbours() {
    let s = start().await;
    let mut rng = Rng(0x5eed_0001);
    for extrapolate in ["clamp", "extend"] {
        for _ in 0..40 {
            let keys = random_keys(&mut rng, 6);
            let keyframes: Vec<Value> = keys
                .iter()
                .map(|&(t, v)| json!({"t": t, "value": v}))
                .collect();
            let r = s
                .sample(&json!({"method": "animation_curve", "keyframes": keyframes, "extrapolate": extrapolate, "samples": {"count": 2000}}))
                .await;
            for (t, v) in floats(&r["t"]).into_iter().zip(floats(&r["values"])) {
                let k = keys
                    .partition_point(|&(kt, _)| kt <= t)
                    .clamp(1, keys.len() - 1);
                let (lo, hi) = (keys[k - 1].1.min(keys[k].1), keys[k - 1].1.max(keys[k].1));
                assert!(
                    v >= lo - 1e-12 && v <= hi + 1e-12,
                    "t = {t}: {v} outside [{lo}, {hi}] ({keys:?})"
                );
            }
        }
    }
}

#[tokio::test]
async fn handles_that_fold_time_back_are_cut_to_the_interval() {
    let s = start().await;
    let mut rng = Rng(0x5eed_0002);
    for _ in 0..30 {
        let keys = random_keys(&mut rng, 5);
        // Free handles up to 4 intervals long, some on the wrong side.
        let keyframes: Vec<Value> = keys
            .iter()
            .map(|&(t, v)| {
                json!({"t": t, "value": v, "handle_type": "free",
                       "left_handle": {"t": t + rng.range(-8.0, 1.0), "value": v + rng.range(-6.0, 6.0)},
                       "right_handle": {"t": t + rng.range(-1.0, 8.0), "value": v + rng.range(-6.0, 6.0)}})
            })
            .collect();
        let c = s
            .coefficients(
                &json!({"method": "animation_curve", "keyframes": keyframes, "basis": "bernstein"}),
            )
            .await;
        for seg in c["segments"].as_array().unwrap() {
            let x = floats(&seg["times"][0]);
            let [t0, t1] = [x[0], x[3]];
            // Each handle within the interval, on its key's side: x(u) is
            // then non-decreasing (x' >= 3 L (1 - 2u)^2 / ... >= 0).
            assert!(x[1] >= t0 && x[1] <= t1 + 1e-12 * t1.abs(), "{x:?}");
            assert!(x[2] <= t1 && x[2] >= t0 - 1e-12 * t0.abs(), "{x:?}");
            let (c1, c2, c3) = (
                3.0 * (x[1] - x[0]),
                3.0 * (x[2] - 2.0 * x[1] + x[0]),
                x[3] - x[0] + 3.0 * (x[1] - x[2]),
            );
            for i in 0..=100 {
                let u = i as f64 / 100.0;
                let slope = c1 + (2.0 * c2 + 3.0 * c3 * u) * u;
                assert!(slope >= -1e-12 * (t1 - t0), "x'({u}) = {slope} on {x:?}");
            }
        }
        // And the sampled curve is that function of time, with no jump: at
        // each sample, the value of the segment's Bezier where x(u) = t,
        // u found by bisection here (x is non-decreasing). Where x' is
        // near 0 (a handle at its key's time) u is ill-conditioned, so the
        // value may be anywhere v takes over the u for which x is within
        // 4 ulps of t.
        let r = s
            .sample(&json!({"method": "animation_curve", "keyframes": keyframes, "samples": {"count": 4000}}))
            .await;
        let (ts, v) = (floats(&r["t"]), floats(&r["values"]));
        let segments: Vec<([f64; 4], [f64; 4])> = c["segments"]
            .as_array()
            .unwrap()
            .iter()
            .map(|seg| {
                let (x, y) = (floats(&seg["times"][0]), floats(&seg["coefficients"][0]));
                ([x[0], x[1], x[2], x[3]], [y[0], y[1], y[2], y[3]])
            })
            .collect();
        let scale = keys.iter().map(|k| k.1.abs()).fold(1.0, f64::max);
        for (&t, &value) in ts.iter().zip(&v) {
            let (x, y) = *segments
                .iter()
                .find(|(x, _)| t <= x[3])
                .unwrap_or(&segments[segments.len() - 1]);
            let eps = 4.0 * f64::EPSILON * t.abs().max(x[3].abs());
            let (u_lo, u_hi) = (first_u(&x, t - eps), first_u(&x, t + eps));
            let (a, b) = (bernstein3(&y, u_lo), bernstein3(&y, u_hi));
            let (lo, hi) = (a.min(b), a.max(b));
            assert!(
                value >= lo - 1e-12 * scale && value <= hi + 1e-12 * scale,
                "t = {t}: {value} is not the Bezier's value in [{lo}, {hi}] ({keys:?})"
            );
        }
    }
}

/// The cubic Bernstein polynomial with coefficients `c` at `u`.
fn bernstein3(c: &[f64; 4], u: f64) -> f64 {
    let w = 1.0 - u;
    c[0] * w * w * w + 3.0 * c[1] * u * w * w + 3.0 * c[2] * u * u * w + c[3] * u * u * u
}

/// The least u in [0, 1] with x(u) >= t, for a non-decreasing cubic Bezier
/// x with control times `x`, by bisection to the last bit.
fn first_u(x: &[f64; 4], t: f64) -> f64 {
    let (mut lo, mut hi) = (0.0f64, 1.0f64);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        if bernstein3(x, mid) >= t {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    hi
}

#[tokio::test]
async fn all_linear_keys_are_the_linear_method() {
    let s = start().await;
    let mut rng = Rng(0x5eed_0003);
    let keys = random_keys(&mut rng, 7);
    let plain: Vec<Value> = keys
        .iter()
        .map(|&(t, v)| json!({"t": t, "value": [v, -v]}))
        .collect();
    let linear_keys: Vec<Value> = plain
        .iter()
        .map(|k| {
            let mut k = k.clone();
            k["interpolation"] = json!("linear");
            k
        })
        .collect();
    let ts: Vec<f64> = (0..=500)
        .map(|i| keys[0].0 - 1.0 + (keys[6].0 - keys[0].0 + 2.0) * i as f64 / 500.0)
        .collect();
    for extrapolate in ["clamp", "extend"] {
        let a = s
            .sample(&json!({"method": "animation_curve", "keyframes": linear_keys, "samples": {"t": ts}, "derivatives": 2, "extrapolate": extrapolate}))
            .await;
        let b = s
            .sample(&json!({"method": "linear", "keyframes": plain, "samples": {"t": ts}, "derivatives": 2, "extrapolate": extrapolate}))
            .await;
        for field in ["values", "derivatives", "second_derivatives"] {
            let (x, y) = (floats(&a[field]), floats(&b[field]));
            assert_eq!(x.len(), y.len());
            for (x, y) in x.iter().zip(&y) {
                assert!(
                    (x - y).abs() <= 1e-12 * (1.0 + y.abs()),
                    "{field} ({extrapolate}): {x} vs {y}"
                );
            }
        }
    }
}

#[tokio::test]
async fn bezier_with_handles_at_thirds_is_hermite() {
    let s = start().await;
    let mut rng = Rng(0x5eed_0004);
    let keys = random_keys(&mut rng, 6);
    let tangents: Vec<f64> = keys.iter().map(|_| rng.range(-4.0, 4.0)).collect();
    let n = keys.len();
    let bezier: Vec<Value> = (0..n)
        .map(|i| {
            let (t, v) = keys[i];
            let m = tangents[i];
            let before = if i > 0 { t - keys[i - 1].0 } else { 1.0 };
            let after = if i + 1 < n { keys[i + 1].0 - t } else { 1.0 };
            json!({"t": t, "value": v, "handle_type": "free",
                   "left_handle": {"t": t - before / 3.0, "value": v - m * before / 3.0},
                   "right_handle": {"t": t + after / 3.0, "value": v + m * after / 3.0}})
        })
        .collect();
    let hermite: Vec<Value> = (0..n)
        .map(|i| json!({"t": keys[i].0, "value": keys[i].1, "tangent": tangents[i]}))
        .collect();
    let body = |method: &str, keyframes: &Vec<Value>| json!({"method": method, "keyframes": keyframes, "samples": {"count": 999}, "derivatives": 2});
    let a = s.sample(&body("animation_curve", &bezier)).await;
    let b = s.sample(&body("hermite", &hermite)).await;
    for field in ["values", "derivatives", "second_derivatives"] {
        let (x, y) = (floats(&a[field]), floats(&b[field]));
        let scale = y.iter().fold(1.0_f64, |m, v| m.max(v.abs()));
        for (x, y) in x.iter().zip(&y) {
            // x(u) is linear, but solved for u by Newton: a few ulp of t.
            assert!(
                (x - y).abs() <= 1e-11 * scale,
                "{field}: {x} vs hermite {y}"
            );
        }
    }
}

#[tokio::test]
async fn coefficients_by_segment_kind() {
    let s = start().await;
    let keyframes = json!([
        {"t": 0, "value": 1, "interpolation": "constant"},
        {"t": 1, "value": 3, "interpolation": "linear"},
        {"t": 3, "value": 7, "interpolation": "bezier", "handle_type": "free",
         "left_handle": {"t": 2.5, "value": 6}, "right_handle": {"t": 3.5, "value": 8}},
        {"t": 5, "value": 7, "interpolation": "sine", "handle_type": "vector"},
        {"t": 6, "value": 0}
    ]);
    // The first three segments describe themselves; the eased one cannot.
    let r = s
        .post(
            "/v1/coefficients",
            &json!({"method": "animation_curve", "keyframes": keyframes, "basis": "bernstein"}),
        )
        .await;
    let p = r.assert_problem(422, Some("/keyframes/3"));
    assert!(
        p["detail"].as_str().unwrap().contains("ease_in_sine"),
        "{p}"
    );
    let mut keys = keyframes.clone();
    keys[3]["interpolation"] = json!("linear");
    let c = s
        .coefficients(
            &json!({"method": "animation_curve", "keyframes": keys, "basis": "bernstein"}),
        )
        .await;
    let segs = c["segments"].as_array().unwrap();
    assert_eq!(
        (segs[0]["degree"].clone(), segs[1]["degree"].clone()),
        (json!(0), json!(1))
    );
    assert_eq!(segs[0]["coefficients"], json!([[1.0]]));
    assert_eq!(segs[1]["coefficients"], json!([[3.0, 7.0]]));
    assert!(segs[0].get("times").is_none());
    // The bezier segment: (3, 7), the right handle (3.5, 8), the next key's
    // vector handle a third of the way back, (5 - 2/3, 7), and (5, 7).
    assert_eq!(segs[2]["degree"], 3);
    let times = floats(&segs[2]["times"][0]);
    let values = floats(&segs[2]["coefficients"][0]);
    assert_eq!(&times[..2], &[3.0, 3.5]);
    assert!((times[2] - (5.0 - 2.0 / 3.0)).abs() < 1e-15 && times[3] == 5.0);
    assert_eq!(values, vec![7.0, 8.0, 7.0, 7.0]);
    // In the monomial basis the bezier segment is refused with a pointer
    // to the basis; the constant and linear ones are polynomials in t.
    let r = s
        .post(
            "/v1/coefficients",
            &json!({"method": "animation_curve", "keyframes": keys}),
        )
        .await;
    r.assert_problem(422, Some("/basis"));
    let first_three = Value::Array(keys.as_array().unwrap()[..3].to_vec());
    let c = s
        .coefficients(
            &json!({"method": "animation_curve", "keyframes": first_three, "variable": "global"}),
        )
        .await;
    assert_eq!(c["segments"][1]["coefficients"], json!([[2.0, 1.0]]));
}

#[tokio::test]
async fn css_keyframes_per_segment_easing() {
    let s = start().await;
    // CSS: left 0px -> 100px with ease, then -> 50px in steps(2, jump-start).
    let keyframes = json!([
        {"t": 0, "value": 0, "interpolation": {"cubic_bezier": [0.25, 0.1, 0.25, 1]}},
        {"t": 1, "value": 100, "interpolation": {"steps": {"count": 2, "position": "start"}}},
        {"t": 2, "value": 50}
    ]);
    let r = s
        .sample(&json!({"method": "animation_curve", "keyframes": keyframes, "samples": {"t": [0.5, 1, 1.25, 1.75, 2]}}))
        .await;
    let v = floats(&r["values"]);
    // ease, cubic-bezier(0.25, 0.1, 0.25, 1), at progress 0.5 is
    // 0.802403387584857 (to 1e-14, as the easing unit test says why; the
    // key values scale it by 100).
    assert!((v[0] - 80.2403387584857).abs() < 1e-12, "{}", v[0]);
    // jump-start is at its first step at its own key (t = 1), as CSS plays it.
    assert_eq!(&v[1..], &[75.0, 75.0, 50.0, 50.0]);
}

/// CSS steps at their own key's time, every position (CSS Easing Level 1:
/// jump-start and jump-both jump at progress 0), and the same at progress 0
/// and 1 of `/v1/easing`: count 4 from 0 to 10, so a step is 2.5 (jump-both:
/// 10 / 5).
#[tokio::test]
async fn steps_at_their_own_key() {
    let s = start().await;
    for (position, at_key, at_one) in [
        ("start", 2.5, 1.0),
        ("both", 2.0, 1.0),
        ("end", 0.0, 1.0),
        ("none", 0.0, 1.0),
    ] {
        let keys = json!([
            {"t": 0, "value": 5, "interpolation": "linear"},
            {"t": 1, "value": 0, "interpolation": {"steps": {"count": 4, "position": position}}},
            {"t": 2, "value": 10}
        ]);
        let r = s
            .sample(
                &json!({"method": "animation_curve", "keyframes": keys, "samples": {"t": [1, 2]}}),
            )
            .await;
        assert_eq!(floats(&r["values"]), vec![at_key, 10.0], "{position}");
        let e = s
            .post(
                "/v1/easing",
                &json!({"easing": {"steps": {"count": 4, "position": position}}, "count": 2}),
            )
            .await
            .json();
        assert_eq!(floats(&e["y"]), vec![at_key / 10.0, at_one], "{position}");
        // The first key: before it (clamped) the key's own value, the
        // before flag of CSS; at it, already the first step.
        let first = json!([
            {"t": 0, "value": 0, "interpolation": {"steps": {"count": 4, "position": position}}},
            {"t": 1, "value": 10}
        ]);
        let r = s
            .sample(&json!({"method": "animation_curve", "keyframes": first, "samples": {"t": [-1, 0]}}))
            .await;
        assert_eq!(floats(&r["values"]), vec![0.0, at_key], "{position}");
    }
}

#[tokio::test]
async fn extend_follows_the_end_keys_interpolation() {
    let s = start().await;
    let body = |last: &str| {
        json!({"method": "animation_curve", "extrapolate": "extend", "samples": {"t": [-1, 4]}, "derivatives": 1,
               "keyframes": [
                   {"t": 0, "value": 0, "interpolation": "linear"},
                   {"t": 1, "value": 2, "interpolation": "bezier", "handle_type": "vector"},
                   {"t": 2, "value": 3, "interpolation": last, "handle_type": "vector"}]})
    };
    // Linear last key: along the line through the last two keys (slope 1);
    // before the first (linear) key, slope 2.
    let r = s.sample(&body("linear")).await;
    assert_eq!(floats(&r["values"]), vec![-2.0, 5.0]);
    assert_eq!(floats(&r["derivatives"]), vec![2.0, 1.0]);
    // Constant: flat.
    let r = s.sample(&body("constant")).await;
    assert_eq!(floats(&r["values"])[1], 3.0);
    // Bezier: along the last key's right handle, the vector handle that
    // continues the mirrored last interval (slope 1).
    let r = s.sample(&body("bezier")).await;
    assert!((floats(&r["values"])[1] - 5.0).abs() < 1e-14);
}

#[tokio::test]
async fn bad_animation_keys_are_pointed_at() {
    let s = &start().await;
    let post = |keyframes: Value| {
        let body = json!({"method": "animation_curve", "keyframes": keyframes});
        async move { s.post("/v1/sample", &body).await }
    };
    post(json!([{"t": 0, "value": 0, "handle_type": "free"}, {"t": 1, "value": 1}]))
        .await
        .assert_problem(422, Some("/keyframes/0/left_handle"));
    post(json!([{"t": 0, "value": 0}, {"t": 1, "value": 1, "right_handle_type": "aligned"}]))
        .await
        .assert_problem(422, Some("/keyframes/1/right_handle"));
    post(json!([{"t": 0, "value": 0, "interpolation": {"cubic_bezier": [1.5, 0, 0.5, 1]}}, {"t": 1, "value": 1}]))
        .await
        .assert_problem(422, Some("/keyframes/0/interpolation/cubic_bezier/0"));
    post(json!([{"t": 0, "value": 0, "interpolation": {"steps": {"count": 1, "position": "none"}}}, {"t": 1, "value": 1}]))
        .await
        .assert_problem(422, Some("/keyframes/0/interpolation/steps/count"));
    post(json!([{"t": 0, "value": 0, "interpolation": "elastic", "amplitude": -1}, {"t": 1, "value": 1}]))
        .await
        .assert_problem(422, Some("/keyframes/0/amplitude"));
    // The schema's minimum holds on a key whose interpolation does not read
    // the field, too (schemathesis ST201: a negative period on a bezier key
    // was answered 200).
    post(json!([{"t": 0, "value": 0, "period": -0.5}, {"t": 1, "value": 1}]))
        .await
        .assert_problem(422, Some("/keyframes/0/period"));
    post(json!([{"t": 0, "value": [0, 1]}, {"t": 1, "value": [1, 1], "handle_type": "free",
                 "left_handle": {"t": 0.5, "value": [1, 2, 3]}, "right_handle": {"t": 2, "value": 1}}]))
        .await
        .assert_problem(422, Some("/keyframes/1/left_handle/value"));
    let r =
        post(json!([{"t": 0, "value": 0, "interpolation": "wobble"}, {"t": 1, "value": 1}])).await;
    let p = r.assert_problem(400, Some("/keyframes/0/interpolation"));
    assert!(p["detail"].as_str().unwrap().contains("bezier"), "{p}");
    // Other methods refuse the animation fields.
    let r = s
        .post("/v1/sample", &json!({"method": "linear", "keyframes": [{"t": 0, "value": 0, "interpolation": "linear"}, {"t": 1, "value": 1}]}))
        .await;
    r.assert_problem(422, Some("/keyframes/0/interpolation"));
}

#[tokio::test]
async fn a_vertical_tangent_is_reported_not_invented() {
    let s = start().await;
    // circ out starts with a vertical tangent: the value is there, the
    // derivative is unbounded.
    let keyframes = json!([{"t": 0, "value": 0, "interpolation": "circ", "easing": "out"}, {"t": 1, "value": 1}]);
    let r = s
        .sample(&json!({"method": "animation_curve", "keyframes": keyframes, "samples": {"t": [0, 0.5]}}))
        .await;
    assert_eq!(floats(&r["values"])[0], 0.0);
    let r = s
        .post("/v1/sample", &json!({"method": "animation_curve", "keyframes": keyframes, "samples": {"t": [0.5, 0]}, "derivatives": 1}))
        .await;
    let p = r.assert_problem(422, Some("/keyframes"));
    assert!(p["detail"].as_str().unwrap().contains("sample 1"), "{p}");
}

#[tokio::test]
async fn arc_length_through_a_vertical_tangent() {
    // circ ends with an infinite speed (a vertical tangent in value over
    // time): the table's Chebyshev series cannot hold it, and that piece is
    // integrated by the substitution that removes its 1/sqrt singularity
    // instead of failing as not finite. A 1-D curve's length is its total
    // variation: here 3 - 1 = 2, and the sample at distance s has the
    // value 1 + s, both to the contract's 1e-9 of the length.
    let s = common::start().await;
    for easing in ["in", "out", "in_out"] {
        let body = json!({"method": "animation_curve", "keyframes": [
            {"t": 0, "value": 1, "interpolation": "circ", "easing": easing},
            {"t": 2, "value": 3}
        ], "samples": {"count": 9}, "parameterization": "arc_length"});
        let answer = s.sample(&body).await;
        let length = answer["length"].as_f64().unwrap();
        assert!((length - 2.0).abs() <= 2e-9, "{easing}: {length}");
        for (k, row) in answer["values"].as_array().unwrap().iter().enumerate() {
            let want = 1.0 + 2.0 * k as f64 / 8.0;
            let got = row[0].as_f64().unwrap();
            assert!(
                (got - want).abs() <= 2e-9,
                "{easing}: sample {k} {got} vs {want}"
            );
        }
    }
}
