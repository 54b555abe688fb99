//! `/v1/animation`: many named tracks sampled on one clock. A curve track
//! is a `/v1/sample` curve evaluated at the clock's times (the same
//! evaluation, so the same numbers); a rotation track blends orientation
//! keys ([`crate::curve::rotation`]); a camera track is a `/v1/camera-path`
//! flight whose frames fall on the clock and gives three tracks.
//!
//! The clock spans every track's domain, from the earliest start to the
//! latest end; outside its own domain a curve track follows its
//! `extrapolate`, a rotation track its own (clamp or periodic), a camera
//! holds its end keys.

pub mod gltf;

use glam::DQuat;
use serde::Deserialize;
use serde::de::IgnoredAny;

use crate::api::clip::{
    AnimationRequest, CameraTrack, RotationKey, RotationTrack, Track, TrackType,
};
use crate::api::parse::Object;
use crate::api::{CameraRequest, CurveTrack, GltfOptions, SampleRequest, Samples, parse};
use crate::curve::euler::{EulerOrder, quaternion_of_euler};
use crate::curve::rotation::{OrientationTrack, unit_quaternion};
use crate::curve::sampling::{self, Extrapolate, snap_to_ends};
use crate::curve::{Order, WORK_BUDGET};
use crate::error::Error;
use crate::limits::{Deadline, Limits};

use super::camera::CameraPlan;
use super::sample::{SamplePlan, affordable, clock_times, order_of};

/// The clip's name when the request gives none.
pub const DEFAULT_NAME: &str = "animation";
/// The clock's frame rate when the request gives no `samples`.
pub const DEFAULT_FPS: f64 = 24.0;
/// The longest track or clip name.
const MAX_NAME: usize = 256;

/// One track of the answer: its samples on the clock, flat.
#[derive(Debug, Clone)]
pub struct ClipTrack {
    pub name: String,
    pub kind: TrackType,
    pub dimension: usize,
    /// A retimed curve track's parameter at each clock time (else empty).
    pub parameters: Vec<f64>,
    /// `count * dimension` numbers.
    pub values: Vec<f64>,
    /// First and second derivatives when asked for (`count * 3` for a
    /// rotation: its angular velocity and acceleration); else empty.
    pub d1: Vec<f64>,
    pub d2: Vec<f64>,
}

impl ClipTrack {
    /// Numbers per sample of its derivatives (a rotation's are 3-vectors).
    pub fn derivative_dimension(&self) -> usize {
        match self.kind {
            TrackType::Quaternion => 3,
            _ => self.dimension,
        }
    }
}

/// The sampled clip.
#[derive(Debug, Clone)]
pub struct Clip {
    pub name: String,
    /// The clock.
    pub times: Vec<f64>,
    pub tracks: Vec<ClipTrack>,
}

impl Clip {
    /// The clock's last time: three.js's clip duration (`resetDuration`).
    pub fn duration(&self) -> f64 {
        self.times.last().copied().unwrap_or(0.0)
    }
}

/// A track read and built, waiting for the clock.
enum Planned {
    Curve { name: String, plan: Box<SamplePlan> },
    Rotation { name: String, track: Box<Rotation> },
    Camera { name: String, plan: Box<CameraPlan> },
}

/// A rotation track's keys and how they are read beyond their times.
struct Rotation {
    keys: OrientationTrack,
    /// clamp (hold the end keys) or periodic (loop); extend is refused
    /// when read, and error once the clock is known.
    extrapolate: Extrapolate,
}

impl Rotation {
    /// The keys' first and last times.
    fn domain(&self) -> [f64; 2] {
        let (times, _) = self.keys.keys();
        [times[0], times[times.len() - 1]]
    }

    /// The time the keys are read at for clock time t: t itself (held past
    /// the ends), or wrapped into the keys' span.
    fn key_time(&self, t: f64) -> f64 {
        let [a, b] = self.domain();
        match self.extrapolate {
            Extrapolate::Periodic => sampling::wrap(snap_to_ends(t, a, b), a, b),
            _ => t,
        }
    }
}

/// A track as read, before the clock is known.
enum Read {
    Curve(String, Box<SamplePlan>),
    Rotation(String, Box<Rotation>),
    Camera(String, Box<CameraRequest>),
}

