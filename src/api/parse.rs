//! JSON parsing that reports where it failed, as a JSON Pointer.

use serde::de::DeserializeOwned;
use serde_json::Value;

use crate::error::{Error, push_token};

/// Parses a request body; failures are 400 with the pointer of the field.
pub fn from_slice<T: DeserializeOwned>(body: &[u8]) -> Result<T, Error> {
    let mut de = serde_json::Deserializer::from_slice(body);
    let parsed: T = serde_path_to_error::deserialize(&mut de).map_err(|e| to_error(e, ""))?;
    de.end().map_err(|e| Error::InvalidJson {
        detail: e.to_string(),
        pointer: None,
    })?;
    Ok(parsed)
}

/// [`from_slice`] refusing (413) keyframe lists longer than `max_keyframes`
/// while they are read.
pub fn from_slice_limited<T: DeserializeOwned>(
    body: &[u8],
    max_keyframes: usize,
) -> Result<T, Error> {
    super::request::with_keyframe_limit(max_keyframes, || from_slice(body))
}

/// Parses a JSON text found at `prefix` of the body (e.g. `/params`).
pub fn from_raw<T: DeserializeOwned>(text: &str, prefix: &str) -> Result<T, Error> {
    let mut de = serde_json::Deserializer::from_str(text);
    serde_path_to_error::deserialize(&mut de).map_err(|e| to_error(e, prefix))
}

/// Parses an already-parsed JSON value found at `prefix` (e.g. `/params`).
pub fn from_value<T: DeserializeOwned>(value: Value, prefix: &str) -> Result<T, Error> {
    serde_path_to_error::deserialize(value).map_err(|e| to_error(e, prefix))
}

fn to_error(e: serde_path_to_error::Error<serde_json::Error>, prefix: &str) -> Error {
    let mut pointer = prefix.to_string();
    for segment in e.path().iter() {
        use serde_path_to_error::Segment;
        match segment {
            Segment::Seq { index } => push_token(&mut pointer, &index.to_string()),
            Segment::Map { key } | Segment::Enum { variant: key } => push_token(&mut pointer, key),
            Segment::Unknown => {}
        }
    }
    let inner = e.into_inner();
    let message = inner.to_string();
    // serde names the field itself in these two messages: point at it
    // (the tracked path already ends with an unknown field's name).
    for lead in ["unknown field `", "missing field `"] {
        let name = message
            .strip_prefix(lead)
            .and_then(|rest| rest.split('`').next());
        if let Some(name) = name {
            let mut leaf = String::new();
            push_token(&mut leaf, name);
            if !pointer.ends_with(&leaf) {
                pointer.push_str(&leaf);
            }
        }
    }
    if message.starts_with(super::request::KEYFRAME_LIMIT_MARKER) {
        return Error::TooLarge {
            detail: message,
            pointer: Some("/keyframes".into()),
        };
    }
    let pointer = Some(pointer).filter(|p| !p.is_empty());
    let detail = message;
    match inner.classify() {
        serde_json::error::Category::Data => Error::Schema { detail, pointer },
        _ => Error::InvalidJson { detail, pointer },
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::api::SampleRequest;

    fn err(body: &str) -> Error {
        from_slice::<SampleRequest>(body.as_bytes()).unwrap_err()
    }

    #[test]
    fn pointers_name_the_field() {
        let e = err(r#"{"method":"linear","keyframes":[{"t":0,"value":1},{"t":"x","value":2}]}"#);
        assert_eq!((e.status(), e.pointer()), (400, Some("/keyframes/1/t")));
        let e = err(r#"{"method":"linear","keyframes":[],"colour":1}"#);
        assert_eq!(e.pointer(), Some("/colour"));
        let e = err(r#"{"method":"linear"}"#);
        assert_eq!(e.pointer(), Some("/keyframes"));
        let e = err(r#"{"method":"linear","keyframes":[{"t":1e400,"value":1}]}"#);
        assert_eq!((e.status(), e.pointer()), (400, Some("/keyframes/0/t")));
        let e = err(r#"{"method":"linear","#);
        assert!(matches!(e, Error::InvalidJson { .. }));
        let e = err(r#"{"method":"linear","keyframes":[]} x"#);
        assert!(matches!(e, Error::InvalidJson { .. }));
    }
}
