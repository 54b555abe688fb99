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
//!   best in least squares.
//! - [`refine`]: inserts the worst point of each interval that is over.

use std::time::Instant;

use super::Point;
use super::hermite::hermite_cubic;
use super::nearest::distance;
use super::tridiagonal::Tridiagonal;

/// Why a fit stopped short.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FitStop {
    /// The deadline passed.
    Deadline,
}

/// How many inner steps pass between two looks at the clock.
const CLOCK_STRIDE: usize = 1 << 14;

/// Looks at the clock every [`CLOCK_STRIDE`] calls.
struct Clock {
    deadline: Instant,
    ticks: usize,
}

impl Clock {
    fn new(deadline: Instant) -> Self {
        Self { deadline, ticks: 0 }
    }

    fn tick(&mut self) -> Result<(), FitStop> {
        self.ticks += 1;
        if self.ticks.is_multiple_of(CLOCK_STRIDE) && Instant::now() > self.deadline {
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
                clock.tick()?;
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
    let mut keys = vec![n - 1];
    while let Some(&k) = keys.last().filter(|&&k| k != 0) {
        keys.push(before[k]);
    }
    keys.reverse();
    Ok(Some(keys))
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
            clock.tick()?;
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
            let [_, h10, _, h11] = basis(u);
            let (ga, gb) = (h * h10, h * h11);
            diag[s] += ga * ga;
            upper[s] += ga * gb;
            diag[s + 1] += gb * gb;
            for d in 0..dim {
                let fixed = hermite_value(values[a][d], values[b][d], 0.0, 0.0, u);
                let r = values[k][d] - fixed;
                rhs[s][d] += ga * r;
                rhs[s + 1][d] += gb * r;
            }
        }
    }
    let guesses = key_slopes(ts, values, dim, keys);
    let scale = diag.iter().sum::<f64>() / m as f64;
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

/// The Hermite basis `[H00, H10, H01, H11]` at `u` (course notes, "Cubic
/// Hermite Interpolation"), with `H10`, `H11` weighing derivatives in u.
fn basis(u: f64) -> [f64; 4] {
    let (u2, u3) = (u * u, u * u * u);
    [
        2.0 * u3 - 3.0 * u2 + 1.0,
        u3 - 2.0 * u2 + u,
        -2.0 * u3 + 3.0 * u2,
        u3 - u2,
    ]
}

/// The Hermite cubic with end values `p0`, `p1` and end derivatives (in u)
/// `m0`, `m1`, at `u`.
fn hermite_value(p0: f64, p1: f64, m0: f64, m1: f64, u: f64) -> f64 {
    let c = hermite_cubic(p0, p1, m0, m1);
    ((c[3] * u + c[2]) * u + c[1]) * u + c[0]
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

/// The keys after one round of refinement: in each interval between
/// consecutive keys whose worst point's error is over `tol`, that point
/// becomes a key. When that would pass `max_keys`, only the worst of those
/// intervals get one, up to it. `None` when nothing is inserted.
pub fn refine(keys: &[usize], errors: &[f64], tol: f64, max_keys: usize) -> Option<Vec<usize>> {
    let mut worst: Vec<(f64, usize)> = keys
        .windows(2)
        .filter_map(|w| {
            let (e, k) = (w[0] + 1..w[1])
                .map(|k| (errors[k], k))
                .fold((f64::NEG_INFINITY, 0), |m, x| if x.0 > m.0 { x } else { m });
            (e > tol).then_some((e, k))
        })
        .collect();
    let room = max_keys.saturating_sub(keys.len());
    if worst.is_empty() || room == 0 {
        return None;
    }
    if worst.len() > room {
        worst.sort_unstable_by(|x, y| y.0.total_cmp(&x.0));
        worst.truncate(room);
    }
    let mut out: Vec<usize> = keys
        .iter()
        .copied()
        .chain(worst.into_iter().map(|(_, k)| k))
        .collect();
    out.sort_unstable();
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
    fn refinement_inserts_the_worst_point_of_each_interval_over() {
        let errors = [0.0, 0.3, 0.5, 0.0, 0.2, 0.1, 0.0];
        assert_eq!(
            refine(&[0, 3, 6], &errors, 0.25, 10),
            Some(vec![0, 2, 3, 6])
        );
        assert_eq!(
            refine(&[0, 3, 6], &errors, 0.15, 10),
            Some(vec![0, 2, 3, 4, 6])
        );
        assert_eq!(refine(&[0, 3, 6], &errors, 0.15, 4), Some(vec![0, 2, 3, 6]));
        assert_eq!(refine(&[0, 3, 6], &errors, 0.6, 10), None);
    }
}
