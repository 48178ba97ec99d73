//! The kernel never returns NaN or infinity for finite input: points at a segment's ends,
//! on the segment, on its line beyond the ends, a hair off the line, and zero-length
//! segments all give finite velocities, zero on the line, bounded by Γ/(2π r_c) with a
//! core.

use glam::DVec3;
use std::f64::consts::PI;
use ullt::wake::biot_savart::{segment_velocity, CoreModel, SINGULAR_CUTOFF};

const A: DVec3 = DVec3::new(0.1, 0.2, -0.3);
const B: DVec3 = DVec3::new(0.9, -0.4, 0.5);
const GAMMA: f64 = 3.0;
const RC: f64 = 0.01;
const MODELS: [CoreModel; 4] = [CoreModel::None, CoreModel::Rankine, CoreModel::Vatistas, CoreModel::LambOseen];

fn rc_for(model: CoreModel) -> f64 {
    if model == CoreModel::None {
        0.0
    } else {
        RC
    }
}

#[test]
fn points_on_the_line_give_zero() {
    let d = B - A;
    for model in MODELS {
        for t in [0.0, 1.0, 0.5, 0.123, -0.5, 1.7, -1e-9, 1.0 + 1e-9] {
            let u = segment_velocity(A + d * t, A, B, GAMMA, model, rc_for(model));
            assert!(u.is_finite(), "{model:?} at t = {t}: {u:?}");
            // On the line (and at the ends) the exact answer is zero; round-off in A + d t
            // leaves the point within ~1e-16 of the line, where the core factor (or the
            // core-less cut-off) gives zero up to Γ·1e-14/r_c.
            assert!(u.length() < 1e-10, "{model:?} at t = {t}: {u:?}");
        }
    }
}

#[test]
fn points_a_hair_off_the_line_stay_finite_and_bounded() {
    let d = B - A;
    let n = d.cross(DVec3::Z).normalize();
    for model in MODELS {
        for t in [0.0, 1.0, 0.5, -0.2, 1.3] {
            for eps in [1e-300, 1e-200, 1e-100, 1e-20, 1e-14, 1e-11, 1e-6, 1e-3] {
                let u = segment_velocity(A + d * t + n * eps, A, B, GAMMA, model, rc_for(model));
                assert!(u.is_finite(), "{model:?}, t = {t}, off by {eps:e}: {u:?}");
                if model != CoreModel::None {
                    // |u| ≤ Γ/(4πh)·K(h)·|cos θ1 − cos θ2| ≤ Γ/(2π)·max K(h)/h ≤ Γ/(2π r_c)
                    // (the max of K/h is 1/r_c for Rankine, 1/(√2 r_c) for Vatistas,
                    // 0.715/r_c for Lamb-Oseen).
                    assert!(
                        u.length() <= GAMMA / (2.0 * PI * RC) * (1.0 + 1e-12),
                        "{model:?}, t = {t}, off by {eps:e}: |u| = {}",
                        u.length()
                    );
                } else if eps <= 0.5 * SINGULAR_CUTOFF * d.length() {
                    // Inside the core-less cut-off: nothing.
                    assert_eq!(u, DVec3::ZERO, "cut-off, t = {t}, off by {eps:e}");
                }
            }
        }
    }
}

#[test]
fn degenerate_segments_induce_nothing() {
    for model in MODELS {
        let u = segment_velocity(DVec3::new(1.0, 1.0, 1.0), A, A, GAMMA, model, rc_for(model));
        assert_eq!(u, DVec3::ZERO, "{model:?}: zero-length segment");
        let u = segment_velocity(A, A, A, GAMMA, model, rc_for(model));
        assert_eq!(u, DVec3::ZERO, "{model:?}: zero-length segment at the point");
    }
    // A core model with zero radius behaves as the core-less kernel, cut-off included.
    let p = (A + B) * 0.5 + DVec3::new(0.0, 0.0, 0.2);
    for model in [CoreModel::Rankine, CoreModel::Vatistas, CoreModel::LambOseen] {
        assert_eq!(
            segment_velocity(p, A, B, GAMMA, model, 0.0),
            segment_velocity(p, A, B, GAMMA, CoreModel::None, 0.0),
            "{model:?}"
        );
        assert_eq!(segment_velocity((A + B) * 0.5, A, B, GAMMA, model, 0.0), DVec3::ZERO, "{model:?} on the line");
    }
}
