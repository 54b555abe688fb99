//! Lagrange's interpolating polynomial through every key (course notes,
//! "Polinomio interpolador de Lagrange"): `P(x) = sum_j y_j L_j(x)`,
//! `L_j(x) = prod_{m != j} (x - x_m) / (x_j - x_m)`.
//!
//! Evaluated in the first (modified) barycentric form `P(x) = l(x) sum_j
//! a_j y_j`, `l(x) = prod_j (x - x_j)`, `a_j = w_j / (x - x_j)`, `w_j = 1 /
//! prod_{m != j} (x_j - x_m)`, on nodes rescaled to [0, 1]: backward
//! stable whatever the nodes (Higham, "The numerical stability of
//! barycentric Lagrange interpolation", IMA J. Numer. Anal. 24, 2004),
//! where the second form `sum_j a_j y_j / sum_j a_j` (Berrut & Trefethen
//! 2004) loses digits beside a tiny gap between nodes (7 of them at t = 0,
//! 1e-9, 1, 2). Derivatives use `P^(k)(x) / k! = sum_j a_j P[x,..,x, x_j]
//! / sum_j a_j` away from the nodes and the differentiation matrices at
//! them.
//!
//! Outside the nodes' interval the second form cancels catastrophically
//! (`sum_j a_j` tends to `1 / prod (x - x_j)`), so there the polynomial is
//! evaluated in Newton's form `P(x) = sum_k c_k prod_{m<k} (x - x_m)` on the
//! shifted times `x = t - t_0` (exact for integer times), with the divided
//! differences `c_k` computed once.

use super::{Curve, Jet, MAX_DIM, Order, Point, Variable, poly};

/// The largest number of keys accepted: beyond it the polynomial is a
/// numerical hazard (Runge's phenomenon) and a spline is the right tool.
pub const MAX_KEYS: usize = 64;

/// From this many keys on, queries cut the polynomial at its keys
/// ([`LagrangeCurve::conditioning_cuts`]).
const CUT_FROM_KEYS: usize = 12;

/// Distances (in the rescaled variable) below which a parameter is its node.
const NODE_TOLERANCE: f64 = 1e-280;

/// The interpolating polynomial of degree `n - 1` through n keys.
#[derive(Debug, Clone)]
pub struct LagrangeCurve {
    times: Vec<f64>,
    breaks: [f64; 2],
    /// Nodes rescaled to `u = (t - t0) / (tn - t0)`.
    nodes: Vec<f64>,
    /// The barycentric weights divided by `weight_scale` (kept near 1).
    weights: Vec<f64>,
    weight_scale: f64,
    values: Vec<Point>,
    dim: usize,
    /// Newton's form: shifted times `t_j - t_0` and, per dimension, the
    /// divided differences `c_k = P[x_0, .., x_k]`.
    shifted: Vec<f64>,
    newton: Vec<Vec<f64>>,
}

impl LagrangeCurve {
    /// Needs 1 to [`MAX_KEYS`] keys with strictly increasing times.
    pub fn new(times: &[f64], values: &[Point], dim: usize) -> Self {
        let n = times.len();
        let (t0, tn) = (times[0], times[n - 1]);
        let span = tn - t0;
        let nodes: Vec<f64> = if n == 1 {
            vec![0.0]
        } else {
            times.iter().map(|&t| (t - t0) / span).collect()
        };
        let mut weights: Vec<f64> = (0..n)
            .map(|j| {
                let prod: f64 = (0..n)
                    .filter(|&m| m != j)
                    .map(|m| nodes[j] - nodes[m])
                    .product();
                1.0 / prod
            })
            .collect();
        // A common factor cancels in the barycentric quotient: keep them near 1.
        let mut weight_scale = super::largest_magnitude(&weights);
        if weight_scale > 0.0 && weight_scale.is_finite() {
            weights.iter_mut().for_each(|w| *w /= weight_scale);
        } else {
            weight_scale = 1.0;
        }
        let shifted: Vec<f64> = times.iter().map(|&t| t - t0).collect();
        let newton = (0..dim)
            .map(|d| divided_differences(&shifted, values.iter().map(|v| v[d])))
            .collect();
        Self {
            times: times.to_vec(),
            breaks: [t0, tn],
            nodes,
            weights,
            weight_scale,
            values: values.to_vec(),
            dim,
            shifted,
            newton,
        }
    }

