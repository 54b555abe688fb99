//! The endpoints, served without HTTP: each checks its request, plans the
//! work and writes what only it writes, in a module of its own (`sample`,
//! `camera`, `coefficients`, `query`, `easing`, `catalogue`). What several
//! share is here: building a request's curve (`build`), its transform,
//! and the glTF document. Every failure is an [`Error`] with a pointer.

pub mod camera;
pub mod catalogue;
pub mod clip;
pub mod coefficients;
pub mod easing;
pub mod fit;
pub mod gltf;
pub mod query;
pub mod sample;
pub mod transform;

use crate::api::{CurveSpec, SampleRequest};
use crate::curve::sampling::{Extrapolate, SampleSet};
use crate::curve::transform::{Affine, Transformed};
use crate::error::Error;
use crate::limits::{Deadline, Limits};
use crate::method::{self, Built, Context};
pub use coefficients::{Coefficients, coefficients};
pub use sample::SamplePlan;

/// The sample count when the request gives no `samples`.
pub const DEFAULT_COUNT: u64 = 100;
/// The frame rate when `samples` has a `duration` but no `fps`.
pub const DEFAULT_FPS: f64 = 24.0;

/// A sampled curve, ready to be written in any representation.
#[derive(Debug)]
pub struct Sampled {
    pub method: &'static str,
    pub domain: [f64; 2],
    pub samples: SampleSet,
    pub continuity: Option<Vec<&'static str>>,
    /// The curve's length, when arc length was asked for (the per-sample
    /// distances are `samples.arc_length`).
    pub arc_length: Option<f64>,
}

/// Key `k`'s time `t` appended to `times`, the keys' so far: it must be
/// given (`whose` keys need one) and after the one before.
pub(crate) fn push_key_time(
    times: &mut Vec<f64>,
    t: Option<f64>,
    k: usize,
    whose: &str,
) -> Result<(), Error> {
    let pointer = || format!("/keyframes/{k}/t");
    let t =
        t.ok_or_else(|| Error::unprocessable(pointer(), format!("every {whose} needs a time t")))?;
    if let Some(&prev) = times.last().filter(|&&p| t <= p) {
        return Err(Error::unprocessable(
            pointer(),
            format!("times must be strictly increasing: {t:?} follows {prev:?}"),
        ));
    }
    times.push(t);
    Ok(())
}

/// Builds the curve `spec` describes and applies its transform (returned
/// too). `default_domain` is the parameter range of control points whose
/// params give none (default [0, 1]); `extrapolate` is how the curve will be
/// sampled beyond its keys (a method may shape its ends by it).
fn build(
    spec: CurveSpec,
    limits: &Limits,
    default_domain: Option<[f64; 2]>,
    extrapolate: Extrapolate,
) -> Result<(&'static str, Built, Option<Affine>), Error> {
    let method = method::find(spec.method, "/method")?;
    let context = Context {
        limits,
        default_domain,
        extrapolate,
    };
    let mut built = method.build(spec.params, spec.keyframes, context)?;
    let map = match spec.transform {
        Some(spec) => {
            let map = transform::affine(spec, built.curve.dimension())?;
            built.curve = Box::new(Transformed::new(built.curve, map));
            Some(map)
        }
        None => None,
    };
    Ok((method.name(), built, map))
}

/// A parse error of a curve request in its method's terms: a keyframe
/// field no method knows (serde lists every method's) is named against the
/// fields the request's own method reads.
pub fn in_the_methods_terms(error: Error, body: &[u8]) -> Error {
    let Error::Schema {
        detail,
        pointer: Some(pointer),
    } = &error
    else {
        return error;
    };
    let field = match pointer.strip_prefix("/keyframes/").map(|p| p.split('/')) {
        Some(mut tokens) => match (tokens.next(), tokens.next(), tokens.next()) {
            (Some(_), Some(field), None) => field,
            _ => return error,
        },
        None => return error,
    };
    let method = crate::api::position::value_text(body, &["method"])
        .and_then(|text| serde_json::from_slice::<String>(text).ok())
        .and_then(|name| method::find(&name, "/method").ok());
    let (Some(method), true) = (method, detail.starts_with("unknown field `")) else {
        return error;
    };
    let rule = method.default_rule();
    let fields: Vec<String> = (rule.timed.then_some("t").into_iter())
        .chain(["value"])
        .chain(rule.reads.iter().copied())
        .map(|f| format!("`{f}`"))
        .collect();
    let shown: String = field.chars().take(64).collect();
    // Where serde found it, in the body's lines and columns.
    let at = detail.rsplit_once(" at line ").map(|(_, at)| at);
    let at = at.map(|at| format!(" at line {at}")).unwrap_or_default();
    Error::schema(
        pointer.clone(),
        format!(
            "unknown field `{shown}`: {} keyframes have {}{at}",
            method.name(),
            fields.join(", ")
        ),
    )
}

/// Serves `/v1/sample` in one go.
pub fn sample(req: SampleRequest, limits: &Limits, deadline: Deadline) -> Result<Sampled, Error> {
    SamplePlan::new(req, limits, deadline)?.run()
}
