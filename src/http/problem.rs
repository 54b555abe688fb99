//! Every error leaves as `application/problem+json` (RFC 9457).

use axum::http::{HeaderValue, StatusCode, header};
use axum::response::{IntoResponse, Response};
use serde::Serialize;

use crate::error::{ECHO_LIMIT, Error, shortened};

/// The media type of every error body.
const PROBLEM_JSON: &str = "application/problem+json";

#[derive(Serialize)]
struct Problem<'a> {
    #[serde(rename = "type")]
    kind: String,
    title: &'a str,
    status: u16,
    detail: String,
    #[serde(skip_serializing_if = "Option::is_none")]
    pointer: Option<&'a str>,
    /// `urn:x-request-id:<id>`: the request this occurrence belongs to.
    #[serde(skip_serializing_if = "Option::is_none")]
    instance: Option<String>,
}

impl IntoResponse for Error {
    fn into_response(self) -> Response {
        let status =
            StatusCode::from_u16(self.status()).unwrap_or(StatusCode::INTERNAL_SERVER_ERROR);
        // A detail or pointer that repeats a client's text (an unknown field
        // of megabytes) is cut.
        let pointer = self.pointer().map(|p| shortened(p, 4 * ECHO_LIMIT));
        let problem = Problem {
            kind: format!("tag:inbetween,2026:problem/{}", self.slug()),
            title: self.title(),
            status: self.status(),
            detail: shortened(&self.detail(), 4 * ECHO_LIMIT),
            pointer: pointer.as_deref(),
            instance: super::metrics::REQUEST_ID
                .try_with(|id| format!("urn:x-request-id:{id}"))
                .ok(),
        };
        let body = serde_json::to_vec(&problem).unwrap_or_default();
        let mut response = (status, body).into_response();
        let headers = response.headers_mut();
        headers.insert(header::CONTENT_TYPE, HeaderValue::from_static(PROBLEM_JSON));
        if matches!(self, Error::UnsupportedEncoding { .. }) {
            headers.insert(
                header::ACCEPT_ENCODING,
                HeaderValue::from_static(super::extract::BODY_ENCODINGS),
            );
        }
        if status == StatusCode::SERVICE_UNAVAILABLE {
            headers.insert(header::RETRY_AFTER, HeaderValue::from_static("1"));
        }
        // A body that stalled is given up: the connection closes after this
        // answer. (One refused for its size is read and thrown away
        // instead, see `extract`, so the connection can be kept.)
        if matches!(self, Error::BodyTimeout { .. }) {
            headers.insert(header::CONNECTION, HeaderValue::from_static("close"));
        }
        response
    }
}
