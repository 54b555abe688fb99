//! The point of a curve nearest to a given point: the global minimum of the
//! distance, not a local Newton result that depends on a start guess.
//!
//! Branch and bound over the segments and their halves: a piece lies in the
//! convex hull of its control points (course notes, "Curvas de Bezier"; for
//! a rational piece with positive weights too), so the distance from the
//! point to their bounding box bounds the piece's distance from below,
//! while points of the curve bound the minimum from above. Pieces are taken
//! nearest box first; one whose box is no nearer than the best point found
//! is dropped. A piece is settled once the polynomial
//! `g = (C - p) . C'` (half the derivative of the squared distance; for a
//! rational `C = A / w`, the numerator `(A - p w) . (A' w - A w')`, of the
//! same sign) has at most one sign change on it ([`super::roots`]): the
//! minimum on it is then at an end, or at the root where g turns from
//! negative to positive, polished by bracketed Newton. Otherwise it is
//! halved (de Casteljau).
//!
//! A cubic Bezier in (time, value) (animation_curve) is a Bezier curve in
//! its own variable `u` when every dimension keeps the same control times,
//! and is searched so, its `u` put in t through the times ([`Clock`]).
//! When the dimensions' times differ there is no common variable but t:
//! the segment is halved in t, each dimension's Bezier clipped to the `u`
//! where its time falls in the half (whose box bounds the curve there, as
//! before), the curve offered at every part's ends and middle, down to
//! parts of 2^-16 of the segment, each then searched by golden section
//! (the distance is taken to have one minimum on so short a part).

use std::cmp::Ordering;
use std::collections::BinaryHeap;

use super::bernstein::{self, Clock, Piece};
use super::roots::{self, Leaf, Stop, Work};
use super::{Curve, Order, Point, largest_magnitude};

/// The nearest point found.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Nearest {
    pub t: f64,
    pub value: Point,
    pub distance: f64,
}

/// The Euclidean norm of the first `dim` coordinates of `a - b`, scaled so
/// that large finite coordinates do not overflow.
pub fn distance(a: &Point, b: &Point, dim: usize) -> f64 {
    let m = (0..dim).fold(0.0f64, |m, d| m.max((a[d] - b[d]).abs()));
    if m == 0.0 || !m.is_finite() {
        return m;
    }
    m * (0..dim)
        .map(|d| ((a[d] - b[d]) / m).powi(2))
        .sum::<f64>()
        .sqrt()
}

/// The power of two at or below `x` (1 for 0 or a value beyond f64's
/// normal range), by which a scale divides exactly.
fn power_of_two_near(x: f64) -> f64 {
    if !x.is_normal() {
        return 1.0;
    }
    f64::from_bits(x.to_bits() & 0x7ff0_0000_0000_0000)
}

/// The distance from `p` to the bounding box of a piece's control points.
fn box_distance(piece: &Piece, p: &Point) -> f64 {
    distance_to_box(&piece.bounding_box(), p)
}

/// The distance from `p` to a box, `[lo, hi]` per dimension.
fn distance_to_box(bounds: &[[f64; 2]], p: &Point) -> f64 {
    let mut gap = [0.0; super::MAX_DIM];
    for (d, [lo, hi]) in bounds.iter().enumerate() {
        gap[d] = (lo - p[d]).max(p[d] - hi).max(0.0);
    }
    distance(&gap, &[0.0; super::MAX_DIM], bounds.len())
}

