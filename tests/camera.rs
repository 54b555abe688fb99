//! `/v1/camera-path`: orientation interpolation, look-at keys, frames.

mod common;

use common::{floats, start};
use serde_json::{Value, json};

type Quat = [f64; 4];

fn quat(v: &Value) -> Quat {
    let f = floats(v);
    [f[0], f[1], f[2], f[3]]
}

fn mul(a: Quat, b: Quat) -> Quat {
    let [ax, ay, az, aw] = a;
    let [bx, by, bz, bw] = b;
    [
        aw * bx + ax * bw + ay * bz - az * by,
        aw * by - ax * bz + ay * bw + az * bx,
        aw * bz + ax * by - ay * bx + az * bw,
        aw * bw - ax * bx - ay * by - az * bz,
    ]
}

fn conj(q: Quat) -> Quat {
    [-q[0], -q[1], -q[2], q[3]]
}

fn rotate(q: Quat, v: [f64; 3]) -> [f64; 3] {
    let r = mul(mul(q, [v[0], v[1], v[2], 0.0]), conj(q));
    [r[0], r[1], r[2]]
}

fn axis_angle(axis: [f64; 3], angle: f64) -> Quat {
    let n = (axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]).sqrt();
    let s = (angle / 2.0).sin() / n;
    [axis[0] * s, axis[1] * s, axis[2] * s, (angle / 2.0).cos()]
}

/// The rotation angle from p to q (q and -q are the same rotation).
/// The angle of the rotation from p to q: `2 atan2(|v|, |w|)` of `p^-1 q`,
/// accurate near 0 (acos of their dot product turns its last-bit rounding
/// into 1.5e-8 rad there).
fn angle_between(p: Quat, q: Quat) -> f64 {
    let r = mul(conj(p), q);
    let v = (r[0] * r[0] + r[1] * r[1] + r[2] * r[2]).sqrt();
    2.0 * v.atan2(r[3].abs())
}

/// Body angular velocity between consecutive frames: 2 log(p^-1 q) / dt.
fn angular_velocity(p: Quat, q: Quat, dt: f64) -> [f64; 3] {
    let mut r = mul(conj(p), q);
    if r[3] < 0.0 {
        r = r.map(|x| -x);
    }
    let s = (r[0] * r[0] + r[1] * r[1] + r[2] * r[2]).sqrt();
    let k = if s < 1e-300 {
        0.0
    } else {
        2.0 * s.atan2(r[3]) / s / dt
    };
    [r[0] * k, r[1] * k, r[2] * k]
}

fn frames(r: &Value) -> &Vec<Value> {
    r["frames"].as_array().unwrap()
}

async fn camera(s: &common::Server, body: &Value) -> Value {
    let r = s.post("/v1/camera-path", body).await;
    assert_eq!(r.status, 200, "{}", r.text);
    r.json()
}

#[tokio::test]
async fn a_flight_with_look_at_and_quaternion_keys() {
    let s = start().await;
    let q1 = axis_angle([0.0, 1.0, 0.0], 0.8);
    let body = json!({
        "keyframes": [
            {"t": 0, "position": [0, 2, 10], "look_at": [0, 0, 0], "fov": 50},
            {"t": 1, "position": [8, 3, 6], "orientation": q1, "fov": 40},
            {"t": 2, "position": [6, 1, -4], "look_at": [0, 1, 0], "fov": 60, "roll": 0.3}
        ],
        "fps": 30
    });
    let r = camera(&s, &body).await;
    assert_eq!(r["fps"], 30.0);
    assert_eq!(r["count"], 61);
    let f = frames(&r);
    assert_eq!(f.len(), 61);
    for (k, frame) in f.iter().enumerate() {
        assert!((frame["t"].as_f64().unwrap() - k as f64 / 30.0).abs() < 1e-15);
        let q = quat(&frame["orientation"]);
        let norm = q.iter().map(|x| x * x).sum::<f64>().sqrt();
        assert!((norm - 1.0).abs() < 1e-12, "frame {k}: |q| = {norm}");
        // forward and up are the quaternion applied to -Z and +Y (three.js's camera).
        let fw = rotate(q, [0.0, 0.0, -1.0]);
        let up = rotate(q, [0.0, 1.0, 0.0]);
        for i in 0..3 {
            assert!((frame["forward"][i].as_f64().unwrap() - fw[i]).abs() < 1e-12);
            assert!((frame["up"][i].as_f64().unwrap() - up[i]).abs() < 1e-12);
        }
    }
    // At t = 0 the camera at (0, 2, 10) looks at the origin.
    let fw = floats(&f[0]["forward"]);
    let want = [0.0, -2.0, -10.0];
    let n = (4.0f64 + 100.0).sqrt();
    for i in 0..3 {
        assert!((fw[i] - want[i] / n).abs() < 1e-12, "{fw:?}");
    }
    // Its up is as close to +Y as it can be: no roll (x of up is 0).
    assert!(f[0]["up"][0].as_f64().unwrap().abs() < 1e-12);
    assert!(f[0]["up"][1].as_f64().unwrap() > 0.9);
    // At t = 1 the key's quaternion, up to sign.
    let q = quat(&f[30]["orientation"]);
    assert!(
        angle_between(q, q1) < 1e-12,
        "angle {}",
        angle_between(q, q1)
    );
    let dot: f64 = (0..4).map(|i| q[i] * q1[i]).sum();
    assert!((dot.abs() - 1.0).abs() < 1e-12);
    // At t = 2: looks at (0, 1, 0) whatever the roll; the roll turns up about forward.
    let last = &f[60];
    let fw = floats(&last["forward"]);
    let d = [-6.0, 0.0, 4.0];
    let n = (36.0f64 + 16.0).sqrt();
    for i in 0..3 {
        assert!((fw[i] - d[i] / n).abs() < 1e-12, "{fw:?}");
    }
    let up = floats(&last["up"]);
    let tilt = up[1].acos();
    assert!((tilt - 0.3).abs() < 1e-12, "roll {tilt}");
    // Positions pass through the keys; fov is linear between keys.
    assert_eq!(floats(&f[30]["position"]), vec![8.0, 3.0, 6.0]);
    assert!((f[15]["fov"].as_f64().unwrap() - 45.0).abs() < 1e-12);
    assert_eq!(f[60]["fov"], 60.0);
}

