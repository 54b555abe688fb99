//! `/v1/coefficients`: a curve's polynomial pieces, in the power or the
//! Bernstein basis, as `/v1/sample` draws the curve by default.

use super::build;
use crate::api::{Basis, CoefficientsRequest, Jump, SegmentOut, Warning};
use crate::curve::sampling::Extrapolate;
use crate::curve::{Curve, Order, SegmentForm, Variable};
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
    pub warnings: Vec<Warning>,
    pub extrapolate: Extrapolate,
    pub jumps: Vec<Jump>,
    pub end_slopes: Option<[Vec<f64>; 2]>,
}

/// Digits beyond which a segment's coefficients are reported as
/// ill-conditioned in their variable: half of f64's sixteen.
const DIGITS_WARNED: f64 = 8.0;

/// The curve's largest value per dimension, at the ends of its segments:
/// the size digits are lost against.
fn value_scale(curve: &dyn Curve) -> Vec<f64> {
    let breaks = curve.breaks();
    let mut scale = vec![0.0f64; curve.dimension()];
    for (i, &t) in breaks.iter().enumerate() {
        let segment = i.min(curve.segment_count() - 1);
        let v = curve.evaluate(segment, t, Order::Value).value;
        for (s, v) in scale.iter_mut().zip(v) {
            *s = s.max(v.abs());
        }
    }
    scale
}

/// [`SegmentOut::digits_lost`] of one segment's coefficients (lowest power
/// first, or control values) over `[t0, t1]` in `variable`.
fn digits_lost(
    coefficients: &[Vec<f64>],
    bernstein: bool,
    variable: Variable,
    [t0, t1]: [f64; 2],
    scale: &[f64],
) -> f64 {
    let reach = match variable {
        Variable::Local => 1.0,
        Variable::Shifted => t1 - t0,
        Variable::Global => t0.abs().max(t1.abs()),
    };
    let worst = coefficients
        .iter()
        .zip(scale)
        .filter(|(_, s)| **s > 0.0)
        .map(|(c, s)| {
            let terms = if bernstein {
                c.iter().fold(0.0f64, |m, x| m.max(x.abs())).log10()
            } else {
                log10_terms(c, reach)
            };
            terms - s.log10()
        })
        .fold(0.0f64, f64::max);
    (worst * 10.0).round() / 10.0
}

/// `log10(sum_k |c_k| x^k)` (lowest power first) for `x >= 0`, in logarithms
/// where the sum itself overflows.
fn log10_terms(c: &[f64], x: f64) -> f64 {
    let plain = c.iter().rev().fold(0.0f64, |sum, c| sum * x + c.abs());
    if plain.is_finite() {
        return plain.log10();
    }
    let logs: Vec<f64> = c
        .iter()
        .enumerate()
        .filter(|(_, c)| **c != 0.0)
        .map(|(k, c)| c.abs().log10() + k as f64 * x.log10())
        .collect();
    let top = logs.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    top + logs
        .iter()
        .map(|l| 10f64.powf(l - top))
        .sum::<f64>()
        .log10()
}

/// The [`Jump`]s at the breaks the interval rule gives segment `segment`
/// (its start, and the end for the last): where the curve's value is not
/// the piece's. Only a constant piece can differ, and its value is exact, so
/// the comparison is exact. `coefficients` are lowest power first (a
/// constant: all but the first 0), or control values (`bernstein`: all
/// equal).
fn jumps_of(
    curve: &dyn Curve,
    segment: usize,
    coefficients: &[Vec<f64>],
    bernstein: bool,
    out: &mut Vec<Jump>,
) {
    let constant = coefficients.iter().all(|c| {
        if bernstein {
            c.iter().all(|&x| x == c[0])
        } else {
            c[1..].iter().all(|&x| x == 0.0)
        }
    });
    if !constant {
        return;
    }
    let breaks = curve.breaks();
    let last = segment + 1 == curve.segment_count();
    let ends = if last {
        &breaks[segment..]
    } else {
        &breaks[segment..=segment]
    };
    let dim = curve.dimension();
    for &t in ends {
        let value = curve.evaluate(segment, t, Order::Value).value;
        if (0..dim).any(|d| value[d] != coefficients[d][0]) {
            out.push(Jump {
                t,
                value: value[..dim].to_vec(),
            });
        }
    }
}

