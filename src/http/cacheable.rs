//! The computing endpoints as caches see them: each answer is a pure
//! function of its request and the service's version, so it carries a
//! strong `ETag` computed from what decides it (the path, the request's
//! JSON text, the headers that pick its representation and coding, the
//! version), without computing it. `GET <path>?request=<JSON>` (and
//! `format=`, which wins over `Accept`) answers the bytes the POST of the
//! same JSON does, with `Cache-Control: public, max-age=N`, and a matching
//! `If-None-Match` gets 304 before any compute slot is taken. POST answers
//! carry the same tag (and no 304: RFC 9110 §13.1.2). Errors are never
//! cacheable.

use std::hash::{Hash, Hasher};

use axum::body::{Body, Bytes};
use axum::extract::State;
use axum::http::{HeaderMap, HeaderValue, StatusCode, Uri, header};
use axum::response::Response;

use super::AppState;
use super::extract::JsonBytes;
use super::handlers;
use super::negotiate::Representation;
use super::validators::{TagHasher, if_none_match, tag_of};
use crate::error::Error;

/// The query of a GET answer.
#[derive(Debug, Default)]
struct GetForm {
    /// The request's JSON, as its POST body would be (percent-decoded bytes:
    /// the JSON parser checks them as it checks a body).
    request: Option<Vec<u8>>,
    /// A representation by name, over `Accept`.
    format: Option<String>,
}

impl GetForm {
    /// `request=...&format=...` (either order, `format` optional), each
    /// value percent-decoded with `+` as a space, as forms encode them.
    /// Measured: serde_urlencoded's decoding (three passes and a lossy UTF-8
    /// copy) was a sixth of a 304's cost; this is one pass.
    fn parse(query: &str) -> Result<Self, String> {
        let mut form = GetForm::default();
        for pair in query.split('&').filter(|p| !p.is_empty()) {
            let (name, value) = pair.split_once('=').unwrap_or((pair, ""));
            let name = percent_decoded(name.as_bytes());
            let value = percent_decoded(value.as_bytes());
            let slot = match name.as_slice() {
                b"request" => &mut form.request,
                b"format" => {
                    if form.format.is_some() {
                        return Err("duplicate parameter `format`".into());
                    }
                    form.format = Some(String::from_utf8_lossy(&value).into_owned());
                    continue;
                }
                other => {
                    let shown: String = String::from_utf8_lossy(other).chars().take(32).collect();
                    return Err(format!(
                        "unknown parameter `{shown}`, expected `request` or `format`"
                    ));
                }
            };
            if slot.replace(value).is_some() {
                return Err("duplicate parameter `request`".into());
            }
        }
        Ok(form)
    }
}

/// The value of each hex digit, 0xFF for any other byte.
const HEX: [u8; 256] = {
    let mut table = [0xFF; 256];
    let mut b = 0;
    while b < 256 {
        table[b] = match b as u8 {
            d @ b'0'..=b'9' => d - b'0',
            d @ b'a'..=b'f' => d - b'a' + 10,
            d @ b'A'..=b'F' => d - b'A' + 10,
            _ => 0xFF,
        };
        b += 1;
    }
    table
};

/// `bytes` with each `%XY` (two hex digits) replaced by its byte and `+` by a
/// space; a `%` without two hex digits after it stays as it is. One pass,
/// by a table (a branch-free pass measured five times slower: its stride
/// makes every load wait for the one before).
fn percent_decoded(bytes: &[u8]) -> Vec<u8> {
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        let b = bytes[i];
        if b == b'%' && i + 2 < bytes.len() {
            let (high, low) = (HEX[bytes[i + 1] as usize], HEX[bytes[i + 2] as usize]);
            // Both are digits exactly when neither has 0xFF's high bits.
            if high | low < 16 {
                out.push(high << 4 | low);
                i += 3;
                continue;
            }
        }
        out.push(if b == b'+' { b' ' } else { b });
        i += 1;
    }
    out
}

/// The media type a `format` names.
fn media_type_of(format: &str) -> Option<&'static str> {
    Representation::named(format).map(Representation::media_type)
}

/// The strong tag of the answer to `body` at `path` with `headers`: every
/// input that decides its bytes, hashed (the same on every replica of a
/// build).
fn tag(path: &str, headers: &HeaderMap, body: &[u8]) -> HeaderValue {
    let mut h = TagHasher::default();
    env!("CARGO_PKG_VERSION").hash(&mut h);
    path.hash(&mut h);
    for name in [header::ACCEPT, header::ACCEPT_ENCODING] {
        for value in headers.get_all(&name) {
            value.as_bytes().hash(&mut h);
        }
        0u8.hash(&mut h);
    }
    body.hash(&mut h);
    tag_of(h.finish())
}

/// The POST answer of the endpoint at `path`.
async fn answer(
    path: &str,
    state: AppState,
    headers: HeaderMap,
    body: JsonBytes,
) -> Result<Response, Error> {
    let state = State(state);
    match path {
        "/v1/sample" => handlers::sample(state, headers, body).await,
        "/v1/coefficients" => handlers::coefficients(state, headers, body).await,
        "/v1/query" => handlers::query(state, headers, body).await,
        "/v1/easing" => handlers::easing(state, headers, body).await,
        "/v1/camera-path" => handlers::camera_path(state, headers, body).await,
        "/v1/fit" => handlers::fit(state, headers, body).await,
        "/v1/animation" => handlers::animation(state, headers, body).await,
        other => Err(Error::NotFound {
            path: other.to_string(),
        }),
    }
}

