//! Representations by Accept: CSV, NDJSON (streamed), f32 rows, SVG; 406;
//! compression; the playground page.

mod common;

use common::{floats, start};
use serde_json::{Value, json};

fn curve(dim: usize) -> Value {
    let keys: Vec<Value> = (0..5)
        .map(|i| {
            let v: Vec<f64> = (0..dim)
                .map(|d| ((i * (d + 1)) as f64 * 0.7).sin() * 3.0)
                .collect();
            json!({"t": i as f64 * 0.5, "value": v})
        })
        .collect();
    json!({"method": "cubic_spline", "keyframes": keys, "samples": {"count": 9}})
}

async fn ask(s: &common::Server, path: &str, accept: &str, body: &Value) -> reqwest::Response {
    s.client
        .post(s.url(path))
        .header("accept", accept)
        .json(body)
        .send()
        .await
        .unwrap()
}

#[tokio::test]
async fn csv_parses_back_to_the_json_numbers() {
    let s = start().await;
    for dim in [1, 3] {
        let mut body = curve(dim);
        body["derivatives"] = json!(2);
        body["include_arc_length"] = json!(true);
        let json_answer = s.sample(&body).await;
        let r = ask(&s, "/v1/sample", "text/csv", &body).await;
        assert_eq!(r.status(), 200);
        assert!(
            r.headers()["content-type"]
                .to_str()
                .unwrap()
                .starts_with("text/csv")
        );
        let text = r.text().await.unwrap();
        let mut lines = text.lines();
        let header = lines.next().unwrap();
        let want = if dim == 1 {
            "t,value,dvalue,ddvalue,s"
        } else {
            "t,x,y,z,dx,dy,dz,ddx,ddy,ddz,s"
        };
        assert_eq!(header, want);
        let rows: Vec<Vec<f64>> = lines
            .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
            .collect();
        assert_eq!(rows.len(), 9);
        for (i, row) in rows.iter().enumerate() {
            let mut expected = vec![json_answer["t"][i].as_f64().unwrap()];
            for col in ["values", "derivatives", "second_derivatives"] {
                expected.extend(floats(&json_answer[col][i]));
            }
            expected.push(json_answer["arc_length"][i].as_f64().unwrap());
            assert_eq!(row, &expected, "row {i}");
        }
    }
}

#[tokio::test]
async fn ndjson_streams_a_million_samples() {
    let s = start().await;
    let body = json!({"method": "linear", "keyframes": [{"t": 0, "value": [0, 0]}, {"t": 1, "value": [1, 2]}],
                      "samples": {"count": 1_000_000}});
    let mut r = ask(&s, "/v1/sample", "application/x-ndjson", &body).await;
    assert_eq!(r.status(), 200);
    assert_eq!(r.headers()["content-type"], "application/x-ndjson");
    assert!(
        r.headers().get("content-length").is_none(),
        "a streamed body has no length up front"
    );
    assert_eq!(r.headers()["x-count"], "1000000");
    // The first chunk arrives while most of the body is still to come.
    let first = r.chunk().await.unwrap().expect("a first chunk");
    let mut total = first.len();
    let mut chunks = 1;
    let mut tail = first.to_vec();
    while let Some(c) = r.chunk().await.unwrap() {
        total += c.len();
        chunks += 1;
        if tail.len() < 1 << 16 {
            tail.extend_from_slice(&c);
        }
    }
    assert!(
        chunks > 10 && first.len() * 10 < total,
        "{chunks} chunks, first {} of {total} bytes",
        first.len()
    );
    let text = String::from_utf8(tail).unwrap();
    let line: Value = serde_json::from_str(text.lines().next().unwrap()).unwrap();
    assert_eq!(line, json!({"t": 0.0, "value": [0.0, 0.0]}));
    let line: Value = serde_json::from_str(text.lines().nth(1).unwrap()).unwrap();
    assert_eq!(line["t"].as_f64().unwrap(), 1.0 / 999_999.0);
    // Small answers parse line by line, with derivatives when asked.
    let mut body = curve(2);
    body["derivatives"] = json!(1);
    let text = ask(&s, "/v1/sample", "application/x-ndjson", &body)
        .await
        .text()
        .await
        .unwrap();
    let lines: Vec<Value> = text
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    assert_eq!(lines.len(), 9);
    assert_eq!(lines[3]["derivative"].as_array().unwrap().len(), 2);
}