    /// Value and t-derivatives by Newton's form (nested multiplication,
    /// with the derivatives carried along).
    fn newton(&self, t: f64, order: Order) -> Jet {
        let x = t - self.breaks[0];
        let n = self.shifted.len();
        let mut jet = Jet::default();
        for (d, c) in self.newton.iter().enumerate() {
            let (mut p, mut p1, mut p2) = (c[n - 1], 0.0, 0.0);
            for k in (0..n - 1).rev() {
                let h = x - self.shifted[k];
                p2 = p2 * h + 2.0 * p1;
                p1 = p1 * h + p;
                p = p * h + c[k];
            }
            jet.value[d] = p;
            if order >= Order::First {
                jet.d1[d] = p1;
            }
            if order == Order::Second {
                jet.d2[d] = p2;
            }
        }
        jet
    }

    /// Value and u-derivatives at the node `i` itself.
    fn at_node(&self, i: usize, order: Order) -> Jet {
        let mut jet = Jet {
            value: self.values[i],
            ..Jet::default()
        };
        if order == Order::Value {
            return jet;
        }
        let n = self.nodes.len();
        let mut dii = 0.0;
        let mut dij = [0.0; MAX_KEYS];
        for j in (0..n).filter(|&j| j != i) {
            dij[j] = self.weights[j] / self.weights[i] / (self.nodes[i] - self.nodes[j]);
            dii -= dij[j];
        }
        for j in (0..n).filter(|&j| j != i) {
            let d2ij = 2.0 * dij[j] * (dii - 1.0 / (self.nodes[i] - self.nodes[j]));
            for d in 0..self.dim {
                let dy = self.values[j][d] - self.values[i][d];
                jet.d1[d] += dij[j] * dy;
                if order == Order::Second {
                    jet.d2[d] += d2ij * dy;
                }
            }
        }
        jet
    }

    /// The Bernstein control values of the polynomial on `[a, b]` of the
    /// rescaled variable: each basis polynomial `L_j` multiplied out in the
    /// Bernstein basis of `[a, b]`, where the linear factor `u - x_m` is
    /// `(a - x_m) (1 - v) + (b - x_m) v`, multiplied in by degree elevation.
    /// Every term then has the magnitude of the factors on `[a, b]`; powers
    /// of u and a conversion instead lose up to `2^n` times more to rounding
    /// (the coefficients of `prod (u - x_m)` reach `C(n, k)`).
    fn bernstein_between(&self, a: f64, b: f64) -> Vec<Vec<f64>> {
        let n = self.nodes.len();
        let mut out = vec![vec![0.0; n]; self.dim];
        for j in 0..n {
            let mut basis = vec![1.0];
            let mut denom = 1.0;
            for m in (0..n).filter(|&m| m != j) {
                let x = self.nodes[m];
                let d1 = basis.len() as f64;
                basis = (0..=basis.len())
                    .map(|k| {
                        let s = k as f64 / d1;
                        let before = if k > 0 { basis[k - 1] * (b - x) } else { 0.0 };
                        let here = basis.get(k).map_or(0.0, |c| c * (a - x));
                        s * before + (1.0 - s) * here
                    })
                    .collect();
                denom *= self.nodes[j] - x;
            }
            for (d, coeffs) in out.iter_mut().enumerate() {
                let y = self.values[j][d] / denom;
                for (c, basis) in coeffs.iter_mut().zip(&basis) {
                    *c += y * basis;
                }
            }
        }
        out
    }

    /// The values, one vector per dimension.
    fn columns(&self) -> Vec<Vec<f64>> {
        (0..self.dim)
            .map(|d| self.values.iter().map(|v| v[d]).collect())
            .collect()
    }

    /// Coefficients (lowest power first) of `sum_j y_j L_j` on the given nodes.
    fn expand(&self, nodes: &[f64]) -> Vec<Vec<f64>> {
        let n = nodes.len();
        let mut out = vec![vec![0.0; n]; self.dim];
        for j in 0..n {
            let mut basis = vec![1.0];
            let mut denom = 1.0;
            for m in (0..n).filter(|&m| m != j) {
                basis = poly::multiply(&basis, &[-nodes[m], 1.0]);
                denom *= nodes[j] - nodes[m];
            }
            for (d, coeffs) in out.iter_mut().enumerate() {
                let y = self.values[j][d];
                for (c, b) in coeffs.iter_mut().zip(&basis) {
                    *c += y * b / denom;
                }
            }
        }
        out
    }
}

impl Curve for LagrangeCurve {
    fn dimension(&self) -> usize {
        self.dim
    }

    fn breaks(&self) -> &[f64] {
        &self.breaks
    }

    fn degree(&self) -> usize {
        self.nodes.len() - 1
    }

