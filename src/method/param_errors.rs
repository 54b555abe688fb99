//! A params error in the words of the params' own schema. serde knows the
//! Rust types, not what the JSON should have been: a boolean where a name
//! goes comes out of serde_json as a syntax error ("expected value") though
//! the body is valid JSON, and a choice that takes values written alone
//! (`"bc": "clamped"`) as "invalid type: unit variant". The schema (the
//! one `GET /v1/methods` lists) names the choices and describes each.

use serde_json::Value;

use crate::api::parse::kind_of;
use crate::error::Error;

/// `error`, from parsing the params text `text`, said with `schema` where
/// it names the field's choices; any other error as it is.
pub fn explained(error: Error, text: &str, schema: &Value) -> Error {
    let (Error::Schema { detail, pointer } | Error::InvalidJson { detail, pointer }) = &error
    else {
        return error;
    };
    let Some(path) = pointer.as_deref().and_then(|p| p.strip_prefix("/params/")) else {
        return error;
    };
    let tokens: Vec<&str> = path.split('/').collect();
    let Some(field) = schema["properties"].get(tokens[0]) else {
        return error;
    };
    let (better, at) = match tokens.as_slice() {
        // The pointer names the variant; the string given is at the field.
        [name, choice] if detail.contains("unit variant") => {
            (valued_alone(name, choice, field), format!("/params/{name}"))
        }
        [name] if matches!(error, Error::InvalidJson { .. }) || detail.contains("invalid type") => {
            let given = serde_json::from_str::<Value>(text)
                .ok()
                .and_then(|v| v.get(*name).map(|v| kind_of(&v.to_string())));
            (not_a_choice(name, field, given), format!("/params/{name}"))
        }
        _ => (None, String::new()),
    };
    match better {
        Some(detail) => Error::Schema {
            detail,
            pointer: Some(at),
        },
        None => error,
    }
}

/// A choice written as an object of one key with its values: the key, how
/// many values (when the schema fixes it), its description.
type Valued<'a> = (&'a str, Option<u64>, &'a str);

/// The choices of a field: its names (a `const` or `enum` string), and
/// those written with values.
fn choices(field: &Value) -> (Vec<&str>, Vec<Valued<'_>>) {
    let mut names: Vec<&str> = field["enum"]
        .as_array()
        .map(|e| e.iter().filter_map(Value::as_str).collect())
        .unwrap_or_default();
    let mut valued = Vec::new();
    for option in field["oneOf"].as_array().into_iter().flatten() {
        if let Some(name) = option["const"].as_str() {
            names.push(name);
        } else if let Some(names) = option["enum"].as_array() {
            valued.extend(
                names
                    .iter()
                    .filter_map(Value::as_str)
                    .map(|n| (n, None, "")),
            );
        } else if let Some((key, values)) = option["properties"]
            .as_object()
            .filter(|p| p.len() == 1)
            .and_then(|p| p.iter().next())
        {
            let count = values["minItems"]
                .as_u64()
                .filter(|n| values["maxItems"].as_u64() == Some(*n));
            let about = option["description"].as_str().unwrap_or("");
            valued.push((key.as_str(), count, about));
        }
    }
    // Names found among `enum`s of oneOf entries are plain names too.
    names.extend(
        valued
            .iter()
            .filter(|(_, c, a)| c.is_none() && a.is_empty())
            .map(|v| v.0),
    );
    valued.retain(|(_, c, a)| c.is_some() || !a.is_empty());
    (names, valued)
}

/// `"clamped"` written alone where it takes values.
fn valued_alone(field: &str, choice: &str, schema: &Value) -> Option<String> {
    let (_, valued) = choices(schema);
    let (name, count, about) = valued.into_iter().find(|(n, _, _)| *n == choice)?;
    let values = match count {
        Some(n) => format!(
            "{n} values, written {{\"{name}\": [{}]}}",
            vec![".."; n as usize].join(", ")
        ),
        None => format!("values, written {{\"{name}\": ..}}"),
    };
    let about = about.trim_end_matches('.');
    Some(format!(
        "\"{name}\" is not a choice of `{field}` on its own: it takes {values}{}",
        if about.is_empty() {
            String::new()
        } else {
            format!(" ({about})")
        }
    ))
}

/// A field given a value of the wrong kind: what it takes.
fn not_a_choice(field: &str, schema: &Value, given: Option<&str>) -> Option<String> {
    let (names, valued) = choices(schema);
    if names.is_empty() && valued.is_empty() {
        return None;
    }
    let mut options: Vec<String> = names.iter().map(|n| format!("\"{n}\"")).collect();
    options.extend(valued.iter().map(|(n, _, _)| format!("{{\"{n}\": ..}}")));
    let given = given.map_or(String::new(), |g| format!("; it is {g}"));
    Some(format!("`{field}` is one of {}{given}", options.join(", ")))
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    fn bc_schema() -> Value {
        json!({"properties": {"bc": {"oneOf": [
            {"const": "natural", "type": "string"},
            {"properties": {"clamped": {"minItems": 2, "maxItems": 2}}, "description": "Given slopes at both ends."}
        ]}, "auto": {"oneOf": [{"const": "smooth"}, {"const": "clamped"}]}}})
    }

    #[test]
    fn a_choice_with_values_written_alone() {
        let e = Error::Schema {
            detail: "invalid type: unit variant, expected an array".into(),
            pointer: Some("/params/bc/clamped".into()),
        };
        let e = explained(e, r#"{"bc":"clamped"}"#, &bc_schema());
        assert_eq!(
            e.detail(),
            "\"clamped\" is not a choice of `bc` on its own: it takes 2 values, written {\"clamped\": [.., ..]} (Given slopes at both ends)"
        );
        assert_eq!(e.status(), 400);
    }

    #[test]
    fn a_boolean_where_a_name_goes_is_no_syntax_error() {
        let e = Error::InvalidJson {
            detail: "expected value at line 1 column 9".into(),
            pointer: Some("/params/auto".into()),
        };
        let e = explained(e, r#"{"auto":true}"#, &bc_schema());
        assert!(matches!(e, Error::Schema { .. }));
        assert_eq!(
            e.detail(),
            "`auto` is one of \"smooth\", \"clamped\"; it is a boolean"
        );
        assert_eq!(e.pointer(), Some("/params/auto"));
    }
}
