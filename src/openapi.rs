//! The part of `openapi.yaml` that is derived from the types: every request
//! schema, and for every method of the registry its params, its keyframes
//! and its request variants (sample, coefficients, query), selected by
//! `method` (a discriminated `oneOf`).
//!
//! The committed document is what the server serves (byte for byte); its
//! tail after [`MARKER`] is written by `cargo run --example openapi`, and a
//! test fails when it differs from what the types give.

use schemars::SchemaGenerator;
use serde_json::{Map, Value, json};

use crate::api::clip::{AnimationRequest, AnimationResponse};
use crate::api::{
    CameraKeyframe, CameraRequest, CoefficientsRequest, EasingRequest, FitRequest, Keyframe,
    QueryRequest, SampleRequest,
};
use crate::method::{Entry, Fitting, KeyRule, METHODS};
use crate::schema;

/// The line after which the document is generated (inside `components.schemas`).
pub const MARKER: &str =
    "    # Generated from the types by `cargo run --example openapi`; do not edit below.\n";

/// `catmull_rom` -> `CatmullRom`.
fn pascal(name: &str) -> String {
    name.split('_')
        .map(|w| {
            let mut c = w.chars();
            c.next()
                .map(|f| f.to_ascii_uppercase().to_string() + c.as_str())
                .unwrap_or_default()
        })
        .collect()
}

/// A `$ref` to a component.
fn reference(name: &str) -> Value {
    json!({"$ref": format!("#{}/{name}", schema::COMPONENTS)})
}

/// The keyframe schema of one method: the shared keyframe type's properties,
/// only those its rule reads, `t` required or absent.
fn method_keyframe(base: &Value, rule: &KeyRule, timed_field: Option<&str>) -> Value {
    let mut out = base.clone();
    let Some(obj) = out.as_object_mut() else {
        return out;
    };
    if let Some(Value::Object(props)) = obj.get_mut("properties") {
        let keep = |k: &str| {
            Keyframe::default()
                .optional_fields()
                .iter()
                .all(|(name, _)| *name != k)
                || rule.reads.contains(&k)
        };
        props.retain(|k, _| keep(k) && (rule.timed || Some(k.as_str()) != timed_field));
    }
    let mut required: Vec<Value> = obj
        .get("required")
        .and_then(Value::as_array)
        .cloned()
        .unwrap_or_default();
    if let Some(t) = timed_field.filter(|t| rule.timed && !required.iter().any(|r| r == t)) {
        required.insert(0, json!(t));
    }
    obj.insert("required".into(), Value::Array(required));
    if let Some(forms) = tangent_forms(obj.get("properties")).filter(|_| rule.needs_tangents) {
        obj.insert("oneOf".into(), forms);
    }
    out
}

/// A hermite key's tangent, in exactly one of its forms: `tangent`, or
/// `out_tangent` (with or without `in_tangent`), or `in_tangent` alone (the
/// last key); each form's property restated where it is required, so that a
/// typed client requires it too.
fn tangent_forms(properties: Option<&Value>) -> Option<Value> {
    let properties = properties?;
    properties.get("tangent")?;
    let form = |required: &str, refused: &[&str]| {
        let mut props = Map::new();
        props.insert(
            required.into(),
            properties
                .get(required)
                .cloned()
                .unwrap_or(Value::Bool(true)),
        );
        for r in refused {
            props.insert((*r).into(), Value::Bool(false));
        }
        json!({"type": "object", "required": [required], "properties": props})
    };
    Some(json!([
        form("tangent", &["in_tangent", "out_tangent"]),
        form("out_tangent", &["tangent"]),
        form("in_tangent", &["tangent", "out_tangent"]),
    ]))
}

/// A request schema specialised to one method; `keyframe` names the schema
/// of its keyframes (a fit request has none).
fn method_request(
    base: &Value,
    title: &str,
    method: &dyn Entry,
    method_field: &str,
    required_method: bool,
    params: &Value,
    keyframe: Option<&str>,
) -> Value {
    let rule = method.default_rule();
    let mut out = base.clone();
    let Some(obj) = out.as_object_mut() else {
        return out;
    };
    obj.remove("description");
    obj.insert(
        "title".into(),
        json!(format!("{title} with {method_field} {}", method.name())),
    );
    if let Some(Value::Object(props)) = obj.get_mut("properties") {
        props.insert(method_field.into(), json!({"const": method.name()}));
        props.insert("params".into(), params.clone());
        if let (Some(keyframe), Some(Value::Object(keys))) = (keyframe, props.get_mut("keyframes"))
        {
            keys.insert("items".into(), reference(keyframe));
            keys.insert("minItems".into(), json!(rule.min));
            if let Some(max) = rule.max {
                keys.insert("maxItems".into(), json!(max));
            }
        }
    }
    let required = obj
        .entry("required")
        .or_insert_with(|| Value::Array(Vec::new()));
    if let Value::Array(r) = required {
        r.retain(|x| x != method_field);
        if required_method {
            r.insert(0, json!(method_field));
        }
    }
    out
}

