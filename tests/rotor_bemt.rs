//! Blade-element momentum theory (`rotor::bemt`) against momentum theory and the classical
//! closed forms for an ideally twisted rotor (Leishman, *Principles of Helicopter
//! Aerodynamics*, 2nd ed., §3.3.4 and §3.4.2).
//!
//! The ideal twist `θ(r) = θ_tip R / r` gives, with small angles, no losses, no swirl and no
//! drag, a uniform inflow `λ = λ_c/2 − σa/16 + √((σa/16 − λ_c/2)² + σa θ_tip/8)` (hover:
//! `λ = (σa/16)(√(1 + 32θ_tip/(σa)) − 1)`, Leishman eq. 3.60 with θ = θ_tip/r̄), and
//! `C_T = 2λ(λ − λ_c)(1 − r̄₀²) = (σa/4)(θ_tip − λ)(1 − r̄₀²)` over the blade from the root
//! cutout `r̄₀`; in hover the figure of merit is then `√(1 − r̄₀²)` and no distribution of the
//! same thrust does better (Hölder). Our BEMT keeps the exact angles (`φ = atan(λ/r̄)`, `W`
//! not `Ωr`), so it departs from the small-angle forms by `O(φ²)`, largest at the root where
//! `φ₀ = λ/r̄₀`: the tolerance is the neglected term, `φ₀²` on the local inflow and `φ₀²/4` on
//! `C_T` (the root carries little thrust), and the departure must shrink at a lighter load.

use std::f64::consts::PI;
use ullt::motion::Profile;
use ullt::rotor::bemt::{rotor_loads, BemtLoads, BemtOptions};
use ullt::rotor::{Rotor, RotorInput};
use ullt::section::airfoil::{Airfoil, Camber, Drag};
use ullt::solver::LiftingSystem;

const RADIUS: f64 = 2.0;
const CUTOUT: f64 = 0.4; // r̄₀ = 0.2
const OMEGA: f64 = 100.0;
const RHO: f64 = 1.2;
const BLADES: u32 = 4;
const SIGMA: f64 = 0.1;
const A: f64 = 2.0 * PI;

/// A rotor with the ideal twist θ_tip R / r at every section, no drag, no compressibility.
fn ideal_rotor(theta_tip: f64, climb: f64, blades: u32, drag: [f64; 3]) -> Rotor {
    let chord = SIGMA * PI * RADIUS / blades as f64;
    let mut rotor = Rotor::new(RotorInput {
        blades,
        radius: RADIUS,
        root_cutout: CUTOUT,
        chord: Profile::Constant(chord),
        twist: Profile::Constant(0.0),
        collective: 0.0,
        pitch_axis_chord_fraction: 0.25,
        airfoil: Airfoil::linear(A, Camber::ZeroLiftAngle(0.0), Drag::Polynomial(drag)),
        omega: OMEGA,
        axial_speed: climb,
        rho: RHO,
        speed_of_sound: 340.0,
        dynamic_viscosity: 1.8e-5,
        compressibility: false,
        pitch_harmonics: vec![],
        flap_harmonics: vec![],
        sections: 200,
    })
    .unwrap();
    for j in 0..rotor.r.len() {
        rotor.pitch[j] = theta_tip * RADIUS / rotor.r[j];
    }
    rotor
}

const IDEAL: BemtOptions = BemtOptions { tip_loss: false, root_loss: false, swirl: false };

fn ct(loads: &BemtLoads) -> f64 {
    loads.thrust / (RHO * PI * RADIUS * RADIUS * (OMEGA * RADIUS).powi(2))
}

/// Relative departures (inflow, C_T) from the closed forms at `theta_tip`, climb ratio `lc`,
/// and the tolerance `φ₀²` (the small-angle term neglected at the root).
fn ideal_departures(theta_tip: f64, lc: f64) -> (f64, f64, f64, BemtLoads) {
    let rotor = ideal_rotor(theta_tip, lc * OMEGA * RADIUS, BLADES, [0.0; 3]);
    let loads = rotor_loads(&rotor, 0.0, IDEAL).unwrap();
    let sa = SIGMA * A;
    let b = sa / 16.0 - lc / 2.0;
    let lambda = -b + (b * b + sa * theta_tip / 8.0).sqrt();
    let r0 = CUTOUT / RADIUS;
    let ct_expected = (sa / 4.0) * (theta_tip - lambda) * (1.0 - r0 * r0);
    let ct_momentum = 2.0 * lambda * (lambda - lc) * (1.0 - r0 * r0);
    assert!((ct_expected - ct_momentum).abs() < 1e-15, "the closed forms agree");
    let mut worst: f64 = 0.0;
    for s in &loads.sections {
        let lam = (s.induced_axial + lc * OMEGA * RADIUS) / (OMEGA * RADIUS);
        worst = worst.max((lam / lambda - 1.0).abs());
    }
    let ct_err = ct(&loads) / ct_expected - 1.0;
    println!(
        "θ_tip {:.1}°, λ_c {lc}: λ = {lambda:.5}, C_T = {:.6} vs {ct_expected:.6} ({:+.3}%), inflow within {:.3}%",
        theta_tip.to_degrees(),
        ct(&loads),
        100.0 * ct_err,
        100.0 * worst
    );
    let phi_root = lambda / r0;
    (worst, ct_err.abs(), phi_root * phi_root, loads)
}

