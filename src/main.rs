use inbetween::config::{Command, Config, LogFormat};
use inbetween::log_writer::LogWriter;
use tracing_subscriber::EnvFilter;

#[tokio::main]
async fn main() -> std::process::ExitCode {
    let config = Config::from_process();
    if let Some((path, args)) = config.command.as_ref().and_then(Command::request) {
        let args = args.clone();
        return inbetween::cli::run(config, path, &args).await;
    }
    if let Some(Command::Healthcheck { addr, timeout_ms }) = &config.command {
        return match inbetween::server::healthcheck(
            addr,
            std::time::Duration::from_millis(*timeout_ms),
        ) {
            Ok(()) => std::process::ExitCode::SUCCESS,
            Err(e) => {
                eprintln!("unhealthy: {e}");
                std::process::ExitCode::FAILURE
            }
        };
    }
    let filter = match EnvFilter::try_new(&config.log) {
        Ok(f) => f,
        Err(e) => {
            eprintln!(
                "error: invalid log filter {:?} (--log / INBETWEEN_LOG): {e}",
                config.log
            );
            return std::process::ExitCode::from(2);
        }
    };
    let ansi = std::io::IsTerminal::is_terminal(&std::io::stdout());
    // Lines are written by a thread of their own; `_flush` writes what is
    // queued when main returns.
    let (writer, _flush) =
        match LogWriter::spawn(std::io::stdout(), inbetween::log_writer::QUEUE_LINES) {
            Ok(w) => w,
            Err(e) => {
                eprintln!("error: cannot start the log's writer: {e}");
                return std::process::ExitCode::FAILURE;
            }
        };
    let builder = tracing_subscriber::fmt()
        .with_env_filter(filter)
        .with_writer(writer)
        .with_ansi(ansi);
    match config.log_format {
        LogFormat::Json => builder.json().init(),
        LogFormat::Text => builder.init(),
    }
    let listener = match inbetween::server::bind(&config).await {
        Ok(l) => l,
        Err(e) => {
            tracing::error!("cannot listen on {}: {e}", config.addr);
            return std::process::ExitCode::FAILURE;
        }
    };
    let addr = listener
        .local_addr()
        .map(|a| a.to_string())
        .unwrap_or_default();
    tracing::info!(%addr, "inbetween listening");
    match inbetween::server::serve(listener, config, inbetween::server::shutdown_signal()).await {
        Ok(()) => {
            tracing::info!("stopped");
            std::process::ExitCode::SUCCESS
        }
        Err(e) => {
            tracing::error!("server error: {e}");
            std::process::ExitCode::FAILURE
        }
    }
}

/// mimalloc: measured faster than glibc's malloc on the small request
/// (docs/performance.md).
#[global_allocator]
static ALLOCATOR: mimalloc::MiMalloc = mimalloc::MiMalloc;
