//! Arc length `s(t) = integral |C'(t)| dt` (course notes, "parametrización
//! por longitud de arco") and its inverse, for any curve.
//!
//! Each segment's speed is interpolated at 17 Chebyshev–Lobatto points (a
//! degree-16 Chebyshev series, Trefethen, "Approximation Theory and
//! Approximation Practice", ch. 3) and integrated term by term; a segment
//! whose last two coefficients are not below 3.2e-12 of its largest
//! (which puts its distances within about 1e-13 of its length:
//! [`SPEED_TOLERANCE`]), plus what rounding the nodes can put there (at
//! most 1e-10), is halved, and the pieces that converge are the table's
//! leaves. The nodes are offsets from the segment's start, which the
//! curve evaluates without forming t where it can ([`Curve::evaluate_run_at_offsets`]): far from t = 0 (times in
//! Unix seconds) t's grid is coarse, and nodes rounded to it put noise
//! into the series that no halving removes. Distances and their
//! inverse then cost no evaluation of the curve: `s(t)` is the leaf's
//! integral series at t (Clenshaw; its terms below 1e-16 of its largest
//! dropped), and `t(s)` solves `s(t) = s` by Newton on the series inside
//! the leaf, bisecting whenever Newton would leave it or the speed
//! vanishes (flat spots, cusps). An extended piece beyond the domain is
//! integrated by adaptive 8-point Gauss–Legendre ([`piece_length`]).
//!
//! Newton starts from the cubic Hermite interpolant of `t(s)` between the
//! Lobatto points in `t` (whose distances and speeds the leaf gives), and
//! stops when its residual, or Taylor's bound on it after a step, is within
//! 1e-15 of the leaf's length: one step, as a rule. A leaf that will hold
//! many of the parameters the caller asks for (at least
//! [`LEAF_INVERSE_MIN`], [`inverse_density`]), and whose speed series
//! promises an inverse that converges, makes its inverse `t(s)` as a
//! Chebyshev series through its values at the Lobatto points in `s` (those
//! values solved for as above, the 15 interior points in lockstep; the
//! derivative is the speed series), and keeps it if it converges: a sample
//! by distance is then one Clenshaw sum. Otherwise the leaf keeps its
//! speeds at the Lobatto points, and each parameter is solved for (the
//! derivative is the integral series' own, a series of U_k), up to 16 of a
//! leaf in lockstep.

use std::time::Instant;

use super::sampling::SampleSet;
use super::search::locate;
use super::solve::{Bracket, safeguarded_newton};
use super::{Curve, Order, RoughPoint, distance, largest_magnitude, norm};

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

/// Relative tolerance of a distance: of the adaptive quadrature, per
/// segment, and of a leaf's distances and their inverse, per leaf.
const TOLERANCE: f64 = 1e-13;
/// Relative tolerance of a leaf's speed series, for about [`TOLERANCE`] in
/// its distances: the distance from the leaf's start is the series' integral,
/// in which a term `c_k T_k` becomes `c_k (T_(k+1) / (k+1) - T_(k-1) /
/// (k-1)) / 2` over x in [-1, 1] (times `half`), so the neglected terms
/// weigh `1 / DEGREE` as much as in the speed, against a length of `2 half
/// c_0`.
const SPEED_TOLERANCE: f64 = 2.0 * DEGREE as f64 * TOLERANCE;
/// The most a leaf's convergence test allows for rounding its nodes to t's
/// grid ([`node_noise`]), relative to its largest coefficient: a leaf that
/// would need more is halved, as one that has not converged is.
const NOISE_CAP: f64 = 1e-10;
/// Deepest bisection of one segment (2^24 leaves at most is never reached
/// by a polynomial piece; the bound keeps a pathological input finite).
const MAX_DEPTH: u32 = 24;

/// Chebyshev degree of a leaf's speed (17 evaluations per leaf).
const DEGREE: usize = 16;
/// Halvings of a segment before a speed that will not converge (a kink, an
/// infinite end, a turn that nearly stops just beyond the leaf) is left to
/// Gauss–Legendre.
const SERIES_DEPTH: u32 = 10;
/// [`SERIES_DEPTH`] for a leaf whose nodes' rounding is above
/// `SPEED_TOLERANCE` ([`rounding`]): halving only makes that larger.
const NOISY_SERIES_DEPTH: u32 = 6;
/// Coefficients of one leaf while it is built: the speed's (DEGREE + 1),
/// its integral's (DEGREE + 2), then the inverse's (DEGREE + 1) or, when
/// there is none, the speeds at the Lobatto points.
const PER_LEAF: usize = 3 * DEGREE + 4;
/// The most a leaf keeps: its integral's coefficients, then the inverse's
/// terms that count or (without an inverse series) its speeds at the
/// Lobatto points.
const KEPT_PER_LEAF: usize = 2 * DEGREE + 3;

/// One accepted interval of a segment, the distance before it, and where
/// its Chebyshev series are.
#[derive(Debug, Clone, Copy)]
struct Leaf {
    t0: f64,
    t1: f64,
    s0: f64,
    length: f64,
    /// How many terms of the inverse series count (those beyond are below
    /// 1e-16 of its largest); 0 when it was not made or did not converge
    /// (`parameter_at` then solves by Newton on the integral series).
    inverse: u8,
    /// How many terms of the integral series count (the same rule).
    integral: u8,
    /// A leaf integrated by Gauss–Legendre (on this segment) instead of a
    /// series: where the speed is infinite at an end or has a kink.
    gauss: Option<usize>,
    /// The end of a Gauss–Legendre leaf where the speed is infinite.
    singular: Option<Singular>,
    /// Where its series start in the table's `series` (see
    /// [`ArcLengthTable::series`]; nothing for a Gauss–Legendre leaf).
    at: usize,
}

/// The arc-length table of a curve over its domain: per leaf, the distance
/// from the leaf's start as a Chebyshev series in `x = (2t - t0 - t1) /
/// (t1 - t0)` (the integral of the speed's), and its inverse series or its
/// speeds at the Lobatto points.
#[derive(Debug, Clone)]
pub struct ArcLengthTable {
    leaves: Vec<Leaf>,
    /// Each series leaf's coefficients, from its `at`: at most
    /// `KEPT_PER_LEAF` (the fewer, the fewer fresh pages a large table
    /// costs).
    series: Vec<f64>,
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

/// |C'(t)|, unguarded because this is arc length's hot loop: a speed whose
/// square overflows makes the integral infinite, which the callers refuse
/// as `NotFinite`.
fn speed(curve: &dyn Curve, segment: usize, t: f64) -> f64 {
    norm(&curve.evaluate(segment, t, Order::First).d1[..curve.dimension()])
}

/// 8-point Gauss–Legendre of the speed over [a, b] on one segment's piece.
fn gauss(curve: &dyn Curve, segment: usize, a: f64, b: f64) -> f64 {
    gauss_and_slope(curve, segment, a, b).0
}

/// `[a, b]` as offsets from segment `segment`'s start, where the curve
/// evaluates them (see [`leaf_series`]). `a - start` is exact when both are
/// within a factor of 2 (Sterbenz), and else rounds at the offset's scale.
fn offsets_of(curve: &dyn Curve, segment: usize, a: f64, b: f64) -> (f64, f64) {
    let start = curve.breaks()[segment];
    (a - start, b - start)
}

/// Which end of a piece the speed is infinite at, as `1 / sqrt(distance)`
/// ([`RoughPoint::infinite`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Singular {
    Start,
    End,
}

/// [`gauss`] after the substitution that takes away an inverse square root
/// at the `singular` end: `t = b - (b - a) w^2` (or `a + (b - a) w^2`),
/// `dt = 2 (b - a) w dw` over `w` in [0, 1], where `2 (b - a) w |C'(t)|` is
/// smooth (Davis and Rabinowitz, "Methods of Numerical Integration", 2.12).
fn gauss_toward(curve: &dyn Curve, segment: usize, a: f64, b: f64, singular: Singular) -> f64 {
    // No quadrature of nothing: its one node would be the infinite end.
    if b <= a {
        return 0.0;
    }
    let (oa, ob) = offsets_of(curve, segment, a, b);
    let width = ob - oa;
    let w = NODES.map(|x| 0.5 * (1.0 + x));
    let offsets = w.map(|w| match singular {
        Singular::End => ob - width * (w * w),
        Singular::Start => oa + width * (w * w),
    });
    let mut f = [0.0; NODES.len()];
    curve.speeds_at_offsets(segment, &offsets, &mut SampleSet::default(), &mut f);
    width
        * (0..NODES.len())
            .map(|i| WEIGHTS[i] * w[i] * f[i])
            .sum::<f64>()
}

/// `t` at distance `target` into a leaf whose speed is infinite at its
/// `singular` end, solved in the substitution's `w` ([`gauss_toward`]),
/// where the distance from that end has a finite slope, `2 (t1 - t0) w
/// |C'(t)|`: in t the slope is infinite there and the root (the very end,
/// say) would be missed by the ulp that, under a square root, moves the
/// point by 1e-8.
fn singular_parameter(
    curve: &dyn Curve,
    segment: usize,
    leaf: &Leaf,
    singular: Singular,
    target: f64,
    tolerance: f64,
) -> f64 {
    let width = leaf.t1 - leaf.t0;
    let (from_end, t_of) = match singular {
        Singular::Start => (target, leaf.t0),
        Singular::End => (leaf.length - target, leaf.t1),
    };
    let t_at = |w: f64| match singular {
        Singular::Start => t_of + width * (w * w),
        Singular::End => t_of - width * (w * w),
    };
    let g = |w: f64| {
        let t = t_at(w).clamp(leaf.t0, leaf.t1);
        let distance = match singular {
            Singular::Start => gauss_toward(curve, segment, leaf.t0, t, singular),
            Singular::End => gauss_toward(curve, segment, t, leaf.t1, singular),
        };
        (
            distance - from_end,
            speed(curve, segment, t) * 2.0 * width * w,
        )
    };
    // Near the end the distance is about `length * w` (within a factor of
    // a few): a point whose t would round to the end is the end.
    let w0 = (from_end / leaf.length).clamp(0.0, 1.0);
    if t_at((4.0 * w0).min(1.0)) == t_of {
        return t_of;
    }
    let w = safeguarded_newton(g, (0.0, 1.0), w0, tolerance);
    t_at(w).clamp(leaf.t0, leaf.t1)
}

