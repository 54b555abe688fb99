//! Every error status of the contract, as problem+json with its pointer.

mod common;

use common::{start, start_with};
use inbetween::Config;
use serde_json::{Value, json};

fn lin(keys: Value) -> Value {
    json!({"method": "linear", "keyframes": keys})
}

#[tokio::test]
async fn bad_json_and_schema_are_400() {
    let s = start().await;
    let r = s.post_raw("/v1/sample", "application/json", "{").await;
    r.assert_problem(400, None);
    let r = s.post_raw("/v1/sample", "application/json", "").await;
    r.assert_problem(400, None);
    let r = s
        .post_raw(
            "/v1/sample",
            "application/json",
            r#"{"method":"linear","keyframes":[]} trailing"#,
        )
        .await;
    r.assert_problem(400, None);

    let two = json!([{"t": 0, "value": 0}, {"t": 1, "value": 1}]);
    let mut body = lin(two.clone());
    body["colour"] = json!("red");
    s.post("/v1/sample", &body)
        .await
        .assert_problem(400, Some("/colour"));

    let mut body = lin(two.clone());
    body["params"] = json!({"alpha": 0.5});
    s.post("/v1/sample", &body)
        .await
        .assert_problem(400, Some("/params/alpha"));

    let body = json!({"method": "step", "params": {"hold": "middle"}, "keyframes": two});
    s.post("/v1/sample", &body)
        .await
        .assert_problem(400, Some("/params/hold"));
    // The former name is refused with a message that names the new one.
    let body = json!({"method": "step", "params": {"position": "end"}, "keyframes": two});
    let p = s
        .post("/v1/sample", &body)
        .await
        .assert_problem(400, Some("/params/position"));
    assert!(p["detail"].as_str().unwrap().contains("hold"), "{p}");

    let body = lin(json!([{"t": 0, "value": 0}, {"t": "one", "value": 1}]));
    s.post("/v1/sample", &body)
        .await
        .assert_problem(400, Some("/keyframes/1/t"));

    let body = lin(json!([{"t": 0, "value": 0}, {"t": 1, "value": [1, 2, 3, 4, 5]}]));
    s.post("/v1/sample", &body)
        .await
        .assert_problem(400, Some("/keyframes/1/value"));

    let body = lin(json!([{"t": 0, "value": 0}, {"t": 1, "value": 1, "speed": 2}]));
    s.post("/v1/sample", &body)
        .await
        .assert_problem(400, Some("/keyframes/1/speed"));

    // A number that overflows f64.
    let raw = r#"{"method":"linear","keyframes":[{"t":0,"value":1e400},{"t":1,"value":1}]}"#;
    let r = s.post_raw("/v1/sample", "application/json", raw).await;
    r.assert_problem(400, Some("/keyframes/0/value"));

    let body = json!({"method": "cubic_magic", "keyframes": two});
    s.post("/v1/sample", &body)
        .await
        .assert_problem(400, Some("/method"));

    let s2 = json!({"method": "linear", "keyframes": two, "samples": {"count": 5, "step": 0.1}});
    s.post("/v1/sample", &s2)
        .await
        .assert_problem(400, Some("/samples"));

    let body = json!({"method": "linear", "keyframes": two, "samples": {"count": 2.5}});
    s.post("/v1/sample", &body)
        .await
        .assert_problem(400, Some("/samples/count"));

    let body = json!({"keyframes": two});
    s.post("/v1/sample", &body)
        .await
        .assert_problem(400, Some("/method"));

    let body = json!({"method": "linear", "keyframes": two, "samples": {"count": 3}});
    s.post("/v1/coefficients", &body)
        .await
        .assert_problem(400, Some("/samples"));
}

