//! `/v1/sample` as a plan: the curve, a lazy grid and how its offsets become
//! parameters. Samples are produced in chunks, so a streamed answer needs
//! memory for one chunk, not for the whole request.

pub mod gltf;

use std::ops::Range;
use std::time::Instant;

use crate::api::{GltfOptions, Parameterization, SampleRequest, Samples};
use crate::curve::arc_length::{ArcLengthError, ArcLengthTable, piece_length};
use crate::curve::easing::Easing;
use crate::curve::sampling::{self, EvaluateError, Extrapolate, Grid, SampleSet, SegmentCursor};
use crate::curve::{Curve, Order, Point};
use crate::error::Error;

use super::{DEFAULT_COUNT, DEFAULT_FPS, Sampled, build};
use crate::limits::{Deadline, Limits};

/// How many parameters are computed between two looks at the clock.
const CLOCK_STRIDE: usize = 64;
/// How many samples of a time grid are placed between two looks at the clock.
const DEADLINE_STRIDE: usize = 4096;

/// Where an out-of-domain sample's error points.
#[derive(Debug, Clone, Copy)]
enum OutsidePointer {
    /// At the sample itself, `/samples/t/<i>`.
    Explicit,
    /// At the field that made the grid reach past the domain.
    Field(&'static str),
}

impl OutsidePointer {
    fn at(self, i: usize) -> String {
        match self {
            OutsidePointer::Explicit => format!("/samples/t/{i}"),
            OutsidePointer::Field(f) => f.to_string(),
        }
    }
}

/// The offsets of the samples.
enum Offsets {
    /// `samples.t`: absolute times.
    Explicit(Vec<f64>),
    /// Offsets from the start, in time or (with a length) in distance.
    Grid(Grid),
    /// Such offsets, each given: a retimed plan's grid at another clock's
    /// times ([`SamplePlan::on_clock`]).
    Given(Vec<f64>),
}

impl Offsets {
    fn len(&self) -> usize {
        match self {
            Offsets::Explicit(t) | Offsets::Given(t) => t.len(),
            Offsets::Grid(g) => g.len(),
        }
    }
}

/// Work that grows with the samples and the cost of one evaluation (de
/// Casteljau's is quadratic in the degree) is held to the budget up front.
pub(crate) fn affordable(samples: usize, curve: &dyn Curve) -> Result<(), Error> {
    let cost = curve.cost().max(1.0);
    if samples as f64 * cost <= crate::curve::WORK_BUDGET {
        return Ok(());
    }
    Err(Error::too_large(
        "/samples",
        format!(
            "{samples} samples of this curve are too much work for one request (an evaluation costs about {cost:.0} operations): it takes at most {} samples",
            (crate::curve::WORK_BUDGET / cost).floor()
        ),
    ))
}

/// Everything needed to produce the samples of one request.
pub struct SamplePlan {
    pub method: &'static str,
    pub curve: Box<dyn Curve>,
    pub continuity: Option<Vec<&'static str>>,
    /// The keyframe values as drawn (after the transform).
    pub keys: Vec<Point>,
    pub order: Order,
    extrapolate: Extrapolate,
    offsets: Offsets,
    /// The grid's span (domain length, duration, or curve length).
    span: f64,
    easing: Option<Easing>,
    table: Option<ArcLengthTable>,
    /// The grid is in distance along the curve.
    by_distance: bool,
    /// The curve's domain, kept at hand for every sample.
    domain: [f64; 2],
    pointer: OutsidePointer,
    deadline: Deadline,
    /// Seconds per grid offset (1 on a time grid).
    clock_scale: f64,
    /// The frame rate of an fps grid.
    fps: Option<f64>,
    /// The request's glTF options, checked.
    gltf: GltfOptions,
}

/// The derivatives asked for, as an [`Order`].
pub(crate) fn order_of(derivatives: u8) -> Result<Order, Error> {
    match derivatives {
        0 => Ok(Order::Value),
        1 => Ok(Order::First),
        2 => Ok(Order::Second),
        n => Err(Error::unprocessable(
            "/derivatives",
            format!("derivatives must be 0, 1 or 2, got {n}"),
        )),
    }
}

/// Given times (`samples.t`) are sampled as they are: neither spread by
/// arc length nor retimed by an easing.
fn check_given_times(spec: &Samples, by_distance: bool, eased: bool) -> Result<(), Error> {
    if spec.t.is_some() && by_distance {
        return Err(Error::unprocessable(
            "/parameterization",
            "arc_length spreads its own samples; it cannot be combined with samples.t",
        ));
    }
    if spec.t.is_some() && eased {
        return Err(Error::unprocessable(
            "/easing",
            "easing retimes a sample grid; it cannot be combined with samples.t",
        ));
    }
    Ok(())
}

/// The grid's size in time, within the limits and affordable on `curve`:
/// checked before an arc-length table is built, since the grid in distance
/// has the same size (but for a step, a distance known with the length).
fn checked_count(spec: &Samples, curve: &dyn Curve, limits: &Limits) -> Result<usize, Error> {
    let [a, b] = curve.domain();
    let count = grid(spec, b - a, None, a, limits)?.0.len();
    affordable(count, curve)?;
    Ok(count)
}

/// How many distances the arc-length table will be inverted at: the
/// grid's count, or for a step in distance (whose count is unknown before
/// the length) as many as there may be.
fn inversions_asked(spec: &Samples, curve: &dyn Curve, limits: &Limits) -> Result<usize, Error> {
    if spec.step.is_some() {
        return Ok(usize::MAX);
    }
    checked_count(spec, curve, limits)
}

/// The arc-length table of `curve`, to be inverted at `inversions`
/// distances; a length that is not finite is refused.
fn arc_table(
    curve: &dyn Curve,
    inversions: usize,
    deadline: Deadline,
) -> Result<ArcLengthTable, Error> {
    let table =
        ArcLengthTable::new(curve, deadline.at, inversions).map_err(|e| arc_error(e, deadline))?;
    if !table.length().is_finite() {
        return Err(arc_error(ArcLengthError::NotFinite, deadline));
    }
    Ok(table)
}

/// Where a sweep is, carried from one chunk to the next.
#[derive(Debug, Clone, Copy, Default)]
pub struct Cursors {
    segment: usize,
    distance: usize,
    inverse: usize,
}

impl Cursors {
    /// Back to the first segment, for another evaluating pass.
    pub fn rewind_segment(&mut self) {
        self.segment = 0;
    }
}

impl SamplePlan {
    /// Validates the request and plans its samples (nothing is evaluated yet,
    /// except the arc-length table when one is needed).
    pub fn new(req: SampleRequest, limits: &Limits, deadline: Deadline) -> Result<Self, Error> {
        Self::with_domain(req, limits, deadline, None)
    }

