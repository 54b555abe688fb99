//! JSON parsing that reports where it failed, as a JSON Pointer, in words a
//! client understands, and that reads request objects only as objects.

use std::cell::Cell;
use std::fmt;
use std::marker::PhantomData;

use serde::de::{
    self, DeserializeOwned, DeserializeSeed, Deserializer, IgnoredAny, MapAccess, SeqAccess,
    Visitor,
};
use serde::{Deserialize, forward_to_deserialize_any};
use serde_json::Value;

use crate::error::{Error, push_token};

/// Reads a keyframe list, each keyframe only from an object. Its length is
/// within the limit already ([`from_slice_limited`]).
pub fn bounded_keyframes<'de, D, T>(deserializer: D) -> Result<Vec<T>, D::Error>
where
    D: Deserializer<'de>,
    T: Deserialize<'de>,
{
    struct Bounded<T>(PhantomData<T>);
    impl<'de, T: Deserialize<'de>> Visitor<'de> for Bounded<T> {
        type Value = Vec<T>;

        fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
            f.write_str("an array of keyframes")
        }

        fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Vec<T>, A::Error> {
            // serde_json gives no length hint, and growing a Vec of
            // keyframes (hundreds of bytes each) from empty copies them at
            // each doubling: the first allocation holds 32 KiB of them.
            let first = (32 * 1024 / std::mem::size_of::<T>().max(1)).max(1);
            let mut out = Vec::with_capacity(seq.size_hint().unwrap_or(first).min(4096));
            while let Some(key) = seq.next_element_seed(ObjectSeed(PhantomData))? {
                out.push(key);
            }
            Ok(out)
        }
    }
    deserializer.deserialize_seq(Bounded(PhantomData))
}

/// An optional field that is present: `null` is refused like any other
/// value of the wrong type (use with `#[serde(default)]`).
pub fn present<'de, D, T>(deserializer: D) -> Result<Option<T>, D::Error>
where
    D: Deserializer<'de>,
    T: Deserialize<'de>,
{
    T::deserialize(deserializer).map(Some)
}

/// A non-negative integer field. As in JSON Schema, a number with no
/// fractional part is an integer (`3.0` is 3); a fraction or a negative is
/// refused. An integer past u64 counts as u64::MAX (a count that large is
/// refused by its limit, with the limit's status); past a narrower type's
/// range it is refused.
pub fn integer<'de, D, T>(deserializer: D) -> Result<T, D::Error>
where
    D: Deserializer<'de>,
    T: TryFrom<u64>,
{
    struct Integer<T>(PhantomData<T>);
    impl<T: TryFrom<u64>> Visitor<'_> for Integer<T> {
        type Value = T;

        fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
            f.write_str("a non-negative integer")
        }

        fn visit_u64<E: de::Error>(self, n: u64) -> Result<T, E> {
            T::try_from(n).map_err(|_| {
                E::invalid_value(
                    de::Unexpected::Unsigned(n),
                    &"a smaller non-negative integer",
                )
            })
        }

        fn visit_i64<E: de::Error>(self, n: i64) -> Result<T, E> {
            match u64::try_from(n) {
                Ok(n) => self.visit_u64(n),
                Err(_) => Err(E::invalid_value(de::Unexpected::Signed(n), &self)),
            }
        }

        fn visit_f64<E: de::Error>(self, x: f64) -> Result<T, E> {
            if x >= 0.0 && x.fract() == 0.0 {
                // `as` saturates at u64::MAX.
                self.visit_u64(x as u64)
            } else {
                Err(E::invalid_value(de::Unexpected::Float(x), &self))
            }
        }
    }
    deserializer.deserialize_any(Integer(PhantomData))
}

/// [`integer`] for an optional field (with `#[serde(default)]`).
pub fn present_integer<'de, D, T>(deserializer: D) -> Result<Option<T>, D::Error>
where
    D: Deserializer<'de>,
    T: TryFrom<u64>,
{
    integer(deserializer).map(Some)
}

/// A deserializer that reads a struct only from a JSON object. serde's
/// derived structs also accept an array of their fields in order, which a
/// JSON API must not: `["linear", null, ...]` is not a request.
pub struct ObjectsOnly<D>(pub D);

impl<'de, D: Deserializer<'de>> Deserializer<'de> for ObjectsOnly<D> {
    type Error = D::Error;

    fn deserialize_any<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, D::Error> {
        self.0.deserialize_any(visitor)
    }

    fn deserialize_struct<V: Visitor<'de>>(
        self,
        _name: &'static str,
        _fields: &'static [&'static str],
        visitor: V,
    ) -> Result<V::Value, D::Error> {
        self.0.deserialize_map(visitor)
    }

    fn is_human_readable(&self) -> bool {
        self.0.is_human_readable()
    }

    forward_to_deserialize_any! {
        bool i8 i16 i32 i64 i128 u8 u16 u32 u64 u128 f32 f64 char str string
        bytes byte_buf option unit unit_struct newtype_struct seq tuple
        tuple_struct map enum identifier ignored_any
    }
}

