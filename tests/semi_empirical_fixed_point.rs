//! A semi-empirical hover wake that reports itself converged is at its fixed point: the
//! `C_T` its last revolution ran on (the last laying, `wake_shape_ct`) is the `C_T` the
//! rotor returned on it (the result's, the last revolution's mean), within the run's
//! convergence tolerance — not only no longer moving.
//!
//! The expectation is the definition of the iteration's fixed point (`wake::model`,
//! `next_laid_ct`: the laid `C_T` at which the rotor's mean `C_T` is the laid one); the
//! tolerance is the case's own, 1e-3. Before the bracket's other end was held to the last
//! three layings (`wake::model::BRACKET_LAYINGS`) and the residual joined the stop
//! (`fixed_point_residual`), these runs stopped "converged" 1.6e-3 (Landgrebe) and 1.3e-3
//! (Kocurek & Tangler) off: the wake's rows keep their shed circulation for the kept wake,
//! the revolution means drift as the old ones leave, and the bisection held on to a laying
//! four to five revolutions old.

mod common;
use common::*;
use ullt::case::{Model, PrescribedShape};

/// Shrunk `bo105-hover`: 20 sections, 10° steps, 8 wake revolutions, the presets' 1e-3
/// convergence tolerance and 30-revolution cap, LL.
fn converged_gap(shape: &str) -> (f64, f64, f64) {
    let mut case = rotor_preset("bo105-hover");
    case.solver.sections = 20;
    case.solver.azimuth_step_deg = Some(10.0);
    case.solver.wake_revolutions = Some(8.0);
    case.solver.prescribed_wake = Some(PrescribedShape::new(shape));
    let tolerance = case.solver.convergence_tolerance.expect("the preset has a tolerance");
    let r = run_rotor(&case, Model::Ll);
    assert!(r.convergence.converged, "{shape}: not converged in {} revolutions", r.convergence.revolutions_run);
    let cts = r.wake_shape_ct.as_deref().expect("a semi-empirical run reports its layings");
    let revolutions = r.convergence.revolutions_run as usize;
    // Layings: the start estimate, then one per revolution closed (the last one for the
    // revolution that did not run): the last revolution ran on laying `revolutions − 1`.
    assert_eq!(cts.len(), revolutions + 1);
    let laid = cts[revolutions - 1];
    ((laid - r.coefficients.ct).abs() / r.coefficients.ct, tolerance, r.convergence.revolutions_run)
}

#[test]
fn a_converged_landgrebe_shape_is_at_its_fixed_point() {
    let (gap, tolerance, revolutions) = converged_gap("landgrebe");
    println!("Landgrebe: last laying vs the result's C_T {gap:.1e} after {revolutions} revolutions");
    assert!(gap < tolerance, "last laying {gap:e} off the result's C_T");
}

#[test]
fn a_converged_kocurek_tangler_shape_is_at_its_fixed_point() {
    let (gap, tolerance, revolutions) = converged_gap("kocurek-tangler");
    println!("Kocurek-Tangler: last laying vs the result's C_T {gap:.1e} after {revolutions} revolutions");
    assert!(gap < tolerance, "last laying {gap:e} off the result's C_T");
}

