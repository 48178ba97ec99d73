//! Landgrebe's generalized hover wake (`solver.prescribed_wake: "landgrebe"`,
//! `wake::model::SemiEmpiricalShape::landgrebe`):
//!
//! * its coefficients against the formulas (Landgrebe, JAHS 17(4) 1972, as summarized by
//!   Leishman's *Principles of Helicopter Aerodynamics* and Ramasamy, Gold & Bhagwat 2010;
//!   the sheet's κ₁, κ₂ from one open source), written out here a second time: 1e-15;
//! * the rows a Landgrebe `PrescribedWake` lays (`advance`): tip-vortex radius and depth and
//!   the inboard sheet's depth at several wake ages against the formulas, 1e-12 m; the
//!   azimuth the helix's (the wake turns with the rotor, one step per row);
//! * the iteration with the rotor's own `C_T`: on a shrunk `bo105-hover` the `C_T` the shape
//!   was laid with settles (< 0.5% from one revolution to the next at the end), and the
//!   last laying's `C_T` is the last revolution's mean `C_T` of the result (same
//!   definition; within the 1e-3 convergence tolerance, the iteration's bracket may hold it);
//! * an untwisted rotor (Knight & Hefner's) gets a tip vortex inboard of the tip (the split
//!   at the BEMT loading's peak) and an induced power factor of at least 1;
//! * `ullt run --tip-vortex` (`driver::run_case_tip_vortex`) reads the laid tip depth back
//!   (1e-3 R; see the test);
//! * validation: a Landgrebe shape on a free wake or on a wing is refused, naming the field.
//!
//! The kernels-vs-direct check of the shape is in `solver_kernels_equal_direct`.

mod common;
use common::*;
use glam::DVec3;
use std::f64::consts::PI;
use ullt::case::validate::parse_case;
use ullt::case::{Case, Model, PrescribedShape, WakeKind};
use ullt::wake::model::{SemiEmpirical, SemiEmpiricalShape, WakeModel, WakeShape};

#[test]
fn coefficients_are_the_formulas() {
    let (ct, sigma, tw) = (0.005, 0.08, -8.0);
    let l = SemiEmpiricalShape::landgrebe(ct, sigma, tw, 4, 2.0, DVec3::Z, 20);
    let r = (ct / 2.0f64).sqrt();
    let close = |a: f64, b: f64| (a - b).abs() <= 1e-15 * b.abs().max(1.0);
    assert!(close(l.a, 0.78));
    assert!(close(l.lambda, 0.145 + 27.0 * 0.005));
    assert!(close(l.k1, -0.25 * (0.0625 - 0.008)));
    assert!(close(l.k2, -(1.41 - 0.1128) * r));
    assert!(close(l.kappa1, -2.2 * r));
    assert!(close(l.kappa2, -2.7 * r));
    // Two rates, continuous at the first blade passage 2π/N_b = π/2.
    let p = 0.5 * PI;
    assert!(close(l.tip_depth(0.3), l.k1 * 0.3));
    assert!(close(l.tip_depth(p + 1.0), l.k1 * p + l.k2 * 1.0));
    assert!(close(l.sheet_depth(p + 1.0, 0.5), 0.5 * (l.kappa1 * p + l.kappa2 * 1.0)));
    assert!(close(l.contraction(0.0), 1.0));
    assert!(close(l.contraction(2.0), 0.78 + 0.22 * (-(0.28f64) * 2.0).exp()));
    // A negative thrust is taken as none (no NaN from √C_T).
    let z = SemiEmpiricalShape::landgrebe(-1e-3, sigma, 0.0, 4, 2.0, DVec3::Z, 20);
    assert_eq!((z.k1, z.k2, z.kappa1), (0.0, 0.0, 0.0));
}

#[test]
fn laid_rows_follow_the_formulas() {
    // The shared rotor (`common::LaidWake`), climbing at 3 m/s.
    let laid = LaidWake::new(SemiEmpirical::Landgrebe, 3.0);
    let ct = laid.ct_start;
    assert!((laid.wake.shape_thrust_coefficients()[0] - ct).abs() < 1e-15);
    let WakeShape::SemiEmpirical(l) = laid.wake.rigid().unwrap().shape else { panic!("a semi-empirical shape") };
    assert_eq!(l.tip_from, 4);
    let expected = SemiEmpiricalShape::landgrebe(ct, 0.077, -8.0, 4, laid.radius, DVec3::Z, 4);
    assert_eq!(l, expected);
    let e = expected;
    let worst = laid.worst_gap(e.a, e.lambda, [e.k1, e.k2], [e.kappa1, e.kappa2], 1e-12);
    assert!(worst < 1e-12, "laid rows differ from the formulas by {worst:e} m");
    println!("Landgrebe rows vs formulas: largest gap {worst:.1e} m");
}

