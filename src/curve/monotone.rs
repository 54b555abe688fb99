//! Shape-preserving C1 cubics: Hermite cubics whose knot slopes come from
//! the secants by a local rule. With secants `m_k` and spacings `h_k`:
//!
//! - `Pchip`: scipy's `PchipInterpolator` (Fritsch & Butland 1984): 0 where
//!   the secants change sign or vanish, else the weighted harmonic mean
//!   `(w1 + w2) / (w1 / m_{k-1} + w2 / m_k)`, `w1 = 2h_k + h_{k-1}`,
//!   `w2 = h_k + 2h_{k-1}`; the ends by the one-sided three-point rule
//!   made shape-preserving (Moler, "Numerical Computing with MATLAB", pchiptx).
//! - `FritschCarlson`: Fritsch & Carlson (1980): the mean of the secants
//!   (0 at a sign change), the end secants at the ends, then per segment the
//!   slopes scaled back into the circle `alpha^2 + beta^2 <= 9`.
//! - `Steffen`: Steffen (1990), eqs. 11 and 26-27: `(sign(m_{k-1}) +
//!   sign(m_k)) min(|m_{k-1}|, |m_k|, |p_k| / 2)`, `p_k` the slope of the
//!   parabola through the three keys.
//! - `Akima`, `Makima`: scipy's `Akima1DInterpolator` with method "akima" /
//!   "makima" (two extrapolated secants at each end; weights `|m_{k+1} - m_k|`,
//!   plus `|m_{k+1} + m_k| / 2` for makima).
//!
//! Two keys give the straight line for every variant.

use super::hermite::{column, from_slopes, gather, secants};
use super::{PiecewisePolynomial, Point};

/// Which rule picks the slopes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[derive(serde::Deserialize, serde::Serialize, schemars::JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum MonotoneVariant {
    /// scipy's PchipInterpolator (Fritsch–Butland 1984 weighted harmonic mean, one-sided shape-preserving ends).
    #[default]
    Pchip,
    /// Fritsch–Carlson (1980).
    FritschCarlson,
    /// Steffen (1990).
    Steffen,
    /// scipy's Akima1DInterpolator (may overshoot slightly).
    Akima,
    /// scipy's Akima1DInterpolator with method "makima" (may overshoot slightly).
    Makima,
}

/// The monotone (or Akima) cubic through the keys (at least two).
pub fn monotone_cubic(
    times: &[f64],
    values: &[Point],
    dim: usize,
    variant: MonotoneVariant,
) -> PiecewisePolynomial {
    let columns: Vec<Vec<f64>> = (0..dim).map(|d| column(values, d)).collect();
    let slopes: Vec<Vec<f64>> = match variant {
        MonotoneVariant::Akima | MonotoneVariant::Makima => {
            akima_slopes(times, &columns, variant == MonotoneVariant::Makima)
        }
        _ => columns
            .iter()
            .map(|y| {
                let (h, m) = secants(times, y);
                if m.len() == 1 {
                    return vec![m[0]; 2];
                }
                match variant {
                    MonotoneVariant::Pchip => pchip_slopes(&h, &m),
                    MonotoneVariant::FritschCarlson => fritsch_carlson_slopes(&m),
                    _ => steffen_slopes(&h, &m),
                }
            })
            .collect(),
    };
    from_slopes(times, values, &gather(&slopes), dim)
}

/// numpy's `sign`: -1, 0 or 1.
fn sign(x: f64) -> f64 {
    if x > 0.0 {
        1.0
    } else if x < 0.0 {
        -1.0
    } else {
        0.0
    }
}

fn pchip_slopes(h: &[f64], m: &[f64]) -> Vec<f64> {
    let n = m.len() + 1;
    let mut d = vec![0.0; n];
    for k in 1..n - 1 {
        let (m0, m1) = (m[k - 1], m[k]);
        if sign(m0) != sign(m1) || m0 == 0.0 || m1 == 0.0 {
            continue;
        }
        let w1 = 2.0 * h[k] + h[k - 1];
        let w2 = h[k] + 2.0 * h[k - 1];
        d[k] = 1.0 / ((w1 / m0 + w2 / m1) / (w1 + w2));
    }
    d[0] = pchip_end(h[0], h[1], m[0], m[1]);
    d[n - 1] = pchip_end(h[n - 2], h[n - 3], m[n - 2], m[n - 3]);
    d
}

/// scipy's `PchipInterpolator._edge_case`.
fn pchip_end(h0: f64, h1: f64, m0: f64, m1: f64) -> f64 {
    let d = ((2.0 * h0 + h1) * m0 - h0 * m1) / (h0 + h1);
    if sign(d) != sign(m0) {
        0.0
    } else if sign(m0) != sign(m1) && d.abs() > 3.0 * m0.abs() {
        3.0 * m0
    } else {
        d
    }
}