    fn evaluate(&self, _segment: usize, t: f64, order: Order) -> Jet {
        let n = self.nodes.len();
        let span = self.breaks[1] - self.breaks[0];
        if n == 1 {
            return Jet {
                value: self.values[0],
                ..Jet::default()
            };
        }
        let u = (t - self.breaks[0]) / span;
        if !(0.0..=1.0).contains(&u) {
            return self.newton(t, order);
        }
        let mut diff = [0.0; MAX_KEYS];
        let mut a = [0.0; MAX_KEYS];
        let mut denom = 0.0;
        for j in 0..n {
            diff[j] = u - self.nodes[j];
            // Closer than this, w / diff overflows; the value is the node's
            // to every digit anyway.
            if diff[j].abs() < NODE_TOLERANCE {
                return scale_derivatives(self.at_node(j, order), 1.0 / span);
            }
            a[j] = self.weights[j] / diff[j];
            denom += a[j];
        }
        // The first form's factor l(u) times the weights' scale; the second
        // form where that under- or overflows (dozens of nodes bunched
        // within 1e-9 of each other).
        let factor = diff[..n].iter().product::<f64>() * self.weight_scale;
        let factor = if factor.is_normal() { factor } else { f64::NAN };
        let mut jet = Jet::default();
        for d in 0..self.dim {
            let sum = (0..n).map(|j| a[j] * self.values[j][d]).sum::<f64>();
            let first = sum * factor;
            let p = if first.is_finite() {
                first
            } else {
                sum / denom
            };
            jet.value[d] = p;
            if order == Order::Value {
                continue;
            }
            let mut s1 = 0.0;
            let mut r = [0.0; MAX_KEYS];
            for j in 0..n {
                r[j] = (p - self.values[j][d]) / diff[j];
                s1 += a[j] * r[j];
            }
            let p1 = s1 / denom;
            jet.d1[d] = p1;
            if order == Order::Second {
                let s2: f64 = (0..n).map(|j| a[j] * (p1 - r[j]) / diff[j]).sum();
                jet.d2[d] = 2.0 * s2 / denom;
            }
        }
        scale_derivatives(jet, 1.0 / span)
    }

    fn local_polynomial(&self, _segment: usize) -> Vec<Vec<f64>> {
        self.expand(&self.nodes)
    }

    fn bernstein(&self, _segment: usize) -> Vec<Vec<f64>> {
        self.bernstein_between(0.0, 1.0)
    }

    /// Each control value the f64 nearest to the exact one
    /// ([`super::exact`]); queries keep [`Self::bernstein_between`], whose
    /// rounding their polishing absorbs.
    fn reported_bernstein(&self, _segment: usize) -> Vec<Vec<f64>> {
        super::exact::lagrange_bernstein(&self.times, &self.columns())
    }

    fn bernstein_on(&self, _segment: usize, [a, b]: [f64; 2]) -> Vec<Vec<f64>> {
        self.bernstein_between(a, b)
    }

    /// From [`CUT_FROM_KEYS`] keys on, root finding cuts the polynomial at
    /// its keys: over the whole domain its control values reach far beyond
    /// its values (46 keys of sin(t/2): a box that missed a key, extrema
    /// lost), while on the part between two keys they stay near them.
    fn conditioning_cuts(&self, _segment: usize) -> Vec<f64> {
        let n = self.nodes.len();
        if n < CUT_FROM_KEYS {
            return Vec::new();
        }
        self.nodes[1..n - 1].to_vec()
    }

    /// Each coefficient the f64 nearest to the exact one, in the requested
    /// variable ([`super::exact`]: the f64 expansion lost up to 30 digits
    /// at 64 keys).
    fn polynomial(&self, _segment: usize, variable: Variable) -> Vec<Vec<f64>> {
        super::exact::lagrange_monomial(&self.times, &self.columns(), variable)
    }
}

/// The divided differences `P[x_0], P[x_0, x_1], ..., P[x_0, .., x_{n-1}]`
/// of the values `y` at the nodes `x` (Newton's coefficients), in place.
fn divided_differences(x: &[f64], y: impl Iterator<Item = f64>) -> Vec<f64> {
    let mut c: Vec<f64> = y.collect();
    let n = c.len();
    for k in 1..n {
        for j in (k..n).rev() {
            c[j] = (c[j] - c[j - 1]) / (x[j] - x[j - k]);
        }
    }
    c
}

