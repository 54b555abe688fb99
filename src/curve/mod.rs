//! The mathematics of interpolation: curves, their segments and how to sample them.
//!
//! Nothing here knows about HTTP, and nothing here reads or writes JSON. A
//! few plain enums of options (ends, boundary conditions, extrapolation, the
//! variable, rotation methods) and the `extrema::Extremum` record also
//! derive serde's (and schemars') traits, on a `derive` line of their own,
//! so that the wire types in `crate::api` hold them as they are instead of
//! a mirror mapped by hand; nothing else in `curve` uses serde. Every method builds a value that
//! implements [`Curve`]: a sequence of segments over breakpoints
//! `t_0 <= t_1 <= ... <= t_m`, each of which can be evaluated (value, first and
//! second derivative with respect to `t`) and reported as a polynomial.

pub mod animation;
pub mod arc_length;
pub mod banded;
pub mod bernstein;
pub mod bezier;
pub mod bspline;
pub mod catmull_rom;
pub mod composite_bezier;
pub mod cubic_spline;
pub mod dual;
pub mod easing;
pub mod euler;
pub mod exact;
pub mod extrema;
pub mod fit;
pub mod hermite;
pub mod hull;
pub mod keyed;
pub mod kochanek_bartels;
pub mod lagrange;
pub mod linear;
pub mod monotone;
pub mod nearest;
pub mod piecewise;
pub mod poly;
pub mod quadratic;
pub mod rig;
pub mod roots;
pub mod rotation;
pub mod rotation_spline;
pub mod sampling;
pub mod search;
pub mod smoothing;
pub mod solve;
pub mod step;
pub mod transform;
pub mod tridiagonal;

pub use piecewise::PiecewisePolynomial;
pub use sampling::SampleSet;

/// The largest dimension a curve value may have.
pub const MAX_DIM: usize = 4;

/// A point of dimension 1 to [`MAX_DIM`], stored inline (no allocation).
pub type Point = [f64; MAX_DIM];

/// Value and derivatives with respect to `t` at one parameter, for each dimension.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Jet {
    pub value: Point,
    pub d1: Point,
    pub d2: Point,
}

/// How many derivatives an evaluation must compute.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum Order {
    Value = 0,
    First = 1,
    Second = 2,
}

/// The variable in which a segment's polynomial is written.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[derive(serde::Deserialize, serde::Serialize, schemars::JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum Variable {
    /// `u = (t - t0) / (t1 - t0)`, in [0, 1] on the segment.
    #[default]
    Local,
    /// `x = t - t0` (scipy's `PPoly` convention).
    Shifted,
    /// `t` itself (textbook worked examples).
    Global,
}

/// What a segment is, for `/v1/coefficients`.
#[derive(Debug, Clone, PartialEq)]
pub enum SegmentForm {
    /// A polynomial in t ([`Curve::polynomial`], [`Curve::bernstein`]).
    Polynomial,
    /// A cubic Bezier in (time, value): per dimension its four control
    /// times; the control values are [`Curve::bernstein`].
    TimeValueBezier(Vec<[f64; 4]>),
    /// Not a polynomial; why, as the end of a sentence that starts with the
    /// segment.
    Other(String),
}

/// A point of a segment where its speed is not smooth ([`Curve::rough_points`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RoughPoint {
    /// Offset from the segment's start, in `[0, duration]`.
    pub offset: f64,
    /// The speed is infinite there, as `1 / sqrt(distance)` (a vertical
    /// tangent: circ's ends); otherwise a derivative jumps (bounce's
    /// contacts, elastic's blend, the middle of an in-out easing).
    pub infinite: bool,
}

/// A curve made of segments over increasing breakpoints.
///
/// Segment `i` spans `[breaks[i], breaks[i + 1]]`. A curve with a single key
/// has the two equal breakpoints `[t0, t0]` and one constant segment.
pub trait Curve: Send + Sync {
    /// Number of coordinates of each value (1 to [`MAX_DIM`]).
    fn dimension(&self) -> usize;

    /// The breakpoints; there are `breaks().len() - 1 >= 1` segments.
    fn breaks(&self) -> &[f64];

    /// The method's nominal polynomial degree on each segment.
    fn degree(&self) -> usize;

    /// The polynomial degree of segment `segment` (the nominal one unless
    /// the method's segments differ).
    fn segment_degree(&self, segment: usize) -> usize {
        let _ = segment;
        self.degree()
    }

    /// What segment `segment` is, for `/v1/coefficients`: a polynomial in
    /// `t` unless the method says otherwise.
    fn form(&self, segment: usize) -> SegmentForm {
        let _ = segment;
        SegmentForm::Polynomial
    }

