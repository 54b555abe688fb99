//! A camera that looks along its path: rotation-minimizing frames by double
//! reflection (Wang, Jüttler, Zheng and Liu, "Computation of Rotation
//! Minimizing Frames", ACM TOG 27(1), 2008, Algorithm 1).
//!
//! From a frame `(x_i, t_i, r_i)` (point, unit tangent, unit reference
//! vector normal to the tangent) to the next point: reflect in the plane
//! bisecting `x_i x_i+1` (`v1 = x_i+1 - x_i`, `r^L = r_i - 2 (v1.r_i)/(v1.v1)
//! v1`, likewise `t^L`), then in the plane that takes `t^L` to `t_i+1`
//! (`v2 = t_i+1 - t^L`, `r_i+1 = r^L - 2 (v2.r^L)/(v2.v2) v2`). The frame
//! turns about the tangent as little as it can (no twist), where a Frenet
//! frame flips at inflections and is undefined on straight stretches; the
//! error per step is O(h^5), so a fixed grid of [`STEPS_PER_SEGMENT`] steps
//! per segment (at most [`MAX_STEPS`] in all) is exact to far below what a
//! camera shows. A frame between grid points is one more double reflection
//! from the grid point before it, so frames do not depend on the frame rate.
//!
//! The seed `r_0` is the request's `up` made normal to the first tangent.
//! On a closed path (end point and tangent those of the start) the frame
//! comes back turned about the tangent by the twist at the seam; spreading
//! `-twist (t - t0) / (t1 - t0)` along the loop closes it.

use glam::DVec3;

use super::sampling::SegmentCursor;
use super::search::interval;
use super::{Curve, Jet, Order};

/// Grid steps per segment of the curve.
const STEPS_PER_SEGMENT: usize = 32;
/// Grid steps in all (curves with many segments get fewer per segment).
const MAX_STEPS: usize = 1 << 16;

/// Why a path has no frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum RigError {
    /// The path never moves: no direction of travel anywhere.
    NeverMoves,
    /// `up` is along the direction of travel at `t`.
    UpAlongPath { t: f64 },
}

/// The curve's jet at `t` (clamped to its domain), in 3-D.
pub fn jet_at(curve: &dyn Curve, t: f64, order: Order) -> (DVec3, DVec3, DVec3) {
    let [a, b] = curve.domain();
    let t = t.clamp(a, b);
    jet_in(
        curve,
        SegmentCursor::new(curve.breaks()).locate(t),
        t,
        order,
    )
}

/// Segment `segment`'s jet at `t`, in 3-D.
fn jet_in(curve: &dyn Curve, segment: usize, t: f64, order: Order) -> (DVec3, DVec3, DVec3) {
    let Jet { value, d1, d2 } = curve.evaluate(segment, t, order);
    let v = |p: [f64; 4]| DVec3::new(p[0], p[1], p[2]);
    (v(value), v(d1), v(d2))
}

/// One double-reflection step from `(x0, t0, r0)` to the point `x1` with
/// unit tangent `t1`: the reference vector there.
fn double_reflection(x0: DVec3, t0: DVec3, r0: DVec3, x1: DVec3, t1: DVec3) -> DVec3 {
    let v1 = x1 - x0;
    let c1 = v1.dot(v1);
    let (r_l, t_l) = if c1 > 0.0 {
        (
            r0 - (2.0 / c1) * v1.dot(r0) * v1,
            t0 - (2.0 / c1) * v1.dot(t0) * v1,
        )
    } else {
        (r0, t0)
    };
    let v2 = t1 - t_l;
    let c2 = v2.dot(v2);
    let r1 = if c2 > 0.0 {
        r_l - (2.0 / c2) * v2.dot(r_l) * v2
    } else {
        r_l
    };
    // Keep it exactly normal to the tangent and of unit length.
    (r1 - r1.dot(t1) * t1).normalize()
}

/// The rotation-minimizing frames of a 3-D curve on a fixed grid.
#[derive(Debug, Clone)]
pub struct RotationMinimizingFrames {
    times: Vec<f64>,
    points: Vec<DVec3>,
    tangents: Vec<DVec3>,
    normals: Vec<DVec3>,
    /// The signed angle about the tangent from the end frame to the start
    /// frame, when the path is closed.
    twist_at_seam: Option<f64>,
    /// Spread `twist_at_seam` along the path.
    close: bool,
    /// What counts as at rest on this path.
    rest: Rest,
}