/// Takes the schema of `T` out of `definitions` (where the generator put it).
fn take(definitions: &mut Map<String, Value>, name: &str) -> Value {
    definitions.remove(name).unwrap_or(Value::Null)
}

/// Every generated component schema, by name (sorted).
pub fn components() -> Map<String, Value> {
    let mut generator: SchemaGenerator = schema::generator(false);
    generator.subschema_for::<SampleRequest>();
    generator.subschema_for::<CoefficientsRequest>();
    generator.subschema_for::<QueryRequest>();
    generator.subschema_for::<EasingRequest>();
    generator.subschema_for::<CameraRequest>();
    generator.subschema_for::<FitRequest>();
    generator.subschema_for::<AnimationRequest>();
    generator.subschema_for::<AnimationResponse>();
    generator.subschema_for::<Keyframe>();
    generator.subschema_for::<CameraKeyframe>();
    let params: Vec<Value> = METHODS
        .iter()
        .map(|m| m.params_schema_ref(&mut generator).to_value())
        .collect();
    let mut defs = generator.take_definitions(true);
    let sample = take(&mut defs, "SampleRequest");
    let coefficients = take(&mut defs, "CoefficientsRequest");
    let query = take(&mut defs, "QueryRequest");
    let mut camera = take(&mut defs, "CameraRequest");
    // The look-at method is a method's name (the wire type holds a string,
    // which the registry checks).
    if let Some(Value::Object(target)) = camera.pointer_mut("/properties/target_method") {
        target.remove("type");
        target.extend(reference("Method").as_object().cloned().unwrap_or_default());
    }
    // A fit's request, as /v1/sample's, is one request per method that
    // fits, each with that method's params.
    let fit = take(&mut defs, "FitRequest");
    let fit_union = fit_request_union(&fit, &params, &mut defs);
    defs.insert("FitRequest".into(), fit_union);
    defs.insert(
        "FitMethod".into(),
        json!({
            "type": "string",
            "description": "A method whose keys /v1/fit fits (GET /v1/methods marks them `fits`).",
            "enum": METHODS.iter().filter(|m| m.fitting().is_some()).map(|m| m.name()).collect::<Vec<_>>(),
        }),
    );
    let keyframe = take(&mut defs, "Keyframe");
    let camera_keyframe = take(&mut defs, "CameraKeyframe");
    defs.remove("Params");

    defs.insert(
        "Method".into(),
        json!({
            "type": "string",
            "description": "An interpolation method; GET /v1/methods describes each.",
            "enum": METHODS.iter().map(|m| m.name()).collect::<Vec<_>>(),
        }),
    );
    let mut alternatives: Map<String, Value> = Map::new();
    let curve_track = take(&mut defs, "CurveTrack");
    for (kind, base) in [
        ("SampleRequest", &sample),
        ("CoefficientsRequest", &coefficients),
        ("QueryRequest", &query),
        ("CurveTrack", &curve_track),
    ] {
        let union = curve_request_union(kind, base, &params, &mut alternatives);
        defs.insert(kind.into(), union);
    }
    let camera_one_of = camera_request_union(
        &camera,
        &keyframe,
        &camera_keyframe,
        &params,
        &mut defs,
        &mut alternatives,
    );
    defs.insert(
        "CameraRequest".into(),
        json!({
            "description": camera.get("description").cloned().unwrap_or(Value::Null),
            "oneOf": camera_one_of,
        }),
    );
    defs.extend(alternatives);
    defs.sort_keys();
    defs
}

/// A curve request (`kind`) as a `oneOf` of one request per method,
/// discriminated by `method`; each method's request goes in `alternatives`.
fn curve_request_union(
    kind: &str,
    base: &Value,
    params: &[Value],
    alternatives: &mut Map<String, Value>,
) -> Value {
    let requests = METHODS.iter().zip(params).map(|(m, params)| {
        let keyframe = format!("{}Keyframe", pascal(m.name()));
        let schema = method_request(base, kind, *m, "method", true, params, Some(&keyframe));
        (*m, schema)
    });
    request_union(kind, base, requests, alternatives)
}

