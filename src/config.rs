//! Command-line flags and environment variables; `inbetween --help` lists them.

use std::time::Duration;

use clap::error::{ContextKind, ContextValue, ErrorKind};
use clap::{CommandFactory, Parser, ValueEnum};

use crate::limits::Limits;

/// How log lines are written.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum LogFormat {
    /// Human-readable lines.
    Text,
    /// One JSON object per line.
    Json,
}

/// What the binary can do besides serving.
#[derive(Debug, Clone, clap::Subcommand)]
pub enum Command {
    /// Exit 0 when the server at --addr answers GET /readyz with 200, 1
    /// otherwise (for a container's HEALTHCHECK, where there is no curl).
    Healthcheck {
        /// The server's address, `host:port` (0.0.0.0 means this host).
        #[arg(long, env = "INBETWEEN_ADDR", default_value = "127.0.0.1:8080")]
        addr: String,
        /// How long to wait for the answer, in milliseconds.
        #[arg(long, default_value_t = 2_000)]
        timeout_ms: u64,
    },
    /// Answer one `/v1/sample` request without a server: the request's JSON
    /// from FILE or standard input, the answer on standard output.
    Sample(RequestArgs),
    /// Answer one `/v1/coefficients` request without a server.
    Coefficients(RequestArgs),
    /// Answer one `/v1/query` request without a server.
    Query(RequestArgs),
    /// Answer one `/v1/easing` request without a server.
    Easing(RequestArgs),
    /// Answer one `/v1/camera-path` request without a server.
    CameraPath(RequestArgs),
    /// Answer one `/v1/fit` request without a server.
    Fit(RequestArgs),
    /// Answer one `/v1/animation` request without a server.
    Animation(RequestArgs),
}

impl Command {
    /// The endpoint a request command answers as, and its arguments.
    pub fn request(&self) -> Option<(&'static str, &RequestArgs)> {
        Some(match self {
            Command::Healthcheck { .. } => return None,
            Command::Sample(args) => ("/v1/sample", args),
            Command::Coefficients(args) => ("/v1/coefficients", args),
            Command::Query(args) => ("/v1/query", args),
            Command::Easing(args) => ("/v1/easing", args),
            Command::CameraPath(args) => ("/v1/camera-path", args),
            Command::Fit(args) => ("/v1/fit", args),
            Command::Animation(args) => ("/v1/animation", args),
        })
    }
}

/// One request on the command line. The answer is the bytes the endpoint
/// answers over HTTP, under the same limits (the same flags, given before or
/// after the command); a refused request prints its problem+json on
/// standard error and exits 2, an I/O error exits 1.
#[derive(Debug, Clone, clap::Args)]
pub struct RequestArgs {
    /// The request's JSON, as the POST body would be (`-` or none: standard
    /// input).
    pub file: Option<std::path::PathBuf>,
    /// The answer's media type, as an `Accept` header asks for it (default
    /// application/json).
    #[arg(long, conflicts_with = "format")]
    pub accept: Option<String>,
    /// The answer's representation by name: json, csv, ndjson, f32, svg,
    /// gltf or glb.
    #[arg(long)]
    pub format: Option<String>,
    /// Write the answer to this file instead of standard output (not
    /// created when the request is refused).
    #[arg(short = 'o', long)]
    pub output: Option<std::path::PathBuf>,
}

/// The service's settings. Every limit has a default and can be changed by a
/// flag or an environment variable.
#[derive(Debug, Clone, Parser)]
#[command(
    name = "inbetween",
    version,
    about = "Keyframe interpolation service: in-between frames and polynomial pieces over HTTP"
)]
pub struct Config {
    /// Run a command instead of serving.
    #[command(subcommand)]
    pub command: Option<Command>,

    /// Address to listen on, `host:port`; a host name is resolved (the
    /// first address that binds is used).
    #[arg(long, env = "INBETWEEN_ADDR", default_value = "127.0.0.1:8080")]
    pub addr: String,

    /// Largest accepted request body, in bytes (larger: 413). The default
    /// fits the keyframe limit in 4-D at full precision: 100000 keys of five
    /// 24-character numbers are 13.8 MB.
    #[arg(long, global = true, env = "INBETWEEN_MAX_BODY_BYTES", default_value_t = 16 * 1024 * 1024)]
    pub max_body_bytes: usize,

