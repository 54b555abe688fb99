//! Request counts, latencies and in-flight requests, in the Prometheus text
//! exposition format (version 0.0.4); and the one log line per request.

use std::collections::BTreeMap;
use std::convert::Infallible;
use std::fmt::Write;
use std::future::Future;
use std::pin::Pin;
use std::sync::Arc;
use std::sync::Mutex;
use std::sync::atomic::{AtomicI64, AtomicU64, Ordering};
use std::task::{Context, Poll};
use std::time::Instant;

use axum::http::{HeaderValue, Method, Request, Response};
use tower::{Layer, Service};

use crate::error::{ECHO_LIMIT, shortened};

/// Upper bounds of the latency histogram buckets, in seconds.
const BUCKETS: [f64; 14] = [
    0.0005, 0.001, 0.0025, 0.005, 0.01, 0.025, 0.05, 0.1, 0.25, 0.5, 1.0, 2.5, 5.0, 10.0,
];

#[derive(Debug, Default, Clone)]
struct Histogram {
    /// Cumulative counts per bucket of [`BUCKETS`].
    buckets: [u64; BUCKETS.len()],
    sum: f64,
    count: u64,
}

#[derive(Debug, Default)]
struct Counters {
    /// (verb, route, status) -> requests.
    requests: BTreeMap<(&'static str, &'static str, u16), u64>,
    /// route -> latency histogram.
    latency: BTreeMap<&'static str, Histogram>,
}

/// The server's metrics registry.
#[derive(Debug, Default)]
pub struct Metrics {
    in_flight: AtomicI64,
    counters: Mutex<Counters>,
    /// Idle connections closed at the connection cap to admit new ones.
    evicted: std::sync::atomic::AtomicU64,
    /// Requests refused by HTTP parsing before the application, by reason.
    rejected: [std::sync::atomic::AtomicU64; Rejection::ALL.len()],
}

/// Why HTTP parsing refused a request before the application saw it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Rejection {
    /// A request line or header block past what the parser holds (414, 431).
    TooLarge,
    /// Not HTTP as the parser reads it (400): bad framing, a bad method,
    /// version or header line.
    Malformed,
}

impl Rejection {
    pub const ALL: [Rejection; 2] = [Rejection::TooLarge, Rejection::Malformed];

    /// The metric's label.
    pub fn as_str(self) -> &'static str {
        match self {
            Rejection::TooLarge => "too_large",
            Rejection::Malformed => "malformed",
        }
    }
}

/// A verb label that cannot grow without bound (custom verbs become "OTHER").
fn verb(method: &Method) -> &'static str {
    match *method {
        Method::GET => "GET",
        Method::POST => "POST",
        Method::PUT => "PUT",
        Method::DELETE => "DELETE",
        Method::HEAD => "HEAD",
        Method::OPTIONS => "OPTIONS",
        Method::PATCH => "PATCH",
        _ => "OTHER",
    }
}

impl Metrics {
    /// One idle connection closed at the cap.
    pub fn count_eviction(&self) {
        self.evicted.fetch_add(1, Ordering::Relaxed);
    }

    /// One request refused before the application.
    pub fn count_rejection(&self, why: Rejection) {
        self.rejected[why as usize].fetch_add(1, Ordering::Relaxed);
    }

    fn record(&self, verb: &'static str, route: &'static str, status: u16, seconds: f64) {
        let mut c = self.counters.lock().unwrap_or_else(|e| e.into_inner());
        *c.requests.entry((verb, route, status)).or_default() += 1;
        let h = c.latency.entry(route).or_default();
        for (bucket, &bound) in h.buckets.iter_mut().zip(&BUCKETS) {
            if seconds <= bound {
                *bucket += 1;
            }
        }
        h.sum += seconds;
        h.count += 1;
    }

