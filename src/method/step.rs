//! `step`: piecewise constant, glTF `STEP` (maths: [`crate::curve::step`]).

use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

use super::{About, Built, Degree, Input, KeyRule, Kind, Method};
use crate::curve::step::{StepCurve, StepHold};
use crate::error::Error;

pub struct Step;

/// Params of `step`.
#[derive(Debug, Clone, Default, Deserialize, Serialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct StepParams {
    /// Which key's value the curve holds between two keys.
    #[serde(default)]
    pub hold: StepHold,
    /// The former name of `hold` (it meant the opposite of easing's steps
    /// `position`): refused with a message that names `hold`.
    #[serde(default, skip_serializing)]
    #[schemars(skip)]
    position: Option<serde::de::IgnoredAny>,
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

    fn keys(p: &StepParams) -> Result<KeyRule, Error> {
        if p.position.is_some() {
            return Err(Error::schema(
                "/params/position",
                "step has no position param: it is hold, \"previous\" (the default: hold each key's value until the next) or \"next\" (take the next key's value right after a key)",
            ));
        }
        Ok(KeyRule::timed(1))
    }

    fn build(p: StepParams, input: &Input) -> Result<Built, Error> {
        Ok(Built::plain(StepCurve::new(
            input.times(),
            input.values(),
            input.dim(),
            p.hold,
        )))
    }
}