/// The fit request as a `oneOf` of one request per method that fits: its
/// params those the fit takes (a B-spline's degree only: the fit chooses
/// its knots), `corners` only where a fit breaks tangents at keys. Each
/// method's request goes in `alternatives`, where its params' schemas are.
fn fit_request_union(
    base: &Value,
    params: &[Value],
    alternatives: &mut Map<String, Value>,
) -> Value {
    let mut requests = Vec::new();
    for (m, params) in METHODS.iter().zip(params) {
        let Some(fitting) = m.fitting() else { continue };
        let params = match fitting {
            Fitting::ControlPoints => degree_only(*m, params, alternatives),
            _ => params.clone(),
        };
        let mut schema = method_request(base, "FitRequest", *m, "method", true, &params, None);
        let per_key = fitting.has_key_tangents();
        if let (false, Some(Value::Object(props))) = (per_key, schema.get_mut("properties")) {
            props.remove("corners");
        }
        requests.push((*m, schema));
    }
    request_union("FitRequest", base, requests.into_iter(), alternatives)
}

/// `method`'s params schema (a reference into `definitions`) kept to its
/// `degree`, as a definition of its own; the reference to it.
fn degree_only(method: &dyn Entry, params: &Value, definitions: &mut Map<String, Value>) -> Value {
    let name = format!("{}FitParams", pascal(method.name()));
    let target = params
        .get("$ref")
        .and_then(Value::as_str)
        .and_then(|r| r.rsplit('/').next())
        .and_then(|n| definitions.get(n))
        .cloned();
    let mut schema = target.unwrap_or_else(|| json!({"type": "object"}));
    if let Some(Value::Object(props)) = schema.get_mut("properties") {
        props.retain(|k, _| k == "degree");
    }
    if let Some(obj) = schema.as_object_mut() {
        obj.insert(
            "description".into(),
            json!(format!(
                "Params of a `{}` fit: the degree only (the fit chooses clamped knots at the points' times, unweighted and open).",
                method.name()
            )),
        );
        obj.insert("additionalProperties".into(), json!(false));
    }
    definitions.insert(name.clone(), schema);
    reference(&name)
}

