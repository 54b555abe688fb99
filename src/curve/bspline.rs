//! B-splines and NURBS (course notes, "B-splines"): `C(x) = sum_i N_{i,p}(x) P_i`
//! over a knot vector, evaluated by de Boor's algorithm; rational curves
//! (weights) in homogeneous coordinates `(w P, w)` and projected. Each knot
//! span is a polynomial piece (for NURBS a rational one) whose Bezier control
//! points are the blossom values `f(u_k^(p-j), u_{k+1}^j)`.

use super::{Curve, Jet, MAX_DIM, Order, Point, poly};

/// Homogeneous control point: up to 4 coordinates, then the weight.
type Homogeneous = [f64; MAX_DIM + 1];

/// A named knot vector: clamped or uniform.
#[derive(
    Debug, Clone, Copy, PartialEq, Eq, serde::Deserialize, serde::Serialize, schemars::JsonSchema,
)]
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
    if p <= 3 {
        de_boor_rows::<4>(control, knots, p, k, args)
    } else {
        de_boor_rows::<11>(control, knots, p, k, args)
    }
}

/// [`de_boor`] with `N > p` rows of working space.
#[inline]
fn de_boor_rows<const N: usize>(
    control: &[Homogeneous],
    knots: &[f64],
    p: usize,
    k: usize,
    args: &[f64],
) -> Homogeneous {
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

    fn homogeneous(&self, k: usize, x: f64, order: usize) -> Homogeneous {
        let p = self.degree;
        let args = [x; 10];
        match order {
            0 => de_boor(&self.control, &self.knots, p, k, &args),
            1 if p >= 1 => de_boor(&self.first, &self.knots[1..], p - 1, k - 1, &args),
            2 if p >= 2 => de_boor(&self.second, &self.knots[2..], p - 2, k - 2, &args),
            _ => [0.0; MAX_DIM + 1],
        }
    }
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

    /// de Boor with derivatives: about 3 (p + 1)^2 multiply-adds per
    /// coordinate, the weight included.
    fn cost(&self) -> f64 {
        let n = (self.degree + 1) as f64;
        3.0 * n * n * (self.dim + 1) as f64
    }

    fn evaluate(&self, segment: usize, t: f64, order: Order) -> Jet {
        let k = self.spans[segment];
        let x = self.x0 + (t - self.t0) * self.scale;
        let a = self.homogeneous(k, x, 0);
        let w = a[MAX_DIM];
        let mut jet = Jet::default();
        for d in 0..self.dim {
            jet.value[d] = a[d] / w;
        }
        if order >= Order::First {
            // Quotient rule on C = A / w: C' = (A' - w' C) / w,
            // C'' = (A'' - 2 w' C' - w'' C) / w; then d/dt = scale d/dx.
            let a1 = self.homogeneous(k, x, 1);
            let a2 = if order == Order::Second {
                self.homogeneous(k, x, 2)
            } else {
                [0.0; MAX_DIM + 1]
            };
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
