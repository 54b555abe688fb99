//! From a method name, its params and keyframes to a curve; and the catalogue
//! that `GET /v1/methods` lists.

use serde_json::{Map, Value, json};

use crate::api::{
    AutoHandlesName, BezierParams, BoundaryConditionName, BsplineParams, CatmullRomParams,
    CompositeBezierParams, CubicSplineParams, EndsName, Keyframe, KnotsName, KnotsSpec,
    KochanekBartelsParams, MethodInfo, MethodName, MonotoneParams, MonotoneVariantName, NoParams,
    ParamInfo, QuadraticParams, QuadraticStartName, StepParams, StepPositionName, Vector, parse,
};
use crate::curve::bezier::{BezierSpline, MAX_POINTS as BEZIER_MAX_POINTS};
use crate::curve::bspline::{BSplineCurve, KnotVector};
use crate::curve::catmull_rom::{CatmullRomEnds, CatmullRomOptions, catmull_rom};
use crate::curve::composite_bezier::{AutoHandles, Handle, KeyHandles, composite_bezier};
use crate::curve::cubic_spline::{BoundaryCondition, cubic_spline};
use crate::curve::kochanek_bartels::{Tcb, kochanek_bartels};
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

/// A curve built from a request, with what its method reports besides.
pub struct Built {
    pub curve: Box<dyn Curve>,
    /// `composite_bezier`: continuity at each interior key.
    pub continuity: Option<Vec<&'static str>>,
    /// Rational (weighted B-spline): its pieces are not polynomials.
    pub rational: bool,
}

impl Built {
    fn plain(curve: Box<dyn Curve>) -> Self {
        Self {
            curve,
            continuity: None,
            rational: false,
        }
    }
}

/// Builds the curve a request describes.
pub fn build(
    method: MethodName,
    raw_params: Option<Map<String, Value>>,
    keyframes: &[Keyframe],
    limits: &Limits,
) -> Result<Built, Error> {
    let name = method.as_str();
    let plain = KeyFields::PLAIN;
    let curve: Box<dyn Curve> = match method {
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
            let fields = KeyFields {
                tangents: true,
                ..KeyFields::PLAIN
            };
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
        MethodName::CatmullRom => {
            let p: CatmullRomParams = params(raw_params)?;
            let k = keys::validate(keyframes, limits, name, 2, None, plain)?;
            if let Some(a) = p.alpha.filter(|a| !(0.0..=1.0).contains(a)) {
                return Err(Error::unprocessable(
                    "/params/alpha",
                    format!("alpha must be in [0, 1], got {a}"),
                ));
            }
            unit_interval(p.tension, "/params/tension")?;
            if p.closed {
                closed_keys(&k, "closed")?;
            }
            let options = CatmullRomOptions {
                alpha: p.alpha,
                tension: p.tension,
                closed: p.closed,
                ends: match p.ends {
                    EndsName::Reflect => CatmullRomEnds::Reflect,
                    EndsName::Clamp => CatmullRomEnds::Clamp,
                },
            };
            Box::new(catmull_rom(&k.times, &k.values, k.dim, options))
        }
        MethodName::KochanekBartels => {
            let p: KochanekBartelsParams = params(raw_params)?;
            let fields = KeyFields {
                tcb: true,
                ..KeyFields::PLAIN
            };
            let k = keys::validate(keyframes, limits, name, 2, None, fields)?;
            for (value, field) in [
                (p.tension, "tension"),
                (p.continuity, "continuity"),
                (p.bias, "bias"),
            ] {
                signed_unit(value, &format!("/params/{field}"))?;
            }
            let tcb = keyframes
                .iter()
                .enumerate()
                .map(|(i, key)| match key.tcb {
                    None => Ok(Tcb {
                        tension: p.tension,
                        continuity: p.continuity,
                        bias: p.bias,
                    }),
                    Some([t, c, b]) => {
                        for (j, v) in [t, c, b].into_iter().enumerate() {
                            signed_unit(v, &format!("/keyframes/{i}/tcb/{j}"))?;
                        }
                        Ok(Tcb {
                            tension: t,
                            continuity: c,
                            bias: b,
                        })
                    }
                })
                .collect::<Result<Vec<_>, Error>>()?;
            Box::new(kochanek_bartels(&k.times, &k.values, k.dim, &tcb))
        }
        MethodName::Bezier => {
            let p: BezierParams = params(raw_params)?;
            let k = keys::validate(
                keyframes,
                limits,
                name,
                2,
                Some(BEZIER_MAX_POINTS),
                KeyFields::CONTROL_POINTS,
            )?;
            let domain = domain(p.domain)?;
            let curve = BezierSpline::single(k.values, k.dim, domain);
            match p.split_at {
                None => Box::new(curve),
                Some(u) if u > 0.0 && u < 1.0 => Box::new(curve.split_segment(0, u)),
                Some(u) => {
                    return Err(Error::unprocessable(
                        "/params/split_at",
                        format!("split_at is a local parameter strictly between 0 and 1, got {u}"),
                    ));
                }
            }
        }
        MethodName::CompositeBezier => {
            let p: CompositeBezierParams = params(raw_params)?;
            let fields = KeyFields {
                tangents: true,
                handles: true,
                ..KeyFields::PLAIN
            };
            let k = keys::validate(keyframes, limits, name, 2, None, fields)?;
            let handles = composite_handles(keyframes, k.dim)?;
            let rule = match p.auto {
                AutoHandlesName::Smooth => AutoHandles::Smooth,
                AutoHandlesName::Clamped => AutoHandles::Clamped,
            };
            let (curve, joins) = composite_bezier(&k.times, &k.values, k.dim, &handles, rule);
            return Ok(Built {
                curve: Box::new(curve),
                continuity: Some(joins.iter().map(|c| c.as_str()).collect()),
                rational: false,
            });
        }
        MethodName::Bspline => {
            let p: BsplineParams = params(raw_params)?;
            return bspline(p, keyframes, limits);
        }
    };
    Ok(Built::plain(curve))
}

