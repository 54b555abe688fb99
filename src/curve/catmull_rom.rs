//! Catmull-Rom splines (course notes, "Splines de Catmull-Rom"), in the
//! Barry–Goldman (non-uniform) form on a knot sequence `s`: segment
//! P1 -> P2 with neighbours P0, P3 is the cubic Hermite whose tangents
//! (per unit of s) are
//! `m1 = (P1 - P0)/(s1 - s0) - (P2 - P0)/(s2 - s0) + (P2 - P1)/(s2 - s1)`,
//! `m2 = (P2 - P1)/(s2 - s1) - (P3 - P1)/(s3 - s1) + (P3 - P2)/(s3 - s2)`
//! (three.js `CatmullRomCurve3`'s `initNonuniformCatmullRom`), scaled by
//! `1 - tension`. On unit spacing this is the course's `(P[i+1] - P[i-1]) / 2`.
//!
//! Knots: the keyframe times, or (with `alpha`) spaced `|P_{i+1} - P_i|^alpha`,
//! each segment then re-timed onto `[t_i, t_{i+1}]`: linearly (timing
//! `keys`, three.js's), which keeps the shape's tangent direction at a key
//! but not the speed, or (timing `smooth`) by a monotone cubic per segment
//! chosen so that the velocity in t is continuous at every key.
//!
//! Smooth timing: the knot tangent at a key is shared by both segments, so
//! the segments' u-derivatives there are `L = d_l m` and `R = d_r m`
//! (`d` their knot spacings). Warping segment i by `w_i` (cubic, `w(0) = 0`,
//! `w(1) = 1`, `w'(0) = a_i`, `w'(1) = b_i`) makes the velocities
//! `L b_l / h_l` and `R a_r / h_r` (`h` the time spans). With the speed
//! ratio `q = (|R| / h_r) / (|L| / h_l)`, `b_l = 2q / (1 + q)` and
//! `a_r = 2 / (1 + q)` make both the harmonic mean of the two linear
//! speeds (Fritsch–Butland's mean, as PCHIP's slopes): equal, and with
//! `a, b` in (0, 2) each warp is strictly increasing (Fritsch–Carlson:
//! `a^2 + b^2 < 9`), so the camera never stops or turns back. The ends keep
//! `a = 1`, `b = 1` (a closed curve's join is matched like a key).
//!
//! Coincident points: three.js replaces a spacing under an absolute 1e-4 (the
//! segment's own by 1, a neighbour's by the segment's), which makes the shape
//! depend on the data's units and throws a short segment far off its keys.
//! Here the guard is relative to the segment's window, so scaling every value
//! by `s` scales the curve by `s`: a spacing at most 1e-4 of the largest of the
//! three is degenerate. A degenerate neighbour borrows the segment's spacing
//! (three.js's rule); a degenerate segment is the straight line between its
//! keys (its chord as both tangents, times `1 - tension`): the formula's
//! tangents shrink with the chord there, so this keeps their size without the
//! 0/0.

use super::hermite::hermite_cubic;
use super::{MAX_DIM, PiecewisePolynomial, Point, distance, norm};

/// How the open ends get their outer neighbours.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[derive(serde::Deserialize, serde::Serialize, schemars::JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum CatmullRomEnds {
    /// Phantom points `P_{-1} = 2 P_0 - P_1`, `P_n = 2 P_{n-1} - P_{n-2}`.
    #[default]
    Reflect,
    /// Phantom points equal to the end points.
    Clamp,
}

/// How each segment's parameter runs in time when the knots are spaced by
/// distance (`alpha`); knots at the key times are already C1 in time.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[derive(serde::Deserialize, serde::Serialize, schemars::JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum Timing {
    /// Linear on each segment's keys' times (three.js's): the speed jumps
    /// at keys.
    #[default]
    Keys,
    /// Warped by a monotone cubic per segment: the velocity is continuous
    /// at every key (pieces of degree 9).
    Smooth,
}

/// Options of [`catmull_rom`].
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct CatmullRomOptions {
    /// `None`: knots at the keyframe times; `Some(a)`: knots spaced by distance^a.
    pub alpha: Option<f64>,
    pub tension: f64,
    /// The last key repeats the first (checked by the caller); neighbours wrap.
    pub closed: bool,
    pub ends: CatmullRomEnds,
    pub timing: Timing,
}

