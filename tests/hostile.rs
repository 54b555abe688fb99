//! Hostile clients, load and faults (issue 12): slow uploads and slowloris,
//! idle and capped connections, queueing instead of shedding, draining
//! without losing a request, memory and work budgets, numbers that are not
//! numbers, huge bodies, echoes. Raw sockets where an HTTP client would hide
//! the behaviour. Time limits here are margins many times what the server
//! needs, so that a loaded machine cannot trip them.

mod common;

use std::time::{Duration, Instant};

use clap::Parser;
use common::{start, start_with};
use inbetween::Config;
use serde_json::{Value, json};
use tokio::io::{AsyncReadExt, AsyncWriteExt};
use tokio::net::TcpStream;

fn config(args: &[&str]) -> Config {
    Config::parse_from(std::iter::once("inbetween").chain(args.iter().copied()))
}

fn addr(s: &common::Server) -> String {
    s.base.trim_start_matches("http://").to_string()
}

/// Reads until the peer closes (or `within` passes): what was read, and
/// whether it closed.
async fn read_until_close(conn: &mut TcpStream, within: Duration) -> (String, bool) {
    let mut out = Vec::new();
    let mut buf = [0u8; 8192];
    let end = Instant::now() + within;
    loop {
        match tokio::time::timeout_at(end.into(), conn.read(&mut buf)).await {
            Ok(Ok(0)) | Ok(Err(_)) => return (String::from_utf8_lossy(&out).into(), true),
            Ok(Ok(n)) => out.extend_from_slice(&buf[..n]),
            Err(_) => return (String::from_utf8_lossy(&out).into(), false),
        }
    }
}

/// One HTTP/1.1 response read from `conn` (headers and a Content-Length
/// body), or None if the connection closed first.
async fn read_response(conn: &mut TcpStream) -> Option<String> {
    let mut out = Vec::new();
    let mut buf = [0u8; 8192];
    loop {
        if let Some(end) = out.windows(4).position(|w| w == b"\r\n\r\n") {
            let head = String::from_utf8_lossy(&out[..end]).to_ascii_lowercase();
            let length: usize = head
                .lines()
                .find_map(|l| l.strip_prefix("content-length:"))
                .map_or(0, |v| v.trim().parse().unwrap());
            while out.len() < end + 4 + length {
                let n = conn.read(&mut buf).await.ok()?;
                if n == 0 {
                    return None;
                }
                out.extend_from_slice(&buf[..n]);
            }
            return Some(String::from_utf8_lossy(&out[..end + 4 + length]).into());
        }
        let n = conn.read(&mut buf).await.ok()?;
        if n == 0 {
            return None;
        }
        out.extend_from_slice(&buf[..n]);
    }
}

fn post(path: &str, body: &str) -> String {
    format!(
        "POST {path} HTTP/1.1\r\nhost: x\r\ncontent-type: application/json\r\ncontent-length: {}\r\n\r\n{body}",
        body.len()
    )
}

const SMALL: &str = r#"{"method":"linear","keyframes":[{"t":0,"value":0},{"t":1,"value":1}],"samples":{"count":3}}"#;

#[tokio::test]
async fn slow_uploads_hold_no_compute_slot() {
    // One slot, no queue: a slow upload that held the slot would shed the rest.
    let s = start_with(config(&["--concurrency-limit", "1", "--queue-length", "0"])).await;
    let mut slow = Vec::new();
    for _ in 0..20 {
        let mut c = TcpStream::connect(addr(&s)).await.unwrap();
        c.write_all(b"POST /v1/sample HTTP/1.1\r\nhost: x\r\ncontent-type: application/json\r\ncontent-length: 100\r\n\r\n{")
            .await
            .unwrap();
        slow.push(c);
    }
    // Every upload under way: its head read, its handler waiting for the
    // body (20 requests in flight, and the /metrics request that says so).
    s.wait_for_gauge("inbetween_http_requests_in_flight", 21.0)
        .await;
    for _ in 0..5 {
        let r = s
            .post_raw("/v1/sample", "application/json", SMALL.to_string())
            .await;
        assert_eq!(r.status, 200, "{}", r.text);
    }
    drop(slow);
}

#[tokio::test]
async fn a_body_that_does_not_arrive_in_time_is_a_408() {
    let s = start_with(config(&["--body-read-timeout-ms", "300"])).await;
    let mut c = TcpStream::connect(addr(&s)).await.unwrap();
    c.write_all(b"POST /v1/sample HTTP/1.1\r\nhost: x\r\ncontent-type: application/json\r\ncontent-length: 100\r\n\r\n{")
        .await
        .unwrap();
    let (answer, closed) = read_until_close(&mut c, Duration::from_secs(30)).await;
    assert!(answer.starts_with("HTTP/1.1 408"), "{answer}");
    assert!(closed);
}

