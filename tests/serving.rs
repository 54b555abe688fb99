//! Serving as service meshes and front-ends expect (issue 16): HTTP/2 with
//! prior knowledge (h2c) beside HTTP/1.1 on one port, request ids on every
//! answer, and the binary's own health check.

mod common;

use common::start;
use serde_json::{Value, json};

fn h2c() -> reqwest::Client {
    reqwest::Client::builder()
        .no_proxy()
        .http2_prior_knowledge()
        .build()
        .unwrap()
}

fn keys() -> Value {
    let keys: Vec<Value> = (0..12)
        .map(|i| json!({"t": i as f64 * 0.5, "value": [(i as f64).sin(), (i as f64 * 0.3).cos(), 0.1 * i as f64]}))
        .collect();
    json!(keys)
}

#[tokio::test]
async fn h2c_and_http1_get_the_same_bytes() {
    let s = start().await;
    let h2 = h2c();
    let health = h2.get(s.url("/healthz")).send().await.unwrap();
    assert_eq!(health.version(), reqwest::Version::HTTP_2);
    assert_eq!(health.status(), 200);
    let bodies = [
        json!({"method": "cubic_spline", "keyframes": keys(), "samples": {"count": 50}, "derivatives": 1}),
        // Large enough to be streamed.
        json!({"method": "catmull_rom", "keyframes": keys(), "samples": {"count": 60_000}, "derivatives": 2}),
    ];
    for body in &bodies {
        for accept in ["application/json", "application/x-ndjson", "text/csv"] {
            let over_h2 = h2
                .post(s.url("/v1/sample"))
                .header("accept", accept)
                .json(body)
                .send()
                .await
                .unwrap();
            assert_eq!(over_h2.version(), reqwest::Version::HTTP_2);
            assert_eq!(over_h2.status(), 200);
            let over_h2 = over_h2.bytes().await.unwrap();
            let over_h1 = s
                .client
                .post(s.url("/v1/sample"))
                .header("accept", accept)
                .json(body)
                .send()
                .await
                .unwrap();
            assert_eq!(over_h1.version(), reqwest::Version::HTTP_11);
            let over_h1 = over_h1.bytes().await.unwrap();
            assert!(
                over_h2 == over_h1,
                "{accept}: {} vs {} bytes",
                over_h2.len(),
                over_h1.len()
            );
        }
    }
    // An error over h2c is a problem like any other.
    let r = h2
        .post(s.url("/v1/sample"))
        .json(
            &json!({"method": "linear", "keyframes": [{"t": 1, "value": 0}, {"t": 0, "value": 1}]}),
        )
        .send()
        .await
        .unwrap();
    assert_eq!(r.status(), 422);
    assert_eq!(r.headers()["content-type"], "application/problem+json");
    let p: Value = r.json().await.unwrap();
    assert_eq!(p["pointer"], "/keyframes/1/t");
}

#[tokio::test]
async fn every_answer_carries_a_request_id() {
    let s = start().await;
    // The client's id is repeated, in the header and in a problem's instance.
    let r = s
        .client
        .post(s.url("/v1/sample"))
        .header("x-request-id", "trace-42.a_b~c")
        .json(&json!({"method": "linear", "keyframes": []}))
        .send()
        .await
        .unwrap();
    assert_eq!(r.headers()["x-request-id"], "trace-42.a_b~c");
    let p: Value = r.json().await.unwrap();
    assert_eq!(p["instance"], "urn:x-request-id:trace-42.a_b~c");
    // One that cannot be repeated safely is replaced; without one, one is made.
    let mut seen = std::collections::HashSet::new();
    for given in [Some("has space"), Some(&"x".repeat(200)[..]), None] {
        let mut req = s.client.get(s.url("/healthz"));
        if let Some(g) = given {
            req = req.header("x-request-id", g);
        }
        let r = req.send().await.unwrap();
        let id = r.headers()["x-request-id"].to_str().unwrap().to_string();
        assert!(
            !id.is_empty() && id.len() <= 128 && Some(id.as_str()) != given,
            "{id}"
        );
        assert!(seen.insert(id), "ids repeat");
    }
    // Also on a 404.
    let r = s.client.get(s.url("/nowhere")).send().await.unwrap();
    assert!(r.headers().contains_key("x-request-id"));
}

#[tokio::test]
async fn the_healthcheck_subcommand_asks_readyz() {
    let s = start().await;
    let addr = s.base.trim_start_matches("http://").to_string();
    let run = |addr: &str| {
        std::process::Command::new(env!("CARGO_BIN_EXE_inbetween"))
            .args(["healthcheck", "--addr", addr, "--timeout-ms", "10000"])
            .env_remove("INBETWEEN_ADDR")
            .output()
            .unwrap()
    };
    let ok = tokio::task::spawn_blocking({
        let addr = addr.clone();
        move || run(&addr)
    })
    .await
    .unwrap();
    assert_eq!(
        ok.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&ok.stderr)
    );
    // Nothing listening: unhealthy.
    let free = std::net::TcpListener::bind("127.0.0.1:0").unwrap();
    let closed = free.local_addr().unwrap().to_string();
    drop(free);
    let down = tokio::task::spawn_blocking(move || run(&closed))
        .await
        .unwrap();
    assert_eq!(down.status.code(), Some(1));
}

/// One header limit for HTTP/1 and HTTP/2 (`--max-header-bytes`): over h2c a
/// header block past it is refused too (431 when the client sends it; a
/// client that honours the advertised SETTINGS_MAX_HEADER_LIST_SIZE may
/// refuse to send it at all), and one within it is served.
#[tokio::test]
async fn h2c_has_the_same_header_limit() {
    use clap::Parser;
    let config = inbetween::Config::parse_from(["inbetween", "--max-header-bytes", "4096"]);
    let s = common::start_with(config).await;
    let h2 = h2c();
    let within = h2
        .get(s.url("/healthz"))
        .header("x-big", "a".repeat(3000))
        .send()
        .await
        .unwrap();
    assert_eq!(within.version(), reqwest::Version::HTTP_2);
    assert_eq!(within.status(), 200);
    match h2
        .get(s.url("/healthz"))
        .header("x-big", "a".repeat(5000))
        .send()
        .await
    {
        Ok(r) => assert_eq!(r.status(), 431),
        Err(e) => assert!(!e.is_timeout(), "{e}"),
    }
}
