//! Easing (timing) functions on [0, 1]: the Penner set (as on easings.net:
//! back s = 1.70158, x1.525 in-out; bounce 7.5625 / 2.75; elastic period 0.3,
//! 0.45 in-out), CSS `cubic-bezier()` and CSS `steps()` (CSS Easing Functions
//! Level 1). Every function maps 0 to 0 and 1 to 1; inputs are clamped to [0, 1].

use std::f64::consts::PI;

use super::dual::{Dual2, Real};
use super::solve::safeguarded_newton;

/// The Penner families.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Family {
    Quad,
    Cubic,
    Quart,
    Quint,
    Sine,
    Expo,
    Circ,
    Back,
    Elastic,
    Bounce,
}

impl Family {
    /// Every family, in the order of the names.
    pub const ALL: [Family; 10] = [
        Family::Quad,
        Family::Cubic,
        Family::Quart,
        Family::Quint,
        Family::Sine,
        Family::Expo,
        Family::Circ,
        Family::Back,
        Family::Elastic,
        Family::Bounce,
    ];

    /// The name used in `ease_in_<name>`.
    pub fn as_str(self) -> &'static str {
        match self {
            Family::Quad => "quad",
            Family::Cubic => "cubic",
            Family::Quart => "quart",
            Family::Quint => "quint",
            Family::Sine => "sine",
            Family::Expo => "expo",
            Family::Circ => "circ",
            Family::Back => "back",
            Family::Elastic => "elastic",
            Family::Bounce => "bounce",
        }
    }
}

/// Which end eases.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Mode {
    In,
    Out,
    InOut,
}

impl Mode {
    /// Every mode, in the order of the names.
    pub const ALL: [Mode; 3] = [Mode::In, Mode::Out, Mode::InOut];

    /// The prefix of the name, `ease_in_` etc.
    pub fn prefix(self) -> &'static str {
        match self {
            Mode::In => "ease_in_",
            Mode::Out => "ease_out_",
            Mode::InOut => "ease_in_out_",
        }
    }
}

/// CSS `steps()` jump positions (`jump-end` is `end`, ...): `jump-end`
/// makes the last jump at 1, `jump-start` the first at 0, `jump-none` none
/// at either end (count - 1 jumps), `jump-both` one at each end (count + 1
/// levels).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[derive(serde::Deserialize, schemars::JsonSchema)]
#[serde(rename_all = "snake_case")]
#[schemars(
    rename = "StepPosition",
    description = "CSS `steps()` jump positions (`jump-end` is `end`, ...)."
)]
pub enum Jump {
    #[default]
    End,
    Start,
    None,
    Both,
}

/// A timing curve.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Easing {
    Linear,
    Penner(Family, Mode),
    /// CSS `cubic-bezier(x1, y1, x2, y2)`; x1 and x2 in [0, 1].
    CubicBezier([f64; 4]),
    /// CSS `steps(count, position)`.
    Steps(u32, Jump),
}

/// CSS's easing keywords and what they stand for (CSS Easing Functions
/// Level 1, §2.2 and §2.3): four cubic-beziers and two one-step steps.
pub const CSS_KEYWORDS: [(&str, Easing); 6] = [
    ("ease", Easing::CubicBezier([0.25, 0.1, 0.25, 1.0])),
    ("ease-in", Easing::CubicBezier([0.42, 0.0, 1.0, 1.0])),
    ("ease-out", Easing::CubicBezier([0.0, 0.0, 0.58, 1.0])),
    ("ease-in-out", Easing::CubicBezier([0.42, 0.0, 0.58, 1.0])),
    ("step-start", Easing::Steps(1, Jump::Start)),
    ("step-end", Easing::Steps(1, Jump::End)),
];

impl Easing {
    /// Looks up `linear`, a Penner name such as `ease_in_out_cubic`, or a
    /// CSS keyword ([`CSS_KEYWORDS`]).
    pub fn named(name: &str) -> Option<Easing> {
        if name == "linear" {
            return Some(Easing::Linear);
        }
        if let Some(&(_, css)) = CSS_KEYWORDS.iter().find(|(k, _)| *k == name) {
            return Some(css);
        }
        // The longest prefix first: ease_in_out_ before ease_in_.
        for mode in [Mode::InOut, Mode::In, Mode::Out] {
            if let Some(rest) = name.strip_prefix(mode.prefix()) {
                return Family::ALL
                    .iter()
                    .find(|f| f.as_str() == rest)
                    .map(|&f| Easing::Penner(f, mode));
            }
        }
        None
    }

