//! Animator's curves: each key says how the segment that leaves it moves, as
//! in Blender's F-curves and CSS `@keyframes`.
//!
//! A segment `[t_k, t_k+1]` is held (`Constant`), straight (`Linear`), a
//! cubic Bezier in (time, value) with the keys' handles (`Bezier`: solve
//! `x(u) = t`, then `y(u)`; `dy/dt = y'(u) / x'(u)`), one of Penner's easings
//! from `y_k` to `y_k+1` over the segment's duration in Blender 3.4's own
//! formulas (`blenlib/intern/easing.c`: expo normalised to reach exactly 0
//! and 1, elastic's amplitude blend), or CSS's per-keyframe
//! `cubic-bezier()` / `steps()` applied to the segment's progress.
//!
//! Handles follow Blender's `calchandleNurb_intern` for F-curves with Auto
//! Handle Smoothing "None": `auto` is Blender's Catmull-Rom-like rule
//! (direction the mean of the unit-time slopes to the neighbours, length
//! the interval / 2.5614, each interval at most 5x the other), the first
//! and last keys facing a neighbour mirrored through them; `auto_clamped`
//! is flat at local extremes and never passes a neighbouring key's value;
//! `vector` points a third of the way to the neighbour; `aligned` keeps its
//! length and turns opposite the other handle; `free` is as given. Handle
//! times on the wrong side of their key are moved onto it (both swapped when
//! both are wrong, as `sort_time_fcurve` does), and each handle is cut back
//! to the interval along its own direction before a segment is evaluated
//! (`BKE_fcurve_correct_bezpart`), so `x(u)` never folds back. Beyond the
//! keys the curve extends by Blender's linear extrapolation rule: flat after
//! a `constant` end key, towards the neighbouring key after a `linear` one,
//! along the end key's outer handle otherwise.
//!
//! Blender computes in f32; this module computes the same formulas in f64.

use super::dual::{Dual2, Real};
use super::easing::{self, Family, Jump, Mode};
use super::solve::safeguarded_newton;
use super::{Curve, Jet, MAX_DIM, Order, Point, RoughPoint, SegmentForm};

/// Which end a Penner easing eases: `auto` is Blender's choice (out for
/// back, bounce and elastic, in for the others).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[derive(serde::Deserialize, schemars::JsonSchema)]
#[serde(rename_all = "snake_case")]
#[schemars(rename = "KeyEasing")]
pub enum EaseMode {
    #[default]
    Auto,
    In,
    Out,
    InOut,
}

impl EaseMode {
    /// The mode Blender evaluates `family` with.
    pub fn resolve(self, family: Family) -> Mode {
        match self {
            EaseMode::In => Mode::In,
            EaseMode::Out => Mode::Out,
            EaseMode::InOut => Mode::InOut,
            EaseMode::Auto => match family {
                Family::Back | Family::Bounce | Family::Elastic => Mode::Out,
                _ => Mode::In,
            },
        }
    }
}

/// Blender's defaults for back's overshoot and elastic's amplitude and
/// period (the period in frames, that is in the keys' time unit).
pub const DEFAULT_BACK: f64 = 1.70158;
pub const DEFAULT_AMPLITUDE: f64 = 0.8;
pub const DEFAULT_PERIOD: f64 = 4.1;

/// The shape settings of the Penner easings, read from the key that starts
/// the segment.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EaseShape {
    /// back's overshoot `s`.
    pub back: f64,
    /// elastic's amplitude (0 or below the change: scaled, Blender's blend).
    pub amplitude: f64,
    /// elastic's period in time units (0: 0.3 of the segment, 0.45 in-out).
    pub period: f64,
}

impl Default for EaseShape {
    fn default() -> Self {
        Self {
            back: DEFAULT_BACK,
            amplitude: DEFAULT_AMPLITUDE,
            period: DEFAULT_PERIOD,
        }
    }
}

/// How the segment that leaves a key moves.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Interpolation {
    Constant,
    Linear,
    Bezier,
    Penner(Family, EaseMode, EaseShape),
    /// CSS `cubic-bezier(x1, y1, x2, y2)` on the segment's progress.
    CubicBezier([f64; 4]),
    /// CSS `steps(count, position)` on the segment's progress.
    Steps(u32, Jump),
}

/// How a handle is made (Blender's handle types).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[derive(serde::Deserialize, serde::Serialize, schemars::JsonSchema)]
#[serde(rename_all = "snake_case")]
#[schemars(rename = "KeyHandleType")]
pub enum HandleType {
    /// As given.
    Free,
    /// As given in length, turned opposite the other handle.
    Aligned,
    /// A third of the way to the neighbouring key.
    Vector,
    /// Blender's automatic handle.
    Auto,
    /// Automatic, flat at extremes, never past a neighbouring key's value.
    #[default]
    AutoClamped,
}

impl HandleType {
    fn is_auto(self) -> bool {
        matches!(self, HandleType::Auto | HandleType::AutoClamped)
    }
}

/// One key of an animation curve.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AnimationKey {
    pub t: f64,
    pub value: Point,
    /// How the segment leaving this key moves (after the last key: how the
    /// curve extends).
    pub interpolation: Interpolation,
    pub left_type: HandleType,
    pub right_type: HandleType,
    /// The handles `(t, value)` as given; needed for `free` and `aligned`
    /// sides, recomputed for the others.
    pub left: Option<(f64, Point)>,
    pub right: Option<(f64, Point)>,
}

/// A handle of one dimension's curve: `(time, value)`.
type Handle = [f64; 2];

/// The control times and values `x0..x3`, `y0..y3` of a time-value Bezier
/// segment, per dimension (handles already cut back to the interval).
#[derive(Debug, Clone, PartialEq)]
struct BezierControls {
    x: [[f64; 4]; MAX_DIM],
    y: [[f64; 4]; MAX_DIM],
}

/// How one segment is evaluated.
#[derive(Debug, Clone, PartialEq)]
enum Segment {
    Constant,
    Linear,
    Bezier(Box<BezierControls>),
    Penner(Family, Mode, EaseShape),
    CubicBezier([f64; 4]),
    Steps(u32, Jump),
}

