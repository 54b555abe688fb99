//! Bezier curves (course notes, "Curvas de Bezier"): `P(u) = sum_i B_{i,n}(u) P_i`
//! with the Bernstein polynomials `B_{i,n}(u) = C(n, i) u^i (1 - u)^(n - i)`,
//! evaluated by de Casteljau's repeated linear interpolation (stable at any
//! degree) and differentiated by the hodograph: the derivative of a degree-n
//! curve is the degree-(n-1) curve on `n (P_{i+1} - P_i)`.
//!
//! [`BezierSpline`] is a sequence of Bezier segments of one degree over
//! breakpoints in t: a single curve (one segment), a curve split at a
//! parameter, composite cubic Bezier paths, and B-spline spans all use it.

use super::{Curve, Jet, MAX_DIM, Order, Point, SampleSet, poly};

/// The most control points one segment may have (degree 1023): de Casteljau
/// costs O(n^2) per evaluation, and its scratch space lives on the stack.
pub const MAX_POINTS: usize = 1024;

/// Bezier segments of one degree over breakpoints in t. Segment i maps
/// `t in [breaks[i], breaks[i+1]]` to `u in [0, 1]` linearly.
#[derive(Debug, Clone)]
pub struct BezierSpline {
    breaks: Vec<f64>,
    dim: usize,
    degree: usize,
    /// Control points, `degree + 1` per segment.
    control: Vec<Point>,
    /// Hodograph control points (first derivative in u), `degree` per segment.
    first: Vec<Point>,
    /// Second hodograph, `degree - 1` per segment.
    second: Vec<Point>,
}

/// The control points of the derivative (in u) of a Bezier curve.
fn hodograph(control: &[Point], dim: usize) -> Vec<Point> {
    let n = control.len().saturating_sub(1) as f64;
    control
        .windows(2)
        .map(|w| {
            let mut p = [0.0; MAX_DIM];
            for d in 0..dim {
                p[d] = n * (w[1][d] - w[0][d]);
            }
            p
        })
        .collect()
}

/// de Casteljau evaluation of coordinate `d` of a curve at u.
fn de_casteljau(control: &[Point], d: usize, u: f64) -> f64 {
    let n = control.len();
    if n == 0 {
        return 0.0;
    }
    // Small degrees (the common case) avoid clearing the large scratch.
    if n <= 16 {
        de_casteljau_in(&mut [0.0; 16][..n], control, d, u)
    } else {
        de_casteljau_in(&mut [0.0; MAX_POINTS][..n], control, d, u)
    }
}

fn de_casteljau_in(b: &mut [f64], control: &[Point], d: usize, u: f64) -> f64 {
    let n = b.len();
    for (bi, p) in b.iter_mut().zip(control) {
        *bi = p[d];
    }
    let v = 1.0 - u;
    for r in 1..n {
        for i in 0..n - r {
            b[i] = v * b[i] + u * b[i + 1];
        }
    }
    b[0]
}

/// Splits a Bezier curve at u into the control points of its two halves
/// (the two sides of de Casteljau's triangle).
pub fn split(control: &[Point], dim: usize, u: f64) -> (Vec<Point>, Vec<Point>) {
    let n = control.len();
    let mut work = control.to_vec();
    let mut left = Vec::with_capacity(n);
    let mut right = Vec::with_capacity(n);
    left.push(work[0]);
    right.push(work[n - 1]);
    for r in 1..n {
        for i in 0..n - r {
            for d in 0..dim {
                work[i][d] = (1.0 - u) * work[i][d] + u * work[i + 1][d];
            }
        }
        left.push(work[0]);
        right.push(work[n - 1 - r]);
    }
    right.reverse();
    (left, right)
}

impl BezierSpline {
    /// Segments over `breaks` (strictly increasing), with `degree + 1`
    /// control points each in `control`, segment after segment.
    pub fn new(breaks: Vec<f64>, dim: usize, degree: usize, control: Vec<Point>) -> Self {
        let per = degree + 1;
        let mut first = Vec::with_capacity(control.len());
        let mut second = Vec::with_capacity(control.len());
        for seg in control.chunks_exact(per) {
            let h = hodograph(seg, dim);
            second.extend(hodograph(&h, dim));
            first.extend(h);
        }
        Self {
            breaks,
            dim,
            degree,
            control,
            first,
            second,
        }
    }

    /// One Bezier curve on `[a, b]`.
    pub fn single(control: Vec<Point>, dim: usize, domain: [f64; 2]) -> Self {
        let degree = control.len() - 1;
        Self::new(domain.to_vec(), dim, degree, control)
    }

    /// The same curve with segment `segment` split at local parameter u
    /// (`0 < u < 1`) into two segments.
    pub fn split_segment(&self, segment: usize, u: f64) -> Self {
        let per = self.degree + 1;
        let (t0, t1) = (self.breaks[segment], self.breaks[segment + 1]);
        let (left, right) = split(
            &self.control[segment * per..(segment + 1) * per],
            self.dim,
            u,
        );
        let mut breaks = self.breaks.clone();
        breaks.insert(segment + 1, t0 + u * (t1 - t0));
        let mut control = self.control[..segment * per].to_vec();
        control.extend(left);
        control.extend(right);
        control.extend_from_slice(&self.control[(segment + 1) * per..]);
        Self::new(breaks, self.dim, self.degree, control)
    }

