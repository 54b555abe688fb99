//! `bspline`: B-splines and NURBS (Cox–de Boor), with clamped, uniform or
//! explicit knots, weights, and closed (periodic) control polygons (maths:
//! [`crate::curve::bspline`]).

use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

use super::keys::check_closed;
use super::{About, Built, Degree, Fitting, Input, KeyRule, Kind, Method};
use crate::api::{integer, present};
use crate::curve::bspline::{BSplineCurve, KnotRule, KnotVector};
use crate::error::Error;

pub struct Bspline;

/// The largest degree accepted.
const MAX_DEGREE: u64 = 10;

fn default_degree() -> u64 {
    3
}

/// `params.knots`: a named rule or the full knot vector.
#[derive(Debug, Clone, PartialEq, Deserialize, Serialize, JsonSchema)]
#[serde(
    untagged,
    expecting = "knots is \"clamped\", \"uniform\" or an array of numbers"
)]
pub enum Knots {
    Named(KnotRule),
    /// n + degree + 1 non-decreasing numbers, none repeated more than degree + 1 times.
    Explicit(Vec<f64>),
}

/// Params of `bspline`.
#[derive(Debug, Clone, Deserialize, Serialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct BsplineParams {
    /// Polynomial degree; needs degree + 1 control points.
    #[serde(default = "default_degree", deserialize_with = "integer")]
    #[schemars(range(min = 1, max = 10))]
    pub degree: u64,
    /// The knot vector (default "clamped"; not with closed).
    #[serde(
        default,
        deserialize_with = "present",
        skip_serializing_if = "Option::is_none"
    )]
    #[schemars(extend("default" = "clamped"))]
    pub knots: Option<Knots>,
    /// One positive weight per control point: a rational (NURBS) curve.
    #[serde(
        default,
        deserialize_with = "present",
        skip_serializing_if = "Option::is_none"
    )]
    #[schemars(extend("items" = {"type": "number", "exclusiveMinimum": 0}))]
    pub weights: Option<Vec<f64>>,
    /// Periodic: the control polygon wraps around (uniform knots). As for
    /// every closed curve, the keys go once around and end where they
    /// started; the repeated point is dropped before the polygon wraps.
    #[serde(default)]
    pub closed: bool,
    /// The parameter range the knot domain maps onto (default [0, 1]; with
    /// explicit knots, their own [knots[degree], knots[n]]).
    #[serde(
        default,
        deserialize_with = "present",
        skip_serializing_if = "Option::is_none"
    )]
    pub domain: Option<[f64; 2]>,
}

impl Default for BsplineParams {
    fn default() -> Self {
        Self {
            degree: default_degree(),
            knots: None,
            weights: None,
            closed: false,
            domain: None,
        }
    }
}

impl Method for Bspline {
    const NAME: &'static str = "bspline";
    const ABOUT: About = About {
        kind: Kind::Approximating,
        continuity: "C(degree - 1) at simple knots",
        degree: Degree::Param("degree"),
        description: "B-spline (Cox-de Boor basis) or NURBS with weights; clamped ones pass through the first and last control point.",
        min_keys_rule: "degree + 1 (closed: degree + 2, the first point repeated at the end)",
    };
    type Params = BsplineParams;
    const FITTING: Option<Fitting> = Some(Fitting::ControlPoints);

    fn keys(p: &BsplineParams) -> Result<KeyRule, Error> {
        let degree = p.degree;
        if !(1..=MAX_DEGREE).contains(&degree) {
            return Err(Error::unprocessable(
                "/params/degree",
                format!("degree must be 1 to {MAX_DEGREE}, got {degree}"),
            ));
        }
        let degree = degree as usize;
        Ok(if p.closed {
            KeyRule {
                why_min: Some(format!(
                    "closed, degree {degree} needs degree + 1 points and the first repeated at the end"
                )),
                ..KeyRule::control_points(degree + 2)
            }
        } else {
            KeyRule {
                why_min: Some(format!("degree {degree} needs degree + 1")),
                ..KeyRule::control_points(degree + 1)
            }
        })
    }

    fn build(p: BsplineParams, input: &Input) -> Result<Built, Error> {
        let degree = p.degree as usize;
        let values = input.values();
        let n = values.len();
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
            check_closed(&input.keys, "closed")?;
            if let Some(w) = p.weights.as_ref().filter(|w| w[n - 1] != w[0]) {
                return Err(Error::unprocessable(
                    format!("/params/weights/{}", n - 1),
                    format!(
                        "closed: the last key repeats the first, and so must its weight ({:?} is not {:?})",
                        w[n - 1],
                        w[0]
                    ),
                ));
            }
            // The repeated point is dropped; the control polygon wraps:
            // P_0..P_{n-1}, P_0..P_{p-1}; uniform knots (i - p)/n.
            let n = n - 1;
            let wrap = |i: usize| i % n;
            let points: Vec<_> = (0..n + degree).map(|i| values[wrap(i)]).collect();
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
                None | Some(Knots::Named(KnotRule::Clamped)) => KnotVector::clamped(n, degree),
                Some(Knots::Named(KnotRule::Uniform)) => KnotVector::uniform(n, degree),
                Some(Knots::Explicit(u)) => explicit_knots(u, n, degree)?,
            };
            (values.to_vec(), p.weights.clone(), knots)
        };
        // Explicit knots keep their own parameter range unless a domain is given.
        let t_domain = match (p.domain, &p.knots) {
            (None, Some(Knots::Explicit(_))) => knots.domain(),
            (d, _) => input.domain(d)?,
        };
        let curve = BSplineCurve::new(&points, weights.as_deref(), input.dim(), knots, t_domain);
        Ok(Built {
            rational: curve.is_rational(),
            curve: Box::new(curve),
            continuity: None,
        })
    }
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
            format!("the curve's domain [knots[{p}], knots[{n}]] = [{a:?}, {b:?}] is empty"),
        ));
    }
    Ok(knots)
}