/// The pieces of segment `[a, b]` between its rough points, each with the
/// end where its speed is infinite; a piece infinite at both is halved.
fn pieces(a: f64, b: f64, rough: &[RoughPoint]) -> Vec<(f64, f64, Option<Singular>)> {
    let mut rough = rough.to_vec();
    rough.sort_by(|p, q| p.offset.total_cmp(&q.offset));
    let mut edges = vec![(a, false)];
    let mut infinite_at_end = false;
    for p in &rough {
        let t = a + p.offset;
        let last = edges.len() - 1;
        if t >= b {
            infinite_at_end |= p.infinite;
        } else if t > edges[last].0 {
            edges.push((t, p.infinite));
        } else {
            edges[last].1 |= p.infinite;
        }
    }
    edges.push((b, infinite_at_end));
    let mut out = Vec::with_capacity(edges.len());
    for w in edges.windows(2) {
        let ((lo, from_start), (hi, to_end)) = (w[0], w[1]);
        match (from_start, to_end) {
            (false, false) => out.push((lo, hi, None)),
            (true, false) => out.push((lo, hi, Some(Singular::Start))),
            (false, true) => out.push((lo, hi, Some(Singular::End))),
            (true, true) => {
                let m = 0.5 * (lo + hi);
                out.push((lo, m, Some(Singular::Start)));
                out.push((m, hi, Some(Singular::End)));
            }
        }
    }
    out
}

/// `[lo, hi]`, its speed infinite at the `singular` end, cut into
/// Gauss–Legendre parts `(t0, t1, length, singular end)`: the half at the
/// singular end by [`gauss_toward`], the other by [`gauss`]; until the two
/// agree with the whole to `tolerance`, the far half goes to [`adaptive`]
/// and the near one is cut again.
#[allow(clippy::too_many_arguments)]
fn singular_parts(
    curve: &dyn Curve,
    segment: usize,
    (lo, hi): (f64, f64),
    singular: Singular,
    whole: f64,
    tolerance: f64,
    depth: u32,
    budget: &mut Budget,
    out: &mut Vec<(f64, f64, f64, Option<Singular>)>,
) -> Result<(), ArcLengthError> {
    let m = 0.5 * (lo + hi);
    let (near, far) = match singular {
        Singular::End => ((m, hi), (lo, m)),
        Singular::Start => ((lo, m), (m, hi)),
    };
    let near_length = gauss_toward(curve, segment, near.0, near.1, singular);
    let far_length = gauss(curve, segment, far.0, far.1);
    if !(near_length + far_length).is_finite() {
        return Err(ArcLengthError::NotFinite);
    }
    let converged = (near_length + far_length - whole).abs() <= tolerance;
    let near_part = (near.0, near.1, near_length, Some(singular));
    if converged || depth >= MAX_DEPTH || m <= lo || m >= hi || !budget.may_split()? {
        let far_part = (far.0, far.1, far_length, None);
        out.extend(match singular {
            Singular::End => [far_part, near_part],
            Singular::Start => [near_part, far_part],
        });
        budget.leaves = budget.leaves.saturating_sub(2);
        return Ok(());
    }
    let mut far_parts = Vec::new();
    adaptive(
        curve,
        segment,
        far,
        far_length,
        tolerance,
        depth + 1,
        budget,
        &mut far_parts,
    )?;
    let far_parts = far_parts.into_iter().map(|(t0, t1, l)| (t0, t1, l, None));
    let mut near_parts = |out: &mut Vec<_>| {
        singular_parts(
            curve,
            segment,
            near,
            singular,
            near_length,
            tolerance,
            depth + 1,
            budget,
            out,
        )
    };
    match singular {
        Singular::End => {
            out.extend(far_parts);
            near_parts(out)
        }
        Singular::Start => {
            near_parts(out)?;
            out.extend(far_parts);
            Ok(())
        }
    }
}

/// [`gauss`]; the steepest slope of the speed between neighbouring nodes
/// (an estimate of |f'| on the piece, for [`node_rounding`]); and the
/// magnitude the curve rounded its nodes at
/// ([`Curve::evaluate_run_at_offsets`]: the offsets themselves, or t).
fn gauss_and_slope(curve: &dyn Curve, segment: usize, a: f64, b: f64) -> (f64, f64, f64) {
    let (oa, ob) = offsets_of(curve, segment, a, b);
    let (mid, half) = (0.5 * (oa + ob), 0.5 * (b - a));
    let offsets = NODES.map(|x| mid + half * x);
    let mut f = [0.0; NODES.len()];
    let scale = curve.speeds_at_offsets(segment, &offsets, &mut SampleSet::default(), &mut f);
    let integral = half * f.iter().zip(&WEIGHTS).map(|(f, w)| w * f).sum::<f64>();
    let slope = (1..NODES.len())
        .map(|i| ((f[i] - f[i - 1]) / (offsets[i] - offsets[i - 1])).abs())
        .filter(|s| s.is_finite())
        .fold(0.0, f64::max);
    (integral, slope, scale)
}

/// How far rounding Gauss–Legendre's nodes can move the difference of
/// [a, b]'s halves and whole, where `scale` is the magnitude the curve
/// rounds them at (from [`gauss_and_slope`]): each node moves by up to
/// eps scale / 2 (and the curve's own `t - break` as much), so each speed
/// by `slope` times that, and each of the sums (weights adding to b - a) by
/// b - a times it. Far from 0 in t (at t = 1e6 a node moves by up to
/// 1.2e-10) it exceeds the tolerance, and halving does not bring the sums
/// closer: without this allowance every piece would be halved until the
/// table's leaves ran out, leaving turns unresolved.
fn node_rounding(scale: f64, width: f64, slope: f64) -> f64 {
    2.0 * f64::EPSILON * scale * slope * width
}

/// Whether the velocity reverses between an end of `[a, b]` and the
/// nearest node of its halves' quadratures (a 1-D turn, a cusp): there the
/// speed has a corner that no node of the whole or of the halves sees, so
/// the two agree on the wrong value (a turn near a 1-D segment's end would
/// be integrated as if the curve went on).
fn turns_near_ends(curve: &dyn Curve, segment: usize, a: f64, b: f64) -> bool {
    let dim = curve.dimension();
    let (oa, ob) = offsets_of(curve, segment, a, b);
    // The outermost node of a half: 0.5 * (1 - 0.9603) of the half from the end.
    let inset = 0.25 * (b - a) * (1.0 + NODES[0]);
    let mut set = SampleSet {
        dim,
        ..SampleSet::default()
    };
    curve.evaluate_run_at_offsets(
        segment,
        &[oa, oa + inset, ob, ob - inset],
        Order::First,
        &mut set,
    );
    let v = &set.d1;
    let reverses = |i: usize, j: usize| {
        (0..dim)
            .map(|d| v[i * dim + d] * v[j * dim + d])
            .sum::<f64>()
            < 0.0
    };
    v.len() == 4 * dim && (reverses(0, 1) || reverses(2, 3))
}

/// What one integration may spend: a deadline, and a number of leaves
/// (which bounds both memory and time whatever the integrand).
struct Budget {
    deadline: Instant,
    leaves: usize,
    steps: u32,
}

/// The most leaves of one table beyond two per segment (64 bytes each).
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
    let (left, slope_left, scale_left) = gauss_and_slope(curve, segment, a, m);
    let (right, slope_right, scale_right) = gauss_and_slope(curve, segment, m, b);
    if !(left + right).is_finite() {
        return Err(ArcLengthError::NotFinite);
    }
    let rounding = node_rounding(
        scale_left.max(scale_right),
        b - a,
        slope_left.max(slope_right),
    );
    let converged = (left + right - whole).abs() <= tolerance + rounding
        && !turns_near_ends(curve, segment, a, b);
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

/// `[lo, hi]` of one piece cut into Gauss–Legendre parts `(t0, t1,
/// length)` by [`adaptive`] (from `depth`) to [`TOLERANCE`] of its length,
/// appended to `out`; a length that is not finite is refused.
fn gauss_parts(
    curve: &dyn Curve,
    segment: usize,
    (lo, hi): (f64, f64),
    depth: u32,
    budget: &mut Budget,
    out: &mut Vec<(f64, f64, f64)>,
) -> Result<(), ArcLengthError> {
    let whole = gauss(curve, segment, lo, hi);
    if !whole.is_finite() {
        return Err(ArcLengthError::NotFinite);
    }
    adaptive(
        curve,
        segment,
        (lo, hi),
        whole,
        TOLERANCE * whole,
        depth,
        budget,
        out,
    )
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
    let mut parts = Vec::new();
    let mut budget = Budget::new(deadline, MAX_PIECE_LEAVES);
    gauss_parts(curve, segment, (lo, hi), 0, &mut budget, &mut parts)?;
    let s: f64 = parts.iter().map(|p| p.2).sum();
    Ok(if a <= b { s } else { -s })
}

/// `sum c_k T_k(x)` by Clenshaw's recurrence.
fn clenshaw(c: &[f64], x: f64) -> f64 {
    let (mut b1, mut b2) = (0.0, 0.0);
    for &ck in c[1..].iter().rev() {
        let b0 = ck + 2.0 * x * b1 - b2;
        b2 = b1;
        b1 = b0;
    }
    c[0] + x * b1 - b2
}

