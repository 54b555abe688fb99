//! Request bodies as a front server takes them (issue 37): compressed with
//! gzip, deflate, br or zstd and decoded as they stream, the limit counting
//! decoded bytes (a bomb is a 413 after at most the limit); any other
//! coding a 415 naming those in `Accept-Encoding`; one Content-Type, in
//! UTF-8.

mod common;

use async_compression::tokio::write::{BrotliEncoder, GzipEncoder, ZlibEncoder, ZstdEncoder};
use clap::Parser;
use common::{start, start_with};
use inbetween::Config;
use serde_json::json;
use tokio::io::AsyncWriteExt;

async fn compressed(coding: &str, plain: &[u8]) -> Vec<u8> {
    async fn finish<W: tokio::io::AsyncWrite + Unpin>(mut w: W, plain: &[u8]) -> W {
        w.write_all(plain).await.unwrap();
        w.shutdown().await.unwrap();
        w
    }
    match coding {
        "gzip" => finish(GzipEncoder::new(Vec::new()), plain)
            .await
            .into_inner(),
        "deflate" => finish(ZlibEncoder::new(Vec::new()), plain)
            .await
            .into_inner(),
        "br" => finish(BrotliEncoder::new(Vec::new()), plain)
            .await
            .into_inner(),
        "zstd" => finish(ZstdEncoder::new(Vec::new()), plain)
            .await
            .into_inner(),
        other => panic!("{other}"),
    }
}

fn body() -> Vec<u8> {
    let keys: Vec<_> = (0..2000)
        .map(|i| json!({"t": i, "value": [i % 7, (i * 3) % 11]}))
        .collect();
    json!({"method": "cubic_spline", "keyframes": keys, "samples": {"count": 50}})
        .to_string()
        .into_bytes()
}

#[tokio::test]
async fn compressed_bodies_are_decoded() {
    let s = start().await;
    let plain = body();
    let want = s
        .post_raw("/v1/sample", "application/json", plain.clone())
        .await;
    assert_eq!(want.status, 200, "{}", want.text);
    for coding in ["gzip", "deflate", "br", "zstd"] {
        let packed = compressed(coding, &plain).await;
        assert!(
            packed.len() * 4 < plain.len(),
            "{coding}: {} of {}",
            packed.len(),
            plain.len()
        );
        let r = s
            .reply(
                s.client
                    .post(s.url("/v1/sample"))
                    .header("content-type", "application/json")
                    .header("content-encoding", coding)
                    .body(packed),
            )
            .await;
        assert_eq!(r.status, 200, "{coding}: {}", r.text);
        assert_eq!(r.text, want.text, "{coding}");
    }
}

#[tokio::test]
async fn other_codings_are_415_with_the_ones_accepted() {
    let s = start().await;
    for coding in ["foo", "compress", "gzip, br"] {
        let r = s
            .reply(
                s.client
                    .post(s.url("/v1/sample"))
                    .header("content-type", "application/json")
                    .header("content-encoding", coding)
                    .body(body()),
            )
            .await;
        r.assert_problem(415, None);
        assert_eq!(
            r.headers["accept-encoding"], "gzip, deflate, br, zstd",
            "{coding}"
        );
    }
    // A body that is not what its coding says is a 400, not a 200.
    let r = s
        .reply(
            s.client
                .post(s.url("/v1/sample"))
                .header("content-type", "application/json")
                .header("content-encoding", "gzip")
                .body(body()),
        )
        .await;
    let p = r.assert_problem(400, None);
    assert!(p["detail"].as_str().unwrap().contains("gzip"), "{p}");
}

#[tokio::test]
async fn a_compression_bomb_is_a_413_at_the_limit() {
    let config = Config::parse_from(["inbetween", "--max-body-bytes", "1048576"]);
    let s = start_with(config).await;
    // A valid start, then 100 MB of spaces: about 100 KB of gzip.
    let mut plain =
        br#"{"method":"linear","keyframes":[{"t":0,"value":0},{"t":1,"value":1}]"#.to_vec();
    plain.resize(plain.len() + 100_000_000, b' ');
    plain.push(b'}');
    let bomb = compressed("gzip", &plain).await;
    drop(plain);
    assert!(bomb.len() < 1_000_000, "{}", bomb.len());
    let r = s
        .reply(
            s.client
                .post(s.url("/v1/sample"))
                .header("content-type", "application/json")
                .header("content-encoding", "gzip")
                .body(bomb),
        )
        .await;
    let p = r.assert_problem(413, None);
    assert!(
        p["detail"].as_str().unwrap().contains("decoded body"),
        "{p}"
    );
    // The memory budget is back to nothing: no more than the limit was held.
    assert_eq!(s.gauge("inbetween_memory_budget_used_bytes").await, 0.0);
}

#[tokio::test]
async fn one_content_type_in_utf_8() {
    let s = start().await;
    let small = r#"{"method":"linear","keyframes":[{"t":0,"value":0},{"t":1,"value":1}],"samples":{"count":3}}"#;
    for (content_type, status) in [
        ("application/json; charset=utf-8", 200),
        ("application/json; charset=\"UTF-8\"", 200),
        ("application/json; charset=utf-16", 415),
        ("application/json; charset=latin1", 415),
    ] {
        let r = s
            .post_raw("/v1/sample", content_type, small.to_string())
            .await;
        assert_eq!(r.status.as_u16(), status, "{content_type}: {}", r.text);
    }
    // Two Content-Type lines: ambiguous whichever comes first.
    for (first, second) in [
        ("application/json", "text/plain"),
        ("text/plain", "application/json"),
    ] {
        let r = s
            .reply(
                s.client
                    .post(s.url("/v1/sample"))
                    .header("content-type", first)
                    .header("content-type", second)
                    .body(small),
            )
            .await;
        r.assert_problem(400, None);
    }
}
