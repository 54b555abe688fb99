//! Route handlers. The computing ones parse, compute and serialise on the
//! blocking pool, so that a large request never stalls the async threads.

use axum::body::{Body, Bytes};
use axum::extract::State;
use axum::http::{HeaderMap, HeaderValue, Method, Uri, header};
use axum::response::{IntoResponse, Response};
use serde::Serialize;
use std::ops::Range;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Instant;

use tokio::sync::{mpsc, oneshot};

use super::AppState;
use super::extract::JsonBytes;
use super::represent::{self, Representation, negotiate};
use crate::api::{CoefficientsResponse, Rows, SampleResponse, parse};
use crate::compute::camera::{CameraCursors, CameraPlan};
use crate::compute::plan::Cursors;
use crate::compute::{self, Coefficients, SamplePlan, Sampled};
use crate::curve::Order;
use crate::error::Error;

/// The OpenAPI document, served byte for byte as it is in the repository.
pub const OPENAPI_YAML: &str = include_str!("../../openapi.yaml");

/// A body with its content type.
fn with_type(body: impl Into<axum::body::Body>, content_type: &'static str) -> Response {
    let mut response = Response::new(body.into());
    response
        .headers_mut()
        .insert(header::CONTENT_TYPE, HeaderValue::from_static(content_type));
    response
}

/// `value` as JSON bytes, serialised without an intermediate value tree,
/// into a buffer of `capacity` bytes to start with.
fn json_bytes<T: Serialize>(value: &T, capacity: usize) -> Result<Vec<u8>, Error> {
    let mut body = Vec::with_capacity(capacity);
    serde_json::to_writer(&mut body, value).map_err(|e| Error::Internal {
        detail: format!("could not serialise the response: {e}"),
    })?;
    Ok(body)
}

/// A JSON response.
fn json<T: Serialize>(value: &T) -> Result<Response, Error> {
    Ok(with_type(json_bytes(value, 256)?, "application/json"))
}

/// Runs `work` on the blocking pool.
async fn blocking<T: Send + 'static>(
    work: impl FnOnce() -> Result<T, Error> + Send + 'static,
) -> Result<T, Error> {
    tokio::task::spawn_blocking(work)
        .await
        .map_err(|e| Error::Internal {
            detail: format!("the computation failed: {e}"),
        })?
}

/// The JSON body of a sampled curve.
pub fn sample_json(s: &Sampled) -> Result<Vec<u8>, Error> {
    let set = &s.samples;
    let dim = set.dim;
    let rows = |data| Rows { data, dim };
    let response = SampleResponse {
        method: s.method,
        dimension: set.dim,
        domain: s.domain,
        count: set.len(),
        t: &set.t,
        values: rows(&set.values),
        derivatives: (!set.d1.is_empty()).then(|| rows(&set.d1)),
        second_derivatives: (!set.d2.is_empty()).then(|| rows(&set.d2)),
        arc_length: s.arc_length.map(|_| set.arc_length.as_slice()),
        length: s.arc_length,
        continuity: s.continuity.as_deref(),
    };
    // Numbers take about 20 bytes each; reserve once.
    json_bytes(&response, 64 + set.len() * (1 + 3 * set.dim) * 20)
}

/// `POST /v1/sample`, in the representation the `Accept` header picks.
pub async fn sample(
    State(state): State<AppState>,
    headers: HeaderMap,
    JsonBytes(body): JsonBytes,
) -> Result<Response, Error> {
    use Representation::*;
    let representation = negotiate(&headers, &[Json, Csv, Ndjson, Binary, Svg])?;
    let limits = state.config.limits();
    let deadline = state.deadline();
    match representation {
        Json => {
            let body = blocking(move || {
                let req = parse::from_slice_limited(&body, limits.max_keyframes)?;
                sample_json(&compute::sample(req, &limits, deadline)?)
            })
            .await?;
            Ok(with_type(body, "application/json"))
        }
        Svg => {
            let body = blocking(move || {
                let plan = SamplePlan::new(
                    parse::from_slice_limited(&body, limits.max_keyframes)?,
                    &limits,
                    deadline,
                )?;
                let dim = plan.curve.dimension();
                if dim != 2 {
                    return Err(Error::NotAcceptable {
                        detail: format!(
                            "image/svg+xml draws 2-D curves; this one has dimension {dim}"
                        ),
                    });
                }
                let keys = plan.keys.clone();
                represent::svg(&plan.run()?.samples.values, &keys)
            })
            .await?;
            Ok(with_type(body, Svg.content_type()))
        }
        streamed => {
            stream_rows(&state, streamed, move |limits, deadline| {
                let req = parse::from_slice_limited(&body, limits.max_keyframes)?;
                Ok(SampleRows {
                    plan: SamplePlan::new(req, limits, deadline)?,
                    cursors: Cursors::default(),
                })
            })
            .await
        }
    }
}