/// Positions and directions of travel on the grid. A pause (at rest to
/// second order) holds the direction the path had; one at the very start
/// takes the first direction it will have. Only a path that never moves has
/// none: `NeverMoves`.
fn grid_directions(
    curve: &dyn Curve,
    times: &[f64],
    rest: Rest,
) -> Result<(Vec<DVec3>, Vec<DVec3>), RigError> {
    let mut points = Vec::with_capacity(times.len());
    let mut directions = Vec::with_capacity(times.len());
    for &t in times {
        let (p, direction) = travel(curve, t, rest, side_at(curve, t));
        points.push(p);
        directions.push(direction);
    }
    let first = directions
        .iter()
        .find_map(|d| *d)
        .ok_or(RigError::NeverMoves)?;
    let mut held = first;
    let tangents = directions
        .into_iter()
        .map(|d| {
            held = d.unwrap_or(held);
            held
        })
        .collect();
    Ok((points, tangents))
}

/// Which one-sided limit of the direction of travel a rest point takes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Side {
    /// The direction it had (every rest point but the very start).
    Before,
    /// The direction it is about to have (the start of the path).
    After,
}

/// Speeds (and accelerations) below these move the camera less than 1e-12
/// of the scene over the whole domain: the path is at rest.
#[derive(Debug, Clone, Copy)]
struct Rest {
    speed: f64,
    acceleration: f64,
}

impl Rest {
    fn of(curve: &dyn Curve, scale: f64) -> Self {
        let [a, b] = curve.domain();
        let span = (b - a).max(f64::MIN_POSITIVE);
        let speed = 1e-12 * scale / span;
        Rest {
            speed,
            acceleration: speed / span,
        }
    }
}

/// The position at `t` and the unit direction of travel there, `None` for
/// the direction where the path is at rest to second order (a pause).
///
/// A moving path takes the velocity of the segment that starts at `t`. At
/// rest the direction is the limit of the tangent from `side`: the velocity
/// of the segment that ends at `t` (`Before`, at a key), else that of the
/// acceleration, since `p'(t0 + h) ~ h p''(t0)`: `-p''(t0-)` from `Before`,
/// `+p''(t0+)` from `After` (they agree unless the path turns back).
fn travel(curve: &dyn Curve, t: f64, rest: Rest, side: Side) -> (DVec3, Option<DVec3>) {
    let [a, b] = curve.domain();
    let t = t.clamp(a, b);
    let breaks = curve.breaks();
    let segment = SegmentCursor::new(breaks).locate(t);
    let unit = |d: DVec3, least: f64| {
        let length = d.length();
        (length.is_finite() && length > least).then(|| d / length)
    };
    // The velocity alone while moving (every grid point, as a rule); the
    // acceleration only at rest.
    let (p, d1, _) = jet_in(curve, segment, t, Order::First);
    if let Some(direction) = unit(d1, rest.speed) {
        return (p, Some(direction));
    }
    let second = |segment: usize| jet_in(curve, segment, t, Order::Second);
    let direction = match side {
        Side::After => unit(second(segment).2, rest.acceleration),
        Side::Before if segment > 0 && breaks[segment] == t => {
            let (_, d1, d2) = second(segment - 1);
            unit(d1, rest.speed).or_else(|| unit(-d2, rest.acceleration))
        }
        Side::Before => unit(-second(segment).2, rest.acceleration),
    };
    (p, direction)
}

/// The side a grid or sample time at `t` takes its rest-point limit from.
fn side_at(curve: &dyn Curve, t: f64) -> Side {
    if t <= curve.domain()[0] {
        Side::After
    } else {
        Side::Before
    }
}