/// The control values of `g` on a piece, and the rounding they carry: each
/// factor's differences are off by about an ulp of the coordinates' size
/// times the degree, its offsets from p by an ulp of both sizes.
///
/// Coordinates and `p` are first divided by a power of two near their size
/// (exactly, so that the signs are those of the unscaled `g`): `g` is of
/// their size squared, which leaves f64 below 1e-154 and above 1e154.
fn gradient(piece: &Piece, p: &Point) -> (Vec<f64>, f64) {
    let dim = piece.control.len();
    let n = piece.points() as f64;
    let eps = f64::EPSILON;
    let size = piece
        .control
        .iter()
        .map(|r| largest_magnitude(r))
        .fold(0.0, f64::max);
    let far = (0..dim).fold(0.0f64, |m, d| m.max(p[d].abs()));
    let inv = 1.0 / power_of_two_near(size.max(far));
    let (size, far) = (size * inv, far * inv);
    let p: Point = std::array::from_fn(|d| p[d] * inv);
    let scaled = Piece {
        control: piece
            .control
            .iter()
            .map(|r| r.iter().map(|x| x * inv).collect())
            .collect(),
        weights: piece.weights.clone(),
    };
    let piece = &scaled;
    let mut g: Vec<f64> = Vec::new();
    let mut noise = 0.0;
    let mut add = |term: Vec<f64>| {
        if g.is_empty() {
            g = term;
        } else {
            g.iter_mut().zip(term).for_each(|(a, b)| *a += b);
        }
    };
    match &piece.weights {
        None => {
            for (d, row) in piece.control.iter().enumerate() {
                let e: Vec<f64> = row.iter().map(|x| x - p[d]).collect();
                let de = bernstein::derivative(row);
                noise += largest_magnitude(&e) * 2.0 * n * eps * size
                    + largest_magnitude(&de) * eps * (size + far);
                add(bernstein::product(&e, &de));
            }
        }
        Some(w) => {
            let dw = bernstein::derivative(w);
            let sw = largest_magnitude(w);
            for (d, row) in piece.control.iter().enumerate() {
                let a: Vec<f64> = row.iter().zip(w).map(|(x, w)| x * w).collect();
                let e: Vec<f64> = a.iter().zip(w).map(|(a, w)| a - p[d] * w).collect();
                let q = bernstein::product(&bernstein::derivative(&a), w);
                let r = bernstein::product(&a, &dw);
                let num: Vec<f64> = q.iter().zip(&r).map(|(q, r)| q - r).collect();
                let sa = largest_magnitude(&a);
                noise += largest_magnitude(&e) * 4.0 * n * eps * sa * sw
                    + largest_magnitude(&num) * eps * (sa + far * sw);
                add(bernstein::product(&e, &num));
            }
        }
    }
    (g, 8.0 * noise)
}

/// The width, as a fraction of its segment, below which a part of a
/// segment without a common variable is no longer halved.
const TIME_LEAF: f64 = 1.0 / (1u32 << 16) as f64;
/// Golden-section steps on such a part: it shrinks to 2^-46 of the segment.
const GOLDEN_STEPS: usize = 46;

/// Golden-section search for the nearest point on `[t0, t1]` of a segment,
/// each point tried offered to `best`.
fn golden(curve: &dyn Curve, segment: usize, [mut lo, mut hi]: [f64; 2], best: &mut Best) {
    let r = 0.5 * (5f64.sqrt() - 1.0);
    let at = |t: f64, best: &mut Best| {
        let v = curve.evaluate(segment, t, Order::Value).value;
        best.offer_value(t, v)
    };
    let (mut a, mut b) = (hi - r * (hi - lo), lo + r * (hi - lo));
    let (mut fa, mut fb) = (at(a, best), at(b, best));
    for _ in 0..GOLDEN_STEPS {
        if fa <= fb {
            (hi, b, fb) = (b, a, fa);
            a = hi - r * (hi - lo);
            fa = at(a, best);
        } else {
            (lo, a, fa) = (a, b, fb);
            b = lo + r * (hi - lo);
            fb = at(b, best);
        }
        if hi <= lo || hi.is_nan() {
            break;
        }
    }
}

