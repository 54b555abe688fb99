//! `/v1/coefficients`: a curve's polynomial pieces, in the power or the
//! Bernstein basis, as `/v1/sample` draws the curve by default.

use super::build;
use crate::api::{Basis, CoefficientsRequest, SegmentOut};
use crate::curve::sampling::Extrapolate;
use crate::curve::{SegmentForm, Variable};
use crate::error::Error;
use crate::limits::Limits;
use crate::method::Built;

/// A curve's pieces, as `/v1/coefficients` reports them.
#[derive(Debug)]
pub struct Coefficients {
    pub method: &'static str,
    pub dimension: usize,
    pub variable: Variable,
    pub bernstein: bool,
    pub segments: Vec<SegmentOut>,
    pub continuity: Option<Vec<&'static str>>,
}

/// Serves `/v1/coefficients`.
pub fn coefficients(req: CoefficientsRequest, limits: &Limits) -> Result<Coefficients, Error> {
    let bernstein = req.basis == Basis::Bernstein;
    if bernstein && req.variable != Variable::Local {
        return Err(Error::unprocessable(
            "/variable",
            "the bernstein basis is defined in the local variable only",
        ));
    }
    // Coefficients describe the curve as `/v1/sample` draws it by default.
    let (method, built, _) = build(req.curve(), limits, None, Extrapolate::default())?;
    let Built {
        curve,
        continuity,
        rational,
    } = built;
    if rational {
        return Err(Error::unprocessable(
            "/params/weights",
            "a weighted (NURBS) curve is rational: its pieces are not polynomials; sample it instead",
        ));
    }
    let variable = req.variable;
    let breaks = curve.breaks();
    let mut segments = Vec::with_capacity(curve.segment_count());
    for i in 0..curve.segment_count() {
        let mut times = None;
        match curve.form(i) {
            SegmentForm::Polynomial => {}
            SegmentForm::TimeValueBezier(_) if !bernstein => {
                return Err(Error::unprocessable(
                    "/basis",
                    format!(
                        "segment {i} is a cubic Bezier in (time, value), not a polynomial in t: ask basis \"bernstein\" for its control points (times and values)"
                    ),
                ));
            }
            SegmentForm::TimeValueBezier(x) => {
                times = Some(x.iter().map(|x| x.to_vec()).collect::<Vec<_>>());
            }
            SegmentForm::Other(why) => {
                return Err(Error::unprocessable(
                    format!("/keyframes/{i}"),
                    format!("segment {i} {why}"),
                ));
            }
        }
        let mut coefficients = if bernstein {
            curve.bernstein(i)
        } else {
            curve.polynomial(i, variable)
        };
        let finite = |c: &[Vec<f64>]| c.iter().flatten().all(|c| c.is_finite());
        if !finite(&coefficients) || !times.as_deref().is_none_or(finite) {
            return Err(Error::unprocessable(
                "/keyframes",
                format!(
                    "the coefficients of segment {i} are not finite in f64: the inputs are too large"
                ),
            ));
        }
        if !bernstein {
            coefficients.iter_mut().for_each(|c| c.reverse());
        }
        segments.push(SegmentOut {
            interval: [breaks[i], breaks[i + 1]],
            degree: curve.segment_degree(i),
            coefficients,
            times,
        });
    }
    Ok(Coefficients {
        method,
        dimension: curve.dimension(),
        variable,
        bernstein,
        segments,
        continuity,
    })
}
