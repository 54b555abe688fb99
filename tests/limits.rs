//! Limits agree with themselves: the sample limit is checked against the
//! grid that is produced, and the keyframe limit fits the body limit.

mod common;

use clap::Parser;
use common::{start, start_with};
use inbetween::Config;
use serde_json::json;

fn config(args: &[&str]) -> Config {
    Config::parse_from(std::iter::once("inbetween").chain(args.iter().copied()))
}

#[tokio::test]
async fn the_sample_limit_counts_the_grid_that_is_produced() {
    let s = start_with(config(&["--max-samples", "25"])).await;
    let keys = json!([{"t": 0, "value": 0}, {"t": 1, "value": 1}]);
    // 24 fps over [0, 1] is 25 frames, the end on the grid: within the limit.
    for samples in [
        json!({"fps": 24}),
        json!({"step": 1.0 / 24.0}),
        json!({"count": 25}),
    ] {
        let r = s
            .sample(&json!({"method": "linear", "keyframes": keys, "samples": samples}))
            .await;
        assert_eq!(r["count"], 25, "{samples}");
    }
    let camera = json!({"keyframes": [
        {"t": 0, "position": [0, 0, 0], "orientation": [0, 0, 0, 1]},
        {"t": 1, "position": [1, 0, 0], "orientation": [0, 0, 0, 1]}], "fps": 24});
    let r = s.post("/v1/camera-path", &camera).await;
    assert_eq!(r.status, 200, "{}", r.text);
    assert_eq!(r.json()["count"], 25);
    // One more is over: 26 points, or 24 regular frames and the end appended.
    for (samples, pointer) in [
        (json!({"count": 26}), "/samples/count"),
        (json!({"fps": 25}), "/samples/fps"),
        (json!({"step": 0.041}), "/samples/step"),
    ] {
        s.post(
            "/v1/sample",
            &json!({"method": "linear", "keyframes": keys, "samples": samples}),
        )
        .await
        .assert_problem(413, Some(pointer));
    }
}

#[tokio::test]
async fn the_keyframe_limit_fits_the_default_body_limit_in_4d_at_full_precision() {
    let limits = Config::defaults();
    let n = limits.max_keyframes;
    // The longest an f64 is written: 24 characters.
    let wide = |x: f64| format!("{x:.16e}");
    assert_eq!(wide(-1.2345678901234567e-100).len(), 24);
    let mut body = String::from(r#"{"method":"linear","samples":{"count":2},"keyframes":["#);
    for i in 0..n {
        if i > 0 {
            body.push(',');
        }
        let t = (i as f64 + 1.0) * 1.2345678901234567e-100;
        let v = -9.876543210987654e-100 * (i % 7 + 1) as f64;
        body.push_str(&format!(
            r#"{{"t":{},"value":[{},{},{},{}]}}"#,
            wide(t),
            wide(v),
            wide(v),
            wide(v),
            wide(v)
        ));
    }
    body.push_str("]}");
    assert!(body.len() > 13_000_000, "{} bytes", body.len());
    assert!(body.len() <= limits.max_body_bytes, "{} bytes", body.len());
    let s = start().await;
    let r = s.post_raw("/v1/sample", "application/json", body).await;
    assert_eq!(r.status, 200, "{}", &r.text[..r.text.len().min(300)]);
}

#[tokio::test]
async fn the_query_limit_is_a_flag_and_a_413_at_the_list() {
    let s = start_with(config(&["--max-queries", "3"])).await;
    let body = |n: usize| {
        json!({"method": "linear",
               "keyframes": [{"t": 0, "value": 0}, {"t": 2, "value": 4}],
               "queries": vec![json!({"length": {}}); n]})
    };
    // Three queries are within it, each answered (the line rises by 4).
    let r = s.post("/v1/query", &body(3)).await;
    assert_eq!(r.status, 200, "{}", r.text);
    let answers = r.json()["answers"].as_array().cloned().unwrap_or_default();
    assert_eq!(answers.len(), 3, "{}", r.text);
    for a in &answers {
        assert_eq!(a["length"]["length"], 4.0, "{a}");
    }
    // A fourth is over, and the problem names the list and the limit.
    let p = s
        .post("/v1/query", &body(4))
        .await
        .assert_problem(413, Some("/queries"));
    let detail = p["detail"].as_str().unwrap_or_default();
    assert!(
        detail.contains("4 queries") && detail.contains("limit of 3"),
        "{detail}"
    );
}