/// Where in a segment a curve is evaluated: `offset` from its start, and
/// the time itself when that is how the caller has it (a Bezier segment
/// then solves `x(u) = t` in its absolute control times, as it always has;
/// without it, `x(u) - t0 = offset`, which keeps the digits a time far
/// from 0 rounds away). `start` and `end`: at a key, whose value is
/// returned exactly.
#[derive(Debug, Clone, Copy)]
struct At {
    offset: f64,
    t: Option<f64>,
    start: bool,
    end: bool,
}

/// A curve of per-key interpolations (see the module doc).
#[derive(Debug, Clone)]
pub struct AnimationCurve {
    dim: usize,
    breaks: Vec<f64>,
    values: Vec<Point>,
    segments: Vec<Segment>,
    /// dP/dt before the first key and after the last (Blender's linear
    /// extrapolation; `extrapolate: "extend"` uses them).
    slopes: [Point; 2],
    /// The handles as computed, per key and dimension: `[left, right]`.
    handles: Vec<[[Handle; 2]; MAX_DIM]>,
}

impl AnimationCurve {
    /// Builds the curve of `keys` (at least one, strictly increasing times,
    /// each `free`/`aligned` side with its handle). `flatten_ends` is
    /// Blender's constant extrapolation: first and last keys whose handles
    /// are both automatic get flat handles.
    pub fn new(keys: &[AnimationKey], dim: usize, flatten_ends: bool) -> Self {
        let n = keys.len();
        let mut handles = vec![[[[0.0; 2]; 2]; MAX_DIM]; n];
        for d in 0..dim {
            for (i, h) in dimension_handles(keys, d, flatten_ends)
                .into_iter()
                .enumerate()
            {
                handles[i][d] = h;
            }
        }
        let segments = (0..n.saturating_sub(1))
            .map(|i| segment(keys, &handles, i, dim))
            .collect();
        let mut slopes = [[0.0; MAX_DIM]; 2];
        for d in 0..dim {
            slopes[0][d] = end_slope(keys, &handles, d, false);
            slopes[1][d] = end_slope(keys, &handles, d, true);
        }
        let breaks = if n == 1 {
            vec![keys[0].t, keys[0].t]
        } else {
            keys.iter().map(|k| k.t).collect()
        };
        Self {
            dim,
            breaks,
            values: keys.iter().map(|k| k.value).collect(),
            segments: if n == 1 {
                vec![Segment::Constant]
            } else {
                segments
            },
            slopes,
            handles,
        }
    }

    /// The handles as computed for key `key`, dimension `d`: `[[t, value]
    /// left, [t, value] right]`.
    pub fn handles(&self, key: usize, d: usize) -> [[f64; 2]; 2] {
        self.handles[key][d]
    }

    /// What segment `segment` is, for `/v1/coefficients`.
    pub fn form(&self, segment: usize) -> SegmentForm {
        match &self.segments[segment] {
            Segment::Constant | Segment::Linear => SegmentForm::Polynomial,
            Segment::Bezier(c) => SegmentForm::TimeValueBezier(c.x[..self.dim].to_vec()),
            Segment::Penner(family, mode, _) => SegmentForm::Other(format!(
                "eases with Blender's {}{}: not a polynomial in t; sample it instead",
                mode.prefix(),
                family.as_str()
            )),
            Segment::CubicBezier(_) => SegmentForm::Other(
                "eases with a CSS cubic-bezier, a polynomial in its own parameter but not in t; sample it instead"
                    .into(),
            ),
            Segment::Steps(..) => SegmentForm::Other(
                "moves in CSS steps, several pieces within the segment; sample it instead".into(),
            ),
        }
    }

    fn linear_extension(&self, t: f64, end: usize, order: Order) -> Jet {
        let (key, slope) = if end == 0 {
            (0, &self.slopes[0])
        } else {
            (self.values.len() - 1, &self.slopes[1])
        };
        let dt = t - self.breaks[if end == 0 { 0 } else { self.breaks.len() - 1 }];
        let mut jet = Jet::default();
        for d in 0..self.dim {
            jet.value[d] = self.values[key][d] + slope[d] * dt;
            if order >= Order::First {
                jet.d1[d] = slope[d];
            }
        }
        jet
    }

    /// Segment `s` at `at` (inside it).
    fn in_segment(&self, s: usize, at: At, order: Order) -> Jet {
        let b = &self.breaks;
        let (t0, t1) = (b[s], b[s + 1]);
        let offset = at.offset;
        let y0 = &self.values[s];
        let y1 = &self.values[(s + 1).min(self.values.len() - 1)];
        let duration = t1 - t0;
        let jumps_at_start = matches!(
            self.segments[s],
            Segment::Steps(_, Jump::Start | Jump::Both)
        ) && duration > 0.0;
        let mut jet = Jet::default();
        for d in 0..self.dim {
            let (v, d1, d2) = match &self.segments[s] {
                _ if duration == 0.0 => (y0[d], 0.0, 0.0),
                Segment::Constant => (y0[d], 0.0, 0.0),
                Segment::Linear => {
                    let change = y1[d] - y0[d];
                    (change * offset / duration + y0[d], change / duration, 0.0)
                }
                Segment::Bezier(c) => match at.t {
                    Some(t) => time_value_bezier(&c.x[d], &c.y[d], t, order),
                    None => time_value_bezier(&c.x[d].map(|x| x - t0), &c.y[d], offset, order),
                },
                &Segment::Penner(family, mode, shape) => {
                    let (begin, change) = (y0[d], y1[d] - y0[d]);
                    if order == Order::Value {
                        let v = blender_ease(family, mode, offset, begin, change, duration, &shape);
                        (v, 0.0, 0.0)
                    } else {
                        let time = Dual2::variable(offset);
                        let v = blender_ease(family, mode, time, begin, change, duration, &shape);
                        (v.v, v.d, v.dd)
                    }
                }
                &Segment::CubicBezier(p) => {
                    let change = y1[d] - y0[d];
                    let progress = (offset / duration).clamp(0.0, 1.0);
                    let (e, e1, e2) = time_value_bezier(
                        &[0.0, p[0], p[2], 1.0],
                        &[0.0, p[1], p[3], 1.0],
                        progress,
                        order,
                    );
                    (
                        y0[d] + change * e,
                        change * e1 / duration,
                        change * e2 / (duration * duration),
                    )
                }
                &Segment::Steps(count, jump) => {
                    let progress = (offset / duration).clamp(0.0, 1.0);
                    (
                        y0[d] + (y1[d] - y0[d]) * easing::steps(count, jump, progress),
                        0.0,
                        0.0,
                    )
                }
            };
            // The keys themselves, exactly (Blender returns the key's value
            // there too), but where the key's own timing jumps at it: CSS
            // steps with jump-start or jump-both are at their first step at
            // progress 0 (CSS Easing Level 1, as Chromium plays them).
            jet.value[d] = if at.start && !jumps_at_start {
                y0[d]
            } else if at.end {
                y1[d]
            } else {
                v
            };
            if order >= Order::First {
                jet.d1[d] = d1;
                if order == Order::Second {
                    jet.d2[d] = d2;
                }
            }
        }
        jet
    }
}

