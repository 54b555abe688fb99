//! Where a polynomial in Bernstein form changes sign on [0, 1].
//!
//! Descartes' rule of signs holds for the Bernstein basis (Lane & Riesenfeld
//! 1981, from the variation-diminishing property of the course's convex-hull
//! argument): the number of roots in (0, 1) is at most the number of sign
//! changes of the control values, and of the same parity. So subdividing by
//! de Casteljau at 1/2 until a piece has no sign change (no root) or one
//! (exactly one simple root) isolates the roots, and a bracketed Newton
//! iteration (bisection when a step leaves the bracket) polishes each.
//!
//! Each control value may be off by `tolerance` (the rounding of the
//! arithmetic that made it), so a sign counts only beyond it: a piece whose
//! values are all within it of 0 is flat to working precision, and a piece
//! still undecided at [`MIN_WIDTH`] (a double root, where rounding decides
//! the signs) is an unresolved leaf, whose meaning the caller reads from
//! the signs of its neighbours.

use std::time::Instant;

use super::bernstein;

/// The narrowest piece subdivision makes (relative to [0, 1]).
pub const MIN_WIDTH: f64 = 1.0 / (1u64 << 46) as f64;

/// A piece of [0, 1] and what the control values on it say.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Leaf {
    /// Every control value is 0 to the tolerance: the polynomial is 0.
    Flat,
    /// One sign throughout (`sign` is 1 or -1).
    Sign { lo: f64, hi: f64, sign: i8 },
    /// Exactly one simple root, with sign `before` on its left.
    Root { lo: f64, hi: f64, before: i8 },
    /// Several sign changes in a piece too narrow to split, or control
    /// values that are all 0 to the tolerance inside a non-flat piece.
    Unresolved { lo: f64, hi: f64 },
}

/// Why a computation stopped.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Stop {
    /// It needs more work than one request may do.
    Budget,
    /// The deadline passed.
    Deadline,
    /// The curve's numbers are beyond f64 (a piece's control values are
    /// not finite), so nothing about its signs can be said.
    NotFinite,
}

/// What a request may still spend, in the units of
/// [`Curve::cost`](super::Curve::cost), and when it must stop.
#[derive(Debug)]
pub struct Work {
    left: f64,
    deadline: Instant,
    ticks: u32,
}

impl Work {
    /// `budget` operations until `deadline`.
    pub fn new(budget: f64, deadline: Instant) -> Self {
        Self {
            left: budget,
            deadline,
            ticks: 0,
        }
    }

    /// Spends `ops`; the clock is looked at every 64 charges.
    pub fn charge(&mut self, ops: f64) -> Result<(), Stop> {
        self.left -= ops;
        if self.left < 0.0 {
            return Err(Stop::Budget);
        }
        self.ticks = self.ticks.wrapping_add(1);
        if self.ticks.is_multiple_of(64) && Instant::now() > self.deadline {
            return Err(Stop::Deadline);
        }
        Ok(())
    }
}

/// What the control values of a piece say, given that each may be off by
/// `tolerance`: all within it of 0; all beyond it on one side (so is the
/// polynomial, a convex combination), except ends that are 0 to it; ends
/// beyond it on either side of 0 and one sign change between (exactly one
/// root); or not yet known.
enum Pattern {
    Zero,
    Constant(i8),
    OneRoot(i8),
    Split,
    /// A control value or the tolerance is not finite (a curve beyond
    /// f64, e.g. scaled past it): no sign can be read, and no split would
    /// ever settle one (NaN compares false with everything), so the piece
    /// is left unresolved at once instead of split down to `MIN_WIDTH`
    /// everywhere, 2^46 pieces.
    NotFinite,
}