#[tokio::test]
async fn slowloris_and_idle_connections_are_closed() {
    let s = start_with(config(&[
        "--header-read-timeout-ms",
        "400",
        "--keep-alive-timeout-ms",
        "400",
    ]))
    .await;
    // A request head at one byte per 100 ms never completes in 400 ms.
    let mut loris = TcpStream::connect(addr(&s)).await.unwrap();
    let started = Instant::now();
    let mut cut = false;
    for b in b"GET /healthz HTTP/1.1\r\nhost: x\r\nx-slow: aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa" {
        if loris.write_all(&[*b]).await.is_err() {
            cut = true;
            break;
        }
        tokio::time::sleep(Duration::from_millis(100)).await;
        if started.elapsed() > Duration::from_secs(30) {
            break;
        }
    }
    if !cut {
        let (_, closed) = read_until_close(&mut loris, Duration::from_secs(30)).await;
        cut = closed;
    }
    assert!(cut, "a slowloris client was not cut");
    // A kept-alive connection that stays idle is closed.
    let mut idle = TcpStream::connect(addr(&s)).await.unwrap();
    idle.write_all(b"GET /healthz HTTP/1.1\r\nhost: x\r\n\r\n")
        .await
        .unwrap();
    assert!(
        read_response(&mut idle)
            .await
            .unwrap()
            .starts_with("HTTP/1.1 200")
    );
    let (_, closed) = read_until_close(&mut idle, Duration::from_secs(30)).await;
    assert!(closed, "an idle connection was kept open");
    // And one that never sends anything.
    let mut silent = TcpStream::connect(addr(&s)).await.unwrap();
    let (_, closed) = read_until_close(&mut silent, Duration::from_secs(30)).await;
    assert!(closed, "a silent connection was kept open");
}

#[tokio::test]
async fn connections_over_the_cap_wait_for_a_place() {
    // Each held connection has an answer in flight (a stream it does not
    // read), which no eviction closes (idle ones make way: the next test).
    let s = start_with(config(&[
        "--max-connections",
        "3",
        "--request-timeout-ms",
        "600000",
        "--concurrency-limit",
        "4",
    ]))
    .await;
    let mut held = Vec::new();
    for _ in 0..3 {
        held.push(streaming_unread(&s).await);
    }
    // The fourth connects (the backlog takes it) but is not served...
    let mut fourth = TcpStream::connect(addr(&s)).await.unwrap();
    fourth
        .write_all(b"GET /healthz HTTP/1.1\r\nhost: x\r\n\r\n")
        .await
        .unwrap();
    let waited = tokio::time::timeout(Duration::from_millis(500), read_response(&mut fourth)).await;
    assert!(waited.is_err(), "served over the cap");
    // ...until a place frees.
    held.pop();
    let answer = tokio::time::timeout(Duration::from_secs(30), read_response(&mut fourth))
        .await
        .expect("served once a place freed");
    assert!(answer.unwrap().starts_with("HTTP/1.1 200"));
}

#[tokio::test]
async fn requests_wait_for_a_slot_instead_of_being_shed() {
    // One slot; the queue may wait as long as the requests may take.
    let s = start_with(config(&[
        "--concurrency-limit",
        "1",
        "--queue-wait-ms",
        "600000",
        "--request-timeout-ms",
        "600000",
    ]))
    .await;
    // The slot is held by an answer its client does not read...
    let held = streaming_unread(&s).await;
    s.wait_for_busy_slots(1.0).await;
    let mut tasks = Vec::new();
    for _ in 0..5 {
        let client = s.client.clone();
        let url = s.url("/v1/sample");
        tasks.push(tokio::spawn(async move {
            let r = client
                .post(url)
                .header("content-type", "application/json")
                .body(SMALL);
            r.send().await.unwrap().status()
        }));
    }
    // ...so all five wait in the queue, provably (its gauge)...
    s.wait_for_gauge("inbetween_compute_queue_waiting", 5.0)
        .await;
    // ...and each is served once the slot frees.
    drop(held);
    for t in tasks {
        assert_eq!(t.await.unwrap(), 200);
    }
}