/// Samples per streamed chunk.
const CHUNK: usize = 4096;
/// Chunks buffered between the computation and the connection.
const CHUNKS_IN_FLIGHT: usize = 4;

/// Something that writes the rows of a streamed answer, chunk by chunk.
trait RowSource: Send + 'static {
    /// Number of rows.
    fn count(&self) -> usize;
    /// Numbers per row after t (the `x-dimension` header).
    fn dimension(&self) -> usize;
    /// The names of the columns of a row in `representation` (the CSV
    /// header row; the `x-columns` header of binary rows).
    fn columns(&self, representation: Representation) -> String;
    /// Appends rows `range` in `representation` to `out`.
    fn write(
        &mut self,
        range: Range<usize>,
        deadline: Instant,
        representation: Representation,
        out: &mut Vec<u8>,
    ) -> Result<(), Error>;
}

/// The rows of `/v1/sample`.
struct SampleRows {
    plan: SamplePlan,
    cursors: Cursors,
}

impl RowSource for SampleRows {
    fn count(&self) -> usize {
        self.plan.len()
    }

    fn dimension(&self) -> usize {
        self.plan.curve.dimension()
    }

    fn columns(&self, _: Representation) -> String {
        let order = self.plan.order;
        represent::sample_columns(
            self.dimension(),
            order >= Order::First,
            order == Order::Second,
            self.plan.has_arc_length(),
        )
    }

    fn write(
        &mut self,
        range: Range<usize>,
        deadline: Instant,
        representation: Representation,
        out: &mut Vec<u8>,
    ) -> Result<(), Error> {
        let set = self.plan.chunk(range, &mut self.cursors, deadline)?;
        match representation {
            Representation::Csv => represent::csv_rows(&set, out),
            Representation::Ndjson => represent::ndjson_rows(&set, out),
            _ => represent::binary_rows(&set, out),
        }
        Ok(())
    }
}

/// The frames of `/v1/camera-path`.
struct CameraRows {
    plan: CameraPlan,
    cursors: CameraCursors,
}

impl RowSource for CameraRows {
    fn count(&self) -> usize {
        self.plan.len()
    }

    fn dimension(&self) -> usize {
        represent::CAMERA_BINARY_DIMENSION
    }

    fn columns(&self, representation: Representation) -> String {
        match representation {
            Representation::Binary => represent::CAMERA_BINARY_COLUMNS,
            _ => represent::CAMERA_CSV_COLUMNS,
        }
        .to_string()
    }

    fn write(
        &mut self,
        range: Range<usize>,
        deadline: Instant,
        representation: Representation,
        out: &mut Vec<u8>,
    ) -> Result<(), Error> {
        for frame in self.plan.chunk(range, &mut self.cursors, deadline)? {
            represent::camera_row(&frame, representation, out);
        }
        Ok(())
    }
}

