//! `/v1/camera-path`: positions by any curve method (through the same sampler
//! as `/v1/sample`), orientations by slerp or squad of the keys', along the
//! path (`follow`, [`crate::curve::rig`]) or at an interpolated target
//! (`target`), fov by lerp or the position's method.

pub mod gltf;

use glam::{DMat3, DQuat, DVec3};
use serde_json::value::RawValue;

use crate::api::{
    CameraFrame, CameraKeyframe, CameraOrientation, CameraRequest, FovInterpolation, GltfOptions,
    Keyframe, Parameterization, RawParams, SampleRequest, Samples, Vector, parse,
};
use crate::curve::catmull_rom::Timing;
use crate::curve::rig::{RigError, RotationMinimizingFrames, jet_at};
use crate::curve::rotation::{OrientationTrack, unit_quaternion};
use crate::error::Error;
use crate::method::catmull_rom::{CatmullRom, CatmullRomParams};
use crate::method::{self, Entry, Kind, Method};

use std::time::Instant;

use crate::curve::sampling::{self, Extrapolate, SegmentCursor};
use crate::curve::{Curve, Order};

use super::sample::{Cursors, SamplePlan};
use crate::limits::{Deadline, Limits};

/// The default vertical field of view, degrees (three.js's PerspectiveCamera).
pub const DEFAULT_FOV: f64 = 50.0;
/// The default frame rate.
pub const DEFAULT_FPS: f64 = 24.0;

fn vec3(v: &Vector, pointer: String) -> Result<DVec3, Error> {
    if v.len != 3 || v.scalar {
        return Err(Error::unprocessable(
            pointer,
            "expected 3 numbers [x, y, z]",
        ));
    }
    Ok(DVec3::new(v.data[0], v.data[1], v.data[2]))
}

/// The right-handed look-at rotation of a camera at `eye` looking at
/// `target`: local -Z points at the target, local +Y as close to `up` as it
/// can be (three.js's `Matrix4.lookAt` for cameras).
pub fn look_at(eye: DVec3, target: DVec3, up: DVec3, pointer: &str) -> Result<DQuat, Error> {
    let back = eye - target;
    if !back.length().is_finite() {
        return Err(Error::unprocessable(
            pointer,
            "look_at is too far from the position to compute a direction in f64 (their distance overflows); scale the scene down",
        ));
    }
    let scale = eye.length().max(target.length()).max(1.0);
    if back.length() <= 1e-12 * scale {
        return Err(Error::unprocessable(
            pointer,
            "look_at coincides with the position",
        ));
    }
    let z = back.normalize();
    let x = up.cross(z);
    if x.length() <= 1e-9 * up.length() {
        return Err(Error::unprocessable(
            pointer,
            "look_at is straight along up: the camera's roll is undefined; move the target or change up",
        ));
    }
    let x = x.normalize();
    let y = z.cross(x);
    Ok(DQuat::from_mat3(&DMat3::from_cols(x, y, z)).normalize())
}

fn orientation(key: &CameraKeyframe, i: usize, up: DVec3) -> Result<DQuat, Error> {
    let at = |f: &str| format!("/keyframes/{i}/{f}");
    let q = match (&key.orientation, &key.look_at) {
        (Some(_), Some(_)) => {
            return Err(Error::unprocessable(
                at("look_at"),
                "give orientation or look_at, not both",
            ));
        }
        (None, None) => {
            return Err(Error::unprocessable(
                at("orientation"),
                "every camera key needs an orientation [x, y, z, w] or a look_at target",
            ));
        }
        (Some(q), None) => {
            if q.len != 4 || q.scalar {
                return Err(Error::unprocessable(
                    at("orientation"),
                    "a quaternion is [x, y, z, w]",
                ));
            }
            unit_quaternion(q.data).ok_or_else(|| {
                Error::unprocessable(
                    at("orientation"),
                    "the quaternion [0, 0, 0, 0] has no direction",
                )
            })?
        }
        (None, Some(target)) => {
            let eye = vec3(&key.position, at("position"))?;
            look_at(eye, vec3(target, at("look_at"))?, up, &at("look_at"))?
        }
    };
    Ok(match key.roll {
        Some(r) => (q * DQuat::from_rotation_z(r)).normalize(),
        None => q,
    })
}

