//! Running the service: bind, serve, drain on a signal.

use std::future::Future;

use std::time::Duration;

use tokio::net::TcpListener;
use tokio::sync::oneshot;

use crate::config::Config;
use crate::http::{AppState, router};

/// Resolves `config.addr` (`host:port`; a host name may have several
/// addresses) and listens on the first address that binds.
pub async fn bind(config: &Config) -> std::io::Result<TcpListener> {
    let mut last = None;
    for addr in tokio::net::lookup_host(config.addr.as_str()).await? {
        match TcpListener::bind(addr).await {
            Ok(listener) => return Ok(listener),
            Err(e) => last = Some(e),
        }
    }
    Err(last.unwrap_or_else(|| {
        std::io::Error::new(
            std::io::ErrorKind::AddrNotAvailable,
            format!("{} resolves to no address", config.addr),
        )
    }))
}

/// Serves on `listener` until `shutdown` completes; then refuses new requests
/// with 503, lets in-flight ones finish (for at most the configured grace
/// period) and returns.
pub async fn serve(
    listener: TcpListener,
    config: Config,
    shutdown: impl Future<Output = ()> + Send + 'static,
) -> std::io::Result<()> {
    let grace = Duration::from_millis(config.shutdown_grace_ms);
    let state = AppState::new(config);
    let app = router(state.clone());
    let (fired, on_fire) = oneshot::channel::<()>();
    let graceful = axum::serve(listener, app).with_graceful_shutdown(async move {
        shutdown.await;
        tracing::info!("shutting down: draining in-flight requests");
        state.start_draining();
        let _ = fired.send(());
    });
    let deadline = async move {
        match on_fire.await {
            Ok(()) => tokio::time::sleep(grace).await,
            Err(_) => std::future::pending().await,
        }
    };
    tokio::select! {
        result = graceful => result,
        () = deadline => {
            tracing::warn!("grace period over: exiting with requests still in flight");
            Ok(())
        }
    }
}

/// Completes on Ctrl-C or SIGTERM.
pub async fn shutdown_signal() {
    let ctrl_c = async {
        if tokio::signal::ctrl_c().await.is_err() {
            std::future::pending::<()>().await;
        }
    };
    #[cfg(unix)]
    let terminate = async {
        match tokio::signal::unix::signal(tokio::signal::unix::SignalKind::terminate()) {
            Ok(mut s) => {
                s.recv().await;
            }
            Err(_) => std::future::pending::<()>().await,
        }
    };
    #[cfg(not(unix))]
    let terminate = std::future::pending::<()>();
    tokio::select! {
        _ = ctrl_c => {},
        _ = terminate => {},
    }
}
