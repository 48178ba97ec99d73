//! A straight segment induces the same velocity as its two halves together, with and
//! without a vortex core (the core factor depends on the distance from the common line,
//! which both halves share), as OLAF's kernel tests check.

use glam::DVec3;
use ullt::wake::biot_savart::{segment_velocity, CoreModel};

#[test]
fn a_segment_equals_the_sum_of_its_halves() {
    let a = DVec3::new(0.3, -0.2, 0.1);
    let b = DVec3::new(1.4, 0.9, -0.5);
    let gamma = 1.3;
    // Points: far, beside the middle, near an end, beyond an end, inside every core.
    let points = [
        DVec3::new(5.0, -3.0, 2.0),
        (a + b) * 0.5 + DVec3::new(0.0, 0.0, 0.3),
        a + DVec3::new(0.01, 0.02, -0.015),
        b + (b - a) * 0.5 + DVec3::new(0.1, 0.0, 0.0),
        (a + b) * 0.5 + DVec3::new(0.004, -0.003, 0.0),
    ];
    for model in [CoreModel::None, CoreModel::Rankine, CoreModel::Vatistas, CoreModel::LambOseen] {
        let rc = if model == CoreModel::None { 0.0 } else { 0.05 };
        for (m_frac, p) in [0.5, 0.3, 0.77].into_iter().flat_map(|f| points.iter().map(move |p| (f, p))) {
            let m = a + (b - a) * m_frac;
            let whole = segment_velocity(*p, a, b, gamma, model, rc);
            let halves = segment_velocity(*p, a, m, gamma, model, rc) + segment_velocity(*p, m, b, gamma, model, rc);
            // Tolerance: 1e-12 of the local scale plus round-off of the two terms.
            let scale = whole.length().max(halves.length()).max(1e-300);
            assert!(
                (whole - halves).length() <= 1e-12 * scale,
                "{model:?}, split at {m_frac}, point {p:?}: {whole:?} vs {halves:?}"
            );
        }
    }
}
