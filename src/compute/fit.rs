//! `/v1/fit`: the fewest keys of a method whose curve stays within a
//! tolerance of recorded points (`../shared/API-v1.md`, "/v1/fit").
//!
//! The keys are chosen among the points ([`crate::curve::fit`]). Every
//! candidate curve is built by its method from the keyframes the answer
//! will hold, as `/v1/sample` builds it, and measured at every point as
//! `/v1/sample` (at_time) or `/v1/query` `nearest` (distance) measures it,
//! so the errors reported are the answer's own curve's, not an estimate.

use std::cell::OnceCell;
use std::time::Instant;

use serde_json::value::RawValue;

use super::build;
use crate::api::animation::KeyHandle;
use crate::api::fit::SmoothingLambda;
use crate::api::{
    Corners, CurveSpec, ErrorMeasure, FitRequest, FittedKey, Keyframe, Parameterize, RawParams,
    Smoothing, SmoothingReport, Vector,
};
use crate::curve::animation::HandleType;
use crate::curve::composite_bezier::handle_derivative;
use crate::curve::fit::{self, FitStop, PolylineTest};
use crate::curve::nearest::{Prepared, distance};
use crate::curve::roots::{Stop, Work};
use crate::curve::sampling::{self, EvaluateError, Extrapolate, SegmentCursor};
use crate::curve::smoothing::{self, SmoothingStop};
use crate::curve::{Curve, Order, Point, WORK_BUDGET};
use crate::error::Error;
use crate::limits::{Deadline, Limits};
use crate::method::{self, Entry, Fitting};

/// Most points the optimal polyline search is given: past this its work
/// (the scans from each point) is left to refinement (the issue's "about
/// 10^4 points").
const OPTIMAL_POLYLINE_POINTS: usize = 10_000;
/// The optimal polyline search's inner steps before it gives up for
/// refinement (about a quarter of a second).
const OPTIMAL_POLYLINE_WORK: usize = 300_000_000;

/// Points the segments tried by the fewest-segments search may span in
/// all (each is fitted in a few rounds over them) before the farthest
/// reach is kept instead: about a tenth of a second.
const FEWEST_SEGMENTS_WORK: usize = 4_000_000;

/// A spline fit starts from the breaks of a piecewise cubic when there are
/// at most one in this many points.
const FEW_BREAKS: usize = 8;

/// The same for animation_curve's free-handle segments, each of which
/// is tried at up to hundreds of handle times.
const FREE_SEGMENTS_WORK: usize = FEWEST_SEGMENTS_WORK / 32;

/// Point evaluations the pruning of refined keys may spend (each trial
/// measures every point: about 0.3 s of one core).
const PRUNE_WORK: usize = 20_000_000;

/// A fit, ready to be written.
#[derive(Debug)]
pub struct Fitted {
    pub method: &'static str,
    /// The request's params as they came (`{}` when absent).
    pub params: Box<RawValue>,
    pub dimension: usize,
    pub keyframes: Vec<FittedKey>,
    pub points: usize,
    pub error: ErrorMeasure,
    pub max_error: f64,
    pub max_error_index: usize,
    pub rms_error: f64,
    /// Whether the tolerance is met (none asked: none said).
    pub tolerance_met: Option<bool>,
    /// With smoothing: its lambdas and the errors against the points as
    /// recorded.
    pub smoothing: Option<SmoothingReport>,
}

/// The points as the fit reads them.
struct Points {
    ts: Vec<f64>,
    values: Vec<Point>,
    dim: usize,
    /// The values were bare numbers: the keys' are too.
    scalar: bool,
}

impl Points {
    /// `data` as a key's value (or tangent, or handle) of these points.
    fn vector(&self, data: Point) -> Vector {
        Vector {
            len: self.dim,
            data,
            scalar: self.scalar,
        }
    }
}

/// What is asked of the keys.
#[derive(Clone, Copy)]
struct Goal {
    /// The error allowed (0 when only `max_keys` is given).
    tolerance: f64,
    max_keys: usize,
    measure: ErrorMeasure,
}

