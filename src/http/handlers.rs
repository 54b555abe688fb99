//! Route handlers. A computing request takes a compute slot once its body
//! has been read, is charged to the memory budget before its answer is
//! computed, and is parsed, computed and written on the blocking pool (see
//! `stream`), so that a large request never stalls the async threads.

use axum::extract::State;
use axum::http::{HeaderMap, HeaderName, HeaderValue, Method, Uri, header};
use axum::response::{IntoResponse, Response};
use serde::Serialize;
use std::sync::{Arc, OnceLock};
use std::time::Instant;

use super::AppState;
use super::admission;
use super::encode;
use super::extract::JsonBytes;
use super::negotiate::{Representation, negotiate};
use super::pieces;
use super::stream::{self, Head, Hold, Pieces};
use super::validators::Fixed;
use crate::api::{
    CameraRequest, CoefficientsRequest, CoefficientsResponse, Parameterization, QueryRequest,
    QueryResponse, Rows, SampleRequest, SampleResponse, parse, position,
};
use crate::compute::camera::{CameraCursors, CameraPlan};
use crate::compute::gltf;
use crate::compute::sample::Cursors;
use crate::compute::{self, Coefficients, SamplePlan, Sampled};
use crate::curve::Order;
use crate::curve::sampling::Extrapolate;
use crate::error::Error;
use crate::limits::{Deadline, Limits};

/// The OpenAPI document, served byte for byte as it is in the repository.
const OPENAPI_YAML: &str = include_str!("../../openapi.yaml");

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

/// The JSON document of a sampled curve, built whole in memory: the
/// reference the streamed writer ([`pieces::SampleJson`]) matches byte for
/// byte.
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
        time: (!set.time.is_empty()).then_some(set.time.as_slice()),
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

/// What a request's parsing and curve may take besides its answer, per
/// byte of body (the parsed keys, their arrays, the curve's pieces).
const MEMORY_PER_BODY_BYTE: usize = 8;
/// What a streamed answer of `whole` bytes in pieces of `piece` bytes
/// holds at once: the first pieces, the pieces in flight, one being
/// written, one being sent.
fn stream_buffer(whole: usize, piece: usize) -> usize {
    whole.min(stream::FIRST_PIECES + (stream::PIECES_IN_FLIGHT + 2) * piece)
}

/// Takes a compute slot for a request whose body has been read, and charges
/// its parsing to the memory budget.
async fn admit(
    state: &AppState,
    body: &[u8],
    mut charges: Vec<admission::Charge>,
    deadline: Deadline,
) -> Result<Hold, Error> {
    let slot = state.admission.slot(deadline.at).await?;
    let needs = body.len().saturating_mul(MEMORY_PER_BODY_BYTE);
    let memory = state.admission.memory();
    // The budget's own refusal speaks of an answer's samples; this is the
    // request's own size.
    charges.push(memory.charge(needs).map_err(|e| match e {
        Error::TooLarge { .. } => Error::TooLarge {
            detail: format!(
                "a body of {} MiB needs about {} MiB of the server's memory budget of {} MiB to be read and computed; send less, or raise --memory-budget-bytes",
                mib(body.len()),
                mib(needs),
                mib(memory.limit())
            ),
            pointer: None,
        },
        other => other,
    })?);
    Ok(Hold { slot, charges })
}

/// Answers `build`'s pieces (see [`stream::answer`]); `build` runs on the
/// blocking pool and may charge the memory budget for its answer.
async fn respond<P: Pieces>(
    state: &AppState,
    hold: Hold,
    deadline: Deadline,
    build: impl FnOnce(&MemoryBudgetRef) -> Result<(Head, P), Error> + Send + 'static,
) -> Result<Response, Error> {
    let memory = state.admission.memory().clone();
    let charges = Arc::new(std::sync::Mutex::new(Vec::new()));
    let kept = charges.clone();
    stream::answer(
        hold,
        deadline.at,
        state.config.request_timeout(),
        move || {
            let budget = MemoryBudgetRef {
                memory,
                charges: kept,
            };
            build(&budget)
        },
    )
    .await
}

