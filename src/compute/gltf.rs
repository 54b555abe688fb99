//! glTF 2.0 documents of one animated node, written for `/v1/sample`
//! (`sample::gltf`) and `/v1/camera-path` (`camera::gltf`).
//!
//! A sampler is exact where the curve allows it (see
//! [`crate::curve::keyed`]): `CUBICSPLINE` at the curve's own keys with
//! `dP/dt` tangents (glTF 2.0 spec, Appendix C: the tangents are scaled by
//! the key interval, as ours are defined per unit t), `LINEAR` and `STEP`,
//! and slerp orientations as `LINEAR` rotation keys (glTF's LINEAR rotation
//! is slerp). Everything else is baked: `LINEAR` keys at every sample, shown
//! at its clock time. The animation's `extras.inbetween` says which.
//!
//! Data is f32 (glTF's FLOAT); a number outside f32's range is a 422.
//! `.gltf` embeds the buffer as a base64 `data:` URI; `.glb` carries it as
//! its BIN chunk.

use glam::DQuat;
use serde_json::{Value, json};

use crate::curve::keyed::{KeyedTrack, TrackInterpolation};
use crate::error::Error;

/// A glTF document and its one binary buffer (the buffer's URI, or the GLB
/// chunk, is added when it is written).
#[derive(Debug, Clone)]
pub struct GltfAsset {
    pub json: Value,
    pub bin: Vec<u8>,
}

const FLOAT: u32 = 5126;

/// The buffer and the accessors as they are written.
#[derive(Default)]
struct Builder {
    bin: Vec<u8>,
    views: Vec<Value>,
    accessors: Vec<Value>,
}

impl Builder {
    /// Appends `data` (f32, `components` per element) and returns its
    /// accessor's index; `bounds` adds min/max (animation inputs need them).
    fn accessor(&mut self, data: &[f32], components: usize, bounds: bool) -> usize {
        let offset = self.bin.len();
        for x in data {
            self.bin.extend_from_slice(&x.to_le_bytes());
        }
        self.views
            .push(json!({"buffer": 0, "byteOffset": offset, "byteLength": 4 * data.len()}));
        let kind = match components {
            1 => "SCALAR",
            3 => "VEC3",
            _ => "VEC4",
        };
        let mut accessor = json!({
            "bufferView": self.views.len() - 1,
            "componentType": FLOAT,
            "count": data.len() / components,
            "type": kind,
        });
        if bounds {
            let (min, max) = data
                .iter()
                .fold((f32::INFINITY, f32::NEG_INFINITY), |(lo, hi), &x| {
                    (lo.min(x), hi.max(x))
                });
            accessor["min"] = json!([min]);
            accessor["max"] = json!([max]);
        }
        self.accessors.push(accessor);
        self.accessors.len() - 1
    }
}

/// One animation channel, before it is written.
pub(crate) struct Channel {
    /// `translation`, `rotation`, or a `KHR_animation_pointer` pointer.
    pub(crate) target: Target,
    pub(crate) interpolation: TrackInterpolation,
    pub(crate) times: Vec<f32>,
    /// Per key: the value, or (CUBICSPLINE) in-tangent, value, out-tangent.
    pub(crate) output: Vec<f32>,
    pub(crate) components: usize,
    pub(crate) exact: bool,
}