    /// [`SamplePlan::new`], with the parameter range that control points
    /// span when their params give none (default [0, 1]).
    pub fn with_domain(
        mut req: SampleRequest,
        limits: &Limits,
        deadline: Deadline,
        default_domain: Option<[f64; 2]>,
    ) -> Result<Self, Error> {
        let gltf = req.gltf.take().unwrap_or_default();
        gltf.check()?;
        let (method, built, map) = build(req.curve(), limits, default_domain, req.extrapolate)?;
        let keys = req
            .keyframes
            .iter()
            .map(|k| {
                map.as_ref()
                    .map_or(k.value.data, |m| m.point(&k.value.data))
            })
            .collect();
        let curve = built.curve;
        let order = order_of(req.derivatives)?;
        let spec = match req.samples {
            // Absent: the default count. Present, it names its form.
            Some(s) if s == Samples::default() => {
                return Err(Error::unprocessable(
                    "/samples",
                    "samples is empty: give one of count, fps (with optional duration), step or t, or leave samples out for 100 points",
                ));
            }
            given => given.unwrap_or_default(),
        };
        let by_distance = req.parameterization == Parameterization::ArcLength;
        let easing = req
            .easing
            .as_ref()
            .map(|e| e.easing("/easing"))
            .transpose()?;
        check_given_times(&spec, by_distance, easing.is_some())?;
        // Without arc length as the parameter the table (when asked for) is
        // asked for distances alone, no inversions.
        let inversions = if by_distance {
            inversions_asked(&spec, curve.as_ref(), limits)?
        } else {
            checked_count(&spec, curve.as_ref(), limits)?;
            0
        };
        let table = if by_distance || req.include_arc_length {
            Some(arc_table(curve.as_ref(), inversions, deadline)?)
        } else {
            None
        };
        let [a, b] = curve.domain();
        // A path of length 0 has no distance to spread samples over: use time.
        let length = table
            .as_ref()
            .map(|t| t.length())
            .filter(|&l| by_distance && l > 0.0);
        // Times are offsets from a; distances from 0.
        let origin = if length.is_some() { 0.0 } else { a };
        let (offsets, span, pointer) = grid(&spec, b - a, length, origin, limits)?;
        affordable(offsets.len(), curve.as_ref())?;
        let fps_mode = spec.fps.is_some() || spec.duration.is_some();
        // A grid in distance is shown over the duration (fps) or the domain.
        let clock_scale = match length {
            Some(l) if fps_mode => spec.duration.unwrap_or(b - a) / l,
            Some(l) => (b - a) / l,
            None => 1.0,
        };
        let extrapolate = req.extrapolate;
        Self {
            method,
            curve,
            continuity: built.continuity,
            keys,
            order,
            extrapolate,
            offsets,
            span,
            easing,
            table,
            by_distance: length.is_some(),
            domain: [a, b],
            pointer,
            deadline,
            clock_scale,
            fps: fps_mode.then(|| spec.fps.unwrap_or(DEFAULT_FPS)),
            gltf,
        }
        .inside_when_asked()
    }

