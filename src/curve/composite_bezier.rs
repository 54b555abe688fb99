//! Composite cubic Bezier paths through keys (course notes, "Unión de curvas
//! de Bezier"): segment i runs P_i, H_out_i, H_in_{i+1}, P_{i+1}. Handles are
//! given as derivatives (then `H_out = P + h m / 3`, `H_in = P - h m / 3` on the
//! neighbouring segment of length h, since a cubic Bezier leaves P0 with
//! `3 (P1 - P0)` per unit u), as absolute positions, or filled in
//! automatically. Two pieces are C0 where they share a key, C1 where the
//! handles on both sides mirror each other (equal dP/dt), G1 where they are
//! only collinear.

use super::bezier::BezierSpline;
use super::{MAX_DIM, Point, norm};

/// One side's handle as given on a key.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Handle {
    /// Filled in by the [`AutoHandles`] rule.
    Auto,
    /// dP/dt at the key on this side.
    Tangent(Point),
    /// The handle's absolute position.
    Position(Point),
}

/// Handles of one key.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct KeyHandles {
    pub arriving: Handle,
    pub leaving: Handle,
}

/// How missing handles are chosen.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[derive(serde::Deserialize, serde::Serialize, schemars::JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum AutoHandles {
    /// C1, Catmull-Rom-like: dP/dt = (P_{i+1} - P_{i-1}) / (t_{i+1} - t_{i-1}).
    #[default]
    Smooth,
    /// Per dimension: flat at local extrema, and elsewhere the smooth slope
    /// limited so that both handles stay between the neighbouring keys'
    /// values: the control polygon, so the curve, never overshoots (the aim
    /// of Blender's auto-clamped handles, by a simpler rule: animation_curve
    /// computes Blender's own).
    Clamped,
}

/// How two pieces meet at a key.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Continuity {
    C0,
    G1,
    C1,
}

impl Continuity {
    /// The name used on the wire.
    pub fn as_str(self) -> &'static str {
        match self {
            Continuity::C0 => "C0",
            Continuity::G1 => "G1",
            Continuity::C1 => "C1",
        }
    }
}

fn auto_slope(times: &[f64], values: &[Point], i: usize, d: usize, rule: AutoHandles) -> f64 {
    let n = values.len();
    if i == 0 {
        return (values[1][d] - values[0][d]) / (times[1] - times[0]);
    }
    if i == n - 1 {
        return (values[n - 1][d] - values[n - 2][d]) / (times[n - 1] - times[n - 2]);
    }
    let smooth = (values[i + 1][d] - values[i - 1][d]) / (times[i + 1] - times[i - 1]);
    if rule == AutoHandles::Smooth {
        return smooth;
    }
    let (into, out) = (
        values[i][d] - values[i - 1][d],
        values[i + 1][d] - values[i][d],
    );
    if into * out <= 0.0 {
        return 0.0;
    }
    // A handle at P + h m / 3 stays within the segment's range when |m| <= 3 |dP| / h.
    let limit = (3.0 * into.abs() / (times[i] - times[i - 1]))
        .min(3.0 * out.abs() / (times[i + 1] - times[i]));
    smooth.signum() * smooth.abs().min(limit)
}