    /// Most keyframes in one request (more: 413).
    #[arg(
        long,
        global = true,
        env = "INBETWEEN_MAX_KEYFRAMES",
        default_value_t = 100_000
    )]
    pub max_keyframes: usize,

    /// Most samples in one response (more: 413).
    #[arg(
        long,
        global = true,
        env = "INBETWEEN_MAX_SAMPLES",
        default_value_t = 1_000_000
    )]
    pub max_samples: usize,

    /// Largest request header block, in bytes, over HTTP/1 and HTTP/2 alike
    /// (larger: 431).
    #[arg(long, env = "INBETWEEN_MAX_HEADER_BYTES", default_value_t = 16 * 1024)]
    pub max_header_bytes: usize,

    /// Most queries in one `/v1/query` request (more: 413).
    #[arg(
        long,
        global = true,
        env = "INBETWEEN_MAX_QUERIES",
        default_value_t = 1000
    )]
    pub max_queries: usize,

    /// Most tracks in one `/v1/animation` request (more: 413).
    #[arg(
        long,
        global = true,
        env = "INBETWEEN_MAX_TRACKS",
        default_value_t = 1000
    )]
    pub max_tracks: usize,

    /// Longest time one API request may take, in milliseconds (then: 503).
    #[arg(
        long,
        global = true,
        env = "INBETWEEN_REQUEST_TIMEOUT_MS",
        default_value_t = 10_000
    )]
    pub request_timeout_ms: u64,

    /// Compute slots: API requests computed at once (0: one per core). A
    /// request takes a slot once its body has been read whole.
    #[arg(long, env = "INBETWEEN_CONCURRENCY_LIMIT", default_value_t = 0)]
    pub concurrency_limit: usize,

    /// Requests that may wait for a compute slot; beyond, 503 with Retry-After.
    #[arg(long, env = "INBETWEEN_QUEUE_LENGTH", default_value_t = 1024)]
    pub queue_length: usize,

    /// Longest wait for a compute slot, in milliseconds (never past the
    /// request's time limit); then 503 with Retry-After.
    #[arg(long, env = "INBETWEEN_QUEUE_WAIT_MS", default_value_t = 5_000)]
    pub queue_wait_ms: u64,

    /// Memory the answers being computed and written may take together, in
    /// bytes; a request whose answer would pass it gets 503 with
    /// Retry-After before any work.
    #[arg(long, global = true, env = "INBETWEEN_MEMORY_BUDGET_BYTES", default_value_t = 512 * 1024 * 1024)]
    pub memory_budget_bytes: usize,

    /// Longest time a request body may take to arrive, in milliseconds
    /// (then 408); it does not hold a compute slot meanwhile.
    #[arg(long, env = "INBETWEEN_BODY_READ_TIMEOUT_MS", default_value_t = 10_000)]
    pub body_read_timeout_ms: u64,

    /// Longest time from a request's first byte to its last header, in
    /// milliseconds; a slower client's connection is closed.
    #[arg(
        long,
        env = "INBETWEEN_HEADER_READ_TIMEOUT_MS",
        default_value_t = 10_000
    )]
    pub header_read_timeout_ms: u64,

    /// How long a kept-alive connection may sit idle between requests, in
    /// milliseconds.
    #[arg(
        long,
        env = "INBETWEEN_KEEP_ALIVE_TIMEOUT_MS",
        default_value_t = 75_000
    )]
    pub keep_alive_timeout_ms: u64,

    /// Most connections open at once; more wait in the listen backlog. Kept
    /// below the process's open-file limit.
    #[arg(long, env = "INBETWEEN_MAX_CONNECTIONS", default_value_t = 4096)]
    pub max_connections: usize,

    /// The listen backlog: connections the kernel queues before they are
    /// accepted (capped by net.core.somaxconn).
    #[arg(long, env = "INBETWEEN_LISTEN_BACKLOG", default_value_t = 4096)]
    pub listen_backlog: u32,

    /// After draining starts, how long an idle kept-alive connection stays
    /// open for a request already on its way, in milliseconds.
    #[arg(long, env = "INBETWEEN_DRAIN_IDLE_MS", default_value_t = 500)]
    pub drain_idle_ms: u64,

    /// After SIGTERM, how long the listener stays open before the drain,
    /// in milliseconds: `/readyz` answers 503 and requests are still served
    /// (with `connection: close`), so that a load balancer polling
    /// `/readyz` on new connections sees the 503 and stops sending. 0 (the
    /// default): the drain starts at once. Ctrl-C skips the window.
    #[arg(long, env = "INBETWEEN_DRAIN_DELAY_MS", default_value_t = 0)]
    pub drain_delay_ms: u64,

    /// After SIGTERM or Ctrl-C, how long in-flight requests may take to
    /// finish before the server exits anyway, in milliseconds.
    #[arg(long, env = "INBETWEEN_SHUTDOWN_GRACE_MS", default_value_t = 30_000)]
    pub shutdown_grace_ms: u64,

    /// Origins allowed by CORS, comma-separated; `*` allows any.
    #[arg(
        long,
        env = "INBETWEEN_CORS_ORIGINS",
        value_delimiter = ',',
        default_value = "*"
    )]
    pub cors_origins: Vec<String>,

    /// How long caches may keep a GET answer of a computing endpoint, in
    /// seconds (`Cache-Control: public, max-age`; 0 sends `no-store`).
    #[arg(long, env = "INBETWEEN_CACHE_MAX_AGE_S", default_value_t = 86_400)]
    pub cache_max_age_s: u64,

    /// Longest request target (path and query) read, in bytes (longer:
    /// 414, which says to POST instead); at most hyper's own 64 KiB.
    #[arg(long, env = "INBETWEEN_MAX_TARGET_BYTES", default_value_t = 32 * 1024)]
    pub max_target_bytes: usize,

    /// Who may frame the playground page: its Content-Security-Policy
    /// `frame-ancestors` sources (`'none'`, `'self'`, origins).
    #[arg(long, env = "INBETWEEN_FRAME_ANCESTORS", default_value = "'self'")]
    pub frame_ancestors: String,

    /// Request headers a page on another origin may send besides
    /// content-type, accept and x-request-id (comma-separated names, an API
    /// key's header for a gateway, say); a header not allowed fails the
    /// browser's CORS preflight.
    #[arg(
        long,
        env = "INBETWEEN_CORS_ALLOW_HEADERS",
        value_delimiter = ',',
        value_parser = header_name
    )]
    pub cors_allow_headers: Vec<String>,

    /// How long a browser may keep a CORS preflight's answer, in seconds
    /// (`Access-Control-Max-Age`; 0 sends none).
    #[arg(long, env = "INBETWEEN_CORS_MAX_AGE_S", default_value_t = 86_400)]
    pub cors_max_age_s: u64,

    /// Log line format.
    #[arg(long, env = "INBETWEEN_LOG_FORMAT", value_enum, default_value_t = LogFormat::Text)]
    pub log_format: LogFormat,

    /// Which log lines are written: a tracing filter such as `info`, `warn`
    /// or `inbetween=debug,tower_http=info` (`inbetween::access` is the one
    /// line per request).
    #[arg(long, env = "INBETWEEN_LOG", default_value = "info")]
    pub log: String,
}

