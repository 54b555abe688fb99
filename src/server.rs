//! Running the service: bind, accept, serve each connection, drain on a signal.
//!
//! The accept loop is our own (on hyper-util) so that every connection is
//! bounded as nginx and envoy bound theirs:
//! - a cap on open connections: at it, the idlest connection with nothing
//!   in flight and nothing half-read is closed to admit a new one (nginx's
//!   reusable connections); with none idle, new ones wait in the listen
//!   backlog, which has a size of its own;
//! - a header-read timeout, from a request's first byte to its last header
//!   (a slowloris client is cut);
//! - a keep-alive idle timeout between requests.
//!
//! Draining (SIGTERM, Ctrl-C): `/readyz` turns 503; after SIGTERM the
//! listener stays open for `--drain-delay-ms` (new connections are still
//! served, each answer with `connection: close`); then the listener closes,
//! idle and half-read connections are closed, a request that arrives on a
//! kept-alive connection within the drain window is still answered (with
//! `connection: close`), in-flight requests finish. When the grace period
//! runs out with work still running, [`serve`] says so with an error.

use std::future::Future;
use std::io;
use std::pin::Pin;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, AtomicU64, AtomicUsize, Ordering};
use std::task::{Context, Poll};
use std::time::{Duration, Instant};

use axum::body::Body;
use axum::http::{HeaderValue, Request, Version, header};
use hyper::body::{Frame, Incoming, SizeHint};
use hyper_util::rt::{TokioExecutor, TokioIo};
use hyper_util::server::conn::auto;
use tokio::io::{AsyncRead, AsyncWrite, ReadBuf};
use tokio::net::{TcpListener, TcpSocket, TcpStream};
use tokio::sync::{Semaphore, watch};
use tower::ServiceExt;

use crate::config::Config;
use crate::http::metrics::Rejection;
use crate::http::{App, AppState, router};

/// How often a connection looks at its clocks.
const TICK: Duration = Duration::from_millis(100);

/// Resolves `config.addr` (`host:port`; a host name may have several
/// addresses) and listens on the first address that binds, with the
/// configured backlog.
pub async fn bind(config: &Config) -> io::Result<TcpListener> {
    let mut last = None;
    for addr in tokio::net::lookup_host(config.addr.as_str()).await? {
        let socket = if addr.is_ipv4() {
            TcpSocket::new_v4()?
        } else {
            TcpSocket::new_v6()?
        };
        socket.set_reuseaddr(true)?;
        match socket
            .bind(addr)
            .and_then(|()| socket.listen(config.listen_backlog))
        {
            Ok(listener) => return Ok(listener),
            Err(e) => last = Some(e),
        }
    }
    Err(last.unwrap_or_else(|| {
        io::Error::new(
            io::ErrorKind::AddrNotAvailable,
            format!("{} resolves to no address", config.addr),
        )
    }))
}

/// Milliseconds since the server started: the clock connections share.
#[derive(Clone, Copy)]
struct Clock(Instant);

impl Clock {
    fn now(self) -> u64 {
        self.0.elapsed().as_millis() as u64 + 1
    }
}

/// What a connection's task and its IO and service share.
struct ConnectionState {
    clock: Clock,
    /// Requests whose answer is not yet fully written.
    pending: AtomicUsize,
    /// When a byte was last read or a response finished (ms).
    last_activity: AtomicU64,
    /// When the first byte of a request not yet handed to the service
    /// arrived (ms), 0 when none is being read.
    head_started: AtomicU64,
    /// Chosen to close so that a new connection can be served at the cap.
    evict: AtomicBool,
}

/// The open connections, for closing the idlest at the cap (as nginx does
/// with its reusable connections).
#[derive(Default)]
struct Registry {
    open: std::sync::Mutex<Vec<Arc<ConnectionState>>>,
}

impl Registry {
    fn add(&self, c: &Arc<ConnectionState>) {
        self.open
            .lock()
            .unwrap_or_else(|e| e.into_inner())
            .push(c.clone());
    }

