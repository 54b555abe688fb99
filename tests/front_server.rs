//! What a well-kept front server does (issue 37): `Vary: Accept` on
//! negotiated answers, `nosniff` everywhere, a playground that frames and
//! loads only what it should, validators on the fixed answers, preflights a
//! browser may keep, OPTIONS only where there is a route, no compression of
//! tiny answers, and `"samples": {}` refused.

mod common;

use clap::Parser;
use common::{start, start_with};
use inbetween::Config;
use serde_json::json;

fn config(args: &[&str]) -> Config {
    Config::parse_from(std::iter::once("inbetween").chain(args.iter().copied()))
}

fn vary(r: &common::Reply) -> Vec<String> {
    r.headers
        .get_all("vary")
        .iter()
        .flat_map(|v| v.to_str().unwrap().split(','))
        .map(|v| v.trim().to_ascii_lowercase())
        .collect()
}

#[tokio::test]
async fn negotiated_answers_vary_by_accept_and_none_is_sniffed() {
    let s = start().await;
    let curve =
        json!({"method": "linear", "keyframes": [{"t": 0, "value": 0}, {"t": 1, "value": 1}]});
    let camera = json!({"keyframes": [
        {"t": 0, "position": [0, 0, 0], "orientation": [0, 0, 0, 1]},
        {"t": 1, "position": [1, 0, 0], "orientation": [0, 0, 0, 1]}]});
    for (path, body) in [
        ("/v1/sample", &curve),
        ("/v1/coefficients", &curve),
        ("/v1/camera-path", &camera),
    ] {
        let r = s.post(path, body).await;
        assert_eq!(r.status, 200, "{path}: {}", r.text);
        assert!(
            vary(&r).contains(&"accept".to_string()),
            "{path}: {:?}",
            vary(&r)
        );
        assert_eq!(r.headers["x-content-type-options"], "nosniff", "{path}");
    }
    let r = s.get("/v1/methods").await;
    assert!(vary(&r).contains(&"accept".to_string()));
    // Errors and the other routes too.
    for r in [
        s.get("/nowhere").await,
        s.get("/healthz").await,
        s.post("/v1/sample", &json!({})).await,
    ] {
        assert_eq!(r.headers["x-content-type-options"], "nosniff", "{}", r.text);
    }
}

#[tokio::test]
async fn the_playground_loads_and_frames_only_what_it_should() {
    let s = start().await;
    let r = s.get("/").await;
    let policy = r.headers["content-security-policy"].to_str().unwrap();
    for part in [
        "default-src 'none'",
        "connect-src 'self'",
        "frame-ancestors 'self'",
    ] {
        assert!(policy.contains(part), "{policy}");
    }
    assert_eq!(r.headers["referrer-policy"], "no-referrer");
    let s = start_with(config(&["--frame-ancestors", "'none'"])).await;
    let r = s.get("/").await;
    assert!(
        r.headers["content-security-policy"]
            .to_str()
            .unwrap()
            .ends_with("frame-ancestors 'none'")
    );
}

#[tokio::test]
async fn fixed_answers_carry_a_validator_and_answer_304() {
    let s = start().await;
    for path in ["/", "/openapi.yaml", "/v1/methods"] {
        let r = s.get(path).await;
        assert_eq!(r.status, 200);
        let tag = r.headers["etag"].to_str().unwrap().to_string();
        assert!(tag.starts_with('"') && tag.ends_with('"'), "{path}: {tag}");
        assert_eq!(r.headers["cache-control"], "no-cache");
        // The same tag every time.
        assert_eq!(s.get(path).await.headers["etag"], tag.as_str());
        let again = s
            .reply(s.client.get(s.url(path)).header("if-none-match", &tag))
            .await;
        assert_eq!(again.status, 304, "{path}");
        assert!(again.text.is_empty());
        assert_eq!(again.headers["etag"], tag.as_str());
        let other = s
            .reply(
                s.client
                    .get(s.url(path))
                    .header("if-none-match", "\"other\""),
            )
            .await;
        assert_eq!(other.status, 200);
    }
}

#[tokio::test]
async fn preflights_may_be_kept_and_options_needs_a_route() {
    let preflight = |s: &common::Server, path: &str| {
        s.client
            .request(reqwest::Method::OPTIONS, s.url(path))
            .header("origin", "http://example.test")
            .header("access-control-request-method", "POST")
    };
    let s = start().await;
    let r = s.reply(preflight(&s, "/v1/sample")).await;
    assert_eq!(r.status, 200);
    assert_eq!(r.headers["access-control-max-age"], "86400");
    let r = s.reply(preflight(&s, "/v1/nowhere")).await;
    r.assert_problem(404, None);
    let s = start_with(config(&["--cors-max-age-s", "0"])).await;
    let r = s.reply(preflight(&s, "/v1/sample")).await;
    assert_eq!(r.status, 200);
    assert!(r.headers.get("access-control-max-age").is_none());
}

#[tokio::test]
async fn tiny_answers_go_out_uncompressed() {
    let s = start().await;
    let raw = reqwest::Client::builder()
        .no_proxy()
        .no_gzip()
        .build()
        .unwrap();
    let ask = |path: &str| {
        raw.get(s.url(path))
            .header("accept-encoding", "gzip")
            .send()
    };
    let healthz = ask("/healthz").await.unwrap();
    assert!(healthz.headers().get("content-encoding").is_none());
    assert_eq!(healthz.text().await.unwrap(), r#"{"status":"ok"}"#);
    let big = ask("/openapi.yaml").await.unwrap();
    assert_eq!(big.headers()["content-encoding"], "gzip");
}

#[tokio::test]
async fn an_empty_samples_object_names_no_form() {
    let s = start().await;
    let r = s
        .post(
            "/v1/sample",
            &json!({"method": "linear", "keyframes": [{"t": 0, "value": 0}, {"t": 1, "value": 1}], "samples": {}}),
        )
        .await;
    r.assert_problem(422, Some("/samples"));
}

/// A preflight is told its own route's methods, and a 405's `Allow` lists
/// OPTIONS, which every route answers.
#[tokio::test]
async fn each_route_names_its_own_methods() {
    let s = start().await;
    for (path, methods, allow) in [
        (
            "/v1/sample",
            "GET,HEAD,POST,OPTIONS",
            "GET, HEAD, POST, OPTIONS",
        ),
        ("/v1/methods", "GET,HEAD,OPTIONS", "GET, HEAD, OPTIONS"),
    ] {
        let r = s
            .reply(
                s.client
                    .request(reqwest::Method::OPTIONS, s.url(path))
                    .header("origin", "http://example.test")
                    .header("access-control-request-method", "POST"),
            )
            .await;
        assert_eq!(r.headers["access-control-allow-methods"], methods, "{path}");
        let wrong = s
            .reply(s.client.request(reqwest::Method::DELETE, s.url(path)))
            .await;
        wrong.assert_problem(405, None);
        assert_eq!(wrong.headers["allow"], allow, "{path}");
    }
}