/// Streams CSV, NDJSON or binary rows: the first chunk is computed before
/// the answer starts (so its errors are still problems), the rest while the
/// connection drains, with at most a few chunks in memory. The time limit
/// counts computing only, not waiting for a slow reader; a reader that takes
/// no chunk for a whole time limit is dropped. Each stream holds a place of
/// the stream limit (the concurrency limit) until it ends. An error after the
/// first chunk ends the stream (with a last `{"error": ...}` line in NDJSON).
async fn stream_rows<R: RowSource>(
    state: &AppState,
    representation: Representation,
    build: impl FnOnce(&compute::Limits, compute::Deadline) -> Result<R, Error> + Send + 'static,
) -> Result<Response, Error> {
    let permit = state
        .streams
        .clone()
        .try_acquire_owned()
        .map_err(|_| Error::Overloaded)?;
    let limits = state.config.limits();
    let deadline = state.deadline();
    let limit = state.config.request_timeout();
    let runtime = tokio::runtime::Handle::current();
    let (head_tx, head_rx) = oneshot::channel::<Result<(usize, usize, String), Error>>();
    let (tx, rx) = mpsc::channel::<Result<Bytes, std::io::Error>>(CHUNKS_IN_FLIGHT);
    let finished = Arc::new(AtomicBool::new(false));
    let done = finished.clone();
    tokio::task::spawn_blocking(move || {
        let _permit = permit;
        let started = Instant::now();
        let mut source = match build(&limits, deadline) {
            Ok(source) => source,
            Err(e) => {
                let _ = head_tx.send(Err(e));
                return;
            }
        };
        let count = source.count();
        let columns = source.columns(representation);
        let mut out = Vec::new();
        if representation == Representation::Csv {
            out.extend_from_slice(columns.as_bytes());
            out.extend_from_slice(b"\r\n");
        }
        if let Err(e) = source.write(0..count.min(CHUNK), deadline.at, representation, &mut out) {
            let _ = head_tx.send(Err(e));
            return;
        }
        let _ = head_tx.send(Ok((count, source.dimension(), columns)));
        // Computing time so far; waiting for the reader does not count.
        let mut computing = started.elapsed();
        let send = |item| {
            runtime
                .block_on(tokio::time::timeout(limit, tx.send(item)))
                .is_ok_and(|sent| sent.is_ok())
        };
        if !send(Ok(Bytes::from(out))) {
            return;
        }
        for start in (CHUNK..count).step_by(CHUNK) {
            let began = Instant::now();
            let chunk_deadline = began + limit.saturating_sub(computing);
            let mut out = Vec::with_capacity(CHUNK * 64);
            let item = match source.write(
                start..(start + CHUNK).min(count),
                chunk_deadline,
                representation,
                &mut out,
            ) {
                Ok(()) => Ok(Bytes::from(out)),
                Err(e) if representation == Representation::Ndjson => {
                    let line = serde_json::json!({"error": {"status": e.status(), "title": e.title(), "detail": e.detail(), "pointer": e.pointer()}});
                    // The error line is the stream's honest end.
                    if send(Ok(Bytes::from(format!("{line}\n")))) {
                        done.store(true, Ordering::Release);
                    }
                    return;
                }
                Err(e) => Err(std::io::Error::other(e.to_string())),
            };
            computing += began.elapsed();
            let failed = item.is_err();
            if !send(item) || failed {
                return;
            }
        }
        done.store(true, Ordering::Release);
    });
    let (count, dimension, columns) = head_rx.await.map_err(|_| Error::Internal {
        detail: "the computation stopped before it began".into(),
    })??;
    // poll_fn keeps answering None once the channel is done (the body may be
    // polled again after its end). A channel that closes before the producer
    // said it was done (a dropped reader timed out, or a panic) ends the body
    // with an error, so the connection is cut rather than the answer looking
    // complete.
    let mut rx = rx;
    let mut aborted = false;
    let stream = futures_util::stream::poll_fn(move |cx| match rx.poll_recv(cx) {
        std::task::Poll::Ready(None) if !aborted && !finished.load(Ordering::Acquire) => {
            aborted = true;
            std::task::Poll::Ready(Some(Err(std::io::Error::other("the stream was cut short"))))
        }
        other => other,
    });
    let mut response = Response::new(Body::from_stream(stream));
    let h = response.headers_mut();
    h.insert(
        header::CONTENT_TYPE,
        HeaderValue::from_static(representation.content_type()),
    );
    h.insert("x-count", HeaderValue::from(count));
    h.insert("x-dimension", HeaderValue::from(dimension));
    if representation == Representation::Binary
        && let Ok(v) = HeaderValue::from_str(&columns)
    {
        h.insert("x-columns", v);
    }
    Ok(response)
}

