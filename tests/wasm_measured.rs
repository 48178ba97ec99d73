//! In wasm32 (Node and headless Chromium) the page's measured-data reader
//! (`wasm::parse_measured`) gives the columns the native reader gives, a bad file's error
//! names its line, and the presets carry their shipped sets (`presets_json`'s `measured_data`).
#![cfg(target_arch = "wasm32")]

use wasm_bindgen_test::wasm_bindgen_test;

#[wasm_bindgen_test]
fn parse_measured_reads_columns_and_names_bad_lines() {
    let ok: serde_json::Value = serde_json::from_str(&ullt::wasm::parse_measured("J,CT,eta\n0.2,0.13,0.37\n")).unwrap();
    assert_eq!(ok["ok"], true);
    assert_eq!(ok["data"]["abscissa"], "j");
    assert_eq!(ok["data"]["columns"], serde_json::json!([["ct_propeller", [0.13]], ["efficiency", [0.37]]]));
    let bad: serde_json::Value = serde_json::from_str(&ullt::wasm::parse_measured("J,CT\n0.2,0.13\n0.3,x\n")).unwrap();
    assert_eq!(bad["ok"], false);
    assert_eq!(bad["line"], 3);
    let presets: serde_json::Value = serde_json::from_str(&ullt::wasm::presets_json()).unwrap();
    let apc = presets.as_array().unwrap().iter().find(|p| p["name"] == "apc-10x7sf").unwrap();
    assert_eq!(apc["measured_data"][0]["x"].as_array().unwrap().len(), 17);
}