impl Config {
    /// The defaults, as `inbetween` with no flags and no environment has them.
    pub fn defaults() -> Self {
        Self::parse_from(["inbetween"])
    }

    /// The command line and environment of this process; on an error, the
    /// message (naming the environment variable when the bad value came
    /// from one) and exit status 2.
    pub fn from_process() -> Self {
        let args: Vec<String> = std::env::args().collect();
        match Self::try_parse_from(&args) {
            Ok(config) => config,
            Err(e) => match from_environment(&e, &args) {
                Some(message) => {
                    eprint!("{message}");
                    std::process::exit(2);
                }
                None => e.exit(),
            },
        }
    }

    /// The per-request limits of the computation.
    pub fn limits(&self) -> Limits {
        Limits {
            max_keyframes: self.max_keyframes,
            max_samples: self.max_samples,
            max_queries: self.max_queries,
            max_tracks: self.max_tracks,
        }
    }

    /// The request time limit.
    pub fn request_timeout(&self) -> Duration {
        Duration::from_millis(self.request_timeout_ms)
    }

    /// The number of compute slots (`--concurrency-limit`, or the cores).
    pub fn compute_slots(&self) -> usize {
        match self.concurrency_limit {
            0 => std::thread::available_parallelism().map_or(2, |n| n.get()),
            n => n,
        }
    }

    /// `--max-connections`, kept 64 below the open-file limit (for the
    /// listener, logs and whatever else the process opens).
    pub fn effective_max_connections(&self) -> usize {
        let room = open_file_limit().map_or(usize::MAX, |n| n.saturating_sub(64).max(16));
        self.max_connections.min(room).max(1)
    }
}

/// A header name, lower-cased (RFC 9110 field names are case-insensitive).
fn header_name(text: &str) -> Result<String, String> {
    let name = text.trim().to_ascii_lowercase();
    axum::http::HeaderName::from_bytes(name.as_bytes())
        .map(|_| name)
        .map_err(|_| format!("{text:?} is not a header name"))
}

/// The soft limit on open files (`ulimit -n`), from /proc on Linux.
fn open_file_limit() -> Option<usize> {
    let limits = std::fs::read_to_string("/proc/self/limits").ok()?;
    let line = limits.lines().find(|l| l.starts_with("Max open files"))?;
    line.split_whitespace().nth(3)?.parse().ok()
}

/// When a bad value came from an environment variable rather than the
/// command line, clap's message rewritten to name the variable.
fn from_environment(e: &clap::Error, args: &[String]) -> Option<String> {
    if !matches!(
        e.kind(),
        ErrorKind::ValueValidation | ErrorKind::InvalidValue
    ) {
        return None;
    }
    let Some(ContextValue::String(shown)) = e.get(ContextKind::InvalidArg) else {
        return None;
    };
    let long = shown.split_whitespace().next()?.strip_prefix("--")?;
    let flag = format!("--{long}");
    if args
        .iter()
        .any(|a| *a == flag || a.starts_with(&format!("{flag}=")))
    {
        return None;
    }
    let command = Config::command();
    let env = command
        .get_arguments()
        .find(|a| a.get_long() == Some(long))?
        .get_env()?
        .to_string_lossy()
        .into_owned();
    let rendered = e.render().to_string();
    Some(rendered.replace(
        &format!("for '{shown}'"),
        &format!("in the environment variable {env} (the value of {flag})"),
    ))
}
