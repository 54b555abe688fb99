//! The one list of every method the service serves, in the order
//! `GET /v1/methods` and the OpenAPI document list them. Adding a method is
//! its file in `src/method/` and one line here.

use super::Entry;
use super::{
    animation_curve::AnimationCurveMethod, bezier::Bezier, bspline::Bspline,
    catmull_rom::CatmullRom, composite_bezier::CompositeBezier, cubic_spline::CubicSpline,
    hermite::Hermite, kochanek_bartels::KochanekBartels, lagrange::Lagrange, linear::Linear,
    monotone_cubic::MonotoneCubic, quadratic_spline::QuadraticSpline, step::Step,
};

/// Every method.
pub static METHODS: &[&dyn Entry] = &[
    &Step,
    &Linear,
    &Lagrange,
    &Hermite,
    &QuadraticSpline,
    &CubicSpline,
    &MonotoneCubic,
    &CatmullRom,
    &KochanekBartels,
    &Bezier,
    &CompositeBezier,
    &Bspline,
    &AnimationCurveMethod,
];
