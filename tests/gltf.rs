//! glTF answers (`Accept: model/gltf+json`, `model/gltf-binary`): the
//! document is read back here with the glTF 2.0 spec's own sampler formulas
//! (Appendix C) and must play the same curve, camera and fov as the JSON
//! answers. glTF stores f32: values, tangents and times are each rounded
//! once to 24 bits (relative 6e-8), so the playback agrees to a few f32 ulps
//! of the scene's scale; `F32` (about 16 ulps) bounds that.

mod common;

use common::{Server, floats, start};
use serde_json::{Value, json};

/// A few f32 ulps of a quantity of magnitude 1 (see the module doc).
const F32: f64 = 1e-6;

/// RFC 4648 base64, decoded independently of the server's encoder.
fn base64_decode(s: &str) -> Vec<u8> {
    let alphabet = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    let mut out = Vec::new();
    let mut acc = 0u32;
    let mut bits = 0;
    for c in s.bytes().filter(|&c| c != b'=') {
        let v = alphabet
            .iter()
            .position(|&a| a == c)
            .expect("base64 alphabet") as u32;
        acc = (acc << 6) | v;
        bits += 6;
        if bits >= 8 {
            bits -= 8;
            out.push((acc >> bits) as u8);
            acc &= (1 << bits) - 1;
        }
    }
    out
}

/// A glTF document and its buffer.
struct Asset {
    json: Value,
    bin: Vec<u8>,
}

impl Asset {
    fn from_gltf(text: &str) -> Asset {
        let json: Value = serde_json::from_str(text).expect("glTF JSON");
        let uri = json["buffers"][0]["uri"].as_str().expect("a buffer URI");
        let data = uri
            .strip_prefix("data:application/octet-stream;base64,")
            .expect("a base64 data URI");
        let bin = base64_decode(data);
        assert_eq!(json["buffers"][0]["byteLength"], bin.len());
        Asset { json, bin }
    }

    /// The accessor's elements as f64, `components` per element.
    fn accessor(&self, index: &Value) -> (Vec<f64>, usize) {
        let a = &self.json["accessors"][index.as_u64().unwrap() as usize];
        assert_eq!(a["componentType"], 5126, "FLOAT");
        let components = match a["type"].as_str().unwrap() {
            "SCALAR" => 1,
            "VEC3" => 3,
            "VEC4" => 4,
            t => panic!("accessor type {t}"),
        };
        let view = &self.json["bufferViews"][a["bufferView"].as_u64().unwrap() as usize];
        let offset = view["byteOffset"].as_u64().unwrap() as usize;
        let count = a["count"].as_u64().unwrap() as usize;
        assert_eq!(view["byteLength"], 4 * components * count);
        let data = (0..components * count)
            .map(|i| {
                let b = &self.bin[offset + 4 * i..offset + 4 * i + 4];
                f32::from_le_bytes([b[0], b[1], b[2], b[3]]) as f64
            })
            .collect();
        (data, components)
    }

    /// The channel whose target is `path` (`translation`, `rotation`) or
    /// the `KHR_animation_pointer` pointer.
    fn channel(&self, path: &str) -> Track {
        self.channel_of(None, path)
    }

    /// The channel of node `node` (any, when none) whose target is `path`.
    fn channel_of(&self, node: Option<usize>, path: &str) -> Track {
        let animation = &self.json["animations"][0];
        let channel = animation["channels"]
            .as_array()
            .unwrap()
            .iter()
            .find(|c| {
                let on_node = node.is_none_or(|n| c["target"]["node"] == n);
                (on_node && c["target"]["path"] == path)
                    || c["target"]["extensions"]["KHR_animation_pointer"]["pointer"] == path
            })
            .unwrap_or_else(|| panic!("no {path} channel"));
        let sampler = &animation["samplers"][channel["sampler"].as_u64().unwrap() as usize];
        let (times, one) = self.accessor(&sampler["input"]);
        assert_eq!(one, 1);
        let input = &self.json["accessors"][sampler["input"].as_u64().unwrap() as usize];
        assert_eq!(input["min"][0].as_f64(), times.first().copied());
        assert_eq!(input["max"][0].as_f64(), times.last().copied());
        let (output, components) = self.accessor(&sampler["output"]);
        Track {
            interpolation: sampler["interpolation"].as_str().unwrap().to_string(),
            times,
            output,
            components,
            rotation: path == "rotation",
        }
    }
}