    /// Evaluates segment `segment` at `t` (which may lie outside the segment:
    /// that continues its polynomial piece, as `extrapolate: "extend"` needs).
    /// Derivatives are with respect to `t` and computed up to `order`; the
    /// others are left at 0.
    fn evaluate(&self, segment: usize, t: f64, order: Order) -> Jet;

    /// Evaluates segment `segment` at every parameter of `ts` (each inside
    /// the segment), appending the rows to `out`'s columns up to `order`:
    /// the same numbers as [`Curve::evaluate`] at each, bit for bit. The
    /// default calls it per parameter; a method with a tighter loop (the
    /// piecewise polynomial's Horner sums) overrides it.
    fn evaluate_run(&self, segment: usize, ts: &[f64], order: Order, out: &mut SampleSet) {
        sampling::evaluate_run_by_points(self, segment, ts, order, out);
    }

    /// [`Curve::evaluate_run`] at `t = breaks[segment] + offset` for each of
    /// `offsets` (each inside the segment, or beyond it on the extended
    /// piece). A curve that can evaluates the offset without forming `t`:
    /// far from t = 0, t's grid is coarse (an ulp of 1.7e9, a time in Unix
    /// seconds, is 2.4e-7), and the offset keeps the digits that `t` would
    /// round away. Returns the largest magnitude, in t's units, of the
    /// parameters it computed with (what its rounding is relative to: the
    /// offsets themselves at best). The default forms `t`, and returns the
    /// largest `|t|` or `|offset|` (the offsets' own rounding, and t's).
    fn evaluate_run_at_offsets(
        &self,
        segment: usize,
        offsets: &[f64],
        order: Order,
        out: &mut SampleSet,
    ) -> f64 {
        let start = self.breaks()[segment];
        let mut ts = [0.0; 32];
        let mut scale = 0.0_f64;
        for chunk in offsets.chunks(ts.len()) {
            for (t, offset) in ts.iter_mut().zip(chunk) {
                *t = start + offset;
                scale = scale.max(t.abs()).max(offset.abs());
            }
            self.evaluate_run(segment, &ts[..chunk.len()], order, out);
        }
        scale
    }

    /// The speed `|C'(t)|` at `t = breaks[segment] + offset` for each of
    /// `offsets`, into `out` (as long): the Euclidean norms of
    /// [`Curve::evaluate_run_at_offsets`]'s first derivatives, summed in
    /// the order of the dimensions, bit for bit; `scratch` holds them.
    /// Returns what that returns. A curve whose derivatives cost less alone
    /// (the piecewise polynomial's) overrides it: arc length's tables
    /// evaluate nothing else.
    fn speeds_at_offsets(
        &self,
        segment: usize,
        offsets: &[f64],
        scratch: &mut SampleSet,
        out: &mut [f64],
    ) -> f64 {
        scratch.dim = self.dimension();
        scratch.values.clear();
        scratch.d1.clear();
        let scale = self.evaluate_run_at_offsets(segment, offsets, Order::First, scratch);
        for (o, d) in out
            .iter_mut()
            .zip(scratch.d1.chunks_exact(scratch.dim.max(1)))
        {
            *o = norm(d);
        }
        scale
    }

    /// The polynomial of segment `segment` in the local variable `u`, one
    /// vector per dimension, lowest power first, of length
    /// `segment_degree(segment) + 1` (for a [`SegmentForm::Polynomial`]).
    fn local_polynomial(&self, segment: usize) -> Vec<Vec<f64>>;

    /// The polynomial of a segment in `variable`, lowest power first.
    /// The default rewrites [`Curve::local_polynomial`]; a method whose
    /// natural form is more accurate in another variable overrides it.
    fn polynomial(&self, segment: usize, variable: Variable) -> Vec<Vec<f64>> {
        let b = self.breaks();
        let (t0, t1) = (b[segment], b[segment + 1]);
        self.local_polynomial(segment)
            .into_iter()
            .map(|c| poly::change_variable(&c, t0, t1 - t0, variable))
            .collect()
    }

    /// The segment's Bezier control values `P0..Pn` in the local variable,
    /// one vector per dimension.
    fn bernstein(&self, segment: usize) -> Vec<Vec<f64>> {
        self.local_polynomial(segment)
            .iter()
            .map(|c| poly::monomial_to_bernstein(c))
            .collect()
    }

    /// The control values `/v1/coefficients` reports: [`Curve::bernstein`],
    /// or what a method computes more exactly than its queries need
    /// (Lagrange: each the f64 nearest to the exact value).
    fn reported_bernstein(&self, segment: usize) -> Vec<Vec<f64>> {
        self.bernstein(segment)
    }

