//! B-splines and NURBS (course notes, "B-splines"): `C(x) = sum_i N_{i,p}(x) P_i`
//! over a knot vector; rational curves (weights) in homogeneous coordinates
//! `(w P, w)` and projected. A point is evaluated from the span's nonzero
//! basis functions (Cox–de Boor's triangle, The NURBS Book A2.2), whose
//! columns of degree p - 1 and p - 2 are the bases that the derivative
//! curves' control points `Q_i = p (P_{i+1} - P_i) / (u_{i+p+1} - u_{i+1})`
//! need (A3.3's derivative control points, evaluated as in A3.4): one
//! triangle per sample whatever the order. Each knot span is a polynomial
//! piece (for NURBS a rational one) whose Bezier control points are the
//! blossom values `f(u_k^(p-j), u_{k+1}^j)`, by de Boor's algorithm.

use super::{Curve, Jet, MAX_DIM, Order, Point, SampleSet, poly};

/// Homogeneous control point: up to 4 coordinates, then the weight.
type Homogeneous = [f64; MAX_DIM + 1];

/// A named knot vector: clamped or uniform.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[derive(serde::Deserialize, serde::Serialize, schemars::JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum KnotRule {
    /// p + 1 equal knots at each end: the curve starts and ends at the end points.
    Clamped,
    /// Evenly spaced knots; the curve lives on their inner span.
    Uniform,
}

/// A non-decreasing knot vector for `n` control points of degree `p`
/// (`n + p + 1` knots); the curve lives on `[knots[p], knots[n]]`.
#[derive(Debug, Clone, PartialEq)]
pub struct KnotVector {
    pub knots: Vec<f64>,
    pub degree: usize,
}

impl KnotVector {
    /// p + 1 zeros, `i / (n - p)` for i = 1..n-p-1, p + 1 ones.
    pub fn clamped(n: usize, p: usize) -> Self {
        let mut knots = vec![0.0; p + 1];
        knots.extend((1..n - p).map(|i| i as f64 / (n - p) as f64));
        knots.extend(std::iter::repeat_n(1.0, p + 1));
        Self { knots, degree: p }
    }

    /// `(i - p) / (n - p)` for i = 0..n+p: the inner span is [0, 1].
    pub fn uniform(n: usize, p: usize) -> Self {
        let knots = (0..=n + p)
            .map(|i| (i as f64 - p as f64) / (n - p) as f64)
            .collect();
        Self { knots, degree: p }
    }

    /// Number of control points it serves.
    pub fn points(&self) -> usize {
        self.knots.len() - self.degree - 1
    }

    /// `[knots[p], knots[n]]`.
    pub fn domain(&self) -> [f64; 2] {
        [self.knots[self.degree], self.knots[self.points()]]
    }

    /// Indices k of the non-empty spans `[knots[k], knots[k+1])` inside the domain.
    pub fn spans(&self) -> Vec<usize> {
        (self.degree..self.points())
            .filter(|&k| self.knots[k] < self.knots[k + 1])
            .collect()
    }
}

/// A (possibly rational) B-spline curve, parameterised by t over `[a, b]`
/// mapped linearly onto the knot domain.
#[derive(Debug, Clone)]
pub struct BSplineCurve {
    breaks: Vec<f64>,
    /// Knot span of each segment.
    spans: Vec<usize>,
    knots: Vec<f64>,
    degree: usize,
    dim: usize,
    rational: bool,
    control: Vec<Homogeneous>,
    /// Control points of the first and second derivative curves (homogeneous).
    first: Vec<Homogeneous>,
    second: Vec<Homogeneous>,
    /// `dx/dt` of the map from t to the knot parameter.
    scale: f64,
    x0: f64,
    t0: f64,
}

/// Control points of the derivative curve (degree p - 1 on `knots[1..m-1]`):
/// `Q_i = p (P_{i+1} - P_i) / (u_{i+p+1} - u_{i+1})`, 0 where that span is empty.
fn derivative_points(control: &[Homogeneous], knots: &[f64], p: usize) -> Vec<Homogeneous> {
    control
        .windows(2)
        .enumerate()
        .map(|(i, w)| {
            let span = knots[i + p + 1] - knots[i + 1];
            let mut q = [0.0; MAX_DIM + 1];
            if span > 0.0 {
                for (k, qk) in q.iter_mut().enumerate() {
                    *qk = p as f64 * (w[1][k] - w[0][k]) / span;
                }
            }
            q
        })
        .collect()
}