/// `requests` (each method's schema) as `kind`'s `oneOf`, discriminated by
/// `method`, each under `{Method}{kind}` in `alternatives`.
fn request_union(
    kind: &str,
    base: &Value,
    requests: impl Iterator<Item = (&'static dyn Entry, Value)>,
    alternatives: &mut Map<String, Value>,
) -> Value {
    let mut one_of = Vec::new();
    let mut mapping = Map::new();
    for (m, schema) in requests {
        let name = format!("{}{kind}", pascal(m.name()));
        alternatives.insert(name.clone(), schema);
        one_of.push(reference(&name));
        mapping.insert(
            m.name().into(),
            json!(format!("#{}/{name}", schema::COMPONENTS)),
        );
    }
    json!({
        "description": base.get("description").cloned().unwrap_or(Value::Null),
        "oneOf": one_of,
        "discriminator": {"propertyName": "method", "mapping": mapping},
    })
}

/// Each method's keyframe and camera keyframe (into `defs`) and camera
/// request (into `alternatives`); the references to the camera requests.
fn camera_request_union(
    camera: &Value,
    keyframe: &Value,
    camera_keyframe: &Value,
    params: &[Value],
    defs: &mut Map<String, Value>,
    alternatives: &mut Map<String, Value>,
) -> Vec<Value> {
    let mut camera_one_of = Vec::new();
    for (m, params) in METHODS.iter().zip(params) {
        let p = pascal(m.name());
        let rule = m.default_rule();
        defs.insert(
            format!("{p}Keyframe"),
            method_keyframe(keyframe, &rule, Some("t")),
        );
        defs.insert(
            format!("{p}CameraKeyframe"),
            method_keyframe(
                camera_keyframe,
                &KeyRule {
                    timed: true,
                    ..rule
                },
                Some("t"),
            ),
        );
        let name = format!("{p}CameraRequest");
        // A request without position_method takes the default method.
        let default = m.name() == crate::compute::camera::DEFAULT_POSITION_METHOD;
        let mut schema = method_request(
            camera,
            "CameraRequest",
            *m,
            "position_method",
            !default,
            params,
            Some(&format!("{p}CameraKeyframe")),
        );
        if let Some(Value::Object(keys)) = schema.pointer_mut("/properties/keyframes") {
            // Camera keys are timed whatever the method: the at-least-one rule stands.
            keys.insert("minItems".into(), json!(1));
            keys.remove("maxItems");
        }
        alternatives.insert(name.clone(), schema);
        camera_one_of.push(reference(&name));
    }
    camera_one_of
}

/// The generated tail of the document: [`MARKER`], then every component
/// schema as YAML under `components.schemas`.
pub fn generated() -> String {
    let mut out = String::from(MARKER);
    for (name, schema) in components() {
        out.push_str("    ");
        out.push_str(&yaml_key(&name));
        out.push(':');
        yaml_value(&schema, 6, &mut out);
    }
    out
}

/// `document` with everything after [`MARKER`] generated anew; `None` when
/// the document has no marker.
pub fn regenerate(document: &str) -> Option<String> {
    let at = document.find(MARKER)?;
    Some(format!("{}{}", &document[..at], generated()))
}

/// The order in which a schema's keywords are written (others follow, sorted).
const KEY_ORDER: &[&str] = &[
    "$ref",
    "title",
    "type",
    "const",
    "enum",
    "description",
    "default",
    "required",
    "properties",
    "additionalProperties",
];

fn ordered(map: &Map<String, Value>) -> Vec<(&String, &Value)> {
    let mut entries: Vec<_> = map.iter().collect();
    entries.sort_by_key(|(k, _)| {
        (
            KEY_ORDER
                .iter()
                .position(|o| o == k)
                .unwrap_or(KEY_ORDER.len()),
            k.to_string(),
        )
    });
    entries
}

fn yaml_key(key: &str) -> String {
    let plain = key
        .chars()
        .next()
        .is_some_and(|c| c.is_ascii_alphabetic() || c == '_' || c == '$')
        && key
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '$' || c == '-');
    if plain {
        key.to_string()
    } else {
        json!(key).to_string()
    }
}

/// A scalar as YAML: JSON's own text (a JSON string is a valid YAML
/// double-quoted scalar), strings plain where YAML reads them back unchanged.
fn yaml_scalar(value: &Value) -> String {
    if let Value::String(s) = value {
        let reserved = ["true", "false", "null", "yes", "no", "on", "off", "~", ""];
        let plain = s
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || " _-./()+,".contains(c))
            && s.chars().next().is_some_and(|c| c.is_ascii_alphabetic())
            && !s.ends_with(' ')
            && !reserved.contains(&s.to_ascii_lowercase().as_str());
        if plain {
            return s.clone();
        }
    }
    value.to_string()
}

fn is_scalar(v: &Value) -> bool {
    !matches!(v, Value::Array(_) | Value::Object(_))
}

/// Writes `value` after a `key:` (or `-`) at `indent` columns of nesting.
fn yaml_value(value: &Value, indent: usize, out: &mut String) {
    let pad = " ".repeat(indent);
    match value {
        Value::Object(map) if map.is_empty() => out.push_str(" {}\n"),
        Value::Object(map) => {
            out.push('\n');
            for (k, v) in ordered(map) {
                out.push_str(&pad);
                out.push_str(&yaml_key(k));
                out.push(':');
                yaml_value(v, indent + 2, out);
            }
        }
        Value::Array(items) if items.iter().all(is_scalar) => {
            let inner: Vec<String> = items.iter().map(yaml_scalar).collect();
            out.push_str(&format!(" [{}]\n", inner.join(", ")));
        }
        Value::Array(items) => {
            out.push('\n');
            for item in items {
                out.push_str(&pad);
                out.push('-');
                match item {
                    Value::Object(map) if !map.is_empty() => {
                        // The first entry shares the dash's line.
                        let mut first = true;
                        for (k, v) in ordered(map) {
                            if first {
                                out.push(' ');
                                first = false;
                            } else {
                                out.push_str(&pad);
                                out.push_str("  ");
                            }
                            out.push_str(&yaml_key(k));
                            out.push(':');
                            yaml_value(v, indent + 4, out);
                        }
                    }
                    other => yaml_value(other, indent + 2, out),
                }
            }
        }
        scalar => {
            out.push(' ');
            out.push_str(&yaml_scalar(scalar));
            out.push('\n');
        }
    }
}
