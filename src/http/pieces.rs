//! The answers of the computing routes as [`Pieces`]: rows of samples or
//! camera frames (CSV, NDJSON, f32, and the camera's JSON `frames`), and the
//! samples' JSON document, written column by column.
//!
//! The JSON document of `/v1/sample` has one array per column (`t`,
//! `values`, `derivatives`, ...), so it is written in passes over the
//! samples: the parameters (and distances) are computed once and kept, 16
//! bytes a sample; each column is then evaluated again chunk by chunk. The
//! bytes are those of the buffered writer (`handlers::sample_json`).

use std::ops::Range;
use std::time::Instant;

use super::encode::{self, number, number_array};
use super::negotiate::Representation;
use super::stream::Pieces;
use crate::compute::SamplePlan;
use crate::compute::camera::{CameraCursors, CameraPlan};
use crate::compute::sample::Cursors;
use crate::curve::Order;
use crate::curve::sampling::SampleSet;
use crate::error::Error;

/// Rows per piece.
pub const CHUNK: usize = 4096;

/// Something whose rows are written chunk by chunk.
pub trait RowSource: Send + 'static {
    /// Number of rows.
    fn count(&self) -> usize;
    /// Appends rows `range` in `representation` to `out`.
    fn write(
        &mut self,
        range: Range<usize>,
        deadline: Instant,
        representation: Representation,
        out: &mut Vec<u8>,
    ) -> Result<(), Error>;
}

/// Rows between a prefix (a CSV header, the head of a JSON document) and
/// a suffix.
pub struct RowPieces<R> {
    pub source: R,
    pub representation: Representation,
    pub prefix: Vec<u8>,
    pub suffix: &'static [u8],
    next_row: usize,
}

impl<R: RowSource> RowPieces<R> {
    pub fn new(
        source: R,
        representation: Representation,
        prefix: Vec<u8>,
        suffix: &'static [u8],
    ) -> Self {
        Self {
            source,
            representation,
            prefix,
            suffix,
            next_row: 0,
        }
    }
}

impl<R: RowSource> Pieces for RowPieces<R> {
    fn next(&mut self, deadline: Instant, out: &mut Vec<u8>) -> Result<bool, Error> {
        out.append(&mut self.prefix);
        let count = self.source.count();
        let start = self.next_row;
        let end = (start + CHUNK).min(count);
        self.source
            .write(start..end, deadline, self.representation, out)?;
        self.next_row = end;
        if end == count {
            out.extend_from_slice(self.suffix);
            return Ok(false);
        }
        Ok(true)
    }

    fn error_line(&self, e: &Error) -> Option<Vec<u8>> {
        (self.representation == Representation::Ndjson).then(|| {
            let line = serde_json::json!({"error": {"status": e.status(), "title": e.title(), "detail": e.detail(), "pointer": e.pointer()}});
            format!("{line}\n").into_bytes()
        })
    }
}

/// The rows of `/v1/sample`.
pub struct SampleRows {
    pub plan: SamplePlan,
    pub cursors: Cursors,
}

impl RowSource for SampleRows {
    fn count(&self) -> usize {
        self.plan.len()
    }

    fn write(
        &mut self,
        range: Range<usize>,
        deadline: Instant,
        representation: Representation,
        out: &mut Vec<u8>,
    ) -> Result<(), Error> {
        let first = range.start;
        let set = self.plan.chunk(range, &mut self.cursors, deadline)?;
        match representation {
            Representation::Csv => encode::csv_rows(&set, out),
            Representation::Ndjson => encode::ndjson_rows(&set, out),
            _ => encode::binary_rows(&set, first, out)?,
        }
        Ok(())
    }
}

/// The frames of `/v1/camera-path`.
pub struct CameraRows {
    pub plan: CameraPlan,
    pub cursors: CameraCursors,
}

impl RowSource for CameraRows {
    fn count(&self) -> usize {
        self.plan.len()
    }

    fn write(
        &mut self,
        range: Range<usize>,
        deadline: Instant,
        representation: Representation,
        out: &mut Vec<u8>,
    ) -> Result<(), Error> {
        let first = range.start;
        for (i, frame) in self
            .plan
            .chunk(range, &mut self.cursors, deadline)?
            .iter()
            .enumerate()
        {
            encode::camera_row(frame, first + i, representation, out)?;
        }
        Ok(())
    }
}

/// One column of the samples' JSON document.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Column {
    T,
    Time,
    Values,
    D1,
    D2,
    ArcLength,
}

impl Column {
    fn key(self) -> &'static [u8] {
        match self {
            Column::T => b"\"t\":[",
            Column::Time => b",\"time\":[",
            Column::Values => b",\"values\":[",
            Column::D1 => b",\"derivatives\":[",
            Column::D2 => b",\"second_derivatives\":[",
            Column::ArcLength => b",\"arc_length\":[",
        }
    }
}

/// The JSON document of `/v1/sample`, written column by column.
pub struct SampleJson {
    plan: SamplePlan,
    columns: Vec<Column>,
    /// The column being written, and the next sample of it.
    column: usize,
    next: usize,
    /// Parameters and distances of every sample, from the first pass.
    ts: Vec<f64>,
    distances: Vec<f64>,
    /// An answer of one piece per column is evaluated once, at the plan's
    /// order, for all its columns (as rows are): kept here between them.
    evaluated: Option<SampleSet>,
    cursors: Cursors,
    head: Vec<u8>,
}