fn pattern(b: &[f64], tolerance: f64) -> Pattern {
    if !tolerance.is_finite() || b.iter().any(|x| !x.is_finite()) {
        return Pattern::NotFinite;
    }
    if b.iter().all(|x| x.abs() <= tolerance) {
        return Pattern::Zero;
    }
    // An end value within the tolerance of 0 is the polynomial's value
    // there: 0 to working precision (a zero tangent at a key).
    let end = b.len() - 1;
    for sign in [1i8, -1] {
        let one_side = b.iter().enumerate().all(|(k, &x)| {
            x * f64::from(sign) > tolerance || ((k == 0 || k == end) && x.abs() <= tolerance)
        });
        if one_side {
            return Pattern::Constant(sign);
        }
    }
    let (first, last) = (b[0], b[end]);
    if first.abs() > tolerance && last.abs() > tolerance && (first > 0.0) != (last > 0.0) {
        let mut changes = 0;
        let mut sign = first > 0.0;
        for &x in &b[1..] {
            if x != 0.0 && (x > 0.0) != sign {
                changes += 1;
                sign = x > 0.0;
            }
        }
        if changes == 1 {
            return Pattern::OneRoot(if first > 0.0 { 1 } else { -1 });
        }
    }
    Pattern::Split
}

/// The leaves of [0, 1], in order, that subdividing `b` gives.
pub fn isolate(b: &[f64], tolerance: f64, work: &mut Work) -> Result<Vec<Leaf>, Stop> {
    match pattern(b, tolerance) {
        Pattern::Zero => return Ok(vec![Leaf::Flat]),
        Pattern::NotFinite => return Ok(vec![Leaf::Unresolved { lo: 0.0, hi: 1.0 }]),
        _ => {}
    }
    let n = b.len() as f64;
    let mut out = Vec::new();
    // Right halves wait on the stack while left halves are done first.
    let mut stack = vec![(0.0, 1.0, b.to_vec())];
    while let Some((lo, hi, c)) = stack.pop() {
        match pattern(&c, tolerance) {
            Pattern::Zero | Pattern::NotFinite => out.push(Leaf::Unresolved { lo, hi }),
            Pattern::Constant(sign) => out.push(Leaf::Sign { lo, hi, sign }),
            Pattern::OneRoot(before) => out.push(Leaf::Root { lo, hi, before }),
            Pattern::Split if hi - lo <= MIN_WIDTH => out.push(Leaf::Unresolved { lo, hi }),
            Pattern::Split => {
                work.charge(n * n)?;
                let (left, right) = bernstein::split(&c, 0.5);
                let mid = 0.5 * (lo + hi);
                stack.push((mid, hi, right));
                stack.push((lo, mid, left));
            }
        }
    }
    Ok(out)
}

/// What one piece's control values say, for callers that subdivide
/// themselves: `None` while it must be split, else the leaf on [0, 1].
pub fn classify(b: &[f64], tolerance: f64) -> Option<Leaf> {
    let (lo, hi) = (0.0, 1.0);
    match pattern(b, tolerance) {
        Pattern::Zero | Pattern::NotFinite => Some(Leaf::Unresolved { lo, hi }),
        Pattern::Constant(sign) => Some(Leaf::Sign { lo, hi, sign }),
        Pattern::OneRoot(before) => Some(Leaf::Root { lo, hi, before }),
        Pattern::Split => None,
    }
}

