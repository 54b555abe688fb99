//! Request bodies, as they arrive. Shape only: ranges and cross-field rules
//! are checked in `crate::method` and `crate::compute`.
//!
//! The request types derive their JSON Schema (`schemars`) from the same
//! definition serde reads, so the OpenAPI document cannot drift from the
//! parser. Optional fields are `Option`s that refuse an explicit `null`
//! ([`present`]): absent means the default, and `null` is not a number.

use schemars::JsonSchema;
use serde::de::{self, Deserializer};
use serde::{Deserialize, Serialize};
use serde_json::value::RawValue;

use super::animation::{KeyHandle, KeyInterpolation};
use super::easing::EasingSpec;
use super::gltf::GltfOptions;
use super::parse::{bounded_keyframes, integer, present, present_integer, present_object};
use super::vector::Vector;
use crate::curve::Variable;
use crate::curve::animation::{EaseMode, HandleType};
use crate::curve::rotation::RotationMethod;
use crate::curve::sampling::Extrapolate;

/// Declares a keyframe type: its own fields, then the fields every curve key
/// may carry (tangents, handles, tcb), defined here once. serde's `flatten`
/// cannot be combined with `deny_unknown_fields`, so the shared fields are
/// spliced in rather than nested. Which of them a method reads is its
/// [`KeyRule`](crate::method::KeyRule); the others are refused.
macro_rules! keyframe_type {
    (
        $(#[$meta:meta])*
        pub struct $name:ident { $($(#[$fmeta:meta])* pub $field:ident: $ty:ty,)* }
    ) => {
        $(#[$meta])*
        #[derive(Debug, Clone, Default, Deserialize, JsonSchema)]
        #[serde(deny_unknown_fields, expecting = "a keyframe object")]
        pub struct $name {
            $($(#[$fmeta])* pub $field: $ty,)*
            /// dP/dt at the key, arriving and leaving (a number applies to every dimension).
            #[serde(default, deserialize_with = "present")]
            pub tangent: Option<Vector>,
            /// dP/dt arriving at the key, where the tangent breaks.
            #[serde(default, deserialize_with = "present")]
            pub in_tangent: Option<Vector>,
            /// dP/dt leaving the key, where the tangent breaks.
            #[serde(default, deserialize_with = "present")]
            pub out_tangent: Option<Vector>,
            /// The absolute position of the handle before the key (Blender / SVG style).
            #[serde(default, deserialize_with = "present")]
            pub in_handle: Option<Vector>,
            /// The absolute position of the handle after the key.
            #[serde(default, deserialize_with = "present")]
            pub out_handle: Option<Vector>,
            /// This key's `[tension, continuity, bias]`, each in [-1, 1].
            #[serde(default, deserialize_with = "present")]
            pub tcb: Option<[f64; 3]>,
            /// `animation_curve`: how the segment leaving this key moves.
            #[serde(default, deserialize_with = "present")]
            pub interpolation: Option<KeyInterpolation>,
            /// `animation_curve`, Penner interpolations: which end eases.
            #[serde(default, deserialize_with = "present")]
            pub easing: Option<EaseMode>,
            /// `animation_curve`, `back`: the overshoot (default 1.70158).
            #[serde(default, deserialize_with = "present")]
            pub back: Option<f64>,
            /// `animation_curve`, `elastic`: the amplitude, >= 0 (default
            /// 0.8; below the change, or 0, the oscillation is scaled down).
            #[serde(default, deserialize_with = "present")]
            #[schemars(range(min = 0))]
            pub amplitude: Option<f64>,
            /// `animation_curve`, `elastic`: the period in time units, >= 0
            /// (default 4.1; 0 is 0.3 of the segment, 0.45 in-out).
            #[serde(default, deserialize_with = "present")]
            #[schemars(range(min = 0))]
            pub period: Option<f64>,
            /// `animation_curve`: the type of both handles (default auto_clamped).
            #[serde(default, deserialize_with = "present")]
            pub handle_type: Option<HandleType>,
            /// `animation_curve`: the left handle's type (over handle_type).
            #[serde(default, deserialize_with = "present")]
            pub left_handle_type: Option<HandleType>,
            /// `animation_curve`: the right handle's type (over handle_type).
            #[serde(default, deserialize_with = "present")]
            pub right_handle_type: Option<HandleType>,
            /// `animation_curve`: the handle before the key, `{t, value}`
            /// (needed when free or aligned; recomputed otherwise).
            #[serde(default, deserialize_with = "present")]
            pub left_handle: Option<KeyHandle>,
            /// `animation_curve`: the handle after the key, `{t, value}`.
            #[serde(default, deserialize_with = "present")]
            pub right_handle: Option<KeyHandle>,
        }

        impl $name {
            /// The shared optional fields, by name, and whether each is present.
            pub fn optional_fields(&self) -> [(&'static str, bool); 16] {
                [
                    ("tangent", self.tangent.is_some()),
                    ("in_tangent", self.in_tangent.is_some()),
                    ("out_tangent", self.out_tangent.is_some()),
                    ("in_handle", self.in_handle.is_some()),
                    ("out_handle", self.out_handle.is_some()),
                    ("tcb", self.tcb.is_some()),
                    ("interpolation", self.interpolation.is_some()),
                    ("easing", self.easing.is_some()),
                    ("back", self.back.is_some()),
                    ("amplitude", self.amplitude.is_some()),
                    ("period", self.period.is_some()),
                    ("handle_type", self.handle_type.is_some()),
                    ("left_handle_type", self.left_handle_type.is_some()),
                    ("right_handle_type", self.right_handle_type.is_some()),
                    ("left_handle", self.left_handle.is_some()),
                    ("right_handle", self.right_handle.is_some()),
                ]
            }

            /// A curve keyframe at `t` with `value` and this key's shared fields.
            pub fn curve_key(&self, t: Option<f64>, value: Vector) -> Keyframe {
                Keyframe {
                    t,
                    value,
                    tangent: self.tangent,
                    in_tangent: self.in_tangent,
                    out_tangent: self.out_tangent,
                    in_handle: self.in_handle,
                    out_handle: self.out_handle,
                    tcb: self.tcb,
                    interpolation: self.interpolation,
                    easing: self.easing,
                    back: self.back,
                    amplitude: self.amplitude,
                    period: self.period,
                    handle_type: self.handle_type,
                    left_handle_type: self.left_handle_type,
                    right_handle_type: self.right_handle_type,
                    left_handle: self.left_handle,
                    right_handle: self.right_handle,
                }
            }
        }
    };
}

keyframe_type! {
    /// One keyframe (or control point) of a curve.
    pub struct Keyframe {
        /// Time of the key: required and strictly increasing for the
        /// interpolating methods, refused on control points.
        #[serde(default, deserialize_with = "present")]
        pub t: Option<f64>,
        pub value: Vector,
    }
}

keyframe_type! {
    /// One camera keyframe: a position, an orientation (quaternion or
    /// target), and the position's tangents and handles for the methods that
    /// read them.
    pub struct CameraKeyframe {
        /// Time of the key, strictly increasing (missing: 422 with its pointer).
        #[serde(default, deserialize_with = "present")]
        pub t: Option<f64>,
        /// `[x, y, z]`.
        #[schemars(with = "[f64; 3]")]
        pub position: Vector,
        /// Unit quaternion `[x, y, z, w]` (normalised on input).
        #[serde(default, deserialize_with = "present")]
        #[schemars(with = "Option<[f64; 4]>")]
        pub orientation: Option<Vector>,
        /// A point to look at (right-handed, forward -Z).
        #[serde(default, deserialize_with = "present")]
        #[schemars(with = "Option<[f64; 3]>")]
        pub look_at: Option<Vector>,
        /// Vertical field of view, degrees.
        #[serde(default, deserialize_with = "present")]
        pub fov: Option<f64>,
        /// Radians about the camera's local z (view) axis.
        #[serde(default, deserialize_with = "present")]
        pub roll: Option<f64>,
    }
}

/// A method's `params` as they arrive: parsed by the method once it is known
/// (the object may come before `method` in the body).
#[derive(Debug, Clone)]
pub struct RawParams(pub Box<RawValue>);

impl<'de> Deserialize<'de> for RawParams {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        super::parse::raw_object(
            deserializer,
            "params must be an object (the method's params)",
        )
        .map(RawParams)
    }
}

impl JsonSchema for RawParams {
    fn schema_name() -> std::borrow::Cow<'static, str> {
        "Params".into()
    }

    fn json_schema(_: &mut schemars::SchemaGenerator) -> schemars::Schema {
        schemars::json_schema!({
            "type": "object",
            "description": "The method's params; each method's own schema is selected by `method`."
        })
    }
}

/// Declares a request type that describes one curve: the fields of the curve
/// description (method, params, keyframes, transform), defined here once,
/// then the request's own. [`CurveSpec`] borrows them.
macro_rules! curve_request {
    (
        $(#[$meta:meta])*
        pub struct $name:ident { $($(#[$fmeta:meta])* pub $field:ident: $ty:ty,)* }
    ) => {
        $(#[$meta])*
        #[derive(Debug, Clone, Deserialize, JsonSchema)]
        #[serde(deny_unknown_fields, expecting = "a request object")]
        pub struct $name {
            /// The interpolation method (`GET /v1/methods` lists them).
            pub method: String,
            /// The method's params (unknown keys: 400).
            #[serde(default, deserialize_with = "present")]
            pub params: Option<RawParams>,
            #[serde(deserialize_with = "bounded_keyframes")]
            pub keyframes: Vec<Keyframe>,
            /// An affine map of the resulting curve.
            #[serde(default, deserialize_with = "present_object")]
            pub transform: Option<Transform>,
            $($(#[$fmeta])* pub $field: $ty,)*
        }

        impl $name {
            /// The curve this request describes.
            pub fn curve(&self) -> CurveSpec<'_> {
                CurveSpec {
                    method: &self.method,
                    params: self.params.as_ref(),
                    keyframes: &self.keyframes,
                    transform: self.transform.as_ref(),
                }
            }
        }
    };
}

/// The curve a request describes.
#[derive(Debug, Clone, Copy)]
pub struct CurveSpec<'a> {
    pub method: &'a str,
    pub params: Option<&'a RawParams>,
    pub keyframes: &'a [Keyframe],
    pub transform: Option<&'a Transform>,
}

/// Exactly one mode (more: 400). Default `{"count": 100}`. At most the
/// sample limit (default 1000000) points; more is a 413.
/// - count: N >= 2 points evenly spaced over the domain, both ends included.
/// - fps (default 24) with optional duration (default the domain's length):
///   frames at t0 + k/fps while k/fps <= duration (1e-9 relative tolerance);
///   without duration the last key's time is appended when the grid misses it.
/// - step: t0, t0 + h, ... while <= end (1e-9 relative tolerance); the end is
///   appended when the grid misses it.
/// - t: exactly these parameters, in this order, duplicates kept; outside the
///   domain follows `extrapolate`.
#[derive(Debug, Clone, Default, PartialEq, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields, expecting = "a samples object")]
#[schemars(extend("minProperties" = 1))]
#[schemars(extend("oneOf" = [
    {"type": "object", "required": ["count"], "properties": {"count": {"type": "integer", "minimum": 2},
        "fps": false, "duration": false, "step": false, "t": false}},
    {"type": "object", "properties": {"count": false, "step": false, "t": false}},
    {"type": "object", "required": ["step"], "properties": {"step": {"type": "number", "exclusiveMinimum": 0},
        "count": false, "fps": false, "duration": false, "t": false}},
    {"type": "object", "required": ["t"], "properties": {"t": {"type": "array", "items": {"type": "number"}, "minItems": 1},
        "count": false, "fps": false, "duration": false, "step": false}}
]))]
pub struct Samples {
    /// N points evenly spaced over the domain, both ends included.
    #[serde(default, deserialize_with = "present_integer")]
    #[schemars(range(min = 2))]
    pub count: Option<u64>,
    /// Frames per second (default 24 when only duration is given).
    #[serde(default, deserialize_with = "present")]
    #[schemars(extend("exclusiveMinimum" = 0))]
    pub fps: Option<f64>,
    /// Seconds of frames (default the domain's length).
    #[serde(default, deserialize_with = "present")]
    #[schemars(range(min = 0))]
    pub duration: Option<f64>,
    /// Spacing of the points (a distance with arc_length).
    #[serde(default, deserialize_with = "present")]
    #[schemars(extend("exclusiveMinimum" = 0))]
    pub step: Option<f64>,
    /// Exactly these parameter values, in this order.
    #[serde(default, deserialize_with = "present")]
    #[schemars(length(min = 1))]
    pub t: Option<Vec<f64>>,
}

/// `basis` of `/v1/coefficients`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[derive(Deserialize, Serialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum Basis {
    /// Powers of the variable, highest first.
    #[default]
    Monomial,
    /// Bezier control values P0..Pn in local u.
    Bernstein,
}

/// `parameterization` of `/v1/sample` and `/v1/camera-path`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[derive(Deserialize, Serialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum Parameterization {
    /// The grid is in time.
    #[default]
    Time,
    /// The grid is in distance along the curve (constant speed).
    ArcLength,
}

/// An affine map of the resulting curve: the samples (and coefficients)
/// equal the mapped samples of the untransformed curve. Either translate /
/// rotate / scale, applied as T R S (scale first), or a homogeneous matrix.
/// Arc length is measured after it; derivatives are mapped by its linear part.
#[derive(Debug, Clone, Default, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields, expecting = "a transform object")]
pub struct Transform {
    #[serde(default, deserialize_with = "present")]
    pub translate: Option<Vector>,
    /// 2-D: an angle in radians (counter-clockwise); 3-D: a quaternion `[x, y, z, w]`.
    #[serde(default, deserialize_with = "present")]
    pub rotate: Option<Vector>,
    #[serde(default, deserialize_with = "present")]
    pub scale: Option<Vector>,
    /// Homogeneous affine matrix: `dimension + 1` rows of `dimension + 1`
    /// numbers, the last row `[0, ..., 0, 1]`.
    #[serde(default, deserialize_with = "present")]
    pub matrix: Option<Vec<Vec<f64>>>,
}

curve_request! {
    /// Body of `POST /v1/sample`.
    pub struct SampleRequest {
        #[serde(default, deserialize_with = "present_object")]
        pub samples: Option<Samples>,
        /// 0, 1 (first) or 2 (first and second), with respect to t.
        #[serde(default, deserialize_with = "integer")]
        #[schemars(extend("enum" = [0, 1, 2]))]
        pub derivatives: u8,
        /// For t outside the domain: clamp holds the end value with zero
        /// derivatives; extend continues the end polynomial pieces (step
        /// holds); periodic wraps t into the domain (a loop); error is a 422
        /// pointing at the sample (samples.t), or at the field whose grid
        /// reached past the domain (duration, or easing when an overshooting
        /// easing did). Under clamp and periodic the answer's t is the time
        /// that was asked for. A t within 4 ulp of a domain end counts as
        /// that end.
        #[serde(default)]
        pub extrapolate: Extrapolate,
        /// arc_length spreads the samples evenly in distance along the curve
        /// (after any transform): count N points evenly in distance, step h a
        /// distance, fps frames covering the whole path in duration seconds
        /// (default the domain's length). Each sample's t is the curve
        /// parameter it maps to; arc_length and length are returned. Not with
        /// samples.t (422). A path of length 0 is sampled in time.
        #[serde(default)]
        pub parameterization: Parameterization,
        /// A timing curve applied to the normalised position p of each grid
        /// point (its offset over the grid's span: the domain for count and
        /// step, the duration for fps, the length with arc_length) before it
        /// is mapped: offset = span * ease(p). Not with samples.t (422). With
        /// arc_length it is the distance-over-time curve. Eased distances
        /// outside [0, L] (back, elastic) are clamped to the path's ends;
        /// eased times outside the domain follow extrapolate.
        #[serde(default, deserialize_with = "present")]
        pub easing: Option<EasingSpec>,
        /// Adds `arc_length` and `length` to a time-parameterised result.
        #[serde(default)]
        pub include_arc_length: bool,
        /// The glTF answer's names and baking (`Accept: model/gltf+json` or
        /// `model/gltf-binary`, 3-D curves).
        #[serde(default, deserialize_with = "present_object")]
        pub gltf: Option<GltfOptions>,
    }
}

curve_request! {
    /// A curve track of `POST /v1/animation`: a `/v1/sample` curve without
    /// samples, sampled on the animation's clock.
    pub struct CurveTrack {
        /// `object.property`, as three.js names tracks (`ship.position`).
        pub name: String,
        /// Beyond the track's own domain, as `/v1/sample`'s (default clamp).
        #[serde(default)]
        pub extrapolate: Extrapolate,
        /// arc_length: the track travels its path at constant speed over
        /// its domain's time (each clock time mapped to the parameter at
        /// that share of the length); held at its ends.
        #[serde(default)]
        pub parameterization: Parameterization,
        /// A timing curve over the track's domain (with arc_length, over
        /// its length), as `/v1/sample`'s; held at its ends.
        #[serde(default, deserialize_with = "present")]
        pub easing: Option<EasingSpec>,
    }
}

curve_request! {
    /// Body of `POST /v1/coefficients`.
    pub struct CoefficientsRequest {
        #[serde(default)]
        pub variable: Variable,
        #[serde(default)]
        pub basis: Basis,
        /// The extrapolation the pieces are to be read with, as /v1/sample's
        /// (default clamp). It decides animation_curve's end handles; with
        /// extend, a curve that extends linearly rather than by its end
        /// pieces (animation_curve) reports its `end_slopes`.
        #[serde(default)]
        pub extrapolate: Extrapolate,
    }
}

/// One question about the curve: an object with exactly one of these keys.
#[derive(Debug, Clone, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum Query {
    /// The tight axis-aligned box of the curve, from the roots of each
    /// piece's derivative.
    Bounds(BoundsQuery),
    /// Per dimension, the local minima and maxima, in t order.
    Extrema(ExtremaQuery),
    /// The point of the curve nearest to a point (the global minimum).
    Nearest(NearestQuery),
    /// The parameter and value at distances along the curve from its start.
    AtLength(AtLengthQuery),
    /// The arc length between two times.
    Length(LengthQuery),
    /// The convex hull of the control points (bezier, bspline,
    /// composite_bezier), which the curve stays inside.
    Hull(HullQuery),
}

/// A query as it arrives: serde's externally tagged enums would read a
/// second key as a syntax error, so the keys are read as optional fields
/// and exactly one must be present.
#[derive(Debug, Deserialize)]
#[serde(
    deny_unknown_fields,
    expecting = "a query object such as {\"bounds\": {}}"
)]
struct QueryObject {
    #[serde(default, deserialize_with = "present_object")]
    bounds: Option<BoundsQuery>,
    #[serde(default, deserialize_with = "present_object")]
    extrema: Option<ExtremaQuery>,
    #[serde(default, deserialize_with = "present_object")]
    nearest: Option<NearestQuery>,
    #[serde(default, deserialize_with = "present_object")]
    at_length: Option<AtLengthQuery>,
    #[serde(default, deserialize_with = "present_object")]
    length: Option<LengthQuery>,
    #[serde(default, deserialize_with = "present_object")]
    hull: Option<HullQuery>,
}

impl<'de> Deserialize<'de> for Query {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        let q = QueryObject::deserialize(super::parse::ObjectsOnly(deserializer))?;
        let mut found = Vec::with_capacity(1);
        found.extend(q.bounds.map(Query::Bounds));
        found.extend(q.extrema.map(Query::Extrema));
        found.extend(q.nearest.map(Query::Nearest));
        found.extend(q.at_length.map(Query::AtLength));
        found.extend(q.length.map(Query::Length));
        found.extend(q.hull.map(Query::Hull));
        match <[Query; 1]>::try_from(found) {
            Ok([one]) => Ok(one),
            Err(found) => Err(de::Error::custom(format!(
                "a query has exactly one key (bounds, extrema, nearest, at_length, length or hull), this one has {}",
                found.len()
            ))),
        }
    }
}

/// `bounds`: over the domain, or over `t`.
#[derive(Debug, Clone, Default, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields, expecting = "a bounds object")]
pub struct BoundsQuery {
    /// `[t0, t1]` inside the domain, `t0 <= t1` (default: the whole domain).
    #[serde(default, deserialize_with = "present")]
    pub t: Option<[f64; 2]>,
}

/// `extrema`: no options.
#[derive(Debug, Clone, Default, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields, expecting = "an extrema object")]
pub struct ExtremaQuery {}

/// `nearest`: to this point.
#[derive(Debug, Clone, Default, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields, expecting = "a nearest object")]
pub struct NearestQuery {
    /// A point of the curve's dimension (a number in 1-D).
    pub point: Vector,
}

/// `at_length`: at these distances from the start.
#[derive(Debug, Clone, Default, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields, expecting = "an at_length object")]
pub struct AtLengthQuery {
    /// Distances along the curve (after any transform) from its start;
    /// outside `[0, length]` they are clamped to the ends.
    #[schemars(length(min = 1))]
    pub s: Vec<f64>,
}

/// `length`: over the domain, or between two times.
#[derive(Debug, Clone, Default, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields, expecting = "a length object")]
pub struct LengthQuery {
    /// `[t0, t1]` inside the domain, `t0 <= t1` (default: the whole domain).
    #[serde(default, deserialize_with = "present")]
    pub t: Option<[f64; 2]>,
}

/// `hull`: no options.
#[derive(Debug, Clone, Default, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields, expecting = "a hull object")]
pub struct HullQuery {}

curve_request! {
    /// Body of `POST /v1/query`: questions about one curve, answered in
    /// order.
    pub struct QueryRequest {
        /// At least 1 query, at most `--max-queries` (1000 by default):
        /// more is a 413, a limit like the body's size and the keyframes'
        /// (so not a schema bound).
        #[schemars(length(min = 1))]
        pub queries: Vec<Query>,
    }
}

/// Body of `POST /v1/easing`.
#[derive(Debug, Clone, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields, expecting = "a request object")]
pub struct EasingRequest {
    pub easing: EasingSpec,
    /// Points evenly spaced on [0, 1] (default 100).
    #[serde(default, deserialize_with = "present_integer")]
    #[schemars(range(min = 2))]
    pub count: Option<u64>,
}

/// Body of `POST /v1/camera-path`.
#[derive(Debug, Clone, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields, expecting = "a request object")]
pub struct CameraRequest {
    #[serde(deserialize_with = "bounded_keyframes")]
    #[schemars(length(min = 1))]
    pub keyframes: Vec<CameraKeyframe>,
    /// The method of the position curve (default `catmull_rom`, centripetal).
    #[serde(default, deserialize_with = "present")]
    pub position_method: Option<String>,
    /// The position method's params.
    #[serde(default, deserialize_with = "present")]
    pub params: Option<RawParams>,
    #[serde(default)]
    pub orientation: CameraOrientation,
    /// `follow`: aim at where the camera is this many seconds after the
    /// frame is shown (held at the end, wrapped on a closed path) instead
    /// of along the tangent (default 0).
    #[serde(default, deserialize_with = "present")]
    #[schemars(range(min = 0))]
    pub look_ahead: Option<f64>,
    /// `follow`: roll into turns by this share (0 to 1, default 0) of a
    /// coordinated turn's bank, `atan(lateral acceleration / gravity)`, the
    /// acceleration of the motion as shown (after parameterization and easing).
    #[serde(default, deserialize_with = "present")]
    #[schemars(range(min = 0, max = 1))]
    pub bank: Option<f64>,
    /// `follow`: the largest bank angle, radians, in (0, pi/2] (default pi/4).
    #[serde(default, deserialize_with = "present")]
    #[schemars(extend("exclusiveMinimum" = 0), range(max = std::f64::consts::FRAC_PI_2))]
    pub max_bank: Option<f64>,
    /// `follow`: the gravity a coordinated turn banks against, scene units
    /// per second squared (default 9.81).
    #[serde(default, deserialize_with = "present")]
    #[schemars(extend("exclusiveMinimum" = 0))]
    pub gravity: Option<f64>,
    /// `follow` on a closed path: spread the frame's twist at the seam
    /// (`twist_at_seam` in the answer) evenly along the loop.
    #[serde(default)]
    pub close_twist: bool,
    /// `target`: the method of the look-at curve through the keys' `look_at`
    /// (default the position method, with its params).
    #[serde(default, deserialize_with = "present")]
    pub target_method: Option<String>,
    /// `target`: the look-at method's params (as that method's `params`
    /// in `/v1/methods`).
    #[serde(default, deserialize_with = "present")]
    #[schemars(with = "Option<serde_json::Map<String, serde_json::Value>>")]
    pub target_params: Option<RawParams>,
    /// Frames per second (default 24).
    #[serde(default, deserialize_with = "present")]
    #[schemars(extend("exclusiveMinimum" = 0))]
    pub fps: Option<f64>,
    /// Seconds of frames (default the keys' time span).
    #[serde(default, deserialize_with = "present")]
    #[schemars(range(min = 0))]
    pub duration: Option<f64>,
    #[serde(default)]
    pub parameterization: Parameterization,
    #[serde(default, deserialize_with = "present")]
    pub easing: Option<EasingSpec>,
    /// The world's up, `[x, y, z]` (default +Y).
    #[serde(default, deserialize_with = "present")]
    #[schemars(with = "Option<[f64; 3]>")]
    pub up: Option<Vector>,
    #[serde(default)]
    pub fov_interpolation: FovInterpolation,
    /// The glTF answer's names, camera and baking (`Accept:
    /// model/gltf+json` or `model/gltf-binary`).
    #[serde(default, deserialize_with = "present_object")]
    pub gltf: Option<GltfOptions>,
}

/// `orientation` of `/v1/camera-path`: how the camera is aimed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[derive(Deserialize, Serialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum CameraOrientation {
    /// Spherical linear interpolation of the keys' orientations (C0).
    Slerp,
    /// Shoemake's squad of the keys' orientations (C1 in t).
    #[default]
    Squad,
    /// Along the direction of travel, up carried by a rotation-minimizing
    /// frame seeded by `up`; keys carry no orientation or look_at. At rest,
    /// the limit of the direction of travel (in a pause, the one it had).
    Follow,
    /// At the keys' `look_at` points, interpolated as a curve of their own.
    Target,
}

impl CameraOrientation {
    /// The blend of key orientations, for `slerp` and `squad`.
    pub fn rotation_method(self) -> Option<RotationMethod> {
        match self {
            CameraOrientation::Slerp => Some(RotationMethod::Slerp),
            CameraOrientation::Squad => Some(RotationMethod::Squad),
            CameraOrientation::Follow | CameraOrientation::Target => None,
        }
    }
}

/// `fov_interpolation` of `/v1/camera-path`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[derive(Deserialize, Serialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum FovInterpolation {
    /// Straight between keys.
    #[default]
    Linear,
    /// By the position's method.
    Position,
}
