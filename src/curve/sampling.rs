//! Sampling a curve: parameter grids, and evaluation of many parameters with
//! a forward sweep over the segments (sorted input costs O(1) per sample).

use std::ops::Range;
use std::time::Instant;

use super::{Curve, Order, search};

/// What to do with a parameter outside the curve's domain.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[derive(serde::Deserialize, serde::Serialize, schemars::JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum Extrapolate {
    /// Hold the end value; derivatives are 0.
    #[default]
    Clamp,
    /// Continue the end polynomial pieces.
    Extend,
    /// Wrap the parameter into the domain (a looping animation).
    Periodic,
    /// Refuse the sample.
    Error,
}

/// Evaluated samples, stored flat: row i of `values` is
/// `values[i * dim..(i + 1) * dim]`. `d1` and `d2` are empty unless asked for.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct SampleSet {
    pub dim: usize,
    pub t: Vec<f64>,
    pub values: Vec<f64>,
    pub d1: Vec<f64>,
    pub d2: Vec<f64>,
    /// Distance from the start per sample, when asked for.
    pub arc_length: Vec<f64>,
    /// When each sample is shown (the clock), where that is not `t`: a
    /// grid re-timed by arc length or an easing. Else empty.
    pub time: Vec<f64>,
}

impl SampleSet {
    /// Number of samples.
    pub fn len(&self) -> usize {
        self.t.len()
    }

    /// Whether there are no samples.
    pub fn is_empty(&self) -> bool {
        self.t.is_empty()
    }

    /// Index of the first sample with a non-finite number, if any.
    pub fn first_non_finite(&self) -> Option<usize> {
        // All finite (the usual answer) in one pass without early exit,
        // which vectorises; the search below only when not.
        let finite = |c: &[f64]| c.iter().fold(true, |ok, x| ok & x.is_finite());
        if [&self.t, &self.values, &self.d1, &self.d2]
            .iter()
            .all(|c| finite(c))
        {
            return None;
        }
        let dim = self.dim;
        (0..self.len()).find(|&i| {
            !self.t[i].is_finite()
                || [&self.values, &self.d1, &self.d2].iter().any(|col| {
                    col.get(i * dim..(i + 1) * dim)
                        .is_some_and(|row| row.iter().any(|x| !x.is_finite()))
                })
        })
    }
}

/// Tracks the segment of the previous parameter, so that increasing
/// parameters find theirs by stepping forward; others fall back to a binary
/// search. Parameters outside the domain get the end segments.
#[derive(Debug, Clone)]
pub struct SegmentCursor<'a> {
    breaks: &'a [f64],
    segment: usize,
}

impl<'a> SegmentCursor<'a> {
    /// A cursor at the first segment.
    pub fn new(breaks: &'a [f64]) -> Self {
        Self { breaks, segment: 0 }
    }

    /// A cursor at `segment` (as left by an earlier sweep).
    pub fn resume(breaks: &'a [f64], segment: usize) -> Self {
        Self {
            breaks,
            segment: segment.min(breaks.len().saturating_sub(2)),
        }
    }

    /// The segment it is at.
    pub fn segment(&self) -> usize {
        self.segment
    }

    /// The segment `i` with `breaks[i] <= t < breaks[i + 1]`, the last one for
    /// `t >= breaks[last]` and the first for `t < breaks[0]`.
    pub fn locate(&mut self, t: f64) -> usize {
        let starts = &self.breaks[..self.breaks.len() - 1];
        search::locate(starts, |&b| b, t, &mut self.segment)
    }
}

/// Why [`evaluate`] stopped.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum EvaluateError {
    /// This sample lies outside the domain and extrapolation is `Error`.
    Outside(usize),
    /// The deadline passed.
    TimedOut,
}

/// How many samples are evaluated between two looks at the clock.
const DEADLINE_STRIDE: usize = 4096;

/// Evaluates `curve` at every parameter of `ts`, in order, giving up once
/// `deadline` has passed. Reported `t` values are the requested ones (a
/// clamped or wrapped sample echoes the time it was asked for, so rows line
/// up with the client's clock). A parameter within [`END_ULPS`] of a domain
/// end counts as that end.
pub fn evaluate(
    curve: &dyn Curve,
    ts: Vec<f64>,
    order: Order,
    extrapolate: Extrapolate,
    deadline: Instant,
) -> Result<SampleSet, EvaluateError> {
    let mut cursor = SegmentCursor::new(curve.breaks());
    evaluate_with(curve, ts, order, extrapolate, deadline, &mut cursor)
}