/// An untwisted 3-bladed rotor of aspect ratio 8 at 4° (12 sections, 10° steps, 8 wake
/// revolutions, LL, Landgrebe's shape): the rotor's mean `C_T` falls steeply across the
/// laid `C_T` there (the previous tip vortex about a tenth of a chord under the next
/// blade), and the march's layings wander without settling (from 0.00215 to 0.00477
/// over the last eight). Until the split between tip vortex and sheet lay between two
/// sections (`SemiEmpiricalShape::share`) this test took `tests/hover_wake_grid.rs`'s
/// 5-bladed rotor of aspect ratio 5 at 12°, whose march wandered between 0.0073 and
/// 0.0155; with the split shared its march converges in 11 revolutions at 0.015312, the
/// fixed point the direct solve finds (0.0153125).
fn wandering_rotor(revolutions: f64) -> ullt::case::Case {
    let mut c = rotor_preset("bo105-hover");
    let r = c.rotor.radius_m;
    c.rotor.blades = 3;
    c.rotor.chord_m = Some(r / 8.0);
    c.rotor.twist_deg_per_m = Some(0.0);
    c.operation.collective_deg = Some(4.0);
    c.solver.models = vec![Model::Ll];
    c.solver.sections = 12;
    c.solver.azimuth_step_deg = Some(10.0);
    c.solver.wake_revolutions = Some(8.0);
    c.solver.revolutions = Some(revolutions);
    c.solver.convergence_tolerance = Some(1e-3);
    c.solver.prescribed_wake = Some(PrescribedShape::new("landgrebe"));
    ullt::case::Case::Rotor(c)
}

#[test]
fn a_march_that_finds_no_fixed_point_stops_at_the_cap_naming_it() {
    // Before the stop looked at the residual, the 5-bladed rotor this test took then
    // "converged" in 15 revolutions on a laying of 0.00734 where it returned 0.0155. The stop names the spread of the layings and the passage. The
    // march from the estimate (`Simulation::new_estimated`): its iteration wanders.
    let case = wandering_rotor(30.0);
    let mut sim = ullt::driver::Simulation::new_estimated(&case, Model::Ll).unwrap();
    let e = sim.run().expect_err("no fixed point: the run stops");
    println!("{e}");
    assert_eq!(e.step, 30 * 36, "at the cap");
    assert!(e.message.contains("left its range"), "{e}");
    assert!(e.message.contains("found no fixed point in 30 revolutions"), "{e}");
    assert!(e.message.contains("closer than a lifting line resolves"), "{e}");
    // A run cut shorter than `VERDICT_REVOLUTIONS` ends unconverged, as asked.
    let short = wandering_rotor((ullt::driver::VERDICT_REVOLUTIONS - 1) as f64);
    let mut sim = ullt::driver::Simulation::new_estimated(&short, Model::Ll).unwrap();
    sim.run().expect("a short run ends without a verdict");
    let ullt::case::result::ModelResult::Rotor(r) = sim.result() else { panic!("a rotor result") };
    assert!(!r.convergence.converged);
}

#[test]
fn the_same_rotor_solved_at_its_steady_state_has_a_fixed_point() {
    // The march's layings wander (C_T 0.00215 to 0.00477) because each revolution
    // keeps rows shed on older layings; solved directly (`driver::steady`: every laying
    // exact, a secant on one variable) the same rotor has a fixed point, the laying its
    // rotor returns within 1e-6 (0.0029432), with the previous tip vortex 0.15 chords
    // from the blade, which the result reports (`closest_vortex_pass`) as closer than a
    // lifting line resolves.
    let case = wandering_rotor(30.0);
    let mut sim = ullt::driver::Simulation::new(&case, Model::Ll).unwrap();
    sim.run().expect("the run ends");
    let ullt::case::result::ModelResult::Rotor(r) = sim.result() else { panic!("a rotor result") };
    let cts = r.wake_shape_ct.as_deref().expect("a semi-empirical run reports its layings");
    let laid = cts[r.convergence.revolutions_run as usize - 1];
    let gap = (laid - r.coefficients.ct).abs() / r.coefficients.ct;
    let pass = r.closest_vortex_pass.as_ref().expect("a multi-bladed rotor reports its closest pass");
    println!(
        "laid {laid:.6e}, returned {:.6e}, gap {gap:.1e}, pass {:.3} chords",
        r.coefficients.ct, pass.distance_chords
    );
    assert!(r.convergence.converged);
    assert!(gap < 1e-6, "laid {laid} against {}", r.coefficients.ct);
    assert!(pass.distance_chords < 0.5);
}