    /// Every named easing.
    pub fn names() -> Vec<String> {
        let mut out = vec!["linear".to_string()];
        for f in Family::ALL {
            for m in Mode::ALL {
                out.push(format!("{}{}", m.prefix(), f.as_str()));
            }
        }
        out.extend(CSS_KEYWORDS.iter().map(|(k, _)| k.to_string()));
        out
    }

    /// The eased value of progress `x` (clamped to [0, 1]).
    pub fn apply(&self, x: f64) -> f64 {
        let x = x.clamp(0.0, 1.0);
        if let Easing::Penner(..) = self
            && (x == 0.0 || x == 1.0)
        {
            return x;
        }
        self.eased(x)
    }

    /// The easing's slope at progress `x` (clamped to [0, 1]), by the chain
    /// rule through the same formula ([`Dual2`]): infinite at circ's
    /// vertical ends, 0 between steps.
    pub fn slope(&self, x: f64) -> f64 {
        self.eased(Dual2::variable(x.clamp(0.0, 1.0))).d
    }

    fn eased<R: Real>(&self, x: R) -> R {
        match *self {
            Easing::Linear => x,
            Easing::Penner(family, mode) => match mode {
                Mode::In => ease_in(family, x),
                Mode::Out => ease_out(family, x),
                Mode::InOut => ease_in_out(family, x),
            },
            Easing::CubicBezier(p) => cubic_bezier_jet(p, x),
            Easing::Steps(n, jump) => x.map(steps(n, jump, x.value()), 0.0, 0.0),
        }
    }
}

const BACK: f64 = 1.70158;
const BOUNCE_N: f64 = 7.5625;
const BOUNCE_D: f64 = 2.75;

fn ease_in<R: Real>(family: Family, x: R) -> R {
    let k = R::of;
    match family {
        Family::Quad => x * x,
        Family::Cubic => x.powi(3),
        Family::Quart => x.powi(4),
        Family::Quint => x.powi(5),
        Family::Sine => k(1.0) - (x * k(PI) / k(2.0)).cos(),
        Family::Expo => (k(10.0) * x - k(10.0)).pow2(),
        Family::Circ => k(1.0) - (k(1.0) - x * x).sqrt(),
        Family::Back => k(BACK + 1.0) * x.powi(3) - k(BACK) * x * x,
        Family::Elastic => {
            -((k(10.0) * x - k(10.0)).pow2()) * ((k(10.0) * x - k(10.75)) * k(2.0 * PI / 3.0)).sin()
        }
        Family::Bounce => k(1.0) - bounce_out(k(1.0) - x),
    }
}

fn ease_out<R: Real>(family: Family, x: R) -> R {
    let k = R::of;
    match family {
        Family::Sine => (x * k(PI) / k(2.0)).sin(),
        Family::Expo => k(1.0) - (k(-10.0) * x).pow2(),
        Family::Circ => (k(1.0) - (x - k(1.0)).powi(2)).sqrt(),
        Family::Back => {
            k(1.0) + k(BACK + 1.0) * (x - k(1.0)).powi(3) + k(BACK) * (x - k(1.0)).powi(2)
        }
        Family::Elastic => {
            (k(-10.0) * x).pow2() * ((k(10.0) * x - k(0.75)) * k(2.0 * PI / 3.0)).sin() + k(1.0)
        }
        Family::Bounce => bounce_out(x),
        // The polynomial families: 1 - (1 - x)^k.
        _ => k(1.0) - ease_in(family, k(1.0) - x),
    }
}

