//! A C2 rotation spline, constructed as scipy's `RotationSpline` is
//! (`scipy/spatial/transform/_rotation_spline.py`; the method of
//! "Smooth Attitude Interpolation", Burchard et al.): on segment k the
//! rotation is `R_k exp(v(t - t_k))`, `v` a cubic in the rotation vector
//! with `v(0) = 0`, `v(h_k) = log(R_k^-1 R_{k+1})`, `v'(0)` the key's body
//! angular rate and `v'(h_k) = A(v) w_{k+1}`. The interior rates make the
//! angular acceleration continuous (a block-tridiagonal system whose
//! nonlinear term is iterated, 10 rounds at most, until the rates move by
//! less than 1e-9 of themselves: scipy's `MAX_ITER` and `TOL`); the end
//! rates are the end segments' mean rates, as scipy's are.
//!
//! Rates here are in the body frame, as scipy gives them; world-frame rates
//! are `R w` (and so are accelerations: `d/dt (R w) = R w'`, since
//! `R [w]x w = 0`).

use glam::{DMat3, DQuat, DVec3};

/// scipy's `RotationSpline.MAX_ITER`.
const MAX_ROUNDS: usize = 10;
/// scipy's `RotationSpline.TOL`.
const TOLERANCE: f64 = 1e-9;
/// Below this angle the closed forms lose digits; scipy switches to series.
const SMALL_ANGLE: f64 = 1e-4;

/// The cross-product matrix `[x]x`.
fn skew(x: DVec3) -> DMat3 {
    DMat3::from_cols(
        DVec3::new(0.0, x.z, -x.y),
        DVec3::new(-x.z, 0.0, x.x),
        DVec3::new(x.y, -x.x, 0.0),
    )
}

/// The map from a rotation vector's rate to the body angular rate,
/// `I - (1 - cos a)/a^2 [v]x + (a - sin a)/a^3 [v]x^2` (scipy's
/// `_rotvec_dot_to_angular_rate_matrix`).
pub fn rate_of_rotvec(v: DVec3) -> DMat3 {
    let a = v.length();
    let (k1, k2) = if a > SMALL_ANGLE {
        ((1.0 - a.cos()) / (a * a), (a - a.sin()) / (a * a * a))
    } else {
        (0.5 - a * a / 24.0, 1.0 / 6.0 - a * a / 120.0)
    };
    let s = skew(v);
    DMat3::IDENTITY - s * k1 + s * s * k2
}

/// The inverse map, from a body angular rate to the rotation vector's rate,
/// `I + [v]x / 2 + (1 - (a/2) / tan(a/2))/a^2 [v]x^2` (scipy's
/// `_angular_rate_to_rotvec_dot_matrix`).
fn rotvec_rate_of(v: DVec3) -> DMat3 {
    let a = v.length();
    let k = if a > SMALL_ANGLE {
        (1.0 - 0.5 * a / (0.5 * a).tan()) / (a * a)
    } else {
        1.0 / 12.0 + a * a / 720.0
    };
    let s = skew(v);
    DMat3::IDENTITY + s * 0.5 + s * s * k
}

/// The part of the body angular acceleration that `v''` does not give:
/// `d/dt (rate_of_rotvec(v)) v'` (scipy's
/// `_angular_acceleration_nonlinear_term`, its series included).
fn acceleration_term(v: DVec3, dv: DVec3) -> DVec3 {
    let a = v.length();
    let dp = v.dot(dv);
    let cp = v.cross(dv);
    let ccp = v.cross(cp);
    let dccp = dv.cross(cp);
    let (k1, k2, k3) = if a > SMALL_ANGLE {
        let (s, c) = a.sin_cos();
        (
            (-a * s - 2.0 * (c - 1.0)) / a.powi(4),
            (-2.0 * a + 3.0 * s - a * c) / a.powi(5),
            (a - s) / a.powi(3),
        )
    } else {
        (
            1.0 / 12.0 - a * a / 180.0,
            -1.0 / 60.0 + a * a / 12604.0,
            1.0 / 6.0 - a * a / 120.0,
        )
    };
    dp * (k1 * cp + k2 * ccp) + k3 * dccp
}