pub(crate) enum Target {
    Node(&'static str),
    Pointer(String),
}

impl Target {
    fn name(&self) -> &str {
        match self {
            Target::Node(path) => path,
            Target::Pointer(pointer) => pointer,
        }
    }
}

/// `x` as f32, refused when it does not fit (glTF stores FLOAT).
pub(crate) fn f32_of(x: f64, what: &str) -> Result<f32, Error> {
    let y = x as f32;
    if y.is_finite() {
        Ok(y)
    } else {
        Err(Error::unprocessable(
            "/keyframes",
            format!("{what} {x:e} is outside f32's range, which glTF stores; scale the scene down"),
        ))
    }
}

/// Where the times of a glTF answer come from, for its errors: the list,
/// and the field of its first time.
#[derive(Clone, Copy)]
pub(crate) struct TimesAt {
    pub list: &'static str,
    pub first: &'static str,
}

/// Times a curve's or a camera's keys set: the first key's `t` starts them.
pub(crate) const KEY_TIMES: TimesAt = TimesAt {
    list: "/keyframes",
    first: "/keyframes/0/t",
};

/// Key times as f32, strictly increasing as glTF requires.
pub(crate) fn times_of(times: &[f64], at: TimesAt) -> Result<Vec<f32>, Error> {
    let mut out = Vec::with_capacity(times.len());
    for (i, &t) in times.iter().enumerate() {
        let t32 = f32_of(t, "the time")?;
        if t32 < 0.0 {
            return Err(Error::unprocessable(
                at.first,
                format!(
                    "glTF animations start at time 0: time {i} is {t:?}; shift the keys to start at 0 or later"
                ),
            ));
        }
        if let Some(&prev) = out.last().filter(|&&p: &&f32| t32 <= p) {
            return Err(Error::unprocessable(
                at.list,
                format!(
                    "glTF needs strictly increasing times in f32: time {i} ({t:?}) is not after the one before ({prev:?} in f32)"
                ),
            ));
        }
        out.push(t32);
    }
    Ok(out)
}

/// The exact channel of `track` (its first `components` dimensions, scaled
/// by `scale`).
pub(crate) fn keyed_channel(
    target: Target,
    track: &KeyedTrack,
    components: usize,
    scale: f64,
) -> Result<Channel, Error> {
    let times = times_of(&track.times, KEY_TIMES)?;
    let mut output = Vec::new();
    let mut push = |p: &crate::curve::Point, what: &str| -> Result<(), Error> {
        for &x in &p[..components] {
            output.push(f32_of(scale * x, what)?);
        }
        Ok(())
    };
    for k in 0..track.times.len() {
        if track.interpolation == TrackInterpolation::CubicSpline {
            push(&track.in_tangents[k], "a tangent")?;
            push(&track.values[k], "a value")?;
            push(&track.out_tangents[k], "a tangent")?;
        } else {
            push(&track.values[k], "a value")?;
        }
    }
    Ok(Channel {
        target,
        interpolation: track.interpolation,
        times,
        output,
        components,
        exact: true,
    })
}

fn interpolation_name(i: TrackInterpolation) -> &'static str {
    match i {
        TrackInterpolation::Step => "STEP",
        TrackInterpolation::Linear => "LINEAR",
        TrackInterpolation::CubicSpline => "CUBICSPLINE",
    }
}

/// Writes the document of one node around `channels`, each reported under
/// its target's name.
pub(crate) fn document(
    channels: Vec<Channel>,
    node: Value,
    camera: Option<Value>,
    animation: &str,
    fps: Option<f64>,
) -> GltfAsset {
    let channels = channels
        .into_iter()
        .map(|c| (0, c.target.name().to_string(), c))
        .collect();
    scene_document(Scene {
        nodes: vec![node],
        cameras: camera.into_iter().collect(),
        channels,
        animation: animation.to_string(),
        fps,
        extras: serde_json::Map::new(),
    })
}

/// A document of several nodes (each a root of the scene) and one
/// animation.
pub(crate) struct Scene {
    pub nodes: Vec<Value>,
    pub cameras: Vec<Value>,
    /// Each channel with the index of its node and the name the
    /// animation's `extras.inbetween.channels` reports it under.
    pub channels: Vec<(usize, String, Channel)>,
    pub animation: String,
    /// The frame rate baked channels were sampled at, when they were.
    pub fps: Option<f64>,
    /// More of `extras.inbetween`.
    pub extras: serde_json::Map<String, Value>,
}