    /// The exposition text.
    pub fn render(&self) -> String {
        let c = self.counters.lock().unwrap_or_else(|e| e.into_inner());
        let mut out = String::new();
        out.push_str("# HELP inbetween_http_requests_total HTTP requests answered.\n");
        out.push_str("# TYPE inbetween_http_requests_total counter\n");
        for ((verb, route, status), n) in &c.requests {
            let _ = writeln!(
                out,
                "inbetween_http_requests_total{{method=\"{verb}\",route=\"{route}\",status=\"{status}\"}} {n}"
            );
        }
        out.push_str("# HELP inbetween_http_request_duration_seconds Time to answer a request.\n");
        out.push_str("# TYPE inbetween_http_request_duration_seconds histogram\n");
        for (route, h) in &c.latency {
            for (bound, n) in BUCKETS.iter().zip(&h.buckets) {
                let _ = writeln!(
                    out,
                    "inbetween_http_request_duration_seconds_bucket{{route=\"{route}\",le=\"{bound}\"}} {n}"
                );
            }
            let _ = writeln!(
                out,
                "inbetween_http_request_duration_seconds_bucket{{route=\"{route}\",le=\"+Inf\"}} {}",
                h.count
            );
            let _ = writeln!(
                out,
                "inbetween_http_request_duration_seconds_sum{{route=\"{route}\"}} {}",
                round_to(h.sum, 1e6)
            );
            let _ = writeln!(
                out,
                "inbetween_http_request_duration_seconds_count{{route=\"{route}\"}} {}",
                h.count
            );
        }
        scalar(
            &mut out,
            ("inbetween_http_requests_in_flight", "gauge"),
            "Requests being answered now.",
            self.in_flight.load(Ordering::Relaxed),
        );
        scalar(
            &mut out,
            ("inbetween_idle_connections_evicted_total", "counter"),
            "Idle connections closed at the connection cap to admit new ones.",
            self.evicted.load(Ordering::Relaxed),
        );
        out.push_str("# HELP inbetween_http_rejected_total Requests HTTP parsing refused before the application, by reason.\n");
        out.push_str("# TYPE inbetween_http_rejected_total counter\n");
        for why in Rejection::ALL {
            let _ = writeln!(
                out,
                "inbetween_http_rejected_total{{reason=\"{}\"}} {}",
                why.as_str(),
                self.rejected[why as usize].load(Ordering::Relaxed)
            );
        }
        out
    }
}

/// One unlabelled metric, `(name, type)`, with its help line.
fn scalar(out: &mut String, (name, kind): (&str, &str), help: &str, value: impl std::fmt::Display) {
    let _ = write!(
        out,
        "# HELP {name} {help}\n# TYPE {name} {kind}\n{name} {value}\n"
    );
}

/// `x` rounded to a multiple of `1 / per_unit` (microseconds, say), so that
/// logs and metrics print the digits a person reads, not float noise.
fn round_to(x: f64, per_unit: f64) -> f64 {
    (x * per_unit).round() / per_unit
}

/// Counts a request as in flight until dropped (also when the client goes
/// away and the request's future is dropped unfinished).
struct InFlight(Arc<Metrics>);

impl InFlight {
    fn enter(metrics: Arc<Metrics>) -> Self {
        metrics.in_flight.fetch_add(1, Ordering::Relaxed);
        Self(metrics)
    }
}

impl Drop for InFlight {
    fn drop(&mut self) {
        self.0.in_flight.fetch_sub(1, Ordering::Relaxed);
    }
}

tokio::task_local! {
    /// The id of the request being answered: the client's `x-request-id`
    /// when it is one we can repeat, else one made here. Every answer
    /// carries it, and so does its log line and its problem (`instance`).
    pub static REQUEST_ID: Arc<str>;
}

/// The longest `x-request-id` taken from a client.
const REQUEST_ID_LIMIT: usize = 128;