    /// The plan, or (under `extrapolate: "error"`, on a time grid) the error
    /// of its first sample outside the domain, before anything is produced.
    fn inside_when_asked(self) -> Result<Self, Error> {
        if self.extrapolate != Extrapolate::Error || self.by_distance {
            return Ok(self);
        }
        let [a, b] = self.domain;
        let outside = |t: f64| !(a..=b).contains(&sampling::snap_to_ends(t, a, b));
        let Some(i) = (0..self.len()).find(|&i| outside(self.time_of(self.offset(i)))) else {
            return Ok(self);
        };
        // Blame the easing when the grid point itself was inside.
        let uneased = self.time_of(self.grid_offset(i));
        let pointer = if self.easing.is_some() && !outside(uneased) {
            "/easing".to_string()
        } else {
            self.pointer.at(i)
        };
        Err(Error::unprocessable(
            pointer,
            format!(
                "sample {i} lies outside the domain [{a:?}, {b:?}] and extrapolate is \"error\""
            ),
        ))
    }

    /// Number of samples.
    pub fn len(&self) -> usize {
        self.offsets.len()
    }

    /// Whether there are no samples.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The curve's domain.
    pub fn domain(&self) -> [f64; 2] {
        self.curve.domain()
    }

    /// The curve's length, when arc length was asked for.
    pub fn length(&self) -> Option<f64> {
        self.table.as_ref().map(|t| t.length())
    }

    /// Fresh cursors for a sweep.
    pub fn cursors(&self) -> Cursors {
        Cursors::default()
    }

    /// Whether samples carry their distance from the start.
    pub fn has_arc_length(&self) -> bool {
        self.table.is_some()
    }

    /// Offset k after easing.
    fn offset(&self, k: usize) -> f64 {
        self.eased(self.grid_offset(k))
    }