/// Writes `scene`'s document.
pub(crate) fn scene_document(scene: Scene) -> GltfAsset {
    let mut b = Builder::default();
    let mut samplers = Vec::new();
    let mut out_channels = Vec::new();
    let mut report = serde_json::Map::new();
    let mut uses_pointer = false;
    for (node, reported, c) in &scene.channels {
        let input = b.accessor(&c.times, 1, true);
        let output = b.accessor(&c.output, c.components, false);
        samplers.push(json!({"input": input, "output": output, "interpolation": interpolation_name(c.interpolation)}));
        let target = match &c.target {
            Target::Node(path) => json!({"node": node, "path": path}),
            Target::Pointer(pointer) => {
                uses_pointer = true;
                json!({"path": "pointer", "extensions": {"KHR_animation_pointer": {"pointer": pointer}}})
            }
        };
        out_channels.push(json!({"sampler": samplers.len() - 1, "target": target}));
        report.insert(
            reported.clone(),
            json!({"interpolation": interpolation_name(c.interpolation), "exact": c.exact, "keys": c.times.len()}),
        );
    }
    let exact = scene.channels.iter().all(|(_, _, c)| c.exact);
    let mut extras = json!({"exact": exact, "channels": report});
    if let Some(fps) = scene.fps.filter(|_| !exact) {
        extras["fps"] = json!(fps);
    }
    if let Value::Object(map) = &mut extras {
        map.extend(scene.extras);
    }
    let roots: Vec<usize> = (0..scene.nodes.len()).collect();
    let mut doc = json!({
        "asset": {"version": "2.0", "generator": concat!("inbetween ", env!("CARGO_PKG_VERSION"))},
        "scene": 0,
        "scenes": [{"nodes": roots}],
        "nodes": scene.nodes,
        "animations": [{"name": scene.animation, "channels": out_channels, "samplers": samplers, "extras": {"inbetween": extras}}],
        "accessors": b.accessors,
        "bufferViews": b.views,
        "buffers": [{"byteLength": b.bin.len()}],
    });
    if !scene.cameras.is_empty() {
        doc["cameras"] = json!(scene.cameras);
    }
    if uses_pointer {
        doc["extensionsUsed"] = json!(["KHR_animation_pointer"]);
    }
    GltfAsset {
        json: doc,
        bin: b.bin,
    }
}

/// A name from the request (checked by [`GltfOptions::check`]) or the default.
pub(crate) fn name(given: Option<&String>, default: &str) -> String {
    given.cloned().unwrap_or_else(|| default.to_string())
}

pub(crate) fn quat(q: DQuat) -> [f32; 4] {
    let q = q.normalize();
    [q.x as f32, q.y as f32, q.z as f32, q.w as f32]
}

/// The standard base64 alphabet (RFC 4648, with padding).
fn base64(bytes: &[u8]) -> String {
    const ALPHABET: &[u8; 64] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    let mut out = String::with_capacity(bytes.len().div_ceil(3) * 4);
    for chunk in bytes.chunks(3) {
        let n = (u32::from(chunk[0]) << 16)
            | (u32::from(*chunk.get(1).unwrap_or(&0)) << 8)
            | u32::from(*chunk.get(2).unwrap_or(&0));
        for i in 0..4 {
            if i <= chunk.len() {
                out.push(ALPHABET[(n >> (18 - 6 * i) & 63) as usize] as char);
            } else {
                out.push('=');
            }
        }
    }
    out
}

impl GltfAsset {
    /// A self-contained `.gltf`: the buffer as a base64 `data:` URI.
    pub fn to_gltf(&self) -> Vec<u8> {
        let mut doc = self.json.clone();
        doc["buffers"][0]["uri"] = json!(format!(
            "data:application/octet-stream;base64,{}",
            base64(&self.bin)
        ));
        // Every number in the document is finite (checked as it was made).
        serde_json::to_vec(&doc).unwrap_or_default()
    }

    /// A `.glb`: header, JSON chunk (space-padded), BIN chunk (zero-padded).
    pub fn to_glb(&self) -> Vec<u8> {
        let mut json = serde_json::to_vec(&self.json).unwrap_or_default();
        while !json.len().is_multiple_of(4) {
            json.push(b' ');
        }
        let mut bin = self.bin.clone();
        while !bin.len().is_multiple_of(4) {
            bin.push(0);
        }
        let total = 12 + 8 + json.len() + if bin.is_empty() { 0 } else { 8 + bin.len() };
        let mut out = Vec::with_capacity(total);
        out.extend_from_slice(b"glTF");
        out.extend_from_slice(&2u32.to_le_bytes());
        out.extend_from_slice(&(total as u32).to_le_bytes());
        out.extend_from_slice(&(json.len() as u32).to_le_bytes());
        out.extend_from_slice(b"JSON");
        out.extend_from_slice(&json);
        if !bin.is_empty() {
            out.extend_from_slice(&(bin.len() as u32).to_le_bytes());
            out.extend_from_slice(b"BIN\0");
            out.extend_from_slice(&bin);
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn base64_of_rfc_4648_vectors() {
        for (plain, coded) in [
            ("", ""),
            ("f", "Zg=="),
            ("fo", "Zm8="),
            ("foo", "Zm9v"),
            ("foob", "Zm9vYg=="),
            ("fooba", "Zm9vYmE="),
            ("foobar", "Zm9vYmFy"),
        ] {
            assert_eq!(base64(plain.as_bytes()), coded);
        }
    }
}
