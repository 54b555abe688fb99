//! `/v1/query`: questions about one curve, answered in order without HTTP.
//!
//! The curve is built once (its transform applied); what several queries
//! share is computed once, when the first needs it: the derivative's sign
//! along the curve (bounds, extrema) and the arc-length table (length,
//! at_length). One work budget and the deadline cover the whole request.

use std::time::Instant;

use crate::api::{
    Answer, AtLengthAnswer, BoundsAnswer, ExtremaAnswer, HullAnswer, LengthAnswer, NearestAnswer,
    Query, QueryRequest, Vector,
};
use crate::curve::arc_length::{ArcLengthError, ArcLengthTable};
use crate::curve::extrema::{Slopes, segment_at, value_at};
use crate::curve::hull::{self, Hull};
use crate::curve::nearest::nearest;
use crate::curve::roots::{Stop, Work};
use crate::curve::sampling::{Extrapolate, count_grid, snap_to_ends};
use crate::curve::{Curve, MAX_DIM, Order, Point, SegmentForm, WORK_BUDGET};
use crate::error::Error;

use super::{build, sample};
use crate::limits::{Deadline, Limits};

/// The most control points whose 3-D hull one request may ask for.
const MAX_HULL_POINTS_3D: usize = 200_000;
/// The most samples of the curve a hull answer checks.
const HULL_SAMPLES: usize = 1025;
/// A sample counts as inside the hull within this fraction of the control
/// points' largest coordinate (the rounding of evaluating the curve).
const HULL_TOLERANCE: f64 = 1e-10;
/// The methods whose keys are control points, or whose pieces have them.
const CONTROL_POINT_METHODS: &[&str] = &["bezier", "bspline", "composite_bezier"];

/// The answers of one request.
#[derive(Debug)]
pub struct Queried {
    pub method: &'static str,
    pub dimension: usize,
    pub domain: [f64; 2],
    pub answers: Vec<Answer>,
}

/// What answering the queries shares.
struct Context<'a> {
    curve: &'a dyn Curve,
    domain: [f64; 2],
    deadline: Deadline,
    work: Work,
    slopes: Option<Slopes>,
    table: Option<ArcLengthTable>,
    /// The parameters the queries ask for by distance, all told (how the
    /// table prepares its inverse).
    inversions: usize,
    /// The first segment that is neither a polynomial in t nor a Bezier in
    /// (time, value), and what it is.
    other: Option<(usize, String)>,
}

impl Context<'_> {
    fn stopped(&self, stop: Stop, pointer: &str) -> Error {
        match stop {
            Stop::Deadline => Error::Timeout {
                limit_ms: self.deadline.limit_ms,
            },
            Stop::NotFinite => Error::unprocessable(
                pointer,
                "the curve is not finite in f64 (its values or slopes overflow): the curve is too large; scale it down",
            ),
            Stop::Budget => Error::too_large(
                pointer,
                "answering this needs more work than one request may do (a few seconds of one core); ask fewer queries, or of a curve with fewer or lower-degree pieces",
            ),
        }
    }

    /// Refuses `query` (bounds, extrema, nearest: they need every piece to
    /// be a polynomial, in t or in a variable whose time rises with it) for
    /// a curve with a segment of another form (an eased animation_curve
    /// segment).
    fn polynomial(&self, query: &str, at: &str) -> Result<(), Error> {
        match &self.other {
            None => Ok(()),
            Some((segment, why)) => Err(Error::unprocessable(
                format!("{at}/{query}"),
                format!(
                    "{query} is offered for curves whose segments are polynomials (in t, or Beziers in (time, value)); segment {segment} {why}"
                ),
            )),
        }
    }

    fn slopes(&mut self, pointer: &str) -> Result<&Slopes, Error> {
        let slopes = match self.slopes.take() {
            Some(slopes) => slopes,
            None => {
                Slopes::new(self.curve, &mut self.work).map_err(|s| self.stopped(s, pointer))?
            }
        };
        Ok(self.slopes.insert(slopes))
    }

    fn table(&mut self) -> Result<&ArcLengthTable, Error> {
        let table = match self.table.take() {
            Some(table) => table,
            None => {
                let table = ArcLengthTable::new(self.curve, self.deadline.at, self.inversions)
                    .map_err(|e| sample::arc_error(e, self.deadline))?;
                if !table.length().is_finite() {
                    return Err(sample::arc_error(ArcLengthError::NotFinite, self.deadline));
                }
                table
            }
        };
        Ok(self.table.insert(table))
    }

    /// `[t0, t1]` checked against the domain (absent: the domain).
    fn range(&self, t: Option<[f64; 2]>, pointer: &str) -> Result<[f64; 2], Error> {
        let [a, b] = self.domain;
        let Some([t0, t1]) = t else {
            return Ok([a, b]);
        };
        let (t0, t1) = (snap_to_ends(t0, a, b), snap_to_ends(t1, a, b));
        if a <= t0 && t0 <= t1 && t1 <= b {
            Ok([t0, t1])
        } else {
            Err(Error::unprocessable(
                pointer,
                format!(
                    "t must be [t0, t1] with t0 <= t1 inside the domain [{a:?}, {b:?}], got [{t0:?}, {t1:?}]"
                ),
            ))
        }
    }
}

