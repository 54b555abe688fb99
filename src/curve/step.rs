//! Step ("constant", glTF `STEP`) interpolation.
//!
//! `hold: previous` holds each key's value until the next key
//! (right-continuous; glTF STEP, scipy `kind="previous"`); `hold: next`
//! takes the next key's value just after each key (left-continuous; scipy
//! `kind="next"`). Either way the curve equals key i at `t_i`.

use super::{Curve, Jet, Order, Point};

/// Which key's value a segment holds between two keys.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[derive(serde::Deserialize, serde::Serialize, schemars::JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum StepHold {
    /// Hold each key's value until the next key (glTF STEP, scipy kind="previous").
    #[default]
    Previous,
    /// Take the next key's value right after a key (scipy kind="next").
    Next,
}

/// A piecewise constant curve.
#[derive(Debug, Clone)]
pub struct StepCurve {
    breaks: Vec<f64>,
    values: Vec<Point>,
    dim: usize,
    hold: StepHold,
}

impl StepCurve {
    /// Needs at least one key; a single key gives the constant curve on `[t0, t0]`.
    pub fn new(times: &[f64], values: &[Point], dim: usize, hold: StepHold) -> Self {
        let breaks = if times.len() == 1 {
            vec![times[0], times[0]]
        } else {
            times.to_vec()
        };
        Self {
            breaks,
            values: values.to_vec(),
            dim,
            hold,
        }
    }

    /// Index of the key whose value the segment holds in its interior.
    fn held_key(&self, segment: usize) -> usize {
        match self.hold {
            StepHold::Previous => segment,
            StepHold::Next => (segment + 1).min(self.values.len() - 1),
        }
    }
}

impl Curve for StepCurve {
    fn dimension(&self) -> usize {
        self.dim
    }

    fn breaks(&self) -> &[f64] {
        &self.breaks
    }

    fn degree(&self) -> usize {
        0
    }

    fn evaluate(&self, segment: usize, t: f64, _order: Order) -> Jet {
        let last = self.values.len() - 1;
        let key = if t <= self.breaks[0] {
            0
        } else if t >= self.breaks[self.breaks.len() - 1] {
            last
        } else if t == self.breaks[segment] {
            segment
        } else {
            self.held_key(segment)
        };
        Jet {
            value: self.values[key],
            ..Jet::default()
        }
    }

    fn local_polynomial(&self, segment: usize) -> Vec<Vec<f64>> {
        let v = self.values[self.held_key(segment)];
        (0..self.dim).map(|d| vec![v[d]]).collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(x: f64) -> Point {
        [x, 0.0, 0.0, 0.0]
    }

    #[test]
    fn previous_and_next() {
        let keys = [p(1.0), p(2.0), p(3.0)];
        let start = StepCurve::new(&[0.0, 1.0, 2.0], &keys, 1, StepHold::Previous);
        let end = StepCurve::new(&[0.0, 1.0, 2.0], &keys, 1, StepHold::Next);
        let v = |c: &StepCurve, seg, t| c.evaluate(seg, t, Order::Second).value[0];
        assert_eq!(
            [v(&start, 0, 0.0), v(&start, 0, 0.5), v(&start, 1, 1.0)],
            [1.0, 1.0, 2.0]
        );
        assert_eq!([v(&start, 1, 1.5), v(&start, 1, 2.0)], [2.0, 3.0]);
        assert_eq!(
            [v(&end, 0, 0.0), v(&end, 0, 0.5), v(&end, 1, 1.0)],
            [1.0, 2.0, 2.0]
        );
        assert_eq!([v(&end, 1, 1.5), v(&end, 1, 2.0)], [3.0, 3.0]);
        assert_eq!(end.local_polynomial(0), vec![vec![2.0]]);
    }
}
