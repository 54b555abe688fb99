//! Polynomials in Bernstein form on [0, 1] (course notes, "Curvas de
//! Bezier"): `p(u) = sum_k b_k B_{k,n}(u)`, `B_{k,n}(u) = C(n, k) u^k (1 - u)^(n - k)`.
//! The control values `b_k` bound the polynomial (convex hull), de Casteljau's
//! repeated linear interpolation evaluates and splits it stably at any degree,
//! and the derivative is the degree-(n - 1) polynomial on `n (b_{k+1} - b_k)`.

use super::solve::safeguarded_newton;
use super::{Curve, SegmentForm, largest_magnitude};

/// Value and first derivative of `b` at `u` by de Casteljau: the last two
/// values of the triangle are the control values of the two halves' common
/// end, so `p'(u) = n (b_1^(n-1) - b_0^(n-1))`.
pub fn eval(b: &[f64], u: f64) -> (f64, f64) {
    let n = b.len();
    match n {
        0 => return (0.0, 0.0),
        1 => return (b[0], 0.0),
        _ => {}
    }
    let mut w = b.to_vec();
    let v = 1.0 - u;
    for r in 1..n - 1 {
        for i in 0..n - r {
            w[i] = v * w[i] + u * w[i + 1];
        }
    }
    let slope = (n - 1) as f64 * (w[1] - w[0]);
    (v * w[0] + u * w[1], slope)
}

/// The control values of `b` on `[0, u]` and on `[u, 1]`, each rescaled to
/// [0, 1] (the two sides of de Casteljau's triangle).
pub fn split(b: &[f64], u: f64) -> (Vec<f64>, Vec<f64>) {
    let n = b.len();
    let mut w = b.to_vec();
    let mut left = Vec::with_capacity(n);
    let mut right = vec![0.0; n];
    if n == 0 {
        return (left, right);
    }
    let v = 1.0 - u;
    left.push(w[0]);
    right[n - 1] = w[n - 1];
    for r in 1..n {
        for i in 0..n - r {
            w[i] = v * w[i] + u * w[i + 1];
        }
        left.push(w[0]);
        right[n - 1 - r] = w[n - 1 - r];
    }
    (left, right)
}

/// The control values of `b` on `[a, c]` (`0 <= a < c <= 1`), rescaled to
/// [0, 1]: split at c, then the left part at a / c.
pub fn clip(b: &[f64], a: f64, c: f64) -> Vec<f64> {
    let left = if c < 1.0 { split(b, c).0 } else { b.to_vec() };
    if a > 0.0 { split(&left, a / c).1 } else { left }
}

/// The control values of the derivative: `n (b_{k+1} - b_k)`, degree n - 1.
pub fn derivative(b: &[f64]) -> Vec<f64> {
    let n = b.len().saturating_sub(1) as f64;
    b.windows(2).map(|w| n * (w[1] - w[0])).collect()
}

/// The product of two polynomials in Bernstein form (degrees m and n):
/// `c_k = sum_{i + j = k} C(m, i) C(n, j) / C(m + n, k) a_i b_j`.
///
/// The weights of each k are a hypergeometric distribution in i: they sum
/// to 1 (Vandermonde's identity). They are computed from 1 at the largest
/// term outwards by the ratio of neighbours,
/// `w_{i+1} / w_i = (m - i) j / ((i + 1) (n - j + 1))` with `j = k - i`,
/// then divided by their sum, so that no binomial overflows at any degree.
pub fn product(a: &[f64], b: &[f64]) -> Vec<f64> {
    if a.is_empty() || b.is_empty() {
        return Vec::new();
    }
    let (m, n) = (a.len() - 1, b.len() - 1);
    let mut out = vec![0.0; m + n + 1];
    let mut weights = vec![0.0; m + 1];
    for (k, ck) in out.iter_mut().enumerate() {
        let lo = k.saturating_sub(n);
        let hi = k.min(m);
        // The mode of the hypergeometric distribution, clamped to the range.
        let mode = (((k + 1) * (m + 1)) / (m + n + 2)).clamp(lo, hi);
        weights[mode] = 1.0;
        for i in mode + 1..=hi {
            let j = k - i;
            weights[i] = weights[i - 1] * ((m - i + 1) as f64 * (j + 1) as f64)
                / (i as f64 * (n - j) as f64);
        }
        for i in (lo..mode).rev() {
            let j = k - i;
            weights[i] = weights[i + 1] * ((i + 1) as f64 * (n - j + 1) as f64)
                / ((m - i) as f64 * j as f64);
        }
        let total: f64 = weights[lo..=hi].iter().sum();
        *ck = (lo..=hi).map(|i| weights[i] * a[i] * b[k - i]).sum::<f64>() / total;
    }
    out
}

/// Where the local variable `u` of a segment's Bernstein pieces lies in t,
/// per dimension: `t0 + u (t1 - t0)` for a polynomial in t, or the
/// segment's control times for a cubic Bezier in (time, value)
/// (animation_curve), whose time rises with `u` (its handles are kept
/// inside the segment), so that `dvalue/dt` has the sign of `dvalue/du`.
#[derive(Debug, Clone)]
pub struct Clock {
    span: [f64; 2],
    times: Option<Vec<[f64; 4]>>,
}

