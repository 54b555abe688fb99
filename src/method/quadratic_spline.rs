//! `quadratic_spline`: piecewise quadratic through the keys, C1 at every
//! join (maths: [`crate::curve::quadratic`]).

use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

use super::keys::per_dimension;
use super::{About, Built, Degree, Input, KeyRule, Kind, Method};
use crate::api::Vector;
use crate::curve::quadratic::{QuadraticStart, quadratic_spline};
use crate::error::Error;

pub struct QuadraticSpline;

/// Params of `quadratic_spline`.
#[derive(Debug, Clone, Copy, Default, Deserialize, Serialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct QuadraticSplineParams {
    /// `"linear"`: the first piece's leading coefficient is 0;
    /// `{"slope": s}`: the first piece's dP/dt at t0 (a number or one per dimension).
    #[serde(default)]
    pub start: QuadraticStart<Vector>,
}

impl Method for QuadraticSpline {
    const NAME: &'static str = "quadratic_spline";
    const ABOUT: About = About {
        kind: Kind::Interpolating,
        continuity: "C1",
        degree: Degree::Fixed(2),
        description: "Piecewise quadratic through the keys, C1 at every join.",
        min_keys_rule: "2",
    };
    type Params = QuadraticSplineParams;

    fn keys(_: &QuadraticSplineParams) -> Result<KeyRule, Error> {
        Ok(KeyRule::timed(2))
    }

    fn build(p: QuadraticSplineParams, input: &Input) -> Result<Built, Error> {
        let start = match p.start {
            QuadraticStart::Linear => QuadraticStart::Linear,
            QuadraticStart::Slope(s) => QuadraticStart::Slope(per_dimension(
                &s,
                input.dim(),
                "/params/start/slope".into(),
            )?),
        };
        Ok(Built::plain(quadratic_spline(
            input.times(),
            input.values(),
            input.dim(),
            start,
        )))
    }
}