/// The client's `x-request-id` if it is 1 to 128 URI-unreserved characters
/// (so that it can be repeated in a header, a log line and a URI), else a
/// new one: the process's start time and a counter, in hex.
fn request_id(headers: &axum::http::HeaderMap) -> Arc<str> {
    static NEXT: AtomicU64 = AtomicU64::new(0);
    static SEED: std::sync::OnceLock<u64> = std::sync::OnceLock::new();
    let given = headers
        .get("x-request-id")
        .and_then(|v| v.to_str().ok())
        .filter(|v| {
            (1..=REQUEST_ID_LIMIT).contains(&v.len())
                && v.bytes()
                    .all(|b| b.is_ascii_alphanumeric() || b"-._~".contains(&b))
        });
    match given {
        Some(id) => Arc::from(id),
        None => {
            let seed = *SEED.get_or_init(|| {
                std::time::SystemTime::now()
                    .duration_since(std::time::UNIX_EPOCH)
                    .map_or(0, |d| d.as_nanos() as u64)
            });
            let n = NEXT.fetch_add(1, Ordering::Relaxed);
            Arc::from(format!("{:012x}-{n:x}", seed & 0xffff_ffff_ffff))
        }
    }
}

/// The route label of a request for `path`: the path of one of
/// [`super::ROUTES`] (whatever the verb, as axum's `MatchedPath` would
/// give it), else "unmatched", so that the labels cannot grow with what
/// clients send.
fn route_of(path: &str) -> &'static str {
    super::ROUTES
        .iter()
        .map(|&(_, route)| route)
        .find(|&route| route == path)
        .unwrap_or("unmatched")
}

/// The layer of [`Tracked`].
#[derive(Clone)]
pub struct Track {
    pub metrics: Arc<Metrics>,
}

impl<S> Layer<S> for Track {
    type Service = Tracked<S>;

    fn layer(&self, inner: S) -> Tracked<S> {
        Tracked {
            inner,
            metrics: self.metrics.clone(),
        }
    }
}

/// Middleware around the whole application (outside routing, so that a
/// request costs one layer and no per-route clone of it): gives every
/// request its id, counts and times it, and writes one log line for it.
#[derive(Clone)]
pub struct Tracked<S> {
    inner: S,
    metrics: Arc<Metrics>,
}

impl<S, B, R> Service<Request<B>> for Tracked<S>
where
    S: Service<Request<B>, Response = Response<R>, Error = Infallible>,
    S::Future: Send + 'static,
{
    type Response = Response<R>;
    type Error = Infallible;
    type Future = Pin<Box<dyn Future<Output = Result<Response<R>, Infallible>> + Send>>;

    fn poll_ready(&mut self, cx: &mut Context<'_>) -> Poll<Result<(), Infallible>> {
        self.inner.poll_ready(cx)
    }

    fn call(&mut self, req: Request<B>) -> Self::Future {
        let start = Instant::now();
        let verb = verb(req.method());
        let route = route_of(req.uri().path());
        let uri = req.uri().clone();
        let id = request_id(req.headers());
        let guard = InFlight::enter(self.metrics.clone());
        // (In scope for what the inner layers do before their futures run.)
        let answer = REQUEST_ID.sync_scope(id.clone(), || self.inner.call(req));
        Box::pin(async move {
            let Ok(mut response) = REQUEST_ID.scope(id.clone(), answer).await;
            if let Ok(value) = HeaderValue::from_str(&id) {
                response.headers_mut().insert("x-request-id", value);
            }
            let seconds = start.elapsed().as_secs_f64();
            let status = response.status().as_u16();
            guard.0.record(verb, route, status, seconds);
            drop(guard);
            // A str field: quoted and escaped in the text log, a string in
            // the JSON one (a client's path may hold quotes and spaces).
            let path = shortened(uri.path(), ECHO_LIMIT);
            tracing::info!(
                target: "inbetween::access",
                method = verb,
                path = path.as_ref() as &str,
                route,
                status,
                latency_ms = round_to(seconds * 1e3, 1e3),
                request_id = %id,
                "request"
            );
            Ok(response)
        })
    }
}