/// de Boor's algorithm on span k, with level r evaluated at `args[r - 1]`
/// (all equal: the curve point; distinct: the blossom).
fn de_boor(
    control: &[Homogeneous],
    knots: &[f64],
    p: usize,
    k: usize,
    args: &[f64],
) -> Homogeneous {
    // Cubics and below (most curves) work in 4 rows, not 11: the rows are
    // set up on every call, per sample and derivative.
    let span = (control, knots, p, k);
    if p <= 3 {
        de_boor_rows::<4>(span, args)
    } else {
        de_boor_rows::<11>(span, args)
    }
}

/// [`de_boor`]'s control points, knots, degree and span.
type Span<'a> = (&'a [Homogeneous], &'a [f64], usize, usize);

/// [`de_boor`] with `N > p` rows of working space.
#[inline]
fn de_boor_rows<const N: usize>((control, knots, p, k): Span, args: &[f64]) -> Homogeneous {
    let mut d = [[0.0; MAX_DIM + 1]; N];
    for (j, dj) in d.iter_mut().enumerate().take(p + 1) {
        *dj = control[j + k - p];
    }
    for r in 1..=p {
        let x = args[r - 1];
        for j in (r..=p).rev() {
            let lo = knots[j + k - p];
            let hi = knots[j + 1 + k - r];
            let alpha = if hi > lo { (x - lo) / (hi - lo) } else { 0.0 };
            for c in 0..=MAX_DIM {
                d[j][c] = (1.0 - alpha) * d[j - 1][c] + alpha * d[j][c];
            }
        }
    }
    d[p]
}

impl BSplineCurve {
    /// `points` control points (positions), optional positive `weights`,
    /// the knot vector, and the t-domain `[a, b]` onto which the knot domain maps.
    pub fn new(
        points: &[Point],
        weights: Option<&[f64]>,
        dim: usize,
        knots: KnotVector,
        t_domain: [f64; 2],
    ) -> Self {
        let p = knots.degree;
        let control: Vec<Homogeneous> = points
            .iter()
            .enumerate()
            .map(|(i, pt)| {
                let w = weights.map_or(1.0, |w| w[i]);
                let mut h = [0.0; MAX_DIM + 1];
                for d in 0..dim {
                    h[d] = w * pt[d];
                }
                h[MAX_DIM] = w;
                h
            })
            .collect();
        let first = if p >= 1 {
            derivative_points(&control, &knots.knots, p)
        } else {
            Vec::new()
        };
        let second = if p >= 2 {
            derivative_points(&first, &knots.knots[1..knots.knots.len() - 1], p - 1)
        } else {
            Vec::new()
        };
        let [x0, x1] = knots.domain();
        let [a, b] = t_domain;
        let scale = (x1 - x0) / (b - a);
        let spans = knots.spans();
        let mut breaks: Vec<f64> = spans
            .iter()
            .map(|&k| a + (knots.knots[k] - x0) / scale)
            .collect();
        breaks.push(b);
        if let Some(first) = breaks.first_mut() {
            *first = a;
        }
        Self {
            breaks,
            spans,
            knots: knots.knots,
            degree: p,
            dim,
            rational: weights.is_some(),
            control,
            first,
            second,
            scale,
            x0,
            t0: a,
        }
    }

    /// Whether weights make it rational (then its pieces are not polynomials).
    pub fn is_rational(&self) -> bool {
        self.rational
    }

    /// The homogeneous Bezier control points of segment `segment`'s span
    /// `[u_k, u_{k+1}]`: the blossom values `f(u_k^(p-j), u_{k+1}^j)`.
    fn span_bezier(&self, segment: usize) -> Vec<Homogeneous> {
        let k = self.spans[segment];
        let p = self.degree;
        let (lo, hi) = (self.knots[k], self.knots[k + 1]);
        (0..=p)
            .map(|j| {
                let mut args = [hi; 10];
                args[..p - j].fill(lo);
                de_boor(&self.control, &self.knots, p, k, &args[..p.max(1)])
            })
            .collect()
    }

