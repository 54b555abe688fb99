//! The cubic smoothing spline of noisy points, as scipy's
//! `make_smoothing_spline` makes it: the natural cubic spline `f` with
//! knots at every `x_i` that minimizes `sum (y_i - f(x_i))^2 + lambda
//! integral f''^2`, with lambda given or chosen by generalised
//! cross-validation (Wahba 1990, "Spline models for observational data",
//! 4.3): `GCV(lambda) = (|y - f(x)|^2 / n) / (1 - tr(A) / n)^2`, A the hat
//! matrix, minimized by Brent's bounded search on (0, n) to 1e-5 (scipy's
//! `minimize_scalar(method="bounded")`, reproduced step for step).
//!
//! The basis is scipy's: cubic B-splines on the knots `x_0 x_0 x_0 x_0 x_1
//! ... x_{n-2} x_{n-1} x_{n-1} x_{n-1} x_{n-1}`, whose two first and two last
//! coefficients are tied so that `f'' = 0` at the ends (n free coefficients
//! `c`, the B-spline's `T c`), and its penalty matrix E of divided
//! differences (scipy's `wE`, Hutchinson & de Hoog 1985). The coefficients
//! solve the normal equations `(X^T X + lambda X^T E) c = X^T y` (X the
//! collocation matrix, square), the same `c` scipy's `(X + lambda E) c = y`
//! gives; tr(A) is `sum (M^{-1})_ij (X^T X)_ij` over the band, M's inverse
//! band by Hutchinson & de Hoog's recurrence on its Cholesky factor.

use super::banded::{Band, BandCholesky};
use super::bspline::nonzero_basis;
use super::search;

/// The fewest points a smoothing spline takes (scipy's too).
pub const MIN_POINTS: usize = 5;

/// Half-bandwidth of the normal equations: X has 3 nonzero B-splines per
/// row (a cubic B-spline is 0 at its first knot: X is tridiagonal after
/// the ties), E is 5-banded, so `X^T E` reaches 3 off the diagonal.
const BAND: usize = 3;

/// A cubic smoothing spline, as the clamped B-spline it is.
#[derive(Debug, Clone, PartialEq)]
pub struct Smoothed {
    /// The lambda used.
    pub lambda: f64,
    /// The knots: `x_0` four times, `x_1..x_{n-2}`, `x_{n-1}` four times.
    pub knots: Vec<f64>,
    /// The n + 2 B-spline coefficients.
    pub coefficients: Vec<f64>,
}

impl Smoothed {
    /// `f(x)` for `x` in `[x_0, x_{n-1}]`.
    pub fn value(&self, x: f64) -> f64 {
        let m = self.coefficients.len();
        let k = 3 + search::interval(&self.knots[3..m], x);
        let b = nonzero_basis(&self.knots, 3, k, x);
        (0..4).map(|r| b[r] * self.coefficients[k - 3 + r]).sum()
    }
}

/// The problem of one coordinate's smoothing: X and E in their bands, and
/// `X^T X`, `X^T E`.
struct Problem {
    n: usize,
    /// The knots of the B-splines.
    knots: Vec<f64>,
    /// `X[i][j]` for `j` in `i - 2..=i + 2`, at `j + 2 - i`.
    x: Vec<[f64; 5]>,
    /// `X^T X` and the symmetric part of `X^T E`, in their bands.
    xtx: Band,
    xte: Band,
    /// The ties: `c_[0] = alpha c_0 + c_1`, `c_[1] = beta c_0 + c_1`, and at
    /// the end `gamma`, `delta` likewise.
    ties: [f64; 4],
}

/// `prod_{k != i} (x_i - x_k)^-1` for each i: the coefficients of the
/// divided difference on `x` (scipy's `_coeff_of_divided_diff`).
fn divided_difference(x: &[f64]) -> Vec<f64> {
    (0..x.len())
        .map(|i| {
            let product: f64 = (0..x.len())
                .filter(|&k| k != i)
                .map(|k| x[i] - x[k])
                .product();
            1.0 / product
        })
        .collect()
}