impl Clock {
    /// The clock of segment `segment` of `curve` (a form other than these
    /// two, which the caller refuses first, is read as a polynomial).
    pub fn of(curve: &dyn Curve, segment: usize) -> Self {
        let breaks = curve.breaks();
        let span = [breaks[segment], breaks[segment + 1]];
        let times = match curve.form(segment) {
            SegmentForm::TimeValueBezier(x) => Some(x),
            _ => None,
        };
        Self { span, times }
    }

    /// The clock of the part `[ua, ub]` of a polynomial segment's local
    /// variable, whose own variable runs over [0, 1] on it.
    pub fn of_part(curve: &dyn Curve, segment: usize, [ua, ub]: [f64; 2]) -> Self {
        let breaks = curve.breaks();
        let (a, b) = (breaks[segment], breaks[segment + 1]);
        let at = |u: f64| if u >= 1.0 { b } else { a + u * (b - a) };
        Self {
            span: [at(ua), at(ub)],
            times: None,
        }
    }

    /// Whether every dimension keeps the same time at each `u` (then the
    /// segment is one Bezier curve in `u`).
    pub fn shared(&self) -> bool {
        self.times
            .as_ref()
            .is_none_or(|x| x.iter().all(|c| *c == x[0]))
    }

    /// The time of dimension `d` at `u`, inside the segment.
    pub fn t(&self, d: usize, u: f64) -> f64 {
        let [a, b] = self.span;
        let t = match &self.times {
            None => a + u * (b - a),
            Some(x) => eval(&x[d], u).0,
        };
        t.clamp(a, b)
    }

    /// The `u` of dimension `d` at time `t` (the inverse of [`Clock::t`]),
    /// by [`safeguarded_newton`] from the linear guess.
    pub fn u(&self, d: usize, t: f64) -> f64 {
        let [a, b] = self.span;
        let Some(x) = &self.times else {
            return if b > a {
                ((t - a) / (b - a)).clamp(0.0, 1.0)
            } else {
                0.0
            };
        };
        let x = &x[d];
        if t <= x[0] {
            return 0.0;
        }
        if t >= x[3] {
            return 1.0;
        }
        let g = |u| {
            let (f, slope) = eval(x, u);
            (f - t, slope)
        };
        let tolerance = 2.0 * f64::EPSILON * x[0].abs().max(x[3].abs());
        safeguarded_newton(g, (0.0, 1.0), (t - x[0]) / (x[3] - x[0]), tolerance)
    }
}

/// One segment of a curve as a (rational) Bezier curve in its local
/// variable: control values per dimension and, for a rational curve, the
/// weights (the curve is `sum_k w_k P_k B_k / sum_k w_k B_k`; positive
/// weights keep it in the convex hull of the `P_k`).
#[derive(Debug, Clone)]
pub struct Piece {
    pub control: Vec<Vec<f64>>,
    pub weights: Option<Vec<f64>>,
}

impl Piece {
    /// Segment `segment` of `curve`.
    pub fn of(curve: &dyn Curve, segment: usize) -> Self {
        Self {
            control: curve.bernstein(segment),
            weights: curve.bernstein_weights(segment),
        }
    }

    /// Whether every control value and weight is finite (a curve scaled
    /// beyond f64 has pieces that are not, whose signs and distances mean
    /// nothing).
    pub fn is_finite(&self) -> bool {
        let finite = |xs: &[f64]| xs.iter().all(|x| x.is_finite());
        self.control.iter().all(|c| finite(c)) && self.weights.as_deref().is_none_or(finite)
    }

    /// Segment `segment` of `curve` on the part `[a, b]` of its local
    /// variable, rescaled to [0, 1].
    pub fn on(curve: &dyn Curve, segment: usize, [a, b]: [f64; 2]) -> Self {
        if a == 0.0 && b == 1.0 {
            return Self::of(curve, segment);
        }
        match curve.bernstein_weights(segment) {
            None => Self {
                control: curve.bernstein_on(segment, [a, b]),
                weights: None,
            },
            Some(_) => Self::of(curve, segment).clip(a, b),
        }
    }

    /// Control values per row (one per dimension, then the weights).
    pub fn points(&self) -> usize {
        self.control.first().map_or(0, Vec::len)
    }

    /// The same curve on `[a, c]` of its variable, rescaled to [0, 1]
    /// (homogeneous coordinates are split, then projected).
    pub fn clip(&self, a: f64, c: f64) -> Self {
        self.map(|row| clip(row, a, c))
    }

    /// The two halves at `u`.
    pub fn split(&self, u: f64) -> (Self, Self) {
        let left = self.map(|row| split(row, u).0);
        let right = self.map(|row| split(row, u).1);
        (left, right)
    }

