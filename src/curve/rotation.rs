//! Interpolation of orientations (unit quaternions `[x, y, z, w]`, glam and
//! three.js order) over key times: slerp, and squad (Shoemake 1987) with
//! per-key tangents chosen for uneven key spacing.
//!
//! Keys are first made hemisphere-consistent (`q_{i+1} -> -q_{i+1}` when
//! `q_i . q_{i+1} < 0`), so every segment takes the shorter arc.
//! Squad on segment i: `slerp(slerp(q_i, q_{i+1}, u), slerp(a_i, b_{i+1}, u), 2u(1-u))`.
//! With `L+ = log(q_i^-1 q_{i+1})`, `L- = log(q_i^-1 q_{i-1})` and the
//! Catmull-Rom-like angular velocity (per unit t, as a log)
//! `w_i = -L-/h_{i-1} - (L+ - L-)/(h_{i-1} + h_i) + L+/h_i`, the controls are
//! `a_i = q_i exp((h_i w_i - L+)/2)` and `b_i = q_i exp((-L- - h_{i-1} w_i)/2)`:
//! the derivative in t is then `q_i w_i` from both sides (C1). On even
//! spacing `a_i = b_i = q_i exp(-(L+ + L-)/4)`, Shoemake's squad. The end
//! keys use `a_0 = q_0`, `b_n = q_n`.

use glam::{DQuat, DVec3};

use super::dual::{Dual2, Real};
use super::rotation_spline::RotationSpline;
use super::sampling::snap_to_ends;
use super::search::interval;

/// How orientations are interpolated.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[derive(serde::Deserialize, serde::Serialize, schemars::JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum RotationMethod {
    /// Spherical linear interpolation between consecutive keys (C0).
    Slerp,
    /// Shoemake's squad with tangents for uneven key spacing (C1 in t).
    #[default]
    Squad,
    /// A C2 cubic in the rotation vector, as scipy's `RotationSpline`.
    Spline,
}

/// The unit quaternion in the direction of `[x, y, z, w]`, whatever its
/// scale (tiny or near overflow: it is divided by its largest component
/// first); `None` for zero or a non-finite component.
pub fn unit_quaternion(xyzw: [f64; 4]) -> Option<DQuat> {
    let largest = super::largest_magnitude(&xyzw);
    if !(largest > 0.0 && largest.is_finite()) {
        return None;
    }
    let [x, y, z, w] = xyzw.map(|c| c / largest);
    let q = DQuat::from_xyzw(x, y, z, w);
    Some(q / q.length())
}

/// `log q` of a unit quaternion: the vector part `theta * axis`, theta the half angle.
pub fn log(q: DQuat) -> DVec3 {
    let v = DVec3::new(q.x, q.y, q.z);
    let s = v.length();
    if s < 1e-300 {
        return DVec3::ZERO;
    }
    v * (s.atan2(q.w) / s)
}

/// `exp v` of a pure quaternion: a unit quaternion.
fn exp(v: DVec3) -> DQuat {
    let theta = v.length();
    if theta < 1e-300 {
        return DQuat::IDENTITY;
    }
    let k = theta.sin() / theta;
    DQuat::from_xyzw(v.x * k, v.y * k, v.z * k, theta.cos())
}

/// Slerp from p to q without choosing the shorter arc (squad's inner blends
/// must not flip): `p (p^-1 q)^u`.
pub fn slerp(p: DQuat, q: DQuat, u: f64) -> DQuat {
    let d = p.dot(q).clamp(-1.0, 1.0);
    if d > 1.0 - 1e-12 {
        // Nearly equal: the chord is the arc to rounding.
        return (p * (1.0 - u) + q * u).normalize();
    }
    let theta = d.acos();
    let s = theta.sin();
    p * (((1.0 - u) * theta).sin() / s) + q * ((u * theta).sin() / s)
}