/// Rewrites the pointers of an error from the inner sample request.
fn repoint(e: Error) -> Error {
    let fix = |p: String| -> String {
        if let Some(rest) = p.strip_prefix("/samples/") {
            return format!("/{rest}");
        }
        if p.starts_with("/keyframes/") && p.ends_with("/value") {
            return format!("{}/position", &p[..p.len() - "/value".len()]);
        }
        p
    };
    e.map_pointer(fix)
}

/// The position method when the request names none: centripetal Catmull-Rom
/// (no cusps, no self-intersections).
pub const DEFAULT_POSITION_METHOD: &str = "catmull_rom";
/// The params of the default position method when the request gives none.
pub const DEFAULT_POSITION_PARAMS: &str = r#"{"alpha":0.5,"timing":"smooth"}"#;

/// One channel (position or fov) sampled through `/v1/sample`'s machinery.
struct Channel<'a> {
    method: &'static dyn Entry,
    params: Option<RawParams>,
    times: &'a [f64],
}

impl Channel<'_> {
    /// Whether the method's keys are control points (they carry no t and the
    /// curve spans the keys' times).
    fn approximating(&self) -> bool {
        self.method.about().kind == Kind::Approximating
    }

    /// The parameter range of control points: the keys' times.
    fn domain(&self) -> Option<[f64; 2]> {
        self.approximating()
            .then(|| [self.times[0], self.times[self.times.len() - 1]])
    }

    /// A sample request on these keyframes (their times are filled in here).
    fn request(&self, mut keyframes: Vec<Keyframe>, samples: Samples) -> SampleRequest {
        let approximating = self.approximating();
        for (key, &t) in keyframes.iter_mut().zip(self.times) {
            key.t = (!approximating).then_some(t);
        }
        SampleRequest {
            method: self.method.name().to_string(),
            params: self.params.clone(),
            keyframes,
            transform: None,
            samples: Some(samples),
            derivatives: 0,
            extrapolate: Extrapolate::Clamp,
            parameterization: Default::default(),
            easing: None,
            include_arc_length: false,
            gltf: None,
        }
    }
}

impl CameraPlan {
    /// Validates a camera request and plans its frames.
    pub fn new(req: CameraRequest, limits: &Limits, deadline: Deadline) -> Result<Self, Error> {
        let fps = req.fps.unwrap_or(DEFAULT_FPS);
        let frames = Samples {
            fps: Some(fps),
            duration: req.duration,
            ..Default::default()
        };
        Self::with_frames(req, frames, fps, limits, deadline)
    }

    /// A camera request's frames at the given clock times (`/v1/animation`'s
    /// clock; the request's own fps and duration are not read): its
    /// position curve sampled as `/v1/sample` samples `samples.t`.
    pub fn on_clock(
        req: CameraRequest,
        times: Vec<f64>,
        limits: &Limits,
        deadline: Deadline,
    ) -> Result<Self, Error> {
        // A flight retimed by arc length or an easing keeps its own grid's
        // clock (over its keys' span, as /v1/camera-path shows it without a
        // duration), its frames moved to the times asked.
        let retimed = req.parameterization == Parameterization::ArcLength || req.easing.is_some();
        if !retimed {
            let frames = Samples {
                t: Some(times),
                ..Default::default()
            };
            return Self::with_frames(req, frames, DEFAULT_FPS, limits, deadline);
        }
        let own = Samples {
            count: Some(2),
            ..Default::default()
        };
        let mut plan = Self::with_frames(req, own, DEFAULT_FPS, limits, deadline)?;
        plan.position = plan.position.on_clock(&times);
        Ok(plan)
    }