#[tokio::test]
async fn binary_rows_for_webgl() {
    let s = start().await;
    for dim in 1..=4 {
        let body = curve(dim);
        let json_answer = s.sample(&body).await;
        let r = ask(&s, "/v1/sample", "application/octet-stream", &body).await;
        assert_eq!(r.status(), 200);
        assert_eq!(r.headers()["x-dimension"], dim.to_string().as_str());
        assert_eq!(r.headers()["x-count"], "9");
        let bytes = r.bytes().await.unwrap();
        assert_eq!(bytes.len(), 9 * (dim + 1) * 4);
        let f: Vec<f32> = bytes
            .chunks_exact(4)
            .map(|b| f32::from_le_bytes([b[0], b[1], b[2], b[3]]))
            .collect();
        for i in 0..9 {
            assert_eq!(
                f[i * (dim + 1)],
                json_answer["t"][i].as_f64().unwrap() as f32
            );
            for d in 0..dim {
                assert_eq!(
                    f[i * (dim + 1) + 1 + d],
                    json_answer["values"][i][d].as_f64().unwrap() as f32
                );
            }
        }
    }
}

/// f32 rows carry every column that was asked for, named in `x-columns`.
#[tokio::test]
async fn binary_rows_carry_derivatives_and_arc_length() {
    let s = start().await;
    let mut body = curve(2);
    body["derivatives"] = json!(2);
    body["include_arc_length"] = json!(true);
    let j = s.sample(&body).await;
    let r = ask(&s, "/v1/sample", "application/octet-stream", &body).await;
    assert_eq!(r.status(), 200);
    assert_eq!(r.headers()["x-columns"], "t,x,y,dx,dy,ddx,ddy,s");
    let f: Vec<f32> = r
        .bytes()
        .await
        .unwrap()
        .chunks_exact(4)
        .map(|b| f32::from_le_bytes([b[0], b[1], b[2], b[3]]))
        .collect();
    assert_eq!(f.len(), 9 * 8);
    for (i, row) in f.chunks_exact(8).enumerate() {
        let want: Vec<f32> = [
            vec![j["t"][i].as_f64().unwrap()],
            floats(&j["values"][i]),
            floats(&j["derivatives"][i]),
            floats(&j["second_derivatives"][i]),
            vec![j["arc_length"][i].as_f64().unwrap()],
        ]
        .concat()
        .into_iter()
        .map(|x| x as f32)
        .collect();
        assert_eq!(row, want.as_slice(), "row {i}");
    }
    let camera = json!({"keyframes": [
        {"t": 0, "position": [0, 0, 0], "orientation": [0, 0, 0, 1]},
        {"t": 1, "position": [1, 0, 0], "orientation": [0, 0, 0, 1]}]});
    let r = ask(&s, "/v1/camera-path", "application/octet-stream", &camera).await;
    assert_eq!(r.headers()["x-columns"], "t,x,y,z,qx,qy,qz,qw,fov");
}

#[tokio::test]
async fn svg_of_a_2d_curve() {
    let s = start().await;
    let body = json!({"method": "bezier", "keyframes": [{"value": [0, 0]}, {"value": [1, 3]}, {"value": [4, 3]}, {"value": [5, 0]}],
                      "samples": {"count": 50}});
    let r = ask(&s, "/v1/sample", "image/svg+xml", &body).await;
    assert_eq!(r.status(), 200);
    assert_eq!(r.headers()["content-type"], "image/svg+xml");
    let text = r.text().await.unwrap();
    let doc = roxmltree::Document::parse(&text).expect("well-formed XML");
    let root = doc.root_element();
    assert_eq!(root.tag_name().name(), "svg");
    assert!(root.attribute("viewBox").is_some());
    let count = |name: &str| {
        doc.descendants()
            .filter(|n| n.tag_name().name() == name)
            .count()
    };
    assert_eq!(count("path"), 1);
    assert_eq!(count("circle"), 4);
    assert_eq!(count("polyline"), 1);
    let d = doc
        .descendants()
        .find(|n| n.tag_name().name() == "path")
        .unwrap()
        .attribute("d")
        .unwrap();
    assert_eq!(d.matches('L').count(), 49);
    // Not for a 3-D curve.
    let r = s
        .reply(
            s.client
                .post(s.url("/v1/sample"))
                .header("accept", "image/svg+xml")
                .json(&curve(3)),
        )
        .await;
    r.assert_problem(406, None);
}

