//! `linear`: straight segments between consecutive keys (maths:
//! [`crate::curve::linear`]).

use super::{About, Built, Degree, Fitting, Input, KeyRule, Kind, Method, NoParams};
use crate::curve::linear::linear;
use crate::error::Error;

pub struct Linear;

impl Method for Linear {
    const NAME: &'static str = "linear";
    const ABOUT: About = About {
        kind: Kind::Interpolating,
        continuity: "C0",
        degree: Degree::Fixed(1),
        description: "Piecewise linear: straight segments between consecutive keys.",
        min_keys_rule: "2",
    };
    type Params = NoParams;
    const FITTING: Option<Fitting> = Some(Fitting::Polyline);

    fn keys(_: &NoParams) -> Result<KeyRule, Error> {
        Ok(KeyRule::timed(2))
    }

    fn build(_: NoParams, input: &Input) -> Result<Built, Error> {
        Ok(Built::plain(linear(
            input.times(),
            input.values(),
            input.dim(),
        )))
    }
}
