//! `/v1/animation` through HTTP: each kind of track against the endpoint it
//! shares its numbers with (`/v1/sample`, `/v1/camera-path`), rotations
//! against scipy and three.js (`tests/fixtures/animation/`, made by the
//! scripts beside them), and its refusals.

mod common;

use clap::Parser;
use common::{floats, start, start_with};
use inbetween::Config;
use serde_json::{Value, json};

async fn animation(s: &common::Server, body: &Value) -> Value {
    let r = s.post("/v1/animation", body).await;
    assert_eq!(r.status, 200, "body: {}", r.text);
    assert_eq!(r.content_type(), "application/json");
    r.json()
}

/// The answer's track named `name`.
fn track<'a>(clip: &'a Value, name: &str) -> &'a Value {
    clip["tracks"]
        .as_array()
        .unwrap()
        .iter()
        .find(|t| t["name"] == name)
        .unwrap_or_else(|| panic!("no track {name} in {clip}"))
}

/// A `/v1/sample` answer's rows, flat.
fn flat(rows: &Value) -> Vec<f64> {
    rows.as_array().unwrap().iter().flat_map(floats).collect()
}

/// The curve tracks of one clip: methods with their params, a transform,
/// control points, handles, an extrapolation past a short track's end.
fn curve_tracks() -> Vec<Value> {
    let k3 = json!([{"t": 0, "value": [0, 0, 0]}, {"t": 1.5, "value": [1, 2, 0]},
                    {"t": 2, "value": [3, 1, 1]}, {"t": 4, "value": [2, -1, 0.5]}]);
    vec![
        json!({"name": "a.position", "method": "catmull_rom", "params": {"alpha": 0.5}, "keyframes": k3}),
        json!({"name": "b.position", "method": "cubic_spline", "params": {"bc": "natural"},
               "keyframes": k3, "transform": {"translate": [1, 0, 0], "scale": [2, 2, 2]}}),
        json!({"name": "c.position", "method": "bspline", "params": {"domain": [0.5, 3.5]},
               "keyframes": [{"value": [0, 0, 0]}, {"value": [1, 3, 0]}, {"value": [2, -1, 1]},
                             {"value": [4, 0, 0]}, {"value": [5, 2, 2]}]}),
        json!({"name": "d.position", "method": "hermite",
               "keyframes": [{"t": 0, "value": [0, 0], "tangent": [1, 0]},
                             {"t": 2, "value": [2, 1], "in_tangent": [0, 1], "out_tangent": [1, 1]},
                             {"t": 3, "value": [1, 1], "tangent": [0, -1]}]}),
        json!({"name": "lamp.intensity", "method": "animation_curve",
               "keyframes": [{"t": 0.5, "value": 0}, {"t": 1.25, "value": 5, "interpolation": "bounce"},
                             {"t": 2, "value": 2}]}),
        json!({"name": "e.scale", "method": "linear", "extrapolate": "extend",
               "keyframes": [{"t": 1, "value": [1, 1, 1]}, {"t": 2, "value": [2, 3, 1]}]}),
        json!({"name": "f.visible", "method": "step", "keyframes": [{"t": 0, "value": 1}, {"t": 3, "value": 0}]}),
    ]
}

/// Every curve track's values and derivatives are `/v1/sample`'s for the
/// same curve at the clock's times, bit for bit; read in one pass (a clip
/// of curves only) or each from its own text (beside a rotation track).
#[tokio::test]
async fn curve_tracks_are_sample_answers_bit_for_bit() {
    let s = start().await;
    for samples in [
        json!({"fps": 10}),
        json!({"count": 17}),
        json!({"t": [-1, 0.3, 0.3, 2.5, 9]}),
    ] {
        let clip = animation(
            &s,
            &json!({"samples": samples, "derivatives": 2, "tracks": curve_tracks()}),
        )
        .await;
        let times = floats(&clip["tracks"][0]["times"]);
        assert_eq!(clip["count"], times.len());
        let mut tracks = curve_tracks();
        tracks.push(json!({"name": "r.quaternion", "rotation": "slerp",
                           "keyframes": [{"t": 0, "rotation": [0, 0, 0, 1]}]}));
        let mixed = animation(
            &s,
            &json!({"samples": samples, "derivatives": 2, "tracks": tracks}),
        )
        .await;
        for curve in curve_tracks() {
            let name = curve["name"].as_str().unwrap();
            let got = track(&clip, name);
            assert_eq!(got, track(&mixed, name));
            assert_eq!(floats(&got["times"]), times);
            let mut request = curve.clone();
            request.as_object_mut().unwrap().remove("name");
            request["samples"] = json!({"t": times});
            request["derivatives"] = json!(2);
            let want = s.sample(&request).await;
            let dimension = want["dimension"].as_u64().unwrap();
            assert_eq!(got["dimension"], dimension);
            assert_eq!(
                got["type"],
                if dimension == 1 { "number" } else { "vector" }
            );
            for (field, column) in [
                ("values", "values"),
                ("derivatives", "derivatives"),
                ("second_derivatives", "second_derivatives"),
            ] {
                let (got, want) = (floats(&got[field]), flat(&want[column]));
                assert_eq!(got.len(), want.len(), "{name} {field}");
                for (g, w) in got.iter().zip(&want) {
                    assert_eq!(
                        g.to_bits(),
                        w.to_bits(),
                        "{name} {field}: {got:?} != {want:?}"
                    );
                }
            }
        }
    }
}

