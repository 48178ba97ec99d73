//! An impulsively started elliptic wing (AR 6.4, the OLAF case) approaches its steady C_L:
//! the lift starts near the 2D Wagner value (R.T. Jones, NACA Rep. 681: "the starting lift
//! of the finite wing is found to be only slightly less than that of the infinite wing"),
//! i.e. about half the 2D steady lift `πα` per unit `ρU²S/2`, then grows monotonically to
//! the steady value, which it reaches within 0.5% after 60 chords of travel.
//! Tolerances: USLL's first step within [0.40, 0.62]·2πα (Wagner's φ(0⁺) = 0.5 at the step's
//! Δτ = 0.5; no impulsive added mass in a time-stepping model); steady within 0.5%.
//! LL starts at 1/3 of 2πα instead: a one-panel lattice whose starting vortex sits on the
//! trailing edge, a quarter chord behind its 3/4-chord point, gives `Γ = πcUα/(1 + 2)`
//! (Katz & Plotkin §13.8 move that vortex 0.2–0.3 UΔt downstream for this reason); only
//! its approach to the steady value is asserted.

mod common;
use common::*;
use ullt::case::Model;

#[test]
fn impulsive_start_approaches_steady() {
    let case = wing_preset("wing-elliptic");
    let alpha = case.operation.alpha_deg.to_radians();
    let two_d = 2.0 * std::f64::consts::PI * alpha;
    for model in [Model::Usll, Model::Ll] {
        let r = run_wing(&case, model);
        let cl = &r.cl;
        let first = cl[0] / two_d;
        println!(
            "{model:?}: C_L(first step)/2πα = {first:.3}, C_L(60 chords) = {:.5}, final {:.5}",
            cl[239],
            cl[cl.len() - 1]
        );
        if model == Model::Usll {
            assert!((0.40..0.62).contains(&first), "{model:?} first {first}");
        } else {
            assert!((first - 1.0 / 3.0).abs() < 0.03, "{model:?} first {first}");
        }
        for w in cl[3..].windows(2) {
            assert!(w[1] >= w[0] - 1e-6, "{model:?}: C_L must grow monotonically after the start");
        }
        let last = *cl.last().unwrap();
        assert!((cl[239] / last - 1.0).abs() < 0.005);
    }
}
