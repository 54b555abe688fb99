//! The one-way rule of `docs/architecture.md`, checked on the source text:
//! every `crate::` and `super::` path in `src/` (comments and `#[cfg(test)]`
//! modules aside) points to a module of the same layer or a lower one, and
//! the modules of one layer import each other without a cycle. A module
//! declaring or re-exporting its own submodules is not an import.
//!
//! Layers, lowest first: the shared foundation (`error`, `limits`), the
//! maths (`curve`), the wire types (`api`, `schema`), the methods
//! (`method`), the endpoints (`compute`), the HTTP face and the binary's
//! own modules.

use std::collections::{BTreeMap, BTreeSet};
use std::fs;
use std::path::Path;

type Module = Vec<String>;

/// The layer of a module, by its first segment, lowest first.
fn layer(module: &[String]) -> usize {
    match module.first().map(String::as_str) {
        Some("error" | "limits") => 0,
        Some("curve") => 1,
        Some("api" | "schema") => 2,
        Some("method") => 3,
        Some("compute") => 4,
        Some("http" | "config" | "openapi" | "server" | "log_writer" | "cli") => 5,
        Some(other) => panic!("src/{other}: a module of no layer; give it one in tests/layers.rs"),
        None => 6,
    }
}

const LAYER_NAMES: [&str; 7] = [
    "foundation (error, limits)",
    "curve",
    "wire (api, schema)",
    "method",
    "endpoint (compute)",
    "http",
    "crate root",
];

/// Every module of `src/` and its code outside tests and comments.
fn modules(src: &Path) -> BTreeMap<Module, String> {
    let mut out = BTreeMap::new();
    let mut dirs = vec![src.to_path_buf()];
    while let Some(dir) = dirs.pop() {
        for entry in fs::read_dir(&dir).unwrap() {
            let path = entry.unwrap().path();
            if path.is_dir() {
                dirs.push(path);
                continue;
            }
            if path.extension().is_none_or(|e| e != "rs") {
                continue;
            }
            let rel = path.strip_prefix(src).unwrap();
            let mut module: Module = rel
                .with_extension("")
                .components()
                .map(|c| c.as_os_str().to_string_lossy().into_owned())
                .collect();
            if matches!(module.last().map(String::as_str), Some("mod" | "lib")) {
                module.pop();
            }
            if module == ["main"] {
                continue; // the binary: uses the library from outside
            }
            out.insert(module, code_of(&fs::read_to_string(&path).unwrap()));
        }
    }
    out
}

/// The lines of a file before its test module, without comment lines.
fn code_of(text: &str) -> String {
    text.lines()
        .take_while(|l| l.trim() != "#[cfg(test)]")
        .filter(|l| !l.trim_start().starts_with("//"))
        .map(|l| l.split(" // ").next().unwrap_or(l))
        .collect::<Vec<_>>()
        .join("\n")
}

fn is_ident(c: char) -> bool {
    c.is_ascii_alphanumeric() || c == '_'
}

/// The paths that start at `at` (just after `crate::` or `super::`), as
/// segments: `a::b::C` is one; `a::{b::C, d}` is two.
fn paths_at(text: &str, prefix: Module) -> Vec<Module> {
    let ident: String = text.chars().take_while(|&c| is_ident(c)).collect();
    let mut path = prefix;
    if !ident.is_empty() {
        path.push(ident.clone());
        let rest = &text[ident.len()..];
        if let Some(after) = rest.strip_prefix("::") {
            return paths_at(after, path);
        }
        return vec![path];
    }
    if let Some(group) = text.strip_prefix('{') {
        let mut depth = 0usize;
        let mut out = Vec::new();
        let mut start = 0usize;
        for (i, c) in group.char_indices() {
            match c {
                '{' => depth += 1,
                '}' if depth == 0 => {
                    out.extend(paths_at(group[start..i].trim_start(), path.clone()));
                    break;
                }
                '}' => depth -= 1,
                ',' if depth == 0 => {
                    out.extend(paths_at(group[start..i].trim_start(), path.clone()));
                    start = i + 1;
                }
                _ => {}
            }
        }
        return out;
    }
    vec![path]
}

/// The modules that `module`'s code refers to.
fn imports(module: &Module, code: &str, known: &BTreeSet<Module>) -> BTreeSet<Module> {
    let mut out = BTreeSet::new();
    for (i, _) in code.match_indices("::") {
        let before = &code[..i];
        let word_start = before.rfind(|c: char| !is_ident(c)).map_or(0, |p| p + 1);
        let word = &before[word_start..];
        if word_start > 0 && code[..word_start].ends_with("::") {
            continue; // the middle of a longer path
        }
        let base: Module = match word {
            "crate" if !before[..word_start].ends_with('$') => Vec::new(),
            "super" => {
                // A `mod.rs` is its directory's module, so for a file and a
                // `mod.rs` alike `super` is the module one segment up.
                let mut m = module.clone();
                m.pop();
                let mut rest = &code[i + 2..];
                while let Some(r) = rest.strip_prefix("super::") {
                    m.pop();
                    rest = r;
                }
                for path in paths_at(rest, m) {
                    out.insert(resolve(&path, known));
                }
                continue;
            }
            _ => continue,
        };
        for path in paths_at(&code[i + 2..], base) {
            out.insert(resolve(&path, known));
        }
    }
    out.remove(module);
    out
}

