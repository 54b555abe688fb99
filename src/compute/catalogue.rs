//! What `GET /v1/methods` says: every method of the registry with its params
//! as JSON Schema (derived from the params type), its key rule, and the
//! request-level options of `/v1/sample` and `/v1/camera-path`.

use serde_json::{Value, json};

use super::camera::{DEFAULT_POSITION_METHOD, DEFAULT_POSITION_PARAMS};
use crate::api::{Parameterization, Samples};
use crate::curve::easing::Easing;
use crate::curve::sampling::Extrapolate;
use crate::method::{Entry, Kind, METHODS};
use crate::schema;

/// The catalogue entry of one method.
pub fn describe(method: &dyn Entry) -> Value {
    let about = method.about();
    let rule = method.default_rule();
    let mut fields = Vec::with_capacity(2 + rule.reads.len());
    if rule.timed {
        fields.push("t");
    }
    fields.push("value");
    fields.extend(rule.reads);
    let mut entry = json!({
        "name": method.name(),
        "kind": about.kind,
        "continuity": about.continuity,
        "degree": about.degree,
        "description": about.description,
        "min_keys": rule.min,
        "min_keys_rule": about.min_keys_rule,
        "needs_t": rule.timed,
        "keyframe_fields": fields,
        "fits": method.fitting().is_some(),
        "params": method.params_schema(),
    });
    if let Some(max) = rule.max {
        entry["max_keys"] = json!(max);
    }
    entry
}

/// The whole catalogue.
pub fn catalogue() -> Value {
    let methods: Vec<Value> = METHODS.iter().map(|&m| describe(m)).collect();
    json!({
        "methods": methods,
        "sample_options": {
            "samples": schema::inline::<Samples>(),
            "default_samples": {"count": super::DEFAULT_COUNT},
            "max_derivatives": 2,
            "extrapolate": schema::inline::<Extrapolate>(),
            "parameterization": schema::inline::<Parameterization>(),
            "easing_names": Easing::names(),
        },
        "camera_path_options": {
            "position_methods": METHODS.iter().map(|m| m.name()).collect::<Vec<_>>(),
            "default_position_method": DEFAULT_POSITION_METHOD,
            "default_position_params": serde_json::from_str::<Value>(DEFAULT_POSITION_PARAMS).unwrap_or(Value::Null),
            "approximating_methods_span_the_key_times": METHODS.iter().filter(|m| m.about().kind == Kind::Approximating).map(|m| m.name()).collect::<Vec<_>>(),
            "orientation": schema::inline::<crate::api::CameraOrientation>(),
            "fov_interpolation": schema::inline::<crate::api::FovInterpolation>(),
            "default_fps": super::camera::DEFAULT_FPS,
            "default_fov": super::camera::DEFAULT_FOV,
        },
        "animation_options": {
            "track_kinds": ["curve", "rotation", "camera"],
            "rotation_interpolations": schema::inline::<crate::curve::rotation::RotationMethod>(),
            "euler_orders": crate::curve::euler::EulerOrder::ALL.iter().map(|(name, _)| *name).collect::<Vec<_>>(),
            "default_fps": super::clip::DEFAULT_FPS,
        },
    })
}
