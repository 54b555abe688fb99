//! Fitting keys to recorded points: the maths of `/v1/fit`, without HTTP.
//!
//! What is here chooses which points become keys and what tangents they
//! carry; the endpoint builds each candidate curve with its method and
//! measures it as `/v1/sample` evaluates it, so that the errors it reports
//! are the curve's own.
//!
//! - [`parameterize`]: t for points that have none (chord, centripetal,
//!   uniform: Lee 1989, "Choosing nodes in parametric curve interpolation").
//! - [`fewest_polyline_keys`]: the fewest points whose polyline stays within
//!   a tolerance, a shortest path over the segments that do (Imai & Iri 1986).
//! - [`douglas_peucker`]: Ramer–Douglas–Peucker, the common tool's answer.
//! - [`hermite_tangents`]: the C1 tangents at chosen keys that fit the points
//!   best in least squares (a fit in time).
//! - [`point_directions`], [`aligned_tangents`]: G1 tangents fitted segment
//!   by segment, as Schneider fits a stroke (a fit of the shape alone);
//!   [`fewest_segments`] and [`farthest_reach`] choose keys for them.
//! - [`refine`]: inserts the worst point of each interval that is over.
//! - [`local_distance`]: a bound of a point's distance to a curve, near a
//!   parameter (the global nearest point is `super::nearest`).

use std::time::Instant;

use super::banded::{Band, BandCholesky};
use super::bspline::nonzero_basis;
use super::hermite::basis;
use super::nearest::distance;
use super::search;
use super::solve::Bracket;
use super::tridiagonal::Tridiagonal;
use super::{Curve, Order, Point};

/// Why a fit stopped short.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FitStop {
    /// The deadline passed.
    Deadline,
}

/// How many inner steps pass between two looks at the clock.
const CLOCK_STRIDE: usize = 1 << 16;

/// Looks at the clock once every [`CLOCK_STRIDE`] inner steps.
struct Clock {
    deadline: Instant,
    ticks: usize,
}

impl Clock {
    fn new(deadline: Instant) -> Self {
        Self { deadline, ticks: 0 }
    }

    /// Counts `steps` inner steps, and looks at the clock when they pass
    /// another stride.
    fn tick(&mut self, steps: usize) -> Result<(), FitStop> {
        let before = self.ticks / CLOCK_STRIDE;
        self.ticks += steps;
        if self.ticks / CLOCK_STRIDE != before && Instant::now() > self.deadline {
            return Err(FitStop::Deadline);
        }
        Ok(())
    }
}

/// Parameters in [0, 1] for points without times: the running sum of
/// `|P_i - P_{i-1}|^exponent` over its total (exponent 1: chord, 0.5:
/// centripetal, 0: uniform). `Err(i)` when point `i` gets no larger t than
/// the one before it (it repeats that point, or the sum is beyond f64).
pub fn parameterize(values: &[Point], dim: usize, exponent: f64) -> Result<Vec<f64>, usize> {
    let mut sums = Vec::with_capacity(values.len());
    let mut sum = 0.0;
    sums.push(0.0);
    for pair in values.windows(2) {
        sum += if exponent == 0.0 {
            1.0
        } else {
            distance(&pair[1], &pair[0], dim).powf(exponent)
        };
        sums.push(sum);
    }
    if !(sum.is_finite() && sum > 0.0) {
        return Err(values.len() - 1);
    }
    let ts: Vec<f64> = sums.iter().map(|s| s / sum).collect();
    match ts.windows(2).position(|w| w[1] <= w[0]) {
        Some(i) => Err(i + 1),
        None => Ok(ts),
    }
}

/// `P_a + (P_b - P_a) (t - t_a) / (t_b - t_a)`, coordinate `d`.
#[inline]
fn lerp(ts: &[f64], values: &[Point], a: usize, b: usize, t: f64, d: usize) -> f64 {
    let u = (t - ts[a]) / (ts[b] - ts[a]);
    values[a][d] + u * (values[b][d] - values[a][d])
}

/// Whether the segment from point `a` to point `b` in time stays within
/// `tolerance` of every point between them at its time.
fn segment_within(ts: &[f64], values: &[Point], dim: usize, a: usize, b: usize, tol: f64) -> bool {
    (a + 1..b).rev().all(|k| {
        let mut on = [0.0; super::MAX_DIM];
        for (d, x) in on.iter_mut().enumerate().take(dim) {
            *x = lerp(ts, values, a, b, ts[k], d);
        }
        distance(&on, &values[k], dim) <= tol
    })
}

/// Whether the straight segment from point `a` to point `b` (in space)
/// passes within `tolerance` of every point between them.
fn chord_within(values: &[Point], dim: usize, a: usize, b: usize, tol: f64) -> bool {
    (a + 1..b).all(|k| segment_distance(values, dim, a, b, k) <= tol)
}

