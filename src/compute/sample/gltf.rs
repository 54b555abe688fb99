//! `/v1/sample`'s glTF answer: a 3-D curve as a node with a `translation`
//! channel, exact where the curve has keyed tracks, baked otherwise.

use serde_json::json;

use super::SamplePlan;
use crate::compute::gltf::{
    Channel, GltfAsset, Target, TimesAt, document, f32_of, keyed_channel, name, times_of,
};
use crate::curve::Curve;
use crate::curve::keyed::{KeyedTrack, TrackInterpolation, keyed};
use crate::curve::sampling::Extrapolate;
use crate::error::Error;

/// The exact track of `curve`, when it has one and the plan samples it in
/// time within what glTF's held ends show.
pub(crate) fn exact_track(curve: &dyn Curve, plan: &SamplePlan, bake: bool) -> Option<KeyedTrack> {
    if bake || !plan.in_time() {
        return None;
    }
    // glTF holds the end values outside the keys: clamp, or no sample outside.
    if plan.extrapolate() != Extrapolate::Clamp {
        let [a, b] = curve.domain();
        if (0..plan.len()).any(|k| !(a..=b).contains(&plan.clock(k))) {
            return None;
        }
    }
    keyed(curve)
}

/// The clock times of every sample, strictly increasing in f32 (errors
/// point `at` what set them).
pub(crate) fn sample_clock(plan: &SamplePlan, at: TimesAt) -> Result<Vec<f32>, Error> {
    let clock: Vec<f64> = (0..plan.len()).map(|k| plan.clock(k)).collect();
    times_of(&clock, at)
}

/// Times a request's `samples` set.
const SAMPLE_TIMES: TimesAt = TimesAt {
    list: "/samples",
    first: "/samples",
};

/// A 3-D curve as a node with a `translation` channel.
pub fn sample_asset(plan: &SamplePlan) -> Result<GltfAsset, Error> {
    let options = plan.gltf();
    let curve = plan.curve.as_ref();
    let channel = match exact_track(curve, plan, options.bake) {
        Some(track) => keyed_channel(Target::Node("translation"), &track, 3, 1.0)?,
        None => {
            let times = sample_clock(plan, SAMPLE_TIMES)?;
            let set = {
                let mut cursors = plan.cursors();
                plan.chunk(0..plan.len(), &mut cursors, plan.deadline().at)?
            };
            let output = set
                .values
                .iter()
                .map(|&x| f32_of(x, "a value"))
                .collect::<Result<Vec<_>, _>>()?;
            Channel {
                target: Target::Node("translation"),
                interpolation: TrackInterpolation::Linear,
                times,
                output,
                components: 3,
                exact: false,
            }
        }
    };
    let node = json!({"name": name(options.node.as_ref(), "curve")});
    let animation = name(options.animation.as_ref(), "inbetween");
    Ok(document(vec![channel], node, None, &animation, plan.fps()))
}
