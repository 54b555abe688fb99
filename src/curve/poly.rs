//! Polynomials as coefficient slices, lowest power first: `c[0] + c[1] x + ...`.

/// Value, first and second derivative of `c` at `x` (Horner's scheme).
#[inline]
pub fn eval_with_derivatives(c: &[f64], x: f64) -> (f64, f64, f64) {
    let mut p = 0.0;
    let mut dp = 0.0;
    let mut ddp = 0.0;
    for &ck in c.iter().rev() {
        ddp = ddp * x + 2.0 * dp;
        dp = dp * x + p;
        p = p * x + ck;
    }
    (p, dp, ddp)
}

/// Value of `c` at `x` (Horner's scheme).
#[inline]
pub fn eval(c: &[f64], x: f64) -> f64 {
    c.iter().rev().fold(0.0, |p, &ck| p * x + ck)
}

/// Rewrites a polynomial in the local variable `u = (t - t0) / h` into
/// `variable`: `Local` returns it as is, `Shifted` in `x = t - t0`
/// (coefficient k divided by h^k), `Global` in `t` (the shifted form
/// expanded by Horner's scheme in `(t - t0)`). With `h == 0` the polynomial
/// must be constant and is returned as is.
pub fn change_variable(c: &[f64], t0: f64, h: f64, variable: super::Variable) -> Vec<f64> {
    use super::Variable;
    if variable == Variable::Local || h == 0.0 {
        return c.to_vec();
    }
    let mut scale = 1.0;
    let shifted: Vec<f64> = c
        .iter()
        .map(|&ck| {
            let a = ck / scale;
            scale *= h;
            a
        })
        .collect();
    if variable == Variable::Shifted {
        return shifted;
    }
    taylor_shift(&shifted, t0)
}

/// Expands `sum a_k (t - t0)^k` into powers of `t`.
fn taylor_shift(a: &[f64], t0: f64) -> Vec<f64> {
    let n = a.len();
    let mut out = vec![0.0; n];
    // Horner: out = out * (t - t0) + a_k, from the highest k down.
    for &ak in a.iter().rev() {
        // Multiply the current polynomial (degree n-1-k) by (t - t0).
        for j in (1..n).rev() {
            out[j] = out[j - 1] - t0 * out[j];
        }
        out[0] *= -t0;
        out[0] += ak;
    }
    out
}

/// Binomial coefficient C(n, k) as f64 (exact for the degrees used here).
pub fn binomial(n: usize, k: usize) -> f64 {
    if k > n {
        return 0.0;
    }
    let k = k.min(n - k);
    let mut r = 1.0;
    for i in 0..k {
        r = r * (n - i) as f64 / (i + 1) as f64;
    }
    r.round()
}

/// Bernstein (Bezier) control values `b_i` of a polynomial in `u` on [0, 1]:
/// `b_i = sum_{k <= i} C(i, k) / C(n, k) c_k`.
pub fn monomial_to_bernstein(c: &[f64]) -> Vec<f64> {
    let n = c.len().saturating_sub(1);
    (0..=n)
        .map(|i| {
            (0..=i)
                .map(|k| binomial(i, k) / binomial(n, k) * c[k])
                .sum()
        })
        .collect()
}

/// Monomial coefficients in u of the Bezier curve with control values `b`:
/// `a_k = C(n, k) sum_{i <= k} (-1)^(k - i) C(k, i) b_i`.
pub fn bernstein_to_monomial(b: &[f64]) -> Vec<f64> {
    let n = b.len().saturating_sub(1);
    (0..=n)
        .map(|k| {
            let s: f64 = (0..=k)
                .map(|i| {
                    let sign = if (k - i) % 2 == 0 { 1.0 } else { -1.0 };
                    sign * binomial(k, i) * b[i]
                })
                .sum();
            binomial(n, k) * s
        })
        .collect()
}

/// Product of two polynomials.
pub fn multiply(a: &[f64], b: &[f64]) -> Vec<f64> {
    if a.is_empty() || b.is_empty() {
        return Vec::new();
    }
    let mut out = vec![0.0; a.len() + b.len() - 1];
    for (i, &ai) in a.iter().enumerate() {
        for (j, &bj) in b.iter().enumerate() {
            out[i + j] += ai * bj;
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::curve::Variable;

    #[test]
    fn horner_derivatives_of_a_cubic() {
        // p = 1 + 2x + 3x^2 + 4x^3 at x = 2: 49, p' = 2 + 12 + 48 = 62, p'' = 6 + 48 = 54.
        let (p, dp, ddp) = eval_with_derivatives(&[1.0, 2.0, 3.0, 4.0], 2.0);
        assert_eq!((p, dp, ddp), (49.0, 62.0, 54.0));
        assert_eq!(eval(&[1.0, 2.0, 3.0, 4.0], 2.0), 49.0);
    }

    #[test]
    fn change_of_variable() {
        // u = (t - 2) / 2; p(u) = 0.5 - 0.25 u  ==  -0.125 (t - 2) + 0.5  ==  -0.125 t + 0.75.
        let c = [0.5, -0.25];
        assert_eq!(
            change_variable(&c, 2.0, 2.0, Variable::Shifted),
            vec![0.5, -0.125]
        );
        assert_eq!(
            change_variable(&c, 2.0, 2.0, Variable::Global),
            vec![0.75, -0.125]
        );
        // (t - 1)^2 = t^2 - 2t + 1
        assert_eq!(taylor_shift(&[0.0, 0.0, 1.0], 1.0), vec![1.0, -2.0, 1.0]);
    }

    #[test]
    fn bernstein_of_hermite_example() {
        // P(u) = u^3 - u^2 + 1: controls P0 = 1, P1 = 1 + 0/3, P2 = 1 + 0 - 1/3, P3 = 1.
        let b = monomial_to_bernstein(&[1.0, 0.0, -1.0, 1.0]);
        assert_eq!(b, vec![1.0, 1.0, 1.0 - 1.0 / 3.0, 1.0]);
        assert_eq!(
            bernstein_to_monomial(&[1.0, 1.0, 2.0 / 3.0, 1.0]),
            vec![1.0, 0.0, -1.0, 1.0]
        );
        assert_eq!(binomial(10, 4), 210.0);
    }
}
