//! Serving a request without HTTP: validate it, build the curve, sample it or
//! report its pieces. Every failure is an [`Error`] with a pointer.

pub mod camera;
pub mod keys;
pub mod methods;
pub mod timing;
pub mod transform;

use std::time::Instant;

use crate::api::{
    BasisName, CoefficientsRequest, ExtrapolateName, Keyframe, MethodName, ParameterizationName,
    SampleRequest, SamplesSpec, SegmentOut, TransformSpec, VariableName,
};
use crate::curve::Curve;
use crate::curve::arc_length::{ArcLengthTable, piece_length};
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
    /// Distance from the start per sample, and the curve's length.
    pub arc_length: Option<(Vec<f64>, f64)>,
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
    let curve = curve.as_ref();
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
    let by_distance = req.parameterization == ParameterizationName::ArcLength;
    let easing = req
        .easing
        .as_ref()
        .map(|e| timing::parse_easing(e, "/easing"))
        .transpose()?;
    if spec.t.is_some() {
        if by_distance {
            return Err(Error::unprocessable(
                "/parameterization",
                "arc_length spreads its own samples; it cannot be combined with samples.t",
            ));
        }
        if easing.is_some() {
            return Err(Error::unprocessable(
                "/easing",
                "easing retimes a sample grid; it cannot be combined with samples.t",
            ));
        }
    }
    let timed_out = |_| Error::Timeout {
        limit_ms: deadline.limit_ms,
    };
    let table = if by_distance || req.include_arc_length {
        Some(ArcLengthTable::new(curve, deadline.at).map_err(timed_out)?)
    } else {
        None
    };
    let domain = curve.domain();
    let [a, b] = domain;
    // A path of length 0 has no distance to spread samples over: use time.
    let length = table
        .as_ref()
        .map(|t| t.length())
        .filter(|&l| by_distance && l > 0.0);
    let mut plan = grid(&spec, b - a, length, limits)?;
    if let Some(e) = easing {
        let span = plan.span;
        if span > 0.0 {
            plan.offsets
                .iter_mut()
                .for_each(|o| *o = span * e.apply(*o / span));
        }
    }
    let (ts, distances) = match (&table, length) {
        (Some(table), Some(l)) => {
            let mut cursor = 0;
            let distances: Vec<f64> = plan.offsets.iter().map(|o| o.clamp(0.0, l)).collect();
            let ts = distances
                .iter()
                .map(|&s| table.parameter_at(curve, s, &mut cursor))
                .collect();
            (ts, Some(distances))
        }
        _ if plan.explicit => (plan.offsets, None),
        _ => {
            let span = plan.span;
            let ts = plan
                .offsets
                .iter()
                .map(|&o| if o == span && span == b - a { b } else { a + o })
                .collect();
            (ts, None)
        }
    };
    let extrapolate = match req.extrapolate {
        ExtrapolateName::Clamp => Extrapolate::Clamp,
        ExtrapolateName::Extend => Extrapolate::Extend,
        ExtrapolateName::Periodic => Extrapolate::Periodic,
        ExtrapolateName::Error => Extrapolate::Error,
    };
    let samples =
        sampling::evaluate(curve, ts, order, extrapolate, deadline.at).map_err(|e| match e {
            EvaluateError::TimedOut => Error::Timeout {
                limit_ms: deadline.limit_ms,
            },
            EvaluateError::Outside(i) => Error::unprocessable(
                plan.pointer.at(i),
                format!(
                    "sample {i} lies outside the domain [{a}, {b}] and extrapolate is \"error\""
                ),
            ),
        })?;
    if let Some(i) = samples.first_non_finite() {
        return Err(Error::unprocessable(
            "/keyframes",
            format!(
                "the curve is not finite in f64 at t = {} (sample {i}): the inputs are too large or too close together",
                samples.t[i]
            ),
        ));
    }
    let arc_length = match (table, distances) {
        (Some(table), Some(d)) => Some((d, table.length())),
        (Some(table), None) => {
            let d = distances_at(curve, &table, &samples.t, extrapolate);
            Some((d, table.length()))
        }
        _ => None,
    };
    Ok(Sampled {
        method: req.method.as_str(),
        domain,
        samples,
        continuity,
        arc_length,
    })
}