    /// The easing the grid is retimed by (none on an empty span or given t).
    fn grid_easing(&self) -> Option<Easing> {
        self.easing.filter(|_| self.span > 0.0 && !self.explicit())
    }

    /// A grid offset after easing.
    fn eased(&self, o: f64) -> f64 {
        match self.grid_easing() {
            Some(e) => self.span * e.apply(o / self.span),
            None => o,
        }
    }

    /// Offset k before easing (explicit t: the time itself).
    fn grid_offset(&self, k: usize) -> f64 {
        match &self.offsets {
            Offsets::Explicit(t) | Offsets::Given(t) => t[k],
            Offsets::Grid(g) => g.get(k),
        }
    }

    fn explicit(&self) -> bool {
        matches!(self.offsets, Offsets::Explicit(_))
    }

    /// Offsets `range` (each [`SamplePlan::offset`]), each through `f`,
    /// appended to `out`: a grid without easing in one loop
    /// ([`Grid::extend`]), anything else offset by offset.
    fn offsets_into(&self, range: Range<usize>, out: &mut Vec<f64>, f: impl Fn(f64) -> f64) {
        match (&self.offsets, self.easing) {
            (Offsets::Grid(grid), None) => grid.extend(range, out, f),
            _ => out.extend(range.map(|k| f(self.offset(k)))),
        }
    }

    /// The time of an offset on a time grid.
    fn time_of(&self, o: f64) -> f64 {
        if self.explicit() {
            o
        } else {
            self.grid_time()(o)
        }
    }

    /// The time of a grid offset: the domain's start plus it, and the
    /// end of the span the end of the domain exactly.
    fn grid_time(&self) -> impl Fn(f64) -> f64 + use<> {
        let [a, b] = self.domain;
        let (span, exact_end) = (self.span, self.span == b - a);
        move |o| if exact_end && o == span { b } else { a + o }
    }

    /// When sample k is shown: its time on a time grid (before any
    /// easing) or as asked (`samples.t`); on a grid in distance, its frame
    /// time (fps) or its share of the domain's duration at constant speed.
    pub fn clock(&self, k: usize) -> f64 {
        let o = self.grid_offset(k);
        if self.by_distance {
            self.domain[0] + o * self.clock_scale
        } else {
            self.time_of(o)
        }
    }

    /// How fast the curve's parameter runs against the clock at sample k,
    /// `dt/dtau`, where the curve's speed there is `speed` (the chain rule
    /// through the time map: an easing's slope; by distance, the distance's
    /// rate over the speed).
    pub fn parameter_rate(&self, k: usize, speed: f64) -> f64 {
        let o = self.grid_offset(k);
        let slope = self.grid_easing().map_or(1.0, |e| e.slope(o / self.span));
        if self.by_distance {
            slope / self.clock_scale / speed
        } else {
            slope
        }
    }

    /// The clock time the whole grid covers (the time span, or the
    /// duration a grid in distance is shown over).
    pub fn clock_span(&self) -> f64 {
        if self.by_distance {
            self.span * self.clock_scale
        } else {
            self.span
        }
    }

    /// The curve's parameter at clock time `clock` (the map [`SamplePlan::clock`]
    /// gives samples, at any time; held at the ends of the grid).
    pub fn parameter_at_clock(&self, clock: f64) -> f64 {
        let [a, b] = self.domain;
        let eased = self.eased(self.grid_offset_at_clock(clock));
        match self.table.as_ref().filter(|_| self.by_distance) {
            Some(table) => table.parameter_at(self.curve.as_ref(), eased, &mut 0),
            None => self.grid_time()(eased).clamp(a, b),
        }
    }

