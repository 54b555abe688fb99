//! The README's `curl` lines, run against a server as written: each answers
//! 2xx (or what its comment shows), and its output is the `# ` comment under
//! it, where there is one (`...` stands for anything; the comment's lines
//! are joined with their leading spaces dropped). Its command lines (`echo
//! ... | inbetween ...`) run in `sh` with the built binary on the PATH,
//! alike.

mod common;

use common::start;

/// One example line of a `sh` block and the comment under it.
struct Example {
    line: usize,
    command: String,
    expected: Option<String>,
}

/// The lines of the README's `sh` blocks that `is_example` picks, each with
/// the comment under it.
fn examples(readme: &str, is_example: fn(&str) -> bool) -> Vec<Example> {
    let mut out: Vec<Example> = Vec::new();
    let mut in_sh = false;
    let mut last_was_curl = false;
    for (i, line) in readme.lines().enumerate() {
        if line.starts_with("```") {
            in_sh = line == "```sh";
            last_was_curl = false;
            continue;
        }
        if !in_sh {
            continue;
        }
        if is_example(line) {
            out.push(Example {
                line: i + 1,
                command: line.to_string(),
                expected: None,
            });
            last_was_curl = true;
        } else if let (Some(comment), true) = (line.strip_prefix('#'), last_was_curl) {
            let example = out.last_mut().expect("an example line before its comment");
            example
                .expected
                .get_or_insert_with(String::new)
                .push_str(comment.trim_start());
        } else {
            last_was_curl = false;
        }
    }
    out
}

/// Shell words of a command line: single quotes group, nothing else is
/// special; a `>` ends the command (its redirection is not run).
fn words(command: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut word: Option<String> = None;
    let mut quoted = false;
    for c in command.chars() {
        match c {
            '\'' => {
                quoted = !quoted;
                word.get_or_insert_with(String::new);
            }
            ' ' if !quoted => out.extend(word.take()),
            '>' if !quoted => break,
            c => word.get_or_insert_with(String::new).push(c),
        }
    }
    out.extend(word);
    out
}

/// Whether `text` fits `pattern`, where `...` stands for anything.
fn fits(pattern: &str, text: &str) -> bool {
    let parts: Vec<&str> = pattern.split("...").map(str::trim).collect();
    let (first, last) = (parts[0], parts[parts.len() - 1]);
    if parts.len() == 1 {
        return text == first;
    }
    if !text.starts_with(first) || !text.ends_with(last) {
        return false;
    }
    let mut rest = &text[first.len()..text.len() - last.len()];
    for part in &parts[1..parts.len() - 1] {
        match rest.find(part) {
            Some(at) => rest = &rest[at + part.len()..],
            None => return false,
        }
    }
    true
}

#[test]
fn the_pattern_rule() {
    assert!(fits("{\"a\":1}", "{\"a\":1}"));
    assert!(!fits("{\"a\":1}", "{\"a\":2}"));
    assert!(fits(
        "... \"values\":[[2.0]]",
        "{\"t\":[1],\"values\":[[2.0]]"
    ));
    assert!(fits(
        "{\"t\":1,...,\"x\":2,...}",
        "{\"t\":1,\"y\":0,\"x\":2,\"z\":3}"
    ));
    assert!(!fits(
        "{\"t\":1,...,\"x\":2,...}",
        "{\"t\":1,\"y\":0,\"z\":3}"
    ));
    assert_eq!(
        words("curl -s http://h/x -H 'a: b' -d '{\"k\":[1, 2]}' > out.svg"),
        [
            "curl",
            "-s",
            "http://h/x",
            "-H",
            "a: b",
            "-d",
            "{\"k\":[1, 2]}"
        ]
    );
}