/// Distance from the start at each (time-parameterised) sample. Outside the
/// domain: clamped and wrapped samples take the distance of the parameter
/// they were evaluated at; extended ones integrate the end piece (negative
/// before the start).
fn distances_at(
    curve: &dyn Curve,
    table: &ArcLengthTable,
    ts: &[f64],
    mode: Extrapolate,
) -> Vec<f64> {
    let [a, b] = curve.domain();
    let last = curve.segment_count() - 1;
    let mut cursor = 0;
    ts.iter()
        .map(|&t| match mode {
            Extrapolate::Extend if t < a && b > a => -piece_length(curve, 0, t, a),
            Extrapolate::Extend if t > b && b > a => {
                table.length() + piece_length(curve, last, b, t)
            }
            Extrapolate::Periodic => table.distance_at(curve, sampling::wrap(t, a, b), &mut cursor),
            _ => table.distance_at(curve, t.clamp(a, b), &mut cursor),
        })
        .collect()
}

/// Where an out-of-domain sample's error points.
#[derive(Debug, Clone, Copy)]
enum OutsidePointer {
    /// At the sample itself, `/samples/t/<i>`.
    Explicit,
    /// At the field that made the grid reach past the domain.
    Field(&'static str),
}

impl OutsidePointer {
    fn at(self, i: usize) -> String {
        match self {
            OutsidePointer::Explicit => format!("/samples/t/{i}"),
            OutsidePointer::Field(f) => f.to_string(),
        }
    }
}

/// The sample grid: offsets from the start, in time (or, with a `length`,
/// in distance along the curve), over a span of `span`; explicit `t` values
/// are absolute times instead.
struct GridPlan {
    offsets: Vec<f64>,
    span: f64,
    explicit: bool,
    pointer: OutsidePointer,
}

/// Builds the grid a `samples` spec asks for, checked against the limit
/// before anything is allocated. `time_span` is the domain's length;
/// `length`, when given, the curve's length (the grid is then in distance).
fn grid(
    spec: &SamplesSpec,
    time_span: f64,
    length: Option<f64>,
    limits: &Limits,
) -> Result<GridPlan, Error> {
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
    let span = length.unwrap_or(time_span);
    if let Some(ts) = &spec.t {
        if ts.is_empty() {
            return Err(Error::unprocessable("/samples/t", "give at least one t"));
        }
        check(ts.len() as f64, "/samples/t")?;
        return Ok(GridPlan {
            offsets: ts.clone(),
            span,
            explicit: true,
            pointer: OutsidePointer::Explicit,
        });
    }
    let plan = |offsets, span, field| GridPlan {
        offsets,
        span,
        explicit: false,
        pointer: OutsidePointer::Field(field),
    };
    if let Some(h) = spec.step {
        if h <= 0.0 {
            return Err(Error::unprocessable(
                "/samples/step",
                "step must be positive",
            ));
        }
        let len = check(sampling::regular_grid_len(span, h) + 1.0, "/samples/step")? - 1;
        let offsets = sampling::regular_grid(0.0, len, Some(span), |k| k as f64 * h);
        return Ok(plan(offsets, span, "/samples/step"));
    }
    if fps_mode {
        let fps = spec.fps.unwrap_or(DEFAULT_FPS);
        if fps <= 0.0 {
            return Err(Error::unprocessable("/samples/fps", "fps must be positive"));
        }
        let duration = spec.duration.unwrap_or(time_span);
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
        // In distance, the frames cover the whole path in `duration` seconds.
        let (span, per_second) = match length {
            Some(l) if duration > 0.0 => (l, l / duration),
            Some(l) => (l, 0.0),
            None => (duration, 1.0),
        };
        let end = spec.duration.is_none().then_some(span);
        let offsets = sampling::regular_grid(0.0, len, end, |k| k as f64 / fps * per_second);
        return Ok(plan(offsets, span, "/samples/duration"));
    }
    let count = spec.count.unwrap_or(DEFAULT_COUNT);
    if count < 2 {
        return Err(Error::unprocessable(
            "/samples/count",
            "count must be at least 2",
        ));
    }
    let count = check(count as f64, "/samples/count")?;
    Ok(plan(
        sampling::count_grid(0.0, span, count),
        span,
        "/samples/count",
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
