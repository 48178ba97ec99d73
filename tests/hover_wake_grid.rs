//! The semi-empirical hover wakes (Landgrebe's, Kocurek & Tangler's) over a grid of
//! rotors: 2 and 5 blades, aspect ratio `R/c` 5 and 20, linear twist 0 and −12° (over the
//! radius), collective 2 and 12° at 0.75 R, and the grid's centre (3 blades, 12, −6°, 7°);
//! shrunk resolution (12 sections, 10° steps, 8 wake revolutions), LL. Every run either
//! converges (the presets' 1e-3 on the mean thrust and on the laid `C_T`'s distance to its
//! fixed point) to a positive thrust within 30 revolutions, or stops with the error that
//! names the formulas' range (`SemiEmpirical::check`): never a run that ends on the
//! revolution cap, a NaN or a negative thrust. The split between tip vortex and sheet is
//! held at the peak of the rotor's BEMT loading, so the iteration cannot feed on the blade-vortex
//! interaction (it did: a negative `C_T` on an untwisted two-bladed rotor at 5°).
//!
//! Also: the closest pass of another blade's tip vortex (`closest_vortex_pass`) on
//! `bo105-hover` shrunk, Landgrebe's against the helix.

mod common;
use common::*;
use ullt::case::validate::validate;
use ullt::case::{Case, Model, PrescribedShape};
use ullt::driver::Simulation;

fn grid_case(shape: &str, blades: u32, aspect: f64, twist_deg: f64, collective_deg: f64) -> Case {
    let mut c = rotor_preset("bo105-hover");
    let r = c.rotor.radius_m;
    c.rotor.blades = blades;
    c.rotor.chord_m = Some(r / aspect);
    c.rotor.twist_deg_per_m = Some(twist_deg / r);
    c.rotor.twist_zero_station_m = Some(0.75 * r);
    c.operation.collective_deg = Some(collective_deg);
    c.solver.models = vec![Model::Ll];
    c.solver.sections = 12;
    c.solver.azimuth_step_deg = Some(10.0);
    c.solver.wake_revolutions = Some(8.0);
    c.solver.revolutions = Some(30.0);
    c.solver.convergence_tolerance = Some(1e-3);
    c.solver.prescribed_wake = Some(PrescribedShape::new(shape));
    Case::Rotor(c)
}

#[test]
fn every_semi_empirical_run_converges_or_names_the_range() {
    let mut rotors = Vec::new();
    for blades in [2, 5] {
        for aspect in [5.0, 20.0] {
            for twist in [0.0, -12.0] {
                for collective in [2.0, 12.0] {
                    rotors.push((blades, aspect, twist, collective));
                }
            }
        }
    }
    rotors.push((3, 12.0, -6.0, 7.0));
    let mut worst_revs: f64 = 0.0;
    for shape in ["landgrebe", "kocurek-tangler"] {
        for &(blades, aspect, twist, collective) in &rotors {
            let case = grid_case(shape, blades, aspect, twist, collective);
            validate(&case).expect("a valid case");
            let mut sim = Simulation::new(&case, Model::Ll).unwrap();
            let outcome = sim.run();
            let ullt::case::result::ModelResult::Rotor(r) = sim.result() else { panic!("a rotor result") };
            let what = format!("{shape}, {blades} blades, R/c {aspect}, twist {twist}°, collective {collective}°");
            match outcome {
                Err(e) => {
                    println!("{what}: stopped: {e}");
                    assert!(e.message.contains("left its range"), "{what}: {e}");
                }
                Ok(()) => {
                    let c = &r.convergence;
                    println!("{what}: C_T {:.5} in {} revolutions", r.coefficients.ct, c.revolutions_run);
                    assert!(c.converged, "{what}: not converged in {} revolutions ({:?})", c.revolutions_run, c);
                    assert!(
                        r.coefficients.ct > 0.0 && r.coefficients.ct.is_finite(),
                        "{what}: C_T {}",
                        r.coefficients.ct
                    );
                    worst_revs = worst_revs.max(c.revolutions_run);
                }
            }
        }
    }
    println!("most revolutions to converge: {worst_revs}");
}

#[test]
fn the_closest_vortex_pass_is_reported() {
    // Shrunk bo105-hover (12 sections, 10°): the next blade's tip vortex passes under the
    // lifting line one blade passage after it left its tip, 2π/N_b = 90° of wake age
    // (within a step), at about the contracted radius; Landgrebe's slow first-passage
    // descent (k₁ = −0.25(C_T/σ + 0.001 θ_tw)) brings it nearer than the helix's momentum
    // descent does (full size: 0.33 against 1.09 chords).
    let Case::Rotor(mut helix) = small_shaped_hover("helix") else { unreachable!() };
    helix.solver.revolutions = Some(12.0);
    helix.solver.convergence_tolerance = Some(1e-3);
    let mut landgrebe = helix.clone();
    landgrebe.solver.prescribed_wake = Some(PrescribedShape::new("landgrebe"));
    let pass = |c: &ullt::case::RotorCase, m| *run_rotor(c, m).closest_vortex_pass.expect("a pass on a lifting line");
    let (h, l) = (pass(&helix, Model::Usll), pass(&landgrebe, Model::Usll));
    println!("closest pass: helix {h:?}\n              landgrebe {l:?}");
    assert!(l.distance_m < h.distance_m, "Landgrebe {} m vs helix {} m", l.distance_m, h.distance_m);
    for p in [&h, &l] {
        assert!((p.wake_age_deg - 90.0).abs() <= 10.0, "wake age {}", p.wake_age_deg);
        assert_eq!(p.blade, 1, "the next blade's vortex");
        assert!((p.distance_chords - p.distance_m / 0.121).abs() < 1e-12);
    }
    // Landgrebe's tip vortex at 90°: r/R = A + (1 − A) e^{−Λ π/2} of the C_T laid; the
    // nearest section's centre within a section's width (0.125 m at 12 sections) of it.
    let rl = run_rotor(&landgrebe, Model::Usll);
    let ct = *rl.wake_shape_ct.as_deref().unwrap().last().unwrap();
    let f = 0.78 + 0.22 * (-(0.145 + 27.0 * ct) * std::f64::consts::FRAC_PI_2).exp();
    assert!((l.r_m - 2.0 * f).abs() < 0.125, "pass at r = {} m, vortex at {} m", l.r_m, 2.0 * f);
    // BEMT has no lattice: no pass.
    assert!(run_rotor(&helix, Model::Bemt).closest_vortex_pass.is_none());
}
