//! `composite_bezier`: cubic Bezier pieces through the keys, with handles
//! from tangents (dP/dt), absolute handle positions, or automatic (maths:
//! [`crate::curve::composite_bezier`]). The answer reports each join's
//! continuity.

use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

use super::keys::per_dimension;
use super::{About, Built, Degree, Fitting, Input, KeyRule, Kind, Method};
use crate::api::{Keyframe, Vector};
use crate::curve::composite_bezier::{AutoHandles, Handle, KeyHandles, composite_bezier};
use crate::error::Error;

pub struct CompositeBezier;

/// Params of `composite_bezier`.
#[derive(Debug, Clone, Copy, Default, Deserialize, Serialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct CompositeBezierParams {
    /// How the handles a key does not give are chosen.
    #[serde(default)]
    pub auto: AutoHandles,
}

impl Method for CompositeBezier {
    const NAME: &'static str = "composite_bezier";
    const ABOUT: About = About {
        kind: Kind::Interpolating,
        continuity: "C0, G1 or C1 per join (reported as continuity)",
        degree: Degree::Fixed(3),
        description: "Cubic Bezier pieces through the keys with handles from tangents (dP/dt), absolute handles, or automatic.",
        min_keys_rule: "2",
    };
    type Params = CompositeBezierParams;
    const FITTING: Option<Fitting> = Some(Fitting::Handles);

    fn keys(_: &CompositeBezierParams) -> Result<KeyRule, Error> {
        Ok(KeyRule::timed(2).reading(&[
            "tangent",
            "in_tangent",
            "out_tangent",
            "in_handle",
            "out_handle",
        ]))
    }

    fn build(p: CompositeBezierParams, input: &Input) -> Result<Built, Error> {
        let handles = key_handles(input.keyframes, input.dim())?;
        let (curve, joins) =
            composite_bezier(input.times(), input.values(), input.dim(), &handles, p.auto);
        Ok(Built {
            curve: Box::new(curve),
            continuity: Some(joins.iter().map(|c| c.as_str()).collect()),
            rational: false,
        })
    }
}

/// The handles of every key: per side, a tangent, a position, or automatic.
fn key_handles(keyframes: &[Keyframe], dim: usize) -> Result<Vec<KeyHandles>, Error> {
    let side = |i: usize,
                tangent: &Option<Vector>,
                side_tangent: &Option<Vector>,
                handle: &Option<Vector>,
                names: (&str, &str)|
     -> Result<Handle, Error> {
        let at = |name: &str| format!("/keyframes/{i}/{name}");
        let tangent = match (tangent, side_tangent) {
            (Some(_), Some(_)) => {
                return Err(Error::unprocessable(
                    at("tangent"),
                    format!("give tangent or {}, not both", names.0),
                ));
            }
            (Some(t), None) => Some((t, "tangent")),
            (None, Some(t)) => Some((t, names.0)),
            (None, None) => None,
        };
        match (tangent, handle) {
            (Some(_), Some(_)) => Err(Error::unprocessable(
                at(names.1),
                format!(
                    "give a tangent or {}, not both, on one side of a key",
                    names.1
                ),
            )),
            (Some((t, name)), None) => Ok(Handle::Tangent(per_dimension(t, dim, at(name))?)),
            (None, Some(h)) => {
                if h.len != dim {
                    return Err(Error::unprocessable(
                        at(names.1),
                        format!("a handle is a position of dimension {dim}"),
                    ));
                }
                Ok(Handle::Position(h.data))
            }
            (None, None) => Ok(Handle::Auto),
        }
    };
    keyframes
        .iter()
        .enumerate()
        .map(|(i, key)| {
            Ok(KeyHandles {
                arriving: side(
                    i,
                    &key.tangent,
                    &key.in_tangent,
                    &key.in_handle,
                    ("in_tangent", "in_handle"),
                )?,
                leaving: side(
                    i,
                    &key.tangent,
                    &key.out_tangent,
                    &key.out_handle,
                    ("out_tangent", "out_handle"),
                )?,
            })
        })
        .collect()
}
