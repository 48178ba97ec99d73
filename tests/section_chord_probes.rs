//! The arbitrary-downwash route of Küssner-Schwarz (seed Eqs. 23–25): the loads from a
//! downwash sampled at chord probes (t_n, γ) equal the analytic shape-function route
//! (seed Eqs. 15–18) for pitch and plunge to 1e-9 on Gauss-Jacobi probes (exact for a
//! linear downwash), and converge with the number of probes N_C for a non-polynomial
//! (vortex-like) downwash: printed error vs N_C for Gauss-Jacobi and uniform probes.
//! Gauss-Jacobi probes converge geometrically (about 1e-4 with 12 probes, 1e-8 with 24);
//! uniform ones (the seed's choice, ~80 probes) converge algebraically and stay less
//! accurate at 128 probes than Gauss-Jacobi at 12.

use ullt::section::chord::{ChordProbes, ProbeSpacing};
use ullt::section::complex::Complex;
use ullt::section::kussner_schwarz::{cosine_coefficients, KussnerSchwarz, ProbeProjection, Shape};
use ullt::section::theodorsen::theodorsen;

const OUTPUTS: [Shape; 2] = [Shape::Heave, Shape::Pitch { axis: -0.5 }];

#[test]
fn probe_route_equals_shape_route() {
    for shape in [Shape::Pitch { axis: 0.3 }, Shape::Pitch { axis: -0.5 }, Shape::Plunge] {
        let ks = KussnerSchwarz::new(&[shape], &OUTPUTS, 4, 256);
        for n_c in [2, 3, 5] {
            let probes = ChordProbes::new(n_c, ProbeSpacing::GaussJacobi);
            let proj = ProbeProjection::new(&probes, ProbeSpacing::GaussJacobi, 4);
            for k in [0.05, 0.5, 2.0] {
                let c = theodorsen(k);
                // Harmonic downwash samples Ŵ = −(ψ′ + ik ψ) q̂, q̂ = 1.
                let w: Vec<Complex> =
                    probes.xi.iter().map(|&x| -Complex::new(shape.slope(x), k * shape.value(x))).collect();
                let by_probes = ks.downwash_response(k, c, 1.0, &proj.t_complex(&w), proj.gamma_complex(&w));
                let by_shape = ks.frequency_response(k, c, 1.0);
                for m in 0..2 {
                    let d = (by_probes[m] - by_shape[m][0]).abs();
                    assert!(d < 1e-9 * by_shape[m][0].abs().max(1.0), "{shape:?} N_C={n_c} k={k} m={m}: {d}");
                }
            }
        }
    }
}

/// Upwash of a vortex-like disturbance centred at ξ = 0.3, 0.4 semichords off the chord.
fn vortex_downwash(x: f64) -> f64 {
    let (x0, d) = (0.3, 0.4);
    d / ((x - x0) * (x - x0) + d * d)
}

/// Largest relative error of the two generalized forces (lift, quarter-chord moment) at
/// k = 0.5 for the probe route against the analytic coefficients.
fn probe_error(n_c: usize, spacing: ProbeSpacing, ks: &KussnerSchwarz, reference: &[Complex]) -> f64 {
    let n_terms = ks.n_terms;
    let probes = ChordProbes::new(n_c, spacing);
    let proj = ProbeProjection::new(&probes, spacing, n_terms);
    let w: Vec<Complex> = probes.xi.iter().map(|&x| Complex::new(vortex_downwash(x), 0.0)).collect();
    let k = 0.5;
    let f = ks.downwash_response(k, theodorsen(k), 1.0, &proj.t_complex(&w), proj.gamma_complex(&w));
    (0..2).map(|m| (f[m] - reference[m]).abs() / reference[m].abs()).fold(0.0, f64::max)
}

#[test]
fn probe_route_converges_with_n_c() {
    let n_terms = 32;
    let ks = KussnerSchwarz::new(&[], &OUTPUTS, n_terms, 512);
    // Reference: cosine coefficients by 8192-point Gauss-Chebyshev quadrature.
    let (p, q) = cosine_coefficients(vortex_downwash, n_terms, 8192);
    let t: Vec<Complex> = p.iter().map(|&v| Complex::new(v, 0.0)).collect();
    let k = 0.5;
    let reference = ks.downwash_response(k, theodorsen(k), 1.0, &t, Complex::new(q, 0.0));
    let mut gj = vec![];
    for n_c in [1, 2, 3, 4, 6, 8, 12, 16, 24] {
        let e = probe_error(n_c, ProbeSpacing::GaussJacobi, &ks, &reference);
        println!("Gauss-Jacobi N_C = {n_c:3}: max rel error {e:.2e}");
        gj.push((n_c, e));
    }
    let mut uni = vec![];
    for n_c in [4, 8, 16, 32, 80, 128] {
        let e = probe_error(n_c, ProbeSpacing::Uniform, &ks, &reference);
        println!("uniform      N_C = {n_c:3}: max rel error {e:.2e}");
        uni.push((n_c, e));
    }
    let at = |v: &[(usize, f64)], n: usize| v.iter().find(|x| x.0 == n).unwrap().1;
    // Geometric convergence: each 4 extra probes gain at least a factor 10 from N_C = 8 on.
    assert!(at(&gj, 12) < 0.1 * at(&gj, 8) && at(&gj, 16) < 0.1 * at(&gj, 12) && at(&gj, 24) < 1e-7);
    assert!(at(&uni, 128) > at(&gj, 12), "uniform at 128 probes is less accurate than Gauss-Jacobi at 12");
    assert!(at(&uni, 128) < 0.5 * at(&uni, 32), "uniform converges too, slowly");
}
