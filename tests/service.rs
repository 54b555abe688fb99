//! The service around the maths: health, documents, metrics, CORS, limits, draining.

mod common;

use std::collections::BTreeSet;
use std::time::Duration;

use common::{start, start_with};
use inbetween::Config;
use inbetween::http::ROUTES;
use serde_json::json;
use yaml_rust2::{Yaml, YamlLoader};

#[tokio::test]
async fn healthz() {
    let s = start().await;
    let r = s.get("/healthz").await;
    assert_eq!(r.status, 200);
    assert_eq!(r.content_type(), "application/json");
    assert_eq!(r.json(), json!({"status": "ok"}));
}

fn openapi_doc() -> Yaml {
    let text =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/openapi.yaml")).unwrap();
    let mut docs = YamlLoader::load_from_str(&text).expect("openapi.yaml is not valid YAML");
    assert_eq!(docs.len(), 1);
    docs.remove(0)
}

/// (verb, path) of every operation the document describes.
fn documented_operations(doc: &Yaml) -> BTreeSet<(String, String)> {
    let paths = doc["paths"].as_hash().expect("paths");
    let mut ops = BTreeSet::new();
    for (path, item) in paths {
        for (verb, _) in item.as_hash().expect("path item") {
            ops.insert((
                verb.as_str().unwrap().to_uppercase(),
                path.as_str().unwrap().to_string(),
            ));
        }
    }
    ops
}

#[tokio::test]
async fn openapi_is_served_byte_identical_and_lists_every_route() {
    let s = start().await;
    let r = s.get("/openapi.yaml").await;
    assert_eq!(r.status, 200);
    assert_eq!(r.content_type(), "application/yaml");
    let file =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/openapi.yaml")).unwrap();
    assert_eq!(r.text, file);

    let doc = openapi_doc();
    assert_eq!(doc["openapi"].as_str(), Some("3.1.0"));
    let documented = documented_operations(&doc);
    let routes: BTreeSet<(String, String)> = ROUTES
        .iter()
        .map(|(v, p)| (v.to_string(), p.to_string()))
        .collect();
    assert_eq!(documented, routes, "openapi.yaml and the router disagree");
    // And the route list is the router's: each answers something other than 404/405.
    for (verb, path) in &routes {
        let req = match verb.as_str() {
            "GET" => s.client.get(s.url(path)),
            "POST" => s
                .client
                .post(s.url(path))
                .header("content-type", "application/json")
                .body("{}"),
            v => panic!("unexpected verb {v}"),
        };
        let r = s.reply(req).await;
        assert!(
            ![404, 405].contains(&r.status.as_u16()),
            "{verb} {path}: {}",
            r.status
        );
    }
}

/// Every `$ref` in the document resolves.
#[test]
fn openapi_refs_resolve() {
    fn walk(node: &Yaml, doc: &Yaml, refs: &mut usize) {
        match node {
            Yaml::Hash(h) => {
                for (k, v) in h {
                    if k.as_str() == Some("$ref") {
                        let target = v.as_str().unwrap().strip_prefix("#/").unwrap();
                        let mut at = doc;
                        for part in target.split('/') {
                            at = &at[part];
                        }
                        assert!(!at.is_badvalue(), "dangling $ref {target}");
                        *refs += 1;
                    }
                    walk(v, doc, refs);
                }
            }
            Yaml::Array(a) => a.iter().for_each(|v| walk(v, doc, refs)),
            _ => {}
        }
    }
    let doc = openapi_doc();
    let mut refs = 0;
    walk(&doc, &doc, &mut refs);
    assert!(refs > 10);
}