/// Clenshaw's recurrence (Clenshaw, "A note on the summation of Chebyshev
/// series", 1955) `b_j = c_j + 2x b_{j+1} - b_{j+2}` over `c` from its
/// last term down, at `N` points at once: `N` independent recurrences, so
/// that the core works on the others while one waits on its previous
/// step. Returns the last two `b` (`b_first`, `b_first+1`).
fn clenshaw_recurrence<const N: usize>(c: &[f64], x: &[f64; N]) -> ([f64; N], [f64; N]) {
    let (mut b1, mut b2) = ([0.0; N], [0.0; N]);
    for &ck in c.iter().rev() {
        for l in 0..N {
            let b0 = ck + 2.0 * x[l] * b1[l] - b2[l];
            b2[l] = b1[l];
            b1[l] = b0;
        }
    }
    (b1, b2)
}

/// [`clenshaw`] at `N` points at once, each the same operations as one
/// call ([`clenshaw_recurrence`] over `c[1..]`, then `c_0 + x b_1 - b_2`).
fn clenshaw_lanes<const N: usize>(c: &[f64], x: [f64; N]) -> [f64; N] {
    let (b1, b2) = clenshaw_recurrence(&c[1..], &x);
    std::array::from_fn(|l| c[0] + x[l] * b1[l] - b2[l])
}

/// `sum c_k T_k` and `sum d_j U_j` (Chebyshev polynomials of the second
/// kind) at `N` points at once, for `d` one term shorter than `c` (the U
/// series of c's derivative, `d_j = (j + 1) c_{j+1}`). The two Clenshaw
/// recurrences take their steps side by side: for T each lane does what
/// [`clenshaw_lanes`] does, for U the recurrence over all of `d`, whose
/// `b_0` is the sum (U_0 = 1, U_1 = 2x).
fn clenshaw_t_and_u_lanes<const N: usize>(
    c: &[f64],
    d: &[f64],
    x: &[f64; N],
) -> ([f64; N], [f64; N]) {
    debug_assert_eq!(d.len() + 1, c.len().max(2));
    let (mut b1, mut b2) = ([0.0; N], [0.0; N]);
    let (mut u1, mut u2) = ([0.0; N], [0.0; N]);
    for (&ck, &dk) in c[1..].iter().zip(d).rev() {
        for l in 0..N {
            let b0 = ck + 2.0 * x[l] * b1[l] - b2[l];
            b2[l] = b1[l];
            b1[l] = b0;
            let u0 = dk + 2.0 * x[l] * u1[l] - u2[l];
            u2[l] = u1[l];
            u1[l] = u0;
        }
    }
    (std::array::from_fn(|l| c[0] + x[l] * b1[l] - b2[l]), u1)
}

/// Targets of one leaf whose inverse series are summed together (or which
/// are solved for together, [`ArcLengthTable::solve_in_leaf`]).
const BATCH: usize = 16;
/// Parameters a leaf is expected to hold from which it makes its inverse
/// series (15 Newton solves and a transform, then one sum per parameter)
/// rather than solving for each parameter (a Newton solve from its
/// Hermite guess, [`ArcLengthTable::solve_in_leaf`]). Measured: see
/// docs/performance.md.
const LEAF_INVERSE_MIN: f64 = 32.0;
/// Parameters asked for per segment from which every leaf makes its
/// inverse series, for a curve whose breaks tell nothing of its length
/// ([`inverse_density`]).
const INVERSE_SERIES_MIN: f64 = 12.0;
/// The most chords [`inverse_density`] measures a curve's length with.
const DENSITY_CHORDS: usize = 8192;

/// The table of [`cosines`], computed once.
fn lobatto_cosines() -> &'static [[f64; DEGREE + 1]; DEGREE + 1] {
    static COSINES: std::sync::OnceLock<[[f64; DEGREE + 1]; DEGREE + 1]> =
        std::sync::OnceLock::new();
    COSINES.get_or_init(cosines)
}

/// `cos(pi j k / DEGREE)` for the Chebyshev–Lobatto transform.
fn cosines() -> [[f64; DEGREE + 1]; DEGREE + 1] {
    let mut c = [[0.0; DEGREE + 1]; DEGREE + 1];
    for (j, row) in c.iter_mut().enumerate() {
        for (k, x) in row.iter_mut().enumerate() {
            *x = (std::f64::consts::PI * ((j * k) % (2 * DEGREE)) as f64 / DEGREE as f64).cos();
        }
    }
    c
}

/// The Chebyshev coefficients of the interpolant through `f[j]` at the
/// Chebyshev–Lobatto points `cos(pi j / DEGREE)`.
fn coefficients(f: &[f64; DEGREE + 1], cos: &[[f64; DEGREE + 1]; DEGREE + 1], out: &mut [f64]) {
    let n = DEGREE as f64;
    // Row by row (the same additions, in the same order, per coefficient),
    // so that the coefficients are summed side by side.
    let mut sum: [f64; DEGREE + 1] =
        std::array::from_fn(|k| 0.5 * (f[0] + f[DEGREE] * cos[DEGREE][k]));
    for j in 1..DEGREE {
        for (acc, c) in sum.iter_mut().zip(&cos[j]) {
            *acc += f[j] * c;
        }
    }
    for (ck, acc) in out.iter_mut().zip(sum) {
        *ck = 2.0 / n * acc;
    }
    out[0] *= 0.5;
    out[DEGREE] *= 0.5;
}

/// The interior Chebyshev–Lobatto points of a leaf, where its inverse is
/// solved for.
const LANES: usize = DEGREE - 1;

/// Solves `integral(x) = target` for each of `targets` (each from its `x`,
/// on the bracket [-1, 1]) to `tolerance` in distance, in lockstep: every
/// lane takes [`Bracket::step`]'s steps, with the integral and its
/// derivative at the lanes from `value_and_slope` (the lanes' Clenshaw
/// recurrences side by side), until every lane has finished. A lane
/// whose Newton step `d` leaves a residual of at most `curvature d^2 / 2`
/// (Taylor's remainder, `curvature` bounding |integral''| on [-1, 1],
/// [`curvature_bound`]) within the tolerance has finished without its
/// distance summed again.
fn solve_lanes<const N: usize>(
    value_and_slope: impl Fn(&[f64; N]) -> ([f64; N], [f64; N]),
    curvature: f64,
    targets: &[f64; N],
    x: &mut [f64; N],
    tolerance: f64,
) {
    let mut state = [Bracket::new((-1.0, 1.0)); N];
    for _ in 0..100 {
        let (s, v) = value_and_slope(x);
        let f: [f64; N] = std::array::from_fn(|l| s[l] - targets[l]);
        let finished = |l: usize| state[l].done || f[l].abs() <= tolerance;
        if (0..N).all(finished) {
            break;
        }
        let mut running = false;
        for l in 0..N {
            if state[l].done {
                continue;
            }
            let before = x[l];
            x[l] = state[l].step(before, f[l], v[l], tolerance);
            let d = x[l] - before;
            if state[l].newton && 0.5 * curvature * d * d <= tolerance {
                state[l].done = true;
            }
            running |= !state[l].done;
        }
        if !running {
            break;
        }
    }
}

/// A bound on |p''| over [-1, 1] for `p = sum c_k T_k`: `sum |c_k| T_k''(1)`,
/// `T_k''(1) = k^2 (k^2 - 1) / 3` (Markov's inequality for the second
/// derivative, reached at the ends).
fn curvature_bound(c: &[f64]) -> f64 {
    debug_assert!(c.len() <= T_SECOND_AT_ONE.len());
    c.iter()
        .zip(&T_SECOND_AT_ONE)
        .skip(2)
        .map(|(ck, t)| ck.abs() * t)
        .sum()
}

/// `T_k''(1) = k^2 (k^2 - 1) / 3` for the terms of an integral series
/// (`DEGREE + 2`): integers, exact in f64.
const T_SECOND_AT_ONE: [f64; DEGREE + 2] = {
    let mut t = [0.0; DEGREE + 2];
    let mut k = 0;
    while k < DEGREE + 2 {
        let k2 = (k * k) as u64;
        t[k] = (k2 * k2.saturating_sub(1) / 3) as f64;
        k += 1;
    }
    t
};

/// A series at the Chebyshev–Lobatto points: `sum c_k cos(pi j k / DEGREE)`
/// at point j, for `c` of up to `DEGREE + 1` terms (the transform
/// [`coefficients`] inverts), or `DEGREE + 2` (an integral: T_{DEGREE+1}
/// at point j is (-1)^j cos(pi j / DEGREE)). The points side by side, as
/// there.
fn at_lobatto(c: &[f64], cos: &[[f64; DEGREE + 1]; DEGREE + 1]) -> [f64; DEGREE + 1] {
    // cos is symmetric: row m holds T_m at every point.
    let mut by_point = [0.0; DEGREE + 1];
    for (m, &cm) in c.iter().take(DEGREE + 1).enumerate() {
        for (sk, t) in by_point.iter_mut().zip(&cos[m]) {
            *sk += cm * t;
        }
    }
    if let Some(&last) = c.get(DEGREE + 1) {
        for (k, sk) in by_point.iter_mut().enumerate() {
            let t = last * cos[k][1];
            *sk += if k % 2 == 1 { -t } else { t };
        }
    }
    by_point
}

/// A leaf's distance `s` and slope `dx/ds = 1 / (half * speed)` at its
/// Chebyshev–Lobatto points, ascending in x: the first guesses of its
/// inverse are the cubic Hermite interpolant of x(s) through them.
struct LobattoInverse {
    x: [f64; DEGREE + 1],
    s: [f64; DEGREE + 1],
    slope: [f64; DEGREE + 1],
}