    fn with_frames(
        req: CameraRequest,
        frames: Samples,
        fps: f64,
        limits: &Limits,
        deadline: Deadline,
    ) -> Result<Self, Error> {
        let n = req.keyframes.len();
        if n == 0 {
            return Err(Error::unprocessable(
                "/keyframes",
                "give at least one camera keyframe",
            ));
        }
        limits.check_keyframes(n)?;
        let up = up_direction(req.up.as_ref())?;
        rig_options_apply(&req)?;
        let gltf = req.gltf.clone().unwrap_or_default();
        gltf.check()?;
        let (times, quats) = key_times_and_orientations(&req, up)?;
        let fov_keys = fov_keys(&req.keyframes)?;
        let position = position_channel(&req, &times)?;
        let position_plan = position_plan(&req, &position, frames, limits, deadline)?;
        let fov = fov_curve(&req, &fov_keys, &position, limits)?;
        let roll = roll_curve(&req, &times, limits)?;
        let aim = match req.orientation.rotation_method() {
            Some(m) => Aim::Keys(OrientationTrack::new(&times, &quats, m)),
            None if req.orientation == CameraOrientation::Follow => {
                follow_rig(&req, &position_plan, up)?
            }
            None => target_aim(&req, &position, up, limits)?,
        };
        Ok(CameraPlan {
            fps,
            position: position_plan,
            fov,
            aim,
            roll,
            gltf,
        })
    }
}

/// The unit `up` of the request (default +Y). Only its direction matters:
/// scaled by its largest component, it neither underflows nor overflows.
fn up_direction(up: Option<&Vector>) -> Result<DVec3, Error> {
    let up = match up {
        Some(u) => vec3(u, "/up".into())?,
        None => DVec3::Y,
    };
    let largest = up.abs().max_element();
    if largest == 0.0 {
        return Err(Error::unprocessable("/up", "up [0, 0, 0] has no direction"));
    }
    Ok((up / largest).normalize())
}

/// The keys' times (given on every key, strictly increasing), and their
/// orientations when the keys carry them (`slerp`, `squad`); each key's
/// fields checked against the orientation mode.
fn key_times_and_orientations(
    req: &CameraRequest,
    up: DVec3,
) -> Result<(Vec<f64>, Vec<DQuat>), Error> {
    let n = req.keyframes.len();
    let mut times = Vec::with_capacity(n);
    let mut quats = Vec::with_capacity(n);
    for (i, key) in req.keyframes.iter().enumerate() {
        super::push_key_time(&mut times, key.t, i, "camera keyframe")?;
        vec3(&key.position, format!("/keyframes/{i}/position"))?;
        match req.orientation {
            CameraOrientation::Slerp | CameraOrientation::Squad => {
                quats.push(orientation(key, i, up)?)
            }
            CameraOrientation::Follow => check_follow_key(key, i)?,
            CameraOrientation::Target => check_target_key(key, i)?,
        }
    }
    Ok((times, quats))
}

/// A `follow` key aims along the path: it carries no orientation or look_at.
fn check_follow_key(key: &CameraKeyframe, i: usize) -> Result<(), Error> {
    let given = [
        ("orientation", key.orientation.is_some()),
        ("look_at", key.look_at.is_some()),
    ];
    match given.into_iter().find_map(|(f, given)| given.then_some(f)) {
        Some(field) => Err(Error::unprocessable(
            format!("/keyframes/{i}/{field}"),
            format!(
                "orientation follow aims along the path: a key carries no {field} (roll still applies)"
            ),
        )),
        None => Ok(()),
    }
}

/// A `target` key carries a look_at and no orientation.
fn check_target_key(key: &CameraKeyframe, i: usize) -> Result<(), Error> {
    if key.orientation.is_some() {
        return Err(Error::unprocessable(
            format!("/keyframes/{i}/orientation"),
            "orientation target aims at the keys' look_at: a key carries no orientation",
        ));
    }
    match &key.look_at {
        Some(v) => vec3(v, format!("/keyframes/{i}/look_at")).map(|_| ()),
        None => Err(Error::unprocessable(
            format!("/keyframes/{i}/look_at"),
            "orientation target needs a look_at on every key",
        )),
    }
}

/// The keys' fov: on every key or on none, in degrees within (0, 180).
fn fov_keys(keys: &[CameraKeyframe]) -> Result<Vec<Option<f64>>, Error> {
    let fov_keys: Vec<Option<f64>> = keys.iter().map(|k| k.fov).collect();
    if let Some(i) = fov_keys
        .iter()
        .position(|f| f.is_none())
        .filter(|_| fov_keys.iter().any(|f| f.is_some()))
    {
        return Err(Error::unprocessable(
            format!("/keyframes/{i}/fov"),
            "give fov on every keyframe or on none",
        ));
    }
    if let Some(i) = fov_keys
        .iter()
        .position(|f| f.is_some_and(|f| !(f > 0.0 && f < 180.0)))
    {
        return Err(Error::unprocessable(
            format!("/keyframes/{i}/fov"),
            "fov is in degrees, strictly between 0 and 180",
        ));
    }
    Ok(fov_keys)
}