impl SampleJson {
    /// The bytes kept per sample (its parameter and distance).
    pub const BYTES_PER_SAMPLE: usize = 16;
    /// Samples per piece: larger than rows' pieces, since a column's piece
    /// is a fraction of a row's bytes (and fewer pieces cost fewer trips
    /// through the channel).
    pub const CHUNK: usize = 4 * CHUNK;

    pub fn new(plan: SamplePlan) -> Self {
        let mut columns = vec![Column::T];
        if plan.retimed() {
            columns.push(Column::Time);
        }
        columns.push(Column::Values);
        if plan.order >= Order::First {
            columns.push(Column::D1);
        }
        if plan.order == Order::Second {
            columns.push(Column::D2);
        }
        if plan.has_arc_length() {
            columns.push(Column::ArcLength);
        }
        let mut head = Vec::with_capacity(128);
        head.extend_from_slice(b"{\"method\":");
        let _ = serde_json::to_writer(&mut head, plan.method);
        head.extend_from_slice(b",\"dimension\":");
        head.extend_from_slice(plan.curve.dimension().to_string().as_bytes());
        head.extend_from_slice(b",\"domain\":");
        number_array(&mut head, &plan.domain());
        head.extend_from_slice(b",\"count\":");
        head.extend_from_slice(plan.len().to_string().as_bytes());
        head.push(b',');
        let n = plan.len();
        Self {
            plan,
            columns,
            column: 0,
            next: 0,
            ts: Vec::with_capacity(n),
            distances: Vec::new(),
            evaluated: None,
            cursors: Cursors::default(),
            head,
        }
    }

    /// Writes samples `range` of `column`.
    fn write(
        &mut self,
        column: Column,
        range: Range<usize>,
        deadline: Instant,
        out: &mut Vec<u8>,
    ) -> Result<(), Error> {
        // Room for the whole range (its numbers with their commas, and a
        // row's brackets).
        let (per_sample, brackets) = match column {
            Column::T | Column::Time | Column::ArcLength => (1, 0),
            _ => (self.plan.curve.dimension(), 2),
        };
        encode::reserve_numbers(out, range.len() * per_sample, brackets * range.len());
        let sep = |out: &mut Vec<u8>, i: usize| {
            if i > 0 {
                out.push(b',');
            }
        };
        match column {
            Column::T => {
                let (ts, distances) =
                    self.plan
                        .parameters(range.clone(), &mut self.cursors, deadline)?;
                encode::separated(out, &ts, b',', range.start == 0);
                self.ts.extend_from_slice(&ts);
                self.distances.extend_from_slice(&distances);
            }
            Column::Time => {
                let times: Vec<f64> = range.clone().map(|k| self.plan.clock(k)).collect();
                encode::separated(out, &times, b',', range.start == 0);
            }
            Column::ArcLength => {
                encode::separated(out, &self.distances[range.clone()], b',', range.start == 0);
            }
            Column::Values | Column::D1 | Column::D2 => {
                // One piece per column: one evaluation (the derivatives'
                // columns would repeat the values' pass, and the second
                // derivatives' both). Else each column's pass evaluates
                // only what it writes, and nothing is kept.
                let whole = self.plan.len() <= Self::CHUNK;
                let order = match column {
                    _ if whole => self.plan.order,
                    Column::Values => Order::Value,
                    Column::D1 => Order::First,
                    _ => Order::Second,
                };
                let set = match self.evaluated.take() {
                    Some(set) if whole => set,
                    _ => self.plan.evaluate(
                        range.start,
                        self.ts[range.clone()].to_vec(),
                        Vec::new(),
                        order,
                        &mut self.cursors,
                        deadline,
                    )?,
                };
                let rows = match column {
                    Column::Values => &set.values,
                    Column::D1 => &set.d1,
                    _ => &set.d2,
                };
                for (k, row) in rows.chunks_exact(set.dim.max(1)).enumerate() {
                    sep(out, range.start + k);
                    number_array(out, row);
                }
                if whole {
                    self.evaluated = Some(set);
                }
            }
        }
        Ok(())
    }
}

impl Pieces for SampleJson {
    fn next(&mut self, deadline: Instant, out: &mut Vec<u8>) -> Result<bool, Error> {
        out.append(&mut self.head);
        let count = self.plan.len();
        let column = self.columns[self.column];
        if self.next == 0 {
            out.extend_from_slice(column.key());
            // Each evaluating pass sweeps the segments from the start.
            self.cursors.rewind_segment();
        }
        let end = (self.next + Self::CHUNK).min(count);
        self.write(column, self.next..end, deadline, out)?;
        self.next = end;
        if end < count {
            return Ok(true);
        }
        out.push(b']');
        self.column += 1;
        self.next = 0;
        if self.column < self.columns.len() {
            return Ok(true);
        }
        if let Some(length) = self.plan.length() {
            out.extend_from_slice(b",\"length\":");
            number(out, length);
        }
        if let Some(joins) = &self.plan.continuity {
            out.extend_from_slice(b",\"continuity\":");
            let _ = serde_json::to_writer(&mut *out, joins);
        }
        out.push(b'}');
        Ok(false)
    }
}
