//! The answer without HTTP, for profiling and for timing one change against
//! another (`docs/performance.md` calls it "the harness"):
//!
//! ```text
//! cargo build --release --example harness
//! target/release/examples/harness json|csv|ndjson|f32 SAMPLES REPS
//! target/release/examples/harness arc|time SAMPLES REPS KEYS
//! target/release/examples/harness router SAMPLES REPS
//! ```
//!
//! `json`, `csv`, `ndjson` and `f32` parse and plan the yardstick's body (20
//! keys, 3-D natural cubic spline; `BODY_FILE=path` for another) and write
//! its pieces, each into a fresh 64 KiB buffer as the server's stream does.
//! `arc` and `time` sample a KEYS-key 3-D centripetal Catmull-Rom by
//! distance or by time, as `benches/arc_length.rs` does. `router` sends the
//! yardstick's body through the whole application (`http::router`: its
//! middleware, extractor and handler) without sockets, and reads the
//! answer's body (`ROUTE=/v1/animation` for another endpoint, with
//! `BODY_FILE`; `ACCEPT=application/octet-stream` for f32 rows). Each
//! prints the
//! time per repetition; `benches/alternate.sh` runs two builds in turn.

#[path = "../benches/common/mod.rs"]
mod common;

use std::time::Instant;

use common::{deadline, plan};
use inbetween::api::SampleRequest;
use inbetween::http::negotiate::Representation;
use inbetween::http::pieces::{RowPieces, SampleJson, SampleRows};
use inbetween::http::stream::Pieces;
use inbetween::limits::Limits;
use serde_json::json;

#[global_allocator]
static ALLOCATOR: mimalloc::MiMalloc = mimalloc::MiMalloc;

fn body(samples: u64) -> Vec<u8> {
    match std::env::var("BODY_FILE") {
        Ok(f) => std::fs::read(f).expect("BODY_FILE is readable"),
        Err(_) => common::body(samples),
    }
}

/// As the server's stream: each piece in a fresh 64 KiB buffer, handed on.
fn write(mut pieces: impl Pieces) -> usize {
    let at = deadline().at;
    let mut total = 0;
    loop {
        let mut out = Vec::with_capacity(64 * 1024);
        let more = pieces.next(at, &mut out).expect("the answer is written");
        total += out.len();
        std::hint::black_box(&out);
        if !more {
            return total;
        }
    }
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let usage = "harness json|csv|ndjson|f32 SAMPLES REPS | harness arc|time SAMPLES REPS KEYS";
    let number = |i: usize| -> usize { args.get(i).and_then(|a| a.parse().ok()).expect(usage) };
    let mode = args.get(1).expect(usage).as_str();
    let (samples, reps) = (number(2), number(3).max(1));
    if mode == "arc" || mode == "time" {
        let keys: Vec<_> = (0..number(4))
            .map(|i| {
                let t = i as f64 * 0.1;
                json!({"t": t, "value": [t.sin() * 5.0, (t * 0.7).cos() * 3.0, t]})
            })
            .collect();
        let parameterization = if mode == "arc" { "arc_length" } else { "time" };
        let req: SampleRequest = serde_json::from_value(json!({
            "method": "catmull_rom", "params": {"alpha": 0.5}, "keyframes": keys,
            "samples": {"count": samples}, "parameterization": parameterization}))
        .expect("a valid request");
        let started = Instant::now();
        let mut n = 0;
        for _ in 0..reps {
            let set = inbetween::compute::sample(req.clone(), &Limits::default(), deadline());
            n += set.expect("a servable request").samples.len();
        }
        eprintln!("{n} samples, {:?}/rep", started.elapsed() / reps as u32);
        return;
    }
    let b = body(samples as u64);
    if mode == "router" {
        through_the_router(&b, reps);
        return;
    }
    let mut total = 0;
    let started = Instant::now();
    for _ in 0..reps {
        total += match mode {
            "json" => write(SampleJson::new(plan(&b))),
            "csv" | "ndjson" | "f32" => {
                let r = match mode {
                    "csv" => Representation::Csv,
                    "ndjson" => Representation::Ndjson,
                    _ => Representation::Binary,
                };
                let rows = SampleRows {
                    plan: plan(&b),
                    cursors: Default::default(),
                };
                write(RowPieces::new(rows, r, Vec::new(), b""))
            }
            _ => panic!("{usage}"),
        };
    }
    eprintln!("{total} bytes, {:?}/rep", started.elapsed() / reps as u32);
}

/// `reps` requests of `body` through the application, one after another.
fn through_the_router(body: &[u8], reps: usize) {
    use tower::ServiceExt;
    let runtime = tokio::runtime::Builder::new_current_thread()
        .enable_all()
        .build()
        .expect("a runtime");
    let state = inbetween::http::AppState::new(inbetween::config::Config::defaults());
    let app = inbetween::http::router(state);
    let body = axum::body::Bytes::copy_from_slice(body);
    let route = std::env::var("ROUTE").unwrap_or_else(|_| "/v1/sample".into());
    let accept = std::env::var("ACCEPT").ok();
    runtime.block_on(async {
        let started = Instant::now();
        let mut total = 0;
        for _ in 0..reps {
            let mut request = axum::http::Request::post(route.as_str())
                .header("content-type", "application/json")
                .header("host", "localhost");
            if let Some(accept) = &accept {
                request = request.header("accept", accept.as_str());
            }
            let request = request
                .body(axum::body::Body::from(body.clone()))
                .expect("a request");
            let response = app.clone().oneshot(request).await.expect("an answer");
            assert_eq!(response.status(), 200);
            let bytes = axum::body::to_bytes(response.into_body(), usize::MAX)
                .await
                .expect("the body");
            total += bytes.len();
        }
        eprintln!("{total} bytes, {:?}/rep", started.elapsed() / reps as u32);
    });
}
