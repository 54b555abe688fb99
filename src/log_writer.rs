//! The log's writer: each formatted line is handed to one thread of its own
//! that writes it to stdout, so that no request waits on stdout (a pipe to a
//! slow collector, a paused terminal), and lines that arrive together share
//! one `write`.
//!
//! The queue holds at most [`QUEUE_LINES`] lines. When stdout falls that far
//! behind, further lines are dropped, not waited for, and counted; the
//! writer then logs how many (a warning of its own, in the log's format).
//! At exit, [`FlushOnDrop`] waits a bounded time for what is queued.
//! The same design as tracing-appender's `non_blocking` (lossy by default),
//! which is not among this build's crates.

use std::io::{self, Write};
use std::sync::Arc;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::mpsc::{self, Receiver, SyncSender, TrySendError};
use std::time::{Duration, Instant};

use tracing_subscriber::fmt::MakeWriter;

/// Lines the queue holds (a line is a few hundred bytes: a few MiB at most).
pub const QUEUE_LINES: usize = 16 * 1024;

/// How long the exit waits for queued lines to be written.
const FLUSH_WAIT: Duration = Duration::from_secs(1);

/// How long the writing thread lets lines gather after writing a batch.
const GATHER: Duration = Duration::from_millis(5);

enum Message {
    Line(Vec<u8>),
    /// Write everything before this, then answer.
    Flush(mpsc::Sender<()>),
}

/// The writer the log's formatter writes each line to (a
/// [`MakeWriter`]): one line, one message to the writing thread.
#[derive(Clone)]
pub struct LogWriter {
    queue: SyncSender<Message>,
    dropped: Arc<AtomicU64>,
}

/// Flushes the log when dropped (at the end of `main`).
pub struct FlushOnDrop {
    queue: SyncSender<Message>,
}

impl LogWriter {
    /// Starts the thread writing to `out`, with a queue of `capacity` lines.
    pub fn spawn<W: Write + Send + 'static>(
        out: W,
        capacity: usize,
    ) -> io::Result<(LogWriter, FlushOnDrop)> {
        let (queue, lines) = mpsc::sync_channel(capacity);
        let dropped = Arc::new(AtomicU64::new(0));
        let counted = dropped.clone();
        std::thread::Builder::new()
            .name("log-writer".into())
            .spawn(move || write_lines(out, lines, &counted))?;
        Ok((
            LogWriter {
                queue: queue.clone(),
                dropped,
            },
            FlushOnDrop { queue },
        ))
    }

    /// Lines dropped so far because the queue was full.
    pub fn dropped(&self) -> u64 {
        self.dropped.load(Ordering::Relaxed)
    }
}

/// The writing thread: takes what is queued, writes it through one buffer,
/// flushes when the queue is empty; reports lines dropped since its last
/// report.
fn write_lines<W: Write>(out: W, lines: Receiver<Message>, dropped: &AtomicU64) {
    let mut out = io::BufWriter::with_capacity(64 * 1024, out);
    let mut reported = 0;
    while let Ok(first) = lines.recv() {
        let mut next = Some(first);
        while let Some(message) = next {
            match message {
                // A line that cannot be written (stdout closed) is lost;
                // nothing else can be done with it.
                Message::Line(line) => {
                    let _ = out.write_all(&line);
                }
                Message::Flush(done) => {
                    let _ = out.flush();
                    let _ = done.send(());
                }
            }
            next = lines.try_recv().ok();
        }
        let _ = out.flush();
        let total = dropped.load(Ordering::Relaxed);
        if total > reported {
            tracing::warn!(
                dropped = total - reported,
                "log lines dropped: stdout took them more slowly than they were made"
            );
            reported = total;
        }
        // Lines gather meanwhile: one `write` for many, and a request that
        // queues one does not have to wake this thread.
        std::thread::sleep(GATHER);
    }
}

impl FlushOnDrop {
    /// Waits at most `wait` for the lines queued so far to be written:
    /// whether they were.
    fn flush(&self, wait: Duration) -> bool {
        let until = Instant::now() + wait;
        let (done, written) = mpsc::channel();
        let mut message = Message::Flush(done);
        loop {
            match self.queue.try_send(message) {
                Ok(()) => break,
                Err(TrySendError::Full(m)) if Instant::now() < until => {
                    message = m;
                    std::thread::sleep(Duration::from_millis(1));
                }
                Err(_) => return false,
            }
        }
        written
            .recv_timeout(until.saturating_duration_since(Instant::now()))
            .is_ok()
    }
}

impl Drop for FlushOnDrop {
    fn drop(&mut self) {
        self.flush(FLUSH_WAIT);
    }
}