/// Turns derivatives in u into derivatives in t, `du/dt = inv_span`.
fn scale_derivatives(mut jet: Jet, inv_span: f64) -> Jet {
    for d in 0..MAX_DIM {
        jet.d1[d] *= inv_span;
        jet.d2[d] *= inv_span * inv_span;
    }
    jet
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(x: f64) -> Point {
        [x, 0.0, 0.0, 0.0]
    }

    fn close(a: f64, b: f64) -> bool {
        (a - b).abs() <= 1e-12 * b.abs().max(1.0)
    }

    #[test]
    fn extrapolation_far_outside_is_exact_for_exact_data() {
        // t^2 on t = 0..7, at t = 1000 (true 1e6, P' = 2000, P'' = 2).
        let times: Vec<f64> = (0..8).map(f64::from).collect();
        let values: Vec<Point> = times.iter().map(|&t| p(t * t)).collect();
        let c = LagrangeCurve::new(&times, &values, 1);
        let j = c.evaluate(0, 1000.0, Order::Second);
        assert_eq!((j.value[0], j.d1[0], j.d2[0]), (1e6, 2000.0, 2.0));
        let j = c.evaluate(0, -250.0, Order::First);
        assert_eq!((j.value[0], j.d1[0]), (62500.0, -500.0));
        // (0, 0), (1, 1), (2, 4) at t = 1e8: 1e16.
        let c = LagrangeCurve::new(&[0.0, 1.0, 2.0], &[p(0.0), p(1.0), p(4.0)], 1);
        assert_eq!(c.evaluate(0, 1e8, Order::Value).value[0], 1e16);
        // A cubic with fractional coefficients, t^3/3 - t/7 on t = 1..6, at
        // t = 60: 72000 - 60/7 = 71991.428571... The data carry rounding of
        // 1e-16; Newton's nested form keeps the error near it (the
        // extrapolation's conditioning, about 1e4 here, bounds it).
        let times: Vec<f64> = (1..7).map(f64::from).collect();
        let f = |t: f64| t * t * t / 3.0 - t / 7.0;
        let values: Vec<Point> = times.iter().map(|&t| p(f(t))).collect();
        let c = LagrangeCurve::new(&times, &values, 1);
        let want = 72000.0 - 60.0 / 7.0;
        let got = c.evaluate(0, 60.0, Order::Value).value[0];
        assert!((got - want).abs() <= 1e-10 * want, "{got} vs {want}");
    }

    #[test]
    fn bernstein_form_matches_the_values() {
        // Uneven nodes and smooth data: the control values evaluate (de
        // Casteljau) to the barycentric values, to the interpolation
        // problem's own conditioning (which grows with the keys: Runge).
        for (keys, tolerance) in [(8, 1e-13), (16, 1e-10), (24, 1e-7)] {
            let times: Vec<f64> = (0..keys)
                .map(|i| i as f64 + 0.3 * ((i * 7) % 5) as f64 / 5.0)
                .collect();
            let span = times[keys - 1] - times[0];
            let values: Vec<Point> = times.iter().map(|&t| p((t / 5.0).sin())).collect();
            let c = LagrangeCurve::new(&times, &values, 1);
            let ctrl = &c.bernstein(0)[0];
            let mono = poly::monomial_to_bernstein(&c.local_polynomial(0)[0]);
            let (mut worst, mut worst_mono) = (0.0f64, 0.0f64);
            for k in 0..=100 {
                let u = k as f64 / 100.0;
                let want = c.evaluate(0, times[0] + u * span, Order::Value).value[0];
                let got = crate::curve::bernstein::eval(ctrl, u).0;
                worst = worst.max((got - want).abs());
                worst_mono =
                    worst_mono.max((crate::curve::bernstein::eval(&mono, u).0 - want).abs());
            }
            assert!(worst < tolerance, "{keys} keys: {worst:e}");
            // Measured: 5e-15, 4e-12, 9e-9 here, against 5e-12, 6e-5, 5e2
            // by expanding in powers of u and converting.
            assert!(
                worst * 100.0 < worst_mono,
                "{keys} keys: {worst:e} vs {worst_mono:e}"
            );
        }
    }

    #[test]
    fn samples_of_one_over_x() {
        // Seed example 2: P2(x) = x^2/6 - x + 11/6; P2(1.5) = 17/24.
        let c = LagrangeCurve::new(&[1.0, 2.0, 3.0], &[p(1.0), p(0.5), p(1.0 / 3.0)], 1);
        let g = &c.polynomial(0, Variable::Global)[0];
        for (got, want) in g.iter().zip([11.0 / 6.0, -1.0, 1.0 / 6.0]) {
            assert!(close(*got, want), "{got} vs {want}");
        }
        let j = c.evaluate(0, 1.5, Order::Second);
        assert!(close(j.value[0], 17.0 / 24.0));
        // P2' = x/3 - 1, P2'' = 1/3.
        assert!(close(j.d1[0], 0.5 - 1.0));
        assert!(close(j.d2[0], 1.0 / 3.0));
        // At a node the differentiation matrices take over.
        let j = c.evaluate(0, 3.0, Order::Second);
        assert_eq!(j.value[0], 1.0 / 3.0);
        assert!(close(j.d1[0], 0.0));
        assert!(close(j.d2[0], 1.0 / 3.0));
    }
}