/// The root of `b` in `[lo, hi]`, where `b` has sign `before` just right of
/// `lo` and the other sign just left of `hi`: Newton's iteration kept inside
/// the bracket, which every evaluation narrows (bisection when Newton's step
/// would leave it). Each evaluation costs about `b.len()^2` operations.
pub fn refine(
    b: &[f64],
    mut lo: f64,
    mut hi: f64,
    before: i8,
    work: &mut Work,
) -> Result<f64, Stop> {
    let n = b.len() as f64;
    let mut u = 0.5 * (lo + hi);
    for _ in 0..100 {
        work.charge(n * n)?;
        let (p, dp) = bernstein::eval(b, u);
        if p == 0.0 {
            return Ok(u);
        }
        if (p > 0.0) == (before > 0) {
            lo = u;
        } else {
            hi = u;
        }
        let newton = u - p / dp;
        let next = if dp != 0.0 && newton > lo && newton < hi {
            newton
        } else {
            0.5 * (lo + hi)
        };
        if (next - u).abs() <= 2.0 * f64::EPSILON || hi - lo <= 2.0 * f64::EPSILON * hi {
            return Ok(next);
        }
        u = next;
    }
    Ok(u)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::curve::poly;

    fn far() -> Work {
        Work::new(1e12, Instant::now() + std::time::Duration::from_secs(60))
    }

    /// The Bernstein controls of prod (u - r_i).
    fn with_roots(roots: &[f64]) -> Vec<f64> {
        let mut c = vec![1.0];
        for r in roots {
            c = poly::multiply(&c, &[-r, 1.0]);
        }
        poly::monomial_to_bernstein(&c)
    }

    fn roots_of(b: &[f64]) -> Vec<f64> {
        let mut work = far();
        let leaves = isolate(b, 1e-15, &mut work).unwrap();
        leaves
            .iter()
            .filter_map(|l| match *l {
                Leaf::Root { lo, hi, before } => {
                    Some(refine(b, lo, hi, before, &mut work).unwrap())
                }
                _ => None,
            })
            .collect()
    }

    #[test]
    fn simple_roots_are_isolated_and_polished() {
        let roots = [0.1, 0.3333, 0.3334, 0.9];
        let found = roots_of(&with_roots(&roots));
        assert_eq!(found.len(), 4, "{found:?}");
        // The close pair's roots are conditioned by a slope of about 1e-5.
        for (f, r) in found.iter().zip(roots) {
            assert!((f - r).abs() < 1e-10, "{f} vs {r}");
        }
        // No root: (u - 2)(u + 1) on [0, 1].
        assert!(roots_of(&with_roots(&[2.0, -1.0])).is_empty());
    }

    #[test]
    fn a_triple_root_is_one_sign_change() {
        // (u - 0.4)^3 changes sign once; (u - 0.4)^2 never.
        let b = with_roots(&[0.4, 0.4, 0.4]);
        let mut work = far();
        let leaves = isolate(&b, 1e-15, &mut work).unwrap();
        let first = leaves.iter().find_map(|l| match l {
            Leaf::Sign { sign, .. } => Some(*sign),
            _ => None,
        });
        let last = leaves.iter().rev().find_map(|l| match l {
            Leaf::Sign { sign, .. } => Some(*sign),
            _ => None,
        });
        assert_eq!((first, last), (Some(-1), Some(1)));
        let b = with_roots(&[0.4, 0.4]);
        let leaves = isolate(&b, 1e-15, &mut work).unwrap();

        assert!(
            leaves
                .iter()
                .all(|l| !matches!(l, Leaf::Sign { sign: -1, .. } | Leaf::Root { .. }))
        );
        assert_eq!(
            isolate(&[0.0; 4], 0.0, &mut work).unwrap(),
            vec![Leaf::Flat]
        );
    }

    /// Control values beyond f64 (a curve scaled past it) give no sign to
    /// read: one unresolved leaf, without splitting. (Before, NaN never
    /// settled and every piece was split down to MIN_WIDTH until the
    /// request's time ran out.)
    #[test]
    fn values_that_are_not_finite_are_unresolved_at_once() {
        let whole = vec![Leaf::Unresolved { lo: 0.0, hi: 1.0 }];
        for b in [
            [f64::NAN, 1.0, -1.0],
            [f64::INFINITY, -1.0, 1.0],
            [1.0, f64::NEG_INFINITY, 2.0],
        ] {
            // A budget of no split at all: isolate must not spend it.
            let mut work = Work::new(0.0, Instant::now() + std::time::Duration::from_secs(60));
            assert_eq!(isolate(&b, 1e-15, &mut work), Ok(whole.clone()), "{b:?}");
            assert_eq!(classify(&b, 1e-15), Some(whole[0]));
        }
        let mut work = far();
        assert_eq!(isolate(&[1.0, -1.0, 1.0], f64::NAN, &mut work), Ok(whole));
    }
}