/// The fps clock runs from the earliest start (0) to the latest end (4),
/// the end appended as `/v1/sample`'s fps grid appends it.
#[tokio::test]
async fn the_clock_spans_every_track() {
    let s = start().await;
    let clip = animation(
        &s,
        &json!({"samples": {"fps": 3}, "tracks": curve_tracks()}),
    )
    .await;
    let times = floats(&clip["tracks"][0]["times"]);
    let want: Vec<f64> = (0..=12).map(|k| k as f64 / 3.0).collect();
    assert_eq!(times.len(), 13);
    for (t, w) in times.iter().zip(&want) {
        assert!((t - w).abs() <= 1e-15 * 4.0, "{times:?}");
    }
    assert_eq!(times[12], 4.0);
    assert_eq!(clip["duration"], 4.0);
    assert_eq!(clip["name"], "animation");
    // 24 fps by default.
    let clip = animation(
        &s,
        &json!({"name": "x", "tracks": [curve_tracks()[5].clone()]}),
    )
    .await;
    assert_eq!(clip["count"], 25);
    assert_eq!(clip["name"], "x");
}

/// A retimed track (an easing, arc length) maps each clock time through its
/// own grid's map: on a clock that is its grid, `/v1/sample`'s grid
/// answer, to 1e-12 of the path's size (the clock's times and the grid's
/// offsets round apart), and to the contract's 1e-9 of the length by arc
/// length.
#[tokio::test]
async fn retimed_tracks_follow_their_own_grid() {
    let s = start().await;
    let keys =
        json!([{"t": 0, "value": [0, 0]}, {"t": 1, "value": [3, 1]}, {"t": 3, "value": [4, 4]}]);
    for (extra, tolerance) in [
        (json!({"easing": "ease_in_out_cubic"}), 1e-12),
        (json!({"parameterization": "arc_length"}), 1e-9 * 8.0),
        (
            json!({"parameterization": "arc_length", "easing": "ease_out_quad"}),
            1e-9 * 8.0,
        ),
    ] {
        let mut curve =
            json!({"method": "catmull_rom", "params": {"alpha": 0.5}, "keyframes": keys});
        for (k, v) in extra.as_object().unwrap() {
            curve[k] = v.clone();
        }
        let mut named = curve.clone();
        named["name"] = json!("p.position");
        let clip = animation(&s, &json!({"samples": {"count": 31}, "tracks": [named]})).await;
        let got = track(&clip, "p.position");
        curve["samples"] = json!({"count": 31});
        let want = s.sample(&curve).await;
        // The parameter each clock time maps to, as /v1/sample's t.
        let (t, want_t) = (floats(&got["t"]), floats(&want["t"]));
        for (g, w) in t.iter().zip(&want_t) {
            assert!((g - w).abs() <= tolerance, "{extra}: t {g} != {w}");
        }
        let (got, want) = (floats(&got["values"]), flat(&want["values"]));
        assert_eq!(got.len(), want.len());
        for (g, w) in got.iter().zip(&want) {
            assert!((g - w).abs() <= tolerance, "{extra}: {g} != {w}");
        }
    }
}

