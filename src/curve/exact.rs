//! The coefficients of a Lagrange curve to the nearest f64 (issue 36.3).
//!
//! Every f64 is a dyadic rational `m 2^e`, so the keys' interpolant has
//! rational coefficients; expanded in f64 they lost up to 30 digits at 64
//! keys (the terms reach `C(n, k)` times the result). Here the nodes are
//! scaled to integers `X_i` (exact), the basis polynomials
//! `prod_{j != i} (z - X_j)` and their values `d_i` at their node are exact
//! integers, and each coefficient is the sum over i of
//! `y_i e_{k,i} s_k / d_i` (`s_k` the change of variable). Each quotient is
//! taken to P bits, the sum of the quotients is exact, and the result is the
//! f64 nearest to it once the error bound `2^-P sum |terms|` cannot move the
//! rounding (Ziv's strategy: otherwise P is doubled, up to [`MAX_BITS`],
//! beyond which the answer is within an ulp of the exact coefficient).

use num_bigint::{BigInt, BigUint};
use num_integer::Integer;
use num_traits::{One, Signed, Zero};

use super::Variable;

/// The first precision tried, in bits.
const FIRST_BITS: u64 = 128;
/// The most precision tried, in bits; a coefficient whose terms cancel
/// beyond it is NaN (refused), never a guess.
const MAX_BITS: u64 = 8192;

/// The widest node integer accepted, in bits: keys whose times span more
/// than 2^192 of their finest spacing (5e-324 beside 1e300) would make the
/// exact terms cost seconds; their coefficients are NaN (refused).
const MAX_NODE_BITS: u64 = 192;

/// `x` (finite) as `(m, e)` with `x = m 2^e`.
fn dyadic(x: f64) -> (BigInt, i64) {
    let bits = x.to_bits();
    let exponent = ((bits >> 52) & 0x7ff) as i64;
    let fraction = bits & ((1u64 << 52) - 1);
    let (m, e) = if exponent == 0 {
        (fraction, -1074)
    } else {
        (fraction | (1u64 << 52), exponent - 1075)
    };
    let m = BigInt::from(m);
    (if x.is_sign_negative() { -m } else { m }, e)
}

/// Integers `X_i` and the least exponent `E` with `x_i = X_i 2^E`.
fn scaled(xs: &[f64]) -> (Vec<BigInt>, i64) {
    let parts: Vec<(BigInt, i64)> = xs.iter().map(|&x| dyadic(x)).collect();
    let least = parts
        .iter()
        .filter(|(m, _)| !m.is_zero())
        .map(|&(_, e)| e)
        .min()
        .unwrap_or(0);
    let ints = parts
        .into_iter()
        .map(|(m, e)| {
            if m.is_zero() {
                m
            } else {
                m << ((e - least) as usize)
            }
        })
        .collect();
    (ints, least)
}

/// The coefficients (lowest power first) of `prod_j (z - r_j)`.
fn from_roots(roots: &[BigInt]) -> Vec<BigInt> {
    let mut c = vec![BigInt::one()];
    for r in roots {
        let mut next = vec![BigInt::zero(); c.len() + 1];
        for (k, ck) in c.iter().enumerate() {
            next[k + 1] += ck;
            next[k] -= ck * r;
        }
        c = next;
    }
    c
}

/// `m(z) / (z - r)` for a root `r` of `m` (synthetic division, exact).
fn deflated(m: &[BigInt], r: &BigInt) -> Vec<BigInt> {
    let degree = m.len() - 1;
    let mut q = vec![BigInt::zero(); degree];
    let mut carry = BigInt::zero();
    for k in (0..degree).rev() {
        carry = &m[k + 1] + &carry * r;
        q[k] = carry.clone();
    }
    q
}

/// `p(x)` by Horner's rule (lowest power first).
fn horner(p: &[BigInt], x: &BigInt) -> BigInt {
    p.iter().rev().fold(BigInt::zero(), |acc, c| acc * x + c)
}