/// Every track planned on the clock; [`ClipPlan::run`] samples them.
pub struct ClipPlan {
    name: String,
    times: Vec<f64>,
    order: Order,
    tracks: Vec<Planned>,
    deadline: Deadline,
    /// The request's glTF options, checked.
    gltf: GltfOptions,
}

impl ClipPlan {
    /// Reads and checks every track, builds their curves and the clock.
    pub fn new(req: AnimationRequest, limits: &Limits, deadline: Deadline) -> Result<Self, Error> {
        let name = checked_name(req.name.as_deref(), "/name")?.unwrap_or(DEFAULT_NAME);
        let name = name.to_string();
        if req.tracks.is_empty() {
            return Err(Error::unprocessable("/tracks", "give at least one track"));
        }
        limits.check_tracks(req.tracks.len())?;
        let order = order_of(req.derivatives)?;
        let gltf = req.gltf.unwrap_or_default();
        gltf.check()?;
        if gltf.node.is_some() {
            return Err(Error::unprocessable(
                "/gltf/node",
                "an animation's glTF nodes are named by its tracks' objects: it takes no node name",
            ));
        }
        let derivatives = req.derivatives;
        let read = req
            .tracks
            .into_iter()
            .enumerate()
            .map(|(i, track)| match track {
                Track::Text(text) => read_track(i, text.get(), derivatives, limits, deadline),
                Track::Curve(track) => curve_read(track, derivatives, limits, deadline)
                    .map_err(|e| e.map_pointer(|p| in_track(i, p))),
            })
            .collect::<Result<Vec<_>, _>>()?;
        unique_names(&read)?;
        let domain = clock_domain(&read);
        let spec = clock_spec(req.samples)?;
        let times = clock_times(&spec, domain, limits)?;
        finite_clock(&times, domain)?;
        if let Some(times) = &spec.t {
            non_decreasing(times)?;
        }
        within_sample_limit(times.len(), &read, limits)?;
        let tracks = read
            .into_iter()
            .enumerate()
            .map(|(i, track)| plan_on_clock(i, track, &times, limits, deadline))
            .collect::<Result<Vec<_>, _>>()?;
        affordable_in_all(&tracks, times.len())?;
        Ok(Self {
            name,
            times,
            order,
            tracks,
            deadline,
            gltf,
        })
    }

    /// Samples per track.
    pub fn len(&self) -> usize {
        self.times.len()
    }

    /// Whether the clock is empty (it never is: a grid has one time at least).
    pub fn is_empty(&self) -> bool {
        self.times.is_empty()
    }

    /// The numbers the answer holds: the clock once per track, each
    /// track's values and derivatives.
    pub fn numbers(&self) -> usize {
        let per_sample: usize = self
            .tracks
            .iter()
            .map(|t| match t {
                Planned::Curve { plan, .. } => plan.curve.dimension() * (1 + self.order as usize),
                Planned::Rotation { .. } => 4 + 3 * self.order as usize,
                Planned::Camera { .. } => 3 + 4 + 1,
            })
            .sum::<usize>()
            + self.output_tracks();
        per_sample.saturating_mul(self.len())
    }

    /// Tracks in the answer (a camera gives three).
    pub fn output_tracks(&self) -> usize {
        self.tracks
            .iter()
            .map(|t| match t {
                Planned::Camera { .. } => 3,
                _ => 1,
            })
            .sum()
    }

    /// Every track sampled on the clock.
    pub fn run(&self) -> Result<Clip, Error> {
        let mut tracks = Vec::with_capacity(self.output_tracks());
        for (i, track) in self.tracks.iter().enumerate() {
            let at = |e: Error| e.map_pointer(|p| in_track(i, p));
            match track {
                Planned::Curve { name, plan } => {
                    tracks.push(self.curve_track(name, plan).map_err(at)?);
                }
                Planned::Rotation { name, track } => {
                    tracks.push(self.rotation_track(name, track).map_err(at)?);
                }
                Planned::Camera { name, plan } => {
                    tracks.extend(
                        self.camera_tracks(name, plan)
                            .map_err(|e| e.map_pointer(|p| in_track(i, format!("/camera{p}"))))?,
                    );
                }
            }
        }
        Ok(Clip {
            name: self.name.clone(),
            times: self.times.clone(),
            tracks,
        })
    }

