//! Answers that caches keep (issue 32, part 1): `GET <path>?request=<JSON>`
//! answers the POST's bytes in every representation (`format` over
//! `Accept`), with a strong ETag that POST answers share, `Cache-Control:
//! public, max-age`, and 304 to a matching `If-None-Match` without taking a
//! compute slot; errors are never cacheable.

mod common;

use clap::Parser;
use common::{media_of as media, requests_of_every_endpoint as bodies, start, start_with};
use inbetween::Config;
use serde_json::json;
use tokio::io::{AsyncReadExt, AsyncWriteExt};

fn config(args: &[&str]) -> Config {
    Config::parse_from(std::iter::once("inbetween").chain(args.iter().copied()))
}

#[tokio::test]
async fn get_answers_the_posts_bytes_with_one_tag() {
    let s = start().await;
    for (path, body, formats) in bodies() {
        let text = body.to_string();
        for format in formats {
            let post = s
                .client
                .post(s.url(path))
                .header("content-type", "application/json")
                .header("accept", media(format))
                .body(text.clone())
                .send()
                .await
                .unwrap();
            assert_eq!(post.status(), 200, "{path} {format}");
            let post_tag = post.headers()["etag"].clone();
            assert!(post.headers().get("cache-control").is_none());
            let post_bytes = post.bytes().await.unwrap();
            // By `format`, and by Accept.
            for get in [
                s.client
                    .get(s.url(path))
                    .query(&[("request", text.as_str()), ("format", format)]),
                s.client
                    .get(s.url(path))
                    .query(&[("request", text.as_str())])
                    .header("accept", media(format)),
            ] {
                let r = get.send().await.unwrap();
                assert_eq!(r.status(), 200, "{path} {format}");
                assert_eq!(r.headers()["etag"], post_tag, "{path} {format}");
                assert_eq!(r.headers()["cache-control"], "public, max-age=86400");
                let vary: Vec<String> = r
                    .headers()
                    .get_all("vary")
                    .iter()
                    .map(|v| v.to_str().unwrap().to_ascii_lowercase())
                    .collect();
                let vary = vary.join(", ");
                assert!(vary.contains("accept"), "{vary}");
                assert_eq!(r.bytes().await.unwrap(), post_bytes, "{path} {format}");
            }
        }
    }
}

/// `GET path?request=<text>`, with `If-None-Match: tag` when given.
async fn get_request(
    s: &common::Server,
    path: &str,
    text: &str,
    tag: Option<&reqwest::header::HeaderValue>,
) -> reqwest::Response {
    let mut request = s.client.get(s.url(path)).query(&[("request", text)]);
    if let Some(tag) = tag {
        request = request.header("if-none-match", tag.clone());
    }
    request.send().await.unwrap()
}

#[tokio::test]
async fn a_matching_tag_is_304_without_a_compute_slot() {
    // One slot and no queue: any request that needed a slot while it is
    // held would be shed (503).
    let s = start_with(config(&["--concurrency-limit", "1", "--queue-length", "0"])).await;
    let (path, body, _) = bodies().remove(0);
    let text = body.to_string();
    let first = get_request(&s, path, &text, None).await;
    let tag = first.headers()["etag"].clone();
    // Hold the slot: a streamed answer its client does not read.
    let held = {
        let big =
            json!({"method": "linear", "keyframes": [{"t": 0, "value": 0}, {"t": 1, "value": 1}],
                         "samples": {"count": 1_000_000}})
            .to_string();
        let mut c = tokio::net::TcpStream::connect(s.base.trim_start_matches("http://"))
            .await
            .unwrap();
        let head = format!(
            "POST /v1/sample HTTP/1.1\r\nhost: x\r\naccept: application/x-ndjson\r\ncontent-type: application/json\r\ncontent-length: {}\r\n\r\n{big}",
            big.len()
        );
        c.write_all(head.as_bytes()).await.unwrap();
        let mut status = [0u8; 12];
        c.read_exact(&mut status).await.unwrap();
        assert_eq!(&status, b"HTTP/1.1 200");
        c
    };
    s.wait_for_busy_slots(1.0).await;
    let again = get_request(&s, path, &text, Some(&tag)).await;
    assert_eq!(again.status(), 304);
    assert_eq!(again.headers()["etag"], tag);
    assert!(again.bytes().await.unwrap().is_empty());
    // The same request without the tag needs the slot: shed.
    let shed = get_request(&s, path, &text, None).await;
    assert_eq!(shed.status(), 503);
    assert_eq!(shed.headers()["cache-control"], "no-store");
    drop(held);
}

#[tokio::test]
async fn bad_get_forms_are_clear_and_never_cached() {
    let s = start().await;
    let good =
        json!({"method": "linear", "keyframes": [{"t": 0, "value": 0}, {"t": 1, "value": 1}]})
            .to_string();
    for (query, status, says) in [
        (vec![], 400, "?request="),
        (vec![("request", "{not json")], 400, "line 1"),
        (
            vec![("request", good.as_str()), ("format", "xml")],
            400,
            "unknown format",
        ),
        (
            vec![("request", good.as_str()), ("other", "1")],
            400,
            "other",
        ),
        (
            vec![("request", r#"{"method":"linear","keyframes":[]}"#)],
            422,
            "keyframe",
        ),
    ] {
        let r = s
            .reply(s.client.get(s.url("/v1/sample")).query(&query))
            .await;
        let p = r.assert_problem(status, r.json()["pointer"].as_str());
        assert!(
            p["detail"].as_str().unwrap().contains(says),
            "{query:?}: {p}"
        );
        assert_eq!(r.headers["cache-control"], "no-store", "{query:?}");
        assert!(r.headers.get("etag").is_none());
    }
    // 0 keeps nothing.
    let s = start_with(config(&["--cache-max-age-s", "0"])).await;
    let r = s
        .reply(
            s.client
                .get(s.url("/v1/sample"))
                .query(&[("request", good.as_str())]),
        )
        .await;
    assert_eq!(r.status, 200);
    assert_eq!(r.headers["cache-control"], "no-store");
}
