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
    let mut hasher = TagHasher::default();
    body.hash(&mut hasher);
    tag_of(hasher.finish())
}

/// The hash of the tags: 16 bytes a step, each step one 64 x 64 -> 128-bit
/// multiply folded to 64 bits (wyhash's mix, Wang Yi 2019), the chunk's
/// length in the last step so that trailing zero bytes count. Not
/// cryptographic, as SipHash with std's fixed keys was not either; about
/// five times faster than it on a clip's 150 KB body (docs/performance.md),
/// and the same on every replica.
#[derive(Debug, Clone, Copy)]
pub struct TagHasher(u64);

impl Default for TagHasher {
    fn default() -> Self {
        Self(0xa076_1d64_78bd_642f)
    }
}

/// wyhash's folded multiply: the 128-bit product's halves xored.
fn fold(a: u64, b: u64) -> u64 {
    let product = u128::from(a) * u128::from(b);
    (product as u64) ^ ((product >> 64) as u64)
}

const MIX: [u64; 2] = [0xe703_7ed1_a0b4_28db, 0x8ebc_6af0_9c88_c6e3];

impl TagHasher {
    /// One 16-byte step.
    fn step(&mut self, a: u64, b: u64) {
        self.0 = fold(a ^ MIX[0] ^ self.0, b ^ MIX[1]);
    }
}

impl Hasher for TagHasher {
    fn write(&mut self, bytes: &[u8]) {
        let word = |b: &[u8]| u64::from_le_bytes(b.try_into().unwrap_or_default());
        let mut chunks = bytes.chunks_exact(16);
        for chunk in &mut chunks {
            self.step(word(&chunk[..8]), word(&chunk[8..]));
        }
        let mut last = [0u8; 16];
        let rest = chunks.remainder();
        last[..rest.len()].copy_from_slice(rest);
        self.step(word(&last[..8]), word(&last[8..]) ^ bytes.len() as u64);
    }

    fn finish(&self) -> u64 {
        fold(self.0 ^ MIX[1], MIX[0])
    }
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

    fn hash_of(bytes: &[u8]) -> u64 {
        let mut h = TagHasher::default();
        h.write(bytes);
        h.finish()
    }

    #[test]
    fn the_tag_hash_tells_apart_lengths_bits_and_order() {
        let zeros: Vec<u64> = (0..40).map(|n| hash_of(&vec![0u8; n])).collect();
        let mut seen = std::collections::HashSet::new();
        assert!(
            zeros.iter().all(|h| seen.insert(*h)),
            "every length of zeros its own hash"
        );
        let base = [0x5au8; 37];
        for bit in 0..base.len() * 8 {
            let mut flipped = base;
            flipped[bit / 8] ^= 1 << (bit % 8);
            assert!(seen.insert(hash_of(&flipped)), "bit {bit} changes the hash");
        }
        let (mut ab, mut ba) = (TagHasher::default(), TagHasher::default());
        for (h, parts) in [(&mut ab, [b"a", b"b"]), (&mut ba, [b"b", b"a"])] {
            parts.iter().for_each(|p| h.write(*p));
        }
        assert_ne!(ab.finish(), ba.finish());
    }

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
