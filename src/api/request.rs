//! Request bodies of `/v1/sample` and `/v1/coefficients`, as they arrive.
//! Shape only: ranges and cross-field rules are checked in `crate::compute`.

use std::cell::Cell;
use std::fmt;
use std::marker::PhantomData;

use serde::Deserialize;
use serde::de::{self, Deserializer, SeqAccess, Visitor};
use serde_json::{Map, Value};

use super::vector::Vector;

thread_local! {
    /// The most keyframes a request parsed on this thread may carry.
    static KEYFRAME_LIMIT: Cell<usize> = const { Cell::new(usize::MAX) };
}

/// Starts the message of the error a keyframe list over the limit raises.
pub const KEYFRAME_LIMIT_MARKER: &str = "keyframe limit exceeded";

/// Runs `parse` with keyframe lists cut off after `limit` items, so that an
/// oversized list is refused while it is read, not after it is in memory.
pub fn with_keyframe_limit<T>(limit: usize, parse: impl FnOnce() -> T) -> T {
    let before = KEYFRAME_LIMIT.replace(limit);
    let out = parse();
    KEYFRAME_LIMIT.set(before);
    out
}

/// Reads a keyframe list, failing as soon as it passes the thread's limit.
fn bounded_keyframes<'de, D, T>(deserializer: D) -> Result<Vec<T>, D::Error>
where
    D: Deserializer<'de>,
    T: Deserialize<'de>,
{
    struct Bounded<T>(PhantomData<T>);
    impl<'de, T: Deserialize<'de>> Visitor<'de> for Bounded<T> {
        type Value = Vec<T>;

        fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
            f.write_str("an array of keyframes")
        }

        fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Vec<T>, A::Error> {
            let limit = KEYFRAME_LIMIT.get();
            let mut out = Vec::with_capacity(seq.size_hint().unwrap_or(0).min(4096));
            while let Some(key) = seq.next_element()? {
                if out.len() == limit {
                    return Err(de::Error::custom(format!(
                        "{KEYFRAME_LIMIT_MARKER}: more than {limit} keyframes"
                    )));
                }
                out.push(key);
            }
            Ok(out)
        }
    }
    deserializer.deserialize_seq(Bounded(PhantomData))
}

/// The interpolation methods this build serves.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum MethodName {
    Step,
    Linear,
    Lagrange,
    Hermite,
    QuadraticSpline,
    CubicSpline,
    MonotoneCubic,
    CatmullRom,
    KochanekBartels,
    Bezier,
    CompositeBezier,
    Bspline,
}

impl MethodName {
    /// Every method, in the order `/v1/methods` lists them.
    pub const ALL: [MethodName; 12] = [
        MethodName::Step,
        MethodName::Linear,
        MethodName::Lagrange,
        MethodName::Hermite,
        MethodName::QuadraticSpline,
        MethodName::CubicSpline,
        MethodName::MonotoneCubic,
        MethodName::CatmullRom,
        MethodName::KochanekBartels,
        MethodName::Bezier,
        MethodName::CompositeBezier,
        MethodName::Bspline,
    ];

    /// The name used on the wire.
    pub fn as_str(self) -> &'static str {
        match self {
            MethodName::Step => "step",
            MethodName::Linear => "linear",
            MethodName::Lagrange => "lagrange",
            MethodName::Hermite => "hermite",
            MethodName::QuadraticSpline => "quadratic_spline",
            MethodName::CubicSpline => "cubic_spline",
            MethodName::MonotoneCubic => "monotone_cubic",
            MethodName::CatmullRom => "catmull_rom",
            MethodName::KochanekBartels => "kochanek_bartels",
            MethodName::Bezier => "bezier",
            MethodName::CompositeBezier => "composite_bezier",
            MethodName::Bspline => "bspline",
        }
    }
}

/// One keyframe (or control point). Which fields a method needs or refuses
/// is checked after parsing, so that the error can name the method.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Keyframe {
    #[serde(default)]
    pub t: Option<f64>,
    pub value: Vector,
    #[serde(default)]
    pub tangent: Option<Vector>,
    #[serde(default)]
    pub in_tangent: Option<Vector>,
    #[serde(default)]
    pub out_tangent: Option<Vector>,
    #[serde(default)]
    pub in_handle: Option<Vector>,
    #[serde(default)]
    pub out_handle: Option<Vector>,
    /// Per-key `[tension, continuity, bias]` of `kochanek_bartels`.
    #[serde(default)]
    pub tcb: Option<[f64; 3]>,
}

