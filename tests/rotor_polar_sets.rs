//! Polars by Reynolds number (issue 26 item 2): every section of a rotor takes the polar at
//! its own Reynolds number `Re = ρ V c / μ` (V = √((Ωr)² + V∞²)), linear in Re between the
//! two polars of the set that bracket it (checked against a hand computation from the
//! shipped files' rows, 1e-12); the spanwise results carry each section's Re; a set of
//! one polar runs bit for bit as that polar given as a table (USLL, LL, BEMT); the set's
//! fields are validated with field, value and range; a case without a viscosity reads as
//! ISA sea level.

mod common;
use common::*;
use ullt::case::polar_file::parse_polar;
use ullt::case::polars::shipped_polar_set;
use ullt::case::presets::APC_POLAR_SET;
use ullt::case::{validate, Airfoil, Case, Model, PolarSource, ReynoldsPolar, RotorCase, ISA_SEA_LEVEL_VISCOSITY_PA_S};
use ullt::driver::setup;

/// The preset shrunk to a quick run (8 sections, 15° steps, 2 revolutions).
fn quick(mut c: RotorCase) -> RotorCase {
    c.solver.sections = 8;
    c.solver.azimuth_step_deg = Some(15.0);
    c.solver.revolutions = Some(2.0);
    c.solver.wake_revolutions = Some(1.0);
    c.solver.convergence_tolerance = None;
    c
}

#[test]
fn each_section_takes_the_polar_at_its_reynolds_number() {
    let c = rotor_preset("apc-10x7sf");
    let rotor = setup::rotor(&c).unwrap();
    let op = &c.operation;
    let omega = op.rpm * std::f64::consts::PI / 30.0;
    // The set's files, read here: (Re, rows) sorted by Re.
    let set = shipped_polar_set(APC_POLAR_SET).unwrap();
    let mut files: Vec<(f64, Vec<[f64; 3]>)> = set
        .files
        .iter()
        .map(|(_, text)| {
            let p = parse_polar(text).unwrap();
            (p.reynolds.unwrap(), p.polar_alpha_deg_cl_cd)
        })
        .collect();
    files.sort_by(|a, b| a.0.total_cmp(&b.0));
    assert_eq!(files.len(), 10);
    let mut bracketed = 0;
    for j in 0..rotor.r.len() {
        let v = (omega * rotor.r[j]).hypot(op.axial_speed_m_s);
        let re = op.air_density_kg_m3 * v * rotor.chord[j] / ISA_SEA_LEVEL_VISCOSITY_PA_S;
        assert!((rotor.reynolds[j] - re).abs() <= 1e-12 * re, "section {j}: Re {} vs {re}", rotor.reynolds[j]);
        let polar = rotor.section_airfoils[j].polar().expect("each section a plain polar");
        // By hand at α = 4° (a row of every file): c_l = (1 − w) c_l,lo + w c_l,hi.
        let at4 = |rows: &[[f64; 3]]| rows.iter().find(|r| r[0] == 4.0).map(|r| (r[1], r[2])).unwrap();
        let k = files.iter().position(|f| f.0 >= re);
        let (cl, cd) = match k {
            Some(0) => at4(&files[0].1),
            None => at4(&files[files.len() - 1].1),
            Some(k) => {
                bracketed += 1;
                let w = (re - files[k - 1].0) / (files[k].0 - files[k - 1].0);
                let (lo, hi) = (at4(&files[k - 1].1), at4(&files[k].1));
                ((1.0 - w) * lo.0 + w * hi.0, (1.0 - w) * lo.1 + w * hi.1)
            }
        };
        let a = 4f64.to_radians();
        assert!((polar.cl(a) - cl).abs() < 1e-12 && (polar.cd(a) - cd).abs() < 1e-12, "section {j} at Re {re:.0}");
        assert_eq!(rotor.section_airfoils[j].zero_lift_angle(), polar.zero_lift_angle().unwrap());
    }
    assert!(bracketed >= 10, "most sections lie between two polars of the set ({bracketed})");
    // The results carry the same numbers.
    let r = run_rotor(&quick(c.clone()), Model::Bemt);
    let quick_rotor = setup::rotor(&quick(c)).unwrap();
    assert_eq!(r.span_mean_last_rev.unwrap().reynolds_number, quick_rotor.reynolds);
}

#[test]
fn a_set_of_one_polar_is_that_polar() {
    let rows = parse_polar(shipped_polar_set(APC_POLAR_SET).unwrap().files[4].1).unwrap().polar_alpha_deg_cl_cd;
    let mut table = quick(rotor_preset("apc-10x7sf"));
    table.rotor.airfoil = Airfoil::Polar { lift_slope_per_rad: 6.2, polar: PolarSource::Table(rows.clone()) };
    let mut set = table.clone();
    set.rotor.airfoil = Airfoil::Polar {
        lift_slope_per_rad: 6.2,
        polar: PolarSource::ByReynolds(vec![ReynoldsPolar { reynolds: 1e5, mach: 0.0, polar_alpha_deg_cl_cd: rows }]),
    };
    for m in [Model::Usll, Model::Ll, Model::Bemt] {
        let (a, b) = (run_rotor(&table, m), run_rotor(&set, m));
        assert_eq!(a.thrust_n, b.thrust_n, "{m:?}");
        assert_eq!(a.torque_nm, b.torque_nm, "{m:?}");
    }
}