/// Admits a JSON body, then on the blocking pool parses it as a `T` (its
/// keyframe lists cut off at the limit while read) and builds the answer
/// with `build` from the request, the limits, the deadline and the memory
/// budget: an endpoint's whole path through the HTTP face.
async fn serve<T, P>(
    state: &AppState,
    body: JsonBytes,
    keyframes: Keyframes,
    build: impl FnOnce(T, Limits, Deadline, &MemoryBudgetRef) -> Result<(Head, P), Error>
    + Send
    + 'static,
) -> Result<Response, Error>
where
    T: serde::de::DeserializeOwned,
    P: Pieces,
{
    let parse = move |body: &[u8], max_keyframes| parse_request(body, max_keyframes, keyframes);
    serve_read(state, body, parse, build).await
}

/// [`serve`] with the body read by `read` (given the keyframe limit).
async fn serve_read<T, P>(
    state: &AppState,
    JsonBytes(body, body_charges): JsonBytes,
    read: impl FnOnce(&[u8], usize) -> Result<T, Error> + Send + 'static,
    build: impl FnOnce(T, Limits, Deadline, &MemoryBudgetRef) -> Result<(Head, P), Error>
    + Send
    + 'static,
) -> Result<Response, Error>
where
    P: Pieces,
{
    let deadline = state.deadline();
    let hold = admit(state, &body, body_charges, deadline).await?;
    let limits = state.config.limits();
    respond(state, hold, deadline, move |memory| {
        let req = read(&body, limits.max_keyframes)?;
        build(req, limits, deadline, memory).map_err(|e| position::in_body(e, &body))
    })
    .await
}

/// What a request's keyframes are.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Keyframes {
    /// A curve's: their fields depend on the method.
    Curve,
    /// Of another kind (camera keys), or none.
    Other,
}

/// Parses a request body; a curve's unknown keyframe field is named
/// against its method's fields.
fn parse_request<T: serde::de::DeserializeOwned>(
    body: &[u8],
    max_keyframes: usize,
    keyframes: Keyframes,
) -> Result<T, Error> {
    match keyframes {
        Keyframes::Curve => parse::from_slice_limited(body, max_keyframes)
            .map_err(|e| compute::in_the_methods_terms(e, body)),
        Keyframes::Other => parse::from_slice_limited(body, max_keyframes),
    }
}

/// The memory budget as a build sees it: charges it makes live as long as
/// the answer.
struct MemoryBudgetRef {
    memory: Arc<admission::MemoryBudget>,
    charges: Arc<std::sync::Mutex<Vec<admission::Charge>>>,
}

impl MemoryBudgetRef {
    fn new(memory: Arc<admission::MemoryBudget>) -> Self {
        Self {
            memory,
            charges: Arc::new(std::sync::Mutex::new(Vec::new())),
        }
    }

    /// Takes over the charges `other` made.
    fn adopt(&self, other: MemoryBudgetRef) {
        let mut theirs = other.charges.lock().unwrap_or_else(|e| e.into_inner());
        self.charges
            .lock()
            .unwrap_or_else(|e| e.into_inner())
            .append(&mut theirs);
    }

    /// Charges `bytes` for the rest of the answer (503 over the budget).
    fn charge(&self, bytes: usize) -> Result<(), Error> {
        let charge = self.memory.charge(bytes)?;
        self.charges
            .lock()
            .unwrap_or_else(|e| e.into_inner())
            .push(charge);
        Ok(())
    }
}

/// An answer already written whole.
struct Whole(Option<Vec<u8>>);

/// The head and body of an answer written whole.
fn written_whole(content_type: &'static str, bytes: Vec<u8>) -> (Head, Whole) {
    (
        Head {
            content_type,
            extra: Vec::new(),
        },
        Whole(Some(bytes)),
    )
}

/// A glTF asset as the answer `representation` asks for (`.glb` or
/// `.gltf`).
fn gltf_answer(asset: gltf::GltfAsset, representation: Representation) -> (Head, Whole) {
    let bytes = if representation == Representation::Glb {
        asset.to_glb()
    } else {
        asset.to_gltf()
    };
    written_whole(representation.content_type(), bytes)
}

impl Pieces for Whole {
    fn next(&mut self, _: Instant, out: &mut Vec<u8>) -> Result<bool, Error> {
        if let Some(mut bytes) = self.0.take() {
            // Handed over, not copied, into an empty buffer (a large answer's
            // copy measured 7% of /v1/animation's clip of 100 tracks).
            if out.is_empty() {
                *out = bytes;
            } else {
                out.append(&mut bytes);
            }
        }
        Ok(false)
    }
}

