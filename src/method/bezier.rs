//! `bezier`: one Bezier curve of any degree on the control points, by de
//! Casteljau (maths: [`crate::curve::bezier`]).

use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

use super::{About, Built, Degree, Input, KeyRule, Kind, Method};
use crate::api::present;
use crate::curve::bezier::{BezierSpline, MAX_POINTS};
use crate::error::Error;

pub struct Bezier;

/// Params of `bezier`.
#[derive(Debug, Clone, Copy, Default, Deserialize, Serialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct BezierParams {
    /// The parameter range the curve is drawn over (default [0, 1]).
    #[serde(
        default,
        deserialize_with = "present",
        skip_serializing_if = "Option::is_none"
    )]
    pub domain: Option<[f64; 2]>,
    /// Split the curve at this local parameter into two segments (their
    /// control points from /v1/coefficients with basis bernstein).
    #[serde(
        default,
        deserialize_with = "present",
        skip_serializing_if = "Option::is_none"
    )]
    #[schemars(extend("exclusiveMinimum" = 0, "exclusiveMaximum" = 1))]
    pub split_at: Option<f64>,
}

impl Method for Bezier {
    const NAME: &'static str = "bezier";
    const ABOUT: About = About {
        kind: Kind::Approximating,
        continuity: "C-infinity",
        degree: Degree::KeysMinusOne,
        description: "One Bezier curve on the control points (de Casteljau); passes through the first and last.",
        min_keys_rule: "2",
    };
    type Params = BezierParams;

    fn keys(_: &BezierParams) -> Result<KeyRule, Error> {
        Ok(KeyRule::control_points(2).at_most(MAX_POINTS))
    }

    fn build(p: BezierParams, input: &Input) -> Result<Built, Error> {
        let domain = input.domain(p.domain)?;
        let curve = BezierSpline::single(input.values().to_vec(), input.dim(), domain);
        match p.split_at {
            None => Ok(Built::plain(curve)),
            Some(u) if u > 0.0 && u < 1.0 => Ok(Built::plain(curve.split_segment(0, u))),
            Some(u) => Err(Error::unprocessable(
                "/params/split_at",
                format!("split_at is a local parameter strictly between 0 and 1, got {u:?}"),
            )),
        }
    }
}
