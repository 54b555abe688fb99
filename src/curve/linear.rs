//! Piecewise linear interpolation: `P(u) = P_i + u (P_{i+1} - P_i)` on segment i.

use super::{PiecewisePolynomial, Point};

/// The polyline through `(times[i], values[i])`; needs at least two keys.
pub fn linear(times: &[f64], values: &[Point], dim: usize) -> PiecewisePolynomial {
    PiecewisePolynomial::from_segments(times.to_vec(), dim, 1, |i, out| {
        for d in 0..dim {
            out[2 * d] = values[i][d];
            out[2 * d + 1] = values[i + 1][d] - values[i][d];
        }
    })
    .ending_at(values[values.len() - 1])
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::curve::{Curve, Order, Variable};

    #[test]
    fn course_example_one_over_x() {
        // f(x) = 1/x at 1, 2, 4 (seed example 4).
        let c = linear(&[1.0, 2.0, 4.0], &[[1.0; 4], [0.5; 4], [0.25; 4]], 1);
        assert_eq!(c.polynomial(0, Variable::Global), vec![vec![1.5, -0.5]]);
        assert_eq!(c.polynomial(1, Variable::Global), vec![vec![0.75, -0.125]]);
        let j = c.evaluate(1, 3.0, Order::First);
        assert_eq!((j.value[0], j.d1[0]), (0.375, -0.125));
    }
}