#[tokio::test]
async fn methods_lists_every_method_with_its_params() {
    let s = start().await;
    let r = s.get("/v1/methods").await;
    assert_eq!(r.status, 200);
    let m = r.json();
    let names: Vec<&str> = m["methods"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x["name"].as_str().unwrap())
        .collect();
    assert_eq!(
        names,
        [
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
        ]
    );
    let step = &m["methods"][0];
    assert_eq!(step["min_keys"], 1);
    assert_eq!(step["params"]["properties"]["hold"]["default"], "previous");
    // Params are JSON Schema; minimum keys are the real rule; the request
    // options are listed.
    let bspline = &m["methods"][11];
    assert_eq!(bspline["params"]["properties"]["degree"]["type"], "integer");
    assert_eq!(bspline["params"]["properties"]["degree"]["maximum"], 10);
    assert!(
        bspline["min_keys_rule"]
            .as_str()
            .unwrap()
            .starts_with("degree + 1")
    );
    assert_eq!(bspline["degree"], json!({"param": "degree"}));
    assert_eq!(m["methods"][1]["degree"], 1);
    assert!(m["methods"][0]["params"]["properties"]["hold"]["oneOf"].is_array());
    assert!(
        m["sample_options"]["easing_names"]
            .as_array()
            .unwrap()
            .contains(&json!("ease_in_out_cubic"))
    );
    assert!(m["sample_options"]["samples"]["properties"]["fps"].is_object());
    assert_eq!(
        m["camera_path_options"]["default_position_method"],
        "catmull_rom"
    );
    assert_eq!(m["methods"][2]["max_keys"], 64);
    // The OpenAPI Method enum lists the same methods in the same order.
    let doc = openapi_doc();
    let enumerated: Vec<&str> = doc["components"]["schemas"]["Method"]["enum"]
        .as_vec()
        .unwrap()
        .iter()
        .map(|y| y.as_str().unwrap())
        .collect();
    assert_eq!(enumerated, names);
}

#[tokio::test]
async fn metrics_count_requests() {
    let s = start().await;
    s.get("/healthz").await;
    s.get("/nowhere").await;
    let body =
        json!({"method": "linear", "keyframes": [{"t": 0, "value": 0}, {"t": 1, "value": 1}]});
    s.post("/v1/sample", &body).await;
    let r = s.get("/metrics").await;
    assert_eq!(r.status, 200);
    assert!(r.content_type().starts_with("text/plain"));
    let text = r.text;
    assert!(
        text.contains(
            "inbetween_http_requests_total{method=\"GET\",route=\"/healthz\",status=\"200\"} 1"
        ),
        "{text}"
    );
    assert!(
        text.contains(
            "inbetween_http_requests_total{method=\"GET\",route=\"unmatched\",status=\"404\"} 1"
        ),
        "{text}"
    );
    assert!(
        text.contains(
            "inbetween_http_requests_total{method=\"POST\",route=\"/v1/sample\",status=\"200\"} 1"
        ),
        "{text}"
    );
    // Sums are rounded to microseconds: no float noise.
    for line in text.lines().filter(|l| l.contains("_sum{")) {
        let value = line.rsplit(' ').next().unwrap();
        let decimals = value.split('.').nth(1).map_or(0, str::len);
        assert!(decimals <= 6 && !value.contains('e'), "{line}");
    }
    assert!(
        text.contains("inbetween_http_request_duration_seconds_count{route=\"/v1/sample\"} 1"),
        "{text}"
    );
    assert!(text.contains(
        "inbetween_http_request_duration_seconds_bucket{route=\"/v1/sample\",le=\"+Inf\"} 1"
    ));
    // The metrics request itself is in flight while it renders.
    assert!(
        text.contains("inbetween_http_requests_in_flight 1"),
        "{text}"
    );
}

#[tokio::test]
async fn cors_for_browsers() {
    let s = start().await;
    let r = s
        .reply(
            s.client
                .request(reqwest::Method::OPTIONS, s.url("/v1/sample"))
                .header("origin", "http://example.test")
                .header("access-control-request-method", "POST")
                .header("access-control-request-headers", "content-type"),
        )
        .await;
    assert!(r.status.is_success(), "{}", r.status);
    assert_eq!(r.headers["access-control-allow-origin"], "*");
    let r = s
        .reply(
            s.client
                .get(s.url("/healthz"))
                .header("origin", "http://example.test"),
        )
        .await;
    assert_eq!(r.headers["access-control-allow-origin"], "*");

    let mut config = Config::defaults();
    config.cors_origins = vec!["http://allowed.test".into()];
    let s = start_with(config).await;
    let r = s
        .reply(
            s.client
                .get(s.url("/healthz"))
                .header("origin", "http://allowed.test"),
        )
        .await;
    assert_eq!(
        r.headers["access-control-allow-origin"],
        "http://allowed.test"
    );
    let r = s
        .reply(
            s.client
                .get(s.url("/healthz"))
                .header("origin", "http://other.test"),
        )
        .await;
    assert!(r.headers.get("access-control-allow-origin").is_none());
}

