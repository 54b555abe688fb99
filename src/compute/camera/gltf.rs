//! `/v1/camera-path`'s glTF answer: a node with a perspective camera,
//! `translation` and `rotation` channels, and the fov on
//! `/cameras/0/perspective/yfov`.

use glam::DQuat;
use serde_json::json;

use super::{CameraCursors, CameraPlan, DEFAULT_FOV};
use crate::api::gltf::DEFAULT_ZNEAR;
use crate::compute::gltf::{
    Channel, GltfAsset, Target, document, f32_of, keyed_channel, name, quat, times_of,
};
use crate::compute::sample::gltf::{exact_track, sample_clock};
use crate::curve::keyed::{TrackInterpolation, keyed};
use crate::curve::rotation::RotationMethod;
use crate::error::Error;

/// A camera path as a node with a perspective camera, `translation` and
/// `rotation` channels, and the fov on `/cameras/0/perspective/yfov`.
pub fn camera_asset(plan: &CameraPlan, deadline: std::time::Instant) -> Result<GltfAsset, Error> {
    let options = plan.gltf();
    let znear = options.znear.unwrap_or(DEFAULT_ZNEAR);
    let position = plan.position();
    let in_time = !options.bake && position.in_time();
    let frames = plan.chunk(0..plan.len(), &mut CameraCursors::default(), deadline)?;
    let clock = sample_clock(position)?;
    let radians = std::f64::consts::PI / 180.0;

    let translation = match exact_track(position.curve.as_ref(), position, options.bake) {
        Some(track) => keyed_channel(Target::Node("translation"), &track, 3, 1.0)?,
        None => Channel {
            target: Target::Node("translation"),
            interpolation: TrackInterpolation::Linear,
            times: clock.clone(),
            output: frames
                .iter()
                .flat_map(|f| f.position)
                .map(|x| f32_of(x, "a position"))
                .collect::<Result<_, _>>()?,
            components: 3,
            exact: false,
        },
    };

    let track = plan.track();
    let rotation =
        if let Some(track) = track.filter(|t| in_time && t.method() == RotationMethod::Slerp) {
            let (times, keys) = track.keys();
            Channel {
                target: Target::Node("rotation"),
                interpolation: TrackInterpolation::Linear,
                times: times_of(times, "/keyframes")?,
                output: keys.iter().flat_map(|q| quat(*q)).collect(),
                components: 4,
                exact: true,
            }
        } else {
            // Consecutive frames in one hemisphere, so that slerp between them
            // takes the short way whatever the player.
            let mut prev: Option<DQuat> = None;
            let mut output = Vec::with_capacity(4 * frames.len());
            for f in &frames {
                let mut q = DQuat::from_array(f.orientation);
                if prev.is_some_and(|p| p.dot(q) < 0.0) {
                    q = -q;
                }
                prev = Some(q);
                output.extend(quat(q));
            }
            Channel {
                target: Target::Node("rotation"),
                interpolation: TrackInterpolation::Linear,
                times: clock.clone(),
                output,
                components: 4,
                exact: false,
            }
        };

    let yfov = Target::Pointer("/cameras/0/perspective/yfov");
    let exact_fov = plan.fov_curve().filter(|_| in_time).and_then(keyed);
    let fov = match (plan.fov_curve(), exact_fov) {
        (Some(_), Some(track)) => keyed_channel(yfov, &track, 1, radians)?,
        (Some(_), None) => Channel {
            target: yfov,
            interpolation: TrackInterpolation::Linear,
            times: clock,
            output: frames.iter().map(|f| (f.fov * radians) as f32).collect(),
            components: 1,
            exact: false,
        },
        // No fov keys: the camera's fov does not move, no channel.
        (None, _) => Channel {
            target: yfov,
            interpolation: TrackInterpolation::Step,
            times: Vec::new(),
            output: Vec::new(),
            components: 1,
            exact: true,
        },
    };
    let mut channels = vec![translation, rotation];
    if !fov.times.is_empty() {
        channels.push(fov);
    }
    let first = frames.first();
    let mut perspective = json!({
        "yfov": first.map_or(DEFAULT_FOV, |f| f.fov) * radians,
        "znear": znear,
    });
    if let Some(zfar) = options.zfar {
        perspective["zfar"] = json!(zfar);
    }
    if let Some(aspect) = options.aspect_ratio {
        perspective["aspectRatio"] = json!(aspect);
    }
    let mut node = json!({"name": name(options.node.as_ref(), "camera"), "camera": 0});
    if let Some(f) = first {
        node["translation"] = json!(f.position);
        node["rotation"] = json!(f.orientation);
    }
    let animation = name(options.animation.as_ref(), "inbetween");
    Ok(document(
        channels,
        node,
        Some(json!({"type": "perspective", "perspective": perspective})),
        &animation,
        Some(plan.fps),
    ))
}
