//! JSON Schemas derived from the wire types (`schemars`), laid out for the
//! `/v1/methods` catalogue (inline) or for the OpenAPI document (named
//! components under `#/components/schemas`).
//!
//! No field of the API takes `null` (absent means the default; see
//! [`crate::api::present`]), so the `null` that schemars adds to every
//! `Option` is removed here, and the schemas say what the parser does.

use schemars::generate::SchemaSettings;
use schemars::transform::transform_subschemas;
use schemars::{Schema, SchemaGenerator};
use serde_json::Value;

/// Where the OpenAPI document keeps named schemas.
pub const COMPONENTS: &str = "/components/schemas";

/// A generator of JSON Schema 2020-12 (OpenAPI 3.1's dialect): `inline`
/// writes every subschema in place, otherwise named types become
/// components referenced by `$ref`.
pub fn generator(inline: bool) -> SchemaGenerator {
    SchemaSettings::draft2020_12()
        .with(|s| {
            s.inline_subschemas = inline;
            s.definitions_path = COMPONENTS.into();
            s.meta_schema = None;
        })
        .with_transform(no_null)
        .with_transform(fixed_arrays)
        .into_generator()
}

/// An array of exactly n items of one schema (`[f64; 3]`: minItems =
/// maxItems = n) also as `prefixItems` with `items: false`, the form from
/// which typed clients (openapi-typescript) make a tuple, so that a
/// 2-number position or a 3-number quaternion does not type-check.
fn fixed_arrays(schema: &mut Schema) {
    if let Some(obj) = schema.as_object_mut() {
        let exact = match (obj.get("minItems"), obj.get("maxItems")) {
            (Some(min), Some(max)) if min == max => min.as_u64().filter(|&n| (1..=16).contains(&n)),
            _ => None,
        };
        if let (Some(n), Some(Value::Object(item))) = (exact, obj.get("items")) {
            let item = Value::Object(item.clone());
            obj.insert("prefixItems".into(), Value::Array(vec![item; n as usize]));
            obj.insert("items".into(), Value::Bool(false));
        }
    }
    transform_subschemas(&mut fixed_arrays, schema);
}

/// Removes `null` from a schema and its subschemas (from `type` lists,
/// `anyOf` alternatives, `enum`s, and `"default": null`), and the `format`
/// of Rust number types.
fn no_null(schema: &mut Schema) {
    if let Some(obj) = schema.as_object_mut() {
        if let Some(Value::Array(types)) = obj.get_mut("type") {
            types.retain(|t| t != "null");
            if types.len() == 1 {
                let only = types.remove(0);
                obj.insert("type".into(), only);
            }
        }
        if let Some(Value::Array(alternatives)) = obj.get("anyOf") {
            let rest: Vec<Value> = alternatives
                .iter()
                .filter(|a| a.get("type").and_then(Value::as_str) != Some("null"))
                .cloned()
                .collect();
            if rest.len() < alternatives.len() {
                obj.remove("anyOf");
                match <[Value; 1]>::try_from(rest) {
                    Ok([Value::Object(only)]) => {
                        for (k, v) in only {
                            obj.entry(k).or_insert(v);
                        }
                    }
                    Ok([other]) => {
                        obj.insert("anyOf".into(), Value::Array(vec![other]));
                    }
                    Err(rest) => {
                        obj.insert("anyOf".into(), Value::Array(rest));
                    }
                }
            }
        }
        if let Some(Value::Array(values)) = obj.get_mut("enum") {
            values.retain(|v| !v.is_null());
        }
        if obj.get("default") == Some(&Value::Null) {
            obj.remove("default");
        }
        // Rust's number formats (double, uint64) say nothing JSON does not.
        obj.remove("format");
    }
    transform_subschemas(&mut no_null, schema);
}

/// The schema of `T`, every subschema inline.
pub fn inline<T: schemars::JsonSchema + ?Sized>() -> Value {
    let mut schema = generator(true).into_root_schema_for::<T>();
    strip_root(&mut schema);
    schema.to_value()
}

/// Drops the root-only keywords (`$schema`, `title` of the type) so a schema
/// can be embedded.
fn strip_root(schema: &mut Schema) {
    if let Some(obj) = schema.as_object_mut() {
        obj.remove("$schema");
        obj.remove("title");
    }
}