    /// Segment `segment` at its local `u` (of length `h`): de Casteljau on
    /// the points and both hodographs.
    fn evaluate_local(&self, segment: usize, u: f64, h: f64, order: Order) -> Jet {
        let n = self.degree;
        let mut jet = Jet::default();
        let c = &self.control[segment * (n + 1)..(segment + 1) * (n + 1)];
        for d in 0..self.dim {
            jet.value[d] = de_casteljau(c, d, u);
        }
        if order >= Order::First && n >= 1 {
            let c1 = &self.first[segment * n..(segment + 1) * n];
            for d in 0..self.dim {
                jet.d1[d] = de_casteljau(c1, d, u) / h;
            }
            if order == Order::Second && n >= 2 {
                let c2 = &self.second[segment * (n - 1)..(segment + 1) * (n - 1)];
                for d in 0..self.dim {
                    jet.d2[d] = de_casteljau(c2, d, u) / (h * h);
                }
            }
        }
        jet
    }
}

impl Curve for BezierSpline {
    fn dimension(&self) -> usize {
        self.dim
    }

    fn breaks(&self) -> &[f64] {
        &self.breaks
    }

    fn degree(&self) -> usize {
        self.degree
    }

    /// de Casteljau on the points and both hodographs: about 3 n^2 / 2
    /// multiply-adds per dimension for n = degree + 1 points.
    fn cost(&self) -> f64 {
        let n = (self.degree + 1) as f64;
        1.5 * n * n * self.dim as f64
    }

    fn evaluate(&self, segment: usize, t: f64, order: Order) -> Jet {
        let t0 = self.breaks[segment];
        let h = self.breaks[segment + 1] - t0;
        self.evaluate_local(segment, (t - t0) / h, h, order)
    }

    /// `u = offset / h`: t is never formed.
    fn evaluate_run_at_offsets(
        &self,
        segment: usize,
        offsets: &[f64],
        order: Order,
        out: &mut SampleSet,
    ) -> f64 {
        let h = self.breaks[segment + 1] - self.breaks[segment];
        for &offset in offsets {
            let jet = self.evaluate_local(segment, offset / h, h, order);
            super::sampling::push_jet(out, &jet, order, None);
        }
        super::largest_magnitude(offsets)
    }

    fn local_polynomial(&self, segment: usize) -> Vec<Vec<f64>> {
        self.bernstein(segment)
            .iter()
            .map(|c| poly::bernstein_to_monomial(c))
            .collect()
    }

    /// The control points themselves.
    fn bernstein(&self, segment: usize) -> Vec<Vec<f64>> {
        let n = self.degree;
        let c = &self.control[segment * (n + 1)..(segment + 1) * (n + 1)];
        (0..self.dim)
            .map(|d| c.iter().map(|p| p[d]).collect())
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p2(x: f64, y: f64) -> Point {
        [x, y, 0.0, 0.0]
    }

    #[test]
    fn cubic_ends_and_tangents() {
        let c = BezierSpline::single(
            vec![p2(0.0, 0.0), p2(1.0, 2.0), p2(3.0, 3.0), p2(4.0, 0.0)],
            2,
            [0.0, 1.0],
        );
        let a = c.evaluate(0, 0.0, Order::First);
        let b = c.evaluate(0, 1.0, Order::First);
        assert_eq!(
            (a.value[0], a.value[1], b.value[0], b.value[1]),
            (0.0, 0.0, 4.0, 0.0)
        );
        assert_eq!((a.d1[0], a.d1[1]), (3.0, 6.0));
        assert_eq!((b.d1[0], b.d1[1]), (3.0, -9.0));
        // Bernstein weights at u = 1/2: 1/8, 3/8, 3/8, 1/8.
        let m = c.evaluate(0, 0.5, Order::Value);
        assert_eq!(m.value[0], (0.0 + 3.0 + 9.0 + 4.0) / 8.0);
        // Monomial form: x = 3u + 3u^2 - 2u^3.
        assert_eq!(c.local_polynomial(0)[0], vec![0.0, 3.0, 3.0, -2.0]);
    }

    #[test]
    fn splitting_keeps_the_curve() {
        let c = BezierSpline::single(
            vec![
                p2(0.0, 0.0),
                p2(1.0, 2.0),
                p2(3.0, 3.0),
                p2(4.0, 0.0),
                p2(5.0, 5.0),
            ],
            2,
            [0.0, 2.0],
        );
        let s = c.split_segment(0, 0.3);
        assert_eq!(s.breaks(), &[0.0, 0.6, 2.0]);
        for k in 0..=20 {
            let t = 2.0 * k as f64 / 20.0;
            let seg = usize::from(t >= 0.6);
            let (a, b) = (
                c.evaluate(0, t, Order::Second),
                s.evaluate(seg, t, Order::Second),
            );
            for d in 0..2 {
                assert!((a.value[d] - b.value[d]).abs() < 1e-12);
                assert!((a.d1[d] - b.d1[d]).abs() < 1e-11);
                assert!((a.d2[d] - b.d2[d]).abs() < 1e-10);
            }
        }
    }
}