/// `a / b` to at least `bits` significant bits, truncated: `(q, e, exact)`
/// with `a / b = (q + f) 2^e`, `0 <= |f| < 1`, `f = 0` when `exact`.
fn quotient(a: &BigInt, b: &BigInt, bits: u64) -> (BigInt, i64, bool) {
    let shift = bits as i64 + b.bits() as i64 - a.bits() as i64;
    let (a, b) = if shift >= 0 {
        (a << shift as usize, b.clone())
    } else {
        (a.clone(), b << (-shift) as usize)
    };
    let (q, r) = a.div_rem(&b);
    (q, -shift, r.is_zero())
}

/// A sum of dyadic numbers `(m, e)`, exactly: `(m, e)`.
fn exact_sum(terms: &[(BigInt, i64)]) -> (BigInt, i64) {
    let least = terms.iter().map(|&(_, e)| e).min().unwrap_or(0);
    let sum = terms.iter().fold(BigInt::zero(), |s, (m, e)| {
        s + (m << ((e - least) as usize))
    });
    (sum, least)
}

/// The f64 nearest to `m 2^e` (ties to even), +0 below the smallest
/// subnormal's half, ±infinity beyond the largest.
fn nearest(m: &BigInt, e: i64) -> f64 {
    if m.is_zero() {
        return 0.0;
    }
    let negative = m.is_negative();
    let magnitude: BigUint = m.magnitude().clone();
    let bits = magnitude.bits() as i64;
    let top = bits - 1 + e;
    let sign = if negative { -1.0 } else { 1.0 };
    if top > 1023 {
        return sign * f64::INFINITY;
    }
    // Bits kept: 53, fewer below the normal range.
    let keep = if top >= -1022 { 53 } else { 53 - (-1022 - top) };
    let drop = bits - keep;
    if drop <= 0 {
        return sign * ldexp(magnitude_to_f64(&magnitude), e);
    }
    if keep < 0 {
        // Below half the smallest subnormal: +0, whatever the sign (a
        // coefficient that is exactly 0 rounds here from its error bound).
        return 0.0;
    }
    let drop = drop as usize;
    let kept = &magnitude >> drop;
    let rest = &magnitude - (&kept << drop);
    let half = BigUint::one() << (drop - 1);
    let odd = kept.bit(0);
    let up = rest > half || (rest == half && odd);
    let kept = if up { kept + 1u32 } else { kept };
    if kept.is_zero() {
        return 0.0;
    }
    sign * ldexp(magnitude_to_f64(&kept), e + drop as i64)
}

/// A magnitude of at most 54 bits, exactly.
fn magnitude_to_f64(m: &BigUint) -> f64 {
    m.iter_u64_digits().next().unwrap_or(0) as f64
}

/// `x 2^k`, exact when the result is representable (each step's factor is
/// a normal power of two, and `x` has been rounded to the result's
/// precision).
fn ldexp(mut x: f64, mut k: i64) -> f64 {
    while k > 1000 {
        x *= 2f64.powi(1000);
        k -= 1000;
    }
    while k < -1000 {
        x *= 2f64.powi(-1000);
        k += 1000;
    }
    x * 2f64.powi(k as i32)
}

/// The f64 nearest to `sum_i num_i / den_i`, each `num_i / den_i` a
/// rational of big integers (`den_i != 0`), times `2^exp2`.
fn nearest_sum(terms: &[(BigInt, BigInt)], exp2: i64) -> f64 {
    let terms: Vec<&(BigInt, BigInt)> = terms.iter().filter(|(n, _)| !n.is_zero()).collect();
    if terms.is_empty() {
        return 0.0;
    }
    let mut bits = FIRST_BITS;
    loop {
        let quotients: Vec<(BigInt, i64, bool)> =
            terms.iter().map(|(n, d)| quotient(n, d, bits)).collect();
        let parts: Vec<(BigInt, i64)> = quotients.iter().map(|(q, e, _)| (q.clone(), *e)).collect();
        let (sum, e) = exact_sum(&parts);
        // Each inexact quotient is off by less than one unit of its last
        // place: the sum by less than the sum of those units.
        let error: Vec<(BigInt, i64)> = quotients
            .iter()
            .filter(|(_, _, exact)| !exact)
            .map(|&(_, e, _)| (BigInt::one(), e))
            .collect();
        if error.is_empty() {
            return nearest(&sum, e + exp2);
        }
        let (bound, be) = exact_sum(&error);
        let low = nearest(&(&sum - (&bound << ((be - e) as usize))), e + exp2);
        let high = nearest(&(&sum + (&bound << ((be - e) as usize))), e + exp2);
        if low == high {
            return low;
        }
        if bits >= MAX_BITS {
            // Cancellation beyond the last precision: no answer rather than
            // a wrong one (the endpoint refuses a coefficient that is not
            // finite).
            return f64::NAN;
        }
        bits *= 2;
    }
}

