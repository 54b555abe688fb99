//! `kochanek_bartels`: the TCB spline, with per-key `tcb` overriding the
//! params (maths: [`crate::curve::kochanek_bartels`]).

use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

use super::{About, Built, Degree, Input, KeyRule, Kind, Method, signed_unit};
use crate::curve::kochanek_bartels::{Tcb, kochanek_bartels};
use crate::error::Error;

pub struct KochanekBartels;

/// Params of `kochanek_bartels` (a key's `tcb` overrides them).
#[derive(Debug, Clone, Copy, Default, Deserialize, Serialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct KochanekBartelsParams {
    /// Tighter (1) or rounder (-1) turns.
    #[serde(default)]
    #[schemars(range(min = -1, max = 1))]
    pub tension: f64,
    /// 0 keeps C1; -1 makes box corners (each segment leaves and reaches
    /// its keys along its own chord), 1 inverted corners (along the
    /// neighbouring chords), as Kochanek and Bartels (1984) define it.
    #[serde(default)]
    #[schemars(range(min = -1, max = 1))]
    pub continuity: f64,
    /// Overshoot (1) or undershoot (-1) the key.
    #[serde(default)]
    #[schemars(range(min = -1, max = 1))]
    pub bias: f64,
}

impl Method for KochanekBartels {
    const NAME: &'static str = "kochanek_bartels";
    const ABOUT: About = About {
        kind: Kind::Interpolating,
        continuity: "C1 when continuity is 0",
        degree: Degree::Fixed(3),
        description: "Kochanek-Bartels (TCB) spline; a key's tcb [t, c, b] overrides the params.",
        min_keys_rule: "2",
    };
    type Params = KochanekBartelsParams;

    fn keys(_: &KochanekBartelsParams) -> Result<KeyRule, Error> {
        Ok(KeyRule::timed(2).reading(&["tcb"]))
    }

    fn build(p: KochanekBartelsParams, input: &Input) -> Result<Built, Error> {
        for (value, field) in [
            (p.tension, "tension"),
            (p.continuity, "continuity"),
            (p.bias, "bias"),
        ] {
            signed_unit(value, &format!("/params/{field}"))?;
        }
        let tcb = input
            .keyframes
            .iter()
            .enumerate()
            .map(|(i, key)| {
                let [tension, continuity, bias] = match key.tcb {
                    None => {
                        return Ok(Tcb {
                            tension: p.tension,
                            continuity: p.continuity,
                            bias: p.bias,
                        });
                    }
                    Some(tcb) => tcb,
                };
                for (j, v) in [tension, continuity, bias].into_iter().enumerate() {
                    signed_unit(v, &format!("/keyframes/{i}/tcb/{j}"))?;
                }
                Ok(Tcb {
                    tension,
                    continuity,
                    bias,
                })
            })
            .collect::<Result<Vec<_>, Error>>()?;
        Ok(Built::plain(kochanek_bartels(
            input.times(),
            input.values(),
            input.dim(),
            &tcb,
        )))
    }
}
