//! From a method name, its params and keyframes to a curve; and the catalogue
//! that `GET /v1/methods` lists.

use serde_json::{Map, Value, json};

use crate::api::{
    BoundaryConditionName, CubicSplineParams, Keyframe, MethodInfo, MethodName, MonotoneParams,
    MonotoneVariantName, NoParams, ParamInfo, QuadraticParams, QuadraticStartName, StepParams,
    StepPositionName, parse,
};
use crate::curve::cubic_spline::{BoundaryCondition, cubic_spline};
use crate::curve::lagrange::{LagrangeCurve, MAX_KEYS as LAGRANGE_MAX_KEYS};
use crate::curve::monotone::{MonotoneVariant, monotone_cubic};
use crate::curve::quadratic::{QuadraticStart, quadratic_spline};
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
        MethodName::QuadraticSpline => {
            let p: QuadraticParams = params(raw_params)?;
            let k = keys::validate(keyframes, limits, name, 2, None, plain)?;
            let start = match p.start {
                QuadraticStartName::Linear => QuadraticStart::Linear,
                QuadraticStartName::Slope(s) => QuadraticStart::Slope(keys::per_dimension(
                    &s,
                    k.dim,
                    "/params/start/slope".into(),
                )?),
            };
            Box::new(quadratic_spline(&k.times, &k.values, k.dim, start))
        }
        MethodName::CubicSpline => {
            let p: CubicSplineParams = params(raw_params)?;
            let k = keys::validate(keyframes, limits, name, 2, None, plain)?;
            let bc = match p.bc {
                BoundaryConditionName::NotAKnot => BoundaryCondition::NotAKnot,
                BoundaryConditionName::Natural => BoundaryCondition::Natural,
                BoundaryConditionName::Periodic => {
                    keys::check_closed(&k, "bc \"periodic\"")?;
                    BoundaryCondition::Periodic
                }
                BoundaryConditionName::Clamped([s0, s1]) => BoundaryCondition::Clamped(
                    keys::per_dimension(&s0, k.dim, "/params/bc/clamped/0".into())?,
                    keys::per_dimension(&s1, k.dim, "/params/bc/clamped/1".into())?,
                ),
            };
            Box::new(cubic_spline(&k.times, &k.values, k.dim, bc))
        }
        MethodName::MonotoneCubic => {
            let p: MonotoneParams = params(raw_params)?;
            let k = keys::validate(keyframes, limits, name, 2, None, plain)?;
            let variant = match p.variant {
                MonotoneVariantName::Pchip => MonotoneVariant::Pchip,
                MonotoneVariantName::FritschCarlson => MonotoneVariant::FritschCarlson,
                MonotoneVariantName::Steffen => MonotoneVariant::Steffen,
                MonotoneVariantName::Akima => MonotoneVariant::Akima,
                MonotoneVariantName::Makima => MonotoneVariant::Makima,
            };
            Box::new(monotone_cubic(&k.times, &k.values, k.dim, variant))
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
        MethodName::QuadraticSpline => MethodInfo {
            continuity: "C1",
            degree: "2",
            description: "Piecewise quadratic through the keys, C1 at every join.",
            params: vec![ParamInfo {
                name: "start",
                kind: "\"linear\" | {\"slope\": number | [numbers]}",
                default: json!("linear"),
                description: "linear: the first piece's leading coefficient is 0; slope: the first piece's dP/dt at t0.",
            }],
            ..base
        },
        MethodName::CubicSpline => MethodInfo {
            continuity: "C2",
            degree: "3",
            description: "The interpolating cubic spline (as scipy's CubicSpline).",
            params: vec![ParamInfo {
                name: "bc",
                kind: "\"not_a_knot\" | \"natural\" | \"periodic\" | {\"clamped\": [s0, s1]}",
                default: json!("not_a_knot"),
                description: "End conditions. periodic needs the last value equal to the first; clamped gives dP/dt at both ends (numbers or per-dimension arrays).",
            }],
            ..base
        },
        MethodName::MonotoneCubic => MethodInfo {
            continuity: "C1",
            degree: "3",
            description: "Shape-preserving cubic Hermite: no overshoot on monotone data (akima and makima may overshoot slightly).",
            params: vec![ParamInfo {
                name: "variant",
                kind: "\"pchip\" | \"fritsch_carlson\" | \"steffen\" | \"akima\" | \"makima\"",
                default: json!("pchip"),
                description: "pchip: scipy's PchipInterpolator (Fritsch-Butland); fritsch_carlson: 1980; steffen: 1990; akima, makima: scipy's Akima1DInterpolator.",
            }],
            ..base
        },
    }
}