#[tokio::test]
async fn unacceptable_and_default_representations() {
    let s = start().await;
    let r = s
        .reply(
            s.client
                .post(s.url("/v1/sample"))
                .header("accept", "application/xml")
                .json(&curve(2)),
        )
        .await;
    let p = r.assert_problem(406, None);
    assert!(p["detail"].as_str().unwrap().contains("text/csv"));
    let r = s
        .reply(
            s.client
                .post(s.url("/v1/sample"))
                .header("accept", "*/*")
                .json(&curve(2)),
        )
        .await;
    assert_eq!(
        (r.status.as_u16(), r.content_type()),
        (200, "application/json")
    );
    // Errors stay problem+json whatever was asked for.
    let mut bad = curve(2);
    bad["samples"] = json!({"count": 1});
    let r = s
        .reply(
            s.client
                .post(s.url("/v1/sample"))
                .header("accept", "text/csv")
                .json(&bad),
        )
        .await;
    r.assert_problem(422, Some("/samples/count"));
    let r = s
        .reply(
            s.client
                .post(s.url("/v1/camera-path"))
                .header("accept", "image/svg+xml")
                .json(&json!({})),
        )
        .await;
    r.assert_problem(406, None);
}

#[tokio::test]
async fn camera_frames_in_every_representation() {
    let s = start().await;
    let body = json!({"keyframes": [
        {"t": 0, "position": [0, 2, 10], "look_at": [0, 0, 0], "fov": 50},
        {"t": 1, "position": [8, 3, 6], "orientation": [0, 0.38, 0, 0.92], "fov": 40}], "fps": 10});
    let j: Value = ask(&s, "/v1/camera-path", "application/json", &body)
        .await
        .json()
        .await
        .unwrap();
    let frames = j["frames"].as_array().unwrap();
    // 10 fps over the keys' one second, both ends: 11 frames.
    assert_eq!(frames.len(), 11);
    let csv = ask(&s, "/v1/camera-path", "text/csv", &body)
        .await
        .text()
        .await
        .unwrap();
    // The header, then a row per frame: zipping the rows below with the
    // frames would pass on an empty CSV.
    assert_eq!(csv.lines().count(), 1 + frames.len());
    let mut lines = csv.lines();
    assert_eq!(
        lines.next().unwrap(),
        "t,x,y,z,qx,qy,qz,qw,fx,fy,fz,ux,uy,uz,fov"
    );
    for (line, f) in lines.zip(frames) {
        let row: Vec<f64> = line.split(',').map(|x| x.parse().unwrap()).collect();
        let mut want = vec![f["t"].as_f64().unwrap()];
        for key in ["position", "orientation", "forward", "up"] {
            want.extend(floats(&f[key]));
        }
        want.push(f["fov"].as_f64().unwrap());
        assert_eq!(row, want);
    }
    let nd = ask(&s, "/v1/camera-path", "application/x-ndjson", &body)
        .await
        .text()
        .await
        .unwrap();
    let parsed: Vec<Value> = nd
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    assert_eq!(&parsed, frames);
    let r = ask(&s, "/v1/camera-path", "application/octet-stream", &body).await;
    assert_eq!(r.headers()["x-dimension"], "8");
    assert_eq!(r.headers()["x-count"], "11");
    assert_eq!(r.bytes().await.unwrap().len(), 11 * 9 * 4);
    // Many frames stream too: first bytes before the end, the last frame at the last key.
    let mut long = body.clone();
    long["fps"] = json!(50_000);
    let mut r = ask(&s, "/v1/camera-path", "application/x-ndjson", &long).await;
    assert_eq!(r.status(), 200);
    assert_eq!(r.headers()["x-count"], "50001");
    assert!(r.headers().get("content-length").is_none());
    let mut chunks = 0;
    let mut all = Vec::new();
    while let Some(c) = r.chunk().await.unwrap() {
        chunks += 1;
        all.extend_from_slice(&c);
    }
    assert!(chunks > 5, "{chunks} chunks");
    let text = String::from_utf8(all).unwrap();
    assert_eq!(text.lines().count(), 50001);
    let frame: Value = serde_json::from_str(text.lines().last().unwrap()).unwrap();
    assert_eq!(frame["t"], 1.0);
    assert_eq!(frame["position"], json!([8.0, 3.0, 6.0]));
}