/// A camera track's three tracks are `/v1/camera-path`'s frames at the same
/// fps: positions and fov bit for bit, orientations as rotations (the
/// track keeps each on the side of the one before).
/// A clip of the camera track `cam` at 12 fps, and the frames of the same
/// flight from `/v1/camera-path` at 12 fps.
async fn clip_and_flight(s: &common::Server, camera: &Value) -> (Value, Vec<Value>) {
    let clip = animation(
        s,
        &json!({"samples": {"fps": 12}, "tracks": [{"name": "cam", "camera": camera}]}),
    )
    .await;
    let mut path = camera.clone();
    path["fps"] = json!(12);
    let r = s.post("/v1/camera-path", &path).await;
    assert_eq!(r.status, 200, "{}", r.text);
    let frames = r.json()["frames"].as_array().unwrap().clone();
    (clip, frames)
}

#[tokio::test]
async fn camera_tracks_are_camera_path_frames() {
    let s = start().await;
    let cameras = [
        json!({"keyframes": [
            {"t": 0, "position": [0, 2, 10], "look_at": [0, 0, 0], "fov": 40},
            {"t": 1.5, "position": [5, 3, 6], "orientation": [0, 0.38, 0, 0.92], "fov": 55},
            {"t": 3, "position": [8, 3, -2], "look_at": [6, 0, 3], "fov": 35}], "orientation": "squad"}),
        json!({"keyframes": [
            {"t": 0, "position": [0, 1, 0]}, {"t": 1, "position": [4, 1, 2]},
            {"t": 2, "position": [6, 2, 6]}, {"t": 3, "position": [3, 1, 9]}],
            "orientation": "follow", "bank": 0.5, "look_ahead": 0.2}),
    ];
    for camera in cameras {
        let (clip, frames) = clip_and_flight(&s, &camera).await;
        assert_eq!(clip["count"], frames.len());
        let positions = floats(&track(&clip, "cam.position")["values"]);
        let rotations = floats(&track(&clip, "cam.quaternion")["values"]);
        let fov = floats(&track(&clip, "cam.fov")["values"]);
        let times = floats(&track(&clip, "cam.fov")["times"]);
        for (k, frame) in frames.iter().enumerate() {
            assert_eq!(frame["t"].as_f64().unwrap().to_bits(), times[k].to_bits());
            assert_eq!(floats(&frame["position"]), positions[3 * k..3 * k + 3]);
            assert_eq!(frame["fov"].as_f64().unwrap(), fov[k]);
            let q = floats(&frame["orientation"]);
            let got = &rotations[4 * k..4 * k + 4];
            let dot: f64 = q.iter().zip(got).map(|(a, b)| a * b).sum();
            for (a, b) in q.iter().zip(got) {
                assert_eq!(a * dot.signum(), *b, "frame {k}");
            }
        }
    }
}

/// A squad rotation track is the camera path's squad on the same keys,
/// the same numbers.
/// A camera retimed by arc length or an easing flies on its own clock:
/// its frames on the animation's clock are `/v1/camera-path`'s at the same
/// times, to 1e-12 of the scene (each frame's grid offset is the clock
/// time's, divided by the clock's scale, where /v1/camera-path multiplies
/// a frame number: the last bits may differ).
#[tokio::test]
async fn retimed_camera_tracks_are_camera_path_frames() {
    let s = start().await;
    let keys = json!([
        {"t": 0, "position": [0, 1, 0]}, {"t": 1, "position": [4, 1, 2]},
        {"t": 2, "position": [6, 2, 6]}, {"t": 3, "position": [3, 1, 9]}]);
    let cameras = [
        json!({"keyframes": keys, "orientation": "follow", "bank": 0.5, "look_ahead": 0.2,
               "parameterization": "arc_length"}),
        json!({"keyframes": keys, "orientation": "follow", "easing": "ease_in_out_cubic"}),
        json!({"keyframes": keys, "orientation": "follow", "parameterization": "arc_length",
               "easing": "ease_in_quad"}),
    ];
    for camera in cameras {
        let (clip, frames) = clip_and_flight(&s, &camera).await;
        assert_eq!(clip["count"], frames.len(), "{camera}");
        let positions = floats(&track(&clip, "cam.position")["values"]);
        let rotations = floats(&track(&clip, "cam.quaternion")["values"]);
        let times = floats(&track(&clip, "cam.position")["times"]);
        for (k, frame) in frames.iter().enumerate() {
            let time = frame["time"].as_f64().unwrap();
            assert!(
                (time - times[k]).abs() <= 1e-12 * 3.0,
                "frame {k}: {time} {}",
                times[k]
            );
            for (a, b) in floats(&frame["position"])
                .iter()
                .zip(&positions[3 * k..3 * k + 3])
            {
                assert!(
                    (a - b).abs() <= 1e-12 * 10.0,
                    "frame {k} of {camera}: {a} {b}"
                );
            }
            let q = floats(&frame["orientation"]);
            let got = &rotations[4 * k..4 * k + 4];
            let dot: f64 = q.iter().zip(got).map(|(a, b)| a * b).sum();
            assert!(
                (dot.abs() - 1.0).abs() <= 1e-12,
                "frame {k} of {camera}: {q:?} {got:?}"
            );
        }
    }
}

