//! The tight bounding box and the local extrema of a curve, per coordinate,
//! from the roots of each piece's derivative (not from samples).
//!
//! Each segment's derivative in its local variable (`n (b_{k+1} - b_k)` on
//! the Bezier control values; for a rational piece the numerator
//! `A' w - A w'` of `(A / w)'`, whose sign is the derivative's) is split
//! into stretches of one sign and isolated simple roots by Bernstein
//! subdivision ([`super::roots`]). Walking the stretches of every segment in
//! t order, a coordinate has a local maximum where its derivative turns
//! from positive to negative and a minimum where it turns the other way:
//! at a simple root, at a join between segments (linear keys, a C0 corner)
//! or across a stretch flat to working precision (a double root of the
//! derivative, or a piece that is constant: then at the plateau's start).
//! The box over `[t0, t1]` is the extreme of the values at the range's
//! ends, at the ends of every piece inside it, and at every root inside it.
//!
//! A cubic Bezier in (time, value) (animation_curve) is a polynomial in its
//! own variable `u`, whose time rises with `u`: its roots are found in `u`
//! and put in t through the control times ([`Clock`]).

use serde::Serialize;

use super::bernstein::{Clock, Piece};
use super::roots::{self, Leaf, Stop, Work};
use super::search::interval;
use super::{Curve, Order, Point};

/// What the derivative of one coordinate does on a stretch of the domain.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Stretch {
    /// One sign (1 or -1) on `[t0, t1]`.
    Sign { t0: f64, t1: f64, sign: i8 },
    /// A simple root at `t` inside `[t0, t1]`, sign `before` on its left.
    Root {
        t0: f64,
        t1: f64,
        t: f64,
        before: i8,
        segment: usize,
    },
    /// Flat to working precision; `whole` when the entire piece is.
    Unknown {
        t0: f64,
        t1: f64,
        whole: bool,
        segment: usize,
    },
}

impl Stretch {
    fn start(&self) -> f64 {
        match *self {
            Stretch::Sign { t0, .. } | Stretch::Root { t0, .. } | Stretch::Unknown { t0, .. } => t0,
        }
    }

    fn end(&self) -> f64 {
        match *self {
            Stretch::Sign { t1, .. } | Stretch::Root { t1, .. } | Stretch::Unknown { t1, .. } => t1,
        }
    }
}

/// A local minimum or maximum.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Kind {
    Min,
    Max,
}

/// One local extremum of one coordinate.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Extremum {
    pub t: f64,
    pub value: f64,
    pub kind: Kind,
}

/// The derivative's sign along the whole curve, per coordinate: computed
/// once, it answers every bounds and extrema question about the curve.
#[derive(Debug, Clone)]
pub struct Slopes {
    per_dim: Vec<Vec<Stretch>>,
}

/// The smallest box holding a stretch of the curve, and where each side is
/// reached.
#[derive(Debug, Clone, PartialEq)]
pub struct Bounds {
    pub min: Vec<f64>,
    pub max: Vec<f64>,
    pub t_min: Vec<f64>,
    pub t_max: Vec<f64>,
}

/// The segment whose piece the curve takes at `t` (as sampling does: a key's
/// time belongs to the segment that starts there; the ends to the end ones).
pub fn segment_at(breaks: &[f64], t: f64) -> usize {
    interval(&breaks[..breaks.len() - 1], t)
}

/// The value of the curve at `t` (in the domain).
pub fn value_at(curve: &dyn Curve, t: f64) -> Point {
    curve
        .evaluate(segment_at(curve.breaks(), t), t, Order::Value)
        .value
}

impl Slopes {
    /// Isolates the roots of every piece's derivative, every coordinate.
    pub fn new(curve: &dyn Curve, work: &mut Work) -> Result<Self, Stop> {
        let dim = curve.dimension();
        let breaks = curve.breaks();
        let mut per_dim = vec![Vec::new(); dim];
        let per_piece = (curve.degree() + 1) as f64;
        for segment in 0..curve.segment_count() {
            let (a, b) = (breaks[segment], breaks[segment + 1]);
            work.charge(per_piece * per_piece * dim as f64)?;
            if b <= a || curve.degree() == 0 {
                continue;
            }
            let cuts = curve.conditioning_cuts(segment);
            if cuts.is_empty() {
                let piece = Piece::of(curve, segment);
                let clock = Clock::of(curve, segment);
                isolate(&piece, &clock, segment, [a, b], work, &mut per_dim)?;
                continue;
            }
            let ends: Vec<f64> = std::iter::once(0.0).chain(cuts).chain([1.0]).collect();
            for part in ends.windows(2) {
                work.charge(per_piece * per_piece * per_piece * dim as f64)?;
                let piece = Piece::on(curve, segment, [part[0], part[1]]);
                let clock = Clock::of_part(curve, segment, [part[0], part[1]]);
                let span = [clock.t(0, 0.0), clock.t(0, 1.0)];
                isolate(&piece, &clock, segment, span, work, &mut per_dim)?;
            }
        }
        Ok(Self { per_dim })
    }