/// A `T` read only from an object, as [`ObjectsOnly`] reads one (for
/// elements of a list).
#[derive(Debug, Clone)]
pub struct Object<T>(pub T);

impl<'de, T: Deserialize<'de>> Deserialize<'de> for Object<T> {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        T::deserialize(ObjectsOnly(deserializer)).map(Object)
    }
}

/// Deserializes a `T` through [`ObjectsOnly`] (for sequence elements).
struct ObjectSeed<T>(pub PhantomData<T>);

impl<'de, T: Deserialize<'de>> DeserializeSeed<'de> for ObjectSeed<T> {
    type Value = T;

    fn deserialize<D: Deserializer<'de>>(self, deserializer: D) -> Result<T, D::Error> {
        T::deserialize(ObjectsOnly(deserializer))
    }
}

/// An optional struct field that, when present, is an object (use with
/// `#[serde(default)]`; `null` is refused as for [`super::present`]).
pub fn present_object<'de, D, T>(deserializer: D) -> Result<Option<T>, D::Error>
where
    D: Deserializer<'de>,
    T: Deserialize<'de>,
{
    T::deserialize(ObjectsOnly(deserializer)).map(Some)
}

/// The byte order mark some editors write first; a body may start with it.
const BOM: &[u8] = "\u{feff}".as_bytes();

/// A syntax error a newcomer meets, said plainly: an empty body, or a NaN
/// or an infinity (which JSON does not have) where a number goes.
fn in_plain_words(error: Error, body: &[u8]) -> Error {
    if body.iter().all(u8::is_ascii_whitespace) {
        return Error::InvalidJson {
            detail: "the request body is empty; send a JSON object".into(),
            pointer: None,
        };
    }
    let Error::InvalidJson { detail, pointer } = error else {
        return error;
    };
    let named = super::position::named_byte(&detail, body).and_then(|at| body.get(at..));
    let word = named.map(|rest| {
        rest.iter()
            .take(3)
            .map(u8::to_ascii_lowercase)
            .collect::<Vec<u8>>()
    });
    let detail = match word.as_deref() {
        Some(b"nan" | b"inf") => {
            format!("NaN and Infinity are not JSON numbers; send a finite number ({detail})")
        }
        _ => detail,
    };
    Error::InvalidJson { detail, pointer }
}

/// Parses a request body; failures are 400 with the pointer of the field.
///
/// A body is parsed once, plainly; only when that fails is it parsed again
/// with the path tracked, for the pointer (tracking the path of every
/// value costs as much as the parse itself: docs/performance.md).
pub fn from_slice<T: DeserializeOwned>(body: &[u8]) -> Result<T, Error> {
    if let Some(parsed) = parsed(body) {
        return Ok(parsed);
    }
    let body = body.strip_prefix(BOM).unwrap_or(body);
    let mut de = serde_json::Deserializer::from_slice(body);
    let parsed: T = serde_path_to_error::deserialize(ObjectsOnly(&mut de))
        .map_err(|e| in_plain_words(to_error(e, ""), body))?;
    de.end().map_err(|e| Error::InvalidJson {
        detail: e.to_string(),
        pointer: None,
    })?;
    Ok(parsed)
}

/// `body` read as a `T` in one pass, as [`from_slice`] reads it; `None`
/// where that fails (and [`from_slice`] says why).
pub fn parsed<T: DeserializeOwned>(body: &[u8]) -> Option<T> {
    let body = body.strip_prefix(BOM).unwrap_or(body);
    let mut de = serde_json::Deserializer::from_slice(body);
    let parsed = T::deserialize(ObjectsOnly(&mut de)).ok()?;
    de.end().ok().map(|()| parsed)
}

/// [`from_slice`], refusing (413 at `/keyframes`, or `/points` for a fit)
/// a body whose `keyframes` or `points` list is longer than
/// `max_keyframes` before anything of it is kept. A body too short to hold
/// more (a keyframe takes three bytes at the least, `{},`) is parsed at
/// once; a longer one is first scanned for the list's length, up to the
/// limit, keeping nothing. (serde's derived readers take no context, so the
/// limit cannot reach the list's own reader.)
pub fn from_slice_limited<T: DeserializeOwned>(
    body: &[u8],
    max_keyframes: usize,
) -> Result<T, Error> {
    let body = body.strip_prefix(BOM).unwrap_or(body);
    if body.len() / 3 > max_keyframes
        && let Some(list) = list_over(body, max_keyframes)
    {
        return Err(Error::TooLarge {
            detail: format!("keyframe limit exceeded: more than {max_keyframes} {list}"),
            pointer: Some(format!("/{list}")),
        });
    }
    from_slice(body)
}

