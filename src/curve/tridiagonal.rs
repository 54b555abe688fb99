//! Tridiagonal and cyclic tridiagonal systems in O(n).

/// A tridiagonal matrix factored once by the Thomas algorithm (Gaussian
/// elimination without pivoting: use it for diagonally dominant systems),
/// then solved for any number of right-hand sides.
///
/// Row i reads `lower[i] x[i-1] + diag[i] x[i] + upper[i] x[i+1] = r[i]`
/// (`lower[0]` and `upper[n-1]` are ignored).
#[derive(Debug, Clone)]
pub struct Tridiagonal {
    lower: Vec<f64>,
    /// Modified super-diagonal `c'_i = upper_i / denom_i`.
    upper: Vec<f64>,
    /// Pivots `denom_i = diag_i - lower_i c'_{i-1}`.
    pivots: Vec<f64>,
}

impl Tridiagonal {
    /// Factors the matrix.
    pub fn new(lower: Vec<f64>, diag: &[f64], upper: &[f64]) -> Self {
        let n = diag.len();
        let mut c = vec![0.0; n];
        let mut pivots = vec![0.0; n];
        for i in 0..n {
            let p = if i == 0 {
                diag[0]
            } else {
                diag[i] - lower[i] * c[i - 1]
            };
            pivots[i] = p;
            if i + 1 < n {
                c[i] = upper[i] / p;
            }
        }
        Self {
            lower,
            upper: c,
            pivots,
        }
    }

    /// Solves in place: `rhs` becomes the solution.
    pub fn solve(&self, rhs: &mut [f64]) {
        let n = rhs.len();
        for i in 0..n {
            let prev = if i == 0 {
                0.0
            } else {
                self.lower[i] * rhs[i - 1]
            };
            rhs[i] = (rhs[i] - prev) / self.pivots[i];
        }
        for i in (0..n.saturating_sub(1)).rev() {
            rhs[i] -= self.upper[i] * rhs[i + 1];
        }
    }
}

/// A cyclic tridiagonal matrix (extra entries `top_right = A[0][n-1]` and
/// `bottom_left = A[n-1][0]`), solved by the Sherman–Morrison formula on a
/// modified tridiagonal matrix (Numerical Recipes, "cyclic"). Needs n >= 3.
#[derive(Debug, Clone)]
pub struct CyclicTridiagonal {
    inner: Tridiagonal,
    z: Vec<f64>,
    gamma: f64,
    top_right: f64,
}

impl CyclicTridiagonal {
    /// Factors the matrix.
    pub fn new(
        lower: Vec<f64>,
        diag: &[f64],
        upper: &[f64],
        top_right: f64,
        bottom_left: f64,
    ) -> Self {
        let n = diag.len();
        let gamma = -diag[0];
        let mut modified = diag.to_vec();
        modified[0] -= gamma;
        modified[n - 1] -= bottom_left * top_right / gamma;
        let inner = Tridiagonal::new(lower, &modified, upper);
        let mut z = vec![0.0; n];
        z[0] = gamma;
        z[n - 1] = bottom_left;
        inner.solve(&mut z);
        Self {
            inner,
            z,
            gamma,
            top_right,
        }
    }

    /// Solves in place: `rhs` becomes the solution.
    pub fn solve(&self, rhs: &mut [f64]) {
        let n = rhs.len();
        self.inner.solve(rhs);
        let z = &self.z;
        let fact = (rhs[0] + self.top_right * rhs[n - 1] / self.gamma)
            / (1.0 + z[0] + self.top_right * z[n - 1] / self.gamma);
        for (x, zi) in rhs.iter_mut().zip(z) {
            *x -= fact * zi;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn solves_a_known_system() {
        // [[2,1,0],[1,3,1],[0,1,2]] x = [3,5,3] has x = [1,1,1].
        let m = Tridiagonal::new(vec![0.0, 1.0, 1.0], &[2.0, 3.0, 2.0], &[1.0, 1.0, 0.0]);
        let mut r = [3.0, 5.0, 3.0];
        m.solve(&mut r);
        for x in r {
            assert!((x - 1.0).abs() < 1e-15);
        }
    }

    #[test]
    fn solves_a_cyclic_system() {
        // [[4,1,0,2],[1,4,1,0],[0,1,4,1],[3,0,1,4]] x = A [1,2,3,4].
        let x = [1.0, 2.0, 3.0, 4.0];
        let r = [
            4.0 + 2.0 + 8.0,
            1.0 + 8.0 + 3.0,
            2.0 + 12.0 + 4.0,
            3.0 + 3.0 + 16.0,
        ];
        let m = CyclicTridiagonal::new(
            vec![0.0, 1.0, 1.0, 1.0],
            &[4.0, 4.0, 4.0, 4.0],
            &[1.0, 1.0, 1.0, 0.0],
            2.0,
            3.0,
        );
        let mut got = r;
        m.solve(&mut got);
        for (g, w) in got.iter().zip(x) {
            assert!((g - w).abs() < 1e-14, "{got:?}");
        }
    }
}