/// Params as the methods read them.
fn raw_params(json: String) -> Result<RawParams, Error> {
    RawValue::from_string(json)
        .map(RawParams)
        .map_err(|e| Error::Internal {
            detail: format!("position params: {e}"),
        })
}

/// A camera's catmull_rom params with `timing` smooth unless they name one:
/// a camera should not change speed at its keys (`/v1/sample` keeps
/// three.js's `keys`).
fn smooth_by_default(given: &RawParams) -> Result<RawParams, Error> {
    let mut params: CatmullRomParams = parse::from_raw(given.0.get(), "/params")?;
    if params.timing.is_some() {
        return Ok(given.clone());
    }
    params.timing = Some(Timing::Smooth);
    let json = serde_json::to_string(&params).map_err(|e| Error::Internal {
        detail: format!("position params: {e}"),
    })?;
    raw_params(json)
}

/// The position channel: the method named (default centripetal Catmull-Rom,
/// with its default params), with enough keys for it.
fn position_channel<'a>(req: &CameraRequest, times: &'a [f64]) -> Result<Channel<'a>, Error> {
    let n = req.keyframes.len();
    let name = req
        .position_method
        .as_deref()
        .unwrap_or(DEFAULT_POSITION_METHOD);
    let method = method::find(name, "/position_method")?;
    let params = match &req.params {
        None if method.name() == DEFAULT_POSITION_METHOD => {
            Some(raw_params(DEFAULT_POSITION_PARAMS.into())?)
        }
        Some(given) if method.name() == CatmullRom::NAME => Some(smooth_by_default(given)?),
        p => p.clone(),
    };
    // The user may not have named the method: say which one needs more keys.
    let rule = method.rule(params.as_ref()).map_err(repoint)?;
    if n < rule.min {
        let which = match &req.position_method {
            Some(_) => format!("position_method {}", method.name()),
            None => format!("the default position_method, {}", method.name()),
        };
        return Err(Error::unprocessable(
            "/keyframes",
            format!(
                "{which} needs at least {} keyframes, got {n}; add keys or choose another position_method (step takes one)",
                rule.min
            ),
        ));
    }
    Ok(Channel {
        method,
        params,
        times,
    })
}

/// The frames' positions, planned as `/v1/sample` plans a curve at
/// `samples`. Position keys carry the camera keys' tangents, handles and
/// tcb through.
fn position_plan(
    req: &CameraRequest,
    position: &Channel,
    samples: Samples,
    limits: &Limits,
    deadline: Deadline,
) -> Result<SamplePlan, Error> {
    let position_keys = req
        .keyframes
        .iter()
        .map(|k| k.curve_key(None, k.position))
        .collect();
    let mut position_req = position.request(position_keys, samples);
    position_req.parameterization = req.parameterization;
    position_req.easing = req.easing.clone();
    SamplePlan::with_domain(position_req, limits, deadline, position.domain()).map_err(repoint)
}

/// A key of a 1-D or look-at channel with `value`, sharing the camera key's
/// tcb (kochanek_bartels) and how each segment moves (animation_curve; the
/// channel has its own automatic handles, the handles given being the
/// position's).
fn timed_like(key: &CameraKeyframe, value: Vector) -> Keyframe {
    Keyframe {
        tcb: key.tcb,
        interpolation: key.interpolation,
        easing: key.easing,
        back: key.back,
        amplitude: key.amplitude,
        period: key.period,
        value,
        ..Keyframe::default()
    }
}

/// A number as a 1-D key value.
fn scalar(x: f64) -> Vector {
    Vector {
        len: 1,
        data: [x, 0.0, 0.0, 0.0],
        scalar: true,
    }
}