/// The top-level list of `body` (`keyframes` or `points`; `body` without
/// its byte order mark) that has more than `limit` elements, by a scan
/// that stops there. A body that is no such JSON is not over: its parse
/// says what is wrong with it.
fn list_over(body: &[u8], limit: usize) -> Option<&'static str> {
    let over = Cell::new(None);
    let mut de = serde_json::Deserializer::from_slice(body);
    let _ = de.deserialize_map(KeyframeCount {
        limit,
        over: &over,
        list: "keyframes",
    });
    over.get()
}

/// The lists a request's size is held to by the keyframe limit.
const COUNTED_LISTS: [&str; 2] = ["keyframes", "points"];

/// Counts the elements of a request's `keyframes` or `points` (see
/// [`list_over`]): as a map visitor it finds the field, as a seed and a
/// sequence visitor it counts, setting `over` to the list's name and
/// stopping once the count passes `limit`.
#[derive(Clone, Copy)]
struct KeyframeCount<'a> {
    limit: usize,
    over: &'a Cell<Option<&'static str>>,
    /// The list being counted.
    list: &'static str,
}

impl<'de> Visitor<'de> for KeyframeCount<'_> {
    type Value = ();

    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("a request object with a keyframes array")
    }

    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<(), A::Error> {
        while let Some(key) = map.next_key::<String>()? {
            match COUNTED_LISTS.iter().find(|&&l| l == key) {
                Some(&list) => map.next_value_seed(KeyframeCount { list, ..self })?,
                None => {
                    map.next_value::<IgnoredAny>()?;
                }
            }
        }
        Ok(())
    }

    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<(), A::Error> {
        let mut n = 0usize;
        while seq.next_element::<IgnoredAny>()?.is_some() {
            n += 1;
            if n > self.limit {
                self.over.set(Some(self.list));
                return Err(de::Error::custom("over the keyframe limit"));
            }
        }
        Ok(())
    }
}

impl<'de> DeserializeSeed<'de> for KeyframeCount<'_> {
    type Value = ();

    fn deserialize<D: Deserializer<'de>>(self, deserializer: D) -> Result<(), D::Error> {
        deserializer.deserialize_seq(self)
    }
}

/// A JSON object kept as its text, to be read later in its own terms (a
/// method's params, an animation's track or camera): anything else is
/// refused, `what` saying what the object is.
pub fn raw_object<'de, D: Deserializer<'de>>(
    deserializer: D,
    what: &str,
) -> Result<Box<serde_json::value::RawValue>, D::Error> {
    let raw = Box::<serde_json::value::RawValue>::deserialize(deserializer)?;
    if !raw.get().starts_with('{') {
        return Err(de::Error::custom(format!(
            "invalid type: {what}, not {}",
            kind_of(raw.get())
        )));
    }
    Ok(raw)
}

/// Parses a JSON text found at `prefix` of the body (e.g. `/params`).
pub fn from_raw<T: DeserializeOwned>(text: &str, prefix: &str) -> Result<T, Error> {
    if let Ok(parsed) = T::deserialize(ObjectsOnly(&mut serde_json::Deserializer::from_str(text))) {
        return Ok(parsed);
    }
    let mut de = serde_json::Deserializer::from_str(text);
    serde_path_to_error::deserialize(ObjectsOnly(&mut de)).map_err(|e| to_error(e, prefix))
}

/// Parses an already-parsed JSON value found at `prefix` (e.g. `/params`).
pub fn from_value<T: DeserializeOwned>(value: Value, prefix: &str) -> Result<T, Error> {
    serde_path_to_error::deserialize(ObjectsOnly(value)).map_err(|e| to_error(e, prefix))
}

/// What kind of JSON value a (trimmed) JSON text is, in words.
pub fn kind_of(text: &str) -> &'static str {
    match text.as_bytes().first() {
        Some(b'[') => "an array",
        Some(b'"') => "a string",
        Some(b't' | b'f') => "a boolean",
        Some(b'n') => "null",
        Some(b'{') => "an object",
        _ => "a number",
    }
}

/// serde's words for Rust types, and the words a client reads instead.
const PLAIN_WORDS: &[(&str, &str)] = &[
    ("expected u64", "expected a non-negative integer"),
    ("expected u32", "expected a non-negative integer below 2^32"),
    ("expected u8", "expected a small non-negative integer"),
    ("expected usize", "expected a non-negative integer"),
    ("expected f64", "expected a number"),
    ("expected a borrowed string", "expected a string"),
    ("expected a sequence", "expected an array"),
    ("expected a map", "expected an object"),
    ("invalid type: sequence", "invalid type: array"),
    ("invalid type: map", "invalid type: object"),
    ("invalid type: unit value", "invalid type: null"),
    ("invalid type: floating point", "invalid type: number"),
    ("invalid value: floating point", "invalid value: number"),
];

