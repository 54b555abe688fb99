//! The HTTP face of the service: routes, middleware, limits.

pub mod admission;
pub mod cacheable;
pub mod encode;
pub mod extract;
pub mod handlers;
pub mod metrics;
pub mod negotiate;
pub mod pieces;
pub mod problem;
pub mod stream;
pub mod validators;

use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};

use axum::Router;
use axum::extract::DefaultBodyLimit;
use axum::http::{HeaderName, HeaderValue, Method, header};
use axum::response::{IntoResponse, Response};
use axum::routing::{get, post};
use futures_util::FutureExt;
use futures_util::future::{Either, Map, Ready, ready};
use std::convert::Infallible;
use std::future::Future;
use std::pin::Pin;
use std::task::{Context, Poll};
use tower::Service;
use tower::ServiceBuilder;
use tower_http::compression::CompressionLayer;
use tower_http::compression::predicate::{DefaultPredicate, Predicate, SizeAbove};
use tower_http::cors::{AllowOrigin, Cors, CorsLayer};

use crate::config::Config;
use crate::error::Error;
use admission::Admission;
use metrics::Metrics;

/// Every route the server answers, as (verb, path). The OpenAPI document
/// must list each of them; a test checks it.
pub const ROUTES: &[(&str, &str)] = &[
    ("GET", "/"),
    ("GET", "/favicon.ico"),
    ("GET", "/healthz"),
    ("GET", "/readyz"),
    ("GET", "/openapi.yaml"),
    ("GET", "/metrics"),
    ("GET", "/v1/methods"),
    ("POST", "/v1/sample"),
    ("POST", "/v1/coefficients"),
    ("POST", "/v1/query"),
    ("POST", "/v1/easing"),
    ("POST", "/v1/camera-path"),
    ("POST", "/v1/fit"),
    ("POST", "/v1/animation"),
    ("GET", "/v1/sample"),
    ("GET", "/v1/coefficients"),
    ("GET", "/v1/query"),
    ("GET", "/v1/easing"),
    ("GET", "/v1/camera-path"),
    ("GET", "/v1/fit"),
    ("GET", "/v1/animation"),
];

/// The methods `path` answers (its routes' verbs, HEAD with GET, and
/// OPTIONS for CORS), as an `Allow` value; `None` for no route.
pub fn allowed_methods(path: &str) -> Option<&'static str> {
    let answers = |verb: &str| ROUTES.iter().any(|&(v, p)| p == path && v == verb);
    match (answers("GET"), answers("POST")) {
        (true, true) => Some("GET, HEAD, POST, OPTIONS"),
        (true, false) => Some("GET, HEAD, OPTIONS"),
        (false, true) => Some("POST, OPTIONS"),
        (false, false) => None,
    }
}

/// What every handler can reach.
#[derive(Clone)]
pub struct AppState {
    pub config: Arc<Config>,
    pub metrics: Arc<Metrics>,
    /// Compute slots, their queue and the memory budget.
    pub admission: Arc<Admission>,
    draining: Arc<AtomicBool>,
}

impl AppState {
    /// Fresh state for a server with `config`.
    pub fn new(config: Config) -> Self {
        Self {
            admission: Arc::new(Admission::new(
                config.compute_slots(),
                config.queue_length,
                std::time::Duration::from_millis(config.queue_wait_ms),
                config.memory_budget_bytes,
            )),
            config: Arc::new(config),
            metrics: Arc::new(Metrics::default()),
            draining: Arc::new(AtomicBool::new(false)),
        }
    }

    /// From now on `/readyz` answers 503 (a load balancer stops sending);
    /// requests still arriving are served, with `connection: close`.
    pub fn start_draining(&self) {
        self.draining.store(true, Ordering::SeqCst);
    }

    /// The deadline of a computation that starts now.
    pub fn deadline(&self) -> crate::limits::Deadline {
        crate::limits::Deadline {
            at: std::time::Instant::now() + self.config.request_timeout(),
            limit_ms: self.config.request_timeout_ms,
        }
    }

    /// Whether the server is draining.
    pub fn is_draining(&self) -> bool {
        self.draining.load(Ordering::SeqCst)
    }
}

/// `X-Content-Type-Options: nosniff` on every answer: a browser takes each
/// as the type it is labelled.
fn no_sniffing(answer: Result<Response, Infallible>) -> Result<Response, Infallible> {
    answer.map(|mut response| {
        response.headers_mut().insert(
            header::X_CONTENT_TYPE_OPTIONS,
            HeaderValue::from_static("nosniff"),
        );
        response
    })
}

/// [`no_sniffing`], and `Vary: Accept` on the negotiated answers (every
/// API route picks its representation by `Accept`), so that no cache hands
/// one client another's.
fn negotiated(answer: Result<Response, Infallible>) -> Result<Response, Infallible> {
    no_sniffing(answer).map(|mut response| {
        response
            .headers_mut()
            .append(header::VARY, HeaderValue::from_static("accept"));
        response
    })
}

