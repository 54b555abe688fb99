//! Serving a request without HTTP: validate it, build the curve, sample it or
//! report its pieces. Every failure is an [`Error`] with a pointer.

pub mod keys;
pub mod methods;
pub mod transform;

use std::time::Instant;

use crate::api::{
    BasisName, CoefficientsRequest, ExtrapolateName, Keyframe, MethodName, SampleRequest,
    SamplesSpec, SegmentOut, TransformSpec, VariableName,
};
use crate::curve::sampling::{self, EvaluateError, Extrapolate, SampleSet};
use crate::curve::transform::Transformed;
use crate::curve::{Order, Variable};
use crate::error::Error;
use methods::Built;

/// Limits on what one request may ask for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Limits {
    pub max_keyframes: usize,
    pub max_samples: usize,
}

impl Default for Limits {
    fn default() -> Self {
        Self {
            max_keyframes: 100_000,
            max_samples: 1_000_000,
        }
    }
}

/// The sample count when the request gives no `samples`.
pub const DEFAULT_COUNT: u64 = 100;
/// The frame rate when `samples` has a `duration` but no `fps`.
pub const DEFAULT_FPS: f64 = 24.0;

/// When a computation must give up, and the limit to report then.
#[derive(Debug, Clone, Copy)]
pub struct Deadline {
    pub at: Instant,
    pub limit_ms: u64,
}

impl Deadline {
    /// No practical limit (for library use and tests).
    pub fn none() -> Self {
        Self {
            at: Instant::now() + std::time::Duration::from_secs(86_400 * 365),
            limit_ms: u64::MAX,
        }
    }
}

/// A sampled curve, ready to be written in any representation.
#[derive(Debug)]
pub struct Sampled {
    pub method: &'static str,
    pub domain: [f64; 2],
    pub samples: SampleSet,
    pub continuity: Option<Vec<&'static str>>,
}

/// Builds the request's curve and applies its transform.
fn build(
    method: MethodName,
    params: Option<serde_json::Map<String, serde_json::Value>>,
    keyframes: &[Keyframe],
    transform: Option<&TransformSpec>,
    limits: &Limits,
) -> Result<Built, Error> {
    let mut built = methods::build(method, params, keyframes, limits)?;
    if let Some(spec) = transform {
        let map = transform::affine(spec, built.curve.dimension())?;
        built.curve = Box::new(Transformed::new(built.curve, map));
    }
    Ok(built)
}

/// Serves `/v1/sample`.
pub fn sample(req: SampleRequest, limits: &Limits, deadline: Deadline) -> Result<Sampled, Error> {
    let Built {
        curve, continuity, ..
    } = build(
        req.method,
        req.params,
        &req.keyframes,
        req.transform.as_ref(),
        limits,
    )?;
    let order = match req.derivatives {
        0 => Order::Value,
        1 => Order::First,
        2 => Order::Second,
        n => {
            return Err(Error::unprocessable(
                "/derivatives",
                format!("derivatives must be 0, 1 or 2, got {n}"),
            ));
        }
    };
    let spec = req.samples.unwrap_or_default();
    let (ts, outside_pointer) = grid(&spec, curve.domain(), limits)?;
    let extrapolate = match req.extrapolate {
        ExtrapolateName::Clamp => Extrapolate::Clamp,
        ExtrapolateName::Extend => Extrapolate::Extend,
        ExtrapolateName::Periodic => Extrapolate::Periodic,
        ExtrapolateName::Error => Extrapolate::Error,
    };
    let domain = curve.domain();
    let samples = sampling::evaluate(curve.as_ref(), ts, order, extrapolate, deadline.at).map_err(
        |e| match e {
            EvaluateError::TimedOut => Error::Timeout {
                limit_ms: deadline.limit_ms,
            },
            EvaluateError::Outside(i) => {
                let pointer = match outside_pointer {
                    OutsidePointer::Explicit => format!("/samples/t/{i}"),
                    OutsidePointer::Field(f) => f.to_string(),
                };
                Error::unprocessable(
                    pointer,
                    format!(
                        "sample {i} lies outside the domain [{}, {}] and extrapolate is \"error\"",
                        domain[0], domain[1]
                    ),
                )
            }
        },
    )?;
    if let Some(i) = samples.first_non_finite() {
        return Err(Error::unprocessable(
            "/keyframes",
            format!(
                "the curve is not finite in f64 at t = {} (sample {i}): the inputs are too large or too close together",
                samples.t[i]
            ),
        ));
    }
    Ok(Sampled {
        method: req.method.as_str(),
        domain,
        samples,
        continuity,
    })
}