impl RotationMinimizingFrames {
    /// The frames of `curve` seeded by `up`. The curve must be 3-D.
    pub fn new(curve: &dyn Curve, up: DVec3) -> Result<Self, RigError> {
        let breaks = curve.breaks();
        let segments = curve.segment_count();
        let per = (MAX_STEPS / segments.max(1)).clamp(1, STEPS_PER_SEGMENT);
        let mut times = Vec::with_capacity(segments * per + 1);
        for i in 0..segments {
            let (a, b) = (breaks[i], breaks[i + 1]);
            for k in 0..per {
                times.push(a + (b - a) * (k as f64 / per as f64));
            }
        }
        times.push(breaks[breaks.len() - 1]);
        let scale = times
            .iter()
            .map(|&t| jet_at(curve, t, Order::Value).0.abs().max_element())
            .fold(0.0_f64, f64::max);
        let rest = Rest::of(curve, scale);
        let (points, tangents) = grid_directions(curve, &times, rest)?;
        let mut normals: Vec<DVec3> = Vec::with_capacity(times.len());
        for (i, (&p, &tan)) in points.iter().zip(&tangents).enumerate() {
            let r = match normals.last() {
                Some(&r0) => double_reflection(points[i - 1], tangents[i - 1], r0, p, tan),
                None => {
                    let r = up - up.dot(tan) * tan;
                    if r.length() <= 1e-9 {
                        return Err(RigError::UpAlongPath { t: times[0] });
                    }
                    r.normalize()
                }
            };
            normals.push(r);
        }
        let n = times.len() - 1;
        let closed = (points[n] - points[0]).abs().max_element() <= 1e-9 * scale
            && tangents[n].dot(tangents[0]) >= 1.0 - 1e-12;
        let twist_at_seam = closed.then(|| {
            let (from, to) = (normals[n], normals[0]);
            from.cross(to).dot(tangents[0]).atan2(from.dot(to))
        });
        Ok(Self {
            times,
            points,
            tangents,
            normals,
            twist_at_seam,
            close: false,
            rest,
        })
    }

    /// The twist at the seam of a closed path (radians, about the tangent,
    /// from the end frame to the start frame); `None` for an open path.
    pub fn twist_at_seam(&self) -> Option<f64> {
        self.twist_at_seam
    }

    /// Spreads the twist at the seam evenly (in t) along the path, so the
    /// end frame is the start frame. False on an open path.
    pub fn close_twist(&mut self) -> bool {
        self.close = self.twist_at_seam.is_some();
        self.close
    }

    /// The grid of times the frames are kept at.
    pub fn times(&self) -> &[f64] {
        &self.times
    }

