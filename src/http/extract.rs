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
//!
//! A body may arrive compressed (`Content-Encoding` gzip, deflate, br or
//! zstd): it is decoded as it streams, and the limit counts decoded bytes,
//! so a small bomb stops at the limit, never inflated whole.

use std::time::Duration;

use async_compression::tokio::bufread::{BrotliDecoder, GzipDecoder, ZlibDecoder, ZstdDecoder};
use axum::body::{Body, BodyDataStream, Bytes};
use axum::extract::{FromRequest, Request};
use axum::http::{HeaderMap, header};
use futures_util::{StreamExt, TryStreamExt};
use tokio::io::AsyncReadExt;
use tokio_util::io::StreamReader;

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

/// The content codings a request body may arrive in (the `Accept-Encoding`
/// of a 415 for any other).
pub const BODY_ENCODINGS: &str = "gzip, deflate, br, zstd";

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

/// The `charset` a `Content-Type` value names, if any, unquoted.
fn charset(content_type: &str) -> Option<String> {
    content_type.split(';').skip(1).find_map(|param| {
        let (name, value) = param.split_once('=')?;
        name.trim()
            .eq_ignore_ascii_case("charset")
            .then(|| value.trim().trim_matches('"').to_ascii_lowercase())
    })
}

/// Checks the one `Content-Type` of a body: JSON, in UTF-8 (JSON's only
/// encoding between systems, RFC 8259 §8.1).
fn check_content_type(headers: &HeaderMap) -> Result<(), Error> {
    let mut values = headers.get_all(header::CONTENT_TYPE).iter();
    let (Some(value), None) = (values.next(), values.next()) else {
        return Err(match headers.contains_key(header::CONTENT_TYPE) {
            true => Error::BadRequest {
                detail: "send one Content-Type header, not several".into(),
            },
            false => Error::UnsupportedMediaType {
                detail: "send the body with Content-Type: application/json".into(),
            },
        });
    };
    let ct = value.to_str().map_err(|_| Error::UnsupportedMediaType {
        detail: "send the body as application/json, not an unreadable content type".into(),
    })?;
    if !is_json(ct) {
        return Err(Error::UnsupportedMediaType {
            detail: format!("send the body as application/json, not {ct}"),
        });
    }
    match charset(ct) {
        Some(cs) if cs != "utf-8" && cs != "utf8" => Err(Error::UnsupportedMediaType {
            detail: format!("send JSON in UTF-8, not {cs}"),
        }),
        _ => Ok(()),
    }
}

/// How a body is coded: `None` for none (or identity), else its decoder.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Coding {
    Gzip,
    Deflate,
    Brotli,
    Zstd,
}

/// The body's one content coding, from its `Content-Encoding` headers.
fn coding(headers: &HeaderMap) -> Result<Option<Coding>, Error> {
    let mut codings = Vec::new();
    for value in headers.get_all(header::CONTENT_ENCODING) {
        let text = value.to_str().unwrap_or("?");
        codings.extend(
            text.split(',')
                .map(|c| c.trim().to_ascii_lowercase())
                .filter(|c| !c.is_empty() && c != "identity"),
        );
    }
    let unsupported = |what: &str| Error::UnsupportedEncoding {
        detail: format!(
            "the body's Content-Encoding {what} is not one this server decodes; send it as one of {BODY_ENCODINGS}, or plain"
        ),
    };
    match codings.as_slice() {
        [] => Ok(None),
        [one] => match one.as_str() {
            "gzip" | "x-gzip" => Ok(Some(Coding::Gzip)),
            "deflate" => Ok(Some(Coding::Deflate)),
            "br" => Ok(Some(Coding::Brotli)),
            "zstd" => Ok(Some(Coding::Zstd)),
            other => Err(unsupported(&format!("{:?}", shortened_coding(other)))),
        },
        _ => Err(unsupported("with more than one coding")),
    }
}

fn shortened_coding(c: &str) -> String {
    c.chars().take(32).collect()
}

/// The body's raw bytes as a reader for a decoder.
type RawReader = StreamReader<
    futures_util::stream::MapErr<BodyDataStream, fn(axum::Error) -> std::io::Error>,
    Bytes,
>;

/// A body as it arrives: plain, or through its coding's decoder.
enum Incoming {
    Plain(BodyDataStream),
    Gzip(GzipDecoder<RawReader>),
    Deflate(ZlibDecoder<RawReader>),
    Brotli(BrotliDecoder<RawReader>),
    Zstd(ZstdDecoder<RawReader>),
}

/// How much decoded body is read at a time.
const DECODED_CHUNK: usize = 64 * 1024;

