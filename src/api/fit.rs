//! `/v1/fit` on the wire: recorded points in, the fewest keys of a method
//! out (`../shared/API-v1.md`, "/v1/fit").

use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

use super::parse::{bounded_keyframes, present, present_integer};
use super::request::RawParams;
use super::vector::Vector;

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
}

/// A fitted key, as `/v1/sample` reads it.
#[derive(Debug, Clone, Serialize)]
pub struct FittedKey {
    pub t: f64,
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
}