#[tokio::test]
async fn every_curl_line_of_the_readme_prints_what_it_shows() {
    let readme = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/README.md"))
        .expect("README.md");
    let examples = examples(&readme, |l| l.starts_with("curl "));
    assert!(
        examples.len() >= 25,
        "only {} curl lines found",
        examples.len()
    );
    assert!(examples.iter().filter(|e| e.expected.is_some()).count() >= 12);
    let s = start().await;
    for example in &examples {
        let words = words(&example.command);
        let mut url = None;
        let mut headers = Vec::new();
        let mut body = None;
        let mut query: Vec<(String, String)> = Vec::new();
        let mut args = words[1..].iter();
        while let Some(arg) = args.next() {
            match arg.as_str() {
                "-s" | "-sG" | "-G" => {}
                "-H" => headers.push(args.next().expect("a header").clone()),
                "-d" => body = args.next().cloned(),
                "--data-urlencode" => {
                    let pair = args.next().expect("name=content");
                    let (name, content) = pair.split_once('=').expect("name=content");
                    query.push((name.to_string(), content.to_string()));
                }
                "-o" => {
                    args.next();
                }
                a if a.starts_with("http://127.0.0.1:8080") => {
                    url = Some(s.url(&a["http://127.0.0.1:8080".len()..]))
                }
                other => panic!(
                    "README line {}: curl option {other} is not known here",
                    example.line
                ),
            }
        }
        let url = url.unwrap_or_else(|| panic!("README line {}: no URL", example.line));
        let mut request = match &body {
            Some(b) => s.client.post(&url).body(b.clone()),
            None => s.client.get(&url).query(&query),
        };
        for h in &headers {
            let (name, value) = h.split_once(": ").expect("name: value");
            request = request.header(name, value);
        }
        let response = request.send().await.expect("request");
        let status = response.status();
        let output = String::from_utf8_lossy(&response.bytes().await.expect("body")).into_owned();
        match &example.expected {
            Some(expected) => assert!(
                fits(expected, output.trim_end()),
                "README line {}: prints\n{}\nwhere the README shows\n{expected}",
                example.line,
                &output[..output.len().min(2000)]
            ),
            None => assert!(
                status.is_success(),
                "README line {}: {status} {}",
                example.line,
                &output[..output.len().min(500)]
            ),
        }
    }
}

/// A command line of the README: it runs the binary, not curl.
fn is_command_line(line: &str) -> bool {
    (line.starts_with("echo ") || line.starts_with("inbetween ")) && line.contains("inbetween ")
}

#[test]
fn every_command_line_of_the_readme_prints_what_it_shows() {
    let readme = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/README.md"))
        .expect("README.md");
    let examples = examples(&readme, is_command_line);
    assert!(
        examples.len() >= 3,
        "only {} command lines found",
        examples.len()
    );
    let binary = std::path::Path::new(env!("CARGO_BIN_EXE_inbetween"));
    let path = format!(
        "{}:{}",
        binary.parent().unwrap().display(),
        std::env::var("PATH").unwrap_or_default()
    );
    let dir = std::path::PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("readme");
    std::fs::create_dir_all(&dir).unwrap();
    let has_jq = std::process::Command::new("jq")
        .arg("--version")
        .output()
        .is_ok_and(|o| o.status.success());
    for example in &examples {
        if example.command.contains("| jq") && !has_jq {
            eprintln!("README line {}: jq is not installed; not run", example.line);
            continue;
        }
        let out = std::process::Command::new("sh")
            .args(["-c", &example.command])
            .env("PATH", &path)
            .current_dir(&dir)
            .output()
            .expect("sh runs");
        let stdout = String::from_utf8_lossy(&out.stdout);
        assert!(
            out.status.success(),
            "README line {}: {:?}\n{}",
            example.line,
            out.status,
            String::from_utf8_lossy(&out.stderr)
        );
        if let Some(expected) = &example.expected {
            assert!(
                fits(expected, stdout.trim_end()),
                "README line {}: prints\n{stdout}\nwhere the README shows\n{expected}",
                example.line
            );
        }
        let words = words(&example.command);
        if let Some(at) = words.iter().position(|w| w == "-o") {
            let written = dir.join(&words[at + 1]);
            let len = std::fs::metadata(&written).map_or(0, |m| m.len());
            assert!(
                len > 0,
                "README line {}: {} not written",
                example.line,
                written.display()
            );
            std::fs::remove_file(written).unwrap();
        }
    }
}
