//! Serving a request without HTTP: validate it, build the curve, sample it or
//! report its pieces. Every failure is an [`Error`] with a pointer.

pub mod camera;
pub mod catalogue;
pub mod gltf;
pub mod plan;
pub mod query;
pub mod timing;
pub mod transform;

use crate::api::{Basis, CoefficientsRequest, CurveSpec, SampleRequest, SegmentOut};
use crate::curve::sampling::{Extrapolate, SampleSet};
use crate::curve::transform::{Affine, Transformed};
use crate::curve::{SegmentForm, Variable};
use crate::error::Error;
use crate::limits::{Deadline, Limits};
use crate::method::{self, Built, Context};
pub use plan::SamplePlan;

/// The sample count when the request gives no `samples`.
pub const DEFAULT_COUNT: u64 = 100;
/// The frame rate when `samples` has a `duration` but no `fps`.
pub const DEFAULT_FPS: f64 = 24.0;

/// A sampled curve, ready to be written in any representation.
#[derive(Debug)]
pub struct Sampled {
    pub method: &'static str,
    pub domain: [f64; 2],
    pub samples: SampleSet,
    pub continuity: Option<Vec<&'static str>>,
    /// The curve's length, when arc length was asked for (the per-sample
    /// distances are `samples.arc_length`).
    pub arc_length: Option<f64>,
}

/// Builds the curve `spec` describes and applies its transform (returned
/// too). `default_domain` is the parameter range of control points whose
/// params give none (default [0, 1]); `extrapolate` is how the curve will be
/// sampled beyond its keys (a method may shape its ends by it).
fn build(
    spec: CurveSpec,
    limits: &Limits,
    default_domain: Option<[f64; 2]>,
    extrapolate: Extrapolate,
) -> Result<(&'static str, Built, Option<Affine>), Error> {
    let method = method::find(spec.method, "/method")?;
    let context = Context {
        limits,
        default_domain,
        extrapolate,
    };
    let mut built = method.build(spec.params, spec.keyframes, context)?;
    let map = match spec.transform {
        Some(spec) => {
            let map = transform::affine(spec, built.curve.dimension())?;
            built.curve = Box::new(Transformed::new(built.curve, map));
            Some(map)
        }
        None => None,
    };
    Ok((method.name(), built, map))
}

/// Serves `/v1/sample` in one go.
pub fn sample(req: SampleRequest, limits: &Limits, deadline: Deadline) -> Result<Sampled, Error> {
    SamplePlan::new(req, limits, deadline)?.run()
}

/// A curve's pieces, as `/v1/coefficients` reports them.
#[derive(Debug)]
pub struct Coefficients {
    pub method: &'static str,
    pub dimension: usize,
    pub variable: Variable,
    pub bernstein: bool,
    pub segments: Vec<SegmentOut>,
    pub continuity: Option<Vec<&'static str>>,
}

/// Serves `/v1/coefficients`.
pub fn coefficients(req: CoefficientsRequest, limits: &Limits) -> Result<Coefficients, Error> {
    let bernstein = req.basis == Basis::Bernstein;
    if bernstein && req.variable != Variable::Local {
        return Err(Error::unprocessable(
            "/variable",
            "the bernstein basis is defined in the local variable only",
        ));
    }
    // Coefficients describe the curve as `/v1/sample` draws it by default.
    let (method, built, _) = build(req.curve(), limits, None, Extrapolate::default())?;
    let Built {
        curve,
        continuity,
        rational,
    } = built;
    if rational {
        return Err(Error::unprocessable(
            "/params/weights",
            "a weighted (NURBS) curve is rational: its pieces are not polynomials; sample it instead",
        ));
    }
    let variable = req.variable;
    let breaks = curve.breaks();
    let mut segments = Vec::with_capacity(curve.segment_count());
    for i in 0..curve.segment_count() {
        let mut times = None;
        match curve.form(i) {
            SegmentForm::Polynomial => {}
            SegmentForm::TimeValueBezier(_) if !bernstein => {
                return Err(Error::unprocessable(
                    "/basis",
                    format!(
                        "segment {i} is a cubic Bezier in (time, value), not a polynomial in t: ask basis \"bernstein\" for its control points (times and values)"
                    ),
                ));
            }
            SegmentForm::TimeValueBezier(x) => {
                times = Some(x.iter().map(|x| x.to_vec()).collect::<Vec<_>>());
            }
            SegmentForm::Other(why) => {
                return Err(Error::unprocessable(
                    format!("/keyframes/{i}"),
                    format!("segment {i} {why}"),
                ));
            }
        }
        let mut coefficients = if bernstein {
            curve.bernstein(i)
        } else {
            curve.polynomial(i, variable)
        };
        let finite = |c: &[Vec<f64>]| c.iter().flatten().all(|c| c.is_finite());
        if !finite(&coefficients) || !times.as_deref().is_none_or(finite) {
            return Err(Error::unprocessable(
                "/keyframes",
                format!(
                    "the coefficients of segment {i} are not finite in f64: the inputs are too large"
                ),
            ));
        }
        if !bernstein {
            coefficients.iter_mut().for_each(|c| c.reverse());
        }
        segments.push(SegmentOut {
            interval: [breaks[i], breaks[i + 1]],
            degree: curve.segment_degree(i),
            coefficients,
            times,
        });
    }
    Ok(Coefficients {
        method,
        dimension: curve.dimension(),
        variable,
        bernstein,
        segments,
        continuity,
    })
}
