//! `/v1/animation`'s glTF answer: one node per object name, one animation.
//! `position`, `quaternion` (a rotation track) and `scale` tracks are the
//! node's `translation`, `rotation` and `scale` channels, exact where the
//! track allows (a curve of cubic pieces in time as `CUBICSPLINE` at its
//! own keys, lines as `LINEAR`, steps as `STEP`, slerp keys as `LINEAR`
//! rotation keys), baked at the clock's times otherwise; a camera track is
//! a node with a perspective camera, its fov on that camera's `yfov`
//! (`KHR_animation_pointer`), as `/v1/camera-path`'s glTF has it. Every
//! other track is kept, named and sampled on the clock, in the animation's
//! `extras.inbetween.properties`.

use std::collections::HashMap;

use serde_json::{Map, Value, json};

use super::{Clip, ClipPlan, ClipTrack, Planned, Rotation};
use crate::api::clip::TrackType;
use crate::compute::camera::gltf::{camera, fov, rotation, translation};
use crate::compute::camera::{CameraCursors, CameraPlan, DEFAULT_FOV};
use crate::compute::gltf::{
    Channel, GltfAsset, KEY_TIMES, Scene, Target, TimesAt, f32_of, keyed_channel, quat,
    scene_document, times_of,
};
use crate::compute::sample::SamplePlan;
use crate::curve::keyed::{TrackInterpolation, keyed};
use crate::curve::rotation::RotationMethod;
use crate::curve::sampling::Extrapolate;
use crate::error::Error;

/// The clock's times, where a baked channel's errors point.
const CLOCK_TIMES: TimesAt = TimesAt {
    list: "/samples",
    first: "/samples",
};

/// The nodes, one per object name, in the order the tracks name them.
#[derive(Default)]
struct Nodes {
    nodes: Vec<Value>,
    index: HashMap<String, usize>,
}

impl Nodes {
    /// The index of `object`'s node (made when first named).
    fn of(&mut self, object: &str) -> usize {
        if let Some(&i) = self.index.get(object) {
            return i;
        }
        self.nodes.push(json!({ "name": object }));
        self.index.insert(object.to_string(), self.nodes.len() - 1);
        self.nodes.len() - 1
    }
}

/// What a track of `name` animates in glTF: a node's path, or nothing (an
/// extra property).
fn node_path(property: &str, kind: TrackType) -> Option<&'static str> {
    match (property, kind) {
        ("position", TrackType::Vector) => Some("translation"),
        ("scale", TrackType::Vector) => Some("scale"),
        ("quaternion", TrackType::Quaternion) => Some("rotation"),
        _ => None,
    }
}