/// A knot interval at most this fraction of the largest in its segment's
/// window is degenerate (three.js's 1e-4, taken relative to the data).
const MIN_RELATIVE_SPACING: f64 = 1e-4;

/// The knot spacings of segment `[Q1, Q2]` and its neighbours, `(dt0, dt1, dt2)`,
/// after the relative guard; `None` when the segment's own is degenerate.
fn guarded_spacing(dt0: f64, dt1: f64, dt2: f64) -> Option<(f64, f64, f64)> {
    let floor = MIN_RELATIVE_SPACING * dt0.max(dt1).max(dt2);
    if dt1 <= floor {
        return None;
    }
    let borrow = |dt: f64| if dt <= floor { dt1 } else { dt };
    Some((borrow(dt0), dt1, borrow(dt2)))
}

/// The Catmull-Rom curve through the keys (at least two).
pub fn catmull_rom(
    times: &[f64],
    values: &[Point],
    dim: usize,
    options: CatmullRomOptions,
) -> PiecewisePolynomial {
    let n = values.len();
    // Extended points Q[0..n+2] = (phantom or wrapped), P_0..P_{n-1}, (phantom or wrapped),
    // with the time intervals between consecutive ones.
    let mut points = Vec::with_capacity(n + 2);
    let mut intervals = Vec::with_capacity(n + 1);
    let h: Vec<f64> = times.windows(2).map(|w| w[1] - w[0]).collect();
    let (before, after, h_before, h_after) = if options.closed && n >= 3 {
        (values[n - 2], values[1], h[n - 2], h[0])
    } else {
        let reflect = |a: &Point, b: &Point| {
            let mut p = [0.0; MAX_DIM];
            for d in 0..dim {
                p[d] = 2.0 * a[d] - b[d];
            }
            p
        };
        match options.ends {
            CatmullRomEnds::Reflect => (
                reflect(&values[0], &values[1]),
                reflect(&values[n - 1], &values[n - 2]),
                h[0],
                h[n - 2],
            ),
            CatmullRomEnds::Clamp => (values[0], values[n - 1], h[0], h[n - 2]),
        }
    };
    points.push(before);
    points.extend_from_slice(values);
    points.push(after);
    intervals.push(h_before);
    intervals.extend_from_slice(&h);
    intervals.push(h_after);
    // Knot spacing between Q[j] and Q[j+1].
    let spacing: Vec<f64> = match options.alpha {
        None => intervals,
        Some(alpha) => points
            .windows(2)
            .map(|w| distance(&w[0], &w[1], dim).powf(alpha))
            .collect(),
    };
    let scale = 1.0 - options.tension;
    // Each segment's u-derivatives at its start and end, for smooth timing.
    let mut tangents: Vec<(Point, Point)> = Vec::with_capacity(n - 1);
    let curve = PiecewisePolynomial::from_segments(times.to_vec(), dim, 3, |i, out| {
        // Segment i is Q[i+1] -> Q[i+2], neighbours Q[i], Q[i+3].
        let (p0, p1, p2, p3) = (&points[i], &points[i + 1], &points[i + 2], &points[i + 3]);
        let window = (spacing[i], spacing[i + 1], spacing[i + 2]);
        let guarded = match options.alpha {
            None => Some(window),
            Some(_) => guarded_spacing(window.0, window.1, window.2),
        };
        let (mut start, mut end) = ([0.0; MAX_DIM], [0.0; MAX_DIM]);
        for d in 0..dim {
            (start[d], end[d]) = match guarded {
                // A degenerate segment: its chord as both tangents.
                None => (scale * (p2[d] - p1[d]), scale * (p2[d] - p1[d])),
                Some((dt0, dt1, dt2)) => {
                    let m1 = (p1[d] - p0[d]) / dt0 - (p2[d] - p0[d]) / (dt0 + dt1)
                        + (p2[d] - p1[d]) / dt1;
                    let m2 = (p2[d] - p1[d]) / dt1 - (p3[d] - p1[d]) / (dt1 + dt2)
                        + (p3[d] - p2[d]) / dt2;
                    (scale * dt1 * m1, scale * dt1 * m2)
                }
            };
            let c = hermite_cubic(p1[d], p2[d], start[d], end[d]);
            out[4 * d..4 * d + 4].copy_from_slice(&c);
        }
        tangents.push((start, end));
    })
    .ending_at(values[values.len() - 1]);
    match (options.alpha, options.timing) {
        (Some(_), Timing::Smooth) => {
            curve.warped(&smooth_warps(&tangents, &h, dim, options.closed))
        }
        _ => curve,
    }
}