#[tokio::test]
async fn squad_is_the_camera_paths() {
    let s = start().await;
    let orientations = [
        [0.0, 0.0, 0.0, 1.0],
        [0.1, 0.6, -0.2, 0.77],
        [-0.5, 0.1, 0.7, 0.3],
        [0.3, 0.3, 0.3, -0.9],
    ];
    let times = [0.0, 0.7, 2.0, 2.4];
    let camera = json!({"orientation": "squad", "fps": 20, "keyframes": orientations.iter().zip(times)
        .map(|(q, t)| json!({"t": t, "position": [t, 0, 0], "orientation": q})).collect::<Vec<_>>()});
    let frames = s.post("/v1/camera-path", &camera).await.json()["frames"].clone();
    let rotation = json!({"name": "ship.quaternion", "rotation": "squad", "keyframes": orientations
        .iter().zip(times).map(|(q, t)| json!({"t": t, "rotation": q})).collect::<Vec<_>>()});
    let clip = animation(&s, &json!({"samples": {"fps": 20}, "tracks": [rotation]})).await;
    let got = floats(&clip["tracks"][0]["values"]);
    let frames = frames.as_array().unwrap();
    assert_eq!(got.len(), 4 * frames.len());
    for (k, frame) in frames.iter().enumerate() {
        let q = floats(&frame["orientation"]);
        let dot: f64 = q.iter().zip(&got[4 * k..]).map(|(a, b)| a * b).sum();
        for (a, b) in q.iter().zip(&got[4 * k..4 * k + 4]) {
            assert_eq!(a * dot.signum(), *b, "frame {k}");
        }
    }
}

fn fixture(name: &str) -> Value {
    let text = std::fs::read_to_string(format!("tests/fixtures/animation/{name}")).unwrap();
    serde_json::from_str(&text).unwrap()
}

fn rows(v: &Value) -> Vec<Vec<f64>> {
    v.as_array().unwrap().iter().map(floats).collect()
}

/// `got` equals `want` as a rotation (q or -q) to `tolerance` per component.
fn same_rotation(got: &[f64], want: &[f64], tolerance: f64, what: &str) {
    let dot: f64 = got.iter().zip(want).map(|(a, b)| a * b).sum();
    for (g, w) in got.iter().zip(want) {
        assert!(
            (g - w * dot.signum()).abs() <= tolerance,
            "{what}: {got:?} != {want:?}"
        );
    }
}

/// scipy's `RotationSpline` (rotations, world-frame angular velocities and
/// accelerations, to 1e-9: scipy iterates its rates to 1e-9) and `Slerp`
/// (to 1e-12) on the fixture's key sets, over HTTP.
#[tokio::test]
async fn spline_and_slerp_are_scipys() {
    let s = start().await;
    for case in fixture("rotations.json")["cases"].as_array().unwrap() {
        let name = case["name"].as_str().unwrap();
        let keys: Vec<Value> = floats(&case["times"])
            .iter()
            .zip(rows(&case["keys"]))
            .map(|(t, q)| json!({"t": t, "rotation": q}))
            .collect();
        let at = floats(&case["at"]);
        let clip = animation(
            &s,
            &json!({"samples": {"t": at}, "derivatives": 2, "tracks": [
                {"name": "s.quaternion", "rotation": "spline", "keyframes": keys},
                {"name": "l.quaternion", "rotation": "slerp", "keyframes": keys}]}),
        )
        .await;
        let spline = track(&clip, "s.quaternion");
        let (q, w, a) = (
            floats(&spline["values"]),
            floats(&spline["derivatives"]),
            floats(&spline["second_derivatives"]),
        );
        let slerp = floats(&track(&clip, "l.quaternion")["values"]);
        let want = &case["spline"];
        let (wq, ww, wa) = (
            rows(&want["rotations"]),
            rows(&want["world_rate"]),
            rows(&want["world_acceleration"]),
        );
        for (k, t) in at.iter().enumerate() {
            let what = format!("{name} at {t}");
            same_rotation(&q[4 * k..4 * k + 4], &wq[k], 1e-9, &what);
            for (got, want) in [(&w, &ww[k]), (&a, &wa[k])] {
                let scale = want.iter().map(|x| x * x).sum::<f64>().sqrt().max(1.0);
                for (g, w) in got[3 * k..3 * k + 3].iter().zip(want) {
                    assert!((g - w).abs() <= 1e-9 * scale, "{what}: {got:?} != {want:?}");
                }
            }
            same_rotation(
                &slerp[4 * k..4 * k + 4],
                &rows(&case["slerp"])[k],
                1e-12,
                &what,
            );
        }
    }
}

