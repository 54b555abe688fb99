//! `/v1/query` against references this test builds itself, for every method
//! of the registry, from `/v1/sample` (values and first derivatives) and
//! `/v1/coefficients` (where the pieces meet) only, never from the query
//! code:
//!
//! - bounds and extrema: a dense grid in t (every break on it), the sign
//!   changes of each coordinate's derivative on it, each refined by
//!   bisection on the sampled derivative's sign down to adjacent doubles;
//!   the box is the extreme of the grid values and of the refined turns;
//! - nearest: the same grid and bisection on `(C - p) . C'` (half the
//!   derivative of the squared distance), every grid point and every refined
//!   root a candidate; points off the curve, on it, and equidistant from two
//!   parts of a mirror-symmetric curve;
//! - at_length and length: `/v1/sample`'s `arc_length` at the answered t,
//!   and Gauss-Legendre on the sampled speed between the breaks;
//! - hull: a monotone chain (2-D) and a brute-force facet search (3-D) of
//!   the test's own, compared with the answer, and every sample of the curve
//!   inside by the test's own half-plane (half-space) tests.
//!
//! Keys come from a seeded xorshift64*: random values, uneven t, dimensions
//! 1 to 4, and each method's params drawn from their choices.

mod common;

use common::{Server, start};
use serde_json::{Value, json};

/// Values and times agree with the references within this fraction of the
/// curve's scale (its largest coordinate on the grid): the answers and the
/// references are both a few roundings of the same piece away.
const TOL: f64 = 1e-12;
/// Grid points over the domain (every piece gets at least 16).
const GRID: usize = 4000;

// ---------------------------------------------------------------- random

/// xorshift64* (Vigna 2016): deterministic keys without a crate.
struct Rng(u64);

impl Rng {
    fn new(seed: u64) -> Self {
        Rng(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1)
    }
    fn u64(&mut self) -> u64 {
        let mut x = self.0;
        x ^= x >> 12;
        x ^= x << 25;
        x ^= x >> 27;
        self.0 = x;
        x.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }
    fn unit(&mut self) -> f64 {
        (self.u64() >> 11) as f64 / (1u64 << 53) as f64
    }
    fn range(&mut self, a: f64, b: f64) -> f64 {
        a + (b - a) * self.unit()
    }
    /// In `a..=b`.
    fn int(&mut self, a: usize, b: usize) -> usize {
        a + (self.u64() % (b - a + 1) as u64) as usize
    }
    fn pick<'a, T>(&mut self, xs: &'a [T]) -> &'a T {
        &xs[self.int(0, xs.len() - 1)]
    }
    fn chance(&mut self, p: f64) -> bool {
        self.unit() < p
    }
    fn point(&mut self, dim: usize, a: f64) -> Vec<f64> {
        (0..dim).map(|_| self.range(-a, a)).collect()
    }
    /// `n` increasing times, unevenly spaced.
    fn times(&mut self, n: usize) -> Vec<f64> {
        let mut t = self.range(-2.0, 2.0);
        (0..n)
            .map(|_| {
                let x = t;
                t += self.range(0.25, 1.75);
                x
            })
            .collect()
    }
}

fn numbers(v: &Value) -> Vec<f64> {
    v.as_array()
        .unwrap_or_else(|| panic!("not an array: {v}"))
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}

fn rows(v: &Value) -> Vec<Vec<f64>> {
    v.as_array().unwrap().iter().map(numbers).collect()
}

fn norm(v: &[f64]) -> f64 {
    v.iter().map(|x| x * x).sum::<f64>().sqrt()
}

fn dist(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y) * (x - y))
        .sum::<f64>()
        .sqrt()
}

// ---------------------------------------------------------------- curves

/// Every method of the registry (`GET /v1/methods` is checked against it).
const METHODS: &[&str] = &[
    "step",
    "linear",
    "lagrange",
    "hermite",
    "quadratic_spline",
    "cubic_spline",
    "monotone_cubic",
    "catmull_rom",
    "kochanek_bartels",
    "bezier",
    "composite_bezier",
    "bspline",
    "animation_curve",
];

