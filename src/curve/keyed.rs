//! A curve as keyframe tracks hold it (glTF 2.0 animation samplers): values
//! at the curve's own breakpoints and, for cubic pieces, the one-sided
//! derivatives there.
//!
//! A curve whose every segment is a polynomial in t of degree at most 3 and
//! whose value is continuous at its breakpoints is exactly a cubic Hermite
//! spline on those breakpoints: segment `[t_k, t_k+1]` is the Hermite cubic
//! of `P_k`, `P_k+1` and the derivatives `dP/dt` leaving `t_k` and arriving
//! at `t_k+1` (glTF `CUBICSPLINE`, whose formula scales the tangents by the
//! key interval). Degree at most 1 is `LINEAR`; piecewise constant curves
//! that hold each key's value until the next are `STEP`. Anything else (a
//! higher degree, a rational or eased piece, a jump) has no exact track.

use super::{Curve, Order, Point, SegmentForm};

/// How a track interpolates between its keys.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TrackInterpolation {
    /// Each key's value until the next key.
    Step,
    /// Straight between keys.
    Linear,
    /// Cubic Hermite with per-key in- and out-derivatives.
    CubicSpline,
}

/// A curve's exact keyframe track.
#[derive(Debug, Clone, PartialEq)]
pub struct KeyedTrack {
    pub interpolation: TrackInterpolation,
    pub times: Vec<f64>,
    pub values: Vec<Point>,
    /// `dP/dt` arriving at each key (the first key's: the leaving one).
    pub in_tangents: Vec<Point>,
    /// `dP/dt` leaving each key (the last key's: the arriving one).
    pub out_tangents: Vec<Point>,
}

/// Values at a break from both sides agree to this many ulps of their scale.
const JOIN_TOLERANCE: f64 = 8.0 * f64::EPSILON;

/// The exact track of `curve`, if it has one (see the module doc).
pub fn keyed(curve: &dyn Curve) -> Option<KeyedTrack> {
    let breaks = curve.breaks();
    let dim = curve.dimension();
    let segments = curve.segment_count();
    let mut degree = 0;
    for i in 0..segments {
        if curve.form(i) != SegmentForm::Polynomial {
            return None;
        }
        degree = degree.max(curve.segment_degree(i));
    }
    if degree > 3 {
        return None;
    }
    if breaks[0] == breaks[breaks.len() - 1] {
        // One key: a constant.
        let j = curve.evaluate(0, breaks[0], Order::Value);
        return Some(KeyedTrack {
            interpolation: TrackInterpolation::Linear,
            times: vec![breaks[0]],
            values: vec![j.value],
            in_tangents: vec![[0.0; super::MAX_DIM]],
            out_tangents: vec![[0.0; super::MAX_DIM]],
        });
    }
    let order = if degree > 1 {
        Order::First
    } else {
        Order::Value
    };
    let n = breaks.len();
    let mut values = Vec::with_capacity(n);
    let mut in_tangents = Vec::with_capacity(n);
    let mut out_tangents = Vec::with_capacity(n);
    let mut continuous = true;
    for (k, &t) in breaks.iter().enumerate() {
        let leaving = curve.evaluate(k.min(segments - 1), t, order);
        let arriving = curve.evaluate(k.saturating_sub(1), t, order);
        let scale = (0..dim).fold(0.0_f64, |m, d| {
            m.max(leaving.value[d].abs()).max(arriving.value[d].abs())
        });
        if (0..dim).any(|d| (leaving.value[d] - arriving.value[d]).abs() > JOIN_TOLERANCE * scale) {
            continuous = false;
        }
        // The key's value: the piece that leaves it (the last: that arrives).
        values.push(if k + 1 == n {
            arriving.value
        } else {
            leaving.value
        });
        in_tangents.push(if k == 0 { leaving.d1 } else { arriving.d1 });
        out_tangents.push(if k + 1 == n { arriving.d1 } else { leaving.d1 });
    }
    let interpolation = match (degree, continuous) {
        (0, _) => {
            // STEP holds each key's value over the segment that leaves it
            // (a piecewise constant curve may jump inside a segment, just
            // after its key, which the values at the keys do not show).
            let holds = (0..segments).all(|i| {
                let inside = curve.evaluate(i, 0.5 * (breaks[i] + breaks[i + 1]), Order::Value);
                inside.value[..dim] == values[i][..dim]
            });
            if !holds {
                return None;
            }
            if continuous {
                TrackInterpolation::Linear
            } else {
                TrackInterpolation::Step
            }
        }
        (_, false) => return None,
        (1, true) => TrackInterpolation::Linear,
        _ => TrackInterpolation::CubicSpline,
    };
    Some(KeyedTrack {
        interpolation,
        times: breaks.to_vec(),
        values,
        in_tangents,
        out_tangents,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::curve::hermite::from_slopes;
    use crate::curve::linear::linear;
    use crate::curve::step::{StepCurve, StepHold};

    fn p(x: f64) -> Point {
        [x, 0.0, 0.0, 0.0]
    }

    #[test]
    fn a_hermite_curve_is_its_own_track() {
        let c = from_slopes(
            &[0.0, 1.0, 3.0],
            &[p(1.0), p(1.0), p(-2.0)],
            &[p(0.0), p(1.0), p(0.5)],
            1,
        );
        let k = keyed(&c).unwrap();
        assert_eq!(k.interpolation, TrackInterpolation::CubicSpline);
        assert_eq!(k.times, vec![0.0, 1.0, 3.0]);
        assert_eq!(k.values[1][0], 1.0);
        assert!(
            (k.out_tangents[1][0] - 1.0).abs() < 1e-12 && (k.in_tangents[1][0] - 1.0).abs() < 1e-12
        );
        assert!((k.in_tangents[2][0] - 0.5).abs() < 1e-12);
    }

    #[test]
    fn linear_and_step() {
        let l = linear(&[0.0, 2.0], &[p(0.0), p(4.0)], 1);
        assert_eq!(keyed(&l).unwrap().interpolation, TrackInterpolation::Linear);
        let s = StepCurve::new(
            &[0.0, 1.0, 2.0],
            &[p(1.0), p(2.0), p(3.0)],
            1,
            StepHold::Previous,
        );
        let k = keyed(&s).unwrap();
        assert_eq!(k.interpolation, TrackInterpolation::Step);
        assert_eq!(
            k.values.iter().map(|v| v[0]).collect::<Vec<_>>(),
            vec![1.0, 2.0, 3.0]
        );
        // Holding the next key's value is not a glTF STEP track.
        let s = StepCurve::new(
            &[0.0, 1.0, 2.0],
            &[p(1.0), p(2.0), p(3.0)],
            1,
            StepHold::Next,
        );
        assert_eq!(keyed(&s), None);
    }
}