#[test]
fn ideal_twist_hover_gives_uniform_inflow_and_the_closed_form_thrust() {
    let (inflow, thrust, tol, _) = ideal_departures(3f64.to_radians(), 0.0);
    assert!(inflow < tol && thrust < tol / 4.0, "inflow {inflow}, thrust {thrust}, φ₀² {tol}");
    let (inflow_light, thrust_light, _, _) = ideal_departures(1f64.to_radians(), 0.0);
    assert!(inflow_light < inflow && thrust_light < thrust, "the small-angle error shrinks with the load");
}

#[test]
fn ideal_twist_climb_gives_the_closed_form_thrust() {
    let (inflow, thrust, tol, _) = ideal_departures(6f64.to_radians(), 0.03);
    assert!(inflow < tol && thrust < tol / 4.0, "inflow {inflow}, thrust {thrust}, φ₀² {tol}");
}

#[test]
fn ideal_twist_hover_figure_of_merit_is_the_momentum_bound() {
    let (_, _, _, loads) = ideal_departures(3f64.to_radians(), 0.0);
    let area = PI * RADIUS * RADIUS;
    let tip = OMEGA * RADIUS;
    let ct = loads.thrust / (RHO * area * tip * tip);
    let cp = loads.torque * OMEGA / (RHO * area * tip.powi(3));
    let fm = ct.powf(1.5) / (2f64.sqrt() * cp);
    let r0 = CUTOUT / RADIUS;
    let bound = (1.0 - r0 * r0).sqrt();
    println!("FM = {fm:.6}, momentum bound √(1 − r̄₀²) = {bound:.6}");
    assert!(fm <= bound * (1.0 + 1e-12), "no rotor beats momentum theory");
    assert!(fm > bound * (1.0 - 1e-3), "the ideal twist reaches it to 0.1%: {fm} vs {bound}");
}

/// Every annulus, with losses and swirl on and drag, satisfies its momentum balance:
/// `dT/dr = 4π r ρ F |U_P| v`, `dQ/dr = 4π r² ρ F |U_P| u` (N_b blades), to 1e-9 relative.
#[test]
fn every_annulus_satisfies_momentum_with_losses_and_swirl() {
    for climb in [0.0, 15.0] {
        let rotor = ideal_rotor(8f64.to_radians(), climb, BLADES, [0.01, 0.0, 0.5]);
        let loads = rotor_loads(&rotor, 0.0, BemtOptions::default()).unwrap();
        for (j, s) in loads.sections.iter().enumerate() {
            let r = rotor.r[j];
            let up = climb + s.induced_axial;
            let dt = BLADES as f64 * s.thrust;
            let dq = BLADES as f64 * s.torque;
            let mt = 4.0 * PI * r * RHO * s.loss * up.abs() * s.induced_axial;
            let mq = 4.0 * PI * r * r * RHO * s.loss * up.abs() * s.induced_swirl;
            assert!((dt - mt).abs() <= 1e-9 * dt.abs(), "V {climb}, section {j}: dT {dt} vs momentum {mt}");
            assert!((dq - mq).abs() <= 1e-9 * dq.abs(), "V {climb}, section {j}: dQ {dq} vs momentum {mq}");
            assert!(s.loss > 0.0 && s.loss <= 1.0);
        }
    }
}