impl Problem {
    fn new(x: &[f64]) -> Self {
        let n = x.len();
        let mut knots = vec![x[0]; 3];
        knots.extend_from_slice(x);
        knots.extend(std::iter::repeat_n(x[n - 1], 3));
        let ties = [
            x[2] + x[1] - 2.0 * x[0],
            x[2] - x[0],
            x[n - 1] - x[n - 3],
            2.0 * x[n - 1] - x[n - 2] - x[n - 3],
        ];
        // X = B T: B's row i has the cubic B-splines at x_i (columns k - 3
        // ..= k of the n + 2), T ties the first two and the last two.
        let m = n + 2;
        let mut rows = vec![[0.0; 5]; n];
        for (i, &xi) in x.iter().enumerate() {
            let k = 3 + search::interval(&knots[3..m], xi);
            let b = nonzero_basis(&knots, 3, k, xi);
            for r in 0..4 {
                let column = k - 3 + r;
                for (j, weight) in tied(column, n, &ties) {
                    let at = j + 2 - i;
                    rows[i][at] += weight * b[r];
                }
            }
        }
        // E as scipy's wE (weights 1), times 6.
        let mut e = vec![[0.0; 5]; n];
        let mut put = |column: usize, first_row: usize, values: &[f64], scale: f64| {
            for (r, v) in values.iter().enumerate() {
                let row = first_row + r;
                e[row][column + 2 - row] = 6.0 * scale * v;
            }
        };
        put(0, 0, &divided_difference(&x[..3]), 1.0);
        put(1, 0, &divided_difference(&x[..4]), 1.0);
        for j in 2..n - 2 {
            put(
                j,
                j - 2,
                &divided_difference(&x[j - 2..=j + 2]),
                x[j + 2] - x[j - 2],
            );
        }
        put(n - 2, n - 4, &divided_difference(&x[n - 4..]), -1.0);
        put(n - 1, n - 3, &divided_difference(&x[n - 3..]), 1.0);
        let xtx = transposed_product(&rows, &rows, n);
        let xte = transposed_product(&rows, &e, n);
        Self {
            n,
            knots,
            x: rows,
            xtx,
            xte,
            ties,
        }
    }

    /// The coefficients `c` at `lambda`, and the factor of M.
    fn solve(&self, lambda: f64, y: &[f64]) -> Option<(Vec<f64>, BandCholesky)> {
        let band = Band {
            entries: (self.xtx.entries.iter().zip(&self.xte.entries))
                .map(|(a, b)| a + lambda * b)
                .collect(),
            ..self.xtx.clone()
        };
        let factor = BandCholesky::new(band)?;
        // X^T y: row i of X gives y_i to each column it holds.
        let mut c = vec![0.0; self.n];
        for (i, row) in self.x.iter().enumerate() {
            for (at, &v) in row.iter().enumerate() {
                if let Some(j) = (i + at).checked_sub(2).filter(|&j| j < self.n) {
                    c[j] += v * y[i];
                }
            }
        }
        factor.solve(&mut c);
        Some((c, factor))
    }

    /// `X c`.
    fn apply(&self, c: &[f64]) -> Vec<f64> {
        self.x
            .iter()
            .enumerate()
            .map(|(i, row)| {
                row.iter()
                    .enumerate()
                    .filter_map(|(at, &v)| {
                        (i + at)
                            .checked_sub(2)
                            .filter(|&j| j < self.n)
                            .map(|j| v * c[j])
                    })
                    .sum()
            })
            .collect()
    }

    /// GCV at `lambda` (infinite where M is not positive definite in f64).
    fn gcv(&self, lambda: f64, y: &[f64]) -> f64 {
        let Some((c, factor)) = self.solve(lambda, y) else {
            return f64::INFINITY;
        };
        let fitted = self.apply(&c);
        let n = self.n as f64;
        let residual = y
            .iter()
            .zip(&fitted)
            .map(|(y, f)| (y - f).powi(2))
            .sum::<f64>()
            / n;
        let inverse = factor.inverse_band();
        let mut trace = 0.0;
        for i in 0..self.n {
            for j in i.saturating_sub(BAND)..=i {
                let product = inverse.at(i, j) * self.xtx.at(i, j);
                trace += if j == i { product } else { 2.0 * product };
            }
        }
        residual / (1.0 - trace / n).powi(2)
    }

    /// The B-spline's n + 2 coefficients from the n free ones.
    fn untie(&self, c: &[f64]) -> Vec<f64> {
        let n = self.n;
        let [alpha, beta, gamma, delta] = self.ties;
        let mut out = Vec::with_capacity(n + 2);
        out.push(c[0] * alpha + c[1]);
        out.push(c[0] * beta + c[1]);
        out.extend_from_slice(&c[1..n - 1]);
        out.push(c[n - 1] * gamma + c[n - 2]);
        out.push(c[n - 1] * delta + c[n - 2]);
        out
    }
}

