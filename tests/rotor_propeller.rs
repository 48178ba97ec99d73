//! Propellers as their data come (issue 13 item 6): a blade given in the UIUC database's
//! form, rows `[r/R, c/R, β_deg]` with β the absolute pitch, is the same blade (chord and
//! pitch at every node and section, 1e-12) as the equivalent case in metres with a twist
//! relative to the collective; the collective is an offset on β; the root and tip rules;
//! refusals naming field, value and range; the `apc-10x7sf-uiuc` preset's geometry equals
//! the cited UIUC file (1e-12); a sweep point of the preset (its polars by Reynolds number)
//! equals the single run of its case, bit for bit.

mod common;
use common::*;
use serde_json::{json, Value};
use ullt::case::presets::{APC_10X7SF_DIAMETER_M, APC_10X7SF_GEOMETRY, APC_10X7SF_J};
use ullt::case::result::ModelResult;
use ullt::case::sweep::Parameter;
use ullt::case::validate::{parse_case, CaseError};
use ullt::case::{Case, Model, RotorCase};
use ullt::driver::setup;
use ullt::rotor::Rotor;

const TOL: f64 = 1e-12;

/// The largest difference between two arrays, relative to the largest magnitude of `b`.
fn worst(a: &[f64], b: &[f64]) -> f64 {
    assert_eq!(a.len(), b.len());
    let scale = b.iter().fold(0.0f64, |m, x| m.max(x.abs())).max(f64::MIN_POSITIVE);
    a.iter().zip(b).map(|(x, y)| (x - y).abs() / scale).fold(0.0, f64::max)
}

/// The two rotors have the same nodes, chord (nodes and sections) and pitch, to 1e-12.
fn same_blade(a: &Rotor, b: &Rotor, what: &str) {
    for (name, x, y) in [
        ("nodes", &a.nodes_r, &b.nodes_r),
        ("chord at the nodes", &a.chord_nodes, &b.chord_nodes),
        ("chord", &a.chord, &b.chord),
        ("pitch", &a.pitch, &b.pitch),
    ] {
        let d = worst(x, y);
        assert!(d < TOL, "{what}: {name} differs by {d:e}");
    }
}

fn blade(case: &RotorCase) -> Rotor {
    ullt::case::validate::validate(&Case::Rotor(case.clone())).expect("valid case");
    setup::rotor(case).unwrap()
}

/// The preset with the blade in metres: chord table, twist table (β), cutout at the first
/// row, collective 0.
fn in_metres(c: &RotorCase) -> RotorCase {
    let mut m = c.clone();
    let big_r = c.rotor.radius_m;
    let g = m.rotor.geometry_table.take().unwrap();
    m.rotor.root_cutout_m = Some(g[0][0] * big_r);
    m.rotor.chord_table_m = Some(g.iter().map(|r| [r[0] * big_r, r[1] * big_r]).collect());
    m.rotor.twist_table_deg = Some(g.iter().map(|r| [r[0] * big_r, r[2]]).collect());
    m.operation.collective_deg = Some(0.0);
    m
}

#[test]
fn a_uiuc_table_is_the_blade_in_metres_with_a_relative_twist() {
    let c = rotor_preset("apc-10x7sf-uiuc");
    same_blade(&blade(&c), &blade(&in_metres(&c)), "UIUC table vs metres");
    // The blade's pitch is β itself: at a section centre inside a table interval, the
    // linear interpolation of β written here.
    let r = blade(&c);
    let big_r = c.rotor.radius_m;
    let g = &APC_10X7SF_GEOMETRY;
    for (j, &x) in r.r.iter().enumerate() {
        let s = x / big_r;
        let k = g.windows(2).position(|w| s <= w[1][0]).unwrap();
        let f = (s - g[k][0]) / (g[k + 1][0] - g[k][0]);
        let beta = g[k][2] + f * (g[k + 1][2] - g[k][2]);
        let chord = (g[k][1] + f * (g[k + 1][1] - g[k][1])) * big_r;
        assert!((r.pitch[j] - beta.to_radians()).abs() < TOL, "pitch at r/R {s}");
        assert!((r.chord[j] - chord).abs() < TOL * big_r, "chord at r/R {s}");
    }
    assert!((r.nodes_r[0] - 0.15 * big_r).abs() < TOL, "the blade starts at the first row");
}

