//! The C2 interpolating cubic spline, written as a Hermite cubic per segment
//! whose knot slopes `s_i` solve (scipy's `CubicSpline` formulation)
//! `dx_i s_{i-1} + 2 (dx_{i-1} + dx_i) s_i + dx_{i-1} s_{i+1}
//!  = 3 (dx_i m_{i-1} + dx_{i-1} m_i)` at every interior knot, with `dx_i`
//! the spacings and `m_i` the secant slopes, plus one end condition per end.
//! Two and three keys follow scipy: not-a-knot on two keys is the line, on
//! three the parabola through them.

use super::hermite::{column, from_slopes, gather, secants};
use super::tridiagonal::{CyclicTridiagonal, Tridiagonal};
use super::{PiecewisePolynomial, Point};

/// The end conditions of the spline. (The slopes of `Clamped` are points
/// here; on the wire each is a number or one number per dimension.)
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[derive(serde::Deserialize, serde::Serialize, schemars::JsonSchema)]
#[serde(rename_all = "snake_case")]
#[schemars(rename = "BoundaryCondition")]
pub enum BoundaryCondition<S = Point> {
    /// The first two and the last two pieces are one cubic each.
    #[default]
    NotAKnot,
    /// Zero second derivative at both ends.
    Natural,
    /// C2 across the join of the last key to the first (which must repeat it).
    Periodic,
    /// Given first derivatives (dP/dt) at the start and at the end.
    Clamped(S, S),
}

/// The cubic spline through the keys (at least two; periodic needs the last
/// value equal to the first, which the caller checks).
pub fn cubic_spline(
    times: &[f64],
    values: &[Point],
    dim: usize,
    bc: BoundaryCondition,
) -> PiecewisePolynomial {
    let columns: Vec<Vec<f64>> = (0..dim).map(|d| column(values, d)).collect();
    let slopes = knot_slopes(times, &columns, bc);
    from_slopes(times, values, &gather(&slopes), dim)
}

/// Knot slopes of every coordinate. The matrix depends on the times and the
/// end conditions only, so it is factored once for all coordinates.
fn knot_slopes(x: &[f64], columns: &[Vec<f64>], bc: BoundaryCondition) -> Vec<Vec<f64>> {
    let dx: Vec<f64> = x.windows(2).map(|w| w[1] - w[0]).collect();
    if let Some(slopes) = few_key_slopes(x, &dx, columns, bc) {
        return slopes;
    }
    let secant = |y: &[f64]| secants(x, y).1;
    match bc {
        BoundaryCondition::NotAKnot => not_a_knot_slopes(x, &dx, columns),
        BoundaryCondition::Natural => {
            // 2 s0 + s1 = 3 m0 and s_{n-2} + 2 s_{n-1} = 3 m_{n-2}.
            let n = x.len();
            let (mut lower, mut diag, mut upper) = interior_rows(&dx);
            diag[0] = 2.0;
            upper[0] = 1.0;
            lower[n - 1] = 1.0;
            diag[n - 1] = 2.0;
            let system = Tridiagonal::new(lower, &diag, &upper);
            columns
                .iter()
                .map(|y| {
                    let m = secant(y);
                    let mut s = interior_rhs(&dx, &m);
                    s[0] = 3.0 * m[0];
                    s[n - 1] = 3.0 * m[n - 2];
                    system.solve(&mut s);
                    s
                })
                .collect()
        }
        BoundaryCondition::Clamped(a, b) => {
            let n = x.len();
            let (lower, mut diag, upper) = interior_rows(&dx);
            diag[0] = 1.0;
            diag[n - 1] = 1.0;
            let system = Tridiagonal::new(lower, &diag, &upper);
            columns
                .iter()
                .enumerate()
                .map(|(d, y)| {
                    let mut s = interior_rhs(&dx, &secant(y));
                    s[0] = a[d];
                    s[n - 1] = b[d];
                    system.solve(&mut s);
                    s
                })
                .collect()
        }
        BoundaryCondition::Periodic => periodic_slopes(&dx, columns, secant),
    }
}