    /// Adds `c` for as long as the returned place is held.
    fn register(self: Arc<Self>, c: &Arc<ConnectionState>) -> Registered {
        self.add(c);
        Registered(self, c.clone())
    }

    fn remove(&self, c: &Arc<ConnectionState>) {
        let mut open = self.open.lock().unwrap_or_else(|e| e.into_inner());
        if let Some(i) = open.iter().position(|o| Arc::ptr_eq(o, c)) {
            open.swap_remove(i);
        }
    }

    /// Marks the idlest idle connection to close (it does at its next tick,
    /// unless a request has started on it meanwhile); whether there was one.
    fn evict_idlest(&self) -> bool {
        let open = self.open.lock().unwrap_or_else(|e| e.into_inner());
        let idlest = open
            .iter()
            .filter(|c| c.idle() && !c.evict.load(Ordering::Relaxed))
            .min_by_key(|c| c.last_activity.load(Ordering::Relaxed));
        idlest.is_some_and(|c| {
            c.evict.store(true, Ordering::Relaxed);
            true
        })
    }
}

/// A connection's place in the [`Registry`] while it is open.
struct Registered(Arc<Registry>, Arc<ConnectionState>);

impl Drop for Registered {
    fn drop(&mut self) {
        self.0.remove(&self.1);
    }
}

/// At most one log line per `period`, and how many events were held back
/// since the last one (a full file table fails every accept; a cap under
/// load evicts on every one).
struct Throttle {
    period: Duration,
    last: Option<Instant>,
    held: u64,
}

impl Throttle {
    fn new(period: Duration) -> Self {
        Self {
            period,
            last: None,
            held: 0,
        }
    }

    /// `Some(events held back since the last line)` when this one may be
    /// logged; `None` (and it is counted) when it may not.
    fn admit(&mut self) -> Option<u64> {
        if self.last.is_some_and(|t| t.elapsed() < self.period) {
            self.held += 1;
            return None;
        }
        self.last = Some(Instant::now());
        Some(std::mem::take(&mut self.held))
    }
}

impl ConnectionState {
    fn new(clock: Clock) -> Self {
        Self {
            clock,
            pending: AtomicUsize::new(0),
            last_activity: AtomicU64::new(clock.now()),
            head_started: AtomicU64::new(0),
            evict: AtomicBool::new(false),
        }
    }

    fn touch(&self) {
        self.last_activity
            .store(self.clock.now(), Ordering::Relaxed);
    }

    /// Nothing in flight and nothing half-read: a kept-alive socket
    /// waiting for its next request, or one that never sent a byte.
    fn idle(&self) -> bool {
        self.pending.load(Ordering::Relaxed) == 0 && self.head_started.load(Ordering::Relaxed) == 0
    }
}

/// A TCP stream that records when bytes arrive.
struct Watched {
    stream: TcpStream,
    state: Arc<ConnectionState>,
}

impl AsyncRead for Watched {
    fn poll_read(
        mut self: Pin<&mut Self>,
        cx: &mut Context<'_>,
        buf: &mut ReadBuf<'_>,
    ) -> Poll<io::Result<()>> {
        let before = buf.filled().len();
        let result = Pin::new(&mut self.stream).poll_read(cx, buf);
        if buf.filled().len() > before {
            let s = &self.state;
            s.touch();
            if s.pending.load(Ordering::Relaxed) == 0 {
                let _ = s.head_started.compare_exchange(
                    0,
                    s.clock.now(),
                    Ordering::Relaxed,
                    Ordering::Relaxed,
                );
            }
        }
        result
    }
}

impl AsyncWrite for Watched {
    fn poll_write(
        mut self: Pin<&mut Self>,
        cx: &mut Context<'_>,
        buf: &[u8],
    ) -> Poll<io::Result<usize>> {
        Pin::new(&mut self.stream).poll_write(cx, buf)
    }

    fn poll_flush(mut self: Pin<&mut Self>, cx: &mut Context<'_>) -> Poll<io::Result<()>> {
        Pin::new(&mut self.stream).poll_flush(cx)
    }