/// One sampler, played as glTF 2.0 Appendix C says.
struct Track {
    interpolation: String,
    times: Vec<f64>,
    output: Vec<f64>,
    components: usize,
    rotation: bool,
}

impl Track {
    fn key(&self, k: usize, part: usize) -> Vec<f64> {
        let c = self.components;
        let per = if self.interpolation == "CUBICSPLINE" {
            3
        } else {
            1
        };
        let at = (per * k + part) * c;
        self.output[at..at + c].to_vec()
    }

    /// The value part of key k.
    fn value(&self, k: usize) -> Vec<f64> {
        self.key(
            k,
            if self.interpolation == "CUBICSPLINE" {
                1
            } else {
                0
            },
        )
    }

    fn at(&self, t: f64) -> Vec<f64> {
        let n = self.times.len();
        if t <= self.times[0] {
            return self.value(0);
        }
        if t >= self.times[n - 1] {
            return self.value(n - 1);
        }
        let k = self.times.partition_point(|&x| x <= t) - 1;
        let (t0, t1) = (self.times[k], self.times[k + 1]);
        let td = t1 - t0;
        let u = (t - t0) / td;
        match self.interpolation.as_str() {
            "STEP" => self.value(k),
            "LINEAR" if self.rotation => slerp(&self.value(k), &self.value(k + 1), u),
            "LINEAR" => {
                let (a, b) = (self.value(k), self.value(k + 1));
                (0..a.len()).map(|i| a[i] * (1.0 - u) + b[i] * u).collect()
            }
            "CUBICSPLINE" => {
                let (p0, b0) = (self.key(k, 1), self.key(k, 2));
                let (a1, p1) = (self.key(k + 1, 0), self.key(k + 1, 1));
                let (u2, u3) = (u * u, u * u * u);
                (0..p0.len())
                    .map(|i| {
                        (2.0 * u3 - 3.0 * u2 + 1.0) * p0[i]
                            + td * (u3 - 2.0 * u2 + u) * b0[i]
                            + (-2.0 * u3 + 3.0 * u2) * p1[i]
                            + td * (u3 - u2) * a1[i]
                    })
                    .collect()
            }
            other => panic!("interpolation {other}"),
        }
    }
}

/// glTF's LINEAR rotation: slerp, the short way.
fn slerp(a: &[f64], b: &[f64], u: f64) -> Vec<f64> {
    let mut d: f64 = (0..4).map(|i| a[i] * b[i]).sum();
    let sign = if d < 0.0 { -1.0 } else { 1.0 };
    d *= sign;
    if d > 1.0 - 1e-12 {
        return (0..4).map(|i| a[i] * (1.0 - u) + sign * b[i] * u).collect();
    }
    let theta = d.acos();
    let (sa, sb) = (((1.0 - u) * theta).sin(), (u * theta).sin());
    (0..4)
        .map(|i| (sa * a[i] + sign * sb * b[i]) / theta.sin())
        .collect()
}

fn assert_near(got: &[f64], want: &[f64], scale: f64, what: &str) {
    assert_eq!(got.len(), want.len(), "{what}");
    for (g, w) in got.iter().zip(want) {
        assert!(
            (g - w).abs() <= F32 * scale,
            "{what}: {got:?} vs {want:?} (allowed {})",
            F32 * scale
        );
    }
}

async fn ask(s: &Server, path: &str, accept: &str, body: &Value) -> common::Reply {
    s.reply(
        s.client
            .post(s.url(path))
            .header("accept", accept)
            .json(body),
    )
    .await
}

async fn gltf(s: &Server, path: &str, body: &Value) -> Asset {
    let r = ask(s, path, "model/gltf+json", body).await;
    assert_eq!(r.status, 200, "{}", r.text);
    assert_eq!(r.content_type(), "model/gltf+json");
    Asset::from_gltf(&r.text)
}

/// The 3-D keys every curve test uses (times uneven, one negative coordinate).
fn keys() -> Value {
    json!([
        {"t": 0.0, "value": [0, 0, 0]},
        {"t": 1.0, "value": [2, 1, -1]},
        {"t": 2.5, "value": [3, 4, 0.5]},
        {"t": 4.0, "value": [6, 2, 2]}
    ])
}

/// The rows of a JSON /v1/sample answer, with their times.
fn rows(answer: &Value) -> Vec<(f64, Vec<f64>)> {
    let t = floats(&answer["t"]);
    answer["values"]
        .as_array()
        .unwrap()
        .iter()
        .zip(t)
        .map(|(row, t)| (t, floats(row)))
        .collect()
}