/// The interpolant's basis in the scaled variable z: per key, the integer
/// coefficients of `prod_{j != i} (z - X_j)` and its value `d_i` at `X_i`.
struct Basis {
    polynomials: Vec<Vec<BigInt>>,
    at_node: Vec<BigInt>,
}

impl Basis {
    fn new(nodes: &[BigInt]) -> Self {
        let all = from_roots(nodes);
        let polynomials: Vec<Vec<BigInt>> = nodes.iter().map(|x| deflated(&all, x)).collect();
        let at_node = polynomials
            .iter()
            .zip(nodes)
            .map(|(p, x)| horner(p, x))
            .collect();
        Self {
            polynomials,
            at_node,
        }
    }
}

/// The nodes of `variable` as integers `X_i` with the exponent `E`
/// (`x_i = X_i 2^E`), and the local variable's span `S` in those units
/// (`u = (t - t_0) / (S 2^E)`).
fn nodes_of(times: &[f64], variable: Variable) -> (Vec<BigInt>, i64, BigInt) {
    let (ints, e) = scaled(times);
    let first = ints[0].clone();
    let span = &ints[ints.len() - 1] - &first;
    match variable {
        Variable::Global => (ints, e, span),
        Variable::Shifted | Variable::Local => {
            (ints.into_iter().map(|x| x - &first).collect(), e, span)
        }
    }
}

/// Whether a node integer passes [`MAX_NODE_BITS`].
fn too_wide(nodes: &[BigInt]) -> bool {
    nodes.iter().any(|x| x.bits() > MAX_NODE_BITS)
}

/// NaN for every coefficient: the endpoint refuses what is not finite.
fn refused(values: &[Vec<f64>]) -> Vec<Vec<f64>> {
    values.iter().map(|c| vec![f64::NAN; c.len()]).collect()
}

/// The coefficients (lowest power first) of the polynomial through
/// `(times[i], values[d][i])` in `variable`, each the f64 nearest to the
/// exact one, per dimension.
pub fn lagrange_monomial(times: &[f64], values: &[Vec<f64>], variable: Variable) -> Vec<Vec<f64>> {
    let (nodes, e, span) = nodes_of(times, variable);
    if too_wide(&nodes) {
        return refused(values);
    }
    let basis = Basis::new(&nodes);
    let n = times.len();
    // In z = x 2^-E the coefficient of z^k: x^k takes 2^(-E k), u^k (z = S u)
    // takes S^k; the same for every dimension.
    let scales: Vec<(BigInt, i64)> = (0..n)
        .map(|k| match variable {
            Variable::Local => (num_traits::pow(span.clone(), k), 0),
            _ => (BigInt::one(), -e * k as i64),
        })
        .collect();
    values
        .iter()
        .map(|column| {
            let (ys, g) = scaled(column);
            scales
                .iter()
                .enumerate()
                .map(|(k, (scale, exp2))| {
                    let terms: Vec<(BigInt, BigInt)> = (0..n)
                        .map(|i| {
                            (
                                &ys[i] * &basis.polynomials[i][k] * scale,
                                basis.at_node[i].clone(),
                            )
                        })
                        .collect();
                    nearest_sum(&terms, g + exp2)
                })
                .collect()
        })
        .collect()
}