impl LobattoInverse {
    /// From the speeds `f` at the points (in the transform's order, from
    /// x = 1 down) and the integral series (scaled to t by `half`).
    fn new(
        f: &[f64; DEGREE + 1],
        integral: &[f64],
        half: f64,
        cos: &[[f64; DEGREE + 1]; DEGREE + 1],
    ) -> Self {
        // Point i (ascending x) is Lobatto point DEGREE - i.
        let by_point = at_lobatto(integral, cos);
        Self {
            x: std::array::from_fn(|i| cos[DEGREE - i][1]),
            s: std::array::from_fn(|i| by_point[DEGREE - i]),
            slope: std::array::from_fn(|i| 1.0 / (half * f[DEGREE - i])),
        }
    }

    /// The guess at distance `r` (in [0, length]): the Hermite interpolant
    /// on the interval of points around it (ends and slopes known), kept
    /// inside it. `q` is that interval's index, stepped forward from the
    /// previous target's (or from 0: see [`LobattoInverse::guesses`]).
    #[inline(always)]
    fn guess(&self, r: f64, q: &mut usize) -> f64 {
        let (x, s) = (&self.x, &self.s);
        while *q + 2 < DEGREE + 1 && s[*q + 1] <= r {
            *q += 1;
        }
        let q = *q;
        let (x0, x1, ds) = (x[q], x[q + 1], s[q + 1] - s[q]);
        if ds.is_nan() || ds <= 0.0 {
            return x0;
        }
        let u = ((r - s[q]) / ds).clamp(0.0, 1.0);
        let (m0, m1) = (ds * self.slope[q], ds * self.slope[q + 1]);
        let hermite = if m0.is_finite() && m1.is_finite() {
            let (u2, u3) = (u * u, u * u * u);
            (2.0 * u3 - 3.0 * u2 + 1.0) * x0
                + (u3 - 2.0 * u2 + u) * m0
                + (3.0 * u2 - 2.0 * u3) * x1
                + (u3 - u2) * m1
        } else {
            x0 + u * (x1 - x0)
        };
        hermite.clamp(x0, x1)
    }

    /// [`LobattoInverse::guess`] at each of `targets`, each the guess of a
    /// target alone: the interval steps forward from the previous target's
    /// while they increase, and from 0 after one that decreases (the
    /// points' distances need not increase where the speed is rounding's
    /// noise, so stepping back could find another interval). A plain
    /// loop, since `array::from_fn`'s closure is not inlined here.
    fn guesses<const N: usize>(&self, targets: &[f64; N]) -> [f64; N] {
        let mut out = [0.0; N];
        let (mut q, mut previous) = (0, f64::NEG_INFINITY);
        for (guess, &r) in out.iter_mut().zip(targets) {
            if r < previous || r.is_nan() {
                q = 0;
            }
            previous = r;
            *guess = self.guess(r, &mut q);
        }
        out
    }
}

/// The speed on `[a, b]` of one segment as a Chebyshev series (interpolated
/// at the `DEGREE + 1` Chebyshev–Lobatto points), its integral from `a`
/// scaled to t, and the inverse `x(y)` of the distance (y in [-1, 1] over
/// the leaf's length) as a series through its values at the same points.
/// Returns the length, the inverse's terms that count (0: it did not
/// converge, or it was not made), whether the speed series converged, and
/// whether rounding the nodes weighs more than `SPEED_TOLERANCE` in it.
fn leaf_series(
    curve: &dyn Curve,
    segment: usize,
    (a, b): (f64, f64),
    inverse_density: f64,
    cos: &[[f64; DEGREE + 1]; DEGREE + 1],
    set: &mut SampleSet,
    out: &mut [f64; PER_LEAF],
) -> (f64, usize, bool, bool) {
    // The nodes as offsets from the segment's start (see the module doc).
    let (oa, ob) = offsets_of(curve, segment, a, b);
    let (mid, half) = (0.5 * (oa + ob), 0.5 * (b - a));
    // (Clamped: the ends can round one ulp outside the leaf.)
    let offsets: [f64; DEGREE + 1] =
        std::array::from_fn(|j| (mid + half * cos[j][1]).clamp(oa, ob));
    let mut f = [0.0; DEGREE + 1];
    let scale = curve.speeds_at_offsets(segment, &offsets, set, &mut f);
    let (speed_c, rest) = out.split_at_mut(DEGREE + 1);
    let (integral, inverse) = rest.split_at_mut(DEGREE + 2);
    coefficients(&f, cos, speed_c);
    // Integral of sum a_k T_k: A_k = (c a_{k-1} - a_{k+1}) / (2k), c = 2 for
    // k = 1; A_0 makes it 0 at x = -1; times dt/dx = half.
    let a_at = |k: usize| if k <= DEGREE { speed_c[k] } else { 0.0 };
    let mut at_start = 0.0;
    for k in 1..=DEGREE + 1 {
        let c = if k == 1 { 2.0 } else { 1.0 };
        integral[k] = half * (c * a_at(k - 1) - a_at(k + 1)) / (2.0 * k as f64);
        at_start += if k % 2 == 1 {
            -integral[k]
        } else {
            integral[k]
        };
    }
    integral[0] = -at_start;
    let length: f64 = integral.iter().sum();
    let noise = rounding(speed_c, node_noise(scale, half));
    let smooth = converged(speed_c, SPEED_TOLERANCE, noise);
    let terms = 'inverse: {
        // An inverse is tried where it will serve enough parameters and
        // the speed's tail promises one that converges (the inverse's tail
        // is about the speed's over DEGREE, as the integral's is).
        let with_inverse = length * inverse_density >= LEAF_INVERSE_MIN
            && converged(speed_c, DEGREE as f64 * TOLERANCE, noise);
        if !(with_inverse && length > 0.0 && length.is_finite() && smooth) {
            break 'inverse 0;
        }
        // The inverse at y_j = cos(pi j / n), lane l at j = n - 1 - l (from
        // y = -1 up), every lane from its Hermite guess.
        let targets: [f64; LANES] =
            std::array::from_fn(|l| 0.5 * (cos[DEGREE - 1 - l][1] + 1.0) * length);
        let mut x = LobattoInverse::new(&f, integral, half, cos).guesses(&targets);
        let eval = |x: &[f64; LANES]| {
            let s = clenshaw_lanes(integral, *x);
            (s, clenshaw_lanes(speed_c, *x).map(|v| half * v))
        };
        let curvature = curvature_bound(integral);
        solve_lanes(eval, curvature, &targets, &mut x, 1e-15 * length);
        let mut g = [0.0; DEGREE + 1];
        g[DEGREE] = -1.0;
        g[0] = 1.0;
        for (l, &xl) in x.iter().enumerate() {
            g[DEGREE - 1 - l] = xl;
        }
        coefficients(&g, cos, inverse);
        // The inverse's nodes are in the leaf's own variable, which nothing
        // rounds; but it inverts the speed series, rounding's noise and all.
        if !converged(inverse, TOLERANCE, noise) {
            break 'inverse 0;
        }
        terms_that_count(inverse)
    };
    if terms == 0 {
        // No inverse series: the leaf keeps its speeds instead.
        inverse.copy_from_slice(&f);
    }
    (length, terms, smooth, noise > SPEED_TOLERANCE)
}

/// How many of a series' terms count: up to its last above 1e-16 of its
/// largest (the rest add less than rounding does), at least one.
fn terms_that_count(c: &[f64]) -> usize {
    let largest = largest_magnitude(c);
    c.iter()
        .rposition(|c| c.abs() > 1e-16 * largest)
        .map_or(1, |k| k + 1)
}

/// Whether a leaf's series has converged: its last two coefficients are
/// below `tolerance` of its largest (the interpolant then matches the
/// function to about that), plus `rounding` (relative, from [`rounding`]).
fn converged(c: &[f64], tolerance: f64, rounding: f64) -> bool {
    let largest = largest_magnitude(c);
    c[DEGREE - 1].abs() + c[DEGREE].abs() <= (tolerance + rounding) * largest
}

/// What rounding the nodes (see [`node_noise`]) can put into the last two
/// coefficients of a speed series, relative to its largest, at most
/// `NOISE_CAP`. Each speed was taken up to `node_noise` (in x) off its
/// node, so it is off by at most |f'| node_noise, and each coefficient of
/// the transform by at most twice that. |f'| <= sum k^2 |c_k| (Markov's
/// inequality, |T_k'| <= k^2 on [-1, 1]), summed over the lower half of the
/// series only: on a smooth leaf the upper half adds nothing that counts,
/// and on one that is not (a cusp still unresolved) its slowly falling
/// tail must not buy itself an allowance.
fn rounding(speed_c: &[f64], node_noise: f64) -> f64 {
    let largest = largest_magnitude(speed_c);
    let slope: f64 = (1..=DEGREE / 2)
        .map(|k| (k * k) as f64 * speed_c[k].abs())
        .sum();
    if largest > 0.0 {
        (4.0 * node_noise * slope / largest).min(NOISE_CAP)
    } else {
        0.0
    }
}

/// How far (in the leaf's x in [-1, 1]) rounding can move the speed's nodes
/// `mid + half cos(pi j / DEGREE)`, where `scale` is the magnitude the curve
/// computed them at ([`Curve::evaluate_run_at_offsets`]: the offsets from
/// the segment's start, or t): half an ulp of it, doubled for the curve's
/// own arithmetic on it (`t - break`, `offset / h`), over `half`. Far from
/// 0 in t (a leaf 0.1 long at t = 10000: 4.4e-11) it exceeds
/// `SPEED_TOLERANCE`, and no halving brings the series below it: halving
/// only makes it larger.
fn node_noise(scale: f64, half: f64) -> f64 {
    f64::EPSILON * scale / half
}

