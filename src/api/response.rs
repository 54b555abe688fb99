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
}

/// One camera frame, ready for three.js `camera.position` / `camera.quaternion`.
#[derive(Debug, Clone, Serialize)]
pub struct CameraFrame {
    pub t: f64,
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

/// Body of a `/v1/camera-path` answer.
#[derive(Debug, Serialize)]
pub struct CameraResponse {
    pub fps: f64,
    pub count: usize,
    /// `follow` on a closed path: the frame's twist at the seam, radians.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub twist_at_seam: Option<f64>,
    pub frames: Vec<CameraFrame>,
}