    /// Position, unit tangent and unit normal (the frame's up) at `t`
    /// (clamped to the domain).
    pub fn at(&self, curve: &dyn Curve, t: f64) -> Result<(DVec3, DVec3, DVec3), RigError> {
        let (t0, t1) = (self.times[0], self.times[self.times.len() - 1]);
        let t = t.clamp(t0, t1);
        let j = interval(&self.times, t);
        let (p, tan, mut r) = if self.times[j] == t {
            (self.points[j], self.tangents[j], self.normals[j])
        } else {
            let (p, direction) = travel(curve, t, self.rest, Side::Before);
            // In a pause the grid point before holds the direction (it is
            // the held or the first one).
            let tan = direction.unwrap_or(self.tangents[j]);
            let r = double_reflection(self.points[j], self.tangents[j], self.normals[j], p, tan);
            (p, tan, r)
        };
        if let (true, Some(twist)) = (self.close, self.twist_at_seam) {
            let angle = twist * (t - t0) / (t1 - t0);
            r = glam::DQuat::from_axis_angle(tan, angle) * r;
            r = (r - r.dot(tan) * tan).normalize();
        }
        Ok((p, tan, r))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::curve::hermite::from_slopes;

    fn p(x: f64, y: f64, z: f64) -> [f64; 4] {
        [x, y, z, 0.0]
    }

    /// A helix x = cos t, y = sin t, z = t / 2 as a Hermite spline with the
    /// exact derivatives at 33 keys (error ~1e-7, far below what is tested).
    fn helix() -> impl Curve {
        let ts: Vec<f64> = (0..=32).map(|i| i as f64 * 0.25).collect();
        let values: Vec<_> = ts.iter().map(|&t| p(t.cos(), t.sin(), 0.5 * t)).collect();
        let slopes: Vec<_> = ts.iter().map(|&t| p(-t.sin(), t.cos(), 0.5)).collect();
        from_slopes(&ts, &values, &slopes, 3)
    }

    #[test]
    fn frames_are_orthonormal_and_along_the_tangent() {
        let c = helix();
        let rmf = RotationMinimizingFrames::new(&c, DVec3::Z).unwrap();
        for k in 0..=100 {
            let t = 8.0 * k as f64 / 100.0;
            let (_, tan, r) = rmf.at(&c, t).unwrap();
            assert!((tan.length() - 1.0).abs() < 1e-12 && (r.length() - 1.0).abs() < 1e-12);
            assert!(tan.dot(r).abs() < 1e-12);
            let (_, d1, _) = jet_at(&c, t, Order::First);
            assert!((tan - d1.normalize()).length() < 1e-12);
        }
    }

    #[test]
    fn no_twist_about_the_tangent() {
        // The frame's angular velocity along the tangent, (dr/dt . (t x r)),
        // is zero for an RMF: by finite differences, against the helix's
        // Frenet frame whose normal turns about the tangent at the torsion
        // times the speed (tau = c / (a^2 + c^2) = 0.4, speed sqrt(1.25)).
        let c = helix();
        let rmf = RotationMinimizingFrames::new(&c, DVec3::Z).unwrap();
        let h = 1e-4;
        for k in 1..40 {
            let t = 0.2 * k as f64;
            let (_, tan, r) = rmf.at(&c, t).unwrap();
            let (_, _, r0) = rmf.at(&c, t - h).unwrap();
            let (_, _, r1) = rmf.at(&c, t + h).unwrap();
            let twist = ((r1 - r0) / (2.0 * h)).dot(tan.cross(r));
            assert!(twist.abs() < 1e-6, "twist {twist} at {t}");
            // Frenet: the principal normal (-cos t, -sin t, 0).
            let n = |t: f64| DVec3::new(-t.cos(), -t.sin(), 0.0);
            let exact = DVec3::new(-t.sin(), t.cos(), 0.5).normalize();
            let frenet = ((n(t + h) - n(t - h)) / (2.0 * h)).dot(exact.cross(n(t)));
            assert!(
                (frenet.abs() - 0.4 * 1.25_f64.sqrt()).abs() < 1e-6,
                "frenet {frenet}"
            );
        }
    }

    #[test]
    fn a_planar_curve_keeps_up_normal_to_its_plane() {
        // An S in the plane z = 0 (an inflection, where Frenet flips).
        let ts = [0.0, 1.0, 2.0, 3.0];
        let values = [
            p(0.0, 0.0, 0.0),
            p(1.0, 1.0, 0.0),
            p(2.0, -1.0, 0.0),
            p(3.0, 0.0, 0.0),
        ];
        let slopes = [
            p(1.0, 1.0, 0.0),
            p(1.0, 0.0, 0.0),
            p(1.0, 0.0, 0.0),
            p(1.0, 1.0, 0.0),
        ];
        let c = from_slopes(&ts, &values, &slopes, 3);
        // Up leaning along the first tangent: made normal to it, it is +Z.
        let rmf = RotationMinimizingFrames::new(&c, DVec3::new(0.3, 0.3, 1.0)).unwrap();
        for k in 0..=60 {
            let (_, _, r) = rmf.at(&c, 3.0 * k as f64 / 60.0).unwrap();
            assert!((r - DVec3::Z).length() < 1e-12, "{r}");
        }
    }

    #[test]
    fn degenerate_paths_say_where() {
        let ts = [0.0, 1.0, 2.0];
        let zero = [p(0.0, 0.0, 0.0); 3];
        let c = from_slopes(&ts, &[p(1.0, 2.0, 3.0); 3], &zero, 3);
        assert_eq!(
            RotationMinimizingFrames::new(&c, DVec3::Y).unwrap_err(),
            RigError::NeverMoves
        );
        // Still, then off along +x from rest: +x all along (the direction it
        // is about to have, then the acceleration's at t = 1, then the velocity's).
        let still = [p(0.0, 0.0, 0.0), p(0.0, 0.0, 0.0), p(1.0, 0.0, 0.0)];
        let c = from_slopes(&ts, &still, &zero, 3);
        let rmf = RotationMinimizingFrames::new(&c, DVec3::Y).unwrap();
        for k in 0..=20 {
            let (_, tan, _) = rmf.at(&c, k as f64 / 10.0).unwrap();
            assert!((tan - DVec3::X).length() < 1e-15, "{k}: {tan}");
        }
        let up_line = [p(0.0, 0.0, 0.0), p(0.0, 1.0, 0.0), p(0.0, 2.0, 0.0)];
        let slopes = [p(0.0, 1.0, 0.0); 3];
        let c = from_slopes(&ts, &up_line, &slopes, 3);
        assert_eq!(
            RotationMinimizingFrames::new(&c, DVec3::Y).unwrap_err(),
            RigError::UpAlongPath { t: 0.0 }
        );
    }
}
