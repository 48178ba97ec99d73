//! The Küssner-Schwarz frequency response (seed Eqs. 15–18, this crate's normalization)
//! with the exact C(k) equals Theodorsen's closed-form lift and moment (NACA TR-496;
//! Bisplinghoff, Ashley & Halfman §5-6) for pitch about a = −0.5 and a = 0.3 and for
//! plunge, k from 0.01 to 2, to 1e-9 (both are exact for this motion; the difference is
//! quadrature rounding).

use std::f64::consts::PI;
use ullt::section::complex::Complex;
use ullt::section::kussner_schwarz::{KussnerSchwarz, Shape};
use ullt::section::kutta_joukowski::kutta_joukowski;
use ullt::section::response::{kussner_schwarz, theodorsen_exact, Motion};
use ullt::section::theodorsen::theodorsen;

const KS: [f64; 9] = [0.01, 0.05, 0.1, 0.2, 0.3, 0.5, 1.0, 1.5, 2.0];

#[test]
fn lift_and_moment_equal_theodorsen() {
    for motion in [Motion::Pitch { axis: -0.5 }, Motion::Pitch { axis: 0.3 }, Motion::Plunge] {
        for k in KS {
            let ks = kussner_schwarz(motion, k, theodorsen(k), kutta_joukowski(k), 4);
            let th = theodorsen_exact(motion, k);
            let scale = th.cl.abs().max(1.0);
            assert!((ks.cl - th.cl).abs() < 1e-9 * scale, "{motion:?} k={k}: CL {:?} vs {:?}", ks.cl, th.cl);
            assert!((ks.cm - th.cm).abs() < 1e-9 * scale, "{motion:?} k={k}: CM {:?} vs {:?}", ks.cm, th.cm);
            assert!((ks.circulation - th.circulation).abs() < 1e-9 * scale);
        }
    }
}

#[test]
fn quasi_steady_limits() {
    // k → 0: C_L = 2π per rad, C_M,¼ = 0 for any pitch axis (thin-airfoil theory).
    let th = theodorsen_exact(Motion::Pitch { axis: 0.3 }, 1e-9);
    assert!((th.cl - Complex::new(2.0 * PI, 0.0)).abs() < 1e-6 && th.cm.abs() < 1e-6, "{th:?}");
}

#[test]
fn matrices_of_rigid_shapes() {
    // Closed forms: heave g = π/2, l = −1 (ψ = 1: Q = −q′), pitch about ξ0: g = (π/2)(ξ0 + ½),
    // h = 1 (Q = α), l = ξ0 − ½ ... with ψ = −(ξ − ξ0): l = (1/π)∫(1+cosθ)(cosθ − ξ0)dθ = ½ − ξ0.
    let a = 0.3;
    let ks = KussnerSchwarz::new(
        &[Shape::Heave, Shape::Pitch { axis: a }],
        &[Shape::Heave, Shape::Pitch { axis: a }],
        3,
        64,
    );
    let tol = 1e-13;
    assert!((ks.g[0] - PI / 2.0).abs() < tol && (ks.g[1] - PI / 2.0 * (a + 0.5)).abs() < tol);
    assert!(ks.h[0].abs() < tol && (ks.h[1] - 1.0).abs() < tol);
    assert!((ks.l[0] + 1.0).abs() < tol && (ks.l[1] - (0.5 - a)).abs() < tol);
    // Pitch downwash W = α + (ξ − a)α′: P0 = α − aα′, P1 = α′/2, no higher terms.
    assert!((ks.a[0][1] - 1.0).abs() < tol && (ks.b[0][1] + a).abs() < tol && (ks.b[1][1] - 0.5).abs() < tol);
    assert!(ks.a[2][1].abs() < tol && ks.b[2][1].abs() < tol && ks.b[3][1].abs() < tol);
}