fn fritsch_carlson_slopes(m: &[f64]) -> Vec<f64> {
    let n = m.len() + 1;
    let mut d = vec![0.0; n];
    d[0] = m[0];
    d[n - 1] = m[n - 2];
    for k in 1..n - 1 {
        d[k] = if m[k - 1] * m[k] <= 0.0 {
            0.0
        } else {
            0.5 * (m[k - 1] + m[k])
        };
    }
    for k in 0..n - 1 {
        if m[k] == 0.0 {
            d[k] = 0.0;
            d[k + 1] = 0.0;
            continue;
        }
        let alpha = d[k] / m[k];
        let beta = d[k + 1] / m[k];
        let r = alpha.hypot(beta);
        if r > 3.0 {
            let tau = 3.0 / r;
            d[k] = tau * alpha * m[k];
            d[k + 1] = tau * beta * m[k];
        }
    }
    d
}

fn steffen_slopes(h: &[f64], m: &[f64]) -> Vec<f64> {
    let n = m.len() + 1;
    let mut d = vec![0.0; n];
    for k in 1..n - 1 {
        let p = (m[k - 1] * h[k] + m[k] * h[k - 1]) / (h[k - 1] + h[k]);
        d[k] = (sign(m[k - 1]) + sign(m[k])) * m[k - 1].abs().min(m[k].abs()).min(0.5 * p.abs());
    }
    let end = |h0: f64, h1: f64, m0: f64, m1: f64| {
        let p = m0 * (1.0 + h0 / (h0 + h1)) - m1 * h0 / (h0 + h1);
        if p * m0 <= 0.0 {
            0.0
        } else if p.abs() > 2.0 * m0.abs() {
            2.0 * m0
        } else {
            p
        }
    };
    d[0] = end(h[0], h[1], m[0], m[1]);
    d[n - 1] = end(h[n - 2], h[n - 3], m[n - 2], m[n - 3]);
    d
}

/// scipy's Akima1DInterpolator slopes; like scipy, the cut-off below which a
/// knot's weights count as zero is relative to the largest weight over all
/// knots and dimensions.
fn akima_slopes(x: &[f64], columns: &[Vec<f64>], modified: bool) -> Vec<Vec<f64>> {
    let n = x.len();
    if n == 2 {
        return columns
            .iter()
            .map(|y| vec![(y[1] - y[0]) / (x[1] - x[0]); 2])
            .collect();
    }
    // Per dimension: extended secants m[0..n+3], and weights f1, f2 per knot.
    let mut per_dim = Vec::with_capacity(columns.len());
    let mut max_f12 = f64::NEG_INFINITY;
    for y in columns {
        let (_, secant) = secants(x, y);
        let mut m = vec![0.0; n + 3];
        m[2..n + 1].copy_from_slice(&secant);
        m[1] = 2.0 * m[2] - m[3];
        m[0] = 2.0 * m[1] - m[2];
        m[n + 1] = 2.0 * m[n] - m[n - 1];
        m[n + 2] = 2.0 * m[n + 1] - m[n];
        let weight = |j: usize| {
            let dm = (m[j + 1] - m[j]).abs();
            if modified {
                dm + 0.5 * (m[j + 1] + m[j]).abs()
            } else {
                dm
            }
        };
        let f1: Vec<f64> = (0..n).map(|k| weight(k + 2)).collect();
        let f2: Vec<f64> = (0..n).map(weight).collect();
        for k in 0..n {
            max_f12 = max_f12.max(f1[k] + f2[k]);
        }
        per_dim.push((m, f1, f2));
    }
    let cutoff = 1e-9 * max_f12;
    per_dim
        .into_iter()
        .map(|(m, f1, f2)| {
            (0..n)
                .map(|k| {
                    let f12 = f1[k] + f2[k];
                    if f12 > cutoff {
                        m[k + 1] + f2[k] / f12 * (m[k + 2] - m[k + 1])
                    } else {
                        0.5 * (m[k + 3] + m[k])
                    }
                })
                .collect()
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::curve::{Curve, Order};

    #[test]
    fn monotone_data_stays_monotone_and_flat_runs_stay_flat() {
        let x = [0.0, 1.0, 1.5, 4.0, 5.0, 7.0, 7.2];
        let y = [0.0, 0.1, 3.0, 3.0, 3.5, 10.0, 10.1];
        let keys: Vec<Point> = y.iter().map(|&v| [v, 0.0, 0.0, 0.0]).collect();
        for variant in [
            MonotoneVariant::Pchip,
            MonotoneVariant::FritschCarlson,
            MonotoneVariant::Steffen,
        ] {
            let c = monotone_cubic(&x, &keys, 1, variant);
            let mut prev = f64::NEG_INFINITY;
            for seg in 0..c.segment_count() {
                for k in 0..=50 {
                    let t = x[seg] + (x[seg + 1] - x[seg]) * k as f64 / 50.0;
                    let v = c.evaluate(seg, t, Order::Value).value[0];
                    assert!(v >= prev - 1e-12, "{variant:?} decreases at {t}");
                    assert!(
                        v >= y[seg].min(y[seg + 1]) - 1e-12 && v <= y[seg].max(y[seg + 1]) + 1e-12
                    );
                    prev = v;
                    if seg == 2 {
                        assert_eq!(v, 3.0, "{variant:?} leaves the flat run");
                    }
                }
            }
        }
    }
}