    /// The local extrema of every coordinate, each list in t order. The
    /// ends of the domain are not listed (the box includes them).
    pub fn extrema(&self, curve: &dyn Curve) -> Vec<Vec<Extremum>> {
        self.per_dim
            .iter()
            .enumerate()
            .map(|(d, stretches)| walk(curve, d, stretches))
            .collect()
    }

    /// The box of the curve over `[t0, t1]` (inside the domain, `t0 <= t1`).
    pub fn bounds(&self, curve: &dyn Curve, [t0, t1]: [f64; 2]) -> Bounds {
        let dim = curve.dimension();
        let mut out = Bounds {
            min: vec![f64::INFINITY; dim],
            max: vec![f64::NEG_INFINITY; dim],
            t_min: vec![t0; dim],
            t_max: vec![t0; dim],
        };
        // Ties go to the smaller t.
        let mut offer = |d: usize, t: f64, v: f64| {
            if v < out.min[d] || (v == out.min[d] && t < out.t_min[d]) {
                (out.min[d], out.t_min[d]) = (v, t);
            }
            if v > out.max[d] || (v == out.max[d] && t < out.t_max[d]) {
                (out.max[d], out.t_max[d]) = (v, t);
            }
        };
        for t in [t0, t1] {
            let v = value_at(curve, t);
            (0..dim).for_each(|d| offer(d, t, v[d]));
        }
        // Every piece inside the range, at its ends and its middle (a step
        // curve holds its value there, between keys).
        let breaks = curve.breaks();
        let first = segment_at(breaks, t0);
        for segment in first..curve.segment_count() {
            let (a, b) = (breaks[segment].max(t0), breaks[segment + 1].min(t1));
            if a > b || (a == b && t0 < t1) {
                break;
            }
            for t in [a, 0.5 * (a + b), b] {
                let v = curve.evaluate(segment, t, Order::Value).value;
                (0..dim).for_each(|d| offer(d, t, v[d]));
            }
        }
        for (d, stretches) in self.per_dim.iter().enumerate() {
            let from = stretches.partition_point(|s| s.end() < t0);
            for s in &stretches[from..] {
                if s.start() > t1 {
                    break;
                }
                let (t, segment) = match *s {
                    Stretch::Root { t, segment, .. } => (t, segment),
                    Stretch::Unknown {
                        t0: a,
                        t1: b,
                        segment,
                        whole: false,
                    } => (0.5 * (a.max(t0) + b.min(t1)), segment),
                    _ => continue,
                };
                if (t0..=t1).contains(&t) {
                    offer(d, t, curve.evaluate(segment, t, Order::Value).value[d]);
                }
            }
        }
        out
    }
}

/// The stretches of every coordinate's derivative on one piece (a segment
/// or a part of one) spanning `[a, b]` in t, appended to `per_dim`.
fn isolate(
    piece: &Piece,
    clock: &Clock,
    segment: usize,
    [a, b]: [f64; 2],
    work: &mut Work,
    per_dim: &mut [Vec<Stretch>],
) -> Result<(), Stop> {
    for (d, stretches) in per_dim.iter_mut().enumerate() {
        let at = |u: f64| clock.t(d, u);
        let (q, tolerance) = piece.slope(d);
        if !tolerance.is_finite() || q.iter().any(|x| !x.is_finite()) {
            return Err(Stop::NotFinite);
        }
        for leaf in roots::isolate(&q, tolerance, work)? {
            stretches.push(match leaf {
                Leaf::Flat => Stretch::Unknown {
                    t0: a,
                    t1: b,
                    whole: true,
                    segment,
                },
                Leaf::Sign { lo, hi, sign } => Stretch::Sign {
                    t0: at(lo),
                    t1: at(hi),
                    sign,
                },
                Leaf::Root { lo, hi, before } => Stretch::Root {
                    t0: at(lo),
                    t1: at(hi),
                    t: at(roots::refine(&q, lo, hi, before, work)?),
                    before,
                    segment,
                },
                Leaf::Unresolved { lo, hi } => Stretch::Unknown {
                    t0: at(lo),
                    t1: at(hi),
                    whole: false,
                    segment,
                },
            });
        }
    }
    Ok(())
}