/// Header `name: value` of an answer.
fn extra(name: &'static str, value: impl ToString) -> Option<(HeaderName, HeaderValue)> {
    HeaderValue::from_str(&value.to_string())
        .ok()
        .map(|v| (HeaderName::from_static(name), v))
}

/// Bytes a row of `numbers` numbers takes in `representation`, about.
fn row_bytes(representation: Representation, numbers: usize) -> usize {
    match representation {
        Representation::Binary => 4 * numbers,
        _ => 24 * numbers + 16,
    }
}

/// The work and size of an answer, known once it is planned.
struct Estimate {
    work: f64,
    bytes: usize,
}

/// Bodies up to this size are parsed on the async worker, without a trip to
/// the blocking pool (the trip costs more than parsing them).
const INLINE_BODY: usize = 16 * 1024;
/// Answers up to this much work are written on the async worker too: about
/// a hundred microseconds, short enough not to delay other connections.
const INLINE_WORK: f64 = 3e5;

/// The answer of `/v1/sample` in `representation`, planned and charged.
///
/// Also says how much work writing it takes (in the units of
/// `Curve::cost`) and how many bytes it has.
fn sample_pieces(
    req: SampleRequest,
    representation: Representation,
    limits: &Limits,
    deadline: Deadline,
    memory: &MemoryBudgetRef,
) -> Result<(Head, Box<dyn Pieces>, Estimate), Error> {
    let plan = SamplePlan::new(req, limits, deadline)?;
    let n = plan.len();
    let dim = plan.curve.dimension();
    let order = plan.order;
    let arc = plan.has_arc_length();
    let retimed = plan.retimed();
    let numbers = 1 + usize::from(retimed) + dim * (1 + order as usize) + usize::from(arc);
    let row = row_bytes(representation, numbers);
    let whole = n.saturating_mul(row);
    let estimate = Estimate {
        // The JSON document evaluates once per column; formatting a number
        // costs about as much as a few dozen multiply-adds.
        work: n as f64
            * (plan.curve.cost() * (1.0 + order as usize as f64) + 40.0 * numbers as f64),
        bytes: whole,
    };
    match representation {
        Representation::Json => {
            memory.charge(
                n.saturating_mul(pieces::SampleJson::BYTES_PER_SAMPLE)
                    + stream_buffer(whole, pieces::SampleJson::CHUNK * 24 * dim),
            )?;
            Ok((
                Head {
                    content_type: "application/json",
                    extra: Vec::new(),
                },
                Box::new(pieces::SampleJson::new(plan)),
                estimate,
            ))
        }
        Representation::Gltf | Representation::Glb => {
            if dim != 3 {
                return Err(Error::NotAcceptable {
                    detail: format!(
                        "{} animates a node's translation: 3-D curves; this one has dimension {dim}",
                        representation.media_type()
                    ),
                });
            }
            // Built whole: the samples (or keys), their f32 copy, base64.
            memory.charge(n.saturating_mul(8 * numbers + 64))?;
            let (head, body) =
                gltf_answer(compute::sample::gltf::sample_asset(&plan)?, representation);
            Ok((head, Box::new(body), estimate))
        }
        Representation::Svg => {
            if dim != 2 {
                return Err(Error::NotAcceptable {
                    detail: format!("image/svg+xml draws 2-D curves; this one has dimension {dim}"),
                });
            }
            // Drawn whole: the samples, their path, the keys.
            memory.charge(n.saturating_mul(8 * numbers + 24 * 2))?;
            let keys = plan.keys.clone();
            let svg = encode::svg(&plan.run()?.samples.values, &keys)?;
            let (head, body) = written_whole(Representation::Svg.content_type(), svg);
            Ok((head, Box::new(body), estimate))
        }
        streamed => {
            memory.charge(stream_buffer(whole, pieces::CHUNK * row))?;
            let columns = encode::sample_columns(
                dim,
                retimed,
                order >= Order::First,
                order == Order::Second,
                arc,
            );
            let mut extra_headers: Vec<_> = [extra("x-count", n), extra("x-dimension", dim)]
                .into_iter()
                .flatten()
                .collect();
            let mut prefix = Vec::new();
            match streamed {
                Representation::Csv => {
                    prefix.extend_from_slice(columns.as_bytes());
                    prefix.extend_from_slice(b"\r\n");
                }
                Representation::Binary => extra_headers.extend(extra("x-columns", &columns)),
                _ => {}
            }
            let rows = pieces::SampleRows {
                plan,
                cursors: Cursors::default(),
            };
            Ok((
                Head {
                    content_type: streamed.content_type(),
                    extra: extra_headers,
                },
                Box::new(pieces::RowPieces::new(rows, streamed, prefix, b"")),
                estimate,
            ))
        }
    }
}

