//! The key fields of `animation_curve` as they arrive: how the segment that
//! leaves a key moves, and the key's handles (Blender's names).

use schemars::JsonSchema;
use serde::Deserialize;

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
    CubicBezier(#[schemars(schema_with = "cubic_bezier_schema")] [f64; 4]),
    /// CSS `steps(count, position)` on the segment's progress.
    Steps(KeySteps),
}

/// CSS `steps()`: `count` levels, jumping at `position`.
#[derive(Debug, Clone, Copy, PartialEq, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields, expecting = "a steps object")]
pub struct KeySteps {
    /// At least 1 (2 with position none).
    #[serde(deserialize_with = "super::integer")]
    #[schemars(range(min = 1, max = 4294967295u32))]
    pub count: u32,
    #[serde(default)]
    pub position: StepPosition,
}

/// CSS `steps()` jump positions (`jump-end` is `end`, ...).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum StepPosition {
    #[default]
    End,
    Start,
    None,
    Both,
}

/// Which end a Penner easing eases: `auto` is Blender's choice (out for
/// back, bounce and elastic, in for the others).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum KeyEasing {
    #[default]
    Auto,
    In,
    Out,
    InOut,
}

/// How a handle is made (Blender's handle types).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum KeyHandleType {
    /// As given.
    Free,
    /// As given in length, turned opposite the other handle.
    Aligned,
    /// A third of the way to the neighbouring key.
    Vector,
    /// Blender's automatic handle.
    Auto,
    /// Automatic, flat at extremes, never past a neighbouring key's value.
    #[default]
    AutoClamped,
}

/// A handle in (time, value) space: absolute time, one value per dimension.
#[derive(Debug, Clone, Copy, PartialEq, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields, expecting = "a handle object {t, value}")]
pub struct KeyHandle {
    pub t: f64,
    pub value: Vector,
}

/// `[x1, y1, x2, y2]`, x1 and x2 in [0, 1].
fn cubic_bezier_schema(_: &mut schemars::SchemaGenerator) -> schemars::Schema {
    schemars::json_schema!({
        "type": "array",
        "prefixItems": [
            {"type": "number", "minimum": 0, "maximum": 1},
            {"type": "number"},
            {"type": "number", "minimum": 0, "maximum": 1},
            {"type": "number"}
        ],
        "items": false,
        "minItems": 4,
        "maxItems": 4
    })
}
