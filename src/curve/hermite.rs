//! Cubic Hermite interpolation (course notes, "Cubic Hermite Interpolation").
//!
//! On a segment with local parameter u in [0, 1], `P(u) = a u^3 + b u^2 + c u + d`
//! is fixed by `h0 = P(0)`, `h1 = P(1)`, `h2 = P'(0)`, `h3 = P'(1)`; the
//! Hermite basis matrix gives `[a b c d] = [[2,-2,1,1],[-3,3,-2,-1],[0,0,1,0],[1,0,0,0]] h`,
//! i.e. `P = h0 H0 + h1 H1 + h2 H2 + h3 H3` with `H0 = 2u^3-3u^2+1`,
//! `H1 = -2u^3+3u^2`, `H2 = u^3-2u^2+u`, `H3 = u^3-u^2`.
//! Tangents given per unit of `t` become `h2 = h m0`, `h3 = h m1` on a segment
//! of length h.

use super::{PiecewisePolynomial, Point};

/// Local coefficients `[d, c, b, a]` (lowest power first) of the cubic with
/// end values `h0`, `h1` and end derivatives (in u) `h2`, `h3`.
#[inline]
pub fn hermite_cubic(h0: f64, h1: f64, h2: f64, h3: f64) -> [f64; 4] {
    [
        h0,
        h2,
        -3.0 * h0 + 3.0 * h1 - 2.0 * h2 - h3,
        2.0 * h0 - 2.0 * h1 + h2 + h3,
    ]
}

/// The Hermite basis at `u` and its first two derivatives in u:
/// `[value, d/du, d2/du2]`, each `[H0, H1, H2, H3]` (end values, then end
/// derivatives, as in the module's formula).
#[inline]
pub fn basis(u: f64) -> [[f64; 4]; 3] {
    let (u2, u3) = (u * u, u * u * u);
    [
        [
            2.0 * u3 - 3.0 * u2 + 1.0,
            -2.0 * u3 + 3.0 * u2,
            u3 - 2.0 * u2 + u,
            u3 - u2,
        ],
        [
            6.0 * u2 - 6.0 * u,
            -6.0 * u2 + 6.0 * u,
            3.0 * u2 - 4.0 * u + 1.0,
            3.0 * u2 - 2.0 * u,
        ],
        [
            12.0 * u - 6.0,
            -12.0 * u + 6.0,
            6.0 * u - 4.0,
            6.0 * u - 2.0,
        ],
    ]
}

/// The C1 piecewise cubic through `(times[i], values[i])` whose derivative
/// with respect to t leaves key i with `out_tangents[i]` and arrives at key
/// i + 1 with `in_tangents[i + 1]` (so `out_tangents` last and
/// `in_tangents` first entries are unused).
pub fn hermite(
    times: &[f64],
    values: &[Point],
    out_tangents: &[Point],
    in_tangents: &[Point],
    dim: usize,
) -> PiecewisePolynomial {
    PiecewisePolynomial::from_segments(times.to_vec(), dim, 3, |i, out| {
        let h = times[i + 1] - times[i];
        for d in 0..dim {
            let c = hermite_cubic(
                values[i][d],
                values[i + 1][d],
                h * out_tangents[i][d],
                h * in_tangents[i + 1][d],
            );
            out[4 * d..4 * d + 4].copy_from_slice(&c);
        }
    })
    .ending_at(values[values.len() - 1])
}

/// The C1 piecewise cubic through the keys with derivative `slopes[i]`
/// (dP/dt) at key i: the form of every spline that is fixed by its knot slopes.
pub fn from_slopes(
    times: &[f64],
    values: &[Point],
    slopes: &[Point],
    dim: usize,
) -> PiecewisePolynomial {
    hermite(times, values, slopes, slopes, dim)
}

/// Coordinate `d` of every point.
pub fn column(values: &[Point], d: usize) -> Vec<f64> {
    values.iter().map(|p| p[d]).collect()
}

/// Per-dimension columns of slopes, gathered back into points.
pub fn gather(columns: &[Vec<f64>]) -> Vec<Point> {
    let n = columns.first().map_or(0, Vec::len);
    (0..n)
        .map(|i| {
            let mut p = [0.0; crate::curve::MAX_DIM];
            for (d, col) in columns.iter().enumerate() {
                p[d] = col[i];
            }
            p
        })
        .collect()
}

/// Secant slopes `(y[i+1] - y[i]) / (x[i+1] - x[i])` and spacings.
pub fn secants(x: &[f64], y: &[f64]) -> (Vec<f64>, Vec<f64>) {
    let h: Vec<f64> = x.windows(2).map(|w| w[1] - w[0]).collect();
    let m = y
        .windows(2)
        .zip(&h)
        .map(|(w, h)| (w[1] - w[0]) / h)
        .collect();
    (h, m)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::curve::{Curve, Order, Variable};

    #[test]
    fn basis_functions_are_the_course_polynomials() {
        // Columns of the basis matrix: H0..H3, lowest power first.
        assert_eq!(hermite_cubic(1.0, 0.0, 0.0, 0.0), [1.0, 0.0, -3.0, 2.0]);
        assert_eq!(hermite_cubic(0.0, 1.0, 0.0, 0.0), [0.0, 0.0, 3.0, -2.0]);
        assert_eq!(hermite_cubic(0.0, 0.0, 1.0, 0.0), [0.0, 1.0, -2.0, 1.0]);
        assert_eq!(hermite_cubic(0.0, 0.0, 0.0, 1.0), [0.0, 0.0, -1.0, 1.0]);
    }

    #[test]
    fn course_example_and_tangent_scaling() {
        // P(0)=1, P(1)=1, P'(0)=0, P'(1)=1: P = t^3 - t^2 + 1.
        let c = hermite(
            &[0.0, 1.0],
            &[[1.0; 4]; 2],
            &[[0.0; 4]; 2],
            &[[1.0; 4]; 2],
            1,
        );
        assert_eq!(c.local_polynomial(0), vec![vec![1.0, 0.0, -1.0, 1.0]]);
        // Same data on [0, 2]: the tangent is per unit of t, so P'(2) = 1.
        let c = hermite(
            &[0.0, 2.0],
            &[[1.0; 4]; 2],
            &[[0.0; 4]; 2],
            &[[1.0; 4]; 2],
            1,
        );
        let j = c.evaluate(0, 2.0, Order::Second);
        assert_eq!((j.value[0], j.d1[0]), (1.0, 1.0));
        // P(t) = 1 + (-2 u^2 + 2 u^3), u = t/2: P'' at t=2 is (-4 + 12)/4 = 2.
        assert_eq!(j.d2[0], 2.0);
        assert_eq!(
            c.polynomial(0, Variable::Shifted),
            vec![vec![1.0, 0.0, -0.5, 0.25]]
        );
    }
}