#[tokio::test]
async fn compression_when_asked() {
    let s = start().await;
    let body = json!({"method": "linear", "keyframes": [{"t": 0, "value": 0}, {"t": 1, "value": 1}], "samples": {"count": 2000}});
    let plain = s.sample(&body).await;
    for encoding in ["gzip", "br"] {
        let raw = reqwest::Client::builder()
            .no_proxy()
            .no_gzip()
            .build()
            .unwrap();
        let r = raw
            .post(s.url("/v1/sample"))
            .header("accept-encoding", encoding)
            .json(&body)
            .send()
            .await
            .unwrap();
        assert_eq!(r.headers()["content-encoding"], encoding);
        let compressed = r.bytes().await.unwrap().len();
        assert!(
            compressed * 3 < serde_json::to_vec(&plain).unwrap().len(),
            "{encoding}: {compressed} bytes"
        );
    }
    // A client that decompresses gets the same document.
    let auto = reqwest::Client::builder().no_proxy().build().unwrap();
    let r: Value = auto
        .post(s.url("/v1/sample"))
        .json(&body)
        .send()
        .await
        .unwrap()
        .json()
        .await
        .unwrap();
    assert_eq!(r, plain);
}

#[tokio::test]
async fn playground_is_self_contained() {
    let s = start().await;
    let r = s.get("/").await;
    assert_eq!(r.status, 200);
    assert_eq!(r.content_type(), "text/html; charset=utf-8");
    let html = &r.text;
    assert!(
        html.contains("<canvas") && html.contains("/v1/sample") && html.contains("/v1/methods")
    );
    // No external scripts, styles, fonts or images; a <link> (the icon)
    // carries its data inline.
    for needle in ["src=\"http", "href=\"http", "@import", "url(http"] {
        assert!(!html.contains(needle), "external asset: {needle}");
    }
    for link in html.split("<link ").skip(1) {
        assert!(
            link.contains("href=\"data:"),
            "external link: {}",
            &link[..link.len().min(80)]
        );
    }
    // What every browser asks for: the same icon, SVG, cacheable.
    let icon = s.get("/favicon.ico").await;
    assert_eq!(icon.status, 200);
    assert_eq!(icon.content_type(), "image/svg+xml");
    assert_eq!(icon.headers["cache-control"], "public, max-age=86400");
    assert!(
        icon.text
            .starts_with("<svg xmlns='http://www.w3.org/2000/svg'")
            && icon.text.ends_with("</svg>")
    );
    // The page's inline icon is this one, percent-encoded.
    let encoded = icon
        .text
        .replace('<', "%3C")
        .replace('>', "%3E")
        .replace('#', "%23");
    assert!(
        html.contains(&format!("href=\"data:image/svg+xml,{encoded}\"")),
        "{encoded}"
    );
}

#[tokio::test]
async fn a_stalled_reader_gets_a_cut_stream_not_a_complete_looking_one() {
    let mut config = inbetween::Config::defaults();
    config.request_timeout_ms = 1000;
    let s = common::start_with(config).await;
    // About 36 MB of NDJSON, far more than the socket and channel buffers hold.
    let body = json!({"method": "linear", "keyframes": [{"t": 0, "value": [0, 0, 0]}, {"t": 1, "value": [1, 2, 3]}],
                      "samples": {"count": 300_000}, "derivatives": 2});
    // Without compression, so that the transfer framing is what the client sees.
    let raw = reqwest::Client::builder()
        .no_proxy()
        .no_gzip()
        .build()
        .unwrap();
    let mut r = raw
        .post(s.url("/v1/sample"))
        .header("accept", "application/x-ndjson")
        .json(&body)
        .send()
        .await
        .unwrap();
    assert_eq!(r.status(), 200);
    let mut tail: Vec<u8> = r.chunk().await.unwrap().map_or(Vec::new(), |c| c.to_vec());
    // Stop reading for much longer than the time limit: the server gives up on us.
    tokio::time::sleep(std::time::Duration::from_secs(3)).await;
    let outcome = loop {
        match r.chunk().await {
            Ok(Some(c)) => {
                tail.extend_from_slice(&c);
                let keep = tail.len().saturating_sub(4096);
                tail.drain(..keep);
            }
            Ok(None) => break Ok(()),
            Err(e) => break Err(e),
        }
    };
    // Either the connection is cut, or (when the computing time limit fires
    // first, as on a loaded machine) the stream's last line is an error:
    // never a clean end after sample lines.
    if outcome.is_ok() {
        let text = String::from_utf8_lossy(&tail);
        let last = text.trim_end().rsplit('\n').next().unwrap_or("");
        let line: serde_json::Value = serde_json::from_str(last).unwrap();
        assert!(line["error"].is_object(), "the body ended cleanly: {last}");
    }
    // The server is fine afterwards.
    assert_eq!(s.get("/healthz").await.status, 200);
}

