//! `ullt sweep`: a point that starts its chain (`driver::sweep::chains`; every point of a
//! sweep of at most 4) and, with `--cold`, every point is the single run of its case, bit
//! for bit (the sweep's JSON against `driver::run_case` of the point's case, in this
//! process; the continued points are `sweep_continuation`'s); a J sweep sets the
//! axial speed to `J n D` (checked against the coefficients' own J, 1e-12); the CSV states
//! each formula and has one row per point and model; bad ranges and parameters are refused
//! naming what was wrong, and a sweep priced over the limit needs --force.

mod common;
use common::*;
use std::process::Command;
use ullt::case::result::ModelResult;
use ullt::case::sweep::{parse_range, Parameter};
use ullt::case::{Case, Model};

fn ullt(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_ullt")).args(args).output().expect("ullt runs")
}

fn temp(name: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("ullt-cli-sweep-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

/// A small bo105-hover (12 sections, 10° steps, 2 revolutions) written to a file.
fn small_case_file(name: &str, models: Vec<Model>) -> (Case, std::path::PathBuf) {
    let mut c = rotor_preset(name);
    c.solver.sections = 12;
    c.solver.azimuth_step_deg = Some(10.0);
    c.solver.revolutions = Some(2.0);
    c.solver.wake_revolutions = Some(2.0);
    c.solver.convergence_tolerance = None;
    c.solver.models = models;
    let case = Case::Rotor(c);
    let path = temp(&format!("{name}.json"));
    std::fs::write(&path, serde_json::to_string(&case).unwrap()).unwrap();
    (case, path)
}

#[test]
fn every_sweep_point_is_its_single_run_bit_for_bit() {
    let (case, path) = small_case_file("bo105-hover", vec![Model::Usll, Model::Bemt]);
    let csv = temp("collective.csv");
    let out =
        ullt(&["sweep", path.to_str().unwrap(), "--vary", "collective_deg=2:6:2", "--csv", csv.to_str().unwrap()]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(stderr.contains("point 3/3") && stderr.contains("left"), "progress with time left: {stderr}");
    let json: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(json["vary"]["parameter"], "collective_deg");
    let points = json["points"].as_array().unwrap();
    assert_eq!(points.len(), 3);
    for (p, value) in points.iter().zip([2.0, 4.0, 6.0]) {
        assert_eq!(p["value"].as_f64(), Some(value));
        let single = Parameter::CollectiveDeg.apply(&case, value).unwrap();
        let (result, error) = ullt::driver::run_case(&single).unwrap();
        assert!(error.is_none());
        for (key, m) in &result.models {
            let ModelResult::Rotor(r) = m else { panic!() };
            let s = &p["models"][key.as_str()];
            let bits = |v: &serde_json::Value| v.as_f64().unwrap().to_bits();
            assert_eq!(bits(&s["mean_last_rev"]["thrust_n"]), r.mean_last_rev.thrust_n.to_bits(), "{key} T at {value}");
            assert_eq!(
                bits(&s["mean_last_rev"]["torque_nm"]),
                r.mean_last_rev.torque_nm.to_bits(),
                "{key} Q at {value}"
            );
            assert_eq!(bits(&s["coefficients"]["ct"]), r.coefficients.ct.to_bits(), "{key} C_T at {value}");
            assert_eq!(bits(&s["coefficients"]["figure_of_merit"]), r.coefficients.figure_of_merit.unwrap().to_bits());
        }
    }
    let text = std::fs::read_to_string(&csv).unwrap();
    assert!(text.lines().any(|l| l.starts_with("# ct = T / (rho A (Omega R)^2)")), "the CSV states C_T's formula");
    let rows: Vec<&str> = text.lines().filter(|l| !l.starts_with('#')).collect();
    assert!(rows[0]
        .starts_with("collective_deg,model,thrust_n,torque_nm,power_w,ct,cq,cp,ct_over_solidity,figure_of_merit"));
    assert_eq!(rows.len(), 1 + 3 * 2, "header + one row per point and model");
    let first: Vec<&str> = rows[1].split(',').collect();
    assert_eq!((first[0].parse::<f64>().unwrap(), first[1]), (2.0, "bemt"));
}

/// `--cold`: six points, each its single run to the bit (the path before chains).
#[test]
fn a_cold_sweep_is_every_point_s_single_run() {
    let (case, path) = small_case_file("bo105-hover", vec![Model::Ll]);
    let out = ullt(&["sweep", path.to_str().unwrap(), "--vary", "collective_deg=2:7:1", "--cold"]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let json: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(json["stats"]["chains"], 0);
    for p in json["points"].as_array().unwrap() {
        let value = p["value"].as_f64().unwrap();
        let (result, _) = ullt::driver::run_case(&Parameter::CollectiveDeg.apply(&case, value).unwrap()).unwrap();
        let ModelResult::Rotor(r) = &result.models["ll"] else { panic!() };
        let t = p["models"]["ll"]["mean_last_rev"]["thrust_n"].as_f64().unwrap();
        assert_eq!(t.to_bits(), r.mean_last_rev.thrust_n.to_bits(), "T at {value}");
    }
}

#[test]
fn an_advance_ratio_sweep_sets_the_axial_speed() {
    let (_, path) = small_case_file("proprotor-axial", vec![Model::Bemt]);
    let out = ullt(&["sweep", path.to_str().unwrap(), "--vary", "j=1,2.5"]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let json: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    for (p, j) in json["points"].as_array().unwrap().iter().zip([1.0, 2.5]) {
        let c = &p["models"]["bemt"]["coefficients"];
        let got = c["advance_ratio_j"].as_f64().unwrap();
        assert!((got - j).abs() < 1e-12 * j, "J {got} vs {j}");
        let eta = c["efficiency"].as_f64().unwrap();
        let by_coefficients = j * c["ct_propeller"].as_f64().unwrap() / c["cp_propeller"].as_f64().unwrap();
        assert!((eta - by_coefficients).abs() < 1e-12 * eta.abs(), "η = J C_T/C_P");
    }
}

#[test]
fn a_harmonic_sweep_reports_the_response_per_point() {
    let (_, path) = small_case_file("bo105-pitch-2p", vec![Model::Ll, Model::Bemt]);
    let out = ullt(&["sweep", path.to_str().unwrap(), "--vary", "pitch[0].per_rev=1,2"]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let json: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    for (p, n) in json["points"].as_array().unwrap().iter().zip([1.0, 2.0]) {
        for m in ["ll", "bemt"] {
            let h = &p["models"][m]["harmonics"][0];
            assert_eq!(h["per_rev"].as_f64(), Some(n));
            assert!(h["thrust_amplitude_n"].as_f64().unwrap() > 0.0);
        }
    }
}

#[test]
fn bad_sweeps_are_refused_with_the_reason() {
    let cases: [(&[&str], &str); 6] = [
        (&["sweep", "bo105-hover", "--vary", "collective_deg=0:12:0"], "step must be nonzero"),
        (&["sweep", "bo105-hover", "--vary", "collective_deg=12:0:1"], "step must be nonzero"),
        (&["sweep", "bo105-hover", "--vary", "camber=0:1:1"], "cannot vary 'camber'"),
        (&["sweep", "bo105-hover", "--vary", "pitch[0].amplitude_deg=1,2"], "0 pitch harmonic"),
        (&["sweep", "bo105-hover", "--vary", "collective_deg=0:90:10"], "collective_deg = 90"),
        (&["sweep", "bo105-hover"], "--vary is required"),
    ];
    for (args, expected) in cases {
        let out = ullt(args);
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains(expected), "{args:?}: {err}");
        assert!(out.stdout.is_empty());
    }
    assert_eq!(parse_range("0:12:1").unwrap().len(), 13);
    assert_eq!(parse_range("0:1:0.1").unwrap().len(), 11, "STOP included to 1e-9 of a step");
    assert!(parse_range("0:1e9:1").unwrap_err().contains("at most 1000"));
}

/// Issue 27: a range's points are the decimals it writes, not sums of a rounded step
/// (`0 + 3 × 0.1` is 0.30000000000000004; the point is 0.3, the double "0.3" reads as), so
/// a sweep's CSV and its point cases show 0.3.
#[test]
fn range_points_are_the_decimals_the_range_writes() {
    let tenths = parse_range("0:1:0.1").unwrap();
    for (k, v) in tenths.iter().enumerate() {
        let written: f64 = format!("{}", k as f64 / 10.0).parse().unwrap();
        assert_eq!(v.to_bits(), written.to_bits(), "point {k}: {v}");
    }
    assert_eq!(tenths[3].to_string(), "0.3");
    assert_eq!(parse_range("0.25:1.05:0.2").unwrap(), vec![0.25, 0.45, 0.65, 0.85, 1.05]);
    assert_eq!(parse_range("-1:1:0.5").unwrap(), vec![-1.0, -0.5, 0.0, 0.5, 1.0]);
    assert_eq!(parse_range("2:8:3").unwrap(), vec![2.0, 5.0, 8.0]);
    // A start with more digits than the step keeps them all.
    assert_eq!(parse_range("0.100000000001:0.3:0.1").unwrap()[1], 0.200000000001);
    // A step no decimal of 12 digits holds keeps a + k h.
    let third = 1.0 / 3.0;
    assert_eq!(parse_range(&format!("0:1:{third}")).unwrap()[2], 2.0 * third);
}

#[test]
fn a_sweep_over_the_limit_needs_force() {
    // 40 points of the full bo105-hover, each about 2 s by the cost model, is under the
    // limit; a free wake at full size is priced in hours per point.
    let mut c = rotor_preset("bo105-hover");
    c.solver.wake = ullt::case::WakeKind::Free;
    let path = temp("free.json");
    std::fs::write(&path, serde_json::to_string(&Case::Rotor(c)).unwrap()).unwrap();
    let out = ullt(&["sweep", path.to_str().unwrap(), "--vary", "collective_deg=2,4"]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("--force") && err.contains("2 points"), "{err}");
}
