//! Positions in the body. A method's `params` are read after the request
//! (by the method, once it is known), from their own JSON text, so serde's
//! "at line L column C" in such an error counts inside that object; here it
//! becomes the position in the body the client sent.

use crate::error::Error;

/// `error` with serde's position, when it was counted inside a `params`
/// object (the last `…params` token of its pointer) or an animation's
/// track, counted in `body`.
pub fn in_body(error: Error, body: &[u8]) -> Error {
    match error {
        Error::Schema { detail, pointer } => {
            let detail = rebased(detail, pointer.as_deref(), body);
            Error::Schema { detail, pointer }
        }
        Error::InvalidJson { detail, pointer } => {
            let detail = rebased(detail, pointer.as_deref(), body);
            Error::InvalidJson { detail, pointer }
        }
        other => other,
    }
}

/// The byte of `text` that serde's trailing " at line L column C" in
/// `detail` names (its column counts the byte itself).
pub fn named_byte(detail: &str, text: &[u8]) -> Option<usize> {
    let (line, column) = line_and_column(detail)?;
    offset_of(text, line, column)?.checked_sub(1)
}

/// serde's trailing " at line L column C".
fn line_and_column(detail: &str) -> Option<(usize, usize)> {
    let (_, at) = detail.rsplit_once(" at line ")?;
    let (line, column) = at.split_once(" column ")?;
    Some((line.parse().ok()?, column.parse().ok()?))
}

/// The detail with its trailing " at line L column C" (serde_json's form)
/// moved from the `params` object's text to the body's.
fn rebased(detail: String, pointer: Option<&str>, body: &[u8]) -> String {
    let moved = || {
        let tokens = tokens(pointer?);
        let root = tokens
            .iter()
            .rposition(|t| t.ends_with("params"))
            .or_else(|| track_root(&tokens))?;
        let (line, column) = line_and_column(&detail)?;
        let (message, _) = detail.rsplit_once(" at line ")?;
        let start = value_at(body, &tokens[..=root])?;
        let offset = start + offset_of(body.get(start..)?, line, column)?;
        let (line, column) = line_column(body, offset);
        Some(format!("{message} at line {line} column {column}"))
    };
    moved().unwrap_or(detail)
}

/// The token that an animation track's text starts at (each track, and a
/// camera track's camera, is read from its own text): `camera` in
/// `/tracks/N/camera/...`, else `N` in `/tracks/N/...`.
fn track_root(tokens: &[String]) -> Option<usize> {
    match tokens {
        [first, _, camera, _, ..] if first == "tracks" && camera == "camera" => Some(2),
        [first, _, ..] if first == "tracks" => Some(1),
        _ => None,
    }
}

/// A JSON Pointer's tokens, unescaped (RFC 6901).
fn tokens(pointer: &str) -> Vec<String> {
    pointer
        .split('/')
        .skip(1)
        .map(|t| t.replace("~1", "/").replace("~0", "~"))
        .collect()
}

/// The byte offset of serde's (line, column) in `text`: the column counts
/// bytes after the line's start.
fn offset_of(text: &[u8], line: usize, column: usize) -> Option<usize> {
    let line_start = match line {
        0 => return None,
        1 => 0,
        _ => {
            text.iter()
                .enumerate()
                .filter(|&(_, &b)| b == b'\n')
                .nth(line - 2)?
                .0
                + 1
        }
    };
    Some(line_start + column)
}

/// serde's (line, column) of byte `offset` of `text`.
fn line_column(text: &[u8], offset: usize) -> (usize, usize) {
    let before = &text[..offset.min(text.len())];
    let line = 1 + before.iter().filter(|&&b| b == b'\n').count();
    let line_start = before
        .iter()
        .rposition(|&b| b == b'\n')
        .map_or(0, |i| i + 1);
    (line, before.len() - line_start)
}

/// The JSON text of the value at `tokens` in `body`, if it holds one.
pub fn value_text<'a>(body: &'a [u8], tokens: &[&str]) -> Option<&'a [u8]> {
    let tokens: Vec<String> = tokens.iter().map(|t| t.to_string()).collect();
    let start = value_at(body, &tokens)?;
    Some(&body[start..skip_value(body, start)?])
}

/// Where the value at `tokens` starts in the JSON text `body`, walking its
/// objects and arrays without building them.
fn value_at(body: &[u8], tokens: &[String]) -> Option<usize> {
    let mut at = skip_space(body, 0);
    for token in tokens {
        at = match body.get(at)? {
            b'{' => member(body, at, token)?,
            b'[' => element(body, at, token.parse().ok()?)?,
            _ => return None,
        };
    }
    Some(at)
}