    /// A curve track: `/v1/sample`'s evaluation at the clock's times (for a
    /// track retimed by arc length or an easing, at the parameters its
    /// clock times map to).
    fn curve_track(&self, name: &str, plan: &SamplePlan) -> Result<ClipTrack, Error> {
        let ts = if plan.in_time() {
            self.times.clone()
        } else {
            self.times
                .iter()
                .map(|&clock| plan.parameter_at_clock(clock))
                .collect()
        };
        let mut cursors = plan.cursors();
        let set = plan
            .evaluate(
                0,
                ts,
                Vec::new(),
                self.order,
                &mut cursors,
                self.deadline.at,
            )
            .map_err(outside_is_extrapolate)?;
        let dimension = set.dim;
        let parameters = if plan.in_time() { Vec::new() } else { set.t };
        Ok(ClipTrack {
            name: name.to_string(),
            kind: if dimension == 1 {
                TrackType::Number
            } else {
                TrackType::Vector
            },
            dimension,
            parameters,
            values: set.values,
            d1: set.d1,
            d2: set.d2,
        })
    }

    /// A rotation track: its orientations, each on the same side of the
    /// sphere as the frame before (q and -q are one rotation; a player that
    /// blends frames component-wise must not be sent the long way round).
    fn rotation_track(&self, name: &str, rotation: &Rotation) -> Result<ClipTrack, Error> {
        let track = &rotation.keys;
        let n = self.len();
        let order = self.order as usize;
        let mut values = Vec::with_capacity(4 * n);
        let (mut d1, mut d2) = (Vec::new(), Vec::new());
        let mut previous: Option<DQuat> = None;
        for (k, &t) in self.times.iter().enumerate() {
            if k % 4096 == 0 && std::time::Instant::now() > self.deadline.at {
                return Err(Error::Timeout {
                    limit_ms: self.deadline.limit_ms,
                });
            }
            let t = rotation.key_time(t);
            let jet = (order > 0).then(|| track.jet(t));
            let q = jet.map_or_else(|| track.at(t), |j| j.rotation);
            let q = continuous(previous, q);
            previous = Some(q);
            values.extend_from_slice(&q.to_array());
            if let Some(jet) = jet {
                d1.extend_from_slice(&jet.velocity.to_array());
                if order > 1 {
                    d2.extend_from_slice(&jet.acceleration.to_array());
                }
            }
        }
        let first_bad = [(&values, 4), (&d1, 3), (&d2, 3)]
            .iter()
            .filter_map(|(column, width)| {
                column
                    .iter()
                    .position(|x| !x.is_finite())
                    .map(|i| i / width)
            })
            .min();
        if let Some(k) = first_bad {
            let t = self.times[k.min(n - 1)];
            return Err(Error::unprocessable(
                "/keyframes",
                format!(
                    "the rotation or its rates are not finite in f64 near t = {t:?}: keys too close in time for the turn between them"
                ),
            ));
        }
        Ok(ClipTrack {
            name: name.to_string(),
            kind: TrackType::Quaternion,
            dimension: 4,
            parameters: Vec::new(),
            values,
            d1,
            d2,
        })
    }

    /// A camera's three tracks: position, orientation (continuous in sign,
    /// as a rotation track's) and fov, frame by frame as `/v1/camera-path`
    /// gives them.
    fn camera_tracks(&self, name: &str, plan: &CameraPlan) -> Result<[ClipTrack; 3], Error> {
        let n = self.len();
        let mut cursors = Default::default();
        let frames = plan.chunk(0..n, &mut cursors, self.deadline.at)?;
        let (mut position, mut rotation, mut fov) = (
            Vec::with_capacity(3 * n),
            Vec::with_capacity(4 * n),
            Vec::with_capacity(n),
        );
        let mut previous: Option<DQuat> = None;
        for frame in &frames {
            position.extend_from_slice(&frame.position);
            let q = continuous(previous, DQuat::from_array(frame.orientation));
            previous = Some(q);
            rotation.extend_from_slice(&q.to_array());
            fov.push(frame.fov);
        }
        let track = |property: &str, kind, dimension, values| ClipTrack {
            name: format!("{name}.{property}"),
            kind,
            dimension,
            parameters: Vec::new(),
            values,
            d1: Vec::new(),
            d2: Vec::new(),
        };
        Ok([
            track("position", TrackType::Vector, 3, position),
            track("quaternion", TrackType::Quaternion, 4, rotation),
            track("fov", TrackType::Number, 1, fov),
        ])
    }
}