/// Euler keys are three.js's `setFromEuler` (all six orders, 1e-15), and
/// slerp between two keys is three.js's `Quaternion.slerp` (1e-12).
#[tokio::test]
async fn euler_and_slerp_are_threes() {
    let s = start().await;
    let three = fixture("three.json");
    let eulers = three["euler"].as_array().unwrap();
    let tracks: Vec<Value> = eulers
        .iter()
        .enumerate()
        .map(|(i, e)| {
            json!({"name": format!("o{i}.quaternion"), "rotation": "slerp",
                   "keyframes": [{"t": 0, "euler": {"angles": e["angles"], "order": e["order"]}}]})
        })
        .collect();
    let clip = animation(&s, &json!({"samples": {"t": [0]}, "tracks": tracks})).await;
    for (i, e) in eulers.iter().enumerate() {
        let got = floats(&track(&clip, &format!("o{i}.quaternion"))["values"]);
        let want = floats(&e["quaternion"]);
        for (g, w) in got.iter().zip(&want) {
            assert!((g - w).abs() <= 1e-15, "{e}: {got:?}");
        }
    }
    for pair in three["slerp"].as_array().unwrap() {
        let clip = animation(
            &s,
            &json!({"samples": {"t": pair["u"]}, "tracks": [{"name": "o.quaternion", "rotation": "slerp",
                "keyframes": [{"t": 0, "rotation": pair["a"]}, {"t": 1, "rotation": pair["b"]}]}]}),
        )
        .await;
        let got = floats(&clip["tracks"][0]["values"]);
        for (k, want) in rows(&pair["out"]).iter().enumerate() {
            same_rotation(
                &got[4 * k..4 * k + 4],
                want,
                1e-12,
                &pair["u"][k].to_string(),
            );
        }
    }
}

/// Every method's outputs are unit quaternions to 1e-15 that never flip
/// sign from one frame to the next, also through keys given with their
/// sign flipped; held outside the keys, with zero rates there.
#[tokio::test]
async fn rotations_are_unit_and_continuous() {
    let s = start().await;
    let keys = json!([
        {"t": 0, "rotation": [0, 0, 0, 1]},
        {"t": 1, "rotation": [0, -1, 0, -1]},
        {"t": 2, "euler": {"angles": [3.0, 0.2, -2.0], "order": "ZYX"}},
        {"t": 3, "rotation": [-0.5, -0.5, -0.5, 0.5]}]);
    let tracks: Vec<Value> = ["slerp", "squad", "spline"]
        .iter()
        .map(|m| json!({"name": format!("{m}.quaternion"), "rotation": m, "keyframes": keys}))
        .collect();
    let clip = animation(
        &s,
        &json!({"samples": {"step": 0.01}, "derivatives": 1, "tracks": tracks}),
    )
    .await;
    for t in clip["tracks"].as_array().unwrap() {
        assert_eq!(t["type"], "quaternion");
        let q = floats(&t["values"]);
        let rates = floats(&t["derivatives"]);
        for (k, frame) in q.chunks(4).enumerate() {
            let norm = frame.iter().map(|x| x * x).sum::<f64>().sqrt();
            assert!((norm - 1.0).abs() <= 1e-15, "{}: |q| = {norm}", t["name"]);
            if k > 0 {
                let dot: f64 = frame
                    .iter()
                    .zip(&q[4 * (k - 1)..])
                    .map(|(a, b)| a * b)
                    .sum();
                assert!(dot > 0.0, "{} flips at frame {k}", t["name"]);
            }
        }
        assert_eq!(rates.len(), 3 * q.len() / 4);
    }
    // Past the last key (the clock of a longer track): held, at rest.
    let clip = animation(
        &s,
        &json!({"samples": {"t": [3, 4]}, "derivatives": 2, "tracks": [tracks[2].clone(),
            {"name": "p.position", "method": "linear", "keyframes": [{"t": 0, "value": 0}, {"t": 4, "value": 1}]}]}),
    )
    .await;
    let spline = track(&clip, "spline.quaternion");
    let q = floats(&spline["values"]);
    assert_eq!(q[..4], q[4..]);
    assert_eq!(floats(&spline["derivatives"])[3..], [0.0; 3]);
    assert_eq!(floats(&spline["second_derivatives"])[3..], [0.0; 3]);
    // A clock time an ulp past the last key (another track's grid can land
    // there) is the last key, its rates the arriving ones, as for curves.
    let past = f64::from_bits(3f64.to_bits() + 1);
    let clip = animation(
        &s,
        &json!({"samples": {"t": [3, past]}, "derivatives": 1, "tracks": [tracks[1].clone()]}),
    )
    .await;
    let rates = floats(&clip["tracks"][0]["derivatives"]);
    assert!(rates[..3].iter().any(|w| w.abs() > 0.1), "{rates:?}");
    assert_eq!(rates[..3], rates[3..]);
}

