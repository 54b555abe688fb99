//! `animation_curve`: per-key interpolation, easing and handles, as Blender
//! F-curves and CSS `@keyframes` have them (maths:
//! [`crate::curve::animation`]).
//!
//! Every key may carry `interpolation`, `easing`, `back`, `amplitude`,
//! `period`, `handle_type` / `left_handle_type` / `right_handle_type` and
//! `left_handle` / `right_handle` (Blender keeps them all on every key, so
//! they are accepted whatever the interpolation; each is used where it
//! applies). A `free` or `aligned` side needs its handle; the other types
//! compute theirs and ignore a given one, as Blender recomputes them.

use super::keys::per_dimension;
use super::{About, Built, Degree, Fitting, Input, KeyRule, Kind, Method, NoParams};
use crate::api::animation::{KeyHandle, KeyInterpolation};
use crate::api::easing;
use crate::curve::Point;
use crate::curve::animation::{
    AnimationCurve, AnimationKey, DEFAULT_AMPLITUDE, DEFAULT_BACK, DEFAULT_PERIOD, EaseMode,
    EaseShape, HandleType, Interpolation,
};
use crate::curve::easing::Family;
use crate::curve::sampling::Extrapolate;
use crate::error::Error;

pub struct AnimationCurveMethod;

/// The key fields this method reads.
const FIELDS: &[&str] = &[
    "interpolation",
    "easing",
    "back",
    "amplitude",
    "period",
    "handle_type",
    "left_handle_type",
    "right_handle_type",
    "left_handle",
    "right_handle",
];

impl Method for AnimationCurveMethod {
    const NAME: &'static str = "animation_curve";
    const ABOUT: About = About {
        kind: Kind::Interpolating,
        continuity: "per key: C-1 after constant or steps keys, C0 otherwise, C1 through aligned or automatic bezier handles",
        degree: Degree::Fixed(3),
        description: "Animator's curve: each key says how the segment leaving it moves (constant, linear, bezier with Blender's handle types, Penner easings as Blender computes them, CSS cubic_bezier and steps); extrapolate extend is Blender's linear extrapolation.",
        min_keys_rule: "1",
    };
    type Params = NoParams;
    const FITTING: Option<Fitting> = Some(Fitting::FreeHandles);

    fn keys(_: &NoParams) -> Result<KeyRule, Error> {
        Ok(KeyRule::timed(1).reading(FIELDS))
    }

    fn build(_: NoParams, input: &Input) -> Result<Built, Error> {
        let dim = input.dim();
        let keys = input
            .keyframes
            .iter()
            .zip(input.times())
            .zip(input.values())
            .enumerate()
            .map(|(i, ((key, &t), value))| {
                let at = |field: &str| format!("/keyframes/{i}/{field}");
                let interpolation =
                    interpolation(key.interpolation.unwrap_or(KeyInterpolation::Bezier), &at("interpolation"))?;
                // Checked on every key that gives them (the schema's minimum),
                // whether or not its interpolation reads them.
                let nonnegative = |x: Option<f64>, default: f64, field: &str| match x {
                    Some(x) if x < 0.0 => Err(Error::unprocessable(
                        at(field),
                        format!("{field} must be >= 0, got {x:?}"),
                    )),
                    x => Ok(x.unwrap_or(default)),
                };
                let amplitude = nonnegative(key.amplitude, DEFAULT_AMPLITUDE, "amplitude")?;
                let period = nonnegative(key.period, DEFAULT_PERIOD, "period")?;
                let interpolation = match interpolation {
                    Interpolation::Penner(family, _, _) => Interpolation::Penner(
                        family,
                        key.easing.unwrap_or_default(),
                        EaseShape {
                            back: key.back.unwrap_or(DEFAULT_BACK),
                            amplitude,
                            period,
                        },
                    ),
                    other => other,
                };
                let both = key.handle_type.unwrap_or_default();
                let left_type = key.left_handle_type.unwrap_or(both);
                let right_type = key.right_handle_type.unwrap_or(both);
                let handle = |h: Option<KeyHandle>, kind: HandleType, field: &str| {
                    let needed = matches!(kind, HandleType::Free | HandleType::Aligned);
                    match h {
                        None if needed => Err(Error::unprocessable(
                            at(field),
                            format!(
                                "a {} handle is as given: give {field} {{\"t\": .., \"value\": ..}}",
                                if kind == HandleType::Free { "free" } else { "aligned" }
                            ),
                        )),
                        None => Ok(None),
                        Some(h) => {
                            let value: Point = per_dimension(&h.value, dim, at(&format!("{field}/value")))?;
                            Ok(Some((h.t, value)))
                        }
                    }
                };
                Ok(AnimationKey {
                    t,
                    value: *value,
                    interpolation,
                    left_type,
                    right_type,
                    left: handle(key.left_handle, left_type, "left_handle")?,
                    right: handle(key.right_handle, right_type, "right_handle")?,
                })
            })
            .collect::<Result<Vec<_>, Error>>()?;
        let flatten_ends = input.extrapolate != Extrapolate::Extend;
        Ok(Built::plain(AnimationCurve::new(&keys, dim, flatten_ends)))
    }
}

/// The interpolation on the wire, checked (422 at `pointer`).
fn interpolation(spec: KeyInterpolation, pointer: &str) -> Result<Interpolation, Error> {
    use KeyInterpolation as K;
    let penner = |family| Interpolation::Penner(family, EaseMode::Auto, EaseShape::default());
    Ok(match spec {
        K::Constant => Interpolation::Constant,
        K::Linear => Interpolation::Linear,
        K::Bezier => Interpolation::Bezier,
        K::Sine => penner(Family::Sine),
        K::Quad => penner(Family::Quad),
        K::Cubic => penner(Family::Cubic),
        K::Quart => penner(Family::Quart),
        K::Quint => penner(Family::Quint),
        K::Expo => penner(Family::Expo),
        K::Circ => penner(Family::Circ),
        K::Back => penner(Family::Back),
        K::Bounce => penner(Family::Bounce),
        K::Elastic => penner(Family::Elastic),
        K::CubicBezier(p) => {
            Interpolation::CubicBezier(easing::cubic_bezier(p, &format!("{pointer}/cubic_bezier"))?)
        }
        K::Steps(given) => {
            let (count, jump) = easing::steps(given, &format!("{pointer}/steps"))?;
            Interpolation::Steps(count, jump)
        }
    })
}