impl Curve for AnimationCurve {
    fn dimension(&self) -> usize {
        self.dim
    }

    fn breaks(&self) -> &[f64] {
        &self.breaks
    }

    fn degree(&self) -> usize {
        3
    }

    fn segment_degree(&self, segment: usize) -> usize {
        match &self.segments[segment] {
            Segment::Constant => 0,
            Segment::Linear => 1,
            _ => 3,
        }
    }

    fn evaluate(&self, segment: usize, t: f64, order: Order) -> Jet {
        let b = &self.breaks;
        if t < b[0] {
            return self.linear_extension(t, 0, order);
        }
        if t > b[b.len() - 1] {
            return self.linear_extension(t, 1, order);
        }
        let s = segment.min(self.segments.len() - 1);
        let (t0, t1) = (b[s], b[s + 1]);
        let t = t.clamp(t0, t1);
        let at = At {
            offset: t - t0,
            t: Some(t),
            start: t == t0,
            end: t == t1,
        };
        self.in_segment(s, at, order)
    }

    /// Inside the segment, t is not formed: a Bezier segment solves
    /// `x(u) - t0 = offset` (see [`At`]), the others take the offset as
    /// they take `t - t0`.
    fn evaluate_run_at_offsets(
        &self,
        segment: usize,
        offsets: &[f64],
        order: Order,
        out: &mut super::SampleSet,
    ) -> f64 {
        let s = segment.min(self.segments.len() - 1);
        let b = &self.breaks;
        let duration = b[s + 1] - b[s];
        let mut scale = 0.0_f64;
        for &offset in offsets {
            let inside = (0.0..=duration).contains(&offset);
            scale = scale.max(if inside {
                offset.abs()
            } else {
                (b[s] + offset).abs()
            });
            let jet = if inside {
                let at = At {
                    offset,
                    t: None,
                    start: offset == 0.0,
                    end: offset == duration,
                };
                self.in_segment(s, at, order)
            } else {
                // Beyond the segment (the extension past an end key): at t.
                self.evaluate(segment, b[s] + offset, order)
            };
            super::sampling::push_jet(out, &jet, order, None);
        }
        scale
    }

    fn local_polynomial(&self, segment: usize) -> Vec<Vec<f64>> {
        let s = segment.min(self.segments.len() - 1);
        let y0 = &self.values[s];
        let y1 = &self.values[(s + 1).min(self.values.len() - 1)];
        (0..self.dim)
            .map(|d| match &self.segments[s] {
                Segment::Linear => vec![y0[d], y1[d] - y0[d]],
                // Other forms are told apart by `form` before any polynomial
                // is asked for; a held segment is its first value.
                _ => vec![y0[d]],
            })
            .collect()
    }

    fn bernstein(&self, segment: usize) -> Vec<Vec<f64>> {
        match &self.segments[segment.min(self.segments.len() - 1)] {
            Segment::Bezier(c) => c.y[..self.dim].iter().map(|c| c.to_vec()).collect(),
            _ => self
                .local_polynomial(segment)
                .iter()
                .map(|c| super::poly::monomial_to_bernstein(c))
                .collect(),
        }
    }

    fn form(&self, segment: usize) -> SegmentForm {
        AnimationCurve::form(self, segment)
    }

    fn linear_ends(&self) -> Option<[Point; 2]> {
        Some(self.slopes)
    }

    fn held_before_start(&self) -> Option<Point> {
        let jumps = matches!(
            self.segments.first(),
            Some(Segment::Steps(_, Jump::Start | Jump::Both))
        );
        jumps.then(|| self.values[0])
    }

    fn rough_points(&self, segment: usize) -> Vec<RoughPoint> {
        let duration = self.breaks[segment + 1] - self.breaks[segment];
        match &self.segments[segment] {
            _ if duration <= 0.0 => Vec::new(),
            &Segment::Penner(family, mode, shape) => {
                penner_rough_points(family, mode, &shape, duration)
            }
            Segment::CubicBezier(p) => {
                vertical_ends(&[0.0, p[0], p[2], 1.0], &[0.0, p[1], p[3], 1.0], duration)
            }
            Segment::Bezier(c) => (0..self.dim)
                .flat_map(|d| vertical_ends(&c.x[d], &c.y[d], duration))
                .collect(),
            _ => Vec::new(),
        }
    }

    fn cost(&self) -> f64 {
        // A Newton-bisection solve of x(u) = t per dimension.
        (150 * self.dim) as f64
    }
}

/// The handles `[left, right]` of every key for dimension `d`: the given
/// ones put on the right side of their key, then Blender's
/// `BKE_fcurve_handles_recalc` (skipped for a single key, as Blender does).
fn dimension_handles(keys: &[AnimationKey], d: usize, flatten_ends: bool) -> Vec<[Handle; 2]> {
    let n = keys.len();
    let point = |k: &AnimationKey| [k.t, k.value[d]];
    let mut out: Vec<[Handle; 2]> = keys
        .iter()
        .map(|k| {
            let [x, y] = point(k);
            let given = |h: Option<(f64, Point)>, default: f64| {
                h.map_or([default, y], |(ht, hv)| [ht, hv[d]])
            };
            // Blender's insert defaults (one time unit away, level) for
            // sides it recomputes anyway.
            let mut left = given(k.left, x - 1.0);
            let mut right = given(k.right, x + 1.0);
            // sort_time_fcurve: both on the wrong side swap, else clamp.
            if left[0] > x && right[0] < x {
                std::mem::swap(&mut left, &mut right);
            } else {
                left[0] = left[0].min(x);
                right[0] = right[0].max(x);
            }
            [left, right]
        })
        .collect();
    if n < 2 {
        return out;
    }
    for i in 0..n {
        let prev = (i > 0).then(|| point(&keys[i - 1]));
        let next = (i + 1 < n).then(|| point(&keys[i + 1]));
        let key = &keys[i];
        calc_handles(
            point(key),
            prev,
            next,
            key.left_type,
            key.right_type,
            &mut out[i],
        );
        let end = i == 0 || i == n - 1;
        if flatten_ends && end && key.left_type.is_auto() && key.right_type.is_auto() {
            out[i][0][1] = key.value[d];
            out[i][1][1] = key.value[d];
        }
    }
    out
}

