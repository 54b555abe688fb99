//! Starts the real server in-process on 127.0.0.1:0 and talks to it over HTTP.
#![allow(dead_code)]

use std::time::Duration;

use inbetween::Config;
use reqwest::StatusCode;
use reqwest::header::HeaderMap;
use serde_json::{Value, json};
use tokio::sync::oneshot;
use tokio::task::JoinHandle;

pub struct Server {
    pub base: String,
    pub client: reqwest::Client,
    shutdown: Option<oneshot::Sender<()>>,
    handle: Option<JoinHandle<std::io::Result<()>>>,
}

pub struct Reply {
    pub status: StatusCode,
    pub headers: HeaderMap,
    pub text: String,
}

impl Reply {
    pub fn json(&self) -> Value {
        serde_json::from_str(&self.text).unwrap_or_else(|e| panic!("not JSON ({e}): {}", self.text))
    }

    pub fn content_type(&self) -> &str {
        self.headers
            .get("content-type")
            .and_then(|v| v.to_str().ok())
            .unwrap_or("")
    }

    /// Asserts a problem+json error with this status and pointer.
    pub fn assert_problem(&self, status: u16, pointer: Option<&str>) -> Value {
        assert_eq!(self.status.as_u16(), status, "body: {}", self.text);
        assert_eq!(self.content_type(), "application/problem+json");
        let p = self.json();
        assert_eq!(p["status"], status);
        assert!(
            p["type"]
                .as_str()
                .is_some_and(|t| t.starts_with("tag:inbetween"))
        );
        assert!(p["title"].is_string() && p["detail"].is_string());
        assert_eq!(p["pointer"].as_str(), pointer, "body: {}", self.text);
        p
    }
}

pub async fn start() -> Server {
    start_with(Config::defaults()).await
}

pub async fn start_with(config: Config) -> Server {
    let listener = tokio::net::TcpListener::bind("127.0.0.1:0").await.unwrap();
    let addr = listener.local_addr().unwrap();
    let (tx, rx) = oneshot::channel::<()>();
    let handle = tokio::spawn(inbetween::server::serve(listener, config, async move {
        let _ = rx.await;
    }));
    let client = reqwest::Client::builder()
        .no_proxy()
        .timeout(Duration::from_secs(120))
        .build()
        .unwrap();
    Server {
        base: format!("http://{addr}"),
        client,
        shutdown: Some(tx),
        handle: Some(handle),
    }
}

impl Server {
    pub fn url(&self, path: &str) -> String {
        format!("{}{}", self.base, path)
    }

    pub async fn reply(&self, req: reqwest::RequestBuilder) -> Reply {
        let r = req.send().await.expect("request failed");
        Reply {
            status: r.status(),
            headers: r.headers().clone(),
            text: r.text().await.unwrap(),
        }
    }

    pub async fn post(&self, path: &str, body: &Value) -> Reply {
        record(path, body);
        self.reply(self.client.post(self.url(path)).json(body))
            .await
    }

    pub async fn post_raw(
        &self,
        path: &str,
        content_type: &str,
        body: impl Into<reqwest::Body>,
    ) -> Reply {
        self.reply(
            self.client
                .post(self.url(path))
                .header("content-type", content_type)
                .body(body),
        )
        .await
    }

    pub async fn get(&self, path: &str) -> Reply {
        self.reply(self.client.get(self.url(path))).await
    }

    /// Posts to /v1/sample and returns the JSON body of a 200.
    pub async fn sample(&self, body: &Value) -> Value {
        let r = self.post("/v1/sample", body).await;
        assert_eq!(r.status, 200, "body: {}", r.text);
        r.json()
    }

    /// Posts to /v1/coefficients and returns the JSON body of a 200.
    pub async fn coefficients(&self, body: &Value) -> Value {
        let r = self.post("/v1/coefficients", body).await;
        assert_eq!(r.status, 200, "body: {}", r.text);
        r.json()
    }

    /// A gauge of `/metrics`.
    pub async fn gauge(&self, name: &str) -> f64 {
        let text = self.get("/metrics").await.text;
        text.lines()
            .find_map(|l| l.strip_prefix(name).and_then(|v| v.strip_prefix(' ')))
            .and_then(|v| v.trim().parse().ok())
            .unwrap_or_else(|| panic!("no gauge {name} in {text}"))
    }

    /// Waits (polling /metrics) until `slots` compute slots are taken: a
    /// condition, not a sleep, so that a loaded machine cannot outrun it.
    pub async fn wait_for_busy_slots(&self, slots: f64) {
        self.wait_for_gauge("inbetween_compute_slots_busy", slots)
            .await;
    }

    /// Waits (polling /metrics) until gauge `name` is at least `value`.
    pub async fn wait_for_gauge(&self, name: &str, value: f64) {
        while self.gauge(name).await < value {
            tokio::time::sleep(Duration::from_millis(20)).await;
        }
    }