/// A page's own header (a gateway's API key) is allowed once the server is
/// told so (`--cors-allow-headers`), and only then (issue 39).
#[tokio::test]
async fn extra_request_headers_are_allowed_by_the_flag() {
    let preflight = |s: &common::Server| {
        s.client
            .request(reqwest::Method::OPTIONS, s.url("/v1/sample"))
            .header("origin", "http://example.test")
            .header("access-control-request-method", "POST")
            .header("access-control-request-headers", "content-type,x-api-key")
    };
    let allowed = |r: &common::Reply| {
        r.headers
            .get("access-control-allow-headers")
            .and_then(|v| v.to_str().ok())
            .unwrap_or("")
            .split(',')
            .map(|h| h.trim().to_string())
            .collect::<Vec<_>>()
    };
    let s = start().await;
    let r = s.reply(preflight(&s)).await;
    assert!(
        !allowed(&r).contains(&"x-api-key".to_string()),
        "{:?}",
        allowed(&r)
    );
    let mut config = Config::defaults();
    config.cors_allow_headers = vec!["x-api-key".into()];
    let s = start_with(config).await;
    let r = s.reply(preflight(&s)).await;
    assert!(r.status.is_success());
    assert!(
        allowed(&r).contains(&"x-api-key".to_string()),
        "{:?}",
        allowed(&r)
    );
    assert!(allowed(&r).contains(&"content-type".to_string()));
    // A name that is no header name is refused at start, under its flag.
    let e =
        <Config as clap::Parser>::try_parse_from(["inbetween", "--cors-allow-headers", "x key"])
            .unwrap_err();
    assert!(e.to_string().contains("is not a header name"), "{e}");
}

fn big_request() -> serde_json::Value {
    let keys: Vec<_> = (0..1000)
        .map(|i| json!({"t": i, "value": [i, i * 2, 3]}))
        .collect();
    json!({"method": "linear", "keyframes": keys, "samples": {"count": 1_000_000}, "derivatives": 2})
}

#[tokio::test]
async fn request_time_limit_is_a_503() {
    let mut config = Config::defaults();
    config.request_timeout_ms = 1;
    let s = start_with(config).await;
    // 100000 keys (the keyframe limit): parsing them (3 MB of JSON, after
    // the body is read, when the clock has started) cannot fit in 1 ms on
    // any machine, so the limit is spent before the first byte of the
    // answer.
    // (With 1000 keys a fast writer can send the first 256 KiB within 1 ms;
    // the limit then cuts the streamed body, which is that case's honest
    // end, not the 503 asserted here.)
    let slow_request = || {
        let mut req = big_request();
        req["keyframes"] = (0..100_000)
            .map(|i| json!({"t": i, "value": [i, i * 2, 3]}))
            .collect();
        req
    };
    let r = s.post("/v1/sample", &slow_request()).await;
    let p = r.assert_problem(503, None);
    assert!(p["detail"].as_str().unwrap().contains("1 ms"));
    assert_eq!(r.headers["retry-after"], "1");
    // Arc length counts too: the table and the inversions watch the clock.
    let mut by_distance = slow_request();
    by_distance["parameterization"] = json!("arc_length");
    by_distance["method"] = json!("catmull_rom");
    s.post("/v1/sample", &by_distance)
        .await
        .assert_problem(503, None);
    for accept in ["text/csv", "application/x-ndjson"] {
        let r = s
            .reply(
                s.client
                    .post(s.url("/v1/sample"))
                    .header("accept", accept)
                    .json(&by_distance),
            )
            .await;
        r.assert_problem(503, None);
    }
    // Health is not limited.
    assert_eq!(s.get("/healthz").await.status, 200);
}