#[test]
fn a_linear_blade_as_a_uiuc_table_is_the_linear_blade() {
    // Constant chord 0.1 R, twist −20°/R zero at 0.75 R, collective 12°, cutout 0.2 R: as a
    // table, β = 12 − 20 (r/R − 0.75) at 9 stations (linear, so interpolation is exact).
    let mut lin = rotor_preset("apc-10x7sf-uiuc");
    let big_r = lin.rotor.radius_m;
    lin.rotor.geometry_table = None;
    lin.rotor.root_cutout_m = Some(0.2 * big_r);
    lin.rotor.chord_m = Some(0.1 * big_r);
    lin.rotor.twist_deg_per_m = Some(-20.0 / big_r);
    lin.rotor.twist_zero_station_m = Some(0.75 * big_r);
    lin.operation.collective_deg = Some(12.0);
    let mut table = rotor_preset("apc-10x7sf-uiuc");
    table.rotor.geometry_table =
        Some((0..=8).map(|i| 0.2 + 0.1 * i as f64).map(|s| [s, 0.1, 12.0 - 20.0 * (s - 0.75)]).collect());
    table.rotor.root_cutout_m = Some(0.2 * big_r);
    same_blade(&blade(&table), &blade(&lin), "linear blade as a table");
}

#[test]
fn the_collective_is_an_offset_on_beta() {
    let c = rotor_preset("apc-10x7sf-uiuc");
    let base = blade(&c);
    let mut offset = c.clone();
    offset.operation.collective_deg = Some(2.5);
    let shifted = blade(&offset);
    let want: Vec<f64> = base.pitch.iter().map(|p| p + 2.5f64.to_radians()).collect();
    assert!(worst(&shifted.pitch, &want) < TOL, "collective_deg adds to every β");
    // The same rotor given by its pitch at 0.75 R: β(0.75) = 14.38° (a table row) + 2.5°.
    let mut at75 = c.clone();
    at75.operation.collective_075r_deg = Some(14.38 + 2.5);
    same_blade(&blade(&at75), &shifted, "collective_075r_deg");
    assert!((setup::collective_075r_deg(&c) - 14.38).abs() < TOL, "θ0.75 of the preset is the table's β");
    assert_eq!(setup::collective_deg(&c), 0.0, "no collective: β as tabulated");
}

#[test]
fn a_table_short_of_the_tip_holds_its_last_row_and_a_cutout_outboard_cuts_it() {
    let mut c = rotor_preset("apc-10x7sf-uiuc");
    let big_r = c.rotor.radius_m;
    let mut g = APC_10X7SF_GEOMETRY.to_vec();
    g.pop(); // ends at r/R = 0.95
    c.rotor.geometry_table = Some(g.clone());
    let r = blade(&c);
    let last = g[g.len() - 1];
    let outside: Vec<usize> = (0..r.r.len()).filter(|&j| r.r[j] > 0.95 * big_r).collect();
    assert!(!outside.is_empty(), "sections beyond the table's end");
    for j in outside {
        assert!((r.chord[j] - last[1] * big_r).abs() < TOL * big_r, "chord held to the tip");
        assert!((r.pitch[j] - last[2].to_radians()).abs() < TOL, "β held to the tip");
    }
    assert!((r.nodes_r.last().unwrap() - big_r).abs() < TOL, "the lifting blade still ends at R");
    // A cutout outboard of the first row: the blade starts there, the table is cut.
    c.rotor.root_cutout_m = Some(0.3 * big_r);
    let r = blade(&c);
    assert!((r.nodes_r[0] - 0.3 * big_r).abs() < TOL);
}

/// The preset's JSON with `edit` applied.
fn edited(edit: impl FnOnce(&mut Value)) -> String {
    let mut v = serde_json::to_value(Case::Rotor(rotor_preset("apc-10x7sf-uiuc"))).unwrap();
    edit(&mut v);
    serde_json::to_string(&v).unwrap()
}

fn refused(json: &str, field: &str, value: &str, message: &str) {
    let errors: Vec<CaseError> = parse_case(json).expect_err("a bad case was accepted");
    assert!(
        errors.iter().any(|e| e.field == field && e.value.contains(value) && e.message.contains(message)),
        "expected an error on {field} (value ~ {value:?}, message ~ {message:?}); got:\n{}",
        errors.iter().map(|e| format!("  {e}")).collect::<Vec<_>>().join("\n")
    );
}

