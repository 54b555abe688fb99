//! `cubic_spline`: the C2 interpolating cubic spline with scipy's boundary
//! conditions (maths: [`crate::curve::cubic_spline`]).

use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

use super::keys::{check_closed, per_dimension};
use super::{About, Built, Degree, Fitting, Input, KeyRule, Kind, Method};
use crate::api::Vector;
use crate::curve::cubic_spline::{BoundaryCondition, cubic_spline};
use crate::error::Error;

pub struct CubicSpline;

/// Params of `cubic_spline`.
#[derive(Debug, Clone, Copy, Default, Deserialize, Serialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct CubicSplineParams {
    /// End conditions: `periodic` needs the last value to repeat the first;
    /// `{"clamped": [s0, s1]}` gives dP/dt at both ends.
    #[serde(default)]
    pub bc: BoundaryCondition<Vector>,
}

impl Method for CubicSpline {
    const NAME: &'static str = "cubic_spline";
    const ABOUT: About = About {
        kind: Kind::Interpolating,
        continuity: "C2",
        degree: Degree::Fixed(3),
        description: "The interpolating cubic spline (as scipy's CubicSpline).",
        min_keys_rule: "2",
    };
    type Params = CubicSplineParams;
    const FITTING: Option<Fitting> = Some(Fitting::Through);

    fn keys(_: &CubicSplineParams) -> Result<KeyRule, Error> {
        Ok(KeyRule::timed(2))
    }

    fn build(p: CubicSplineParams, input: &Input) -> Result<Built, Error> {
        let dim = input.dim();
        let bc = match p.bc {
            BoundaryCondition::NotAKnot => BoundaryCondition::NotAKnot,
            BoundaryCondition::Natural => BoundaryCondition::Natural,
            BoundaryCondition::Periodic => {
                check_closed(&input.keys, "bc \"periodic\"")?;
                BoundaryCondition::Periodic
            }
            BoundaryCondition::Clamped(s0, s1) => BoundaryCondition::Clamped(
                per_dimension(&s0, dim, "/params/bc/clamped/0".into())?,
                per_dimension(&s1, dim, "/params/bc/clamped/1".into())?,
            ),
        };
        Ok(Built::plain(cubic_spline(
            input.times(),
            input.values(),
            dim,
            bc,
        )))
    }
}
