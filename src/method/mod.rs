//! Interpolation methods, one file each, behind one small trait.
//!
//! A method file holds everything the service knows of its method: its name,
//! its params type (the single definition: serde reads it, `schemars`
//! derives its JSON Schema from it, its `Default` is the defaults), its key
//! rule (how many keys, which key fields it reads), its validation with
//! pointers, and how it builds its [`Curve`](crate::curve::Curve) from
//! `crate::curve`. The maths stays in `crate::curve`, free of HTTP.
//!
//! [`registry::METHODS`] is the only list of every method: dispatch
//! ([`find`]), the `/v1/methods` catalogue (`crate::compute::catalogue`) and the OpenAPI document's method
//! schemas all come from it. To add a method, write its file and add one line
//! there.

pub mod keys;
mod param_errors;
pub mod registry;

mod animation_curve;
mod bezier;
mod bspline;
pub mod catmull_rom;
mod composite_bezier;
mod cubic_spline;
mod hermite;
mod kochanek_bartels;
mod lagrange;
mod linear;
mod monotone_cubic;
mod quadratic_spline;
mod step;

use schemars::{JsonSchema, Schema, SchemaGenerator};
use serde::Serialize;
use serde::de::DeserializeOwned;

use crate::api::{Keyframe, RawParams, parse};
use crate::curve::sampling::Extrapolate;
use crate::curve::{Curve, Point};
use crate::error::Error;
use crate::limits::Limits;

pub use keys::Keys;
pub use registry::METHODS;

/// Whether a method passes through its keys or is shaped by control points.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Kind {
    /// Through every key, at its time.
    Interpolating,
    /// Control points without times; the curve spans a parameter domain.
    Approximating,
}

/// A method's nominal polynomial degree on each segment.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Degree {
    /// The same for every curve.
    Fixed(usize),
    /// The number of keys minus one (one polynomial through all of them).
    KeysMinusOne,
    /// The value of this param.
    Param(&'static str),
    /// By the `timing` param (with `alpha`): `keys` or `smooth`.
    Timed { keys: usize, smooth: usize },
}

impl Serialize for Degree {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeMap;
        match *self {
            Degree::Fixed(n) => s.serialize_u64(n as u64),
            Degree::KeysMinusOne => {
                let mut m = s.serialize_map(Some(1))?;
                m.serialize_entry("keys_minus", &1)?;
                m.end()
            }
            Degree::Param(name) => {
                let mut m = s.serialize_map(Some(1))?;
                m.serialize_entry("param", name)?;
                m.end()
            }
            Degree::Timed { keys, smooth } => {
                let mut m = s.serialize_map(Some(2))?;
                m.serialize_entry("param", "timing")?;
                m.serialize_entry(
                    "values",
                    &serde_json::json!({"keys": keys, "smooth": smooth}),
                )?;
                m.end()
            }
        }
    }
}

/// What the catalogue says of a method besides its params.
#[derive(Debug, Clone, Copy)]
pub struct About {
    pub kind: Kind,
    pub continuity: &'static str,
    pub degree: Degree,
    pub description: &'static str,
    /// The least number of keys as a formula over the params (`"2"`,
    /// `"degree + 1"`), with the closed form's where it differs.
    pub min_keys_rule: &'static str,
}

/// How many keys a method needs and which optional key fields it reads
/// (any other present field is a 422).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct KeyRule {
    /// Interpolating methods need `t` on every key; control points refuse it.
    pub timed: bool,
    /// The optional key fields the method reads (see `Keyframe::optional_fields`).
    pub reads: &'static [&'static str],
    /// Every key must carry a tangent (hermite).
    pub needs_tangents: bool,
    pub min: usize,
    pub max: Option<usize>,
    /// Why `min` is what it is, when it depends on the params.
    pub why_min: Option<String>,
}

impl KeyRule {
    /// Timed keys with values only, at least `min` of them.
    pub fn timed(min: usize) -> Self {
        Self {
            timed: true,
            reads: &[],
            needs_tangents: false,
            min,
            max: None,
            why_min: None,
        }
    }

    /// Control points (values only, no times), at least `min` of them.
    pub fn control_points(min: usize) -> Self {
        Self {
            timed: false,
            ..Self::timed(min)
        }
    }

    /// This rule, reading these optional key fields too.
    pub fn reading(self, reads: &'static [&'static str]) -> Self {
        Self { reads, ..self }
    }

    /// This rule with at most `max` keys.
    pub fn at_most(self, max: usize) -> Self {
        Self {
            max: Some(max),
            ..self
        }
    }
}