    /// Triggers the shutdown and waits for the server to return.
    pub async fn stop(mut self) -> std::io::Result<()> {
        if let Some(tx) = self.shutdown.take() {
            let _ = tx.send(());
        }
        self.handle.take().unwrap().await.unwrap()
    }
}

/// With `INBETWEEN_RECORD_BODIES=FILE`, appends each posted body to FILE as
/// one JSON line `{"path": .., "body": ..}`: the corpus that
/// `tests/oracle/replay.py` sends to two builds to compare their answers.
fn record(path: &str, body: &Value) {
    use std::io::Write;
    let Some(file) = std::env::var_os("INBETWEEN_RECORD_BODIES") else {
        return;
    };
    let line = serde_json::json!({"path": path, "body": body}).to_string() + "\n";
    let mut f = std::fs::OpenOptions::new()
        .create(true)
        .append(true)
        .open(file)
        .expect("INBETWEEN_RECORD_BODIES: cannot open the file");
    f.write_all(line.as_bytes())
        .expect("INBETWEEN_RECORD_BODIES: cannot write");
}

/// `a` equals `b` to 1e-12 relative (plus 1e-14 absolute, for expected zeros).
pub fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-12 * b.abs() + 1e-14
}

#[track_caller]
pub fn assert_close(a: &Value, b: f64) {
    let a = a.as_f64().unwrap_or_else(|| panic!("not a number: {a}"));
    assert!(close(a, b), "{a} != {b} (diff {})", a - b);
}

#[track_caller]
pub fn assert_all_close(a: &Value, b: &[f64]) {
    let a = a.as_array().unwrap_or_else(|| panic!("not an array: {a}"));
    assert_eq!(a.len(), b.len(), "{a:?} vs {b:?}");
    for (x, y) in a.iter().zip(b) {
        assert_close(x, *y);
    }
}

/// A column of a JSON array of numbers as f64.
pub fn floats(v: &Value) -> Vec<f64> {
    v.as_array()
        .unwrap_or_else(|| panic!("not an array: {v}"))
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}

/// One request for each computing endpoint, with the representations its
/// answer is asked for in.
pub fn requests_of_every_endpoint() -> Vec<(&'static str, Value, Vec<&'static str>)> {
    let curve2 = json!({"method": "cubic_spline", "keyframes": [
        {"t": 0, "value": [0, 0]}, {"t": 1, "value": [1, 2]}, {"t": 2, "value": [3, 1]}], "samples": {"count": 7}});
    let curve3 = json!({"method": "catmull_rom", "keyframes": [
        {"t": 0, "value": [0, 0, 0]}, {"t": 1, "value": [1, 2, 0]}, {"t": 2, "value": [3, 1, 1]}], "samples": {"count": 7}});
    let camera = json!({"keyframes": [
        {"t": 0, "position": [0, 2, 10], "look_at": [0, 0, 0]},
        {"t": 2, "position": [8, 3, 6], "look_at": [0, 0, 0]}], "fps": 4});
    vec![
        (
            "/v1/sample",
            curve2.clone(),
            vec!["json", "csv", "ndjson", "f32", "svg"],
        ),
        ("/v1/sample", curve3.clone(), vec!["gltf", "glb"]),
        (
            "/v1/coefficients",
            json!({"method": "linear", "keyframes": curve2["keyframes"]}),
            vec!["json"],
        ),
        (
            "/v1/query",
            json!({"method": "linear", "keyframes": curve2["keyframes"], "queries": [{"length": {}}]}),
            vec!["json"],
        ),
        (
            "/v1/easing",
            json!({"easing": "ease-in-out", "count": 5}),
            vec!["json"],
        ),
        (
            "/v1/camera-path",
            camera,
            vec!["json", "csv", "ndjson", "f32", "glb"],
        ),
        (
            "/v1/fit",
            json!({"method": "hermite", "tolerance": 0.01, "points": [
                {"t": 0, "value": [0, 0]}, {"t": 0.5, "value": [0.4, 0.3]}, {"t": 1, "value": [1, 0.2]},
                {"t": 1.5, "value": [1.4, 0.9]}, {"t": 2, "value": [2, 1]}]}),
            vec!["json"],
        ),
        (
            "/v1/animation",
            json!({"samples": {"fps": 4}, "tracks": [
                {"name": "ship.position", "method": "catmull_rom", "keyframes": curve3["keyframes"]},
                {"name": "ship.quaternion", "rotation": "slerp", "keyframes": [
                    {"t": 0, "rotation": [0, 0, 0, 1]}, {"t": 2, "euler": {"angles": [0, 1, 0]}}]}]}),
            vec!["json", "csv", "gltf", "glb"],
        ),
    ]
}

/// The media type a `format` names.
pub fn media_of(format: &str) -> &'static str {
    match format {
        "json" => "application/json",
        "csv" => "text/csv",
        "ndjson" => "application/x-ndjson",
        "f32" => "application/octet-stream",
        "svg" => "image/svg+xml",
        "gltf" => "model/gltf+json",
        _ => "model/gltf-binary",
    }
}