    fn map(&self, f: impl Fn(&[f64]) -> Vec<f64>) -> Self {
        match &self.weights {
            None => Self {
                control: self.control.iter().map(|r| f(r)).collect(),
                weights: None,
            },
            Some(w) => {
                let weights = f(w);
                let control = self
                    .control
                    .iter()
                    .map(|r| {
                        let a: Vec<f64> = r.iter().zip(w).map(|(p, w)| p * w).collect();
                        f(&a).iter().zip(&weights).map(|(a, w)| a / w).collect()
                    })
                    .collect();
                Self {
                    control,
                    weights: Some(weights),
                }
            }
        }
    }

    /// The smallest box holding the control points (so the piece), per dimension.
    pub fn bounding_box(&self) -> Vec<[f64; 2]> {
        self.control
            .iter()
            .map(|r| {
                r.iter()
                    .fold([f64::INFINITY, f64::NEG_INFINITY], |[lo, hi], &x| {
                        [lo.min(x), hi.max(x)]
                    })
            })
            .collect()
    }

    /// A polynomial with the sign of the derivative of coordinate `d`
    /// (the derivative itself; for a rational piece `A' w - A w'`, the
    /// numerator of `(A / w)'`), and the rounding its control values carry:
    /// each difference of two control values is off by about an ulp of
    /// their magnitude, times the degree.
    pub fn slope(&self, d: usize) -> (Vec<f64>, f64) {
        let n = self.points().max(1) as f64;
        let b = &self.control[d];
        match &self.weights {
            None => (derivative(b), 4.0 * n * f64::EPSILON * largest_magnitude(b)),
            Some(w) => {
                let a: Vec<f64> = b.iter().zip(w).map(|(p, w)| p * w).collect();
                let q = product(&derivative(&a), w);
                let r = product(&a, &derivative(w));
                let tolerance =
                    16.0 * n * f64::EPSILON * largest_magnitude(&a) * largest_magnitude(w);
                (q.iter().zip(&r).map(|(q, r)| q - r).collect(), tolerance)
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The control values of `b` raised to degree `n + 1` (the same polynomial):
    /// `b'_k = k / (n + 1) b_{k-1} + (1 - k / (n + 1)) b_k`.
    fn elevate(b: &[f64]) -> Vec<f64> {
        let n1 = b.len() as f64;
        (0..=b.len())
            .map(|k| {
                let s = k as f64 / n1;
                let before = if k > 0 { b[k - 1] } else { 0.0 };
                let here = b.get(k).copied().unwrap_or(0.0);
                s * before + (1.0 - s) * here
            })
            .collect()
    }
    use crate::curve::poly;

    fn monomial_at(b: &[f64], u: f64) -> f64 {
        poly::eval(&poly::bernstein_to_monomial(b), u)
    }

    #[test]
    fn evaluation_and_slope() {
        // u^3 - u^2 + 1: controls 1, 1, 2/3, 1; slope 3u^2 - 2u.
        let b = [1.0, 1.0, 2.0 / 3.0, 1.0];
        for u in [0.0, 0.25, 0.5, 0.9, 1.0] {
            let (p, dp) = eval(&b, u);
            assert!((p - (u * u * u - u * u + 1.0)).abs() < 1e-15);
            assert!((dp - (3.0 * u * u - 2.0 * u)).abs() < 1e-15);
        }
        assert_eq!(derivative(&b), vec![0.0, -1.0, 1.0]);
    }

    #[test]
    fn split_clip_product_and_elevation_keep_the_polynomial() {
        let a = [0.3, -1.2, 2.0, 0.7, -0.4];
        let b = [1.0, -0.5, 0.25];
        let (l, r) = split(&a, 0.3);
        let c = clip(&a, 0.2, 0.7);
        let ab = product(&a, &b);
        let e = elevate(&a);
        for k in 0..=10 {
            let u = k as f64 / 10.0;
            let close = |x: f64, y: f64| assert!((x - y).abs() < 1e-13, "{x} vs {y}");
            close(monomial_at(&l, u), monomial_at(&a, 0.3 * u));
            close(monomial_at(&r, u), monomial_at(&a, 0.3 + 0.7 * u));
            close(monomial_at(&c, u), monomial_at(&a, 0.2 + 0.5 * u));
            close(monomial_at(&ab, u), monomial_at(&a, u) * monomial_at(&b, u));
            close(monomial_at(&e, u), monomial_at(&a, u));
        }
    }

    #[test]
    fn products_of_high_degree_do_not_overflow() {
        // (1 - u)^1000 u^0 ... the constant 1 times itself is 1 at every degree.
        let ones = vec![1.0; 1024];
        let p = product(&ones, &ones);
        assert_eq!(p.len(), 2047);
        assert!(
            p.iter().all(|c| (c - 1.0).abs() < 1e-11),
            "{:?}",
            &p[1000..1010]
        );
        // u * (1 - u) at degree 1023 and 1022: its product's value at 1/2.
        let x: Vec<f64> = (0..1024).map(|k| k as f64 / 1023.0).collect();
        let y: Vec<f64> = (0..1023).map(|k| 1.0 - k as f64 / 1022.0).collect();
        let xy = product(&x, &y);
        assert!((eval(&xy, 0.5).0 - 0.25).abs() < 1e-12);
    }
}