impl Leaf {
    /// The inverse series' variable `y` in [-1, 1] for a distance `target`
    /// into the leaf.
    fn y_of(&self, target: f64) -> f64 {
        (2.0 * target / self.length - 1.0).clamp(-1.0, 1.0)
    }

    /// The distance from a Gauss–Legendre leaf's start to `t` in it: from
    /// the singular end where there is one, by [`gauss_toward`].
    fn gauss_distance(&self, curve: &dyn Curve, segment: usize, t: f64) -> f64 {
        // At the ends themselves (where the speed may be infinite) no
        // quadrature: an empty one would be 0 times infinity.
        if t <= self.t0 {
            return 0.0;
        }
        if t >= self.t1 {
            return self.length;
        }
        match self.singular {
            None => gauss(curve, segment, self.t0, t),
            Some(Singular::Start) => gauss_toward(curve, segment, self.t0, t, Singular::Start),
            Some(Singular::End) => {
                self.length - gauss_toward(curve, segment, t, self.t1, Singular::End)
            }
        }
    }

    /// The parameter `t` of the leaf's variable `x` in [-1, 1].
    fn t_of(&self, x: f64) -> f64 {
        let half = 0.5 * (self.t1 - self.t0);
        (self.t0 + half * (x.clamp(-1.0, 1.0) + 1.0)).clamp(self.t0, self.t1)
    }
}

/// An [`ArcLengthTable`] being built, leaf by leaf in order of t.
struct TableBuilder<'a> {
    curve: &'a dyn Curve,
    leaves: Vec<Leaf>,
    series: Vec<f64>,
    /// The distance up to the last leaf.
    s: f64,
    /// About how many of the parameters asked for fall in each unit of
    /// distance ([`inverse_density`]).
    inverse_density: f64,
    budget: Budget,
    stack: Vec<(f64, f64, u32)>,
    parts: Vec<(f64, f64, f64)>,
    tagged: Vec<(f64, f64, f64, Option<Singular>)>,
    buffer: [f64; PER_LEAF],
    set: SampleSet,
}

impl TableBuilder<'_> {
    /// One Gauss–Legendre leaf.
    fn push_gauss(
        &mut self,
        segment: usize,
        (t0, t1, length): (f64, f64, f64),
        singular: Option<Singular>,
    ) {
        self.leaves.push(Leaf {
            t0,
            t1,
            s0: self.s,
            length,
            inverse: 0,
            integral: 0,
            gauss: Some(segment),
            singular,
            at: self.series.len(),
        });
        self.s += length;
    }

    /// A piece whose speed is infinite at one end: Gauss–Legendre leaves,
    /// the one at that end by substitution ([`singular_parts`]).
    fn singular_piece(
        &mut self,
        segment: usize,
        (lo, hi): (f64, f64),
        singular: Singular,
    ) -> Result<(), ArcLengthError> {
        let whole = gauss_toward(self.curve, segment, lo, hi, singular);
        if !whole.is_finite() {
            return Err(ArcLengthError::NotFinite);
        }
        let mut tagged = std::mem::take(&mut self.tagged);
        tagged.clear();
        let tolerance = TOLERANCE * whole;
        singular_parts(
            self.curve,
            segment,
            (lo, hi),
            singular,
            whole,
            tolerance,
            0,
            &mut self.budget,
            &mut tagged,
        )?;
        for &(t0, t1, length, singular) in &tagged {
            self.push_gauss(segment, (t0, t1, length), singular);
        }
        self.tagged = tagged;
        Ok(())
    }

    /// A piece with a smooth speed (but for 1-D turns): series leaves,
    /// halved until each converges; one that will not by [`SERIES_DEPTH`]
    /// (or [`NOISY_SERIES_DEPTH`]) is left to Gauss–Legendre.
    fn smooth_piece(&mut self, segment: usize, (lo, hi): (f64, f64)) -> Result<(), ArcLengthError> {
        let cos = lobatto_cosines();
        // Depth first, left before right, so leaves stay in order.
        self.stack.push((lo, hi, 0));
        while let Some((lo, hi, depth)) = self.stack.pop() {
            let (length, inverse, smooth, noisy) = leaf_series(
                self.curve,
                segment,
                (lo, hi),
                self.inverse_density,
                cos,
                &mut self.set,
                &mut self.buffer,
            );
            let deepest = if noisy {
                NOISY_SERIES_DEPTH
            } else {
                SERIES_DEPTH
            };
            if !length.is_finite() || (!smooth && depth >= deepest) {
                // An infinite speed at an end (a vertical tangent), a kink
                // (a 1-D turn) or a turn that nearly stops just past the
                // leaf: Gauss–Legendre, whose nodes are inside, adaptively.
                let mut parts = std::mem::take(&mut self.parts);
                parts.clear();
                gauss_parts(
                    self.curve,
                    segment,
                    (lo, hi),
                    depth,
                    &mut self.budget,
                    &mut parts,
                )?;
                for &part in &parts {
                    self.push_gauss(segment, part, None);
                }
                self.parts = parts;
                continue;
            }
            let m = 0.5 * (lo + hi);
            let split = !smooth && m > lo && m < hi && self.budget.may_split()?;
            if split {
                self.stack.push((m, hi, depth + 1));
                self.stack.push((lo, m, depth + 1));
                continue;
            }
            self.budget.leaves = self.budget.leaves.saturating_sub(1);
            let (integral, inverse_c) = self.buffer[DEGREE + 1..].split_at(DEGREE + 2);
            let integral = &integral[..terms_that_count(integral)];
            self.leaves.push(Leaf {
                t0: lo,
                t1: hi,
                s0: self.s,
                length,
                inverse: inverse as u8,
                integral: integral.len() as u8,
                gauss: None,
                singular: None,
                at: self.series.len(),
            });
            self.series.extend_from_slice(integral);
            // The inverse's terms that count, or the speeds.
            let kept = if inverse > 0 { inverse } else { DEGREE + 1 };
            self.series.extend_from_slice(&inverse_c[..kept]);
            self.s += length;
        }
        Ok(())
    }

    /// Segment `segment`, piece by piece between its rough points.
    fn segment(&mut self, segment: usize) -> Result<(), ArcLengthError> {
        let breaks = self.curve.breaks();
        let (a, b) = (breaks[segment], breaks[segment + 1]);
        if b <= a {
            return Ok(());
        }
        let rough = self.curve.rough_points(segment);
        if rough.is_empty() {
            return self.smooth_piece(segment, (a, b));
        }
        for (lo, hi, singular) in pieces(a, b, &rough) {
            match singular {
                None => self.smooth_piece(segment, (lo, hi))?,
                Some(singular) => self.singular_piece(segment, (lo, hi), singular)?,
            }
        }
        Ok(())
    }
}

/// About how many of `inversions` parameters, spread evenly in distance,
/// fall in each unit of `curve`'s length (an estimate that decides only
/// the work, not the answer): over the length of a polygon through its
/// breaks, at most [`DENSITY_CHORDS`] chords (each no longer than its arc
/// where the curve is continuous; across a jump, longer, which only makes
/// fewer inverse series). Without a positive chord (a closed single
/// segment), every leaf makes its inverse series when `inversions` are at
/// least [`INVERSE_SERIES_MIN`] per segment, none otherwise; none without
/// inversions or segments.
fn inverse_density(curve: &dyn Curve, inversions: usize) -> f64 {
    let (breaks, segments) = (curve.breaks(), curve.segment_count());
    if inversions == 0 || segments == 0 {
        return 0.0;
    }
    let stride = segments.div_ceil(DENSITY_CHORDS).max(1);
    let point = |segment: usize, t: f64| curve.evaluate(segment, t, Order::Value).value;
    let (mut chords, mut previous) = (0.0, point(0, breaks[0]));
    let vertices = (stride..segments)
        .step_by(stride)
        .map(|i| point(i, breaks[i]))
        .chain([point(segments - 1, breaks[segments])]);
    for p in vertices {
        chords += distance(&previous, &p, curve.dimension());
        previous = p;
    }
    let density = inversions as f64 / chords;
    if density.is_finite() {
        density
    } else if inversions as f64 >= INVERSE_SERIES_MIN * segments as f64 {
        f64::INFINITY
    } else {
        0.0
    }
}

impl ArcLengthTable {
    /// Integrates every segment of `curve`: a segment whose speed series
    /// has not converged is halved, down to [`SERIES_DEPTH`] (or
    /// [`NOISY_SERIES_DEPTH`]), then left to Gauss–Legendre, halved down to
    /// `MAX_DEPTH`. `inversions` is how many parameters the caller means to
    /// ask for by distance: a leaf's inverse series is made only when it
    /// will hold at least [`LEAF_INVERSE_MIN`] of them (else each is solved
    /// for on the integral series, see [`ArcLengthTable::parameters_at`]).
    pub fn new(
        curve: &dyn Curve,
        deadline: Instant,
        inversions: usize,
    ) -> Result<Self, ArcLengthError> {
        let segments = curve.segment_count();
        // A leaf costs DEGREE + 1 evaluations: costly curves get fewer.
        let affordable = super::WORK_BUDGET / ((DEGREE + 1) as f64 * curve.cost().max(1.0));
        let mut builder = TableBuilder {
            curve,
            leaves: Vec::with_capacity(segments),
            series: Vec::with_capacity(KEPT_PER_LEAF * segments),
            s: 0.0,
            inverse_density: inverse_density(curve, inversions),
            budget: Budget::new(deadline, MAX_LEAVES.min(affordable as usize)),
            stack: Vec::new(),
            parts: Vec::new(),
            tagged: Vec::new(),
            buffer: [0.0; PER_LEAF],
            set: SampleSet::default(),
        };
        for segment in 0..segments {
            if segment % 256 == 255 && Instant::now() > deadline {
                return Err(ArcLengthError::TimedOut);
            }
            builder.segment(segment)?;
        }
        Ok(Self {
            leaves: builder.leaves,
            series: builder.series,
            length: builder.s,
            domain: curve.domain(),
        })
    }