/// Blender's `calchandleNurb_intern` for one F-curve key (`is_fcurve`,
/// smoothing None, the left handle leading an aligned pair): the handles
/// `h` of key `p` between `prev` and `next` (mirrored through `p` when
/// missing).
fn calc_handles(
    p: [f64; 2],
    prev: Option<[f64; 2]>,
    next: Option<[f64; 2]>,
    left_type: HandleType,
    right_type: HandleType,
    h: &mut [Handle; 2],
) {
    use HandleType::*;
    if left_type == Free && right_type == Free {
        return;
    }
    let mirror = |q: [f64; 2]| [2.0 * p[0] - q[0], 2.0 * p[1] - q[1]];
    // At least one neighbour exists (two keys or more).
    let p1 = prev.unwrap_or_else(|| mirror(next.unwrap_or(p)));
    let p3 = next.unwrap_or_else(|| mirror(p1));
    let da = [p[0] - p1[0], p[1] - p1[1]];
    let db = [p3[0] - p[0], p3[1] - p[1]];
    if left_type.is_auto() || right_type.is_auto() {
        auto_handles(p, (prev, next), (da, db), (left_type, right_type), h);
    }
    if left_type == Vector {
        h[0] = [p[0] - da[0] / 3.0, p[1] - da[1] / 3.0];
    }
    if right_type == Vector {
        h[1] = [p[0] + db[0] / 3.0, p[1] + db[1] / 3.0];
    }
    if left_type != Free && right_type != Free && (left_type == Aligned || right_type == Aligned) {
        align_handles(p, left_type, right_type, h);
    }
}

/// [`calc_handles`]' automatic handles (`auto`, `auto_clamped`) of key `p`
/// from the differences `da` to it and `db` from it: along the mean
/// direction, their lengths the neighbours' time distances (neither more
/// than five times the other), clamped at extremes and at the neighbours'
/// values, and kept on one line through the key when clamped.
fn auto_handles(
    p: [f64; 2],
    (prev, next): (Option<[f64; 2]>, Option<[f64; 2]>),
    (da, db): ([f64; 2], [f64; 2]),
    (left_type, right_type): (HandleType, HandleType),
    h: &mut [Handle; 2],
) {
    use HandleType::*;
    let mut la = if da[0] == 0.0 { 1.0 } else { da[0] };
    let mut lb = if db[0] == 0.0 { 1.0 } else { db[0] };
    let tvec = [db[0] / lb + da[0] / la, db[1] / lb + da[1] / la];
    let len = tvec[0] * 2.5614;
    if len != 0.0 {
        if la > 5.0 * lb {
            la = 5.0 * lb;
        }
        if lb > 5.0 * la {
            lb = 5.0 * la;
        }
        let (mut left_violate, mut right_violate) = (false, false);
        let extreme = |prev: [f64; 2], next: [f64; 2]| {
            let (yd1, yd2) = (prev[1] - p[1], next[1] - p[1]);
            (
                (yd1 <= 0.0 && yd2 <= 0.0) || (yd1 >= 0.0 && yd2 >= 0.0),
                yd1,
            )
        };
        if left_type.is_auto() {
            let f = la / len;
            h[0] = [p[0] - tvec[0] * f, p[1] - tvec[1] * f];
            if let (AutoClamped, Some(pv), Some(nx)) = (left_type, prev, next) {
                let (flat, yd1) = extreme(pv, nx);
                if flat {
                    h[0][1] = p[1];
                } else if yd1 <= 0.0 {
                    if pv[1] > h[0][1] {
                        h[0][1] = pv[1];
                        left_violate = true;
                    }
                } else if pv[1] < h[0][1] {
                    h[0][1] = pv[1];
                    left_violate = true;
                }
            }
        }
        if right_type.is_auto() {
            let f = lb / len;
            h[1] = [p[0] + tvec[0] * f, p[1] + tvec[1] * f];
            if let (AutoClamped, Some(pv), Some(nx)) = (right_type, prev, next) {
                let (flat, yd1) = extreme(pv, nx);
                if flat {
                    h[1][1] = p[1];
                } else if yd1 <= 0.0 {
                    if nx[1] < h[1][1] {
                        h[1][1] = nx[1];
                        right_violate = true;
                    }
                } else if nx[1] > h[1][1] {
                    h[1][1] = nx[1];
                    right_violate = true;
                }
            }
        }
        if left_violate || right_violate {
            // Keep the two handles on one line through the key.
            let h1x = h[0][0] - p[0];
            let h2x = p[0] - h[1][0];
            if left_violate {
                h[1][1] = p[1] + ((p[1] - h[0][1]) / h1x) * h2x;
            } else {
                h[0][1] = p[1] + ((p[1] - h[1][1]) / h2x) * h1x;
            }
        }
    }
}

/// [`calc_handles`]' aligned handles: an aligned side turned opposite the
/// other handle, keeping its own length (the left one leads).
fn align_handles(p: [f64; 2], left_type: HandleType, right_type: HandleType, h: &mut [Handle; 2]) {
    use HandleType::*;
    let length = |q: Handle| (p[0] - q[0]).hypot(p[1] - q[1]);
    let mut la = length(h[0]);
    let mut lb = length(h[1]);
    if la == 0.0 {
        la = 1.0;
    }
    if lb == 0.0 {
        lb = 1.0;
    }
    let ratio = la / lb;
    if right_type == Aligned && la > 1e-5 {
        h[1] = [
            p[0] + (p[0] - h[0][0]) / ratio,
            p[1] + (p[1] - h[0][1]) / ratio,
        ];
    }
    if left_type == Aligned && lb > 1e-5 {
        h[0] = [
            p[0] + ratio * (p[0] - h[1][0]),
            p[1] + ratio * (p[1] - h[1][1]),
        ];
    }
}