/// The start of member `key`'s value in the object at `at`.
fn member(body: &[u8], at: usize, key: &str) -> Option<usize> {
    let mut at = skip_space(body, at + 1);
    loop {
        let end = skip_string(body, at)?;
        let name: String = serde_json::from_slice(&body[at..end]).ok()?;
        at = skip_space(body, end);
        (body.get(at) == Some(&b':')).then_some(())?;
        at = skip_space(body, at + 1);
        if name == key {
            return Some(at);
        }
        at = skip_space(body, skip_value(body, at)?);
        (body.get(at) == Some(&b',')).then_some(())?;
        at = skip_space(body, at + 1);
    }
}

/// The start of element `index` of the array at `at`.
fn element(body: &[u8], at: usize, index: usize) -> Option<usize> {
    let mut at = skip_space(body, at + 1);
    for _ in 0..index {
        at = skip_space(body, skip_value(body, at)?);
        (body.get(at) == Some(&b',')).then_some(())?;
        at = skip_space(body, at + 1);
    }
    (body.get(at) != Some(&b']')).then_some(at)
}

fn skip_space(body: &[u8], mut at: usize) -> usize {
    while matches!(body.get(at), Some(b' ' | b'\t' | b'\n' | b'\r')) {
        at += 1;
    }
    at
}

/// Past the string that starts at `at`.
fn skip_string(body: &[u8], at: usize) -> Option<usize> {
    (body.get(at) == Some(&b'"')).then_some(())?;
    let mut i = at + 1;
    loop {
        match body.get(i)? {
            b'\\' => i += 2,
            b'"' => return Some(i + 1),
            _ => i += 1,
        }
    }
}

/// Past the value that starts at `at`.
fn skip_value(body: &[u8], at: usize) -> Option<usize> {
    match body.get(at)? {
        b'"' => skip_string(body, at),
        b'{' | b'[' => {
            let mut depth = 0usize;
            let mut i = at;
            loop {
                match body.get(i)? {
                    b'"' => {
                        i = skip_string(body, i)?;
                        continue;
                    }
                    b'{' | b'[' => depth += 1,
                    b'}' | b']' => {
                        depth -= 1;
                        if depth == 0 {
                            return Some(i + 1);
                        }
                    }
                    _ => {}
                }
                i += 1;
            }
        }
        _ => {
            let scalar = body[at..]
                .iter()
                .position(|b| matches!(b, b',' | b'}' | b']' | b' ' | b'\t' | b'\n' | b'\r'));
            Some(at + scalar.unwrap_or(body.len() - at))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn schema(detail: &str, pointer: &str) -> Error {
        Error::schema(pointer, detail)
    }

    #[test]
    fn a_params_position_counts_in_the_body() {
        // serde's column 15 in `{"bc":"natrual"}` is just past `"natrual"`;
        // params starts at byte 34 of the body, on its first line.
        let body = br#"{"method":"cubic_spline","params":{"bc":"natrual"},"keyframes":[]}"#;
        let e = in_body(
            schema("unknown variant at line 1 column 15", "/params/bc"),
            body,
        );
        let at = 34 + 15;
        assert_eq!(&body[at - 9..at], br#""natrual""#);
        assert_eq!(e.detail(), format!("unknown variant at line 1 column {at}"));
    }

    #[test]
    fn lines_of_both_texts_are_counted() {
        let body = b"{\n \"keyframes\": [1, {\"x\": [2, \"]\"]}],\n \"params\": {\n  \"a\": 1}}";
        // `"a"` is on params' second line, column 5 after its quote.
        let e = in_body(
            schema("unknown field at line 2 column 5", "/params/a"),
            body,
        );
        assert_eq!(e.detail(), "unknown field at line 4 column 5");
        let nested = value_at(
            body,
            &["keyframes".into(), "1".into(), "x".into(), "1".into()],
        );
        assert_eq!(nested.map(|i| body[i]), Some(b'"'));
    }

    #[test]
    fn other_errors_are_left_as_they_are() {
        let body = br#"{"params": {}}"#;
        for (detail, pointer) in [
            ("expected value at line 1 column 3", "/keyframes/0"),
            ("no position here", "/params/a"),
        ] {
            assert_eq!(in_body(schema(detail, pointer), body).detail(), detail);
        }
        // A pointer the body does not hold.
        let e = schema("x at line 1 column 2", "/target_params/a");
        assert_eq!(in_body(e, body).detail(), "x at line 1 column 2");
    }
}
