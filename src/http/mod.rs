//! The HTTP face of the service: routes, middleware, limits.

pub mod extract;
pub mod handlers;
pub mod metrics;
pub mod problem;
pub mod represent;

use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};

use axum::Router;
use axum::error_handling::HandleErrorLayer;
use axum::extract::DefaultBodyLimit;
use axum::http::{HeaderName, HeaderValue, Method, header};
use axum::routing::{get, post};
use tower::limit::GlobalConcurrencyLimitLayer;
use tower::load_shed::LoadShedLayer;
use tower::timeout::TimeoutLayer;
use tower::{BoxError, ServiceBuilder};
use tower_http::compression::CompressionLayer;
use tower_http::cors::{AllowOrigin, CorsLayer};

use crate::config::Config;
use crate::error::Error;
use metrics::Metrics;

/// Every route the server answers, as (verb, path). The OpenAPI document
/// must list each of them; a test checks it.
pub const ROUTES: &[(&str, &str)] = &[
    ("GET", "/"),
    ("GET", "/healthz"),
    ("GET", "/openapi.yaml"),
    ("GET", "/metrics"),
    ("GET", "/v1/methods"),
    ("POST", "/v1/sample"),
    ("POST", "/v1/coefficients"),
    ("POST", "/v1/easing"),
    ("POST", "/v1/camera-path"),
];

/// What every handler can reach.
#[derive(Clone)]
pub struct AppState {
    pub config: Arc<Config>,
    pub metrics: Arc<Metrics>,
    /// Places for streamed answers, which outlive their handlers.
    pub streams: Arc<tokio::sync::Semaphore>,
    draining: Arc<AtomicBool>,
}

impl AppState {
    /// Fresh state for a server with `config`.
    pub fn new(config: Config) -> Self {
        Self {
            streams: Arc::new(tokio::sync::Semaphore::new(config.concurrency_limit.max(1))),
            config: Arc::new(config),
            metrics: Arc::new(Metrics::default()),
            draining: Arc::new(AtomicBool::new(false)),
        }
    }

    /// From now on, new requests get 503 while in-flight ones finish.
    pub fn start_draining(&self) {
        self.draining.store(true, Ordering::SeqCst);
    }

    /// The deadline of a computation that starts now.
    pub fn deadline(&self) -> crate::compute::Deadline {
        crate::compute::Deadline {
            at: std::time::Instant::now() + self.config.request_timeout(),
            limit_ms: self.config.request_timeout_ms,
        }
    }

    /// Whether the server is draining.
    pub fn is_draining(&self) -> bool {
        self.draining.load(Ordering::SeqCst)
    }
}

/// Maps the errors of the load-shedding and timeout layers.
async fn layer_error(state: AppState, err: BoxError) -> Error {
    if err.is::<tower::timeout::error::Elapsed>() {
        Error::Timeout {
            limit_ms: state.config.request_timeout_ms,
        }
    } else if err.is::<tower::load_shed::error::Overloaded>() {
        Error::Overloaded
    } else {
        Error::Internal {
            detail: err.to_string(),
        }
    }
}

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
    CorsLayer::new()
        .allow_origin(origins)
        .allow_methods([Method::GET, Method::POST, Method::OPTIONS])
        .allow_headers([header::CONTENT_TYPE, header::ACCEPT])
        .expose_headers([
            HeaderName::from_static("x-dimension"),
            HeaderName::from_static("x-count"),
            HeaderName::from_static("x-columns"),
        ])
}

/// The application: every route with its middleware.
pub fn router(state: AppState) -> Router {
    let config = state.config.clone();
    let shed_state = state.clone();
    // Only the computing routes are limited: health and metrics stay
    // answerable under load.
    let limited = ServiceBuilder::new()
        .layer(HandleErrorLayer::new(move |err: BoxError| {
            layer_error(shed_state.clone(), err)
        }))
        .layer(LoadShedLayer::new())
        .layer(GlobalConcurrencyLimitLayer::new(
            config.concurrency_limit.max(1),
        ))
        .layer(TimeoutLayer::new(config.request_timeout()));
    let api = Router::new()
        .route("/v1/sample", post(handlers::sample))
        .route("/v1/coefficients", post(handlers::coefficients))
        .route("/v1/easing", post(handlers::easing))
        .route("/v1/camera-path", post(handlers::camera_path))
        .route("/v1/methods", get(handlers::methods))
        .route_layer(limited);
    Router::new()
        .route("/", get(handlers::playground))
        .route("/healthz", get(handlers::healthz))
        .route("/openapi.yaml", get(handlers::openapi))
        .route("/metrics", get(handlers::metrics))
        .merge(api)
        .fallback(handlers::not_found)
        .method_not_allowed_fallback(handlers::method_not_allowed)
        .layer(DefaultBodyLimit::max(config.max_body_bytes))
        .layer(CompressionLayer::new())
        .layer(cors(&config))
        .layer(axum::middleware::from_fn_with_state(
            state.clone(),
            metrics::track,
        ))
        .with_state(state)
}