/// The longest prefix of `path` that is a module.
fn resolve(path: &[String], known: &BTreeSet<Module>) -> Module {
    (0..=path.len())
        .rev()
        .map(|n| path[..n].to_vec())
        .find(|p| known.contains(p))
        .unwrap_or_default()
}

fn name(m: &Module) -> String {
    if m.is_empty() {
        "crate".into()
    } else {
        m.join("::")
    }
}

/// The strongly connected components of more than one module (Tarjan).
fn cycles(graph: &BTreeMap<Module, BTreeSet<Module>>) -> Vec<Vec<Module>> {
    struct State<'a> {
        graph: &'a BTreeMap<Module, BTreeSet<Module>>,
        index: BTreeMap<&'a Module, usize>,
        low: BTreeMap<&'a Module, usize>,
        stack: Vec<&'a Module>,
        on_stack: BTreeSet<&'a Module>,
        out: Vec<Vec<Module>>,
    }
    fn visit<'a>(s: &mut State<'a>, v: &'a Module) {
        let n = s.index.len();
        s.index.insert(v, n);
        s.low.insert(v, n);
        s.stack.push(v);
        s.on_stack.insert(v);
        for w in &s.graph[v] {
            if !s.index.contains_key(w) {
                visit(s, w);
                let lw = s.low[w];
                let lv = s.low.get_mut(v).unwrap();
                *lv = (*lv).min(lw);
            } else if s.on_stack.contains(w) {
                let iw = s.index[w];
                let lv = s.low.get_mut(v).unwrap();
                *lv = (*lv).min(iw);
            }
        }
        if s.low[v] == s.index[v] {
            let mut component = Vec::new();
            while let Some(w) = s.stack.pop() {
                s.on_stack.remove(w);
                component.push(w.clone());
                if w == v {
                    break;
                }
            }
            if component.len() > 1 {
                component.sort();
                s.out.push(component);
            }
        }
    }
    let mut s = State {
        graph,
        index: BTreeMap::new(),
        low: BTreeMap::new(),
        stack: Vec::new(),
        on_stack: BTreeSet::new(),
        out: Vec::new(),
    };
    for v in graph.keys() {
        if !s.index.contains_key(v) {
            visit(&mut s, v);
        }
    }
    s.out
}

/// Each module's imports, a module's own submodules left out.
fn graph() -> BTreeMap<Module, BTreeSet<Module>> {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let modules = modules(&src);
    let known: BTreeSet<Module> = modules.keys().cloned().collect();
    modules
        .iter()
        .map(|(m, code)| {
            let deps = imports(m, code, &known)
                .into_iter()
                .filter(|d| !d.starts_with(m))
                .collect();
            (m.clone(), deps)
        })
        .collect()
}

#[test]
fn layers_point_one_way() {
    let mut upward = Vec::new();
    for (m, deps) in graph() {
        for d in deps {
            if layer(&d) > layer(&m) {
                upward.push(format!(
                    "{} ({}) imports {} ({})",
                    name(&m),
                    LAYER_NAMES[layer(&m)],
                    name(&d),
                    LAYER_NAMES[layer(&d)]
                ));
            }
        }
    }
    assert!(upward.is_empty(), "upward imports:\n{}", upward.join("\n"));
}

#[test]
fn no_import_cycle() {
    let found: Vec<String> = cycles(&graph())
        .iter()
        .map(|c| c.iter().map(name).collect::<Vec<_>>().join(" <-> "))
        .collect();
    assert!(found.is_empty(), "import cycles:\n{}", found.join("\n"));
}

/// The checker itself: a grouped import, a `super` and a cycle are seen.
#[test]
fn the_check_sees_groups_supers_and_cycles() {
    let known: BTreeSet<Module> = [
        vec![],
        vec!["a".into()],
        vec!["a".into(), "b".into()],
        vec!["c".into()],
    ]
    .into_iter()
    .collect();
    let m: Module = vec!["a".into(), "b".into()];
    let deps = imports(&m, "use crate::{c::X, a::{b::Y}};\nuse super::Z;", &known);
    assert_eq!(
        deps,
        [vec!["a".to_string()], vec!["c".to_string()]]
            .into_iter()
            .collect()
    );
    let mut g = BTreeMap::new();
    g.insert(
        vec!["x".to_string()],
        [vec!["y".to_string()]].into_iter().collect(),
    );
    g.insert(
        vec!["y".to_string()],
        [vec!["x".to_string()]].into_iter().collect(),
    );
    g.insert(vec!["z".to_string()], BTreeSet::new());
    assert_eq!(cycles(&g).len(), 1);
}
