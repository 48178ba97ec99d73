//! A semi-empirical wake split between two sections (`LandgrebeRotor::peak_position`,
//! `SemiEmpiricalShape::share`, `WakeLattice::share`): the node at the split goes on the
//! tip vortex and on the inboard sheet in proportion, so the laid wake moves continuously
//! with the loading where the split moves from one section to the next (on `bo105-hover`
//! the thrust jumped −4% between 7.0° and 7.25° collective where it moved by a whole
//! section).
//!
//! Expectations, each exact up to rounding (tolerances 1e-12 relative, the sums' order):
//! the peak's position is the parabola's vertex through the peak and its neighbours and is
//! continuous where the peak moves; a lattice laid twice is node for node the two
//! layings, and its field is `(1 − s)` of the first laying's plus `s` of the second's
//! (Biot-Savart is linear in the strengths); at `s → 1` it is the wake split one node
//! further out.

mod common;
use common::*;
use glam::DVec3;
use ullt::wake::biot_savart::{segment_velocity, CoreModel, Segments};
use ullt::wake::lattice::{Cores, Merging, WakeLattice};
use ullt::wake::model::{peak_position, SemiEmpirical};

#[test]
fn the_peak_position_is_the_parabolas_vertex_and_continuous_where_the_peak_moves() {
    // Symmetric about section 2: the section itself.
    assert_eq!(peak_position(&[1.0, 2.0, 3.0, 2.0, 1.0]), 2.0);
    // δ = ½(g₋ − g₊)/(g₋ − 2g₀ + g₊) = ½(2 − 2.5)/(2 − 6 + 2.5) = 1/6.
    assert!((peak_position(&[1.0, 2.0, 3.0, 2.5, 1.0]) - (2.0 + 1.0 / 6.0)).abs() < 1e-15);
    // Two equal peaks: half way, from either side of the tie.
    for eps in [1e-9, -1e-9] {
        let g = [1.0, 2.0, 3.0 + eps, 3.0, 1.0];
        assert!((peak_position(&g) - 2.5).abs() < 1e-8, "{eps}: {}", peak_position(&g));
    }
    // At either end, the end section; the sign of Γ does not matter.
    assert_eq!(peak_position(&[3.0, 2.0, 1.0]), 0.0);
    assert_eq!(peak_position(&[1.0, 2.0, 3.0]), 2.0);
    assert_eq!(peak_position(&[-1.0, -2.0, -3.0, -2.0, -1.0]), 2.0);
}

/// Every filament of `lattice` (trailing edge `te`, cores 1 mm) and its velocity at `p`.
fn field(lattice: &WakeLattice, te: &[DVec3], p: DVec3) -> (usize, DVec3) {
    let cores = Cores::uniform(1e-3, te.len() - 1);
    let mut segs = Segments::default();
    lattice.trailed(te, &cores, Merging::NONE, &mut segs);
    lattice.shed(te, &cores, Merging::NONE, &mut segs);
    let u = (0..segs.len()).fold(DVec3::ZERO, |u, i| {
        let (a, b, g, rc) = segs.get(i);
        u + segment_velocity(p, a, b, g, CoreModel::Vatistas, rc)
    });
    (segs.len(), u)
}

/// The trailing edge of `LaidWake`.
fn te(w: &LaidWake) -> Vec<DVec3> {
    w.r0.iter().map(|&r| DVec3::new(r, 0.0, 0.02)).collect()
}

/// Points around the laid wake: in the disk, under it, by the tip vortex's path.
fn probes() -> Vec<DVec3> {
    vec![
        DVec3::new(1.2, 0.3, 0.0),
        DVec3::new(-0.4, 1.7, -0.05),
        DVec3::new(1.9, -0.2, -0.1),
        DVec3::new(0.0, -1.6, -0.3),
    ]
}

