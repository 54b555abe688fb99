//! `hermite`: each segment the cubic Hermite of its end values and end
//! tangents dP/dt (maths: [`crate::curve::hermite`]). A key gives `tangent`,
//! or `in_tangent` / `out_tangent` where the tangent breaks (the first key
//! needs only the leaving one, the last only the arriving one).

use super::keys::per_dimension;
use super::{About, Built, Degree, Fitting, Input, KeyRule, Kind, Method, NoParams};
use crate::api::{Keyframe, Vector};
use crate::curve::{MAX_DIM, Point, hermite};
use crate::error::Error;

pub struct Hermite;

/// The tangent fields of a key.
const TANGENT_FIELDS: &[&str] = &["tangent", "in_tangent", "out_tangent"];

impl Method for Hermite {
    const NAME: &'static str = "hermite";
    const ABOUT: About = About {
        kind: Kind::Interpolating,
        continuity: "C1 (C0 where in_tangent and out_tangent differ)",
        degree: Degree::Fixed(3),
        description: "Cubic Hermite: each segment from its end values and end tangents dP/dt.",
        min_keys_rule: "2",
    };
    type Params = NoParams;
    const FITTING: Option<Fitting> = Some(Fitting::Tangents);

    fn keys(_: &NoParams) -> Result<KeyRule, Error> {
        Ok(KeyRule {
            needs_tangents: true,
            ..KeyRule::timed(2).reading(TANGENT_FIELDS)
        })
    }

    fn build(_: NoParams, input: &Input) -> Result<Built, Error> {
        let (outs, ins) = tangents(input.keyframes, input.dim())?;
        Ok(Built::plain(hermite::hermite(
            input.times(),
            input.values(),
            &outs,
            &ins,
            input.dim(),
        )))
    }
}

/// Hermite tangents per key: `(out, in)` derivatives with respect to t, from
/// `tangent` or from `in_tangent` / `out_tangent` where it breaks at the key.
fn tangents(keyframes: &[Keyframe], dim: usize) -> Result<(Vec<Point>, Vec<Point>), Error> {
    let n = keyframes.len();
    let mut outs = Vec::with_capacity(n);
    let mut ins = Vec::with_capacity(n);
    for (i, key) in keyframes.iter().enumerate() {
        let at = |name: &str| format!("/keyframes/{i}/{name}");
        let (needs_in, needs_out) = (i > 0, i + 1 < n);
        let (out, inn) = match (&key.tangent, &key.in_tangent, &key.out_tangent) {
            (Some(_), Some(_), _) | (Some(_), _, Some(_)) => {
                return Err(Error::unprocessable(
                    at("tangent"),
                    "give either tangent or in_tangent/out_tangent on a key, not both",
                ));
            }
            (Some(t), None, None) => {
                let t = per_dimension(t, dim, at("tangent"))?;
                (t, t)
            }
            (None, None, None) => {
                return Err(Error::unprocessable(
                    at("tangent"),
                    "hermite needs a tangent (dP/dt) on every key, or in_tangent and out_tangent",
                ));
            }
            (None, inn, out) => {
                let get = |v: &Option<Vector>, name: &str, needed: bool| -> Result<Point, Error> {
                    match v {
                        Some(v) => per_dimension(v, dim, at(name)),
                        None if needed => Err(Error::unprocessable(
                            at(name),
                            format!("this key needs {name} (or a single tangent)"),
                        )),
                        None => Ok([0.0; MAX_DIM]),
                    }
                };
                (
                    get(out, "out_tangent", needs_out)?,
                    get(inn, "in_tangent", needs_in)?,
                )
            }
        };
        outs.push(out);
        ins.push(inn);
    }
    Ok((outs, ins))
}