/// A rotation track past its keys: held (clamp, the default), looped
/// (periodic: the orientation at t is the one at t wrapped into the keys'
/// span, rates too), or refused (error, 422; extend, 422).
#[tokio::test]
async fn rotations_hold_loop_or_refuse_past_their_keys() {
    let s = start().await;
    let keys = json!([{"t": 0, "rotation": [0, 0, 0, 1]}, {"t": 1, "euler": {"angles": [0, 2, 0]}},
        {"t": 2, "euler": {"angles": [1, 0, 0.5]}}]);
    let clock = json!({"t": [0.25, 1.5, 2.25, 3.5, 4.25]});
    // The clock's times wrapped into [0, 2]: 0.25, 1.5, 0.25, 1.5, 0.25.
    let wrapped = json!({"t": [0.25, 1.5]});
    let wrapped_index = [0, 1, 0, 1, 0];
    let track = |extrapolate: &str| json!({"name": "o.quaternion", "rotation": "spline", "extrapolate": extrapolate, "keyframes": keys});
    let ask = |samples: &Value, extrapolate: &str| json!({"samples": samples, "derivatives": 1, "tracks": [track(extrapolate)]});
    let looped = animation(&s, &ask(&clock, "periodic")).await;
    let within = animation(&s, &ask(&wrapped, "clamp")).await;
    for field in ["values", "derivatives"] {
        let (got, want) = (
            floats(&looped["tracks"][0][field]),
            floats(&within["tracks"][0][field]),
        );
        let width = got.len() / 5;
        for (k, &j) in wrapped_index.iter().enumerate() {
            let (g, w) = (
                &got[width * k..width * (k + 1)],
                &want[width * j..width * (j + 1)],
            );
            // The same rotation (its sign kept continuous from the frame before), the same rates.
            let sign = if width == 4 {
                g.iter().zip(w).map(|(a, b)| a * b).sum::<f64>().signum()
            } else {
                1.0
            };
            for (a, b) in g.iter().zip(w) {
                assert!(
                    (a - sign * b).abs() <= 1e-12,
                    "{field} at sample {k}: {g:?} vs {w:?}"
                );
            }
        }
    }
    let held = animation(&s, &ask(&clock, "clamp")).await;
    let q = floats(&held["tracks"][0]["values"]);
    assert_eq!(q[8..12], q[12..16]);
    assert_eq!(q[12..16], q[16..20]);
    for (extrapolate, pointer) in [
        ("error", "/tracks/0/extrapolate"),
        ("extend", "/tracks/0/extrapolate"),
    ] {
        s.post("/v1/animation", &ask(&clock, extrapolate))
            .await
            .assert_problem(422, Some(pointer));
    }
}