impl Pieces for Box<dyn Pieces> {
    fn next(&mut self, deadline: Instant, out: &mut Vec<u8>) -> Result<bool, Error> {
        (**self).next(deadline, out)
    }

    fn error_line(&self, error: &Error) -> Option<Vec<u8>> {
        (**self).error_line(error)
    }
}

/// `POST /v1/sample`, in the representation the `Accept` header picks.
pub async fn sample(
    State(state): State<AppState>,
    headers: HeaderMap,
    JsonBytes(body, body_charges): JsonBytes,
) -> Result<Response, Error> {
    use Representation::*;
    let representation = negotiate(&headers, &[Json, Csv, Ndjson, Binary, Svg, Gltf, Glb])?;
    let deadline = state.deadline();
    let hold = admit(&state, &body, body_charges, deadline).await?;
    let limits = state.config.limits();
    if body.len() > INLINE_BODY || matches!(representation, Svg | Gltf | Glb) {
        return respond(&state, hold, deadline, move |memory| {
            let req = parse_request(&body, limits.max_keyframes, Keyframes::Curve)?;
            sample_pieces(req, representation, &limits, deadline, memory)
                .map(|(h, p, _)| (h, p))
                .map_err(|e| position::in_body(e, &body))
        })
        .await;
    }
    // A small request is parsed here; if it is cheap as well (no arc-length
    // table, little to evaluate and write), it is answered here too.
    let req: SampleRequest = parse_request(&body, limits.max_keyframes, Keyframes::Curve)?;
    if req.parameterization == Parameterization::ArcLength || req.include_arc_length {
        return respond(&state, hold, deadline, move |memory| {
            sample_pieces(req, representation, &limits, deadline, memory)
                .map(|(h, p, _)| (h, p))
                .map_err(|e| position::in_body(e, &body))
        })
        .await;
    }
    let memory = MemoryBudgetRef::new(state.admission.memory().clone());
    let (head, mut pieces, estimate) =
        sample_pieces(req, representation, &limits, deadline, &memory)
            .map_err(|e| position::in_body(e, &body))?;
    if estimate.work > INLINE_WORK {
        return respond(&state, hold, deadline, move |kept| {
            kept.adopt(memory);
            Ok((head, pieces))
        })
        .await;
    }
    let mut out = Vec::with_capacity(estimate.bytes + 256);
    while pieces.next(deadline.at, &mut out)? {}
    drop(hold);
    Ok(stream::whole(head, out))
}

/// `POST /v1/coefficients`.
pub async fn coefficients(
    State(state): State<AppState>,
    headers: HeaderMap,
    body: JsonBytes,
) -> Result<Response, Error> {
    negotiate(&headers, &[Representation::Json])?;
    serve(
        &state,
        body,
        Keyframes::Curve,
        |req: CoefficientsRequest, limits, _, _| {
            let Coefficients {
                method,
                dimension,
                variable,
                bernstein,
                segments,
                continuity,
                warnings,
                extrapolate,
                jumps,
                end_slopes,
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
                warnings,
                extrapolate: (extrapolate != Extrapolate::Clamp).then_some(extrapolate),
                jumps,
                end_slopes,
            };
            let bytes = json_bytes(&response, 256 + response.segments.len() * 128)?;
            Ok(written_whole("application/json", bytes))
        },
    )
    .await
}

/// `POST /v1/query`: every answer computed, then written whole (and
/// charged to the memory budget as it stands).
pub async fn query(
    State(state): State<AppState>,
    headers: HeaderMap,
    body: JsonBytes,
) -> Result<Response, Error> {
    negotiate(&headers, &[Representation::Json])?;
    serve(
        &state,
        body,
        Keyframes::Curve,
        |req: QueryRequest, limits, deadline, memory| {
            let queried = compute::query::query(&req, &limits, deadline)?;
            let response = QueryResponse {
                method: queried.method,
                dimension: queried.dimension,
                domain: queried.domain,
                answers: &queried.answers,
            };
            let bytes = json_bytes(&response, 256)?;
            memory.charge(bytes.len())?;
            Ok(written_whole("application/json", bytes))
        },
    )
    .await
}

