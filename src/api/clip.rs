//! `/v1/animation` on the wire: named tracks (curves, rotations, cameras)
//! in, one clock's samples of each out, in the shape three.js's
//! `AnimationClip.parse` reads (`../shared/API-v1.md`, "/v1/animation").
//!
//! The tracks arrive as raw JSON and are told apart by their fields
//! (`camera`, `rotation`, else a curve's `method`), then parsed each at its
//! own pointer, so that an error in one of many names its track. A clip of
//! curve tracks only may instead be read whole as an
//! `AnimationRequest<CurveTrack>` (`compute::clip::read_request`).

use schemars::JsonSchema;
use serde::{Deserialize, Deserializer, Serialize};
use serde_json::value::RawValue;

use super::gltf::GltfOptions;
use super::parse::{Object, integer, present, present_object};
use super::request::{CameraRequest, CurveTrack, Samples};
use super::vector::Vector;
use crate::curve::rotation::RotationMethod;
use crate::curve::sampling::Extrapolate;

// Generic over its tracks: as they arrived (`Track`), or read in one pass
// as curves (`compute::clip::read_request`).
/// Body of `POST /v1/animation`.
#[derive(Debug, Clone, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields, expecting = "a request object")]
#[schemars(rename = "AnimationRequest")]
pub struct AnimationRequest<T = Track> {
    /// The clip's name (default `animation`).
    #[serde(default, deserialize_with = "present")]
    #[schemars(length(max = 256))]
    pub name: Option<String>,
    /// The one clock of every track: `{"fps": F}` (default 24, with an
    /// optional duration) from the earliest track start to the latest track
    /// end, `{"count": N}` or `{"step": h}` over that span, or `{"t": [..]}`
    /// (non-decreasing). The sample limit counts every track's samples.
    #[serde(default, deserialize_with = "present_object")]
    pub samples: Option<Samples>,
    /// 0, 1 or 2, as `/v1/sample`'s, per curve track; a rotation track's
    /// are its world-frame angular velocity and acceleration (radians per
    /// second, and per second squared). Camera tracks carry none.
    #[serde(default, deserialize_with = "integer")]
    #[schemars(extend("enum" = [0, 1, 2]))]
    pub derivatives: u8,
    /// 1 to 1000 tracks (a configurable limit), names unique.
    #[schemars(length(min = 1))]
    pub tracks: Vec<T>,
    /// The glTF answer's animation name (default the clip's), its cameras'
    /// `znear`, `zfar` and `aspect_ratio`, and `bake` (every channel
    /// sampled at the clock); the nodes are named by the tracks (`node` is
    /// refused).
    #[serde(default, deserialize_with = "present_object")]
    pub gltf: Option<GltfOptions>,
}

/// One track: as it arrived (a curve, a rotation or a camera, told apart
/// by its fields when it is read), or already read as a curve.
#[derive(Debug, Clone)]
pub enum Track {
    Text(Box<RawValue>),
    Curve(Box<CurveTrack>),
}

impl<'de> Deserialize<'de> for Track {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        let what = "a track is an object (a curve, a rotation or a camera)";
        super::parse::raw_object(deserializer, what).map(Track::Text)
    }
}

impl AnimationRequest<Object<CurveTrack>> {
    /// The same request, its tracks read as curves.
    pub fn read_tracks(self) -> AnimationRequest {
        AnimationRequest {
            name: self.name,
            samples: self.samples,
            derivatives: self.derivatives,
            tracks: self
                .tracks
                .into_iter()
                .map(|t| Track::Curve(Box::new(t.0)))
                .collect(),
            gltf: self.gltf,
        }
    }
}

impl JsonSchema for Track {
    fn schema_name() -> std::borrow::Cow<'static, str> {
        "Track".into()
    }

    fn json_schema(generator: &mut schemars::SchemaGenerator) -> schemars::Schema {
        let kinds = [
            generator.subschema_for::<CurveTrack>(),
            generator.subschema_for::<RotationTrack>(),
            generator.subschema_for::<CameraTrack>(),
        ];
        schemars::json_schema!({
            "description": "A curve track (`method`), a rotation track (`rotation`) or a camera track (`camera`).",
            "oneOf": kinds
        })
    }
}

/// A rotation track: orientation keys blended by `rotation`.
#[derive(Debug, Clone, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields, expecting = "a rotation track object")]
pub struct RotationTrack {
    /// `object.property`, usually `object.quaternion`.
    pub name: String,
    /// `slerp` (piecewise shortest arc, C0), `squad` (C1, as
    /// `/v1/camera-path`) or `spline` (C2, as scipy's `RotationSpline`).
    pub rotation: RotationMethod,
    /// At least one key, times strictly increasing.
    #[schemars(length(min = 1))]
    pub keyframes: Vec<RotationKey>,
    /// Beyond the keys: `clamp` (default) holds the end keys, `periodic`
    /// loops them, `error` refuses a clock that runs past them (422);
    /// `extend` is a curve's (422 here).
    #[serde(default)]
    pub extrapolate: Extrapolate,
}