/// The distance from point `k` to the segment from point `a` to point `b`.
fn segment_distance(values: &[Point], dim: usize, a: usize, b: usize, k: usize) -> f64 {
    let (p, q, x) = (&values[a], &values[b], &values[k]);
    let (mut dot, mut len2) = (0.0, 0.0);
    for d in 0..dim {
        dot += (x[d] - p[d]) * (q[d] - p[d]);
        len2 += (q[d] - p[d]) * (q[d] - p[d]);
    }
    let s = if len2 > 0.0 {
        (dot / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    let mut foot = [0.0; super::MAX_DIM];
    for d in 0..dim {
        foot[d] = p[d] + s * (q[d] - p[d]);
    }
    distance(&foot, x, dim)
}

/// Which test a polyline segment must pass.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PolylineTest {
    /// Within the tolerance of every point between its ends at its time.
    AtTime,
    /// Within the tolerance of every point between its ends in space.
    Distance,
}

/// Slope bounds, per coordinate, that every segment from point `a` must
/// keep to pass within `tol` of the points after it at their times: a
/// necessary condition (each coordinate of a point within `tol`), so once
/// they cross no later end can pass (the at-time test only).
struct SlopeBox {
    lo: Point,
    hi: Point,
}

impl SlopeBox {
    fn new() -> Self {
        Self {
            lo: [f64::NEG_INFINITY; super::MAX_DIM],
            hi: [f64::INFINITY; super::MAX_DIM],
        }
    }

    /// Adds point `k`'s bounds; false once some coordinate's bounds cross.
    fn narrow(
        &mut self,
        ts: &[f64],
        values: &[Point],
        dim: usize,
        a: usize,
        k: usize,
        tol: f64,
    ) -> bool {
        let dt = ts[k] - ts[a];
        let mut open = true;
        for d in 0..dim {
            let rise = values[k][d] - values[a][d];
            self.lo[d] = self.lo[d].max((rise - tol) / dt);
            self.hi[d] = self.hi[d].min((rise + tol) / dt);
            // A margin of rounding: the box must not close on a segment
            // that passes.
            open &= self.lo[d] <= self.hi[d] + 1e-12 * self.hi[d].abs().max(self.lo[d].abs());
        }
        open
    }
}

/// The fewest points (first and last among them) whose polyline stays
/// within `tol` of every point by `test`, as indices: a breadth-first
/// shortest path from the first point over the segments that pass (Imai &
/// Iri 1986). The at-time test is exact; its slope box stops each scan where
/// no later segment can pass. The distance test scans from each point until
/// a segment fails. Gives up at `deadline`, or with `None` when its work
/// passes `budget` inner steps.
pub fn fewest_polyline_keys(
    ts: &[f64],
    values: &[Point],
    dim: usize,
    tol: f64,
    test: PolylineTest,
    budget: usize,
    deadline: Instant,
) -> Result<Option<Vec<usize>>, FitStop> {
    let n = values.len();
    let mut clock = Clock::new(deadline);
    let mut before: Vec<usize> = vec![usize::MAX; n];
    before[0] = 0;
    let mut work = 0usize;
    let mut layer = vec![0usize];
    while before[n - 1] == usize::MAX {
        let mut next = Vec::new();
        for &a in &layer {
            let mut slopes = SlopeBox::new();
            for b in a + 1..n {
                clock.tick(b - a)?;
                work += b - a;
                if work > budget {
                    return Ok(None);
                }
                if test == PolylineTest::AtTime
                    && b > a + 1
                    && !slopes.narrow(ts, values, dim, a, b - 1, tol)
                {
                    break;
                }
                if before[b] != usize::MAX {
                    continue;
                }
                let passes = match test {
                    PolylineTest::AtTime => segment_within(ts, values, dim, a, b, tol),
                    PolylineTest::Distance => chord_within(values, dim, a, b, tol),
                };
                if passes {
                    before[b] = a;
                    next.push(b);
                } else if test == PolylineTest::Distance {
                    break;
                }
            }
        }
        next.sort_unstable();
        layer = next;
    }
    Ok(Some(path_to_last(&before)))
}

/// The path a breadth-first search found from the first point to the last,
/// `before[k]` the point it reached point k from.
fn path_to_last(before: &[usize]) -> Vec<usize> {
    let mut keys = vec![before.len() - 1];
    while let Some(&k) = keys.last().filter(|&&k| k != 0) {
        keys.push(before[k]);
    }
    keys.reverse();
    keys
}

/// Ramer–Douglas–Peucker: the first and last points, and recursively the
/// point farthest from the chord of each part while it is over `tol`
/// (simplify-js's and turf's `simplify`), as sorted indices.
pub fn douglas_peucker(
    values: &[Point],
    dim: usize,
    tol: f64,
    deadline: Instant,
) -> Result<Vec<usize>, FitStop> {
    let n = values.len();
    let mut clock = Clock::new(deadline);
    let mut keep = vec![false; n];
    keep[0] = true;
    keep[n - 1] = true;
    let mut parts = vec![(0, n - 1)];
    while let Some((a, b)) = parts.pop() {
        let mut worst = (0.0, a);
        for k in a + 1..b {
            clock.tick(1)?;
            let e = segment_distance(values, dim, a, b, k);
            if e > worst.0 {
                worst = (e, k);
            }
        }
        if worst.0 > tol {
            keep[worst.1] = true;
            parts.push((a, worst.1));
            parts.push((worst.1, b));
        }
    }
    Ok((0..n).filter(|&k| keep[k]).collect())
}

/// The tangents (dP/dt) at the keys `keys` (indices of points, first and
/// last among them) of the C1 piecewise cubic Hermite through those points
/// that is nearest all the points in least squares at their times. The
/// curve is linear in the tangents, and each tangent shapes the two
/// segments beside it, so the normal equations are tridiagonal, one system
/// per coordinate. A small pull towards the finite-difference tangent of
/// the keys keeps a tangent with no point beside it defined.
pub fn hermite_tangents(ts: &[f64], values: &[Point], dim: usize, keys: &[usize]) -> Vec<Point> {
    let m = keys.len();
    let mut diag = vec![0.0; m];
    let mut upper = vec![0.0; m];
    let mut rhs = vec![[0.0; super::MAX_DIM]; m];
    for s in 0..m - 1 {
        let (a, b) = (keys[s], keys[s + 1]);
        let h = ts[b] - ts[a];
        for k in a + 1..b {
            let u = (ts[k] - ts[a]) / h;
            let [[h00, h01, h10, h11], _, _] = basis(u);
            let (ga, gb) = (h * h10, h * h11);
            diag[s] += ga * ga;
            upper[s] += ga * gb;
            diag[s + 1] += gb * gb;
            for d in 0..dim {
                let fixed = h00 * values[a][d] + h01 * values[b][d];
                let r = values[k][d] - fixed;
                rhs[s][d] += ga * r;
                rhs[s + 1][d] += gb * r;
            }
        }
    }
    let guesses = key_slopes(ts, values, dim, keys);
    let scale = diag.iter().sum::<f64>() / m as f64;
    // 1e-9 of the mean diagonal: too small to move a tangent that points
    // decide (by 1e-9 of itself), enough to give one with no point beside
    // it the finite-difference slope.
    let pull = if scale > 0.0 { 1e-9 * scale } else { 1.0 };
    for s in 0..m {
        diag[s] += pull;
        for d in 0..dim {
            rhs[s][d] += pull * guesses[s][d];
        }
    }
    let lower: Vec<f64> = (0..m)
        .map(|s| if s == 0 { 0.0 } else { upper[s - 1] })
        .collect();
    let system = Tridiagonal::new(lower, &diag, &upper);
    let mut tangents = vec![[0.0; super::MAX_DIM]; m];
    for d in 0..dim {
        let mut column: Vec<f64> = rhs.iter().map(|r| r[d]).collect();
        system.solve(&mut column);
        for (t, x) in tangents.iter_mut().zip(column) {
            t[d] = x;
        }
    }
    tangents
}

/// Unit tangent directions at every point: the chord from the point before
/// to the point after (Schneider 1990's centre tangent), the end chords at
/// the ends; a zero chord gives a zero direction.
pub fn point_directions(values: &[Point], dim: usize) -> Vec<Point> {
    let n = values.len();
    (0..n)
        .map(|k| {
            unit_chord(
                &values[k.saturating_sub(1)],
                &values[(k + 1).min(n - 1)],
                dim,
            )
        })
        .collect()
}

/// The unit vector from `a` to `b` (zero where they coincide).
fn unit_chord(a: &Point, b: &Point, dim: usize) -> Point {
    let length = distance(a, b, dim);
    let mut d = [0.0; super::MAX_DIM];
    if length > 0.0 {
        for i in 0..dim {
            d[i] = (b[i] - a[i]) / length;
        }
    }
    d
}

/// A corner of a stroke: the point, and the points at a short stretch
/// before and after it whose chords give the directions it is arrived at
/// and left by.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Corner {
    pub at: usize,
    pub from: usize,
    pub to: usize,
}

/// How many points [`corners`] looks back and ahead of each point for one
/// `reach` away (at most): a stretch is short.
const CORNER_SCAN: usize = 64;

/// The points where a stroke turns by more than `angle` (radians) within
/// `reach` of distance: at each point, the direction it arrives from (the
/// chord from the last point at least `reach` before it, or the one
/// [`CORNER_SCAN`] points before) against the one it leaves by (likewise
/// after it); of each run of points over the angle, the sharpest. First
/// and last points are not corners.
pub fn corners(values: &[Point], dim: usize, angle: f64, reach: f64) -> Vec<Corner> {
    let n = values.len();
    let ends = |k: usize| {
        let first = k.saturating_sub(CORNER_SCAN);
        let last = (k + CORNER_SCAN).min(n - 1);
        let from = (first..k)
            .rev()
            .find(|&a| distance(&values[a], &values[k], dim) >= reach)
            .unwrap_or(first);
        let to = (k + 1..=last)
            .find(|&b| distance(&values[b], &values[k], dim) >= reach)
            .unwrap_or(last);
        (from, to)
    };
    let turn = |k: usize| -> f64 {
        let (a, b) = ends(k);
        let (mut dot, mut la, mut lb) = (0.0, 0.0, 0.0);
        for d in 0..dim {
            let (u, v) = (values[k][d] - values[a][d], values[b][d] - values[k][d]);
            dot += u * v;
            la += u * u;
            lb += v * v;
        }
        let cos = dot / (la.sqrt() * lb.sqrt());
        if cos.is_finite() {
            cos.clamp(-1.0, 1.0).acos()
        } else {
            0.0
        }
    };
    let turns: Vec<f64> = (0..n)
        .map(|k| if k == 0 || k == n - 1 { 0.0 } else { turn(k) })
        .collect();
    let mut out = Vec::new();
    let mut k = 1;
    while k + 1 < n {
        if turns[k] > angle {
            let end = (k..n - 1).find(|&j| turns[j] <= angle).unwrap_or(n - 1);
            let at = (k..end).fold(k, |m, j| if turns[j] > turns[m] { j } else { m });
            let (from, to) = ends(at);
            out.push(Corner { at, from, to });
            k = end;
        } else {
            k += 1;
        }
    }
    out
}

