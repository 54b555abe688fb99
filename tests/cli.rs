//! The engine on the command line (issue 32, part 2): `inbetween sample
//! [FILE]` and the other request commands answer the HTTP answer's bytes
//! for every endpoint and representation, under the same limits; a refused
//! request prints its problem+json on stderr and exits 2, an I/O error
//! exits 1, a usage error exits 2 with one clear line.

mod common;

use std::io::Write;
use std::path::PathBuf;
use std::process::{Command, Output, Stdio};

use common::{media_of, requests_of_every_endpoint, start};
use serde_json::{Value, json};

/// The command of an endpoint's path.
fn command_of(path: &str) -> &str {
    path.trim_start_matches("/v1/")
}

/// `inbetween ARGS`, with `stdin` as its standard input.
fn inbetween(args: &[&str], stdin: &[u8]) -> Output {
    let mut child = Command::new(env!("CARGO_BIN_EXE_inbetween"))
        .args(args)
        .env_remove("INBETWEEN_MAX_SAMPLES")
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the binary starts");
    let mut input = child.stdin.take().unwrap();
    // A command that refuses early may not read it all.
    let _ = input.write_all(stdin);
    drop(input);
    child.wait_with_output().unwrap()
}

/// A fresh file in the target directory's scratch space.
fn scratch(name: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("cli");
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    let _ = std::fs::remove_file(&path);
    path
}

/// The bytes of the HTTP answer to `text` at `path` in `format` (a 200).
async fn http_answer(s: &common::Server, path: &str, text: &str, format: &str) -> Vec<u8> {
    let http = s
        .client
        .post(s.url(path))
        .header("content-type", "application/json")
        .header("accept", media_of(format))
        .body(text.to_string())
        .send()
        .await
        .unwrap();
    assert_eq!(http.status(), 200, "{path} {format}");
    http.bytes().await.unwrap().to_vec()
}

/// A problem's JSON without its `instance` (each request's own id).
fn without_instance(text: &[u8]) -> Value {
    let mut problem: Value = serde_json::from_slice(text)
        .unwrap_or_else(|e| panic!("not JSON ({e}): {}", String::from_utf8_lossy(text)));
    assert!(problem["instance"].is_string());
    problem.as_object_mut().unwrap().remove("instance");
    problem
}

#[tokio::test]
async fn every_command_answers_the_http_bytes_in_every_representation() {
    let s = start().await;
    for (path, body, formats) in requests_of_every_endpoint() {
        let text = body.to_string();
        let file = scratch(&format!("{}.json", command_of(path)));
        std::fs::write(&file, &text).unwrap();
        let file = file.to_str().unwrap();
        for format in formats {
            let expected = http_answer(&s, path, &text, format).await;
            let command = command_of(path);
            let piped = inbetween(&[command, "--format", format], text.as_bytes());
            assert!(piped.status.success(), "{path} {format}: {piped:?}");
            assert_eq!(piped.stdout, expected, "{path} {format} from stdin");
            assert!(piped.stderr.is_empty());
            let accept = inbetween(&[command, file, "--accept", media_of(format)], b"");
            assert_eq!(accept.stdout, expected, "{path} {format} from FILE");
            let out = scratch(&format!("answer-{command}.{format}"));
            let written = inbetween(
                &[
                    command,
                    file,
                    "--format",
                    format,
                    "-o",
                    out.to_str().unwrap(),
                ],
                b"",
            );
            assert!(written.status.success() && written.stdout.is_empty());
            assert_eq!(std::fs::read(&out).unwrap(), expected, "{path} -o");
        }
    }
}

#[tokio::test]
async fn a_refused_request_prints_its_problem_and_exits_2() {
    let s = start().await;
    let cases = [
        (
            "/v1/sample",
            json!({"method": "linear", "keyframes": [{"t": 0, "value": 0}, {"t": 0, "value": 1}]})
                .to_string(),
        ),
        (
            "/v1/coefficients",
            json!({"method": "lineer", "keyframes": []}).to_string(),
        ),
        ("/v1/query", "{\"method\": ".to_string()),
        (
            "/v1/easing",
            json!({"easing": "ease-in-out", "count": 0}).to_string(),
        ),
        (
            "/v1/camera-path",
            json!({"keyframes": [{"t": 0, "position": [0, 0]}]}).to_string(),
        ),
        (
            "/v1/fit",
            json!({"method": "linear", "points": [{"t": 0, "value": 0}, {"t": 1, "value": 1}]})
                .to_string(),
        ),
    ];
    for (path, text) in cases {
        let http = s
            .client
            .post(s.url(path))
            .header("content-type", "application/json")
            .body(text.clone())
            .send()
            .await
            .unwrap();
        let status = http.status().as_u16();
        assert!((400..500).contains(&status), "{path}: {status}");
        let expected = without_instance(&http.bytes().await.unwrap());
        let out = scratch(&format!("refused-{}.json", command_of(path)));
        let cli = inbetween(
            &[command_of(path), "-o", out.to_str().unwrap()],
            text.as_bytes(),
        );
        assert_eq!(cli.status.code(), Some(2), "{path}");
        assert!(cli.stdout.is_empty());
        assert_eq!(without_instance(&cli.stderr), expected, "{path}");
        assert!(
            !out.exists(),
            "{path}: no answer file for a refused request"
        );
    }
}

