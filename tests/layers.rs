//! The crate's layers read one way (see `src/lib.rs`): each module may use only the layers
//! below it. This test reads every source file and fails on a `crate::X` path that names a
//! layer the file's module may not use, so a wrong import is caught where it is written.

use std::path::{Path, PathBuf};

/// The top-level modules, each with the modules it must not name.
const RULES: &[(&str, &[&str])] = &[
    ("section", &["wake", "motion", "solver", "rotor", "wing", "case", "driver", "cli", "wasm"]),
    ("wake", &["section", "motion", "solver", "rotor", "wing", "case", "driver", "cli", "wasm"]),
    ("motion", &["section", "wake", "solver", "rotor", "wing", "case", "driver", "cli", "wasm"]),
    ("solver", &["motion", "rotor", "wing", "case", "driver", "cli", "wasm"]),
    ("rotor", &["wing", "case", "driver", "cli", "wasm"]),
    ("wing", &["rotor", "case", "driver", "cli", "wasm"]),
    // The case files may read the mean-line names (`section::mean_line`) and the rotor's
    // prescribed wake shape names (`wake::model`), and nothing else: see the lists below.
    ("case", &["motion", "solver", "rotor", "wing", "driver", "cli", "wasm"]),
    ("driver", &["cli", "wasm"]),
    // The two edges sit side by side: neither borrows from the other.
    ("cli", &["wasm"]),
    ("wasm", &["cli"]),
];

/// What of `section` the case files may name (`crate::section::X…`, X listed): the mean-line
/// names, so that a case accepts exactly the mean lines the section model reads.
const CASE_USES_OF_SECTION: &[&str] = &["mean_line"];

/// What of `wake` the case files may name (`crate::wake::X…`, X listed): the names of the
/// rotor's prescribed wake shapes and the default one, so that a case accepts exactly the
/// shapes the driver builds, and the periodic relaxed wake's period of a motion, so that a
/// case accepts exactly the motions it takes; not the models or their constructors.
const CASE_USES_OF_WAKE: &[&str] = &[
    "model::rotor_wake_shape_names",
    "model::rotor_wake_shape_texts",
    "model::DEFAULT_ROTOR_WAKE_SHAPE",
    "model::period_steps",
];

/// The parts of `layer` that `code` names: `crate::layer::a::b` gives `a::b`, and
/// `crate::layer::a::{b, c::d}` gives `a::b` and `a::c::d`; a brace list not closed on the
/// line (or nested) gives the path up to it, which no list holds.
fn parts_named(code: &str, layer: &str) -> Vec<String> {
    let head = format!("crate::{layer}");
    let path_end = |s: &str| s.find(|c: char| !(c.is_alphanumeric() || c == '_' || c == ':')).unwrap_or(s.len());
    let mut parts = Vec::new();
    for (at, _) in code.match_indices(&head).filter(|(at, _)| names(&code[*at..], &head)) {
        let rest = code[at + head.len()..].strip_prefix("::").unwrap_or("");
        let end = path_end(rest);
        let path = rest[..end].trim_end_matches(':');
        let list = rest[end..].strip_prefix('{').and_then(|l| l.split_once('}')).map(|(l, _)| l);
        match list {
            Some(items) if rest[..end].ends_with("::") && !items.contains('{') => {
                for item in items.split(',').map(str::trim).filter(|i| !i.is_empty()) {
                    parts.push(format!("{path}::{}", &item[..path_end(item)]));
                }
            }
            _ => parts.push(path.to_string()),
        }
    }
    parts
}

/// True when `part` (from [`parts_named`]) is one of `allowed` or inside one (`mean_line`
/// allows `mean_line::MeanLine`).
fn allowed(part: &str, allowed: &[&str]) -> bool {
    allowed.iter().any(|a| part == *a || part.strip_prefix(a).is_some_and(|r| r.starts_with("::")))
}

/// True when `code` names the module path `path` (`crate::case`, not `crate::cases`).
fn names(code: &str, path: &str) -> bool {
    code.match_indices(path).any(|(at, _)| {
        let after = code[at + path.len()..].chars().next();
        !matches!(after, Some(c) if c.is_alphanumeric() || c == '_')
    })
}