/// Serves `/v1/fit`.
pub fn fit(req: &FitRequest, limits: &Limits, deadline: Deadline) -> Result<Fitted, Error> {
    let method = fitting_method(&req.method)?;
    let recorded = read_points(req, limits)?;
    let goal = goal(req, &recorded)?;
    // The params are checked before any work.
    let least = method.rule(req.params.as_ref())?.min.max(2);
    let degree = match method.fitting() {
        Some(Fitting::ControlPoints) => control_point_degree(req.params.as_ref())?,
        _ => 0,
    };
    let n = recorded.values.len();
    if n < least {
        return Err(Error::unprocessable(
            "/points",
            format!(
                "{} with these params needs at least {least} keys, so as many points; got {n}",
                method.name()
            ),
        ));
    }
    // The keys are points: a B-spline's are its knots' points, and it has
    // degree - 1 control points more than them.
    let (max_keys, least_keys) = match method.fitting() {
        Some(Fitting::ControlPoints) => ((goal.max_keys.max(least) + 1 - degree).max(2), 2),
        _ => (goal.max_keys.max(least), least),
    };
    let goal = Goal { max_keys, ..goal };
    let corners = match req.corners {
        Some(c) => corners_of(&recorded, c, &goal, method)?,
        None => Vec::new(),
    };
    if corners.len() + 2 > goal.max_keys {
        return Err(Error::unprocessable(
            "/max_keys",
            format!(
                "the points have {} corners, each a key with the two ends: max_keys must be at least {}",
                corners.len(),
                corners.len() + 2
            ),
        ));
    }
    // Then the work: smoothing, then the fit.
    let smoothed = match req.smoothing {
        Some(smoothing) => Some(smooth(&recorded, smoothing, deadline)?),
        None => None,
    };
    let points = smoothed.as_ref().map_or(&recorded, |(p, _)| p);
    let fitter = Fitter {
        method,
        params: req.params.as_ref(),
        points,
        limits,
        deadline,
        measure: goal.measure,
        tolerance: req.tolerance,
        least: least_keys,
        degree,
        corners,
        directions: OnceCell::new(),
    };
    let keys = fitter.keys(goal)?;
    // Measured exactly: a point the bounds passed may lie a few ulps over
    // (a nearest point's tie goes to the smaller t), and is made a key.
    let (_, candidate, errors) = fitter.refined(keys, goal, Exactness::Exact)?;
    let (max_error, max_error_index) = largest(&errors);
    let internal = |e: serde_json::Error| Error::Internal {
        detail: e.to_string(),
    };
    let smoothing = match &smoothed {
        Some((_, lambda)) => {
            let against = Fitter {
                points: &recorded,
                directions: OnceCell::new(),
                ..fitter
            };
            let raw = against.errors(candidate.curve.as_ref(), goal.measure, Exactness::Exact)?;
            let (max_error, max_error_index) = largest(&raw);
            Some(SmoothingReport {
                lambda: lambda.clone(),
                max_error,
                max_error_index,
                rms_error: root_mean_square(&raw, max_error),
            })
        }
        None => None,
    };
    Ok(Fitted {
        method: method.name(),
        params: match (candidate.params, req.params.as_ref()) {
            (Some(chosen), _) => chosen,
            (None, Some(raw)) => raw.0.clone(),
            (None, None) => RawValue::from_string("{}".into()).map_err(internal)?,
        },
        dimension: points.dim,
        keyframes: candidate.keyframes,
        points: n,
        error: goal.measure,
        max_error,
        max_error_index,
        rms_error: root_mean_square(&errors, max_error),
        tolerance_met: req.tolerance.map(|t| max_error <= t),
        smoothing,
    })
}

/// The corners of the points, for a fit that breaks tangents there:
/// hermite's, composite_bezier's and animation_curve's (422 at `/corners`
/// else).
fn corners_of(
    points: &Points,
    corners: Corners,
    goal: &Goal,
    method: &dyn Entry,
) -> Result<Vec<fit::Corner>, Error> {
    if !method.fitting().is_some_and(Fitting::has_key_tangents) {
        return Err(Error::unprocessable(
            "/corners",
            "corners break the tangents of keys that have their own: hermite, composite_bezier and animation_curve",
        ));
    }
    if goal.tolerance == 0.0 {
        return Err(Error::unprocessable(
            "/corners",
            "corners are kept as keys of a fit within a tolerance; give tolerance",
        ));
    }
    if !(corners.angle > 0.0 && corners.angle < 180.0) {
        return Err(Error::unprocessable(
            "/corners/angle",
            format!("angle is in degrees, in (0, 180), got {:?}", corners.angle),
        ));
    }
    // A short stretch: twice the tolerance.
    let reach = 2.0 * goal.tolerance;
    Ok(fit::corners(
        &points.values,
        points.dim,
        corners.angle.to_radians(),
        reach,
    ))
}

/// The largest error and where it is (the first, on a tie).
fn largest(errors: &[f64]) -> (f64, usize) {
    errors.iter().enumerate().fold(
        (0.0, 0),
        |(m, i), (k, &e)| if e > m { (e, k) } else { (m, i) },
    )
}

