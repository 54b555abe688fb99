//! Symmetric positive definite band systems, by Cholesky's factorization
//! restricted to the band (Golub & Van Loan, "Matrix Computations", 4.3.5):
//! O(n p^2) for half-bandwidth p.

/// A symmetric positive definite matrix of half-bandwidth `p` in its lower
/// band: row i's entries `A[i][i - p..=i]` at `i * (p + 1) + j + p - i`
/// (those left of column 0 are 0).
#[derive(Debug, Clone, PartialEq)]
pub struct Band {
    pub p: usize,
    pub n: usize,
    pub entries: Vec<f64>,
}

impl Band {
    /// The n x n zero matrix of half-bandwidth p.
    pub fn zeros(n: usize, p: usize) -> Self {
        Self {
            p,
            n,
            entries: vec![0.0; n * (p + 1)],
        }
    }

    /// Entry `(i, j)` for `i - p <= j <= i`.
    #[inline]
    pub fn at(&self, i: usize, j: usize) -> f64 {
        self.entries[i * (self.p + 1) + j + self.p - i]
    }

    /// Entry `(i, j)` for `i - p <= j <= i`, to change.
    #[inline]
    pub fn at_mut(&mut self, i: usize, j: usize) -> &mut f64 {
        &mut self.entries[i * (self.p + 1) + j + self.p - i]
    }

    /// Entry `(i, j)` of the symmetric matrix, any order (0 off the band).
    #[inline]
    pub fn symmetric(&self, i: usize, j: usize) -> f64 {
        let (r, c) = if j <= i { (i, j) } else { (j, i) };
        if r - c > self.p { 0.0 } else { self.at(r, c) }
    }
}

/// A band matrix factored once (`A = L L^T`, L lower with the same band),
/// then solved for any number of right-hand sides.
#[derive(Debug, Clone)]
pub struct BandCholesky {
    factor: Band,
}

impl BandCholesky {
    /// Factors `A`. `None` when a pivot is not positive (A is not positive
    /// definite to working precision).
    pub fn new(mut band: Band) -> Option<Self> {
        let (n, p) = (band.n, band.p);
        for i in 0..n {
            for j in i.saturating_sub(p)..=i {
                // A[i][j] - sum_k L[i][k] L[j][k], k in the band of both.
                let mut sum = band.at(i, j);
                for k in i.saturating_sub(p)..j {
                    sum -= band.at(i, k) * band.at(j, k);
                }
                if j == i {
                    if !(sum > 0.0 && sum.is_finite()) {
                        return None;
                    }
                    *band.at_mut(i, i) = sum.sqrt();
                } else {
                    *band.at_mut(i, j) = sum / band.at(j, j);
                }
            }
        }
        Some(Self { factor: band })
    }

    /// Solves `A x = rhs` in place.
    pub fn solve(&self, rhs: &mut [f64]) {
        let (l, p, n) = (&self.factor, self.factor.p, rhs.len());
        for i in 0..n {
            let mut sum = rhs[i];
            for k in i.saturating_sub(p)..i {
                sum -= l.at(i, k) * rhs[k];
            }
            rhs[i] = sum / l.at(i, i);
        }
        for i in (0..n).rev() {
            let mut sum = rhs[i];
            for k in i + 1..n.min(i + p + 1) {
                sum -= l.at(k, i) * rhs[k];
            }
            rhs[i] = sum / l.at(i, i);
        }
    }

    /// The band of `A^{-1}`, by Hutchinson & de Hoog's recurrence
    /// ("Smoothing noisy data with spline functions", Numer. Math. 47, 1985)
    /// on `A = U^T D^{-1} U`, U unit upper triangular (`U = L^T` with its rows
    /// divided by the diagonal, `D = diag(L_ii^-2)`), from the last row up:
    /// `B_{i,i+j} = -sum_k U_{i,i+k} B_{i+k,i+j}` (j >= 1), then
    /// `B_ii = D_i - sum_k U_{i,i+k} B_{i+k,i}`, k = 1..=p.
    pub fn inverse_band(&self) -> Band {
        let (l, p, n) = (&self.factor, self.factor.p, self.factor.n);
        let mut b = Band::zeros(n, p);
        let mut unit = vec![0.0; p + 1];
        for i in (0..n).rev() {
            let width = p.min(n - 1 - i);
            let diag = l.at(i, i);
            for (k, u) in unit.iter_mut().enumerate().take(width + 1).skip(1) {
                *u = l.at(i + k, i) / diag;
            }
            for j in (1..=width).rev() {
                let sum: f64 = (1..=width)
                    .map(|k| unit[k] * b.symmetric(i + k, i + j))
                    .sum();
                *b.at_mut(i + j, i) = -sum;
            }
            let sum: f64 = (1..=width).map(|k| unit[k] * b.at(i + k, i)).sum();
            *b.at_mut(i, i) = 1.0 / (diag * diag) - sum;
        }
        b
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const A: [[f64; 5]; 5] = [
        [6.0, 2.0, 1.0, 0.0, 0.0],
        [2.0, 7.0, 2.0, 1.0, 0.0],
        [1.0, 2.0, 8.0, 2.0, 1.0],
        [0.0, 1.0, 2.0, 9.0, 2.0],
        [0.0, 0.0, 1.0, 2.0, 10.0],
    ];

    fn band(p: usize) -> Band {
        let mut b = Band::zeros(5, p);
        for i in 0..5usize {
            for j in i.saturating_sub(p)..=i {
                *b.at_mut(i, j) = A[i][j];
            }
        }
        b
    }

    #[test]
    fn solves_a_pentadiagonal_system() {
        // x = [1, -2, 3, 0.5, 4].
        let x = [1.0, -2.0, 3.0, 0.5, 4.0];
        let mut rhs: Vec<f64> = A
            .iter()
            .map(|r| r.iter().zip(&x).map(|(a, x)| a * x).sum())
            .collect();
        BandCholesky::new(band(2)).unwrap().solve(&mut rhs);
        for (got, want) in rhs.iter().zip(x) {
            assert!((got - want).abs() < 1e-14, "{rhs:?}");
        }
        // Not positive definite: refused.
        let mut bad = Band::zeros(2, 1);
        (*bad.at_mut(1, 0), *bad.at_mut(1, 1)) = (2.0, -1.0);
        assert!(BandCholesky::new(bad).is_none());
    }

    #[test]
    fn the_inverse_band_inverts() {
        // With p = n - 1 the band is the whole inverse: A times it is I.
        let inverse = BandCholesky::new(band(4)).unwrap().inverse_band();
        for i in 0..5 {
            for j in 0..5 {
                let product: f64 = (0..5).map(|k| A[i][k] * inverse.symmetric(k, j)).sum();
                assert!(
                    (product - f64::from(u8::from(i == j))).abs() < 1e-14,
                    "{i} {j} {product}"
                );
            }
        }
    }
}