/// The Bezier control values `P_0..P_{n-1}` of the polynomial through the
/// keys in the local variable, each the f64 nearest to the exact one:
/// `P_j = sum_k C(j, k) / C(n - 1, k) a_k` of its coefficients `a_k` in u.
pub fn lagrange_bernstein(times: &[f64], values: &[Vec<f64>]) -> Vec<Vec<f64>> {
    let (nodes, _, span) = nodes_of(times, Variable::Local);
    if too_wide(&nodes) {
        return refused(values);
    }
    let basis = Basis::new(&nodes);
    let n = times.len();
    // C(a, b) for a < 64 fits a u64; its partial products need a u128.
    let binomial = |a: usize, b: usize| -> u64 {
        (0..b).fold(1u128, |c, i| c * (a - i) as u128 / (i + 1) as u128) as u64
    };
    let over: Vec<BigInt> = (0..n).map(|k| BigInt::from(binomial(n - 1, k))).collect();
    let common = over.iter().fold(BigInt::one(), |l, c| l.lcm(c));
    // Per key and power: e_{k,i} S^k common / C(n - 1, k), an integer.
    let mut power = BigInt::one();
    let mut scaled_basis: Vec<Vec<BigInt>> = vec![Vec::with_capacity(n); n];
    for k in 0..n {
        let factor = &power * (&common / &over[k]);
        for (i, row) in scaled_basis.iter_mut().enumerate() {
            row.push(&basis.polynomials[i][k] * &factor);
        }
        power *= &span;
    }
    // Per key and control point: sum_{k <= j} C(j, k) (the above).
    let weighted: Vec<Vec<BigInt>> = scaled_basis
        .iter()
        .map(|row| {
            (0..n)
                .map(|j| (0..=j).fold(BigInt::zero(), |s, k| s + &row[k] * binomial(j, k)))
                .collect()
        })
        .collect();
    values
        .iter()
        .map(|column| {
            let (ys, g) = scaled(column);
            (0..n)
                .map(|j| {
                    let terms: Vec<(BigInt, BigInt)> = (0..n)
                        .map(|i| (&ys[i] * &weighted[i][j], &basis.at_node[i] * &common))
                        .collect();
                    nearest_sum(&terms, g)
                })
                .collect()
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nearest_rounds_once_and_to_even() {
        assert_eq!(nearest(&BigInt::from(3), -1), 1.5);
        // 2^53 + 1 is a tie between 2^53 and 2^53 + 2: to even.
        let tie = (BigInt::one() << 53usize) + 1;
        assert_eq!(nearest(&tie, 0), 9007199254740992.0);
        let above = (BigInt::one() << 54usize) + 3; // (2^53 + 1.5) * 2
        assert_eq!(nearest(&above, -1), 9007199254740994.0);
        assert_eq!(nearest(&BigInt::one(), -1074), f64::from_bits(1));
        assert_eq!(nearest(&BigInt::one(), -1076), 0.0);
        assert!(nearest(&BigInt::from(-1), -1076).is_sign_positive());
        assert_eq!(nearest(&BigInt::from(3), -1076), f64::from_bits(1));
        assert_eq!(nearest(&BigInt::one(), 1024), f64::INFINITY);
        for x in [0.1, -3.75e-310, 1.7976931348623157e308, 6.02e23] {
            let (m, e) = dyadic(x);
            assert_eq!(nearest(&m, e), x);
        }
    }

    #[test]
    fn a_third_is_the_f64_nearest_to_it() {
        let third = nearest_sum(&[(BigInt::one(), BigInt::from(3))], 0);
        assert_eq!(third, 1.0 / 3.0);
        let zero = nearest_sum(
            &[
                (BigInt::one(), BigInt::from(3)),
                (BigInt::from(-1), BigInt::from(3)),
            ],
            0,
        );
        assert_eq!(zero, 0.0);
    }

    #[test]
    fn the_ends_are_the_keys_in_every_variable() {
        // 1/x at 1, 2, 3: the polynomial is the first key's value where the
        // shifted and local variables are 0, and the control polygon ends at
        // the keys (exact values; the middle coefficients are checked
        // against Python's Fractions in tests/lagrange_exact.rs).
        let t = [1.0, 2.0, 3.0];
        let y = vec![vec![1.0, 0.5, 1.0 / 3.0]];
        let third = 1.0 / 3.0;
        let shifted = lagrange_monomial(&t, &y, Variable::Shifted);
        assert_eq!(shifted[0][0], 1.0);
        let local = lagrange_monomial(&t, &y, Variable::Local);
        assert_eq!(local[0][0], 1.0);
        let control = lagrange_bernstein(&t, &y);
        assert_eq!(control[0][0], 1.0);
        assert_eq!(control[0][2], third);
    }
}
