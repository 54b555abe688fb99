//! `/v1/camera-path` rigs: `follow` (rotation-minimizing frames along the
//! path, look_ahead, bank, the twist at a closed path's seam) and `target`
//! (aim at an interpolated look-at curve). Each frame is checked against the
//! curve `/v1/sample` gives for the same keys and method (its tangent, the
//! point ahead, its acceleration, the target curve).

mod common;

use common::{Server, floats, start};
use serde_json::{Value, json};

type V = [f64; 3];

fn v3(v: &Value) -> V {
    let f = floats(v);
    [f[0], f[1], f[2]]
}
fn dot(a: V, b: V) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
fn sub(a: V, b: V) -> V {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
fn cross(a: V, b: V) -> V {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}
fn unit(a: V) -> V {
    let n = dot(a, a).sqrt();
    [a[0] / n, a[1] / n, a[2] / n]
}
fn dist(a: V, b: V) -> f64 {
    let d = sub(a, b);
    dot(d, d).sqrt()
}

async fn frames(s: &Server, body: &Value) -> (Vec<Value>, Value) {
    let r = s.post("/v1/camera-path", body).await;
    assert_eq!(r.status, 200, "{}", r.text);
    let answer = r.json();
    (answer["frames"].as_array().unwrap().clone(), answer)
}

/// The position curve at `ts`: values and first and second derivatives.
async fn curve(s: &Server, method: &str, params: Value, keys: &[Value], ts: &[f64]) -> Value {
    let keyframes: Vec<Value> = keys
        .iter()
        .map(|k| json!({"t": k["t"], "value": k["position"]}))
        .collect();
    s.sample(
        &json!({"method": method, "params": params, "keyframes": keyframes,
        "samples": {"t": ts}, "derivatives": 2}),
    )
    .await
}

/// Keys on a helix x = 3 cos t, y = t, z = 3 sin t.
fn helix_keys() -> Vec<Value> {
    (0..=8)
        .map(|i| {
            let t = 0.75 * i as f64;
            json!({"t": t, "position": [3.0 * t.cos(), t, 3.0 * t.sin()]})
        })
        .collect()
}

fn frame_t(frames: &[Value]) -> Vec<f64> {
    frames.iter().map(|f| f["t"].as_f64().unwrap()).collect()
}

#[tokio::test]
async fn follow_looks_along_the_tangent_with_no_twist() {
    let s = start().await;
    let keys = helix_keys();
    let body = json!({"keyframes": keys, "orientation": "follow", "position_method": "cubic_spline", "fps": 200});
    let (frames, answer) = frames(&s, &body).await;
    assert!(
        answer.get("twist_at_seam").is_none(),
        "an open path has no seam"
    );
    let ts = frame_t(&frames);
    let c = curve(&s, "cubic_spline", json!({}), &keys, &ts).await;
    for (i, f) in frames.iter().enumerate() {
        let (forward, up) = (v3(&f["forward"]), v3(&f["up"]));
        // Orthonormal to 1e-12, forward the unit tangent to 1e-9.
        assert!((dot(forward, forward) - 1.0).abs() < 1e-12 && (dot(up, up) - 1.0).abs() < 1e-12);
        assert!(dot(forward, up).abs() < 1e-12);
        let tangent = unit(v3(&c["derivatives"][i]));
        assert!(
            dist(forward, tangent) < 1e-9,
            "frame {i}: {forward:?} vs {tangent:?}"
        );
        assert!(dist(v3(&f["position"]), v3(&c["values"][i])) < 1e-12);
    }
    // No rotation about the direction of travel: d(up)/dt . (forward x up)
    // by central differences, against the Frenet frame's turn about the
    // tangent on the same curve (its torsion times its speed, ~0.1 rad/s
    // here; a Frenet-framed camera would roll that fast).
    let dt = 1.0 / 200.0;
    let mut worst: f64 = 0.0;
    let mut frenet_least = f64::INFINITY;
    for i in 1..frames.len() - 1 {
        let (forward, up) = (v3(&frames[i]["forward"]), v3(&frames[i]["up"]));
        let (u0, u1) = (v3(&frames[i - 1]["up"]), v3(&frames[i + 1]["up"]));
        let dup = [
            (u1[0] - u0[0]) / (2.0 * dt),
            (u1[1] - u0[1]) / (2.0 * dt),
            (u1[2] - u0[2]) / (2.0 * dt),
        ];
        worst = worst.max(dot(dup, cross(forward, up)).abs());
        // Frenet: torsion = (r' x r'') . r''' / |r' x r''|^2, turned at tau |r'|.
        let d1 = v3(&c["derivatives"][i]);
        let d2 = v3(&c["second_derivatives"][i]);
        let (d2a, d2b) = (
            v3(&c["second_derivatives"][i - 1]),
            v3(&c["second_derivatives"][i + 1]),
        );
        let d3 = [
            (d2b[0] - d2a[0]) / (2.0 * dt),
            (d2b[1] - d2a[1]) / (2.0 * dt),
            (d2b[2] - d2a[2]) / (2.0 * dt),
        ];
        let b = cross(d1, d2);
        let tau = dot(b, d3) / dot(b, b);
        frenet_least = frenet_least.min((tau * dot(d1, d1).sqrt()).abs());
    }
    // Finite differences at 1/200 s leave ~1e-5; the RMF's own error is far below.
    assert!(
        worst < 1e-4,
        "the frame turns about the tangent at {worst} rad/s"
    );
    assert!(
        frenet_least > 0.02,
        "the Frenet frame turns at least {frenet_least} rad/s"
    );
}

#[tokio::test]
async fn a_planar_path_keeps_up_normal_to_its_plane() {
    // An S in the plane y = 2 (inflections), default up +Y.
    let keys: Vec<Value> = [[0.0, 0.0], [2.0, 2.0], [4.0, -2.0], [6.0, 2.0], [8.0, 0.0]]
        .iter()
        .enumerate()
        .map(|(i, [x, z])| json!({"t": i, "position": [x, 2.0, z]}))
        .collect();
    let s = start().await;
    let (frames, _) = frames(
        &s,
        &json!({"keyframes": keys, "orientation": "follow", "fps": 30}),
    )
    .await;
    for f in &frames {
        assert!(dist(v3(&f["up"]), [0.0, 1.0, 0.0]) < 1e-12, "{}", f["up"]);
        assert!(f["forward"][1].as_f64().unwrap().abs() < 1e-12);
    }
}

#[tokio::test]
async fn look_ahead_aims_at_the_point_ahead() {
    let s = start().await;
    let keys = helix_keys();
    let look_ahead = 0.4;
    let body =
        json!({"keyframes": keys, "orientation": "follow", "look_ahead": look_ahead, "fps": 10});
    let (frames, _) = frames(&s, &body).await;
    let ts = frame_t(&frames);
    let end = 6.0;
    let ahead: Vec<f64> = ts.iter().map(|t| (t + look_ahead).min(end)).collect();
    let c = curve(
        &s,
        "catmull_rom",
        json!({"alpha": 0.5, "timing": "smooth"}),
        &keys,
        &ahead,
    )
    .await;
    let here = curve(
        &s,
        "catmull_rom",
        json!({"alpha": 0.5, "timing": "smooth"}),
        &keys,
        &ts,
    )
    .await;
    for (i, f) in frames.iter().enumerate() {
        let forward = v3(&f["forward"]);
        let want = if ts[i] < end {
            unit(sub(v3(&c["values"][i]), v3(&f["position"])))
        } else {
            // At the end the point ahead is the camera's own: along the tangent.
            unit(v3(&here["derivatives"][i]))
        };
        assert!(
            dist(forward, want) < 1e-9,
            "t {}: {forward:?} vs {want:?}",
            ts[i]
        );
        assert!(dot(forward, v3(&f["up"])).abs() < 1e-12);
    }
}

#[tokio::test]
async fn bank_leans_into_turns_up_to_max_bank() {
    let s = start().await;
    // A flat turn (y = 0) through a quarter circle of radius 10 and on.
    let keys: Vec<Value> = (0..=6)
        .map(|i| {
            let a = 0.5 * i as f64;
            json!({"t": i, "position": [10.0 * a.cos(), 0.0, 10.0 * a.sin()]})
        })
        .collect();
    let flat = json!({"keyframes": keys, "orientation": "follow", "fps": 8});
    let (level, _) = frames(&s, &flat).await;
    let ts = frame_t(&level);
    let c = curve(
        &s,
        "catmull_rom",
        json!({"alpha": 0.5, "timing": "smooth"}),
        &keys,
        &ts,
    )
    .await;
    for (bank, max_bank, gravity) in [(1.0, 1.2, 9.81), (0.5, 1.2, 2.0), (1.0, 0.05, 9.81)] {
        let mut body = flat.clone();
        body["bank"] = json!(bank);
        body["max_bank"] = json!(max_bank);
        body["gravity"] = json!(gravity);
        let (banked, _) = frames(&s, &body).await;
        let mut clamped = 0;
        for (i, f) in banked.iter().enumerate() {
            let (forward, up0) = (v3(&level[i]["forward"]), v3(&level[i]["up"]));
            assert!(
                dist(v3(&f["forward"]), forward) < 1e-12,
                "banking keeps the view direction"
            );
            let right = cross(forward, up0);
            let tangent = unit(v3(&c["derivatives"][i]));
            let a = v3(&c["second_derivatives"][i]);
            let along = dot(a, tangent);
            let lateral = sub(
                a,
                [tangent[0] * along, tangent[1] * along, tangent[2] * along],
            );
            let lean = (bank * (dot(lateral, right) / gravity).atan()).clamp(-max_bank, max_bank);
            if lean.abs() == max_bank {
                clamped += 1;
            }
            // Up turns towards the centre of the turn by the lean.
            let up = v3(&f["up"]);
            assert!(
                (dot(up, right) - lean.sin()).abs() < 1e-12,
                "{bank} {max_bank}: frame {i}"
            );
            assert!((dot(up, up0) - lean.cos()).abs() < 1e-12);
        }
        if max_bank < 0.1 {
            assert!(clamped > banked.len() / 2, "max_bank holds the lean");
        }
    }
}

#[tokio::test]
async fn a_closed_path_reports_its_twist_and_can_close_it() {
    let s = start().await;
    // A loop that climbs and comes back (not planar: the frame comes back twisted).
    let loop_keys = |z: f64| -> Vec<Value> {
        (0..=6)
            .map(|i| {
                let a = std::f64::consts::TAU * i as f64 / 6.0;
                // The last key repeats the first exactly (a periodic spline needs it).
                let (x, y, h) = if i == 6 {
                    (5.0, 0.0, 0.0)
                } else {
                    (5.0 * a.cos(), 5.0 * a.sin(), z * (2.0 * a).sin())
                };
                json!({"t": i, "position": [x, y, h]})
            })
            .collect()
    };
    let body = |z: f64, close: bool| {
        json!({"keyframes": loop_keys(z), "orientation": "follow", "up": [0, 0, 1],
            "position_method": "cubic_spline", "params": {"bc": "periodic"}, "fps": 24, "close_twist": close})
    };
    let (open_frames, answer) = frames(&s, &body(2.0, false)).await;
    let twist = answer["twist_at_seam"]
        .as_f64()
        .expect("a closed path reports its twist");
    assert!(twist.abs() > 1e-3, "this loop twists ({twist})");
    // The twist is the angle about the tangent from the last frame's up to the first's.
    let (first, last) = (&open_frames[0], &open_frames[open_frames.len() - 1]);
    let (u0, u1, t0) = (v3(&first["up"]), v3(&last["up"]), v3(&first["forward"]));
    let angle = dot(cross(u1, u0), t0).atan2(dot(u1, u0));
    assert!((angle - twist).abs() < 1e-9, "{angle} vs {twist}");
    // And in every representation's header.
    let r = s
        .reply(
            s.client
                .post(s.url("/v1/camera-path"))
                .header("accept", "text/csv")
                .json(&body(2.0, false)),
        )
        .await;
    let header: f64 = r.headers["x-twist-at-seam"]
        .to_str()
        .unwrap()
        .parse()
        .unwrap();
    assert_eq!(header, twist);
    // close_twist: the end frame is the start frame.
    let (closed, _) = frames(&s, &body(2.0, true)).await;
    let (first, last) = (&closed[0], &closed[closed.len() - 1]);
    assert!(dist(v3(&first["up"]), v3(&last["up"])) < 1e-9);
    assert!(dist(v3(&first["forward"]), v3(&last["forward"])) < 1e-9);
    // A planar loop comes back untwisted.
    let (_, flat) = frames(&s, &body(0.0, false)).await;
    assert!(flat["twist_at_seam"].as_f64().unwrap().abs() < 1e-9);
}

#[tokio::test]
async fn target_frames_look_at_the_interpolated_target() {
    let s = start().await;
    let keys: Vec<Value> = [
        ([0.0, 2.0, 10.0], [0.0, 0.0, 0.0]),
        ([8.0, 3.0, 6.0], [1.0, 1.0, 0.0]),
        ([6.0, 1.0, -4.0], [0.0, 2.0, 1.0]),
        ([-3.0, 2.0, -6.0], [-1.0, 0.0, 0.0]),
    ]
    .iter()
    .enumerate()
    .map(|(i, (p, at))| json!({"t": i, "position": p, "look_at": at}))
    .collect();
    for (target_method, params) in [
        (None, json!({"alpha": 0.5, "timing": "smooth"})),
        (Some("linear"), json!({})),
    ] {
        let mut body = json!({"keyframes": keys, "orientation": "target", "fps": 12});
        if let Some(m) = target_method {
            body["target_method"] = json!(m);
        }
        let (frames, _) = frames(&s, &body).await;
        let ts = frame_t(&frames);
        let target_keys: Vec<Value> = keys
            .iter()
            .map(|k| json!({"t": k["t"], "value": k["look_at"]}))
            .collect();
        let method = target_method.unwrap_or("catmull_rom");
        let targets = s
            .sample(&json!({"method": method, "params": params, "keyframes": target_keys, "samples": {"t": ts}}))
            .await;
        for (i, f) in frames.iter().enumerate() {
            let want = unit(sub(v3(&targets["values"][i]), v3(&f["position"])));
            assert!(dist(v3(&f["forward"]), want) < 1e-12, "{method} frame {i}");
            // Up as close to +Y as it can be: in the plane of forward and +Y.
            let up = v3(&f["up"]);
            assert!(dot(cross(want, [0.0, 1.0, 0.0]), up).abs() < 1e-12);
            assert!(up[1] > 0.0);
        }
    }
}

#[tokio::test]
async fn key_roll_applies_on_top_of_a_rig() {
    let s = start().await;
    let mut keys = helix_keys();
    let plain = json!({"keyframes": keys, "orientation": "follow", "fps": 4});
    for (i, k) in keys.iter_mut().enumerate() {
        k["roll"] = json!(0.1 * i as f64);
    }
    let rolled = json!({"keyframes": keys, "orientation": "follow", "fps": 4});
    let (a, _) = frames(&s, &plain).await;
    let (b, _) = frames(&s, &rolled).await;
    for (i, (fa, fb)) in a.iter().zip(&b).enumerate() {
        // Roll linear between keys (at 0.75 s spacing): 0.1 per key.
        let roll = 0.1 * fa["t"].as_f64().unwrap() / 0.75;
        assert!(dist(v3(&fa["forward"]), v3(&fb["forward"])) < 1e-12);
        assert!(
            (dot(v3(&fa["up"]), v3(&fb["up"])) - roll.cos()).abs() < 1e-12,
            "frame {i}"
        );
        // Positive roll turns up towards the camera's left (about local +Z, which points back).
        let right = cross(v3(&fa["forward"]), v3(&fa["up"]));
        assert!(
            (dot(v3(&fb["up"]), right) + roll.sin()).abs() < 1e-12,
            "frame {i}"
        );
    }
}

#[tokio::test]
async fn rigs_refuse_what_they_cannot_aim() {
    let s = start().await;
    let two = |extra: Value| {
        let mut body = json!({"keyframes": [
            {"t": 0, "position": [0, 0, 0]},
            {"t": 1, "position": [1, 0, 0]}
        ], "orientation": "follow", "position_method": "linear"});
        for (k, v) in extra.as_object().unwrap() {
            body[k] = v.clone();
        }
        body
    };
    let post = |body: Value| {
        let s = &s;
        async move { s.post("/v1/camera-path", &body).await }
    };
    post(two(json!({"orientation": "slerp"})))
        .await
        .assert_problem(422, Some("/keyframes/0/orientation"));
    post(two(json!({"orientation": "squad", "look_ahead": 1})))
        .await
        .assert_problem(422, Some("/look_ahead"));
    post(two(json!({"bank": 2})))
        .await
        .assert_problem(422, Some("/bank"));
    post(two(json!({"max_bank": 2})))
        .await
        .assert_problem(422, Some("/max_bank"));
    post(two(json!({"gravity": 0})))
        .await
        .assert_problem(422, Some("/gravity"));
    post(two(json!({"target_method": "linear"})))
        .await
        .assert_problem(422, Some("/target_method"));
    post(two(json!({"close_twist": true})))
        .await
        .assert_problem(422, Some("/close_twist"));
    post(two(json!({"orientation": "target"})))
        .await
        .assert_problem(422, Some("/keyframes/0/look_at"));
    // A key with a look_at under follow.
    let mut body = two(json!({}));
    body["keyframes"][1]["look_at"] = json!([0, 0, -1]);
    post(body)
        .await
        .assert_problem(422, Some("/keyframes/1/look_at"));
    // Up along the path.
    let p = post(two(json!({"up": [1, 0, 0]})))
        .await
        .assert_problem(422, Some("/up"));
    assert!(p["detail"].as_str().unwrap().contains("t = 0.0"), "{p}");
    // A path that never moves.
    let still = json!({"keyframes": [
        {"t": 0, "position": [1, 0, 0]}, {"t": 1, "position": [1, 0, 0]}, {"t": 2, "position": [1, 0, 0]}
    ], "orientation": "follow", "position_method": "linear"});
    let p = post(still).await.assert_problem(422, Some("/keyframes"));
    assert!(p["detail"].as_str().unwrap().contains("never moves"), "{p}");
    // The target on the camera.
    let on_camera = json!({"keyframes": [
        {"t": 0, "position": [0, 0, 0], "look_at": [0, 0, -1]},
        {"t": 1, "position": [1, 0, 0], "look_at": [1, 0, 0]}
    ], "orientation": "target", "position_method": "linear"});
    let p = post(on_camera)
        .await
        .assert_problem(422, Some("/keyframes"));
    assert!(p["detail"].as_str().unwrap().contains("at t = 1.0"), "{p}");
    // A target method that needs tangents.
    let tangents = json!({"keyframes": [
        {"t": 0, "position": [0, 0, 0], "look_at": [0, 0, -1]},
        {"t": 1, "position": [1, 0, 0], "look_at": [1, 0, -1]}
    ], "orientation": "target", "position_method": "linear", "target_method": "hermite"});
    post(tangents)
        .await
        .assert_problem(422, Some("/target_method"));
}

/// `follow` at `fps` 4 over keys at whole seconds: each frame's forward.
async fn follow_forwards(s: &Server, method: &str, params: Value, keys: Value) -> Vec<V> {
    let body = json!({"keyframes": keys, "orientation": "follow", "position_method": method,
                      "params": params, "fps": 4});
    let (frames, _) = frames(s, &body).await;
    frames.iter().map(|f| v3(&f["forward"])).collect()
}

#[track_caller]
fn assert_along(got: V, want: V, what: &str) {
    let want = unit(want);
    assert!(dist(got, want) < 1e-9, "{what}: {got:?} vs {want:?}");
}

/// No flip: consecutive frames (a quarter second apart) turn by less than
/// a right angle.
#[track_caller]
fn assert_no_flip(forwards: &[V], what: &str) {
    for (i, w) in forwards.windows(2).enumerate() {
        assert!(
            dot(w[0], w[1]) > 0.0,
            "{what}: frames {i} and {}: {w:?}",
            i + 1
        );
    }
}

/// Camera moves that start or end at rest, or pause: the direction at a
/// point of rest is the limit of the tangent; in a pause the one it had.
#[tokio::test]
async fn follow_starts_and_ends_at_rest() {
    let s = start().await;
    // The line: animation_curve's default handles are flat at the
    // end keys, so the camera starts and stops there; the path is the line.
    let line = json!([{"t": 0, "position": [0, 0, 0]}, {"t": 1, "position": [1, 0, -1]},
                      {"t": 2, "position": [2, 0, -2]}]);
    let f = follow_forwards(&s, "animation_curve", json!({}), line.clone()).await;
    assert_eq!(f.len(), 9);
    for (i, forward) in f.iter().enumerate() {
        assert_along(
            *forward,
            [1.0, 0.0, -1.0],
            &format!("animation_curve frame {i}"),
        );
    }
    // cubic_spline clamped to rest at both ends, on a curve: the velocity is
    // 0 at t = 0, so the tangent's limit is the acceleration's direction
    // there (p'(h) = h p''(0) + O(h^2)), and at t = 2 minus the acceleration.
    let curved = json!([{"t": 0, "position": [0, 0, 0]}, {"t": 1, "position": [2, 1, -1]},
                        {"t": 2, "position": [4, 0, -3]}]);
    let clamped = json!({"bc": {"clamped": [[0, 0, 0], [0, 0, 0]]}});
    let f = follow_forwards(&s, "cubic_spline", clamped.clone(), curved.clone()).await;
    let keys: Vec<Value> = curved.as_array().unwrap().clone();
    let c = s
        .sample(&json!({"method": "cubic_spline", "params": clamped,
                        "keyframes": keys.iter().map(|k| json!({"t": k["t"], "value": k["position"]})).collect::<Vec<_>>(),
                        "samples": {"t": [0, 2]}, "derivatives": 2}))
        .await;
    assert_eq!(floats(&c["derivatives"][0]), vec![0.0, 0.0, 0.0]);
    assert_along(f[0], v3(&c["second_derivatives"][0]), "clamped start");
    let d2_end = v3(&c["second_derivatives"][1]);
    assert_along(f[8], [-d2_end[0], -d2_end[1], -d2_end[2]], "clamped end");
    assert_no_flip(&f, "clamped");
    // Hermite, tangent 0 at the middle key: arriving at P1 = (1, 0, 0) from
    // P0 = 0 with tangent m0 = (1, 1, 0), p''(1-) = 6 P0 + 2 m0 - 6 P1 =
    // (-4, 2, 0), so the direction it had is (4, -2, 0); leaving towards
    // P2 = (3, -1, 0) with m2 = (2, -1, 0), p''(1+) = 6 (P2 - P1) - 2 m2 =
    // (8, -4, 0): the same direction, no flip.
    let hermite = json!([
        {"t": 0, "position": [0, 0, 0], "tangent": [1, 1, 0]},
        {"t": 1, "position": [1, 0, 0], "tangent": [0, 0, 0]},
        {"t": 2, "position": [3, -1, 0], "tangent": [2, -1, 0]}
    ]);
    let f = follow_forwards(&s, "hermite", json!({}), hermite).await;
    assert_along(f[4], [4.0, -2.0, 0.0], "hermite at the key at rest");
    assert_along(f[0], [1.0, 1.0, 0.0], "hermite start");
    assert_no_flip(&f, "hermite");
    // Linear with a pause on a repeated key: the direction it had through
    // the pause, then the next leg's.
    let pause = json!([{"t": 0, "position": [0, 0, 0]}, {"t": 1, "position": [1, 0, 0]},
                       {"t": 2, "position": [1, 0, 0]}, {"t": 3, "position": [2, 0, -1]}]);
    let f = follow_forwards(&s, "linear", json!({}), pause).await;
    for (i, forward) in f.iter().enumerate() {
        let want = if i < 8 {
            [1.0, 0.0, 0.0]
        } else {
            [1.0, 0.0, -1.0]
        };
        assert_along(*forward, want, &format!("pause frame {i}"));
    }
    // A pause at the very start: the direction it is about to have.
    let late = json!([{"t": 0, "position": [0, 0, 0]}, {"t": 1, "position": [0, 0, 0]},
                      {"t": 2, "position": [0, 1, -1]}]);
    let f = follow_forwards(&s, "linear", json!({}), late).await;
    for (i, forward) in f.iter().enumerate() {
        assert_along(*forward, [0.0, 1.0, -1.0], &format!("late start frame {i}"));
    }
}

/// A circle of radius 10 in the horizontal plane through 16 keys at uneven
/// times (10 s in all), closed, centripetal Catmull-Rom, 24 fps.
fn uneven_circle() -> Vec<Value> {
    let gaps: Vec<f64> = (0..16)
        .map(|k| 0.2 + 0.8 * ((k as f64 * 0.618_034) % 1.0))
        .collect();
    let total: f64 = gaps.iter().sum();
    let mut t = 0.0;
    let mut keys = Vec::new();
    for (k, gap) in gaps.iter().chain([&0.0]).enumerate() {
        let a = 2.0 * std::f64::consts::PI * (k % 16) as f64 / 16.0;
        keys.push(json!({"t": t, "position": [10.0 * a.cos(), 0.0, 10.0 * a.sin()]}));
        t += gap * 10.0 / total;
    }
    keys[16]["t"] = json!(10.0);
    keys
}

/// The path's curvature at `ts`, from `/v1/sample`'s derivatives.
async fn curvatures(s: &Server, keys: &[Value], ts: &[f64]) -> Vec<f64> {
    let c = curve(
        s,
        "catmull_rom",
        json!({"alpha": 0.5, "closed": true, "timing": "smooth"}),
        keys,
        ts,
    )
    .await;
    (0..ts.len())
        .map(|i| {
            let (d1, d2) = (v3(&c["derivatives"][i]), v3(&c["second_derivatives"][i]));
            let n = dot(d1, d1).sqrt();
            dot(cross(d1, d2), cross(d1, d2)).sqrt() / (n * n * n)
        })
        .collect()
}

/// `bank` on the viewer's clock: the roll is a coordinated turn's
/// atan(v^2 kappa / g) at every frame, kappa the path's curvature there and
/// v the speed as shown: L / T by arc length (the keys' uneven timing gone),
/// L e'(tau / T) / T eased by arc length, |p'(t)| in time, |p'(t)| e'(tau / T)
/// eased in time.
#[tokio::test]
async fn bank_follows_the_motion_as_shown() {
    let s = start().await;
    let keys = uneven_circle();
    let values: Vec<Value> = keys
        .iter()
        .map(|k| json!({"t": k["t"], "value": k["position"]}))
        .collect();
    let params = json!({"alpha": 0.5, "closed": true, "timing": "smooth"});
    let length = s
        .post(
            "/v1/query",
            &json!({"method": "catmull_rom", "params": params, "keyframes": values, "queries": [{"length": {}}]}),
        )
        .await
        .json()["answers"][0]["length"]["length"]
        .as_f64()
        .unwrap();
    let cubic_slope = |p: f64| {
        if p < 0.5 {
            12.0 * p * p
        } else {
            12.0 * (1.0 - p) * (1.0 - p)
        }
    };
    for parameterization in ["arc_length", "time"] {
        for easing in [None, Some("ease_in_out_cubic")] {
            let mut body = json!({"keyframes": keys, "orientation": "follow", "params": params,
                                  "bank": 1, "max_bank": 1.5, "fps": 24, "parameterization": parameterization});
            if let Some(e) = easing {
                body["easing"] = json!(e);
            }
            let (frames, _) = frames(&s, &body).await;
            assert_eq!(frames.len(), 241);
            let ts = frame_t(&frames);
            let kappa = curvatures(&s, &keys, &ts).await;
            let c = curve(&s, "catmull_rom", params.clone(), &keys, &ts).await;
            for (k, f) in frames.iter().enumerate() {
                let tau = k as f64 / 24.0;
                let slope = easing.map_or(1.0, |_| cubic_slope(tau / 10.0));
                let v = match parameterization {
                    "arc_length" => length * slope / 10.0,
                    _ => {
                        let d1 = v3(&c["derivatives"][k]);
                        dot(d1, d1).sqrt() * slope
                    }
                };
                let want = (v * v * kappa[k] / 9.81).atan().min(1.5);
                // The angle of up from +Y, by atan2 (acos of up's y would
                // turn its rounding into 1.5e-8 near zero bank); the speed
                // by arc length is good to the contract's 1e-9 of itself.
                let up = v3(&f["up"]);
                let roll = (up[0] * up[0] + up[2] * up[2]).sqrt().atan2(up[1]);
                assert!(
                    (roll - want).abs() < 1e-9,
                    "{parameterization} {easing:?} frame {k}: roll {roll} vs {want}"
                );
            }
        }
    }
}

/// `look_ahead` in seconds of the clock: the camera aims at where the path
/// is look_ahead later, which on a 24 fps grid is the position of the frame
/// 12 frames on (held at the end of an open path, wrapped on a closed one).
#[tokio::test]
async fn look_ahead_is_in_seconds_of_the_clock() {
    let s = start().await;
    let keys = uneven_circle();
    for (closed, easing) in [
        (true, None),
        (true, Some("ease_in_out_sine")),
        (false, None),
    ] {
        let mut body = json!({"keyframes": keys, "orientation": "follow", "params": {"closed": closed},
                              "look_ahead": 0.5, "fps": 24, "parameterization": "arc_length"});
        if let Some(e) = easing {
            body["easing"] = json!(e);
        }
        if !closed {
            body["keyframes"] = json!(keys[..16]);
        }
        let (frames, _) = frames(&s, &body).await;
        let n = frames.len();
        let position = |k: usize| v3(&frames[k]["position"]);
        for (k, frame) in frames.iter().enumerate().take(n - 1) {
            let ahead = match (closed, k + 12) {
                (_, j) if j < n => position(j),
                (true, j) => position(j - (n - 1)),
                (false, _) => position(n - 1),
            };
            let want = unit(sub(ahead, position(k)));
            let forward = v3(&frame["forward"]);
            assert!(
                dist(forward, want) < 1e-9,
                "{closed} {easing:?} frame {k}: {forward:?} vs {want:?}"
            );
        }
    }
}