/// The points' smoothed values: each coordinate's cubic smoothing spline
/// in t ([`crate::curve::smoothing`]) at the points' t, and each lambda.
fn smooth(
    points: &Points,
    smoothing: Smoothing,
    deadline: Deadline,
) -> Result<(Points, Vec<f64>), Error> {
    let n = points.values.len();
    if n < smoothing::MIN_POINTS {
        return Err(Error::unprocessable(
            "/smoothing",
            format!(
                "smoothing needs at least {} points, got {n}",
                smoothing::MIN_POINTS
            ),
        ));
    }
    let lambda = match smoothing {
        Smoothing::Auto(_) => None,
        Smoothing::Lambda(SmoothingLambda { lambda }) if lambda >= 0.0 && lambda.is_finite() => {
            Some(lambda)
        }
        Smoothing::Lambda(SmoothingLambda { lambda }) => {
            return Err(Error::unprocessable(
                "/smoothing/lambda",
                format!("lambda must be a number >= 0, got {lambda:?}"),
            ));
        }
    };
    let columns: Vec<Vec<f64>> = (0..points.dim)
        .map(|d| points.values.iter().map(|v| v[d]).collect())
        .collect();
    let splines = smoothing::smoothing_splines(&points.ts, &columns, lambda, deadline.at).map_err(|stop| match stop {
            SmoothingStop::Deadline => Error::Timeout {
                limit_ms: deadline.limit_ms,
            },
            SmoothingStop::Singular => Error::unprocessable(
                "/smoothing",
                "the smoothing spline's system is not positive definite in f64: the points are too close together in t or too large",
            ),
        })?;
    let mut values = points.values.clone();
    for (d, spline) in splines.iter().enumerate() {
        for (v, &t) in values.iter_mut().zip(&points.ts) {
            v[d] = spline.value(t);
        }
    }
    let lambdas = splines.iter().map(|s| s.lambda).collect();
    if values
        .iter()
        .any(|v| v[..points.dim].iter().any(|x| !x.is_finite()))
    {
        return Err(Error::unprocessable(
            "/smoothing",
            "the smoothed values are not finite in f64",
        ));
    }
    Ok((
        Points {
            ts: points.ts.clone(),
            values,
            dim: points.dim,
            scalar: points.scalar,
        },
        lambdas,
    ))
}

/// The degree of a B-spline fit (default 3; already checked by the method's
/// key rule). The fit chooses the knots (clamped, at points' times), so a
/// param that would choose them, or weights, is refused.
fn control_point_degree(params: Option<&RawParams>) -> Result<usize, Error> {
    let Some(raw) = params else { return Ok(3) };
    let map: serde_json::Map<String, serde_json::Value> =
        serde_json::from_str(raw.0.get()).unwrap_or_default();
    if let Some(other) = map.keys().find(|k| k.as_str() != "degree") {
        return Err(Error::unprocessable(
            format!("/params/{other}"),
            format!(
                "a bspline fit chooses its own clamped knots at points' times, unweighted and open: give degree only, not {other}"
            ),
        ));
    }
    Ok(map
        .get("degree")
        .and_then(serde_json::Value::as_f64)
        .map_or(3, |d| d as usize))
}

/// `sqrt(sum(e^2) / n)` of `errors`, whose largest is `largest`, scaled by
/// it so that errors past 1e154 do not overflow the squares.
fn root_mean_square(errors: &[f64], largest: f64) -> f64 {
    if largest == 0.0 {
        return 0.0;
    }
    let mean = errors.iter().map(|e| (e / largest).powi(2)).sum::<f64>() / errors.len() as f64;
    largest * mean.sqrt()
}

/// The method called `name`, if it fits (422 at `/method` if not).
fn fitting_method(name: &str) -> Result<&'static dyn Entry, Error> {
    let method = method::find(name, "/method")?;
    if method.fitting().is_none() {
        let fitting: Vec<&str> = method::METHODS
            .iter()
            .filter(|m| m.fitting().is_some())
            .map(|m| m.name())
            .collect();
        return Err(Error::unprocessable(
            "/method",
            format!(
                "{} does not fit keys to points; the methods that do are {}",
                method.name(),
                fitting.join(", ")
            ),
        ));
    }
    Ok(method)
}