/// The warning for the segments that lose more than [`DIGITS_WARNED`].
fn ill_conditioned(segments: &[SegmentOut], variable: Variable) -> Vec<Warning> {
    let lossy: Vec<usize> = (0..segments.len())
        .filter(|&i| segments[i].digits_lost > DIGITS_WARNED)
        .collect();
    let Some(&worst) = lossy
        .iter()
        .max_by(|&&a, &&b| segments[a].digits_lost.total_cmp(&segments[b].digits_lost))
    else {
        return Vec::new();
    };
    let (name, instead) = match variable {
        Variable::Global => (
            "t",
            "ask for variable \"shifted\" (t - t0 of each segment) or \"local\"",
        ),
        Variable::Shifted => ("t - t0", "ask for variable \"local\""),
        Variable::Local => ("u", "ask for basis \"bernstein\""),
    };
    vec![Warning {
        code: "ill_conditioned_variable",
        detail: format!(
            "evaluating {} of {} segments in {name} loses more than {DIGITS_WARNED} of f64's 16 digits (segment {worst} the most: {} digits); {instead}",
            lossy.len(),
            segments.len(),
            segments[worst].digits_lost
        ),
        segments: lossy,
    }]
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
    let (method, built, _) = build(req.curve(), limits, None, req.extrapolate)?;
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
    let scale = value_scale(curve.as_ref());
    let mut segments = Vec::with_capacity(curve.segment_count());
    let mut jumps = Vec::new();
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
            curve.reported_bernstein(i)
        } else {
            curve.polynomial(i, variable)
        };
        let finite = |c: &[Vec<f64>]| c.iter().flatten().all(|c| c.is_finite());
        if !finite(&coefficients) || !times.as_deref().is_none_or(finite) {
            return Err(Error::unprocessable(
                "/keyframes",
                format!(
                    "the coefficients of segment {i} cannot be written in f64: they pass its range (the inputs are too large), or, for lagrange, the keys' times span too many orders of magnitude (beyond 2^192 of their finest spacing) to be computed exactly"
                ),
            ));
        }
        jumps_of(curve.as_ref(), i, &coefficients, bernstein, &mut jumps);
        let interval = [breaks[i], breaks[i + 1]];
        let digits_lost = digits_lost(&coefficients, bernstein, variable, interval, &scale);
        if !bernstein {
            coefficients.iter_mut().for_each(|c| c.reverse());
        }
        segments.push(SegmentOut {
            interval,
            degree: curve.segment_degree(i),
            coefficients,
            times,
            digits_lost,
        });
    }
    Ok(Coefficients {
        method,
        dimension: curve.dimension(),
        variable,
        bernstein,
        // Control points are the best-conditioned form there is: nothing
        // to ask for instead.
        warnings: if bernstein {
            Vec::new()
        } else {
            ill_conditioned(&segments, variable)
        },
        segments,
        continuity,
        extrapolate: req.extrapolate,
        jumps,
        end_slopes: match req.extrapolate {
            Extrapolate::Extend => curve
                .linear_ends()
                .map(|ends| ends.map(|s| s[..curve.dimension()].to_vec())),
            _ => None,
        },
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn terms_in_logarithms_where_their_sum_overflows() {
        assert_eq!(log10_terms(&[1.0, -1.0, 0.0, 1.0], 1.0), 3f64.log10());
        let got = log10_terms(&[0.0, 1.7e308, -1.7e308], 1.0);
        let want = 1.7e308f64.log10() + 2f64.log10();
        assert!((got - want).abs() < 1e-12, "{got} vs {want}");
        // x^k beyond f64: 1e300 x^2 at x = 1e9 is 1e318.
        assert!((log10_terms(&[0.0, 0.0, 1e300], 1e9) - 318.0).abs() < 1e-12);
    }
}
