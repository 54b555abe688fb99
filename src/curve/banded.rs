//! Symmetric positive definite band systems, by Cholesky's factorization
//! restricted to the band (Golub & Van Loan, "Matrix Computations", 4.3.5):
//! O(n p^2) for half-bandwidth p.

/// A symmetric positive definite matrix of half-bandwidth `p`, factored
/// once (`A = L L^T`, L lower with the same band), then solved for any
/// number of right-hand sides.
#[derive(Debug, Clone)]
pub struct BandCholesky {
    p: usize,
    /// Row i holds `L[i][i - p + j]` at `j` for `j` in 0..=p (entries left
    /// of column 0 are 0).
    rows: Vec<Vec<f64>>,
}

impl BandCholesky {
    /// Factors `A`, given as its lower band: `band[i][j] = A[i][i - p + j]`.
    /// `None` when a pivot is not positive (A is not positive definite to
    /// working precision).
    pub fn new(mut band: Vec<Vec<f64>>, p: usize) -> Option<Self> {
        let n = band.len();
        for i in 0..n {
            for j in i.saturating_sub(p)..=i {
                // A[i][j] - sum_k L[i][k] L[j][k], k in the band of both.
                let mut sum = band[i][j + p - i];
                for k in i.saturating_sub(p).max(j.saturating_sub(p))..j {
                    sum -= band[i][k + p - i] * band[j][k + p - j];
                }
                if j == i {
                    if !(sum > 0.0 && sum.is_finite()) {
                        return None;
                    }
                    band[i][p] = sum.sqrt();
                } else {
                    band[i][j + p - i] = sum / band[j][p];
                }
            }
        }
        Some(Self { p, rows: band })
    }

    /// Solves `A x = rhs` in place.
    pub fn solve(&self, rhs: &mut [f64]) {
        let (p, n) = (self.p, rhs.len());
        for i in 0..n {
            let mut sum = rhs[i];
            for k in i.saturating_sub(p)..i {
                sum -= self.rows[i][k + p - i] * rhs[k];
            }
            rhs[i] = sum / self.rows[i][p];
        }
        for i in (0..n).rev() {
            let mut sum = rhs[i];
            for k in i + 1..n.min(i + p + 1) {
                sum -= self.rows[k][i + p - k] * rhs[k];
            }
            rhs[i] = sum / self.rows[i][p];
        }
    }
}

impl BandCholesky {
    /// The band of `A^{-1}` (half-width p, lower: row i, columns `i - p..=i`
    /// at `j + p - i`), by Hutchinson & de Hoog's recurrence ("Smoothing
    /// noisy data with spline functions", Numer. Math. 47, 1985) on
    /// `A = U^T D^{-1} U`, U unit upper triangular (`U = L^T` with its rows
    /// divided by the diagonal, `D = diag(L_ii^-2)`), from the last row up:
    /// `B_{i,i+j} = -sum_k U_{i,i+k} B_{i+k,i+j}` (j >= 1), then
    /// `B_ii = D_i - sum_k U_{i,i+k} B_{i+k,i}`, k = 1..=p.
    pub fn inverse_band(&self) -> Vec<Vec<f64>> {
        let (p, n) = (self.p, self.rows.len());
        let mut b = vec![vec![0.0; p + 1]; n];
        // B is symmetric; its lower band holds it.
        let get = |b: &[Vec<f64>], r: usize, c: usize| {
            let (r, c) = if c <= r { (r, c) } else { (c, r) };
            if r - c > p { 0.0 } else { b[r][c + p - r] }
        };
        for i in (0..n).rev() {
            let width = p.min(n - 1 - i);
            let diag = self.rows[i][p];
            let unit = |k: usize| self.rows[i + k][i + p - (i + k)] / diag;
            for j in (1..=width).rev() {
                let sum: f64 = (1..=width).map(|k| unit(k) * get(&b, i + k, i + j)).sum();
                b[i + j][i + p - (i + j)] = -sum;
            }
            let sum: f64 = (1..=width).map(|k| unit(k) * get(&b, i + k, i)).sum();
            b[i][p] = 1.0 / (diag * diag) - sum;
        }
        b
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn solves_a_pentadiagonal_system() {
        // A = tridiag-like with half-bandwidth 2; x = [1, -2, 3, 0.5, 4].
        let a = [
            [6.0, 2.0, 1.0, 0.0, 0.0],
            [2.0, 7.0, 2.0, 1.0, 0.0],
            [1.0, 2.0, 8.0, 2.0, 1.0],
            [0.0, 1.0, 2.0, 9.0, 2.0],
            [0.0, 0.0, 1.0, 2.0, 10.0],
        ];
        let x = [1.0, -2.0, 3.0, 0.5, 4.0];
        let mut rhs: Vec<f64> = a
            .iter()
            .map(|r| r.iter().zip(&x).map(|(a, x)| a * x).sum())
            .collect();
        let band: Vec<Vec<f64>> = (0..5)
            .map(|i| {
                (0..3)
                    .map(|j| if i + j >= 2 { a[i][i + j - 2] } else { 0.0 })
                    .collect()
            })
            .collect();
        BandCholesky::new(band, 2).unwrap().solve(&mut rhs);
        for (got, want) in rhs.iter().zip(x) {
            assert!((got - want).abs() < 1e-14, "{rhs:?}");
        }
        // The inverse's band: A times a column of the inverse is a unit
        // vector where the band holds the whole inverse (p = n - 1).
        let full: Vec<Vec<f64>> = (0..5)
            .map(|i| {
                (0..5)
                    .map(|j| if i + 4 >= j && j <= i { a[i][j] } else { 0.0 })
                    .collect()
            })
            .collect();
        let band4: Vec<Vec<f64>> = (0..5)
            .map(|i| {
                (0..5)
                    .map(|j| if i + j >= 4 { full[i][i + j - 4] } else { 0.0 })
                    .collect()
            })
            .collect();
        let inverse = BandCholesky::new(band4, 4).unwrap().inverse_band();
        let at = |r: usize, c: usize| {
            if c <= r {
                inverse[r][c + 4 - r]
            } else {
                inverse[c][r + 4 - c]
            }
        };
        for i in 0..5 {
            for j in 0..5 {
                let product: f64 = (0..5).map(|k| a[i][k] * at(k, j)).sum();
                assert!(
                    (product - f64::from(u8::from(i == j))).abs() < 1e-14,
                    "{i} {j} {product}"
                );
            }
        }
        // Not positive definite: refused.
        assert!(BandCholesky::new(vec![vec![0.0, 1.0], vec![2.0, -1.0]], 1).is_none());
    }
}