/// CSV: one `t` column, then each track's, named `object.property.x` (a
/// quaternion's last `.w`, a number's the track name alone).
#[tokio::test]
async fn csv_has_a_column_per_track_dimension() {
    let s = start().await;
    let body = json!({"samples": {"t": [0, 1]}, "tracks": [
        {"name": "ship.position", "method": "linear", "keyframes": [{"t": 0, "value": [0, 0, 0]}, {"t": 1, "value": [1, 2, 3]}]},
        {"name": "ship.quaternion", "rotation": "slerp", "keyframes": [{"t": 0, "rotation": [0, 0, 0, 1]}]},
        {"name": "lamp.intensity", "method": "linear", "keyframes": [{"t": 0, "value": 0}, {"t": 1, "value": 5}]}]});
    let r = s
        .reply(
            s.client
                .post(s.url("/v1/animation"))
                .header("accept", "text/csv")
                .json(&body),
        )
        .await;
    assert_eq!(r.status, 200, "{}", r.text);
    assert!(
        r.content_type().starts_with("text/csv"),
        "{}",
        r.content_type()
    );
    assert_eq!(
        r.text,
        "t,ship.position.x,ship.position.y,ship.position.z,ship.quaternion.x,ship.quaternion.y,ship.quaternion.z,ship.quaternion.w,lamp.intensity\r\n\
         0.0,0.0,0.0,0.0,0.0,0.0,0.0,1.0,0.0\r\n\
         1.0,1.0,2.0,3.0,0.0,0.0,0.0,1.0,5.0\r\n"
    );
}