/// A random curve of `method` in `dim` dimensions (values within a few
/// times `a`, sometimes off the origin).
fn random_curve(method: &str, r: &mut Rng, dim: usize) -> Value {
    let a = r.range(0.5, 20.0);
    let center = if r.chance(0.3) {
        r.point(dim, 3.0 * a)
    } else {
        vec![0.0; dim]
    };
    let mut value = |r: &mut Rng| -> Vec<f64> {
        r.point(dim, a)
            .iter()
            .zip(&center)
            .map(|(x, c)| x + c)
            .collect()
    };
    let timed =
        |r: &mut Rng, n: usize, value: &mut dyn FnMut(&mut Rng) -> Vec<f64>| -> Vec<Value> {
            r.times(n)
                .into_iter()
                .map(|t| json!({"t": t, "value": value(r)}))
                .collect()
        };
    match method {
        "step" => {
            let n = r.int(1, 8);
            json!({"method": "step", "params": {"hold": r.pick(&["previous", "next"])},
                   "keyframes": timed(r, n, &mut value)})
        }
        "linear" => {
            let n = r.int(2, 8);
            json!({"method": "linear", "keyframes": timed(r, n, &mut value)})
        }
        "lagrange" => {
            let n = if r.chance(0.2) {
                r.int(10, 16)
            } else {
                r.int(1, 9)
            };
            json!({"method": "lagrange", "keyframes": timed(r, n, &mut value)})
        }
        "hermite" => {
            let n = r.int(2, 6);
            let mut keys = timed(r, n, &mut value);
            for k in &mut keys {
                if r.chance(0.3) {
                    k["in_tangent"] = json!(r.point(dim, 2.0 * a));
                    k["out_tangent"] = json!(r.point(dim, 2.0 * a));
                } else {
                    k["tangent"] = json!(r.point(dim, 2.0 * a));
                }
            }
            json!({"method": "hermite", "keyframes": keys})
        }
        "quadratic_spline" => {
            let n = r.int(2, 8);
            let start = if r.chance(0.5) {
                json!("linear")
            } else {
                json!({"slope": r.point(dim, a)})
            };
            json!({"method": "quadratic_spline", "params": {"start": start},
                   "keyframes": timed(r, n, &mut value)})
        }
        "cubic_spline" => {
            let n = r.int(4, 9);
            let mut keys = timed(r, n, &mut value);
            let bc = match r.int(0, 3) {
                0 => json!("not_a_knot"),
                1 => json!("natural"),
                2 => json!({"clamped": [r.point(dim, a), r.point(dim, a)]}),
                _ => {
                    keys[n - 1]["value"] = keys[0]["value"].clone();
                    json!("periodic")
                }
            };
            json!({"method": "cubic_spline", "params": {"bc": bc}, "keyframes": keys})
        }
        "monotone_cubic" => {
            let n = r.int(2, 9);
            let variant = *r.pick(&["pchip", "fritsch_carlson", "steffen", "akima", "makima"]);
            let n = if variant.ends_with("akima") {
                n.max(3)
            } else {
                n
            };
            json!({"method": "monotone_cubic", "params": {"variant": variant},
                   "keyframes": timed(r, n, &mut value)})
        }
        "catmull_rom" => {
            let n = r.int(3, 8);
            let mut keys = timed(r, n, &mut value);
            let mut params = json!({"ends": r.pick(&["reflect", "clamp"]),
                                    "tension": if r.chance(0.5) { 0.0 } else { r.range(0.0, 1.0) }});
            if r.chance(0.6) {
                let any = r.range(0.0, 1.0);
                params["alpha"] = json!(r.pick(&[0.0, 0.5, 1.0, any]));
            }
            if r.chance(0.3) {
                keys[n - 1]["value"] = keys[0]["value"].clone();
                params["closed"] = json!(true);
            }
            json!({"method": "catmull_rom", "params": params, "keyframes": keys})
        }
        "kochanek_bartels" => {
            let n = r.int(2, 7);
            let mut keys = timed(r, n, &mut value);
            for k in &mut keys {
                if r.chance(0.3) {
                    k["tcb"] = json!([r.range(-1.0, 1.0), r.range(-1.0, 1.0), r.range(-1.0, 1.0)]);
                }
            }
            json!({"method": "kochanek_bartels",
                   "params": {"tension": r.range(-1.0, 1.0), "continuity": r.range(-1.0, 1.0),
                              "bias": r.range(-1.0, 1.0)},
                   "keyframes": keys})
        }
        "bezier" => {
            let n = if r.chance(0.2) {
                r.int(13, 24)
            } else {
                r.int(2, 12)
            };
            let keys: Vec<Value> = (0..n).map(|_| json!({"value": value(r)})).collect();
            let mut params = json!({});
            if r.chance(0.4) {
                let t0 = r.range(-3.0, 3.0);
                params["domain"] = json!([t0, t0 + r.range(0.5, 4.0)]);
            }
            if r.chance(0.3) {
                params["split_at"] = json!(r.range(0.1, 0.9));
            }
            json!({"method": "bezier", "params": params, "keyframes": keys})
        }
        "composite_bezier" => {
            let n = r.int(2, 7);
            let mut keys = timed(r, n, &mut value);
            for k in &mut keys {
                if r.chance(0.25) {
                    let v = numbers(&k["value"]);
                    let h: Vec<f64> = v.iter().map(|x| x + r.range(-a, a)).collect();
                    k["out_handle"] = json!(h);
                }
            }
            json!({"method": "composite_bezier", "params": {"auto": r.pick(&["smooth", "clamped"])},
                   "keyframes": keys})
        }
        "bspline" => {
            let degree = r.int(1, 5);
            let closed = r.chance(0.2);
            let n = r.int(degree + 1 + usize::from(closed), degree + 8);
            let mut keys: Vec<Value> = (0..n).map(|_| json!({"value": value(r)})).collect();
            let mut params = json!({"degree": degree, "knots": r.pick(&["clamped", "uniform"])});
            if closed {
                keys[n - 1]["value"] = keys[0]["value"].clone();
                params = json!({"degree": degree, "closed": true});
            } else if r.chance(0.4) {
                let w: Vec<f64> = (0..n).map(|_| r.range(0.3, 3.0)).collect();
                params["weights"] = json!(w);
            }
            if r.chance(0.3) {
                let t0 = r.range(-3.0, 3.0);
                params["domain"] = json!([t0, t0 + r.range(0.5, 4.0)]);
            }
            json!({"method": "bspline", "params": params, "keyframes": keys})
        }
        "animation_curve" => {
            let n = r.int(1, 7);
            let t = r.times(n);
            let keys: Vec<Value> = (0..n)
                .map(|i| {
                    let mut k = json!({"t": t[i], "value": value(r),
                                       "interpolation": r.pick(&["bezier", "bezier", "bezier", "linear", "constant"])});
                    if 0 < i && i + 1 < n && r.chance(0.3) {
                        let left = t[i] - r.range(0.05, 0.6) * (t[i] - t[i - 1]);
                        let right = t[i] + r.range(0.05, 0.6) * (t[i + 1] - t[i]);
                        k["handle_type"] = json!("free");
                        k["left_handle"] = json!({"t": left, "value": value(r)});
                        k["right_handle"] = json!({"t": right, "value": value(r)});
                    } else {
                        k["handle_type"] = json!(r.pick(&["auto", "auto_clamped", "vector"]));
                    }
                    k
                })
                .collect();
            json!({"method": "animation_curve", "keyframes": keys})
        }
        other => panic!("no random curves of {other}"),
    }
}

// ---------------------------------------------------------------- sampling

/// Values and first derivatives at chosen times.
struct Sampled {
    values: Vec<Vec<f64>>,
    slopes: Vec<Vec<f64>>,
}

async fn sample_at(s: &Server, curve: &Value, t: &[f64]) -> Sampled {
    if t.is_empty() {
        return Sampled {
            values: vec![],
            slopes: vec![],
        };
    }
    let mut body = curve.clone();
    body["samples"] = json!({ "t": t });
    body["derivatives"] = json!(1);
    let r = s.sample(&body).await;
    Sampled {
        values: rows(&r["values"]),
        slopes: rows(&r["derivatives"]),
    }
}

/// The curve's domain and where its pieces meet: `/v1/coefficients`'
/// intervals, or the key times (animation_curve's Bezier segments).
async fn breaks(s: &Server, curve: &Value) -> Vec<f64> {
    let mut body = curve.clone();
    body["samples"] = json!({"count": 2});
    let domain = numbers(&s.sample(&body).await["domain"]);
    // A NURBS curve has no polynomial pieces; its knots are those of the
    // same curve without weights.
    let mut plain = curve.clone();
    if let Some(p) = plain.get_mut("params").and_then(Value::as_object_mut) {
        p.remove("weights");
    }
    let r = s.post("/v1/coefficients", &plain).await;
    let mut out = if r.status == 200 {
        let mut b: Vec<f64> = r.json()["segments"]
            .as_array()
            .unwrap()
            .iter()
            .flat_map(|g| numbers(&g["interval"]))
            .collect();
        b.extend(&domain);
        b
    } else {
        let mut b: Vec<f64> = curve["keyframes"]
            .as_array()
            .unwrap()
            .iter()
            .filter_map(|k| k["t"].as_f64())
            .collect();
        b.extend(&domain);
        b
    };
    out.retain(|&t| domain[0] <= t && t <= domain[1]);
    out.sort_by(f64::total_cmp);
    out.dedup();
    out
}

