//! The lifting lines answer a close blade-vortex passage as the lifting surface does
//! (issue 24 item 3; `solver/near_vortex.rs`).
//!
//! On Landgrebe's hover wake at light loading the previous blade's tip vortex passes a few
//! hundredths of a chord under the next blade. A lifting line answers the spanwise spike
//! of normal velocity it sees there twice as strongly as a surface does once the spike is
//! narrower than the chord (the module docs' derivation: `Γ → 4W/k` against `2W/k`); the
//! lines now take the other blades' field through Weissinger's lifting-surface transfer.
//!
//! Expectation: the lifting surface (UVLM, 6 chordwise panels) on the same rotor and the
//! same wake formula, each model at its own fixed point of the laid `C_T`. Tolerance: how
//! far the lines and the surface part on the same rotor and collective where no vortex
//! passes within a chord, the momentum helix, computed here (the lifting line's own
//! difference from a surface at Caradonna & Tung's aspect ratio of 6: the lines +8.2% to
//! +8.6% over the surface at 5° and 8°). On Landgrebe's shape the close passage must not
//! part them further. Measured at this resolution: LL −6.8% (5°) and −1.9% (8°) off UVLM,
//! USLL alike; with the other blades' field taken as it is (the filter switched off)
//! −17.8% at 5°, which fails.
//!
//! Until the split between tip vortex and sheet could lie between two sections
//! (`SemiEmpiricalShape::share`) this test asked for 5% and measured −4.3% at 5°: a
//! resolution's luck. At 12, 15, 18 and 20 sections the whole-section split gave −9.6%,
//! −4.3%, −1.8% and −16.1% at 5° (where the split section fell against the lines' spike),
//! the shared split −10.1%, −6.8%, −6.2% and −6.8%.
//!
//! Resolution (a test must stay cheap): 15 sections, 5° steps, 8 wake revolutions, each
//! run from its solved steady state.

mod common;
use common::*;
use ullt::case::{Model, PrescribedShape, RotorCase};

fn shrunk(collective: f64, shape: Option<&str>) -> RotorCase {
    let mut c = rotor_preset("caradonna-tung");
    c.operation.collective_deg = Some(collective);
    c.solver.sections = 15;
    c.solver.azimuth_step_deg = Some(5.0);
    c.solver.wake_revolutions = Some(8.0);
    c.solver.chordwise_panels = Some(6);
    c.solver.prescribed_wake = shape.map(PrescribedShape::new);
    c
}

/// `model`'s `C_T` over UVLM's on `c`, less 1 (both converged).
fn gap_to_surface(c: &RotorCase, model: Model) -> f64 {
    let surface = run_rotor(c, Model::Uvlm);
    let line = run_rotor(c, model);
    assert!(surface.convergence.converged && line.convergence.converged, "{model:?}: not converged");
    line.coefficients.ct / surface.coefficients.ct - 1.0
}

#[test]
fn lines_meet_the_surface_on_landgrebes_wake_at_light_loading() {
    for collective in [5.0, 8.0] {
        let far = gap_to_surface(&shrunk(collective, None), Model::Ll);
        for model in [Model::Ll, Model::Usll] {
            let gap = gap_to_surface(&shrunk(collective, Some("landgrebe")), model);
            println!(
                "Caradonna & Tung {collective}°: {model:?} off UVLM {:+.2}% on Landgrebe's shape, LL {:+.2}% on the helix",
                100.0 * gap,
                100.0 * far
            );
            assert!(
                gap.abs() < far.abs(),
                "{model:?} at {collective}°: {:+.2}% off the lifting surface, farther than on the helix ({:+.2}%)",
                100.0 * gap,
                100.0 * far
            );
        }
    }
}