/// Each segment's warp `(a, b)` for smooth timing (see the module's doc):
/// at every key joining two segments, `b` of the one before and `a` of the
/// one after make the velocity continuous. `tangents[i]` are segment i's
/// u-derivatives at its ends, `h[i]` its time span.
fn smooth_warps(
    tangents: &[(Point, Point)],
    h: &[f64],
    dim: usize,
    closed: bool,
) -> Vec<(f64, f64)> {
    let segments = tangents.len();
    let mut warps = vec![(1.0, 1.0); segments];
    let mut join = |left: usize, right: usize| {
        let arriving = norm(&tangents[left].1[..dim]);
        let leaving = norm(&tangents[right].0[..dim]);
        // The speed ratio, right over left, of the linear timing.
        let q = (leaving / arriving) * (h[left] / h[right]);
        if q.is_nan() {
            // No motion on either side (zero tangents): nothing to match.
            return;
        }
        warps[left].1 = 2.0 / (1.0 + 1.0 / q);
        warps[right].0 = 2.0 / (1.0 + q);
    };
    for key in 1..segments {
        join(key - 1, key);
    }
    if closed && segments >= 2 {
        join(segments - 1, 0);
    }
    warps
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::curve::Curve;

    #[test]
    fn distance_holds_from_1e_minus_300_to_1e300() {
        for scale in [1e-300, 1e-160, 1e-150, 1.0, 1e150, 1e160, 1e300] {
            let b = [3.0 * scale, -4.0 * scale, 0.0, 0.0];
            let d = distance(&[0.0; 4], &b, 2);
            assert!(
                (d / (5.0 * scale) - 1.0).abs() <= 2.0 * f64::EPSILON,
                "{scale}: {d}"
            );
        }
        assert_eq!(distance(&[1.0; 4], &[1.0; 4], 3), 0.0);
    }

    #[test]
    fn the_guard_is_relative_to_the_window() {
        // three.js's absolute rule would replace all of these.
        assert_eq!(guarded_spacing(2e-5, 1e-5, 3e-5), Some((2e-5, 1e-5, 3e-5)));
        // A neighbour at most 1e-4 of the window borrows the segment's spacing.
        assert_eq!(guarded_spacing(1e-9, 1.0, 0.5), Some((1.0, 1.0, 0.5)));
        assert_eq!(guarded_spacing(0.0, 1.0, 0.0), Some((1.0, 1.0, 1.0)));
        // The segment's own: degenerate, also when everything coincides.
        assert_eq!(guarded_spacing(1.0, 1e-5, 1.0), None);
        assert_eq!(guarded_spacing(0.0, 0.0, 0.0), None);
    }

    #[test]
    fn uniform_tangents_are_the_course_ones() {
        let p = |x: f64, y: f64| [x, y, 0.0, 0.0];
        let keys = [p(0.0, 0.0), p(1.0, 2.0), p(3.0, 3.0), p(4.0, 0.0)];
        for alpha in [None, Some(0.0)] {
            let c = catmull_rom(
                &[0.0, 1.0, 2.0, 3.0],
                &keys,
                2,
                CatmullRomOptions {
                    alpha,
                    ..Default::default()
                },
            );
            // Segment 1: h2 = (P2 - P0)/2, h3 = (P3 - P1)/2 in local u.
            let local = c.local_polynomial(1);
            for d in 0..2 {
                let want = hermite_cubic(
                    keys[1][d],
                    keys[2][d],
                    (keys[2][d] - keys[0][d]) / 2.0,
                    (keys[3][d] - keys[1][d]) / 2.0,
                );
                assert_eq!(local[d], want.to_vec(), "alpha {alpha:?}");
            }
        }
    }
}
