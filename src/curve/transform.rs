//! Affine maps of a resulting curve: `x -> A x + b`. Applied to the curve's
//! output (values, derivatives, coefficients), so the samples always equal
//! the transformed samples of the untransformed curve, whatever the method.

use super::{Curve, Jet, MAX_DIM, Order, Point, RoughPoint, SampleSet, SegmentForm, Variable};

/// `x -> linear * x + offset` in `dim` dimensions.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Affine {
    pub dim: usize,
    pub linear: [[f64; MAX_DIM]; MAX_DIM],
    pub offset: Point,
}

impl Affine {
    /// The identity of dimension `dim`.
    pub fn identity(dim: usize) -> Self {
        let mut linear = [[0.0; MAX_DIM]; MAX_DIM];
        for (i, row) in linear.iter_mut().enumerate() {
            row[i] = 1.0;
        }
        Self {
            dim,
            linear,
            offset: [0.0; MAX_DIM],
        }
    }

    /// Translate, rotate, scale composed as `T R S` (scale first, as glTF).
    /// `rotation` is a `dim x dim` rotation matrix (or `None`).
    pub fn trs(
        dim: usize,
        translate: Point,
        rotation: Option<[[f64; MAX_DIM]; MAX_DIM]>,
        scale: Point,
    ) -> Self {
        let r = rotation.unwrap_or(Self::identity(dim).linear);
        let mut linear = [[0.0; MAX_DIM]; MAX_DIM];
        for i in 0..dim {
            for j in 0..dim {
                linear[i][j] = r[i][j] * scale[j];
            }
        }
        Self {
            dim,
            linear,
            offset: translate,
        }
    }

    /// `A v` (a direction: derivatives, higher coefficients).
    pub fn vector(&self, v: &Point) -> Point {
        let mut out = [0.0; MAX_DIM];
        for (i, o) in out.iter_mut().enumerate().take(self.dim) {
            *o = (0..self.dim).map(|j| self.linear[i][j] * v[j]).sum();
        }
        out
    }

    /// `A p + b` (a position).
    pub fn point(&self, p: &Point) -> Point {
        let mut out = self.vector(p);
        for (o, b) in out.iter_mut().zip(&self.offset).take(self.dim) {
            *o += b;
        }
        out
    }

    /// Maps per-dimension coefficient vectors (lowest power first): power k
    /// across the dimensions is a vector; the constant term also moves by b.
    /// With `positions`, every entry is a position (Bezier control points).
    fn coefficients(&self, c: Vec<Vec<f64>>, positions: bool) -> Vec<Vec<f64>> {
        let len = c.first().map_or(0, Vec::len);
        let mut out = vec![vec![0.0; len]; self.dim];
        for k in 0..len {
            let mut v = [0.0; MAX_DIM];
            for d in 0..self.dim {
                v[d] = c[d][k];
            }
            let w = if positions || k == 0 {
                self.point(&v)
            } else {
                self.vector(&v)
            };
            for d in 0..self.dim {
                out[d][k] = w[d];
            }
        }
        out
    }
}

/// A curve seen through an affine map.
pub struct Transformed {
    inner: Box<dyn Curve>,
    map: Affine,
}

impl Transformed {
    /// `map` must have the curve's dimension.
    pub fn new(inner: Box<dyn Curve>, map: Affine) -> Self {
        Self { inner, map }
    }
}

impl Curve for Transformed {
    fn dimension(&self) -> usize {
        self.inner.dimension()
    }

    fn breaks(&self) -> &[f64] {
        self.inner.breaks()
    }

    fn degree(&self) -> usize {
        self.inner.degree()
    }

    fn segment_degree(&self, segment: usize) -> usize {
        self.inner.segment_degree(segment)
    }

    /// A time-value Bezier stays one when the map keeps each dimension to
    /// itself, or when every dimension's handles share their times;
    /// otherwise a control point would need one time per dimension.
    fn form(&self, segment: usize) -> SegmentForm {
        match self.inner.form(segment) {
            SegmentForm::TimeValueBezier(times) => {
                let diagonal = (0..self.map.dim)
                    .all(|i| (0..self.map.dim).all(|j| i == j || self.map.linear[i][j] == 0.0));
                if diagonal || times.iter().all(|x| *x == times[0]) {
                    SegmentForm::TimeValueBezier(times)
                } else {
                    SegmentForm::Other(
                        "is a Bezier in (time, value) whose handles differ in time between dimensions, which the transform mixes: no control point has one time; sample it instead"
                            .into(),
                    )
                }
            }
            form => form,
        }
    }

