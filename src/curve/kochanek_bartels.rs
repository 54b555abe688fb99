//! Kochanek–Bartels (TCB) splines (Kochanek & Bartels 1984): cubic Hermite
//! segments whose tangents at key i, from tension t, continuity c, bias b,
//! are (for unit spacing) the source tangent, leaving the key,
//! `out_i = (1-t)(1+b)(1+c)/2 (P_i - P_{i-1}) + (1-t)(1-b)(1-c)/2 (P_{i+1} - P_i)`,
//! and the destination tangent, arriving at it,
//! `in_i  = (1-t)(1+b)(1-c)/2 (P_i - P_{i-1}) + (1-t)(1-b)(1+c)/2 (P_{i+1} - P_i)`:
//! c = -1 makes box corners (each segment leaves and reaches its keys along
//! its own chord), c = +1 inverted corners (along its neighbours' chords),
//! adjusted for uneven key spacing as the paper does: `out_i` by
//! `2 h_i / (h_{i-1} + h_i)` and `in_i` by `2 h_{i-1} / (h_{i-1} + h_i)`, which
//! keeps the curve C1 in t when c = 0. All zero is the Catmull-Rom tangent.
//! Open ends use the reflected phantom points `2 P_0 - P_1` and
//! `2 P_{n-1} - P_{n-2}` with the end intervals.

use super::hermite::hermite_cubic;
use super::{PiecewisePolynomial, Point};

/// Tension, continuity and bias of one key.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Tcb {
    pub tension: f64,
    pub continuity: f64,
    pub bias: f64,
}