/// A successful answer's validator, and for GET how long caches keep it;
/// an error is never kept.
fn with_validators(mut response: Response, tag: HeaderValue, max_age: Option<u64>) -> Response {
    let ok = response.status().is_success();
    let h = response.headers_mut();
    if !ok {
        h.insert(header::CACHE_CONTROL, HeaderValue::from_static("no-store"));
        return response;
    }
    h.insert(header::ETAG, tag);
    if let Some(max_age) = max_age {
        h.insert(header::CACHE_CONTROL, cache_control(max_age));
    }
    response
}

fn cache_control(max_age: u64) -> HeaderValue {
    match max_age {
        0 => HeaderValue::from_static("no-store"),
        s => HeaderValue::from_str(&format!("public, max-age={s}"))
            .unwrap_or(HeaderValue::from_static("no-store")),
    }
}

/// `POST` on a computing endpoint: its answer, with its tag.
pub async fn post(
    State(state): State<AppState>,
    uri: Uri,
    headers: HeaderMap,
    body: JsonBytes,
) -> Response {
    let tag = tag(uri.path(), &headers, &body.0);
    let response = answer(uri.path(), state, headers, body).await;
    with_validators(into_response(response), tag, None)
}

/// `GET` on a computing endpoint: the POST answer of `request`, cacheable.
pub async fn get(State(state): State<AppState>, request: axum::extract::Request) -> Response {
    // The request's parts taken, not copied (the `Uri` and `HeaderMap`
    // extractors clone them).
    let (parts, _) = request.into_parts();
    let (uri, mut headers) = (parts.uri, parts.headers);
    let path = uri.path().to_string();
    let max_age = state.config.cache_max_age_s;
    let form = match GetForm::parse(uri.query().unwrap_or("")) {
        Ok(form) => form,
        Err(detail) => {
            return refused(Error::BadRequest {
                detail: format!("Failed to deserialize query string: {detail}"),
            });
        }
    };
    let Some(request) = form.request else {
        return refused(Error::BadRequest {
            detail: format!(
                "give the request as ?request=<its JSON, URL-encoded> (the body a POST to {path} would send)"
            ),
        });
    };
    if let Some(format) = &form.format {
        let Some(media) = media_type_of(format) else {
            let shown: String = format.chars().take(32).collect();
            return refused(Error::BadRequest {
                detail: format!(
                    "unknown format {shown:?}; the formats are json, csv, ndjson, f32, svg, gltf and glb"
                ),
            });
        };
        headers.insert(header::ACCEPT, HeaderValue::from_static(media));
    }
    let body = Bytes::from(request);
    let tag = tag(&path, &headers, &body);
    if if_none_match(&headers, &tag) {
        let mut response = Response::new(Body::empty());
        *response.status_mut() = StatusCode::NOT_MODIFIED;
        let h = response.headers_mut();
        h.insert(header::ETAG, tag);
        h.insert(header::CACHE_CONTROL, cache_control(max_age));
        return response;
    }
    let body = match JsonBytes::from_bytes(body, &state) {
        Ok(body) => body,
        Err(e) => return refused(e),
    };
    let response = answer(&path, state, headers, body).await;
    with_validators(into_response(response), tag, Some(max_age))
}

fn into_response(answer: Result<Response, Error>) -> Response {
    use axum::response::IntoResponse;
    answer.unwrap_or_else(IntoResponse::into_response)
}

fn refused(error: Error) -> Response {
    with_validators(
        into_response(Err(error)),
        HeaderValue::from_static("\"\""),
        None,
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn forms_decode_as_browsers_and_curl_encode_them() {
        assert_eq!(percent_decoded(b"%7B%22a%22%3A1%7D"), b"{\"a\":1}");
        assert_eq!(percent_decoded(b"a+b%20c"), b"a b c");
        // A stray or short escape stays as written.
        assert_eq!(percent_decoded(b"100%"), b"100%");
        assert_eq!(percent_decoded(b"%zz%4"), b"%zz%4");
        assert_eq!(percent_decoded(b"%e2%82%ac"), "\u{20ac}".as_bytes());
        let form = GetForm::parse("format=csv&request=%7B%7D").unwrap();
        assert_eq!(form.request.as_deref(), Some(&b"{}"[..]));
        assert_eq!(form.format.as_deref(), Some("csv"));
        assert!(GetForm::parse("").unwrap().request.is_none());
        assert!(
            GetForm::parse("request=1&request=2")
                .unwrap_err()
                .contains("duplicate")
        );
        assert!(GetForm::parse("request=1&x=2").unwrap_err().contains("`x`"));
    }

    #[test]
    fn tags_name_what_decides_the_answer() {
        let h = HeaderMap::new();
        let base = tag("/v1/sample", &h, b"{}");
        assert_eq!(base, tag("/v1/sample", &h, b"{}"));
        assert_ne!(base, tag("/v1/sample", &h, b"{ }"));
        assert_ne!(base, tag("/v1/query", &h, b"{}"));
        let mut csv = HeaderMap::new();
        csv.insert(header::ACCEPT, HeaderValue::from_static("text/csv"));
        assert_ne!(base, tag("/v1/sample", &csv, b"{}"));
        let mut gz = HeaderMap::new();
        gz.insert(header::ACCEPT_ENCODING, HeaderValue::from_static("gzip"));
        assert_ne!(base, tag("/v1/sample", &gz, b"{}"));
        let mut asks = HeaderMap::new();
        asks.insert(header::IF_NONE_MATCH, base.clone());
        assert!(if_none_match(&asks, &base));
        asks.insert(header::IF_NONE_MATCH, HeaderValue::from_static("\"x\""));
        assert!(!if_none_match(&asks, &base));
    }
}