fn sources(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            sources(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

/// The files of top-level module `name`: `src/name.rs` or everything under `src/name/`.
fn module_files(src: &Path, name: &str) -> Vec<PathBuf> {
    let mut files = Vec::new();
    let file = src.join(format!("{name}.rs"));
    if file.exists() {
        files.push(file);
    }
    let dir = src.join(name);
    if dir.is_dir() {
        sources(&dir, &mut files);
    }
    files
}

#[test]
fn lower_layers_never_name_higher_ones() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut violations = Vec::new();
    let mut checked = 0;
    for (module, forbidden) in RULES {
        let files = module_files(&src, module);
        assert!(!files.is_empty(), "no source files for module {module}");
        for file in files {
            checked += 1;
            let text = std::fs::read_to_string(&file).unwrap();
            for (i, line) in text.lines().enumerate() {
                let code = line.split("//").next().unwrap_or("");
                for f in *forbidden {
                    let path = format!("crate::{f}");
                    if names(code, &path) {
                        let shown = file.strip_prefix(&src).unwrap().display();
                        violations.push(format!("src/{shown}:{}: {module} names {path}: {}", i + 1, line.trim()));
                    }
                }
            }
        }
    }
    println!("checked {checked} files");
    assert!(violations.is_empty(), "layer violations:\n{}", violations.join("\n"));
}

#[test]
fn case_names_only_the_listed_parts_of_section_and_wake() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut violations = Vec::new();
    for file in module_files(&src, "case") {
        let text = std::fs::read_to_string(&file).unwrap();
        for (i, line) in text.lines().enumerate() {
            let code = line.split("//").next().unwrap_or("");
            for (layer, list) in [("section", CASE_USES_OF_SECTION), ("wake", CASE_USES_OF_WAKE)] {
                for part in parts_named(code, layer) {
                    if !allowed(&part, list) {
                        let shown = file.strip_prefix(&src).unwrap().display();
                        violations.push(format!(
                            "src/{shown}:{}: case names crate::{layer}::{part}: {}",
                            i + 1,
                            line.trim()
                        ));
                    }
                }
            }
        }
    }
    assert!(
        violations.is_empty(),
        "case may name only {CASE_USES_OF_SECTION:?} of section and {CASE_USES_OF_WAKE:?} of wake:\n{}",
        violations.join("\n")
    );
}

#[test]
fn the_case_rule_tells_a_listed_part_from_another() {
    let wake = |code| parts_named(code, "wake").iter().all(|p| allowed(p, CASE_USES_OF_WAKE));
    let section = |code| parts_named(code, "section").iter().all(|p| allowed(p, CASE_USES_OF_SECTION));
    assert!(wake("use crate::wake::model::rotor_wake_shape_names;"));
    assert!(wake("let d = crate::wake::model::DEFAULT_ROTOR_WAKE_SHAPE;"));
    assert!(!wake("use crate::wake::model::ROTOR_WAKE_SHAPES;"));
    assert!(!wake("use crate::wake::model::rotor_wake_shape_names_and_more;"));
    assert!(wake("use crate::wake::model::{rotor_wake_shape_names, DEFAULT_ROTOR_WAKE_SHAPE};"));
    assert!(!wake("use crate::wake::model::{rotor_wake_shape_names, PrescribedWake};"));
    assert!(!wake("use crate::wake::model::{"));
    assert!(!wake("use crate::wake::{model::{rotor_wake_shape_names}};"));
    assert!(!wake("use crate::wake::model;"));
    assert!(!wake("use crate::wake::lattice::WakeLattice;"));
    assert!(section("use crate::section::mean_line::MeanLine;"));
    assert!(!section("use crate::section::mean_lines::MeanLine;"));
    assert!(!section("use crate::section::chord::ChordProbes;"));
}

#[test]
fn the_matcher_finds_a_path_and_not_a_longer_name() {
    assert!(names("use crate::case::Model;", "crate::case"));
    assert!(names("let x = crate::case;", "crate::case"));
    assert!(!names("use crate::cases_other;", "crate::case"));
    assert!(!names("use crate::section::chord;", "crate::case"));
}