/// Prandtl's tip loss falls away as the blades multiply at a fixed solidity (`f ∝ N_b`):
/// 64 blades are eight times (and more) closer to the no-loss thrust than 4.
#[test]
fn tip_loss_vanishes_with_many_blades() {
    let tip_only = BemtOptions { tip_loss: true, root_loss: false, swirl: false };
    let theta = 5f64.to_radians();
    let ideal = rotor_loads(&ideal_rotor(theta, 0.0, 4, [0.0; 3]), 0.0, IDEAL).unwrap().thrust;
    let t4 = rotor_loads(&ideal_rotor(theta, 0.0, 4, [0.0; 3]), 0.0, tip_only).unwrap().thrust;
    let t64 = rotor_loads(&ideal_rotor(theta, 0.0, 64, [0.0; 3]), 0.0, tip_only).unwrap().thrust;
    println!("no loss {ideal:.2} N, 4 blades {t4:.2} N, 64 blades {t64:.2} N");
    assert!(t4 < t64 && t64 < ideal, "the loss lowers the thrust");
    assert!(ideal - t64 < (ideal - t4) / 8.0);
}

/// With pitch harmonics the BEMT is quasi-steady: the thrust's first harmonic is exactly in
/// phase with the pitch (the thrust is a function of sin(nψ + φ) alone, whose cosine
/// coefficient vanishes by symmetry), 1e-6 deg.
#[test]
fn quasi_steady_pitch_harmonic_is_in_phase() {
    let mut c = match ullt::case::presets::preset("bo105-pitch-2p").unwrap() {
        ullt::case::Case::Rotor(c) => c,
        _ => unreachable!(),
    };
    c.solver.models = vec![ullt::case::Model::Bemt];
    c.motion.pitch[0].phase_deg = 30.0;
    let (result, error) = ullt::driver::run_case(&ullt::case::Case::Rotor(c.clone())).unwrap();
    assert!(error.is_none());
    let ullt::case::result::ModelResult::Rotor(r) = &result.models["bemt"] else { panic!() };
    let h = &r.harmonics[0];
    println!(
        "BEMT 2/rev: {:.2} N at {:.6} deg, {} revolutions",
        h.thrust_amplitude_n, h.thrust_phase_deg, r.convergence.revolutions_run
    );
    assert!((h.thrust_phase_deg - 30.0).abs() < 1e-6, "{}", h.thrust_phase_deg);
    assert!(h.thrust_amplitude_n > 0.0);
    assert!(r.convergence.converged);
    // The wake-free run leaves no filaments.
    assert_eq!(result.stats.wake_segments, 0);
    let rotor = ullt::driver::setup::rotor(&c).unwrap();
    assert_eq!(rotor.sections().len(), r.r_m.len());
}

/// An untwisted symmetric rotor at zero pitch in hover carries no thrust: every annulus's
/// blade element has `c_l = 0` at the undisturbed inflow angle `φ₀ = 0`, so the momentum
/// balance holds with no induced flow (the root search, which samples from ±1e-9 rad on,
/// found none there and the run stopped: "no blade-element momentum solution … pitch
/// 0.00 deg"). Its torque is the profile drag's alone, `Σ N_b ½ρ(Ωr)²c c_d0 r Δr`, written
/// out again here (1e-12); with tip and root losses the same (no inflow, nothing to lose).
#[test]
fn an_unloaded_rotor_has_no_thrust_and_its_profile_torque() {
    let cd0 = 0.0102;
    let rotor = ideal_rotor(0.0, 0.0, BLADES, [cd0, 0.0, 0.0]);
    let chord = SIGMA * PI * RADIUS / BLADES as f64;
    let width = &rotor.sections().width;
    let want: f64 = rotor
        .r
        .iter()
        .zip(width)
        .map(|(&r, &w)| BLADES as f64 * 0.5 * RHO * (OMEGA * r).powi(2) * chord * cd0 * r * w)
        .sum();
    for o in [IDEAL, BemtOptions { tip_loss: true, root_loss: true, swirl: true }] {
        let loads = rotor_loads(&rotor, 0.0, o).expect("a zero-pitch rotor has a solution");
        assert_eq!(loads.thrust, 0.0);
        assert!(loads.sections.iter().all(|s| s.phi == 0.0 && s.induced_axial == 0.0 && s.cl == 0.0));
        assert!((loads.torque - want).abs() <= 1e-12 * want, "torque {} vs {want}", loads.torque);
    }
    // A pitch a hair above zero still finds its root the ordinary way.
    let mut light = rotor.clone();
    light.pitch.iter_mut().for_each(|p| *p = 1e-6);
    let loads = rotor_loads(&light, 0.0, IDEAL).unwrap();
    assert!(loads.thrust > 0.0 && loads.sections.iter().all(|s| s.phi > 0.0));
}