#[tokio::test]
async fn exact_tracks_play_back_the_curve() {
    let s = start().await;
    let with_tangents = json!([
        {"t": 0.0, "value": [0, 0, 0], "tangent": [1, 0, 2]},
        {"t": 1.0, "value": [2, 1, -1], "tangent": [0, 3, 0]},
        {"t": 2.5, "value": [3, 4, 0.5], "tangent": [-1, 1, 1]},
        {"t": 4.0, "value": [6, 2, 2], "tangent": [2, 0, -2]}
    ]);
    let with_handles = json!([
        {"t": 0.0, "value": [0, 0, 0], "out_handle": [1, 0, 1]},
        {"t": 1.0, "value": [2, 1, -1], "in_handle": [1, 1, -2], "out_handle": [3, 1, 0]},
        {"t": 2.5, "value": [3, 4, 0.5], "in_handle": [3, 3, 0], "out_handle": [4, 5, 0.5]},
        {"t": 4.0, "value": [6, 2, 2], "in_handle": [5, 2, 1]}
    ]);
    for (method, params, keyframes, interpolation) in [
        ("catmull_rom", json!({}), keys(), "CUBICSPLINE"),
        ("cubic_spline", json!({}), keys(), "CUBICSPLINE"),
        ("monotone_cubic", json!({}), keys(), "CUBICSPLINE"),
        (
            "kochanek_bartels",
            json!({"tension": 0.3, "bias": -0.2, "continuity": 0.1}),
            keys(),
            "CUBICSPLINE",
        ),
        ("quadratic_spline", json!({}), keys(), "CUBICSPLINE"),
        ("hermite", json!({}), with_tangents, "CUBICSPLINE"),
        ("composite_bezier", json!({}), with_handles, "CUBICSPLINE"),
        ("linear", json!({}), keys(), "LINEAR"),
        ("step", json!({}), keys(), "STEP"),
    ] {
        let body = json!({"method": method, "params": params, "keyframes": keyframes, "samples": {"fps": 30}});
        let asset = gltf(&s, "/v1/sample", &body).await;
        let track = asset.channel("translation");
        assert_eq!(track.interpolation, interpolation, "{method}");
        // Keyed at the curve's own keys, not at the samples.
        assert_eq!(track.times, vec![0.0, 1.0, 2.5, 4.0], "{method}");
        for (k, key) in keyframes.as_array().unwrap().iter().enumerate() {
            assert_near(&track.value(k), &floats(&key["value"]), 6.0, method);
        }
        let extras = &asset.json["animations"][0]["extras"]["inbetween"];
        assert_eq!(extras["exact"], true, "{method}");
        assert_eq!(
            extras["channels"]["translation"]["interpolation"],
            interpolation
        );
        assert_eq!(extras["channels"]["translation"]["keys"], 4);
        assert!(extras.get("fps").is_none(), "fps is said only when baked");
        // Played back at every sample (and between them), it is the curve.
        let answer = s.sample(&body).await;
        let rows = rows(&answer);
        assert_eq!(rows.len(), 121);
        for (t, value) in &rows {
            // The step's jumps: glTF's time is f32, so skip a hair either side of a key.
            if method == "step" && [1.0, 2.5].iter().any(|k| (t - k).abs() < 1e-6) {
                continue;
            }
            assert_near(&track.at(*t), value, 6.0 * 4.0, &format!("{method} at {t}"));
        }
    }
}