/// `GRID` points over the breaks, every break on it.
fn grid(breaks: &[f64]) -> Vec<f64> {
    let (first, last) = (breaks[0], *breaks.last().unwrap());
    if last <= first {
        return vec![first];
    }
    let mut t = Vec::with_capacity(GRID + 16 * breaks.len());
    for w in breaks.windows(2) {
        let (a, b) = (w[0], w[1]);
        let m = ((GRID as f64 * (b - a) / (last - first)).ceil() as usize).max(16);
        t.extend((0..m).map(|k| a + (b - a) * k as f64 / m as f64));
    }
    t.push(last);
    // Each side of every break, ever closer (a corner's small lobe, as
    // kochanek_bartels' continuity makes, may be narrower than a cell).
    let cell = (last - first) / GRID as f64;
    for &b in breaks {
        for k in 1..=40 {
            let d = cell * 0.5f64.powi(k);
            t.extend(
                [b - d, b + d]
                    .into_iter()
                    .filter(|x| first < *x && *x < last),
            );
        }
    }
    t.sort_by(f64::total_cmp);
    t.dedup();
    t
}

fn sign(x: f64) -> i8 {
    if x > 0.0 {
        1
    } else if x < 0.0 {
        -1
    } else {
        0
    }
}

/// Where a function sampled on the grid changes sign: between two grid
/// points (to bisect) or across a run of exact zeros (at the run's start).
#[derive(Debug, Clone, Copy)]
enum Change {
    Between { lo: f64, hi: f64, before: i8 },
    At { t: f64, before: i8 },
}

fn changes(t: &[f64], f: &[f64]) -> Vec<Change> {
    let mut out = Vec::new();
    let mut last: Option<(usize, i8)> = None;
    for k in 0..t.len() {
        let s = sign(f[k]);
        if s == 0 {
            continue;
        }
        if let Some((j, sj)) = last
            && sj != s
        {
            out.push(if k == j + 1 {
                Change::Between {
                    lo: t[j],
                    hi: t[k],
                    before: sj,
                }
            } else {
                Change::At {
                    t: t[j + 1],
                    before: sj,
                }
            });
        }
        last = Some((k, s));
    }
    out
}

/// A sign change, refined.
#[derive(Debug, Clone, Copy)]
struct Turn {
    t: f64,
    before: i8,
    /// Which function (see [`Functions`]).
    which: usize,
}

/// The functions whose sign changes the test refines: the derivative of
/// each coordinate (`which < dim`), then `(C - p) . C'` for each point.
struct Functions<'a> {
    dim: usize,
    points: &'a [Vec<f64>],
}

impl Functions<'_> {
    fn count(&self) -> usize {
        self.dim + self.points.len()
    }
    fn at(&self, which: usize, v: &[f64], dv: &[f64]) -> f64 {
        if which < self.dim {
            dv[which]
        } else {
            let p = &self.points[which - self.dim];
            (0..self.dim).map(|d| (v[d] - p[d]) * dv[d]).sum()
        }
    }
}

/// Every sign change of every function on the grid, refined by bisection
/// on the sampled function's sign until the bracket is two adjacent
/// doubles (all brackets halved together, one `/v1/sample` per step).
async fn turns(s: &Server, curve: &Value, t: &[f64], g: &Sampled, f: &Functions<'_>) -> Vec<Turn> {
    let mut out = Vec::new();
    // (lo, hi, sign at lo, which, |f| at lo, |f| at hi)
    let mut open: Vec<(f64, f64, i8, usize, f64, f64)> = Vec::new();
    for which in 0..f.count() {
        let fs: Vec<f64> = (0..t.len())
            .map(|k| f.at(which, &g.values[k], &g.slopes[k]))
            .collect();
        for c in changes(t, &fs) {
            match c {
                Change::At { t, before } => out.push(Turn { t, before, which }),
                Change::Between { lo, hi, before } => {
                    open.push((lo, hi, before, which, f64::INFINITY, f64::INFINITY))
                }
            }
        }
    }
    while !open.is_empty() {
        let mut next = Vec::with_capacity(open.len());
        let mut mids = Vec::with_capacity(open.len());
        for b in open {
            let m = 0.5 * (b.0 + b.1);
            if b.0 < m && m < b.1 {
                mids.push(m);
                next.push(b);
            } else {
                let t = if b.4 <= b.5 { b.0 } else { b.1 };
                out.push(Turn {
                    t,
                    before: b.2,
                    which: b.3,
                });
            }
        }
        let at = sample_at(s, curve, &mids).await;
        open = Vec::with_capacity(next.len());
        for (k, (lo, hi, before, which, flo, fhi)) in next.into_iter().enumerate() {
            let m = mids[k];
            let fm = f.at(which, &at.values[k], &at.slopes[k]);
            match sign(fm) {
                0 => out.push(Turn {
                    t: m,
                    before,
                    which,
                }),
                x if x == before => open.push((m, hi, before, which, fm.abs(), fhi)),
                _ => open.push((lo, m, before, which, flo, fm.abs())),
            }
        }
    }
    out.sort_by(|a, b| a.t.total_cmp(&b.t));
    // Where a function is 0 at a point to rounding (a zero tangent at a
    // key), its computed sign may flip back and forth within a few ulps:
    // such a turn and the next of the same function cancel.
    let span = t.last().unwrap() - t[0];
    let mut kept: Vec<Turn> = Vec::with_capacity(out.len());
    for x in out {
        if let Some(i) = kept.iter().rposition(|y| y.which == x.which)
            && x.t - kept[i].t <= 1e-12 * span
        {
            kept.remove(i);
            continue;
        }
        kept.push(x);
    }
    kept
}

// ---------------------------------------------------------------- worst errors

#[derive(Default, Debug)]
struct Worst {
    bounds: f64,
    extrema_value: f64,
    extrema_t: f64,
    nearest: f64,
    on_curve: f64,
    arc_length: f64,
    quadrature: f64,
    several_minima: usize,
    curves: usize,
}

fn worse(w: &mut f64, x: f64) {
    *w = w.max(x);
}