/// The fov, when the keys carry it: a 1-D curve on the same key times,
/// evaluated at the positions' t (step for one key, linear, or the
/// position's method).
fn fov_curve(
    req: &CameraRequest,
    fov_keys: &[Option<f64>],
    position: &Channel,
    limits: &Limits,
) -> Result<Option<Box<dyn Curve>>, Error> {
    if fov_keys[0].is_none() {
        return Ok(None);
    }
    let method = position.method;
    if req.fov_interpolation == FovInterpolation::Position && method.default_rule().needs_tangents {
        return Err(Error::unprocessable(
            "/fov_interpolation",
            format!(
                "{} needs fov tangents, which keys do not carry; use linear fov interpolation",
                method.name()
            ),
        ));
    }
    let values = fov_keys
        .iter()
        .zip(&req.keyframes)
        .map(|(f, key)| timed_like(key, scalar(f.unwrap_or(DEFAULT_FOV))))
        .collect();
    let times = position.times;
    let channel = match (req.fov_interpolation, req.keyframes.len()) {
        (_, 1) => Channel {
            method: method::find("step", "/fov_interpolation")?,
            params: None,
            times,
        },
        (FovInterpolation::Linear, _) => Channel {
            method: method::find("linear", "/fov_interpolation")?,
            params: None,
            times,
        },
        (FovInterpolation::Position, _) => Channel {
            method,
            params: position.params.clone(),
            times,
        },
    };
    let fov_req = channel.request(values, Samples::default());
    let (_, built, _) = super::build(
        fov_req.curve(),
        limits,
        channel.domain(),
        fov_req.extrapolate,
    )
    .map_err(|e| match e {
        // The fov channel's keyframe values are the keys' fov.
        Error::Unprocessable {
            detail,
            pointer: Some(p),
        } if p.ends_with("/value") => Error::Unprocessable {
            detail,
            pointer: Some(format!("{}/fov", &p[..p.len() - "/value".len()])),
        },
        other => repoint(other),
    })?;
    Ok(Some(built.curve))
}

/// Key roll on top of a rig (`follow`, `target`), when a key gives one:
/// straight between keys, 0 where a key has none.
fn roll_curve(
    req: &CameraRequest,
    times: &[f64],
    limits: &Limits,
) -> Result<Option<Box<dyn Curve>>, Error> {
    let rig = matches!(
        req.orientation,
        CameraOrientation::Follow | CameraOrientation::Target
    );
    if !rig || !req.keyframes.iter().any(|k| k.roll.is_some()) {
        return Ok(None);
    }
    let keys = req
        .keyframes
        .iter()
        .map(|k| Keyframe {
            value: scalar(k.roll.unwrap_or(0.0)),
            ..Keyframe::default()
        })
        .collect();
    let n = req.keyframes.len();
    let channel = Channel {
        method: method::find(if n == 1 { "step" } else { "linear" }, "/keyframes")?,
        params: None,
        times,
    };
    let roll_req = channel.request(keys, Samples::default());
    let built =
        super::build(roll_req.curve(), limits, None, Extrapolate::Clamp).map_err(repoint)?;
    Ok(Some(built.1.curve))
}

/// `follow`: rotation-minimizing frames along the positions' curve, banked
/// and looking ahead as the request asks.
fn follow_rig(req: &CameraRequest, position_plan: &SamplePlan, up: DVec3) -> Result<Aim, Error> {
    let mut frames = RotationMinimizingFrames::new(position_plan.curve.as_ref(), up)
        .map_err(|e| rig_error(e, "/keyframes"))?;
    if req.close_twist && !frames.close_twist() {
        return Err(Error::unprocessable(
            "/close_twist",
            "close_twist needs a closed path (the last key's position and direction of travel those of the first)",
        ));
    }
    Ok(Aim::Follow(FollowRig {
        frames,
        look_ahead: req.look_ahead.unwrap_or(0.0),
        bank: req.bank.unwrap_or(0.0),
        max_bank: req.max_bank.unwrap_or(std::f64::consts::FRAC_PI_4),
        gravity: req.gravity.unwrap_or(9.81),
    }))
}