/// Serves `/v1/query`.
pub fn query(req: &QueryRequest, limits: &Limits, deadline: Deadline) -> Result<Queried, Error> {
    if req.queries.is_empty() {
        return Err(Error::unprocessable("/queries", "give at least one query"));
    }
    limits.check_queries(req.queries.len())?;
    let s_total = distances_asked(&req.queries, limits)?;
    // Queries describe the curve as `/v1/sample` draws it by default (only
    // animation_curve's shape depends on extrapolate: its end handles).
    let (method, built, map) = build(req.curve(), limits, None, Extrapolate::default())?;
    let curve = built.curve.as_ref();
    let mut cx = Context {
        curve,
        domain: curve.domain(),
        deadline,
        work: Work::new(WORK_BUDGET, deadline.at),
        slopes: None,
        table: None,
        inversions: s_total,
        other: (0..curve.segment_count()).find_map(|i| match curve.form(i) {
            SegmentForm::Other(why) => Some((i, why)),
            _ => None,
        }),
    };
    let mut answers = Vec::with_capacity(req.queries.len());
    for (i, q) in req.queries.iter().enumerate() {
        if Instant::now() > deadline.at {
            return Err(Error::Timeout {
                limit_ms: deadline.limit_ms,
            });
        }
        let at = format!("/queries/{i}");
        let control = || control_points(method, req, map.as_ref(), curve, &at);
        let answer = cx.answer(q, &at, control)?;
        if !answer.is_finite() {
            return Err(Error::unprocessable(
                at,
                "the answer is not finite in f64: the curve is too large; scale it down",
            ));
        }
        answers.push(answer);
    }
    Ok(Queried {
        method,
        dimension: curve.dimension(),
        domain: cx.domain,
        answers,
    })
}

/// The distances that `at_length` queries ask for in all, within the
/// sample limit (413 at the first such query).
fn distances_asked(queries: &[Query], limits: &Limits) -> Result<usize, Error> {
    let s_total: usize = queries
        .iter()
        .map(|q| match q {
            Query::AtLength(a) => a.s.len(),
            _ => 0,
        })
        .sum();
    if s_total > limits.max_samples {
        let i = queries
            .iter()
            .position(|q| matches!(q, Query::AtLength(_)))
            .unwrap_or(0);
        return Err(Error::too_large(
            format!("/queries/{i}/at_length/s"),
            format!(
                "{s_total} distances exceed the limit of {} (the sample limit)",
                limits.max_samples
            ),
        ));
    }
    Ok(s_total)
}

impl Context<'_> {
    /// The answer to the query found at `at`; `control` gives the curve's
    /// control points, which only `hull` reads.
    fn answer(
        &mut self,
        q: &Query,
        at: &str,
        control: impl FnOnce() -> Result<Vec<Point>, Error>,
    ) -> Result<Answer, Error> {
        let curve = self.curve;
        Ok(match q {
            Query::Bounds(b) => {
                self.polynomial("bounds", at)?;
                let range = self.range(b.t, &format!("{at}/bounds/t"))?;
                let b = self.slopes(at)?.bounds(curve, range);
                Answer::Bounds(BoundsAnswer {
                    t: range,
                    min: b.min,
                    max: b.max,
                    t_min: b.t_min,
                    t_max: b.t_max,
                })
            }
            Query::Extrema(_) => {
                self.polynomial("extrema", at)?;
                Answer::Extrema(ExtremaAnswer {
                    dimensions: self.slopes(at)?.extrema(curve),
                })
            }
            Query::Nearest(n) => Answer::Nearest(self.nearest(&n.point, at)?),
            Query::AtLength(a) => Answer::AtLength(self.at_length(&a.s, at)?),
            Query::Length(l) => {
                let [t0, t1] = self.range(l.t, &format!("{at}/length/t"))?;
                let table = self.table()?;
                let mut cursor = 0;
                let s0 = table.distance_at(curve, t0, &mut cursor);
                let s1 = table.distance_at(curve, t1, &mut cursor);
                Answer::Length(LengthAnswer {
                    t: [t0, t1],
                    length: (s1 - s0).max(0.0),
                })
            }
            Query::Hull(_) => Answer::Hull(hull_answer(self, &control()?, at)?),
        })
    }

    /// The point of the curve nearest `point` (of the curve's dimension).
    fn nearest(&mut self, point: &Vector, at: &str) -> Result<NearestAnswer, Error> {
        let dim = self.curve.dimension();
        if point.len != dim || (point.scalar && dim != 1) {
            return Err(Error::unprocessable(
                format!("{at}/nearest/point"),
                format!(
                    "the point needs the curve's dimension {dim}, got {}",
                    point.len
                ),
            ));
        }
        self.polynomial("nearest", at)?;
        let found =
            nearest(self.curve, &point.data, &mut self.work).map_err(|s| self.stopped(s, at))?;
        Ok(NearestAnswer {
            t: found.t,
            value: found.value[..dim].to_vec(),
            distance: found.distance,
        })
    }

    /// The parameters and points at distances `s` along the curve.
    fn at_length(&mut self, s: &[f64], at: &str) -> Result<AtLengthAnswer, Error> {
        let curve = self.curve;
        let dim = curve.dimension();
        // Inverting arc length takes up to a few dozen quadratures each.
        self.work
            .charge(s.len() as f64 * 400.0 * curve.cost())
            .map_err(|stop| self.stopped(stop, at))?;
        let deadline = self.deadline;
        let table = self.table()?;
        let (mut t, mut values) = (Vec::with_capacity(s.len()), Vec::with_capacity(s.len()));
        let mut cursor = 0;
        for (k, &s) in s.iter().enumerate() {
            if k % 64 == 63 && Instant::now() > deadline.at {
                return Err(Error::Timeout {
                    limit_ms: deadline.limit_ms,
                });
            }
            let tk = table.parameter_at(curve, s.clamp(0.0, table.length()), &mut cursor);
            values.push(value_at(curve, tk)[..dim].to_vec());
            t.push(tk);
        }
        Ok(AtLengthAnswer {
            length: table.length(),
            t,
            values,
        })
    }
}