    /// `sum_r N[r] points[k - p + r]` over the `degree + 1` basis functions
    /// `N` on span k (a row of [`basis_triangle`]), in the coordinates that
    /// count: the curve's, and the weight if it is rational.
    #[inline(always)]
    fn combine(&self, points: &[Homogeneous], basis: &[f64], k: usize) -> Homogeneous {
        let first = k - self.degree;
        let mut h = [0.0; MAX_DIM + 1];
        for (n, point) in basis.iter().zip(&points[first..]) {
            for d in 0..self.dim {
                h[d] += n * point[d];
            }
            if self.rational {
                h[MAX_DIM] += n * point[MAX_DIM];
            }
        }
        h
    }

    /// The numerator `A = sum N_i w_i P_i`, the weight `w = sum N_i w_i`
    /// (1 for a non-rational curve) and their x-derivatives up to `order`,
    /// from one basis triangle with `N > degree` rows.
    #[inline(always)]
    fn homogeneous<const N: usize>(
        &self,
        p: usize,
        k: usize,
        x: f64,
        order: Order,
    ) -> [Homogeneous; 3] {
        debug_assert_eq!(p, self.degree);
        let triangle = basis_triangle::<N>(&self.knots, p, k, x);
        let row = |degree: usize| -> [f64; N] { std::array::from_fn(|r| triangle[r][degree]) };
        let mut a = [
            self.combine(&self.control, &row(p)[..=p], k),
            [0.0; MAX_DIM + 1],
            [0.0; MAX_DIM + 1],
        ];
        if !self.rational {
            a[0][MAX_DIM] = 1.0;
        }
        if order >= Order::First && p >= 1 {
            a[1] = self.combine(&self.first, &row(p - 1)[..p], k);
        }
        if order == Order::Second && p >= 2 {
            a[2] = self.combine(&self.second, &row(p - 2)[..p - 1], k);
        }
        a
    }

    /// Segment `segment` at knot parameter `x` (its span's polynomial
    /// continued outside it).
    fn evaluate_knot(&self, segment: usize, x: f64, order: Order) -> Jet {
        let k = self.spans[segment];
        // Cubics (most curves) with their degree known to the compiler, so
        // that the triangle's loops unroll; the others in as few rows.
        let [a, a1, a2] = match self.degree {
            3 => self.homogeneous::<4>(3, k, x, order),
            p @ 0..=2 => self.homogeneous::<4>(p, k, x, order),
            p => self.homogeneous::<11>(p, k, x, order),
        };
        let w = a[MAX_DIM];
        let mut jet = Jet::default();
        for d in 0..self.dim {
            jet.value[d] = a[d] / w;
        }
        if order >= Order::First {
            // Quotient rule on C = A / w: C' = (A' - w' C) / w,
            // C'' = (A'' - 2 w' C' - w'' C) / w; then d/dt = scale d/dx.
            let (w1, w2) = (a1[MAX_DIM], a2[MAX_DIM]);
            for d in 0..self.dim {
                let c1 = (a1[d] - w1 * jet.value[d]) / w;
                jet.d1[d] = c1 * self.scale;
                if order == Order::Second {
                    let c2 = (a2[d] - 2.0 * w1 * c1 - w2 * jet.value[d]) / w;
                    jet.d2[d] = c2 * self.scale * self.scale;
                }
            }
        }
        jet
    }
}

/// The nonzero B-spline basis functions on span k (`u_k <= x < u_{k+1}`,
/// or its polynomial continuation outside) of every degree up to p, by
/// Cox–de Boor's recurrence (The NURBS Book, A2.2, its whole triangle kept
/// as A2.3 does): `[r][j]` is `N_{k-j+r, j}(x)` for `r <= j`. Each divisor
/// `u_{k+r+1} - u_{k+1-j+r}` contains the span, so it is positive.
#[inline(always)]
fn basis_triangle<const N: usize>(knots: &[f64], p: usize, k: usize, x: f64) -> [[f64; N]; N] {
    let mut n = [[0.0; N]; N];
    let (mut left, mut right) = ([0.0; N], [0.0; N]);
    n[0][0] = 1.0;
    for j in 1..=p {
        left[j] = x - knots[k + 1 - j];
        right[j] = knots[k + j] - x;
        let mut saved = 0.0;
        for r in 0..j {
            let temp = n[r][j - 1] / (knots[k + r + 1] - knots[k + 1 - j + r]);
            n[r][j] = saved + right[r + 1] * temp;
            saved = left[j - r] * temp;
        }
        n[j][j] = saved;
    }
    n
}