/// A number in [0, 1].
fn unit_interval(x: f64, pointer: &str) -> Result<(), Error> {
    if (0.0..=1.0).contains(&x) {
        Ok(())
    } else {
        Err(Error::unprocessable(
            pointer,
            format!("must be in [0, 1], got {x}"),
        ))
    }
}

/// A number in [-1, 1].
fn signed_unit(x: f64, pointer: &str) -> Result<(), Error> {
    if (-1.0..=1.0).contains(&x) {
        Ok(())
    } else {
        Err(Error::unprocessable(
            pointer,
            format!("must be in [-1, 1], got {x}"),
        ))
    }
}

/// A closed curve needs at least three keys, the last repeating the first.
fn closed_keys(k: &keys::Keys, what: &str) -> Result<(), Error> {
    if k.values.len() < 3 {
        return Err(Error::unprocessable(
            "/keyframes",
            format!("{what} needs at least 3 keyframes (the last repeating the first)"),
        ));
    }
    keys::check_closed(k, what)
}

/// `params.domain`, default [0, 1].
fn domain(d: Option<[f64; 2]>) -> Result<[f64; 2], Error> {
    match d {
        None => Ok([0.0, 1.0]),
        Some([a, b]) if a < b && (b - a).is_finite() => Ok([a, b]),
        Some([a, b]) => Err(Error::unprocessable(
            "/params/domain",
            format!("domain must be [a, b] with a < b, got [{a}, {b}]"),
        )),
    }
}

/// Handles of every key of a composite Bezier path.
fn composite_handles(keyframes: &[Keyframe], dim: usize) -> Result<Vec<KeyHandles>, Error> {
    let side = |i: usize,
                tangent: &Option<Vector>,
                side_tangent: &Option<Vector>,
                handle: &Option<Vector>,
                names: (&str, &str)|
     -> Result<Handle, Error> {
        let at = |name: &str| format!("/keyframes/{i}/{name}");
        let tangent = match (tangent, side_tangent) {
            (Some(_), Some(_)) => {
                return Err(Error::unprocessable(
                    at("tangent"),
                    format!("give tangent or {}, not both", names.0),
                ));
            }
            (Some(t), None) => Some((t, "tangent")),
            (None, Some(t)) => Some((t, names.0)),
            (None, None) => None,
        };
        match (tangent, handle) {
            (Some(_), Some(_)) => Err(Error::unprocessable(
                at(names.1),
                format!(
                    "give a tangent or {}, not both, on one side of a key",
                    names.1
                ),
            )),
            (Some((t, name)), None) => Ok(Handle::Tangent(keys::per_dimension(t, dim, at(name))?)),
            (None, Some(h)) => {
                if h.len != dim {
                    return Err(Error::unprocessable(
                        at(names.1),
                        format!("a handle is a position of dimension {dim}"),
                    ));
                }
                Ok(Handle::Position(h.data))
            }
            (None, None) => Ok(Handle::Auto),
        }
    };
    keyframes
        .iter()
        .enumerate()
        .map(|(i, key)| {
            Ok(KeyHandles {
                arriving: side(
                    i,
                    &key.tangent,
                    &key.in_tangent,
                    &key.in_handle,
                    ("in_tangent", "in_handle"),
                )?,
                leaving: side(
                    i,
                    &key.tangent,
                    &key.out_tangent,
                    &key.out_handle,
                    ("out_tangent", "out_handle"),
                )?,
            })
        })
        .collect()
}

