//! The import graph of the library's modules (`src/`, one node per file) runs one way: no
//! circle inside `src/model/` or `src/fmi2/`, no arrow from a module back up to one of its
//! ancestors (a child reaching into its parent's file), and between the rooms only
//! `fmi2 -> model -> contract`. Read from the sources' `use` declarations and the paths written
//! inline (`super::…`, `crate::…`). `cargo test --test module_graph -- --nocapture` prints the
//! counts and any arrow that runs the wrong way.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

/// A module path, e.g. `["model", "simulation", "cursor"]` (the crate root is `[]`).
type Module = Vec<String>;

/// The modules of the library: each `.rs` file under `src/` except the binaries, with its path.
fn modules(src: &Path) -> BTreeMap<Module, PathBuf> {
    let mut found = BTreeMap::new();
    let mut stack = vec![src.to_path_buf()];
    while let Some(dir) = stack.pop() {
        for entry in std::fs::read_dir(&dir).expect("read src/") {
            let path = entry.expect("an entry").path();
            let relative = path.strip_prefix(src).expect("under src/");
            if relative.starts_with("bin") {
                continue;
            }
            if path.is_dir() {
                stack.push(path);
                continue;
            }
            if path.extension().is_none_or(|e| e != "rs") {
                continue;
            }
            let mut module: Module = relative
                .with_extension("")
                .iter()
                .map(|s| s.to_string_lossy().into_owned())
                .collect();
            if matches!(module.last().map(String::as_str), Some("mod" | "lib")) {
                module.pop();
            }
            found.insert(module, path);
        }
    }
    found
}

/// The source without comments (line comments and doc comments; string contents are kept,
/// which is harmless: no string here spells a module path).
fn code_of(text: &str) -> String {
    text.lines()
        .map(|line| match line.find("//") {
            Some(at) if !line[..at].contains('"') => &line[..at],
            _ => line,
        })
        .collect::<Vec<_>>()
        .join("\n")
}

/// Every path a `use` declaration names, its groups expanded (`a::{b, c::d}` is `a::b`,
/// `a::c::d`).
fn use_paths(code: &str) -> Vec<Vec<String>> {
    let mut paths = Vec::new();
    let mut rest = code;
    while let Some(at) = find_keyword(rest, "use ") {
        let after = &rest[at + 4..];
        let end = after.find(';').unwrap_or(after.len());
        expand(&after[..end], &mut Vec::new(), &mut paths);
        rest = &after[end..];
    }
    paths
}

/// Where `keyword` starts as a word of its own.
fn find_keyword(text: &str, keyword: &str) -> Option<usize> {
    let mut from = 0;
    while let Some(found) = text[from..].find(keyword) {
        let at = from + found;
        let before = text[..at].chars().next_back();
        if before.is_none_or(|c| !(c.is_alphanumeric() || c == '_' || c == ':')) {
            return Some(at);
        }
        from = at + keyword.len();
    }
    None
}

fn expand(tree: &str, prefix: &mut Vec<String>, out: &mut Vec<Vec<String>>) {
    let tree = tree.trim();
    if let Some(open) = tree.find('{') {
        let head: Vec<String> = segments(&tree[..open]);
        let inner = &tree[open + 1..tree.rfind('}').unwrap_or(tree.len())];
        let depth = prefix.len();
        prefix.extend(head);
        let mut level = 0;
        let mut start = 0;
        for (i, c) in inner.char_indices() {
            match c {
                '{' => level += 1,
                '}' => level -= 1,
                ',' if level == 0 => {
                    expand(&inner[start..i], prefix, out);
                    start = i + 1;
                }
                _ => {}
            }
        }
        expand(&inner[start..], prefix, out);
        prefix.truncate(depth);
    } else if !tree.is_empty() {
        let mut path = prefix.clone();
        path.extend(segments(tree.split(" as ").next().unwrap_or(tree)));
        out.push(path);
    }
}

fn segments(path: &str) -> Vec<String> {
    path.split("::")
        .map(|s| s.trim().to_string())
        .filter(|s| !s.is_empty())
        .collect()
}

/// The code without its `use` declarations.
fn without_uses(code: &str) -> String {
    let mut kept = String::new();
    let mut rest = code;
    while let Some(at) = find_keyword(rest, "use ") {
        kept.push_str(&rest[..at]);
        let after = &rest[at..];
        rest = &after[after.find(';').map_or(after.len(), |end| end + 1)..];
    }
    kept.push_str(rest);
    kept
}

/// The `super::…` and `crate::…` paths written inline, outside `use` declarations.
fn inline_paths(code: &str) -> Vec<Vec<String>> {
    let code = &without_uses(code);
    let mut paths = Vec::new();
    for start in ["super::", "crate::"] {
        let mut from = 0;
        while let Some(found) = code[from..].find(start) {
            let at = from + found;
            from = at + start.len();
            let before = code[..at].chars().next_back();
            if before.is_some_and(|c| c.is_alphanumeric() || c == '_' || c == ':' || c == '$') {
                continue;
            }
            let end = code[at..]
                .find(|c: char| !(c.is_alphanumeric() || c == '_' || c == ':'))
                .map_or(code.len(), |e| at + e);
            paths.push(segments(&code[at..end]));
        }
    }
    paths
}