#[tokio::test]
async fn limits_are_413() {
    let mut config = Config::defaults();
    config.max_body_bytes = 5000;
    config.max_keyframes = 3;
    config.max_samples = 1000;
    let s = start_with(config).await;
    let keys: Vec<Value> = (0..200)
        .map(|i| json!({"t": i, "value": [i, i, i]}))
        .collect();
    let r = s.post("/v1/sample", &lin(json!(keys))).await;
    r.assert_problem(413, None);

    let keys: Vec<Value> = (0..4).map(|i| json!({"t": i, "value": i})).collect();
    let r = s.post("/v1/sample", &lin(json!(keys))).await;
    r.assert_problem(413, Some("/keyframes"));

    let two = json!([{"t": 0, "value": 0}, {"t": 1, "value": 1}]);
    for (samples, pointer) in [
        (json!({"count": 1001}), "/samples/count"),
        (json!({"count": 1u64 << 62}), "/samples/count"),
        (json!({"step": 1e-300}), "/samples/step"),
        (json!({"fps": 1000, "duration": 1}), "/samples/fps"),
        (json!({"t": vec![0.5; 1001]}), "/samples/t"),
    ] {
        let body = json!({"method": "linear", "keyframes": two, "samples": samples});
        s.post("/v1/sample", &body)
            .await
            .assert_problem(413, Some(pointer));
    }
    // Exactly at the limit is fine.
    let body = json!({"method": "linear", "keyframes": two, "samples": {"count": 1000}});
    assert_eq!(s.post("/v1/sample", &body).await.status, 200);
}

#[tokio::test]
async fn content_type_must_be_json() {
    let s = start().await;
    let body = r#"{"method":"linear","keyframes":[{"t":0,"value":0},{"t":1,"value":1}]}"#;
    let r = s.post_raw("/v1/sample", "text/plain", body).await;
    r.assert_problem(415, None);
    let r = s
        .reply(s.client.post(s.url("/v1/coefficients")).body(body))
        .await;
    r.assert_problem(415, None);
    let r = s
        .post_raw("/v1/sample", "application/json; charset=utf-8", body)
        .await;
    assert_eq!(r.status, 200);
}

