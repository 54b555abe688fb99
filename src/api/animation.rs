//! The key fields of `animation_curve` as they arrive: how the segment that
//! leaves a key moves, and the key's handles (Blender's names).

use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

use super::easing::KeySteps;
use super::vector::Vector;

/// How the segment that leaves the key moves (after the last key: how the
/// curve extends under `extrapolate: "extend"`). Default `bezier`.
#[derive(Debug, Clone, Copy, PartialEq, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case", expecting = "an interpolation")]
pub enum KeyInterpolation {
    /// Hold the key's value until the next key.
    Constant,
    /// Straight to the next key.
    Linear,
    /// A cubic Bezier in (time, value) through the key's right handle and
    /// the next key's left handle.
    Bezier,
    Sine,
    Quad,
    Cubic,
    Quart,
    Quint,
    Expo,
    Circ,
    Back,
    Bounce,
    Elastic,
    /// CSS `cubic-bezier(x1, y1, x2, y2)` on the segment's progress; x1 and
    /// x2 in [0, 1].
    CubicBezier(#[schemars(schema_with = "super::easing::cubic_bezier_schema")] [f64; 4]),
    /// CSS `steps(count, position)` on the segment's progress.
    Steps(KeySteps),
}

/// A handle in (time, value) space: absolute time, one value per dimension.
#[derive(Debug, Clone, Copy, PartialEq, Deserialize, Serialize, JsonSchema)]
#[serde(deny_unknown_fields, expecting = "a handle object {t, value}")]
pub struct KeyHandle {
    pub t: f64,
    pub value: Vector,
}