/// `POST /v1/fit`: the keys found, measured, then written whole (and
/// charged to the memory budget: the points' work arrays first, the
/// answer's bytes after).
pub async fn fit(
    State(state): State<AppState>,
    headers: HeaderMap,
    body: JsonBytes,
) -> Result<Response, Error> {
    negotiate(&headers, &[Representation::Json])?;
    serve(
        &state,
        body,
        Keyframes::Other,
        |req: crate::api::FitRequest, limits, deadline, memory| {
            // Times, values, errors and a curve's samples per point, and
            // the smoothing spline's bands.
            let per_point = FIT_BYTES_PER_POINT
                + if req.smoothing.is_some() { SMOOTHING_BYTES_PER_POINT } else { 0 };
            let needs = req.points.len().saturating_mul(per_point);
            memory.charge(needs).map_err(|e| match e {
                Error::TooLarge { .. } => Error::TooLarge {
                    detail: format!(
                        "fitting {} points needs about {} MiB, more than the server's memory budget allows; send fewer points",
                        req.points.len(),
                        mib(needs)
                    ),
                    pointer: Some("/points".into()),
                },
                other => other,
            })?;
            let fitted = compute::fit::fit(&req, &limits, deadline)?;
            let response = crate::api::FitResponse {
                method: fitted.method,
                params: &fitted.params,
                dimension: fitted.dimension,
                keyframes: &fitted.keyframes,
                keys: fitted.keyframes.len(),
                points: fitted.points,
                error: fitted.error,
                max_error: fitted.max_error,
                max_error_index: fitted.max_error_index,
                rms_error: fitted.rms_error,
                tolerance_met: fitted.tolerance_met,
                smoothing: fitted.smoothing.as_ref(),
            };
            let bytes = json_bytes(&response, 256 + fitted.keyframes.len() * 96)?;
            memory.charge(bytes.len())?;
            Ok(written_whole("application/json", bytes))
        },
    )
    .await
}

/// What a fit holds per point while it works: the point's time and value,
/// its error, a candidate curve's sample, and a key's keyframe at most.
const FIT_BYTES_PER_POINT: usize = 8 + 32 + 8 + 64 + 200;
/// What smoothing adds per point: its collocation and penalty rows, two
/// bands and a factor, the inverse band, and the smoothed points.
const SMOOTHING_BYTES_PER_POINT: usize = 5 * 8 * 2 + 4 * 8 * 4 + 8 * 4 + 48;

/// `bytes` in MiB, to a tenth.
fn mib(bytes: usize) -> String {
    format!("{:.1}", bytes as f64 / (1u64 << 20) as f64)
}

/// `POST /v1/easing`.
pub async fn easing(
    State(state): State<AppState>,
    headers: HeaderMap,
    body: JsonBytes,
) -> Result<Response, Error> {
    negotiate(&headers, &[Representation::Json])?;
    serve(
        &state,
        body,
        Keyframes::Other,
        |req: crate::api::EasingRequest, limits, _, memory| {
            // The request's shape is checked before its size is charged.
            req.easing.easing("/easing")?;
            let count = req.count.unwrap_or(compute::easing::DEFAULT_EASING_COUNT) as usize;
            memory.charge(count.min(limits.max_samples).saturating_mul(64))?;
            let (x, y) = compute::easing::easing_samples(&req, &limits)?;
            let response = crate::api::EasingResponse {
                easing: &req.easing.0,
                x: &x,
                y: &y,
            };
            let bytes = json_bytes(&response, 64 + x.len() * 40)?;
            Ok(written_whole("application/json", bytes))
        },
    )
    .await
}

