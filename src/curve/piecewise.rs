//! A piecewise polynomial in each segment's local variable: the common form of
//! every spline-like method, built once per request and evaluated many times.

use super::{Curve, Jet, MAX_DIM, Order, Point, SampleSet, largest_magnitude, poly};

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

    /// The same shape traced at another speed: segment `i` composed with
    /// its own warp of [0, 1] onto itself, the cubic `w_i` with `w(0) = 0`,
    /// `w(1) = 1`, `w'(0) = a_i` and `w'(1) = b_i` (`warps[i] = (a_i,
    /// b_i)`), so `p_i(w_i(u))`, of three times the degree. Each segment
    /// still starts at its key bit for bit (w has no constant term).
    pub fn warped(&self, warps: &[(f64, f64)]) -> Self {
        debug_assert_eq!(warps.len() + 1, self.breaks.len());
        let degree = 3 * self.degree;
        let mut warped = Self::from_segments(self.breaks.clone(), self.dim, degree, |i, out| {
            let (a, b) = warps[i];
            let w = super::hermite::hermite_cubic(0.0, 1.0, a, b);
            for d in 0..self.dim {
                // Horner on polynomials: p(w) = (...(c_n w + c_{n-1}) w ...) w + c_0.
                let c = self.coefficients(i, d);
                let mut composed = vec![c[self.degree]];
                for &ck in c[..self.degree].iter().rev() {
                    composed = poly::multiply(&composed, &w);
                    composed[0] += ck;
                }
                composed.resize(degree + 1, 0.0);
                out[d * (degree + 1)..(d + 1) * (degree + 1)].copy_from_slice(&composed);
            }
        });
        warped.end = self.end;
        warped
    }

    /// [`Curve::evaluate_run`] on pieces of `n = degree + 1` coefficients;
    /// with `OFFSETS`, `ts` are offsets from the segment's start
    /// ([`Curve::evaluate_run_at_offsets`]).
    #[inline(always)]
    fn run<const OFFSETS: bool>(
        &self,
        segment: usize,
        n: usize,
        ts: &[f64],
        order: Order,
        out: &mut SampleSet,
    ) {
        let dim = self.dim;
        let (t0, h, inv_h) = self.frame(segment);
        let coef = self.pieces(segment, n);
        let end = self.end.filter(|_| segment + 2 == self.breaks.len());
        for &t in ts {
            let u = match h > 0.0 {
                true if OFFSETS => t / h,
                true => (t - t0) / h,
                false => 0.0,
            };
            let row = out.values.len();
            for c in coef.chunks_exact(n) {
                let (p, dp, ddp) = piece_jet(c, u, inv_h, order);
                out.values.push(p);
                if order >= Order::First {
                    out.d1.push(dp);
                    if order == Order::Second {
                        out.d2.push(ddp);
                    }
                }
            }
            if let Some(end) = end.filter(|_| u == 1.0) {
                out.values[row..].copy_from_slice(&end[..dim]);
            }
        }
    }

    /// [`Curve::speeds_at_offsets`] on pieces of `n = degree + 1`
    /// coefficients: the first derivatives of [`PiecewisePolynomial::run`],
    /// their squares summed as its default sums them, and nothing else.
    #[inline(always)]
    fn speeds(&self, segment: usize, n: usize, offsets: &[f64], out: &mut [f64]) {
        let (_, h, inv_h) = self.frame(segment);
        let coef = self.pieces(segment, n);
        for (speed, &offset) in out.iter_mut().zip(offsets) {
            let u = if h > 0.0 { offset / h } else { 0.0 };
            let mut sum = -0.0;
            for c in coef.chunks_exact(n) {
                let dp = piece_jet(c, u, inv_h, Order::First).1;
                sum += dp * dp;
            }
            *speed = if super::squares_are_exact(sum) {
                f64::sqrt(sum)
            } else {
                // At rest, or at a scale whose squares leave f64: norm's scaling.
                let mut velocity = [0.0; super::MAX_DIM];
                for (v, c) in velocity.iter_mut().zip(coef.chunks_exact(n)) {
                    *v = piece_jet(c, u, inv_h, Order::First).1;
                }
                super::norm(&velocity[..self.dim])
            };
        }
    }

    /// Segment `segment`'s pieces, `n` coefficients per dimension.
    fn pieces(&self, segment: usize, n: usize) -> &[f64] {
        let stride = self.dim * n;
        &self.coef[segment * stride..(segment + 1) * stride]
    }

    /// Segment `segment`'s start `t0`, its length `h` and `1 / h` (0 for a
    /// zero-length segment, which only a single key makes: a constant).
    fn frame(&self, segment: usize) -> (f64, f64, f64) {
        let t0 = self.breaks[segment];
        let h = self.breaks[segment + 1] - t0;
        (t0, h, if h > 0.0 { 1.0 / h } else { 0.0 })
    }

    fn coefficients(&self, segment: usize, d: usize) -> &[f64] {
        let n = self.degree + 1;
        let start = (segment * self.dim + d) * n;
        &self.coef[start..start + n]
    }
}