/// Clients that loop on kept-alive connections while the server drains:
/// every request written gets its answer (the last ones with
/// `connection: close`); none is lost.
#[tokio::test]
async fn draining_under_load_loses_no_request() {
    let s = start().await;
    let address = addr(&s);
    let mut clients = Vec::new();
    for _ in 0..16 {
        let address = address.clone();
        clients.push(tokio::spawn(async move {
            let (mut answered, mut lost) = (0usize, 0usize);
            'connections: loop {
                let Ok(mut c) = TcpStream::connect(&address).await else {
                    break;
                };
                loop {
                    if c.write_all(post("/v1/sample", SMALL).as_bytes())
                        .await
                        .is_err()
                    {
                        // The server closed before this request was sent: not lost.
                        continue 'connections;
                    }
                    match read_response(&mut c).await {
                        Some(r) => {
                            assert!(r.starts_with("HTTP/1.1 200"), "{r}");
                            answered += 1;
                            if r.to_ascii_lowercase().contains("connection: close") {
                                continue 'connections;
                            }
                        }
                        None => {
                            lost += 1;
                            continue 'connections;
                        }
                    }
                }
            }
            (answered, lost)
        }));
    }
    tokio::time::sleep(Duration::from_millis(500)).await;
    s.stop().await.expect("drained within the grace period");
    let (mut answered, mut lost) = (0, 0);
    for c in clients {
        let (a, l) = c.await.unwrap();
        answered += a;
        lost += l;
    }
    assert!(answered > 0);
    assert_eq!(lost, 0, "{lost} requests lost of {}", answered + lost);
}

#[tokio::test]
async fn readyz_turns_503_when_draining_while_healthz_stays_200() {
    // Kept-alive connections stay open through the drain for this test's
    // requests, and the long request cannot time out, however loaded.
    let s = start_with(config(&[
        "--drain-idle-ms",
        "600000",
        "--request-timeout-ms",
        "600000",
        "--shutdown-grace-ms",
        "600000",
    ]))
    .await;
    let mut a = TcpStream::connect(addr(&s)).await.unwrap();
    let mut b = TcpStream::connect(addr(&s)).await.unwrap();
    for c in [&mut a, &mut b] {
        c.write_all(b"GET /readyz HTTP/1.1\r\nhost: x\r\n\r\n")
            .await
            .unwrap();
        assert!(read_response(c).await.unwrap().starts_with("HTTP/1.1 200"));
    }
    // A long request keeps the server draining.
    let client = s.client.clone();
    let url = s.url("/v1/sample");
    let keys: Vec<Value> = (0..1000)
        .map(|i| json!({"t": i, "value": [i, 3]}))
        .collect();
    let long = tokio::spawn(async move {
        let body = json!({"method": "linear", "keyframes": keys, "samples": {"count": 1_000_000}, "derivatives": 2});
        let r = client.post(url).json(&body).send().await.unwrap();
        let status = r.status();
        // Read the body: dropping the response would close the connection.
        r.bytes().await.unwrap();
        status
    });
    s.wait_for_busy_slots(1.0).await;
    let stopped = tokio::spawn(s.stop());
    // /readyz turns 503 once the drain has begun (asked until it does).
    let ready = loop {
        a.write_all(b"GET /readyz HTTP/1.1\r\nhost: x\r\n\r\n")
            .await
            .unwrap();
        let r = read_response(&mut a).await.unwrap();
        if !r.starts_with("HTTP/1.1 200") {
            break r;
        }
        tokio::time::sleep(Duration::from_millis(20)).await;
    };
    assert!(ready.starts_with("HTTP/1.1 503"), "{ready}");
    assert!(ready.to_ascii_lowercase().contains("connection: close"));
    b.write_all(b"GET /healthz HTTP/1.1\r\nhost: x\r\n\r\n")
        .await
        .unwrap();
    assert!(
        read_response(&mut b)
            .await
            .unwrap()
            .starts_with("HTTP/1.1 200")
    );
    assert_eq!(long.await.unwrap(), 200);
    stopped.await.unwrap().unwrap();
}

#[tokio::test]
async fn idle_and_half_read_connections_do_not_hold_the_drain() {
    let s = start_with(config(&["--shutdown-grace-ms", "60000"])).await;
    let _idle = TcpStream::connect(addr(&s)).await.unwrap();
    let mut half = TcpStream::connect(addr(&s)).await.unwrap();
    half.write_all(b"GET /healthz HTTP/1.1\r\nhost: x\r\n")
        .await
        .unwrap();
    tokio::time::sleep(Duration::from_millis(100)).await;
    let started = Instant::now();
    s.stop().await.unwrap();
    // The grace period is a minute; the drain ends at once.
    assert!(
        started.elapsed() < Duration::from_secs(30),
        "{:?}",
        started.elapsed()
    );
}