#[tokio::test]
async fn curves_without_an_exact_track_are_baked_at_the_samples() {
    let s = start().await;
    let degree_four = json!({"method": "bezier", "keyframes": [
        {"value": [0, 0, 0]}, {"value": [1, 3, 0]}, {"value": [3, 3, 1]}, {"value": [4, 0, 1]}, {"value": [5, 1, 2]}
    ], "samples": {"count": 11}});
    let arc_length = json!({"method": "catmull_rom", "keyframes": keys(),
        "samples": {"fps": 10, "duration": 2}, "parameterization": "arc_length"});
    let eased = json!({"method": "catmull_rom", "keyframes": keys(),
        "samples": {"count": 9}, "easing": "ease_in_out_cubic"});
    let asked_to_bake = json!({"method": "catmull_rom", "keyframes": keys(),
        "samples": {"fps": 4}, "gltf": {"bake": true}});
    // Holding the next key's value jumps just after each key: not a glTF STEP.
    let step_next = json!({"method": "step", "params": {"hold": "next"}, "keyframes": keys(),
        "samples": {"count": 7}});
    for (what, body, fps) in [
        ("degree 4", degree_four, None),
        ("step, hold next", step_next, None),
        ("arc length", arc_length, Some(10.0)),
        ("eased", eased, None),
        ("bake: true", asked_to_bake, Some(4.0)),
    ] {
        let asset = gltf(&s, "/v1/sample", &body).await;
        let track = asset.channel("translation");
        assert_eq!(track.interpolation, "LINEAR", "{what}");
        let answer = s.sample(&body).await;
        let values = answer["values"].as_array().unwrap();
        assert_eq!(
            track.times.len(),
            values.len(),
            "{what}: one key per sample"
        );
        // The values are the samples, rounded to f32.
        for (k, row) in values.iter().enumerate() {
            let want: Vec<f64> = floats(row).iter().map(|&x| x as f32 as f64).collect();
            assert_eq!(track.value(k), want, "{what}: key {k}");
        }
        let extras = &asset.json["animations"][0]["extras"]["inbetween"];
        assert_eq!(extras["exact"], false, "{what}");
        assert_eq!(extras["fps"].as_f64(), fps, "{what}");
        // Shown at each frame's clock time: k / fps on a frame grid.
        if let Some(fps) = fps {
            for (k, &t) in track.times.iter().enumerate() {
                assert_eq!(t, (k as f64 / fps) as f32 as f64, "{what}: time of key {k}");
            }
        }
    }
}

#[tokio::test]
async fn glb_holds_the_same_document_and_buffer() {
    let s = start().await;
    let body = json!({"method": "catmull_rom", "keyframes": keys(), "samples": {"count": 5},
        "gltf": {"node": "path", "animation": "fly"}});
    let text = gltf(&s, "/v1/sample", &body).await;
    let r = s
        .client
        .post(s.url("/v1/sample"))
        .header("accept", "model/gltf-binary")
        .json(&body)
        .send()
        .await
        .unwrap();
    assert_eq!(r.status(), 200);
    assert_eq!(r.headers()["content-type"], "model/gltf-binary");
    let glb = r.bytes().await.unwrap().to_vec();
    let word =
        |at: usize| u32::from_le_bytes([glb[at], glb[at + 1], glb[at + 2], glb[at + 3]]) as usize;
    // Header: magic "glTF", version 2, total length.
    assert_eq!(&glb[0..4], b"glTF");
    assert_eq!(word(4), 2);
    assert_eq!(word(8), glb.len());
    // JSON chunk (padded with spaces to 4 bytes), then the BIN chunk (zeros).
    let json_len = word(12);
    assert_eq!(word(16), 0x4E4F_534A);
    assert_eq!(json_len % 4, 0);
    let json: Value = serde_json::from_slice(&glb[20..20 + json_len]).unwrap();
    let bin_at = 20 + json_len;
    let bin_len = word(bin_at);
    assert_eq!(word(bin_at + 4), 0x004E_4942);
    assert_eq!(bin_len % 4, 0);
    assert_eq!(bin_at + 8 + bin_len, glb.len());
    let bin = &glb[bin_at + 8..];
    // The same document, but the buffer is the BIN chunk (no URI).
    let mut expected = text.json.clone();
    expected["buffers"][0]
        .as_object_mut()
        .unwrap()
        .remove("uri");
    assert_eq!(json, expected);
    assert_eq!(&bin[..text.bin.len()], &text.bin[..]);
    assert!(bin[text.bin.len()..].iter().all(|&b| b == 0));
    assert_eq!(json["nodes"][0]["name"], "path");
    assert_eq!(json["animations"][0]["name"], "fly");
}

fn axis_angle(axis: [f64; 3], angle: f64) -> Vec<f64> {
    let n = (axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]).sqrt();
    let s = (angle / 2.0).sin() / n;
    vec![axis[0] * s, axis[1] * s, axis[2] * s, (angle / 2.0).cos()]
}

/// q and -q are the same rotation: compare with the sign that matches.
fn same_rotation(got: &[f64], want: &[f64], what: &str) {
    let d: f64 = (0..4).map(|i| got[i] * want[i]).sum();
    let flipped: Vec<f64> = want.iter().map(|x| x * d.signum()).collect();
    assert_near(got, &flipped, 1.0, what);
}