#[tokio::test]
async fn unservable_requests_are_422() {
    let s = start().await;
    let cases: Vec<(Value, &str)> = vec![
        (
            lin(json!([{"t": 0, "value": 0}, {"t": 1, "value": 1}, {"t": 1, "value": 2}])),
            "/keyframes/2/t",
        ),
        (
            lin(json!([{"t": 0, "value": 0}, {"t": -1, "value": 1}])),
            "/keyframes/1/t",
        ),
        (
            lin(json!([{"t": 0, "value": 0}, {"value": 1}])),
            "/keyframes/1/t",
        ),
        (
            lin(json!([{"t": 0, "value": [0, 0]}, {"t": 1, "value": [1, 1, 1]}])),
            "/keyframes/1/value",
        ),
        (lin(json!([{"t": 0, "value": 0}])), "/keyframes"),
        (lin(json!([])), "/keyframes"),
        (
            lin(json!([{"t": 0, "value": 0, "tangent": 1}, {"t": 1, "value": 1}])),
            "/keyframes/0/tangent",
        ),
        (
            json!({"method": "lagrange", "keyframes": (0..65).map(|i| json!({"t": i, "value": 0})).collect::<Vec<_>>()}),
            "/keyframes",
        ),
        (
            json!({"method": "hermite", "keyframes": [{"t": 0, "value": 0, "tangent": 1}, {"t": 1, "value": 1}]}),
            "/keyframes/1/tangent",
        ),
        (
            json!({"method": "hermite", "keyframes": [
                {"t": 0, "value": 0, "tangent": 1},
                {"t": 1, "value": 1, "out_tangent": 1},
                {"t": 2, "value": 1, "tangent": 0}]}),
            "/keyframes/1/in_tangent",
        ),
        (
            json!({"method": "hermite", "keyframes": [
                {"t": 0, "value": 0, "tangent": 1, "out_tangent": 2}, {"t": 1, "value": 1, "tangent": 0}]}),
            "/keyframes/0/tangent",
        ),
        (
            json!({"method": "hermite", "keyframes": [
                {"t": 0, "value": [0, 0], "tangent": [1, 1, 1]}, {"t": 1, "value": [1, 1], "tangent": 0}]}),
            "/keyframes/0/tangent",
        ),
        (
            json!({"method": "linear", "keyframes": [{"t": 0, "value": 0}, {"t": 1, "value": 1}], "samples": {"count": 1}}),
            "/samples/count",
        ),
        (
            json!({"method": "linear", "keyframes": [{"t": 0, "value": 0}, {"t": 1, "value": 1}], "samples": {"step": 0}}),
            "/samples/step",
        ),
        (
            json!({"method": "linear", "keyframes": [{"t": 0, "value": 0}, {"t": 1, "value": 1}], "samples": {"fps": -24}}),
            "/samples/fps",
        ),
        (
            json!({"method": "linear", "keyframes": [{"t": 0, "value": 0}, {"t": 1, "value": 1}], "samples": {"duration": -1}}),
            "/samples/duration",
        ),
        (
            json!({"method": "linear", "keyframes": [{"t": 0, "value": 0}, {"t": 1, "value": 1}], "samples": {"t": []}}),
            "/samples/t",
        ),
        (
            json!({"method": "linear", "keyframes": [{"t": 0, "value": 0}, {"t": 1, "value": 1}],
                   "samples": {"t": [0.5, 1.5]}, "extrapolate": "error"}),
            "/samples/t/1",
        ),
        (
            json!({"method": "linear", "keyframes": [{"t": 0, "value": 0}, {"t": 1, "value": 1}],
                   "samples": {"fps": 10, "duration": 2}, "extrapolate": "error"}),
            "/samples/duration",
        ),
        (
            json!({"method": "linear", "keyframes": [{"t": 0, "value": 0}, {"t": 1, "value": 1}], "derivatives": 3}),
            "/derivatives",
        ),
        // Finite inputs whose curve overflows f64: refused, never written as null.
        (
            json!({"method": "hermite", "keyframes": [
                {"t": 0, "value": 1e308, "tangent": 1e308}, {"t": 1, "value": -1e308, "tangent": 1e308}]}),
            "/keyframes",
        ),
        (
            lin(json!([{"t": -1e308, "value": 0}, {"t": 1e308, "value": 1}])),
            "/keyframes/1/t",
        ),
    ];
    for (body, pointer) in cases {
        let r = s.post("/v1/sample", &body).await;
        assert_eq!(r.status, 422, "{body} -> {}", r.text);
        r.assert_problem(422, Some(pointer));
    }
    let body = json!({"method": "linear", "keyframes": [{"t": 0, "value": 0}, {"t": 1, "value": 1}],
                      "basis": "bernstein", "variable": "global"});
    s.post("/v1/coefficients", &body)
        .await
        .assert_problem(422, Some("/variable"));
    let body = json!({"method": "hermite", "keyframes": [
        {"t": 0, "value": 1e308, "tangent": 1e308}, {"t": 1, "value": -1e308, "tangent": 1e308}]});
    s.post("/v1/coefficients", &body)
        .await
        .assert_problem(422, Some("/keyframes"));
}

#[tokio::test]
async fn unknown_paths_and_verbs() {
    let s = start().await;
    s.get("/nope").await.assert_problem(404, None);
    s.get("/v1/sample/extra").await.assert_problem(404, None);
    let r = s.reply(s.client.put(s.url("/v1/sample"))).await;
    r.assert_problem(405, None);
    // GET without its request parameter says how to give it.
    let r = s.get("/v1/sample").await;
    r.assert_problem(400, None);
    let r = s.reply(s.client.delete(s.url("/healthz"))).await;
    r.assert_problem(405, None);
}