    /// The grid offset (before easing) shown at clock time `clock`, held at
    /// the grid's ends.
    fn grid_offset_at_clock(&self, clock: f64) -> f64 {
        let o = match self.by_distance {
            true if self.clock_scale > 0.0 => (clock - self.domain[0]) / self.clock_scale,
            true => self.span,
            false => clock - self.domain[0],
        };
        o.clamp(0.0, self.span)
    }

    /// The plan with its samples at the clock times `clock` instead of its
    /// grid's: each the grid offset [`SamplePlan::parameter_at_clock`] maps
    /// it to, so that a retimed flight's frames fall on another clock
    /// (`/v1/animation`'s camera tracks), their clock, rates and look-ahead
    /// its own.
    pub fn on_clock(mut self, clock: &[f64]) -> Self {
        let offsets = clock
            .iter()
            .map(|&c| self.grid_offset_at_clock(c))
            .collect();
        self.offsets = Offsets::Given(offsets);
        self
    }

    /// Whether each sample's t is its clock time (no arc length, no easing).
    pub fn in_time(&self) -> bool {
        !self.by_distance && self.easing.is_none()
    }

    /// The frame rate, when the samples are an fps grid.
    pub fn fps(&self) -> Option<f64> {
        self.fps
    }

    /// The request's glTF options, checked.
    pub fn gltf(&self) -> &GltfOptions {
        &self.gltf
    }

    /// How samples outside the domain are taken.
    pub fn extrapolate(&self) -> Extrapolate {
        self.extrapolate
    }

    /// The deadline the plan was made with.
    pub fn deadline(&self) -> Deadline {
        self.deadline
    }

    fn timed_out(&self) -> Error {
        Error::Timeout {
            limit_ms: self.deadline.limit_ms,
        }
    }

    fn arc_error(&self, e: ArcLengthError) -> Error {
        arc_error(e, self.deadline)
    }

    /// Evaluates samples `range` (in order; keep `cursors` across chunks),
    /// giving up at `deadline`.
    pub fn chunk(
        &self,
        range: Range<usize>,
        cursors: &mut Cursors,
        deadline: Instant,
    ) -> Result<SampleSet, Error> {
        let start = range.start;
        let (ts, distances) = self.parameters(range, cursors, deadline)?;
        self.evaluate(start, ts, distances, self.order, cursors, deadline)
    }

    /// Whether t itself is too coarse to hold a distance's parameter: far
    /// from t = 0 (Unix times) its ulp exceeds 1e-13 of the domain, and the
    /// solved-for t's distance differs from the target by far more than
    /// the inverse's own 1e-15 of the length (1.9e-7 of it at 1.7e9 s).
    fn coarse_times(&self) -> bool {
        let [a, b] = self.domain;
        f64::EPSILON * a.abs().max(b.abs()) > 1e-13 * (b - a)
    }

    /// The parameters `t` of samples `range` and, with arc length, their
    /// distances from the start (in order; keep `cursors` across chunks).
    pub fn parameters(
        &self,
        range: Range<usize>,
        cursors: &mut Cursors,
        deadline: Instant,
    ) -> Result<(Vec<f64>, Vec<f64>), Error> {
        let mut ts = Vec::with_capacity(range.len());
        if let Some(table) = self.table.as_ref().filter(|_| self.by_distance) {
            // Distance mode: the targets, then their parameters a block at a
            // time (inverting arc length can cost much per sample: look at
            // the clock often).
            let length = table.length();
            let mut distances = Vec::with_capacity(range.len());
            self.offsets_into(range, &mut distances, |o| o.clamp(0.0, length));
            for block in distances.chunks(CLOCK_STRIDE) {
                if Instant::now() > deadline {
                    return Err(self.timed_out());
                }
                table.parameters_at(self.curve.as_ref(), block, &mut cursors.inverse, &mut ts);
            }
            if self.coarse_times() {
                // Report the distance at the t returned, not the target it
                // was rounded away from.
                for (d, &t) in distances.iter_mut().zip(&ts) {
                    *d = table.distance_at(self.curve.as_ref(), t, &mut cursors.distance);
                }
            }
            return self.finite_distances(ts, distances);
        }
        // A time grid: a few operations per sample, so the clock is looked
        // at seldom; then each sample's distance when asked for (which
        // looks at the clock itself).
        let (explicit, grid_time) = (self.explicit(), self.grid_time());
        let time = |o: f64| if explicit { o } else { grid_time(o) };
        let mut k = range.start;
        while k < range.end {
            if Instant::now() > deadline {
                return Err(self.timed_out());
            }
            let end = (k + DEADLINE_STRIDE).min(range.end);
            self.offsets_into(k..end, &mut ts, time);
            k = end;
        }
        let distances = match &self.table {
            Some(table) => self.distances(table, &ts, &mut cursors.distance, deadline)?,
            None => Vec::new(),
        };
        self.finite_distances(ts, distances)
    }

