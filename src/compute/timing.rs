//! Easing specs from the wire, and `/v1/easing`.

use serde_json::Value;

use crate::api::EasingRequest;
use crate::curve::easing::{Easing, Jump};
use crate::curve::sampling::count_grid;
use crate::error::Error;

use super::Limits;

/// Reads `"name"`, `{"cubic_bezier": [x1, y1, x2, y2]}` or
/// `{"steps": {"count": n, "position": "end"}}` found at `pointer`.
/// Shapes that do not fit are 400; values out of range are 422.
pub fn parse_easing(spec: &Value, pointer: &str) -> Result<Easing, Error> {
    let shape = |detail: String| Error::schema(pointer, detail);
    match spec {
        Value::String(name) => Easing::named(name).ok_or_else(|| {
            shape(format!(
                "unknown easing {name:?}; the names are linear and ease_in_/ease_out_/ease_in_out_ with quad, cubic, quart, quint, sine, expo, circ, back, elastic, bounce"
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
                    Ok(Easing::CubicBezier(p))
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
    #[derive(serde::Deserialize)]
    #[serde(deny_unknown_fields)]
    struct Steps {
        #[serde(deserialize_with = "crate::api::integer")]
        count: u32,
        #[serde(default, deserialize_with = "crate::api::present")]
        position: Option<String>,
    }
    let steps: Steps = crate::api::parse::from_value(value.clone(), at)?;
    let jump = match steps.position.as_deref().unwrap_or("end") {
        "end" => Jump::End,
        "start" => Jump::Start,
        "none" => Jump::None,
        "both" => Jump::Both,
        other => {
            return Err(Error::schema(
                format!("{at}/position"),
                format!("position is end, start, none or both, not {other:?}"),
            ));
        }
    };
    let least = if jump == Jump::None { 2 } else { 1 };
    if steps.count < least {
        return Err(Error::unprocessable(
            format!("{at}/count"),
            format!(
                "steps with position {:?} need count >= {least}",
                steps.position.as_deref().unwrap_or("end")
            ),
        ));
    }
    Ok(Easing::Steps(steps.count, jump))
}

/// The JSON Schema of what [`parse_easing`] reads: the names of
/// [`Easing::names`], `{"cubic_bezier": [x1, y1, x2, y2]}` or
/// `{"steps": {"count": n, "position": ..}}`.
pub fn easing_schema() -> schemars::Schema {
    schemars::json_schema!({
        "description": "A timing curve on [0, 1]: a Penner name (Penner: back s = 1.70158, x1.525 in-out; bounce 7.5625 / 2.75; elastic period 0.3), CSS cubic-bezier(x1, y1, x2, y2) with x1, x2 in [0, 1] (x is time, solved for y), or CSS steps() with each jump position. An unknown name or shape is a 400.",
        "oneOf": [
            {"type": "string", "enum": Easing::names()},
            {
                "type": "object",
                "additionalProperties": false,
                "required": ["cubic_bezier"],
                "properties": {
                    "cubic_bezier": {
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
                    }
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

/// The default number of points of `/v1/easing`.
pub const DEFAULT_EASING_COUNT: u64 = 100;

/// Serves `/v1/easing`: `(x, y)` with x evenly spaced on [0, 1].
pub fn easing_samples(req: &EasingRequest, limits: &Limits) -> Result<(Vec<f64>, Vec<f64>), Error> {
    let easing = parse_easing(&req.easing.0, "/easing")?;
    let count = req.count.unwrap_or(DEFAULT_EASING_COUNT);
    if count < 2 {
        return Err(Error::unprocessable("/count", "count must be at least 2"));
    }
    if count > limits.max_samples as u64 {
        return Err(Error::too_large(
            "/count",
            format!("{count} samples exceed the limit of {}", limits.max_samples),
        ));
    }
    let x = count_grid(0.0, 1.0, count as usize);
    let y = x.iter().map(|&x| easing.apply(x)).collect();
    Ok((x, y))
}