#[test]
fn the_service_limits_hold_with_the_same_flags_before_or_after_the_command() {
    let body = json!({"method": "linear", "keyframes": [{"t": 0, "value": 0}, {"t": 1, "value": 2}],
        "samples": {"count": 3}});
    let text = body.to_string();
    for args in [
        &["sample", "--max-samples", "2"][..],
        &["--max-samples", "2", "sample"][..],
    ] {
        let cli = inbetween(args, text.as_bytes());
        assert_eq!(cli.status.code(), Some(2), "{args:?}");
        let problem = without_instance(&cli.stderr);
        assert_eq!(problem["status"], 413);
        assert_eq!(problem["pointer"], "/samples/count");
        assert_eq!(problem["detail"], "3 samples exceed the limit of 2");
    }
    let small = inbetween(&["sample", "--max-body-bytes", "10"], text.as_bytes());
    assert_eq!(small.status.code(), Some(2));
    assert_eq!(without_instance(&small.stderr)["status"], 413);
    let within = inbetween(
        &["sample", "--max-samples", "3", "--format", "csv"],
        text.as_bytes(),
    );
    assert!(within.status.success());
    assert_eq!(
        within.stdout,
        b"t,value\r\n0.0,0.0\r\n0.5,1.0\r\n1.0,2.0\r\n"
    );
}

#[test]
fn io_and_usage_errors_are_one_clear_line() {
    let missing = scratch("does-not-exist.json");
    let unreadable = inbetween(&["sample", missing.to_str().unwrap()], b"");
    assert_eq!(unreadable.status.code(), Some(1));
    let message = String::from_utf8(unreadable.stderr).unwrap();
    assert!(
        message.starts_with("error: cannot read the request from "),
        "{message}"
    );
    assert_eq!(message.lines().count(), 1, "{message}");

    let body = json!({"easing": "linear", "count": 2}).to_string();
    let into_a_directory = inbetween(
        &["easing", "-o", env!("CARGO_TARGET_TMPDIR")],
        body.as_bytes(),
    );
    assert_eq!(into_a_directory.status.code(), Some(1));
    let message = String::from_utf8(into_a_directory.stderr).unwrap();
    assert!(
        message.starts_with("error: cannot write the answer to "),
        "{message}"
    );

    let format = inbetween(&["easing", "--format", "png"], body.as_bytes());
    assert_eq!(format.status.code(), Some(2));
    assert_eq!(
        String::from_utf8(format.stderr).unwrap(),
        "error: unknown --format \"png\"; the formats are json, csv, ndjson, f32, svg, gltf and glb\n"
    );

    let command = inbetween(&["smaple"], b"");
    assert_eq!(command.status.code(), Some(2));
    let message = String::from_utf8(command.stderr).unwrap();
    assert!(
        message.starts_with("error: unrecognized subcommand 'smaple'"),
        "{message}"
    );
}

#[test]
fn a_path_on_stdin_becomes_a_glb_file() {
    let body = json!({"method": "catmull_rom", "params": {"alpha": 0.5}, "keyframes": [
        {"t": 0, "value": [0, 0, 0]}, {"t": 1, "value": [1, 2, 0]}, {"t": 2, "value": [3, 1, 1]}],
        "samples": {"count": 5}});
    let out = scratch("path.glb");
    let cli = inbetween(
        &[
            "sample",
            "-",
            "--format",
            "glb",
            "-o",
            out.to_str().unwrap(),
        ],
        body.to_string().as_bytes(),
    );
    assert!(cli.status.success(), "{cli:?}");
    let glb = std::fs::read(&out).unwrap();
    // The GLB header: magic "glTF", version 2, the file's own length.
    assert_eq!(&glb[0..4], b"glTF");
    assert_eq!(u32::from_le_bytes(glb[4..8].try_into().unwrap()), 2);
    assert_eq!(
        u32::from_le_bytes(glb[8..12].try_into().unwrap()) as usize,
        glb.len()
    );
}

#[tokio::test]
async fn a_streamed_answer_is_written_whole() {
    // 200001 samples: the service streams this answer in pieces.
    let body = json!({"method": "cubic_spline", "keyframes": [
        {"t": 0, "value": [0, 0]}, {"t": 1, "value": [1, 2]}, {"t": 2, "value": [3, 1]}],
        "samples": {"count": 200_001}, "derivatives": 1});
    let text = body.to_string();
    let s = start().await;
    for format in ["json", "ndjson", "f32"] {
        let expected = http_answer(&s, "/v1/sample", &text, format).await;
        assert!(
            expected.len() > 1 << 20,
            "{format}: {} bytes",
            expected.len()
        );
        let cli = inbetween(&["sample", "--format", format], text.as_bytes());
        assert!(cli.status.success(), "{format}");
        assert_eq!(cli.stdout.len(), expected.len(), "{format}");
        assert!(cli.stdout == expected, "{format}: the bytes differ");
    }
}