#[tokio::test]
async fn a_camera_path_is_a_camera_node_with_its_fov_on_a_pointer() {
    let s = start().await;
    let keyframes = json!([
        {"t": 0, "position": [0, 2, 10], "orientation": axis_angle([0.0, 1.0, 0.0], 0.0), "fov": 50},
        {"t": 1, "position": [8, 3, 6], "orientation": axis_angle([0.0, 1.0, 0.0], 0.8), "fov": 40},
        {"t": 2.5, "position": [6, 1, -4], "orientation": axis_angle([1.0, 1.0, 0.0], 2.0), "fov": 60}
    ]);
    // Centripetal with linear timing: cubic pieces, which glTF holds as
    // they are (smooth timing's are of degree 9: baked, below).
    let body = json!({"keyframes": keyframes, "orientation": "slerp", "position_method": "catmull_rom",
        "params": {"alpha": 0.5, "timing": "keys"},
        "fov_interpolation": "linear", "fps": 24, "gltf": {"znear": 0.5, "zfar": 500, "aspect_ratio": 1.5}});
    let smooth = {
        let mut b = body.clone();
        if let Some(o) = b.as_object_mut() {
            o.remove("params");
        }
        gltf(&s, "/v1/camera-path", &b).await.channel("translation")
    };
    assert_eq!(smooth.interpolation, "LINEAR");
    assert_eq!(smooth.times.len(), 61, "2.5 s at 24 fps, both ends");
    let asset = gltf(&s, "/v1/camera-path", &body).await;
    let doc = &asset.json;
    assert_eq!(doc["nodes"][0]["camera"], 0);
    assert_eq!(doc["nodes"][0]["name"], "camera");
    let perspective = &doc["cameras"][0]["perspective"];
    assert_eq!(doc["cameras"][0]["type"], "perspective");
    assert!((perspective["yfov"].as_f64().unwrap() - 50f64.to_radians()).abs() < 1e-15);
    assert_eq!(perspective["znear"], 0.5);
    assert_eq!(perspective["zfar"], 500.0);
    assert_eq!(perspective["aspectRatio"], 1.5);
    assert_eq!(doc["extensionsUsed"], json!(["KHR_animation_pointer"]));

    let translation = asset.channel("translation");
    let rotation = asset.channel("rotation");
    let fov = asset.channel("/cameras/0/perspective/yfov");
    assert_eq!(translation.interpolation, "CUBICSPLINE");
    assert_eq!(rotation.interpolation, "LINEAR");
    assert_eq!(fov.interpolation, "LINEAR");
    for track in [&translation, &rotation, &fov] {
        assert_eq!(track.times, vec![0.0, 1.0, 2.5]);
    }
    // The rotation keys are the keys' quaternions; the fov keys in radians.
    for (k, key) in keyframes.as_array().unwrap().iter().enumerate() {
        same_rotation(
            &rotation.value(k),
            &floats(&key["orientation"]),
            "rotation key",
        );
        let degrees = key["fov"].as_f64().unwrap();
        assert_near(&fov.value(k), &[degrees.to_radians()], 1.0, "fov key");
    }
    assert_eq!(doc["animations"][0]["extras"]["inbetween"]["exact"], true);

    // Played back at every frame, it is the camera path.
    let r = s.post("/v1/camera-path", &body).await;
    assert_eq!(r.status, 200, "{}", r.text);
    let frames = r.json()["frames"].as_array().unwrap().clone();
    assert_eq!(frames.len(), 61);
    for f in &frames {
        let t = f["t"].as_f64().unwrap();
        assert_near(
            &translation.at(t),
            &floats(&f["position"]),
            10.0 * 4.0,
            &format!("position at {t}"),
        );
        same_rotation(
            &rotation.at(t),
            &floats(&f["orientation"]),
            &format!("orientation at {t}"),
        );
        let fov_at = f["fov"].as_f64().unwrap().to_radians();
        assert_near(&fov.at(t), &[fov_at], 1.0, &format!("fov at {t}"));
    }
}