/// [`point_directions`] with the corners' own: at a corner, the direction
/// of the chord it is arrived at by and of the one it is left by (over the
/// corner's stretch), so that the tangent breaks there. `(arriving,
/// leaving)`.
pub fn broken_directions(
    values: &[Point],
    dim: usize,
    corners: &[Corner],
) -> (Vec<Point>, Vec<Point>) {
    let centre = point_directions(values, dim);
    let (mut arriving, mut leaving) = (centre.clone(), centre);
    for c in corners {
        arriving[c.at] = unit_chord(&values[c.from], &values[c.at], dim);
        leaving[c.at] = unit_chord(&values[c.at], &values[c.to], dim);
    }
    (arriving, leaving)
}

/// Rounds of least squares and reparameterization [`aligned_tangents`]
/// makes on each segment.
const ALIGNED_ROUNDS: usize = 12;

/// G1 tangents (dP/dt) at the keys `keys` for a fit of the shape alone:
/// for each segment, from key a to key b, the lengths along the points'
/// directions at a (leaving) and at b (arriving) that bring the cubic
/// nearest the points between in least squares, each point's parameter
/// first in proportion to its t and then moved towards its nearest by a
/// Newton step, for some rounds (Schneider 1990, "An algorithm for
/// automatically fitting digitized curves", Graphics Gems). A length that
/// comes out not positive is the chord's third as a handle (Schneider's
/// fallback). The rounds stop once the lengths settle, or with `tol` once
/// the points are within it (or, from the sixth round, [`HOPELESS`] times
/// over it): the fit [`aligned_segment_error`] measured with the same
/// `tol`. Each segment is fitted alone: `(out of a, into b)` per segment.
pub fn aligned_tangents(
    ts: &[f64],
    values: &[Point],
    dim: usize,
    keys: &[usize],
    (arriving, leaving): (&[Point], &[Point]),
    tol: Option<f64>,
) -> Vec<(Point, Point)> {
    keys.windows(2)
        .map(|w| {
            let ends = (&leaving[w[0]], &arriving[w[1]]);
            let fitted = aligned_segment(ts, values, dim, [w[0], w[1]], ends, tol);
            (fitted.out, fitted.into)
        })
        .collect()
}

/// One segment of [`aligned_tangents`]: its tangents, and the largest
/// distance from a point between its keys to the point of the segment at
/// its last parameter (a bound of its distance to the curve).
struct AlignedSegment {
    out: Point,
    into: Point,
    error: f64,
}

/// The largest distance from the points between `a` and `b` to the
/// segment [`aligned_tangents`] fits between them with `tol`: an upper
/// bound (each is measured to one point of the segment).
pub fn aligned_segment_error(
    ts: &[f64],
    values: &[Point],
    dim: usize,
    [a, b]: [usize; 2],
    (arriving, leaving): (&[Point], &[Point]),
    tol: Option<f64>,
) -> f64 {
    aligned_segment(ts, values, dim, [a, b], (&leaving[a], &arriving[b]), tol).error
}

/// One segment of [`aligned_tangents`].
fn aligned_segment(
    ts: &[f64],
    values: &[Point],
    dim: usize,
    [a, b]: [usize; 2],
    (da, db): (&Point, &Point),
    tol: Option<f64>,
) -> AlignedSegment {
    let h = ts[b] - ts[a];
    let (pa, pb) = (&values[a], &values[b]);
    // The fallback length, in u: a handle a third of the chord away.
    let chord = distance(pa, pb, dim);
    let mut us: Vec<f64> = (a + 1..b).map(|k| (ts[k] - ts[a]) / h).collect();
    let mut lengths = [chord, chord];
    let mut error = f64::INFINITY;
    for round in 0..ALIGNED_ROUNDS {
        let (mut c00, mut c01, mut c11, mut x0, mut x1) = (0.0, 0.0, 0.0, 0.0, 0.0);
        for (k, &u) in (a + 1..b).zip(&us) {
            let [[h00, h01, h10, h11], _, _] = basis(u);
            for d in 0..dim {
                let (g0, g1) = (h10 * da[d], h11 * db[d]);
                let r = values[k][d] - h00 * pa[d] - h01 * pb[d];
                c00 += g0 * g0;
                c01 += g0 * g1;
                c11 += g1 * g1;
                x0 += g0 * r;
                x1 += g1 * r;
            }
        }
        let det = c00 * c11 - c01 * c01;
        let solved = [(x0 * c11 - x1 * c01) / det, (c00 * x1 - c01 * x0) / det];
        let floor = 1e-6 * chord;
        let next = if det.abs() > f64::EPSILON * c00 * c11
            && solved.iter().all(|&l| l > floor && l.is_finite())
        {
            solved
        } else {
            [chord, chord]
        };
        let settled = (0..2).all(|i| (next[i] - lengths[i]).abs() <= 1e-9 * chord);
        lengths = next;
        // The distance from each point to the segment at its parameter
        // (a bound of its distance to the curve), and the parameter
        // moved by a Newton step for the next round.
        error = 0.0;
        for (k, u) in (a + 1..b).zip(us.iter_mut()) {
            let (next, off) = newton_parameter(pa, pb, da, db, lengths, dim, &values[k], *u);
            error = error.max(off);
            *u = next;
        }
        let hopeless = round >= 5 && tol.is_some_and(|tol| error > HOPELESS * tol);
        if settled || tol.is_some_and(|tol| error <= tol) || hopeless {
            break;
        }
    }
    let mut out = [0.0; super::MAX_DIM];
    let mut into = [0.0; super::MAX_DIM];
    for d in 0..dim {
        out[d] = lengths[0] * da[d] / h;
        into[d] = lengths[1] * db[d] / h;
    }
    AlignedSegment { out, into, error }
}

/// One F-curve segment of free handles in (t, value) between two points,
/// fitted alone ([`free_handle_segment`]).
#[derive(Debug, Clone, Copy)]
pub struct FreeSegment {
    /// The first key's right handle: its time and values.
    pub right: (f64, Point),
    /// The second key's left handle.
    pub left: (f64, Point),
    /// The largest distance from a point between the keys to the segment
    /// at the point's time.
    pub error: f64,
}

/// The shortest handle [`free_handle_segment`] tries, as a fraction of the
/// segment's time.
const SHORTEST_HANDLE: f64 = 1e-3;
/// The finest step of its pattern search over the handles' times, where
/// Gauss-Newton takes over.
const FINEST_HANDLE_STEP: f64 = 1e-3;
/// Its most Gauss-Newton steps.
const MOST_NEWTON_STEPS: usize = 30;

/// A segment's handle values for given handle times: the least squares
/// of the points between (at their times), and its fit.
struct HandleTrial {
    alpha: f64,
    beta: f64,
    right: Point,
    left: Point,
    squares: f64,
    error: f64,
}