fn ease_in_out<R: Real>(family: Family, x: R) -> R {
    let k = R::of;
    let lower = x.value() < 0.5;
    match family {
        Family::Quad | Family::Cubic | Family::Quart | Family::Quint => {
            let n = match family {
                Family::Quad => 2,
                Family::Cubic => 3,
                Family::Quart => 4,
                _ => 5,
            };
            if lower {
                k(2f64.powi(n - 1)) * x.powi(n)
            } else {
                k(1.0) - (k(-2.0) * x + k(2.0)).powi(n) / k(2.0)
            }
        }
        Family::Sine => -((k(PI) * x).cos() - k(1.0)) / k(2.0),
        Family::Expo => {
            if lower {
                (k(20.0) * x - k(10.0)).pow2() / k(2.0)
            } else {
                (k(2.0) - (k(-20.0) * x + k(10.0)).pow2()) / k(2.0)
            }
        }
        Family::Circ => {
            if lower {
                (k(1.0) - (k(1.0) - (k(2.0) * x).powi(2)).sqrt()) / k(2.0)
            } else {
                ((k(1.0) - (k(-2.0) * x + k(2.0)).powi(2)).sqrt() + k(1.0)) / k(2.0)
            }
        }
        Family::Back => {
            let c = BACK * 1.525;
            if lower {
                (k(2.0) * x).powi(2) * (k(c + 1.0) * k(2.0) * x - k(c)) / k(2.0)
            } else {
                ((k(2.0) * x - k(2.0)).powi(2) * (k(c + 1.0) * (k(2.0) * x - k(2.0)) + k(c))
                    + k(2.0))
                    / k(2.0)
            }
        }
        Family::Elastic => {
            let c = 2.0 * PI / 4.5;
            let s = ((k(20.0) * x - k(11.125)) * k(c)).sin();
            if lower {
                -((k(20.0) * x - k(10.0)).pow2() * s) / k(2.0)
            } else {
                (k(-20.0) * x + k(10.0)).pow2() * s / k(2.0) + k(1.0)
            }
        }
        Family::Bounce => {
            if lower {
                (k(1.0) - bounce_out(k(1.0) - k(2.0) * x)) / k(2.0)
            } else {
                (k(1.0) + bounce_out(k(2.0) * x - k(1.0))) / k(2.0)
            }
        }
    }
}

fn bounce_out<R: Real>(x: R) -> R {
    let k = R::of;
    let (n, d) = (BOUNCE_N, BOUNCE_D);
    let v = x.value();
    if v < 1.0 / d {
        k(n) * x * x
    } else if v < 2.0 / d {
        let x = x - k(1.5 / d);
        k(n) * x * x + k(0.75)
    } else if v < 2.5 / d {
        let x = x - k(2.25 / d);
        k(n) * x * x + k(0.9375)
    } else {
        let x = x - k(2.625 / d);
        k(n) * x * x + k(0.984375)
    }
}

/// The coordinate `3 (1-s)^2 s a + 3 (1-s) s^2 b + s^3` of a CSS timing curve.
fn bezier_coordinate(a: f64, b: f64, s: f64) -> f64 {
    ((1.0 + 3.0 * a - 3.0 * b) * s + (3.0 * b - 6.0 * a)) * s * s + 3.0 * a * s
}

fn bezier_slope(a: f64, b: f64, s: f64) -> f64 {
    (3.0 * (1.0 + 3.0 * a - 3.0 * b) * s + 2.0 * (3.0 * b - 6.0 * a)) * s + 3.0 * a
}

/// CSS `cubic-bezier`: solve x(s) = x for s ([`safeguarded_newton`] from
/// s = x on [0, 1]), then return y(s). x(s) is monotone since x1, x2 are in
/// [0, 1].
pub fn cubic_bezier(p: [f64; 4], x: f64) -> f64 {
    cubic_bezier_jet(p, x)
}

/// [`cubic_bezier`] with its derivatives: `dy/dx = y'(s) / x'(s)` and
/// `d2y/dx2 = (y'' x' - y' x'') / x'^3` at the solved `s`.
fn cubic_bezier_jet<R: Real>([x1, y1, x2, y2]: [f64; 4], x: R) -> R {
    let xv = x.value();
    let (s, y) = if xv <= 0.0 || xv >= 1.0 {
        let s = xv.clamp(0.0, 1.0);
        (s, s)
    } else {
        let g = |s| (bezier_coordinate(x1, x2, s) - xv, bezier_slope(x1, x2, s));
        let s = safeguarded_newton(g, (0.0, 1.0), xv, 1e-15);
        (s, bezier_coordinate(y1, y2, s))
    };
    let (dx, dy) = (bezier_slope(x1, x2, s), bezier_slope(y1, y2, s));
    let (ddx, ddy) = (bezier_curvature(x1, x2, s), bezier_curvature(y1, y2, s));
    x.map(y, dy / dx, (ddy * dx - dy * ddx) / (dx * dx * dx))
}