/// What a method builds from, besides its params: the validated keys and
/// the context of the request.
#[derive(Debug)]
pub struct Input<'a> {
    /// The keyframes as they arrived (for the optional fields).
    pub keyframes: &'a [Keyframe],
    pub keys: Keys,
    /// The parameter range of a control-point curve when its params give
    /// none (a camera path spans its keys' times); else [0, 1].
    pub default_domain: Option<[f64; 2]>,
    /// How the curve will be sampled beyond its keys (`animation_curve`
    /// flattens its end handles unless it extends, as Blender does).
    pub extrapolate: Extrapolate,
}

impl Input<'_> {
    /// The key times (empty for control points).
    pub fn times(&self) -> &[f64] {
        &self.keys.times
    }

    /// The key values.
    pub fn values(&self) -> &[Point] {
        &self.keys.values
    }

    /// The keys' dimension.
    pub fn dim(&self) -> usize {
        self.keys.dim
    }

    /// `params.domain` if given (checked), else the default domain.
    pub fn domain(&self, given: Option<[f64; 2]>) -> Result<[f64; 2], Error> {
        match given {
            None => Ok(self.default_domain.unwrap_or([0.0, 1.0])),
            Some([a, b]) if a < b && (b - a).is_finite() => Ok([a, b]),
            Some([a, b]) => Err(Error::unprocessable(
                "/params/domain",
                format!("domain must be [a, b] with a < b, got [{a:?}, {b:?}]"),
            )),
        }
    }
}

/// A curve built from a request, with what its method reports besides.
pub struct Built {
    pub curve: Box<dyn Curve>,
    /// `composite_bezier`: continuity at each interior key.
    pub continuity: Option<Vec<&'static str>>,
    /// Rational (weighted B-spline): its pieces are not polynomials.
    pub rational: bool,
}

impl Built {
    /// A curve with nothing else to report.
    pub fn plain(curve: impl Curve + 'static) -> Self {
        Self {
            curve: Box::new(curve),
            continuity: None,
            rational: false,
        }
    }
}

/// Params of a method that takes none: only `{}` is accepted.
#[derive(Debug, Clone, Copy, Default, serde::Deserialize, Serialize, JsonSchema)]
#[serde(deny_unknown_fields)]
// `properties` written out, empty, so that a client reads
// `params.properties` of every method alike.
#[schemars(extend("properties" = {}))]
pub struct NoParams {}

/// One interpolation method.
pub trait Method: Sync + 'static {
    /// The name on the wire.
    const NAME: &'static str;
    /// What the catalogue says of it.
    const ABOUT: About;
    /// Its `params`: serde for the wire, JSON Schema derived, defaults from `Default`.
    type Params: DeserializeOwned + Serialize + JsonSchema + Default;

    /// The keys it needs with these params; params the rule depends on are
    /// checked here (422 with a pointer).
    fn keys(params: &Self::Params) -> Result<KeyRule, Error>;

    /// Checks the rest of the params against the keys and builds the curve.
    fn build(params: Self::Params, input: &Input) -> Result<Built, Error>;

    /// How `/v1/fit` fits its keys; `None`: it does not.
    const FITTING: Option<Fitting> = None;
}

/// How `/v1/fit` chooses a method's keys among the points
/// ([`crate::curve::fit`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Fitting {
    /// Straight segments between chosen points: the fewest, by a shortest
    /// path where that is affordable (`linear`).
    Polyline,
    /// The method's own curve through chosen points (`cubic_spline`,
    /// `catmull_rom`).
    Through,
    /// A cubic Hermite through chosen points with the least-squares C1
    /// tangents at time, G1 ones (Schneider's) by distance (`hermite`).
    Tangents,
    /// Cubic Bezier pieces through chosen points, each key's two handles
    /// its own: each segment fitted alone at time (the handles at thirds
    /// of its time, so a Hermite piece with its own end tangents), G1 as
    /// [`Fitting::Tangents`] by distance (`composite_bezier`).
    Handles,
    /// Control points by least squares on knots at chosen points'
    /// times (`bspline`).
    ControlPoints,
    /// Bezier segments in (t, value) with free handles, each fitted alone
    /// between chosen points (`animation_curve`).
    FreeHandles,
}

impl Fitting {
    /// Whether each fitted key has tangents (or handles) of its own, which
    /// `corners` break.
    pub fn has_key_tangents(self) -> bool {
        matches!(self, Self::Tangents | Self::Handles | Self::FreeHandles)
    }
}

/// What the request gives a method to build from.
#[derive(Debug, Clone, Copy)]
pub struct Context<'a> {
    pub limits: &'a Limits,
    /// See [`Input::default_domain`].
    pub default_domain: Option<[f64; 2]>,
    /// See [`Input::extrapolate`].
    pub extrapolate: Extrapolate,
}