/// One random curve against the references.
async fn check_curve(s: &Server, curve: &Value, r: &mut Rng, worst: &mut Worst) {
    let label = curve.to_string();
    let breaks = breaks(s, curve).await;
    let t = grid(&breaks);
    let g = sample_at(s, curve, &t).await;
    let dim = g.values[0].len();
    let (t_first, t_last) = (t[0], *t.last().unwrap());
    let scale = g
        .values
        .iter()
        .flatten()
        .fold(f64::MIN_POSITIVE, |m, x| m.max(x.abs()));
    let tol = TOL * scale;
    let lo: Vec<f64> = (0..dim)
        .map(|d| g.values.iter().map(|v| v[d]).fold(f64::INFINITY, f64::min))
        .collect();
    let hi: Vec<f64> = (0..dim)
        .map(|d| {
            g.values
                .iter()
                .map(|v| v[d])
                .fold(f64::NEG_INFINITY, f64::max)
        })
        .collect();

    // Two points around the curve, one on it (away from the grid).
    let mut points: Vec<Vec<f64>> = (0..2)
        .map(|_| {
            (0..dim)
                .map(|d| {
                    let e = (hi[d] - lo[d]).max(1e-3 * scale);
                    r.range(lo[d] - 0.3 * e, hi[d] + 0.3 * e)
                })
                .collect()
        })
        .collect();
    let t_on = r.range(t_first, t_last);
    points.push(sample_at(s, curve, &[t_on]).await.values[0].clone());
    let sub = {
        let (a, b) = (r.range(t_first, t_last), r.range(t_first, t_last));
        [a.min(b), a.max(b)]
    };

    let f = Functions {
        dim,
        points: &points,
    };
    let turns = turns(s, curve, &t, &g, &f).await;
    let mut at: Vec<f64> = turns.iter().map(|x| x.t).collect();
    at.extend(sub);
    let refined = sample_at(s, curve, &at).await;
    let sub_values = &refined.values[turns.len()..];

    // The answers.
    let length = {
        let mut body = curve.clone();
        body["include_arc_length"] = json!(true);
        s.sample(&body).await["length"].as_f64().unwrap()
    };
    let mut s_asked: Vec<f64> = (0..6).map(|_| r.range(0.0, length)).collect();
    s_asked.extend([0.0, length, length * 1.5 + 1.0]);
    let mut body = curve.clone();
    body["queries"] = json!([
        {"bounds": {}},
        {"bounds": {"t": sub}},
        {"extrema": {}},
        {"nearest": {"point": points[0]}},
        {"nearest": {"point": points[1]}},
        {"nearest": {"point": points[2]}},
        {"at_length": {"s": s_asked}},
        {"length": {}},
    ]);
    let reply = s.post("/v1/query", &body).await;
    assert_eq!(reply.status, 200, "{label}: {}", reply.text);
    let answers = reply.json()["answers"].clone();

    // Bounds, whole and over `sub`.
    for (i, range) in [(0, [t_first, t_last]), (1, sub)] {
        let b = &answers[i]["bounds"];
        let (min, max) = (numbers(&b["min"]), numbers(&b["max"]));
        let (t_min, t_max) = (numbers(&b["t_min"]), numbers(&b["t_max"]));
        let inside = |x: f64| range[0] <= x && x <= range[1];
        for d in 0..dim {
            let mut candidates: Vec<f64> = (0..t.len())
                .filter(|&k| inside(t[k]))
                .map(|k| g.values[k][d])
                .collect();
            candidates.extend(
                turns
                    .iter()
                    .enumerate()
                    .filter(|(_, x)| inside(x.t))
                    .map(|(k, _)| refined.values[k][d]),
            );
            if i == 1 {
                candidates.extend(sub_values.iter().map(|v| v[d]));
            }
            let r_min = candidates.iter().copied().fold(f64::INFINITY, f64::min);
            let r_max = candidates.iter().copied().fold(f64::NEG_INFINITY, f64::max);
            let e = (min[d] - r_min).abs().max((max[d] - r_max).abs());
            assert!(
                e <= tol,
                "{label}: bounds {i} dimension {d}: [{}, {}] vs the grid's [{r_min}, {r_max}] ({e:e} of scale {scale})",
                min[d],
                max[d]
            );
            worse(&mut worst.bounds, e / scale);
            // Where each side is reached, the curve has that value.
            let there = sample_at(s, curve, &[t_min[d], t_max[d]]).await;
            assert!(inside(t_min[d]) && inside(t_max[d]), "{label}: {b}");
            assert!(
                (there.values[0][d] - min[d]).abs() <= tol
                    && (there.values[1][d] - max[d]).abs() <= tol,
                "{label}: {b} vs {:?}",
                there.values
            );
        }
    }

    // Extrema: every sign change of the derivative, in t order.
    let extrema = answers[2]["extrema"]["dimensions"].as_array().unwrap();
    assert_eq!(extrema.len(), dim);
    for (d, got) in extrema.iter().enumerate() {
        let got = got.as_array().unwrap();
        // The domain's ends are not listed (a derivative that is 0 there, to
        // rounding, may show a sign change in the last cell).
        let end = 1e-12 * (t_last - t_first);
        let want: Vec<(usize, &Turn)> = turns
            .iter()
            .enumerate()
            .filter(|(_, x)| x.which == d && x.t - t_first > end && t_last - x.t > end)
            .collect();
        assert_eq!(
            got.len(),
            want.len(),
            "{label}: dimension {d}: {got:?} vs {:?}",
            want.iter()
                .map(|(k, x)| (x.t, refined.values[*k][d], x.before))
                .collect::<Vec<_>>()
        );
        let at: Vec<f64> = got.iter().map(|e| e["t"].as_f64().unwrap()).collect();
        let there = sample_at(s, curve, &at).await;
        for (i, (e, (k, x))) in got.iter().zip(&want).enumerate() {
            let kind = if x.before > 0 { "max" } else { "min" };
            let (te, ve) = (e["t"].as_f64().unwrap(), e["value"].as_f64().unwrap());
            let dt = (te - x.t).abs();
            let dv = (ve - refined.values[*k][d]).abs();
            // The value is what is checked to 1e-12: where the turn is a
            // double root of the derivative (a flat handle meeting a
            // clamped one, composite_bezier's auto clamped) the curve is
            // flat to rounding over ~sqrt(eps) of t, and any t there is
            // as right; 1e-6 of the span only pairs the lists up.
            assert!(
                e["kind"] == kind
                    && dv <= tol
                    && (there.values[i][d] - ve).abs() <= tol
                    && dt <= 1e-6 * (t_last - t_first).max(1.0),
                "{label}: dimension {d}: {e} vs t {} value {} {kind}",
                x.t,
                refined.values[*k][d]
            );
            worse(&mut worst.extrema_value, dv / scale);
            worse(&mut worst.extrema_t, dt / (t_last - t_first).max(1.0));
        }
    }

    // Nearest: every grid point and every refined root of (C - p) . C'.
    for (j, p) in points.iter().enumerate() {
        let n = &answers[3 + j]["nearest"];
        let mut best = f64::INFINITY;
        for v in &g.values {
            best = best.min(dist(v, p));
        }
        let mut minima = 0;
        for (k, x) in turns.iter().enumerate() {
            if x.which == dim + j {
                best = best.min(dist(&refined.values[k], p));
                minima += usize::from(x.before < 0);
            }
        }
        if j < 2 && minima >= 2 {
            worst.several_minima += 1;
        }
        let got = n["distance"].as_f64().unwrap();
        let e = (got - best).abs();
        assert!(
            e <= tol,
            "{label}: nearest to {p:?}: {n} vs brute force {best} ({e:e})"
        );
        let tn = n["t"].as_f64().unwrap();
        let there = sample_at(s, curve, &[tn]).await.values[0].clone();
        let value = numbers(&n["value"]);
        assert!(
            dist(&there, &value) <= tol && (dist(&value, p) - got).abs() <= tol,
            "{label}: {n} vs the curve there {there:?}"
        );
        if j == 2 {
            assert!(got <= tol, "{label}: a point on the curve: {n}");
            worse(&mut worst.on_curve, got / scale);
        } else {
            worse(&mut worst.nearest, e / scale);
        }
    }

    // at_length: /v1/sample's arc length at each answered t is the distance
    // asked (clamped to the curve's length).
    let al = &answers[6]["at_length"];
    let l_answer = al["length"].as_f64().unwrap();
    let l_query = answers[7]["length"]["length"].as_f64().unwrap();
    let l_tol = 1e-9 * length.max(f64::MIN_POSITIVE);
    assert!(
        (l_answer - length).abs() <= l_tol && (l_query - length).abs() <= l_tol,
        "{label}: lengths {l_answer} {l_query} vs {length}"
    );
    let ts = numbers(&al["t"]);
    let mut body = curve.clone();
    body["samples"] = json!({ "t": ts });
    body["include_arc_length"] = json!(true);
    let back = s.sample(&body).await;
    let (arc, values) = (numbers(&back["arc_length"]), rows(&back["values"]));
    for (k, &sk) in s_asked.iter().enumerate() {
        let e = (arc[k] - sk.min(length)).abs();
        assert!(
            e <= l_tol,
            "{label}: at_length {sk}: t {} where /v1/sample's arc length is {} ({e:e})",
            ts[k],
            arc[k]
        );
        worse(&mut worst.arc_length, e / length.max(f64::MIN_POSITIVE));
        let vk = numbers(&al["values"][k]);
        assert!(dist(&vk, &values[k]) <= tol, "{label}: {al}");
    }
    // And the length itself by Gauss-Legendre on the sampled speed, split
    // at the breaks and, in 1-D, at the turns (where |C'| has a corner).
    let mut cuts = breaks.clone();
    if dim == 1 {
        cuts.extend(turns.iter().filter(|x| x.which == 0).map(|x| x.t));
        cuts.sort_by(f64::total_cmp);
    }
    let quadrature = gauss_length(s, curve, &cuts, length).await;
    let e = (quadrature - length).abs();
    assert!(
        e <= l_tol,
        "{label}: length {length} vs Gauss-Legendre {quadrature} ({e:e})"
    );
    worse(&mut worst.quadrature, e / length.max(f64::MIN_POSITIVE));
    worst.curves += 1;
}

