//! Response bodies. Large arrays are serialised straight from the flat
//! sample buffers, without an intermediate `serde_json::Value` tree.

use serde::Serialize;
use serde::ser::{SerializeSeq, Serializer};

/// Rows of `dim` numbers taken from a flat buffer, serialised as `[[..], ..]`.
#[derive(Debug, Clone, Copy)]
pub struct Rows<'a> {
    pub data: &'a [f64],
    pub dim: usize,
}

impl Serialize for Rows<'_> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut seq = s.serialize_seq(Some(self.data.len() / self.dim.max(1)))?;
        for row in self.data.chunks_exact(self.dim.max(1)) {
            seq.serialize_element(row)?;
        }
        seq.end()
    }
}

/// Body of a `/v1/sample` answer.
#[derive(Debug, Serialize)]
pub struct SampleResponse<'a> {
    pub method: &'static str,
    pub dimension: usize,
    pub domain: [f64; 2],
    pub count: usize,
    pub t: &'a [f64],
    /// When each sample is shown, where that is not `t` (arc length or an
    /// easing re-times the grid).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub time: Option<&'a [f64]>,
    pub values: Rows<'a>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub derivatives: Option<Rows<'a>>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub second_derivatives: Option<Rows<'a>>,
    /// Distance from the start at each sample.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub arc_length: Option<&'a [f64]>,
    /// Length of the whole curve.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub length: Option<f64>,
    /// `composite_bezier`: how the pieces meet at each interior key.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub continuity: Option<&'a [&'static str]>,
}

/// Body of a `/v1/easing` answer.
#[derive(Debug, Serialize)]
pub struct EasingResponse<'a> {
    pub easing: &'a serde_json::Value,
    pub x: &'a [f64],
    pub y: &'a [f64],
}

/// One polynomial piece of a `/v1/coefficients` answer.
#[derive(Debug, Serialize)]
pub struct SegmentOut {
    pub interval: [f64; 2],
    pub degree: usize,
    pub coefficients: Vec<Vec<f64>>,
    /// A Bezier in (time, value) (`animation_curve`'s bezier segments, with
    /// basis bernstein): the control points' times, one vector per
    /// dimension; control point j of dimension d is
    /// `(times[d][j], coefficients[d][j])`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub times: Option<Vec<Vec<f64>>>,
    /// Decimal digits that evaluating these coefficients in f64 anywhere on
    /// the segment can lose, relative to the curve's size: `log10` of the
    /// largest `sum_k |c_k| |x|^k` (control points: the largest `|P_k|`)
    /// over the curve's largest value, at least 0, to one decimal.
    pub digits_lost: f64,
}

/// An instant where a curve's value is not its piece's: a piece of degree 0
/// holds its value over `[start, end)`, and the curve may take another at a
/// break itself (`step`'s last key, every key but the last under `hold:
/// next`, an `animation_curve` key after a constant segment).
#[derive(Debug, Clone, Serialize)]
pub struct Jump {
    pub t: f64,
    pub value: Vec<f64>,
}

/// Something an answer should be read with.
#[derive(Debug, Clone, Serialize)]
pub struct Warning {
    pub code: &'static str,
    pub detail: String,
    /// The segments it concerns.
    pub segments: Vec<usize>,
}

/// Body of a `/v1/coefficients` answer.
#[derive(Debug, Serialize)]
pub struct CoefficientsResponse {
    pub method: &'static str,
    pub dimension: usize,
    pub variable: crate::curve::Variable,
    pub order: &'static str,
    pub segments: Vec<SegmentOut>,
    /// `composite_bezier`: how the pieces meet at each interior key.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub continuity: Option<Vec<&'static str>>,
    /// Segments whose coefficients lose more than half of f64's digits in
    /// this variable (`ill_conditioned_variable`), with the variable to ask
    /// for instead.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub warnings: Vec<Warning>,
    /// The request's `extrapolate`, when it is not the default (clamp).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub extrapolate: Option<crate::curve::sampling::Extrapolate>,
    /// Where the curve's value at a break is not its piece's.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub jumps: Vec<Jump>,
    /// With `extrapolate: "extend"`, for a curve that extends linearly from
    /// its end values rather than by its end pieces (animation_curve,
    /// Blender's linear extrapolation): dP/dt before the start and after
    /// the end.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub end_slopes: Option<[Vec<f64>; 2]>,
}