fn small_landgrebe() -> Case {
    small_shaped_hover("landgrebe")
}

#[test]
fn the_shape_iterates_to_the_rotors_own_thrust() {
    let Case::Rotor(case) = small_landgrebe() else { unreachable!() };
    let r = run_rotor(&case, Model::Usll);
    let cts = r.wake_shape_ct.as_deref().expect("a Landgrebe run reports its C_T");
    // The start estimate and one laying per revolution.
    assert_eq!(cts.len(), 41);
    let n = cts.len();
    let last_change = (cts[n - 1] - cts[n - 2]).abs() / cts[n - 1];
    println!(
        "C_T laid: start {:.5}, rev 1 {:.5}, rev 10 {:.5}, rev 40 {:.5}; last change {:.2e}",
        cts[0],
        cts[1],
        cts[10],
        cts[n - 1],
        last_change
    );
    assert!(last_change < 5e-3, "C_T still moves {last_change:e} per revolution");
    // At the fixed point the last laying is the last revolution's mean C_T (the result's),
    // within the presets' convergence tolerance (where the iteration's bracket held the
    // laying, `wake::model::next_laid_ct`, not to rounding).
    let gap = (cts[n - 1] - r.coefficients.ct).abs() / r.coefficients.ct;
    println!("last laying vs the result's C_T: {gap:.1e}");
    assert!(gap < 1e-3, "last laying vs result C_T: {gap:e}");
    // The helix run carries no shape C_T.
    let mut helix = case.clone();
    helix.solver.prescribed_wake = None;
    helix.solver.revolutions = Some(2.0);
    assert!(run_rotor(&helix, Model::Usll).wake_shape_ct.is_none());
}

#[test]
fn a_landgrebe_shape_off_a_rotors_prescribed_wake_is_refused() {
    let mut rotor = rotor_preset("bo105-hover");
    rotor.solver.prescribed_wake = Some(PrescribedShape::new("landgrebe"));
    rotor.solver.wake = WakeKind::Free;
    let errors = parse_case(&serde_json::to_string(&Case::Rotor(rotor)).unwrap()).expect_err("refused");
    assert!(
        errors
            .iter()
            .any(|e| e.field == "solver.prescribed_wake" && e.value == "\"landgrebe\"" && e.message.contains("free")),
        "{errors:?}"
    );
    let mut wing = wing_preset("wing-elliptic");
    wing.solver.prescribed_wake = Some(PrescribedShape::new("helix"));
    let errors = parse_case(&serde_json::to_string(&Case::Wing(wing)).unwrap()).expect_err("refused");
    assert!(
        errors.iter().any(|e| e.field == "solver.prescribed_wake" && e.message.contains("rotor setting")),
        "{errors:?}"
    );
    // An unknown shape name is refused by validation, naming the field and the names.
    let json = serde_json::to_string(&Case::Rotor(rotor_preset("bo105-hover")))
        .unwrap()
        .replace("\"wake\":\"prescribed\"", "\"wake\":\"prescribed\",\"prescribed_wake\":\"kocurek\"");
    let errors = parse_case(&json).expect_err("refused");
    let text = errors.iter().map(|e| e.to_string()).collect::<Vec<_>>().join("\n");
    assert!(text.contains("prescribed_wake") && text.contains("landgrebe"), "{text}");
}