/// Segment `segment` over the times `[t0, t1]` when its dimensions keep
/// different clocks: each dimension's Bezier clipped to the `u` where its
/// time lies in the range, so that the box of the controls holds the curve
/// over those times.
fn in_time(curve: &dyn Curve, clock: &Clock, segment: usize, [t0, t1]: [f64; 2]) -> Piece {
    let whole = Piece::of(curve, segment);
    let control = whole
        .control
        .iter()
        .enumerate()
        .map(|(d, row)| {
            let (ua, ub) = (clock.u(d, t0), clock.u(d, t1));
            if ub > ua {
                bernstein::clip(row, ua, ub)
            } else {
                vec![bernstein::eval(row, ua).0]
            }
        })
        .collect();
    Piece {
        control,
        weights: None,
    }
}

/// A piece waiting in the queue: segment, part of its variable, and the
/// lower bound of its distance.
#[derive(Debug, Clone, Copy)]
struct Pending {
    bound: f64,
    segment: usize,
    part: [f64; 2],
}

impl PartialEq for Pending {
    fn eq(&self, other: &Self) -> bool {
        self.cmp(other) == Ordering::Equal
    }
}

impl Eq for Pending {}

impl PartialOrd for Pending {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

impl Ord for Pending {
    /// The nearest box first (the heap is a max-heap).
    fn cmp(&self, other: &Self) -> Ordering {
        other.bound.total_cmp(&self.bound)
    }
}

/// Distances this close (relative) are a tie: the two points' distances
/// differ by the rounding of their evaluation, not by the curve (an exactly
/// symmetric curve's two nearest points come out a few ulps apart).
const TIE: f64 = 8.0 * f64::EPSILON;

/// The best point so far; ties go to the smaller t.
struct Best {
    dim: usize,
    p: Point,
    found: Option<Nearest>,
}

impl Best {
    fn distance(&self) -> f64 {
        self.found.map_or(f64::INFINITY, |b| b.distance)
    }

    fn offer(&mut self, curve: &dyn Curve, segment: usize, t: f64) {
        self.offer_value(t, curve.evaluate(segment, t, Order::Value).value);
    }

    /// Offers the curve's `value` at `t`; its distance.
    fn offer_value(&mut self, t: f64, value: Point) -> f64 {
        let distance = distance(&value, &self.p, self.dim);
        let better = match self.found {
            None => true,
            Some(b) => {
                let tie = (distance - b.distance).abs() <= TIE * b.distance;
                if tie { t < b.t } else { distance < b.distance }
            }
        };
        if better {
            self.found = Some(Nearest { t, value, distance });
        }
        distance
    }
}

/// The point of `curve` nearest to `p` over its whole domain.
pub fn nearest(curve: &dyn Curve, p: &Point, work: &mut Work) -> Result<Nearest, Stop> {
    Prepared::new(curve).nearest(p, work)
}

/// What every search on one curve starts from, made once for many points
/// (`/v1/fit` measures every recorded point): the curve's values at its
/// breaks, and each segment's piece and clock. [`Prepared::nearest`] does
/// what [`nearest`] does, the same operations in the same order.
pub struct Prepared<'c> {
    curve: &'c dyn Curve,
    break_values: Vec<Point>,
    /// Whether the piece of each segment of positive width (none for a
    /// step) is finite, and its bounding box.
    pieces: Vec<Option<(bool, Vec<[f64; 2]>)>>,
    clocks: Vec<Clock>,
}

impl<'c> Prepared<'c> {
    pub fn new(curve: &'c dyn Curve) -> Self {
        let breaks = curve.breaks();
        let segments = curve.segment_count();
        let break_values = breaks
            .iter()
            .enumerate()
            .map(|(j, &t)| curve.evaluate(j.min(segments - 1), t, Order::Value).value)
            .collect();
        let pieces = (0..segments)
            .map(|s| {
                (curve.degree() > 0 && breaks[s + 1] > breaks[s]).then(|| {
                    let piece = Piece::of(curve, s);
                    (piece.is_finite(), piece.bounding_box())
                })
            })
            .collect();
        let clocks = (0..segments).map(|s| Clock::of(curve, s)).collect();
        Self {
            curve,
            break_values,
            pieces,
            clocks,
        }
    }