/// `samples`: exactly one of the four modes must be present.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SamplesSpec {
    #[serde(default)]
    pub count: Option<u64>,
    #[serde(default)]
    pub fps: Option<f64>,
    #[serde(default)]
    pub duration: Option<f64>,
    #[serde(default)]
    pub step: Option<f64>,
    #[serde(default)]
    pub t: Option<Vec<f64>>,
}

/// `extrapolate`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ExtrapolateName {
    #[default]
    Clamp,
    Extend,
    Periodic,
    Error,
}

/// `variable` of `/v1/coefficients`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum VariableName {
    #[default]
    Local,
    Shifted,
    Global,
}

/// `basis` of `/v1/coefficients`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum BasisName {
    #[default]
    Monomial,
    Bernstein,
}

/// Body of `POST /v1/sample`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SampleRequest {
    pub method: MethodName,
    #[serde(default)]
    pub params: Option<Map<String, Value>>,
    #[serde(deserialize_with = "bounded_keyframes")]
    pub keyframes: Vec<Keyframe>,
    #[serde(default)]
    pub transform: Option<TransformSpec>,
    #[serde(default)]
    pub samples: Option<SamplesSpec>,
    #[serde(default)]
    pub derivatives: u8,
    #[serde(default)]
    pub extrapolate: ExtrapolateName,
    #[serde(default)]
    pub parameterization: ParameterizationName,
    /// A name, `{"cubic_bezier": [..]}` or `{"steps": {..}}`; read by `compute::timing`.
    #[serde(default)]
    pub easing: Option<Value>,
    #[serde(default)]
    pub include_arc_length: bool,
}

/// `parameterization` of `/v1/sample`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ParameterizationName {
    #[default]
    Time,
    ArcLength,
}

/// Body of `POST /v1/easing`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EasingRequest {
    pub easing: Value,
    #[serde(default)]
    pub count: Option<u64>,
}

/// Body of `POST /v1/coefficients`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CoefficientsRequest {
    pub method: MethodName,
    #[serde(default)]
    pub params: Option<Map<String, Value>>,
    #[serde(deserialize_with = "bounded_keyframes")]
    pub keyframes: Vec<Keyframe>,
    #[serde(default)]
    pub transform: Option<TransformSpec>,
    #[serde(default)]
    pub variable: VariableName,
    #[serde(default)]
    pub basis: BasisName,
}

/// Params of `step`.
#[derive(Debug, Clone, Copy, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StepParams {
    #[serde(default)]
    pub position: StepPositionName,
}

/// `params.position` of `step`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum StepPositionName {
    #[default]
    Start,
    End,
}

/// Params of a method that takes none: only `{}` is accepted.
#[derive(Debug, Clone, Copy, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct NoParams {}

/// Params of `quadratic_spline`.
#[derive(Debug, Clone, Copy, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct QuadraticParams {
    #[serde(default)]
    pub start: QuadraticStartName,
}

/// `params.start` of `quadratic_spline`: `"linear"` or `{"slope": s}`.
#[derive(Debug, Clone, Copy, PartialEq, Default, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum QuadraticStartName {
    #[default]
    Linear,
    Slope(Vector),
}

/// Params of `cubic_spline`.
#[derive(Debug, Clone, Copy, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CubicSplineParams {
    #[serde(default)]
    pub bc: BoundaryConditionName,
}

/// `params.bc` of `cubic_spline`.
#[derive(Debug, Clone, Copy, PartialEq, Default, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum BoundaryConditionName {
    #[default]
    NotAKnot,
    Natural,
    Periodic,
    /// End slopes `[s0, s1]`, each a number or one number per dimension.
    Clamped([Vector; 2]),
}

/// Params of `monotone_cubic`.
#[derive(Debug, Clone, Copy, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MonotoneParams {
    #[serde(default)]
    pub variant: MonotoneVariantName,
}

/// `params.variant` of `monotone_cubic`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum MonotoneVariantName {
    #[default]
    Pchip,
    FritschCarlson,
    Steffen,
    Akima,
    Makima,
}

/// `transform`: translate / rotate / scale (applied as T R S), or a matrix.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TransformSpec {
    #[serde(default)]
    pub translate: Option<Vector>,
    /// 2-D: an angle in radians (counter-clockwise); 3-D: a quaternion `[x, y, z, w]`.
    #[serde(default)]
    pub rotate: Option<Vector>,
    #[serde(default)]
    pub scale: Option<Vector>,
    /// Homogeneous affine matrix, `dimension + 1` rows of `dimension + 1`.
    #[serde(default)]
    pub matrix: Option<Vec<Vec<f64>>>,
}