#[tokio::test]
async fn head_carries_the_headers_of_get() {
    // HEAD answers as GET would, without the body (RFC 9110, 9.3.2): the
    // same content type and encoding, CORS and request id headers.
    let s = start().await;
    let raw = reqwest::Client::builder()
        .no_proxy()
        .no_gzip()
        .build()
        .unwrap();
    let ask = |method: reqwest::Method| {
        raw.request(method, s.url("/openapi.yaml"))
            .header("accept-encoding", "gzip")
            .header("origin", "https://example.com")
            .send()
    };
    let get = ask(reqwest::Method::GET).await.unwrap();
    let head = ask(reqwest::Method::HEAD).await.unwrap();
    assert_eq!((get.status().as_u16(), head.status().as_u16()), (200, 200));
    for name in [
        "content-type",
        "content-encoding",
        "vary",
        "access-control-allow-origin",
    ] {
        assert_eq!(
            get.headers().get_all(name).iter().collect::<Vec<_>>(),
            head.headers().get_all(name).iter().collect::<Vec<_>>(),
            "{name}"
        );
    }
    assert_eq!(get.headers()["content-encoding"], "gzip");
    assert!(head.headers().contains_key("x-request-id"));
    assert!(head.bytes().await.unwrap().is_empty());
}

/// Every JSON-only endpoint negotiates as `/v1/sample` does: 406 for what
/// it cannot write, JSON for a range that admits it.
#[tokio::test]
async fn json_only_endpoints_refuse_what_they_cannot_write() {
    let s = start().await;
    let keys = json!([{"t": 0, "value": 0}, {"t": 1, "value": 2}]);
    let posts = [
        (
            "/v1/coefficients",
            json!({"method": "linear", "keyframes": keys}),
        ),
        (
            "/v1/query",
            json!({"method": "linear", "keyframes": keys, "queries": [{"length": {}}]}),
        ),
        ("/v1/easing", json!({"easing": "linear", "count": 3})),
    ];
    for (path, body) in &posts {
        for accept in ["text/csv", "application/xml", "application/json;q=0, */*"] {
            let r = s
                .reply(
                    s.client
                        .post(s.url(path))
                        .header("accept", accept)
                        .json(body),
                )
                .await;
            let p = r.assert_problem(406, None);
            assert!(
                p["detail"]
                    .as_str()
                    .unwrap_or_default()
                    .contains("application/json"),
                "{path} {accept}: {p}"
            );
        }
        for accept in [
            "application/json",
            "application/*",
            "*/*",
            "text/csv, */*;q=0.1",
        ] {
            let r = s
                .reply(
                    s.client
                        .post(s.url(path))
                        .header("accept", accept)
                        .json(body),
                )
                .await;
            assert_eq!(
                (r.status.as_u16(), r.content_type()),
                (200, "application/json"),
                "{path} {accept}: {}",
                r.text
            );
        }
    }
    let r = s
        .reply(
            s.client
                .get(s.url("/v1/methods"))
                .header("accept", "text/csv"),
        )
        .await;
    r.assert_problem(406, None);
}

/// `application/ndjson` (no `x-`) names NDJSON too.
#[tokio::test]
async fn ndjson_without_its_prefix_is_ndjson() {
    let s = start().await;
    let r = ask(&s, "/v1/sample", "application/ndjson", &curve(2)).await;
    assert_eq!(r.status(), 200);
    assert_eq!(r.headers()["content-type"], "application/x-ndjson");
    let text = r.text().await.unwrap();
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines.len(), 9, "{text}");
}