    /// The point of the curve nearest to `p` over its whole domain.
    pub fn nearest(&self, p: &Point, work: &mut Work) -> Result<Nearest, Stop> {
        let curve = self.curve;
        let breaks = curve.breaks();
        let mut search = Search {
            best: Best {
                dim: curve.dimension(),
                p: *p,
                found: None,
            },
            queue: BinaryHeap::new(),
            work,
        };
        // The curve at every break: the upper bound to start with, and all
        // the values a step curve takes.
        for (&t, &value) in breaks.iter().zip(&self.break_values) {
            search.work.charge(curve.cost())?;
            search.best.offer_value(t, value);
        }
        let n = (curve.degree() + 1) as f64;
        let rows = (curve.dimension() + usize::from(curve.bernstein_weights(0).is_some())) as f64;
        for (segment, piece) in self.pieces.iter().enumerate() {
            let Some((finite, bounds)) = piece else {
                continue;
            };
            search.work.charge(rows * n * n)?;
            if !finite {
                return Err(Stop::NotFinite);
            }
            search.push_bounded(distance_to_box(bounds, p), segment, [0.0, 1.0]);
        }
        // Clipping, g (a product per dimension, twice for a rational piece),
        // halving, and two evaluations of the curve.
        let per_piece = 8.0 * rows * n * n + 2.0 * curve.cost();
        while let Some(next) = search.queue.pop() {
            // A part whose box is within a tie of the best may hold a tie
            // at a smaller t.
            if next.bound > search.best.distance() * (1.0 + TIE) {
                break;
            }
            search.work.charge(per_piece)?;
            let clock = &self.clocks[next.segment];
            if clock.shared() {
                search.clip(curve, clock, next)?;
            } else {
                search.in_time(curve, clock, next)?;
            }
        }
        Ok(search.best.found.unwrap_or(Nearest {
            t: breaks[0],
            value: curve.evaluate(0, breaks[0], Order::Value).value,
            distance: f64::NAN,
        }))
    }
}

/// A best-first search: the nearest point so far, and the parts of
/// segments whose box may hold a nearer one, nearest box first.
struct Search<'w> {
    best: Best,
    queue: BinaryHeap<Pending>,
    work: &'w mut Work,
}

