//! `monotone_cubic`: shape-preserving cubic Hermite (pchip as scipy's
//! PchipInterpolator, Fritsch–Carlson, Steffen, Akima, makima; maths:
//! [`crate::curve::monotone`]).

use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

use super::{About, Built, Degree, Input, KeyRule, Kind, Method};
use crate::curve::monotone::{MonotoneVariant, monotone_cubic};
use crate::error::Error;

pub struct MonotoneCubic;

/// Params of `monotone_cubic`.
#[derive(Debug, Clone, Copy, Default, Deserialize, Serialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct MonotoneCubicParams {
    /// The rule that picks the slopes.
    #[serde(default)]
    pub variant: MonotoneVariant,
}

impl Method for MonotoneCubic {
    const NAME: &'static str = "monotone_cubic";
    const ABOUT: About = About {
        kind: Kind::Interpolating,
        continuity: "C1",
        degree: Degree::Fixed(3),
        description: "Shape-preserving cubic Hermite: no overshoot on monotone data (akima and makima may overshoot slightly).",
        min_keys_rule: "2",
    };
    type Params = MonotoneCubicParams;

    fn keys(_: &MonotoneCubicParams) -> Result<KeyRule, Error> {
        Ok(KeyRule::timed(2))
    }

    fn build(p: MonotoneCubicParams, input: &Input) -> Result<Built, Error> {
        Ok(Built::plain(monotone_cubic(
            input.times(),
            input.values(),
            input.dim(),
            p.variant,
        )))
    }
}