    fn poll_shutdown(mut self: Pin<&mut Self>, cx: &mut Context<'_>) -> Poll<io::Result<()>> {
        Pin::new(&mut self.stream).poll_shutdown(cx)
    }

    fn poll_write_vectored(
        mut self: Pin<&mut Self>,
        cx: &mut Context<'_>,
        bufs: &[io::IoSlice<'_>],
    ) -> Poll<io::Result<usize>> {
        Pin::new(&mut self.stream).poll_write_vectored(cx, bufs)
    }

    fn is_write_vectored(&self) -> bool {
        self.stream.is_write_vectored()
    }
}

/// Counts a request as pending until its response body is dropped (written
/// whole, or abandoned).
struct PendingGuard(Arc<ConnectionState>);

impl Drop for PendingGuard {
    fn drop(&mut self) {
        self.0.pending.fetch_sub(1, Ordering::Relaxed);
        self.0.touch();
    }
}

/// A response body that holds its request's [`PendingGuard`].
struct GuardedBody {
    inner: Body,
    _guard: PendingGuard,
}

impl hyper::body::Body for GuardedBody {
    type Data = axum::body::Bytes;
    type Error = axum::Error;

    fn poll_frame(
        mut self: Pin<&mut Self>,
        cx: &mut Context<'_>,
    ) -> Poll<Option<Result<Frame<Self::Data>, Self::Error>>> {
        Pin::new(&mut self.inner).poll_frame(cx)
    }

    fn is_end_stream(&self) -> bool {
        self.inner.is_end_stream()
    }

