//! Checks keyframes against a method's [`KeyRule`] and turns them into plain arrays.

use crate::api::{Keyframe, Vector};
use crate::curve::Point;
use crate::error::Error;

use super::KeyRule;
use crate::limits::Limits;

/// Validated keyframes: strictly increasing times and values of one dimension.
#[derive(Debug, Clone)]
pub struct Keys {
    pub times: Vec<f64>,
    pub values: Vec<Point>,
    pub dim: usize,
}

/// Checks count, dimension, times and the optional fields against `rule`.
pub fn validate(
    keyframes: &[Keyframe],
    limits: &Limits,
    method: &str,
    rule: &KeyRule,
) -> Result<Keys, Error> {
    let n = keyframes.len();
    limits.check_keyframes(n)?;
    if n < rule.min {
        let why = rule
            .why_min
            .as_ref()
            .map(|w| format!(" ({w})"))
            .unwrap_or_default();
        return Err(Error::unprocessable(
            "/keyframes",
            format!(
                "{method} needs at least {} keyframe(s), got {n}{why}",
                rule.min
            ),
        ));
    }
    if let Some(max) = rule.max.filter(|&m| n > m) {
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
        match (key.t, rule.timed) {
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
                        format!("times must be strictly increasing: {t:?} follows {prev:?}"),
                    ));
                }
                times.push(t);
            }
            (None, false) => {}
        }
        let unread = key
            .optional_fields()
            .into_iter()
            .find(|&(name, present)| present && !rule.reads.contains(&name));
        if let Some((name, _)) = unread {
            return Err(Error::unprocessable(
                format!("/keyframes/{i}/{name}"),
                format!("{method} does not use {name}; remove it"),
            ));
        }
        values.push(key.value.data);
    }
    if rule.timed && !(times[n - 1] - times[0]).is_finite() {
        return Err(Error::unprocessable(
            format!("/keyframes/{}/t", n - 1),
            "the span of the times overflows f64",
        ));
    }
    Ok(Keys { times, values, dim })
}

/// A closed curve's keys go once around the loop and end where they
/// started: the last key repeats the first value (the contract's one rule
/// for every closed curve).
pub fn check_closed(keys: &Keys, what: &str) -> Result<(), Error> {
    let n = keys.values.len();
    if keys.values[n - 1][..keys.dim] != keys.values[0][..keys.dim] {
        return Err(Error::unprocessable(
            format!("/keyframes/{}/value", n - 1),
            format!(
                "{what}: the keys go once around and end where they started, so the last keyframe's value must repeat the first's"
            ),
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

/// A closed curve needs at least three keys, the last repeating the first.
pub fn check_closed_loop(keys: &Keys, what: &str) -> Result<(), Error> {
    if keys.values.len() < 3 {
        return Err(Error::unprocessable(
            "/keyframes",
            format!("{what} needs at least 3 keyframes (the last repeating the first)"),
        ));
    }
    check_closed(keys, what)
}