/// `POST /v1/camera-path`, as JSON, CSV, NDJSON or f32 rows.
pub async fn camera_path(
    State(state): State<AppState>,
    headers: HeaderMap,
    body: JsonBytes,
) -> Result<Response, Error> {
    use Representation::*;
    let representation = negotiate(&headers, &[Json, Csv, Ndjson, Binary, Gltf, Glb])?;
    serve(
        &state,
        body,
        Keyframes::Other,
        move |req: CameraRequest, limits, deadline, memory| {
            let plan = CameraPlan::new(req, &limits, deadline)?;
            let n = plan.len();
            if matches!(representation, Gltf | Glb) {
                // Built whole: the frames, their f32 copy, base64.
                memory.charge(n.saturating_mul(512))?;
                let asset = compute::camera::gltf::camera_asset(&plan, deadline.at)?;
                let (head, body) = gltf_answer(asset, representation);
                return Ok((head, Box::new(body) as Box<dyn Pieces>));
            }
            let retimed = plan.retimed();
            let numbers = 15 + usize::from(retimed);
            let row = row_bytes(representation, numbers);
            memory.charge(stream_buffer(n.saturating_mul(row), pieces::CHUNK * row))?;
            let (prefix, suffix, extra_headers) = match representation {
                Json => {
                    let mut prefix = b"{\"fps\":".to_vec();
                    encode::number(&mut prefix, plan.fps);
                    prefix.extend_from_slice(format!(",\"count\":{n},").as_bytes());
                    if let Some(twist) = plan.twist_at_seam() {
                        prefix.extend_from_slice(b"\"twist_at_seam\":");
                        encode::number(&mut prefix, twist);
                        prefix.push(b',');
                    }
                    prefix.extend_from_slice(b"\"frames\":[");
                    (prefix, &b"]}"[..], Vec::new())
                }
                Csv => {
                    let mut prefix = encode::camera_csv_columns(retimed).as_bytes().to_vec();
                    prefix.extend_from_slice(b"\r\n");
                    (prefix, &b""[..], Vec::new())
                }
                Binary => (
                    Vec::new(),
                    &b""[..],
                    [
                        extra("x-columns", encode::camera_binary_columns(retimed)),
                        extra("x-dimension", encode::camera_binary_dimension(retimed)),
                    ]
                    .into_iter()
                    .flatten()
                    .collect(),
                ),
                _ => (Vec::new(), &b""[..], Vec::new()),
            };
            let mut extra_headers: Vec<_> = extra_headers;
            if representation != Json {
                extra_headers.extend(extra("x-count", n));
            }
            if let Some(twist) = plan.twist_at_seam() {
                extra_headers.extend(extra("x-twist-at-seam", twist));
            }
            let rows = pieces::CameraRows {
                plan,
                cursors: CameraCursors::default(),
            };
            Ok((
                Head {
                    content_type: representation.content_type(),
                    extra: extra_headers,
                },
                Box::new(pieces::RowPieces::new(rows, representation, prefix, suffix))
                    as Box<dyn Pieces>,
            ))
        },
    )
    .await
}

/// `POST /v1/animation`, as JSON (three.js's clip), CSV or glTF: every
/// track on the clock, written whole once the answer's size is charged
/// (the numbers, held as f64 and as text).
pub async fn animation(
    State(state): State<AppState>,
    headers: HeaderMap,
    body: JsonBytes,
) -> Result<Response, Error> {
    use Representation::*;
    let representation = negotiate(&headers, &[Json, Csv, Gltf, Glb])?;
    serve_read(
        &state,
        body,
        compute::clip::read_request,
        move |req, limits, deadline, memory| {
            let plan = compute::clip::ClipPlan::new(req, &limits, deadline)?;
            let needs = plan.numbers().saturating_mul(8 + encode::NUMBER_BYTES);
            memory.charge(needs).map_err(|e| match e {
                Error::TooLarge { .. } => Error::TooLarge {
                    detail: format!(
                        "{} samples on each of {} tracks need about {} MiB, more than the server's memory budget allows; ask for fewer samples or tracks",
                        plan.len(),
                        plan.output_tracks(),
                        mib(needs)
                    ),
                    pointer: Some("/samples".into()),
                },
                other => other,
            })?;
            let clip = plan.run()?;
            let boxed = |(head, body): (Head, Whole)| (head, Box::new(body) as Box<dyn Pieces>);
            match representation {
                Gltf | Glb => {
                    // Its f32 copy and base64, and the extras' numbers as a
                    // JSON value tree and as text.
                    memory.charge(plan.numbers().saturating_mul(4 + 6 + 32 + encode::NUMBER_BYTES))?;
                    let asset = compute::clip::gltf::clip_asset(&plan, &clip)?;
                    Ok(boxed(gltf_answer(asset, representation)))
                }
                Csv => Ok(boxed(written_whole(representation.content_type(), encode::clip_csv(&clip)))),
                _ => Ok(boxed(written_whole("application/json", encode::clip_json(&clip)?))),
            }
        },
    )
    .await
}

