//! The time-domain section model (SectionState::advance with the default fits, Jones' C
//! and the 4-pole H), marched to a periodic steady state, reproduces Theodorsen's exact
//! lift, quarter-chord moment and the unsteady Kutta-Joukowski circulation for pitch
//! (a = −0.5 and a = 0.3) and plunge, k from 0.01 to 2:
//! * against the closed forms evaluated with the fits' own C and H, to 0.2% (the
//!   time-stepping error: first-order hold, ≥128 steps per period);
//! * against the exact closed forms, to the fits' own error propagated through the
//!   closed form (|2π ΔC Q̂| on C_L, |2π(a+½) ΔC Q̂| on the moment about a, ...) plus 0.2%.

use ullt::section::complex::Complex;
use ullt::section::kutta_joukowski::kutta_joukowski;
use ullt::section::response::{closed_form, march, theodorsen_exact, MarchSettings, Motion};
use ullt::section::theodorsen::theodorsen;
use ullt::section::time_domain::SectionFits;

const KS: [f64; 8] = [0.01, 0.05, 0.1, 0.2, 0.5, 1.0, 1.5, 2.0];

fn c(v: (f64, f64)) -> Complex {
    Complex::new(v.0, v.1)
}

#[test]
fn march_reproduces_theodorsen() {
    let fits = SectionFits::default();
    let settings = MarchSettings::default();
    let mut worst_exact: f64 = 0.0;
    for motion in [Motion::Pitch { axis: -0.5 }, Motion::Pitch { axis: 0.3 }, Motion::Plunge] {
        for k in KS {
            let td = march(motion, k, &fits, &settings);
            let c_fit = c(fits.lift_deficiency.response(k));
            let h_fit = c(fits.kutta_joukowski.response(k));
            let model = closed_form(motion, k, c_fit, h_fit);
            let exact = theodorsen_exact(motion, k);
            // The fit's error propagated: the same closed form with the error of C (and H).
            let dc = closed_form(motion, k, c_fit - theodorsen(k), Complex::default());
            let dcirc =
                (model.circulation - closed_form(motion, k, theodorsen(k), kutta_joukowski(k)).circulation).abs();
            let rel = |a: Complex, b: Complex| (a - b).abs() / b.abs();
            println!(
                "{motion:?} k={k}: CL td {:.5}{:+.5}i exact {:.5}{:+.5}i (rel {:.2e}); CM td {:.5}{:+.5}i exact {:.5}{:+.5}i (rel {:.2e})",
                td.cl.re, td.cl.im, exact.cl.re, exact.cl.im, rel(td.cl, exact.cl),
                td.cm.re, td.cm.im, exact.cm.re, exact.cm.im, rel(td.cm, exact.cm)
            );
            worst_exact = worst_exact.max(rel(td.cl, exact.cl));
            // Against the fit's own closed form: 0.2%.
            assert!(rel(td.cl, model.cl) < 2e-3, "{motion:?} k={k} CL {:?} vs model {:?}", td.cl, model.cl);
            assert!((td.cm - model.cm).abs() < 2e-3 * model.cm.abs().max(0.1 * model.cl.abs()), "{motion:?} k={k} CM");
            assert!(rel(td.circulation, model.circulation) < 2e-3, "{motion:?} k={k} circulation");
            // Against the exact functions: the fits' propagated error plus 0.2%.
            let dcl = dc.cl.abs() + 2e-3 * exact.cl.abs();
            assert!((td.cl - exact.cl).abs() < dcl, "{motion:?} k={k} CL vs exact");
            // dc.cm is the C_M,¼ of the ΔC term (lift through ΔC acts at the quarter chord: 0).
            let dcm = dc.cm.abs() + 2e-3 * exact.cm.abs().max(0.1 * exact.cl.abs());
            assert!((td.cm - exact.cm).abs() < dcm, "{motion:?} k={k} CM vs exact");
            let dg = dcirc + 2e-3 * exact.circulation.abs();
            assert!((td.circulation - exact.circulation).abs() < dg, "{motion:?} k={k} circulation vs exact");
        }
    }
    println!("largest relative C_L error vs exact Theodorsen over k in [0.01, 2]: {worst_exact:.3e}");
}

#[test]
fn march_with_fitted_c_within_two_percent() {
    // With the crate's 2-pole minimax C fit (max |ΔC|/|C| = 1.58% on [0, 3]) the marched
    // lift meets the 2% aim; the moment about the quarter chord does not depend on C.
    let fits = SectionFits {
        lift_deficiency: ullt::section::time_domain::RationalFit::fitted_theodorsen(),
        ..SectionFits::default()
    };
    let mut worst: f64 = 0.0;
    for motion in [Motion::Pitch { axis: -0.5 }, Motion::Pitch { axis: 0.3 }, Motion::Plunge] {
        for k in KS {
            let td = march(motion, k, &fits, &MarchSettings::default());
            let exact = theodorsen_exact(motion, k);
            worst = worst.max((td.cl - exact.cl).abs() / exact.cl.abs());
        }
    }
    println!("fitted C: largest relative C_L error vs exact Theodorsen, k in [0.01, 2]: {worst:.3e}");
    assert!(worst < 0.02);
}