#[tokio::test]
async fn shutdown_drains_in_flight_requests() {
    // Limits that a loaded machine cannot trip by accident.
    let mut config = Config::defaults();
    config.request_timeout_ms = 600_000;
    config.shutdown_grace_ms = 600_000;
    let s = start_with(config).await;
    let client = s.client.clone();
    let url = s.url("/v1/sample");
    let in_flight = tokio::spawn(async move {
        let r = client.post(url).json(&big_request()).send().await?;
        let status = r.status();
        r.bytes().await.map(|body| (status, body))
    });
    // The request is being computed when the signal comes.
    s.wait_for_busy_slots(1.0).await;
    let stopped = tokio::time::timeout(Duration::from_secs(600), s.stop()).await;
    assert!(matches!(stopped, Ok(Ok(()))), "server did not stop cleanly");
    let (status, body) = in_flight
        .await
        .unwrap()
        .expect("in-flight request was cut off");
    assert_eq!(status, 200);
    let body: serde_json::Value = serde_json::from_slice(&body).unwrap();
    assert_eq!(body["count"], 1_000_000);
}

#[tokio::test]
async fn over_the_concurrency_limit_is_a_503() {
    let mut config = Config::defaults();
    config.concurrency_limit = 1;
    // No queue: a request that finds every slot busy is refused at once.
    config.queue_length = 0;
    config.request_timeout_ms = 600_000;
    let s = start_with(config).await;
    let client = s.client.clone();
    let url = s.url("/v1/sample");
    let slow = tokio::spawn(async move {
        let r = client.post(url).json(&big_request()).send().await?;
        let status = r.status();
        r.bytes().await.map(|_| status)
    });
    // While the slow request holds the only slot, another API request is shed.
    s.wait_for_busy_slots(1.0).await;
    let body =
        json!({"method": "linear", "keyframes": [{"t": 0, "value": 0}, {"t": 1, "value": 1}]});
    let r = s.post("/v1/sample", &body).await;
    r.assert_problem(503, None);
    assert_eq!(r.headers["retry-after"], "1");
    // Health is outside the limit.
    assert_eq!(s.get("/healthz").await.status, 200);
    assert_eq!(slow.await.unwrap().unwrap(), 200);
    // And once it is done, requests are served again.
    assert_eq!(s.post("/v1/sample", &body).await.status, 200);
}

