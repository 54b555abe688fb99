//! Arc length `s(t) = integral |C'(t)| dt` (course notes, "parametrización
//! por longitud de arco") and its inverse, for any curve.
//!
//! Each segment is integrated by adaptive 8-point Gauss–Legendre: an
//! interval is accepted when its value agrees with the sum over its halves to
//! 1e-13 of the segment's length, and its halves become leaves of the table.
//! The inverse `t(s)` finds the leaf, then solves `s(t) = s` by Newton
//! (the derivative is the speed) inside the leaf's bracket, bisecting
//! whenever Newton would leave it or the speed vanishes (flat spots, cusps).

use std::time::Instant;

use super::{Curve, Order};

/// Gauss–Legendre nodes on [-1, 1] (8 points, exact to degree 15).
const NODES: [f64; 8] = [
    -0.960_289_856_497_536_3,
    -0.796_666_477_413_626_7,
    -0.525_532_409_916_329,
    -0.183_434_642_495_649_8,
    0.183_434_642_495_649_8,
    0.525_532_409_916_329,
    0.796_666_477_413_626_7,
    0.960_289_856_497_536_3,
];
const WEIGHTS: [f64; 8] = [
    0.101_228_536_290_376_26,
    0.222_381_034_453_374_47,
    0.313_706_645_877_887_3,
    0.362_683_783_378_362,
    0.362_683_783_378_362,
    0.313_706_645_877_887_3,
    0.222_381_034_453_374_47,
    0.101_228_536_290_376_26,
];

/// Relative tolerance of the adaptive quadrature, per segment.
const TOLERANCE: f64 = 1e-13;
/// Deepest bisection of one segment (2^24 leaves at most is never reached
/// by a polynomial piece; the bound keeps a pathological input finite).
const MAX_DEPTH: u32 = 24;

/// One accepted interval of a segment and the distance before it.
#[derive(Debug, Clone, Copy)]
struct Leaf {
    t0: f64,
    t1: f64,
    segment: usize,
    s0: f64,
    length: f64,
}

/// The arc-length table of a curve over its domain.
#[derive(Debug, Clone)]
pub struct ArcLengthTable {
    leaves: Vec<Leaf>,
    length: f64,
    domain: [f64; 2],
}

/// Why an integration stopped.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ArcLengthError {
    /// The deadline passed.
    TimedOut,
    /// The length cannot be computed in f64 (speeds beyond about 1e154).
    NotFinite,
}

/// |C'(t)|. (Plainly: this is the hot loop of arc length, and a guarded
/// version measured twice as slow. A speed whose square overflows makes the
/// integral infinite, which the callers refuse as `NotFinite`.)
fn speed(curve: &dyn Curve, segment: usize, t: f64) -> f64 {
    let d = curve.evaluate(segment, t, Order::First).d1;
    d[..curve.dimension()]
        .iter()
        .map(|x| x * x)
        .sum::<f64>()
        .sqrt()
}

/// 8-point Gauss–Legendre of the speed over [a, b] on one segment's piece.
fn gauss(curve: &dyn Curve, segment: usize, a: f64, b: f64) -> f64 {
    let (mid, half) = (0.5 * (a + b), 0.5 * (b - a));
    half * NODES
        .iter()
        .zip(&WEIGHTS)
        .map(|(x, w)| w * speed(curve, segment, mid + half * x))
        .sum::<f64>()
}

/// What one integration may spend: a deadline, and a number of leaves
/// (which bounds both memory and time whatever the integrand).
struct Budget {
    deadline: Instant,
    leaves: usize,
    steps: u32,
}

/// The most leaves of one table beyond two per segment (40 bytes each).
const MAX_LEAVES: usize = 1 << 20;
/// The most leaves of one extended piece.
const MAX_PIECE_LEAVES: usize = 1 << 12;

impl Budget {
    fn new(deadline: Instant, leaves: usize) -> Self {
        Self {
            deadline,
            leaves,
            steps: 0,
        }
    }

