//! What one request may ask for, and when its computation must give up.
//! Every layer that checks a request's size reads these, so they live below
//! all of them.

use std::time::Instant;

use crate::error::Error;

/// Limits on what one request may ask for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Limits {
    pub max_keyframes: usize,
    pub max_samples: usize,
    /// Most queries one `/v1/query` request may ask.
    pub max_queries: usize,
    /// Most tracks one `/v1/animation` request may carry.
    pub max_tracks: usize,
}

impl Default for Limits {
    fn default() -> Self {
        Self {
            max_keyframes: 100_000,
            max_samples: 1_000_000,
            max_queries: 1000,
            max_tracks: 1000,
        }
    }
}

impl Limits {
    /// Refuses (413 at `/keyframes`) `n` keyframes over the limit: the check
    /// of every endpoint's keys once they are read. (The parser also stops
    /// reading a list at the limit, so that an oversized one is never held
    /// whole: `api::parse::from_slice_limited`.)
    pub fn check_keyframes(&self, n: usize) -> Result<(), Error> {
        if n > self.max_keyframes {
            return Err(Error::too_large(
                "/keyframes",
                format!("{n} keyframes exceed the limit of {}", self.max_keyframes),
            ));
        }
        Ok(())
    }

    /// Refuses (413 at `/tracks`) `n` tracks over the limit (the list is
    /// bounded by the body's size, as queries are).
    pub fn check_tracks(&self, n: usize) -> Result<(), Error> {
        if n > self.max_tracks {
            return Err(Error::too_large(
                "/tracks",
                format!("{n} tracks exceed the limit of {}", self.max_tracks),
            ));
        }
        Ok(())
    }

    /// Refuses (413 at `/queries`) `n` queries over the limit. The list is
    /// read whole first: it is bounded by the body's size, and a query is
    /// a few dozen bytes.
    pub fn check_queries(&self, n: usize) -> Result<(), Error> {
        if n > self.max_queries {
            return Err(Error::too_large(
                "/queries",
                format!("{n} queries exceed the limit of {}", self.max_queries),
            ));
        }
        Ok(())
    }
}

/// When a computation must give up, and the limit to report then.
#[derive(Debug, Clone, Copy)]
pub struct Deadline {
    pub at: Instant,
    pub limit_ms: u64,
}