#[test]
fn polar_set_fields_are_validated() {
    let base = rotor_preset("apc-10x7sf");
    let rows = parse_polar(shipped_polar_set(APC_POLAR_SET).unwrap().files[4].1).unwrap().polar_alpha_deg_cl_cd;
    let p = |reynolds: f64, mach: f64| ReynoldsPolar { reynolds, mach, polar_alpha_deg_cl_cd: rows.clone() };
    let errors = |set: Vec<ReynoldsPolar>, compressibility: bool| {
        let mut c = base.clone();
        c.rotor.airfoil = Airfoil::Polar { lift_slope_per_rad: 6.2, polar: PolarSource::ByReynolds(set) };
        c.solver.compressibility = compressibility;
        format!("{:?}", validate::validate(&Case::Rotor(c)).err().unwrap_or_default())
    };
    assert_eq!(errors(vec![p(1e5, 0.0), p(2e5, 0.0)], true), "[]");
    let e = errors(vec![p(1e5, 0.0), p(1e5, 0.0)], true);
    assert!(
        e.contains("polars_by_reynolds[1].reynolds") && e.contains("polars 0 and 1 are both at Re = 100000"),
        "{e}"
    );
    let e = errors(vec![p(10.0, 0.0)], true);
    assert!(e.contains("polars_by_reynolds[0].reynolds") && e.contains("[1000, 1000000000]"), "{e}");
    let e = errors(vec![p(1e5, 0.3)], true);
    assert!(e.contains("polars_by_reynolds[0].mach") && e.contains("holds compressibility already"), "{e}");
    assert_eq!(errors(vec![p(1e5, 0.3)], false), "[]");
    let e = errors(vec![], true);
    assert!(e.contains("rotor.airfoil.polars_by_reynolds") && e.contains("give 1 to 40 polars"), "{e}");
    let mut bad = rows.clone();
    bad[3][2] = -1.0;
    let e = errors(vec![ReynoldsPolar { reynolds: 1e5, mach: 0.0, polar_alpha_deg_cl_cd: bad }], true);
    assert!(e.contains("polars_by_reynolds[0].polar_alpha_deg_cl_cd[3][2]"), "{e}");
    // A polar set by name and a table beside it cannot be read; nor a bad viscosity.
    let mut v = serde_json::to_value(Case::Rotor(base.clone())).unwrap();
    v["rotor"]["airfoil"]["polars_by_reynolds"] = serde_json::json!([{"reynolds": 1e5, "polar_alpha_deg_cl_cd": rows}]);
    let e = format!("{:?}", validate::parse_case(&v.to_string()).unwrap_err());
    assert!(e.contains("polars_by_reynolds") && e.contains("give one polar source"), "{e}");
    let mut v = serde_json::to_value(Case::Rotor(base)).unwrap();
    v["operation"]["dynamic_viscosity_pa_s"] = serde_json::json!(1.0);
    let e = format!("{:?}", validate::parse_case(&v.to_string()).unwrap_err());
    assert!(e.contains("operation.dynamic_viscosity_pa_s") && e.contains("Pa s"), "{e}");
}

#[test]
fn the_viscosity_sets_the_reynolds_number() {
    let mut c = rotor_preset("apc-10x7sf");
    let isa = setup::rotor(&c).unwrap().reynolds;
    c.operation.dynamic_viscosity_pa_s = Some(2.0 * ISA_SEA_LEVEL_VISCOSITY_PA_S);
    let half = setup::rotor(&c).unwrap().reynolds;
    for (a, b) in isa.iter().zip(&half) {
        assert!((a - 2.0 * b).abs() <= 1e-12 * a, "{a} vs 2 × {b}");
    }
    // Absent, it is written nowhere: old cases read and write back unchanged.
    let text = serde_json::to_string(&Case::Rotor(rotor_preset("bo105-hover"))).unwrap();
    assert!(!text.contains("dynamic_viscosity_pa_s") && !text.contains("polars_by_reynolds"));
}

/// Regression (issue 26): USLL's circulation on deep-stalled sections (past the polar's
/// table, held flat) fell into a spanwise and step-to-step sawtooth when it was scaled by
/// the secant ratio at Theodorsen's `α_E` instead of its own `G`: the 4.2x4 at its preset
/// point gave a power of 0.89 W against LL's 6.35 W (an efficiency above 1). In steady flow
/// the two lifting lines solve the same static polar: USLL must give LL's thrust and power
/// (0.5%; they agree to 0.1% with the fix), and its thrust must not alternate from step to
/// step (the last 8 steps within 0.5% of their mean; the sawtooth swung them by 4%).
#[test]
fn usll_on_deep_stalled_sections_gives_lls_steady_loads() {
    let mut c = rotor_preset("apc-4.2x4");
    c.solver.revolutions = Some(4.0);
    c.solver.convergence_tolerance = None;
    let (usll, ll) = (run_rotor(&c, Model::Usll), run_rotor(&c, Model::Ll));
    let (u, l) = (&usll.mean_last_rev, &ll.mean_last_rev);
    println!(
        "apc-4.2x4: USLL T {:.4} N, P {:.4} W; LL T {:.4} N, P {:.4} W",
        u.thrust_n, u.power_w, l.thrust_n, l.power_w
    );
    assert!((u.thrust_n - l.thrust_n).abs() <= 5e-3 * l.thrust_n, "thrust: USLL {} vs LL {}", u.thrust_n, l.thrust_n);
    assert!((u.power_w - l.power_w).abs() <= 5e-3 * l.power_w, "power: USLL {} vs LL {}", u.power_w, l.power_w);
    let last = &usll.thrust_n[usll.thrust_n.len() - 8..];
    let mean = last.iter().sum::<f64>() / 8.0;
    assert!(last.iter().all(|t| (t - mean).abs() <= 5e-3 * mean), "USLL thrust alternates: {last:?}");
}