/// The segment leaving key `i`.
fn segment(
    keys: &[AnimationKey],
    handles: &[[[Handle; 2]; MAX_DIM]],
    i: usize,
    dim: usize,
) -> Segment {
    match keys[i].interpolation {
        Interpolation::Constant => Segment::Constant,
        Interpolation::Linear => Segment::Linear,
        Interpolation::Penner(family, mode, shape) => {
            Segment::Penner(family, mode.resolve(family), shape)
        }
        Interpolation::CubicBezier(p) => Segment::CubicBezier(p),
        Interpolation::Steps(n, jump) => Segment::Steps(n, jump),
        Interpolation::Bezier => {
            let mut x = [[0.0; 4]; MAX_DIM];
            let mut y = [[0.0; 4]; MAX_DIM];
            for d in 0..dim {
                let v1 = [keys[i].t, keys[i].value[d]];
                let v4 = [keys[i + 1].t, keys[i + 1].value[d]];
                let (v2, v3) = correct_bezpart(v1, handles[i][d][1], handles[i + 1][d][0], v4);
                x[d] = [v1[0], v2[0], v3[0], v4[0]];
                y[d] = [v1[1], v2[1], v3[1], v4[1]];
            }
            Segment::Bezier(Box::new(BezierControls { x, y }))
        }
    }
}

/// Blender's `BKE_fcurve_correct_bezpart`: each handle whose time extent is
/// longer than the interval is shortened along its own direction to reach
/// the other key's time.
fn correct_bezpart(v1: Handle, v2: Handle, v3: Handle, v4: Handle) -> (Handle, Handle) {
    let h1 = [v1[0] - v2[0], v1[1] - v2[1]];
    let h2 = [v4[0] - v3[0], v4[1] - v3[1]];
    let len = v4[0] - v1[0];
    let (len1, len2) = (h1[0].abs(), h2[0].abs());
    let (mut a, mut b) = (v2, v3);
    if len1 + len2 == 0.0 {
        return (a, b);
    }
    if len1 > len {
        let fac = len / len1;
        a = [v1[0] - fac * h1[0], v1[1] - fac * h1[1]];
    }
    if len2 > len {
        let fac = len / len2;
        b = [v4[0] - fac * h2[0], v4[1] - fac * h2[1]];
    }
    (a, b)
}

/// dP/dt beyond the first (`last` false) or last key, Blender's linear
/// extrapolation: flat after a constant key, to the neighbouring key after
/// a linear one, along the outer handle otherwise.
fn end_slope(
    keys: &[AnimationKey],
    handles: &[[[Handle; 2]; MAX_DIM]],
    d: usize,
    last: bool,
) -> f64 {
    let n = keys.len();
    let (e, nb) = if last {
        (n - 1, n.saturating_sub(2))
    } else {
        (0, 1.min(n - 1))
    };
    let key = &keys[e];
    match key.interpolation {
        Interpolation::Constant => 0.0,
        Interpolation::Linear => {
            let fac = keys[nb].t - key.t;
            if n == 1 || fac == 0.0 {
                0.0
            } else {
                (keys[nb].value[d] - key.value[d]) / fac
            }
        }
        _ => {
            let h = handles[e][d][if last { 1 } else { 0 }];
            let fac = key.t - h[0];
            if fac == 0.0 {
                0.0
            } else {
                (key.value[d] - h[1]) / fac
            }
        }
    }
}

/// Value and derivatives of `y` with respect to `x` on the cubic Bezier
/// with control times `x` (increasing in `u`) and values `y`, at time `t`.
fn time_value_bezier(x: &[f64; 4], y: &[f64; 4], t: f64, order: Order) -> (f64, f64, f64) {
    let cx = monomial(x);
    let cy = monomial(y);
    let u = solve_increasing(&cx, x[0], x[3], t);
    let v = ((cy[3] * u + cy[2]) * u + cy[1]) * u + cy[0];
    if order == Order::Value {
        return (v, 0.0, 0.0);
    }
    let dx = derivatives(&cx, u);
    let dy = derivatives(&cy, u);
    let (d1, d2) = parametric_slope(
        dx,
        dy,
        x[3] - x[0],
        (y[0] - y[3])
            .abs()
            .max(y[1].abs())
            .max(y[2].abs())
            .max(y[0].abs()),
    );
    (v, d1, d2)
}

/// The `u` at which the cubic Bezier with control times `x` (increasing in
/// `u`) reaches time `t`, as a segment's evaluation finds it.
pub(crate) fn bezier_parameter(x: &[f64; 4], t: f64) -> f64 {
    solve_increasing(&monomial(x), x[0], x[3], t)
}

/// `[c0, c1, c2, c3]` of the cubic Bezier with controls `p`.
fn monomial(p: &[f64; 4]) -> [f64; 4] {
    [
        p[0],
        3.0 * (p[1] - p[0]),
        3.0 * (p[2] - 2.0 * p[1] + p[0]),
        p[3] - p[0] + 3.0 * (p[1] - p[2]),
    ]
}

/// First, second and third derivative of the cubic `c` at `u`.
fn derivatives(c: &[f64; 4], u: f64) -> [f64; 3] {
    [
        c[1] + (2.0 * c[2] + 3.0 * c[3] * u) * u,
        2.0 * c[2] + 6.0 * c[3] * u,
        6.0 * c[3],
    ]
}

/// The `u` in [0, 1] where the non-decreasing cubic `c` (from `lo` at 0 to
/// `hi` at 1) reaches `t`: [`safeguarded_newton`] from the linear guess.
fn solve_increasing(c: &[f64; 4], lo: f64, hi: f64, t: f64) -> f64 {
    if t <= lo {
        return 0.0;
    }
    if t >= hi {
        return 1.0;
    }
    let g = |u: f64| {
        let f = ((c[3] * u + c[2]) * u + c[1]) * u + c[0] - t;
        (f, c[1] + (2.0 * c[2] + 3.0 * c[3] * u) * u)
    };
    let tolerance = 2.0 * f64::EPSILON * lo.abs().max(hi.abs());
    safeguarded_newton(g, (0.0, 1.0), (t - lo) / (hi - lo), tolerance)
}