/// `q`, or `-q` when that is nearer the frame before.
fn continuous(previous: Option<DQuat>, q: DQuat) -> DQuat {
    match previous {
        Some(p) if p.dot(q) < 0.0 => -q,
        _ => q,
    }
}

/// A pointer inside track `i`'s text, as a pointer in the body.
fn in_track(i: usize, pointer: String) -> String {
    format!("/tracks/{i}{pointer}")
}

/// A curve track sampled on the clock outside its domain under
/// `extrapolate: "error"`: the track's own field is to blame (its sample
/// pointer would name a grid the request never gave).
fn outside_is_extrapolate(e: Error) -> Error {
    e.map_pointer(|p| {
        if p.starts_with("/samples") {
            "/extrapolate".into()
        } else {
            p
        }
    })
}

/// An animation body, read. A clip whose text names no rotation or camera
/// is first read in one pass with every track a curve; any other body, or
/// one that fails so, keeps each track's text to read it for its kind
/// ([`read_track`]), whose errors name the track and field. A track read
/// the one way or the other is the same curve. The one pass is taken only
/// where no track's text could be over the keyframe limit (three bytes a
/// key), which [`read_curve`] checks before it reads a longer one. It saves
/// the pass over every track's text that keeping it takes, a tenth of a
/// clip of 100 tracks (docs/performance.md).
pub fn read_request(body: &[u8], max_keyframes: usize) -> Result<AnimationRequest, Error> {
    let curves_only = body.len() / 3 <= max_keyframes
        && std::str::from_utf8(body)
            .is_ok_and(|text| !text.contains("\"rotation\"") && !text.contains("\"camera\""));
    if curves_only && let Some(req) = parse::parsed::<AnimationRequest<Object<CurveTrack>>>(body) {
        return Ok(req.read_tracks());
    }
    parse::from_slice(body)
}

/// Which kind a track is, by the fields it has (the others are skipped).
#[derive(Deserialize)]
struct Kind {
    camera: Option<IgnoredAny>,
    rotation: Option<IgnoredAny>,
    method: Option<IgnoredAny>,
}

/// Reads track `i` (its JSON text) and builds what it can before the clock
/// is known: a curve's plan, a rotation's keys, a camera's request.
fn read_track(
    i: usize,
    text: &str,
    derivatives: u8,
    limits: &Limits,
    deadline: Deadline,
) -> Result<Read, Error> {
    let at = |e: Error| e.map_pointer(|p| in_track(i, p));
    // The kind its fields suggest, read at once: a track that reads as a
    // curve, a rotation or a camera is one (each refuses the others'
    // fields). Only a track that fails is read for its fields, for the
    // error that fits it (each pass over a track measured 4% of a clip).
    let guessed = match () {
        _ if text.contains("\"camera\"") => read_camera(text, limits),
        _ if text.contains("\"rotation\"") => read_rotation(text, limits),
        _ => read_curve(text, derivatives, limits, deadline),
    };
    if let Ok(read) = guessed {
        return Ok(read);
    }
    let kind: Kind = parse::from_raw(text, "").map_err(at)?;
    let kinds = [
        kind.camera.is_some(),
        kind.rotation.is_some(),
        kind.method.is_some(),
    ];
    if kinds.iter().filter(|&&k| k).count() > 1 {
        return Err(Error::unprocessable(
            format!("/tracks/{i}"),
            "a track is one kind: a curve (method), a rotation (rotation) or a camera (camera), not several",
        ));
    }
    match kinds {
        [true, _, _] => read_camera(text, limits).map_err(at),
        [_, true, _] => read_rotation(text, limits).map_err(at),
        [_, _, true] => read_curve(text, derivatives, limits, deadline).map_err(at),
        _ => Err(Error::unprocessable(
            format!("/tracks/{i}"),
            "unknown track kind: a track has method (a curve), rotation (a rotation) or camera (a camera)",
        )),
    }
}