/// A serde message in a client's words.
fn plain(message: String) -> String {
    let message = PLAIN_WORDS
        .iter()
        .fold(message, |m, (rust, words)| m.replace(rust, words));
    without_rust_names(&message)
}

/// serde names the Rust type it expected (`expected tuple variant
/// BoundaryCondition::Clamped with 2 elements`, `expected struct Steps`,
/// `expected unit`): say what JSON goes there instead.
fn without_rust_names(message: &str) -> String {
    let kinds = [
        ("expected tuple variant ", "an array"),
        ("expected struct variant ", "an object"),
        ("expected struct ", "an object"),
    ];
    for (lead, json) in kinds {
        let Some(at) = message.find(lead) else {
            continue;
        };
        let rest = &message[at + lead.len()..];
        let name_end = rest
            .find(|c: char| !(c.is_ascii_alphanumeric() || c == '_' || c == ':'))
            .unwrap_or(rest.len());
        let after = &rest[name_end..];
        let (what, after) = match after
            .strip_prefix(" with ")
            .and_then(|a| a.split_once(" elements"))
        {
            Some((n, tail)) => (format!("{json} of {n} numbers"), tail),
            None => (json.to_string(), after),
        };
        return format!("{}expected {what}{after}", &message[..at]);
    }
    match message.split_once("expected unit") {
        Some((head, tail)) => {
            format!("{head}expected no value (this choice is written as a plain string){tail}")
        }
        None => message.to_string(),
    }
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
    let message = plain(inner.to_string());
    // serde names the field itself in these two messages: point at it
    // (the tracked path already ends with an unknown field's name).
    for lead in ["unknown field `", "missing field `", "duplicate field `"] {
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

    #[test]
    fn no_rust_names_in_messages() {
        assert_eq!(
            without_rust_names(
                "invalid length 1, expected tuple variant BoundaryCondition::Clamped with 2 elements at line 1"
            ),
            "invalid length 1, expected an array of 2 numbers at line 1"
        );
        assert_eq!(
            without_rust_names(
                "invalid type: integer `5`, expected tuple variant BoundaryCondition::Clamped"
            ),
            "invalid type: integer `5`, expected an array"
        );
        assert_eq!(
            without_rust_names("invalid type: integer `1`, expected unit at line 1 column 53"),
            "invalid type: integer `1`, expected no value (this choice is written as a plain string) at line 1 column 53"
        );
        assert_eq!(
            without_rust_names("expected struct Steps"),
            "expected an object"
        );
        assert_eq!(without_rust_names("unknown field `x`"), "unknown field `x`");
    }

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

    fn limited(body: &str, max: usize) -> Result<SampleRequest, Error> {
        from_slice_limited(body.as_bytes(), max)
    }

    /// Four keyframes against a limit of 3 are a 413 at /keyframes (before
    /// an unknown field later on is seen); three pass; the count ignores a
    /// `keyframes` inside another field and follows an escaped key.
    #[test]
    fn the_keyframe_limit_is_counted_before_the_parse() {
        let keys = |n: usize| vec![r#"{"t":0,"value":1}"#; n].join(",");
        let four = format!(
            r#"{{"method":"linear","keyframes":[{}],"colour":1}}"#,
            keys(4)
        );
        let e = limited(&four, 3).unwrap_err();
        assert_eq!((e.status(), e.pointer()), (413, Some("/keyframes")));
        assert_eq!(e.detail(), "keyframe limit exceeded: more than 3 keyframes");
        let three = format!(r#"{{"method":"linear","keyframes":[{}]}}"#, keys(3));
        assert_eq!(limited(&three, 3).map(|r| r.keyframes.len()).ok(), Some(3));
        let escaped = format!(r#"{{"method":"linear","keyfr\u0061mes":[{}]}}"#, keys(4));
        assert_eq!(limited(&escaped, 3).unwrap_err().status(), 413);
        // Not the request's keyframes: the parse's own error, a 400.
        let nested = format!(
            r#"{{"method":"linear","params":{{"keyframes":[{}]}}}}"#,
            keys(9)
        );
        assert_eq!(limited(&nested, 3).unwrap_err().status(), 400);
        let not_a_list = r#"{"method":"linear","keyframes":{"a":1,"b":2,"c":3,"d":4}}"#;
        assert_eq!(limited(not_a_list, 3).unwrap_err().status(), 400);
    }
}
