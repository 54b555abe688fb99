//! `catmull_rom`: the Barry–Goldman (non-uniform) Catmull-Rom curve, with
//! knots at the key times or spaced by distance^alpha (maths and the spacing
//! guard shared with three.js: [`crate::curve::catmull_rom`]).

use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

use super::keys::check_closed_loop;
use super::{About, Built, Degree, Fitting, Input, KeyRule, Kind, Method, unit_interval};
use crate::api::present;
use crate::curve::catmull_rom::{CatmullRomEnds, CatmullRomOptions, Timing, catmull_rom};
use crate::error::Error;

pub struct CatmullRom;

/// Params of `catmull_rom`.
#[derive(Debug, Clone, Copy, Default, Deserialize, Serialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct CatmullRomParams {
    /// Absent: knots at the keyframe times (C1 in t). A number: knots spaced
    /// |P[i+1] - P[i]|^alpha (0 uniform, 0.5 centripetal, 1 chordal), each
    /// segment re-timed onto its keys' times.
    #[serde(
        default,
        deserialize_with = "present",
        skip_serializing_if = "Option::is_none"
    )]
    #[schemars(range(min = 0, max = 1))]
    pub alpha: Option<f64>,
    /// Scales every tangent by (1 - tension).
    #[serde(default)]
    #[schemars(range(min = 0, max = 1))]
    pub tension: f64,
    /// The last key repeats the first; the curve is C1 across the join.
    #[serde(default)]
    pub closed: bool,
    /// The phantom points beyond the open ends.
    #[serde(default)]
    pub ends: CatmullRomEnds,
    /// With alpha, how each segment runs in time: `keys` (default in
    /// /v1/sample; three.js's) linear on its keys' times, the speed jumping
    /// at keys; `smooth` (default in /v1/camera-path) warped by a monotone
    /// cubic so that the velocity is continuous at every key, the shape and
    /// the key times unchanged (pieces of degree 9). Without alpha the
    /// curve is C1 in time already and both are the same.
    #[serde(
        default,
        deserialize_with = "present",
        skip_serializing_if = "Option::is_none"
    )]
    pub timing: Option<Timing>,
}

impl Method for CatmullRom {
    const NAME: &'static str = "catmull_rom";
    const ABOUT: About = About {
        kind: Kind::Interpolating,
        continuity: "C1 (with alpha: C1 as a shape; with timing smooth also in time)",
        degree: Degree::Timed { keys: 3, smooth: 9 },
        description: "Barry-Goldman (non-uniform) Catmull-Rom through the keys; tangents (P[i+1] - P[i-1]) / 2 on even spacing.",
        min_keys_rule: "2 (closed: 3)",
    };
    type Params = CatmullRomParams;
    const FITTING: Option<Fitting> = Some(Fitting::Through);

    fn keys(p: &CatmullRomParams) -> Result<KeyRule, Error> {
        Ok(if p.closed {
            KeyRule {
                why_min: Some("a closed curve needs 3, the last repeating the first".into()),
                ..KeyRule::timed(3)
            }
        } else {
            KeyRule::timed(2)
        })
    }

    fn build(p: CatmullRomParams, input: &Input) -> Result<Built, Error> {
        if let Some(a) = p.alpha.filter(|a| !(0.0..=1.0).contains(a)) {
            return Err(Error::unprocessable(
                "/params/alpha",
                format!("alpha must be in [0, 1], got {a:?}"),
            ));
        }
        unit_interval(p.tension, "/params/tension")?;
        if p.closed {
            check_closed_loop(&input.keys, "closed")?;
        }
        let options = CatmullRomOptions {
            alpha: p.alpha,
            tension: p.tension,
            closed: p.closed,
            ends: p.ends,
            timing: p.timing.unwrap_or_default(),
        };
        Ok(Built::plain(catmull_rom(
            input.times(),
            input.values(),
            input.dim(),
            options,
        )))
    }
}
