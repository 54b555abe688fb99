//! The one safeguarded Newton solver of the crate: Newton's steps kept
//! inside a bracket, bisection where Newton would leave it (a flat spot, a
//! cusp). Arc length's inverse, CSS cubic-bezier timing, and the time of a
//! (time, value) Bezier all solve an increasing function with it.

/// One safeguarded Newton solve of `g(x) = 0` for an increasing `g`: its
/// bracket, and whether it has finished.
#[derive(Debug, Clone, Copy)]
pub struct Bracket {
    pub lo: f64,
    pub hi: f64,
    pub done: bool,
    /// Whether the last step was Newton's (not a bisection).
    pub newton: bool,
}

impl Bracket {
    pub fn new((lo, hi): (f64, f64)) -> Self {
        Self {
            lo,
            hi,
            done: false,
            newton: false,
        }
    }

    /// The next x from `x`, where `g` is `f` with derivative `slope`: x
    /// itself, finished, once `|f| <= tolerance`; else Newton while it stays
    /// in the bracket and bisection otherwise (a flat spot, a cusp),
    /// finished once the bracket is a few ulps wide.
    pub fn step(&mut self, x: f64, f: f64, slope: f64, tolerance: f64) -> f64 {
        if f.abs() <= tolerance {
            self.done = true;
            return x;
        }
        if f > 0.0 {
            self.hi = x;
        } else {
            self.lo = x;
        }
        let newton = x - f / slope;
        self.newton = slope > 0.0 && newton > self.lo && newton < self.hi;
        let next = if self.newton {
            newton
        } else {
            0.5 * (self.lo + self.hi)
        };
        let (lo, hi) = (self.lo, self.hi);
        if hi - lo <= 4.0 * f64::EPSILON * hi.abs().max(lo.abs()).max(1.0) {
            self.done = true;
        }
        next
    }
}

/// Solves `g(x) = 0` for an increasing `g` on `bracket` from `x`: `g`
/// gives its value and derivative; [`Bracket::step`] at most 100 times.
pub fn safeguarded_newton(
    mut g: impl FnMut(f64) -> (f64, f64),
    bracket: (f64, f64),
    mut x: f64,
    tolerance: f64,
) -> f64 {
    let mut state = Bracket::new(bracket);
    for _ in 0..100 {
        let (f, slope) = g(x);
        x = state.step(x, f, slope, tolerance);
        if state.done {
            break;
        }
    }
    x
}

#[cfg(test)]
mod tests {
    use super::*;

    /// x^3 = 2 on [0, 2]: the cube root, to the last bit or two.
    #[test]
    fn newton_finds_a_cube_root() {
        let x = safeguarded_newton(|x| (x * x * x - 2.0, 3.0 * x * x), (0.0, 2.0), 1.0, 0.0);
        assert!((x - 2f64.cbrt()).abs() <= 2.0 * f64::EPSILON, "{x}");
    }

    /// x^3 = 1e-30 from x = 0, where the slope is 0: Newton cannot start,
    /// bisection brings it in, then Newton, to the cube root 1e-10 (1e-12
    /// relative).
    #[test]
    fn a_flat_start_bisects() {
        let g = |x: f64| (x * x * x - 1e-30, 3.0 * x * x);
        let x = safeguarded_newton(g, (-1.0, 1.0), 0.0, 0.0);
        assert!((x / 1e-10 - 1.0).abs() <= 1e-12, "{x}");
    }

    /// A step function: no root to converge to, so the bracket closes in
    /// on the jump (at 0.3) and the solve ends within a few ulps of it.
    #[test]
    fn a_jump_ends_at_the_jump() {
        let g = |x: f64| (if x < 0.3 { -1.0 } else { 1.0 }, 0.0);
        let x = safeguarded_newton(g, (0.0, 1.0), 0.9, 0.5);
        assert!((x - 0.3).abs() <= 8.0 * f64::EPSILON, "{x}");
    }

    /// Within the tolerance at once: the start is the answer, one step.
    #[test]
    fn a_start_within_tolerance_is_kept() {
        let mut calls = 0;
        let x = safeguarded_newton(
            |x| {
                calls += 1;
                (x - 0.5, 1.0)
            },
            (0.0, 1.0),
            0.5 + 1e-12,
            1e-9,
        );
        assert_eq!((x, calls), (0.5 + 1e-12, 1));
    }
}