/// The clip as a glTF asset.
pub fn clip_asset(plan: &ClipPlan, clip: &Clip) -> Result<GltfAsset, Error> {
    let clock = times_of(&clip.times, CLOCK_TIMES)?;
    let mut nodes = Nodes::default();
    let mut cameras = Vec::new();
    let mut channels = Vec::new();
    let mut properties = Vec::new();
    let mut out = clip.tracks.iter();
    for (i, planned) in plan.tracks.iter().enumerate() {
        let at = |e: Error| e.map_pointer(|p| super::in_track(i, p));
        match planned {
            Planned::Camera {
                name,
                plan: camera_plan,
            } => {
                // Its three answer tracks are the camera's.
                out.nth(2);
                let node = nodes.of(name);
                let (camera_channels, first) = camera_node(
                    camera_plan,
                    &clock,
                    plan.gltf.bake,
                    cameras.len(),
                    name,
                    plan,
                )
                .map_err(|e| e.map_pointer(|p| super::in_track(i, format!("/camera{p}"))))?;
                cameras.push(camera(&plan.gltf, first.fov));
                let n = &mut nodes.nodes[node];
                n["camera"] = json!(cameras.len() - 1);
                n["translation"] = json!(first.position);
                n["rotation"] = json!(first.orientation);
                channels.extend(camera_channels.into_iter().map(|(r, c)| (node, r, c)));
            }
            Planned::Curve {
                name,
                plan: curve_plan,
            } => {
                let track = next(&mut out)?;
                let (object, property) = split(name);
                let node = nodes.of(object);
                match node_path(property, track.kind) {
                    Some(path) => {
                        let channel =
                            curve_channel(curve_plan, track, path, &clock, plan).map_err(at)?;
                        rest_pose(&mut nodes.nodes[node], path, track);
                        channels.push((node, name.clone(), channel));
                    }
                    None => properties.push(property_of(track, clip)),
                }
            }
            Planned::Rotation { name, track: keys } => {
                let track = next(&mut out)?;
                let (object, property) = split(name);
                let node = nodes.of(object);
                match node_path(property, track.kind) {
                    Some(path) => {
                        let channel = rotation_channel(keys, track, &clock, plan).map_err(at)?;
                        rest_pose(&mut nodes.nodes[node], path, track);
                        channels.push((node, name.clone(), channel));
                    }
                    None => properties.push(property_of(track, clip)),
                }
            }
        }
    }
    if channels.is_empty() {
        return Err(Error::unprocessable(
            "/tracks",
            "a glTF animation needs a channel: give a position, quaternion or scale track, or a camera (other properties ride along in its extras); or ask for JSON",
        ));
    }
    let mut extras = Map::new();
    extras.insert("properties".into(), Value::Array(properties));
    let animation = plan
        .gltf
        .animation
        .clone()
        .unwrap_or_else(|| clip.name.clone());
    Ok(scene_document(Scene {
        nodes: nodes.nodes,
        cameras,
        channels,
        animation,
        fps: None,
        extras,
    }))
}

/// The next answer track (there is one per planned curve or rotation).
fn next<'a>(out: &mut impl Iterator<Item = &'a ClipTrack>) -> Result<&'a ClipTrack, Error> {
    out.next().ok_or_else(|| Error::Internal {
        detail: "the clip has fewer tracks than its plan".into(),
    })
}

/// `object.property` split at its first `.` (checked when read).
fn split(name: &str) -> (&str, &str) {
    name.split_once('.').unwrap_or((name, ""))
}

/// The node's rest pose at `path`: the track's first sample.
fn rest_pose(node: &mut Value, path: &str, track: &ClipTrack) {
    let first = &track.values[..track.dimension.min(track.values.len())];
    node[path] = json!(first);
}

/// A track that is no channel, named and sampled, for the extras.
fn property_of(track: &ClipTrack, clip: &Clip) -> Value {
    json!({
        "name": track.name,
        "type": track.kind.name(),
        "dimension": track.dimension,
        "times": clip.times,
        "values": track.values,
    })
}

/// Whether keys at `times` play within the clock's span: a channel whose
/// keys run past it would play motion the JSON answer does not hold (and
/// last longer than its clip), so it is baked at the clock instead.
fn within_clock(times: &[f64], clock: &[f64]) -> bool {
    match (clock.first(), clock.last()) {
        (Some(&first), Some(&last)) => times.iter().all(|t| (first..=last).contains(t)),
        _ => false,
    }
}

/// Whether the clock only reads the curve where glTF's held ends show it:
/// under clamp, or with every time inside the domain.
fn held_ends_suffice(curve_plan: &SamplePlan, clock: &[f64]) -> bool {
    let [a, b] = curve_plan.domain();
    curve_plan.extrapolate() == Extrapolate::Clamp || clock.iter().all(|t| (a..=b).contains(t))
}