/// The free coefficients (and weights) that B-spline coefficient `column`
/// (of n + 2) is made of: `c_[0] = alpha c_0 + c_1`, `c_[1] = beta c_0 +
/// c_1`, `c_[j] = c_{j - 1}` between, and the last two from the last two.
fn tied(column: usize, n: usize, ties: &[f64; 4]) -> Vec<(usize, f64)> {
    let [alpha, beta, gamma, delta] = *ties;
    match column {
        0 => vec![(0, alpha), (1, 1.0)],
        1 => vec![(0, beta), (1, 1.0)],
        c if c == n => vec![(n - 1, gamma), (n - 2, 1.0)],
        c if c == n + 1 => vec![(n - 1, delta), (n - 2, 1.0)],
        c => vec![(c - 1, 1.0)],
    }
}

/// `A^T B` of two 5-banded n x n matrices (rows as [`Problem::x`]), in a
/// band of half-width [`BAND`], symmetrized (`A^T B` is symmetric here:
/// the penalty's Gram matrix). Products farther off the diagonal are 0
/// (see [`BAND`]) and are not kept.
fn transposed_product(a: &[[f64; 5]], b: &[[f64; 5]], n: usize) -> Band {
    let mut upper = Band::zeros(n, BAND);
    let mut lower = Band::zeros(n, BAND);
    for k in 0..n {
        for (ai, &av) in a[k].iter().enumerate() {
            let Some(i) = (k + ai).checked_sub(2).filter(|&i| i < n) else {
                continue;
            };
            for (bj, &bv) in b[k].iter().enumerate() {
                let Some(j) = (k + bj).checked_sub(2).filter(|&j| j < n) else {
                    continue;
                };
                // (A^T B)[i][j] += A[k][i] B[k][j].
                if i.abs_diff(j) > BAND {
                    continue;
                }
                if j <= i {
                    *lower.at_mut(i, j) += av * bv;
                } else {
                    *upper.at_mut(j, i) += av * bv;
                }
            }
        }
    }
    for i in 0..n {
        for j in i.saturating_sub(BAND)..i {
            let mean = 0.5 * (lower.at(i, j) + upper.at(i, j));
            *lower.at_mut(i, j) = mean;
        }
    }
    lower
}

/// Brent's bounded minimization of `f` on `(a, b)` to `xatol`, as scipy's
/// `_minimize_scalar_bounded` does it (its golden-section and parabolic
/// steps, its tolerances `sqrt(2.2e-16) |x| + xatol / 3`, at most 500
/// evaluations): the x it ends at.
pub fn bounded_minimum(
    mut f: impl FnMut(f64) -> f64,
    (mut a, mut b): (f64, f64),
    xatol: f64,
) -> f64 {
    let sqrt_eps = 2.2e-16f64.sqrt();
    let golden_mean = 0.5 * (3.0 - 5f64.sqrt());
    let mut fulc = a + golden_mean * (b - a);
    let (mut nfc, mut xf) = (fulc, fulc);
    let (mut rat, mut e) = (0.0f64, 0.0f64);
    let mut fx = f(xf);
    let mut num = 1;
    let (mut ffulc, mut fnfc) = (fx, fx);
    let mut xm = 0.5 * (a + b);
    let mut tol1 = sqrt_eps * xf.abs() + xatol / 3.0;
    let mut tol2 = 2.0 * tol1;
    let sign = |v: f64| {
        if v > 0.0 {
            1.0
        } else if v < 0.0 {
            -1.0
        } else {
            0.0
        }
    };
    while (xf - xm).abs() > tol2 - 0.5 * (b - a) {
        let mut golden = true;
        if e.abs() > tol1 {
            golden = false;
            let mut r = (xf - nfc) * (fx - ffulc);
            let mut q = (xf - fulc) * (fx - fnfc);
            let mut p = (xf - fulc) * q - (xf - nfc) * r;
            q = 2.0 * (q - r);
            if q > 0.0 {
                p = -p;
            }
            q = q.abs();
            r = e;
            e = rat;
            if p.abs() < (0.5 * q * r).abs() && p > q * (a - xf) && p < q * (b - xf) {
                rat = (p + 0.0) / q;
                let x = xf + rat;
                if (x - a) < tol2 || (b - x) < tol2 {
                    let si = sign(xm - xf) + if xm - xf == 0.0 { 1.0 } else { 0.0 };
                    rat = tol1 * si;
                }
            } else {
                golden = true;
            }
        }
        if golden {
            e = if xf >= xm { a - xf } else { b - xf };
            rat = golden_mean * e;
        }
        let si = sign(rat) + if rat == 0.0 { 1.0 } else { 0.0 };
        let x = xf + si * rat.abs().max(tol1);
        let fu = f(x);
        num += 1;
        if fu <= fx {
            if x >= xf {
                a = xf;
            } else {
                b = xf;
            }
            (fulc, ffulc) = (nfc, fnfc);
            (nfc, fnfc) = (xf, fx);
            (xf, fx) = (x, fu);
        } else {
            if x < xf {
                a = x;
            } else {
                b = x;
            }
            if fu <= fnfc || nfc == xf {
                (fulc, ffulc) = (nfc, fnfc);
                (nfc, fnfc) = (x, fu);
            } else if fu <= ffulc || fulc == xf || fulc == nfc {
                (fulc, ffulc) = (x, fu);
            }
        }
        xm = 0.5 * (a + b);
        tol1 = sqrt_eps * xf.abs() + xatol / 3.0;
        tol2 = 2.0 * tol1;
        if num >= 500 {
            break;
        }
    }
    xf
}