#[tokio::test]
async fn squad_orientations_are_baked_in_one_hemisphere() {
    let s = start().await;
    // Quaternion keys given with alternating signs: the same rotations.
    let keyframes: Vec<Value> = (0..5)
        .map(|i| {
            let q: Vec<f64> = axis_angle([0.0, 1.0, 0.3], 0.9 * i as f64)
                .into_iter()
                .map(|x| if i % 2 == 1 { -x } else { x })
                .collect();
            json!({"t": i, "position": [i, 0, 0], "orientation": q})
        })
        .collect();
    let body = json!({"keyframes": keyframes, "orientation": "squad", "position_method": "linear", "fps": 10});
    let asset = gltf(&s, "/v1/camera-path", &body).await;
    let rotation = asset.channel("rotation");
    let r = s.post("/v1/camera-path", &body).await;
    let frames = r.json()["frames"].as_array().unwrap().clone();
    assert_eq!(rotation.times.len(), frames.len());
    for (k, f) in frames.iter().enumerate() {
        same_rotation(
            &rotation.value(k),
            &floats(&f["orientation"]),
            "a baked frame",
        );
        assert_eq!(rotation.times[k], f["t"].as_f64().unwrap() as f32 as f64);
        if k > 0 {
            let (a, b) = (rotation.value(k - 1), rotation.value(k));
            let dot: f64 = (0..4).map(|i| a[i] * b[i]).sum();
            assert!(
                dot > 0.0,
                "frames {k}-1 and {k} are in opposite hemispheres"
            );
        }
    }
    let extras = &asset.json["animations"][0]["extras"]["inbetween"];
    assert_eq!(extras["exact"], false);
    assert_eq!(extras["channels"]["rotation"]["interpolation"], "LINEAR");
    assert_eq!(extras["channels"]["translation"]["interpolation"], "LINEAR");
    assert_eq!(extras["fps"], 10.0);
    // No fov keys: no fov channel, the camera's default fov.
    assert!(asset.json.get("extensionsUsed").is_none());
    assert_eq!(
        asset.json["animations"][0]["channels"]
            .as_array()
            .unwrap()
            .len(),
        2
    );
}

#[tokio::test]
async fn what_gltf_cannot_hold_is_refused_clearly() {
    let s = start().await;
    // Not 3-D: 406, for either glTF type.
    for accept in ["model/gltf+json", "model/gltf-binary"] {
        let flat = json!({"method": "linear", "keyframes": [{"t": 0, "value": [0, 0]}, {"t": 1, "value": [1, 1]}]});
        let r = ask(&s, "/v1/sample", accept, &flat).await;
        let p = r.assert_problem(406, None);
        assert!(
            p["detail"].as_str().unwrap().contains("dimension 2"),
            "{}",
            r.text
        );
    }
    let camera = |gltf: Value| {
        json!({"keyframes": [
            {"t": 0, "position": [0, 0, 0], "look_at": [0, 0, -1]},
            {"t": 1, "position": [1, 0, 0], "look_at": [1, 0, -1]}
        ], "gltf": gltf})
    };
    let r = ask(
        &s,
        "/v1/camera-path",
        "model/gltf+json",
        &camera(json!({"zfar": 0.05})),
    )
    .await;
    r.assert_problem(422, Some("/gltf/zfar"));
    let r = ask(
        &s,
        "/v1/camera-path",
        "model/gltf+json",
        &camera(json!({"znear": 0})),
    )
    .await;
    r.assert_problem(422, Some("/gltf/znear"));
    let r = ask(
        &s,
        "/v1/camera-path",
        "model/gltf+json",
        &camera(json!({"aspect_ratio": -1.5})),
    )
    .await;
    r.assert_problem(422, Some("/gltf/aspect_ratio"));
    let r = ask(
        &s,
        "/v1/camera-path",
        "model/gltf+json",
        &camera(json!({"node": "n".repeat(257)})),
    )
    .await;
    r.assert_problem(422, Some("/gltf/node"));
    let r = ask(
        &s,
        "/v1/camera-path",
        "model/gltf+json",
        &camera(json!({"loop": true})),
    )
    .await;
    r.assert_problem(400, Some("/gltf/loop"));
    // Out-of-range options are refused whatever the answer's representation.
    let r = s
        .post("/v1/camera-path", &camera(json!({"znear": 0})))
        .await;
    r.assert_problem(422, Some("/gltf/znear"));
    let flat = json!({"method": "linear", "keyframes": [{"t": 0, "value": 0}, {"t": 1, "value": 1}],
        "gltf": {"zfar": 1e-9}});
    s.post("/v1/sample", &flat)
        .await
        .assert_problem(422, Some("/gltf/zfar"));
    // glTF animations start at 0.
    let early = json!({"method": "linear", "keyframes": [{"t": -1, "value": [0, 0, 0]}, {"t": 1, "value": [1, 1, 1]}]});
    let r = ask(&s, "/v1/sample", "model/gltf+json", &early).await;
    let p = r.assert_problem(422, Some("/keyframes/0/t"));
    assert!(
        p["detail"].as_str().unwrap().contains("start at time 0"),
        "{}",
        r.text
    );
    // Beyond f32: refused, never written as infinity.
    let huge = json!({"method": "linear", "keyframes": [{"t": 0, "value": [0, 0, 0]}, {"t": 1, "value": [1e300, 1, 1]}]});
    let r = ask(&s, "/v1/sample", "model/gltf+json", &huge).await;
    let p = r.assert_problem(422, Some("/keyframes"));
    assert!(p["detail"].as_str().unwrap().contains("f32"), "{}", r.text);
}