/// The most degree [`nonzero_basis`] serves.
pub const MAX_BASIS_DEGREE: usize = 10;

/// The p + 1 nonzero basis functions `N_{k-p+r, p}(x)`, r = 0..=p, on span
/// k (`u_k <= x < u_{k+1}`), by Cox–de Boor's recurrence (The NURBS Book,
/// A2.2); p at most [`MAX_BASIS_DEGREE`].
pub fn nonzero_basis(knots: &[f64], p: usize, k: usize, x: f64) -> [f64; MAX_BASIS_DEGREE + 1] {
    let triangle = basis_triangle::<{ MAX_BASIS_DEGREE + 1 }>(knots, p, k, x);
    std::array::from_fn(|r| if r <= p { triangle[r][p] } else { 0.0 })
}

impl Curve for BSplineCurve {
    fn dimension(&self) -> usize {
        self.dim
    }

    fn breaks(&self) -> &[f64] {
        &self.breaks
    }

    fn degree(&self) -> usize {
        self.degree
    }

    /// An upper bound of what a sample with derivatives costs: the basis
    /// triangle's p (p + 1) / 2 divisions and (p + 1)^2 products, then
    /// (p + 1) multiply-adds per coordinate and order (counted as they were
    /// for three de Boor passes, 3 (p + 1)^2 per coordinate, which the
    /// work limits were set by).
    fn cost(&self) -> f64 {
        let n = (self.degree + 1) as f64;
        3.0 * n * n * (self.dim + 1) as f64
    }

    fn evaluate(&self, segment: usize, t: f64, order: Order) -> Jet {
        self.evaluate_knot(segment, self.x0 + (t - self.t0) * self.scale, order)
    }

    /// `x = x0 + ((break - t0) + offset) scale`: t is never formed
    /// (`break - t0` is exact when both are within a factor of 2). The
    /// rounding is that of x, whose magnitude in t's units is returned.
    fn evaluate_run_at_offsets(
        &self,
        segment: usize,
        offsets: &[f64],
        order: Order,
        out: &mut SampleSet,
    ) -> f64 {
        let from_t0 = self.breaks[segment] - self.t0;
        let mut largest = 0.0_f64;
        for &offset in offsets {
            let x = self.x0 + (from_t0 + offset) * self.scale;
            largest = largest.max(x.abs());
            let jet = self.evaluate_knot(segment, x, order);
            super::sampling::push_jet(out, &jet, order, None);
        }
        if self.scale > 0.0 {
            largest / self.scale
        } else {
            0.0
        }
    }

    fn local_polynomial(&self, segment: usize) -> Vec<Vec<f64>> {
        self.bernstein(segment)
            .iter()
            .map(|c| poly::bernstein_to_monomial(c))
            .collect()
    }

    /// The span's Bezier control points (of the homogeneous numerator,
    /// projected: exact for non-rational curves, whose weights are all 1).
    fn bernstein(&self, segment: usize) -> Vec<Vec<f64>> {
        let points = self.span_bezier(segment);
        (0..self.dim)
            .map(|d| points.iter().map(|h| h[d] / h[MAX_DIM]).collect())
            .collect()
    }