/// [`evaluate`] with a cursor kept across calls (a sweep in chunks).
pub fn evaluate_with(
    curve: &dyn Curve,
    ts: Vec<f64>,
    order: Order,
    extrapolate: Extrapolate,
    deadline: Instant,
    cursor: &mut SegmentCursor,
) -> Result<SampleSet, EvaluateError> {
    let dim = curve.dimension();
    let n = ts.len();
    let [a, b] = curve.domain();
    let mut out = SampleSet {
        dim,
        values: Vec::with_capacity(n * dim),
        d1: Vec::with_capacity(if order >= Order::First { n * dim } else { 0 }),
        d2: Vec::with_capacity(if order >= Order::Second { n * dim } else { 0 }),
        t: Vec::new(),
        arc_length: Vec::new(),
        time: Vec::new(),
    };
    let zero = [0.0; super::MAX_DIM];
    let breaks = curve.breaks();
    let last = breaks.len() - 2;
    let mut i = 0;
    while i < n {
        // Runs stop at each multiple of the stride, so the clock is looked
        // at there.
        if i > 0 && i % DEADLINE_STRIDE == 0 && Instant::now() > deadline {
            return Err(EvaluateError::TimedOut);
        }
        let t = snap_to_ends(ts[i], a, b);
        let inside = (a..=b).contains(&t);
        if inside {
            // A run of parameters inside one segment (exactly those the
            // cursor would give that segment) is evaluated in one call; it
            // ends at the next look at the clock.
            let segment = cursor.locate(t);
            let lo = breaks[segment].max(a);
            let hi = if segment == last {
                b
            } else {
                breaks[segment + 1]
            };
            let stop = n.min((i / DEADLINE_STRIDE + 1) * DEADLINE_STRIDE);
            let mut j = i + 1;
            while j < stop && ts[j] >= lo && (ts[j] < hi || (segment == last && ts[j] <= b)) {
                j += 1;
            }
            if ts[i] == t {
                curve.evaluate_run(segment, &ts[i..j], order, &mut out);
            } else {
                // A parameter snapped to an end is evaluated at the end.
                curve.evaluate_run(segment, &[t], order, &mut out);
                curve.evaluate_run(segment, &ts[i + 1..j], order, &mut out);
            }
            i = j;
            continue;
        }
        let (at, flat) = match extrapolate {
            Extrapolate::Clamp => (t.clamp(a, b), true),
            Extrapolate::Extend => (t, false),
            Extrapolate::Periodic => (wrap(t, a, b), false),
            Extrapolate::Error => return Err(EvaluateError::Outside(i)),
        };
        let segment = cursor.locate(at);
        let mut jet = curve.evaluate(segment, at, order);
        if let (true, true, Some(value)) = (flat, t < a, curve.held_before_start()) {
            jet.value = value;
        }
        push_jet(&mut out, &jet, order, flat.then_some(&zero));
        i += 1;
    }
    out.t = ts;
    Ok(out)
}

/// How many units in the last place a parameter may lie past a domain end
/// and still count as that end.
const END_ULPS: u64 = 4;

/// The distance between two finite floats in units in the last place.
fn ulps_between(x: f64, y: f64) -> u64 {
    // Floats ordered as integers: negative ones mirrored below zero.
    let key = |v: f64| {
        let bits = v.to_bits() as i64;
        if bits < 0 { i64::MIN - bits } else { bits }
    };
    key(x).abs_diff(key(y))
}

/// `t`, or the domain end it lies within [`END_ULPS`] of.
pub fn snap_to_ends(t: f64, a: f64, b: f64) -> f64 {
    if t < a && ulps_between(t, a) <= END_ULPS {
        a
    } else if t > b && ulps_between(t, b) <= END_ULPS {
        b
    } else {
        t
    }
}

/// [`Curve::evaluate_run`] by [`Curve::evaluate`] at each parameter.
pub fn evaluate_run_by_points<C: Curve + ?Sized>(
    curve: &C,
    segment: usize,
    ts: &[f64],
    order: Order,
    out: &mut SampleSet,
) {
    for &t in ts {
        let jet = curve.evaluate(segment, t, order);
        push_jet(out, &jet, order, None);
    }
}

/// Appends a jet's rows up to `order` (the derivatives replaced by `zero`
/// when given: a clamped sample holds still).
#[inline]
pub(crate) fn push_jet(
    out: &mut SampleSet,
    jet: &super::Jet,
    order: Order,
    zero: Option<&super::Point>,
) {
    let dim = out.dim;
    push_row(&mut out.values, &jet.value[..dim]);
    if order >= Order::First {
        push_row(&mut out.d1, &zero.unwrap_or(&jet.d1)[..dim]);
        if order == Order::Second {
            push_row(&mut out.d2, &zero.unwrap_or(&jet.d2)[..dim]);
        }
    }
}

