//! `step`: piecewise constant, glTF `STEP` (maths: [`crate::curve::step`]).

use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

use super::{About, Built, Degree, Input, KeyRule, Kind, Method};
use crate::curve::step::{StepCurve, StepPosition};
use crate::error::Error;

pub struct Step;

/// Params of `step`.
#[derive(Debug, Clone, Copy, Default, Deserialize, Serialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct StepParams {
    /// Which key's value a segment holds.
    #[serde(default)]
    pub position: StepPosition,
}

impl Method for Step {
    const NAME: &'static str = "step";
    const ABOUT: About = About {
        kind: Kind::Interpolating,
        continuity: "C-1",
        degree: Degree::Fixed(0),
        description: "Piecewise constant: holds a key's value until the next key (glTF STEP).",
        min_keys_rule: "1",
    };
    type Params = StepParams;

    fn keys(_: &StepParams) -> Result<KeyRule, Error> {
        Ok(KeyRule::timed(1))
    }

    fn build(p: StepParams, input: &Input) -> Result<Built, Error> {
        Ok(Built::plain(StepCurve::new(
            input.times(),
            input.values(),
            input.dim(),
            p.position,
        )))
    }
}