/// 5-point Gauss-Legendre on `[a, b]` of each interval, from the speed
/// `/v1/sample` gives (one request for all).
async fn gauss(s: &Server, curve: &Value, parts: &[(f64, f64)]) -> Vec<f64> {
    const X: [f64; 5] = [
        0.0,
        -0.538_469_310_105_683_1,
        0.538_469_310_105_683_1,
        -0.906_179_845_938_664,
        0.906_179_845_938_664,
    ];
    const W: [f64; 5] = [
        0.568_888_888_888_888_9,
        0.478_628_670_499_366_47,
        0.478_628_670_499_366_47,
        0.236_926_885_056_189_08,
        0.236_926_885_056_189_08,
    ];
    let nodes: Vec<f64> = parts
        .iter()
        .flat_map(|&(a, b)| X.iter().map(move |x| 0.5 * (a + b) + 0.5 * (b - a) * x))
        .collect();
    let at = sample_at(s, curve, &nodes).await;
    parts
        .iter()
        .enumerate()
        .map(|(i, &(a, b))| {
            0.5 * (b - a)
                * (0..5)
                    .map(|k| W[k] * norm(&at.slopes[5 * i + k]))
                    .sum::<f64>()
        })
        .collect()
}

/// The length by adaptive Gauss-Legendre on the sampled speed: 16 parts of
/// every stretch between `cuts` (where the speed may have corners), each
/// halved until its halves agree with it to 1e-14 of `length`.
async fn gauss_length(s: &Server, curve: &Value, cuts: &[f64], length: f64) -> f64 {
    let mut parts: Vec<(f64, f64)> = Vec::new();
    for w in cuts.windows(2) {
        let (a, b) = (w[0], w[1]);
        if b > a {
            parts.extend((0..16).map(|k| {
                (
                    a + (b - a) * k as f64 / 16.0,
                    a + (b - a) * (k + 1) as f64 / 16.0,
                )
            }));
        }
    }
    let mut whole = gauss(s, curve, &parts).await;
    let mut total = 0.0;
    for round in 0..30 {
        if parts.is_empty() {
            break;
        }
        let halves: Vec<(f64, f64)> = parts
            .iter()
            .flat_map(|&(a, b)| [(a, 0.5 * (a + b)), (0.5 * (a + b), b)])
            .collect();
        let h = gauss(s, curve, &halves).await;
        let (mut next, mut next_whole) = (Vec::new(), Vec::new());
        for i in 0..parts.len() {
            let (l, r) = (h[2 * i], h[2 * i + 1]);
            if (l + r - whole[i]).abs() <= 1e-14 * length || round == 29 {
                total += l + r;
            } else {
                next.extend([halves[2 * i], halves[2 * i + 1]]);
                next_whole.extend([l, r]);
            }
        }
        (parts, whole) = (next, next_whole);
    }
    total
}

async fn check_method(method: &str) {
    let s = start().await;
    let mut worst = Worst::default();
    let mut r = Rng::new(0x17 + METHODS.iter().position(|m| *m == method).unwrap() as u64);
    for dim in 1..=4 {
        for _ in 0..3 {
            let curve = random_curve(method, &mut r, dim);
            check_curve(&s, &curve, &mut r, &mut worst).await;
        }
    }
    eprintln!(
        "{method}: worst of {} curves, relative: {worst:?}",
        worst.curves
    );
    assert!(
        method == "step" || worst.several_minima > 0,
        "{method}: no point had several local minima of distance: {worst:?}"
    );
}

#[tokio::test]
async fn the_methods_are_the_registry() {
    let s = start().await;
    let r = s.get("/v1/methods").await;
    let names: Vec<String> = r.json()["methods"]
        .as_array()
        .unwrap()
        .iter()
        .map(|m| m["name"].as_str().unwrap().to_string())
        .collect();
    assert_eq!(names, METHODS, "a method this test does not know");
}

macro_rules! against_references {
    ($($name:ident),* $(,)?) => {
        $(
            #[tokio::test]
            async fn $name() {
                check_method(stringify!($name)).await;
            }
        )*
    };
}

mod bounds_extrema_nearest_length {
    use super::check_method;
    against_references!(
        step,
        linear,
        lagrange,
        hermite,
        quadratic_spline,
        cubic_spline,
        monotone_cubic,
        catmull_rom,
        kochanek_bartels,
        bezier,
        composite_bezier,
        bspline,
        animation_curve,
    );
}

// ---------------------------------------------------------------- equidistant

/// A curve mirror-symmetric about x = 0 (x odd, y even in t about 0): a U
/// whose two arms are equally near (0, 3), from keys at t and -t on
/// y = x^2 (times uneven but symmetric).
fn symmetric_curve(method: &str) -> Value {
    let t = [-2.0, -1.25, -0.5, 0.0, 0.5, 1.25, 2.0];
    let keys = |f: &dyn Fn(f64) -> Value| -> Vec<Value> { t.iter().map(|&t| f(t)).collect() };
    let on = |t: f64| json!({"t": t, "value": [t, t * t]});
    match method {
        "bezier" | "bspline" => {
            json!({"method": method, "keyframes": keys(&|t| json!({"value": [t, t * t]}))})
        }
        "hermite" => {
            json!({"method": method, "keyframes": keys(&|t| json!({"t": t, "value": [t, t * t], "tangent": [1.0, 2.0 * t]}))})
        }
        // The first piece leaves with the parabola's slope: every piece is it.
        "quadratic_spline" => {
            json!({"method": method, "params": {"start": {"slope": [1.0, -4.0]}}, "keyframes": keys(&on)})
        }
        _ => json!({"method": method, "keyframes": keys(&on)}),
    }
}