/// Appends a row of 1 to 4 numbers one by one: `extend_from_slice` of a
/// slice this short is a call to `memcpy`, slow for so few numbers
/// (docs/performance.md).
#[inline]
fn push_row(column: &mut Vec<f64>, row: &[f64]) {
    for &x in row {
        column.push(x);
    }
}

/// `t` wrapped into `[a, b)` (or `a` for an empty domain).
pub fn wrap(t: f64, a: f64, b: f64) -> f64 {
    let span = b - a;
    if span <= 0.0 {
        return a;
    }
    (a + (t - a).rem_euclid(span)).clamp(a, b)
}

/// Relative tolerance with which a `step` or `fps` grid point counts as
/// landing on the end of the range.
const GRID_TOLERANCE: f64 = 1e-9;

/// `count` points evenly spaced over `[a, b]`, both ends included exactly.
pub fn count_grid(a: f64, b: f64, count: usize) -> Vec<f64> {
    let last = count.saturating_sub(1).max(1) as f64;
    let mut ts: Vec<f64> = (0..count)
        .map(|k| a + (b - a) * (k as f64 / last))
        .collect();
    if let Some(end) = ts.last_mut().filter(|_| count >= 2) {
        *end = b;
    }
    ts
}

/// How many points `start + k * spacing` for k = 0, 1, ... stay within
/// `length` (with [`GRID_TOLERANCE`]), as f64 so that a huge count can be
/// refused before anything is allocated.
pub fn regular_grid_len(length: f64, spacing: f64) -> f64 {
    (length / spacing * (1.0 + GRID_TOLERANCE)).floor() + 1.0
}

/// Point k of `n` evenly over `[0, span]`: `span * k / (n - 1)`, the last
/// exactly `span`.
#[inline]
fn count_point(n: usize, span: f64, k: usize) -> f64 {
    if k + 1 == n {
        span
    } else {
        span * (k as f64 / n.saturating_sub(1).max(1) as f64)
    }
}

/// How a [`Grid`] spaces its points.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Spacing {
    /// `span * k / (n - 1)`, the last exactly `span`.
    Count { n: usize, span: f64 },
    /// `k * h`.
    Step(f64),
    /// `k / rate * scale` (frames at a rate; `scale` maps seconds to offsets).
    Rate { rate: f64, scale: f64 },
}

/// A grid of offsets computed on demand (O(1) memory whatever its size):
/// `len` regular points, the last replaced by `end` when it lands on it
/// within [`GRID_TOLERANCE`], or `end` appended when the grid misses it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Grid {
    len: usize,
    spacing: Spacing,
    /// An end point to snap the last point to or to append.
    snap: Option<f64>,
    append: Option<f64>,
}

impl Grid {
    /// `n` points evenly over `[0, span]`, both ends included exactly.
    pub fn count(n: usize, span: f64) -> Self {
        Self {
            len: n,
            spacing: Spacing::Count { n, span },
            snap: None,
            append: None,
        }
    }

    /// `k * h` for k < `len`, then `end` if given (snapped or appended).
    pub fn step(len: usize, h: f64, end: Option<f64>) -> Self {
        Self::regular(len, Spacing::Step(h), end)
    }

    /// `k / rate * scale` for k < `len`, then `end` if given.
    pub fn rate(len: usize, rate: f64, scale: f64, end: Option<f64>) -> Self {
        Self::regular(len, Spacing::Rate { rate, scale }, end)
    }

    fn regular(len: usize, spacing: Spacing, end: Option<f64>) -> Self {
        let mut grid = Self {
            len,
            spacing,
            snap: None,
            append: None,
        };
        if let (Some(end), Some(k)) = (end, len.checked_sub(1)) {
            let last = grid.regular_point(k);
            if (end - last).abs() <= GRID_TOLERANCE * end.abs() {
                grid.snap = Some(end);
            } else if last < end {
                grid.append = Some(end);
            }
        }
        grid
    }

    /// The grid as times from `origin`: an appended end whose time the
    /// last regular point's rounds to (far from t = 0, where t's grid is
    /// coarser than the spacing's remainder) replaces that point instead,
    /// so no time is written twice.
    pub fn from_origin(mut self, origin: f64) -> Self {
        if let (Some(end), Some(k)) = (self.append, self.len.checked_sub(1))
            && origin + self.regular_point(k) == origin + end
        {
            (self.snap, self.append) = (Some(end), None);
        }
        self
    }