/// `GET /`: the playground page, self-contained.
pub async fn playground(State(state): State<AppState>, headers: HeaderMap) -> Response {
    static PAGE: OnceLock<Fixed> = OnceLock::new();
    let mut response = PAGE
        .get_or_init(|| Fixed::new(PLAYGROUND_HTML, "text/html; charset=utf-8"))
        .answer(&headers);
    let h = response.headers_mut();
    // The page loads nothing but itself: its own inline script and style,
    // the API on its own origin, its inline icon.
    let policy = format!(
        "default-src 'none'; script-src 'unsafe-inline'; style-src 'unsafe-inline'; img-src data:; connect-src 'self'; base-uri 'none'; form-action 'none'; frame-ancestors {}",
        state.config.frame_ancestors
    );
    if let Ok(policy) = HeaderValue::from_str(&policy) {
        h.insert(header::CONTENT_SECURITY_POLICY, policy);
    }
    h.insert(
        header::REFERRER_POLICY,
        HeaderValue::from_static("no-referrer"),
    );
    response
}

/// The playground page (HTML, CSS and script in one file, no external assets).
const PLAYGROUND_HTML: &str = include_str!("playground.html");

/// `GET /favicon.ico`: the playground's icon (the page inlines the same
/// one), as SVG, cacheable for a day.
pub async fn favicon() -> Response {
    let mut response = with_type(FAVICON_SVG, "image/svg+xml");
    response.headers_mut().insert(
        header::CACHE_CONTROL,
        HeaderValue::from_static("public, max-age=86400"),
    );
    response
}

/// A curve between two keys in the playground's colours.
const FAVICON_SVG: &str = "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 16 16'><path d='M2 13C4 1 12 15 14 3' fill='none' stroke='#0b63ce' stroke-width='2'/><circle cx='2' cy='13' r='2' fill='#d9480f'/><circle cx='14' cy='3' r='2' fill='#d9480f'/></svg>";

/// `GET /v1/methods`.
pub async fn methods(headers: HeaderMap) -> Result<Response, Error> {
    negotiate(&headers, &[Representation::Json])?;
    static CATALOGUE: OnceLock<Result<Fixed, Error>> = OnceLock::new();
    let fixed = CATALOGUE.get_or_init(|| {
        json_bytes(&crate::compute::catalogue::catalogue(), 64 * 1024)
            .map(|bytes| Fixed::new(bytes, "application/json"))
    });
    fixed
        .as_ref()
        .map(|f| f.answer(&headers))
        .map_err(Clone::clone)
}

/// `GET /healthz`: the process is alive (also while draining).
pub async fn healthz() -> Response {
    with_type(r#"{"status":"ok"}"#, "application/json")
}

/// `GET /readyz`: whether to send this server requests; 503 from the moment
/// draining starts, so that a load balancer stops before the listener closes.
pub async fn readyz(State(state): State<AppState>) -> Response {
    if state.is_draining() {
        let mut response = with_type(r#"{"status":"draining"}"#, "application/json");
        *response.status_mut() = axum::http::StatusCode::SERVICE_UNAVAILABLE;
        response
    } else {
        with_type(r#"{"status":"ready"}"#, "application/json")
    }
}

/// `GET /openapi.yaml`.
pub async fn openapi(headers: HeaderMap) -> Response {
    static DOCUMENT: OnceLock<Fixed> = OnceLock::new();
    DOCUMENT
        .get_or_init(|| Fixed::new(OPENAPI_YAML, "application/yaml"))
        .answer(&headers)
}

/// `GET /metrics`.
pub async fn metrics(State(state): State<AppState>) -> Response {
    use std::fmt::Write;
    let mut text = state.metrics.render();
    for (name, help, value) in state.admission.gauges() {
        let _ = write!(
            text,
            "# HELP {name} {help}\n# TYPE {name} gauge\n{name} {value}\n"
        );
    }
    with_type(text, "text/plain; version=0.0.4; charset=utf-8")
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
    let allowed = super::allowed_methods(uri.path()).unwrap_or("GET, HEAD, OPTIONS");
    let mut response = Error::MethodNotAllowed {
        method: method.to_string(),
        path: uri.path().to_string(),
        allowed,
    }
    .into_response();
    response
        .headers_mut()
        .insert(header::ALLOW, HeaderValue::from_static(allowed));
    response
}
