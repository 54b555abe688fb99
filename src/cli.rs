//! The service's engine on the command line: `inbetween sample [FILE]`
//! (and `coefficients`, `query`, `easing`, `camera-path`, `fit`, `animation`) reads the request
//! from FILE or standard input and writes the answer to standard output.
//!
//! The request is not served by a copy of the endpoints: it goes, in
//! process and without a socket, through the same application the server
//! runs ([`crate::http::router`]), with the same limits (the same flags), so
//! the bytes are the HTTP answer's. A refused request prints its
//! problem+json on standard error and exits 2; an I/O error (a file that
//! cannot be read or written) exits 1.

use std::io::{Read, Write};
use std::path::Path;
use std::process::ExitCode;

use axum::body::Body;
use axum::http::{HeaderValue, Method, Request, header};
use futures_util::StreamExt;
use tower::ServiceExt;

use crate::config::{Config, RequestArgs};
use crate::http::negotiate::Representation;
use crate::http::{AppState, router};

/// Exit status of a request the service refuses (its problem on stderr),
/// as of a usage error.
const REFUSED: u8 = 2;
/// Exit status of an I/O error.
const IO_FAILED: u8 = 1;

/// Runs the request of `args` against the endpoint at `path` and writes its
/// answer; the exit status says how it went.
pub async fn run(config: Config, path: &str, args: &RequestArgs) -> ExitCode {
    let accept = match accepted(args) {
        Ok(accept) => accept,
        Err(message) => return fail(REFUSED, &message),
    };
    let body = match read_request(args.file.as_deref(), config.max_body_bytes) {
        Ok(body) => body,
        Err(message) => return fail(IO_FAILED, &message),
    };
    let request = match build_request(path, accept, body) {
        Ok(request) => request,
        Err(message) => return fail(REFUSED, &message),
    };
    let Ok(response) = router(AppState::new(config)).oneshot(request).await;
    let ok = response.status().is_success();
    let body = response.into_body();
    if !ok {
        return refused(body).await;
    }
    match write_answer(body, args.output.as_deref()).await {
        Ok(()) => ExitCode::SUCCESS,
        Err(Failure::Io(message)) => fail(IO_FAILED, &message),
        Err(Failure::Cut(message)) => fail(REFUSED, &message),
    }
}

/// The `Accept` value asked for: `--format`'s media type, `--accept` as
/// given, or JSON.
fn accepted(args: &RequestArgs) -> Result<HeaderValue, String> {
    if let Some(format) = &args.format {
        return Representation::named(format)
            .map(|r| HeaderValue::from_static(r.media_type()))
            .ok_or_else(|| {
                format!(
                    "unknown --format {format:?}; the formats are json, csv, ndjson, f32, svg, gltf and glb"
                )
            });
    }
    match &args.accept {
        Some(accept) => HeaderValue::from_str(accept)
            .map_err(|_| format!("--accept {accept:?} is not a header value")),
        None => Ok(HeaderValue::from_static("application/json")),
    }
}

/// The request's bytes from `file` (`-` or none: standard input), at most
/// one byte past the body limit (the application refuses what passes it).
fn read_request(file: Option<&Path>, limit: usize) -> Result<Vec<u8>, String> {
    let cap = u64::try_from(limit).unwrap_or(u64::MAX).saturating_add(1);
    let mut body = Vec::new();
    let read = match file.filter(|p| *p != Path::new("-")) {
        None => std::io::stdin().lock().take(cap).read_to_end(&mut body),
        Some(p) => std::fs::File::open(p).and_then(|f| f.take(cap).read_to_end(&mut body)),
    };
    let shown = file.map_or("standard input".into(), |p| p.display().to_string());
    read.map_err(|e| format!("cannot read the request from {shown}: {e}"))?;
    Ok(body)
}

/// The POST the server would receive from a client asking for `accept`.
fn build_request(path: &str, accept: HeaderValue, body: Vec<u8>) -> Result<Request<Body>, String> {
    Request::builder()
        .method(Method::POST)
        .uri(path)
        .header(header::HOST, "localhost")
        .header(header::CONTENT_TYPE, "application/json")
        .header(header::ACCEPT, accept)
        .body(Body::from(body))
        .map_err(|e| format!("cannot make the request: {e}"))
}

/// A refused request: its problem+json (and a newline) on standard error.
async fn refused(body: Body) -> ExitCode {
    let problem = match axum::body::to_bytes(body, usize::MAX).await {
        Ok(bytes) => bytes,
        Err(e) => return fail(REFUSED, &format!("the request was refused: {e}")),
    };
    let mut err = std::io::stderr().lock();
    let _ = err.write_all(&problem).and_then(|()| err.write_all(b"\n"));
    ExitCode::from(REFUSED)
}

/// Why an answer was not written whole.
enum Failure {
    /// Writing it failed.
    Io(String),
    /// The service cut it (its time limit passed while it streamed).
    Cut(String),
}

/// Writes `body` to `output` (created once the answer has begun, removed
/// if it is not written whole) or to standard output, piece by piece as the
/// service streams it.
async fn write_answer(body: Body, output: Option<&Path>) -> Result<(), Failure> {
    let mut sink: Box<dyn Write> = match output {
        Some(path) => Box::new(std::io::BufWriter::new(
            std::fs::File::create(path).map_err(|e| {
                Failure::Io(format!(
                    "cannot write the answer to {}: {e}",
                    path.display()
                ))
            })?,
        )),
        None => Box::new(std::io::BufWriter::new(std::io::stdout().lock())),
    };
    let written = copy(body, &mut sink).await;
    if let (Err(_), Some(path)) = (&written, output) {
        let _ = std::fs::remove_file(path);
    }
    written
}

async fn copy(body: Body, sink: &mut dyn Write) -> Result<(), Failure> {
    let shown = |e: std::io::Error| Failure::Io(format!("cannot write the answer: {e}"));
    let mut pieces = body.into_data_stream();
    while let Some(piece) = pieces.next().await {
        let piece = piece.map_err(|e| Failure::Cut(format!("the answer was cut: {e}")))?;
        sink.write_all(&piece).map_err(shown)?;
    }
    sink.flush().map_err(shown)
}

/// A one-line message on standard error, and `status`.
fn fail(status: u8, message: &str) -> ExitCode {
    eprintln!("error: {message}");
    ExitCode::from(status)
}