#[test]
fn bad_geometry_tables_are_refused_naming_field_value_and_range() {
    let row = |i: usize, v: Value| move |c: &mut Value| c["rotor"]["geometry_table"][i] = v;
    refused(&edited(row(3, json!([0.25, 0.17, 33.0]))), "rotor.geometry_table[3][0]", "0.25", "increase strictly");
    refused(&edited(row(3, json!([0.25, 0.17, 33.0]))), "rotor.geometry_table[3][0]", "0.25", "r/R = 0.25");
    refused(&edited(row(0, json!([0.0, 0.1, 30.0]))), "rotor.geometry_table[0][0]", "0", "r/R must be in (0, 1]");
    refused(&edited(row(17, json!([1.1, 0.05, 8.0]))), "rotor.geometry_table[17][0]", "1.1", "(0, 1]");
    refused(&edited(row(5, json!([0.4, 0.0, 28.0]))), "rotor.geometry_table[5][1]", "0", "c/R must be in [0.001, 0.5]");
    refused(&edited(row(5, json!([0.4, -0.2, 28.0]))), "rotor.geometry_table[5][1]", "-0.2", "[0.001, 0.5]");
    refused(&edited(row(5, json!([0.4, 0.2, 95.0]))), "rotor.geometry_table[5][2]", "95", "[-90, 90] deg");
    refused(
        &edited(|c| c["rotor"]["geometry_table"] = json!([[0.2, 0.1, 30.0], [0.8, 0.1, 12.0]])),
        "rotor.geometry_table[1][0]",
        "0.8",
        "r/R >= 0.9",
    );
    refused(
        &edited(|c| c["rotor"]["geometry_table"] = json!([[0.2, 0.1, 30.0]])),
        "rotor.geometry_table",
        "1 rows",
        "2 rows",
    );
    refused(&edited(|c| c["rotor"]["twist_deg_per_m"] = json!(-10.0)), "rotor.twist_deg_per_m", "", "must be absent");
    refused(
        &edited(|c| c["rotor"]["twist_table_deg"] = json!([[0.0, 1.0], [0.2, 0.0]])),
        "rotor.twist_table_deg",
        "",
        "absent",
    );
    refused(
        &edited(|c| c["rotor"]["chord_m"] = json!(0.02)),
        "rotor.chord_m",
        "",
        "must be absent with geometry_table",
    );
    refused(
        &edited(|c| c["rotor"]["root_cutout_m"] = json!(0.01)),
        "rotor.root_cutout_m",
        "0.01",
        "inboard of the geometry table's first row, r/R = 0.15",
    );
    refused(
        &edited(|c| {
            c["operation"]["collective_deg"] = json!(1.0);
            c["operation"]["collective_075r_deg"] = json!(15.0);
        }),
        "operation.collective_deg",
        "",
        "at most one",
    );
    // Without a table the cutout is required.
    let mut v = serde_json::to_value(preset_case("bo105-hover")).unwrap();
    v["rotor"].as_object_mut().unwrap().remove("root_cutout_m");
    refused(&serde_json::to_string(&v).unwrap(), "rotor.root_cutout_m", "", "missing");
    // And the collective, as before.
    let mut v = serde_json::to_value(preset_case("bo105-hover")).unwrap();
    v["operation"].as_object_mut().unwrap().remove("collective_deg");
    refused(&serde_json::to_string(&v).unwrap(), "operation.collective_deg", "", "missing");
}

fn preset_case(name: &str) -> Case {
    ullt::case::presets::preset(name).unwrap()
}