#[test]
fn a_wake_laid_twice_is_its_two_layings_in_proportion() {
    for formulas in [SemiEmpirical::Landgrebe, SemiEmpirical::KocurekTangler] {
        let both = LaidWake::split_at(formulas, 0.0, 3.3);
        let s = both.lattice.share;
        let first = LaidWake::split_at(formulas, 0.0, 3.0);
        let second = LaidWake::split_at(formulas, 0.0, 4.0);
        assert!((s - 0.3).abs() < 1e-15, "{s}");
        assert_eq!(first.lattice.share, 0.0);
        for ((r, a), b) in both.lattice.rows.iter().zip(&first.lattice.rows).zip(&second.lattice.rows) {
            assert_eq!(r.pos, a.pos, "the first laying: node 4 on the tip vortex");
            assert_eq!(r.alt.as_ref(), Some(&b.pos), "the second: node 4 on the sheet");
            assert!(a.alt.is_none());
        }
        let t = te(&both);
        for p in probes() {
            let ((n, u), (na, ua), (_, ub)) =
                (field(&both.lattice, &t, p), field(&first.lattice, &t, p), field(&second.lattice, &t, p));
            let want = (1.0 - s) * ua + s * ub;
            let gap = (u - want).length() / want.length();
            println!("{formulas:?} at {p}: {} filaments (one laying {na}), gap {gap:.1e}", n);
            assert!(gap < 1e-12, "{formulas:?} at {p}: {u} against {want}");
            // Only node 4's trailed filaments and the shed ones beside it are doubled.
            assert!(n > na && n <= na + 3 * both.lattice.rows.len(), "{n} against {na}");
        }
    }
}

#[test]
fn the_wake_laid_twice_is_continuous_where_the_split_moves_a_node() {
    for formulas in [SemiEmpirical::Landgrebe, SemiEmpirical::KocurekTangler] {
        let below = LaidWake::split_at(formulas, 0.0, 4.0 - 1e-9);
        let at = LaidWake::split_at(formulas, 0.0, 4.0);
        let t = te(&at);
        for p in probes() {
            let ((_, u), (_, v)) = (field(&below.lattice, &t, p), field(&at.lattice, &t, p));
            let gap = (u - v).length() / v.length();
            println!("{formulas:?} at {p}: gap {gap:.1e}");
            assert!(gap < 1e-8, "{formulas:?} at {p}: {u} against {v}");
        }
    }
}

/// The rotor's thrust on Landgrebe's shape is continuous in the collective where the split
/// moves from one section to the next (the case-level form of the continuity above):
/// shrunk `bo105-hover` (12 sections, 10° steps, 8 wake revolutions, LL, solved start),
/// the collective at which the split's section changes found by bisection to 1e-6°, and
/// the thrust just either side of it against the thrust's slope there. Expectation: a
/// continuous thrust steps by the slope times the gap (2e-6°); tolerance 1e-3 of the
/// slope over 0.2° (the laid shape's iteration stops at its tolerance, 1e-6 of the
/// inflow). Measured: the split moves from section 3 to 4 at 3.118657°, the thrust steps
/// by 6e-4 N against a slope of 620 N/°; with the split held at a whole section (the
/// share set to 0) it steps by −34.5 N (−1.7%) there and the test fails (on the full-size
/// rotor −4% between 7.0° and 7.25°).
#[test]
fn the_thrust_is_continuous_in_the_collective_where_the_split_moves() {
    use ullt::case::{Model, PrescribedShape};
    let run = |collective: f64| {
        let mut c = rotor_preset("bo105-hover");
        c.solver.sections = 12;
        c.solver.azimuth_step_deg = Some(10.0);
        c.solver.wake_revolutions = Some(8.0);
        c.solver.models = vec![Model::Ll];
        c.solver.prescribed_wake = Some(PrescribedShape::new("landgrebe"));
        c.operation.collective_deg = Some(collective);
        let r = run_rotor(&c, Model::Ll);
        assert!(r.convergence.converged, "{collective}°: not converged");
        let split = r.tip_vortex.as_deref().expect("Landgrebe's shape splits").split_section;
        (split, r.mean_last_rev.thrust_n)
    };
    // The first collective step (of 0.5°, from 3°) across which the split's section changes.
    let (mut lo, mut hi) = (3.0, 3.5);
    while run(lo).0 == run(hi).0 {
        (lo, hi) = (hi, hi + 0.5);
        assert!(hi <= 12.0, "the split does not move between 3° and 12°");
    }
    while hi - lo > 1e-6 {
        let mid = 0.5 * (lo + hi);
        if run(mid).0 == run(lo).0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let ((s0, t0), (s1, t1)) = (run(lo), run(hi));
    let slope = (run(hi + 0.1).1 - run(lo - 0.1).1) / 0.2;
    let step = t1 - t0;
    println!("split {s0} → {s1} at {hi:.6}°: thrust {t0:.4} → {t1:.4} N (step {step:.2e} N), slope {slope:.1} N/°");
    assert_ne!(s0, s1);
    assert!(step.abs() < 1e-3 * slope.abs() * 0.2, "a step of {step} N where the slope is {slope} N/°");
}