/// The rotation vector of a unit quaternion: its axis times its angle in
/// [0, pi] (scipy's `as_rotvec`).
pub fn rotvec(q: DQuat) -> DVec3 {
    let q = if q.w < 0.0 { -q } else { q };
    let v = DVec3::new(q.x, q.y, q.z);
    let s = v.length();
    if s < 1e-300 {
        return DVec3::ZERO;
    }
    v * (2.0 * s.atan2(q.w) / s)
}

/// The unit quaternion of a rotation vector.
pub fn from_rotvec(v: DVec3) -> DQuat {
    let half = 0.5 * v.length();
    if half < 1e-300 {
        return DQuat::IDENTITY;
    }
    let k = half.sin() / (2.0 * half);
    DQuat::from_xyzw(v.x * k, v.y * k, v.z * k, half.cos())
}

/// Solves the block-tridiagonal system `lower_r x_{r-1} + diag_r x_r +
/// upper_r x_{r+1} = rhs_r` by block elimination (the blocks are
/// diagonally dominant: `diag` is `4 (1/h + 1/h')` against `2/h` and
/// `2/h'` off it).
fn block_tridiagonal(
    lower: &[DMat3],
    diag: &[DMat3],
    upper: &[DMat3],
    rhs: &[DVec3],
) -> Vec<DVec3> {
    let m = diag.len();
    let mut c = vec![DMat3::ZERO; m];
    let mut d = vec![DVec3::ZERO; m];
    for r in 0..m {
        let (pivot, b) = if r == 0 {
            (diag[0], rhs[0])
        } else {
            (diag[r] - lower[r] * c[r - 1], rhs[r] - lower[r] * d[r - 1])
        };
        let inverse = pivot.inverse();
        if r + 1 < m {
            c[r] = inverse * upper[r];
        }
        d[r] = inverse * b;
    }
    for r in (0..m.saturating_sub(1)).rev() {
        d[r] = d[r] - c[r] * d[r + 1];
    }
    d
}

/// The spline: the keys (aligned so that each segment takes the shorter
/// arc) and each segment's cubic `v(s) = ((c3 s + c2) s + c1) s`.
#[derive(Debug, Clone)]
pub struct RotationSpline {
    times: Vec<f64>,
    keys: Vec<DQuat>,
    cubics: Vec<[DVec3; 3]>,
}

impl RotationSpline {
    /// The spline through unit quaternions `keys` at strictly increasing
    /// `times` (two keys at least).
    pub fn new(times: &[f64], keys: &[DQuat]) -> Self {
        let n = keys.len();
        debug_assert!(n >= 2 && times.len() == n);
        let steps: Vec<f64> = times.windows(2).map(|w| w[1] - w[0]).collect();
        let rotvecs: Vec<DVec3> = keys
            .windows(2)
            .map(|w| rotvec(w[0].conjugate() * w[1]))
            .collect();
        // The rate at each key: the end keys' from their segments alone.
        let mut rates: Vec<DVec3> = std::iter::once(rotvecs[0] / steps[0])
            .chain(rotvecs.iter().zip(&steps).map(|(&v, &h)| v / h))
            .collect();
        if n > 2 {
            solve_interior_rates(&steps, &rotvecs, &mut rates);
        }
        let cubics = (0..n - 1)
            .map(|k| {
                let (v, h) = (rotvecs[k], steps[k]);
                let (start, end) = (rates[k], rotvec_rate_of(v) * rates[k + 1]);
                [
                    start,
                    (3.0 * v - 2.0 * h * start - h * end) / (h * h),
                    (-2.0 * v + h * start + h * end) / (h * h * h),
                ]
            })
            .collect();
        Self {
            times: times.to_vec(),
            keys: keys.to_vec(),
            cubics,
        }
    }

    /// The segment of t (held to the first and last), and t's offset in it.
    fn segment(&self, t: f64) -> (usize, f64) {
        let k = super::search::interval(&self.times[..self.times.len() - 1], t);
        (k, t - self.times[k])
    }