/// The points' times and values, checked: 2 or more within the keyframe
/// limit, of one dimension, t on all or none (strictly increasing), and
/// `parameterize` only for points without t.
fn read_points(req: &FitRequest, limits: &Limits) -> Result<Points, Error> {
    let n = req.points.len();
    if n > limits.max_keyframes {
        return Err(Error::too_large(
            "/points",
            format!(
                "{n} points exceed the keyframe limit of {}",
                limits.max_keyframes
            ),
        ));
    }
    if n < 2 {
        return Err(Error::unprocessable(
            "/points",
            format!("a fit needs at least 2 points, got {n}"),
        ));
    }
    let first = &req.points[0];
    let dim = first.value.len;
    let timed = first.t.is_some();
    let mut ts = Vec::with_capacity(if timed { n } else { 0 });
    let mut values = Vec::with_capacity(n);
    for (i, p) in req.points.iter().enumerate() {
        if p.value.len != dim {
            return Err(Error::unprocessable(
                format!("/points/{i}/value"),
                format!(
                    "every point has the first point's dimension {dim}, this one has {}",
                    p.value.len
                ),
            ));
        }
        values.push(p.value.data);
        match (p.t, timed) {
            (Some(t), true) => {
                if let Some(&before) = ts.last().filter(|&&b| t <= b) {
                    return Err(Error::unprocessable(
                        format!("/points/{i}/t"),
                        format!("t must increase strictly: {t:?} follows {before:?}"),
                    ));
                }
                ts.push(t);
            }
            (None, false) => {}
            (_, true) => {
                return Err(Error::unprocessable(
                    format!("/points/{i}/t"),
                    "the first point has t, so every point needs one",
                ));
            }
            (Some(_), false) => {
                return Err(Error::unprocessable(
                    format!("/points/{i}/t"),
                    "the first point has no t, so no point may have one (parameterize assigns them)",
                ));
            }
        }
    }
    if timed {
        if req.parameterize.is_some() {
            return Err(Error::unprocessable(
                "/parameterize",
                "the points have t; parameterize is for points without",
            ));
        }
    } else {
        let exponent = match req.parameterize.unwrap_or_default() {
            Parameterize::Chord => 1.0,
            Parameterize::Centripetal => 0.5,
            Parameterize::Uniform => 0.0,
        };
        ts = fit::parameterize(&values, dim, exponent).map_err(|i| {
            Error::unprocessable(
                format!("/points/{i}/value"),
                "the distances between the points give this one no t of its own: it repeats the one before it (or the points' path is too long for f64); remove it, give t, or use parameterize \"uniform\"",
            )
        })?;
    }
    Ok(Points {
        ts,
        values,
        dim,
        scalar: first.value.scalar,
    })
}

/// The tolerance, the key budget and the error measure, checked.
fn goal(req: &FitRequest, points: &Points) -> Result<Goal, Error> {
    if let Some(t) = req.tolerance.filter(|t| !(t.is_finite() && *t > 0.0)) {
        return Err(Error::unprocessable(
            "/tolerance",
            format!("tolerance must be a number > 0, got {t:?}"),
        ));
    }
    if let Some(m) = req.max_keys.filter(|&m| m < 2) {
        return Err(Error::unprocessable(
            "/max_keys",
            format!("max_keys must be at least 2, got {m}"),
        ));
    }
    if req.tolerance.is_none() && req.max_keys.is_none() {
        return Err(Error::unprocessable(
            "/tolerance",
            "give tolerance (the largest error allowed), max_keys (the most keys), or both",
        ));
    }
    let n = points.values.len();
    let timed = req.points[0].t.is_some();
    if req.error == Some(ErrorMeasure::AtTime) && !timed {
        return Err(Error::unprocessable(
            "/error",
            "at_time measures the curve at the points' times, and these points have none; give each point t, or measure by distance",
        ));
    }
    Ok(Goal {
        tolerance: req.tolerance.unwrap_or(0.0),
        max_keys: req.max_keys.map_or(n, |m| m.min(n as u64) as usize),
        measure: req.error.unwrap_or(if timed {
            ErrorMeasure::AtTime
        } else {
            ErrorMeasure::Distance
        }),
    })
}

/// How exactly [`Fitter::errors`] measures a distance.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Exactness {
    /// The distance to the nearest point of the whole curve, at every point.
    Exact,
    /// Exact where no upper bound within this tolerance is found: what
    /// deciding whether every point is within it needs.
    Within(f64),
    /// An upper bound at every point: the error at the point's time, or
    /// where that is over this tolerance, nearer by a local search (what
    /// choosing where a key goes needs: where the bounds are all within the
    /// tolerance, so are the distances).
    Bound(f64),
}

/// A curve of chosen keys: its keyframes, the curve their method builds,
/// and the params the fit chose (a B-spline's knots), if any.
struct Candidate {
    keyframes: Vec<FittedKey>,
    curve: Box<dyn Curve>,
    params: Option<Box<RawValue>>,
}

/// One fit's method and points, and what building and measuring a curve of
/// chosen keys needs.
struct Fitter<'a> {
    method: &'static dyn Entry,
    params: Option<&'a RawParams>,
    points: &'a Points,
    limits: &'a Limits,
    deadline: Deadline,
    measure: ErrorMeasure,
    /// The tolerance, when one is asked for.
    tolerance: Option<f64>,
    /// The fewest keys the method takes with these params.
    least: usize,
    /// A B-spline fit's degree.
    degree: usize,
    /// The corners, where keys break their tangents.
    corners: Vec<fit::Corner>,
    /// The points' tangent directions arriving and leaving (the same but
    /// at corners), once a fit of the shape needs them.
    directions: OnceCell<(Vec<Point>, Vec<Point>)>,
}