/// The Bezier segment of a Blender F-curve (`animation_curve`, free
/// handles) from point `a` to point `b`: control times `t_a`, `t_a + alpha
/// L`, `t_b - beta L`, `t_b` (L = t_b - t_a; alpha, beta > 0, alpha + beta
/// <= 1 so that time never folds back and Blender's handle correction
/// leaves them), control values `P_a`, `h1`, `h2`, `P_b`. Each point's u
/// solves x(u) = t_i as the segment's evaluation does; given alpha and
/// beta the values are linear in h1 and h2, found by least squares (a
/// pull of 1e-14 towards the chord's thirds keeps them defined; through
/// one point between, the nearest to the thirds that passes through it,
/// and none: the thirds); alpha and beta by a pattern search on the
/// sum of squares from the best of a few starts, halving its step to
/// [`FINEST_HANDLE_STEP`], then Levenberg-Marquardt steps on the residuals
/// with the handle values eliminated (variable projection, Golub & Pereyra
/// 1973; a forward-difference Jacobian), which recover a segment that is
/// one such Bezier to rounding. Stopped once within `tol / 2` (with `tol`
/// > 0).
pub fn free_handle_segment(
    ts: &[f64],
    values: &[Point],
    dim: usize,
    [a, b]: [usize; 2],
    tol: f64,
) -> FreeSegment {
    let trial = |alpha: f64, beta: f64| handle_trial(ts, values, dim, [a, b], alpha, beta, None);
    let within = |t: &HandleTrial| tol > 0.0 && t.error <= tol / 2.0;
    let third = 1.0 / 3.0;
    let mut best = trial(third, third);
    // Through one point between, the chord's thirds moved to it are exact.
    if b > a + 2 {
        for (alpha, beta) in [
            (0.1, 0.1),
            (0.1, 0.5),
            (0.5, 0.1),
            (0.25, 0.25),
            (0.45, 0.45),
        ] {
            let t = trial(alpha, beta);
            if t.squares < best.squares {
                best = t;
            }
        }
        let mut step = 0.05;
        while step >= FINEST_HANDLE_STEP && !within(&best) {
            let moves = [
                (1.0, 0.0),
                (-1.0, 0.0),
                (0.0, 1.0),
                (0.0, -1.0),
                (1.0, -1.0),
                (-1.0, 1.0),
            ];
            let mut moved = false;
            for (da, db) in moves {
                let alpha = (best.alpha + da * step).max(SHORTEST_HANDLE);
                let beta = (best.beta + db * step).max(SHORTEST_HANDLE);
                if !feasible(alpha, beta) || (alpha == best.alpha && beta == best.beta) {
                    continue;
                }
                let t = trial(alpha, beta);
                if t.squares < best.squares {
                    best = t;
                    moved = true;
                    break;
                }
            }
            if !moved {
                step /= 2.0;
            }
        }
        if !within(&best) {
            let trial = |alpha, beta, r: Option<&mut Vec<f64>>| {
                handle_trial(ts, values, dim, [a, b], alpha, beta, r)
            };
            best = projected_newton(best, trial, within);
        }
    }
    best.segment(ts, [a, b])
}

impl HandleTrial {
    /// The segment from point `a` to point `b` with these handles.
    fn segment(&self, ts: &[f64], [a, b]: [usize; 2]) -> FreeSegment {
        let span = ts[b] - ts[a];
        FreeSegment {
            right: (ts[a] + self.alpha * span, self.right),
            left: (ts[b] - self.beta * span, self.left),
            error: self.error,
        }
    }
}

/// Whether handle times `alpha`, `beta` keep a segment's time increasing.
fn feasible(alpha: f64, beta: f64) -> bool {
    alpha >= SHORTEST_HANDLE && beta >= SHORTEST_HANDLE && alpha + beta <= 1.0
}

/// Levenberg-Marquardt on the handle times from `start`: `trial(alpha,
/// beta, residuals)` is the least squares at those times, its residuals
/// written when asked; stopped once `done`, or where no step improves.
fn projected_newton(
    start: HandleTrial,
    trial: impl Fn(f64, f64, Option<&mut Vec<f64>>) -> HandleTrial,
    done: impl Fn(&HandleTrial) -> bool,
) -> HandleTrial {
    const DELTA: f64 = 1e-7;
    let mut best = start;
    let mut damping = 1e-6;
    let (mut r0, mut ra, mut rb) = (Vec::new(), Vec::new(), Vec::new());
    for _ in 0..MOST_NEWTON_STEPS {
        r0.clear();
        trial(best.alpha, best.beta, Some(&mut r0));
        // Forward differences, backward where forward leaves the triangle.
        let da = if feasible(best.alpha + DELTA, best.beta) {
            DELTA
        } else {
            -DELTA
        };
        let db = if feasible(best.alpha, best.beta + DELTA) {
            DELTA
        } else {
            -DELTA
        };
        ra.clear();
        rb.clear();
        trial(best.alpha + da, best.beta, Some(&mut ra));
        trial(best.alpha, best.beta + db, Some(&mut rb));
        let (mut jaa, mut jab, mut jbb, mut ga, mut gb) = (0.0, 0.0, 0.0, 0.0, 0.0);
        for ((&r, &x), &y) in r0.iter().zip(&ra).zip(&rb) {
            let (ja, jb) = ((x - r) / da, (y - r) / db);
            jaa += ja * ja;
            jab += ja * jb;
            jbb += jb * jb;
            ga += ja * r;
            gb += jb * r;
        }
        let mut improved = false;
        while damping < 1e12 {
            let (maa, mbb) = (jaa * (1.0 + damping), jbb * (1.0 + damping));
            let det = maa * mbb - jab * jab;
            let step_a = -(mbb * ga - jab * gb) / det;
            let step_b = -(maa * gb - jab * ga) / det;
            let (alpha, beta) = (best.alpha + step_a, best.beta + step_b);
            if det > 0.0 && det.is_finite() && feasible(alpha, beta) {
                let t = trial(alpha, beta, None);
                if t.squares < best.squares {
                    best = t;
                    damping = (damping / 10.0).max(1e-12);
                    improved = true;
                    break;
                }
            }
            damping *= 10.0;
        }
        if !improved || best.squares == 0.0 || done(&best) {
            break;
        }
    }
    best
}

/// The points beside the breaks of a piecewise cubic: the middle three of
/// every five consecutive points whose fourth divided difference
/// (`sum_j f_j / prod_{k != j} (t_j - t_k)`, zero on one cubic) is over
/// 1e4 times its rounding (eps times the values' size times the sum of the
/// weights' sizes). A break at a point gives the two points either side of
/// it and itself.
pub fn cubic_breaks(ts: &[f64], values: &[Point], dim: usize) -> Vec<usize> {
    let n = ts.len();
    let mut out = Vec::new();
    for i in 0..n.saturating_sub(4) {
        let w = &ts[i..i + 5];
        let weights: [f64; 5] = std::array::from_fn(|j| {
            1.0 / (0..5)
                .filter(|&k| k != j)
                .map(|k| w[j] - w[k])
                .product::<f64>()
        });
        let size: f64 = weights.iter().map(|x| x.abs()).sum();
        let broken = (0..dim).any(|d| {
            let difference: f64 = (0..5).map(|j| weights[j] * values[i + j][d]).sum();
            let scale = (0..5).map(|j| values[i + j][d].abs()).fold(0.0, f64::max);
            difference.abs() > 1e4 * f64::EPSILON * scale * size
        });
        if broken {
            out.extend(i + 1..i + 4);
        }
    }
    out.sort_unstable();
    out.dedup();
    out
}