/// scipy's tolerance on lambda (`minimize_scalar`'s default `xatol`).
const LAMBDA_ATOL: f64 = 1e-5;

/// Why [`smoothing_splines`] gave no spline.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SmoothingStop {
    /// Its system is not positive definite in f64, or its numbers are not
    /// finite.
    Singular,
    /// The deadline passed (looked at before each GCV evaluation).
    Deadline,
}

/// The smoothing spline of `(x_i, y_i)` for each column `y` of `columns`
/// (x strictly increasing, at least [`MIN_POINTS`]; the basis and its
/// products made once for all), with `lambda`, or with each column's GCV
/// lambda when `None`, given up at `deadline`.
pub fn smoothing_splines(
    x: &[f64],
    columns: &[Vec<f64>],
    lambda: Option<f64>,
    deadline: std::time::Instant,
) -> Result<Vec<Smoothed>, SmoothingStop> {
    let problem = Problem::new(x);
    columns
        .iter()
        .map(|y| problem.smoothed(y, lambda, deadline))
        .collect()
}

impl Problem {
    /// The smoothing spline of `y`: see [`smoothing_splines`].
    fn smoothed(
        &self,
        y: &[f64],
        lambda: Option<f64>,
        deadline: std::time::Instant,
    ) -> Result<Smoothed, SmoothingStop> {
        let n = self.n as f64;
        let lambda = match lambda {
            Some(l) => l,
            None => {
                let mut late = false;
                let gcv = |l: f64| {
                    late = late || std::time::Instant::now() > deadline;
                    // Past the deadline the search is let run out on a
                    // constant (cheaply), and its answer thrown away.
                    if late { 0.0 } else { self.gcv(l, y) }
                };
                let lambda = bounded_minimum(gcv, (0.0, n), LAMBDA_ATOL);
                if late {
                    return Err(SmoothingStop::Deadline);
                }
                lambda
            }
        };
        let (c, _) = self.solve(lambda, y).ok_or(SmoothingStop::Singular)?;
        let coefficients = self.untie(&c);
        if !(lambda.is_finite() && coefficients.iter().all(|c| c.is_finite())) {
            return Err(SmoothingStop::Singular);
        }
        Ok(Smoothed {
            lambda,
            knots: self.knots.clone(),
            coefficients,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn brent_finds_a_parabolas_minimum() {
        let x = bounded_minimum(|x| (x - 1.3).powi(2) + 2.0, (0.0, 5.0), 1e-5);
        assert!((x - 1.3).abs() < 1e-5, "{x}");
    }

    #[test]
    fn without_smoothing_the_spline_interpolates_and_a_line_stays() {
        let x: Vec<f64> = (0..9)
            .map(|i| i as f64 * 0.5 + if i % 2 == 0 { 0.1 } else { 0.0 })
            .collect();
        let y: Vec<f64> = x.iter().map(|x| (1.3 * x).sin()).collect();
        let far = std::time::Instant::now() + std::time::Duration::from_secs(60);
        let s = smoothing_splines(&x, std::slice::from_ref(&y), Some(0.0), far)
            .unwrap()
            .remove(0);
        for (xi, yi) in x.iter().zip(&y) {
            assert!((s.value(*xi) - yi).abs() < 1e-12, "{} {}", s.value(*xi), yi);
        }
        // A line has no curvature to penalize: any lambda keeps it.
        let line: Vec<f64> = x.iter().map(|x| 2.0 - 0.7 * x).collect();
        let s = smoothing_splines(&x, std::slice::from_ref(&line), Some(10.0), far)
            .unwrap()
            .remove(0);
        for (xi, yi) in x.iter().zip(&line) {
            assert!((s.value(*xi) - yi).abs() < 1e-12);
        }
    }
}