impl Search<'_> {
    /// Queues `part` of `segment` (drawn as `piece`) while its box may hold
    /// a point nearer than the best so far.
    fn push(&mut self, piece: &Piece, segment: usize, part: [f64; 2]) {
        self.push_bounded(box_distance(piece, &self.best.p), segment, part);
    }

    /// Queues `part` of `segment` whose box is `bound` from the point,
    /// while that may hold a point nearer than the best so far.
    fn push_bounded(&mut self, bound: f64, segment: usize, part: [f64; 2]) {
        if bound <= self.best.distance() * (1.0 + TIE) {
            self.queue.push(Pending {
                bound,
                segment,
                part,
            });
        }
    }

    /// A part of a segment whose coordinates have a clock of their own
    /// (parts in t): offered at ends and middle, then golden-section
    /// searched once small, or halved.
    fn in_time(&mut self, curve: &dyn Curve, clock: &Clock, next: Pending) -> Result<(), Stop> {
        let (segment, [u0, u1], work) = (next.segment, next.part, &mut *self.work);
        let breaks = curve.breaks();
        let (a, b) = (breaks[segment], breaks[segment + 1]);
        work.charge(4.0 * self.best.dim as f64 * curve.cost())?;
        let at = |f: f64| (a + f * (b - a)).clamp(a, b);
        let mid = 0.5 * (u0 + u1);
        for f in [u0, mid, u1] {
            self.best.offer(curve, segment, at(f));
        }
        if u1 - u0 <= TIME_LEAF {
            work.charge(GOLDEN_STEPS as f64 * curve.cost())?;
            golden(curve, segment, [at(u0), at(u1)], &mut self.best);
            return Ok(());
        }
        for part in [[u0, mid], [mid, u1]] {
            let half = in_time(curve, clock, segment, [at(part[0]), at(part[1])]);
            self.push(&half, segment, part);
        }
        Ok(())
    }

    /// A part of a segment in its shared variable: settled where the
    /// gradient of the squared distance has at most one sign change (its
    /// root refined and offered), else halved.
    fn clip(&mut self, curve: &dyn Curve, clock: &Clock, next: Pending) -> Result<(), Stop> {
        let (segment, [u0, u1], work) = (next.segment, next.part, &mut *self.work);
        let at = |u: f64| clock.t(0, u0 + u * (u1 - u0));
        let piece = Piece::on(curve, segment, [u0, u1]);
        let (g, tolerance) = gradient(&piece, &self.best.p);
        let settled = roots::classify(&g, tolerance);
        if settled.is_some() || u1 - u0 <= roots::MIN_WIDTH {
            self.best.offer(curve, segment, at(0.0));
            self.best.offer(curve, segment, at(1.0));
            match settled {
                Some(Leaf::Root { before: -1, .. }) => {
                    let r = roots::refine(&g, 0.0, 1.0, -1, work)?;
                    self.best.offer(curve, segment, at(r));
                }
                None => self.best.offer(curve, segment, at(0.5)),
                _ => {}
            }
            return Ok(());
        }
        let mid = 0.5 * (u0 + u1);
        let (left, right) = piece.split(0.5);
        for (half, part) in [(left, [u0, mid]), (right, [mid, u1])] {
            self.push(&half, segment, part);
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::curve::bezier::BezierSpline;
    use std::time::{Duration, Instant};

    fn work() -> Work {
        Work::new(1e12, Instant::now() + Duration::from_secs(60))
    }

    #[test]
    fn the_global_minimum_of_an_s_curve() {
        // A wave with two dips towards the point below it: the nearer one wins.
        let p = |x: f64, y: f64| [x, y, 0.0, 0.0];
        let c = BezierSpline::single(
            vec![
                p(0.0, 1.0),
                p(1.0, -1.5),
                p(2.0, 3.0),
                p(3.0, -1.2),
                p(4.0, 1.0),
            ],
            2,
            [0.0, 1.0],
        );
        let target = p(2.2, -2.0);
        let got = nearest(&c, &target, &mut work()).unwrap();
        let mut brute = (f64::INFINITY, 0.0);
        for k in 0..=200_000 {
            let t = k as f64 / 200_000.0;
            let v = c.evaluate(0, t, Order::Value).value;
            let d = distance(&v, &target, 2);
            if d < brute.0 {
                brute = (d, t);
            }
        }
        assert!(got.distance <= brute.0 + 1e-12, "{got:?} vs {brute:?}");
        assert!((got.t - brute.1).abs() < 1e-4, "{got:?} vs {brute:?}");
        // A point on the curve is at distance 0 (to rounding).
        let on = c.evaluate(0, 0.3, Order::Value).value;
        let got = nearest(&c, &on, &mut work()).unwrap();
        assert!(
            got.distance < 1e-15 && (got.t - 0.3).abs() < 1e-12,
            "{got:?}"
        );
    }

    /// One cubic Bezier in (time, value) per dimension over [0, 1], with
    /// different control times in each dimension (no common variable but t).
    pub(crate) struct Skewed {
        pub x: [[f64; 4]; 2],
        pub y: [[f64; 4]; 2],
    }

    impl Curve for Skewed {
        fn dimension(&self) -> usize {
            2
        }
        fn breaks(&self) -> &[f64] {
            &[0.0, 1.0]
        }
        fn degree(&self) -> usize {
            3
        }
        fn form(&self, _: usize) -> crate::curve::SegmentForm {
            crate::curve::SegmentForm::TimeValueBezier(self.x.to_vec())
        }
        fn evaluate(&self, _: usize, t: f64, _: Order) -> crate::curve::Jet {
            let clock = Clock::of(self, 0);
            let mut jet = crate::curve::Jet::default();
            for d in 0..2 {
                jet.value[d] = bernstein::eval(&self.y[d], clock.u(d, t)).0;
            }
            jet
        }
        fn local_polynomial(&self, _: usize) -> Vec<Vec<f64>> {
            unreachable!()
        }
        fn bernstein(&self, _: usize) -> Vec<Vec<f64>> {
            self.y.iter().map(|r| r.to_vec()).collect()
        }
    }

    pub(crate) fn skewed() -> Skewed {
        Skewed {
            x: [[0.0, 0.05, 0.2, 1.0], [0.0, 0.7, 0.95, 1.0]],
            y: [[0.0, 3.0, -2.0, 1.0], [1.0, -2.0, 2.5, 0.0]],
        }
    }

    #[test]
    fn dimensions_on_different_clocks() {
        let c = skewed();
        assert!(!Clock::of(&c, 0).shared());
        let grid = |target: &Point| {
            let mut brute = (f64::INFINITY, 0.0);
            for k in 0..=400_000 {
                let t = k as f64 / 400_000.0;
                let d = distance(&c.evaluate(0, t, Order::Value).value, target, 2);
                if d < brute.0 {
                    brute = (d, t);
                }
            }
            brute
        };
        for target in [
            [0.4, 0.3, 0.0, 0.0],
            [2.0, -1.0, 0.0, 0.0],
            [-0.5, 1.5, 0.0, 0.0],
        ] {
            let got = nearest(&c, &target, &mut work()).unwrap();
            let brute = grid(&target);
            assert!(got.distance <= brute.0 + 1e-12, "{got:?} vs {brute:?}");
            assert!(got.distance >= brute.0 - 1e-6, "{got:?} vs {brute:?}");
        }
        let on = c.evaluate(0, 0.37, Order::Value).value;
        let got = nearest(&c, &on, &mut work()).unwrap();
        assert!(got.distance < 1e-12, "{got:?}");
        // Bounds and extrema, found in each dimension's own variable, against
        // a grid in t.
        let slopes = crate::curve::extrema::Slopes::new(&c, &mut work()).unwrap();
        let b = slopes.bounds(&c, [0.0, 1.0]);
        let extrema = slopes.extrema(&c);
        let n = 200_000;
        let values: Vec<Point> = (0..=n)
            .map(|k| c.evaluate(0, k as f64 / n as f64, Order::Value).value)
            .collect();
        for d in 0..2 {
            let lo = values.iter().map(|v| v[d]).fold(f64::INFINITY, f64::min);
            let hi = values
                .iter()
                .map(|v| v[d])
                .fold(f64::NEG_INFINITY, f64::max);
            assert!(b.min[d] <= lo && lo - b.min[d] < 1e-9, "{d}: {b:?} vs {lo}");
            assert!(b.max[d] >= hi && b.max[d] - hi < 1e-9, "{d}: {b:?} vs {hi}");
            let turns: Vec<f64> = (1..n)
                .filter(|&k| {
                    let (a, m, z) = (values[k - 1][d], values[k][d], values[k + 1][d]);
                    (m - a) * (z - m) < 0.0
                })
                .map(|k| k as f64 / n as f64)
                .collect();
            assert_eq!(turns.len(), extrema[d].len(), "{d}: {:?}", extrema[d]);
            for (t, e) in turns.iter().zip(&extrema[d]) {
                assert!((t - e.t).abs() < 1e-4, "{d}: {t} vs {e:?}");
            }
        }
    }
}
