//! Interpolating methods reproduce their keys bit for bit, also the last
//! one, and a grid's ends are the domain's ends exactly; a t within a few
//! ulp of an end counts as the end.

mod common;

use common::{floats, start};
use serde_json::{Value, json};

/// Keys whose values and times are not exact in binary (0.1, 1/3, ...).
fn keys(with_tangent: bool) -> Vec<Value> {
    let ts = [0.1, 0.7, 1.3, 3.1, 4.0000000000000001];
    let vs = [
        [0.1, 4.0],
        [1.0 / 3.0, -2.2],
        [2.7, 0.3],
        [-1.1, 4.4],
        [4.0, 1.0 / 7.0],
    ];
    ts.iter()
        .zip(vs)
        .map(|(t, v)| {
            let mut k = json!({"t": t, "value": v});
            if with_tangent {
                k["tangent"] = json!([0.3, -1.7]);
            }
            k
        })
        .collect()
}

#[tokio::test]
async fn every_interpolating_method_returns_its_keys_bit_for_bit() {
    let s = start().await;
    let catalogue = s.get("/v1/methods").await.json();
    let mut checked = 0;
    for m in catalogue["methods"].as_array().unwrap() {
        if m["kind"] != "interpolating" {
            continue;
        }
        let name = m["name"].as_str().unwrap();
        let tangent = m["keyframe_fields"]
            .as_array()
            .unwrap()
            .contains(&json!("tangent"))
            && name == "hermite";
        let keys = keys(tangent);
        let times: Vec<Value> = keys.iter().map(|k| k["t"].clone()).collect();
        for params in [json!({}), json!({"alpha": 0.5})] {
            if params != json!({}) && name != "catmull_rom" {
                continue;
            }
            for samples in [json!({"t": times}), json!({"count": 7}), json!({"fps": 24})] {
                let r = s
                    .sample(&json!({"method": name, "params": params, "keyframes": keys, "samples": samples}))
                    .await;
                let t = floats(&r["t"]);
                let values = r["values"].as_array().unwrap();
                // The first and the last sample are the domain's ends, exactly.
                assert_eq!(t[0], 0.1, "{name} {samples}");
                assert_eq!(*t.last().unwrap(), 4.0, "{name} {samples}");
                for key in &keys {
                    let kt = key["t"].as_f64().unwrap();
                    if let Some(i) = t.iter().position(|&x| x == kt) {
                        assert_eq!(
                            floats(&values[i]),
                            floats(&key["value"]),
                            "{name} {params} at t = {kt}"
                        );
                    }
                }
                // The end key is among the samples of every grid.
                assert_eq!(
                    floats(values.last().unwrap()),
                    floats(&keys[4]["value"]),
                    "{name} {samples}"
                );
            }
        }
        checked += 1;
    }
    assert!(checked >= 9, "only {checked} interpolating methods");
}

#[tokio::test]
async fn a_t_a_few_ulp_past_an_end_is_the_end() {
    let s = start().await;
    let keys = json!([{"t": 0, "value": 0}, {"t": 2, "value": 4}]);
    let past = f64::from_bits(2f64.to_bits() + 3);
    let before = -f64::from_bits(2);
    let far = f64::from_bits(2f64.to_bits() + 5);
    let r = s
        .sample(&json!({"method": "linear", "keyframes": keys, "samples": {"t": [past, before, far]}, "derivatives": 1}))
        .await;
    // The asked-for times are echoed; the first two are evaluated at the
    // ends, with the end slope (2), not the zero slope of a clamped sample.
    assert_eq!(floats(&r["t"]), vec![past, before, far]);
    assert_eq!(r["values"], json!([[4.0], [0.0], [4.0]]));
    assert_eq!(r["derivatives"], json!([[2.0], [2.0], [0.0]]));
    // extrapolate "error" accepts them too.
    let r = s
        .post(
            "/v1/sample",
            &json!({"method": "linear", "keyframes": keys, "samples": {"t": [past, before]}, "extrapolate": "error"}),
        )
        .await;
    assert_eq!(r.status, 200, "{}", r.text);
}
