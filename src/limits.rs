//! What one request may ask for, and when its computation must give up.
//! Every layer that checks a request's size reads these, so they live below
//! all of them.

use std::time::Instant;

/// Limits on what one request may ask for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Limits {
    pub max_keyframes: usize,
    pub max_samples: usize,
}

impl Default for Limits {
    fn default() -> Self {
        Self {
            max_keyframes: 100_000,
            max_samples: 1_000_000,
        }
    }
}

/// When a computation must give up, and the limit to report then.
#[derive(Debug, Clone, Copy)]
pub struct Deadline {
    pub at: Instant,
    pub limit_ms: u64,
}
