//! `lagrange`: the one polynomial through every key, in barycentric form
//! (maths: [`crate::curve::lagrange`]).

use super::{About, Built, Degree, Input, KeyRule, Kind, Method, NoParams};
use crate::curve::lagrange::{LagrangeCurve, MAX_KEYS};
use crate::error::Error;

pub struct Lagrange;

impl Method for Lagrange {
    const NAME: &'static str = "lagrange";
    const ABOUT: About = About {
        kind: Kind::Interpolating,
        continuity: "C-infinity",
        degree: Degree::KeysMinusOne,
        description: "The one polynomial through every key, evaluated in barycentric form.",
        min_keys_rule: "1",
    };
    type Params = NoParams;

    fn keys(_: &NoParams) -> Result<KeyRule, Error> {
        Ok(KeyRule::timed(1).at_most(MAX_KEYS))
    }

    fn build(_: NoParams, input: &Input) -> Result<Built, Error> {
        Ok(Built::plain(LagrangeCurve::new(
            input.times(),
            input.values(),
            input.dim(),
        )))
    }
}