    fn evaluate(&self, segment: usize, t: f64, order: Order) -> Jet {
        let j = self.inner.evaluate(segment, t, order);
        Jet {
            value: self.map.point(&j.value),
            d1: self.map.vector(&j.d1),
            d2: self.map.vector(&j.d2),
        }
    }

    /// The inner curve's offsets (whatever it rounds at) into `out`, then
    /// the map on the rows it appended, in place.
    fn evaluate_run_at_offsets(
        &self,
        segment: usize,
        offsets: &[f64],
        order: Order,
        out: &mut SampleSet,
    ) -> f64 {
        let dim = self.inner.dimension().max(1);
        let starts = [out.values.len(), out.d1.len(), out.d2.len()];
        let scale = self
            .inner
            .evaluate_run_at_offsets(segment, offsets, order, out);
        let map_rows = |rows: &mut [f64], map: &dyn Fn(&Point) -> Point| {
            for row in rows.chunks_exact_mut(dim) {
                let mut p = [0.0; MAX_DIM];
                p[..dim].copy_from_slice(row);
                row.copy_from_slice(&map(&p)[..dim]);
            }
        };
        map_rows(&mut out.values[starts[0]..], &|p| self.map.point(p));
        map_rows(&mut out.d1[starts[1]..], &|p| self.map.vector(p));
        map_rows(&mut out.d2[starts[2]..], &|p| self.map.vector(p));
        scale
    }

    fn local_polynomial(&self, segment: usize) -> Vec<Vec<f64>> {
        self.map
            .coefficients(self.inner.local_polynomial(segment), false)
    }

    /// An affine map keeps where the speed is rough (a singular map can
    /// only make it smoother, which costs a split and nothing else).
    fn rough_points(&self, segment: usize) -> Vec<RoughPoint> {
        self.inner.rough_points(segment)
    }

    fn held_before_start(&self) -> Option<Point> {
        self.inner.held_before_start().map(|p| self.map.point(&p))
    }

    fn linear_ends(&self) -> Option<[Point; 2]> {
        self.inner
            .linear_ends()
            .map(|[a, b]| [self.map.vector(&a), self.map.vector(&b)])
    }

    fn cost(&self) -> f64 {
        let dim = self.inner.dimension() as f64;
        self.inner.cost() + 3.0 * dim * dim
    }

    fn polynomial(&self, segment: usize, variable: Variable) -> Vec<Vec<f64>> {
        self.map
            .coefficients(self.inner.polynomial(segment, variable), false)
    }

    fn bernstein(&self, segment: usize) -> Vec<Vec<f64>> {
        self.map.coefficients(self.inner.bernstein(segment), true)
    }

    fn reported_bernstein(&self, segment: usize) -> Vec<Vec<f64>> {
        self.map
            .coefficients(self.inner.reported_bernstein(segment), true)
    }

    /// The inner curve's control values on the part (computed there as
    /// accurately as it can), then the map, as for the whole segment.
    fn bernstein_on(&self, segment: usize, part: [f64; 2]) -> Vec<Vec<f64>> {
        self.map
            .coefficients(self.inner.bernstein_on(segment, part), true)
    }

    /// An affine map keeps where a high-degree piece needs cutting.
    fn conditioning_cuts(&self, segment: usize) -> Vec<f64> {
        self.inner.conditioning_cuts(segment)
    }

    /// An affine map moves a rational curve's points and keeps its weights.
    fn bernstein_weights(&self, segment: usize) -> Option<Vec<f64>> {
        self.inner.bernstein_weights(segment)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::curve::linear::linear;

    #[test]
    fn maps_values_derivatives_and_coefficients() {
        let c = linear(
            &[0.0, 2.0],
            &[[0.0, 0.0, 0.0, 0.0], [2.0, 0.0, 0.0, 0.0]],
            2,
        );
        // Rotate by 90 degrees, scale x by 3, translate by (1, 1).
        let rot = [
            [0.0, -1.0, 0.0, 0.0],
            [1.0, 0.0, 0.0, 0.0],
            [0.0; 4],
            [0.0; 4],
        ];
        let map = Affine::trs(2, [1.0, 1.0, 0.0, 0.0], Some(rot), [3.0, 1.0, 1.0, 1.0]);
        let t = Transformed::new(Box::new(c), map);
        let j = t.evaluate(0, 1.0, Order::First);
        assert_eq!((j.value[0], j.value[1]), (1.0, 4.0));
        assert_eq!((j.d1[0], j.d1[1]), (0.0, 3.0));
        assert_eq!(t.local_polynomial(0), vec![vec![1.0, 0.0], vec![1.0, 6.0]]);
        assert_eq!(t.bernstein(0), vec![vec![1.0, 1.0], vec![1.0, 7.0]]);
    }
}
