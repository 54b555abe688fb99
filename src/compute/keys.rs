//! Checks keyframes against the contract and turns them into plain arrays.

use crate::api::{Keyframe, Vector};
use crate::curve::Point;
use crate::error::Error;

use super::Limits;

/// Validated keyframes: strictly increasing times and values of one dimension.
#[derive(Debug, Clone)]
pub struct Keys {
    pub times: Vec<f64>,
    pub values: Vec<Point>,
    pub dim: usize,
}

/// What a method reads from keyframes; any other present field is a 422.
#[derive(Debug, Clone, Copy)]
pub struct KeyFields {
    /// Interpolating methods need `t`; approximating ones refuse it.
    pub timed: bool,
    pub tangents: bool,
    pub handles: bool,
    pub tcb: bool,
}

impl KeyFields {
    /// Times and values only.
    pub const PLAIN: KeyFields = KeyFields {
        timed: true,
        tangents: false,
        handles: false,
        tcb: false,
    };
    /// Control points: values only, no times.
    pub const CONTROL_POINTS: KeyFields = KeyFields {
        timed: false,
        ..KeyFields::PLAIN
    };
}

/// Checks count, dimension, times and the optional fields, for a method that
/// needs `min_keys` to `max_keys` keys with times.
pub fn validate(
    keyframes: &[Keyframe],
    limits: &Limits,
    method: &str,
    min_keys: usize,
    max_keys: Option<usize>,
    fields: KeyFields,
) -> Result<Keys, Error> {
    let n = keyframes.len();
    if n > limits.max_keyframes {
        return Err(Error::too_large(
            "/keyframes",
            format!("{n} keyframes exceed the limit of {}", limits.max_keyframes),
        ));
    }
    if n < min_keys {
        return Err(Error::unprocessable(
            "/keyframes",
            format!("{method} needs at least {min_keys} keyframe(s), got {n}"),
        ));
    }
    if let Some(max) = max_keys.filter(|&m| n > m) {
        return Err(Error::unprocessable(
            "/keyframes",
            format!("{method} accepts at most {max} keyframes, got {n}"),
        ));
    }
    let dim = keyframes[0].value.len;
    let mut times = Vec::with_capacity(n);
    let mut values = Vec::with_capacity(n);
    for (i, key) in keyframes.iter().enumerate() {
        if key.value.len != dim {
            return Err(Error::unprocessable(
                format!("/keyframes/{i}/value"),
                format!(
                    "every keyframe must have the dimension of the first ({dim}); this one has {}",
                    key.value.len
                ),
            ));
        }
        match (key.t, fields.timed) {
            (None, true) => {
                return Err(Error::unprocessable(
                    format!("/keyframes/{i}/t"),
                    format!("{method} needs a time t on every keyframe"),
                ));
            }
            (Some(_), false) => {
                return Err(Error::unprocessable(
                    format!("/keyframes/{i}/t"),
                    format!(
                        "{method} keyframes are control points and carry no t; use params.domain to set the parameter range"
                    ),
                ));
            }
            (Some(t), true) => {
                if let Some(&prev) = times.last().filter(|&&prev| t <= prev) {
                    return Err(Error::unprocessable(
                        format!("/keyframes/{i}/t"),
                        format!("times must be strictly increasing: {t} follows {prev}"),
                    ));
                }
                times.push(t);
            }
            (None, false) => {}
        }
        let optional = [
            ("tangent", key.tangent.is_some(), fields.tangents),
            ("in_tangent", key.in_tangent.is_some(), fields.tangents),
            ("out_tangent", key.out_tangent.is_some(), fields.tangents),
            ("in_handle", key.in_handle.is_some(), fields.handles),
            ("out_handle", key.out_handle.is_some(), fields.handles),
            ("tcb", key.tcb.is_some(), fields.tcb),
        ];
        if let Some((name, _, _)) = optional.iter().find(|(_, present, used)| *present && !used) {
            return Err(Error::unprocessable(
                format!("/keyframes/{i}/{name}"),
                format!("{method} does not use {name}; remove it"),
            ));
        }
        values.push(key.value.data);
    }
    if fields.timed && !(times[n - 1] - times[0]).is_finite() {
        return Err(Error::unprocessable(
            format!("/keyframes/{}/t", n - 1),
            "the span of the times overflows f64",
        ));
    }
    Ok(Keys { times, values, dim })
}

/// A closed curve needs the last key to repeat the first value.
pub fn check_closed(keys: &Keys, what: &str) -> Result<(), Error> {
    let n = keys.values.len();
    if keys.values[n - 1][..keys.dim] != keys.values[0][..keys.dim] {
        return Err(Error::unprocessable(
            format!("/keyframes/{}/value", n - 1),
            format!("{what} needs the last keyframe's value to repeat the first's"),
        ));
    }
    Ok(())
}

/// A per-dimension vector of a key widened to `dim` (a number broadcasts).
pub fn per_dimension(v: &Vector, dim: usize, pointer: String) -> Result<Point, Error> {
    v.broadcast(dim).ok_or_else(|| {
        Error::unprocessable(
            pointer,
            format!(
                "expected a number or {dim} numbers (the keyframes' dimension), got {}",
                v.len
            ),
        )
    })
}

/// Hermite tangents per key: `(out, in)` derivatives with respect to t, from
/// `tangent` or from `in_tangent` / `out_tangent` where it breaks at the key.
pub fn hermite_tangents(
    keyframes: &[Keyframe],
    dim: usize,
) -> Result<(Vec<Point>, Vec<Point>), Error> {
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
                        None => Ok([0.0; crate::curve::MAX_DIM]),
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