/// What the door adds to an answer on its way out.
type Finish = fn(Result<Response, Infallible>) -> Result<Response, Infallible>;

/// What is checked of every request before anything else sees it, and
/// the methods a CORS preflight is told (its route's, not every route's):
/// its
/// header block within `--max-header-bytes` (431), one valid `Host` (RFC
/// 9112 §3.2: 400), transfer codings this server implements (chunked, once:
/// 501 for another, 400 for chunked twice), and OPTIONS (a CORS preflight,
/// or any) only on a route (404 elsewhere, not CORS's 200). Wraps CORS.
#[derive(Clone)]
pub struct FrontDoor<S> {
    inner: S,
    limits: DoorLimits,
}

/// The sizes the front door holds a request to.
#[derive(Clone, Copy)]
pub struct DoorLimits {
    /// The whole header block (`--max-header-bytes`).
    pub header_bytes: usize,
    /// The request target, path and query (`--max-target-bytes`).
    pub target_bytes: usize,
}

/// A preflight's answer, rewritten to name the methods of its route.
type Preflight = Pin<Box<dyn Future<Output = Result<Response, Infallible>> + Send>>;

impl<S, B> Service<axum::http::Request<B>> for FrontDoor<S>
where
    S: Service<axum::http::Request<B>, Response = Response, Error = Infallible>,
    S::Future: Send + 'static,
{
    type Response = Response;
    type Error = Infallible;
    type Future =
        Either<Ready<Result<Response, Infallible>>, Either<Map<S::Future, Finish>, Preflight>>;

    fn poll_ready(&mut self, cx: &mut Context<'_>) -> Poll<Result<(), Infallible>> {
        self.inner.poll_ready(cx)
    }

    fn call(&mut self, request: axum::http::Request<B>) -> Self::Future {
        if let Some(error) = refusal(&request, &self.limits) {
            return Either::Left(ready(no_sniffing(Ok(error.into_response()))));
        }
        let finish: Finish = match request.uri().path().starts_with("/v1/") {
            true => negotiated,
            false => no_sniffing,
        };
        let preflight = request.method() == Method::OPTIONS
            && request
                .headers()
                .contains_key(header::ACCESS_CONTROL_REQUEST_METHOD);
        let methods = allowed_methods(request.uri().path());
        let answer = self.inner.call(request);
        match (preflight, methods) {
            (true, Some(methods)) => Either::Right(Either::Right(Box::pin(async move {
                let mut response = finish(answer.await)?;
                let listed = methods.replace(", ", ",");
                if let Ok(value) = HeaderValue::from_str(&listed) {
                    response
                        .headers_mut()
                        .insert(header::ACCESS_CONTROL_ALLOW_METHODS, value);
                }
                Ok(response)
            }))),
            _ => Either::Right(Either::Left(answer.map(finish))),
        }
    }
}

/// Why a request is refused at the door, if it is.
fn refusal<B>(request: &axum::http::Request<B>, limits: &DoorLimits) -> Option<Error> {
    let max_header_bytes = limits.header_bytes;
    let target = request
        .uri()
        .path_and_query()
        .map_or(0, |p| p.as_str().len());
    if target > limits.target_bytes {
        return Some(Error::UriTooLong {
            limit: limits.target_bytes,
        });
    }
    let headers = request.headers();
    let size: usize = headers
        .iter()
        .map(|(name, value)| name.as_str().len() + value.len() + 4)
        .sum();
    if size > max_header_bytes {
        return Some(Error::HeadersTooLarge {
            limit: max_header_bytes,
        });
    }
    if let Some(detail) = host_problem(request) {
        return Some(Error::BadRequest { detail });
    }
    if let Some(error) = transfer_coding_problem(headers) {
        return Some(error);
    }
    let known = ROUTES.iter().any(|&(_, path)| path == request.uri().path());
    (request.method() == Method::OPTIONS && !known).then(|| Error::NotFound {
        path: request.uri().path().to_string(),
    })
}

/// HTTP/1.1 needs exactly one Host, an authority without userinfo; HTTP/1.0
/// and HTTP/2 (`:authority`) may go without, but not with two or a bad one.
fn host_problem<B>(request: &axum::http::Request<B>) -> Option<String> {
    let mut hosts = request.headers().get_all(header::HOST).iter();
    let (first, second) = (hosts.next(), hosts.next());
    if second.is_some() {
        return Some("send one Host header, not several".into());
    }
    let Some(host) = first else {
        return (request.version() == axum::http::Version::HTTP_11)
            .then(|| "an HTTP/1.1 request needs a Host header".into());
    };
    let valid = host
        .to_str()
        .ok()
        .and_then(|h| h.parse::<axum::http::uri::Authority>().ok())
        .is_some_and(|a| !a.as_str().contains('@') && !a.host().is_empty());
    (!valid).then(|| "the Host header is not a host[:port]".into())
}

