//! Content negotiation: which representation of an answer the request's
//! `Accept` header picks among those an endpoint offers.

use axum::http::HeaderMap;
use axum::http::header::ACCEPT;

use crate::error::Error;

/// A representation a response can take.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Representation {
    Json,
    Csv,
    Ndjson,
    Binary,
    Svg,
    /// glTF 2.0, self-contained (`.gltf`).
    Gltf,
    /// glTF 2.0 binary (`.glb`).
    Glb,
}

impl Representation {
    /// The representation a GET's `format` parameter names.
    pub fn named(format: &str) -> Option<Self> {
        Some(match format {
            "json" => Representation::Json,
            "csv" => Representation::Csv,
            "ndjson" => Representation::Ndjson,
            "f32" => Representation::Binary,
            "svg" => Representation::Svg,
            "gltf" => Representation::Gltf,
            "glb" => Representation::Glb,
            _ => return None,
        })
    }

    /// Its media type.
    pub fn media_type(self) -> &'static str {
        self.names()[0]
    }

    /// The media types that name it in `Accept`, its own first: NDJSON is
    /// also the unprefixed `application/ndjson` that newer clients send.
    fn names(self) -> &'static [&'static str] {
        match self {
            Representation::Json => &["application/json"],
            Representation::Csv => &["text/csv"],
            Representation::Ndjson => &["application/x-ndjson", "application/ndjson"],
            Representation::Binary => &["application/octet-stream"],
            Representation::Svg => &["image/svg+xml"],
            Representation::Gltf => &["model/gltf+json"],
            Representation::Glb => &["model/gltf-binary"],
        }
    }

    /// The `Content-Type` header value.
    pub fn content_type(self) -> &'static str {
        match self {
            Representation::Csv => "text/csv; charset=utf-8; header=present",
            other => other.media_type(),
        }
    }
}

/// Picks the best of `offered` (in order of preference) for the request's
/// `Accept` header (absent: the first). Each offer takes the quality of the
/// most specific range that matches it; quality 0 refuses it.
pub fn negotiate(headers: &HeaderMap, offered: &[Representation]) -> Result<Representation, Error> {
    let accept: Vec<&str> = headers
        .get_all(ACCEPT)
        .iter()
        .filter_map(|v| v.to_str().ok())
        .collect();
    if accept.is_empty() {
        return Ok(offered[0]);
    }
    let ranges: Vec<(String, f64)> = accept
        .iter()
        .flat_map(|v| v.split(','))
        .filter_map(|range| {
            let mut parts = range.split(';');
            let media = parts.next()?.trim().to_ascii_lowercase();
            if media.is_empty() {
                return None;
            }
            let q = parts
                .filter_map(|p| p.trim().strip_prefix("q="))
                .find_map(|q| q.trim().parse::<f64>().ok())
                .unwrap_or(1.0);
            Some((media, q))
        })
        .collect();
    let quality = |r: Representation| -> f64 {
        let media = r.media_type();
        let (kind, _) = media.split_once('/').unwrap_or((media, ""));
        let mut best: Option<(u8, f64)> = None;
        for (range, q) in &ranges {
            let specificity = if r.names().contains(&range.as_str()) {
                3
            } else if range.strip_suffix("/*") == Some(kind) {
                2
            } else if range == "*/*" {
                1
            } else {
                continue;
            };
            if best.is_none_or(|(s, _)| specificity > s) {
                best = Some((specificity, *q));
            }
        }
        best.map_or(0.0, |(_, q)| q)
    };
    let mut choice: Option<(Representation, f64)> = None;
    for &r in offered {
        let q = quality(r);
        if q > 0.0 && choice.is_none_or(|(_, best)| q > best) {
            choice = Some((r, q));
        }
    }
    choice.map(|(r, _)| r).ok_or_else(|| Error::NotAcceptable {
        detail: format!(
            "this resource is available as {}",
            offered
                .iter()
                .map(|r| r.media_type())
                .collect::<Vec<_>>()
                .join(", ")
        ),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use axum::http::HeaderValue;

    fn pick(accept: &str) -> Result<Representation, Error> {
        let mut h = HeaderMap::new();
        h.insert(ACCEPT, HeaderValue::from_str(accept).unwrap());
        negotiate(
            &h,
            &[
                Representation::Json,
                Representation::Csv,
                Representation::Ndjson,
                Representation::Binary,
                Representation::Svg,
            ],
        )
    }

    #[test]
    fn accept_headers() {
        assert_eq!(pick("text/csv").unwrap(), Representation::Csv);
        assert_eq!(pick("*/*").unwrap(), Representation::Json);
        assert_eq!(
            pick("text/*, application/json;q=0.5").unwrap(),
            Representation::Csv
        );
        assert_eq!(
            pick("image/svg+xml, */*;q=0.1").unwrap(),
            Representation::Svg
        );
        assert_eq!(
            pick("application/json;q=0, */*").unwrap(),
            Representation::Csv
        );
        assert!(matches!(
            pick("application/xml"),
            Err(Error::NotAcceptable { .. })
        ));
        assert_eq!(
            negotiate(&HeaderMap::new(), &[Representation::Json]).unwrap(),
            Representation::Json
        );
    }
}
