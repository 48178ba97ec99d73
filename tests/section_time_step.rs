//! Time-step convergence of the marched periodic response: halving Δτ changes C_L, C_M
//! and Γ by less than 0.5% (the bound), from Δτ = 1 at low k (rotor-like steps)
//! and from 32 steps per period at high k; and the march stays stable and within 2% of
//! the fine answer at Δτ = 2.

use std::f64::consts::PI;
use ullt::section::complex::Complex;
use ullt::section::response::{march, Coefficients, MarchSettings, Motion};
use ullt::section::time_domain::SectionFits;

fn run(motion: Motion, k: f64, dtau: f64) -> Coefficients {
    let s = MarchSettings { max_dtau: dtau, min_steps_per_period: 1, ..MarchSettings::default() };
    march(motion, k, &SectionFits::default(), &s)
}

fn rel(a: Complex, b: Complex) -> f64 {
    (a - b).abs() / b.abs()
}

#[test]
fn halving_the_step_changes_less_than_half_a_percent() {
    let cases: Vec<(f64, f64)> = vec![
        (0.05, 1.0),
        (0.1, 1.0),
        (0.2, 0.5),
        (0.5, 2.0 * PI / 0.5 / 32.0),
        (1.0, 2.0 * PI / 32.0),
        (2.0, PI / 32.0),
    ];
    for motion in [Motion::Pitch { axis: -0.5 }, Motion::Plunge] {
        for &(k, dtau) in &cases {
            let a = run(motion, k, dtau);
            let b = run(motion, k, dtau / 2.0);
            let (dl, dm, dg) = (rel(a.cl, b.cl), rel(a.cm, b.cm), rel(a.circulation, b.circulation));
            println!("{motion:?} k={k} dtau={dtau:.4}: change CL {dl:.2e} CM {dm:.2e} circulation {dg:.2e}");
            assert!(dl < 5e-3 && dm < 5e-3 && dg < 5e-3);
        }
    }
}

#[test]
fn stable_at_dtau_two() {
    for k in [0.02, 0.05] {
        let coarse = run(Motion::Pitch { axis: -0.5 }, k, 2.0);
        let fine = run(Motion::Pitch { axis: -0.5 }, k, 0.05);
        let d = rel(coarse.cl, fine.cl).max(rel(coarse.circulation, fine.circulation));
        println!("k={k}: dtau 2 vs 0.05: {d:.2e}");
        assert!(coarse.cl.re.is_finite() && d < 0.02);
    }
}