/// The second derivative of [`bezier_coordinate`] in `s`.
fn bezier_curvature(a: f64, b: f64, s: f64) -> f64 {
    6.0 * (1.0 + 3.0 * a - 3.0 * b) * s + 2.0 * (3.0 * b - 6.0 * a)
}

/// CSS `steps(n, position)` (the "step easing function" algorithm, for
/// progress in [0, 1]).
pub fn steps(n: u32, jump: Jump, x: f64) -> f64 {
    let n = n as f64;
    let mut step = (x * n).floor();
    if matches!(jump, Jump::Start | Jump::Both) {
        step += 1.0;
    }
    let jumps = match jump {
        Jump::Start | Jump::End => n,
        Jump::None => n - 1.0,
        Jump::Both => n + 1.0,
    };
    step.clamp(0.0, jumps) / jumps
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn css_ease_at_one_half() {
        let y = cubic_bezier([0.25, 0.1, 0.25, 1.0], 0.5);
        // 0.80240338758485698952 by 50-digit bisection; the solve stops at
        // |x(s) - x| <= 1e-15, which moves y by at most y'(x) (about 1.5
        // here) times that: 1e-14.
        assert!((y - 0.802403387584857).abs() < 1e-14, "{y}");
        // Flat ends (x'(0) = 0) and a steep middle still solve; this curve is
        // point-symmetric about (1/2, 1/2).
        for x in [0.001, 0.3, 0.5, 0.9] {
            let (a, b) = (
                cubic_bezier([1.0, 0.0, 0.0, 1.0], x),
                cubic_bezier([1.0, 0.0, 0.0, 1.0], 1.0 - x),
            );
            assert!((a + b - 1.0).abs() < 1e-12, "{x}: {a} + {b}");
        }
    }

    #[test]
    fn slopes_by_the_chain_rule() {
        let named = |n: &str| Easing::named(n).unwrap();
        // In-out cubic: 12 x^2 below 1/2, 12 (1 - x)^2 above.
        for x in [0.1, 0.3, 0.7, 0.95] {
            let want = if x < 0.5 {
                12.0 * x * x
            } else {
                12.0 * (1.0 - x) * (1.0 - x)
            };
            let got = named("ease_in_out_cubic").slope(x);
            assert!((got - want).abs() <= 1e-14 * want, "{x}: {got} vs {want}");
        }
        // Circ in: x / sqrt(1 - x^2); sine out: pi/2 cos(pi x / 2).
        let got = named("ease_in_circ").slope(0.6);
        assert!((got - 0.6 / 0.64f64.sqrt()).abs() < 1e-15, "{got}");
        let got = named("ease_out_sine").slope(0.25);
        assert!((got - PI / 2.0 * (PI / 8.0).cos()).abs() < 1e-15, "{got}");
        // CSS cubic-bezier: dy/dx against a central difference (h = 1e-6,
        // error ~ h^2 y''' ~ 1e-12), and steps are flat between their jumps.
        let ease = Easing::CubicBezier([0.25, 0.1, 0.25, 1.0]);
        for x in [0.2, 0.5, 0.8] {
            let h = 1e-6;
            let want = (ease.apply(x + h) - ease.apply(x - h)) / (2.0 * h);
            assert!(
                (ease.slope(x) - want).abs() < 1e-8,
                "{x}: {} vs {want}",
                ease.slope(x)
            );
        }
        assert_eq!(Easing::Steps(4, Jump::End).slope(0.3), 0.0);
    }

    #[test]
    fn names_round_trip() {
        let names = Easing::names();
        assert_eq!(names.len(), 37);
        for n in &names {
            assert!(Easing::named(n).is_some(), "{n}");
        }
        assert_eq!(
            Easing::named("ease_in_out_back"),
            Some(Easing::Penner(Family::Back, Mode::InOut))
        );
        assert_eq!(Easing::named("ease_sideways_quad"), None);
        // CSS's keywords, as CSS Easing Functions Level 1 defines them.
        assert_eq!(
            Easing::named("ease"),
            Some(Easing::CubicBezier([0.25, 0.1, 0.25, 1.0]))
        );
        assert_eq!(
            Easing::named("ease-in-out"),
            Some(Easing::CubicBezier([0.42, 0.0, 0.58, 1.0]))
        );
        assert_eq!(
            Easing::named("step-start"),
            Some(Easing::Steps(1, Jump::Start))
        );
        assert_eq!(Easing::named("step-end"), Some(Easing::Steps(1, Jump::End)));
    }
}
