//! Answers written piece by piece on the blocking pool: the first pieces are
//! computed before the status is sent (so their errors are still problems);
//! a small answer is then complete and goes out whole, a large one is
//! streamed through a bounded channel while it is computed, with at most a
//! few pieces in memory. An error after the status has gone out cuts the
//! body (NDJSON ends with an `{"error": ...}` line), so a client cannot take
//! a truncated answer for a complete one.

use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

use axum::body::{Body, Bytes};
use axum::http::{HeaderName, HeaderValue, header};
use axum::response::Response;
use tokio::sync::{mpsc, oneshot};

use super::admission::{Charge, Slot};
use crate::error::Error;

/// An answer written in pieces.
pub trait Pieces: Send + 'static {
    /// Appends the next piece of the answer to `out`, computing no later
    /// than `deadline`; `Ok(false)` once the answer is complete.
    fn next(&mut self, deadline: Instant, out: &mut Vec<u8>) -> Result<bool, Error>;

    /// The line that ends a stream cut by `error`, for formats that have
    /// one (NDJSON).
    fn error_line(&self, _error: &Error) -> Option<Vec<u8>> {
        None
    }
}

/// Headers of an answer besides its content type.
#[derive(Debug, Default)]
pub struct Head {
    pub content_type: &'static str,
    pub extra: Vec<(HeaderName, HeaderValue)>,
}

/// Bytes written before the status is sent: an answer that fits goes out
/// whole, with a length.
pub const FIRST_PIECES: usize = 256 * 1024;
/// Pieces buffered between the computation and the connection.
pub const PIECES_IN_FLIGHT: usize = 4;

/// What the blocking task needs to keep alive while it writes.
pub struct Hold {
    pub slot: Slot,
    pub charges: Vec<Charge>,
}

/// The head, the first pieces, and whether more follow.
type First = Result<(Head, Vec<u8>, bool), Error>;
/// A piece on its way to the connection.
type Piece = Result<Bytes, std::io::Error>;

/// Builds the answer on the blocking pool with `build` and writes it (see
/// the module doc). `limit` is the computing time limit; a reader that takes
/// nothing for that long is dropped.
pub async fn answer<P: Pieces>(
    hold: Hold,
    deadline: Instant,
    limit: Duration,
    build: impl FnOnce() -> Result<(Head, P), Error> + Send + 'static,
) -> Result<Response, Error> {
    let runtime = tokio::runtime::Handle::current();
    let (head_tx, head_rx) = oneshot::channel::<First>();
    let (tx, rx) = mpsc::channel::<Piece>(PIECES_IN_FLIGHT);
    let finished = Arc::new(AtomicBool::new(false));
    let done = finished.clone();
    tokio::task::spawn_blocking(move || {
        let started = Instant::now();
        if let Some((pieces, _hold)) = first_pieces(hold, deadline, build, head_tx) {
            // Computing time so far; waiting for the reader does not count.
            stream_rest(pieces, started.elapsed(), limit, &runtime, &tx, &done);
        }
    });
    let (head, first, streamed) = head_rx.await.map_err(|_| Error::Internal {
        detail: "the computation stopped before it began".into(),
    })??;
    let body = if streamed {
        streamed_body(first, rx, finished)
    } else {
        Body::from(first)
    };
    Ok(with_head(head, body))
}

/// Builds the answer and writes up to [`FIRST_PIECES`] bytes of it, then
/// sends the head with them. An answer that is complete, or failed, frees
/// `hold` before the head goes (so that the slot is free before the client
/// can ask again) and gives `None`; otherwise the rest to stream, and the
/// hold, kept while it streams.
fn first_pieces<P: Pieces>(
    hold: Hold,
    deadline: Instant,
    build: impl FnOnce() -> Result<(Head, P), Error>,
    head_tx: oneshot::Sender<First>,
) -> Option<(P, Hold)> {
    match begin(deadline, build) {
        Err(e) => {
            drop(hold);
            let _ = head_tx.send(Err(e));
            None
        }
        Ok((head, first, None)) => {
            drop(hold);
            let _ = head_tx.send(Ok((head, first, false)));
            None
        }
        Ok((head, first, Some(rest))) => {
            head_tx.send(Ok((head, first, true))).ok()?;
            Some((rest, hold))
        }
    }
}

