//! A piecewise polynomial in each segment's local variable: the common form of
//! every spline-like method, built once per request and evaluated many times.

use super::{Curve, Jet, MAX_DIM, Order, Point, SampleSet, poly};

/// Segments over `breaks`, each a polynomial of `degree` in the local
/// variable `u = (t - t_i) / (t_{i+1} - t_i)` for each dimension.
///
/// Coefficients are stored lowest power first, segment by segment, then
/// dimension by dimension: `coef[(i * dim + d) * (degree + 1) + k]`.
///
/// An interpolating curve passes through its keys bit for bit: every
/// segment's constant coefficient is its first key (the segment cursor
/// evaluates a key's time on the segment that starts there), and the last
/// key, which Horner's sum at u = 1 may miss by an ulp, is kept as `end`.
#[derive(Debug, Clone)]
pub struct PiecewisePolynomial {
    breaks: Vec<f64>,
    dim: usize,
    degree: usize,
    coef: Vec<f64>,
    end: Option<Point>,
}

impl PiecewisePolynomial {
    /// Builds from breakpoints and a coefficient generator called once per
    /// segment: `fill(i, out)` writes `dim * (degree + 1)` local coefficients
    /// (dimension-major, lowest power first) for segment `i`.
    pub fn from_segments(
        breaks: Vec<f64>,
        dim: usize,
        degree: usize,
        mut fill: impl FnMut(usize, &mut [f64]),
    ) -> Self {
        debug_assert!(breaks.len() >= 2 && (1..=MAX_DIM).contains(&dim));
        let stride = dim * (degree + 1);
        let segments = breaks.len() - 1;
        let mut coef = vec![0.0; segments * stride];
        for (i, chunk) in coef.chunks_exact_mut(stride).enumerate() {
            fill(i, chunk);
        }
        Self {
            breaks,
            dim,
            degree,
            coef,
            end: None,
        }
    }

    /// The same curve, reporting exactly `end` (the last key) at the end of
    /// the domain.
    pub fn ending_at(self, end: Point) -> Self {
        Self {
            end: Some(end),
            ..self
        }
    }

    /// [`Curve::evaluate_run`] for pieces of a degree other than 3.
    fn evaluate_run_any_degree(
        &self,
        segment: usize,
        ts: &[f64],
        order: Order,
        out: &mut SampleSet,
    ) {
        let dim = self.dim;
        let n = self.degree + 1;
        let t0 = self.breaks[segment];
        let h = self.breaks[segment + 1] - t0;
        let inv_h = if h > 0.0 { 1.0 / h } else { 0.0 };
        let coef = &self.coef[segment * dim * n..(segment + 1) * dim * n];
        let end = self.end.filter(|_| segment + 2 == self.breaks.len());
        for &t in ts {
            let u = if h > 0.0 { (t - t0) / h } else { 0.0 };
            let row = out.values.len();
            for c in coef.chunks_exact(n) {
                if order == Order::Value {
                    out.values.push(poly::eval(c, u));
                } else {
                    let (p, dp, ddp) = poly::eval_with_derivatives(c, u);
                    out.values.push(p);
                    out.d1.push(dp * inv_h);
                    if order == Order::Second {
                        out.d2.push(ddp * inv_h * inv_h);
                    }
                }
            }
            if let Some(end) = end.filter(|_| u == 1.0) {
                out.values[row..].copy_from_slice(&end[..dim]);
            }
        }
    }

    fn coefficients(&self, segment: usize, d: usize) -> &[f64] {
        let n = self.degree + 1;
        let start = (segment * self.dim + d) * n;
        &self.coef[start..start + n]
    }
}

impl Curve for PiecewisePolynomial {
    fn dimension(&self) -> usize {
        self.dim
    }

    fn breaks(&self) -> &[f64] {
        &self.breaks
    }

    fn degree(&self) -> usize {
        self.degree
    }

    fn evaluate(&self, segment: usize, t: f64, order: Order) -> Jet {
        let t0 = self.breaks[segment];
        let h = self.breaks[segment + 1] - t0;
        // A zero-length segment only occurs for a single key: a constant.
        let (u, inv_h) = if h > 0.0 {
            ((t - t0) / h, 1.0 / h)
        } else {
            (0.0, 0.0)
        };
        let mut jet = Jet::default();
        for d in 0..self.dim {
            let c = self.coefficients(segment, d);
            if let &[c0, c1, c2, c3] = c {
                // Cubics (most methods): Horner unrolled.
                jet.value[d] = ((c3 * u + c2) * u + c1) * u + c0;
                if order >= Order::First {
                    jet.d1[d] = ((3.0 * c3 * u + 2.0 * c2) * u + c1) * inv_h;
                    if order == Order::Second {
                        jet.d2[d] = (6.0 * c3 * u + 2.0 * c2) * inv_h * inv_h;
                    }
                }
                continue;
            }
            if order == Order::Value {
                jet.value[d] = poly::eval(c, u);
            } else {
                let (p, dp, ddp) = poly::eval_with_derivatives(c, u);
                jet.value[d] = p;
                jet.d1[d] = dp * inv_h;
                if order == Order::Second {
                    jet.d2[d] = ddp * inv_h * inv_h;
                }
            }
        }
        if let Some(end) = self
            .end
            .filter(|_| u == 1.0 && segment + 2 == self.breaks.len())
        {
            jet.value = end;
        }
        jet
    }

    /// Cubic pieces (most methods) run Horner's sums of
    /// [`Curve::evaluate`] over the run in one loop, without a [`Jet`] per
    /// parameter; the numbers are the same operations in the same order.
    fn evaluate_run(&self, segment: usize, ts: &[f64], order: Order, out: &mut SampleSet) {
        if self.degree != 3 {
            self.evaluate_run_any_degree(segment, ts, order, out);
            return;
        }
        let dim = self.dim;
        let t0 = self.breaks[segment];
        let h = self.breaks[segment + 1] - t0;
        let inv_h = if h > 0.0 { 1.0 / h } else { 0.0 };
        let coef = &self.coef[segment * dim * 4..(segment + 1) * dim * 4];
        let end = self.end.filter(|_| segment + 2 == self.breaks.len());
        for &t in ts {
            let u = if h > 0.0 { (t - t0) / h } else { 0.0 };
            let row = out.values.len();
            for c in coef.chunks_exact(4) {
                let (c0, c1, c2, c3) = (c[0], c[1], c[2], c[3]);
                out.values.push(((c3 * u + c2) * u + c1) * u + c0);
                if order >= Order::First {
                    out.d1.push(((3.0 * c3 * u + 2.0 * c2) * u + c1) * inv_h);
                    if order == Order::Second {
                        out.d2.push((6.0 * c3 * u + 2.0 * c2) * inv_h * inv_h);
                    }
                }
            }
            if let Some(end) = end.filter(|_| u == 1.0) {
                out.values[row..].copy_from_slice(&end[..dim]);
            }
        }
    }

    fn local_polynomial(&self, segment: usize) -> Vec<Vec<f64>> {
        (0..self.dim)
            .map(|d| self.coefficients(segment, d).to_vec())
            .collect()
    }
}