/// A curve track's plan, on a grid of its own that is never sampled: the
/// plan gives the curve, its domain and (when retimed) its clock map.
fn read_curve(
    text: &str,
    derivatives: u8,
    limits: &Limits,
    deadline: Deadline,
) -> Result<Read, Error> {
    let track: CurveTrack = parse::from_slice_limited(text.as_bytes(), limits.max_keyframes)
        .map_err(|e| super::in_the_methods_terms(e, text.as_bytes()))?;
    curve_read(Box::new(track), derivatives, limits, deadline)
}

/// A curve track, read: its name checked and its plan built.
fn curve_read(
    track: Box<CurveTrack>,
    derivatives: u8,
    limits: &Limits,
    deadline: Deadline,
) -> Result<Read, Error> {
    let track = *track;
    let name = object_property(&track.name)?.to_string();
    let request = SampleRequest {
        method: track.method,
        params: track.params,
        keyframes: track.keyframes,
        transform: track.transform,
        samples: Some(Samples {
            count: Some(2),
            ..Default::default()
        }),
        derivatives,
        extrapolate: track.extrapolate,
        parameterization: track.parameterization,
        easing: track.easing,
        include_arc_length: false,
        gltf: None,
    };
    let plan = SamplePlan::new(request, limits, deadline).map_err(outside_is_extrapolate)?;
    Ok(Read::Curve(name, Box::new(plan)))
}

/// A rotation track's keys, checked: times strictly increasing, each key
/// one rotation (a quaternion not zero, or Euler angles in a known order).
fn read_rotation(text: &str, limits: &Limits) -> Result<Read, Error> {
    let track: RotationTrack = parse::from_slice_limited(text.as_bytes(), limits.max_keyframes)?;
    let name = object_property(&track.name)?.to_string();
    if track.keyframes.is_empty() {
        return Err(Error::unprocessable(
            "/keyframes",
            "give at least one rotation key",
        ));
    }
    let mut times = Vec::with_capacity(track.keyframes.len());
    let mut keys = Vec::with_capacity(track.keyframes.len());
    for (k, key) in track.keyframes.iter().enumerate() {
        super::push_key_time(&mut times, key.t, k, "rotation key")?;
        keys.push(rotation_of(key, k)?);
    }
    if track.extrapolate == Extrapolate::Extend {
        return Err(Error::unprocessable(
            "/extrapolate",
            "a rotation track holds its end keys (clamp), loops (periodic) or refuses the clock past them (error); extend continues a curve's end pieces and has no rotation to continue",
        ));
    }
    Ok(Read::Rotation(
        name,
        Box::new(Rotation {
            keys: OrientationTrack::new(&times, &keys, track.rotation),
            extrapolate: track.extrapolate,
        }),
    ))
}

/// Key `k`'s rotation, from its quaternion or its Euler angles.
fn rotation_of(key: &RotationKey, k: usize) -> Result<DQuat, Error> {
    let at = |f: &str| format!("/keyframes/{k}/{f}");
    match (&key.rotation, &key.euler) {
        (Some(_), Some(_)) => Err(Error::unprocessable(
            at("euler"),
            "give rotation or euler, not both",
        )),
        (None, None) => Err(Error::unprocessable(
            at("rotation"),
            "every rotation key needs a rotation [x, y, z, w] or euler angles",
        )),
        (Some(q), None) => {
            if q.len != 4 || q.scalar {
                return Err(Error::unprocessable(
                    at("rotation"),
                    "a quaternion is [x, y, z, w]",
                ));
            }
            unit_quaternion(q.data).ok_or_else(|| {
                Error::unprocessable(at("rotation"), "the quaternion [0, 0, 0, 0] is no rotation")
            })
        }
        (None, Some(euler)) => {
            let name = euler.order.as_deref().unwrap_or("XYZ");
            let order = EulerOrder::named(name).ok_or_else(|| {
                let shown: String = name.chars().take(16).collect();
                Error::unprocessable(
                    at("euler/order"),
                    format!(
                        "unknown Euler order `{shown}`: one of XYZ, YXZ, ZXY, ZYX, YZX, XZY (three.js's)"
                    ),
                )
            })?;
            Ok(quaternion_of_euler(euler.angles, order))
        }
    }
}