#[tokio::test]
async fn a_grace_period_that_runs_out_is_an_error() {
    let s = start_with(config(&["--shutdown-grace-ms", "1"])).await;
    let client = s.client.clone();
    let url = s.url("/v1/sample");
    let keys: Vec<Value> = (0..1000)
        .map(|i| json!({"t": i, "value": [i, 3]}))
        .collect();
    let long = tokio::spawn(async move {
        let body = json!({"method": "linear", "keyframes": keys, "samples": {"count": 1_000_000}, "derivatives": 2});
        // Read the body: dropping the response would close the connection.
        if let Ok(r) = client.post(url).json(&body).send().await {
            let _ = r.bytes().await;
        }
    });
    s.wait_for_busy_slots(1.0).await;
    assert!(s.stop().await.is_err());
    let _ = long.await;
}

#[tokio::test]
async fn the_memory_budget_is_charged_before_any_work() {
    let s = start_with(config(&["--memory-budget-bytes", "4000000"])).await;
    let keys = json!([{"t": 0, "value": [0, 0, 0]}, {"t": 1, "value": [1, 1, 1]}]);
    // An answer larger than the whole budget can never be served: 413.
    let big = json!({"method": "linear", "keyframes": keys, "samples": {"count": 1_000_000}});
    s.post("/v1/sample", &big)
        .await
        .assert_problem(413, Some("/samples"));
    // Streamed (a few chunks in memory at a time), it fits.
    let r = s
        .reply(
            s.client
                .post(s.url("/v1/sample"))
                .header("accept", "application/octet-stream")
                .json(&big),
        )
        .await;
    assert_eq!(r.status, 200);
}

#[tokio::test]
async fn work_that_grows_with_the_degree_is_refused_up_front() {
    let s = start().await;
    let points: Vec<Value> = (0..1024)
        .map(|i| json!({"value": [(i as f64).sin(), (i as f64).cos()]}))
        .collect();
    let body = json!({"method": "bezier", "keyframes": points, "samples": {"count": 1_000_000}});
    s.post("/v1/sample", &body)
        .await
        .assert_problem(413, Some("/samples"));
    // A reasonable count of the same curve is served.
    let body = json!({"method": "bezier", "keyframes": points, "samples": {"count": 100}});
    assert_eq!(s.post("/v1/sample", &body).await.status, 200);
}

#[tokio::test]
async fn no_number_that_is_not_a_number_leaves() {
    let s = start().await;
    // An easing whose y overflows.
    let r = s
        .post(
            "/v1/easing",
            &json!({"easing": {"cubic_bezier": [0.5, 1e308, 0.5, 0]}, "count": 5}),
        )
        .await;
    r.assert_problem(422, Some("/easing/cubic_bezier/1"));
    // A camera fov between keys 1e-310 apart; a lagrange fov that overshoots.
    let cam = |keys: Value, extra: Value| {
        let mut b = json!({"keyframes": keys});
        for (k, v) in extra.as_object().unwrap() {
            b[k] = v.clone();
        }
        b
    };
    let close_keys = json!([
        {"t": 0, "position": [0, 0, 0], "orientation": [0, 0, 0, 1], "fov": 40},
        {"t": 1e-310, "position": [1, 0, 0], "orientation": [0, 0, 0, 1], "fov": 60},
        {"t": 1, "position": [2, 0, 0], "orientation": [0, 0, 0, 1], "fov": 50}]);
    for extra in [
        json!({}),
        json!({"fov_interpolation": "position"}),
        json!({"fov_interpolation": "position", "position_method": "cubic_spline"}),
        json!({"position_method": "lagrange", "fov_interpolation": "position"}),
    ] {
        let r = s
            .post("/v1/camera-path", &cam(close_keys.clone(), extra.clone()))
            .await;
        // Served with numbers, or refused: never a null.
        assert!(r.status == 200 || r.status == 422, "{extra}: {}", r.text);
        assert!(!r.text.contains("null"), "{extra}: {}", r.text);
    }
    let wavy: Vec<Value> = (0..12)
        .map(|i| json!({"t": i, "position": [i, 0, 0], "orientation": [0, 0, 0, 1], "fov": if i % 2 == 0 { 10 } else { 170 }}))
        .collect();
    let r = s
        .post(
            "/v1/camera-path",
            &cam(
                json!(wavy),
                json!({"position_method": "lagrange", "fov_interpolation": "position"}),
            ),
        )
        .await;
    r.assert_problem(422, Some("/fov_interpolation"));
    // Arc length of a path 1e308 long, in every representation.
    let huge = json!({"method": "linear", "keyframes": [{"t": 0, "value": [-1e308, 0]}, {"t": 1, "value": [1e308, 0]}],
                      "include_arc_length": true});
    for accept in [
        "application/json",
        "text/csv",
        "application/x-ndjson",
        "image/svg+xml",
    ] {
        let r = s
            .reply(
                s.client
                    .post(s.url("/v1/sample"))
                    .header("accept", accept)
                    .json(&huge),
            )
            .await;
        r.assert_problem(422, Some("/keyframes"));
    }
    // f32 rows cannot carry 1e39.
    let r = s
        .reply(
            s.client
                .post(s.url("/v1/sample"))
                .header("accept", "application/octet-stream")
                .json(&json!({"method": "linear", "keyframes": [{"t": 0, "value": 1e39}, {"t": 1, "value": 0}]})),
        )
        .await;
    r.assert_problem(422, Some("/keyframes"));
}

