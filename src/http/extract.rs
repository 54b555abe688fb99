//! Our body extractor: it checks the content type and the size limit,
//! reads the body within its own time limit, and rejects with
//! problem+json, unlike axum's `Json`.
//!
//! A body over the limit is refused on its `Content-Length` before it is
//! read, so a client that waits for `100 Continue` never sends it. A client
//! that writes its whole body before reading (Python's `requests`) would see
//! a reset instead of the 413 if the server closed at once, so the rest of
//! such a body is read and thrown away for a bounded time and size
//! (nginx's lingering close) while the 413 goes out.

use std::time::Duration;

use axum::body::{Body, Bytes};
use axum::extract::{FromRequest, Request};
use axum::http::{HeaderMap, header};
use futures_util::StreamExt;

use super::AppState;
use super::admission::Charge;
use crate::error::Error;

/// The raw bytes of a body declared as JSON, within the body limit, and
/// their share of the memory budget (a body is charged while it arrives,
/// so that bodies waiting for a compute slot are counted too). Parsing
/// happens later.
pub struct JsonBytes(pub Bytes, pub Vec<Charge>);

/// How much of the memory budget an arriving body takes at a time.
const CHARGE_STEP: usize = 64 * 1024;

/// How long the rest of a refused body is read and thrown away.
const LINGER_TIME: Duration = Duration::from_secs(5);

/// Whether a `Content-Type` value names JSON (`application/json` or any
/// `application/*+json`, parameters such as `charset` allowed).
fn is_json(content_type: &str) -> bool {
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

fn too_large(limit: usize, what: String) -> Error {
    Error::TooLarge {
        detail: format!(
            "{what} is larger than the server's limit of {limit} bytes (see --max-body-bytes)"
        ),
        pointer: None,
    }
}

/// Whether the client waits for `100 Continue` before sending its body.
fn expects_continue(headers: &HeaderMap) -> bool {
    headers
        .get(header::EXPECT)
        .and_then(|v| v.to_str().ok())
        .is_some_and(|v| v.eq_ignore_ascii_case("100-continue"))
}

/// Reads and throws away what is left of a refused body, for at most
/// [`LINGER_TIME`] and `max` bytes, so the client finishes writing and reads
/// the 413 (the connection closes after it).
fn linger(body: Body, max: usize) {
    tokio::spawn(async move {
        let mut stream = body.into_data_stream();
        let _ = tokio::time::timeout(LINGER_TIME, async {
            let mut seen = 0usize;
            while let Some(Ok(chunk)) = stream.next().await {
                seen += chunk.len();
                if seen > max {
                    break;
                }
            }
        })
        .await;
    });
}

impl FromRequest<AppState> for JsonBytes {
    type Rejection = Error;

    async fn from_request(req: Request, state: &AppState) -> Result<Self, Error> {
        let headers = req.headers();
        match headers.get(header::CONTENT_TYPE).map(|v| v.to_str()) {
            Some(Ok(ct)) if is_json(ct) => {}
            Some(ct) => {
                return Err(Error::UnsupportedMediaType {
                    detail: format!(
                        "send the body as application/json, not {}",
                        ct.unwrap_or("an unreadable content type")
                    ),
                });
            }
            None => {
                return Err(Error::UnsupportedMediaType {
                    detail: "send the body with Content-Type: application/json".into(),
                });
            }
        }
        let limit = state.config.max_body_bytes;
        let declared = headers
            .get(header::CONTENT_LENGTH)
            .and_then(|v| v.to_str().ok())
            .and_then(|v| v.parse::<u64>().ok());
        let waits = expects_continue(headers);
        let (_, body) = req.into_parts();
        if let Some(length) = declared.filter(|&n| n > limit as u64) {
            if !waits {
                linger(body, limit.saturating_mul(4));
            }
            return Err(too_large(limit, format!("the body ({length} bytes)")));
        }
        let timeout = Duration::from_millis(state.config.body_read_timeout_ms);
        let memory = state.admission.memory();
        let mut stream = body.into_data_stream();
        let mut charges = Vec::new();
        let mut charged = 0usize;
        let read = tokio::time::timeout(timeout, async {
            // A declared length is believed only so far: a client may declare
            // 16 MiB and send one byte.
            let mut buf = Vec::with_capacity(declared.map_or(4096, |n| (n as usize).min(1 << 20)));
            while let Some(chunk) = stream.next().await {
                let chunk = chunk.map_err(|e| Error::InvalidJson {
                    detail: format!("could not read the body: {e}"),
                    pointer: None,
                })?;
                if buf.len() + chunk.len() > limit {
                    return Err(too_large(limit, "the body".into()));
                }
                buf.extend_from_slice(&chunk);
                while charged < buf.len() {
                    charges.push(memory.charge(CHARGE_STEP)?);
                    charged += CHARGE_STEP;
                }
            }
            Ok(Bytes::from(buf))
        })
        .await;
        match read {
            Ok(Ok(bytes)) => Ok(JsonBytes(bytes, charges)),
            Ok(Err(e)) => {
                if matches!(e, Error::TooLarge { .. } | Error::Overloaded { .. }) {
                    linger(Body::from_stream(stream), limit.saturating_mul(4));
                }
                Err(e)
            }
            Err(_) => Err(Error::BodyTimeout {
                limit_ms: state.config.body_read_timeout_ms,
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
