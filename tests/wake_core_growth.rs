//! Vortex core growth with age (issue 11): the Lamb-Oseen / Squire law
//! `r_c² = r₀² + 4 α δ ν t`, α = 1.25643 (Bhagwat & Leishman 2002; OpenFAST OLAF's core
//! spreading), with `r₀` a fraction of the local chord.
//!
//! * the radius function against the formula (1e-15 relative), and exactly `r₀` for δ = 0;
//! * every filament a lattice emits carries the radius of its age: row `i` (newest first)
//!   is `(i + 1) Δt` old, a trailed filament between two rows takes its midpoint's age, far
//!   groups likewise (exact: the same formula);
//! * the case's cores: `r₀` from the local chord (a node between two sections takes their
//!   mean), growth `4 α δ ν`; δ = 0 gives today's constant core, bit for bit, on a
//!   constant-chord rotor.

use glam::DVec3;
use ullt::case::{presets, Case};
use ullt::wake::biot_savart::Segments;
use ullt::wake::lattice::{core_radius, Cores, Merging, WakeLattice, CORE_GROWTH_ALPHA};

#[test]
fn radius_follows_the_law() {
    assert_eq!(CORE_GROWTH_ALPHA, 1.25643);
    let (nu, delta, r0) = (1.4607e-5, 100.0, 0.0121);
    let g = 4.0 * CORE_GROWTH_ALPHA * delta * nu;
    for t in [0.0, 1e-3, 0.0144, 0.5, 10.0] {
        let expected = (r0 * r0 + 4.0 * 1.25643 * delta * nu * t).sqrt();
        let got = core_radius(r0, g, t);
        assert!((got / expected - 1.0).abs() < 1e-15, "t = {t}: {got} vs {expected}");
    }
    // A quarter revolution of bo105-hover (1041 rpm): 12.1 mm grows to 15.9 mm.
    let quarter = 0.25 * 60.0 / 1041.0;
    assert!((core_radius(r0, g, quarter) - 0.0159).abs() < 5e-5);
    for t in [0.0, 1.0, 1e6] {
        assert_eq!(core_radius(r0, 0.0, t).to_bits(), r0.to_bits());
    }
}

fn lattice(rows: usize, sections: usize) -> (WakeLattice, Vec<DVec3>) {
    let te: Vec<DVec3> = (0..=sections).map(|k| DVec3::new(0.0, k as f64, 0.0)).collect();
    let mut w = WakeLattice::default();
    for i in 0..rows {
        // Distinct strengths so that every filament is emitted.
        let g: Vec<f64> = (0..sections).map(|j| 1.0 + j as f64 + 10.0 * i as f64).collect();
        w.release(&te, &g, rows);
    }
    for (i, row) in w.rows.iter_mut().enumerate() {
        for (k, p) in row.pos.iter_mut().enumerate() {
            *p = DVec3::new(1.0 + i as f64, k as f64, 0.0);
        }
    }
    (w, te)
}

#[test]
fn lattice_filaments_carry_their_age() {
    let sections = 3;
    let dt = 0.01;
    let cores = Cores {
        node: vec![0.010, 0.011, 0.012, 0.013],
        section: vec![0.020, 0.021, 0.022],
        growth: 4.0 * CORE_GROWTH_ALPHA * 100.0 * 1.4607e-5,
        dt,
    };
    let (w, te) = lattice(12, sections);
    for merging in [Merging::NONE, Merging::doubling(4, 4), Merging { fine: 2, max: 4, uniform: Some((9, 3)) }] {
        let mut s = Segments::default();
        w.trailed(&te, &cores, merging, &mut s);
        // Each trailed filament runs between x = i and x = j (rows are at x = 1 + index):
        // its age is the midpoint's, (i + j)/2 steps; node k is at y = k.
        for n in 0..s.len() {
            let (a, b, _, rc) = s.get(n);
            let k = a.y.round() as usize;
            let age = 0.5 * (a.x + b.x) * dt;
            let expected = core_radius(cores.node[k], cores.growth, age);
            assert!((rc - expected).abs() <= 1e-15 * expected, "trailed {n}: {rc} vs {expected}");
        }
        let mut s = Segments::default();
        w.shed(&te, &cores, merging, &mut s);
        for n in 0..s.len() {
            let (a, _, _, rc) = s.get(n);
            let j = a.y.round() as usize;
            let age = a.x * dt;
            let expected = core_radius(cores.section[j], cores.growth, age);
            assert!((rc - expected).abs() <= 1e-15 * expected, "shed {n}: {rc} vs {expected}");
        }
    }
}

#[test]
fn case_cores_from_the_local_chord_and_zero_growth_is_constant() {
    let Some(Case::Rotor(mut c)) = presets::preset("bo105-hover") else { panic!() };
    let rotor = ullt::driver::setup::rotor(&c).unwrap();
    let semichord = ullt::solver::LiftingSystem::sections(&rotor).semichord.clone();
    let dt = 1e-4;
    let cores = ullt::driver::setup::cores(&c.solver, &semichord, dt);
    let nu = c.solver.kinematic_viscosity_m2_s;
    assert_eq!(c.solver.core_growth_delta, 100.0, "OLAF's default δ");
    assert!((cores.growth - 4.0 * 1.25643 * 100.0 * nu).abs() < 1e-18);
    assert!(cores.section.iter().all(|&r| (r - 0.1 * 0.121).abs() < 1e-15));
    // δ = 0: the constant core of 0.1 chord everywhere, bit for bit.
    c.solver.core_growth_delta = 0.0;
    let still = ullt::driver::setup::cores(&c.solver, &semichord, dt);
    let today = Cores::uniform(0.1 * 0.121, semichord.len());
    assert_eq!(still.growth, 0.0);
    for (a, b) in still.node.iter().chain(&still.section).zip(today.node.iter().chain(&today.section)) {
        assert_eq!(a.to_bits(), b.to_bits());
    }
    for age in [0.0, 3.5, 1e4] {
        assert_eq!(still.trailed(5, age).to_bits(), (0.1f64 * 0.121).to_bits());
    }
    // A tapered wing: r₀ follows the local chord; a node takes the mean of its sections.
    let Some(Case::Wing(w)) = presets::preset("wing-elliptic") else { panic!() };
    let wing = ullt::driver::setup::wing(&w);
    let b = ullt::solver::LiftingSystem::sections(&wing).semichord.clone();
    let wc = ullt::driver::setup::cores(&w.solver, &b, 0.25);
    for (r, bj) in wc.section.iter().zip(&b) {
        assert!((r - 0.1 * 2.0 * bj).abs() < 1e-15);
    }
    assert!((wc.node[1] - 0.5 * (wc.section[0] + wc.section[1])).abs() < 1e-15);
    assert_eq!(wc.node[0], wc.section[0]);
}