/// The head and the first pieces of the answer `build` makes, and the
/// pieces still to write, if any.
fn begin<P: Pieces>(
    deadline: Instant,
    build: impl FnOnce() -> Result<(Head, P), Error>,
) -> Result<(Head, Vec<u8>, Option<P>), Error> {
    let (head, mut pieces) = build()?;
    let mut first = Vec::with_capacity(64 * 1024);
    let mut more = true;
    while more && first.len() < FIRST_PIECES {
        more = pieces.next(deadline, &mut first)?;
    }
    Ok((head, first, more.then_some(pieces)))
}

/// Writes the rest of the pieces into `tx`, each within what is left of
/// `limit` after `computing`, and marks the stream `done` once its last
/// piece (or its error line) is sent. A reader that takes nothing for
/// `limit` ends it.
fn stream_rest<P: Pieces>(
    mut pieces: P,
    mut computing: Duration,
    limit: Duration,
    runtime: &tokio::runtime::Handle,
    tx: &mpsc::Sender<Piece>,
    done: &AtomicBool,
) {
    let send = |item| {
        runtime
            .block_on(tokio::time::timeout(limit, tx.send(item)))
            .is_ok_and(|sent| sent.is_ok())
    };
    let mut more = true;
    while more {
        let began = Instant::now();
        let piece_deadline = began + limit.saturating_sub(computing);
        let mut out = Vec::with_capacity(64 * 1024);
        let item = match pieces.next(piece_deadline, &mut out) {
            Ok(m) => {
                more = m;
                Ok(Bytes::from(out))
            }
            Err(e) => {
                if let Some(line) = pieces.error_line(&e) {
                    // The error line is the stream's honest end.
                    if send(Ok(Bytes::from(line))) {
                        done.store(true, Ordering::Release);
                    }
                    return;
                }
                Err(std::io::Error::other(e.to_string()))
            }
        };
        computing += began.elapsed();
        let failed = item.is_err();
        if !send(item) || failed {
            return;
        }
    }
    done.store(true, Ordering::Release);
}

/// The body of a streamed answer: the first pieces, then what arrives.
/// poll_fn keeps answering None once the channel is done (the body may be
/// polled again after its end). A channel that closes before the producer
/// said it was done (a dropped reader timed out, or a panic) ends the body
/// with an error, so the connection is cut rather than the answer looking
/// complete.
fn streamed_body(first: Vec<u8>, mut rx: mpsc::Receiver<Piece>, finished: Arc<AtomicBool>) -> Body {
    let mut first = Some(Bytes::from(first));
    let mut aborted = false;
    Body::from_stream(futures_util::stream::poll_fn(move |cx| {
        if let Some(piece) = first.take() {
            return std::task::Poll::Ready(Some(Ok(piece)));
        }
        match rx.poll_recv(cx) {
            std::task::Poll::Ready(None) if !aborted && !finished.load(Ordering::Acquire) => {
                aborted = true;
                std::task::Poll::Ready(Some(Err(std::io::Error::other("the stream was cut short"))))
            }
            other => other,
        }
    }))
}

/// An answer written whole.
pub fn whole(head: Head, bytes: Vec<u8>) -> Response {
    with_head(head, Body::from(bytes))
}

fn with_head(head: Head, body: Body) -> Response {
    let mut response = Response::new(body);
    let h = response.headers_mut();
    h.insert(
        header::CONTENT_TYPE,
        HeaderValue::from_static(head.content_type),
    );
    for (name, value) in head.extra {
        h.insert(name, value);
    }
    response
}