/// `target`: a curve through the keys' look_at points (by `target_method`,
/// default the position's method and params) that the camera aims at.
fn target_aim(
    req: &CameraRequest,
    position: &Channel,
    up: DVec3,
    limits: &Limits,
) -> Result<Aim, Error> {
    let target_method = match &req.target_method {
        Some(name) => method::find(name, "/target_method")?,
        None => position.method,
    };
    let target_params = match &req.target_method {
        Some(_) => req.target_params.clone(),
        None => position.params.clone(),
    };
    if target_method
        .rule(target_params.as_ref())
        .map_err(target_error)?
        .needs_tangents
    {
        return Err(Error::unprocessable(
            "/target_method",
            format!(
                "{} needs tangents, which look_at points do not carry; name another target_method",
                target_method.name()
            ),
        ));
    }
    let keys = req
        .keyframes
        .iter()
        .map(|k| timed_like(k, k.look_at.unwrap_or_default()))
        .collect();
    let channel = Channel {
        method: target_method,
        params: target_params,
        times: position.times,
    };
    let target_req = channel.request(keys, Samples::default());
    let (_, built, _) = super::build(
        target_req.curve(),
        limits,
        channel.domain(),
        Extrapolate::Clamp,
    )
    .map_err(target_error)?;
    Ok(Aim::Target {
        curve: built.curve,
        up,
    })
}

/// The options of the rigs, given only with their rig.
fn rig_options_apply(req: &CameraRequest) -> Result<(), Error> {
    let follow = req.orientation == CameraOrientation::Follow;
    let target = req.orientation == CameraOrientation::Target;
    for (given, pointer, applies, rig) in [
        (req.look_ahead.is_some(), "/look_ahead", follow, "follow"),
        (req.bank.is_some(), "/bank", follow, "follow"),
        (req.max_bank.is_some(), "/max_bank", follow, "follow"),
        (req.gravity.is_some(), "/gravity", follow, "follow"),
        (req.close_twist, "/close_twist", follow, "follow"),
        (
            req.target_method.is_some(),
            "/target_method",
            target,
            "target",
        ),
        (
            req.target_params.is_some(),
            "/target_params",
            target,
            "target",
        ),
    ] {
        if given && !applies {
            return Err(Error::unprocessable(
                pointer,
                format!("{} applies to orientation {rig} only", &pointer[1..]),
            ));
        }
    }
    let check = |value: Option<f64>, pointer: &str, ok: fn(f64) -> bool, range: &str| match value {
        Some(v) if !ok(v) => Err(Error::unprocessable(
            pointer,
            format!("{} must be {range}, got {v:?}", &pointer[1..]),
        )),
        _ => Ok(()),
    };
    check(
        req.look_ahead,
        "/look_ahead",
        |v| v >= 0.0,
        "at least 0 (seconds)",
    )?;
    check(
        req.bank,
        "/bank",
        |v| (0.0..=1.0).contains(&v),
        "between 0 and 1",
    )?;
    check(
        req.max_bank,
        "/max_bank",
        |v| v > 0.0 && v <= std::f64::consts::FRAC_PI_2,
        "in (0, pi/2] radians",
    )?;
    check(req.gravity, "/gravity", |v| v > 0.0, "greater than 0")?;
    Ok(())
}

/// A rig's degenerate path as a 422.
fn rig_error(e: RigError, pointer: &str) -> Error {
    match e {
        RigError::NeverMoves => Error::unprocessable(
            pointer,
            "the path never moves (every key at the same position): orientation follow has no direction of travel; move a key or use slerp or squad",
        ),
        RigError::UpAlongPath { t } => Error::unprocessable(
            "/up",
            format!(
                "the path runs straight along up at t = {t:?}, where orientation follow starts: the camera's roll is undefined; change up"
            ),
        ),
    }
}

/// Errors of the look-at curve point at the keys' look_at and at target_*.
fn target_error(e: Error) -> Error {
    let fix = |p: String| -> String {
        if let Some(rest) = p.strip_prefix("/params") {
            return format!("/target_params{rest}");
        }
        if p.starts_with("/keyframes/") && p.ends_with("/value") {
            return format!("{}/look_at", &p[..p.len() - "/value".len()]);
        }
        if p == "/method" {
            return "/target_method".into();
        }
        p
    };
    e.map_pointer(fix)
}

/// `follow`: the frames along the path and how they lean.
struct FollowRig {
    frames: RotationMinimizingFrames,
    look_ahead: f64,
    bank: f64,
    max_bank: f64,
    gravity: f64,
}

/// How each frame is aimed.
enum Aim {
    /// Blended key orientations (slerp, squad).
    Keys(OrientationTrack),
    /// Along the path.
    Follow(FollowRig),
    /// At the look-at curve, with the world's up.
    Target { curve: Box<dyn Curve>, up: DVec3 },
}