/// The slopes of not-a-knot and periodic splines on two or three keys,
/// which have closed forms (the line, the parabola, one common slope).
fn few_key_slopes(
    x: &[f64],
    dx: &[f64],
    columns: &[Vec<f64>],
    bc: BoundaryCondition,
) -> Option<Vec<Vec<f64>>> {
    let secant = |y: &[f64]| secants(x, y).1;
    let slopes = match (x.len(), bc) {
        (2, BoundaryCondition::NotAKnot | BoundaryCondition::Periodic) => {
            columns.iter().map(|y| vec![secant(y)[0]; 2]).collect()
        }
        // The parabola through the three keys: p' = m0 + c (2t - x0 - x1).
        (3, BoundaryCondition::NotAKnot) => columns
            .iter()
            .map(|y| {
                let m = secant(y);
                let c = (m[1] - m[0]) / (x[2] - x[0]);
                vec![
                    m[0] - c * dx[0],
                    m[0] + c * dx[0],
                    m[0] + c * (dx[0] + 2.0 * dx[1]),
                ]
            })
            .collect(),
        (3, BoundaryCondition::Periodic) => columns
            .iter()
            .map(|y| {
                let m = secant(y);
                let t = (m[0] / dx[0] + m[1] / dx[1]) / (1.0 / dx[0] + 1.0 / dx[1]);
                vec![t; 3]
            })
            .collect(),
        _ => return None,
    };
    Some(slopes)
}

/// The interior rows `dx_i s_{i-1} + 2 (dx_{i-1} + dx_i) s_i + dx_{i-1}
/// s_{i+1}` of the slopes' system (lower, diagonal, upper); the end rows,
/// zero here, follow from the end condition.
fn interior_rows(dx: &[f64]) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let n = dx.len() + 1;
    let mut lower = vec![0.0; n];
    let mut diag = vec![0.0; n];
    let mut upper = vec![0.0; n];
    for i in 1..n - 1 {
        lower[i] = dx[i];
        diag[i] = 2.0 * (dx[i - 1] + dx[i]);
        upper[i] = dx[i - 1];
    }
    (lower, diag, upper)
}

/// The interior right-hand sides `3 (dx_i m_{i-1} + dx_{i-1} m_i)` for the
/// secant slopes `m`; the end entries 0.
fn interior_rhs(dx: &[f64], m: &[f64]) -> Vec<f64> {
    let n = dx.len() + 1;
    let mut rhs = vec![0.0; n];
    for i in 1..n - 1 {
        rhs[i] = 3.0 * (dx[i] * m[i - 1] + dx[i - 1] * m[i]);
    }
    rhs
}

/// Not-a-knot slopes on four or more keys. The not-a-knot end rows are
/// not diagonally dominant. Row 0, dx1 s0 + (x2 - x0) s1 = b0, is
/// subtracted from row 1, leaving (dx0 + dx1) s1 + dx0 s2 = b1 - b0 (and
/// likewise at the end): rows 1..n-2 are then a dominant system, solved
/// stably, and the end slopes follow from the end rows.
fn not_a_knot_slopes(x: &[f64], dx: &[f64], columns: &[Vec<f64>]) -> Vec<Vec<f64>> {
    let n = x.len();
    let (mut lower, mut diag, mut upper) = interior_rows(dx);
    let d0 = x[2] - x[0];
    let d1 = x[n - 1] - x[n - 3];
    diag[1] = dx[0] + dx[1];
    diag[n - 2] = dx[n - 3] + dx[n - 2];
    lower[1] = 0.0;
    upper[n - 2] = 0.0;
    let system = Tridiagonal::new(lower[1..n - 1].to_vec(), &diag[1..n - 1], &upper[1..n - 1]);
    columns
        .iter()
        .map(|y| {
            let m = secants(x, y).1;
            let b0 = ((dx[0] + 2.0 * d0) * dx[1] * m[0] + dx[0] * dx[0] * m[1]) / d0;
            let b1 = (dx[n - 2] * dx[n - 2] * m[n - 3]
                + (2.0 * d1 + dx[n - 2]) * dx[n - 3] * m[n - 2])
                / d1;
            let mut s = interior_rhs(dx, &m);
            s[1] -= b0;
            s[n - 2] -= b1;
            system.solve(&mut s[1..n - 1]);
            s[0] = (b0 - d0 * s[1]) / dx[1];
            s[n - 1] = (b1 - d1 * s[n - 2]) / dx[n - 3];
            s
        })
        .collect()
}

