//! Spanwise results averaged over the last revolution (`span_mean_last_rev`): for BEMT under
//! a pitch harmonic they equal the mean of the per-step annulus solutions recomputed here
//! (1e-12 relative) and at each kept azimuth the loads are that step's (to the bit); for a
//! hovering rotor, whose loads do not change round the azimuth, they
//! equal the last step's (USLL and LL, 1%: the wake is re-laid once per revolution and this
//! three-revolution run still settles; measured 0.36% and 0.59% for USLL); r/R
//! runs from the cutout to the tip.

mod common;
use common::*;
use ullt::case::Model;
use ullt::rotor::bemt::{rotor_loads, BemtOptions};

fn shrink(c: &mut ullt::case::RotorCase) {
    c.solver.sections = 12;
    c.solver.azimuth_step_deg = Some(10.0);
    c.solver.revolutions = Some(3.0);
    c.solver.wake_revolutions = Some(3.0);
    c.solver.convergence_tolerance = None;
}

#[test]
fn bemt_revolution_means_are_the_mean_of_the_steps() {
    let mut c = rotor_preset("bo105-pitch-2p");
    shrink(&mut c);
    let r = run_rotor(&c, Model::Bemt);
    let span = r.span_mean_last_rev.as_ref().expect("a full revolution ran");
    let rotor = ullt::driver::setup::rotor(&c).unwrap();
    let n = r.time_s.len();
    let spr = 36;
    let mut gamma = vec![0.0; rotor.r.len()];
    let mut inflow = vec![0.0; rotor.r.len()];
    for &t in &r.time_s[n - spr..] {
        let loads = rotor_loads(&rotor, t, BemtOptions::default()).unwrap();
        for (j, s) in loads.sections.iter().enumerate() {
            gamma[j] += s.circulation / spr as f64;
            inflow[j] += s.induced_axial / spr as f64;
        }
    }
    for j in 0..gamma.len() {
        let close = |a: f64, b: f64| (a - b).abs() <= 1e-12 * b.abs().max(1e-9);
        assert!(close(span.circulation_m2_s[j], gamma[j]), "Γ at {j}: {} vs {}", span.circulation_m2_s[j], gamma[j]);
        assert!(close(span.induced_inflow_m_s[j], inflow[j]), "v at {j}");
        assert!((span.r_over_radius[j] - rotor.r[j] / rotor.radius).abs() < 1e-15);
    }
    // At each kept azimuth (36 per revolution: every step here) the loads are that step's.
    assert_eq!(span.at_azimuth.len(), spr);
    for a in &span.at_azimuth {
        let loads = rotor_loads(&rotor, a.time_s, BemtOptions::default()).unwrap();
        let psi = (rotor.omega * a.time_s).to_degrees().rem_euclid(360.0);
        assert!((a.azimuth_deg - psi).abs() < 1e-9, "azimuth {} vs {psi}", a.azimuth_deg);
        for (j, s) in loads.sections.iter().enumerate() {
            assert_eq!(a.circulation_m2_s[j], s.circulation, "Γ at ψ = {}, section {j}", a.azimuth_deg);
            assert_eq!(a.induced_inflow_m_s[j], s.induced_axial);
        }
    }
    // Under a 2/rev pitch the last step differs from the mean: the mean is not a copy.
    let last = r.circulation_m2_s.iter().zip(&gamma).map(|(a, b)| (a - b).abs() / b.abs()).fold(0.0, f64::max);
    assert!(last > 1e-3, "the last step is not the mean ({last})");
}

#[test]
fn hover_revolution_means_equal_the_last_step() {
    let mut c = rotor_preset("bo105-hover");
    shrink(&mut c);
    for model in [Model::Usll, Model::Ll] {
        let r = run_rotor(&c, model);
        let span = r.span_mean_last_rev.as_ref().unwrap();
        let worst = |a: &[f64], b: &[f64]| {
            let scale = b.iter().fold(0.0f64, |m, x| m.max(x.abs()));
            a.iter().zip(b).map(|(x, y)| (x - y).abs() / scale).fold(0.0, f64::max)
        };
        let dg = worst(&span.circulation_m2_s, &r.circulation_m2_s);
        let da = worst(&span.induced_angle_deg, &r.induced_angle_deg);
        println!("{model:?}: Γ mean vs last step {dg:.2e}, induced angle {da:.2e} (of the largest)");
        assert!(dg < 1e-2 && da < 1e-2, "{model:?}: {dg}, {da}");
        // 10° steps: 36 a revolution, all kept (at 2.5°, every fourth of 144).
        assert_eq!(span.at_azimuth.len(), 36);
        assert!(span.r_over_radius[0] > c.rotor.root_cutout_m.unwrap() / c.rotor.radius_m);
        assert!(*span.r_over_radius.last().unwrap() < 1.0);
        // Positive inflow (downwash) over the blade in hover.
        assert!(span.induced_inflow_m_s.iter().skip(1).all(|v| *v > 0.0), "{:?}", span.induced_inflow_m_s);
    }
}

/// Issue 26 item 6: `dT/dr` and `dQ/dr` (all blades, per unit radius) over the window, summed
/// with the sections' widths, give the window's mean thrust and torque: every model, under a
/// 2/rev pitch harmonic (so the window's steps differ), 1e-12 relative (the same terms
/// summed in another order); and at each kept azimuth the step's own thrust and torque.
#[test]
fn thrust_and_torque_per_unit_radius_sum_to_the_means() {
    use ullt::solver::LiftingSystem;
    let mut c = rotor_preset("bo105-pitch-2p");
    shrink(&mut c);
    c.solver.revolutions = Some(2.0);
    let rotor = ullt::driver::setup::rotor(&c).unwrap();
    let width = &rotor.sections().width;
    let close = |a: f64, b: f64, what: &str| assert!((a - b).abs() <= 1e-12 * b.abs(), "{what}: {a} vs {b}");
    for model in [Model::Usll, Model::Ll, Model::Bemt, Model::Uvlm] {
        let mut cm = c.clone();
        cm.solver.models = vec![model];
        let r = run_rotor(&cm, model);
        let span = r.span_mean_last_rev.as_ref().expect("a full revolution ran");
        assert_eq!(span.thrust_n_per_m.len(), width.len());
        let sum = |v: &[f64]| v.iter().zip(width).map(|(x, w)| x * w).sum::<f64>();
        close(sum(&span.thrust_n_per_m), r.mean_last_rev.thrust_n, &format!("{model:?} thrust"));
        close(sum(&span.torque_nm_per_m), r.mean_last_rev.torque_nm, &format!("{model:?} torque"));
        let n = r.time_s.len();
        let last = span.at_azimuth.last().unwrap();
        assert_eq!(last.time_s, r.time_s[n - 1], "the last sample is the last step");
        close(sum(&last.thrust_n_per_m), r.thrust_n[n - 1], &format!("{model:?} last step's thrust"));
        close(sum(&last.torque_nm_per_m), r.torque_nm[n - 1], &format!("{model:?} last step's torque"));
        assert!(span.thrust_n_per_m.iter().all(|t| *t > 0.0), "{model:?}: every section lifts at 5 deg");
    }
}