/// The module a path from `current` names: its longest prefix that is a module (`None` for
/// another crate's paths).
fn resolve(current: &Module, path: &[String], known: &BTreeMap<Module, PathBuf>) -> Option<Module> {
    let mut absolute: Module = match path.first().map(String::as_str) {
        Some("crate") => Vec::new(),
        Some("super") | Some("self") => current.clone(),
        Some(first) => {
            let mut child = current.clone();
            child.push(first.to_string());
            if known.contains_key(&child) {
                current.clone()
            } else {
                return None;
            }
        }
        None => return None,
    };
    let mut rest = path;
    if path[0] == "crate" || path[0] == "self" {
        rest = &path[1..];
    }
    while let Some("super") = rest.first().map(String::as_str) {
        absolute.pop();
        rest = &rest[1..];
    }
    let mut target = absolute.clone();
    let mut best = known.contains_key(&target).then(|| target.clone());
    for segment in rest {
        target.push(segment.clone());
        if known.contains_key(&target) {
            best = Some(target.clone());
        }
    }
    best
}

/// The import graph: module -> the modules it imports.
pub fn graph(src: &Path) -> BTreeMap<Module, BTreeSet<Module>> {
    let known = modules(src);
    let mut edges = BTreeMap::new();
    for (module, path) in &known {
        let code = code_of(&std::fs::read_to_string(path).expect("read a module"));
        let mut targets = BTreeSet::new();
        for p in use_paths(&code).into_iter().chain(inline_paths(&code)) {
            // `use super::*` is an inline module's (tests) glob of its own file.
            if p.last().is_some_and(|s| s == "*") && p.iter().filter(|s| *s == "super").count() == 1
            {
                continue;
            }
            if let Some(target) = resolve(module, &p, &known) {
                if &target != module {
                    targets.insert(target);
                }
            }
        }
        edges.insert(module.clone(), targets);
    }
    edges
}

fn name(module: &Module) -> String {
    if module.is_empty() {
        "crate".into()
    } else {
        module.join("::")
    }
}

/// The arrows from a module up to one of its ancestors.
fn back_arrows(graph: &BTreeMap<Module, BTreeSet<Module>>) -> Vec<String> {
    let mut found = Vec::new();
    for (from, targets) in graph {
        for to in targets {
            if to.len() < from.len() && from.starts_with(to) {
                found.push(format!("{} -> {}", name(from), name(to)));
            }
        }
    }
    found
}

/// The circles among the modules under `room` (each as its modules in order).
fn circles(graph: &BTreeMap<Module, BTreeSet<Module>>, room: &str) -> Vec<String> {
    let inside = |m: &Module| m.first().is_some_and(|first| first == room);
    let mut found = BTreeSet::new();
    for start in graph.keys().filter(|m| inside(m)) {
        // Depth-first from `start`, looking for a path back to it.
        let mut stack = vec![(start.clone(), vec![start.clone()])];
        let mut seen = BTreeSet::new();
        while let Some((at, path)) = stack.pop() {
            for next in graph.get(&at).into_iter().flatten().filter(|m| inside(m)) {
                if next == start {
                    let mut circle: Vec<String> = path.iter().map(name).collect();
                    let first = circle.iter().min().cloned().unwrap_or_default();
                    let turn = circle.iter().position(|m| *m == first).unwrap_or(0);
                    circle.rotate_left(turn);
                    found.insert(circle.join(" -> "));
                } else if seen.insert(next.clone()) {
                    let mut longer = path.clone();
                    longer.push(next.clone());
                    stack.push((next.clone(), longer));
                }
            }
        }
    }
    found.into_iter().collect()
}

/// The arrows between rooms that run against `fmi2 -> model -> contract`.
fn upward_between_rooms(graph: &BTreeMap<Module, BTreeSet<Module>>) -> Vec<String> {
    let rank = |m: &Module| match m.first().map(String::as_str) {
        Some("contract") => 0,
        Some("model") => 1,
        Some("fmi2") => 2,
        _ => 3,
    };
    let mut found = Vec::new();
    for (from, targets) in graph {
        for to in targets {
            if rank(to) > rank(from) && rank(to) < 3 {
                found.push(format!("{} -> {}", name(from), name(to)));
            }
        }
    }
    found
}

fn src() -> PathBuf {
    std::env::var_os("MODULE_GRAPH_SRC")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("src"))
}

#[test]
fn the_parser_reads_groups_and_inline_paths() {
    let code = "use super::{a::{b, c}, d as e};\nfn f() { super::super::g::h(); }";
    assert_eq!(
        use_paths(code),
        vec![
            vec!["super", "a", "b"],
            vec!["super", "a", "c"],
            vec!["super", "d"]
        ]
    );
    assert_eq!(inline_paths(code), vec![vec!["super", "super", "g", "h"]]);
}

#[test]
fn every_import_runs_downward() {
    let graph = graph(&src());
    let mut report = Vec::new();
    for room in ["model", "fmi2"] {
        report.extend(
            circles(&graph, room)
                .into_iter()
                .map(|c| format!("circle: {c}")),
        );
    }
    report.extend(
        back_arrows(&graph)
            .into_iter()
            .map(|a| format!("back up: {a}")),
    );
    report.extend(
        upward_between_rooms(&graph)
            .into_iter()
            .map(|a| format!("against the floors: {a}")),
    );
    let edges: usize = graph.values().map(BTreeSet::len).sum();
    eprintln!("{} modules, {edges} imports", graph.len());
    for line in &report {
        eprintln!("{line}");
    }
    assert!(
        report.is_empty(),
        "{} arrows run the wrong way",
        report.len()
    );
}