/// Slopes of the periodic spline on n >= 4 keys: the n - 1 distinct knots
/// form a cyclic system (the knot before 0 is n - 2).
fn periodic_slopes(
    dx: &[f64],
    columns: &[Vec<f64>],
    secant: impl Fn(&[f64]) -> Vec<f64>,
) -> Vec<Vec<f64>> {
    let k = dx.len(); // unknowns s_0..s_{k-1}; s_k = s_0
    let prev = |i: usize| if i == 0 { k - 1 } else { i - 1 };
    let mut lower = vec![0.0; k];
    let mut diag = vec![0.0; k];
    let mut upper = vec![0.0; k];
    for i in 0..k {
        lower[i] = dx[i];
        diag[i] = 2.0 * (dx[prev(i)] + dx[i]);
        upper[i] = dx[prev(i)];
    }
    let (top_right, bottom_left) = (lower[0], upper[k - 1]);
    lower[0] = 0.0;
    upper[k - 1] = 0.0;
    let system = CyclicTridiagonal::new(lower, &diag, &upper, top_right, bottom_left);
    columns
        .iter()
        .map(|y| {
            let m = secant(y);
            let mut s: Vec<f64> = (0..k)
                .map(|i| 3.0 * (dx[i] * m[prev(i)] + dx[prev(i)] * m[i]))
                .collect();
            system.solve(&mut s);
            s.push(s[0]);
            s
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::curve::{Curve, Order};

    fn p(x: f64) -> Point {
        [x, 0.0, 0.0, 0.0]
    }

    #[test]
    fn reproduces_a_cubic_with_not_a_knot() {
        // Not-a-knot is exact on cubics: y = t^3 - 2t.
        let x = [0.0, 0.5, 1.7, 2.0, 3.1, 4.0];
        let y: Vec<Point> = x.iter().map(|&t| p(t * t * t - 2.0 * t)).collect();
        let c = cubic_spline(&x, &y, 1, BoundaryCondition::NotAKnot);
        for (seg, t) in [(0, 0.2), (2, 1.9), (4, 3.5)] {
            let j = c.evaluate(seg, t, Order::Second);
            assert!((j.value[0] - (t * t * t - 2.0 * t)).abs() < 1e-12);
            assert!((j.d1[0] - (3.0 * t * t - 2.0)).abs() < 1e-11);
            assert!((j.d2[0] - 6.0 * t).abs() < 1e-10);
        }
    }

    #[test]
    fn natural_ends_have_zero_curvature_and_periodic_wraps() {
        let x = [0.0, 1.0, 2.5, 3.0, 4.5];
        let y = [p(0.0), p(1.0), p(-1.0), p(0.5), p(0.0)];
        let c = cubic_spline(&x, &y, 1, BoundaryCondition::Natural);
        assert!(c.evaluate(0, 0.0, Order::Second).d2[0].abs() < 1e-12);
        assert!(c.evaluate(3, 4.5, Order::Second).d2[0].abs() < 1e-12);
        let c = cubic_spline(&x, &y, 1, BoundaryCondition::Periodic);
        let (a, b) = (
            c.evaluate(0, 0.0, Order::Second),
            c.evaluate(3, 4.5, Order::Second),
        );
        assert!((a.d1[0] - b.d1[0]).abs() < 1e-12);
        assert!((a.d2[0] - b.d2[0]).abs() < 1e-11);
    }
}