/// The largest B-spline degree accepted.
pub const BSPLINE_MAX_DEGREE: u64 = 10;

fn bspline(p: BsplineParams, keyframes: &[Keyframe], limits: &Limits) -> Result<Built, Error> {
    let degree = p.degree.unwrap_or(3);
    if !(1..=BSPLINE_MAX_DEGREE).contains(&degree) {
        return Err(Error::unprocessable(
            "/params/degree",
            format!("degree must be 1 to {BSPLINE_MAX_DEGREE}, got {degree}"),
        ));
    }
    let degree = degree as usize;
    let k = keys::validate(
        keyframes,
        limits,
        "bspline",
        degree + 1,
        None,
        KeyFields::CONTROL_POINTS,
    )
    .map_err(|e| match e {
        Error::Unprocessable { detail, pointer } if pointer.as_deref() == Some("/keyframes") => {
            Error::Unprocessable {
                detail: format!("{detail} (degree {degree} needs degree + 1)"),
                pointer,
            }
        }
        other => other,
    })?;
    let n = k.values.len();
    if let Some(w) = &p.weights {
        if w.len() != n {
            return Err(Error::unprocessable(
                "/params/weights",
                format!("give one weight per control point ({n}), got {}", w.len()),
            ));
        }
        if let Some(i) = w.iter().position(|&x| x <= 0.0) {
            return Err(Error::unprocessable(
                format!("/params/weights/{i}"),
                "weights must be positive",
            ));
        }
    }
    let (points, weights, knots) = if p.closed {
        if p.knots.is_some() {
            return Err(Error::unprocessable(
                "/params/knots",
                "a closed B-spline uses periodic uniform knots; leave knots out",
            ));
        }
        // The control polygon wraps: P_0..P_{n-1}, P_0..P_{p-1}; uniform knots (i - p)/n.
        let wrap = |i: usize| i % n;
        let points: Vec<_> = (0..n + degree).map(|i| k.values[wrap(i)]).collect();
        let weights = p
            .weights
            .as_ref()
            .map(|w| (0..n + degree).map(|i| w[wrap(i)]).collect::<Vec<_>>());
        let knots = KnotVector {
            knots: (0..=n + 2 * degree)
                .map(|i| (i as f64 - degree as f64) / n as f64)
                .collect(),
            degree,
        };
        (points, weights, knots)
    } else {
        let knots = match &p.knots {
            None | Some(KnotsSpec::Named(KnotsName::Clamped)) => KnotVector::clamped(n, degree),
            Some(KnotsSpec::Named(KnotsName::Uniform)) => KnotVector::uniform(n, degree),
            Some(KnotsSpec::Explicit(u)) => explicit_knots(u, n, degree)?,
        };
        (k.values.clone(), p.weights.clone(), knots)
    };
    // Explicit knots keep their own parameter range unless a domain is given.
    let t_domain = match (p.domain, &p.knots) {
        (None, Some(KnotsSpec::Explicit(_))) => knots.domain(),
        (d, _) => domain(d)?,
    };
    let curve = BSplineCurve::new(&points, weights.as_deref(), k.dim, knots, t_domain);
    Ok(Built {
        rational: curve.is_rational(),
        curve: Box::new(curve),
        continuity: None,
    })
}

