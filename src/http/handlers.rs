//! Route handlers. The computing ones parse, compute and serialise on the
//! blocking pool, so that a large request never stalls the async threads.

use axum::body::Bytes;
use axum::extract::State;
use axum::http::{HeaderValue, Method, Uri, header};
use axum::response::{IntoResponse, Response};
use serde::Serialize;

use super::AppState;
use super::extract::JsonBytes;
use crate::api::{CoefficientsResponse, MethodsResponse, Rows, SampleResponse, parse};
use crate::compute::{self, Coefficients, Sampled};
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

/// A JSON body, serialised without an intermediate value tree.
fn json<T: Serialize>(value: &T) -> Result<Response, Error> {
    let body = serde_json::to_vec(value).map_err(|e| Error::Internal {
        detail: format!("could not serialise the response: {e}"),
    })?;
    Ok(with_type(body, "application/json"))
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
    let mut body = Vec::with_capacity(64 + set.len() * (1 + 3 * set.dim) * 20);
    serde_json::to_writer(&mut body, &response).map_err(|e| Error::Internal {
        detail: format!("could not serialise the response: {e}"),
    })?;
    Ok(body)
}

/// `POST /v1/sample`.
pub async fn sample(
    State(state): State<AppState>,
    JsonBytes(body): JsonBytes,
) -> Result<Response, Error> {
    let limits = state.config.limits();
    let deadline = state.deadline();
    let body = blocking(move || {
        let req = parse::from_slice(&body)?;
        sample_json(&compute::sample(req, &limits, deadline)?)
    })
    .await?;
    Ok(with_type(body, "application/json"))
}

/// `POST /v1/coefficients`.
pub async fn coefficients(
    State(state): State<AppState>,
    JsonBytes(body): JsonBytes,
) -> Result<Response, Error> {
    let limits = state.config.limits();
    let body: Bytes = blocking(move || {
        let req = parse::from_slice(&body)?;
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
        serde_json::to_vec(&response)
            .map(Bytes::from)
            .map_err(|e| Error::Internal {
                detail: format!("could not serialise the response: {e}"),
            })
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
        let req: crate::api::EasingRequest = parse::from_slice(&body)?;
        let (x, y) = compute::timing::easing_samples(&req, &limits)?;
        serde_json::to_vec(&crate::api::EasingResponse {
            easing: &req.easing,
            x: &x,
            y: &y,
        })
        .map_err(|e| Error::Internal {
            detail: format!("could not serialise the response: {e}"),
        })
    })
    .await?;
    Ok(with_type(body, "application/json"))
}

/// `POST /v1/camera-path`.
pub async fn camera_path(
    State(state): State<AppState>,
    JsonBytes(body): JsonBytes,
) -> Result<Response, Error> {
    let limits = state.config.limits();
    let deadline = state.deadline();
    let body = blocking(move || {
        let req = parse::from_slice(&body)?;
        let path = compute::camera::camera_path(req, &limits, deadline)?;
        let response = crate::api::CameraResponse {
            fps: path.fps,
            count: path.frames.len(),
            frames: path.frames,
        };
        serde_json::to_vec(&response).map_err(|e| Error::Internal {
            detail: format!("could not serialise the response: {e}"),
        })
    })
    .await?;
    Ok(with_type(body, "application/json"))
}

/// `GET /v1/methods`.
pub async fn methods() -> Result<Response, Error> {
    json(&MethodsResponse {
        methods: compute::methods::catalogue(),
    })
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