/// The TCB spline through the keys (at least two), with one [`Tcb`] per key.
pub fn kochanek_bartels(
    times: &[f64],
    values: &[Point],
    dim: usize,
    tcb: &[Tcb],
) -> PiecewisePolynomial {
    let n = values.len();
    let h: Vec<f64> = times.windows(2).map(|w| w[1] - w[0]).collect();
    // Differences into and out of each key, and the intervals around it.
    let step = |i: usize, d: usize| -> (f64, f64, f64, f64) {
        let (h_in, h_out) = (h[i.saturating_sub(1).min(n - 2)], h[i.min(n - 2)]);
        let into = if i == 0 {
            values[1][d] - values[0][d]
        } else {
            values[i][d] - values[i - 1][d]
        };
        let out = if i == n - 1 {
            values[n - 1][d] - values[n - 2][d]
        } else {
            values[i + 1][d] - values[i][d]
        };
        (into, out, h_in, h_out)
    };
    // Local Hermite data at key i: leaving (side +1, on its out-interval) or
    // arriving (side -1, on its in-interval). The continuity term swaps sign
    // between the two: (1 +/- c) on the incoming difference, (1 -/+ c) on the outgoing.
    let tangent = |i: usize, d: usize, side: f64| {
        let Tcb {
            tension: t,
            continuity: c,
            bias: b,
        } = tcb[i];
        let (into, out, h_in, h_out) = step(i, d);
        let raw = (1.0 - t) * (1.0 + b) * (1.0 + side * c) / 2.0 * into
            + (1.0 - t) * (1.0 - b) * (1.0 - side * c) / 2.0 * out;
        let h = if side > 0.0 { h_out } else { h_in };
        raw * 2.0 * h / (h_in + h_out)
    };
    let leaving = |i, d| tangent(i, d, 1.0);
    let arriving = |i, d| tangent(i, d, -1.0);
    PiecewisePolynomial::from_segments(times.to_vec(), dim, 3, |i, out| {
        for d in 0..dim {
            let c = hermite_cubic(
                values[i][d],
                values[i + 1][d],
                leaving(i, d),
                arriving(i + 1, d),
            );
            out[4 * d..4 * d + 4].copy_from_slice(&c);
        }
    })
    .ending_at(values[values.len() - 1])
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::curve::{Curve, Order};

    #[test]
    fn zero_tcb_is_catmull_rom_on_even_keys_and_c1_on_uneven() {
        let p = |x: f64| [x, 0.0, 0.0, 0.0];
        let keys = [p(0.0), p(1.0), p(3.0), p(2.0)];
        let c = kochanek_bartels(&[0.0, 1.0, 2.0, 3.0], &keys, 1, &[Tcb::default(); 4]);
        let local = c.local_polynomial(1);
        assert_eq!(local[0], hermite_cubic(1.0, 3.0, 1.5, 0.5).to_vec());
        let c = kochanek_bartels(&[0.0, 0.5, 2.0, 2.2], &keys, 1, &[Tcb::default(); 4]);
        for i in 1..3 {
            let t = [0.0, 0.5, 2.0, 2.2][i];
            let (l, r) = (
                c.evaluate(i - 1, t, Order::First),
                c.evaluate(i, t, Order::First),
            );
            assert!((l.d1[0] - r.d1[0]).abs() < 1e-12);
        }
    }

    /// The tangents on both sides of every interior key against the paper's
    /// formulas written out here (Kochanek and Bartels 1984: source
    /// `(1-t)(1+b)(1+c)/2 (P_i - P_{i-1}) + (1-t)(1-b)(1-c)/2 (P_{i+1} - P_i)`,
    /// destination with the c's swapped, each scaled for uneven spacing by
    /// `2 h / (h_{i-1} + h_i)` of its own interval), with tension, continuity
    /// and bias all nonzero, on even and on uneven keys.
    #[test]
    fn tangents_are_the_papers_on_both_sides_of_a_key() {
        let values = [0.0, 1.0, 3.0, 2.0, 2.5];
        let keys: Vec<Point> = values.iter().map(|&v| [v, 0.0, 0.0, 0.0]).collect();
        let tcb = [
            Tcb::default(),
            Tcb {
                tension: -0.2,
                continuity: 0.6,
                bias: -0.5,
            },
            Tcb {
                tension: 0.3,
                continuity: -0.4,
                bias: 0.25,
            },
            Tcb {
                tension: 0.1,
                continuity: 0.8,
                bias: 0.4,
            },
            Tcb::default(),
        ];
        for times in [[0.0, 1.0, 2.0, 3.0, 4.0], [0.0, 0.5, 2.0, 2.2, 3.0]] {
            let curve = kochanek_bartels(&times, &keys, 1, &tcb);
            for i in 1..4 {
                let Tcb {
                    tension: t,
                    continuity: c,
                    bias: b,
                } = tcb[i];
                let (into, out) = (values[i] - values[i - 1], values[i + 1] - values[i]);
                let (h_in, h_out) = (times[i] - times[i - 1], times[i + 1] - times[i]);
                let source = (1.0 - t) * (1.0 + b) * (1.0 + c) / 2.0 * into
                    + (1.0 - t) * (1.0 - b) * (1.0 - c) / 2.0 * out;
                let destination = (1.0 - t) * (1.0 + b) * (1.0 - c) / 2.0 * into
                    + (1.0 - t) * (1.0 - b) * (1.0 + c) / 2.0 * out;
                // Per unit t: the local tangent over its own interval.
                let leaving = source * 2.0 * h_out / (h_in + h_out) / h_out;
                let arriving = destination * 2.0 * h_in / (h_in + h_out) / h_in;
                let got_leaving = curve.evaluate(i, times[i], Order::First).d1[0];
                let got_arriving = curve.evaluate(i - 1, times[i], Order::First).d1[0];
                assert!(
                    (got_leaving - leaving).abs() <= 1e-12 * leaving.abs(),
                    "{times:?} key {i}: leaving {got_leaving} != {leaving}"
                );
                assert!(
                    (got_arriving - arriving).abs() <= 1e-12 * arriving.abs(),
                    "{times:?} key {i}: arriving {got_arriving} != {arriving}"
                );
            }
        }
    }

    /// Keys 0, 1, 3, 2, 2.5 at t = 0..4 with one continuity on every key:
    /// -1 makes box corners, so the segment from 1 to 3 is its chord (2 at
    /// t = 1.5); +1 inverted corners, tangents 1 and -1 there, so the
    /// Hermite midpoint is 2 + (1 - (-1)) / 8 = 2.25.
    #[test]
    fn box_corners_at_continuity_minus_one() {
        let keys: Vec<Point> = [0.0, 1.0, 3.0, 2.0, 2.5]
            .iter()
            .map(|&v| [v, 0.0, 0.0, 0.0])
            .collect();
        let times = [0.0, 1.0, 2.0, 3.0, 4.0];
        for (c, want) in [(-1.0, 2.0), (1.0, 2.25)] {
            let tcb = [Tcb {
                tension: 0.0,
                continuity: c,
                bias: 0.0,
            }; 5];
            let curve = kochanek_bartels(&times, &keys, 1, &tcb);
            let got = curve.evaluate(1, 1.5, Order::Value).value[0];
            assert!((got - want).abs() <= 1e-15, "c = {c}: {got} != {want}");
        }
    }
}