    /// `t` at distance `target` into a Gauss–Legendre leaf: Newton (the
    /// derivative is the speed) inside the leaf's bracket, bisecting
    /// whenever Newton would leave it or the speed vanishes.
    fn gauss_parameter(&self, curve: &dyn Curve, segment: usize, leaf: &Leaf, target: f64) -> f64 {
        let tolerance = 1e-14 * self.length.max(f64::MIN_POSITIVE);
        if let Some(singular) = leaf.singular {
            return singular_parameter(curve, segment, leaf, singular, target, tolerance);
        }
        let t = leaf.t0 + (target / leaf.length).clamp(0.0, 1.0) * (leaf.t1 - leaf.t0);
        let g = |t: f64| {
            (
                leaf.gauss_distance(curve, segment, t) - target,
                speed(curve, segment, t),
            )
        };
        safeguarded_newton(g, (leaf.t0, leaf.t1), t, tolerance)
    }

    /// The length of the whole curve.
    pub fn length(&self) -> f64 {
        self.length
    }

    /// A series leaf's integral series, and after it the inverse's terms
    /// that count (`leaf.inverse` of them) or, without an inverse series,
    /// the speeds at its Chebyshev–Lobatto points (in the transform's
    /// order).
    fn series(&self, leaf: &Leaf) -> (&[f64], &[f64]) {
        let rest = if leaf.inverse > 0 {
            usize::from(leaf.inverse)
        } else {
            DEGREE + 1
        };
        let integral = usize::from(leaf.integral);
        let kept = &self.series[leaf.at..leaf.at + integral + rest];
        kept.split_at(integral)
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
        if let Some(segment) = leaf.gauss {
            return leaf.s0 + leaf.gauss_distance(curve, segment, t);
        }
        let x = ((2.0 * t - leaf.t0 - leaf.t1) / (leaf.t1 - leaf.t0)).clamp(-1.0, 1.0);
        leaf.s0 + clenshaw(self.series(leaf).0, x)
    }

    /// [`ArcLengthTable::parameter_at`] at each of `targets` (distances in
    /// [0, L]), appended to `out`: the same numbers, up to [`BATCH`] targets
    /// in one leaf at a time (its inverse series summed at them together,
    /// [`clenshaw_lanes`], or their Newton solves in lockstep).
    pub fn parameters_at(
        &self,
        curve: &dyn Curve,
        targets: &[f64],
        cursor: &mut usize,
        out: &mut Vec<f64>,
    ) {
        let mut k = 0;
        while k < targets.len() {
            let s = targets[k];
            let by_series = !self.leaves.is_empty() && s > 0.0 && s < self.length;
            let i = if by_series {
                locate(&self.leaves, |l| l.s0, s, cursor)
            } else {
                0
            };
            let leaf = self.leaves.get(i).copied();
            let Some(leaf) = leaf.filter(|l| by_series && l.gauss.is_none() && l.length > 0.0)
            else {
                out.push(self.parameter_at(curve, s, cursor));
                k += 1;
                continue;
            };
            // The targets from k on that the cursor would put in leaf i.
            let end = self
                .leaves
                .get(i + 1)
                .map_or(self.length, |l| l.s0.min(self.length));
            let mut into = [0.0; BATCH];
            let mut m = 0;
            while m < BATCH && k + m < targets.len() {
                let s = targets[k + m];
                if !(s >= leaf.s0 && s < end && s > 0.0) {
                    break;
                }
                into[m] = s - leaf.s0;
                m += 1;
            }
            if m == 0 {
                out.push(self.parameter_at(curve, s, cursor));
                k += 1;
                continue;
            }
            if leaf.inverse > 0 {
                let x = clenshaw_lanes(self.series(&leaf).1, into.map(|r| leaf.y_of(r)));
                out.extend(x[..m].iter().map(|&x| leaf.t_of(x)));
            } else {
                // As few lanes as hold the m targets, in pairs (a vector
                // register holds two).
                let into = &into[..m];
                match m {
                    1..=2 => self.solve_into::<2>(&leaf, into, out),
                    3..=4 => self.solve_into::<4>(&leaf, into, out),
                    5..=6 => self.solve_into::<6>(&leaf, into, out),
                    7..=8 => self.solve_into::<8>(&leaf, into, out),
                    9..=10 => self.solve_into::<10>(&leaf, into, out),
                    11..=12 => self.solve_into::<12>(&leaf, into, out),
                    13..=14 => self.solve_into::<14>(&leaf, into, out),
                    _ => self.solve_into::<BATCH>(&leaf, into, out),
                }
            }
            k += m;
        }
    }

