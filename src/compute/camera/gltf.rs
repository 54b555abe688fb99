//! `/v1/camera-path`'s glTF answer: a node with a perspective camera,
//! `translation` and `rotation` channels, and the fov on
//! `/cameras/0/perspective/yfov`.

use glam::DQuat;
use serde_json::{Value, json};

use super::{CameraCursors, CameraPlan, DEFAULT_FOV};
use crate::api::CameraFrame;
use crate::api::gltf::{DEFAULT_ZNEAR, GltfOptions};
use crate::compute::gltf::{
    Channel, GltfAsset, KEY_TIMES, Target, document, f32_of, keyed_channel, name, quat, times_of,
};
use crate::compute::sample::gltf::{exact_track, sample_clock};
use crate::curve::keyed::{TrackInterpolation, keyed};
use crate::curve::rotation::RotationMethod;
use crate::error::Error;

/// A camera path as a node with a perspective camera, `translation` and
/// `rotation` channels, and the fov on `/cameras/0/perspective/yfov`.
pub fn camera_asset(plan: &CameraPlan, deadline: std::time::Instant) -> Result<GltfAsset, Error> {
    let options = plan.gltf();
    let position = plan.position();
    let in_time = !options.bake && position.in_time();
    let frames = plan.chunk(0..plan.len(), &mut CameraCursors::default(), deadline)?;
    // The camera's clock is its keys' times.
    let clock = sample_clock(position, KEY_TIMES)?;
    let mut channels = vec![
        translation(plan, &frames, &clock, options.bake)?,
        rotation(plan, &frames, &clock, in_time)?,
    ];
    channels.extend(fov(plan, &frames, clock, in_time, 0)?);
    let first = frames.first();
    let mut node = json!({"name": name(options.node.as_ref(), "camera"), "camera": 0});
    if let Some(f) = first {
        node["translation"] = json!(f.position);
        node["rotation"] = json!(f.orientation);
    }
    let animation = name(options.animation.as_ref(), "inbetween");
    Ok(document(
        channels,
        node,
        Some(camera(options, first.map_or(DEFAULT_FOV, |f| f.fov))),
        &animation,
        Some(plan.fps),
    ))
}

const RADIANS: f64 = std::f64::consts::PI / 180.0;

/// The position: the curve's exact track where it has one (and `bake` is
/// not asked), else the frames.
pub(crate) fn translation(
    plan: &CameraPlan,
    frames: &[CameraFrame],
    clock: &[f32],
    bake: bool,
) -> Result<Channel, Error> {
    let position = plan.position();
    if let Some(track) = exact_track(position.curve.as_ref(), position, bake) {
        return keyed_channel(Target::Node("translation"), &track, 3, 1.0);
    }
    Ok(Channel {
        target: Target::Node("translation"),
        interpolation: TrackInterpolation::Linear,
        times: clock.to_vec(),
        output: frames
            .iter()
            .flat_map(|f| f.position)
            .map(|x| f32_of(x, "a position"))
            .collect::<Result<_, _>>()?,
        components: 3,
        exact: false,
    })
}

/// The orientation: slerp keys as glTF's LINEAR rotation keys (which is
/// slerp), else the frames.
pub(crate) fn rotation(
    plan: &CameraPlan,
    frames: &[CameraFrame],
    clock: &[f32],
    in_time: bool,
) -> Result<Channel, Error> {
    let slerp = plan
        .track()
        .filter(|t| in_time && t.method() == RotationMethod::Slerp);
    if let Some(track) = slerp {
        let (times, keys) = track.keys();
        return Ok(Channel {
            target: Target::Node("rotation"),
            interpolation: TrackInterpolation::Linear,
            times: times_of(times, KEY_TIMES)?,
            output: keys.iter().flat_map(|q| quat(*q)).collect(),
            components: 4,
            exact: true,
        });
    }
    // Consecutive frames in one hemisphere, so that slerp between them
    // takes the short way whatever the player.
    let mut prev: Option<DQuat> = None;
    let mut output = Vec::with_capacity(4 * frames.len());
    for f in frames {
        let mut q = DQuat::from_array(f.orientation);
        if prev.is_some_and(|p| p.dot(q) < 0.0) {
            q = -q;
        }
        prev = Some(q);
        output.extend(quat(q));
    }
    Ok(Channel {
        target: Target::Node("rotation"),
        interpolation: TrackInterpolation::Linear,
        times: clock.to_vec(),
        output,
        components: 4,
        exact: false,
    })
}

/// The fov channel (radians) of the document's camera `index`, when the
/// keys carry fov: their exact track where the curve has one, else the
/// frames. Without fov keys the camera's fov does not move, and there is no
/// channel.
pub(crate) fn fov(
    plan: &CameraPlan,
    frames: &[CameraFrame],
    clock: Vec<f32>,
    in_time: bool,
    index: usize,
) -> Result<Option<Channel>, Error> {
    let Some(curve) = plan.fov_curve() else {
        return Ok(None);
    };
    let yfov = Target::Pointer(format!("/cameras/{index}/perspective/yfov"));
    let channel = match Some(curve).filter(|_| in_time).and_then(keyed) {
        Some(track) => keyed_channel(yfov, &track, 1, RADIANS)?,
        None => Channel {
            target: yfov,
            interpolation: TrackInterpolation::Linear,
            times: clock,
            output: frames.iter().map(|f| (f.fov * RADIANS) as f32).collect(),
            components: 1,
            exact: false,
        },
    };
    Ok(Some(channel).filter(|c| !c.times.is_empty()))
}

/// The perspective camera, its yfov the first frame's.
pub(crate) fn camera(options: &GltfOptions, fov: f64) -> Value {
    let mut perspective = json!({
        "yfov": fov * RADIANS,
        "znear": options.znear.unwrap_or(DEFAULT_ZNEAR),
    });
    if let Some(zfar) = options.zfar {
        perspective["zfar"] = json!(zfar);
    }
    if let Some(aspect) = options.aspect_ratio {
        perspective["aspectRatio"] = json!(aspect);
    }
    json!({"type": "perspective", "perspective": perspective})
}