/// The composite cubic path and the continuity at each interior key.
pub fn composite_bezier(
    times: &[f64],
    values: &[Point],
    dim: usize,
    handles: &[KeyHandles],
    rule: AutoHandles,
) -> (BezierSpline, Vec<Continuity>) {
    let n = values.len();
    // Derivative dP/dt of the automatic handles.
    let auto: Vec<Point> = (0..n)
        .map(|i| {
            let mut m = [0.0; MAX_DIM];
            for (d, md) in m.iter_mut().enumerate().take(dim) {
                *md = auto_slope(times, values, i, d, rule);
            }
            m
        })
        .collect();
    // A handle's position on the segment of length h next to key i;
    // `sign` is +1 leaving the key, -1 arriving.
    let place = |i: usize, handle: Handle, h: f64, sign: f64| -> Point {
        let mut p = values[i];
        match handle {
            Handle::Position(q) => p = q,
            Handle::Tangent(m) => (0..dim).for_each(|d| p[d] += sign * h * m[d] / 3.0),
            Handle::Auto => (0..dim).for_each(|d| p[d] += sign * h * auto[i][d] / 3.0),
        }
        p
    };
    let mut control = Vec::with_capacity(4 * (n - 1));
    for i in 0..n - 1 {
        let h = times[i + 1] - times[i];
        control.push(values[i]);
        control.push(place(i, handles[i].leaving, h, 1.0));
        control.push(place(i + 1, handles[i + 1].arriving, h, -1.0));
        control.push(values[i + 1]);
    }
    let joins = (1..n - 1)
        .map(|i| {
            let (h_in, h_out) = (times[i] - times[i - 1], times[i + 1] - times[i]);
            let arriving = &control[4 * (i - 1) + 2];
            let leaving = &control[4 * i + 1];
            let d_in = handle_derivative(arriving, &values[i], h_in, dim);
            let d_out = handle_derivative(&values[i], leaving, h_out, dim);
            classify(&d_in[..dim], &d_out[..dim])
        })
        .collect();
    (BezierSpline::new(times.to_vec(), dim, 3, control), joins)
}

/// The derivative at a cubic Bezier piece's end, from the control point
/// `from` to `to` (one of them the key, the other its handle) over a piece
/// `h` long in t: `3 (to - from) / h`.
pub fn handle_derivative(from: &Point, to: &Point, h: f64, dim: usize) -> Point {
    let mut out = [0.0; MAX_DIM];
    for d in 0..dim {
        out[d] = 3.0 * (to[d] - from[d]) / h;
    }
    out
}

/// C1 when the one-sided derivatives agree (to 1e-12 relative), G1 when they
/// point the same way, else C0.
fn classify(d_in: &[f64], d_out: &[f64]) -> Continuity {
    let (a, b) = (norm(d_in), norm(d_out));
    let diff: Vec<f64> = d_in.iter().zip(d_out).map(|(x, y)| x - y).collect();
    if norm(&diff) <= 1e-12 * a.max(b) {
        return Continuity::C1;
    }
    if a > 0.0 && b > 0.0 {
        let cos = d_in.iter().zip(d_out).map(|(x, y)| x * y).sum::<f64>() / (a * b);
        if cos >= 1.0 - 1e-12 {
            return Continuity::G1;
        }
    }
    Continuity::C0
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::curve::{Curve, Order};

    #[test]
    fn mirrored_handles_are_c1_collinear_are_g1() {
        let p = |x: f64, y: f64| [x, y, 0.0, 0.0];
        let keys = [p(0.0, 0.0), p(1.0, 1.0), p(2.0, 0.0)];
        let auto = KeyHandles {
            arriving: Handle::Auto,
            leaving: Handle::Auto,
        };
        let (c, joins) =
            composite_bezier(&[0.0, 1.0, 2.0], &keys, 2, &[auto; 3], AutoHandles::Smooth);
        assert_eq!(joins, vec![Continuity::C1]);
        let (l, r) = (
            c.evaluate(0, 1.0, Order::First),
            c.evaluate(1, 1.0, Order::First),
        );
        assert_eq!((l.d1[0], l.d1[1]), (r.d1[0], r.d1[1]));
        let mut broken = [auto; 3];
        broken[1] = KeyHandles {
            arriving: Handle::Position(p(0.5, 1.0)),
            leaving: Handle::Position(p(2.0, 1.0)),
        };
        let (_, joins) = composite_bezier(&[0.0, 1.0, 2.0], &keys, 2, &broken, AutoHandles::Smooth);
        assert_eq!(joins, vec![Continuity::G1]);
        broken[1].leaving = Handle::Position(p(1.5, 1.5));
        let (_, joins) = composite_bezier(&[0.0, 1.0, 2.0], &keys, 2, &broken, AutoHandles::Smooth);
        assert_eq!(joins, vec![Continuity::C0]);
    }
}