/// A camera track's request, checked for what the clock decides instead.
fn read_camera(text: &str, limits: &Limits) -> Result<Read, Error> {
    let track: CameraTrack = parse::from_raw(text, "")?;
    checked_name(Some(&track.name), "/name")?;
    if track.name.contains('.') {
        return Err(Error::unprocessable(
            "/name",
            "a camera track's name is its object's (no `.`): it gives NAME.position, NAME.quaternion and NAME.fov",
        ));
    }
    let camera: CameraRequest =
        parse::from_slice_limited(track.camera.0.get().as_bytes(), limits.max_keyframes)
            .map_err(|e| e.map_pointer(|p| format!("/camera{p}")))?;
    let on_clock = |field: &str, given: bool| -> Result<(), Error> {
        if given {
            return Err(Error::unprocessable(
                format!("/camera/{field}"),
                format!(
                    "a camera track's frames fall on the animation's clock (samples): it takes no {field}"
                ),
            ));
        }
        Ok(())
    };
    on_clock("fps", camera.fps.is_some())?;
    on_clock("duration", camera.duration.is_some())?;
    on_clock("gltf", camera.gltf.is_some())?;
    Ok(Read::Camera(track.name, Box::new(camera)))
}

/// A name within its length, when given.
fn checked_name<'a>(name: Option<&'a str>, pointer: &str) -> Result<Option<&'a str>, Error> {
    match name {
        Some(n) if n.is_empty() || n.chars().count() > MAX_NAME => Err(Error::unprocessable(
            pointer,
            format!("a name has 1 to {MAX_NAME} characters"),
        )),
        other => Ok(other),
    }
}

/// A curve or rotation track's name, `object.property` as three.js binds
/// it: an object name without three.js's reserved `[ ] . : /`, a property.
fn object_property(name: &str) -> Result<&str, Error> {
    checked_name(Some(name), "/name")?;
    let ok = name.split_once('.').is_some_and(|(object, property)| {
        !object.is_empty() && !property.is_empty() && !object.contains(['[', ']', ':', '/'])
    });
    if !ok {
        let shown: String = name.chars().take(64).collect();
        return Err(Error::unprocessable(
            "/name",
            format!(
                "a track's name is object.property as three.js binds it (ship.position, lamp.intensity), not `{shown}`"
            ),
        ));
    }
    Ok(name)
}

/// The names the answer's tracks will have (a camera's three).
fn output_names(track: &Read) -> Vec<String> {
    match track {
        Read::Curve(name, _) | Read::Rotation(name, _) => vec![name.clone()],
        Read::Camera(name, _) => ["position", "quaternion", "fov"]
            .iter()
            .map(|p| format!("{name}.{p}"))
            .collect(),
    }
}

/// Refuses a track whose name (or a camera's track names) another took.
fn unique_names(read: &[Read]) -> Result<(), Error> {
    let mut seen = std::collections::HashMap::new();
    for (i, track) in read.iter().enumerate() {
        for name in output_names(track) {
            if let Some(first) = seen.insert(name.clone(), i) {
                let shown: String = name.chars().take(64).collect();
                return Err(Error::unprocessable(
                    format!("/tracks/{i}/name"),
                    format!("track {first} is already named `{shown}`: track names are unique"),
                ));
            }
        }
    }
    Ok(())
}

/// From the earliest track start to the latest track end.
fn clock_domain(read: &[Read]) -> [f64; 2] {
    let domains = read.iter().filter_map(|track| match track {
        Read::Curve(_, plan) => Some(plan.domain()),
        Read::Rotation(_, rotation) => Some(rotation.domain()),
        Read::Camera(_, camera) => {
            let times: Vec<f64> = camera.keyframes.iter().filter_map(|k| k.t).collect();
            let first = times.iter().copied().fold(f64::INFINITY, f64::min);
            let last = times.iter().copied().fold(f64::NEG_INFINITY, f64::max);
            (first <= last).then_some([first, last])
        }
    });
    domains
        .reduce(|[a, b], [c, d]| [a.min(c), b.max(d)])
        .unwrap_or([0.0, 0.0])
}

