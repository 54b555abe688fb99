//! An easing as it arrives, read into a [`Easing`] with precise errors, and
//! the JSON Schema of what it accepts.

use schemars::JsonSchema;
use serde::Deserialize;
use serde_json::Value;

use crate::curve::easing::{Easing, Jump};
use crate::error::Error;

/// An easing as it arrives: a name, `{"cubic_bezier": [..]}` or
/// `{"steps": {..}}`; [`EasingSpec::easing`] reads it.
#[derive(Debug, Clone, Deserialize)]
pub struct EasingSpec(pub Value);

impl EasingSpec {
    /// The easing, or an error pointing into the spec found at `pointer`.
    pub fn easing(&self, pointer: &str) -> Result<Easing, Error> {
        parse_easing(&self.0, pointer)
    }
}

impl JsonSchema for EasingSpec {
    fn schema_name() -> std::borrow::Cow<'static, str> {
        "Easing".into()
    }

    fn json_schema(_: &mut schemars::SchemaGenerator) -> schemars::Schema {
        easing_schema()
    }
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
    pub position: Jump,
}

/// Reads `"name"`, `{"cubic_bezier": [x1, y1, x2, y2]}` or
/// `{"steps": {"count": n, "position": "end"}}` found at `pointer`.
/// Shapes that do not fit are 400; values out of range are 422.
fn parse_easing(spec: &Value, pointer: &str) -> Result<Easing, Error> {
    let shape = |detail: String| Error::schema(pointer, detail);
    match spec {
        Value::String(name) => Easing::named(name).ok_or_else(|| {
            shape(format!(
                "unknown easing {name:?}; the names are linear, ease_in_/ease_out_/ease_in_out_ with quad, cubic, quart, quint, sine, expo, circ, back, elastic, bounce, and CSS's ease, ease-in, ease-out, ease-in-out, step-start and step-end"
            ))
        }),
        Value::Object(map) if map.len() == 1 => {
            let (key, value) = map.iter().next().ok_or_else(|| shape("empty easing".into()))?;
            let at = format!("{pointer}/{key}");
            match key.as_str() {
                "cubic_bezier" => {
                    let p: [f64; 4] = serde_json::from_value(value.clone()).map_err(|_| {
                        Error::schema(at.as_str(), "cubic_bezier is [x1, y1, x2, y2], four numbers")
                    })?;
                    Ok(Easing::CubicBezier(cubic_bezier(p, &at)?))
                }
                "steps" => parse_steps(value, &at),
                other => Err(shape(format!(
                    "unknown easing {other:?}; use a name, cubic_bezier or steps"
                ))),
            }
        }
        _ => Err(shape(
            "easing is a name, {\"cubic_bezier\": [x1, y1, x2, y2]} or {\"steps\": {\"count\": n, \"position\": \"end\"}}".into(),
        )),
    }
}

fn parse_steps(value: &Value, at: &str) -> Result<Easing, Error> {
    let given: KeySteps = super::parse::from_value(value.clone(), at)?;
    let (count, jump) = steps(given, at)?;
    Ok(Easing::Steps(count, jump))
}

/// CSS `cubic-bezier(x1, y1, x2, y2)` found at `at`, checked (422): x1 and
/// x2 in [0, 1], y1 and y2 small enough that the easing stays finite. The
/// one check of a request's `easing` and of `animation_curve` keys.
pub fn cubic_bezier(p: [f64; 4], at: &str) -> Result<[f64; 4], Error> {
    for i in [0, 2] {
        if !(0.0..=1.0).contains(&p[i]) {
            return Err(Error::unprocessable(
                format!("{at}/{i}"),
                "x1 and x2 of a CSS cubic-bezier must be in [0, 1]",
            ));
        }
    }
    // |y(s)| <= 3 (|y1| + |y2|) + 1 on [0, 1]: finite when that is.
    if !(3.0 * (p[1].abs() + p[3].abs()) + 1.0).is_finite() {
        return Err(Error::unprocessable(
            format!("{at}/1"),
            "y1 and y2 are so large that the easing overflows f64",
        ));
    }
    Ok(p)
}

/// CSS `steps(count, position)` found at `at`, checked (422): at least one
/// step, two with position none (which has count - 1 jumps). The one check
/// of a request's `easing` and of `animation_curve` keys.
pub fn steps(given: KeySteps, at: &str) -> Result<(u32, Jump), Error> {
    let KeySteps { count, position } = given;
    let least = if position == Jump::None { 2 } else { 1 };
    if count < least {
        let which = if position == Jump::None {
            " with position \"none\""
        } else {
            ""
        };
        return Err(Error::unprocessable(
            format!("{at}/count"),
            format!("steps{which} need count >= {least}, got {count}"),
        ));
    }
    Ok((count, position))
}

/// `[x1, y1, x2, y2]`, x1 and x2 in [0, 1]: the schema of a CSS
/// cubic-bezier's numbers, in a request's easing and in an
/// `animation_curve` key's interpolation.
pub fn cubic_bezier_schema(_: &mut schemars::SchemaGenerator) -> schemars::Schema {
    cubic_bezier_numbers()
}

/// [`cubic_bezier_schema`], which needs no generator.
fn cubic_bezier_numbers() -> schemars::Schema {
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

/// The JSON Schema of what [`parse_easing`] reads: the names of
/// [`Easing::names`], `{"cubic_bezier": [x1, y1, x2, y2]}` or
/// `{"steps": {"count": n, "position": ..}}`.
fn easing_schema() -> schemars::Schema {
    schemars::json_schema!({
        "description": "A timing curve on [0, 1]: a Penner name (Penner: back s = 1.70158, x1.525 in-out; bounce 7.5625 / 2.75; elastic period 0.3), CSS cubic-bezier(x1, y1, x2, y2) with x1, x2 in [0, 1] (x is time, solved for y), or CSS steps() with each jump position. An unknown name or shape is a 400.",
        "oneOf": [
            {"type": "string", "enum": Easing::names()},
            {
                "type": "object",
                "additionalProperties": false,
                "required": ["cubic_bezier"],
                "properties": {
                    "cubic_bezier": cubic_bezier_numbers()
                }
            },
            {
                "type": "object",
                "additionalProperties": false,
                "required": ["steps"],
                "properties": {
                    "steps": {
                        "type": "object",
                        "additionalProperties": false,
                        "required": ["count"],
                        "properties": {
                            "count": {"type": "integer", "minimum": 1, "maximum": u32::MAX, "description": "At least 2 with position none."},
                            "position": {"type": "string", "enum": ["end", "start", "none", "both"], "default": "end"}
                        }
                    }
                }
            }
        ]
    })
}
