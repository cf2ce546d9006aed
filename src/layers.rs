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
