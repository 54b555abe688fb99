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

use std::cmp::Ordering;
use std::collections::BinaryHeap;

use super::bernstein::{self, Piece};
use super::roots::{self, Leaf, Stop, Work};
use super::{Curve, Order, Point};

/// The nearest point found.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Nearest {
    pub t: f64,
    pub value: Point,
    pub distance: f64,
}

/// The Euclidean norm of the first `dim` coordinates of `a - b`, scaled so
/// that large finite coordinates do not overflow.
fn distance(a: &Point, b: &Point, dim: usize) -> f64 {
    let m = (0..dim).fold(0.0f64, |m, d| m.max((a[d] - b[d]).abs()));
    if m == 0.0 || !m.is_finite() {
        return m;
    }
    m * (0..dim)
        .map(|d| ((a[d] - b[d]) / m).powi(2))
        .sum::<f64>()
        .sqrt()
}

/// The distance from `p` to the bounding box of a piece's control points.
fn box_distance(piece: &Piece, p: &Point) -> f64 {
    let mut gap = [0.0; super::MAX_DIM];
    for (d, [lo, hi]) in piece.bounding_box().into_iter().enumerate() {
        gap[d] = (lo - p[d]).max(p[d] - hi).max(0.0);
    }
    distance(&gap, &[0.0; super::MAX_DIM], piece.control.len())
}

/// The control values of `g` on a piece, and the rounding they carry: each
/// factor's differences are off by about an ulp of the coordinates' size
/// times the degree, its offsets from p by an ulp of both sizes.
fn gradient(piece: &Piece, p: &Point) -> (Vec<f64>, f64) {
    let dim = piece.control.len();
    let n = piece.points() as f64;
    let eps = f64::EPSILON;
    let size = piece
        .control
        .iter()
        .map(|r| bernstein::magnitude(r))
        .fold(0.0, f64::max);
    let far = (0..dim).fold(0.0f64, |m, d| m.max(p[d].abs()));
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
                noise += bernstein::magnitude(&e) * 2.0 * n * eps * size
                    + bernstein::magnitude(&de) * eps * (size + far);
                add(bernstein::product(&e, &de));
            }
        }
        Some(w) => {
            let dw = bernstein::derivative(w);
            let sw = bernstein::magnitude(w);
            for (d, row) in piece.control.iter().enumerate() {
                let a: Vec<f64> = row.iter().zip(w).map(|(x, w)| x * w).collect();
                let e: Vec<f64> = a.iter().zip(w).map(|(a, w)| a - p[d] * w).collect();
                let q = bernstein::product(&bernstein::derivative(&a), w);
                let r = bernstein::product(&a, &dw);
                let num: Vec<f64> = q.iter().zip(&r).map(|(q, r)| q - r).collect();
                let sa = bernstein::magnitude(&a);
                noise += bernstein::magnitude(&e) * 4.0 * n * eps * sa * sw
                    + bernstein::magnitude(&num) * eps * (sa + far * sw);
                add(bernstein::product(&e, &num));
            }
        }
    }
    (g, 8.0 * noise)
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
        let value = curve.evaluate(segment, t, Order::Value).value;
        let distance = distance(&value, &self.p, self.dim);
        let better = match self.found {
            None => true,
            Some(b) => distance < b.distance || (distance == b.distance && t < b.t),
        };
        if better {
            self.found = Some(Nearest { t, value, distance });
        }
    }
}

/// The point of `curve` nearest to `p` over its whole domain.
pub fn nearest(curve: &dyn Curve, p: &Point, work: &mut Work) -> Result<Nearest, Stop> {
    let dim = curve.dimension();
    let breaks = curve.breaks();
    let segments = curve.segment_count();
    let mut best = Best {
        dim,
        p: *p,
        found: None,
    };
    // The curve at every break: the upper bound to start with, and all the
    // values a step curve takes.
    for (j, &t) in breaks.iter().enumerate() {
        work.charge(curve.cost())?;
        best.offer(curve, j.min(segments - 1), t);
    }
    let n = (curve.degree() + 1) as f64;
    let rows = (dim + usize::from(curve.bernstein_weights(0).is_some())) as f64;
    let mut queue = BinaryHeap::new();
    if curve.degree() > 0 {
        for segment in (0..segments).filter(|&s| breaks[s + 1] > breaks[s]) {
            work.charge(rows * n * n)?;
            let bound = box_distance(&Piece::of(curve, segment), p);
            if bound < best.distance() {
                queue.push(Pending {
                    bound,
                    segment,
                    part: [0.0, 1.0],
                });
            }
        }
    }
    // Clipping, g (a product per dimension, twice for a rational piece),
    // halving, and two evaluations of the curve.
    let per_piece = 8.0 * rows * n * n + 2.0 * curve.cost();
    while let Some(next) = queue.pop() {
        if next.bound >= best.distance() {
            break;
        }
        work.charge(per_piece)?;
        let Pending {
            segment,
            part: [u0, u1],
            ..
        } = next;
        let (a, b) = (breaks[segment], breaks[segment + 1]);
        let at = |u: f64| (a + (u0 + u * (u1 - u0)) * (b - a)).clamp(a, b);
        let piece = Piece::on(curve, segment, [u0, u1]);
        let (g, tolerance) = gradient(&piece, p);
        let settled = roots::classify(&g, tolerance);
        if settled.is_some() || u1 - u0 <= roots::MIN_WIDTH {
            best.offer(curve, segment, at(0.0));
            best.offer(curve, segment, at(1.0));
            match settled {
                Some(Leaf::Root { before: -1, .. }) => {
                    let r = roots::refine(&g, 0.0, 1.0, -1, work)?;
                    best.offer(curve, segment, at(r));
                }
                None => best.offer(curve, segment, at(0.5)),
                _ => {}
            }
            continue;
        }
        let mid = 0.5 * (u0 + u1);
        let (left, right) = piece.split(0.5);
        for (half, part) in [(left, [u0, mid]), (right, [mid, u1])] {
            let bound = box_distance(&half, p);
            if bound < best.distance() {
                queue.push(Pending {
                    bound,
                    segment,
                    part,
                });
            }
        }
    }
    Ok(best.found.unwrap_or(Nearest {
        t: breaks[0],
        value: curve.evaluate(0, breaks[0], Order::Value).value,
        distance: f64::NAN,
    }))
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
}
