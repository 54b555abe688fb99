//! From a method name, its params and keyframes to a curve; and the catalogue
//! that `GET /v1/methods` lists.

use serde_json::{Map, Value, json};

use crate::api::{
    Keyframe, MethodInfo, MethodName, NoParams, ParamInfo, StepParams, StepPositionName, parse,
};
use crate::curve::lagrange::{LagrangeCurve, MAX_KEYS as LAGRANGE_MAX_KEYS};
use crate::curve::step::{StepCurve, StepPosition};
use crate::curve::{Curve, hermite, linear};
use crate::error::Error;

use super::Limits;
use super::keys::{self, KeyFields};

/// Parses `params` into the method's params type (absent means defaults).
fn params<T: serde::de::DeserializeOwned + Default>(
    params: Option<Map<String, Value>>,
) -> Result<T, Error> {
    match params {
        None => Ok(T::default()),
        Some(map) => parse::from_value(Value::Object(map), "/params"),
    }
}

/// Builds the curve a request describes.
pub fn build(
    method: MethodName,
    raw_params: Option<Map<String, Value>>,
    keyframes: &[Keyframe],
    limits: &Limits,
) -> Result<Box<dyn Curve>, Error> {
    let name = method.as_str();
    let plain = KeyFields::default();
    Ok(match method {
        MethodName::Step => {
            let p: StepParams = params(raw_params)?;
            let k = keys::validate(keyframes, limits, name, 1, None, plain)?;
            let position = match p.position {
                StepPositionName::Start => StepPosition::Start,
                StepPositionName::End => StepPosition::End,
            };
            Box::new(StepCurve::new(&k.times, &k.values, k.dim, position))
        }
        MethodName::Linear => {
            params::<NoParams>(raw_params)?;
            let k = keys::validate(keyframes, limits, name, 2, None, plain)?;
            Box::new(linear::linear(&k.times, &k.values, k.dim))
        }
        MethodName::Lagrange => {
            params::<NoParams>(raw_params)?;
            let k = keys::validate(keyframes, limits, name, 1, Some(LAGRANGE_MAX_KEYS), plain)?;
            Box::new(LagrangeCurve::new(&k.times, &k.values, k.dim))
        }
        MethodName::Hermite => {
            params::<NoParams>(raw_params)?;
            let fields = KeyFields { tangents: true };
            let k = keys::validate(keyframes, limits, name, 2, None, fields)?;
            let (outs, ins) = keys::hermite_tangents(keyframes, k.dim)?;
            Box::new(hermite::hermite(&k.times, &k.values, &outs, &ins, k.dim))
        }
    })
}

/// What `GET /v1/methods` says of every method.
pub fn catalogue() -> Vec<MethodInfo> {
    MethodName::ALL.iter().map(|&m| info(m)).collect()
}

fn info(method: MethodName) -> MethodInfo {
    let base = MethodInfo {
        name: method.as_str(),
        kind: "interpolating",
        continuity: "",
        degree: "",
        description: "",
        min_keys: 2,
        max_keys: None,
        needs_t: true,
        keyframe_fields: vec!["t", "value"],
        params: Vec::new(),
    };
    match method {
        MethodName::Step => MethodInfo {
            continuity: "C-1",
            degree: "0",
            description: "Piecewise constant: holds a key's value until the next key (glTF STEP).",
            min_keys: 1,
            params: vec![ParamInfo {
                name: "position",
                kind: "\"start\" | \"end\"",
                default: json!("start"),
                description: "start: hold each key's value until the next key; end: take the next key's value right after a key.",
            }],
            ..base
        },
        MethodName::Linear => MethodInfo {
            continuity: "C0",
            degree: "1",
            description: "Piecewise linear: straight segments between consecutive keys.",
            ..base
        },
        MethodName::Lagrange => MethodInfo {
            continuity: "C-infinity",
            degree: "keys - 1",
            description: "The one polynomial through every key, evaluated in barycentric form.",
            min_keys: 1,
            max_keys: Some(LAGRANGE_MAX_KEYS),
            ..base
        },
        MethodName::Hermite => MethodInfo {
            continuity: "C1 (C0 where in_tangent and out_tangent differ)",
            degree: "3",
            description: "Cubic Hermite: each segment from its end values and end tangents dP/dt.",
            keyframe_fields: vec!["t", "value", "tangent", "in_tangent", "out_tangent"],
            ..base
        },
    }
}