/// Bad tracks are 422s whose pointer names the track and its field, checked
/// before anything is sampled; too many tracks or samples in all are 413s.
#[tokio::test]
async fn bad_tracks_name_the_track_and_field() {
    let s = start().await;
    let good = curve_tracks();
    let rotation =
        |keys: Value| json!({"name": "r.quaternion", "rotation": "slerp", "keyframes": keys});
    let with = |i: usize, bad: Value| -> Value {
        let mut tracks = good.clone();
        tracks.insert(i, bad);
        json!({"tracks": tracks})
    };
    let cases = [
        (
            with(
                3,
                rotation(
                    json!([{"t": 0, "rotation": [0, 0, 0, 1]}, {"t": 1, "rotation": [0, 0, 1, 0]}, {"t": 2}]),
                ),
            ),
            422,
            "/tracks/3/keyframes/2/rotation",
        ),
        (
            with(1, rotation(json!([{"t": 0, "rotation": [0, 0, 0, 0]}]))),
            422,
            "/tracks/1/keyframes/0/rotation",
        ),
        (
            with(2, rotation(json!([{"t": 0, "rotation": [0, 0, 1]}]))),
            422,
            "/tracks/2/keyframes/0/rotation",
        ),
        (
            with(
                0,
                rotation(json!([{"t": 0, "euler": {"angles": [0, 1, 0], "order": "XXY"}}])),
            ),
            422,
            "/tracks/0/keyframes/0/euler/order",
        ),
        (
            with(
                4,
                rotation(
                    json!([{"t": 1, "rotation": [0, 0, 0, 1]}, {"t": 1, "rotation": [0, 0, 0, 1]}]),
                ),
            ),
            422,
            "/tracks/4/keyframes/1/t",
        ),
        (
            with(
                5,
                json!({"name": "a.position", "method": "linear", "keyframes": [{"t": 0, "value": 1}, {"t": 1, "value": 2}]}),
            ),
            422,
            "/tracks/5/name",
        ),
        (
            with(
                2,
                json!({"name": "a", "camera": {"keyframes": [{"t": 0, "position": [0, 0, 0]}]}}),
            ),
            422,
            "/tracks/2/name",
        ),
        (
            with(6, json!({"name": "z.position", "keyframes": []})),
            422,
            "/tracks/6",
        ),
        (
            with(
                6,
                json!({"name": "z.position", "method": "linear", "rotation": "slerp", "keyframes": []}),
            ),
            422,
            "/tracks/6",
        ),
        (
            with(
                5,
                json!({"name": "z.position", "method": "linear", "keyframes": [{"t": 0, "value": [0, 0]}, {"t": 1, "value": [1]}]}),
            ),
            422,
            "/tracks/5/keyframes/1/value",
        ),
        (
            with(
                3,
                json!({"name": "z.position", "method": "catmull_rom", "params": {"alpha": 2}, "keyframes": [{"t": 0, "value": 0}, {"t": 1, "value": 1}]}),
            ),
            422,
            "/tracks/3/params/alpha",
        ),
        (
            with(
                1,
                json!({"name": "nodot", "method": "linear", "keyframes": [{"t": 0, "value": 0}, {"t": 1, "value": 1}]}),
            ),
            422,
            "/tracks/1/name",
        ),
        (
            with(
                1,
                json!({"name": "cam", "camera": {"fps": 30, "keyframes": [{"t": 0, "position": [0, 0, 0], "look_at": [0, 0, -1]}]}}),
            ),
            422,
            "/tracks/1/camera/fps",
        ),
        (
            with(
                1,
                json!({"name": "cam", "camera": {"keyframes": [{"t": 0, "position": [0, 0, 0]}]}}),
            ),
            422,
            "/tracks/1/camera/keyframes/0/orientation",
        ),
        (
            with(
                2,
                json!({"name": "z.position", "method": "linear", "extrapolate": "error",
                         "keyframes": [{"t": 0, "value": 0}, {"t": 1, "value": 1}]}),
            ),
            422,
            "/tracks/2/extrapolate",
        ),
        (
            with(2, rotation(json!([{"rotation": [0, 0, 0, 1]}]))),
            422,
            "/tracks/2/keyframes/0/t",
        ),
        (
            json!({"samples": {"count": 3}, "tracks": [
            {"name": "a.quaternion", "rotation": "slerp", "keyframes": [{"t": -1e308, "rotation": [0, 0, 0, 1]}]},
            {"name": "b.quaternion", "rotation": "slerp", "keyframes": [{"t": 1e308, "rotation": [0, 0, 0, 1]}]}]}),
            422,
            "/samples",
        ),
        (json!({"tracks": []}), 422, "/tracks"),
        (
            json!({"tracks": good, "samples": {"t": [0, 2, 1]}}),
            422,
            "/samples/t/2",
        ),
        (
            json!({"tracks": good, "derivatives": 3}),
            422,
            "/derivatives",
        ),
        (
            json!({"tracks": good, "samples": {"count": 200000}}),
            413,
            "/samples",
        ),
        (json!({"tracks": good, "samples": {}}), 422, "/samples"),
        (with(2, json!(7)), 400, "/tracks/2"),
        (
            with(
                2,
                json!(["linear", null, [{"t": 0, "value": 1}, {"t": 1, "value": 2}]]),
            ),
            400,
            "/tracks/2",
        ),
    ];
    for (body, status, pointer) in cases {
        s.post("/v1/animation", &body)
            .await
            .assert_problem(status, Some(pointer));
    }
    // A track's own syntax error is counted in the body's lines.
    let text = r#"{"tracks": [
{"name": "a.b", "method": "linear", "keyframes": [{"t": 0, "value": 1}, {"t": 1, "valu": 2}]}]}"#;
    let r = s.post_raw("/v1/animation", "application/json", text).await;
    let problem = r.assert_problem(400, Some("/tracks/0/keyframes/1/valu"));
    assert!(
        problem["detail"].as_str().unwrap().contains("line 2"),
        "{problem}"
    );
}

fn config(args: &[&str]) -> Config {
    let mut argv = vec!["inbetween"];
    argv.extend_from_slice(args);
    Config::parse_from(argv)
}

/// The track limit is the server's, and the answer's memory is charged to
/// the budget before it is computed (a clip larger than the whole budget
/// is a 413).
#[tokio::test]
async fn limits_hold_tracks_and_memory() {
    let s = start_with(config(&["--max-tracks", "3"])).await;
    let tracks: Vec<Value> = curve_tracks().into_iter().take(4).collect();
    s.post("/v1/animation", &json!({"tracks": tracks}))
        .await
        .assert_problem(413, Some("/tracks"));
    let r = s
        .post("/v1/animation", &json!({"tracks": tracks[..3]}))
        .await;
    assert_eq!(r.status, 200, "{}", r.text);
    let s = start_with(config(&["--memory-budget-bytes", "1000000"])).await;
    let r = s
        .post(
            "/v1/animation",
            &json!({"samples": {"count": 40000}, "tracks": tracks}),
        )
        .await;
    let problem = r.assert_problem(413, Some("/samples"));
    let detail = problem["detail"].as_str().unwrap();
    assert!(
        detail.contains("40000 samples on each of 4 tracks"),
        "{detail}"
    );
}
