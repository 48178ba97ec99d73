//! A vortex ring of radius R built from N straight segments induces at its centre the
//! regular N-gon's closed form Γ N tan(π/N)/(2πR), which tends to the circular ring's
//! Γ/(2R) (Lamb, *Hydrodynamics*, §161) as N grows.

use glam::DVec3;
use std::f64::consts::PI;
use ullt::wake::biot_savart::{induced_velocity, CoreModel, Segments};

/// The N-gon inscribed in the circle of radius `r` in the plane z = 0, counter-clockwise
/// seen from +z, as segments of circulation `gamma`.
fn ring(n: usize, r: f64, gamma: f64, rc: f64) -> Segments {
    let mut s = Segments::with_capacity(n);
    let vertex = |k: usize| {
        let t = 2.0 * PI * (k % n) as f64 / n as f64;
        DVec3::new(r * f64::cos(t), r * f64::sin(t), 0.0)
    };
    for k in 0..n {
        s.push(vertex(k), vertex(k + 1), gamma, rc);
    }
    s
}

#[test]
fn polygon_centre_matches_the_n_gon_closed_form() {
    let (r, gamma) = (1.3, 0.8);
    for n in [3, 4, 8, 64, 720] {
        // Each side lies at h = R cos(π/N) and subtends ±π/N: it gives
        // Γ/(4πh)·2 sin(π/N) = Γ tan(π/N)/(2πR); N sides sum to Γ N tan(π/N)/(2πR).
        let expected = gamma * n as f64 * f64::tan(PI / n as f64) / (2.0 * PI * r);
        let u = induced_velocity(DVec3::ZERO, &ring(n, r, gamma, 0.0), CoreModel::None);
        // Counter-clockwise circulation seen from +z blows along +z through the centre.
        assert!(u.x.abs() < 1e-14 * expected && u.y.abs() < 1e-14 * expected, "N = {n}: in-plane part {u:?}");
        // Tolerance: round-off of N terms, 1e-13 relative.
        assert!(((u.z - expected) / expected).abs() < 1e-13, "N = {n}: {} vs {expected}", u.z);
    }
}

#[test]
fn polygon_centre_tends_to_the_circular_ring() {
    let (r, gamma) = (0.45, -2.0);
    let circle = gamma / (2.0 * r);
    for n in [16, 128, 1024] {
        let u = induced_velocity(DVec3::ZERO, &ring(n, r, gamma, 0.0), CoreModel::None);
        // N tan(π/N)/π − 1 = (π/N)²/3 + O(N⁻⁴): the polygon's excess over Γ/(2R).
        let x = PI / n as f64;
        let excess = x * x / 3.0;
        let rel = (u.z - circle) / circle;
        assert!(
            rel > 0.0 && (rel - excess).abs() < 0.2 * excess + 1e-13,
            "N = {n}: excess {rel:e}, leading term {excess:e}"
        );
    }
}

#[test]
fn a_core_far_smaller_than_the_ring_changes_nothing_at_the_centre() {
    // Vatistas factor at h = R cos(π/N) ≈ R with r_c = 1e-3 R: 1/√(1 + (r_c/h)⁴) = 1 − 5e-13.
    let (r, gamma, n) = (2.0, 1.0, 360);
    let bare = induced_velocity(DVec3::ZERO, &ring(n, r, gamma, 0.0), CoreModel::None);
    let cored = induced_velocity(DVec3::ZERO, &ring(n, r, gamma, 1e-3 * r), CoreModel::Vatistas);
    assert!(((cored.z - bare.z) / bare.z).abs() < 1e-12);
}