/// `/v1/animation` as glTF: a node per object (a camera node for a camera
/// track), each position, quaternion and scale track a channel, exact where
/// the track allows and baked at the clock otherwise, the camera's fov on
/// its `yfov`; played here by the spec's formulas at the clock's times, each
/// is the JSON answer's track. Other tracks ride in the extras, sampled.
#[tokio::test]
async fn an_animation_is_a_node_per_object() {
    let s = start().await;
    let camera = json!({"orientation": "slerp", "position_method": "catmull_rom",
        "params": {"alpha": 0.5, "timing": "keys"}, "fov_interpolation": "linear", "keyframes": [
        {"t": 0, "position": [0, 2, 10], "orientation": axis_angle([0.0, 1.0, 0.0], 0.0), "fov": 50},
        {"t": 1.5, "position": [8, 3, 6], "orientation": axis_angle([0.0, 1.0, 0.0], 0.8), "fov": 40},
        {"t": 3, "position": [6, 1, -4], "orientation": axis_angle([1.0, 1.0, 0.0], 2.0), "fov": 60}]});
    let body = json!({"name": "scene", "samples": {"fps": 10}, "tracks": [
        {"name": "ship.position", "method": "cubic_spline", "keyframes": keys()},
        {"name": "ship.quaternion", "rotation": "slerp", "keyframes": [
            {"t": 0.5, "rotation": axis_angle([0.0, 0.0, 1.0], 0.3)},
            {"t": 2, "euler": {"angles": [0.4, 1.0, 0.2], "order": "ZXY"}},
            {"t": 3.5, "rotation": axis_angle([1.0, 0.0, 0.0], -1.0)}]},
        {"name": "ship.scale", "method": "linear", "keyframes": [{"t": 0, "value": [1, 1, 1]}, {"t": 4, "value": [2, 3, 1]}]},
        {"name": "ship.weight", "method": "linear", "keyframes": [{"t": 0, "value": 0}, {"t": 4, "value": 8}]},
        {"name": "drone.quaternion", "rotation": "squad", "keyframes": [
            {"t": 0, "rotation": [0, 0, 0, 1]}, {"t": 1, "euler": {"angles": [0, 2.5, 0]}},
            {"t": 2, "euler": {"angles": [1, 0, 2]}}, {"t": 4, "rotation": [0, 0, 1, 0]}]},
        {"name": "cam", "camera": camera}]});
    let answer = {
        let r = s.post("/v1/animation", &body).await;
        assert_eq!(r.status, 200, "{}", r.text);
        r.json()
    };
    let asset = gltf(&s, "/v1/animation", &body).await;
    let doc = &asset.json;
    let names: Vec<&str> = doc["nodes"]
        .as_array()
        .unwrap()
        .iter()
        .map(|n| n["name"].as_str().unwrap())
        .collect();
    assert_eq!(names, ["ship", "drone", "cam"]);
    assert_eq!(doc["scenes"][0]["nodes"], json!([0, 1, 2]));
    assert_eq!(doc["nodes"][2]["camera"], 0);
    assert_eq!(doc["animations"][0]["name"], "scene");
    let extras = &doc["animations"][0]["extras"]["inbetween"];
    let interpolations: Vec<(String, String)> = extras["channels"]
        .as_object()
        .unwrap()
        .iter()
        .map(|(k, v)| (k.clone(), v["interpolation"].as_str().unwrap().into()))
        .collect();
    let want = [
        ("cam.fov", "LINEAR"),
        ("cam.position", "CUBICSPLINE"),
        ("cam.quaternion", "LINEAR"),
        ("drone.quaternion", "LINEAR"),
        ("ship.position", "CUBICSPLINE"),
        ("ship.quaternion", "LINEAR"),
        ("ship.scale", "LINEAR"),
    ];
    let want: Vec<(String, String)> = want
        .iter()
        .map(|(a, b)| (a.to_string(), b.to_string()))
        .collect();
    assert_eq!(interpolations, want);
    assert_eq!(extras["channels"]["drone.quaternion"]["exact"], false);
    for exact in [
        "ship.position",
        "ship.quaternion",
        "ship.scale",
        "cam.position",
        "cam.quaternion",
        "cam.fov",
    ] {
        assert_eq!(extras["channels"][exact]["exact"], true, "{exact}");
    }
    assert_eq!(extras["channels"]["ship.quaternion"]["keys"], 3);
    let track = |name: &str| -> Value {
        answer["tracks"]
            .as_array()
            .unwrap()
            .iter()
            .find(|t| t["name"] == name)
            .unwrap()
            .clone()
    };
    // The extras hold the other track, as the JSON has it.
    assert_eq!(extras["properties"][0]["name"], "ship.weight");
    assert_eq!(
        extras["properties"][0]["values"],
        track("ship.weight")["values"]
    );
    let times = floats(&answer["tracks"][0]["times"]);
    let channels = [
        ("ship.position", 0, "translation"),
        ("ship.quaternion", 0, "rotation"),
        ("ship.scale", 0, "scale"),
        ("drone.quaternion", 1, "rotation"),
        ("cam.position", 2, "translation"),
        ("cam.quaternion", 2, "rotation"),
        ("cam.fov", 2, "/cameras/0/perspective/yfov"),
    ];
    for (name, node, path) in channels {
        let mut channel = asset.channel_of(Some(node), path);
        channel.rotation = path == "rotation";
        let values = floats(&track(name)["values"]);
        let d = values.len() / times.len();
        for (k, &t) in times.iter().enumerate() {
            let want = &values[d * k..d * (k + 1)];
            let what = format!("{name} at {t}");
            if d == 4 {
                same_rotation(&channel.at(t), want, &what);
            } else if d == 1 {
                assert_near(&channel.at(t), &[want[0].to_radians()], 1.0, &what);
            } else {
                assert_near(&channel.at(t), want, 10.0 * 4.0, &what);
            }
        }
    }
    // Keys past the clock's span, or a curve extended past its keys, are
    // baked at the clock: the glTF clip holds what the JSON one does.
    let slerp = json!({"name": "a.quaternion", "rotation": "slerp", "keyframes": [
        {"t": 0, "rotation": [0, 0, 0, 1]}, {"t": 10, "rotation": [0, 1, 0, 0]}]});
    let extended = json!({"name": "b.position", "method": "linear", "extrapolate": "extend", "keyframes": [
        {"t": 0, "value": [0, 0, 0]}, {"t": 1, "value": [1, 2, 3]}]});
    let clock = json!({"t": [0, 1, 2]});
    let asset = gltf(
        &s,
        "/v1/animation",
        &json!({"samples": clock, "tracks": [slerp, extended]}),
    )
    .await;
    let channels = &asset.json["animations"][0]["extras"]["inbetween"]["channels"];
    for name in ["a.quaternion", "b.position"] {
        assert_eq!(channels[name]["exact"], false, "{name}: {channels}");
        assert_eq!(channels[name]["keys"], 3, "{name}: {channels}");
    }
    let translation = asset.channel_of(Some(1), "translation");
    assert_near(
        &translation.at(2.0),
        &[2.0, 4.0, 6.0],
        6.0,
        "extended to t = 2",
    );

    // What glTF cannot hold is refused, naming the field.
    let cases = [
        (
            json!({"tracks": [{"name": "a.position", "method": "linear", "keyframes": [{"t": 0, "value": [0, 0]}, {"t": 1, "value": [1, 1]}]}]}),
            "/tracks/0/name",
        ),
        (
            json!({"tracks": [{"name": "a.weight", "method": "linear", "keyframes": [{"t": 0, "value": 0}, {"t": 1, "value": 1}]}]}),
            "/tracks",
        ),
        (
            json!({"samples": {"t": [-1, 0, 1]}, "tracks": [{"name": "a.scale", "method": "linear", "keyframes": [{"t": 0, "value": [0, 0, 0]}, {"t": 1, "value": [1, 1, 1]}]}], "gltf": {"bake": true}}),
            "/samples",
        ),
        (
            json!({"gltf": {"node": "x"}, "tracks": [{"name": "a.weight", "method": "linear", "keyframes": [{"t": 0, "value": 0}, {"t": 1, "value": 1}]}]}),
            "/gltf/node",
        ),
    ];
    for (body, pointer) in cases {
        ask(&s, "/v1/animation", "model/gltf-binary", &body)
            .await
            .assert_problem(422, Some(pointer));
    }
}
