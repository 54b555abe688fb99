//! Euler angles to quaternions, as three.js's `Quaternion.setFromEuler`
//! computes them (`src/math/Quaternion.js`): angles in radians about the
//! intrinsic axes in `order`, half-angle sines `s1 s2 s3` and cosines
//! `c1 c2 c3` of x, y and z, the same products term for term.

use glam::DQuat;

/// The order of an Euler rotation's axes (three.js's `Euler.order`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum EulerOrder {
    Xyz,
    Yxz,
    Zxy,
    Zyx,
    Yzx,
    Xzy,
}

impl EulerOrder {
    /// Every order, by its three.js name.
    pub const ALL: [(&'static str, EulerOrder); 6] = [
        ("XYZ", EulerOrder::Xyz),
        ("YXZ", EulerOrder::Yxz),
        ("ZXY", EulerOrder::Zxy),
        ("ZYX", EulerOrder::Zyx),
        ("YZX", EulerOrder::Yzx),
        ("XZY", EulerOrder::Xzy),
    ];

    /// The order three.js names `name`.
    pub fn named(name: &str) -> Option<Self> {
        Self::ALL.iter().find(|(n, _)| *n == name).map(|&(_, o)| o)
    }
}

/// The quaternion `[x, y, z, w]` of Euler angles `[x, y, z]` in `order`.
pub fn quaternion_of_euler([x, y, z]: [f64; 3], order: EulerOrder) -> DQuat {
    let (s1, c1) = (x / 2.0).sin_cos();
    let (s2, c2) = (y / 2.0).sin_cos();
    let (s3, c3) = (z / 2.0).sin_cos();
    // Each order's signs of the second products, in x, y, z, w.
    let signs: [f64; 4] = match order {
        EulerOrder::Xyz => [1.0, -1.0, 1.0, -1.0],
        EulerOrder::Yxz => [1.0, -1.0, -1.0, 1.0],
        EulerOrder::Zxy => [-1.0, 1.0, 1.0, -1.0],
        EulerOrder::Zyx => [-1.0, 1.0, -1.0, 1.0],
        EulerOrder::Yzx => [1.0, 1.0, -1.0, -1.0],
        EulerOrder::Xzy => [-1.0, -1.0, 1.0, 1.0],
    };
    DQuat::from_xyzw(
        s1 * c2 * c3 + signs[0] * (c1 * s2 * s3),
        c1 * s2 * c3 + signs[1] * (s1 * c2 * s3),
        c1 * c2 * s3 + signs[2] * (s1 * s2 * c3),
        c1 * c2 * c3 + signs[3] * (s1 * s2 * s3),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A rotation about one axis alone is that axis's half-angle quaternion
    /// in every order.
    #[test]
    fn one_axis_in_every_order() {
        for (_, order) in EulerOrder::ALL {
            let q = quaternion_of_euler([0.0, 0.7, 0.0], order);
            assert_eq!(q, DQuat::from_xyzw(0.0, 0.35f64.sin(), 0.0, 0.35f64.cos()));
        }
    }

    /// XYZ is x, then y, then z about the body's axes: `qx qy qz`.
    #[test]
    fn xyz_composes_intrinsically() {
        let [x, y, z] = [0.3, -1.1, 2.0];
        let want =
            DQuat::from_rotation_x(x) * DQuat::from_rotation_y(y) * DQuat::from_rotation_z(z);
        let got = quaternion_of_euler([x, y, z], EulerOrder::Xyz);
        assert!((got - want).length() < 1e-15, "{got} != {want}");
        let want =
            DQuat::from_rotation_z(z) * DQuat::from_rotation_y(y) * DQuat::from_rotation_x(x);
        let got = quaternion_of_euler([x, y, z], EulerOrder::Zyx);
        assert!((got - want).length() < 1e-15, "{got} != {want}");
    }
}