/// Arbitrary malformed bodies: always a 4xx problem, never a crash or a hang.
#[tokio::test]
async fn malformed_bodies_never_crash() {
    let s = start().await;
    let bodies: Vec<String> = vec![
        "null".into(),
        "[]".into(),
        "42".into(),
        "\"x\"".into(),
        "{\"method\": null}".into(),
        "{\"method\":\"linear\",\"keyframes\":{}}".into(),
        "{\"method\":\"linear\",\"keyframes\":[null]}".into(),
        "{\"method\":\"linear\",\"keyframes\":[{\"t\":0,\"value\":[]}]}".into(),
        "{\"method\":\"linear\",\"keyframes\":[{\"t\":0,\"value\":{}}]}".into(),
        "{\"method\":\"linear\",\"keyframes\":[{\"t\":0,\"value\":1}],\"samples\":null}".into(),
        "{\"method\":\"linear\",\"keyframes\":[{\"t\":0,\"value\":1}],\"derivatives\":-1}".into(),
        "{\"method\":\"linear\",\"keyframes\":[{\"t\":0,\"value\":1}],\"derivatives\":300}".into(),
        format!("{}{}", "[".repeat(100_000), "]".repeat(100_000)),
        format!("{{\"method\":\"linear\",\"keyframes\":{}{}}}", "[".repeat(5000), "]".repeat(5000)),
        "\u{feff}{}".into(),
        "{\"method\":\"linear\",\"keyframes\":[{\"t\":0,\"value\":1},{\"t\":1e-320,\"value\":2}],\"derivatives\":2}".into(),
    ];
    for body in bodies {
        let r = s
            .post_raw("/v1/sample", "application/json", body.clone())
            .await;
        let code = r.status.as_u16();
        assert!(
            (400..500).contains(&code),
            "{code} for {}",
            &body[..body.len().min(80)]
        );
        assert_eq!(r.content_type(), "application/problem+json");
    }
    assert_eq!(s.get("/healthz").await.status, 200);
}

/// Only objects are requests, and error texts are in a client's words, not
/// Rust's (no struct names, no u64 / f64).
#[tokio::test]
async fn only_objects_are_requests_and_errors_speak_json() {
    let s = start().await;
    let cases = [
        // A request as an array of its fields in order.
        (
            r#"["linear", null, [{"t": 0, "value": 0}, {"t": 1, "value": 1}], null, {"count": 3}, 0, "clamp", "time", null, false]"#,
            None,
        ),
        (
            r#"{"method": "linear", "keyframes": [[0, 0], [1, 1]]}"#,
            Some("/keyframes/0"),
        ),
        (
            r#"{"method": "linear", "keyframes": [{"t": 0, "value": 0}, {"t": 1, "value": 1}], "samples": [3]}"#,
            Some("/samples"),
        ),
        (
            r#"{"method": "linear", "keyframes": [{"t": 0, "value": 0}, {"t": 1, "value": 1}], "transform": [[1]]}"#,
            Some("/transform"),
        ),
        (
            r#"{"method": "linear", "keyframes": [{"t": 0, "value": 0}, {"t": 1, "value": 1}], "params": []}"#,
            Some("/params"),
        ),
        (
            r#"{"method": "linear", "keyframes": [{"t": 0, "value": 0}, {"t": 1, "value": 1}], "samples": {"count": -3}}"#,
            Some("/samples/count"),
        ),
        (
            r#"{"method": "linear", "keyframes": [{"t": 0, "value": 0}, {"t": 1, "value": 1}], "samples": {"count": 2.5}}"#,
            Some("/samples/count"),
        ),
        (
            r#"{"method": "linear", "keyframes": [{"t": "zero", "value": 0}, {"t": 1, "value": 1}]}"#,
            Some("/keyframes/0/t"),
        ),
        (
            r#"{"method": "linear", "keyframes": [{"t": 0, "value": 0}, {"t": 1, "value": 1}], "derivatives": 300}"#,
            Some("/derivatives"),
        ),
        (
            r#"{"method": "linear", "keyframes": [{"t": 0, "value": 0}, {"t": 1, "value": 1}], "samples": {"count": null}}"#,
            Some("/samples/count"),
        ),
        (
            r#"{"method": "linear", "keyframes": [{"t": null, "value": 0}, {"t": 1, "value": 1}]}"#,
            Some("/keyframes/0/t"),
        ),
    ];
    for (body, pointer) in cases {
        let r = s.post_raw("/v1/sample", "application/json", body).await;
        let p = r.assert_problem(400, pointer);
        let detail = p["detail"].as_str().unwrap();
        for rust in ["struct ", "u64", "f64", "u8", "sequence", " map", "Request"] {
            assert!(!detail.contains(rust), "{body}: {detail}");
        }
    }
    // A body may start with a UTF-8 byte order mark.
    let r = s
        .post_raw(
            "/v1/sample",
            "application/json",
            "\u{feff}{\"method\":\"linear\",\"keyframes\":[{\"t\":0,\"value\":0},{\"t\":1,\"value\":1}]}",
        )
        .await;
    assert_eq!(r.status, 200, "{}", r.text);
}