/// Params of `catmull_rom`.
#[derive(Debug, Clone, Copy, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CatmullRomParams {
    #[serde(default)]
    pub alpha: Option<f64>,
    #[serde(default)]
    pub tension: f64,
    #[serde(default)]
    pub closed: bool,
    #[serde(default)]
    pub ends: EndsName,
}

/// `params.ends` of `catmull_rom`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum EndsName {
    #[default]
    Reflect,
    Clamp,
}

/// Params of `kochanek_bartels` (per-key `tcb` overrides them).
#[derive(Debug, Clone, Copy, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct KochanekBartelsParams {
    #[serde(default)]
    pub tension: f64,
    #[serde(default)]
    pub continuity: f64,
    #[serde(default)]
    pub bias: f64,
}

/// Params of `bezier`.
#[derive(Debug, Clone, Copy, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BezierParams {
    #[serde(default)]
    pub domain: Option<[f64; 2]>,
    #[serde(default)]
    pub split_at: Option<f64>,
}

/// Params of `composite_bezier`.
#[derive(Debug, Clone, Copy, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CompositeBezierParams {
    #[serde(default)]
    pub auto: AutoHandlesName,
}

/// `params.auto` of `composite_bezier`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum AutoHandlesName {
    #[default]
    Smooth,
    Clamped,
}

/// Params of `bspline`.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BsplineParams {
    #[serde(default)]
    pub degree: Option<u64>,
    #[serde(default)]
    pub knots: Option<KnotsSpec>,
    #[serde(default)]
    pub weights: Option<Vec<f64>>,
    #[serde(default)]
    pub closed: bool,
    #[serde(default)]
    pub domain: Option<[f64; 2]>,
}

/// `params.knots` of `bspline`: `"clamped"`, `"uniform"` or the full vector.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(untagged)]
pub enum KnotsSpec {
    Named(KnotsName),
    Explicit(Vec<f64>),
}

/// The named knot vectors.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum KnotsName {
    Clamped,
    Uniform,
}

/// Body of `POST /v1/camera-path`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CameraRequest {
    #[serde(deserialize_with = "bounded_keyframes")]
    pub keyframes: Vec<CameraKeyframe>,
    #[serde(default)]
    pub position_method: Option<MethodName>,
    #[serde(default)]
    pub params: Option<Map<String, Value>>,
    #[serde(default)]
    pub orientation: RotationName,
    #[serde(default)]
    pub fps: Option<f64>,
    #[serde(default)]
    pub duration: Option<f64>,
    #[serde(default)]
    pub parameterization: ParameterizationName,
    #[serde(default)]
    pub easing: Option<Value>,
    #[serde(default)]
    pub up: Option<Vector>,
    #[serde(default)]
    pub fov_interpolation: FovInterpolationName,
}

/// One camera keyframe: a position and an orientation (quaternion or target).
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CameraKeyframe {
    #[serde(default)]
    pub t: Option<f64>,
    pub position: Vector,
    /// `[x, y, z, w]`.
    #[serde(default)]
    pub orientation: Option<Vector>,
    #[serde(default)]
    pub look_at: Option<Vector>,
    /// Vertical field of view, degrees.
    #[serde(default)]
    pub fov: Option<f64>,
    /// Radians about the camera's local z (view) axis.
    #[serde(default)]
    pub roll: Option<f64>,
    /// Position tangents and handles, for the position methods that read
    /// them (hermite, composite_bezier), as on `/v1/sample` keyframes.
    #[serde(default)]
    pub tangent: Option<Vector>,
    #[serde(default)]
    pub in_tangent: Option<Vector>,
    #[serde(default)]
    pub out_tangent: Option<Vector>,
    #[serde(default)]
    pub in_handle: Option<Vector>,
    #[serde(default)]
    pub out_handle: Option<Vector>,
    /// `kochanek_bartels` per-key `[tension, continuity, bias]` of the position.
    #[serde(default)]
    pub tcb: Option<[f64; 3]>,
}

/// `orientation` of `/v1/camera-path`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum RotationName {
    Slerp,
    #[default]
    Squad,
}

/// `fov_interpolation` of `/v1/camera-path`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum FovInterpolationName {
    #[default]
    Linear,
    Position,
}