    /// `(ts, distances)`, unless a parameter or a distance is not finite
    /// (an easing whose y runs far outside [0, 1] can carry a grid past
    /// f64 over a wide domain; nothing non-finite is written).
    fn finite_distances(
        &self,
        ts: Vec<f64>,
        distances: Vec<f64>,
    ) -> Result<(Vec<f64>, Vec<f64>), Error> {
        if let Some(&t) = ts.iter().find(|t| !t.is_finite()) {
            let pointer = if self.grid_easing().is_some() {
                "/easing"
            } else {
                "/samples"
            };
            return Err(Error::unprocessable(
                pointer,
                format!(
                    "a sample falls at t = {t:?}, beyond f64: the easing carries the grid that far past this domain; use y values nearer [0, 1] or a smaller domain"
                ),
            ));
        }
        if let Some(i) = distances.iter().position(|s| !s.is_finite()) {
            return Err(Error::unprocessable(
                "/include_arc_length",
                format!(
                    "the distance along the curve is not finite in f64 at t = {:?}: the curve is too large to measure",
                    ts[i]
                ),
            ));
        }
        Ok((ts, distances))
    }

    /// Evaluates the curve at `ts` (samples `start..` of the plan, from
    /// [`SamplePlan::parameters`]) up to `order`; `distances` become the
    /// set's arc lengths.
    pub fn evaluate(
        &self,
        start: usize,
        ts: Vec<f64>,
        distances: Vec<f64>,
        order: Order,
        cursors: &mut Cursors,
        deadline: Instant,
    ) -> Result<SampleSet, Error> {
        let curve = self.curve.as_ref();
        let mut segment = SegmentCursor::resume(curve.breaks(), cursors.segment);
        let evaluated =
            sampling::evaluate_with(curve, ts, order, self.extrapolate, deadline, &mut segment);
        cursors.segment = segment.segment();
        let mut set = evaluated.map_err(|e| match e {
            EvaluateError::TimedOut => Error::Timeout {
                limit_ms: self.deadline.limit_ms,
            },
            EvaluateError::Outside(i) => Error::unprocessable(
                self.pointer.at(start + i),
                "the sample lies outside the domain and extrapolate is \"error\"",
            ),
        })?;
        if let Some(i) = set.first_non_finite() {
            return Err(Error::unprocessable(
                "/keyframes",
                format!(
                    "the curve is not finite in f64 at t = {:?} (sample {}): the inputs are too large or too close together, or a derivative asked for is unbounded there (a vertical tangent, as circ easings and zero-length handles have)",
                    set.t[i],
                    start + i
                ),
            ));
        }
        set.arc_length = distances;
        if self.retimed() {
            set.time = (start..start + set.len()).map(|k| self.clock(k)).collect();
        }
        Ok(set)
    }

    /// Whether the samples' clock differs from their `t`: a grid spread in
    /// distance or eased. The answer then carries the clock as `time`.
    pub fn retimed(&self) -> bool {
        self.by_distance || self.grid_easing().is_some()
    }