    fn regular_point(&self, k: usize) -> f64 {
        match self.spacing {
            Spacing::Count { n, span } => count_point(n, span, k),
            Spacing::Step(h) => k as f64 * h,
            Spacing::Rate { rate, scale } => k as f64 / rate * scale,
        }
    }

    /// Number of points.
    pub fn len(&self) -> usize {
        self.len + usize::from(self.append.is_some())
    }

    /// Whether the grid has no points.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Points `range` (each what [`Grid::get`] gives), each through `f`,
    /// appended to `out`: the regular points in one loop without `get`'s
    /// matches per point, then the snapped or appended end.
    pub fn extend(&self, range: Range<usize>, out: &mut Vec<f64>, f: impl Fn(f64) -> f64) {
        let regular = self.len - usize::from(self.snap.is_some() && self.len > 0);
        let inner = range.start.min(regular)..range.end.min(regular);
        match self.spacing {
            Spacing::Count { n, span } => out.extend(inner.map(|k| f(count_point(n, span, k)))),
            Spacing::Step(h) => out.extend(inner.map(|k| f(k as f64 * h))),
            Spacing::Rate { rate, scale } => out.extend(inner.map(|k| f(k as f64 / rate * scale))),
        }
        out.extend((range.start.max(regular)..range.end).map(|k| f(self.get(k))));
    }

