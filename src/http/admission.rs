//! Admission of computing requests: compute slots (one per core by
//! default) with a bounded wait queue, and a memory budget that an answer is
//! charged against before it is computed. A request is admitted only once
//! its body has been read whole, so slow uploads never hold a slot.

use std::sync::Arc;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::{Duration, Instant};

use tokio::sync::{OwnedSemaphorePermit, Semaphore};

use crate::error::Error;

/// Compute slots, their wait queue, and the memory budget.
#[derive(Debug)]
pub struct Admission {
    slots: Arc<Semaphore>,
    total: usize,
    waiting: AtomicUsize,
    queue_length: usize,
    queue_wait: Duration,
    memory: Arc<MemoryBudget>,
}

/// A compute slot, held while a request computes (and while its answer is
/// streamed).
#[derive(Debug)]
pub struct Slot {
    _permit: OwnedSemaphorePermit,
}

impl Admission {
    pub fn new(slots: usize, queue_length: usize, queue_wait: Duration, memory: usize) -> Self {
        Self {
            slots: Arc::new(Semaphore::new(slots.max(1))),
            total: slots.max(1),
            waiting: AtomicUsize::new(0),
            queue_length,
            queue_wait,
            memory: Arc::new(MemoryBudget::new(memory)),
        }
    }

    /// A compute slot: at once if one is free, else after waiting in the
    /// queue; 503 when the queue is full or the wait would pass `deadline`
    /// or the queue's wait limit.
    pub async fn slot(&self, deadline: Instant) -> Result<Slot, Error> {
        if let Ok(permit) = self.slots.clone().try_acquire_owned() {
            return Ok(Slot { _permit: permit });
        }
        let place = self.waiting.fetch_add(1, Ordering::AcqRel);
        let _leave = Leave(&self.waiting);
        if place >= self.queue_length {
            return Err(Error::Overloaded {
                detail: format!(
                    "every compute slot is busy and {place} requests are waiting already (the queue holds {}); retry shortly",
                    self.queue_length
                ),
            });
        }
        let started = Instant::now();
        let until = deadline.min(started + self.queue_wait);
        match tokio::time::timeout_at(until.into(), self.slots.clone().acquire_owned()).await {
            Ok(Ok(permit)) => Ok(Slot { _permit: permit }),
            _ => Err(Error::Overloaded {
                detail: format!(
                    "no compute slot came free in {} ms of waiting; retry shortly",
                    started.elapsed().as_millis()
                ),
            }),
        }
    }

    /// The memory budget.
    pub fn memory(&self) -> &Arc<MemoryBudget> {
        &self.memory
    }

    /// Gauges for `/metrics`: (name, help, value).
    pub fn gauges(&self) -> [(&'static str, &'static str, usize); 4] {
        [
            ("inbetween_compute_slots", "Compute slots.", self.total),
            (
                "inbetween_compute_slots_busy",
                "Compute slots taken by requests now.",
                self.total - self.slots.available_permits(),
            ),
            (
                "inbetween_compute_queue_waiting",
                "Requests waiting for a compute slot.",
                self.waiting.load(Ordering::Acquire),
            ),
            (
                "inbetween_memory_budget_used_bytes",
                "Bytes of the memory budget charged to answers in progress.",
                self.memory.used(),
            ),
        ]
    }
}

/// Leaves the wait queue when dropped.
struct Leave<'a>(&'a AtomicUsize);

impl Drop for Leave<'_> {
    fn drop(&mut self) {
        self.0.fetch_sub(1, Ordering::AcqRel);
    }
}

/// Bytes that answers in progress may hold together.
#[derive(Debug)]
pub struct MemoryBudget {
    limit: usize,
    used: AtomicUsize,
}

/// A share of the [`MemoryBudget`], given back when dropped.
#[derive(Debug)]
pub struct Charge {
    budget: Arc<MemoryBudget>,
    bytes: usize,
}

impl Drop for Charge {
    fn drop(&mut self) {
        self.budget.used.fetch_sub(self.bytes, Ordering::AcqRel);
    }
}

impl MemoryBudget {
    pub fn new(limit: usize) -> Self {
        Self {
            limit,
            used: AtomicUsize::new(0),
        }
    }

    /// The budget, in bytes.
    pub fn limit(&self) -> usize {
        self.limit
    }

    /// Charges `bytes`, or 503 when that would pass the budget. A request
    /// larger than the whole budget is a 413: it can never be served.
    pub fn charge(self: &Arc<Self>, bytes: usize) -> Result<Charge, Error> {
        if bytes > self.limit {
            return Err(Error::TooLarge {
                detail: format!(
                    "the answer needs about {} MiB, more than the server's memory budget of {} MiB; ask for fewer samples or a streamed representation (text/csv, application/x-ndjson, application/octet-stream)",
                    bytes >> 20,
                    self.limit >> 20
                ),
                pointer: Some("/samples".into()),
            });
        }
        let mut used = self.used.load(Ordering::Acquire);
        loop {
            if used + bytes > self.limit {
                return Err(Error::Overloaded {
                    detail: format!(
                        "the answers in progress use the memory budget ({} of {} MiB); retry shortly",
                        used >> 20,
                        self.limit >> 20
                    ),
                });
            }
            match self.used.compare_exchange_weak(
                used,
                used + bytes,
                Ordering::AcqRel,
                Ordering::Acquire,
            ) {
                Ok(_) => {
                    return Ok(Charge {
                        budget: self.clone(),
                        bytes,
                    });
                }
                Err(now) => used = now,
            }
        }
    }

    /// Bytes charged now.
    pub fn used(&self) -> usize {
        self.used.load(Ordering::Acquire)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_budget_is_shared_and_given_back() {
        let budget = Arc::new(MemoryBudget::new(100));
        let a = budget.charge(60).unwrap();
        assert!(matches!(budget.charge(50), Err(Error::Overloaded { .. })));
        assert!(matches!(budget.charge(101), Err(Error::TooLarge { .. })));
        drop(a);
        assert_eq!(budget.used(), 0);
        let _b = budget.charge(100).unwrap();
    }

    #[tokio::test]
    async fn slots_queue_then_shed() {
        let admission = Admission::new(1, 1, Duration::from_millis(50), 1 << 20);
        let deadline = Instant::now() + Duration::from_secs(60);
        let held = admission.slot(deadline).await.unwrap();
        // One may wait; it gives up after the queue's wait limit.
        let started = Instant::now();
        assert!(matches!(
            admission.slot(deadline).await,
            Err(Error::Overloaded { .. })
        ));
        assert!(started.elapsed() >= Duration::from_millis(50));
        drop(held);
        let _again = admission.slot(deadline).await.unwrap();
    }
}