#[test]
fn the_tip_vortex_output_reads_the_laid_shape() {
    // `ullt run --tip-vortex` (driver::run_case_tip_vortex) on a Landgrebe hover run: the
    // tip side of every row of the newest revolution lies at Landgrebe's tip depth for the
    // C_T the last revolution was laid with (hover: the trailing edge is flat), and its
    // radius within the contraction of the outermost and innermost tip-side nodes.
    let Case::Rotor(mut case) = small_landgrebe() else { unreachable!() };
    case.solver.revolutions = Some(4.0);
    case.solver.models = vec![Model::Usll];
    let (result, error, tips) = ullt::driver::run_case_tip_vortex(&Case::Rotor(case.clone())).unwrap();
    assert!(error.is_none());
    let ullt::case::result::ModelResult::Rotor(r) = &result.models["usll"] else { panic!("a rotor result") };
    let cts = r.wake_shape_ct.as_deref().unwrap();
    let ct = cts[cts.len() - 2];
    let rotor = ullt::driver::setup::rotor(&case).unwrap();
    let lr = ullt::driver::setup::landgrebe_rotor(&case, &rotor);
    let l = SemiEmpiricalShape::landgrebe(ct, lr.solidity, lr.twist_deg, 4, 2.0, DVec3::Z, 0);
    let (m, rows) = &tips[0];
    assert_eq!(*m, Model::Usll);
    let mut worst: f64 = 0.0;
    for &[psi, rr, z] in &rows[..36] {
        worst = worst.max((z - l.tip_depth(psi)).abs());
        let f = l.contraction(psi);
        // (the trailing edge sits 0.75 c behind the radial line: r slightly over r₀)
        assert!(rr <= f * 1.002 && rr >= 0.8 * f, "psi {psi}: r/R {rr} vs contraction {f}");
    }
    println!("tip-vortex output vs Landgrebe's tip depth: {worst:.1e} (z/R)");
    // Not to rounding: the output takes each row's own peak section, the shape the peak of
    // the row shed at the revolution's end; where the peak is flat the two differ by one
    // section and one sheet node (0.1 R deeper at 90°) enters with the tiny trailed strength
    // beside the peak (measured 1.7e-4 R). The helix would be 0.07 R deeper at 90°.
    assert!(worst < 1e-3, "tip-vortex depth differs from the laid shape by {worst:e} R");
}

#[test]
fn an_untwisted_rotor_gets_a_tip_vortex_and_no_less_than_ideal_induced_power() {
    // Knight & Hefner's untwisted 4-bladed rotor (the `knight-hefner-4b` preset, 8°),
    // shrunk (12 sections, 10°, 8 wake revolutions), without profile drag, so that C_P is
    // the induced power alone. Momentum theory's ideal rotor (Leishman, *Principles*, §3.3)
    // needs C_P = C_T^{3/2}/√2 at the least: the induced power factor κ = √2 C_P/C_T^{3/2}
    // of a wake that carries the blades' vorticity where the flow puts it is at least 1
    // (the helix gives 1.2–1.3 on these rotors; README, *Hover wakes on public rotor tests*).
    //
    // The split between tip vortex and sheet is the peak of the rotor's BEMT loading: inboard
    // of the tip, where the BEMT circulation (Prandtl's tip loss) falls to zero. Before, the
    // split was the peak of a uniform-inflow start estimate, which on an untwisted blade
    // is the last section: the tip vortex carried the tip section's circulation only, the
    // falling flank's tip-signed vorticity rode the fast inboard sheet, and κ was 0.75
    // here (C_T 0.00710), 0.66 on the full-size 2-bladed rotor.
    let mut case = rotor_preset("knight-hefner-4b");
    case.solver.models = vec![Model::Ll];
    case.solver.prescribed_wake = Some(PrescribedShape::new("landgrebe"));
    case.solver.sections = 12;
    case.solver.azimuth_step_deg = Some(10.0);
    case.solver.wake_revolutions = Some(8.0);
    let ullt::case::Airfoil::Linear { drag, .. } = &mut case.rotor.airfoil else { panic!("a linear airfoil") };
    *drag = ullt::case::Drag::Polynomial { cd0: 0.0, cd1_per_rad: 0.0, cd2_per_rad2: 0.0 };
    let rotor = ullt::driver::setup::rotor(&case).unwrap();
    let split = ullt::driver::setup::landgrebe_rotor(&case, &rotor).peak_section;
    let bemt = ullt::rotor::bemt::rotor_loads(&rotor, 0.0, Default::default()).unwrap();
    let gamma: Vec<f64> = bemt.sections.iter().map(|s| s.lift / (rotor.rho * s.speed)).collect();
    println!("split at section {split} of {} (r/R {:.3})", gamma.len(), rotor.r[split] / rotor.radius);
    assert!(split + 2 < gamma.len(), "split {split}: the tip vortex would carry the last section's circulation only");
    assert!(gamma.iter().all(|&g| g <= gamma[split]), "the split is BEMT's peak");
    let r = run_rotor(&case, Model::Ll);
    assert!(r.convergence.converged, "{:?}", r.convergence);
    let (ct, cp) = (r.coefficients.ct, r.coefficients.cp);
    let kappa = std::f64::consts::SQRT_2 * cp / ct.powf(1.5);
    println!("Landgrebe, LL: C_T {ct:.5}, C_P {cp:.6}, kappa {kappa:.3}");
    // 1 the ideal; 1.6 well over any hover rotor's (Leishman quotes 1.1–1.3).
    assert!((1.0..1.6).contains(&kappa), "induced power factor {kappa}");
}
