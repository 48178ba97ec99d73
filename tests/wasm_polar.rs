//! In wasm32 (Node and headless Chromium) the page's polar reader (`wasm::parse_polar`)
//! gives the rows the native parser gives, and a bad file's error names its line; so does
//! its APC geometry file reader (`wasm::parse_apc_geometry`).
#![cfg(target_arch = "wasm32")]

use wasm_bindgen_test::wasm_bindgen_test;

#[wasm_bindgen_test]
fn parse_polar_reads_csv_and_names_bad_lines() {
    let ok: serde_json::Value =
        serde_json::from_str(&ullt::wasm::parse_polar("alpha_deg,cl,cd\n2,0.3,0.01\n-2,-0.1,0.01\n")).unwrap();
    assert_eq!(ok["ok"], true);
    assert_eq!(ok["polar"]["polar_alpha_deg_cl_cd"], serde_json::json!([[-2.0, -0.1, 0.01], [2.0, 0.3, 0.01]]));
    let bad: serde_json::Value = serde_json::from_str(&ullt::wasm::parse_polar("alpha_deg,cl,cd\n2,0.3,x\n")).unwrap();
    assert_eq!(bad["ok"], false);
    assert_eq!(bad["line"], 2);
    let shipped: serde_json::Value = serde_json::from_str(&ullt::wasm::shipped_polars_json()).unwrap();
    assert_eq!(shipped.as_array().unwrap().len(), 7, "4 polars and 3 polar sets");
    assert_eq!(shipped[4]["name"], "naca4412-xflr5-ncrit6");
    assert_eq!(shipped[4]["polars"], 10);
}

#[wasm_bindgen_test]
fn parse_apc_geometry_reads_the_shipped_file_and_names_bad_lines() {
    let text = include_str!("data/apc-geometry/10x7SF-PERF.PE0");
    let ok: serde_json::Value = serde_json::from_str(&ullt::wasm::parse_apc_geometry(text)).unwrap();
    assert_eq!(ok["ok"], true);
    let native = ullt::case::apc_file::parse_apc_geometry(text).unwrap();
    assert_eq!(ok["geometry_table"], serde_json::to_value(native.case_table().0).unwrap());
    assert_eq!(
        (ok["blades"].clone(), ok["polar_name"].clone()),
        (serde_json::json!(2), serde_json::json!("naca4412-xflr5-ncrit6"))
    );
    let bad: serde_json::Value =
        serde_json::from_str(&ullt::wasm::parse_apc_geometry(&text.replacen("0.6500", "x", 1))).unwrap();
    assert_eq!((bad["ok"].clone(), bad["line"].clone()), (serde_json::json!(false), serde_json::json!(29)));
}