/// For every method: a point equidistant from the two arms of a symmetric
/// curve; the answer is either arm's nearest point, at the brute-force
/// distance.
#[tokio::test]
async fn nearest_to_a_point_equidistant_from_two_arms() {
    let s = start().await;
    let p = vec![0.0, 3.0];
    let mut worst = 0.0f64;
    for method in METHODS {
        let curve = symmetric_curve(method);
        let label = curve.to_string();
        let t = grid(&breaks(&s, &curve).await);
        let (t0, t1) = (t[0], *t.last().unwrap());
        let (mid, span) = (0.5 * (t0 + t1), t1 - t0);
        let g = sample_at(&s, &curve, &t).await;
        let points = [p.clone()];
        let f = Functions {
            dim: 2,
            points: &points,
        };
        let found: Vec<f64> = turns(&s, &curve, &t, &g, &f)
            .await
            .into_iter()
            .filter(|x| x.which == 2)
            .map(|x| x.t)
            .collect();
        let refined = sample_at(&s, &curve, &found).await;
        let mut candidates: Vec<(f64, f64)> = t
            .iter()
            .zip(&g.values)
            .map(|(&t, v)| (t, dist(v, &p)))
            .collect();
        candidates.extend(
            found
                .iter()
                .zip(&refined.values)
                .map(|(&t, v)| (t, dist(v, &p))),
        );
        let best = candidates.iter().map(|c| c.1).fold(f64::INFINITY, f64::min);
        // The best distance is reached on both arms (the curve's mirror
        // images agree to rounding), away from the middle.
        let near: Vec<f64> = candidates
            .iter()
            .filter(|c| c.1 <= best + 1e-12 * 4.0)
            .map(|c| c.0)
            .collect();
        let (left, right) = (
            near.iter().copied().fold(f64::INFINITY, f64::min),
            near.iter().copied().fold(f64::NEG_INFINITY, f64::max),
        );
        assert!(
            left < mid - 0.1 * span && right > mid + 0.1 * span,
            "{label}: the test's curve is not equidistant: best {best} at {near:?}"
        );
        let mut body = curve.clone();
        body["queries"] = json!([{"nearest": {"point": p}}]);
        let r = s.post("/v1/query", &body).await;
        assert_eq!(r.status, 200, "{label}: {}", r.text);
        let n = r.json()["answers"][0]["nearest"].clone();
        let (tn, got) = (n["t"].as_f64().unwrap(), n["distance"].as_f64().unwrap());
        // 4 is the curve's scale (its largest coordinate).
        assert!(
            (got - best).abs() <= TOL * 4.0,
            "{label}: {n} vs brute force {best}"
        );
        let there = sample_at(&s, &curve, &[tn]).await.values[0].clone();
        assert!(
            (dist(&there, &p) - best).abs() <= TOL * 4.0 && (tn - mid).abs() > 0.1 * span,
            "{label}: {n}: the curve there is {there:?}"
        );
        worst = worst.max((got - best).abs() / 4.0);
    }
    eprintln!("equidistant: worst distance error {worst:e} of the scale");
}

// ---------------------------------------------------------------- hull

/// Andrew's monotone chain: the extreme points counter-clockwise from the
/// lowest x (then y), collinear points left out.
fn chain(points: &[Vec<f64>]) -> Vec<Vec<f64>> {
    let mut p: Vec<&Vec<f64>> = points.iter().collect();
    p.sort_by(|a, b| a[0].total_cmp(&b[0]).then(a[1].total_cmp(&b[1])));
    p.dedup();
    if p.len() < 3 {
        return p.into_iter().cloned().collect();
    }
    let cross = |o: &[f64], a: &[f64], b: &[f64]| {
        (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
    };
    let mut hull: Vec<&Vec<f64>> = Vec::new();
    for pass in 0..2 {
        let start = hull.len();
        let order: Vec<&Vec<f64>> = if pass == 0 {
            p.clone()
        } else {
            p.iter().rev().copied().collect()
        };
        for q in order {
            while hull.len() >= start + 2
                && cross(hull[hull.len() - 2], hull[hull.len() - 1], q) <= 0.0
            {
                hull.pop();
            }
            hull.push(q);
        }
        hull.pop();
    }
    hull.into_iter().cloned().collect()
}

/// Every plane through three points with all points on one side: its
/// triangle, turned counter-clockwise seen from outside. O(n^4), for the
/// few points of a test in general position.
fn facets(p: &[Vec<f64>]) -> Vec<[usize; 3]> {
    let sub = |a: &[f64], b: &[f64]| [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
    let det = |a: [f64; 3], b: [f64; 3], c: [f64; 3]| {
        a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0])
            + a[2] * (b[0] * c[1] - b[1] * c[0])
    };
    let mut out = Vec::new();
    for i in 0..p.len() {
        for j in i + 1..p.len() {
            for k in j + 1..p.len() {
                let (u, v) = (sub(&p[j], &p[i]), sub(&p[k], &p[i]));
                let (mut above, mut below) = (false, false);
                for (l, q) in p.iter().enumerate() {
                    if l == i || l == j || l == k {
                        continue;
                    }
                    let s = det(u, v, sub(q, &p[i]));
                    above |= s > 0.0;
                    below |= s < 0.0;
                }
                if !(above && below) {
                    // All below: (i, j, k) turns counter-clockwise from outside.
                    out.push(if above { [i, k, j] } else { [i, j, k] });
                }
            }
        }
    }
    out
}