/// The rows of a UIUC text file (a header line, then whitespace-separated numbers).
fn uiuc_rows(file: &str) -> Vec<Vec<f64>> {
    let path = format!("{}/tests/data/uiuc-propeller-db/{file}", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    text.lines()
        .skip(1)
        .filter(|l| !l.trim().is_empty())
        .map(|l| l.split_whitespace().map(|x| x.parse().unwrap()).collect())
        .collect()
}

#[test]
fn the_apc_preset_is_the_cited_uiuc_propeller() {
    let c = rotor_preset("apc-10x7sf-uiuc");
    let rows = uiuc_rows("apcsf_10x7_geom.txt");
    let g = c.rotor.geometry_table.as_ref().unwrap();
    assert_eq!(g.len(), rows.len());
    assert_eq!(rows.len(), 18);
    for (a, b) in g.iter().zip(&rows) {
        for k in 0..3 {
            assert!((a[k] - b[k]).abs() < TOL, "row {a:?} vs the file's {b:?}");
        }
    }
    // D = 10 in, 2 blades, the measured run's rpm and one of its J values.
    assert!((2.0 * c.rotor.radius_m - 0.254).abs() < TOL && c.rotor.blades == 2);
    assert_eq!(APC_10X7SF_DIAMETER_M, 0.254);
    let measured = uiuc_rows("apcsf_10x7_kt0831_5003.txt");
    let row = measured.iter().find(|r| r[0] == APC_10X7SF_J).expect("J is a measured point");
    // The preset's measured references (the page's "measured" rows) are that row: C_T, C_P, η.
    let preset = ullt::case::presets::presets().into_iter().find(|p| p.name == "apc-10x7sf-uiuc").unwrap();
    let by = |path: &str| preset.measured.iter().find(|m| m.result == path).map(|m| m.value);
    assert_eq!(by("coefficients.ct_propeller"), Some(row[1]));
    assert_eq!(by("coefficients.cp_propeller"), Some(row[2]));
    assert_eq!(by("coefficients.efficiency"), Some(row[3]));
    assert_eq!(c.operation.rpm, 5003.0);
    let j = c.operation.axial_speed_m_s / (c.operation.rpm / 60.0 * 0.254);
    assert!((j - APC_10X7SF_J).abs() < TOL);
    assert_eq!(c.rotor.root_cutout_m, None, "the blade starts at the table's first row");
}

#[test]
fn a_sweep_point_of_the_apc_preset_is_its_single_run() {
    // `ullt sweep --vary j=...` on the preset (shrunk: 10 sections, 10° steps, 2
    // revolutions) against `driver::run_case` of each point's case, bit for bit.
    let mut c = rotor_preset("apc-10x7sf-uiuc");
    c.solver.models = vec![Model::Usll, Model::Bemt];
    c.solver.sections = 10;
    c.solver.azimuth_step_deg = Some(10.0);
    c.solver.revolutions = Some(2.0);
    c.solver.wake_revolutions = Some(2.0);
    c.solver.convergence_tolerance = None;
    let case = Case::Rotor(c);
    let dir = std::env::temp_dir().join(format!("ullt-propeller-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("apc.json");
    std::fs::write(&path, serde_json::to_string(&case).unwrap()).unwrap();
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_ullt"))
        .args(["sweep", path.to_str().unwrap(), "--vary", "j=0,0.43"])
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let json: Value = serde_json::from_slice(&out.stdout).unwrap();
    let points = json["points"].as_array().unwrap();
    assert_eq!(points.len(), 2);
    for (p, j) in points.iter().zip([0.0, 0.43]) {
        let single = Parameter::AdvanceRatio.apply(&case, j).unwrap();
        let (result, error) = ullt::driver::run_case(&single).unwrap();
        assert!(error.is_none());
        for (key, m) in &result.models {
            let ModelResult::Rotor(r) = m else { panic!() };
            let s = &p["models"][key.as_str()];
            let bits = |v: &Value| v.as_f64().unwrap().to_bits();
            assert_eq!(bits(&s["mean_last_rev"]["thrust_n"]), r.mean_last_rev.thrust_n.to_bits(), "{key} T at J {j}");
            assert_eq!(bits(&s["mean_last_rev"]["power_w"]), r.mean_last_rev.power_w.to_bits(), "{key} P at J {j}");
            assert_eq!(bits(&s["coefficients"]["ct_propeller"]), r.coefficients.ct_propeller.to_bits(), "{key} C_T");
            assert_eq!(bits(&s["coefficients"]["cp_propeller"]), r.coefficients.cp_propeller.to_bits(), "{key} C_P");
            assert!((r.coefficients.advance_ratio_j - j).abs() < 1e-12, "J {}", r.coefficients.advance_ratio_j);
        }
    }
}