    /// The parameter at distance `s` from the start (`s` clamped to [0, L]):
    /// the leaf's inverse series at it, or (without one) Newton on the
    /// leaf's integral series from its Hermite guess
    /// ([`ArcLengthTable::solve_in_leaf`]), bisecting whenever Newton would
    /// leave the bracket.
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
        if let Some(segment) = leaf.gauss {
            return self.gauss_parameter(curve, segment, &leaf, target);
        }
        let x = if leaf.inverse > 0 {
            clenshaw(self.series(&leaf).1, leaf.y_of(target))
        } else {
            self.solve_in_leaf(&leaf, &[target])[0]
        };
        leaf.t_of(x)
    }

    /// [`ArcLengthTable::solve_in_leaf`] for `targets` (at most `N`: the
    /// lanes past them solve the last one again), their parameters appended
    /// to `out`.
    fn solve_into<const N: usize>(&self, leaf: &Leaf, targets: &[f64], out: &mut Vec<f64>) {
        let last = targets.len() - 1;
        let lanes: [f64; N] = std::array::from_fn(|l| targets[l.min(last)]);
        let x = self.solve_in_leaf(leaf, &lanes);
        out.extend(x[..=last].iter().map(|&x| leaf.t_of(x)));
    }

    /// The leaf's x in [-1, 1] at each of `targets` (distances into a
    /// series leaf without an inverse series): from the Hermite guesses
    /// through its Lobatto points, Newton on its integral series, the
    /// targets in lockstep ([`solve_lanes`]) to 1e-15 of the leaf's length.
    /// Each lane's numbers are those of a lane alone.
    fn solve_in_leaf<const N: usize>(&self, leaf: &Leaf, targets: &[f64; N]) -> [f64; N] {
        let cos = lobatto_cosines();
        let (integral, speeds) = self.series(leaf);
        let speeds: &[f64; DEGREE + 1] = speeds.try_into().expect("a leaf keeps its speeds");
        let half = 0.5 * (leaf.t1 - leaf.t0);
        let mut x = LobattoInverse::new(speeds, integral, half, cos).guesses(targets);
        // The integral's derivative in x (`half` times the speed), the
        // series of U_j: d/dx sum A_k T_k = sum k A_k U_{k-1}.
        let mut derivative = [0.0; DEGREE + 1];
        for (j, d) in derivative.iter_mut().enumerate().take(integral.len() - 1) {
            *d = (j + 1) as f64 * integral[j + 1];
        }
        let derivative = &derivative[..(integral.len() - 1).max(1)];
        let eval = |x: &[f64; N]| clenshaw_t_and_u_lanes(integral, derivative, x);
        let curvature = curvature_bound(integral);
        solve_lanes(eval, curvature, targets, &mut x, 1e-15 * leaf.length);
        x
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pieces_split_at_rough_points_and_mark_infinite_ends() {
        let kink = |offset| RoughPoint {
            offset,
            infinite: false,
        };
        let pole = |offset| RoughPoint {
            offset,
            infinite: true,
        };
        // Unsorted, a duplicate, an infinite start and middle: the piece
        // between them is infinite at both ends, so halved.
        let got = pieces(1.0, 3.0, &[kink(1.5), pole(1.0), pole(0.0), kink(1.0)]);
        assert_eq!(
            got,
            vec![
                (1.0, 1.5, Some(Singular::Start)),
                (1.5, 2.0, Some(Singular::End)),
                (2.0, 2.5, Some(Singular::Start)),
                (2.5, 3.0, None)
            ]
        );
        // Infinite at both ends of one piece: halved.
        let got = pieces(0.0, 1.0, &[pole(0.0), pole(1.0)]);
        assert_eq!(
            got,
            vec![
                (0.0, 0.5, Some(Singular::Start)),
                (0.5, 1.0, Some(Singular::End))
            ]
        );
    }
    use crate::curve::bezier::BezierSpline;
    use crate::curve::hermite::from_slopes;
    use crate::curve::{Jet, Order};

    /// A curve that takes every parameter as t (the trait's defaults, as
    /// Lagrange's polynomial does): what the rounding allowances are for.
    struct InT<C>(C);

    impl<C: Curve> Curve for InT<C> {
        fn dimension(&self) -> usize {
            self.0.dimension()
        }
        fn breaks(&self) -> &[f64] {
            self.0.breaks()
        }
        fn degree(&self) -> usize {
            self.0.degree()
        }
        fn evaluate(&self, segment: usize, t: f64, order: Order) -> Jet {
            self.0.evaluate(segment, t, order)
        }
        fn local_polynomial(&self, segment: usize) -> Vec<Vec<f64>> {
            self.0.local_polynomial(segment)
        }
    }

    /// The batched inverse gives, bit for bit, what one target at a time
    /// gives (targets sorted, unsorted, at and past the ends).
    #[test]
    fn parameters_in_batches_match_one_at_a_time() {
        let t = [0.0, 1.0, 2.5, 3.0, 5.0];
        let v: Vec<crate::curve::Point> = t
            .iter()
            .map(|&x: &f64| [x.sin() * 3.0, x * x * 0.2, (2.0 * x).cos(), 0.0])
            .collect();
        let curve = crate::curve::cubic_spline::cubic_spline(
            &t,
            &v,
            3,
            crate::curve::cubic_spline::BoundaryCondition::Natural,
        );
        let far = Instant::now() + std::time::Duration::from_secs(60);
        // Each leaf's inverse series (many inversions asked for), and a
        // solve per target (none asked for).
        for inversions in [usize::MAX, 0] {
            let table = ArcLengthTable::new(&curve, far, inversions).expect("a smooth curve");
            batches_match_one_at_a_time(&curve, &table);
        }
    }

    /// Where the speed is rounding's noise (a flat stretch), the distances
    /// at the Lobatto points need not increase: a decreasing target must
    /// still get the guess, so the parameter, it would get alone.
    #[test]
    fn decreasing_targets_on_a_flat_stretch_match_one_at_a_time() {
        use crate::curve::PiecewisePolynomial;
        let far = Instant::now() + std::time::Duration::from_secs(60);
        // 3.466 u^13, and 3.055 (1 - (1 - u)^13) expanded (flat at u = 1).
        let binomial = |k: usize| (0..k).fold(1.0, |b, i| b * (13 - i) as f64 / (i + 1) as f64);
        let curves = [
            PiecewisePolynomial::from_segments(vec![0.0, 1.0], 1, 13, |_, c| c[13] = 3.466),
            PiecewisePolynomial::from_segments(vec![0.0, 1.0], 1, 13, |_, c| {
                for (k, ck) in c.iter_mut().enumerate().skip(1) {
                    *ck = -3.055 * binomial(k) * if k % 2 == 0 { 1.0 } else { -1.0 };
                }
            }),
        ];
        for curve in &curves {
            let table = ArcLengthTable::new(curve, far, 0).expect("a smooth curve");
            let length = table.length();
            let targets = [
                0.5 * length,
                4.87e-17,
                3.05499999999995,
                3.05499999999992,
                0.9 * length,
                0.1 * length,
            ];
            let mut batched = Vec::new();
            table.parameters_at(curve, &targets, &mut 0, &mut batched);
            let mut cursor = 0;
            let single: Vec<f64> = targets
                .iter()
                .map(|&s| table.parameter_at(curve, s.min(length), &mut cursor))
                .collect();
            assert_eq!(batched, single);
        }
    }

    fn batches_match_one_at_a_time(curve: &dyn Curve, table: &ArcLengthTable) {
        let length = table.length();
        let mut targets: Vec<f64> = (0..=997).map(|k| length * k as f64 / 997.0).collect();
        targets.extend([
            0.3 * length,
            0.0,
            length,
            0.7 * length,
            0.71 * length,
            1e-300,
        ]);
        // Also fewer than a batch in one leaf, then one, in reverse order.
        targets.extend((0..=6).rev().map(|k| length * (0.5 + k as f64 * 1e-4)));
        targets.extend([0.2 * length, 0.9 * length, 0.1 * length]);
        let mut batched = Vec::new();
        table.parameters_at(curve, &targets, &mut 0, &mut batched);
        let mut cursor = 0;
        let single: Vec<f64> = targets
            .iter()
            .map(|&s| table.parameter_at(curve, s, &mut cursor))
            .collect();
        assert_eq!(batched, single);
    }

    #[test]
    fn distances_and_inverse_agree_with_gauss_legendre() {
        // Uneven speeds, a segment that nearly stops (a slope of 1e-6 at a
        // key: its speed has a near-zero), and one that backtracks.
        let p = |x: f64, y: f64, z: f64| [x, y, z, 0.0];
        let ts = [0.0, 0.5, 2.0, 2.2, 4.0, 7.0];
        let values = [
            p(0.0, 0.0, 0.0),
            p(1.0, 2.0, 0.5),
            p(3.0, 1.0, -1.0),
            p(3.1, 1.0, -1.0),
            p(1.0, 4.0, 2.0),
            p(6.0, 0.0, 0.0),
        ];
        let slopes = [
            p(1.0, 0.0, 0.0),
            p(2.0, 1.0, 0.0),
            p(1e-6, 0.0, 0.0),
            p(0.5, -3.0, 1.0),
            p(-2.0, 1.0, 0.0),
            p(0.0, 0.0, 1.0),
        ];
        let c = from_slopes(&ts, &values, &slopes, 3);
        let far = Instant::now() + std::time::Duration::from_secs(60);
        for inversions in [usize::MAX, 0] {
            let table = ArcLengthTable::new(&c, far, inversions).unwrap();
            agree_with_gauss_legendre(&c, &ts, &table);
        }
    }

    #[test]
    fn rough_keys_agree_with_gauss_legendre_with_and_without_inverse_series() {
        // 40 keys at random over [-3, 3]^3 (a fixed LCG), uneven gaps, and
        // slopes of central differences with a component zeroed at random
        // (pchip's flat extrema): speeds that nearly stop past breaks, 9
        // leaves a segment. At 400 parameters a segment a few leaves keep
        // an inverse series (7 of 355: the others' speeds are too rough
        // for one, or they hold too few) and the rest solve for each
        // parameter.
        let mut state = 29u64;
        let mut uniform = move || {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (state >> 11) as f64 / (1u64 << 53) as f64
        };
        let n: usize = 40;
        let mut ts = vec![0.0];
        for _ in 1..n {
            let gap = 0.2 + 1.3 * uniform();
            ts.push(ts.last().unwrap() + gap);
        }
        let values: Vec<super::super::Point> = (0..n)
            .map(|_| std::array::from_fn(|d| if d < 3 { 6.0 * uniform() - 3.0 } else { 0.0 }))
            .collect();
        let slopes: Vec<super::super::Point> = (0..n)
            .map(|i| {
                let (a, b) = (i.saturating_sub(1), (i + 1).min(n - 1));
                std::array::from_fn(|d| {
                    let m = (values[b][d] - values[a][d]) / (ts[b] - ts[a]);
                    if d < 3 && uniform() > 0.3 { m } else { 0.0 }
                })
            })
            .collect();
        let c = from_slopes(&ts, &values, &slopes, 3);
        let far = Instant::now() + std::time::Duration::from_secs(60);
        let table = ArcLengthTable::new(&c, far, 400 * (n - 1)).unwrap();
        let series: Vec<_> = table.leaves.iter().filter(|l| l.gauss.is_none()).collect();
        let with = series.iter().filter(|l| l.inverse > 0).count();
        assert!(
            with > 0 && with < series.len(),
            "{with} of {}",
            series.len()
        );
        assert!(
            table.leaves.len() >= 4 * (n - 1),
            "{} leaves",
            table.leaves.len()
        );
        agree_with_gauss_legendre(&c, &ts, &table);
    }

    fn agree_with_gauss_legendre(c: &dyn Curve, ts: &[f64], table: &ArcLengthTable) {
        let far = Instant::now() + std::time::Duration::from_secs(60);
        // The independent reference: adaptive 8-point Gauss-Legendre per segment.
        let before: Vec<f64> = (0..ts.len())
            .scan(0.0, |acc, i| {
                let here = *acc;
                if i + 1 < ts.len() {
                    *acc += piece_length(c, i, ts[i], ts[i + 1], far).unwrap();
                }
                Some(here)
            })
            .collect();
        let reference = |t: f64| {
            let i = ts.partition_point(|&k| k <= t).clamp(1, ts.len() - 1) - 1;
            before[i] + piece_length(c, i, ts[i], t, far).unwrap()
        };
        let total = before[ts.len() - 1];
        assert!((table.length() - total).abs() <= 1e-13 * total);
        let (mut c1, mut c2) = (0, 0);
        for k in 0..=2000 {
            let s = total * k as f64 / 2000.0;
            let t = table.parameter_at(c, s, &mut c1);
            assert!(
                (reference(t) - s).abs() <= 1e-12 * total,
                "s {s}: t {t} is at {}",
                reference(t)
            );
            let tk = 7.0 * k as f64 / 2000.0;
            assert!((table.distance_at(c, tk, &mut c2) - reference(tk)).abs() <= 1e-12 * total);
        }
    }

    #[test]
    fn far_from_zero_rounding_does_not_halve_leaves() {
        // The parabola over t in [10000, 10000.25], evaluated at t: its
        // nodes round to t's grid (ulp 1.8e-12, 1.5e-11 of a leaf's half),
        // which puts about 1e-12 of noise into each leaf's series: below
        // SPEED_TOLERANCE, above the inverse series' TOLERANCE, where
        // halving cannot remove it (without the allowance no leaf would
        // keep its inverse). It must cost no more than [0, 0.25].
        let far = Instant::now() + std::time::Duration::from_secs(60);
        let near = ArcLengthTable::new(&parabola_over([0.0, 0.25]), far, usize::MAX).unwrap();
        let c = InT(parabola_over([10000.0, 10000.25]));
        let table = ArcLengthTable::new(&c, far, usize::MAX).unwrap();
        // (No more leaves: the rounding allowance may accept one sooner.)
        assert!(table.leaves.len() <= near.leaves.len());
        assert!(
            table
                .leaves
                .iter()
                .all(|l| l.gauss.is_none() && l.inverse > 0)
        );
        // Each node is off by at most 2.3e-16 * 10000 / (0.25 / 2) = 1.8e-11
        // of the domain in u: the length by at most that times the speed's
        // relative slope (below 2 on the parabola), so 1e-10 bounds it.
        let exact = parabola_distance(1.0);
        let length = table.length();
        assert!(
            (length - exact).abs() <= 1e-10 * exact,
            "{length} vs {exact}"
        );
        let mut cursor = 0;
        for k in 0..=10 {
            let u = k as f64 / 10.0;
            let t = table.parameter_at(&c, parabola_distance(u), &mut cursor);
            // t to within a few of its ulps (1.8e-12) plus the length's 1e-10.
            assert!((t - (10000.0 + 0.25 * u)).abs() <= 1e-10, "{t} at u = {u}");
        }
    }

    #[test]
    fn times_in_unix_seconds_cost_and_measure_as_times_near_zero() {
        // Keys one second apart from t0 = 1.7e9 (an ulp of t there is
        // 2.4e-7, 4.8e-7 of a segment's half), and the same keys from 0:
        // the segments are the same polynomials in their own variable, and
        // the table evaluates them at offsets from their starts, so it is
        // the same table, to the bit. (Evaluated at t itself, the far
        // table's length was 1.9e-11 off, and it took 5 times as long.)
        use crate::curve::cubic_spline::{BoundaryCondition, cubic_spline};
        let far = Instant::now() + std::time::Duration::from_secs(60);
        let spline = |t0: f64| {
            let t: Vec<f64> = (0..200).map(|i| t0 + i as f64).collect();
            let v: Vec<super::super::Point> = (0..200)
                .map(|i| {
                    let x = 0.1 * i as f64;
                    [5.0 * x.sin(), 3.0 * (0.7 * x).cos(), 0.01 * i as f64, 0.0]
                })
                .collect();
            cubic_spline(&t, &v, 3, BoundaryCondition::Natural)
        };
        let (near, epoch) = (spline(0.0), spline(1.7e9));
        let (a, b) = (
            ArcLengthTable::new(&near, far, usize::MAX).unwrap(),
            ArcLengthTable::new(&epoch, far, usize::MAX).unwrap(),
        );
        assert_eq!(a.length().to_bits(), b.length().to_bits());
        assert_eq!(a.leaves.len(), b.leaves.len());
        assert!(b.leaves.iter().all(|l| l.gauss.is_none()));
        // A Bezier piece likewise (the parabola over [t0, t0 + 0.25]).
        let (a, b) = (
            ArcLengthTable::new(&parabola_over([0.0, 0.25]), far, usize::MAX).unwrap(),
            ArcLengthTable::new(&parabola_over([1.7e9, 1.7e9 + 0.25]), far, usize::MAX).unwrap(),
        );
        assert_eq!(a.length().to_bits(), b.length().to_bits());
        let exact = parabola_distance(1.0);
        assert!((b.length() - exact).abs() <= 1e-13 * exact);
        // A 1-D spline turning between every pair of keys, whose corners
        // adaptive Gauss-Legendre resolves: its nodes are offsets too. (Its
        // halvings' midpoints still round to t's grid, so the two tables
        // differ a little; in t the lengths were 4.7e-9 apart.)
        let turning = |t0: f64| {
            let t: Vec<f64> = (0..400).map(|i| t0 + i as f64).collect();
            let v: Vec<super::super::Point> = (0..400)
                .map(|i| [(-1f64).powi(i) * (1.0 + 0.01 * i as f64), 0.0, 0.0, 0.0])
                .collect();
            let c = cubic_spline(&t, &v, 1, BoundaryCondition::Natural);
            ArcLengthTable::new(&c, far, usize::MAX).unwrap().length()
        };
        let (a, b) = (turning(0.0), turning(1.7e9));
        assert!((a - b).abs() <= 1e-12 * a, "{a} vs {b}");
    }

    #[test]
    fn far_from_zero_turns_are_resolved() {
        // A 1-D spline that turns between every pair of keys (its speed
        // |x'| has a corner at each turn, which Gauss-Legendre resolves
        // by halving), keyed 0.1 apart from t0. At t0 = 1e6 the nodes
        // round by up to 1.2e-10, and without the rounding allowance every
        // piece was halved until the leaves ran out: turns left for last
        // went unresolved and the length was off by 5.5e-5.
        use crate::curve::cubic_spline::{BoundaryCondition, cubic_spline};
        let table = |t0: f64| {
            let t: Vec<f64> = (0..60).map(|i| t0 + 0.1 * i as f64).collect();
            let v: Vec<super::super::Point> = (0..60)
                .map(|i| [(-1f64).powi(i) * (1.0 + 0.1 * i as f64), 0.0, 0.0, 0.0])
                .collect();
            // Evaluated at t (the allowance's case; a spline itself now
            // takes offsets, `times_in_unix_seconds_...` below).
            let c = InT(cubic_spline(&t, &v, 1, BoundaryCondition::Natural));
            let far = Instant::now() + std::time::Duration::from_secs(60);
            ArcLengthTable::new(&c, far, usize::MAX).unwrap()
        };
        let (near, far) = (table(0.0), table(1e6));
        // Keys 1e6 + 0.1 i round by up to 5.8e-11: the two curves differ
        // by about 1e-9 of a segment, and so may their lengths.
        let (a, b) = (near.length(), far.length());
        assert!((a - b).abs() <= 1e-8 * a, "{a} vs {b}");
        // And the far table needs no more leaves than a few times the near's.
        assert!(
            far.leaves.len() <= 4 * near.leaves.len(),
            "{} vs {}",
            far.leaves.len(),
            near.leaves.len()
        );
    }

    #[test]
    fn a_turn_close_to_an_end_is_not_missed() {
        // y(u) = u^2 / 2 - 0.995 u turns at u = 0.995, past every
        // Gauss node of [0, 1] and of its halves: L = 0.995^2/2 + 0.005^2/2,
        // not |y(1) - y(0)| = 0.495.
        let c = BezierSpline::single(
            vec![
                [0.0, 0.0, 0.0, 0.0],
                [-0.4975, 0.0, 0.0, 0.0],
                [-0.495, 0.0, 0.0, 0.0],
            ],
            1,
            [0.0, 1.0],
        );
        let far = Instant::now() + std::time::Duration::from_secs(60);
        let table = ArcLengthTable::new(&c, far, usize::MAX).unwrap();
        let exact = 0.5 * (0.995f64.powi(2) + 0.005f64.powi(2));
        assert!(
            (table.length() - exact).abs() <= 1e-13 * exact,
            "{} vs {exact}",
            table.length()
        );
        let far = Instant::now() + std::time::Duration::from_secs(60);
        assert!((piece_length(&c, 0, 0.0, 1.0, far).unwrap() - exact).abs() <= 1e-13 * exact);
    }

    /// x = u, y = u^2 on [0, 1].
    fn parabola() -> BezierSpline {
        parabola_over([0.0, 1.0])
    }

    /// The same parabola with its parameter u mapped onto `domain`.
    fn parabola_over(domain: [f64; 2]) -> BezierSpline {
        BezierSpline::single(
            vec![
                [0.0, 0.0, 0.0, 0.0],
                [0.5, 0.0, 0.0, 0.0],
                [1.0, 1.0, 0.0, 0.0],
            ],
            2,
            domain,
        )
    }

    /// The parabola's length from u = 0 to u, in closed form.
    fn parabola_distance(u: f64) -> f64 {
        (u * (1.0 + 4.0 * u * u).sqrt() + (2.0 * u).asinh() / 2.0) / 2.0
    }

    #[test]
    fn leaf_inverse_from_hermite_guesses() {
        let (c, s_of) = (parabola(), parabola_distance);
        let cos = cosines();
        let mut set = SampleSet::default();
        let mut out = [0.0; PER_LEAF];
        // A quarter of it, which one leaf of 17 points integrates to 1e-13.
        let (half, mid) = (0.125, 0.125);
        let (length, terms, ..) =
            leaf_series(&c, 0, (0.0, 0.25), f64::INFINITY, &cos, &mut set, &mut out);
        assert!(terms > 0, "{length} {terms}");
        assert!((length - s_of(0.25)).abs() <= 1e-13 * length);
        let offsets: [f64; DEGREE + 1] = std::array::from_fn(|j| mid + half * cos[j][1]);
        let mut f = [0.0; DEGREE + 1];
        c.speeds_at_offsets(0, &offsets, &mut set, &mut f);
        let (speed_c, integral) = (&out[..=DEGREE], &out[DEGREE + 1..2 * DEGREE + 3]);
        let targets: [f64; LANES] =
            std::array::from_fn(|l| 0.5 * (cos[DEGREE - 1 - l][1] + 1.0) * length);
        let guesses = LobattoInverse::new(&f, integral, half, &cos).guesses(&targets);
        let mut x = guesses;
        let eval = |x: &[f64; LANES]| {
            let s = clenshaw_lanes(integral, *x);
            (s, clenshaw_lanes(speed_c, *x).map(|v| half * v))
        };
        let curvature = curvature_bound(integral);
        solve_lanes(eval, curvature, &targets, &mut x, 1e-15 * length);
        for l in 0..LANES {
            // The guess is a cubic through points 0.2 apart or less (in x):
            // within 1e-5 of the root, one Newton step from it.
            assert!(
                (guesses[l] - x[l]).abs() < 1e-5,
                "{} vs {}",
                guesses[l],
                x[l]
            );
            let u = mid + half * x[l];
            assert!((s_of(u) - targets[l]).abs() <= 1e-14 * length, "lane {l}");
        }
    }

    #[test]
    fn parabola_length_and_inverse() {
        // L = (2 sqrt 5 + asinh 2) / 4.
        let c = parabola();
        let far = Instant::now() + std::time::Duration::from_secs(60);
        for inversions in [usize::MAX, 0] {
            let table = ArcLengthTable::new(&c, far, inversions).unwrap();
            let exact = (2.0 * 5f64.sqrt() + 2f64.asinh()) / 4.0;
            assert!((table.length() - exact).abs() <= 1e-13 * exact);
            let s_of = parabola_distance;
            let mut cursor = 0;
            for k in 0..=10 {
                let x = k as f64 / 10.0;
                let t = table.parameter_at(&c, s_of(x), &mut cursor);
                assert!((t - x).abs() < 1e-12, "{inversions}: {t} vs {x}");
                let mut c2 = 0;
                assert!((table.distance_at(&c, x, &mut c2) - s_of(x)).abs() < 1e-13);
            }
        }
    }
}