impl Fitter<'_> {
    /// The keys (indices of points) of the fit.
    fn keys(&self, goal: Goal) -> Result<Vec<usize>, Error> {
        let shortest = match self.method.fitting() {
            Some(Fitting::Polyline) if goal.tolerance > 0.0 => self.polyline(goal)?,
            _ => None,
        };
        if let Some(keys) = shortest.filter(|k| k.len() <= goal.max_keys) {
            // Checked on the curve itself (the search's own arithmetic may
            // differ from the curve's in the last bit).
            return Ok(self
                .refined(keys, goal, Exactness::Bound(goal.tolerance))?
                .0);
        }
        let fitting = self.method.fitting();
        let tangents = matches!(fitting, Some(Fitting::Tangents | Fitting::Handles));
        let shape_alone =
            tangents && goal.measure == ErrorMeasure::Distance && goal.tolerance > 0.0;
        let timed_handles = fitting == Some(Fitting::Handles)
            && goal.measure == ErrorMeasure::AtTime
            && goal.tolerance > 0.0;
        let free_handles = fitting == Some(Fitting::FreeHandles) && goal.tolerance > 0.0;
        let Points {
            ts, values, dim, ..
        } = self.points;
        let segmented = if shape_alone {
            let (arriving, leaving) = self.directions();
            let tol = self.tolerance;
            let error = |ends: [usize; 2]| {
                fit::aligned_segment_error(ts, values, *dim, ends, (arriving, leaving), tol)
            };
            Some(self.segment_keys(goal.tolerance, error, FEWEST_SEGMENTS_WORK)?)
        } else if free_handles {
            // The error at the points' times bounds their distance too.
            let error = |ends: [usize; 2]| {
                fit::free_handle_segment(ts, values, *dim, ends, goal.tolerance).error
            };
            Some(self.segment_keys(goal.tolerance, error, FREE_SEGMENTS_WORK)?)
        } else if timed_handles {
            let error = |ends: [usize; 2]| fit::thirds_segment(ts, values, *dim, ends).error;
            Some(self.segment_keys(goal.tolerance, error, FEWEST_SEGMENTS_WORK)?)
        } else {
            None
        };
        if let Some(keys) = segmented.filter(|k| k.len() <= goal.max_keys) {
            // Measured exactly, and mended where over, by the caller.
            return Ok(keys);
        }
        let keys = self
            .refined(self.first_keys(), goal, Exactness::Bound(goal.tolerance))?
            .0;
        if goal.tolerance > 0.0 {
            self.pruned(keys, goal)
        } else {
            Ok(keys)
        }
    }

    /// The keys of a fit whose segments are each fitted alone (`error`
    /// bounding the one between two points' indices): corners are keys,
    /// and each stretch between them is fitted by [`Self::stretch_keys`].
    fn segment_keys(
        &self,
        tol: f64,
        error: impl Fn([usize; 2]) -> f64,
        work: usize,
    ) -> Result<Vec<usize>, Error> {
        let n = self.points.values.len();
        let mut ends = vec![0];
        ends.extend(self.corners.iter().map(|c| c.at));
        ends.push(n - 1);
        let mut keys = vec![0];
        for w in ends.windows(2) {
            let (start, stretch) = (w[0], w[1] - w[0] + 1);
            let part = self.stretch_keys(
                stretch,
                tol,
                |a: usize, b: usize| error([start + a, start + b]),
                work,
            )?;
            keys.extend(part[1..].iter().map(|k| start + k));
        }
        Ok(keys)
    }

    /// The keys of one stretch of `n` points fitted segment by segment
    /// (`error` bounding a segment's), as indices into it: the shortest
    /// path where the farthest reach's keys say it is affordable within
    /// `work` point-segments.
    fn stretch_keys(
        &self,
        n: usize,
        tol: f64,
        error: impl Fn(usize, usize) -> f64,
        work: usize,
    ) -> Result<Vec<usize>, Error> {
        let at = self.deadline.at;
        let far = fit::farthest_reach(n, tol, &error, at).map_err(|e| self.stopped(e))?;
        // The shortest path tries about n * reach^2 / 2 point-segments (each
        // point's scan runs past the reach).
        let reach = n / (far.len() - 1);
        if n.saturating_mul(reach).saturating_mul(reach) > work {
            return Ok(far);
        }
        Ok(
            match fit::fewest_segments(n, tol, &error, work, at).map_err(|e| self.stopped(e))? {
                Some(fewest) if fewest.len() < far.len() => fewest,
                _ => far,
            },
        )
    }

    /// The points' directions arriving and leaving each (broken at the
    /// corners), made once.
    fn directions(&self) -> (&[Point], &[Point]) {
        let Points { values, dim, .. } = self.points;
        let (arriving, leaving) = self
            .directions
            .get_or_init(|| fit::broken_directions(values, *dim, &self.corners));
        (arriving, leaving)
    }

    /// `keys` without each interior key, in turn, whose removal keeps every
    /// point within the tolerance: refinement inserts a key in every
    /// interval that is over at once, and a key that a later one made
    /// unneeded is taken out here. Each trial measures the whole curve, so
    /// the trials are held to [`PRUNE_WORK`] point evaluations.
    fn pruned(&self, mut keys: Vec<usize>, goal: Goal) -> Result<Vec<usize>, Error> {
        let n = self.points.values.len();
        // A B-spline's trial also solves its least squares over every point.
        let work = match self.method.fitting() {
            Some(Fitting::ControlPoints) => PRUNE_WORK / 8,
            _ => PRUNE_WORK,
        };
        let mut trials = work / n;
        let mut s = 1;
        while s + 1 < keys.len() && trials > 0 {
            if Instant::now() > self.deadline.at {
                return Err(self.timed_out());
            }
            if self.corners.iter().any(|c| c.at == keys[s]) {
                s += 1;
                continue;
            }
            trials -= 1;
            let mut fewer = keys.clone();
            fewer.remove(s);
            let curve = self.curve(&fewer)?.curve;
            let errors = self.errors(
                curve.as_ref(),
                goal.measure,
                Exactness::Within(goal.tolerance),
            )?;
            if errors.iter().all(|&e| e <= goal.tolerance) {
                keys = fewer;
            } else {
                s += 1;
            }
        }
        Ok(keys)
    }

    /// Whether the curve passes through its keys' points (a B-spline's
    /// knots it does not).
    fn keys_held(&self) -> bool {
        self.method.fitting() != Some(Fitting::ControlPoints)
    }

    /// The keys refinement starts from: the first and last points, and
    /// points evenly between where the method needs more keys; for a curve
    /// through its keys (a spline), the points beside the breaks of a
    /// piecewise cubic when the points have few (at most one in
    /// [`FEW_BREAKS`]): a spline through a superset of its own keys is
    /// itself (natural or not-a-knot: the same conditions hold of it), so
    /// pruning then leaves its keys.
    fn first_keys(&self) -> Vec<usize> {
        let n = self.points.values.len();
        let m = self.least.max(2);
        let mut keys: Vec<usize> = (0..m).map(|i| i * (n - 1) / (m - 1)).collect();
        if self.method.fitting() == Some(Fitting::Through) {
            let Points {
                ts, values, dim, ..
            } = self.points;
            let breaks = fit::cubic_breaks(ts, values, *dim);
            if breaks.len() * FEW_BREAKS <= n {
                keys.extend(breaks);
            }
        }
        keys.extend(self.corners.iter().map(|c| c.at));
        keys.sort_unstable();
        keys.dedup();
        keys
    }

    /// The fewest keys of a polyline within the tolerance, when the search
    /// is affordable: at time, the shortest path; by distance, the fewer
    /// of the shortest path over segments and Douglas–Peucker's.
    fn polyline(&self, goal: Goal) -> Result<Option<Vec<usize>>, Error> {
        let Points {
            ts, values, dim, ..
        } = self.points;
        let at = self.deadline.at;
        let test = match goal.measure {
            ErrorMeasure::AtTime => PolylineTest::AtTime,
            ErrorMeasure::Distance => PolylineTest::Distance,
        };
        let tol = goal.tolerance;
        let shortest = if values.len() <= OPTIMAL_POLYLINE_POINTS {
            fit::fewest_polyline_keys(ts, values, *dim, tol, test, OPTIMAL_POLYLINE_WORK, at)
                .map_err(|e| self.stopped(e))?
        } else {
            None
        };
        if test == PolylineTest::AtTime {
            return Ok(shortest);
        }
        let peucker = fit::douglas_peucker(values, *dim, tol, at).map_err(|e| self.stopped(e))?;
        Ok(Some(match shortest {
            Some(keys) if keys.len() <= peucker.len() => keys,
            _ => peucker,
        }))
    }

    /// `keys`, with the worst point of every interval over the tolerance
    /// (its errors measured as `exactness` says) made a key until none is
    /// over (or `max_keys` is reached); the last curve and its errors.
    fn refined(
        &self,
        mut keys: Vec<usize>,
        goal: Goal,
        exactness: Exactness,
    ) -> Result<(Vec<usize>, Candidate, Vec<f64>), Error> {
        loop {
            if Instant::now() > self.deadline.at {
                return Err(self.timed_out());
            }
            let candidate = self.curve(&keys)?;
            let errors = self.errors(candidate.curve.as_ref(), goal.measure, exactness)?;
            match fit::refine(
                &keys,
                &errors,
                goal.tolerance,
                goal.max_keys,
                self.keys_held(),
            ) {
                Some(more) => keys = more,
                None => return Ok((keys, candidate, errors)),
            }
        }
    }

    /// The keyframes at `keys` and the curve their method builds from them,
    /// as `/v1/sample` would.
    fn curve(&self, keys: &[usize]) -> Result<Candidate, Error> {
        let Points {
            ts, values, dim, ..
        } = self.points;
        let vector = |data: Point| self.points.vector(data);
        let fitting = self.method.fitting();
        let mut fitted: Vec<FittedKey> = keys
            .iter()
            .map(|&k| FittedKey {
                t: Some(ts[k]),
                value: vector(values[k]),
                ..Default::default()
            })
            .collect();
        match (fitting, self.measure) {
            (Some(Fitting::Tangents), ErrorMeasure::AtTime) => {
                // Each stretch between corners has its own C1 tangents: a
                // corner key arrives by the one before's and leaves by the
                // one after's.
                let corner = |k: usize| self.corners.iter().any(|c| c.at == k);
                let mut start = 0;
                for end in 1..keys.len() {
                    if end + 1 < keys.len() && !corner(keys[end]) {
                        continue;
                    }
                    let part = &keys[start..=end];
                    let tangents = fit::hermite_tangents(ts, values, *dim, part);
                    for (j, m) in tangents.into_iter().enumerate() {
                        let (k, key) = (part[j], &mut fitted[start + j]);
                        match (corner(k), j) {
                            (true, 0) => key.out_tangent = Some(vector(m)),
                            (true, _) if j + 1 == part.len() => key.in_tangent = Some(vector(m)),
                            _ => key.tangent = Some(vector(m)),
                        }
                    }
                    start = end;
                }
            }
            (Some(Fitting::Handles), ErrorMeasure::AtTime) => {
                for (s, w) in keys.windows(2).enumerate() {
                    let segment = fit::thirds_segment(ts, values, *dim, [w[0], w[1]]);
                    let span = ts[w[1]] - ts[w[0]];
                    let out = handle_derivative(&values[w[0]], &segment.right.1, span, *dim);
                    let into = handle_derivative(&segment.left.1, &values[w[1]], span, *dim);
                    fitted[s].out_tangent = Some(vector(out));
                    fitted[s + 1].in_tangent = Some(vector(into));
                }
            }
            (Some(Fitting::Tangents | Fitting::Handles), ErrorMeasure::Distance) => {
                let (arriving, leaving) = self.directions();
                let sides = fit::aligned_tangents(
                    ts,
                    values,
                    *dim,
                    keys,
                    (arriving, leaving),
                    self.tolerance,
                );
                for (s, (out, into)) in sides.into_iter().enumerate() {
                    fitted[s].out_tangent = Some(vector(out));
                    fitted[s + 1].in_tangent = Some(vector(into));
                }
            }
            (Some(Fitting::FreeHandles), _) => self.free_handles(keys, &mut fitted),
            _ => {}
        }
        let mut params = None;
        if fitting == Some(Fitting::ControlPoints) {
            let p = self.degree;
            let knots = fit::clamped_knots(ts, keys, p);
            let control = fit::bspline_control_points(ts, values, *dim, p, &knots)
                .filter(|c| c.iter().all(|x| x[..*dim].iter().all(|v| v.is_finite())))
                .ok_or_else(|| {
                    Error::unprocessable(
                        "/points",
                        "the least-squares control points are not finite in f64: the points are too large or too close together in t",
                    )
                })?;
            fitted = control
                .into_iter()
                .map(|c| FittedKey {
                    t: None,
                    value: vector(c),
                    ..Default::default()
                })
                .collect();
            let text = serde_json::to_string(&serde_json::json!({"degree": p, "knots": knots}))
                .map_err(|e| Error::Internal {
                    detail: e.to_string(),
                })?;
            params = Some(RawParams(RawValue::from_string(text).map_err(|e| {
                Error::Internal {
                    detail: e.to_string(),
                }
            })?));
        }
        let keyframes: Vec<Keyframe> = fitted
            .iter()
            .map(|key| Keyframe {
                t: key.t,
                value: key.value,
                tangent: key.tangent,
                in_tangent: key.in_tangent,
                out_tangent: key.out_tangent,
                handle_type: key.handle_type,
                left_handle: key.left_handle,
                right_handle: key.right_handle,
                ..Default::default()
            })
            .collect();
        let finite =
            |m: &Option<Vector>| m.is_none_or(|m| m.as_slice().iter().all(|x| x.is_finite()));
        let handle = |h: &Option<KeyHandle>| finite(&h.map(|h| h.value));
        if fitted.iter().any(|k| {
            !(finite(&k.tangent)
                && finite(&k.in_tangent)
                && finite(&k.out_tangent)
                && handle(&k.left_handle)
                && handle(&k.right_handle))
        }) {
            return Err(Error::unprocessable(
                "/points",
                "a fitted tangent is not finite in f64: the points are too large or too close together in t",
            ));
        }
        let spec = CurveSpec {
            method: self.method.name(),
            params: params.as_ref().or(self.params),
            keyframes: &keyframes,
            transform: None,
        };
        let (_, built, _) =
            build(spec, self.limits, None, Extrapolate::Clamp).map_err(in_points)?;
        Ok(Candidate {
            keyframes: fitted,
            curve: built.curve,
            params: params.map(|p| p.0),
        })
    }

    /// The free handles of the keys `keys` (animation_curve): each
    /// segment's fitted alone ([`fit::free_handle_segment`]); the first
    /// key's left handle and the last key's right mirror their other one,
    /// so that an extension beyond them is straight on.
    fn free_handles(&self, keys: &[usize], fitted: &mut [FittedKey]) {
        let Points {
            ts, values, dim, ..
        } = self.points;
        let handle = |t: f64, data: Point| KeyHandle {
            t,
            value: self.points.vector(data),
        };
        let tol = self.tolerance.unwrap_or(0.0);
        for (s, w) in keys.windows(2).enumerate() {
            let segment = fit::free_handle_segment(ts, values, *dim, [w[0], w[1]], tol);
            fitted[s].right_handle = Some(handle(segment.right.0, segment.right.1));
            fitted[s + 1].left_handle = Some(handle(segment.left.0, segment.left.1));
        }
        let mirror = |key: usize, other: &KeyHandle| {
            let (t, p) = (ts[key], values[key]);
            let mut data = [0.0; crate::curve::MAX_DIM];
            for d in 0..*dim {
                data[d] = 2.0 * p[d] - other.value.data[d];
            }
            handle(2.0 * t - other.t, data)
        };
        let last = fitted.len() - 1;
        if let Some(right) = fitted[0].right_handle {
            fitted[0].left_handle = Some(mirror(keys[0], &right));
        }
        if let Some(left) = fitted[last].left_handle {
            fitted[last].right_handle = Some(mirror(keys[last], &left));
        }
        for key in fitted.iter_mut() {
            key.handle_type = Some(HandleType::Free);
        }
    }

    /// Each point's error from `curve` by `measure`, a distance as exactly
    /// as `exactness` asks: an upper bound is the error at the point's
    /// time, then a local search near it, and the search over the whole
    /// curve is made only where the bounds do not settle it.
    fn errors(
        &self,
        curve: &dyn Curve,
        measure: ErrorMeasure,
        exactness: Exactness,
    ) -> Result<Vec<f64>, Error> {
        let Points {
            ts, values, dim, ..
        } = self.points;
        let set = sampling::evaluate(
            curve,
            ts.clone(),
            Order::Value,
            Extrapolate::Clamp,
            self.deadline.at,
        )
        .map_err(|e| match e {
            EvaluateError::TimedOut => self.timed_out(),
            EvaluateError::Outside(i) => Error::Internal {
                detail: format!("point {i} fell outside the fitted curve's domain"),
            },
        })?;
        let mut errors = Vec::with_capacity(values.len());
        for (k, row) in set.values.chunks_exact(*dim).enumerate() {
            let mut at = [0.0; crate::curve::MAX_DIM];
            at[..*dim].copy_from_slice(row);
            let e = distance(&at, &values[k], *dim);
            // (A NaN coordinate would measure as 0: the values are looked at.)
            if !(e.is_finite() && row.iter().all(|x| x.is_finite())) {
                return Err(Error::unprocessable(
                    "/points",
                    format!(
                        "the fitted curve is not finite in f64 at t = {:?} (point {k}): the points are too large or too close together in t",
                        ts[k]
                    ),
                ));
            }
            errors.push(e);
        }
        if measure == ErrorMeasure::Distance {
            let mut segments = SegmentCursor::new(curve.breaks());
            let prepared = OnceCell::new();
            for (k, e) in errors.iter_mut().enumerate() {
                if let Exactness::Within(tol) | Exactness::Bound(tol) = exactness {
                    if *e <= tol {
                        continue;
                    }
                    let segment = segments.locate(ts[k]);
                    *e = e.min(fit::local_distance(curve, segment, ts[k], &values[k]));
                    if *e <= tol || matches!(exactness, Exactness::Bound(_)) {
                        continue;
                    }
                }
                let mut work = Work::new(WORK_BUDGET, self.deadline.at);
                let search = prepared.get_or_init(|| Prepared::new(curve));
                *e = match search.nearest(&values[k], &mut work) {
                    Ok(found) => found.distance,
                    Err(Stop::Deadline) => return Err(self.timed_out()),
                    Err(Stop::Budget | Stop::NotFinite) => {
                        return Err(Error::unprocessable(
                            "/points",
                            format!(
                                "the distance from point {k} to the fitted curve cannot be settled in f64 within one request's work; use error \"at_time\""
                            ),
                        ));
                    }
                };
            }
        }
        Ok(errors)
    }

    fn timed_out(&self) -> Error {
        Error::Timeout {
            limit_ms: self.deadline.limit_ms,
        }
    }

    fn stopped(&self, stop: FitStop) -> Error {
        match stop {
            FitStop::Deadline => self.timed_out(),
        }
    }
}

/// A method's complaint about the keyframes the fit gave it, at `/points`
/// (the request has no keyframes).
fn in_points(error: Error) -> Error {
    match error {
        Error::Unprocessable {
            detail,
            pointer: Some(p),
        } if p.starts_with("/keyframes") => Error::unprocessable("/points", detail),
        other => other,
    }
}