    /// The weights of the span's rational Bezier form.
    fn bernstein_weights(&self, segment: usize) -> Option<Vec<f64>> {
        self.rational.then(|| {
            self.span_bezier(segment)
                .iter()
                .map(|h| h[MAX_DIM])
                .collect()
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn knot_vectors() {
        assert_eq!(
            KnotVector::clamped(5, 2).knots,
            vec![0.0, 0.0, 0.0, 1.0 / 3.0, 2.0 / 3.0, 1.0, 1.0, 1.0]
        );
        let u = KnotVector::uniform(5, 3);
        assert_eq!(u.knots.len(), 9);
        assert_eq!(u.domain(), [0.0, 1.0]);
        assert_eq!(u.spans(), vec![3, 4]);
    }

    /// The basis triangle against de Boor's algorithm (which the blossoms
    /// still use) on the curve and on its derivative curves: degrees 0 to
    /// 6, clamped, uniform and uneven knots, with and without weights, at
    /// points inside each span and past its ends (the extended piece).
    /// Both are a few roundings of sums of positive terms, so they agree to
    /// 1e-13 of the control points' scale (here 10).
    #[test]
    fn basis_triangle_agrees_with_de_boor() {
        let mut seed = 0x2545_F491_4F6C_DD1Du64;
        let mut unit = move || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            (seed >> 11) as f64 / (1u64 << 53) as f64
        };
        let n = 9;
        for p in 0..=6 {
            let uneven = {
                let mut k = KnotVector::clamped(n, p);
                for x in &mut k.knots[p + 1..n] {
                    *x = (*x + 0.05 * unit()).min(1.0);
                }
                k.knots.sort_by(f64::total_cmp);
                k
            };
            for knots in [KnotVector::clamped(n, p), KnotVector::uniform(n, p), uneven] {
                let pts: Vec<Point> = (0..n)
                    .map(|_| {
                        [
                            10.0 * unit() - 5.0,
                            10.0 * unit() - 5.0,
                            10.0 * unit() - 5.0,
                            0.0,
                        ]
                    })
                    .collect();
                let w: Vec<f64> = (0..n).map(|_| 0.5 + unit()).collect();
                for weights in [None, Some(&w[..])] {
                    let c = BSplineCurve::new(&pts, weights, 3, knots.clone(), [0.0, 2.0]);
                    for (segment, &k) in c.spans.iter().enumerate() {
                        let (lo, hi) = (c.knots[k], c.knots[k + 1]);
                        for j in -2..=12 {
                            let x = lo + (hi - lo) * j as f64 / 10.0;
                            let t = c.t0 + (x - c.x0) / c.scale;
                            let args = [x; 10];
                            let boor = |points: &[Homogeneous], q: usize, shift: usize| {
                                de_boor(points, &c.knots[shift..], q, k - shift, &args)
                            };
                            let want = [
                                boor(&c.control, p, 0),
                                if p >= 1 {
                                    boor(&c.first, p - 1, 1)
                                } else {
                                    [0.0; 5]
                                },
                                if p >= 2 {
                                    boor(&c.second, p - 2, 2)
                                } else {
                                    [0.0; 5]
                                },
                            ];
                            let got = if p <= 3 {
                                c.homogeneous::<4>(p, k, x, Order::Second)
                            } else {
                                c.homogeneous::<11>(p, k, x, Order::Second)
                            };
                            for order in 0..3 {
                                // Derivatives grow by about p / span per order.
                                let scale = 10.0 * ((p + 1) as f64 / (hi - lo)).powi(order as i32);
                                for d in (0..3).chain(weights.map(|_| MAX_DIM)) {
                                    let (g, e) = (got[order][d], want[order][d]);
                                    assert!(
                                        (g - e).abs() <= 1e-13 * scale,
                                        "p {p} span {k} x {x} order {order} coordinate {d}: {g} vs {e}"
                                    );
                                }
                            }
                            // And the projected jet is the same as well.
                            let jet = c.evaluate(segment, t, Order::Value);
                            let w0 = if weights.is_some() {
                                want[0][MAX_DIM]
                            } else {
                                1.0
                            };
                            for d in 0..3 {
                                assert!((jet.value[d] - want[0][d] / w0).abs() <= 1e-12, "p {p}");
                            }
                        }
                    }
                }
            }
        }
    }

    #[test]
    fn uniform_cubic_weights_are_1_4_1() {
        let p = |x: f64| [x, 0.0, 0.0, 0.0];
        let pts = [p(0.0), p(6.0), p(0.0), p(0.0), p(0.0)];
        let c = BSplineCurve::new(&pts, None, 1, KnotVector::uniform(5, 3), [0.0, 1.0]);
        // At the inner knot x = 0.5 (start of span 4) only P1..P3 count: (1 P1 + 4 P2 + 1 P3)/6.
        assert!((c.evaluate(1, 0.5, Order::Value).value[0] - 1.0).abs() < 1e-15);
        assert!((c.evaluate(0, 0.0, Order::Value).value[0] - 4.0).abs() < 1e-15);
    }
}