/// The texts a newcomer meets first say what to do (issue 34, part 6).
#[tokio::test]
async fn error_texts_a_newcomer_meets() {
    let s = start().await;
    let detail = |p: &Value| p["detail"].as_str().unwrap_or_default().to_string();
    // A position inside params is counted in the body: just past the
    // misspelt value.
    let body = r#"{"method":"cubic_spline","params":{"bc":"natrual"},"keyframes":[{"t":0,"value":0},{"t":1,"value":1}]}"#;
    let end = body.find(r#""natrual""#).unwrap() + r#""natrual""#.len();
    let p = s
        .post_raw("/v1/sample", "application/json", body)
        .await
        .assert_problem(400, Some("/params/bc"));
    assert!(
        detail(&p).ends_with(&format!("at line 1 column {end}")),
        "{p}"
    );
    // NaN and the infinities are named as what JSON lacks.
    for word in ["NaN", "Infinity", "-Infinity"] {
        let body = format!(
            r#"{{"method":"linear","keyframes":[{{"t":0,"value":{word}}},{{"t":1,"value":1}}]}}"#
        );
        let p = s
            .post_raw("/v1/sample", "application/json", body)
            .await
            .assert_problem(400, Some("/keyframes/0/value"));
        assert!(
            detail(&p).starts_with("NaN and Infinity are not JSON numbers"),
            "{p}"
        );
    }
    // An empty body.
    for body in ["", "  \r\n"] {
        let p = s
            .post_raw("/v1/sample", "application/json", body)
            .await
            .assert_problem(400, None);
        assert_eq!(detail(&p), "the request body is empty; send a JSON object");
    }
    // params on a method without any.
    let keys = json!([{"t": 0, "value": 0}, {"t": 1, "value": 1}]);
    let p = s
        .post(
            "/v1/sample",
            &json!({"method": "linear", "params": {"alpha": 1}, "keyframes": keys}),
        )
        .await
        .assert_problem(400, Some("/params/alpha"));
    assert_eq!(detail(&p), "linear takes no params; remove params");
    // A misspelt keyframe field lists the fields of this method's keys.
    let p = s
        .post(
            "/v1/sample",
            &json!({"keyframes": [{"t": 0, "valu": 0}, {"t": 1, "value": 1}], "method": "linear"}),
        )
        .await
        .assert_problem(400, Some("/keyframes/0/valu"));
    assert!(
        detail(&p).starts_with(
            "unknown field `valu`: linear keyframes have `t`, `value` at line 1 column"
        ),
        "{p}"
    );
    let p = s
        .post(
            "/v1/coefficients",
            &json!({"method": "hermite", "keyframes": [{"t": 0, "value": 0, "tangnt": 1}]}),
        )
        .await
        .assert_problem(400, Some("/keyframes/0/tangnt"));
    assert!(
        detail(&p).starts_with(
            "unknown field `tangnt`: hermite keyframes have `t`, `value`, `tangent`, `in_tangent`, `out_tangent`"
        ),
        "{p}"
    );
    // A verb the path does not answer says which one it does.
    let p = s
        .reply(s.client.delete(s.url("/v1/sample")))
        .await
        .assert_problem(405, None);
    assert_eq!(
        detail(&p),
        "DELETE is not allowed on /v1/sample; send a POST with a JSON body, or a GET with ?request=<the JSON, URL-encoded>"
    );
    let p = s
        .post("/v1/methods", &json!({}))
        .await
        .assert_problem(405, None);
    assert_eq!(
        detail(&p),
        "POST is not allowed on /v1/methods; it answers GET"
    );
    // A glTF camera whose first key is before 0 points at that key's time.
    let r = s
        .reply(
            s.client
                .post(s.url("/v1/camera-path"))
                .header("accept", "model/gltf+json")
                .json(&json!({"keyframes": [
                    {"t": -1, "position": [0, 0, 0], "look_at": [1, 0, 0]},
                    {"t": 1, "position": [1, 0, 0], "look_at": [2, 0, 0]}]})),
        )
        .await;
    r.assert_problem(422, Some("/keyframes/0/t"));
}

/// Error details say what the field takes in JSON, never a Rust type's name
/// (issue 37).
#[tokio::test]
async fn details_name_no_rust_types() {
    let s = start().await;
    let keys = json!([{"t": 0, "value": 0}, {"t": 1, "value": 1}, {"t": 2, "value": 0}]);
    for (bc, says) in [
        (json!({"clamped": 5}), "expected an array"),
        (json!({"clamped": [1]}), "expected an array of 2 numbers"),
        (json!({"periodic": 1}), "expected no value"),
    ] {
        let p = s
            .post(
                "/v1/sample",
                &json!({"method": "cubic_spline", "params": {"bc": bc}, "keyframes": keys}),
            )
            .await
            .assert_problem(
                400,
                Some("/params/bc/".to_string() + bc.as_object().unwrap().keys().next().unwrap())
                    .as_deref(),
            );
        let detail = p["detail"].as_str().unwrap_or_default();
        assert!(detail.contains(says), "{detail}");
        assert!(
            !detail.contains("::") && !detail.contains("variant"),
            "{detail}"
        );
    }
}

/// A param of the wrong kind says what the param takes, from the schema
/// `/v1/methods` lists (issue 39): a boolean where a name goes is not a
/// JSON syntax error, and a choice that takes values written alone says
/// how to write it.
#[tokio::test]
async fn params_of_the_wrong_kind_name_their_choices() {
    let s = start().await;
    let keys = json!([{"t": 0, "value": 0}, {"t": 1, "value": 1}]);
    let auto = s
        .post(
            "/v1/sample",
            &json!({"method": "composite_bezier", "params": {"auto": true}, "keyframes": keys}),
        )
        .await;
    let p = auto.assert_problem(400, Some("/params/auto"));
    assert_eq!(p["type"], "tag:inbetween,2026:problem/schema");
    assert_eq!(
        p["detail"],
        "`auto` is one of \"smooth\", \"clamped\"; it is a boolean"
    );
    let clamped = s
        .post(
            "/v1/sample",
            &json!({"method": "cubic_spline", "params": {"bc": "clamped"}, "keyframes": keys}),
        )
        .await;
    let p = clamped.assert_problem(400, Some("/params/bc"));
    assert_eq!(
        p["detail"],
        "\"clamped\" is not a choice of `bc` on its own: it takes 2 values, written {\"clamped\": [.., ..]} (Given first derivatives (dP/dt) at the start and at the end)"
    );
    // A param without choices keeps serde's words.
    let degree = s
        .post(
            "/v1/sample",
            &json!({"method": "bspline", "params": {"degree": "three"},
                "keyframes": [{"value": 0}, {"value": 1}, {"value": 0}, {"value": 1}]}),
        )
        .await;
    let p = degree.assert_problem(400, Some("/params/degree"));
    assert!(
        p["detail"]
            .as_str()
            .unwrap()
            .starts_with("invalid type: string \"three\""),
        "{p}"
    );
}