/// A [`Method`] as the registry holds it (object-safe).
pub trait Entry: Sync {
    fn name(&self) -> &'static str;
    fn about(&self) -> About;
    /// The key rule with the default params.
    fn default_rule(&self) -> KeyRule;
    /// How `/v1/fit` fits its keys, if it does.
    fn fitting(&self) -> Option<Fitting>;
    /// The key rule with these params.
    fn rule(&self, params: Option<&RawParams>) -> Result<KeyRule, Error>;
    /// The JSON Schema of its params, every subschema inline.
    fn params_schema(&self) -> serde_json::Value;
    /// Registers the schema of its params with `generator` (named as its
    /// type) and returns the reference to it.
    fn params_schema_ref(&self, generator: &mut SchemaGenerator) -> Schema;
    /// Parses the params, validates the keys and builds the curve.
    fn build(
        &self,
        params: Option<&RawParams>,
        keyframes: &[Keyframe],
        context: Context,
    ) -> Result<Built, Error>;
}

/// Parses `method`'s `params` (absent: the defaults), reporting under
/// `/params`.
fn params<T: DeserializeOwned + Default + JsonSchema>(
    raw: Option<&RawParams>,
    method: &str,
) -> Result<T, Error> {
    let Some(raw) = raw else {
        return Ok(T::default());
    };
    let text = raw.0.get();
    parse::from_raw(text, "/params").map_err(|e| match e {
        // serde's words for a field of a struct without fields.
        Error::Schema { detail, pointer } if detail.contains(", there are no fields") => {
            Error::Schema {
                detail: format!("{method} takes no params; remove params"),
                pointer,
            }
        }
        other => param_errors::explained(other, text, &crate::schema::inline::<T>()),
    })
}

impl<M: Method> Entry for M {
    fn name(&self) -> &'static str {
        M::NAME
    }

    fn about(&self) -> About {
        M::ABOUT
    }

    fn fitting(&self) -> Option<Fitting> {
        M::FITTING
    }

    fn default_rule(&self) -> KeyRule {
        M::keys(&M::Params::default()).expect("the default params are valid")
    }

    fn rule(&self, raw: Option<&RawParams>) -> Result<KeyRule, Error> {
        M::keys(&params::<M::Params>(raw, M::NAME)?)
    }

    fn params_schema(&self) -> serde_json::Value {
        crate::schema::inline::<M::Params>()
    }

    fn params_schema_ref(&self, generator: &mut SchemaGenerator) -> Schema {
        generator.subschema_for::<M::Params>()
    }

    fn build(
        &self,
        raw: Option<&RawParams>,
        keyframes: &[Keyframe],
        context: Context,
    ) -> Result<Built, Error> {
        let params: M::Params = params(raw, M::NAME)?;
        let rule = M::keys(&params)?;
        let keys = keys::validate(keyframes, context.limits, M::NAME, &rule)?;
        let input = Input {
            keyframes,
            keys,
            default_domain: context.default_domain,
            extrapolate: context.extrapolate,
        };
        M::build(params, &input)
    }
}

/// Longest method name echoed back in an error.
const ECHO_LIMIT: usize = 64;

/// The method called `name`; an unknown name is a 400 at `pointer`.
pub fn find(name: &str, pointer: &str) -> Result<&'static dyn Entry, Error> {
    METHODS
        .iter()
        .copied()
        .find(|m| m.name() == name)
        .ok_or_else(|| {
            let shown: String = name.chars().take(ECHO_LIMIT).collect();
            let cut = if shown.len() < name.len() { "…" } else { "" };
            Error::schema(
                pointer,
                format!(
                    "unknown method \"{shown}{cut}\"; the methods are {}",
                    METHODS
                        .iter()
                        .map(|m| m.name())
                        .collect::<Vec<_>>()
                        .join(", ")
                ),
            )
        })
}

/// A number in [0, 1].
pub(crate) fn unit_interval(x: f64, pointer: &str) -> Result<(), Error> {
    if (0.0..=1.0).contains(&x) {
        Ok(())
    } else {
        Err(Error::unprocessable(
            pointer,
            format!("must be in [0, 1], got {x:?}"),
        ))
    }
}

/// A number in [-1, 1].
pub(crate) fn signed_unit(x: f64, pointer: &str) -> Result<(), Error> {
    if (-1.0..=1.0).contains(&x) {
        Ok(())
    } else {
        Err(Error::unprocessable(
            pointer,
            format!("must be in [-1, 1], got {x:?}"),
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_are_unique_and_found() {
        for (i, m) in METHODS.iter().enumerate() {
            assert_eq!(find(m.name(), "/method").map(|f| f.name()), Ok(m.name()));
            assert!(METHODS[..i].iter().all(|o| o.name() != m.name()));
        }
        let e = find("spline9", "/method").err().unwrap();
        assert_eq!((e.status(), e.pointer()), (400, Some("/method")));
        // A long unknown name is cut in the message.
        let e = find(&"x".repeat(10_000), "/method").err().unwrap();
        assert!(e.detail().len() < 400, "{}", e.detail());
    }
}