/// Where an out-of-domain sample's error points.
enum OutsidePointer {
    /// At the sample itself, `/samples/t/<i>`.
    Explicit,
    /// At the field that made the grid reach past the domain.
    Field(&'static str),
}

/// The parameters a `samples` spec asks for, checked against the limit
/// before anything is allocated.
fn grid(
    spec: &SamplesSpec,
    [a, b]: [f64; 2],
    limits: &Limits,
) -> Result<(Vec<f64>, OutsidePointer), Error> {
    let fps_mode = spec.fps.is_some() || spec.duration.is_some();
    let modes = [
        spec.count.is_some(),
        fps_mode,
        spec.step.is_some(),
        spec.t.is_some(),
    ];
    let given = modes.iter().filter(|&&m| m).count();
    if given > 1 {
        return Err(Error::schema(
            "/samples",
            "give exactly one of count, fps (with optional duration), step or t",
        ));
    }
    let max = limits.max_samples;
    let check = |n: f64, pointer: &str| {
        if n > max as f64 {
            Err(Error::too_large(
                pointer,
                format!("{n} samples exceed the limit of {max}"),
            ))
        } else {
            Ok(n as usize)
        }
    };
    if let Some(ts) = &spec.t {
        if ts.is_empty() {
            return Err(Error::unprocessable("/samples/t", "give at least one t"));
        }
        check(ts.len() as f64, "/samples/t")?;
        return Ok((ts.clone(), OutsidePointer::Explicit));
    }
    if let Some(h) = spec.step {
        if h <= 0.0 {
            return Err(Error::unprocessable(
                "/samples/step",
                "step must be positive",
            ));
        }
        let len = check(sampling::regular_grid_len(b - a, h) + 1.0, "/samples/step")? - 1;
        let ts = sampling::regular_grid(a, len, Some(b), |k| k as f64 * h);
        return Ok((ts, OutsidePointer::Field("/samples/step")));
    }
    if fps_mode {
        let fps = spec.fps.unwrap_or(DEFAULT_FPS);
        if fps <= 0.0 {
            return Err(Error::unprocessable("/samples/fps", "fps must be positive"));
        }
        let duration = spec.duration.unwrap_or(b - a);
        if duration < 0.0 {
            return Err(Error::unprocessable(
                "/samples/duration",
                "duration must not be negative",
            ));
        }
        let len = check(
            sampling::regular_grid_len(duration, 1.0 / fps) + 1.0,
            "/samples/fps",
        )? - 1;
        let end = if spec.duration.is_none() {
            Some(b)
        } else {
            None
        };
        let ts = sampling::regular_grid(a, len, end, |k| k as f64 / fps);
        return Ok((ts, OutsidePointer::Field("/samples/duration")));
    }
    let count = spec.count.unwrap_or(DEFAULT_COUNT);
    if count < 2 {
        return Err(Error::unprocessable(
            "/samples/count",
            "count must be at least 2",
        ));
    }
    let count = check(count as f64, "/samples/count")?;
    Ok((
        sampling::count_grid(a, b, count),
        OutsidePointer::Field("/samples/count"),
    ))
}

/// A curve's pieces, as `/v1/coefficients` reports them.
#[derive(Debug)]
pub struct Coefficients {
    pub method: &'static str,
    pub dimension: usize,
    pub variable: &'static str,
    pub bernstein: bool,
    pub segments: Vec<SegmentOut>,
    pub continuity: Option<Vec<&'static str>>,
}

/// Serves `/v1/coefficients`.
pub fn coefficients(req: CoefficientsRequest, limits: &Limits) -> Result<Coefficients, Error> {
    let bernstein = req.basis == BasisName::Bernstein;
    if bernstein && req.variable != VariableName::Local {
        return Err(Error::unprocessable(
            "/variable",
            "the bernstein basis is defined in the local variable only",
        ));
    }
    let Built {
        curve,
        continuity,
        rational,
    } = build(
        req.method,
        req.params,
        &req.keyframes,
        req.transform.as_ref(),
        limits,
    )?;
    if rational {
        return Err(Error::unprocessable(
            "/params/weights",
            "a weighted (NURBS) curve is rational: its pieces are not polynomials; sample it instead",
        ));
    }
    let (variable, name) = match req.variable {
        VariableName::Local => (Variable::Local, "local"),
        VariableName::Shifted => (Variable::Shifted, "shifted"),
        VariableName::Global => (Variable::Global, "global"),
    };
    let breaks = curve.breaks();
    let mut segments = Vec::with_capacity(curve.segment_count());
    for i in 0..curve.segment_count() {
        let mut coefficients = if bernstein {
            curve.bernstein(i)
        } else {
            curve.polynomial(i, variable)
        };
        if coefficients.iter().flatten().any(|c| !c.is_finite()) {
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
            degree: curve.degree(),
            coefficients,
        });
    }
    Ok(Coefficients {
        method: req.method.as_str(),
        dimension: curve.dimension(),
        variable: name,
        bernstein,
        segments,
        continuity,
    })
}