    /// Distance from the start at each time-parameterised sample. Clamped and
    /// wrapped samples take the distance of the parameter they were evaluated
    /// at; extended ones integrate the end piece (negative before the start).
    fn distances(
        &self,
        table: &ArcLengthTable,
        ts: &[f64],
        cursor: &mut usize,
        deadline: Instant,
    ) -> Result<Vec<f64>, Error> {
        let curve = self.curve.as_ref();
        let [a, b] = curve.domain();
        let last = curve.segment_count() - 1;
        ts.iter()
            .enumerate()
            .map(|(i, &t)| {
                if i % CLOCK_STRIDE == 0 && Instant::now() > deadline {
                    return Err(self.timed_out());
                }
                let t = sampling::snap_to_ends(t, a, b);
                Ok(match self.extrapolate {
                    Extrapolate::Extend if t < a && b > a => {
                        piece_length(curve, 0, a, t, deadline).map_err(|e| self.arc_error(e))?
                    }
                    Extrapolate::Extend if t > b && b > a => {
                        table.length()
                            + piece_length(curve, last, b, t, deadline)
                                .map_err(|e| self.arc_error(e))?
                    }
                    Extrapolate::Periodic => {
                        table.distance_at(curve, sampling::wrap(t, a, b), cursor)
                    }
                    _ => table.distance_at(curve, t.clamp(a, b), cursor),
                })
            })
            .collect()
    }