/// The segment of [`free_handle_segment`] with its handles' times at the
/// thirds of its own (a cubic in t: the Hermite piece whose end tangents
/// are three times each handle's offset over the span), their values by
/// the same least squares.
pub fn thirds_segment(ts: &[f64], values: &[Point], dim: usize, [a, b]: [usize; 2]) -> FreeSegment {
    let third = 1.0 / 3.0;
    handle_trial(ts, values, dim, [a, b], third, third, None).segment(ts, [a, b])
}

/// [`free_handle_segment`]'s least squares for handle times `alpha`,
/// `beta`; its residuals (each point's, coordinate by coordinate) pushed
/// onto `residuals` when given.
fn handle_trial(
    ts: &[f64],
    values: &[Point],
    dim: usize,
    [a, b]: [usize; 2],
    alpha: f64,
    beta: f64,
    mut residuals: Option<&mut Vec<f64>>,
) -> HandleTrial {
    let (ta, tb) = (ts[a], ts[b]);
    let span = tb - ta;
    let x = [ta, ta + alpha * span, tb - beta * span, tb];
    let us: Vec<f64> = (a + 1..b)
        .map(|i| super::animation::bezier_parameter(&x, ts[i]))
        .collect();
    // The normal equations of the two handle values, shared by every
    // coordinate.
    let (mut m11, mut m12, mut m22) = (0.0, 0.0, 0.0);
    let mut r1 = [0.0; super::MAX_DIM];
    let mut r2 = [0.0; super::MAX_DIM];
    for (k, &u) in us.iter().enumerate() {
        let v = 1.0 - u;
        let (b1, b2) = (3.0 * v * v * u, 3.0 * v * u * u);
        let (e0, e3) = (v * v * v, u * u * u);
        m11 += b1 * b1;
        m12 += b1 * b2;
        m22 += b2 * b2;
        for d in 0..dim {
            let rest = values[a + 1 + k][d] - e0 * values[a][d] - e3 * values[b][d];
            r1[d] += b1 * rest;
            r2[d] += b2 * rest;
        }
    }
    let one = us.len() == 1;
    let pull = 1e-14 * (m11 + m22).max(1e-300);
    let (m11, m22) = (m11 + pull, m22 + pull);
    let det = m11 * m22 - m12 * m12;
    let mut right = [0.0; super::MAX_DIM];
    let mut left = [0.0; super::MAX_DIM];
    for d in 0..dim {
        let chord = values[b][d] - values[a][d];
        let (g1, g2) = (values[a][d] + alpha * chord, values[b][d] - beta * chord);
        let (q1, q2) = (r1[d] + pull * g1, r2[d] + pull * g2);
        right[d] = (m22 * q1 - m12 * q2) / det;
        left[d] = (m11 * q2 - m12 * q1) / det;
        if one {
            // The nearest handles to g with b1 h1 + b2 h2 = rest: g moved
            // along (b1, b2).
            let (u, v) = (us[0], 1.0 - us[0]);
            let (b1, b2) = (3.0 * v * v * u, 3.0 * v * u * u);
            let rest = values[a + 1][d] - v * v * v * values[a][d] - u * u * u * values[b][d];
            let lambda = (rest - b1 * g1 - b2 * g2) / (b1 * b1 + b2 * b2);
            (right[d], left[d]) = (g1 + lambda * b1, g2 + lambda * b2);
        }
        if !(right[d].is_finite() && left[d].is_finite()) || us.is_empty() {
            (right[d], left[d]) = (g1, g2);
        }
    }
    let (mut squares, mut error) = (0.0, 0.0f64);
    for (k, &u) in us.iter().enumerate() {
        let v = 1.0 - u;
        let mut at = [0.0; super::MAX_DIM];
        for d in 0..dim {
            at[d] = v * v * v * values[a][d]
                + 3.0 * v * u * (v * right[d] + u * left[d])
                + u * u * u * values[b][d];
        }
        if let Some(r) = residuals.as_mut() {
            r.extend((0..dim).map(|d| values[a + 1 + k][d] - at[d]));
        }
        let e = distance(&at, &values[a + 1 + k], dim);
        squares += e * e;
        error = error.max(e);
    }
    if !error.is_finite() {
        error = f64::INFINITY;
        squares = f64::INFINITY;
    }
    HandleTrial {
        alpha,
        beta,
        right,
        left,
        squares,
        error,
    }
}

/// How far over the tolerance a segment may be before no farther end is
/// tried ([`fewest_segments`]).
const HOPELESS: f64 = 4.0;

/// The fewest keys (first and last point among them) of a fit whose
/// segments are each fitted alone, `segment_error(a, b)` bounding the error
/// of the one from point a to point b: a breadth-first shortest path from
/// the first point over the segments within `tol`, each point's scan
/// ending at the first segment over [`HOPELESS`] times `tol` (one that far
/// off is taken to be the end of the reach: Schneider's test for when
/// reparameterizing is worth it). `None` once the points the segments span
/// pass `budget`.
pub fn fewest_segments(
    n: usize,
    tol: f64,
    mut segment_error: impl FnMut(usize, usize) -> f64,
    budget: usize,
    deadline: Instant,
) -> Result<Option<Vec<usize>>, FitStop> {
    let mut before = vec![usize::MAX; n];
    before[0] = 0;
    let mut layer = vec![0usize];
    let mut work = 0usize;
    let mut clock = Clock::new(deadline);
    while before[n - 1] == usize::MAX {
        let mut next = Vec::new();
        for &a in &layer {
            for b in a + 1..n {
                clock.tick(b - a)?;
                work += b - a;
                if work > budget {
                    return Ok(None);
                }
                let error = if b > a + 1 { segment_error(a, b) } else { 0.0 };
                if error > HOPELESS * tol {
                    break;
                }
                if error <= tol && before[b] == usize::MAX {
                    before[b] = a;
                    next.push(b);
                }
            }
        }
        next.sort_unstable();
        layer = next;
    }
    Ok(Some(path_to_last(&before)))
}

/// The keys (first and last point among them) of a fit whose segments are
/// each fitted alone, `segment_error(a, b)` bounding the error of the one
/// from point a to point b: from each key, the farthest point a segment
/// reaches within `tol`, by doubling the reach, then bisecting between the
/// last that passed and the first that failed. (A segment that reaches a
/// point is taken to reach the ones before it; where it does not, a key
/// falls short of the farthest, never over the tolerance.)
pub fn farthest_reach(
    n: usize,
    tol: f64,
    mut segment_error: impl FnMut(usize, usize) -> f64,
    deadline: Instant,
) -> Result<Vec<usize>, FitStop> {
    let mut keys = vec![0];
    let mut a = 0;
    let mut clock = Clock::new(deadline);
    let mut segment_error = |a: usize, b: usize| -> Result<f64, FitStop> {
        clock.tick(b - a)?;
        Ok(segment_error(a, b))
    };
    while a < n - 1 {
        let (mut good, mut step) = (a + 1, 1);
        let mut bad = None;
        while bad.is_none() && good < n - 1 {
            let b = (a + 2 * step).min(n - 1);
            if segment_error(a, b)? <= tol {
                good = b;
                step *= 2;
            } else {
                bad = Some(b);
            }
        }
        if let Some(mut bad) = bad {
            while bad - good > 1 {
                let mid = good + (bad - good) / 2;
                if segment_error(a, mid)? <= tol {
                    good = mid;
                } else {
                    bad = mid;
                }
            }
        }
        keys.push(good);
        a = good;
    }
    Ok(keys)
}