/// `dy/dx` and `d2y/dx2` of a parametric curve from `[x', x'', x''']` and
/// `[y', y'', y''']` at one parameter. Where `x' = 0` (a handle with no time
/// extent) the slope is the limit `y''/x''` when `y'` vanishes too, and
/// unbounded (non-finite, which the service reports) otherwise.
fn parametric_slope(dx: [f64; 3], dy: [f64; 3], x_scale: f64, y_scale: f64) -> (f64, f64) {
    let [x1, x2, x3] = dx;
    let [y1, y2, y3] = dy;
    if x1.abs() > 1e-12 * x_scale {
        let d1 = y1 / x1;
        let d2 = (y2 * x1 - y1 * x2) / (x1 * x1 * x1);
        return (d1, d2);
    }
    if y1.abs() > 1e-12 * y_scale {
        return (f64::INFINITY.copysign(y1), f64::INFINITY);
    }
    // y ~ y2 u^2/2 + y3 u^3/6, x ~ x2 u^2/2 + x3 u^3/6.
    if x2 != 0.0 {
        let d1 = y2 / x2;
        let curl = y3 * x2 - y2 * x3;
        let d2 = if curl.abs() <= 1e-12 * (y3 * x2).abs().max((y2 * x3).abs()) {
            0.0
        } else {
            f64::INFINITY.copysign(curl)
        };
        (d1, d2)
    } else if x3 != 0.0 {
        (y3 / x3, if y2 == 0.0 { 0.0 } else { f64::INFINITY })
    } else {
        (f64::INFINITY, f64::INFINITY)
    }
}

/// Blender 3.4's `BLI_easing_<family>_<mode>(time, begin, change, duration)`
/// in f64, generic over [`Real`] so that one formula gives the value and,
/// with [`Dual2`], both derivatives with respect to time.
fn blender_ease<R: Real>(
    family: Family,
    mode: Mode,
    time: R,
    begin: f64,
    change: f64,
    duration: f64,
    shape: &EaseShape,
) -> R {
    let (t, b, c, d) = (time, begin, change, duration);
    let k = R::of;
    let half = d / 2.0;
    match family {
        Family::Back => back(mode, t, b, c, d, shape.back),
        Family::Bounce => match mode {
            Mode::Out => bounce_out(t, b, c, d),
            Mode::In => bounce_in(t, b, c, d),
            Mode::InOut if t.value() < half => bounce_in(t * k(2.0), 0.0, c, d) * k(0.5) + k(b),
            Mode::InOut => bounce_out(t * k(2.0) - k(d), 0.0, c, d) * k(0.5) + k(c * 0.5 + b),
        },
        Family::Circ => circ(mode, t, b, c, d),
        Family::Cubic | Family::Quart | Family::Quint | Family::Quad => {
            power(family, mode, t, b, c, d)
        }
        Family::Sine => sine(mode, t, b, c, d),
        Family::Expo => match mode {
            Mode::In => expo_in(t, b, c, d),
            Mode::Out => expo_out(t, b, c, d),
            Mode::InOut if t.value() <= half => expo_in(t, b, c / 2.0, half),
            Mode::InOut => expo_out(t - k(half), b + c / 2.0, c / 2.0, half),
        },
        Family::Elastic => elastic(mode, t, b, c, d, shape.amplitude, shape.period),
    }
}

/// Where a Penner easing's speed is rough over a segment of `d` (offsets,
/// increasing): circ's vertical tangents (in: the end, out: the start,
/// in-out: the middle); bounce's contacts, where the velocity jumps (out:
/// 1, 2 and 2.5 of 2.75; in: mirrored; in-out: both halves, squeezed);
/// elastic's blend edge, where the amplitude's slope jumps, a quarter
/// period from where the oscillation meets the target; and the middle of
/// every in-out, where two formulas meet.
fn penner_rough_points(family: Family, mode: Mode, shape: &EaseShape, d: f64) -> Vec<RoughPoint> {
    let kink = |offset: f64| RoughPoint {
        offset,
        infinite: false,
    };
    let mut out: Vec<RoughPoint> = match (family, mode) {
        (Family::Circ, Mode::In) => vec![RoughPoint {
            offset: d,
            infinite: true,
        }],
        (Family::Circ, Mode::Out) => vec![RoughPoint {
            offset: 0.0,
            infinite: true,
        }],
        (Family::Circ, Mode::InOut) => vec![RoughPoint {
            offset: 0.5 * d,
            infinite: true,
        }],
        (Family::Bounce, _) => {
            let contacts = [1.0 / 2.75, 2.0 / 2.75, 2.5 / 2.75];
            let (ins, outs) = (contacts.map(|c| 1.0 - c), contacts);
            match mode {
                Mode::Out => outs.map(|c| kink(c * d)).to_vec(),
                Mode::In => ins.iter().rev().map(|c| kink(c * d)).collect(),
                Mode::InOut => {
                    let first = ins.iter().rev().map(|c| kink(0.5 * c * d));
                    let second = outs.iter().map(|c| kink(0.5 * (1.0 + c) * d));
                    first.chain([kink(0.5 * d)]).chain(second).collect()
                }
            }
        }
        (Family::Elastic, _) => {
            let period = match (shape.period, mode) {
                (p, _) if p != 0.0 => p,
                (_, Mode::InOut) => d * (0.3 * 1.5),
                _ => d * 0.3,
            };
            let s = (period / 4.0).abs();
            match mode {
                Mode::In => vec![kink(d - s)],
                Mode::Out => vec![kink(s)],
                Mode::InOut => vec![kink(0.5 * (d - s)), kink(0.5 * d), kink(0.5 * (d + s))],
            }
        }
        (_, Mode::InOut) => vec![kink(0.5 * d)],
        _ => Vec::new(),
    };
    out.retain(|p| {
        (0.0..=d).contains(&p.offset) && (p.infinite || (p.offset > 0.0 && p.offset < d))
    });
    out
}

/// A (time, value) Bezier over a segment of `d` whose time handle has no
/// length at an end while its value handle has: a vertical tangent there.
fn vertical_ends(x: &[f64; 4], y: &[f64; 4], d: f64) -> Vec<RoughPoint> {
    let mut out = Vec::new();
    if x[1] == x[0] && y[1] != y[0] {
        out.push(RoughPoint {
            offset: 0.0,
            infinite: true,
        });
    }
    if x[3] == x[2] && y[3] != y[2] {
        out.push(RoughPoint {
            offset: d,
            infinite: true,
        });
    }
    out
}