/// One line being formatted; queued whole when dropped.
pub struct Line<'a> {
    writer: &'a LogWriter,
    bytes: Vec<u8>,
}

impl Write for Line<'_> {
    fn write(&mut self, buf: &[u8]) -> io::Result<usize> {
        self.bytes.extend_from_slice(buf);
        Ok(buf.len())
    }

    fn flush(&mut self) -> io::Result<()> {
        Ok(())
    }
}

impl Drop for Line<'_> {
    fn drop(&mut self) {
        if self.bytes.is_empty() {
            return;
        }
        let line = std::mem::take(&mut self.bytes);
        // Full, or (past the end of the writing thread) disconnected.
        if self.writer.queue.try_send(Message::Line(line)).is_err() {
            self.writer.dropped.fetch_add(1, Ordering::Relaxed);
        }
    }
}

impl<'a> MakeWriter<'a> for LogWriter {
    type Writer = Line<'a>;

    fn make_writer(&'a self) -> Line<'a> {
        Line {
            writer: self,
            bytes: Vec::new(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::sync::Mutex;

    /// A writer into shared memory that blocks while `gate` is held, and
    /// says when it was first called.
    #[derive(Clone, Default)]
    struct Gated {
        bytes: Arc<Mutex<Vec<u8>>>,
        gate: Arc<Mutex<()>>,
        entered: Arc<std::sync::atomic::AtomicBool>,
    }

    impl Write for Gated {
        fn write(&mut self, buf: &[u8]) -> io::Result<usize> {
            self.entered.store(true, Ordering::SeqCst);
            let _open = self.gate.lock().unwrap_or_else(|e| e.into_inner());
            self.bytes
                .lock()
                .unwrap_or_else(|e| e.into_inner())
                .extend_from_slice(buf);
            Ok(buf.len())
        }

        fn flush(&mut self) -> io::Result<()> {
            Ok(())
        }
    }

    fn line(writer: &LogWriter, text: &str) {
        let mut line = writer.make_writer();
        // As the formatter may: a line in several writes.
        let (head, tail) = text.split_at(text.len() / 2);
        line.write_all(head.as_bytes()).unwrap();
        line.write_all(tail.as_bytes()).unwrap();
    }

    #[test]
    fn lines_arrive_whole_and_in_order() {
        let out = Gated::default();
        let (writer, flush) = LogWriter::spawn(out.clone(), 64).unwrap();
        let expected: String = (0..1000).map(|i| format!("line {i}\n")).collect();
        for i in 0..1000 {
            loop {
                let before = writer.dropped();
                line(&writer, &format!("line {i}\n"));
                if writer.dropped() == before {
                    break;
                }
                // The queue was full: this test wants every line, so it
                // waits and sends the line again.
                std::thread::sleep(Duration::from_millis(1));
            }
        }
        assert!(flush.flush(Duration::from_secs(60)));
        let written = String::from_utf8(out.bytes.lock().unwrap().clone()).unwrap();
        assert_eq!(written, expected);
    }

    #[test]
    fn a_stuck_stdout_drops_lines_instead_of_blocking() {
        let out = Gated::default();
        let gate = out.gate.lock().unwrap();
        let (writer, flush) = LogWriter::spawn(out.clone(), 4).unwrap();
        // The thread takes the first line and is stuck writing it.
        line(&writer, "first\n");
        let waiting = Instant::now();
        while !out.entered.load(Ordering::SeqCst) {
            assert!(waiting.elapsed() < Duration::from_secs(60), "never written");
            std::thread::sleep(Duration::from_millis(1));
        }
        // Then the queue takes four of ten lines, six are dropped, and none
        // of the ten calls waits.
        for i in 0..10 {
            line(&writer, &format!("line {i}\n"));
        }
        assert_eq!(writer.dropped(), 6);
        // Once stdout moves, what was kept is written, in order.
        drop(gate);
        assert!(flush.flush(Duration::from_secs(60)));
        let written = String::from_utf8(out.bytes.lock().unwrap().clone()).unwrap();
        assert_eq!(written, "first\nline 0\nline 1\nline 2\nline 3\n");
    }

    #[test]
    fn the_exit_does_not_wait_for_a_stuck_stdout_beyond_its_limit() {
        let out = Gated::default();
        let _gate = out.gate.lock().unwrap();
        let (writer, flush) = LogWriter::spawn(out.clone(), 1).unwrap();
        line(&writer, "stuck\n");
        line(&writer, "queued\n");
        // Whatever the timing, the flush cannot complete while the gate is
        // held: it returns false after its wait, not never.
        assert!(!flush.flush(Duration::from_millis(50)));
    }
}
