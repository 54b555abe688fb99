//! The one error type of the service. Each variant knows its HTTP status and
//! its RFC 9457 problem type; `src/http/problem.rs` turns it into a response.

use std::fmt;

/// Everything that can go wrong with a request.
#[derive(Debug, Clone, PartialEq)]
pub enum Error {
    /// 400: the body is not JSON at all.
    InvalidJson {
        detail: String,
        pointer: Option<String>,
    },
    /// 400: JSON that does not fit the request schema (unknown field, wrong
    /// type, a number that overflows f64).
    Schema {
        detail: String,
        pointer: Option<String>,
    },
    /// 413: the body, the keyframes or the samples exceed a limit.
    TooLarge {
        detail: String,
        pointer: Option<String>,
    },
    /// 400: a request HTTP itself finds ambiguous or malformed (two
    /// Content-Type headers, no or a bad Host, chunked twice).
    BadRequest { detail: String },
    /// 414: the request target is longer than the server reads.
    UriTooLong { limit: usize },
    /// 431: the request's header block is over `--max-header-bytes`.
    HeadersTooLarge { limit: usize },
    /// 501: a transfer coding the server does not implement.
    NotImplemented { detail: String },
    /// 415: the request body is not declared as JSON.
    UnsupportedMediaType { detail: String },
    /// 415: the body's `Content-Encoding` is one the server cannot decode
    /// (the answer names those it can in `Accept-Encoding`).
    UnsupportedEncoding { detail: String },
    /// 406: no representation the client accepts can be produced.
    NotAcceptable { detail: String },
    /// 422: well-formed, but cannot be served.
    Unprocessable {
        detail: String,
        pointer: Option<String>,
    },
    /// 404: no such path.
    NotFound { path: String },
    /// 405: the path exists, the verb does not.
    /// `allowed` is what the path answers (an `Allow` value).
    MethodNotAllowed {
        method: String,
        path: String,
        allowed: &'static str,
    },
    /// 503: no compute slot, a full wait queue, or the memory budget spent.
    Overloaded { detail: String },
    /// 408: the request body did not arrive within its time limit.
    BodyTimeout { limit_ms: u64 },
    /// 503: the request ran past the time limit.
    Timeout { limit_ms: u64 },
    /// 503: the server is draining before it exits.
    ShuttingDown,
    /// 500: a bug; never expected.
    Internal { detail: String },
}

impl Error {
    /// 422 with a pointer to the offending field.
    pub fn unprocessable(pointer: impl Into<String>, detail: impl Into<String>) -> Self {
        Error::Unprocessable {
            detail: detail.into(),
            pointer: Some(pointer.into()),
        }
    }

    /// 400 with a pointer to the offending field.
    pub fn schema(pointer: impl Into<String>, detail: impl Into<String>) -> Self {
        Error::Schema {
            detail: detail.into(),
            pointer: Some(pointer.into()),
        }
    }

    /// 413 with a pointer to the offending field.
    pub fn too_large(pointer: impl Into<String>, detail: impl Into<String>) -> Self {
        Error::TooLarge {
            detail: detail.into(),
            pointer: Some(pointer.into()),
        }
    }

    /// The HTTP status code.
    pub fn status(&self) -> u16 {
        match self {
            Error::InvalidJson { .. } | Error::Schema { .. } | Error::BadRequest { .. } => 400,
            Error::NotImplemented { .. } => 501,
            Error::HeadersTooLarge { .. } => 431,
            Error::UriTooLong { .. } => 414,
            Error::NotFound { .. } => 404,
            Error::MethodNotAllowed { .. } => 405,
            Error::NotAcceptable { .. } => 406,
            Error::TooLarge { .. } => 413,
            Error::UnsupportedMediaType { .. } | Error::UnsupportedEncoding { .. } => 415,
            Error::Unprocessable { .. } => 422,
            Error::Internal { .. } => 500,
            Error::BodyTimeout { .. } => 408,
            Error::Overloaded { .. } | Error::Timeout { .. } | Error::ShuttingDown => 503,
        }
    }

