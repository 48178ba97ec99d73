//! Vortex core models: far from the core each tends to the singular line vortex with its
//! own closed-form factor K(h); inside, the velocity falls linearly to zero on the axis
//! (solid-body rotation Γh/(2π r_c²) for Rankine and Vatistas, α times that for
//! Lamb-Oseen), and Vatistas n = 2 and Lamb-Oseen peak at h = r_c.

use glam::DVec3;
use std::f64::consts::PI;
use ullt::wake::biot_savart::{segment_velocity, CoreModel, LAMB_OSEEN_ALPHA};

const GAMMA: f64 = 1.9;
const RC: f64 = 0.02;
/// Half length of the "long" segment: 1e4 r_c; at h ≤ 10 r_c its end effect is below
/// 2(h/L)² = 5e-7 and cancels in the ratios below.
const HALF: f64 = 1e4 * RC;

/// Speed at distance h from the middle of a long segment along x.
fn speed(model: CoreModel, rc: f64, h: f64) -> f64 {
    segment_velocity(DVec3::new(0.0, h, 0.0), DVec3::new(-HALF, 0.0, 0.0), DVec3::new(HALF, 0.0, 0.0), GAMMA, model, rc)
        .z
}

/// The core factors the kernel documents: Rankine h²/r_c² inside, 1 outside; Vatistas
/// (n = 2) h²/√(h⁴ + r_c⁴) (Vatistas, Kozel & Mih 1991); Lamb-Oseen 1 − e^{−α h²/r_c²}.
fn factor(model: CoreModel, h: f64) -> f64 {
    let x2 = (h / RC).powi(2);
    match model {
        CoreModel::None => 1.0,
        CoreModel::Rankine => x2.min(1.0),
        CoreModel::Vatistas => x2 / (x2 * x2 + 1.0).sqrt(),
        CoreModel::LambOseen => 1.0 - (-LAMB_OSEEN_ALPHA * x2).exp(),
    }
}

#[test]
fn every_core_factor_follows_its_closed_form_and_tends_to_one_far_away() {
    for model in [CoreModel::Rankine, CoreModel::Vatistas, CoreModel::LambOseen] {
        for h in [0.01 * RC, 0.3 * RC, RC, 2.0 * RC, 10.0 * RC, 100.0 * RC] {
            let ratio = speed(model, RC, h) / speed(CoreModel::None, 0.0, h);
            // Tolerance 1e-12: the same geometry, so only K(h) differs.
            assert!(
                (ratio - factor(model, h)).abs() < 1e-12,
                "{model:?} at h/rc = {}: {ratio} vs {}",
                h / RC,
                factor(model, h)
            );
        }
        // Far away: Vatistas differs from 1 by (r_c/h)⁴/2 = 5e-9 at 100 r_c, the others by
        // nothing (Rankine) or e^{−α·1e4} (Lamb-Oseen).
        let far = speed(model, RC, 100.0 * RC) / speed(CoreModel::None, 0.0, 100.0 * RC);
        assert!((far - 1.0).abs() < 1e-8, "{model:?} far ratio {far}");
    }
}

#[test]
fn inside_the_core_the_velocity_falls_linearly_to_zero() {
    let h = 1e-3 * RC;
    let solid_body = GAMMA * h / (2.0 * PI * RC * RC);
    // Leading terms at h/r_c = 1e-3: Rankine exact, Vatistas 1 − (h/r_c)⁴/2, Lamb-Oseen
    // α(1 − α (h/r_c)²/2): relative 1e-6 covers those and the finite length.
    for (model, slope) in
        [(CoreModel::Rankine, 1.0), (CoreModel::Vatistas, 1.0), (CoreModel::LambOseen, LAMB_OSEEN_ALPHA)]
    {
        let u = speed(model, RC, h);
        assert!((u / (slope * solid_body) - 1.0).abs() < 1e-6, "{model:?}: {u} vs {}", slope * solid_body);
        // Exactly on the axis: zero.
        let on_axis = segment_velocity(
            DVec3::new(0.3, 0.0, 0.0),
            DVec3::new(-HALF, 0.0, 0.0),
            DVec3::new(HALF, 0.0, 0.0),
            GAMMA,
            model,
            RC,
        );
        assert_eq!(on_axis, DVec3::ZERO, "{model:?} on the axis");
    }
}

#[test]
fn vatistas_and_lamb_oseen_peak_at_the_core_radius() {
    for model in [CoreModel::Vatistas, CoreModel::LambOseen] {
        let peak = speed(model, RC, RC);
        for x in [0.95, 0.99, 1.01, 1.05] {
            assert!(speed(model, RC, x * RC) < peak, "{model:?}: speed at {x} r_c above the peak at r_c");
        }
    }
    // Rankine's peak is at the core edge too, with the singular value Γ/(2π r_c).
    let edge = speed(CoreModel::Rankine, RC, RC);
    assert!((edge / (GAMMA / (2.0 * PI * RC)) - 1.0).abs() < 1e-6);
}