/// `POST /v1/coefficients`.
pub async fn coefficients(
    State(state): State<AppState>,
    JsonBytes(body): JsonBytes,
) -> Result<Response, Error> {
    let limits = state.config.limits();
    let body = blocking(move || {
        let req = parse::from_slice_limited(&body, limits.max_keyframes)?;
        let Coefficients {
            method,
            dimension,
            variable,
            bernstein,
            segments,
            continuity,
        } = compute::coefficients(req, &limits)?;
        let response = CoefficientsResponse {
            method,
            dimension,
            variable,
            order: if bernstein {
                "control_points"
            } else {
                "descending"
            },
            segments,
            continuity,
        };
        json_bytes(&response, 256 + response.segments.len() * 128)
    })
    .await?;
    Ok(with_type(body, "application/json"))
}

/// `POST /v1/easing`.
pub async fn easing(
    State(state): State<AppState>,
    JsonBytes(body): JsonBytes,
) -> Result<Response, Error> {
    let limits = state.config.limits();
    let body = blocking(move || {
        let req: crate::api::EasingRequest =
            parse::from_slice_limited(&body, limits.max_keyframes)?;
        let (x, y) = compute::timing::easing_samples(&req, &limits)?;
        let response = crate::api::EasingResponse {
            easing: &req.easing.0,
            x: &x,
            y: &y,
        };
        json_bytes(&response, 64 + x.len() * 40)
    })
    .await?;
    Ok(with_type(body, "application/json"))
}

/// `POST /v1/camera-path`, as JSON, or streamed CSV, NDJSON or f32 rows.
pub async fn camera_path(
    State(state): State<AppState>,
    headers: HeaderMap,
    JsonBytes(body): JsonBytes,
) -> Result<Response, Error> {
    use Representation::*;
    let representation = negotiate(&headers, &[Json, Csv, Ndjson, Binary])?;
    if representation != Json {
        return stream_rows(&state, representation, move |limits, deadline| {
            let req = parse::from_slice_limited(&body, limits.max_keyframes)?;
            Ok(CameraRows {
                plan: CameraPlan::new(req, limits, deadline)?,
                cursors: CameraCursors::default(),
            })
        })
        .await;
    }
    let limits = state.config.limits();
    let deadline = state.deadline();
    let body = blocking(move || {
        let req = parse::from_slice_limited(&body, limits.max_keyframes)?;
        let path = compute::camera::camera_path(req, &limits, deadline)?;
        let response = crate::api::CameraResponse {
            fps: path.fps,
            count: path.frames.len(),
            frames: path.frames,
        };
        json_bytes(&response, 64 + response.count * 200)
    })
    .await?;
    Ok(with_type(body, "application/json"))
}

/// `GET /`: the playground page, self-contained.
pub async fn playground() -> Response {
    with_type(PLAYGROUND_HTML, "text/html; charset=utf-8")
}

/// The playground page (HTML, CSS and script in one file, no external assets).
pub const PLAYGROUND_HTML: &str = include_str!("playground.html");

/// `GET /v1/methods`.
pub async fn methods() -> Result<Response, Error> {
    json(&crate::method::catalogue::catalogue())
}

/// `GET /healthz`.
pub async fn healthz() -> Response {
    with_type(r#"{"status":"ok"}"#, "application/json")
}

/// `GET /openapi.yaml`.
pub async fn openapi() -> Response {
    with_type(OPENAPI_YAML, "application/yaml")
}

/// `GET /metrics`.
pub async fn metrics(State(state): State<AppState>) -> Response {
    with_type(
        state.metrics.render(),
        "text/plain; version=0.0.4; charset=utf-8",
    )
}

/// Any path that is not a route.
pub async fn not_found(uri: Uri) -> Response {
    Error::NotFound {
        path: uri.path().to_string(),
    }
    .into_response()
}

/// A route asked with a verb it does not serve.
pub async fn method_not_allowed(method: Method, uri: Uri) -> Response {
    Error::MethodNotAllowed {
        method: method.to_string(),
        path: uri.path().to_string(),
    }
    .into_response()
}