/// The outward unit normals of the triangles and a point of each, slivers
/// left out: a triangle whose widest angle's sine is under 1e-6 (three
/// points in line to rounding) has a normal of rounding noise, and its
/// neighbours bound the hull there; over 1e-6 the normal is good to 1e-10.
fn walls(p: &[Vec<f64>], faces: &[[usize; 3]]) -> Vec<([f64; 3], [f64; 3])> {
    let sub = |a: &[f64], b: &[f64]| [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
    let mut out = Vec::new();
    for f in faces {
        let [x, y, z] = [&p[f[0]], &p[f[1]], &p[f[2]]];
        let l = |a: &[f64], b: &[f64]| norm(&sub(a, b));
        // From the corner opposite the longest edge.
        let (a, b, c) = match [l(y, z), l(z, x), l(x, y)] {
            [e, g, k] if e >= g && e >= k => (x, y, z),
            [_, g, k] if g >= k => (y, z, x),
            _ => (z, x, y),
        };
        let (u, v) = (sub(b, a), sub(c, a));
        let n = [
            u[1] * v[2] - u[2] * v[1],
            u[2] * v[0] - u[0] * v[2],
            u[0] * v[1] - u[1] * v[0],
        ];
        let nn = norm(&n);
        if nn > 1e-6 * norm(&u) * norm(&v) {
            out.push(([n[0] / nn, n[1] / nn, n[2] / nn], [a[0], a[1], a[2]]));
        }
    }
    out
}

/// How far `q` is past the walls (negative inside).
fn excess(walls: &[([f64; 3], [f64; 3])], q: &[f64]) -> f64 {
    walls
        .iter()
        .map(|(n, a)| (0..3).map(|i| n[i] * (q[i] - a[i])).sum::<f64>())
        .fold(f64::NEG_INFINITY, f64::max)
}

/// The volume of the hull of `p` from its supporting planes (`walls`, one
/// per facet): each distinct plane once, its face the 2-D hull of the points
/// on it (to `tol`), a cone from the centroid. Unlike summing the facets,
/// nearly coplanar points (that give a plane several overlapping triangles)
/// count once.
fn plane_volume(p: &[Vec<f64>], walls: &[([f64; 3], [f64; 3])], tol: f64) -> f64 {
    let dot = |a: &[f64], b: &[f64]| a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    let n_points = p.len() as f64;
    let c: Vec<f64> = (0..3)
        .map(|i| p.iter().map(|q| q[i]).sum::<f64>() / n_points)
        .collect();
    let mut planes: Vec<([f64; 3], f64)> = Vec::new();
    for (n, a) in walls {
        let d = dot(n, a);
        if !planes
            .iter()
            .any(|(m, e)| dot(n, m) > 1.0 - 1e-9 && (d - e).abs() <= tol)
        {
            planes.push((*n, d));
        }
    }
    let mut volume = 0.0;
    for (n, d) in planes {
        // A basis of the plane.
        let e = if n[0].abs() < 0.6 {
            [1.0, 0.0, 0.0]
        } else {
            [0.0, 1.0, 0.0]
        };
        let u = [
            n[1] * e[2] - n[2] * e[1],
            n[2] * e[0] - n[0] * e[2],
            n[0] * e[1] - n[1] * e[0],
        ];
        let un = norm(&u);
        let u = [u[0] / un, u[1] / un, u[2] / un];
        let v = [
            n[1] * u[2] - n[2] * u[1],
            n[2] * u[0] - n[0] * u[2],
            n[0] * u[1] - n[1] * u[0],
        ];
        let flat: Vec<Vec<f64>> = p
            .iter()
            .filter(|q| (dot(&n, q) - d).abs() <= tol)
            .map(|q| vec![dot(&u, q), dot(&v, q)])
            .collect();
        let ring = chain(&flat);
        let area: f64 = (0..ring.len())
            .map(|k| {
                let (a, b) = (&ring[k], &ring[(k + 1) % ring.len()]);
                0.5 * (a[0] * b[1] - a[1] * b[0])
            })
            .sum();
        volume += area.abs() * (d - dot(&n, &c)) / 3.0;
    }
    volume
}

/// The volume inside counter-clockwise (from outside) triangles.
fn volume(p: &[Vec<f64>], faces: &[[usize; 3]]) -> f64 {
    faces
        .iter()
        .map(|&[a, b, c]| {
            let (a, b, c) = (&p[a], &p[b], &p[c]);
            (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0])
                + a[2] * (b[0] * c[1] - b[1] * c[0]))
                / 6.0
        })
        .sum()
}

/// The control points: the keys (bezier, bspline), or every piece's four
/// from `/v1/coefficients` in the Bernstein basis (composite_bezier).
async fn control_points(s: &Server, curve: &Value) -> Vec<Vec<f64>> {
    if curve["method"] == "composite_bezier" {
        let mut body = curve.clone();
        body["basis"] = json!("bernstein");
        let c = s.coefficients(&body).await;
        let mut out = Vec::new();
        for g in c["segments"].as_array().unwrap() {
            let rows = rows(&g["coefficients"]);
            for k in 0..rows[0].len() {
                out.push(rows.iter().map(|r| r[k]).collect());
            }
        }
        out
    } else {
        curve["keyframes"]
            .as_array()
            .unwrap()
            .iter()
            .map(|k| numbers(&k["value"]))
            .collect()
    }
}