    /// The control values of the segment on the part `[a, b]` of its local
    /// variable, rescaled to [0, 1]. By default [`Curve::bernstein`]
    /// clipped by de Casteljau; a curve that can compute them on the part
    /// directly, more accurately, does (Lagrange).
    fn bernstein_on(&self, segment: usize, [a, b]: [f64; 2]) -> Vec<Vec<f64>> {
        self.bernstein(segment)
            .iter()
            .map(|row| bernstein::clip(row, a, b))
            .collect()
    }

    /// Where in its local variable (interior, increasing) root finding on
    /// the segment should cut it into parts ([`Curve::bernstein_on`]): a
    /// high-degree polynomial's control values over the whole segment can
    /// exceed its values by many orders, and the roots drown in their
    /// rounding. None by default.
    fn conditioning_cuts(&self, segment: usize) -> Vec<f64> {
        let _ = segment;
        Vec::new()
    }

    /// The weights of the segment's control values when the curve is
    /// rational (NURBS: the piece is `sum w_k P_k B_k / sum w_k B_k`, with
    /// [`Curve::bernstein`] the `P_k`); `None` for a polynomial piece.
    fn bernstein_weights(&self, _segment: usize) -> Option<Vec<f64>> {
        None
    }

    /// The domain `[t_first, t_last]`.
    fn domain(&self) -> [f64; 2] {
        let b = self.breaks();
        [b[0], b[b.len() - 1]]
    }

    /// Number of segments.
    fn segment_count(&self) -> usize {
        self.breaks().len() - 1
    }

    /// The value a sample clamped from before the domain holds, where it is
    /// not the value at the start: a CSS `steps` key with jump-start at the
    /// first key shows its own value before the animation (CSS Easing
    /// Level 1's before flag) and its first step from its own time on.
    fn held_before_start(&self) -> Option<Point> {
        None
    }

    /// dP/dt before the start and after the end, for a curve that
    /// `extrapolate: "extend"` continues linearly from its end values rather
    /// than by its end pieces. None by default (the pieces continue).
    fn linear_ends(&self) -> Option<[Point; 2]> {
        None
    }

    /// Where segment `segment`'s speed is not smooth, by increasing offset:
    /// arc length integrates between them. None by default (polynomials).
    fn rough_points(&self, segment: usize) -> Vec<RoughPoint> {
        let _ = segment;
        Vec::new()
    }

    /// The rough work of one evaluation with both derivatives, in
    /// multiply-adds: what sampling and quadrature budgets count. Horner on
    /// each dimension by default; de Casteljau and de Boor, quadratic in
    /// their degree, say more.
    fn cost(&self) -> f64 {
        (3 * (self.degree() + 1) * self.dimension()) as f64
    }
}

/// The Euclidean distance of the first `dim` coordinates, without overflow
/// or underflow ([`norm`]).
pub fn distance(a: &Point, b: &Point, dim: usize) -> f64 {
    let mut difference = [0.0; MAX_DIM];
    for d in 0..dim {
        difference[d] = a[d] - b[d];
    }
    norm(&difference[..dim])
}

/// The Euclidean length of `v`, its squares summed in order (the one sum
/// that speeds use, so that a speed is the same number however it was
/// evaluated). Where that sum over- or underflows (components beyond 1e154
/// or below 1e-146), the components are divided by the largest first, as
/// `hypot` does, so lengths hold from 1e-300 to 1e300.
pub fn norm(v: &[f64]) -> f64 {
    let plain = v.iter().map(|x| x * x).sum::<f64>();
    if squares_are_exact(plain) {
        return plain.sqrt();
    }
    let largest = largest_magnitude(v);
    if largest == 0.0 || !largest.is_finite() {
        return largest;
    }
    largest
        * v.iter()
            .map(|x| (x / largest) * (x / largest))
            .sum::<f64>()
            .sqrt()
}

/// Whether a sum of squares is finite and far enough above the subnormals
/// that its square root is the length to the last bit or so ([`norm`]).
#[inline(always)]
pub fn squares_are_exact(sum: f64) -> bool {
    sum.is_finite() && sum >= f64::MIN_POSITIVE / f64::EPSILON
}

/// The largest `|x|` of `xs` (0 for none): a series' or a polygon's
/// scale, or the magnitude a run of parameters was computed at
/// ([`Curve::evaluate_run_at_offsets`]).
pub fn largest_magnitude(xs: &[f64]) -> f64 {
    xs.iter().fold(0.0, |m: f64, x| m.max(x.abs()))
}

/// The work one request may ask for, in the units of [`Curve::cost`]
/// (about a few seconds of one core): samples times the cost of an
/// evaluation, and the quadrature of arc length, are held to it before
/// they start.
pub const WORK_BUDGET: f64 = 4e9;