/// One camera frame, ready for three.js `camera.position` / `camera.quaternion`.
#[derive(Debug, Clone, Serialize)]
pub struct CameraFrame {
    pub t: f64,
    /// When the frame is shown, where that is not `t` (arc length or an
    /// easing re-times the flight).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub time: Option<f64>,
    pub position: [f64; 3],
    /// Unit quaternion `[x, y, z, w]`.
    pub orientation: [f64; 4],
    /// The view direction (local -Z).
    pub forward: [f64; 3],
    /// The camera's up (local +Y).
    pub up: [f64; 3],
    /// Vertical field of view, degrees.
    pub fov: f64,
}

/// Body of a `/v1/query` answer.
#[derive(Debug, Serialize)]
pub struct QueryResponse<'a> {
    pub method: &'static str,
    pub dimension: usize,
    pub domain: [f64; 2],
    /// One answer per query, in order, under the query's own key.
    pub answers: &'a [Answer],
}

/// The answer to one query.
#[derive(Debug, Clone, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Answer {
    Bounds(BoundsAnswer),
    Extrema(ExtremaAnswer),
    Nearest(NearestAnswer),
    AtLength(AtLengthAnswer),
    Length(LengthAnswer),
    Hull(HullAnswer),
}

/// The box of the curve over `t`, and where each side is reached.
#[derive(Debug, Clone, Serialize)]
pub struct BoundsAnswer {
    pub t: [f64; 2],
    pub min: Vec<f64>,
    pub max: Vec<f64>,
    pub t_min: Vec<f64>,
    pub t_max: Vec<f64>,
}

/// Per dimension, the local extrema in t order.
#[derive(Debug, Clone, Serialize)]
pub struct ExtremaAnswer {
    pub dimensions: Vec<Vec<crate::curve::extrema::Extremum>>,
}

/// The nearest point of the curve.
#[derive(Debug, Clone, Serialize)]
pub struct NearestAnswer {
    pub t: f64,
    pub value: Vec<f64>,
    pub distance: f64,
}

/// Where the curve is at distances from its start.
#[derive(Debug, Clone, Serialize)]
pub struct AtLengthAnswer {
    /// The length of the whole curve.
    pub length: f64,
    pub t: Vec<f64>,
    pub values: Vec<Vec<f64>>,
}

/// The arc length over `t`.
#[derive(Debug, Clone, Serialize)]
pub struct LengthAnswer {
    pub t: [f64; 2],
    pub length: f64,
}

/// The convex hull of the control points.
#[derive(Debug, Clone, Serialize)]
pub struct HullAnswer {
    /// The affine dimension of the points (0: one point, 1: a segment, 2:
    /// a polygon, 3: a solid).
    pub rank: usize,
    pub vertices: Vec<Vec<f64>>,
    /// 3-D: triangles of indices into `vertices`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub faces: Option<Vec<[usize; 3]>>,
    /// Whether every checked sample of the curve lies inside (it must).
    pub contains_curve: bool,
    /// How many samples, evenly spaced in t, were checked.
    pub checked_samples: usize,
}

impl Answer {
    /// Whether every number in it is finite.
    pub fn is_finite(&self) -> bool {
        let all = |v: &[f64]| v.iter().all(|x| x.is_finite());
        match self {
            Answer::Bounds(b) => {
                all(&b.t) && all(&b.min) && all(&b.max) && all(&b.t_min) && all(&b.t_max)
            }
            Answer::Extrema(e) => e
                .dimensions
                .iter()
                .flatten()
                .all(|x| x.t.is_finite() && x.value.is_finite()),
            Answer::Nearest(n) => n.t.is_finite() && all(&n.value) && n.distance.is_finite(),
            Answer::AtLength(a) => {
                a.length.is_finite() && all(&a.t) && a.values.iter().all(|v| all(v))
            }
            Answer::Length(l) => all(&l.t) && l.length.is_finite(),
            Answer::Hull(h) => h.vertices.iter().all(|v| all(v)),
        }
    }
}