/// The real binary: serves on the address it is given, and SIGTERM makes it exit 0.
#[cfg(unix)]
#[test]
fn the_binary_exits_cleanly_on_sigterm() {
    use std::io::{BufRead, BufReader};
    use std::process::{Command, Stdio};
    // A host name is resolved.
    let mut child = Command::new(env!("CARGO_BIN_EXE_inbetween"))
        .args(["--addr", "localhost:0", "--log-format", "json"])
        .stdout(Stdio::piped())
        .spawn()
        .expect("the binary starts");
    let stdout = child.stdout.take().unwrap();
    let mut lines = BufReader::new(stdout).lines();
    let addr = loop {
        let line = lines.next().expect("a log line").unwrap();
        let entry: serde_json::Value = serde_json::from_str(&line).unwrap();
        if entry["fields"]["message"] == "inbetween listening" {
            break entry["fields"]["addr"].as_str().unwrap().to_string();
        }
    };
    // One real request over TCP, by hand.
    use std::io::{Read, Write};
    let mut conn = std::net::TcpStream::connect(&addr).unwrap();
    conn.write_all(b"GET /healthz HTTP/1.1\r\nhost: x\r\nconnection: close\r\n\r\n")
        .unwrap();
    let mut answer = String::new();
    conn.read_to_string(&mut answer).unwrap();
    assert!(answer.starts_with("HTTP/1.1 200"), "{answer}");
    assert!(answer.ends_with(r#"{"status":"ok"}"#));
    // Its log line gives the latency in milliseconds to the microsecond.
    let access = loop {
        let line = lines.next().expect("a log line").unwrap();
        let entry: serde_json::Value = serde_json::from_str(&line).unwrap();
        if entry["target"] == "inbetween::access" {
            break entry;
        }
    };
    assert!(access["fields"]["request_id"].is_string(), "{access}");
    let latency = access["fields"]["latency_ms"].to_string();
    assert!(
        latency.split('.').nth(1).map_or(0, str::len) <= 3 && !latency.contains('e'),
        "{access}"
    );
    let killed = Command::new("kill")
        .args(["-TERM", &child.id().to_string()])
        .status()
        .unwrap();
    assert!(killed.success());
    let status = child.wait().unwrap();
    assert_eq!(status.code(), Some(0));
}

#[test]
fn help_lists_every_limit() {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_inbetween"))
        .arg("--help")
        .output()
        .unwrap();
    let text = String::from_utf8(out.stdout).unwrap();
    for flag in [
        "--addr",
        "--max-body-bytes",
        "--max-keyframes",
        "--max-samples",
        "--request-timeout-ms",
        "--concurrency-limit",
        "--shutdown-grace-ms",
        "--cors-origins",
        "--log-format",
        "--log",
        "INBETWEEN_LOG",
    ] {
        assert!(text.contains(flag), "--help lacks {flag}");
    }
}

/// A bad value from the environment is reported under the variable's name;
/// from the command line, under the flag's.
#[test]
fn bad_settings_name_where_they_came_from() {
    let run = |args: &[&str], env: &[(&str, &str)]| {
        let out = std::process::Command::new(env!("CARGO_BIN_EXE_inbetween"))
            .args(args)
            .envs(env.iter().copied())
            .output()
            .unwrap();
        (out.status.code(), String::from_utf8(out.stderr).unwrap())
    };
    let (code, err) = run(&[], &[("INBETWEEN_MAX_SAMPLES", "abc")]);
    assert_eq!(code, Some(2));
    assert!(
        err.contains("INBETWEEN_MAX_SAMPLES") && err.contains("'abc'"),
        "{err}"
    );
    let (code, err) = run(&["--max-samples", "abc"], &[]);
    assert_eq!(code, Some(2));
    assert!(
        err.contains("--max-samples") && !err.contains("INBETWEEN_"),
        "{err}"
    );
    let (code, err) = run(&["--log", "=="], &[]);
    assert_eq!(code, Some(2));
    assert!(err.contains("log filter"), "{err}");
}

/// The text log quotes and escapes a client's path as it does every other
/// string field, so that a `"` or a `=` in it cannot forge a field.
#[cfg(unix)]
#[test]
fn the_text_log_quotes_the_path() {
    use std::io::{BufRead, BufReader, Read, Write};
    use std::process::{Command, Stdio};
    let mut child = Command::new(env!("CARGO_BIN_EXE_inbetween"))
        .args(["--addr", "127.0.0.1:0", "--log-format", "text"])
        .env("NO_COLOR", "1")
        .stdout(Stdio::piped())
        .spawn()
        .expect("the binary starts");
    let mut lines = BufReader::new(child.stdout.take().unwrap()).lines();
    let addr = loop {
        let line = lines.next().expect("a log line").unwrap();
        if let Some(rest) = line.split("inbetween listening addr=").nth(1) {
            break rest.trim().to_string();
        }
    };
    let mut conn = std::net::TcpStream::connect(&addr).unwrap();
    conn.write_all(b"GET /a\"b=c HTTP/1.1\r\nhost: x\r\nconnection: close\r\n\r\n")
        .unwrap();
    let mut answer = String::new();
    conn.read_to_string(&mut answer).unwrap();
    assert!(answer.starts_with("HTTP/1.1 404"), "{answer}");
    let access = loop {
        let line = lines.next().expect("a log line").unwrap();
        if line.contains("inbetween::access") {
            break line;
        }
    };
    assert!(access.contains(r#"path="/a\"b=c""#), "{access}");
    let _ = child.kill();
    let _ = child.wait();
}