    fn size_hint(&self) -> SizeHint {
        self.inner.size_hint()
    }
}

/// Time limits and caps of connections.
#[derive(Debug, Clone, Copy)]
struct ConnectionLimits {
    header_read: Duration,
    keep_alive: Duration,
    /// After draining starts, how long an idle connection is kept for a
    /// request that may already be on its way.
    drain_idle: Duration,
}

/// What the accept loop hands each connection besides its stream and app:
/// the shared clock, the drain signal and the registry of open connections.
struct Accepted {
    clock: Clock,
    draining: watch::Receiver<bool>,
    registry: Arc<Registry>,
    /// The warnings of requests HTTP parsing refused, at most one a second.
    rejections: Arc<std::sync::Mutex<Throttle>>,
}

/// A connection that ended because HTTP parsing refused a request (hyper
/// answers those itself, 400, 414 or 431, before the application): counted
/// by reason, and a warning line at most once a second.
fn note_rejection(
    error: &(dyn std::error::Error + Send + Sync + 'static),
    metrics: &crate::http::metrics::Metrics,
    throttle: &std::sync::Mutex<Throttle>,
) {
    let Some(e) = error.downcast_ref::<hyper::Error>() else {
        return;
    };
    let why = if e.is_parse_too_large() {
        Rejection::TooLarge
    } else if e.is_parse() {
        Rejection::Malformed
    } else {
        return;
    };
    metrics.count_rejection(why);
    let admitted = throttle.lock().map_or(None, |mut t| t.admit());
    if let Some(suppressed) = admitted {
        tracing::warn!(
            reason = why.as_str(),
            suppressed,
            "a request was refused before the application: {e}"
        );
    }
}

/// Serves one connection until it ends, is idle too long, reads a request
/// head too slowly, the drain closes it, or it makes way at the cap.
async fn connection(
    stream: TcpStream,
    app: App,
    state: AppState,
    builder: Arc<auto::Builder<TokioExecutor>>,
    limits: ConnectionLimits,
    Accepted {
        clock,
        mut draining,
        registry,
        rejections,
    }: Accepted,
) {
    let _ = stream.set_nodelay(true);
    let shared = Arc::new(ConnectionState::new(clock));
    let _registered = registry.register(&shared);
    let io = TokioIo::new(Watched {
        stream,
        state: shared.clone(),
    });
    let per_request = shared.clone();
    let metrics = state.metrics.clone();
    let service = hyper::service::service_fn(move |req: Request<Incoming>| {
        let app = app.clone();
        let conn = per_request.clone();
        let state = state.clone();
        conn.pending.fetch_add(1, Ordering::Relaxed);
        conn.head_started.store(0, Ordering::Relaxed);
        let guard = PendingGuard(conn);
        let http1 = req.version() < Version::HTTP_2;
        async move {
            let mut response = app.oneshot(req.map(Body::new)).await?;
            // While draining, HTTP/1 connections close after this answer.
            if http1 && state.is_draining() {
                response
                    .headers_mut()
                    .insert(header::CONNECTION, HeaderValue::from_static("close"));
            }
            Ok::<_, std::convert::Infallible>(response.map(|inner| GuardedBody {
                inner,
                _guard: guard,
            }))
        }
    });
    let conn = builder.serve_connection(io, service);
    tokio::pin!(conn);
    let mut tick = tokio::time::interval(TICK);
    let mut drain_started: Option<u64> = None;
    let mut closing = false;
    loop {
        tokio::select! {
            ended = conn.as_mut() => {
                if let Err(e) = ended {
                    note_rejection(&*e, &metrics, &rejections);
                }
                return;
            }
            changed = draining.changed(), if drain_started.is_none() => {
                if changed.is_err() || *draining.borrow() {
                    drain_started = Some(clock.now());
                }
            }
            _ = tick.tick() => {}
        }
        let now = clock.now();
        let s = &shared;
        if s.pending.load(Ordering::Relaxed) > 0 {
            if drain_started.is_some() && !closing {
                // Finish what is in flight, then close.
                conn.as_mut().graceful_shutdown();
                closing = true;
            }
            continue;
        }
        if s.evict.load(Ordering::Relaxed) && s.idle() {
            return;
        }
        let head = s.head_started.load(Ordering::Relaxed);
        let quiet = now.saturating_sub(s.last_activity.load(Ordering::Relaxed));
        let cut = if head != 0 {
            // A half-read request: too slow, or the server is draining.
            drain_started.is_some() || now - head > limits.header_read.as_millis() as u64
        } else {
            quiet > limits.keep_alive.as_millis() as u64
                || drain_started.is_some_and(|d| now - d > limits.drain_idle.as_millis() as u64)
        };
        if cut {
            return;
        }
    }
}

/// What ends the accepting: a stop that drains at once, or the end of the
/// drain window a [`Stop::Drain`] opens (`/readyz` turns 503 as it opens).
/// True when accepting ends.
async fn stop_or_window_end<S: Into<Stop>>(
    shutdown: Pin<&mut impl Future<Output = S>>,
    window: Pin<&mut tokio::time::Sleep>,
    in_window: &mut bool,
    drain_delay: Duration,
    state: &AppState,
) -> bool {
    if *in_window {
        window.await;
        return true;
    }
    let stop: Stop = shutdown.await.into();
    if stop == Stop::Drain && !drain_delay.is_zero() {
        tracing::info!(
            delay_ms = drain_delay.as_millis() as u64,
            "SIGTERM: /readyz answers 503; draining after the drain window"
        );
        state.start_draining();
        window.reset(tokio::time::Instant::now() + drain_delay);
        *in_window = true;
        return false;
    }
    true
}

/// How a stop was asked for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Stop {
    /// SIGTERM (or a caller's plain future): the drain window, then the drain.
    Drain,
    /// Ctrl-C: the drain at once.
    Now,
}

impl From<()> for Stop {
    fn from((): ()) -> Self {
        Stop::Drain
    }
}

/// Serves on `listener` until `shutdown` completes; then keeps accepting
/// for the drain window (a [`Stop::Drain`] with `--drain-delay-ms` above 0)
/// and drains (see the module doc) for at most the configured grace
/// period. An error when the grace period ran out with requests still in
/// flight.
pub async fn serve<S: Into<Stop>>(
    listener: TcpListener,
    config: Config,
    shutdown: impl Future<Output = S> + Send + 'static,
) -> io::Result<()> {
    let grace = Duration::from_millis(config.shutdown_grace_ms);
    let drain_delay = Duration::from_millis(config.drain_delay_ms);
    let limits = ConnectionLimits {
        header_read: Duration::from_millis(config.header_read_timeout_ms),
        keep_alive: Duration::from_millis(config.keep_alive_timeout_ms),
        drain_idle: Duration::from_millis(config.drain_idle_ms),
    };
    let max_connections = config.effective_max_connections();
    let max_header_bytes = config.max_header_bytes;
    let state = AppState::new(config);
    let app = router(state.clone());
    let mut builder = auto::Builder::new(TokioExecutor::new());
    builder.http1().timer(hyper_util::rt::TokioTimer::new());
    builder
        .http2()
        .timer(hyper_util::rt::TokioTimer::new())
        .max_header_list_size(u32::try_from(max_header_bytes).unwrap_or(u32::MAX));
    let builder = Arc::new(builder);
    let clock = Clock(Instant::now());
    let (drain_tx, drain_rx) = watch::channel(false);
    let slots = Arc::new(Semaphore::new(max_connections));
    let mut tasks = tokio::task::JoinSet::new();
    // Accept errors at most once a second, evictions once every 5 s.
    let mut accept_errors = Throttle::new(Duration::from_secs(1));
    let mut evictions = Throttle::new(Duration::from_secs(5));
    let rejections = Arc::new(std::sync::Mutex::new(Throttle::new(Duration::from_secs(1))));
    tokio::pin!(shutdown);
    // The drain window, once it has begun (until then, never).
    let window = tokio::time::sleep(Duration::from_secs(u64::from(u32::MAX)));
    tokio::pin!(window);
    let mut in_window = false;
    let registry = Arc::new(Registry::default());
    loop {
        let stream = tokio::select! {
            accepted = listener.accept() => match accepted {
                Ok((stream, _)) => stream,
                Err(e) => {
                    if let Some(suppressed) = accept_errors.admit() {
                        tracing::warn!(suppressed, "accept error: {e}");
                    }
                    // Out of file descriptors or similar: let closes catch up.
                    tokio::time::sleep(Duration::from_millis(50)).await;
                    continue;
                }
            },
            end = stop_or_window_end(shutdown.as_mut(), window.as_mut(), &mut in_window, drain_delay, &state) => {
                if end { break } else { continue }
            }
        };
        // At the cap, the idlest idle connection makes way for this one;
        // with none idle, wait for a connection to close.
        let permit = match slots.clone().try_acquire_owned() {
            Ok(p) => p,
            Err(_) => {
                make_way(&registry, &state, &mut evictions, max_connections);
                tokio::select! {
                    p = slots.clone().acquire_owned() => match p {
                        Ok(p) => p,
                        Err(_) => break,
                    },
                    end = stop_or_window_end(shutdown.as_mut(), window.as_mut(), &mut in_window, drain_delay, &state) => {
                        if end { break } else { continue }
                    }
                }
            }
        };
        // Reap finished connections without waiting.
        while tasks.try_join_next().is_some() {}
        let task = connection(
            stream,
            app.clone(),
            state.clone(),
            builder.clone(),
            limits,
            Accepted {
                clock,
                draining: drain_rx.clone(),
                registry: registry.clone(),
                rejections: rejections.clone(),
            },
        );
        tasks.spawn(async move {
            let _permit = permit;
            task.await;
        });
    }
    tracing::info!(
        connections = tasks.len(),
        "shutting down: draining connections"
    );
    state.start_draining();
    drop(listener);
    let _ = drain_tx.send(true);
    finish(tasks, grace).await
}

/// At the cap: asks the idlest idle connection to close, counted and
/// logged (at most once every 5 s), so that the next place goes to the new
/// connection; with none idle, nothing (the new one waits for a close).
fn make_way(
    registry: &Registry,
    state: &AppState,
    evictions: &mut Throttle,
    max_connections: usize,
) {
    if !registry.evict_idlest() {
        return;
    }
    state.metrics.count_eviction();
    if let Some(held) = evictions.admit() {
        tracing::warn!(
            evicted = held + 1,
            max_connections,
            "at the connection cap: closed the idlest idle connection(s) to admit new ones"
        );
    }
}

/// Waits for the draining connections, for at most `grace`: an error (and
/// the rest aborted) when it runs out with some still busy.
async fn finish(mut tasks: tokio::task::JoinSet<()>, grace: Duration) -> io::Result<()> {
    let drained =
        tokio::time::timeout(grace, async { while tasks.join_next().await.is_some() {} }).await;
    if drained.is_ok() {
        return Ok(());
    }
    let open = tasks.len();
    tracing::error!(
        connections = open,
        "grace period over with requests still in flight: exiting anyway"
    );
    tasks.abort_all();
    Err(io::Error::other(format!(
        "the {} ms grace period ran out with {open} connection(s) still busy",
        grace.as_millis()
    )))
}

/// Asks the server at `addr` for `GET /readyz` over HTTP/1.1: `Ok` on a
/// 200, else why not. An address of 0.0.0.0 (or [::]) means this host.
pub fn healthcheck(addr: &str, timeout: Duration) -> io::Result<()> {
    use std::io::{Read, Write};
    use std::net::ToSocketAddrs;
    let target = addr
        .replace("0.0.0.0:", "127.0.0.1:")
        .replace("[::]:", "[::1]:");
    let mut last = io::Error::new(
        io::ErrorKind::NotFound,
        format!("{addr} resolves to no address"),
    );
    for socket in target.to_socket_addrs()? {
        let mut stream = match std::net::TcpStream::connect_timeout(&socket, timeout) {
            Ok(s) => s,
            Err(e) => {
                last = e;
                continue;
            }
        };
        stream.set_read_timeout(Some(timeout))?;
        stream.set_write_timeout(Some(timeout))?;
        stream
            .write_all(b"GET /readyz HTTP/1.1\r\nhost: localhost\r\nconnection: close\r\n\r\n")?;
        let mut head = [0u8; 12];
        stream.read_exact(&mut head)?;
        return if head.starts_with(b"HTTP/1.1 200") {
            Ok(())
        } else {
            Err(io::Error::other(format!(
                "/readyz answered {}",
                String::from_utf8_lossy(&head[9..])
            )))
        };
    }
    Err(last)
}

/// Completes on Ctrl-C ([`Stop::Now`]) or SIGTERM ([`Stop::Drain`]).
pub async fn shutdown_signal() -> Stop {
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
        _ = ctrl_c => Stop::Now,
        _ = terminate => Stop::Drain,
    }
}

