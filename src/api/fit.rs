//! `/v1/fit` on the wire: recorded points in, the fewest keys of a method
//! out (`../shared/API-v1.md`, "/v1/fit").

use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

use super::animation::KeyHandle;
use super::parse::{bounded_keyframes, present, present_integer};
use super::request::RawParams;
use super::vector::Vector;
use crate::curve::animation::HandleType;

/// One recorded point: a value, and its time when the recording has times.
#[derive(Debug, Clone, Default, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields, expecting = "a point object")]
pub struct FitPoint {
    /// When the point was recorded: on every point (strictly increasing) or
    /// on none (then `parameterize` assigns t over [0, 1]).
    #[serde(default, deserialize_with = "present")]
    pub t: Option<f64>,
    pub value: Vector,
}

/// How points without t are given t over [0, 1].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[derive(Deserialize, Serialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum Parameterize {
    /// In proportion to the distance between consecutive points.
    #[default]
    Chord,
    /// In proportion to the square root of that distance.
    Centripetal,
    /// Evenly, whatever the distances.
    Uniform,
}

/// How one point's error is measured.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[derive(Deserialize, Serialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum ErrorMeasure {
    /// `|C(t_i) - P_i|`: the curve is where the recording was when it was
    /// there (the default when the points have t).
    AtTime,
    /// The distance from `P_i` to the nearest point of the curve, the shape
    /// alone (the default without t).
    Distance,
}

/// `smoothing`: lambda chosen by generalised cross-validation, or given.
#[derive(Debug, Clone, Copy, PartialEq, Deserialize, JsonSchema)]
#[serde(
    untagged,
    expecting = "smoothing is \"auto\" or {\"lambda\": a number >= 0}"
)]
pub enum Smoothing {
    /// `"auto"`: each coordinate's lambda by GCV, as scipy's
    /// `make_smoothing_spline(x, y)` chooses it.
    Auto(SmoothingAuto),
    /// `{"lambda": x}`: this lambda (scipy's scale) for every coordinate.
    Lambda(SmoothingLambda),
}

/// The word `"auto"`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum SmoothingAuto {
    Auto,
}

/// A given lambda.
#[derive(Debug, Clone, Copy, PartialEq, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct SmoothingLambda {
    /// >= 0; 0 interpolates the points.
    #[schemars(range(min = 0))]
    pub lambda: f64,
}

/// Body of `POST /v1/fit`.
#[derive(Debug, Clone, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields, expecting = "a request object")]
pub struct FitRequest {
    /// The method whose keys are fitted (`GET /v1/methods` says which fit).
    pub method: String,
    /// The method's params, as `/v1/sample` takes them.
    #[serde(default, deserialize_with = "present")]
    pub params: Option<RawParams>,
    /// 2 or more points of one dimension (1 to 4), at most the keyframe limit.
    #[serde(deserialize_with = "bounded_keyframes")]
    #[schemars(length(min = 2))]
    pub points: Vec<FitPoint>,
    /// The largest error allowed at any point, > 0, in the values' units.
    #[serde(default, deserialize_with = "present")]
    #[schemars(extend("exclusiveMinimum" = 0))]
    pub tolerance: Option<f64>,
    /// The most keys the answer may have, >= 2 (with tolerance: a fit that
    /// needs more answers with these many and `tolerance_met: false`).
    #[serde(default, deserialize_with = "present_integer")]
    #[schemars(range(min = 2))]
    pub max_keys: Option<u64>,
    /// How a point's error is measured (default at_time with t, distance
    /// without).
    #[serde(default, deserialize_with = "present")]
    pub error: Option<ErrorMeasure>,
    /// Points without t: how t is assigned over [0, 1] (not with t).
    #[serde(default, deserialize_with = "present")]
    pub parameterize: Option<Parameterize>,
    /// For noisy points (5 or more): the keys are fitted to the cubic
    /// smoothing spline of the points (each coordinate in t), within
    /// `tolerance` of it; the errors are reported against both.
    #[serde(default, deserialize_with = "present")]
    pub smoothing: Option<Smoothing>,
    /// hermite and composite_bezier fitted by distance (the shape of a
    /// stroke): where the points turn by more than this within a short
    /// stretch, a key breaks its tangent. Absent: no broken tangents.
    #[serde(default, deserialize_with = "present")]
    pub corners: Option<Corners>,
}

/// `corners`: the turn that makes a corner.
#[derive(Debug, Clone, Copy, PartialEq, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields, expecting = "corners is {\"angle\": degrees}")]
pub struct Corners {
    /// Degrees, in (0, 180): a turn sharper than this within the stretch
    /// of twice the tolerance (1% of the points' extent without one).
    #[schemars(extend("exclusiveMinimum" = 0, "exclusiveMaximum" = 180))]
    pub angle: f64,
}

/// A fitted key, as `/v1/sample` reads it.
#[derive(Debug, Clone, Default, Serialize)]
pub struct FittedKey {
    /// The key's time (none for a B-spline's control points).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub t: Option<f64>,
    pub value: Vector,
    /// dP/dt at the key (hermite, composite_bezier), fitting in time.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub tangent: Option<Vector>,
    /// dP/dt arriving at the key, fitting the shape alone (the same
    /// direction as `out_tangent`, its own length).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub in_tangent: Option<Vector>,
    /// dP/dt leaving the key, fitting the shape alone.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub out_tangent: Option<Vector>,
    /// `free` (animation_curve): the handles are as fitted.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub handle_type: Option<HandleType>,
    /// The handle before the key (animation_curve), `{t, value}`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub left_handle: Option<KeyHandle>,
    /// The handle after the key.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub right_handle: Option<KeyHandle>,
}

/// Body of a `/v1/fit` answer: `{method, params, keyframes}` posted to
/// `/v1/sample` is the fitted curve, and the errors are that curve's.
#[derive(Debug, Serialize)]
pub struct FitResponse<'a> {
    pub method: &'static str,
    pub params: &'a serde_json::value::RawValue,
    pub dimension: usize,
    pub keyframes: &'a [FittedKey],
    pub keys: usize,
    pub points: usize,
    pub error: ErrorMeasure,
    pub max_error: f64,
    pub max_error_index: usize,
    pub rms_error: f64,
    /// Whether every point is within the tolerance (absent without one).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub tolerance_met: Option<bool>,
    /// With `smoothing`: the lambdas, and the errors against the points as
    /// recorded (the others are against their smoothed values).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub smoothing: Option<&'a SmoothingReport>,
}

/// What smoothing did.
#[derive(Debug, Clone, Serialize)]
pub struct SmoothingReport {
    /// The lambda of each coordinate.
    pub lambda: Vec<f64>,
    /// The fitted curve's errors against the points as recorded.
    pub max_error: f64,
    pub max_error_index: usize,
    pub rms_error: f64,
}
