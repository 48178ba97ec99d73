//! The page reads case files, share links and polar files under the engine's limits: the
//! page's decoders must work before the engine has loaded (and in Node, where the link
//! tests import them alone), so web/js/share.js and web/js/polar-input.js state the limits
//! as constants, and this test holds each to the crate's: the case text's size cap
//! (`MAX_CASE_BYTES`), its nesting (`MAX_CASE_NESTING`), the quoting rule's length
//! (`MAX_VALUE_CHARS`) and a polar file's size (`MAX_POLAR_FILE_BYTES`). So the page never
//! takes a link or a file the engine would refuse, nor quotes input by another rule.

use ullt::case::polar_file::MAX_POLAR_FILE_BYTES;
use ullt::case::validate::{json_nesting, parse_case, MAX_CASE_BYTES, MAX_CASE_NESTING, MAX_VALUE_CHARS};

/// The value of `const NAME = …;` in web/js/`file` (`export const` or `const`), evaluated
/// for the forms the page uses: a number with `_` separators, or `1 << k`.
fn js_const(file: &str, name: &str) -> usize {
    let text = std::fs::read_to_string(format!("{}/web/js/{file}", env!("CARGO_MANIFEST_DIR"))).unwrap();
    let line = text
        .lines()
        .map(|l| l.trim_start_matches("export "))
        .find(|l| l.starts_with(&format!("const {name} = ")))
        .unwrap_or_else(|| panic!("const {name} in web/js/{file}"));
    let expr = line.trim_start_matches(&format!("const {name} = ")).trim_end_matches(';').replace('_', "");
    match expr.split_once("<<") {
        Some((a, b)) => a.trim().parse::<usize>().unwrap() << b.trim().parse::<usize>().unwrap(),
        None => expr.trim().parse().unwrap(),
    }
}

#[test]
fn the_page_caps_case_text_like_the_engine() {
    assert_eq!(js_const("share.js", "MAX_CASE_BYTES"), MAX_CASE_BYTES);
    assert_eq!(js_const("share.js", "MAX_NESTING"), MAX_CASE_NESTING);
    assert_eq!(js_const("share.js", "MAX_VALUE_CHARS"), MAX_VALUE_CHARS);
    assert_eq!(js_const("polar-input.js", "MAX_POLAR_BYTES"), MAX_POLAR_FILE_BYTES);
    assert_eq!(js_const("polar-input.js", "MAX_APC_BYTES"), ullt::case::apc_file::MAX_APC_FILE_BYTES);
}

/// The engine refuses a case nested deeper than `MAX_CASE_NESTING` before parsing it, and
/// counts no bracket inside a string.
#[test]
fn the_engine_refuses_a_nesting_bomb_as_the_page_does() {
    assert_eq!(json_nesting(r#"{"a": [1, {"b": "[[[{{"}]}"#), 3);
    let deep = format!(r#"{{"name": {}{}}}"#, "[".repeat(MAX_CASE_NESTING), "]".repeat(MAX_CASE_NESTING));
    let errors = parse_case(&deep).unwrap_err();
    assert_eq!(errors.len(), 1, "{errors:?}");
    assert!(errors[0].to_string().contains(&format!("at most {MAX_CASE_NESTING} levels")), "{errors:?}");
    let fine = format!(r#"{{"name": {}{}}}"#, "[".repeat(MAX_CASE_NESTING - 2), "]".repeat(MAX_CASE_NESTING - 2));
    assert!(!parse_case(&fine).unwrap_err()[0].to_string().contains("levels"), "refused for another reason");
}