/// The sign changes of one coordinate's derivative along the stretches.
fn walk(curve: &dyn Curve, d: usize, stretches: &[Stretch]) -> Vec<Extremum> {
    let value = |t: f64, segment: Option<usize>| {
        let segment = segment.unwrap_or_else(|| segment_at(curve.breaks(), t));
        curve.evaluate(segment, t, Order::Value).value[d]
    };
    let kind = |before: i8| if before > 0 { Kind::Max } else { Kind::Min };
    // The last sign seen and where it ended; what lies between there and
    // the next stretch of known sign (a plateau's start, flat stretches).
    let (mut sign, mut last_end) = (0i8, 0.0);
    let (mut plateau, mut unknown) = (None, false);
    let mut out = Vec::new();
    for s in stretches {
        let (start, before, end, root) = match *s {
            Stretch::Sign { t0, t1, sign } => (t0, sign, t1, None),
            Stretch::Root {
                t0,
                t1,
                t,
                before,
                segment,
            } => (t0, before, t1, Some((t, segment))),
            Stretch::Unknown { t0, whole, .. } => {
                if whole && plateau.is_none() && sign != 0 {
                    plateau = Some(t0);
                }
                unknown = true;
                continue;
            }
        };
        if sign != 0 && before != sign {
            let t = match plateau {
                Some(p) => p,
                None if unknown => 0.5 * (last_end + start),
                None => start,
            };
            out.push(Extremum {
                t,
                value: value(t, None),
                kind: kind(sign),
            });
        }
        sign = before;
        if let Some((t, segment)) = root {
            out.push(Extremum {
                t,
                value: value(t, Some(segment)),
                kind: kind(before),
            });
            sign = -before;
        }
        (last_end, plateau, unknown) = (end, None, false);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::curve::bezier::BezierSpline;
    use crate::curve::linear::linear;
    use std::time::{Duration, Instant};

    fn work() -> Work {
        Work::new(1e12, Instant::now() + Duration::from_secs(60))
    }

    #[test]
    fn a_cubic_bezier_s_curve() {
        // y = 3u(1-u)^2 * 2 - 3u^2(1-u) * 2: y' = 6 (1 - 4u + 3u^2) - ... roots at 1/2 +- 1/sqrt(12).
        let p = |x: f64, y: f64| [x, y, 0.0, 0.0];
        let c = BezierSpline::single(
            vec![p(0.0, 0.0), p(1.0, 2.0), p(2.0, -2.0), p(3.0, 0.0)],
            2,
            [0.0, 1.0],
        );
        let slopes = Slopes::new(&c, &mut work()).unwrap();
        let e = slopes.extrema(&c);
        assert!(e[0].is_empty());
        assert_eq!(e[1].len(), 2);
        let r = 1.0 / 12f64.sqrt();
        assert!((e[1][0].t - (0.5 - r)).abs() < 1e-15);
        assert_eq!(e[1][0].kind, Kind::Max);
        assert!((e[1][1].t - (0.5 + r)).abs() < 1e-15);
        assert_eq!(e[1][1].kind, Kind::Min);
        let b = slopes.bounds(&c, [0.0, 1.0]);
        assert_eq!((b.min[0], b.max[0]), (0.0, 3.0));
        assert!((b.max[1] - e[1][0].value).abs() < 1e-15 && b.max[1] > 0.5);
        assert_eq!(b.t_max[1], e[1][0].t);
    }

    #[test]
    fn joins_and_plateaus_of_linear_keys() {
        let v = |x: f64| [x, 0.0, 0.0, 0.0];
        let c = linear(
            &[0.0, 1.0, 2.0, 3.0, 4.0],
            &[v(0.0), v(1.0), v(1.0), v(-1.0), v(0.5)],
            1,
        );
        let slopes = Slopes::new(&c, &mut work()).unwrap();
        let e = slopes.extrema(&c);
        assert_eq!(
            e[0],
            vec![
                Extremum {
                    t: 1.0,
                    value: 1.0,
                    kind: Kind::Max
                },
                Extremum {
                    t: 3.0,
                    value: -1.0,
                    kind: Kind::Min
                },
            ]
        );
        let b = slopes.bounds(&c, [2.5, 4.0]);
        assert_eq!((b.min[0], b.max[0]), (-1.0, 0.5));
        assert_eq!((b.t_min[0], b.t_max[0]), (3.0, 4.0));
    }
}