    /// Whether an interval may be split again (not once the leaves are
    /// spent); the clock is looked at every 64 splits.
    fn may_split(&mut self) -> Result<bool, ArcLengthError> {
        self.steps = self.steps.wrapping_add(1);
        if self.steps.is_multiple_of(64) && Instant::now() > self.deadline {
            return Err(ArcLengthError::TimedOut);
        }
        Ok(self.leaves > 2)
    }
}

/// Adaptive integration of [a, b] on one piece; accepted halves go to `out`.
#[allow(clippy::too_many_arguments)]
fn adaptive(
    curve: &dyn Curve,
    segment: usize,
    (a, b): (f64, f64),
    whole: f64,
    tolerance: f64,
    depth: u32,
    budget: &mut Budget,
    out: &mut Vec<(f64, f64, f64)>,
) -> Result<(), ArcLengthError> {
    let m = 0.5 * (a + b);
    let (left, right) = (gauss(curve, segment, a, m), gauss(curve, segment, m, b));
    if !(left + right).is_finite() {
        return Err(ArcLengthError::NotFinite);
    }
    let converged = (left + right - whole).abs() <= tolerance;
    if converged || depth >= MAX_DEPTH || m <= a || m >= b || !budget.may_split()? {
        out.push((a, m, left));
        out.push((m, b, right));
        budget.leaves = budget.leaves.saturating_sub(2);
        Ok(())
    } else {
        adaptive(
            curve,
            segment,
            (a, m),
            left,
            tolerance,
            depth + 1,
            budget,
            out,
        )?;
        adaptive(
            curve,
            segment,
            (m, b),
            right,
            tolerance,
            depth + 1,
            budget,
            out,
        )
    }
}

/// The length of `[a, b]` on one piece (which may lie outside the segment:
/// the extended piece), adaptively within a small budget of leaves;
/// negative when `b < a`.
pub fn piece_length(
    curve: &dyn Curve,
    segment: usize,
    a: f64,
    b: f64,
    deadline: Instant,
) -> Result<f64, ArcLengthError> {
    let (lo, hi) = if a <= b { (a, b) } else { (b, a) };
    let whole = gauss(curve, segment, lo, hi);
    if !whole.is_finite() {
        return Err(ArcLengthError::NotFinite);
    }
    let mut parts = Vec::new();
    let mut budget = Budget::new(deadline, MAX_PIECE_LEAVES);
    adaptive(
        curve,
        segment,
        (lo, hi),
        whole,
        TOLERANCE * whole,
        0,
        &mut budget,
        &mut parts,
    )?;
    let s: f64 = parts.iter().map(|p| p.2).sum();
    Ok(if a <= b { s } else { -s })
}

/// Index of the last leaf whose key is `<= x` (or 0), stepping forward from
/// `cursor` for increasing input and searching otherwise.
fn locate(leaves: &[Leaf], key: impl Fn(&Leaf) -> f64, x: f64, cursor: &mut usize) -> usize {
    let last = leaves.len() - 1;
    let mut i = (*cursor).min(last);
    if key(&leaves[i]) <= x {
        let mut steps = 0;
        while i < last && key(&leaves[i + 1]) <= x {
            i += 1;
            steps += 1;
            if steps == 8 {
                i += leaves[i + 1..].partition_point(|l| key(l) <= x);
                break;
            }
        }
    } else {
        i = leaves[..i]
            .partition_point(|l| key(l) <= x)
            .saturating_sub(1);
    }
    *cursor = i;
    i
}

impl ArcLengthTable {
    /// Integrates every segment of `curve`.
    pub fn new(curve: &dyn Curve, deadline: Instant) -> Result<Self, ArcLengthError> {
        let breaks = curve.breaks();
        let mut leaves = Vec::with_capacity(8 * curve.segment_count());
        let mut s = 0.0;
        let mut parts = Vec::new();
        // A leaf costs two 8-point quadratures: costly curves get fewer.
        let affordable = super::WORK_BUDGET / (16.0 * curve.cost().max(1.0));
        let mut budget = Budget::new(deadline, MAX_LEAVES.min(affordable as usize));
        for segment in 0..curve.segment_count() {
            if segment % 256 == 255 && Instant::now() > deadline {
                return Err(ArcLengthError::TimedOut);
            }
            let (a, b) = (breaks[segment], breaks[segment + 1]);
            if b <= a {
                continue;
            }
            let whole = gauss(curve, segment, a, b);
            if !whole.is_finite() {
                return Err(ArcLengthError::NotFinite);
            }
            parts.clear();
            adaptive(
                curve,
                segment,
                (a, b),
                whole,
                TOLERANCE * whole,
                0,
                &mut budget,
                &mut parts,
            )?;
            for &(t0, t1, length) in &parts {
                leaves.push(Leaf {
                    t0,
                    t1,
                    segment,
                    s0: s,
                    length,
                });
                s += length;
            }
        }
        Ok(Self {
            leaves,
            length: s,
            domain: curve.domain(),
        })
    }