#[tokio::test]
async fn short_way_round_and_squad_smoothness() {
    let s = start().await;
    // Key quaternions with alternating signs: the same rotations, 20 degrees apart.
    let keys: Vec<Value> = (0..5)
        .map(|i| {
            let mut q = axis_angle([0.3, 1.0, 0.2], 0.35 * i as f64 + 0.1 * (i * i) as f64);
            if i % 2 == 1 {
                q = q.map(|x| -x);
            }
            let t = [0.0, 1.0, 2.5, 3.0, 4.0][i];
            json!({"t": t, "position": [i, 0, 0], "orientation": q})
        })
        .collect();
    for orientation in ["slerp", "squad"] {
        let r = camera(
            &s,
            &json!({"keyframes": keys, "orientation": orientation, "fps": 100}),
        )
        .await;
        let f = frames(&r);
        let q: Vec<Quat> = f.iter().map(|fr| quat(&fr["orientation"])).collect();
        for w in q.windows(2) {
            assert!(
                angle_between(w[0], w[1]) < 0.05,
                "{orientation}: a jump between frames"
            );
        }
        // Angular velocity just before and after each interior key (by finite differences).
        let dt = 0.01;
        let mut largest_jump: f64 = 0.0;
        for (key, k) in [(1, 100), (2, 250), (3, 300)] {
            let before = angular_velocity(q[k - 2], q[k - 1], dt);
            let after = angular_velocity(q[k], q[k + 1], dt);
            let jump = (0..3)
                .map(|i| (before[i] - after[i]).powi(2))
                .sum::<f64>()
                .sqrt();
            let size = (0..3).map(|i| after[i].powi(2)).sum::<f64>().sqrt();
            if orientation == "squad" {
                // Continuous: the two one-sided estimates, 2 dt apart, differ by O(dt).
                assert!(
                    jump < 0.05 * size,
                    "squad at key {key}: jump {jump} of {size}"
                );
            }
            largest_jump = largest_jump.max(jump / size);
        }
        if orientation == "slerp" {
            // The same measure does see slerp's kinks (its speed changes at the keys).
            assert!(largest_jump > 0.3, "slerp: {largest_jump}");
        }
    }
}

#[tokio::test]
async fn arc_length_timing_and_methods() {
    let s = start().await;
    let keys = json!([
        {"t": 0, "position": [0, 0, 0], "look_at": [0, 0, -10]},
        {"t": 1, "position": [1, 0, 0], "look_at": [1, 0, -10]},
        {"t": 3, "position": [5, 0, 0], "look_at": [5, 0, -10]}
    ]);
    let r = camera(&s, &json!({"keyframes": keys, "fps": 10, "parameterization": "arc_length", "position_method": "linear"})).await;
    let f = frames(&r);
    assert_eq!(f.len(), 31);
    // Constant speed along the path: 5 units in 3 s.
    for (k, frame) in f.iter().enumerate() {
        let x = frame["position"][0].as_f64().unwrap();
        assert!((x - 5.0 * k as f64 / 30.0).abs() < 1e-12, "{k}: {x}");
    }
    let r = camera(&s, &json!({"keyframes": keys, "fps": 10, "easing": "ease_in_out_sine", "position_method": "cubic_spline",
                                "params": {"bc": "natural"}, "orientation": "slerp"}))
    .await;
    assert_eq!(frames(&r).len(), 31);
    let r = camera(
        &s,
        &json!({"keyframes": keys, "position_method": "bspline", "params": {"degree": 2}}),
    )
    .await;
    let f = frames(&r);
    assert_eq!(floats(&f[0]["position"]), vec![0.0, 0.0, 0.0]);
    assert_eq!(floats(&f[f.len() - 1]["position"]), vec![5.0, 0.0, 0.0]);
    assert_eq!(f.len(), 73);
    // Hermite positions take the keys' tangents (dP/dt).
    let keys = json!([
        {"t": 0, "position": [0, 0, 0], "look_at": [0, 0, -10], "tangent": [1, 0, 0]},
        {"t": 2, "position": [4, 0, 0], "look_at": [4, 0, -10], "tangent": [3, 0, 0]}
    ]);
    let mut with_fov = keys.clone();
    with_fov[0]["fov"] = json!(40);
    with_fov[1]["fov"] = json!(60);
    let r = s
        .post("/v1/camera-path", &json!({"keyframes": with_fov, "position_method": "hermite", "fov_interpolation": "position"}))
        .await;
    r.assert_problem(422, Some("/fov_interpolation"));
    let r = camera(
        &s,
        &json!({"keyframes": keys, "fps": 2, "position_method": "hermite"}),
    )
    .await;
    // P(0)=0, P(2)=4, P'(0)=1, P'(2)=3 per unit t: in u = t/2 the Hermite data
    // are 0, 4, 2, 6, so P = 2u^2 + 2u.
    let x: Vec<f64> = frames(&r)
        .iter()
        .map(|f| f["position"][0].as_f64().unwrap())
        .collect();
    assert_eq!(x, vec![0.0, 0.625, 1.5, 2.625, 4.0]);
}