impl Incoming {
    fn new(body: Body, coding: Option<Coding>) -> Self {
        let stream = body.into_data_stream();
        let Some(coding) = coding else {
            return Incoming::Plain(stream);
        };
        let to_io: fn(axum::Error) -> std::io::Error = std::io::Error::other;
        let raw = StreamReader::new(stream.map_err(to_io));
        match coding {
            Coding::Gzip => Incoming::Gzip(GzipDecoder::new(raw)),
            Coding::Deflate => Incoming::Deflate(ZlibDecoder::new(raw)),
            Coding::Brotli => Incoming::Brotli(BrotliDecoder::new(raw)),
            Coding::Zstd => Incoming::Zstd(ZstdDecoder::new(raw)),
        }
    }

    /// The next piece of the (decoded) body, `None` at its end.
    async fn next(&mut self) -> Result<Option<Bytes>, Error> {
        // A plain body's chunks as they come; a coded one's read into a
        // piece of its own (only then: zeroing 64 KiB per chunk of a plain
        // body cost a tenth of a small request).
        if let Incoming::Plain(stream) = self {
            return stream
                .next()
                .await
                .transpose()
                .map_err(|e| Error::InvalidJson {
                    detail: format!("could not read the body: {e}"),
                    pointer: None,
                });
        }
        let mut piece = vec![0u8; DECODED_CHUNK];
        let read = match self {
            Incoming::Plain(_) => Ok(0),
            Incoming::Gzip(d) => d.read(&mut piece).await,
            Incoming::Deflate(d) => d.read(&mut piece).await,
            Incoming::Brotli(d) => d.read(&mut piece).await,
            Incoming::Zstd(d) => d.read(&mut piece).await,
        };
        match read {
            Ok(0) => Ok(None),
            Ok(n) => {
                piece.truncate(n);
                Ok(Some(Bytes::from(piece)))
            }
            Err(e) => Err(Error::InvalidJson {
                detail: format!("could not decode the body ({}): {e}", self.coding_name()),
                pointer: None,
            }),
        }
    }

    fn coding_name(&self) -> &'static str {
        match self {
            Incoming::Plain(_) => "identity",
            Incoming::Gzip(_) => "gzip",
            Incoming::Deflate(_) => "deflate",
            Incoming::Brotli(_) => "br",
            Incoming::Zstd(_) => "zstd",
        }
    }

    /// What is left of the raw body (to be read and thrown away).
    fn into_rest(self) -> Body {
        let raw = match self {
            Incoming::Plain(stream) => return Body::from_stream(stream),
            Incoming::Gzip(d) => d.into_inner(),
            Incoming::Deflate(d) => d.into_inner(),
            Incoming::Brotli(d) => d.into_inner(),
            Incoming::Zstd(d) => d.into_inner(),
        };
        Body::from_stream(raw.into_inner().into_inner())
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

impl JsonBytes {
    /// A body that arrived another way (a GET's `request` parameter), held
    /// to the same limit and charged to the memory budget alike.
    pub fn from_bytes(bytes: Bytes, state: &AppState) -> Result<Self, Error> {
        let limit = state.config.max_body_bytes;
        if bytes.len() > limit {
            return Err(too_large(
                limit,
                format!("the request ({} bytes)", bytes.len()),
            ));
        }
        let memory = state.admission.memory();
        let charges = (0..bytes.len().div_ceil(CHARGE_STEP).max(1))
            .map(|_| memory.charge(CHARGE_STEP))
            .collect::<Result<Vec<_>, _>>()?;
        Ok(JsonBytes(bytes, charges))
    }
}

impl FromRequest<AppState> for JsonBytes {
    type Rejection = Error;

    async fn from_request(req: Request, state: &AppState) -> Result<Self, Error> {
        let headers = req.headers();
        check_content_type(headers)?;
        let coding = coding(headers)?;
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
        let mut incoming = Incoming::new(body, coding);
        let mut charges = Vec::new();
        let mut charged = 0usize;
        let read = tokio::time::timeout(timeout, async {
            // A declared length is believed only so far: a client may declare
            // 16 MiB and send one byte.
            let mut buf = Vec::with_capacity(declared.map_or(4096, |n| (n as usize).min(1 << 20)));
            while let Some(chunk) = incoming.next().await? {
                if buf.len() + chunk.len() > limit {
                    let what = match coding {
                        Some(_) => "the decoded body",
                        None => "the body",
                    };
                    return Err(too_large(limit, what.into()));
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
                    linger(incoming.into_rest(), limit.saturating_mul(4));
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
