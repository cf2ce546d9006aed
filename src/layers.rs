//! The layer order of the crate's modules (see the crate docs, "Layers"), checked on the
//! source: no top-level module names one above it, and the three analyses of one layer
//! do not name each other.

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

/// The layers, lowest first; modules in one layer may not name each other, except in
/// the bottom layer.
const ORDER: &[&[&str]] = &[
    &["real", "error", "units", "motion"],
    &["numerics"],
    &["matrix"],
    &["system"],
    &["forcing"],
    &["analytic", "frequency", "integrate"],
    &["modal"],
    &["structures"],
];

fn layer(module: &str) -> Option<usize> {
    ORDER.iter().position(|l| l.contains(&module))
}

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in std::fs::read_dir(dir).expect("readable src directory") {
        let path = entry.expect("directory entry").path();
        if path.is_dir() {
            rust_files(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

/// The code of a file without its comment lines (doc comments and doc tests included:
/// a doc link or a doc test may name any module).
fn code(path: &Path) -> String {
    std::fs::read_to_string(path)
        .expect("readable source file")
        .lines()
        .filter(|l| !l.trim_start().starts_with("//"))
        .map(|l| match l.find(" //") {
            Some(i) if !l[..i].contains('"') => &l[..i],
            _ => l,
        })
        .collect::<Vec<_>>()
        .join("\n")
}

fn ident(s: &str) -> &str {
    let end = s
        .find(|c: char| !(c.is_ascii_alphanumeric() || c == '_'))
        .unwrap_or(s.len());
    &s[..end]
}

/// Every name that follows `crate::` (or `$crate::`), and the first names of the items
/// of a `crate::{…}` group.
fn crate_paths(code: &str) -> BTreeSet<String> {
    let mut names = BTreeSet::new();
    let mut rest = code;
    while let Some(i) = rest.find("crate::") {
        rest = &rest[i + "crate::".len()..];
        if let Some(group) = rest.strip_prefix('{') {
            let (mut depth, mut start) = (0usize, 0usize);
            for (j, ch) in group.char_indices() {
                match ch {
                    '{' => depth += 1,
                    '}' if depth == 0 => {
                        names.insert(ident(group[start..j].trim()).to_string());
                        break;
                    }
                    '}' => depth -= 1,
                    ',' if depth == 0 => {
                        names.insert(ident(group[start..j].trim()).to_string());
                        start = j + 1;
                    }
                    _ => {}
                }
            }
        } else {
            names.insert(ident(rest).to_string());
        }
    }
    names.remove("");
    names
}

/// The module each item re-exported at the crate root comes from
/// (`pub use system::{A, B}` in `lib.rs`).
fn root_items(lib: &str) -> Vec<(String, String)> {
    let mut items = Vec::new();
    for stmt in lib.split(';') {
        let Some(i) = stmt.find("pub use ") else {
            continue;
        };
        let path = stmt[i + "pub use ".len()..].trim();
        let module = ident(path);
        if layer(module).is_none() {
            continue;
        }
        let tail = &path[module.len()..];
        let tail = tail
            .trim_start_matches("::")
            .trim_matches(|c| c == '{' || c == '}');
        for name in tail.split(',') {
            let name = ident(name.trim());
            if !name.is_empty() {
                items.push((name.to_string(), module.to_string()));
            }
        }
    }
    items
}

#[test]
fn no_module_names_one_above_it() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let roots = root_items(&code(&src.join("lib.rs")));
    let mut found = Vec::new();
    let mut checked = 0;
    for entry in std::fs::read_dir(&src).expect("readable src") {
        let path = entry.expect("directory entry").path();
        let stem = path.file_stem().and_then(|s| s.to_str()).unwrap_or("");
        let Some(own) = layer(stem) else {
            continue;
        };
        let mut files = Vec::new();
        if path.is_dir() {
            rust_files(&path, &mut files);
        } else {
            files.push(path.clone());
        }
        for file in files {
            checked += 1;
            for name in crate_paths(&code(&file)) {
                let target = match layer(&name) {
                    Some(_) => name.clone(),
                    None => match roots.iter().find(|(item, _)| *item == name) {
                        Some((_, module)) => module.clone(),
                        None => continue,
                    },
                };
                let theirs = layer(&target).expect("a layered module");
                let upward = theirs > own;
                let sideways = theirs == own && own > 0 && target != stem;
                if upward || sideways {
                    found.push(format!(
                        "{}: {stem} (layer {own}) names {name} ({target}, layer {theirs})",
                        file.strip_prefix(&src).unwrap_or(&file).display()
                    ));
                }
            }
        }
    }
    assert!(
        checked > 50,
        "only {checked} files found under {}",
        src.display()
    );
    assert!(
        found.is_empty(),
        "layer order broken:\n{}",
        found.join("\n")
    );
}

#[test]
fn the_checker_sees_paths() {
    let names =
        crate_paths("use crate::{Real, error::{Result, finite}};\nlet x = crate::frequency::f();");
    let want: BTreeSet<String> = ["Real", "error", "frequency"].map(String::from).into();
    assert_eq!(names, want);
    let roots = root_items("pub use system::{A, B};\npub use real::Real;\npub use nalgebra;");
    assert_eq!(roots.len(), 3);
    assert_eq!(roots[2], ("Real".to_string(), "real".to_string()));
}

/// The names after `prefix` in `code` (as [`crate_paths`] for `crate::`).
fn paths_after(code: &str, prefix: &str) -> BTreeSet<String> {
    crate_paths(&code.replace(prefix, "crate::"))
}

/// The submodule each item re-exported by a `mod.rs` comes from (`pub use x::{A, B}`).
fn reexports(modrs: &str, modules: &BTreeSet<String>) -> Vec<(String, String)> {
    let mut items = Vec::new();
    for stmt in modrs.split(';') {
        let Some(i) = stmt.find("use ") else {
            continue;
        };
        let path = stmt[i + "use ".len()..].trim();
        let module = ident(path);
        if !modules.contains(module) {
            continue;
        }
        let tail = path[module.len()..].trim_start_matches("::");
        for name in crate_paths(&format!("crate::{tail}")) {
            items.push((name, module.to_string()));
        }
    }
    items
}

/// The first cycle of the graph `edges` (module → the modules it names), if any.
fn find_cycle(edges: &std::collections::BTreeMap<String, BTreeSet<String>>) -> Option<Vec<String>> {
    fn visit(
        m: &str,
        edges: &std::collections::BTreeMap<String, BTreeSet<String>>,
        state: &mut std::collections::BTreeMap<String, u8>,
        stack: &mut Vec<String>,
    ) -> Option<Vec<String>> {
        match state.get(m) {
            Some(2) => return None,
            Some(1) => {
                let from = stack.iter().position(|s| s == m).expect("on the stack");
                let mut cycle = stack[from..].to_vec();
                cycle.push(m.to_string());
                return Some(cycle);
            }
            _ => {}
        }
        state.insert(m.to_string(), 1);
        stack.push(m.to_string());
        for n in edges.get(m).into_iter().flatten() {
            if let Some(c) = visit(n, edges, state, stack) {
                return Some(c);
            }
        }
        stack.pop();
        state.insert(m.to_string(), 2);
        None
    }
    let mut state = std::collections::BTreeMap::new();
    for m in edges.keys() {
        if let Some(c) = visit(m, edges, &mut state, &mut Vec::new()) {
            return Some(c);
        }
    }
    None
}

/// Inside `integrate`, the files name each other without a cycle: each `super::x` path
/// (or an item `super::X` re-exported from the file `x`) is an edge; items of `mod.rs`
/// itself (`State`, the traits) are the root every file may use. Unit-test modules are
/// left out.
#[test]
fn integrate_files_name_each_other_without_a_cycle() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("src/integrate");
    let mut files = Vec::new();
    rust_files(&dir, &mut files);
    let modules: BTreeSet<String> = files
        .iter()
        .filter_map(|p| p.file_stem().and_then(|s| s.to_str()).map(String::from))
        .filter(|s| s != "mod")
        .collect();
    let items = reexports(&code(&dir.join("mod.rs")), &modules);
    let mut edges = std::collections::BTreeMap::new();
    for file in &files {
        let stem = file.file_stem().and_then(|s| s.to_str()).unwrap_or("");
        if stem == "mod" {
            continue;
        }
        let text = code(file);
        let text = match text.find("#[cfg(test)]") {
            Some(i) => &text[..i],
            None => &text[..],
        };
        let mut names = paths_after(text, "super::");
        names.extend(paths_after(text, "crate::integrate::"));
        let targets: BTreeSet<String> = names
            .iter()
            .filter_map(|n| match modules.contains(n) {
                true => Some(n.clone()),
                false => items.iter().find(|(i, _)| i == n).map(|(_, m)| m.clone()),
            })
            .filter(|m| m != stem)
            .collect();
        edges.insert(stem.to_string(), targets);
    }
    assert!(
        edges.len() > 20,
        "only {} files under {}",
        edges.len(),
        dir.display()
    );
    assert_eq!(find_cycle(&edges), None, "integrate's files: {edges:?}");
}

#[test]
fn the_cycle_check_finds_cycles() {
    let graph = |e: &[(&str, &[&str])]| {
        e.iter()
            .map(|(a, b)| (a.to_string(), b.iter().map(|s| s.to_string()).collect()))
            .collect::<std::collections::BTreeMap<String, BTreeSet<String>>>()
    };
    assert_eq!(
        find_cycle(&graph(&[("a", &["b"]), ("b", &["c"]), ("c", &[])])),
        None
    );
    let c = find_cycle(&graph(&[("a", &["b"]), ("b", &["c"]), ("c", &["a"])])).unwrap();
    assert_eq!(c.first(), c.last());
    assert_eq!(c.len(), 4);
    let modules: BTreeSet<String> = ["x", "y"].map(String::from).into();
    let r = reexports(
        "mod x;\npub use x::{A, B};\npub use y::C;\nuse z::D;",
        &modules,
    );
    assert_eq!(r.len(), 3);
}
