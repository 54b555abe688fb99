//! Answers that are the same for every request of a build (the playground,
//! the OpenAPI document, the method catalogue): a strong `ETag` from their
//! bytes and the service's version, `Cache-Control: no-cache` (a cache
//! keeps them and asks again, cheaply), and `If-None-Match` answered 304.

use std::hash::{Hash, Hasher};

use axum::body::{Body, Bytes};
use axum::http::{HeaderMap, HeaderValue, StatusCode, header};
use axum::response::Response;

/// A fixed answer and its validator.
pub struct Fixed {
    body: Bytes,
    content_type: &'static str,
    etag: HeaderValue,
}

impl Fixed {
    pub fn new(body: impl Into<Bytes>, content_type: &'static str) -> Self {
        let body = body.into();
        Self {
            etag: strong_tag(&body),
            body,
            content_type,
        }
    }

    /// The answer to a request with `headers`: 304 when its
    /// `If-None-Match` names this answer's tag (or `*`), else the body.
    pub fn answer(&self, headers: &HeaderMap) -> Response {
        let mut response = if if_none_match(headers, &self.etag) {
            let mut r = Response::new(Body::empty());
            *r.status_mut() = StatusCode::NOT_MODIFIED;
            r
        } else {
            let mut r = Response::new(Body::from(self.body.clone()));
            r.headers_mut().insert(
                header::CONTENT_TYPE,
                HeaderValue::from_static(self.content_type),
            );
            r
        };
        let h = response.headers_mut();
        h.insert(header::ETAG, self.etag.clone());
        h.insert(header::CACHE_CONTROL, HeaderValue::from_static("no-cache"));
        response
    }
}

/// `"<version>-<hash of the bytes>"`: the same bytes of the same build,
/// the same tag on every replica.
fn strong_tag(body: &[u8]) -> HeaderValue {
    let mut hasher = std::collections::hash_map::DefaultHasher::new();
    body.hash(&mut hasher);
    tag_of(hasher.finish())
}

/// The strong tag `"<version>-<hash>"` of what decides an answer, hashed.
pub fn tag_of(hash: u64) -> HeaderValue {
    let tag = format!("\"{}-{hash:016x}\"", env!("CARGO_PKG_VERSION"));
    HeaderValue::from_str(&tag).unwrap_or(HeaderValue::from_static("\"0\""))
}

/// Whether the request's `If-None-Match` names `tag` (or `*`). It compares
/// weakly (RFC 9110 §13.1.2): `W/` is ignored.
pub fn if_none_match(headers: &HeaderMap, tag: &HeaderValue) -> bool {
    headers
        .get_all(header::IF_NONE_MATCH)
        .iter()
        .filter_map(|v| v.to_str().ok())
        .flat_map(|v| v.split(','))
        .map(str::trim)
        .any(|given| {
            given == "*" || given.strip_prefix("W/").unwrap_or(given).as_bytes() == tag.as_bytes()
        })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tags_and_if_none_match() {
        let fixed = Fixed::new("hello", "text/plain");
        let tag = fixed.etag.to_str().unwrap().to_string();
        assert!(tag.starts_with('"') && tag.ends_with('"'));
        assert_ne!(
            tag,
            Fixed::new("hellp", "text/plain").etag.to_str().unwrap()
        );
        let mut h = HeaderMap::new();
        assert_eq!(fixed.answer(&h).status(), StatusCode::OK);
        for given in [
            tag.clone(),
            format!("W/{tag}"),
            format!("\"x\", {tag}"),
            "*".into(),
        ] {
            h.insert(
                header::IF_NONE_MATCH,
                HeaderValue::from_str(&given).unwrap(),
            );
            assert_eq!(
                fixed.answer(&h).status(),
                StatusCode::NOT_MODIFIED,
                "{given}"
            );
        }
        h.insert(header::IF_NONE_MATCH, HeaderValue::from_static("\"other\""));
        assert_eq!(fixed.answer(&h).status(), StatusCode::OK);
    }
}
