//! `animation_curve`'s eased segments, to second derivatives, against the
//! published formulas (issue 38): every Penner family (quad, cubic, quart,
//! quint, sine, expo, circ, back, elastic, bounce) with every easing (in,
//! out, in_out, and auto), back with overshoots other than the default,
//! elastic with its key defaults (amplitude 0.8, period 4.1), an amplitude
//! above the change (the asin branch), one below it (the blend), 0 and 0
//! (easing.c's own defaults), and two dimensions that take different
//! branches. `blender_fcurves.json` holds Blender's values only and the unit
//! test's finite differences hold the second derivative to 1e-2; here value,
//! derivative and second derivative are held to 1e-10.
//!
//! The fixture is made by `python3 tests/fixtures/make_eased_derivatives_fixture.py`
//! (mpmath only): Penner's easing equations as Blender 3.4's
//! `blenlib/intern/easing.c` writes them (Blender's normalised expo,
//! back's x1.525 in-out, elastic's USE_ELASTIC_BLEND), written from that
//! source and not from this crate, evaluated at 50 digits with `mpmath.diff`
//! for d/dt and d2/dt2 (checked against the same at 80 digits). The script
//! also asserts that its formulas give Blender 3.4.1's own `fcurve.evaluate`
//! values of `blender_fcurves.json` to f32 precision, on every eased segment
//! there. Each case is one eased segment (key 1 at t = 1, value 2, to key 2
//! at t = 3.5, value -4) between linear segments before and after it,
//! sampled at 9 to 11 times strictly inside it and at least 1% of
//! the segment away from every point where the formula is not twice
//! differentiable (in-out midpoints, bounce's contacts, elastic's blend
//! edge, circ's vertical tangents; 4% there), with samples inside the
//! elastic blend as well.

mod common;

use std::collections::BTreeSet;

use common::start;
use serde_json::Value;

/// The tolerance, as a share of the scale of each case's field (values,
/// first or second derivatives) in each dimension: the largest |reference|
/// of that field over the case's samples, and at least 1.
///
/// Not each sample's own |reference|: the service evaluates in f64, and
/// its error is a few ulps of the terms it sums, which have the size of the
/// field over the whole segment (change x (rate)^k: up to several hundred
/// for elastic's and expo's d2, where exp(10 ln 2 u) and the sine's 2 pi /
/// period multiply), not of a value that passes through zero between them
/// (a d2 at an inflection, elastic's swing at a crossing). The floor of 1
/// keeps a field that is small everywhere (expo near its flat start, the
/// constant stretch of elastic with amplitude 0) to an absolute 1e-10: the
/// keys' values are of order 1. The mpmath references are exact to the last
/// bit of an f64, so 1e-10 leaves a wide margin for rounding and still
/// catches any wrong constant, branch or chain-rule factor (those are of
/// order 1 of the scale).
const WITHIN: f64 = 1e-10;

const FAMILIES: [&str; 10] = [
    "quad", "cubic", "quart", "quint", "sine", "expo", "circ", "back", "elastic", "bounce",
];

/// Every number of a JSON value, nested arrays (rows) flattened.
fn numbers(v: &Value) -> Vec<f64> {
    match v {
        Value::Array(items) => items.iter().flat_map(numbers).collect(),
        Value::Number(n) => vec![n.as_f64().unwrap()],
        other => panic!("not a number or array: {other}"),
    }
}

#[tokio::test]
async fn eased_values_and_derivatives_are_the_formulas() {
    let fixture: Value =
        serde_json::from_str(include_str!("fixtures/eased_derivatives.json")).unwrap();
    let cases = fixture["cases"].as_array().unwrap();
    assert!(cases.len() >= 58, "{} cases", cases.len());
    // Every family with every easing, and the parameters that change a
    // formula's branch.
    let mut seen = BTreeSet::new();
    for case in cases {
        let key = &case["request"]["keyframes"][1];
        seen.insert(format!(
            "{} {}",
            key["interpolation"].as_str().unwrap(),
            key["easing"].as_str().unwrap()
        ));
    }
    for family in FAMILIES {
        for easing in ["in", "out", "in_out", "auto"] {
            assert!(
                seen.contains(&format!("{family} {easing}")),
                "no {family} {easing}"
            );
        }
    }
    for field in ["back", "amplitude", "period"] {
        assert!(
            cases
                .iter()
                .any(|c| c["request"]["keyframes"][1].get(field).is_some()),
            "no case sets {field}"
        );
    }

    let s = start().await;
    // The worst error of values, d1 and d2, as a share of the scale.
    let mut worst = [(); 3].map(|_| (0.0_f64, String::new()));
    for case in cases {
        let name = case["name"].as_str().unwrap();
        let request = &case["request"];
        let times = numbers(&request["samples"]["t"]);
        let (t0, t1) = (
            request["keyframes"][1]["t"].as_f64().unwrap(),
            request["keyframes"][2]["t"].as_f64().unwrap(),
        );
        assert!(
            times.len() >= 9 && times.iter().all(|&t| t0 < t && t < t1),
            "{name}: samples {times:?} not inside the eased segment ({t0}, {t1})"
        );
        let answer = s.sample(request).await;
        for (k, (ours, field)) in [
            ("values", "values"),
            ("d1", "derivatives"),
            ("d2", "second_derivatives"),
        ]
        .into_iter()
        .enumerate()
        {
            let want = numbers(&case[ours]);
            let got = numbers(&answer[field]);
            assert_eq!(got.len(), want.len(), "{name}: {field}");
            let dims = want.len() / times.len();
            assert_eq!(dims * times.len(), want.len(), "{name}: {ours}");
            for d in 0..dims {
                let scale = want
                    .iter()
                    .skip(d)
                    .step_by(dims)
                    .fold(1.0_f64, |m, v| m.max(v.abs()));
                for (i, &t) in times.iter().enumerate() {
                    let (a, b) = (got[i * dims + d], want[i * dims + d]);
                    let share = (a - b).abs() / scale;
                    if share > worst[k].0 || !share.is_finite() {
                        worst[k] = (share, format!("{name} at t = {t}: {a} vs {b}"));
                    }
                    assert!(
                        share <= WITHIN,
                        "{name}: {field} at t = {t} (dimension {d}): {a} vs the formula's {b}, \
                         {share:e} of the scale {scale}"
                    );
                }
            }
        }
    }
    for (k, what) in ["value", "d1", "d2"].iter().enumerate() {
        eprintln!(
            "worst {what} error, as a share of its scale: {:.2e} ({})",
            worst[k].0, worst[k].1
        );
    }
}
