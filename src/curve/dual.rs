//! Second-order forward-mode automatic differentiation: a number carried
//! with its first and second derivatives with respect to one variable, so
//! that a formula written once (Blender's easing functions) gives its value
//! and both derivatives exactly, by the chain rule, without finite
//! differences.

use std::ops::{Add, Div, Mul, Neg, Sub};

/// What a formula needs of its numbers: f64 for the value alone, [`Dual2`]
/// for the value with derivatives.
pub trait Real:
    Copy
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
{
    /// A constant (no derivative).
    fn of(x: f64) -> Self;
    /// The value.
    fn value(self) -> f64;
    fn sqrt(self) -> Self;
    fn sin(self) -> Self;
    fn cos(self) -> Self;
    /// 2^self.
    fn exp2(self) -> Self;
    fn abs(self) -> Self;
    /// self^n.
    fn powi(self, n: i32) -> Self;
    /// 2^self as `2f64.powf(self)` computes it (the CSS/Penner formulas'
    /// own rounding; [`Real::exp2`] is Blender's).
    fn pow2(self) -> Self;
    /// A function known with its derivatives at this value, `f`, `f'` and
    /// `f''`, applied by the chain rule (a solve no formula expresses).
    fn map(self, f: f64, f1: f64, f2: f64) -> Self;
}

impl Real for f64 {
    fn of(x: f64) -> Self {
        x
    }
    fn value(self) -> f64 {
        self
    }
    fn sqrt(self) -> Self {
        f64::sqrt(self)
    }
    fn sin(self) -> Self {
        f64::sin(self)
    }
    fn cos(self) -> Self {
        f64::cos(self)
    }
    fn exp2(self) -> Self {
        f64::exp2(self)
    }
    fn abs(self) -> Self {
        f64::abs(self)
    }
    fn powi(self, n: i32) -> Self {
        f64::powi(self, n)
    }
    fn pow2(self) -> Self {
        2f64.powf(self)
    }
    fn map(self, f: f64, _: f64, _: f64) -> Self {
        f
    }
}

/// `v`, `dv/dx` and `d2v/dx2`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Dual2 {
    pub v: f64,
    pub d: f64,
    pub dd: f64,
}

impl Dual2 {
    /// The variable itself at `x`.
    pub fn variable(x: f64) -> Self {
        Self {
            v: x,
            d: 1.0,
            dd: 0.0,
        }
    }

    /// `f(self)` given `f`, `f'` and `f''` at the value.
    fn chain(self, f: f64, f1: f64, f2: f64) -> Self {
        Self {
            v: f,
            d: f1 * self.d,
            dd: f2 * self.d * self.d + f1 * self.dd,
        }
    }
}

impl Add for Dual2 {
    type Output = Self;
    fn add(self, o: Self) -> Self {
        Self {
            v: self.v + o.v,
            d: self.d + o.d,
            dd: self.dd + o.dd,
        }
    }
}

impl Sub for Dual2 {
    type Output = Self;
    fn sub(self, o: Self) -> Self {
        Self {
            v: self.v - o.v,
            d: self.d - o.d,
            dd: self.dd - o.dd,
        }
    }
}

impl Mul for Dual2 {
    type Output = Self;
    fn mul(self, o: Self) -> Self {
        Self {
            v: self.v * o.v,
            d: self.d * o.v + self.v * o.d,
            dd: self.dd * o.v + 2.0 * self.d * o.d + self.v * o.dd,
        }
    }
}

impl Div for Dual2 {
    type Output = Self;
    fn div(self, o: Self) -> Self {
        // self * (1 / o), with (1/g)' = -g'/g^2, (1/g)'' = 2 g'^2/g^3 - g''/g^2.
        let inv = 1.0 / o.v;
        let recip = Self {
            v: inv,
            d: -o.d * inv * inv,
            dd: 2.0 * o.d * o.d * inv * inv * inv - o.dd * inv * inv,
        };
        self * recip
    }
}

impl Neg for Dual2 {
    type Output = Self;
    fn neg(self) -> Self {
        Self {
            v: -self.v,
            d: -self.d,
            dd: -self.dd,
        }
    }
}

impl Real for Dual2 {
    fn of(x: f64) -> Self {
        Self {
            v: x,
            d: 0.0,
            dd: 0.0,
        }
    }
    fn value(self) -> f64 {
        self.v
    }
    fn sqrt(self) -> Self {
        let r = self.v.sqrt();
        if r == 0.0 {
            // The derivatives are unbounded there (circ's vertical end
            // tangent): they come out non-finite, which the service reports.
            return self.chain(0.0, f64::INFINITY, f64::NEG_INFINITY);
        }
        self.chain(r, 0.5 / r, -0.25 / (r * self.v))
    }
    fn sin(self) -> Self {
        let (s, c) = self.v.sin_cos();
        self.chain(s, c, -s)
    }
    fn cos(self) -> Self {
        let (s, c) = self.v.sin_cos();
        self.chain(c, -s, -c)
    }
    fn exp2(self) -> Self {
        let e = self.v.exp2();
        let l = std::f64::consts::LN_2;
        self.chain(e, e * l, e * l * l)
    }
    fn abs(self) -> Self {
        if self.v < 0.0 { -self } else { self }
    }
    fn powi(self, n: i32) -> Self {
        let (v, m) = (self.v, n as f64);
        self.chain(v.powi(n), m * v.powi(n - 1), m * (m - 1.0) * v.powi(n - 2))
    }
    fn pow2(self) -> Self {
        let e = 2f64.powf(self.v);
        let l = std::f64::consts::LN_2;
        self.chain(e, e * l, e * l * l)
    }
    fn map(self, f: f64, f1: f64, f2: f64) -> Self {
        self.chain(f, f1, f2)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn derivatives_by_the_chain_rule() {
        // f(x) = sin(x^2) / x at x = 1.3: f' and f'' by hand.
        let x = Dual2::variable(1.3);
        let f = (x * x).sin() / x;
        let (v, u) = (1.3_f64, 1.69_f64);
        let fv = u.sin() / v;
        let f1 = 2.0 * u.cos() - u.sin() / u;
        let f2 = -4.0 * v * u.sin() - 2.0 * u.cos() / v + 2.0 * u.sin() / (u * v);
        assert!((f.v - fv).abs() < 1e-14);
        assert!((f.d - f1).abs() < 1e-13, "{} vs {f1}", f.d);
        assert!((f.dd - f2).abs() < 1e-12, "{} vs {f2}", f.dd);
        // 2^x: ln 2 and ln^2 2.
        let e = Dual2::variable(0.5).exp2();
        assert!((e.d - 2f64.sqrt() * std::f64::consts::LN_2).abs() < 1e-15);
    }
}