/// One orientation key: a quaternion or Euler angles.
#[derive(Debug, Clone, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields, expecting = "a rotation key object")]
pub struct RotationKey {
    /// Time of the key, strictly increasing (missing: 422 with its pointer).
    #[serde(default, deserialize_with = "present")]
    pub t: Option<f64>,
    /// A quaternion `[x, y, z, w]` (normalised on input; zero is a 422).
    #[serde(default, deserialize_with = "present")]
    #[schemars(with = "Option<[f64; 4]>")]
    pub rotation: Option<Vector>,
    /// Euler angles, converted as three.js's `Quaternion.setFromEuler`.
    #[serde(default, deserialize_with = "present")]
    pub euler: Option<Euler>,
}

/// Euler angles in radians about intrinsic axes, three.js's `Euler`.
#[derive(Debug, Clone, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields, expecting = "an euler object")]
pub struct Euler {
    /// `[x, y, z]`, radians.
    pub angles: [f64; 3],
    /// `XYZ` (default), `YXZ`, `ZXY`, `ZYX`, `YZX` or `XZY`.
    #[serde(default, deserialize_with = "present")]
    #[schemars(extend("enum" = ["XYZ", "YXZ", "ZXY", "ZYX", "YZX", "XZY"]))]
    pub order: Option<String>,
}

/// A camera track: a `/v1/camera-path` request without `fps` or
/// `duration`, sampled on the animation's clock; it gives the tracks
/// `NAME.position`, `NAME.quaternion` and `NAME.fov`.
#[derive(Debug, Clone, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields, expecting = "a camera track object")]
pub struct CameraTrack {
    /// The camera object's name (no `.`).
    pub name: String,
    pub camera: RawCamera,
}

/// A camera track's camera as it arrived: read as a `/v1/camera-path`
/// request from its own text (its keyframe list held to the limit as a
/// body's is).
#[derive(Debug, Clone)]
pub struct RawCamera(pub Box<RawValue>);

impl<'de> Deserialize<'de> for RawCamera {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        let what = "camera is an object (a /v1/camera-path request without fps)";
        super::parse::raw_object(deserializer, what).map(RawCamera)
    }
}

impl JsonSchema for RawCamera {
    fn schema_name() -> std::borrow::Cow<'static, str> {
        "CameraTrackCamera".into()
    }

    fn json_schema(generator: &mut schemars::SchemaGenerator) -> schemars::Schema {
        let camera = generator.subschema_for::<CameraRequest>();
        schemars::json_schema!({
            "description": "A /v1/camera-path request without fps, duration, gltf, easing or arc_length: its frames fall on the animation's clock.",
            "allOf": [camera]
        })
    }
}

/// three.js's track types (`KeyframeTrack.ValueTypeName`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum TrackType {
    /// One number per sample.
    Number,
    /// 2 to 4 numbers per sample, interpolated component by component.
    Vector,
    /// A unit quaternion `[x, y, z, w]` per sample, slerped.
    Quaternion,
}

impl TrackType {
    /// The name three.js reads.
    pub fn name(self) -> &'static str {
        match self {
            TrackType::Number => "number",
            TrackType::Vector => "vector",
            TrackType::Quaternion => "quaternion",
        }
    }
}

/// One track of the answer (documentation of the JSON written by hand in
/// the HTTP face, for the OpenAPI document).
#[derive(Debug, Clone, Serialize, JsonSchema)]
pub struct ClipTrackResponse {
    pub name: String,
    #[serde(rename = "type")]
    pub kind: TrackType,
    pub dimension: usize,
    /// The clock's times.
    pub times: Vec<f64>,
    /// `count * dimension` numbers, sample after sample.
    pub values: Vec<f64>,
    /// A curve track retimed by arc length or an easing: the curve
    /// parameter each clock time maps to (its derivatives are with respect
    /// to it, as `/v1/sample`'s are).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub t: Option<Vec<f64>>,
    /// With `derivatives` >= 1 (not on camera tracks): `count * dimension`
    /// numbers (a rotation's: 3 per sample, its angular velocity).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub derivatives: Option<Vec<f64>>,
    /// With `derivatives` 2, likewise.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub second_derivatives: Option<Vec<f64>>,
}

/// The answer of `POST /v1/animation` (`application/json`):
/// `THREE.AnimationClip.parse` plays it as it is.
#[derive(Debug, Clone, Serialize, JsonSchema)]
pub struct AnimationResponse {
    pub name: String,
    /// The clock's last time (three.js's clip duration).
    pub duration: f64,
    /// Samples per track.
    pub count: usize,
    pub tracks: Vec<ClipTrackResponse>,
}