#[tokio::test]
async fn camera_errors() {
    let s = start().await;
    let ok = json!({"t": 1, "position": [1, 0, 0], "orientation": [0, 0, 0, 1]});
    let cases = [
        (
            json!({"t": 0, "position": [0, 0, 0], "look_at": [0, 0, 0]}),
            "/keyframes/0/look_at",
        ),
        (
            json!({"t": 0, "position": [0, 0, 0], "look_at": [0, 5, 0]}),
            "/keyframes/0/look_at",
        ),
        (
            json!({"t": 0, "position": [0, 0, 0], "look_at": [0, 0, 1], "orientation": [0, 0, 0, 1]}),
            "/keyframes/0/look_at",
        ),
        (
            json!({"t": 0, "position": [0, 0, 0]}),
            "/keyframes/0/orientation",
        ),
        (
            json!({"t": 0, "position": [0, 0, 0], "orientation": [0, 0, 0, 0]}),
            "/keyframes/0/orientation",
        ),
        (
            json!({"t": 0, "position": [0, 0], "orientation": [0, 0, 0, 1]}),
            "/keyframes/0/position",
        ),
        (
            json!({"t": 0, "position": [0, 0, 0], "orientation": [0, 0, 0, 1], "fov": 30}),
            "/keyframes/1/fov",
        ),
        (
            json!({"t": 2, "position": [0, 0, 0], "orientation": [0, 0, 0, 1]}),
            "/keyframes/1/t",
        ),
        (
            json!({"position": [0, 0, 0], "orientation": [0, 0, 0, 1]}),
            "/keyframes/0/t",
        ),
    ];
    for (first, pointer) in cases {
        let r = s
            .post("/v1/camera-path", &json!({"keyframes": [first, ok]}))
            .await;
        r.assert_problem(422, Some(pointer));
    }
    let two = json!([{"t": 0, "position": [0, 0, 0], "orientation": [0, 0, 0, 1]}, ok]);
    for (extra, status, pointer) in [
        (json!({"fps": 0}), 422, "/fps"),
        (json!({"fps": 1e9}), 413, "/fps"),
        (json!({"up": [0, 0, 0]}), 422, "/up"),
        (json!({"params": {"alpha": 3}}), 422, "/params/alpha"),
        (json!({"orientation": "lerp"}), 400, "/orientation"),
        (json!({"zoom": 2}), 400, "/zoom"),
        (json!({"easing": "ease_in_nope"}), 400, "/easing"),
        (
            json!({"position_method": "hermite"}),
            422,
            "/keyframes/0/tangent",
        ),
    ] {
        let mut body = json!({"keyframes": two});
        for (k, v) in extra.as_object().unwrap() {
            body[k] = v.clone();
        }
        let r = s.post("/v1/camera-path", &body).await;
        r.assert_problem(status, Some(pointer));
    }
    // One key: the message names the default method and the field.
    let one = json!({"keyframes": [{"t": 0, "position": [0, 0, 0], "orientation": [0, 0, 0, 1]}]});
    let p = s
        .post("/v1/camera-path", &one)
        .await
        .assert_problem(422, Some("/keyframes"));
    let detail = p["detail"].as_str().unwrap();
    assert!(
        detail.contains("position_method") && detail.contains("catmull_rom"),
        "{detail}"
    );
    let mut held = one.clone();
    held["position_method"] = json!("step");
    let r = s.post("/v1/camera-path", &held).await;
    assert_eq!(r.status, 200, "{}", r.text);
    // Up parallel to the view for a look_at key with a custom up.
    let r = s
        .post(
            "/v1/camera-path",
            &json!({"up": [0, 0, 1], "keyframes": [
            {"t": 0, "position": [0, 0, 0], "look_at": [0, 0, -3]}, ok]}),
        )
        .await;
    r.assert_problem(422, Some("/keyframes/0/look_at"));
}