/// One Newton step from `u` towards the parameter of the Hermite cubic
/// (ends `pa`, `pb`, u-tangents `lengths` along `da`, `db`) nearest `p`, on
/// `g = (C - p) . C'`, kept in [0, 1]; and the distance from `p` to `C(u)`.
#[allow(clippy::too_many_arguments)]
fn newton_parameter(
    pa: &Point,
    pb: &Point,
    da: &Point,
    db: &Point,
    lengths: [f64; 2],
    dim: usize,
    p: &Point,
    u: f64,
) -> (f64, f64) {
    let [w, w1, w2] = basis(u);
    let (mut g, mut slope) = (0.0, 0.0);
    let mut on = [0.0; super::MAX_DIM];
    for d in 0..dim {
        let m = [pa[d], pb[d], lengths[0] * da[d], lengths[1] * db[d]];
        let dot = |w: &[f64; 4]| w.iter().zip(&m).map(|(w, m)| w * m).sum::<f64>();
        let (c, c1, c2) = (dot(&w), dot(&w1), dot(&w2));
        on[d] = c;
        g += (c - p[d]) * c1;
        slope += c1 * c1 + (c - p[d]) * c2;
    }
    let next = if slope > 0.0 { u - g / slope } else { u };
    let next = if next.is_finite() {
        next.clamp(0.0, 1.0)
    } else {
        u
    };
    (next, distance(&on, p, dim))
}

/// A clamped knot vector of degree `p` in t: the first point's t `p + 1`
/// times, the t of each of `keys` between the first and the last, and the
/// last point's t `p + 1` times.
pub fn clamped_knots(ts: &[f64], keys: &[usize], p: usize) -> Vec<f64> {
    let (first, last) = (ts[keys[0]], ts[keys[keys.len() - 1]]);
    let inner = keys[1..keys.len() - 1].iter().map(|&k| ts[k]);
    std::iter::repeat_n(first, p + 1)
        .chain(inner)
        .chain(std::iter::repeat_n(last, p + 1))
        .collect()
}

/// The control points of the degree-p B-spline on `knots` (in t) nearest
/// the points in least squares at their times: the normal equations
/// `B^T B c = B^T P` are a band of half-width p (each point is under p + 1
/// basis functions), solved by Cholesky once for every coordinate (FITPACK's
/// fpcurf solves the same least squares by Givens rotations). Where that
/// fails (a control point with no point under its support), a
/// first-difference penalty of 1e-10 of the mean diagonal defines it.
/// `None` if even that system is not positive definite in f64.
pub fn bspline_control_points(
    ts: &[f64],
    values: &[Point],
    dim: usize,
    p: usize,
    knots: &[f64],
) -> Option<Vec<Point>> {
    let m = knots.len() - p - 1;
    let mut band = Band::zeros(m, p);
    let mut rhs = vec![[0.0; super::MAX_DIM]; m];
    let starts = &knots[p..m];
    for (&t, value) in ts.iter().zip(values) {
        let k = p + search::interval(starts, t);
        let b = nonzero_basis(knots, p, k, t);
        for r in 0..=p {
            let row = k - p + r;
            for c in 0..=r {
                *band.at_mut(row, k - p + c) += b[r] * b[c];
            }
            for d in 0..dim {
                rhs[row][d] += b[r] * value[d];
            }
        }
    }
    let system = match BandCholesky::new(band.clone()) {
        Some(system) => system,
        None => {
            let mean = (0..m).map(|i| band.at(i, i)).sum::<f64>() / m as f64;
            let pull = if mean > 0.0 { 1e-10 * mean } else { 1.0 };
            for j in 0..m - 1 {
                *band.at_mut(j, j) += pull;
                *band.at_mut(j + 1, j + 1) += pull;
                if p > 0 {
                    *band.at_mut(j + 1, j) -= pull;
                }
            }
            BandCholesky::new(band)?
        }
    };
    let mut points = vec![[0.0; super::MAX_DIM]; m];
    for d in 0..dim {
        let mut column: Vec<f64> = rhs.iter().map(|r| r[d]).collect();
        system.solve(&mut column);
        for (point, x) in points.iter_mut().zip(column) {
            point[d] = x;
        }
    }
    Some(points)
}

/// Finite-difference slopes at the keys: the secant at an end, the
/// mean of the two secants' rise over the run elsewhere.
fn key_slopes(ts: &[f64], values: &[Point], dim: usize, keys: &[usize]) -> Vec<Point> {
    let m = keys.len();
    (0..m)
        .map(|s| {
            let (a, b) = (keys[s.saturating_sub(1)], keys[(s + 1).min(m - 1)]);
            let mut slope = [0.0; super::MAX_DIM];
            for d in 0..dim {
                slope[d] = (values[b][d] - values[a][d]) / (ts[b] - ts[a]);
            }
            slope
        })
        .collect()
}

/// Newton steps [`local_distance`] takes at most.
const LOCAL_STEPS: usize = 8;

/// An upper bound of the distance from `p` to `curve`, found near `t` (on
/// its segment `segment`): the nearest of `C(t)` and the points a few
/// safeguarded Newton steps on `g = (C - p) . C'` (half the derivative of
/// the squared distance) reach within the segment. Not the global nearest
/// point (`super::nearest`), but never nearer than it: a point whose bound
/// is within a tolerance needs no global search.
pub fn local_distance(curve: &dyn Curve, segment: usize, t: f64, p: &Point) -> f64 {
    let dim = curve.dimension();
    let breaks = curve.breaks();
    let (lo, hi) = (breaks[segment], breaks[segment + 1]);
    let mut bracket = Bracket::new((lo, hi));
    let mut x = t.clamp(lo, hi);
    let mut best = f64::INFINITY;
    for _ in 0..LOCAL_STEPS {
        let jet = curve.evaluate(segment, x, Order::Second);
        best = best.min(distance(&jet.value, p, dim));
        let (mut g, mut slope) = (0.0, 0.0);
        for d in 0..dim {
            let e = jet.value[d] - p[d];
            g += e * jet.d1[d];
            slope += jet.d1[d] * jet.d1[d] + e * jet.d2[d];
        }
        x = bracket.step(x, g, slope, 0.0);
        if bracket.done || !x.is_finite() {
            break;
        }
    }
    best
}