/// Blender's `BLI_easing_back_ease_*` with overshoot `s` (1.525 times it
/// in-out).
fn back<R: Real>(mode: Mode, t: R, b: f64, c: f64, d: f64, s: f64) -> R {
    let k = R::of;
    match mode {
        Mode::In => {
            let t = t / k(d);
            k(c) * t * t * (k(s + 1.0) * t - k(s)) + k(b)
        }
        Mode::Out => {
            let t = t / k(d) - k(1.0);
            k(c) * (t * t * (k(s + 1.0) * t + k(s)) + k(1.0)) + k(b)
        }
        Mode::InOut => {
            let s = s * 1.525;
            let t = t / k(d / 2.0);
            if t.value() < 1.0 {
                k(c / 2.0) * (t * t * (k(s + 1.0) * t - k(s))) + k(b)
            } else {
                let t = t - k(2.0);
                k(c / 2.0) * (t * t * (k(s + 1.0) * t + k(s)) + k(2.0)) + k(b)
            }
        }
    }
}

/// Blender's `BLI_easing_circ_ease_*`.
fn circ<R: Real>(mode: Mode, t: R, b: f64, c: f64, d: f64) -> R {
    let k = R::of;
    match mode {
        Mode::In => {
            let t = t / k(d);
            -k(c) * ((k(1.0) - t * t).sqrt() - k(1.0)) + k(b)
        }
        Mode::Out => {
            let t = t / k(d) - k(1.0);
            k(c) * (k(1.0) - t * t).sqrt() + k(b)
        }
        Mode::InOut => {
            let t = t / k(d / 2.0);
            if t.value() < 1.0 {
                k(-c / 2.0) * ((k(1.0) - t * t).sqrt() - k(1.0)) + k(b)
            } else {
                let t = t - k(2.0);
                k(c / 2.0) * ((k(1.0) - t * t).sqrt() + k(1.0)) + k(b)
            }
        }
    }
}

/// Blender's quad, cubic, quart and quint easings: odd powers come back up
/// from -1, even ones come down.
fn power<R: Real>(family: Family, mode: Mode, t: R, b: f64, c: f64, d: f64) -> R {
    let k = R::of;
    let power = |t: R| match family {
        Family::Quad => t * t,
        Family::Cubic => t * t * t,
        Family::Quart => t * t * t * t,
        _ => t * t * t * t * t,
    };
    let odd = matches!(family, Family::Cubic | Family::Quint);
    match mode {
        Mode::In => k(c) * power(t / k(d)) + k(b),
        Mode::Out => {
            let t = t / k(d) - k(1.0);
            if odd {
                k(c) * (power(t) + k(1.0)) + k(b)
            } else {
                -k(c) * (power(t) - k(1.0)) + k(b)
            }
        }
        Mode::InOut => {
            let t = t / k(d / 2.0);
            if t.value() < 1.0 {
                k(c / 2.0) * power(t) + k(b)
            } else {
                let t = t - k(2.0);
                if odd {
                    k(c / 2.0) * (power(t) + k(2.0)) + k(b)
                } else {
                    k(-c / 2.0) * (power(t) - k(2.0)) + k(b)
                }
            }
        }
    }
}

/// Blender's `BLI_easing_sine_ease_*`.
fn sine<R: Real>(mode: Mode, t: R, b: f64, c: f64, d: f64) -> R {
    let k = R::of;
    match mode {
        Mode::In => -k(c) * (t / k(d) * k(std::f64::consts::FRAC_PI_2)).cos() + k(c + b),
        Mode::Out => k(c) * (t / k(d) * k(std::f64::consts::FRAC_PI_2)).sin() + k(b),
        Mode::InOut => k(-c / 2.0) * ((k(std::f64::consts::PI) * t / k(d)).cos() - k(1.0)) + k(b),
    }
}

fn bounce_out<R: Real>(t: R, b: f64, c: f64, d: f64) -> R {
    let k = R::of;
    let t = t / k(d);
    let tv = t.value();
    let (t, lift) = if tv < 1.0 / 2.75 {
        (t, 0.0)
    } else if tv < 2.0 / 2.75 {
        (t - k(1.5 / 2.75), 0.75)
    } else if tv < 2.5 / 2.75 {
        (t - k(2.25 / 2.75), 0.9375)
    } else {
        (t - k(2.625 / 2.75), 0.984375)
    };
    k(c) * (k(7.5625) * t * t + k(lift)) + k(b)
}

fn bounce_in<R: Real>(t: R, b: f64, c: f64, d: f64) -> R {
    R::of(c) - bounce_out(R::of(d) - t, 0.0, c, d) + R::of(b)
}

/// 2^-10, and the scale that makes Blender's expo reach exactly 0 and 1.
const POW_MIN: f64 = 0.0009765625;
const POW_SCALE: f64 = 1.0 / (1.0 - POW_MIN);

fn expo_in<R: Real>(t: R, b: f64, c: f64, d: f64) -> R {
    let k = R::of;
    k(c) * ((k(10.0) * (t / k(d) - k(1.0))).exp2() - k(POW_MIN)) * k(POW_SCALE) + k(b)
}

fn expo_out<R: Real>(t: R, b: f64, c: f64, d: f64) -> R {
    let k = R::of;
    k(c) * (k(1.0) - ((k(-10.0) * t / k(d)).exp2() - k(POW_MIN)) * k(POW_SCALE)) + k(b)
}

/// Blender's elastic with `USE_ELASTIC_BLEND`: an amplitude below the
/// change (or 0) scales the oscillation by amplitude / |change| and blends
/// the factor back to 1 within period / 4 of the crossing.
fn elastic<R: Real>(mode: Mode, time: R, b: f64, c: f64, d: f64, amplitude: f64, period: f64) -> R {
    let k = R::of;
    let two_pi = 2.0 * std::f64::consts::PI;
    let period = if period == 0.0 {
        if mode == Mode::InOut {
            d * (0.3 * 1.5)
        } else {
            d * 0.3
        }
    } else {
        period
    };
    let t = match mode {
        Mode::In => time / k(d) - k(1.0),
        Mode::Out => -(time / k(d)),
        Mode::InOut => time / k(d / 2.0) - k(1.0),
    };
    let (f, s, amplitude) = if amplitude == 0.0 || amplitude < c.abs() {
        let s = period / 4.0;
        (elastic_blend(t, c, d, amplitude, s), s, c)
    } else {
        (k(1.0), period / two_pi * (c / amplitude).asin(), amplitude)
    };
    let core =
        |t: R| k(amplitude) * (k(10.0) * t).exp2() * ((t * k(d) - k(s)) * k(two_pi / period)).sin();
    match mode {
        Mode::In => -f * core(t) + k(b),
        Mode::Out => f * core(t) + k(c + b),
        Mode::InOut => {
            if t.value() < 0.0 {
                f * k(-0.5) * core(t) + k(b)
            } else {
                f * k(0.5) * core(-t) + k(c + b)
            }
        }
    }
}

