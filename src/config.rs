//! Command-line flags and environment variables; `inbetween --help` lists them.

use std::time::Duration;

use clap::error::{ContextKind, ContextValue, ErrorKind};
use clap::{CommandFactory, Parser, ValueEnum};

use crate::compute::Limits;

/// How log lines are written.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum LogFormat {
    /// Human-readable lines.
    Text,
    /// One JSON object per line.
    Json,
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
    /// Address to listen on, `host:port`; a host name is resolved (the
    /// first address that binds is used).
    #[arg(long, env = "INBETWEEN_ADDR", default_value = "127.0.0.1:8080")]
    pub addr: String,

    /// Largest accepted request body, in bytes (larger: 413). The default
    /// fits the keyframe limit in 4-D at full precision: 100000 keys of five
    /// 24-character numbers are 13.8 MB.
    #[arg(long, env = "INBETWEEN_MAX_BODY_BYTES", default_value_t = 16 * 1024 * 1024)]
    pub max_body_bytes: usize,

    /// Most keyframes in one request (more: 413).
    #[arg(long, env = "INBETWEEN_MAX_KEYFRAMES", default_value_t = 100_000)]
    pub max_keyframes: usize,

    /// Most samples in one response (more: 413).
    #[arg(long, env = "INBETWEEN_MAX_SAMPLES", default_value_t = 1_000_000)]
    pub max_samples: usize,

    /// Longest time one API request may take, in milliseconds (then: 503).
    #[arg(long, env = "INBETWEEN_REQUEST_TIMEOUT_MS", default_value_t = 10_000)]
    pub request_timeout_ms: u64,

    /// Most API requests computed at once; more are shed with 503.
    #[arg(long, env = "INBETWEEN_CONCURRENCY_LIMIT", default_value_t = 64)]
    pub concurrency_limit: usize,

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
        }
    }

    /// The request time limit.
    pub fn request_timeout(&self) -> Duration {
        Duration::from_millis(self.request_timeout_ms)
    }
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