/// The clock's spec: as given, or 24 fps.
fn clock_spec(samples: Option<Samples>) -> Result<Samples, Error> {
    match samples {
        Some(s) if s == Samples::default() => Err(Error::unprocessable(
            "/samples",
            "samples is empty: give one of fps (with optional duration), count, step or t, or leave samples out for 24 fps",
        )),
        Some(s) => Ok(s),
        None => Ok(Samples {
            fps: Some(DEFAULT_FPS),
            ..Default::default()
        }),
    }
}

/// A clock whose every time is finite: the tracks' span may be too wide
/// for f64 (keys at -1e308 and 1e308), and then so are its grid's times.
fn finite_clock(times: &[f64], [a, b]: [f64; 2]) -> Result<(), Error> {
    if times.iter().all(|t| t.is_finite()) {
        return Ok(());
    }
    Err(Error::unprocessable(
        "/samples",
        format!(
            "the tracks span [{a:?}, {b:?}], too wide for the clock's times in f64; give the clock's times (samples.t) or bring the tracks' times closer"
        ),
    ))
}

/// Given clock times must not go back: a player's times only go forward.
fn non_decreasing(times: &[f64]) -> Result<(), Error> {
    match times.windows(2).position(|w| w[1] < w[0]) {
        Some(k) => Err(Error::unprocessable(
            format!("/samples/t/{}", k + 1),
            format!(
                "the clock's times must not decrease (a player plays them in order): {:?} follows {:?}",
                times[k + 1],
                times[k]
            ),
        )),
        None => Ok(()),
    }
}

/// The clock's samples on every track, within the sample limit (413).
fn within_sample_limit(count: usize, read: &[Read], limits: &Limits) -> Result<(), Error> {
    let tracks: usize = read.iter().map(|t| output_names(t).len()).sum();
    let all = count.saturating_mul(tracks);
    if all > limits.max_samples {
        return Err(Error::too_large(
            "/samples",
            format!(
                "{count} samples on each of {tracks} tracks are {all} samples, over the limit of {}",
                limits.max_samples
            ),
        ));
    }
    Ok(())
}

/// A track read, planned on the clock (a camera's frames are planned now).
fn plan_on_clock(
    i: usize,
    track: Read,
    times: &[f64],
    limits: &Limits,
    deadline: Deadline,
) -> Result<Planned, Error> {
    Ok(match track {
        Read::Curve(name, plan) => {
            affordable(times.len(), plan.curve.as_ref())
                .map_err(|e| e.map_pointer(|_| format!("/tracks/{i}")))?;
            Planned::Curve { name, plan }
        }
        Read::Rotation(name, track) => {
            let [a, b] = track.domain();
            let outside = |&t: &f64| !(a..=b).contains(&snap_to_ends(t, a, b));
            if track.extrapolate == Extrapolate::Error && times.iter().any(outside) {
                return Err(Error::unprocessable(
                    format!("/tracks/{i}/extrapolate"),
                    format!(
                        "the clock runs outside the track's keys [{a:?}, {b:?}] and extrapolate is \"error\""
                    ),
                ));
            }
            Planned::Rotation { name, track }
        }
        Read::Camera(name, camera) => {
            let plan = CameraPlan::on_clock(*camera, times.to_vec(), limits, deadline)
                .map_err(|e| e.map_pointer(|p| in_track(i, format!("/camera{p}"))))?;
            Planned::Camera {
                name,
                plan: Box::new(plan),
            }
        }
    })
}

/// The curve tracks' evaluations together within one request's work.
fn affordable_in_all(tracks: &[Planned], count: usize) -> Result<(), Error> {
    let cost: f64 = tracks
        .iter()
        .map(|t| match t {
            Planned::Curve { plan, .. } => plan.curve.cost().max(1.0),
            _ => 1.0,
        })
        .sum();
    if count as f64 * cost <= WORK_BUDGET {
        return Ok(());
    }
    Err(Error::too_large(
        "/tracks",
        format!(
            "{count} samples of these tracks are too much work for one request (a sample of every track costs about {cost:.0} operations): sample fewer or split the tracks"
        ),
    ))
}