fn elastic_blend<R: Real>(t: R, c: f64, d: f64, amplitude: f64, s: f64) -> R {
    let k = R::of;
    if c == 0.0 {
        return k(1.0);
    }
    let ts = s.abs();
    let f = if amplitude != 0.0 {
        amplitude / c.abs()
    } else {
        0.0
    };
    let td = (t * k(d)).abs();
    if td.value() < ts {
        let l = td / k(ts);
        k(f) * l + (k(1.0) - l)
    } else {
        k(f)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn key(t: f64, v: f64, interpolation: Interpolation) -> AnimationKey {
        AnimationKey {
            t,
            value: [v, 0.0, 0.0, 0.0],
            interpolation,
            left_type: HandleType::AutoClamped,
            right_type: HandleType::AutoClamped,
            left: None,
            right: None,
        }
    }

    #[test]
    fn blender_two_key_auto_handles() {
        // Blender 3.4, keys (0, 0) and (10, 10), Auto handles, smoothing
        // None, linear extrapolation: handles at +-10/2.5614 along the line
        // (Blender prints 3.9041150 in f32).
        let keys = [
            AnimationKey {
                left_type: HandleType::Auto,
                right_type: HandleType::Auto,
                ..key(0.0, 0.0, Interpolation::Bezier)
            },
            AnimationKey {
                left_type: HandleType::Auto,
                right_type: HandleType::Auto,
                ..key(10.0, 10.0, Interpolation::Bezier)
            },
        ];
        let c = AnimationCurve::new(&keys, 1, false);
        let h = 10.0 / 2.5614;
        assert_eq!(c.handles(0, 0), [[-h, -h], [h, h]]);
        assert!((c.handles(1, 0)[0][0] - (10.0 - h)).abs() < 1e-14);
        assert!((3.9041150 - h).abs() < 1e-6);
        // The curve is the straight line, and extends along it.
        for t in [-5.0, 0.0, 1.25, 5.0, 9.5, 10.0, 12.0] {
            let j = c.evaluate(0, t, Order::Second);
            assert!((j.value[0] - t).abs() < 1e-13, "{t}: {}", j.value[0]);
            assert!((j.d1[0] - 1.0).abs() < 1e-12 && j.d2[0].abs() < 1e-12);
        }
        // Under constant extrapolation the end handles are flat.
        let c = AnimationCurve::new(&keys, 1, true);
        assert_eq!(c.handles(0, 0), [[-h, 0.0], [h, 0.0]]);
    }

    #[test]
    fn expo_and_penner_reach_their_ends() {
        let shape = EaseShape::default();
        for family in Family::ALL {
            for mode in [Mode::In, Mode::Out, Mode::InOut] {
                let start = blender_ease(family, mode, 0.0, 2.0, 3.0, 1.5, &shape);
                let end = blender_ease(family, mode, 1.5, 2.0, 3.0, 1.5, &shape);
                // Elastic starts 2^-10 of its amplitude off (Blender returns
                // the key there); the others are exact to rounding.
                let tol = if family == Family::Elastic {
                    3.0 * 2f64.powi(-10)
                } else {
                    1e-14
                };
                assert!((start - 2.0).abs() <= tol, "{family:?} {mode:?} {start}");
                assert!((end - 5.0).abs() <= tol, "{family:?} {mode:?} {end}");
            }
        }
    }

    #[test]
    fn dual_derivatives_match_differences() {
        let shape = EaseShape {
            back: 2.5,
            amplitude: 0.5,
            period: 0.7,
        };
        for family in Family::ALL {
            for mode in [Mode::In, Mode::Out, Mode::InOut] {
                for t in [0.13, 0.41, 0.77, 1.09, 1.37] {
                    let j = blender_ease(family, mode, Dual2::variable(t), -1.0, 4.0, 1.5, &shape);
                    let h = 1e-5;
                    let f = |t: f64| blender_ease(family, mode, t, -1.0, 4.0, 1.5, &shape);
                    let d1 = (f(t + h) - f(t - h)) / (2.0 * h);
                    let d2 = (f(t + h) - 2.0 * f(t) + f(t - h)) / (h * h);
                    // The same formula; Dual2's products may round differently.
                    assert!((j.v - f(t)).abs() <= 1e-14 * (1.0 + f(t).abs()));
                    // Central differences: O(h^2) truncation, O(eps/h^2)
                    // rounding in the second.
                    assert!(
                        (j.d - d1).abs() < 1e-5 * (1.0 + d1.abs()),
                        "{family:?} {mode:?} {t}: {} vs {d1}",
                        j.d
                    );
                    assert!(
                        (j.dd - d2).abs() < 1e-2 * (1.0 + d2.abs()),
                        "{family:?} {mode:?} {t}: {} vs {d2}",
                        j.dd
                    );
                }
            }
        }
    }

    #[test]
    fn handles_cut_back_keep_time_increasing() {
        // A right handle reaching past the next key is shortened along
        // itself to end at the next key's time.
        let (a, b) = correct_bezpart([0.0, 0.0], [3.0, 6.0], [1.5, 1.0], [2.0, 1.0]);
        assert_eq!(a, [2.0, 4.0]);
        assert_eq!(b, [1.5, 1.0]);
    }

    #[test]
    fn parametric_slope_at_a_zero_length_handle() {
        // CSS ease-out, cubic-bezier(0, 0, 0.58, 1), starts with slope
        // y''/x'' = 6 / 3.48 at progress 0.
        let (v, d1, _) = time_value_bezier(
            &[0.0, 0.0, 0.58, 1.0],
            &[0.0, 0.0, 1.0, 1.0],
            0.0,
            Order::First,
        );
        assert_eq!(v, 0.0);
        assert!((d1 - 6.0 / 3.48).abs() < 1e-12, "{d1}");
    }
}