/// A curve scaled beyond f64 (1e300 by 6e16: schemathesis's find) has
/// pieces whose control values are not finite. Extrema split them forever
/// (NaN settles no sign) until the 10 s limit, holding a compute slot, and
/// nearest answered a point the curve does not have. Both are a 422 now,
/// as bounds and length already were.
#[tokio::test]
async fn queries_on_a_curve_beyond_f64_are_a_422() {
    let s = start().await;
    let keys = json!([{"t": 0, "value": [-1e300, 2]}, {"t": 1, "value": [3, 0]}, {"t": 2, "value": [0, 1]}]);
    for (query, pointer) in [
        (json!({"extrema": {}}), "/queries/0"),
        (json!({"nearest": {"point": [1, 1]}}), "/queries/0"),
        (json!({"bounds": {}}), "/queries/0"),
        (json!({"length": {}}), "/keyframes"),
    ] {
        let body = json!({"method": "cubic_spline", "keyframes": keys, "queries": [query],
                          "transform": {"scale": 6e16}});
        let p = s
            .post("/v1/query", &body)
            .await
            .assert_problem(422, Some(pointer));
        assert!(
            p["detail"].as_str().is_some_and(|d| d.contains("f64")),
            "{query}: {p}"
        );
    }
}

#[tokio::test]
async fn lagrange_extends_exactly_far_outside() {
    let s = start().await;
    let keys: Vec<Value> = (0..8).map(|i| json!({"t": i, "value": i * i})).collect();
    let r = s
        .sample(&json!({"method": "lagrange", "keyframes": keys, "samples": {"t": [1000, -1000]}, "extrapolate": "extend", "derivatives": 2}))
        .await;
    assert_eq!(r["values"], json!([[1e6], [1e6]]));
    assert_eq!(r["derivatives"], json!([[2000.0], [-2000.0]]));
    assert_eq!(r["second_derivatives"], json!([[2.0], [2.0]]));
    let keys = json!([{"t": 0, "value": 0}, {"t": 1, "value": 1}, {"t": 2, "value": 4}]);
    let r = s
        .sample(&json!({"method": "lagrange", "keyframes": keys, "samples": {"t": [1e8]}, "extrapolate": "extend"}))
        .await;
    assert_eq!(r["values"], json!([[1e16]]));
}

/// A client that writes its whole body before reading (Python's requests)
/// reads the 413, not a reset.
#[test]
fn a_body_over_the_limit_written_whole_still_gets_its_413() {
    use std::io::{Read, Write};
    let runtime = tokio::runtime::Runtime::new().unwrap();
    let s = runtime.block_on(start_with(config(&["--max-body-bytes", "1000000"])));
    let address = addr(&s);
    let answer = std::thread::spawn(move || {
        let mut c = std::net::TcpStream::connect(address).unwrap();
        c.set_read_timeout(Some(Duration::from_secs(60))).unwrap();
        // Three times the limit (the server reads up to four times it).
        let body = vec![b' '; 3_000_000];
        let head = format!(
            "POST /v1/sample HTTP/1.1\r\nhost: x\r\ncontent-type: application/json\r\ncontent-length: {}\r\n\r\n",
            body.len()
        );
        c.write_all(head.as_bytes()).unwrap();
        c.write_all(&body).expect("the server reads the body it refuses");
        let mut out = Vec::new();
        let _ = c.read_to_end(&mut out);
        String::from_utf8_lossy(&out).to_string()
    })
    .join()
    .unwrap();
    assert!(
        answer.starts_with("HTTP/1.1 413"),
        "{}",
        &answer[..answer.len().min(300)]
    );
    runtime.block_on(s.stop()).unwrap();
}