/// `Transfer-Encoding` may only be chunked, once (hyper decodes it).
fn transfer_coding_problem(headers: &axum::http::HeaderMap) -> Option<Error> {
    let codings: Vec<String> = headers
        .get_all(header::TRANSFER_ENCODING)
        .iter()
        .flat_map(|v| v.to_str().unwrap_or("?").split(','))
        .map(|c| c.trim().to_ascii_lowercase())
        .filter(|c| !c.is_empty())
        .collect();
    if let Some(other) = codings.iter().find(|c| c.as_str() != "chunked") {
        let shown: String = other.chars().take(32).collect();
        return Some(Error::NotImplemented {
            detail: format!(
                "transfer coding {shown:?} is not implemented; send the body chunked or with a Content-Length"
            ),
        });
    }
    (codings.len() > 1).then(|| Error::BadRequest {
        detail: "chunked is applied once, not several times".into(),
    })
}

/// Answers smaller than this go out uncompressed: gzip's own framing would
/// make them larger.
const COMPRESS_ABOVE_BYTES: u16 = 512;

fn cors(config: &Config) -> CorsLayer {
    let origins = if config.cors_origins.iter().any(|o| o.trim() == "*") {
        AllowOrigin::any()
    } else {
        AllowOrigin::list(
            config
                .cors_origins
                .iter()
                .filter_map(|o| HeaderValue::from_str(o.trim()).ok()),
        )
    };
    let layer = match config.cors_max_age_s {
        0 => CorsLayer::new(),
        s => CorsLayer::new().max_age(std::time::Duration::from_secs(s)),
    };
    layer
        .allow_origin(origins)
        .allow_methods([Method::GET, Method::POST, Method::OPTIONS])
        .allow_headers(
            [
                header::CONTENT_TYPE,
                header::ACCEPT,
                HeaderName::from_static("x-request-id"),
            ]
            .into_iter()
            .chain(
                config
                    .cors_allow_headers
                    .iter()
                    .filter_map(|h| HeaderName::from_bytes(h.as_bytes()).ok()),
            )
            .collect::<Vec<_>>(),
        )
        .expose_headers([
            HeaderName::from_static("x-dimension"),
            HeaderName::from_static("x-count"),
            HeaderName::from_static("x-columns"),
            HeaderName::from_static("x-twist-at-seam"),
            HeaderName::from_static("retry-after"),
            HeaderName::from_static("x-request-id"),
        ])
}

/// The application as the server runs it: the routes inside the
/// middleware that every request passes.
pub type App = metrics::Tracked<FrontDoor<Cors<Router>>>;

/// The application: every route with its middleware. The request id, log,
/// metrics and CORS wrap the router once, not each route
/// (`Router::layer`), where every request cloned them with its route (the
/// whole stack in-process: 46.0 -> 44.7 us a small request). Compression
/// stays on the routes: there it sees a HEAD answer's body before axum
/// drops it, so HEAD carries GET's headers. The metrics' route labels are
/// the paths of [`ROUTES`], which must list every route.
pub fn router(state: AppState) -> App {
    let config = state.config.clone();
    let metrics = state.metrics.clone();
    // The computing routes take a compute slot in their handlers, once the
    // body is read; health, readiness and metrics never wait for one.
    let api = Router::new()
        .route("/v1/sample", post(cacheable::post).get(cacheable::get))
        .route(
            "/v1/coefficients",
            post(cacheable::post).get(cacheable::get),
        )
        .route("/v1/query", post(cacheable::post).get(cacheable::get))
        .route("/v1/easing", post(cacheable::post).get(cacheable::get))
        .route("/v1/camera-path", post(cacheable::post).get(cacheable::get))
        .route("/v1/fit", post(cacheable::post).get(cacheable::get))
        .route("/v1/animation", post(cacheable::post).get(cacheable::get))
        .route("/v1/methods", get(handlers::methods));
    let routes = Router::new()
        .route("/", get(handlers::playground))
        .route("/favicon.ico", get(handlers::favicon))
        .route("/healthz", get(handlers::healthz))
        .route("/readyz", get(handlers::readyz))
        .route("/openapi.yaml", get(handlers::openapi))
        .route("/metrics", get(handlers::metrics))
        .merge(api)
        .fallback(handlers::not_found)
        .method_not_allowed_fallback(handlers::method_not_allowed)
        .layer(DefaultBodyLimit::max(config.max_body_bytes))
        .layer(
            CompressionLayer::new()
                .compress_when(DefaultPredicate::new().and(SizeAbove::new(COMPRESS_ABOVE_BYTES))),
        )
        .with_state(state);
    let limits = DoorLimits {
        header_bytes: config.max_header_bytes,
        target_bytes: config.max_target_bytes,
    };
    ServiceBuilder::new()
        .layer(metrics::Track { metrics })
        .layer_fn(|inner| FrontDoor { inner, limits })
        .layer(cors(&config))
        .service(routes)
}