/// The camera rotation whose local -Z is `forward` and local +Y `up`
/// (orthonormal).
fn basis(forward: DVec3, up: DVec3) -> DQuat {
    DQuat::from_mat3(&DMat3::from_cols(forward.cross(up), up, -forward)).normalize()
}

/// When frame `index` of a plan is shown, for a rig that works on the
/// viewer's clock rather than the curve's t.
struct FrameClock<'a> {
    plan: &'a SamplePlan,
    index: usize,
}

impl FollowRig {
    /// The curve's parameter `look_ahead` seconds after frame `clock` is
    /// shown: held at the end, wrapped on a closed path.
    fn ahead_of(&self, clock: &FrameClock) -> f64 {
        let plan = clock.plan;
        let (start, span) = (plan.clock(0), plan.clock_span());
        let mut at = plan.clock(clock.index) + self.look_ahead;
        if self.frames.twist_at_seam().is_some() && span > 0.0 && at > start + span {
            at = start + (at - start) % span;
        }
        plan.parameter_at_clock(at)
    }

    /// The orientation at `t` (before key roll) on `curve`, for the frame
    /// shown at `clock`: aimed at where the path is `look_ahead` seconds
    /// later, banked by the lateral acceleration of the motion as shown
    /// (the chain rule through the time map: `d2p/dtau2` across the path is
    /// `p''(t)` across it times `(dt/dtau)^2`).
    fn at(&self, curve: &dyn Curve, t: f64, clock: &FrameClock) -> Result<DQuat, Error> {
        let (x, tangent, normal) = self
            .frames
            .at(curve, t)
            .map_err(|e| rig_error(e, "/keyframes"))?;
        let forward = if self.look_ahead > 0.0 {
            let ahead = jet_at(curve, self.ahead_of(clock), Order::Value).0 - x;
            let scale = x.abs().max_element().max(1.0);
            // At the very end the point ahead is the camera's own: along the tangent.
            if ahead.length() > 1e-9 * scale {
                ahead.normalize()
            } else {
                tangent
            }
        } else {
            tangent
        };
        let up = normal - normal.dot(forward) * forward;
        if up.length() <= 1e-9 {
            return Err(Error::unprocessable(
                "/look_ahead",
                format!(
                    "at t = {t:?} the point look_ahead ahead is straight along the frame's up: the camera's roll is undefined; shorten look_ahead"
                ),
            ));
        }
        let q = basis(forward, up.normalize());
        if self.bank == 0.0 {
            return Ok(q);
        }
        // Lateral acceleration (on the viewer's clock) towards the camera's
        // right banks it right: up turns towards the centre of the turn.
        let (_, d1, d2) = jet_at(curve, t, Order::Second);
        let rate = clock.plan.parameter_rate(clock.index, d1.length());
        let lateral = (d2 - d2.dot(tangent) * tangent) * (rate * rate);
        let right = q * DVec3::X;
        let lean = (self.bank * (lateral.dot(right) / self.gravity).atan())
            .clamp(-self.max_bank, self.max_bank);
        Ok((q * DQuat::from_rotation_z(-lean)).normalize())
    }
}

/// A camera flight, planned: frames are produced in chunks.
pub struct CameraPlan {
    pub fps: f64,
    position: SamplePlan,
    fov: Option<Box<dyn Curve>>,
    aim: Aim,
    /// Key roll over time, on top of a rig (`follow`, `target`).
    roll: Option<Box<dyn Curve>>,
    /// The request's glTF options, checked.
    gltf: GltfOptions,
}

/// Where a sweep over frames is.
#[derive(Debug, Clone, Copy, Default)]
pub struct CameraCursors {
    position: Cursors,
    fov: usize,
}

impl CameraPlan {
    /// The request's glTF options, checked.
    pub fn gltf(&self) -> &GltfOptions {
        &self.gltf
    }

    /// The positions' plan (its curve, and when each frame is shown).
    pub fn position(&self) -> &SamplePlan {
        &self.position
    }

    /// The fov curve (degrees), when the keys carry fov.
    pub fn fov_curve(&self) -> Option<&dyn Curve> {
        self.fov.as_deref()
    }

    /// The orientation keys and how they are blended (`slerp`, `squad`).
    pub fn track(&self) -> Option<&OrientationTrack> {
        match &self.aim {
            Aim::Keys(track) => Some(track),
            _ => None,
        }
    }