/// A 3-D curve track's channel: exact at the curve's keys where it can be,
/// else its samples at the clock.
fn curve_channel(
    curve_plan: &SamplePlan,
    track: &ClipTrack,
    path: &'static str,
    clock: &[f32],
    plan: &ClipPlan,
) -> Result<Channel, Error> {
    if track.dimension != 3 {
        return Err(Error::unprocessable(
            "/name",
            format!(
                "glTF's {path} is 3 numbers; this track has {}: ask for JSON, or give it 3-D keys",
                track.dimension
            ),
        ));
    }
    let exact =
        (!plan.gltf.bake && curve_plan.in_time() && held_ends_suffice(curve_plan, &plan.times))
            .then(|| keyed(curve_plan.curve.as_ref()))
            .flatten()
            .filter(|keys| within_clock(&keys.times, &plan.times))
            .and_then(|keys| keyed_channel(Target::Node(path), &keys, 3, 1.0).ok());
    if let Some(channel) = exact {
        return Ok(channel);
    }
    Ok(Channel {
        target: Target::Node(path),
        interpolation: TrackInterpolation::Linear,
        times: clock.to_vec(),
        output: track
            .values
            .iter()
            .map(|&x| f32_of(x, "a value"))
            .collect::<Result<_, _>>()?,
        components: 3,
        exact: false,
    })
}

/// A rotation track's channel: slerp keys as LINEAR rotation keys (glTF's
/// LINEAR rotation is slerp), else the samples at the clock (already each
/// on the side of the one before).
fn rotation_channel(
    rotation: &Rotation,
    track: &ClipTrack,
    clock: &[f32],
    plan: &ClipPlan,
) -> Result<Channel, Error> {
    let keys = &rotation.keys;
    let (times, quats) = keys.keys();
    // A looping track past its keys is not glTF's held ends.
    let held = rotation.extrapolate == Extrapolate::Clamp || within_clock(&plan.times, times);
    let slerp = keys.method() == RotationMethod::Slerp && !plan.gltf.bake && held;
    let exact = (slerp && within_clock(times, &plan.times))
        .then(|| times_of(times, KEY_TIMES).ok())
        .flatten();
    if let Some(times) = exact {
        return Ok(Channel {
            target: Target::Node("rotation"),
            interpolation: TrackInterpolation::Linear,
            times,
            output: quats.iter().flat_map(|q| quat(*q)).collect(),
            components: 4,
            exact: true,
        });
    }
    Ok(Channel {
        target: Target::Node("rotation"),
        interpolation: TrackInterpolation::Linear,
        times: clock.to_vec(),
        output: track
            .values
            .chunks(4)
            .flat_map(|q| quat(glam::DQuat::from_slice(q)))
            .collect(),
        components: 4,
        exact: false,
    })
}

/// A camera track's channels (reported as `NAME.position`,
/// `NAME.quaternion`, `NAME.fov`) on camera `index`, and its first frame.
fn camera_node(
    camera_plan: &CameraPlan,
    clock: &[f32],
    bake: bool,
    index: usize,
    name: &str,
    plan: &ClipPlan,
) -> Result<(Vec<(String, Channel)>, crate::api::CameraFrame), Error> {
    let frames = camera_plan.chunk(
        0..camera_plan.len(),
        &mut CameraCursors::default(),
        plan.deadline.at,
    )?;
    // Keys past the clock's span are baked, as a curve's are.
    let bake = bake || !within_clock(&camera_plan.position().domain(), &plan.times);
    let in_time = !bake && camera_plan.position().in_time();
    let mut channels = vec![
        (
            format!("{name}.position"),
            translation(camera_plan, &frames, clock, bake)?,
        ),
        (
            format!("{name}.quaternion"),
            rotation(camera_plan, &frames, clock, in_time)?,
        ),
    ];
    if let Some(c) = fov(camera_plan, &frames, clock.to_vec(), in_time, index)? {
        channels.push((format!("{name}.fov"), c));
    }
    let first = frames
        .into_iter()
        .next()
        .unwrap_or(crate::api::CameraFrame {
            t: 0.0,
            time: None,
            position: [0.0; 3],
            orientation: [0.0, 0.0, 0.0, 1.0],
            forward: [0.0, 0.0, -1.0],
            up: [0.0, 1.0, 0.0],
            fov: DEFAULT_FOV,
        });
    Ok((channels, first))
}
