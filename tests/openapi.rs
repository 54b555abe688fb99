//! The OpenAPI document, the `/v1/methods` catalogue and the server agree:
//! every method's params schema is the one derived from its type, in both
//! documents (and in each request variant: sample, coefficients, query,
//! camera path), and a request built from that schema's defaults is served.

mod common;

use common::start;
use inbetween::method::METHODS;
use serde_json::{Map, Value, json};
use yaml_rust2::{Yaml, YamlLoader};

const PATH: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/openapi.yaml");

fn document_text() -> String {
    std::fs::read_to_string(PATH).unwrap()
}

/// YAML as JSON (the document only uses JSON's types).
fn to_json(y: &Yaml) -> Value {
    match y {
        Yaml::Real(s) => json!(s.parse::<f64>().unwrap()),
        Yaml::Integer(i) => json!(i),
        Yaml::String(s) => json!(s),
        Yaml::Boolean(b) => json!(b),
        Yaml::Array(a) => Value::Array(a.iter().map(to_json).collect()),
        Yaml::Hash(h) => Value::Object(
            h.iter()
                .map(|(k, v)| (k.as_str().unwrap().to_string(), to_json(v)))
                .collect(),
        ),
        Yaml::Null => Value::Null,
        other => panic!("not JSON: {other:?}"),
    }
}

fn document() -> Value {
    let docs = YamlLoader::load_from_str(&document_text()).expect("openapi.yaml is YAML");
    to_json(&docs[0])
}

/// The schema a `#/...` reference names.
fn resolve<'a>(doc: &'a Value, reference: &str) -> &'a Value {
    let pointer = reference.strip_prefix('#').expect("a local $ref");
    doc.pointer(pointer)
        .unwrap_or_else(|| panic!("dangling $ref {reference}"))
}

/// `schema` with every `$ref` replaced by its target (the reference's
/// sibling keywords kept over the target's), as a generator that inlines
/// subschemas writes it.
fn inline(schema: &Value, doc: &Value) -> Value {
    match schema {
        Value::Object(map) => {
            let mut out = Map::new();
            if let Some(Value::String(r)) = map.get("$ref")
                && let Value::Object(target) = inline(resolve(doc, r), doc)
            {
                out = target;
            }
            for (k, v) in map {
                if k != "$ref" {
                    out.insert(k.clone(), inline(v, doc));
                }
            }
            Value::Object(out)
        }
        Value::Array(items) => Value::Array(items.iter().map(|v| inline(v, doc)).collect()),
        other => other.clone(),
    }
}

#[test]
fn the_document_is_what_the_types_generate() {
    let text = document_text();
    let generated = inbetween::openapi::regenerate(&text).expect("openapi.yaml has the marker");
    assert!(
        generated == text,
        "openapi.yaml is stale: run `cargo run --example openapi` and commit it"
    );
}

/// Params of every property's default (the schema's own), or `{}`.
fn defaults(params: &Value) -> Value {
    let mut out = Map::new();
    if let Some(Value::Object(props)) = params.get("properties") {
        for (k, p) in props {
            if let Some(d) = p.get("default") {
                out.insert(k.clone(), d.clone());
            }
        }
    }
    Value::Object(out)
}

#[tokio::test]
async fn every_method_is_described_alike_and_served_with_its_defaults() {
    let doc = document();
    let s = start().await;
    let catalogue = s.get("/v1/methods").await.json();
    let listed = catalogue["methods"].as_array().unwrap();
    assert_eq!(listed.len(), METHODS.len());
    let schemas = &doc["components"]["schemas"];
    let names: Vec<&str> = METHODS.iter().map(|m| m.name()).collect();
    assert_eq!(schemas["Method"]["enum"], json!(names));
    for (entry, method) in listed.iter().zip(METHODS) {
        let name = method.name();
        assert_eq!(entry["name"], name);
        // The catalogue's params schema is the one derived from the type.
        assert_eq!(entry["params"], method.params_schema(), "{name}");
        for (request, discriminated) in [
            ("SampleRequest", true),
            ("CoefficientsRequest", true),
            ("QueryRequest", true),
            ("CameraRequest", false),
        ] {
            let variant = if discriminated {
                let mapping = &schemas[request]["discriminator"]["mapping"][name];
                resolve(&doc, mapping.as_str().unwrap()).clone()
            } else {
                let one_of = schemas[request]["oneOf"].as_array().unwrap();
                one_of
                    .iter()
                    .map(|r| resolve(&doc, r["$ref"].as_str().unwrap()))
                    .find(|v| v["properties"]["position_method"]["const"] == name)
                    .unwrap_or_else(|| panic!("{request} has no variant for {name}"))
                    .clone()
            };
            let params = inline(&variant["properties"]["params"], &doc);
            assert_eq!(params, entry["params"], "{request} of {name}");
        }
        // A request from the schema's defaults and the fewest keys is served.
        let min = entry["min_keys"].as_u64().unwrap() as usize;
        let reads = |f: &str| {
            entry["keyframe_fields"]
                .as_array()
                .unwrap()
                .contains(&json!(f))
        };
        let keyframes: Vec<Value> = (0..min.max(2))
            .map(|i| {
                let mut key = json!({"value": [i as f64, (i * i) as f64]});
                if reads("t") {
                    key["t"] = json!(i as f64 * 0.5);
                }
                if reads("tangent") {
                    key["tangent"] = json!(1.0);
                }
                key
            })
            .collect();
        let body = json!({
            "method": name,
            "params": defaults(&entry["params"]),
            "keyframes": keyframes,
            "samples": {"count": 5},
        });
        let r = s.post("/v1/sample", &body).await;
        assert_eq!(r.status, 200, "{name} with its defaults {body}: {}", r.text);
        // And every query of its QueryRequest variant (hull where it is offered).
        let variant = resolve(
            &doc,
            schemas["QueryRequest"]["discriminator"]["mapping"][name]
                .as_str()
                .unwrap(),
        );
        assert_eq!(
            variant["properties"]["queries"]["items"]["$ref"],
            "#/components/schemas/Query"
        );
        let mut body = body.clone();
        body.as_object_mut().unwrap().remove("samples");
        body["queries"] = json!([{"bounds": {}}, {"extrema": {}}, {"nearest": {"point": [0.5, 0.5]}},
                                 {"at_length": {"s": [0.5]}}, {"length": {}}]);
        let r = s.post("/v1/query", &body).await;
        assert_eq!(r.status, 200, "{name} queries {body}: {}", r.text);
        assert_eq!(r.json()["answers"].as_array().unwrap().len(), 5);
        body["queries"] = json!([{"hull": {}}]);
        let r = s.post("/v1/query", &body).await;
        let control_points = ["bezier", "bspline", "composite_bezier"].contains(&name);
        assert_eq!(
            r.status,
            if control_points { 200 } else { 422 },
            "{name} hull: {}",
            r.text
        );
    }
}