    /// The rotation at t, with its body angular rate and acceleration.
    pub fn jet(&self, t: f64) -> (DQuat, DVec3, DVec3) {
        let (k, s) = self.segment(t);
        let [c1, c2, c3] = self.cubics[k];
        let v = ((c3 * s + c2) * s + c1) * s;
        let dv = (3.0 * c3 * s + 2.0 * c2) * s + c1;
        let ddv = 6.0 * c3 * s + 2.0 * c2;
        let q = (self.keys[k] * from_rotvec(v)).normalize();
        let rate = rate_of_rotvec(v);
        (q, rate * dv, rate * ddv + acceleration_term(v, dv))
    }
}

/// The interior keys' rates (`rates[1..n-1]`) that make the angular
/// acceleration continuous, given the end keys' `rates[0]` and `rates[n-1]`.
/// scipy's `_solve_for_angular_rates`, step for step.
fn solve_interior_rates(steps: &[f64], rotvecs: &[DVec3], rates: &mut [DVec3]) {
    let m = steps.len() - 1;
    let to_rotvec_rate: Vec<DMat3> = rotvecs.iter().map(|&v| rotvec_rate_of(v)).collect();
    let to_rate: Vec<DMat3> = rotvecs.iter().map(|&v| rate_of_rotvec(v)).collect();
    let diag: Vec<DMat3> = (0..m)
        .map(|r| DMat3::from_diagonal(DVec3::splat(4.0 * (1.0 / steps[r] + 1.0 / steps[r + 1]))))
        .collect();
    let lower: Vec<DMat3> = (0..m).map(|r| to_rate[r] * (2.0 / steps[r])).collect();
    let upper: Vec<DMat3> = (0..m)
        .map(|r| to_rotvec_rate[r + 1] * (2.0 / steps[r + 1]))
        .collect();
    let mut rhs0: Vec<DVec3> = (0..m)
        .map(|r| {
            6.0 * (rotvecs[r] / (steps[r] * steps[r])
                + rotvecs[r + 1] / (steps[r + 1] * steps[r + 1]))
        })
        .collect();
    let (first, last) = (rates[0], rates[m + 1]);
    rhs0[0] -= 2.0 / steps[0] * (to_rate[0] * first);
    rhs0[m - 1] -= 2.0 / steps[m] * (to_rotvec_rate[m] * last);
    for _ in 0..MAX_ROUNDS {
        let rhs: Vec<DVec3> = (0..m)
            .map(|r| {
                let dv = to_rotvec_rate[r] * rates[r + 1];
                rhs0[r] - acceleration_term(rotvecs[r], dv)
            })
            .collect();
        let solved = block_tridiagonal(&lower, &diag, &upper, &rhs);
        let settled = solved.iter().zip(&rates[1..=m]).all(|(new, old)| {
            let moved = (*new - *old).abs();
            (0..3).all(|i| moved[i] < TOLERANCE * (1.0 + new[i].abs()))
        });
        rates[1..=m].copy_from_slice(&solved);
        if settled {
            break;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The two rate maps are inverses (closed forms and series alike).
    #[test]
    fn rate_maps_invert() {
        for v in [
            DVec3::new(0.3, -1.2, 0.8),
            DVec3::new(2e-5, 1e-5, -3e-5),
            DVec3::new(0.0, 3.0, 0.1),
        ] {
            let product = rate_of_rotvec(v) * rotvec_rate_of(v);
            let gap = (product - DMat3::IDENTITY).to_cols_array();
            assert!(gap.iter().all(|x| x.abs() < 1e-14), "{v}: {product}");
        }
    }

    /// Two keys: the spline is the slerp between them at constant rate.
    #[test]
    fn two_keys_are_a_slerp() {
        let (a, b) = (
            DQuat::from_rotation_x(0.4),
            DQuat::from_axis_angle(DVec3::new(1.0, 2.0, 3.0).normalize(), 1.9),
        );
        let spline = RotationSpline::new(&[1.0, 3.0], &[a, b]);
        for u in [0.0, 0.3, 0.5, 1.0] {
            let (q, rate, acceleration) = spline.jet(1.0 + 2.0 * u);
            let want = a.slerp(b, u);
            assert!((q.dot(want).abs() - 1.0).abs() < 1e-15, "{u}: {q} {want}");
            let mean = rotvec(a.conjugate() * b) / 2.0;
            assert!((rate - mean).length() < 1e-15);
            assert!(acceleration.length() < 1e-15);
        }
    }
}
