//! Our body extractor: it checks the content type and the size limit and
//! rejects with problem+json, unlike axum's `Json`.

use axum::body::Bytes;
use axum::extract::{FromRequest, Request};
use axum::http::{StatusCode, header};

use crate::error::Error;

/// The raw bytes of a body declared as JSON, within the body limit. Parsing
/// happens later, off the async threads.
pub struct JsonBytes(pub Bytes);

/// Whether a `Content-Type` value names JSON (`application/json` or any
/// `application/*+json`, parameters such as `charset` allowed).
pub fn is_json(content_type: &str) -> bool {
    let essence = content_type
        .split(';')
        .next()
        .unwrap_or("")
        .trim()
        .to_ascii_lowercase();
    match essence.strip_prefix("application/") {
        Some(sub) => sub == "json" || sub.ends_with("+json"),
        None => false,
    }
}

impl<S: Send + Sync> FromRequest<S> for JsonBytes {
    type Rejection = Error;

    async fn from_request(req: Request, state: &S) -> Result<Self, Error> {
        let content_type = req
            .headers()
            .get(header::CONTENT_TYPE)
            .and_then(|v| v.to_str().ok())
            .map(str::to_owned);
        match content_type {
            Some(ct) if is_json(&ct) => {}
            Some(ct) => {
                return Err(Error::UnsupportedMediaType {
                    detail: format!("send the body as application/json, not {ct}"),
                });
            }
            None => {
                return Err(Error::UnsupportedMediaType {
                    detail: "send the body with Content-Type: application/json".into(),
                });
            }
        }
        match Bytes::from_request(req, state).await {
            Ok(bytes) => Ok(JsonBytes(bytes)),
            Err(rejection) if rejection.status() == StatusCode::PAYLOAD_TOO_LARGE => {
                Err(Error::TooLarge {
                    detail: "the body is larger than the server's limit (see --max-body-bytes)"
                        .into(),
                    pointer: None,
                })
            }
            Err(rejection) => Err(Error::InvalidJson {
                detail: format!("could not read the body: {}", rejection.body_text()),
                pointer: None,
            }),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::is_json;

    #[test]
    fn json_content_types() {
        assert!(is_json("application/json"));
        assert!(is_json("Application/JSON; charset=utf-8"));
        assert!(is_json("application/merge-patch+json"));
        assert!(!is_json("text/plain"));
        assert!(!is_json("application/jsonx"));
        assert!(!is_json(""));
    }
}