/// The control points of a control-point method (after the transform):
/// `bezier` and `bspline` keys, every `composite_bezier` piece's four.
fn control_points(
    method: &str,
    req: &QueryRequest,
    map: Option<&crate::curve::transform::Affine>,
    curve: &dyn Curve,
    at: &str,
) -> Result<Vec<Point>, Error> {
    match method {
        "bezier" | "bspline" => Ok(req
            .keyframes
            .iter()
            .map(|k| map.map_or(k.value.data, |m| m.point(&k.value.data)))
            .collect()),
        "composite_bezier" => {
            let dim = curve.dimension();
            let mut out = Vec::with_capacity(3 * curve.segment_count() + 1);
            for segment in 0..curve.segment_count() {
                let rows = curve.bernstein(segment);
                let count = rows.first().map_or(0, Vec::len);
                // Each piece starts where the one before ends.
                for k in usize::from(segment > 0)..count {
                    let mut p = [0.0; MAX_DIM];
                    for d in 0..dim {
                        p[d] = rows[d][k];
                    }
                    out.push(p);
                }
            }
            Ok(out)
        }
        other => Err(Error::unprocessable(
            format!("{at}/hull"),
            format!(
                "hull is offered for the control-point methods ({}); {other} has no control points (ask for bounds instead)",
                CONTROL_POINT_METHODS.join(", ")
            ),
        )),
    }
}

/// The hull of `points` and whether the curve's samples lie inside it.
fn hull_answer(cx: &mut Context, points: &[Point], at: &str) -> Result<HullAnswer, Error> {
    let curve = cx.curve;
    let dim = curve.dimension();
    let hull: Hull = match dim {
        1 => hull::hull_1d(points),
        2 => hull::hull_2d(points),
        3 if points.len() > MAX_HULL_POINTS_3D => {
            return Err(Error::too_large(
                format!("{at}/hull"),
                format!(
                    "a 3-D hull of {} control points is more than one request may ask (at most {MAX_HULL_POINTS_3D})",
                    points.len()
                ),
            ));
        }
        3 => hull::hull_3d(points, &mut cx.work).map_err(|s| cx.stopped(s, at))?,
        _ => {
            return Err(Error::unprocessable(
                format!("{at}/hull"),
                format!("hull is offered in 1 to 3 dimensions; this curve has {dim}"),
            ));
        }
    };
    let containment = hull.containment(points, dim);
    let scale = points
        .iter()
        .flat_map(|p| p[..dim].iter())
        .fold(0.0f64, |m, x| m.max(x.abs()));
    // Each sample is tested against every face: fewer samples for a large hull.
    let walls = hull.faces.len().max(hull.vertices.len()).max(1);
    let samples = (20_000_000 / walls).clamp(64, HULL_SAMPLES);
    cx.work
        .charge(samples as f64 * (curve.cost() + 10.0 * walls as f64))
        .map_err(|s| cx.stopped(s, at))?;
    let [a, b] = cx.domain;
    let ts = if b > a {
        count_grid(a, b, samples)
    } else {
        vec![a]
    };
    let contains_curve = ts.iter().all(|&t| {
        let v = curve
            .evaluate(segment_at(curve.breaks(), t), t, Order::Value)
            .value;
        containment.excess(&v) <= HULL_TOLERANCE * scale
    });
    Ok(HullAnswer {
        rank: hull.rank,
        vertices: hull
            .vertices
            .iter()
            .map(|&i| points[i][..dim].to_vec())
            .collect(),
        faces: (dim == 3).then_some(hull.faces),
        contains_curve,
        checked_samples: ts.len(),
    })
}