    /// A short, stable name of the problem type; the problem's `type` is
    /// `tag:inbetween,2026:problem/<slug>` (a URI that needs no host).
    pub fn slug(&self) -> &'static str {
        match self {
            Error::InvalidJson { .. } => "invalid-json",
            Error::BadRequest { .. } => "bad-request",
            Error::NotImplemented { .. } => "not-implemented",
            Error::HeadersTooLarge { .. } => "headers-too-large",
            Error::UriTooLong { .. } => "uri-too-long",
            Error::Schema { .. } => "schema",
            Error::TooLarge { .. } => "too-large",
            Error::UnsupportedMediaType { .. } => "unsupported-media-type",
            Error::UnsupportedEncoding { .. } => "unsupported-encoding",
            Error::NotAcceptable { .. } => "not-acceptable",
            Error::Unprocessable { .. } => "unprocessable",
            Error::NotFound { .. } => "not-found",
            Error::MethodNotAllowed { .. } => "method-not-allowed",
            Error::Overloaded { .. } => "overloaded",
            Error::BodyTimeout { .. } => "body-timeout",
            Error::Timeout { .. } => "timeout",
            Error::ShuttingDown => "shutting-down",
            Error::Internal { .. } => "internal",
        }
    }

    /// The problem's human-readable summary, the same for every instance.
    pub fn title(&self) -> &'static str {
        match self {
            Error::InvalidJson { .. } => "Body is not valid JSON",
            Error::BadRequest { .. } => "Malformed request",
            Error::NotImplemented { .. } => "Not implemented",
            Error::HeadersTooLarge { .. } => "Request header fields too large",
            Error::UriTooLong { .. } => "URI too long",
            Error::Schema { .. } => "Body does not match the request schema",
            Error::TooLarge { .. } => "Request exceeds a limit",
            Error::UnsupportedMediaType { .. } => "Content type is not JSON",
            Error::UnsupportedEncoding { .. } => "Content encoding not supported",
            Error::NotAcceptable { .. } => "No acceptable representation",
            Error::Unprocessable { .. } => "Request cannot be served",
            Error::NotFound { .. } => "Not found",
            Error::MethodNotAllowed { .. } => "Method not allowed",
            Error::Overloaded { .. } => "Server overloaded",
            Error::BodyTimeout { .. } => "Request body too slow",
            Error::Timeout { .. } => "Request timed out",
            Error::ShuttingDown => "Server shutting down",
            Error::Internal { .. } => "Internal error",
        }
    }

    /// The instance-specific explanation.
    pub fn detail(&self) -> String {
        match self {
            Error::InvalidJson { detail, .. }
            | Error::Schema { detail, .. }
            | Error::TooLarge { detail, .. }
            | Error::UnsupportedMediaType { detail }
            | Error::UnsupportedEncoding { detail }
            | Error::BadRequest { detail }
            | Error::NotImplemented { detail }
            | Error::NotAcceptable { detail }
            | Error::Unprocessable { detail, .. }
            | Error::Overloaded { detail }
            | Error::Internal { detail } => detail.clone(),
            Error::NotFound { path } => format!(
                "no resource at {}; see GET /openapi.yaml",
                shortened(path, ECHO_LIMIT)
            ),
            Error::MethodNotAllowed {
                method,
                path,
                allowed,
            } => {
                let how = if allowed.contains("POST") && allowed.contains("GET") {
                    "send a POST with a JSON body, or a GET with ?request=<the JSON, URL-encoded>"
                        .to_string()
                } else if allowed.contains("POST") {
                    "send a POST with a JSON body".to_string()
                } else {
                    "it answers GET".to_string()
                };
                format!(
                    "{} is not allowed on {}; {how}",
                    shortened(method, ECHO_LIMIT),
                    shortened(path, ECHO_LIMIT)
                )
            }
            Error::UriTooLong { limit } => {
                format!(
                    "the request target is longer than the server's limit of {limit} bytes; send what it carries in a POST body"
                )
            }
            Error::HeadersTooLarge { limit } => {
                format!(
                    "the request's headers are larger than the server's limit of {limit} bytes (see --max-header-bytes)"
                )
            }
            Error::BodyTimeout { limit_ms } => {
                format!("the request body did not arrive within {limit_ms} ms")
            }
            Error::Timeout { limit_ms } => {
                format!("the request took longer than the {limit_ms} ms limit")
            }
            Error::ShuttingDown => "the server is draining before it exits".into(),
        }
    }

    /// The same error with its pointer rewritten by `fix` (an inner
    /// request's fields named as the outer request's).
    pub fn map_pointer(self, fix: impl Fn(String) -> String) -> Self {
        match self {
            Error::InvalidJson { detail, pointer } => Error::InvalidJson {
                detail,
                pointer: pointer.map(fix),
            },
            Error::Schema { detail, pointer } => Error::Schema {
                detail,
                pointer: pointer.map(fix),
            },
            Error::TooLarge { detail, pointer } => Error::TooLarge {
                detail,
                pointer: pointer.map(fix),
            },
            Error::Unprocessable { detail, pointer } => Error::Unprocessable {
                detail,
                pointer: pointer.map(fix),
            },
            other => other,
        }
    }

    /// The JSON Pointer (RFC 6901) to the offending field, when there is one.
    pub fn pointer(&self) -> Option<&str> {
        match self {
            Error::InvalidJson { pointer, .. }
            | Error::Schema { pointer, .. }
            | Error::TooLarge { pointer, .. }
            | Error::Unprocessable { pointer, .. } => pointer.as_deref(),
            _ => None,
        }
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.title(), self.detail())?;
        if let Some(p) = self.pointer() {
            write!(f, " (at {p})")?;
        }
        Ok(())
    }
}

impl std::error::Error for Error {}

/// The most characters of a client's own text (a path, a name) an error
/// repeats back.
pub const ECHO_LIMIT: usize = 256;

/// `text` cut to `max` characters, with an ellipsis when cut.
pub fn shortened(text: &str, max: usize) -> String {
    match text.char_indices().nth(max) {
        Some((at, _)) => format!("{}…", &text[..at]),
        None => text.to_string(),
    }
}

/// Appends one reference token to a JSON Pointer, escaping `~` and `/`.
pub fn push_token(pointer: &mut String, token: &str) {
    pointer.push('/');
    for ch in token.chars() {
        match ch {
            '~' => pointer.push_str("~0"),
            '/' => pointer.push_str("~1"),
            c => pointer.push(c),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pointer_tokens_are_escaped() {
        let mut p = String::new();
        push_token(&mut p, "params");
        push_token(&mut p, "a/b~c");
        assert_eq!(p, "/params/a~1b~0c");
    }
}