    /// The length of the whole curve.
    pub fn length(&self) -> f64 {
        self.length
    }

    /// The distance from the start to parameter `t` in the domain.
    pub fn distance_at(&self, curve: &dyn Curve, t: f64, cursor: &mut usize) -> f64 {
        if self.leaves.is_empty() || t <= self.domain[0] {
            return 0.0;
        }
        if t >= self.domain[1] {
            return self.length;
        }
        let i = locate(&self.leaves, |l| l.t0, t, cursor);
        let leaf = &self.leaves[i];
        leaf.s0 + gauss(curve, leaf.segment, leaf.t0, t)
    }

    /// The parameter at distance `s` from the start (`s` clamped to [0, L]).
    pub fn parameter_at(&self, curve: &dyn Curve, s: f64, cursor: &mut usize) -> f64 {
        let [a, b] = self.domain;
        if self.leaves.is_empty() || s <= 0.0 {
            return a;
        }
        if s >= self.length {
            return b;
        }
        let i = locate(&self.leaves, |l| l.s0, s, cursor);
        let leaf = self.leaves[i];
        let target = s - leaf.s0;
        if leaf.length <= 0.0 {
            return leaf.t0;
        }
        let (mut lo, mut hi) = (leaf.t0, leaf.t1);
        let mut t = leaf.t0 + (target / leaf.length).clamp(0.0, 1.0) * (leaf.t1 - leaf.t0);
        let tolerance = 1e-14 * self.length.max(f64::MIN_POSITIVE);
        for _ in 0..100 {
            let f = gauss(curve, leaf.segment, leaf.t0, t) - target;
            if f.abs() <= tolerance {
                break;
            }
            if f > 0.0 {
                hi = t;
            } else {
                lo = t;
            }
            let v = speed(curve, leaf.segment, t);
            let newton = t - f / v;
            t = if v > 0.0 && newton > lo && newton < hi {
                newton
            } else {
                0.5 * (lo + hi)
            };
            if hi - lo <= 4.0 * f64::EPSILON * hi.abs().max(lo.abs()) {
                break;
            }
        }
        t
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::curve::bezier::BezierSpline;

    #[test]
    fn parabola_length_and_inverse() {
        // x = u, y = u^2 on [0, 1]: L = (2 sqrt 5 + asinh 2) / 4.
        let c = BezierSpline::single(
            vec![
                [0.0, 0.0, 0.0, 0.0],
                [0.5, 0.0, 0.0, 0.0],
                [1.0, 1.0, 0.0, 0.0],
            ],
            2,
            [0.0, 1.0],
        );
        let far = Instant::now() + std::time::Duration::from_secs(60);
        let table = ArcLengthTable::new(&c, far).unwrap();
        let exact = (2.0 * 5f64.sqrt() + 2f64.asinh()) / 4.0;
        assert!((table.length() - exact).abs() <= 1e-13 * exact);
        let s_of = |x: f64| (x * (1.0 + 4.0 * x * x).sqrt() + (2.0 * x).asinh() / 2.0) / 2.0;
        let mut cursor = 0;
        for k in 0..=10 {
            let x = k as f64 / 10.0;
            let t = table.parameter_at(&c, s_of(x), &mut cursor);
            assert!((t - x).abs() < 1e-12, "{t} vs {x}");
            let mut c2 = 0;
            assert!((table.distance_at(&c, x, &mut c2) - s_of(x)).abs() < 1e-13);
        }
    }
}