fn explicit_knots(u: &[f64], n: usize, p: usize) -> Result<KnotVector, Error> {
    if u.len() != n + p + 1 {
        return Err(Error::unprocessable(
            "/params/knots",
            format!(
                "{n} control points of degree {p} need {} knots, got {}",
                n + p + 1,
                u.len()
            ),
        ));
    }
    if let Some(i) = (1..u.len()).find(|&i| u[i] < u[i - 1]) {
        return Err(Error::unprocessable(
            format!("/params/knots/{i}"),
            "knots must not decrease",
        ));
    }
    let mut run = 1;
    for i in 1..u.len() {
        run = if u[i] == u[i - 1] { run + 1 } else { 1 };
        if run > p + 1 {
            return Err(Error::unprocessable(
                format!("/params/knots/{i}"),
                format!("a knot may repeat at most degree + 1 = {} times", p + 1),
            ));
        }
    }
    let knots = KnotVector {
        knots: u.to_vec(),
        degree: p,
    };
    let [a, b] = knots.domain();
    if a >= b || !(b - a).is_finite() {
        return Err(Error::unprocessable(
            "/params/knots",
            format!("the curve's domain [knots[{p}], knots[{n}]] = [{a}, {b}] is empty"),
        ));
    }
    Ok(knots)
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
        MethodName::CatmullRom => MethodInfo {
            continuity: "C1 (with alpha: C1 as a shape)",
            degree: "3",
            description: "Barry-Goldman (non-uniform) Catmull-Rom through the keys; tangents (P[i+1] - P[i-1]) / 2 on even spacing.",
            params: vec![
                param(
                    "alpha",
                    "number in [0, 1] | absent",
                    Value::Null,
                    "absent: knots at the keyframe times; 0 uniform, 0.5 centripetal, 1 chordal (knots spaced |P[i+1] - P[i]|^alpha, each segment re-timed onto its keys' times).",
                ),
                param(
                    "tension",
                    "number in [0, 1]",
                    json!(0.0),
                    "scales every tangent by (1 - tension).",
                ),
                param(
                    "closed",
                    "boolean",
                    json!(false),
                    "the last key repeats the first; the curve is C1 across the join.",
                ),
                param(
                    "ends",
                    "\"reflect\" | \"clamp\"",
                    json!("reflect"),
                    "phantom end points: reflected (2 P0 - P1) or the end points themselves.",
                ),
            ],
            ..base
        },
        MethodName::KochanekBartels => MethodInfo {
            continuity: "C1 when continuity is 0",
            degree: "3",
            description: "Kochanek-Bartels (TCB) spline; a key's tcb [t, c, b] overrides the params.",
            keyframe_fields: vec!["t", "value", "tcb"],
            params: vec![
                param(
                    "tension",
                    "number in [-1, 1]",
                    json!(0.0),
                    "tighter (1) or rounder (-1) turns.",
                ),
                param(
                    "continuity",
                    "number in [-1, 1]",
                    json!(0.0),
                    "0 keeps C1; other values make corners.",
                ),
                param(
                    "bias",
                    "number in [-1, 1]",
                    json!(0.0),
                    "overshoot (1) or undershoot (-1) the key.",
                ),
            ],
            ..base
        },
        MethodName::Bezier => MethodInfo {
            kind: "approximating",
            continuity: "C-infinity",
            degree: "keys - 1",
            description: "One Bezier curve on the control points (de Casteljau); passes through the first and last.",
            max_keys: Some(BEZIER_MAX_POINTS),
            needs_t: false,
            keyframe_fields: vec!["value"],
            params: vec![
                param(
                    "domain",
                    "[a, b]",
                    json!([0.0, 1.0]),
                    "the parameter range the curve is drawn over.",
                ),
                param(
                    "split_at",
                    "number in (0, 1)",
                    Value::Null,
                    "split the curve at this local parameter into two segments (their control points from /v1/coefficients with basis bernstein).",
                ),
            ],
            ..base
        },
        MethodName::CompositeBezier => MethodInfo {
            continuity: "C0, G1 or C1 per join (reported as continuity)",
            degree: "3",
            description: "Cubic Bezier pieces through the keys with handles from tangents (dP/dt), absolute handles, or automatic.",
            keyframe_fields: vec![
                "t",
                "value",
                "tangent",
                "in_tangent",
                "out_tangent",
                "in_handle",
                "out_handle",
            ],
            params: vec![param(
                "auto",
                "\"smooth\" | \"clamped\"",
                json!("smooth"),
                "missing handles: smooth (C1, Catmull-Rom-like) or clamped (flat at extrema, never overshooting).",
            )],
            ..base
        },
        MethodName::Bspline => MethodInfo {
            kind: "approximating",
            continuity: "C(degree - 1) at simple knots",
            degree: "degree",
            description: "B-spline (de Boor) or NURBS with weights; clamped ones pass through the first and last control point.",
            min_keys: 4,
            needs_t: false,
            keyframe_fields: vec!["value"],
            params: vec![
                param(
                    "degree",
                    "integer 1..=10",
                    json!(3),
                    "polynomial degree; needs degree + 1 control points.",
                ),
                param(
                    "knots",
                    "\"clamped\" | \"uniform\" | [numbers]",
                    json!("clamped"),
                    "knot vector; explicit ones have n + degree + 1 non-decreasing numbers.",
                ),
                param(
                    "weights",
                    "[positive numbers]",
                    Value::Null,
                    "one per control point: a rational (NURBS) curve.",
                ),
                param(
                    "closed",
                    "boolean",
                    json!(false),
                    "periodic: the control polygon wraps (the first point is not repeated).",
                ),
                param(
                    "domain",
                    "[a, b]",
                    json!([0.0, 1.0]),
                    "the parameter range the knot domain maps onto.",
                ),
            ],
            ..base
        },
    }
}

fn param(
    name: &'static str,
    kind: &'static str,
    default: Value,
    description: &'static str,
) -> ParamInfo {
    ParamInfo {
        name,
        kind,
        default,
        description,
    }
}