/// One hull answer against the test's own hull, and a dense sampling of
/// the curve inside the test's own hull.
async fn check_hull(s: &Server, curve: &Value, worst: &mut [f64; 2]) -> bool {
    let label = curve.to_string();
    let mut points = control_points(s, curve).await;
    let dim = points[0].len();
    // Pieces share their ends, a closed B-spline its first point.
    points.sort_by(|a, b| {
        a.iter()
            .zip(b)
            .fold(std::cmp::Ordering::Equal, |o, (x, y)| {
                o.then(x.total_cmp(y))
            })
    });
    points.dedup();
    if points.len() <= dim {
        return false;
    }
    let scale = points.iter().flatten().fold(0.0f64, |m, x| m.max(x.abs()));
    let tol = TOL * scale;
    let mut body = curve.clone();
    body["queries"] = json!([{"hull": {}}]);
    let r = s.post("/v1/query", &body).await;
    assert_eq!(r.status, 200, "{label}: {}", r.text);
    let h = r.json()["answers"][0]["hull"].clone();
    let vertices = rows(&h["vertices"]);
    let mut body = curve.clone();
    body["samples"] = json!({"count": 20_001});
    let samples = rows(&s.sample(&body).await["values"]);
    // Points in line (or in a plane) to rounding, as a straight
    // composite_bezier piece's keys and handles are: the hull is flat, its
    // rank for exact predicates either; the curve must be found inside.
    let a = &points[0];
    let b = points
        .iter()
        .fold(a, |m, p| if dist(p, a) > dist(m, a) { p } else { m });
    let ab: Vec<f64> = (0..dim).map(|d| b[d] - a[d]).collect();
    let off_line = |p: &Vec<f64>| {
        let ap: Vec<f64> = (0..dim).map(|d| p[d] - a[d]).collect();
        let s = (0..dim).map(|d| ap[d] * ab[d]).sum::<f64>()
            / (0..dim).map(|d| ab[d] * ab[d]).sum::<f64>();
        norm(&(0..dim).map(|d| ap[d] - s * ab[d]).collect::<Vec<_>>())
    };
    let flat = dim >= 2 && points.iter().all(|p| off_line(p) <= tol);
    if flat {
        assert!(
            samples.iter().all(|p| off_line(p) <= tol),
            "{label}: a straight curve"
        );
        assert_eq!(h["contains_curve"], true, "{label}: {h}");
        return true;
    }
    assert_eq!(h["rank"].as_u64().unwrap() as usize, dim, "{label}: {h}");
    // How far the curve's samples get outside the test's hull (negative:
    // inside), along each wall's unit normal.
    let mut outside = f64::NEG_INFINITY;
    match dim {
        1 => {
            let lo = points.iter().map(|p| p[0]).fold(f64::INFINITY, f64::min);
            let hi = points
                .iter()
                .map(|p| p[0])
                .fold(f64::NEG_INFINITY, f64::max);
            let mut got = vertices.iter().map(|v| v[0]).collect::<Vec<_>>();
            got.sort_by(f64::total_cmp);
            assert_eq!(got, vec![lo, hi], "{label}: {h}");
            for v in &samples {
                outside = outside.max(lo - v[0]).max(v[0] - hi);
            }
        }
        2 => {
            let want = chain(&points);
            assert_eq!(
                vertices, want,
                "{label}: the hull's vertices, counter-clockwise from the lowest x"
            );
            for v in &samples {
                let mut worst_wall = f64::NEG_INFINITY;
                for k in 0..want.len() {
                    let (a, b) = (&want[k], &want[(k + 1) % want.len()]);
                    let (ex, ey) = (b[0] - a[0], b[1] - a[1]);
                    // Right of the edge is outside.
                    let d = -(ex * (v[1] - a[1]) - ey * (v[0] - a[0])) / ex.hypot(ey);
                    worst_wall = worst_wall.max(d);
                }
                outside = outside.max(worst_wall);
            }
        }
        _ => {
            let own = facets(&points);
            let faces: Vec<[usize; 3]> = h["faces"]
                .as_array()
                .unwrap()
                .iter()
                .map(|f| {
                    let f = numbers(f);
                    [f[0] as usize, f[1] as usize, f[2] as usize]
                })
                .collect();
            let (own_walls, got_walls) = (walls(&points, &own), walls(&vertices, &faces));
            // The same extreme points, but for points on the boundary to
            // rounding (a smooth key in line with its handles: extreme in
            // one hull's arithmetic and not in the other's).
            let key = |a: &&Vec<f64>, b: &&Vec<f64>| {
                a.iter()
                    .zip(b.iter())
                    .fold(std::cmp::Ordering::Equal, |o, (x, y)| {
                        o.then(x.total_cmp(y))
                    })
            };
            let mut want: Vec<&Vec<f64>> = own.iter().flatten().map(|&i| &points[i]).collect();
            want.sort_by(key);
            want.dedup();
            for v in &want {
                assert!(
                    vertices.contains(v) || excess(&got_walls, v).abs() <= tol,
                    "{label}: the extreme point {v:?} is not on the answer's hull {h}"
                );
            }
            for v in &vertices {
                assert!(
                    want.contains(&v) || excess(&own_walls, v).abs() <= tol,
                    "{label}: the answer's vertex {v:?} is not extreme: {want:?}"
                );
            }
            // The answer's faces: every point on their inner side, each edge
            // once each way (a closed surface), the same volume.
            let mut edges = std::collections::HashMap::new();
            for &[a, b, c] in &faces {
                for e in [(a, b), (b, c), (c, a)] {
                    *edges.entry(e).or_insert(0) += 1;
                }
            }
            for q in &points {
                let d = excess(&got_walls, q);
                assert!(
                    d <= tol,
                    "{label}: a control point {d:e} outside the answer's hull"
                );
            }
            assert!(
                edges
                    .iter()
                    .all(|(&(a, b), &n)| n == 1 && edges.get(&(b, a)) == Some(&1)),
                "{label}: the faces do not close: {edges:?}"
            );
            let (v_got, v_want) = (
                volume(&vertices, &faces),
                plane_volume(&points, &own_walls, tol),
            );
            assert!(
                (v_got - v_want).abs() <= 1e-12 * v_want,
                "{label}: volume {v_got} vs {v_want}"
            );
            for v in &samples {
                outside = outside.max(excess(&own_walls, v));
            }
        }
    }
    assert!(
        outside <= tol,
        "{label}: a sample of the curve is {outside:e} outside the hull (scale {scale})"
    );
    assert_eq!(h["contains_curve"], true, "{label}: {h}");
    worst[0] = worst[0].max(outside / scale);
    true
}

#[tokio::test]
async fn hull_against_the_tests_own_hull() {
    let s = start().await;
    let mut r = Rng::new(0x4817);
    let mut worst = [f64::NEG_INFINITY; 2];
    let mut checked = 0;
    for method in ["bezier", "bspline", "composite_bezier"] {
        for dim in 1..=3 {
            for _ in 0..4 {
                let mut curve = random_curve(method, &mut r, dim);
                // Few control points, for the O(n^4) facets.
                if let Some(keys) = curve["keyframes"].as_array_mut() {
                    let cap = if method == "composite_bezier" { 5 } else { 14 };
                    keys.truncate(cap.max(2));
                }
                if method == "bspline" {
                    let n = curve["keyframes"].as_array().unwrap().len();
                    let closed = curve["params"]["closed"] == true;
                    let degree = curve["params"]["degree"].as_u64().unwrap() as usize;
                    if n < degree + 1 + usize::from(closed) {
                        continue;
                    }
                    if let Some(w) = curve["params"]
                        .get_mut("weights")
                        .and_then(Value::as_array_mut)
                    {
                        w.truncate(n);
                    }
                    if closed {
                        let first = curve["keyframes"][0].clone();
                        curve["keyframes"][n - 1] = first;
                    }
                }
                checked += usize::from(check_hull(&s, &curve, &mut worst).await);
            }
        }
    }
    eprintln!(
        "hull: {checked} curves; samples at most {:e} of the scale outside",
        worst[0]
    );
    // 36 curves are drawn; a B-spline with too few keys for its degree, or
    // points with too few distinct ones to span their dimension, are
    // skipped. Most must be checked, or the test tests nothing.
    assert!(checked >= 30, "only {checked} of 36 curves were checked");
}

/// Found by the hull check (both answered `contains_curve: false`): a
/// composite_bezier's smooth key lies in line
/// with its two handles, and the hull had a sliver face through the three
/// whose normal (rounding noise) put the curve outside: `contains_curve`
/// was false.
#[tokio::test]
async fn hull_of_a_smooth_key_between_its_handles() {
    let s = start().await;
    let curve = json!({"method": "composite_bezier", "params": {"auto": "smooth"}, "keyframes": [
        {"t": -0.4033255242259468, "value": [-4.246949527183109, 9.145184439399, -3.99600992233224]},
        {"t": -0.008135186648588144, "value": [-3.346352354952407, 6.807766273137597, -0.18968308766447928]},
        {"t": 0.8031359310832953, "value": [-5.380704426764993, 9.896740640088929, -4.446399312916684],
         "out_handle": [-3.544851760739793, 6.803689194052613, -6.7780310671928925]},
        {"t": 1.9585030062529525, "value": [-4.855053539672492, 9.518635490759916, -2.748000112674599]}]});
    let mut worst = [f64::NEG_INFINITY; 2];
    assert!(check_hull(&s, &curve, &mut worst).await);
    // Two keys: the piece is straight, its keys and handles in line to
    // rounding, a "plane" hull of rank 2 whose plane was noise.
    let straight = json!({"method": "composite_bezier", "keyframes": [
        {"t": -0.393427265363, "value": [-0.4807425394364324, -0.8536584963554775, 0.8866840213895086]},
        {"t": 0.27616871988384606, "value": [-0.9485771810740857, 0.7417606981943126, -0.7737994881037364]}]});
    assert!(check_hull(&s, &straight, &mut worst).await);
}