    /// `follow` on a closed path: the frame's twist at the seam, radians
    /// about the direction of travel, from the end frame to the start frame
    /// (before `close_twist`).
    pub fn twist_at_seam(&self) -> Option<f64> {
        match &self.aim {
            Aim::Follow(rig) => rig.frames.twist_at_seam(),
            _ => None,
        }
    }

    /// The orientation of frame `index`, at `t` (the positions' t) and `position`.
    fn orientation_at(&self, index: usize, t: f64, position: DVec3) -> Result<DQuat, Error> {
        let q = match &self.aim {
            Aim::Keys(track) => return Ok(track.at(t)),
            Aim::Follow(rig) => {
                let clock = FrameClock {
                    plan: &self.position,
                    index,
                };
                rig.at(self.position.curve.as_ref(), t, &clock)?
            }
            Aim::Target { curve, up } => {
                let target = jet_at(curve.as_ref(), t, Order::Value).0;
                look_at(position, target, *up, "/keyframes").map_err(|e| match e {
                    Error::Unprocessable { detail, pointer } => Error::Unprocessable {
                        detail: format!("at t = {t:?} the interpolated target: {detail}"),
                        pointer,
                    },
                    other => other,
                })?
            }
        };
        Ok(match &self.roll {
            Some(roll) => {
                let r = jet_at(roll.as_ref(), t, Order::Value).0.x;
                (q * DQuat::from_rotation_z(r)).normalize()
            }
            None => q,
        })
    }

    /// Whether the frames' clock differs from their `t` (the flight is
    /// re-timed by arc length or an easing): the frames then carry `time`.
    pub fn retimed(&self) -> bool {
        self.position.retimed()
    }

    /// Number of frames.
    pub fn len(&self) -> usize {
        self.position.len()
    }

    /// Whether there are no frames.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Frames `range`, in order (keep `cursors` across chunks), giving up at `deadline`.
    pub fn chunk(
        &self,
        range: std::ops::Range<usize>,
        cursors: &mut CameraCursors,
        deadline: Instant,
    ) -> Result<Vec<CameraFrame>, Error> {
        let first = range.start;
        let set = self
            .position
            .chunk(range, &mut cursors.position, deadline)
            .map_err(repoint)?;
        let fov = match &self.fov {
            None => vec![DEFAULT_FOV; set.len()],
            Some(curve) => {
                let mut cursor = SegmentCursor::resume(curve.breaks(), cursors.fov);
                let out = sampling::evaluate_with(
                    curve.as_ref(),
                    set.t.clone(),
                    Order::Value,
                    Extrapolate::Clamp,
                    deadline,
                    &mut cursor,
                )
                .map_err(|_| Error::Timeout {
                    limit_ms: self.position.deadline().limit_ms,
                })?;
                cursors.fov = cursor.segment();
                out.values
            }
        };
        if let Some(i) = fov.iter().position(|&f| !(f > 0.0 && f < 180.0)) {
            return Err(Error::unprocessable(
                "/fov_interpolation",
                format!(
                    "the interpolated fov is {:?} degrees at t = {:?}, outside (0, 180): the fov method overshoots between these keys; use linear fov interpolation",
                    fov[i], set.t[i]
                ),
            ));
        }
        let values = &set.values;
        set.t
            .iter()
            .enumerate()
            .map(|(i, &t)| {
                let position = DVec3::new(values[3 * i], values[3 * i + 1], values[3 * i + 2]);
                let q = self.orientation_at(first + i, t, position)?;
                let forward = q * DVec3::NEG_Z;
                let up = q * DVec3::Y;
                let frame = CameraFrame {
                    t,
                    time: set.time.get(i).copied(),
                    position: [values[3 * i], values[3 * i + 1], values[3 * i + 2]],
                    orientation: [q.x, q.y, q.z, q.w],
                    forward: forward.to_array(),
                    up: up.to_array(),
                    fov: fov[i],
                };
                let numbers = frame
                    .orientation
                    .iter()
                    .chain(&frame.forward)
                    .chain(&frame.up);
                if numbers.clone().all(|x| x.is_finite()) {
                    Ok(frame)
                } else {
                    Err(Error::unprocessable(
                        "/keyframes",
                        format!("the orientation is not finite in f64 at t = {t:?}"),
                    ))
                }
            })
            .collect()
    }
}