#[tokio::test]
async fn a_client_that_expects_100_continue_is_refused_before_it_sends() {
    let s = start_with(config(&["--max-body-bytes", "1000"])).await;
    let mut c = TcpStream::connect(addr(&s)).await.unwrap();
    c.write_all(b"POST /v1/sample HTTP/1.1\r\nhost: x\r\ncontent-type: application/json\r\ncontent-length: 5000000\r\nexpect: 100-continue\r\n\r\n")
        .await
        .unwrap();
    let answer = read_response(&mut c).await.unwrap();
    assert!(answer.starts_with("HTTP/1.1 413"), "{answer}");
}

#[tokio::test]
async fn echoes_are_short_and_numbers_are_short() {
    let s = start().await;
    // Duplicate params: the last does not silently win.
    let r = s
        .post_raw(
            "/v1/sample",
            "application/json",
            r#"{"method":"catmull_rom","params":{"alpha":0.5,"alpha":1},"keyframes":[{"t":0,"value":0},{"t":1,"value":1}]}"#,
        )
        .await;
    r.assert_problem(400, Some("/params/alpha"));
    // A 7 MB method name and a 60 KB path are not echoed whole.
    let body = format!(r#"{{"method":"{}","keyframes":[]}}"#, "x".repeat(7_000_000));
    let r = s.post_raw("/v1/sample", "application/json", body).await;
    r.assert_problem(400, Some("/method"));
    assert!(r.text.len() < 4096, "{} bytes", r.text.len());
    let mut c = TcpStream::connect(addr(&s)).await.unwrap();
    let long = format!("GET /{} HTTP/1.1\r\nhost: x\r\n\r\n", "p".repeat(60_000));
    c.write_all(long.as_bytes()).await.unwrap();
    let answer = read_response(&mut c).await.unwrap();
    // (Over the 32 KiB target limit: a 414 that does not repeat it.)
    assert!(answer.starts_with("HTTP/1.1 414"), "{}", &answer[..200]);
    assert!(answer.len() < 4096, "{} bytes", answer.len());
    // Numbers in messages are shortest round trip, not 309 digits.
    let body = json!({"method": "linear", "keyframes": [{"t": 1e308, "value": 0}, {"t": 1e307, "value": 1}]});
    let p = s
        .post("/v1/sample", &body)
        .await
        .assert_problem(422, Some("/keyframes/1/t"));
    assert!(
        p["detail"]
            .as_str()
            .unwrap()
            .contains("1e307 follows 1e308"),
        "{p}"
    );
    // Overflow gives the right message.
    let cam = json!({"keyframes": [
        {"t": 0, "position": [-1e308, 0, 0], "look_at": [1e308, 0, 0]},
        {"t": 1, "position": [0, 0, 0], "orientation": [0, 0, 0, 1e300]}]});
    let p = s
        .post("/v1/camera-path", &cam)
        .await
        .assert_problem(422, Some("/keyframes/0/look_at"));
    assert!(p["detail"].as_str().unwrap().contains("too far"), "{p}");
}

/// A connection whose request (an NDJSON stream of 1M samples, far more
/// than the socket buffers hold) is answered but not read beyond its head:
/// its answer is in flight until the connection is dropped.
async fn streaming_unread(s: &common::Server) -> TcpStream {
    let body = r#"{"method":"linear","keyframes":[{"t":0,"value":0},{"t":1,"value":1}],"samples":{"count":1000000}}"#;
    let mut c = TcpStream::connect(addr(s)).await.unwrap();
    let request = format!(
        "POST /v1/sample HTTP/1.1\r\nhost: x\r\naccept: application/x-ndjson\r\ncontent-type: application/json\r\ncontent-length: {}\r\n\r\n{body}",
        body.len()
    );
    c.write_all(request.as_bytes()).await.unwrap();
    let mut head = [0u8; 12];
    c.read_exact(&mut head).await.unwrap();
    assert_eq!(&head, b"HTTP/1.1 200");
    c
}

/// `GET /healthz` on `c`, and its answer.
async fn healthz_on(c: &mut TcpStream) -> Option<String> {
    c.write_all(b"GET /healthz HTTP/1.1\r\nhost: x\r\n\r\n")
        .await
        .ok()?;
    read_response(c).await
}

/// At the cap, idle connections (kept alive, or never a byte sent) make
/// way for new ones, the idlest first; one with an answer in flight is
/// never closed for this (nor one with a request half-read: the unit test
/// of the registry). Counted in /metrics. Each step waits on what the
/// server has done (answers read), not on time.
#[tokio::test]
async fn idle_connections_make_way_at_the_cap() {
    let s = start_with(config(&[
        "--max-connections",
        "3",
        "--keep-alive-timeout-ms",
        "600000",
        "--request-timeout-ms",
        "600000",
        "--concurrency-limit",
        "4",
    ]))
    .await;
    // A connection that never sends a byte (accepted first: the idlest),
    // one kept alive after an answer, one with an answer in flight.
    let mut silent = TcpStream::connect(addr(&s)).await.unwrap();
    let mut kept = TcpStream::connect(addr(&s)).await.unwrap();
    assert!(
        healthz_on(&mut kept)
            .await
            .unwrap()
            .starts_with("HTTP/1.1 200")
    );
    let mut busy = streaming_unread(&s).await;
    // At the cap a fresh connection is served: the silent one made way.
    let mut fresh = TcpStream::connect(addr(&s)).await.unwrap();
    let answer = tokio::time::timeout(Duration::from_secs(60), healthz_on(&mut fresh))
        .await
        .expect("served at the cap");
    assert!(answer.unwrap().starts_with("HTTP/1.1 200"));
    let (_, closed) = read_until_close(&mut silent, Duration::from_secs(60)).await;
    assert!(closed, "the idlest connection was closed");
    // Another: the kept-alive one (idler than fresh) makes way.
    let mut second = TcpStream::connect(addr(&s)).await.unwrap();
    assert!(
        healthz_on(&mut second)
            .await
            .unwrap()
            .starts_with("HTTP/1.1 200")
    );
    let (_, closed) = read_until_close(&mut kept, Duration::from_secs(60)).await;
    assert!(closed, "the kept-alive connection was closed");
    // The busy one was never closed: its stream reads to the end.
    let (rest, closed) = read_until_close(&mut busy, Duration::from_millis(200)).await;
    assert!(!closed && !rest.is_empty(), "the busy connection was cut");
    // Counted: read on a connection already open (a new one would evict).
    second
        .write_all(b"GET /metrics HTTP/1.1\r\nhost: x\r\n\r\n")
        .await
        .unwrap();
    let metrics = read_response(&mut second).await.unwrap();
    assert!(
        metrics.contains("inbetween_idle_connections_evicted_total 2\n"),
        "{metrics}"
    );
}

/// `--drain-delay-ms`: after the stop (SIGTERM's, a plain future here) the
/// listener stays open for the window: a fresh connection gets `/readyz`
/// 503 `{"status":"draining"}`, `/healthz` 200 and a `/v1/sample` 200 (with
/// `connection: close`); after the window, connections are refused. The
/// window (10 s) dwarfs the few milliseconds the checks take, however
/// loaded the machine; its end is waited for, not timed.
#[tokio::test]
async fn a_drain_window_keeps_the_listener_open() {
    let window = Duration::from_secs(10);
    let s = start_with(config(&["--drain-delay-ms", "10000"])).await;
    let target = addr(&s);
    let started = Instant::now();
    let stopped = tokio::spawn(s.stop());
    let ask = |request: String| {
        let target = target.clone();
        async move {
            let mut c = TcpStream::connect(&target)
                .await
                .expect("the listener is open in the window");
            c.write_all(request.as_bytes()).await.unwrap();
            read_response(&mut c).await.unwrap()
        }
    };
    let get = |path: &str| format!("GET {path} HTTP/1.1\r\nhost: x\r\n\r\n");
    // The stop is seen at once (asked until /readyz turns).
    let ready = loop {
        let r = ask(get("/readyz")).await;
        if !r.starts_with("HTTP/1.1 200") {
            break r;
        }
        tokio::time::sleep(Duration::from_millis(20)).await;
    };
    assert!(ready.starts_with("HTTP/1.1 503"), "{ready}");
    assert!(ready.ends_with(r#"{"status":"draining"}"#), "{ready}");
    let healthz = ask(get("/healthz")).await;
    assert!(healthz.starts_with("HTTP/1.1 200"), "{healthz}");
    let sample = ask(post("/v1/sample", SMALL)).await;
    assert!(sample.starts_with("HTTP/1.1 200"), "{sample}");
    assert!(
        sample.to_ascii_lowercase().contains("connection: close"),
        "{sample}"
    );
    // After the window the listener closes, and the server exits cleanly.
    stopped.await.unwrap().expect("drained");
    assert!(started.elapsed() >= window);
    assert!(TcpStream::connect(&target).await.is_err());
}

/// What HTTP/1.1 itself refuses (RFC 9112), over a raw socket so that no
/// client library mends the request first: no Host, two, or one that is no
/// host[:port] (400); a transfer coding other than chunked (501), chunked
/// twice (400); a header block over `--max-header-bytes` (431). Each as
/// problem+json.
#[tokio::test]
async fn http_itself_refuses_what_a_front_server_would() {
    let s = start_with(config(&["--max-header-bytes", "4096"])).await;
    let body = SMALL.as_bytes();
    let chunked = format!("{:x}\r\n{}\r\n0\r\n\r\n", body.len(), SMALL);
    let te = |coding: &str| {
        format!(
            "POST /v1/sample HTTP/1.1\r\nhost: x\r\ncontent-type: application/json\r\ntransfer-encoding: {coding}\r\n\r\n{chunked}"
        )
    };
    let big = format!(
        "GET /healthz HTTP/1.1\r\nhost: x\r\nx-big: {}\r\n\r\n",
        "a".repeat(5000)
    );
    let fits = format!(
        "GET /healthz HTTP/1.1\r\nhost: x\r\nx-big: {}\r\n\r\n",
        "a".repeat(3000)
    );
    let cases: Vec<(String, &str)> = vec![
        (
            "GET /healthz HTTP/1.1\r\nhost: localhost:8080\r\n\r\n".into(),
            "200",
        ),
        (
            "GET /healthz HTTP/1.1\r\nhost: [::1]:8080\r\n\r\n".into(),
            "200",
        ),
        ("GET /healthz HTTP/1.0\r\n\r\n".into(), "200"),
        ("GET /healthz HTTP/1.1\r\n\r\n".into(), "400"),
        (
            "GET /healthz HTTP/1.1\r\nhost: a\r\nhost: b\r\n\r\n".into(),
            "400",
        ),
        ("GET /healthz HTTP/1.1\r\nhost: a/b@c\r\n\r\n".into(), "400"),
        (te("chunked"), "200"),
        (te("gzip, chunked"), "501"),
        (te("identity, chunked"), "501"),
        (te("chunked, chunked"), "400"),
        (fits, "200"),
        (big, "431"),
    ];
    for (request, status) in &cases {
        let mut c = TcpStream::connect(addr(&s)).await.unwrap();
        c.write_all(request.as_bytes()).await.unwrap();
        let answer = read_response(&mut c).await.unwrap_or_default();
        let first = answer.lines().next().unwrap_or_default().to_string();
        assert!(
            first.contains(&format!(" {status} ")),
            "{first} for {}",
            &request[..request.len().min(90)]
        );
        if *status != "200" {
            assert!(
                answer
                    .to_ascii_lowercase()
                    .contains("content-type: application/problem+json"),
                "{answer}"
            );
        }
    }
}

/// Requests HTTP parsing refuses before the application (hyper answers
/// those itself, with no body) are counted by reason in
/// `inbetween_http_rejected_total`; a long target the server can still
/// read is a 414 problem of its own.
#[tokio::test]
async fn rejections_before_the_application_are_counted() {
    let s = start().await;
    let counter = |reason: &'static str| {
        let s = &s;
        async move {
            let text = s.get("/metrics").await.text;
            let line = format!("inbetween_http_rejected_total{{reason=\"{reason}\"}} ");
            text.lines()
                .find_map(|l| l.strip_prefix(line.as_str()))
                .and_then(|v| v.trim().parse::<u64>().ok())
                .unwrap_or_else(|| panic!("no {line} in {text}"))
        }
    };
    assert_eq!(
        (counter("malformed").await, counter("too_large").await),
        (0, 0)
    );
    let ask = |raw: Vec<u8>| {
        let address = addr(&s);
        async move {
            let mut c = TcpStream::connect(address).await.unwrap();
            c.write_all(&raw).await.unwrap();
            read_response(&mut c).await.unwrap_or_default()
        }
    };
    let garbage = ask(b"GARBAGE\r\n\r\n".to_vec()).await;
    assert!(garbage.starts_with("HTTP/1.1 400"), "{garbage}");
    let mut huge = b"GET /healthz HTTP/1.1\r\nhost: x\r\nx-big: ".to_vec();
    huge.extend(std::iter::repeat_n(b'a', 500_000));
    huge.extend_from_slice(b"\r\n\r\n");
    let answer = ask(huge).await;
    assert!(
        answer.starts_with("HTTP/1.1 431"),
        "{}",
        &answer[..answer.len().min(80)]
    );
    let long = format!("GET /{} HTTP/1.1\r\nhost: x\r\n\r\n", "a".repeat(40_000));
    let answer = ask(long.into_bytes()).await;
    assert!(answer.starts_with("HTTP/1.1 414"), "{answer}");
    assert!(answer.contains("application/problem+json"), "{answer}");
    // The counts arrive as the connections end (within 30 s on any machine).
    for _ in 0..3000 {
        if counter("malformed").await == 1 && counter("too_large").await == 1 {
            return;
        }
        tokio::time::sleep(Duration::from_millis(10)).await;
    }
    panic!(
        "counted malformed {} and too_large {}",
        counter("malformed").await,
        counter("too_large").await
    );
}