/// One dimension's piece (coefficients `c` in u, lowest power first) at
/// `u`: its value and, up to `order` (0 otherwise), its derivatives with
/// respect to t (`inv_h = du/dt`). Cubics (most methods) by Horner
/// unrolled.
#[inline(always)]
fn piece_jet(c: &[f64], u: f64, inv_h: f64, order: Order) -> (f64, f64, f64) {
    if let &[c0, c1, c2, c3] = c {
        let p = ((c3 * u + c2) * u + c1) * u + c0;
        if order == Order::Value {
            return (p, 0.0, 0.0);
        }
        let dp = ((3.0 * c3 * u + 2.0 * c2) * u + c1) * inv_h;
        if order == Order::First {
            return (p, dp, 0.0);
        }
        return (p, dp, (6.0 * c3 * u + 2.0 * c2) * inv_h * inv_h);
    }
    if order == Order::Value {
        return (poly::eval(c, u), 0.0, 0.0);
    }
    let (p, dp, ddp) = poly::eval_with_derivatives(c, u);
    let ddp = if order == Order::Second {
        ddp * inv_h * inv_h
    } else {
        0.0
    };
    (p, dp * inv_h, ddp)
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
        let (t0, h, inv_h) = self.frame(segment);
        let u = if h > 0.0 { (t - t0) / h } else { 0.0 };
        let mut jet = Jet::default();
        for d in 0..self.dim {
            let (p, dp, ddp) = piece_jet(self.coefficients(segment, d), u, inv_h, order);
            jet.value[d] = p;
            jet.d1[d] = dp;
            jet.d2[d] = ddp;
        }
        if let Some(end) = self
            .end
            .filter(|_| u == 1.0 && segment + 2 == self.breaks.len())
        {
            jet.value = end;
        }
        jet
    }

    /// The run in one loop of [`piece_jet`], without a [`Jet`] per
    /// parameter: the numbers are [`Curve::evaluate`]'s.
    fn evaluate_run(&self, segment: usize, ts: &[f64], order: Order, out: &mut SampleSet) {
        // With the length 4 of cubic pieces (most methods) known to the
        // compiler, their loop is the unrolled Horner alone.
        match self.degree + 1 {
            4 => self.run::<false>(segment, 4, ts, order, out),
            n => self.run::<false>(segment, n, ts, order, out),
        }
    }

    /// `u = offset / h`: t is never formed.
    fn evaluate_run_at_offsets(
        &self,
        segment: usize,
        offsets: &[f64],
        order: Order,
        out: &mut SampleSet,
    ) -> f64 {
        match self.degree + 1 {
            4 => self.run::<true>(segment, 4, offsets, order, out),
            n => self.run::<true>(segment, n, offsets, order, out),
        }
        largest_magnitude(offsets)
    }

    fn speeds_at_offsets(
        &self,
        segment: usize,
        offsets: &[f64],
        _scratch: &mut SampleSet,
        out: &mut [f64],
    ) -> f64 {
        match self.degree + 1 {
            4 => self.speeds(segment, 4, offsets, out),
            n => self.speeds(segment, n, offsets, out),
        }
        largest_magnitude(offsets)
    }

    fn local_polynomial(&self, segment: usize) -> Vec<Vec<f64>> {
        (0..self.dim)
            .map(|d| self.coefficients(segment, d).to_vec())
            .collect()
    }
}
