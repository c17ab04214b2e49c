//! Dependencies between the crate's top-level modules run one way (docs/architecture.md):
//! a module may use only modules listed before it here. A `crate::x` path in code (not in
//! comments) counts as a use.

const LAYERS: &[&str] = &[
    "error", "fastmath", "param", "spline", "io", "import", "model", "contact", "muscle", "engine", "simulate", "control",
    "objective", "scenario", "rollout", "optim", "fuzz", "analysis", "results", "sweep", "convert", "cli",
];

fn rust_files(dir: &std::path::Path, out: &mut Vec<std::path::PathBuf>) {
    for e in std::fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        if p.is_dir() {
            rust_files(&p, out);
        } else if p.extension().is_some_and(|x| x == "rs") {
            out.push(p);
        }
    }
}

/// The top-level module a source file belongs to (`src/cli/optimize.rs` -> `cli`).
fn module_of(src: &std::path::Path, file: &std::path::Path) -> String {
    let rel = file.strip_prefix(src).unwrap();
    let first = rel.components().next().unwrap().as_os_str().to_string_lossy().to_string();
    first.trim_end_matches(".rs").to_string()
}

#[test]
fn modules_depend_only_on_earlier_layers() {
    let src = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut files = Vec::new();
    rust_files(&src, &mut files);
    let rank = |m: &str| LAYERS.iter().position(|l| *l == m);
    let mut wrong = Vec::new();
    for f in &files {
        let m = module_of(&src, f);
        if m == "lib" || m == "main" {
            continue;
        }
        let Some(own) = rank(&m) else {
            wrong.push(format!("{}: module `{m}` is not in the layer list", f.display()));
            continue;
        };
        for (n, line) in std::fs::read_to_string(f).unwrap().lines().enumerate() {
            let code = line.split("//").next().unwrap_or("");
            for (i, _) in code.match_indices("crate::") {
                let used: String = code[i + 7..].chars().take_while(|c| c.is_alphanumeric() || *c == '_').collect();
                if used == m || used == "VERSION" {
                    continue;
                }
                match rank(&used) {
                    Some(r) if r < own => {}
                    _ => wrong.push(format!("{}:{}: `{m}` uses `crate::{used}`", f.display(), n + 1)),
                }
            }
        }
    }
    assert!(wrong.is_empty(), "dependencies against the layer order:\n{}", wrong.join("\n"));
}

/// Dead code is an error everywhere (Cargo.toml `[lints.rust]`): no source file of the
/// library, the binary, the tests or the Python package may switch the lint off, and no
/// glob import outside a test module hides where a name comes from (preludes excepted).
#[test]
fn no_file_allows_dead_code_or_imports_by_glob() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut files = Vec::new();
    for d in ["src", "tests", "python/src", "examples", "benches"] {
        if root.join(d).is_dir() {
            rust_files(&root.join(d), &mut files);
        }
    }
    assert!(files.len() > 100, "only {} files found", files.len());
    // built from pieces, so that this file does not name them itself
    let (dead, unused) = (["allow(", "dead_code"].concat(), ["allow(", "unused"].concat());
    let mut wrong = Vec::new();
    for f in &files {
        let text = std::fs::read_to_string(f).unwrap();
        // a test module's own `use super::*` is the idiom; it comes after `mod tests`
        let before_tests = text.split("mod tests").next().unwrap_or("");
        for (i, l) in text.lines().enumerate() {
            let code = l.split("//").next().unwrap_or("");
            // main.rs's CPUID call is `unsafe` only on some toolchains (allow(unused_unsafe))
            if code.contains(&dead) || code.contains(&unused) && !code.contains("unused_unsafe") {
                wrong.push(format!("{}:{}: {}", f.display(), i + 1, l.trim()));
            }
        }
        for (i, l) in before_tests.lines().enumerate() {
            let code = l.trim();
            if code.starts_with("use ") && code.ends_with("::*;") && !code.contains("prelude") && !f.starts_with(root.join("tests")) {
                wrong.push(format!("{}:{}: {}", f.display(), i + 1, code));
            }
        }
    }
    assert!(wrong.is_empty(), "dead code allowed or a glob import:\n{}", wrong.join("\n"));
}