    /// Every sample at once.
    pub fn run(self) -> Result<Sampled, Error> {
        let samples = {
            let mut cursors = self.cursors();
            self.chunk(0..self.len(), &mut cursors, self.deadline.at)?
        };
        Ok(Sampled {
            method: self.method,
            domain: self.curve.domain(),
            arc_length: self.length(),
            samples,
            continuity: self.continuity,
        })
    }
}

/// The error of a failed arc-length integration.
pub(crate) fn arc_error(e: ArcLengthError, deadline: Deadline) -> Error {
    match e {
        ArcLengthError::TimedOut => Error::Timeout {
            limit_ms: deadline.limit_ms,
        },
        ArcLengthError::NotFinite => Error::unprocessable(
            "/keyframes",
            "the curve is too large to measure in f64 (speeds beyond about 1e154); scale it down",
        ),
    }
}

/// The times a `samples` spec asks for over `[a, b]`, as a time grid of
/// `/v1/sample` places them (each `a` plus its offset, the span's end
/// exactly `b`), within the limits: `/v1/animation`'s clock.
pub fn clock_times(spec: &Samples, [a, b]: [f64; 2], limits: &Limits) -> Result<Vec<f64>, Error> {
    let (offsets, span, _) = grid(spec, b - a, None, a, limits)?;
    Ok(match offsets {
        Offsets::Explicit(t) => t,
        Offsets::Given(o) => o.iter().map(|&o| a + o).collect(),
        Offsets::Grid(grid) => {
            let exact_end = span == b - a;
            let mut times = Vec::with_capacity(grid.len());
            grid.extend(0..grid.len(), &mut times, |o| {
                if exact_end && o == span { b } else { a + o }
            });
            times
        }
    })
}

/// A grid: its offsets, its span, and where a sample outside the domain is
/// blamed.
type Planned = (Offsets, f64, OutsidePointer);

/// Builds the grid a `samples` spec asks for, checked against the limit
/// before anything is allocated. `time_span` is the domain's length;
/// `length`, when given, the curve's length (the grid is then in distance).
fn grid(
    spec: &Samples,
    time_span: f64,
    length: Option<f64>,
    origin: f64,
    limits: &Limits,
) -> Result<Planned, Error> {
    let fps_mode = spec.fps.is_some() || spec.duration.is_some();
    let modes = [
        spec.count.is_some(),
        fps_mode,
        spec.step.is_some(),
        spec.t.is_some(),
    ];
    if modes.iter().filter(|&&m| m).count() > 1 {
        return Err(Error::schema(
            "/samples",
            "give exactly one of count, fps (with optional duration), step or t",
        ));
    }

    let max = limits.max_samples;
    let span = length.unwrap_or(time_span);
    if let Some(ts) = &spec.t {
        return given_grid(ts, span, max);
    }
    if let Some(h) = spec.step {
        return step_grid(h, span, max, origin);
    }
    if fps_mode {
        return fps_grid(spec, time_span, length, max, origin);
    }
    let count = spec.count.unwrap_or(DEFAULT_COUNT);
    if count < 2 {
        return Err(Error::unprocessable(
            "/samples/count",
            "count must be at least 2",
        ));
    }
    let count = within_limit(count as f64, max, "/samples/count")?;
    Ok((
        Offsets::Grid(Grid::count(count, span)),
        span,
        OutsidePointer::Field("/samples/count"),
    ))
}

/// `n` samples, refused (413 at `pointer`) over `max`. The limit is checked
/// against the grid that is produced (its end snapped or appended), counted
/// in f64 first so that a huge request is refused before anything is
/// allocated.
fn within_limit(n: f64, max: usize, pointer: &str) -> Result<usize, Error> {
    if n > max as f64 {
        Err(Error::too_large(
            pointer,
            format!("{n} samples exceed the limit of {max}"),
        ))
    } else {
        Ok(n as usize)
    }
}

/// `samples.t`: the times given, as they are.
fn given_grid(ts: &[f64], span: f64, max: usize) -> Result<Planned, Error> {
    if ts.is_empty() {
        return Err(Error::unprocessable("/samples/t", "give at least one t"));
    }
    within_limit(ts.len() as f64, max, "/samples/t")?;
    Ok((
        Offsets::Explicit(ts.to_vec()),
        span,
        OutsidePointer::Explicit,
    ))
}

/// `samples.step`: every `h` over `span`, the end included.
fn step_grid(h: f64, span: f64, max: usize, origin: f64) -> Result<Planned, Error> {
    if h <= 0.0 {
        return Err(Error::unprocessable(
            "/samples/step",
            "step must be positive",
        ));
    }
    let len = within_limit(sampling::regular_grid_len(span, h), max, "/samples/step")?;
    let grid = Grid::step(len, h, Some(span)).from_origin(origin);
    within_limit(grid.len() as f64, max, "/samples/step")?;
    Ok((
        Offsets::Grid(grid),
        span,
        OutsidePointer::Field("/samples/step"),
    ))
}

/// `samples.fps` (and `duration`): frames at the rate; in distance, the
/// frames cover the whole path in `duration` seconds.
fn fps_grid(
    spec: &Samples,
    time_span: f64,
    length: Option<f64>,
    max: usize,
    origin: f64,
) -> Result<Planned, Error> {
    let fps = spec.fps.unwrap_or(DEFAULT_FPS);
    if fps <= 0.0 {
        return Err(Error::unprocessable("/samples/fps", "fps must be positive"));
    }
    let duration = spec.duration.unwrap_or(time_span);
    if duration < 0.0 {
        return Err(Error::unprocessable(
            "/samples/duration",
            "duration must not be negative",
        ));
    }
    let len = within_limit(
        sampling::regular_grid_len(duration, 1.0 / fps),
        max,
        "/samples/fps",
    )?;
    let (span, per_second) = match length {
        Some(l) if duration > 0.0 => (l, l / duration),
        Some(l) => (l, 0.0),
        None => (duration, 1.0),
    };
    let end = spec.duration.is_none().then_some(span);
    let grid = Grid::rate(len, fps, per_second, end).from_origin(origin);
    within_limit(grid.len() as f64, max, "/samples/fps")?;
    Ok((
        Offsets::Grid(grid),
        span,
        OutsidePointer::Field("/samples/duration"),
    ))
}