/// Orientation keys over strictly increasing times.
#[derive(Debug, Clone)]
pub struct OrientationTrack {
    times: Vec<f64>,
    keys: Vec<DQuat>,
    /// Squad controls leaving (a) and arriving at (b) each key.
    out_controls: Vec<DQuat>,
    in_controls: Vec<DQuat>,
    /// The C2 spline, for [`RotationMethod::Spline`] on two keys or more.
    spline: Option<RotationSpline>,
    method: RotationMethod,
}

/// An orientation with its world-frame angular velocity and acceleration
/// (radians per unit t, and per unit t squared).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RotationJet {
    pub rotation: DQuat,
    pub velocity: DVec3,
    pub acceleration: DVec3,
}

impl OrientationTrack {
    /// `keys` must be unit quaternions, one per time (at least one).
    pub fn new(times: &[f64], keys: &[DQuat], method: RotationMethod) -> Self {
        let mut aligned = Vec::with_capacity(keys.len());
        for &q in keys {
            let q = match aligned.last() {
                Some(prev) if DQuat::dot(*prev, q) < 0.0 => -q,
                _ => q,
            };
            aligned.push(q);
        }
        let n = aligned.len();
        let mut out_controls = aligned.clone();
        let mut in_controls = aligned.clone();
        for i in 1..n.saturating_sub(1) {
            let q = aligned[i];
            let inv = q.conjugate();
            let plus = log(inv * aligned[i + 1]);
            let minus = log(inv * aligned[i - 1]);
            let (h0, h1) = (times[i] - times[i - 1], times[i + 1] - times[i]);
            let w = -minus / h0 - (plus - minus) / (h0 + h1) + plus / h1;
            out_controls[i] = (q * exp((h1 * w - plus) * 0.5)).normalize();
            in_controls[i] = (q * exp((-minus - h0 * w) * 0.5)).normalize();
        }
        let spline = (method == RotationMethod::Spline && n >= 2)
            .then(|| RotationSpline::new(times, &aligned));
        Self {
            times: times.to_vec(),
            keys: aligned,
            out_controls,
            in_controls,
            spline,
            method,
        }
    }

    /// The key times and the keys, made hemisphere-consistent.
    pub fn keys(&self) -> (&[f64], &[DQuat]) {
        (&self.times, &self.keys)
    }

    /// How the keys are blended.
    pub fn method(&self) -> RotationMethod {
        self.method
    }

    /// The orientation at time t (held at the ends outside the keys), unit
    /// length. A t within 4 ulp of the first or last key counts as it, as
    /// it does for curves ([`super::sampling::snap_to_ends`]).
    pub fn at(&self, t: f64) -> DQuat {
        let n = self.keys.len();
        let t = snap_to_ends(t, self.times[0], self.times[n - 1]);
        if n == 1 || t <= self.times[0] {
            return self.keys[0];
        }
        if t >= self.times[n - 1] {
            return self.keys[n - 1];
        }
        if let Some(spline) = &self.spline {
            return spline.jet(t).0;
        }
        let i = interval(&self.times[..n - 1], t);
        let u = (t - self.times[i]) / (self.times[i + 1] - self.times[i]);
        let (p, q) = (self.keys[i], self.keys[i + 1]);
        let r = match self.method {
            RotationMethod::Slerp => slerp(p, q, u),
            RotationMethod::Squad | RotationMethod::Spline => slerp(
                slerp(p, q, u),
                slerp(self.out_controls[i], self.in_controls[i + 1], u),
                2.0 * u * (1.0 - u),
            ),
        };
        r.normalize()
    }