/// The keys after one round of refinement: in each interval between
/// consecutive keys whose worst point's error is over `tol`, that point
/// becomes a key. When that would pass `max_keys`, only the worst of those
/// intervals get one, up to it. `None` when nothing is inserted. With
/// `keys_held` false (a B-spline's knots, which its curve does not pass
/// through) the keys' own points count too, and the interval's middle
/// point is made a key.
pub fn refine(
    keys: &[usize],
    errors: &[f64],
    tol: f64,
    max_keys: usize,
    keys_held: bool,
) -> Option<Vec<usize>> {
    let mut worst: Vec<(f64, usize)> = keys
        .windows(2)
        .filter_map(|w| {
            let (a, b) = (w[0], w[1]);
            let span = if keys_held { a + 1..b } else { a..b + 1 };
            let (e, k) = span
                .map(|k| (errors[k], k))
                .fold((f64::NEG_INFINITY, 0), |m, x| if x.0 > m.0 { x } else { m });
            // A least-squares curve's error spreads over its interval: the
            // interval is halved (at its middle point), as adaptive knot
            // placement does.
            let k = match k {
                _ if b - a < 2 => return None,
                _ if !keys_held => a + (b - a) / 2,
                k => k,
            };
            (e > tol).then_some((e, k))
        })
        .collect();
    let room = max_keys.saturating_sub(keys.len());
    if worst.is_empty() || room == 0 {
        return None;
    }
    worst.sort_unstable_by(|x, y| y.0.total_cmp(&x.0));
    worst.dedup_by_key(|w| w.1);
    worst.truncate(room);
    let mut out: Vec<usize> = keys
        .iter()
        .copied()
        .chain(worst.into_iter().map(|(_, k)| k))
        .collect();
    out.sort_unstable();
    out.dedup();
    Some(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn far() -> Instant {
        Instant::now() + std::time::Duration::from_secs(60)
    }

    fn points(ys: &[f64]) -> Vec<Point> {
        ys.iter().map(|&y| [y, 0.0, 0.0, 0.0]).collect()
    }

    /// The baked F-curve segment of tests/fixtures/fit/make_points.py:
    /// frames 1 to 25, values 0 to 2, handles (8, 0.5) and (17, 2.0), at
    /// every frame (u by bisection, as the script finds it).
    fn baked_segment() -> (Vec<f64>, Vec<Point>) {
        baked([1.0, 8.0, 17.0, 25.0], [0.0, 0.5, 2.0, 2.0])
    }

    fn baked(x: [f64; 4], y: [f64; 4]) -> (Vec<f64>, Vec<Point>) {
        let bezier = |p: [f64; 4], u: f64| {
            let v = 1.0 - u;
            v * v * v * p[0] + 3.0 * v * v * u * p[1] + 3.0 * v * u * u * p[2] + u * u * u * p[3]
        };
        let mut ts = Vec::new();
        let mut values = Vec::new();
        for frame in x[0] as i32..=x[3] as i32 {
            let (mut lo, mut hi) = (0.0, 1.0);
            for _ in 0..200 {
                let mid = (lo + hi) / 2.0;
                if bezier(x, mid) < frame as f64 {
                    lo = mid
                } else {
                    hi = mid
                }
            }
            ts.push((frame as f64 - x[0]) / 24.0);
            values.push([bezier(y, (lo + hi) / 2.0), 0.0, 0.0, 0.0]);
        }
        (ts, values)
    }

    #[test]
    fn cubic_breaks_are_found_beside_a_jump_of_the_third_derivative() {
        // t^3, and past t = 1 also 2 (t - 1)^3: one break, at point 10.
        let ts: Vec<f64> = (0..=20).map(|k| k as f64 / 10.0).collect();
        let f = |t: f64| {
            t * t * t
                + if t > 1.0 {
                    2.0 * (t - 1.0).powi(3)
                } else {
                    0.0
                }
        };
        let values: Vec<Point> = ts.iter().map(|&t| [f(t), 1.0 - t * t, 0.0, 0.0]).collect();
        assert_eq!(cubic_breaks(&ts, &values, 2), vec![8, 9, 10, 11, 12]);
        let smooth: Vec<Point> = ts.iter().map(|&t| [t * t * t - t, 0.0, 0.0, 0.0]).collect();
        assert!(cubic_breaks(&ts, &smooth, 1).is_empty());
    }

    #[test]
    fn a_free_handle_segment_recovers_the_bezier_it_samples() {
        let (ts, values) = baked_segment();
        let fit = free_handle_segment(&ts, &values, 1, [0, 24], 0.0);
        // The handles' times and values: (8 - 1) / 24 s after the first
        // key at 0.5, (25 - 17) / 24 s before the second at 2.0.
        assert!(fit.error < 1e-12, "{fit:?}");
        assert!((fit.right.0 - 7.0 / 24.0).abs() < 1e-9, "{fit:?}");
        assert!((fit.left.0 - 16.0 / 24.0).abs() < 1e-9, "{fit:?}");
        assert!((fit.right.1[0] - 0.5).abs() < 1e-9 && (fit.left.1[0] - 2.0).abs() < 1e-9);
    }

    #[test]
    fn chord_and_uniform_parameters() {
        let v = points(&[0.0, 1.0, 3.0]);
        assert_eq!(parameterize(&v, 1, 1.0), Ok(vec![0.0, 1.0 / 3.0, 1.0]));
        assert_eq!(parameterize(&v, 1, 0.0), Ok(vec![0.0, 0.5, 1.0]));
        // sqrt(1) / (1 + sqrt(2)).
        let c = parameterize(&v, 1, 0.5).unwrap();
        assert_eq!(c[1], 1.0 / (1.0 + 2f64.sqrt()));
        assert_eq!(parameterize(&points(&[0.0, 1.0, 1.0]), 1, 1.0), Err(2));
    }

    /// Every subset of points in order, the fewest that pass `test`.
    fn brute_force(ts: &[f64], v: &[Point], tol: f64, test: PolylineTest) -> usize {
        let n = v.len();
        (0u32..1 << (n - 2))
            .filter_map(|mask| {
                let keys: Vec<usize> = std::iter::once(0)
                    .chain((1..n - 1).filter(|k| mask & (1 << (k - 1)) != 0))
                    .chain([n - 1])
                    .collect();
                keys.windows(2)
                    .all(|w| match test {
                        PolylineTest::AtTime => segment_within(ts, v, 1, w[0], w[1], tol),
                        PolylineTest::Distance => chord_within(v, 1, w[0], w[1], tol),
                    })
                    .then_some(keys.len())
            })
            .min()
            .unwrap()
    }

    #[test]
    fn the_fewest_polyline_keys_are_the_fewest() {
        // A pseudo-random walk; every subset of 14 points checked.
        let mut state = 7u64;
        let mut next = || {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (state >> 11) as f64 / (1u64 << 53) as f64
        };
        for _ in 0..20 {
            let ts: Vec<f64> = (0..14).map(|i| i as f64 + 0.5 * next()).collect();
            let mut y = 0.0;
            let v: Vec<Point> = (0..14)
                .map(|_| {
                    y += next() - 0.5;
                    [y, 0.0, 0.0, 0.0]
                })
                .collect();
            for tol in [0.05, 0.2, 0.5] {
                let keys =
                    fewest_polyline_keys(&ts, &v, 1, tol, PolylineTest::AtTime, usize::MAX, far())
                        .unwrap()
                        .unwrap();
                assert!(
                    keys.windows(2)
                        .all(|w| segment_within(&ts, &v, 1, w[0], w[1], tol))
                );
                assert_eq!(keys.len(), brute_force(&ts, &v, tol, PolylineTest::AtTime));
            }
        }
    }

    #[test]
    fn points_on_a_line_need_two_keys() {
        let ts: Vec<f64> = (0..50).map(|i| i as f64 * 0.1).collect();
        let v: Vec<Point> = ts
            .iter()
            .map(|t| [2.0 * t - 1.0, 3.0 - t, 0.0, 0.0])
            .collect();
        let keys = fewest_polyline_keys(&ts, &v, 2, 1e-9, PolylineTest::AtTime, usize::MAX, far())
            .unwrap()
            .unwrap();
        assert_eq!(keys, vec![0, 49]);
        assert_eq!(douglas_peucker(&v, 2, 1e-9, far()).unwrap(), vec![0, 49]);
    }

    #[test]
    fn douglas_peucker_keeps_the_corner() {
        // An L: the corner is the only point farther than 0.1 from the chord.
        let v: Vec<Point> = [[0.0, 0.0], [0.5, 0.0], [1.0, 0.0], [1.0, 0.5], [1.0, 1.0]]
            .iter()
            .map(|p| [p[0], p[1], 0.0, 0.0])
            .collect();
        assert_eq!(douglas_peucker(&v, 2, 0.1, far()).unwrap(), vec![0, 2, 4]);
    }

    #[test]
    fn least_squares_tangents_recover_a_cubic() {
        // y = t^3 - t on [0, 2] is one Hermite segment, with slopes -1 and 11.
        let ts: Vec<f64> = (0..=40).map(|i| i as f64 * 0.05).collect();
        let v: Vec<Point> = ts.iter().map(|t| [t * t * t - t, 0.0, 0.0, 0.0]).collect();
        let m = hermite_tangents(&ts, &v, 1, &[0, 40]);
        assert!(
            (m[0][0] + 1.0).abs() < 1e-6 && (m[1][0] - 11.0).abs() < 1e-6,
            "{m:?}"
        );
    }

    #[test]
    fn aligned_tangents_recover_a_cubic_beziers_shape() {
        // A cubic Bezier (0,0) (1,2) (3,2) (4,0) sampled at uneven u, the
        // points given chord-length times (as points without t are): the
        // fit finds the handles along the end directions, a handle
        // sqrt(5) long is a u-tangent 3 sqrt(5) (dP/dt = 3 (1, 2) on t in
        // [0, 1]): to 2%, the points to 3e-3 of a chord of 4 (alternating
        // least squares and reparameterization converges slowly).
        let bez = |u: f64| {
            let v = 1.0 - u;
            let c = [v * v * v, 3.0 * v * v * u, 3.0 * v * u * u, u * u * u];
            [
                c[1] * 1.0 + c[2] * 3.0 + c[3] * 4.0,
                c[1] * 2.0 + c[2] * 2.0,
                0.0,
                0.0,
            ]
        };
        let us: Vec<f64> = (0..=60).map(|i| (i as f64 / 60.0).powf(1.3)).collect();
        let values: Vec<Point> = us.iter().map(|&u| bez(u)).collect();
        let ts = parameterize(&values, 2, 1.0).unwrap();
        let mut dirs = point_directions(&values, 2);
        let s = 5f64.sqrt();
        dirs[0] = [1.0 / s, 2.0 / s, 0.0, 0.0];
        dirs[60] = [1.0 / s, -2.0 / s, 0.0, 0.0];
        let (out, into) = aligned_tangents(&ts, &values, 2, &[0, 60], (&dirs, &dirs), None)[0];
        let error = aligned_segment_error(&ts, &values, 2, [0, 60], (&dirs, &dirs), None);
        assert!(error < 3e-3, "{error} {out:?} {into:?}");
        assert!(
            (out[0] - 3.0).abs() < 0.05 && (out[1] - 6.0).abs() < 0.1,
            "{out:?}"
        );
        assert!(
            (into[0] - 3.0).abs() < 0.05 && (into[1] + 6.0).abs() < 0.1,
            "{into:?}"
        );
    }

    #[test]
    fn the_farthest_reach_of_segments_within_a_tolerance() {
        // Segments may span at most 5 points: keys every 5.
        let keys =
            farthest_reach(23, 1.0, |a, b| if b - a <= 5 { 0.0 } else { 2.0 }, far()).unwrap();
        assert_eq!(keys, vec![0, 5, 10, 15, 20, 22]);
        assert_eq!(
            farthest_reach(2, 1.0, |_, _| 5.0, far()).unwrap(),
            vec![0, 1]
        );
        // The farthest first step is not the fewest: 0 -> 6 leaves 6 -> 12 too
        // far, 0 -> 4 -> 12 is two segments.
        let error = |a: usize, b: usize| match (a, b) {
            (0, b) if b <= 6 => 0.0,
            (4, _) => 0.0,
            (6, b) if b <= 9 => 0.0,
            (9, _) => 0.0,
            _ => 2.0,
        };
        assert_eq!(
            farthest_reach(13, 1.0, error, far()).unwrap(),
            vec![0, 6, 9, 12]
        );
        assert_eq!(
            fewest_segments(13, 1.0, error, usize::MAX, far()).unwrap(),
            Some(vec![0, 4, 12])
        );
    }

    #[test]
    fn least_squares_control_points_recover_a_b_spline() {
        // A cubic B-spline on knots [0^4, 1, 2.5, 4^4] sampled at 80 times:
        // its own control points come back.
        let knots = [0.0, 0.0, 0.0, 0.0, 1.0, 2.5, 4.0, 4.0, 4.0, 4.0];
        let control = [1.0, -2.0, 3.0, 0.5, 2.0, -1.0];
        let ts: Vec<f64> = (0..80).map(|i| i as f64 * 4.0 / 79.0).collect();
        let values: Vec<Point> = ts
            .iter()
            .map(|&t| {
                let k = 3 + search::interval(&knots[3..6], t);
                let b = nonzero_basis(&knots, 3, k, t);
                [
                    (0..4).map(|r| b[r] * control[k - 3 + r]).sum(),
                    0.0,
                    0.0,
                    0.0,
                ]
            })
            .collect();
        let fitted = bspline_control_points(&ts, &values, 1, 3, &knots).unwrap();
        for (got, want) in fitted.iter().zip(control) {
            assert!((got[0] - want).abs() < 1e-8, "{fitted:?}");
        }
        assert_eq!(
            clamped_knots(&[0.0, 1.0, 2.5, 3.0, 4.0], &[0, 1, 2, 4], 3),
            knots.to_vec()
        );
    }

    #[test]
    fn the_corners_of_an_l_and_a_zigzag() {
        let at = |x: f64, y: f64| [x, y, 0.0, 0.0];
        // An L of 21 points, the corner at (10, 0): one corner, there.
        let l: Vec<Point> = (0..=10)
            .map(|i| at(i as f64, 0.0))
            .chain((1..=10).map(|i| at(10.0, i as f64)))
            .collect();
        let found = corners(&l, 2, 45f64.to_radians(), 2.0);
        assert_eq!(
            found,
            vec![Corner {
                at: 10,
                from: 8,
                to: 12
            }]
        );
        // A gentle arc turns 1 degree per point: no corner at 45.
        let arc: Vec<Point> = (0..=90)
            .map(|i| {
                let a = (i as f64).to_radians();
                at(50.0 * a.cos(), 50.0 * a.sin())
            })
            .collect();
        assert!(corners(&arc, 2, 45f64.to_radians(), 2.0).is_empty());
        let (arriving, leaving) = broken_directions(&l, 2, &found);
        assert_eq!((arriving[10], leaving[10]), (at(1.0, 0.0), at(0.0, 1.0)));
    }

    #[test]
    fn refinement_inserts_the_worst_point_of_each_interval_over() {
        let errors = [0.0, 0.3, 0.5, 0.0, 0.2, 0.1, 0.0];
        let r =
            |keys: &[usize], errors: &[f64], tol, max, held| refine(keys, errors, tol, max, held);
        assert_eq!(
            r(&[0, 3, 6], &errors, 0.25, 10, true),
            Some(vec![0, 2, 3, 6])
        );
        assert_eq!(
            r(&[0, 3, 6], &errors, 0.15, 10, true),
            Some(vec![0, 2, 3, 4, 6])
        );
        assert_eq!(
            r(&[0, 3, 6], &errors, 0.15, 4, true),
            Some(vec![0, 2, 3, 6])
        );
        assert_eq!(r(&[0, 3, 6], &errors, 0.6, 10, true), None);
        // Knots a curve does not pass through: an interval over, its ends
        // counted, is halved.
        let errors = [0.0, 0.1, 0.0, 0.9, 0.0, 0.2, 0.0];
        assert_eq!(
            r(&[0, 3, 6], &errors, 0.5, 10, false),
            Some(vec![0, 1, 3, 4, 6])
        );
        assert_eq!(r(&[0, 3, 6], &errors, 0.5, 10, true), None);
    }
}