#[cfg(test)]
mod registry_tests {
    use super::*;

    fn connection(clock: Clock, last: u64, pending: usize, head: u64) -> Arc<ConnectionState> {
        let c = Arc::new(ConnectionState::new(clock));
        c.last_activity.store(last, Ordering::Relaxed);
        c.pending.store(pending, Ordering::Relaxed);
        c.head_started.store(head, Ordering::Relaxed);
        c
    }

    /// The idlest idle connection is chosen, once; one with an answer in
    /// flight or a request half-read never is, however quiet.
    #[test]
    fn the_idlest_idle_connection_makes_way() {
        let clock = Clock(Instant::now());
        let registry = Registry::default();
        let busy = connection(clock, 1, 1, 0);
        let half_read = connection(clock, 2, 0, 2);
        let idle_old = connection(clock, 10, 0, 0);
        let idle_new = connection(clock, 20, 0, 0);
        for c in [&busy, &half_read, &idle_new, &idle_old] {
            registry.add(c);
        }
        assert!(registry.evict_idlest());
        assert!(idle_old.evict.load(Ordering::Relaxed));
        assert!(registry.evict_idlest());
        assert!(idle_new.evict.load(Ordering::Relaxed));
        assert!(
            !registry.evict_idlest(),
            "only busy and half-read ones are left"
        );
        assert!(!busy.evict.load(Ordering::Relaxed) && !half_read.evict.load(Ordering::Relaxed));
        registry.remove(&idle_old);
        assert_eq!(registry.open.lock().unwrap().len(), 3);
    }
}