    /// The orientation at t ([`OrientationTrack::at`]) with its world-frame
    /// angular velocity `w = 2 q' q*` and acceleration `w' = 2 q'' q*` (the
    /// vector parts; `q' q'*` is real), exact by the chain rule
    /// ([`super::dual`]) or, for the spline, by scipy's closed forms turned
    /// into the world frame. Outside the keys the orientation is held: both
    /// are 0. At a key the segment that leaves it gives them.
    pub fn jet(&self, t: f64) -> RotationJet {
        let rotation = self.at(t);
        let n = self.keys.len();
        let t = snap_to_ends(t, self.times[0], self.times[n - 1]);
        let held = RotationJet {
            rotation,
            velocity: DVec3::ZERO,
            acceleration: DVec3::ZERO,
        };
        if n == 1 || !(self.times[0]..=self.times[n - 1]).contains(&t) {
            return held;
        }
        if let Some(spline) = &self.spline {
            let (q, rate, acceleration) = spline.jet(t);
            return RotationJet {
                rotation,
                velocity: q * rate,
                acceleration: q * acceleration,
            };
        }
        let i = interval(&self.times[..n - 1], t);
        let h = self.times[i + 1] - self.times[i];
        let u = (Dual2::variable(t) - Dual2::of(self.times[i])) / Dual2::of(h);
        let (p, q) = (Jq::of(self.keys[i]), Jq::of(self.keys[i + 1]));
        let r = match self.method {
            RotationMethod::Slerp => jet_slerp(p, q, u),
            RotationMethod::Squad | RotationMethod::Spline => {
                let (a, b) = (
                    Jq::of(self.out_controls[i]),
                    Jq::of(self.in_controls[i + 1]),
                );
                let s = Dual2::of(2.0) * u * (Dual2::of(1.0) - u);
                jet_slerp(jet_slerp(p, q, u), jet_slerp(a, b, u), s)
            }
        };
        let (value, d1, d2) = r.parts();
        let conjugate = value.conjugate();
        let vector = |q: DQuat| 2.0 * DVec3::new(q.x, q.y, q.z);
        RotationJet {
            rotation,
            velocity: vector(d1 * conjugate),
            acceleration: vector(d2 * conjugate),
        }
    }
}

/// A quaternion whose components carry their first and second derivatives.
#[derive(Debug, Clone, Copy)]
struct Jq([Dual2; 4]);

impl Jq {
    fn of(q: DQuat) -> Self {
        Self(q.to_array().map(Dual2::of))
    }

    fn dot(self, o: Self) -> Dual2 {
        (0..4).fold(Dual2::of(0.0), |acc, k| acc + self.0[k] * o.0[k])
    }

    fn scaled(self, s: Dual2) -> Self {
        Self(self.0.map(|c| c * s))
    }

    fn plus(self, o: Self) -> Self {
        Self(std::array::from_fn(|k| self.0[k] + o.0[k]))
    }

    /// The value, the first and the second derivative, as quaternions.
    fn parts(self) -> (DQuat, DQuat, DQuat) {
        let part = |f: fn(&Dual2) -> f64| DQuat::from_array(self.0.each_ref().map(f));
        (part(|c| c.v), part(|c| c.d), part(|c| c.dd))
    }
}

