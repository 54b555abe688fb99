//! Piecewise quadratic C1 spline (course notes, "Splines cuadráticos").
//!
//! On segment i, with end values y_i, y_{i+1}, length h_i and slope d_i at its
//! start, `q(u) = y_i + h_i d_i u + (y_{i+1} - y_i - h_i d_i) u^2`. C1 fixes
//! the next start slope: `d_{i+1} = 2 (y_{i+1} - y_i) / h_i - d_i`. The one
//! free condition is the first slope: `start: "linear"` takes the first
//! secant (the first piece's leading coefficient is 0), `{"slope": s}` takes s.

use super::{PiecewisePolynomial, Point};

/// How the first piece starts. (The slope is a point here; on the wire a
/// number or one number per dimension.)
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[derive(serde::Deserialize, serde::Serialize, schemars::JsonSchema)]
#[serde(rename_all = "snake_case")]
#[schemars(rename = "QuadraticStart")]
pub enum QuadraticStart<S = Point> {
    /// The first piece is the straight line through the first two keys.
    #[default]
    Linear,
    /// The first piece leaves `t0` with these slopes (dP/dt, per dimension).
    Slope(S),
}

/// The C1 quadratic spline through the keys (at least two).
pub fn quadratic_spline(
    times: &[f64],
    values: &[Point],
    dim: usize,
    start: QuadraticStart,
) -> PiecewisePolynomial {
    let mut slope = match start {
        QuadraticStart::Linear => {
            let h = times[1] - times[0];
            let mut s = [0.0; super::MAX_DIM];
            for d in 0..dim {
                s[d] = (values[1][d] - values[0][d]) / h;
            }
            s
        }
        QuadraticStart::Slope(s) => s,
    };
    PiecewisePolynomial::from_segments(times.to_vec(), dim, 2, |i, out| {
        let h = times[i + 1] - times[i];
        for d in 0..dim {
            let (y0, y1) = (values[i][d], values[i + 1][d]);
            let c1 = h * slope[d];
            out[3 * d] = y0;
            out[3 * d + 1] = c1;
            out[3 * d + 2] = y1 - y0 - c1;
            slope[d] = 2.0 * (y1 - y0) / h - slope[d];
        }
    })
    .ending_at(values[values.len() - 1])
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::curve::{Curve, Order, Variable};

    #[test]
    fn course_example() {
        // (3, 2.5), (4.5, 1), (7, 2.5), (9, 0.5) with a1 = 0 (seed example 5).
        let p = |x: f64| [x, 0.0, 0.0, 0.0];
        let c = quadratic_spline(
            &[3.0, 4.5, 7.0, 9.0],
            &[p(2.5), p(1.0), p(2.5), p(0.5)],
            1,
            QuadraticStart::Linear,
        );
        let want = [[5.5, -1.0, 0.0], [18.46, -6.76, 0.64], [-91.3, 24.6, -1.6]];
        for (i, w) in want.iter().enumerate() {
            let g = &c.polynomial(i, Variable::Global)[0];
            for (a, b) in g.iter().zip(w) {
                assert!(
                    (a - b).abs() <= 1e-12 * b.abs().max(1.0),
                    "segment {i}: {g:?}"
                );
            }
        }
        let d = |seg, t| c.evaluate(seg, t, Order::First).d1[0];
        assert!((d(0, 4.5) - -1.0).abs() < 1e-12 && (d(1, 4.5) - -1.0).abs() < 1e-12);
        assert!((d(1, 7.0) - 2.2).abs() < 1e-12 && (d(2, 7.0) - 2.2).abs() < 1e-12);
    }
}