    /// Point k.
    pub fn get(&self, k: usize) -> f64 {
        if let Some(end) = self.append.filter(|_| k == self.len) {
            return end;
        }
        match self.snap {
            Some(end) if k + 1 == self.len => end,
            _ => self.regular_point(k),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cursor_sweeps_forward_and_searches_back() {
        let b = [
            0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0, 10.0, 11.0, 12.0,
        ];
        let mut c = SegmentCursor::new(&b);
        let want = |t: f64| (t.floor().clamp(0.0, 11.0)) as usize;
        for t in [
            -1.0, 0.0, 0.5, 1.0, 2.5, 11.5, 12.0, 13.0, 3.0, 0.2, 10.99, 0.0,
        ] {
            assert_eq!(c.locate(t), want(t), "t = {t}");
        }
        let single = [2.0, 2.0];
        assert_eq!(SegmentCursor::new(&single).locate(5.0), 0);
    }

    /// The sweep in runs gives, bit for bit, what evaluating each sample on
    /// its own segment gives (the reference below repeats the per-sample
    /// rules: snap to the ends, clamp with zero derivatives, the last key).
    #[test]
    fn runs_match_evaluation_sample_by_sample() {
        use crate::curve::cubic_spline::{BoundaryCondition, cubic_spline};
        use crate::curve::quadratic::{QuadraticStart, quadratic_spline};
        let t = [0.0, 0.7, 1.0, 1.0 + 1e-9, 2.5, 4.0];
        let v: Vec<super::super::Point> = t
            .iter()
            .map(|&x: &f64| [x.sin(), x * x - 1.0, (3.0 * x).cos(), 0.5])
            .collect();
        let curves: Vec<Box<dyn Curve>> = vec![
            Box::new(cubic_spline(&t, &v, 3, BoundaryCondition::NotAKnot)),
            Box::new(quadratic_spline(&t, &v, 4, QuadraticStart::Linear)),
        ];
        let below = f64::from_bits(0.0f64.to_bits() | (1 << 63) | 2); // -2 ulps of 0
        let above = f64::from_bits(4.0f64.to_bits() + 3);
        let mut ts = vec![-1.0, below, 0.0];
        ts.extend((0..=400).map(|k| k as f64 * 0.01));
        ts.extend([1.0 + 5e-10, 3.999999, 4.0, above, 4.5, 0.3, 2.0]);
        let far = Instant::now() + std::time::Duration::from_secs(3600);
        for curve in &curves {
            let [a, b] = curve.domain();
            for order in [Order::Value, Order::First, Order::Second] {
                let got = evaluate(curve.as_ref(), ts.clone(), order, Extrapolate::Clamp, far)
                    .expect("inside the deadline");
                let dim = curve.dimension();
                let mut cursor = SegmentCursor::new(curve.breaks());
                for (i, &t) in ts.iter().enumerate() {
                    let t = snap_to_ends(t, a, b);
                    let at = t.clamp(a, b);
                    let jet = curve.evaluate(cursor.locate(at), at, order);
                    let flat = at != t;
                    let row = i * dim..(i + 1) * dim;
                    assert_eq!(got.values[row.clone()], jet.value[..dim], "t = {t}");
                    if order >= Order::First {
                        let want = if flat { [0.0; 4] } else { jet.d1 };
                        assert_eq!(got.d1[row.clone()], want[..dim], "t = {t}");
                    }
                    if order == Order::Second {
                        let want = if flat { [0.0; 4] } else { jet.d2 };
                        assert_eq!(got.d2[row], want[..dim], "t = {t}");
                    }
                }
                // The last key comes out exactly.
                let at_end = ts.iter().position(|&x| x == 4.0).unwrap_or(0);
                assert_eq!(got.values[at_end * dim..(at_end + 1) * dim], v[5][..dim]);
            }
        }
    }

    /// [`Grid::extend`] gives [`Grid::get`]'s points, bit for bit, for
    /// every spacing, a snapped and an appended end, over any range.
    #[test]
    fn grid_extend_matches_get() {
        let grids = [
            Grid::count(0, 1.0),
            Grid::count(1, 0.0),
            Grid::count(7, 1.3),
            Grid::step(regular_grid_len(1.0, 0.1) as usize, 0.1, Some(1.0)),
            Grid::step(regular_grid_len(1.0, 0.3) as usize, 0.3, Some(1.0)),
            Grid::step(5, 0.25, None),
            // 7 * 0.1 is 0.7000000000000001: the last point snaps to 0.7.
            Grid::step(regular_grid_len(0.7, 0.1) as usize, 0.1, Some(0.7)),
            Grid::rate(
                regular_grid_len(2.0, 1.0 / 24.0) as usize,
                24.0,
                1.0,
                Some(2.0),
            ),
            Grid::rate(
                regular_grid_len(1.01, 1.0 / 30.0) as usize,
                30.0,
                0.5,
                Some(0.505),
            ),
        ];
        for g in grids {
            let n = g.len();
            for start in 0..=n {
                for end in start..=n {
                    let mut got = Vec::new();
                    g.extend(start..end, &mut got, |o| 2.0 * o + 1.0);
                    let want: Vec<f64> = (start..end).map(|k| 2.0 * g.get(k) + 1.0).collect();
                    assert_eq!(got, want, "{g:?} {start}..{end}");
                }
            }
        }
    }

    #[test]
    fn grids() {
        assert_eq!(count_grid(0.0, 1.0, 5), vec![0.0, 0.25, 0.5, 0.75, 1.0]);
        // 24 fps over [0, 2]: 49 frames (seed example 9).
        assert_eq!(regular_grid_len(2.0, 1.0 / 24.0), 49.0);
        // 0, 0.3, 0.6, 0.9 and the end 1 appended.
        let g = Grid::step(regular_grid_len(1.0, 0.3) as usize, 0.3, Some(1.0));
        assert_eq!((g.len(), g.get(3), g.get(4)), (5, 0.8999999999999999, 1.0));
        // 0.1 * 10 is not exactly 1 in f64; the end is snapped, not duplicated.
        let g = Grid::step(regular_grid_len(1.0, 0.1) as usize, 0.1, Some(1.0));
        assert_eq!((g.len(), g.get(10)), (11, 1.0));
        let g = Grid::rate(
            regular_grid_len(2.0, 1.0 / 24.0) as usize,
            24.0,
            1.0,
            Some(2.0),
        );
        assert_eq!((g.len(), g.get(5), g.get(48)), (49, 5.0 / 24.0, 2.0));
        let g = Grid::count(5, 2.0);
        assert_eq!(
            (0..5).map(|k| g.get(k)).collect::<Vec<_>>(),
            vec![0.0, 0.5, 1.0, 1.5, 2.0]
        );
        assert_eq!(wrap(2.5, 0.0, 2.0), 0.5);
        // Within 4 ulp of an end is the end; 5 is not.
        let past = |x: f64, k: u64| f64::from_bits(x.to_bits() + k);
        assert_eq!(snap_to_ends(past(2.0, 4), 0.0, 2.0), 2.0);
        assert_eq!(snap_to_ends(past(2.0, 5), 0.0, 2.0), past(2.0, 5));
        assert_eq!(snap_to_ends(-f64::from_bits(3), 0.0, 2.0), 0.0);
        assert_eq!(ulps_between(-0.0, 0.0), 0);
        assert_eq!(ulps_between(-f64::from_bits(1), f64::from_bits(1)), 2);
        assert_eq!(ulps_between(1.0, 1.0), 0);
        assert_eq!(wrap(-0.5, 0.0, 2.0), 1.5);
    }
}