/// [`slerp`] on quaternions with derivatives, the same branches: the chord
/// (normalised) where the arc is below rounding, else the sines of the arc.
fn jet_slerp(p: Jq, q: Jq, u: Dual2) -> Jq {
    let d = p.dot(q);
    let one = Dual2::of(1.0);
    if d.v > 1.0 - 1e-12 {
        let chord = p.scaled(one - u).plus(q.scaled(u));
        return chord.scaled(one / chord.dot(chord).sqrt());
    }
    let c = d.v.clamp(-1.0, 1.0);
    let root = (1.0 - c * c).sqrt();
    // acos, with acos' = -1/sqrt(1 - c^2) and acos'' = -c/(1 - c^2)^(3/2).
    let theta = d.map(c.acos(), -1.0 / root, -c / (root * root * root));
    let s = theta.sin();
    p.scaled(((one - u) * theta).sin() / s)
        .plus(q.scaled((u * theta).sin() / s))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// scipy's `RotationSpline` and `Slerp` on the fixture's key sets
    /// (`tests/fixtures/animation/make_rotation_fixture.py`): rotations
    /// (up to sign), world-frame angular velocities and accelerations to
    /// 1e-9 (scipy stops iterating its rates at 1e-9 of them, as the
    /// spline does here); slerp to 1e-12.
    #[test]
    fn spline_and_slerp_agree_with_scipy() {
        let fixture: serde_json::Value = serde_json::from_str(include_str!(
            "../../tests/fixtures/animation/rotations.json"
        ))
        .expect("fixture");
        let floats = |v: &serde_json::Value| -> Vec<f64> {
            v.as_array()
                .expect("array")
                .iter()
                .map(|x| x.as_f64().expect("number"))
                .collect()
        };
        let rows = |v: &serde_json::Value| -> Vec<Vec<f64>> {
            v.as_array().expect("rows").iter().map(floats).collect()
        };
        for case in fixture["cases"].as_array().expect("cases") {
            let name = case["name"].as_str().expect("name");
            let times = floats(&case["times"]);
            let keys: Vec<DQuat> = rows(&case["keys"])
                .iter()
                .map(|q| unit_quaternion([q[0], q[1], q[2], q[3]]).expect("unit"))
                .collect();
            let spline = OrientationTrack::new(&times, &keys, RotationMethod::Spline);
            let slerp = OrientationTrack::new(&times, &keys, RotationMethod::Slerp);
            let want = &case["spline"];
            let (rotations, rates, accelerations) = (
                rows(&want["rotations"]),
                rows(&want["world_rate"]),
                rows(&want["world_acceleration"]),
            );
            let slerps = rows(&case["slerp"]);
            for (i, &t) in floats(&case["at"]).iter().enumerate() {
                let jet = spline.jet(t);
                let q = DQuat::from_slice(&rotations[i]);
                assert!(
                    (jet.rotation.dot(q).abs() - 1.0).abs() < 1e-12
                        && (jet.rotation - q * jet.rotation.dot(q).signum()).length() < 1e-9,
                    "{name} t = {t}: {} != {q}",
                    jet.rotation
                );
                let near = |got: DVec3, want: &[f64], what: &str| {
                    let want = DVec3::from_slice(want);
                    assert!(
                        (got - want).length() <= 1e-9 * want.length().max(1.0),
                        "{name} t = {t}: {what} {got} != {want}"
                    );
                };
                near(jet.velocity, &rates[i], "velocity");
                near(jet.acceleration, &accelerations[i], "acceleration");
                let s = slerp.at(t);
                let q = DQuat::from_slice(&slerps[i]);
                let q = q * s.dot(q).signum();
                assert!((s - q).length() < 1e-12, "{name} slerp t = {t}: {s} != {q}");
            }
        }
    }

    /// Each method's angular velocity is the rate of its rotations, and its
    /// acceleration the rate of its velocity, inside the segments: central
    /// differences at h = 1e-4 (error h^2 times the third derivative, about
    /// 1e-8 here) to 1e-6.
    #[test]
    fn jets_are_the_rates_of_the_rotations() {
        let times = [0.0, 0.4, 1.5, 1.9, 3.0];
        let keys: Vec<DQuat> = [
            ([0.0, 1.0, 0.0], 0.2),
            ([1.0, 0.5, 0.0], 1.9),
            ([0.3, -1.0, 0.4], -1.4),
            ([0.0, 0.2, 1.0], 2.6),
            ([1.0, 1.0, 1.0], -0.7),
        ]
        .iter()
        .map(|&([x, y, z], a)| DQuat::from_axis_angle(DVec3::new(x, y, z).normalize(), a))
        .collect();
        let h = 1e-4;
        for method in [
            RotationMethod::Slerp,
            RotationMethod::Squad,
            RotationMethod::Spline,
        ] {
            let track = OrientationTrack::new(&times, &keys, method);
            for t in [0.1, 0.7, 1.2, 1.7, 2.2, 2.9] {
                let jet = track.jet(t);
                let (before, after) = (track.at(t - h), track.at(t + h));
                let dq = (after - before * before.dot(after).signum()) / (2.0 * h);
                let rate = dq * jet.rotation.conjugate();
                let rate = 2.0 * DVec3::new(rate.x, rate.y, rate.z);
                assert!(
                    (rate - jet.velocity).length() < 1e-6 * jet.velocity.length().max(1.0),
                    "{method:?} t = {t}: {} != {rate}",
                    jet.velocity
                );
                let dw = (track.jet(t + h).velocity - track.jet(t - h).velocity) / (2.0 * h);
                assert!(
                    (dw - jet.acceleration).length() < 1e-6 * jet.acceleration.length().max(1.0),
                    "{method:?} t = {t}: {} != {dw}",
                    jet.acceleration
                );
            }
        }
    }

    #[test]
    fn log_and_exp_invert() {
        let q = DQuat::from_axis_angle(DVec3::new(1.0, 2.0, -0.5).normalize(), 1.3);
        let back = exp(log(q));
        assert!((back.dot(q) - 1.0).abs() < 1e-15);
        assert!((log(q).length() - 0.65).abs() < 1e-15);
    }

    #[test]
    fn passes_through_keys_and_takes_the_short_way() {
        let a = DQuat::IDENTITY;
        let b = -DQuat::from_rotation_y(0.5);
        let track = OrientationTrack::new(&[0.0, 1.0], &[a, b], RotationMethod::Slerp);
        let mid = track.at(0.5);
        // Halfway along the short arc: a quarter radian about y.
        assert!((mid.dot(DQuat::from_rotation_y(0.25)).abs() - 1.0).abs() < 1e-15);
        assert_eq!(track.at(0.0), a);
    }

    /// Quaternions `[x, y, z, w]` as plain arrays, for a squad written
    /// from Shoemake (1987) alone, without this module's helpers.
    type Q = [f64; 4];

    fn mul([ax, ay, az, aw]: Q, [bx, by, bz, bw]: Q) -> Q {
        [
            aw * bx + ax * bw + ay * bz - az * by,
            aw * by - ax * bz + ay * bw + az * bx,
            aw * bz + ax * by - ay * bx + az * bw,
            aw * bw - ax * bx - ay * by - az * bz,
        ]
    }

    fn conj([x, y, z, w]: Q) -> Q {
        [-x, -y, -z, w]
    }

    /// `log q = theta * axis` for `q = (axis sin theta, cos theta)`.
    fn ln([x, y, z, w]: Q) -> [f64; 3] {
        let s = (x * x + y * y + z * z).sqrt();
        let k = s.atan2(w) / s;
        [x * k, y * k, z * k]
    }

    fn ex([x, y, z]: [f64; 3]) -> Q {
        let theta = (x * x + y * y + z * z).sqrt();
        let k = theta.sin() / theta;
        [x * k, y * k, z * k, theta.cos()]
    }

    fn sl(p: Q, q: Q, u: f64) -> Q {
        let theta = (p[0] * q[0] + p[1] * q[1] + p[2] * q[2] + p[3] * q[3]).acos();
        let (a, b) = (
            ((1.0 - u) * theta).sin() / theta.sin(),
            (u * theta).sin() / theta.sin(),
        );
        [0, 1, 2, 3].map(|k| a * p[k] + b * q[k])
    }

    /// Shoemake's inner control `s_i = q_i exp(-(log(q_i^-1 q_{i+1}) +
    /// log(q_i^-1 q_{i-1})) / 4)`.
    fn control(prev: Q, q: Q, next: Q) -> Q {
        let (plus, minus) = (ln(mul(conj(q), next)), ln(mul(conj(q), prev)));
        mul(q, ex([0, 1, 2].map(|k| -(plus[k] + minus[k]) / 4.0)))
    }

    /// On uneven keys squad is C1 in t: the body angular velocity
    /// `2 d/dt log(q_i^-1 q(t))` arriving at each interior key equals the
    /// one leaving it, to 1e-9 of its size. Each side by one-sided
    /// differences at 4e-4, 2e-4 and 1e-4, Richardson-extrapolated twice
    /// (error of the third order, about 1e-11 here; rounding 1e-12).
    #[test]
    fn squad_on_uneven_keys_is_c1_in_t() {
        let axis_angle = |[x, y, z]: [f64; 3], angle: f64| -> DQuat {
            DQuat::from_axis_angle(DVec3::new(x, y, z).normalize(), angle)
        };
        let keys = [
            axis_angle([0.0, 1.0, 0.0], 0.2),
            axis_angle([1.0, 0.5, 0.0], 0.9),
            axis_angle([0.3, -1.0, 0.4], 1.4),
            axis_angle([0.0, 0.2, 1.0], 2.0),
            axis_angle([1.0, 1.0, 1.0], -0.7),
        ];
        let times = [0.0, 0.3, 1.7, 2.1, 4.0];
        let track = OrientationTrack::new(&times, &keys, RotationMethod::Squad);
        let as_q = |q: DQuat| -> Q { q.to_array() };
        for &t in &times[1..4] {
            let key = as_q(track.at(t));
            // The difference quotient of the log on one side (`side` = ±1).
            let quotient = |side: f64, h: f64| -> [f64; 3] {
                let l = ln(mul(conj(key), as_q(track.at(t + side * h))));
                l.map(|x| 2.0 * x / (side * h))
            };
            let richardson = |side: f64| -> [f64; 3] {
                let h = 4e-4;
                let [d1, d2, d4] = [1.0, 2.0, 4.0].map(|k| quotient(side, h / k));
                [0, 1, 2].map(|k| {
                    let (r1, r2) = (2.0 * d2[k] - d1[k], 2.0 * d4[k] - d2[k]);
                    (4.0 * r2 - r1) / 3.0
                })
            };
            let (arriving, leaving) = (richardson(-1.0), richardson(1.0));
            let size = leaving.iter().map(|x| x * x).sum::<f64>().sqrt();
            let gap = [0, 1, 2].map(|k| leaving[k] - arriving[k]);
            let gap = gap.iter().map(|x| x * x).sum::<f64>().sqrt();
            assert!(size > 0.1, "a key at rest: {leaving:?}");
            assert!(
                gap <= 1e-9 * size,
                "t = {t}: arriving {arriving:?}, leaving {leaving:?}"
            );
        }
    }

    /// On evenly spaced keys the track's squad is Shoemake's:
    /// `slerp(slerp(q_i, q_{i+1}, u), slerp(s_i, s_{i+1}, u), 2u(1-u))`,
    /// to 1e-12 on the middle segment of four keys (each control from its
    /// two neighbours).
    #[test]
    fn squad_on_even_keys_is_shoemakes() {
        let axis_angle = |[x, y, z]: [f64; 3], angle: f64| -> Q {
            let n = (x * x + y * y + z * z).sqrt();
            let s = (angle / 2.0).sin() / n;
            [x * s, y * s, z * s, (angle / 2.0).cos()]
        };
        let keys: [Q; 4] = [
            axis_angle([0.0, 1.0, 0.0], 0.2),
            axis_angle([1.0, 0.5, 0.0], 0.9),
            axis_angle([0.3, -1.0, 0.4], 1.4),
            axis_angle([0.0, 0.2, 1.0], 2.0),
        ];
        let times = [0.0, 0.5, 1.0, 1.5];
        let glam_keys: Vec<DQuat> = keys.iter().map(|&k| DQuat::from_array(k)).collect();
        let track = OrientationTrack::new(&times, &glam_keys, RotationMethod::Squad);
        let (s1, s2) = (
            control(keys[0], keys[1], keys[2]),
            control(keys[1], keys[2], keys[3]),
        );
        for u in [0.0, 0.1, 0.25, 0.5, 0.8, 0.95] {
            let want = sl(sl(keys[1], keys[2], u), sl(s1, s2, u), 2.0 * u * (1.0 - u));
            let got = track.at(0.5 + 0.5 * u).to_array();
            for k in 0..4 {
                assert!(
                    (got[k] - want[k]).abs() <= 1e-12,
                    "u = {u}: {got:?} != {want:?}"
                );
            }
        }
    }
}
