//! The time-marched free wake rolled up beyond its near wake (`solver.free_wake_roll_up`,
//! `wake::model::FreeWake`'s docs, *The rolled-up far wake*).
//!
//! - A row that reaches the near-wake age rolls each band of span nodes into one point, the
//!   band's centroid of trailed vorticity of the band's sign (Betz), its last velocities
//!   and rates with the same weights; a hand computation on a small row.
//! - On the deterministic case (the proprotor in axial flight, whose wake the freestream
//!   carries away: README, the free wake's study), the rolled-up wake gives the full
//!   lattice's mean thrust and torque within 1e-3 (the tree code's own tolerance is 2e-3);
//!   measured +6.3e-5 and +4.9e-5 at 10 sections, 5° (its free vortices' nodes every 10°
//!   past the first blade passage and 30°, the rows between them linear in age), −6e-6
//!   and −8e-6 at 15 sections, 5° (`ullt run`, README).
//! - The setting belongs to a rotor's time-marched free wake: refused on a prescribed wake,
//!   on a wing, and as `false` with the relaxation (which always rolls up).

mod common;
use common::*;
use glam::DVec3;
use ullt::case::{validate, Case, FreeWakeMethod, Model, WakeKind};
use ullt::wake::lattice::WakeRow;
use ullt::wake::model::RollUp;

#[test]
fn a_row_rolls_each_band_into_its_centroid_of_trailed_vorticity() {
    // 6 nodes, 5 sections; the split after section 3 (peak), one inboard band.
    let pos: Vec<DVec3> = (0..6).map(|k| DVec3::new(k as f64, 0.1 * k as f64, 0.0)).collect();
    let gamma = vec![1.0, 2.0, 3.0, 4.0, 1.0];
    let vel: Vec<DVec3> = (0..6).map(|k| DVec3::new(0.0, 0.0, -(k as f64))).collect();
    let mut row = WakeRow { pos: pos.clone(), vel_prev: Some(vel.clone()), rate: Some(vel.clone()), gamma, alt: None };
    RollUp { peak_section: 3, root_bands: 1, blades: 2 }.apply(&mut row);
    // Trailed strengths G_{k-1} - G_k: node 0: -1, 1: -1, 2: -1, 3: -1, 4: +3, 5: +1.
    // Inboard band 0..=3 (sign -, weights 1 each): centroid of nodes 0-3. Tip band 4..6
    // (sign +, weights 3 and 1).
    let inboard = (pos[0] + pos[1] + pos[2] + pos[3]) / 4.0;
    let tip = (pos[4] * 3.0 + pos[5]) / 4.0;
    for k in 0..4 {
        assert!((row.pos[k] - inboard).length() < 1e-15, "node {k}: {:?} against {inboard:?}", row.pos[k]);
    }
    for k in 4..6 {
        assert!((row.pos[k] - tip).length() < 1e-15, "node {k}: {:?} against {tip:?}", row.pos[k]);
    }
    let tip_velocity = (vel[4] * 3.0 + vel[5]) / 4.0;
    assert!((row.vel_prev.as_ref().unwrap()[5] - tip_velocity).length() < 1e-15);
    assert!((row.rate.as_ref().unwrap()[4] - tip_velocity).length() < 1e-15);
    // A band whose nodes trail of both signs is weighted by the band's sign only: node 4
    // of 0..=4 trails +3, against -4 in all, so it takes no weight.
    let mut row =
        WakeRow { pos: pos.clone(), vel_prev: None, rate: None, gamma: vec![1.0, 2.0, 3.0, 4.0, 1.0], alt: None };
    RollUp { peak_section: 4, root_bands: 1, blades: 2 }.apply(&mut row);
    assert!((row.pos[4] - inboard).length() < 1e-15, "{:?}", row.pos[4]);
    assert_eq!(row.pos[5], pos[5], "a one-node tip band stays where it is");
}

#[test]
fn the_rolled_up_wake_keeps_the_proprotors_loads() {
    let mut c = rotor_preset("proprotor-axial");
    c.solver.models = vec![Model::Usll];
    c.solver.sections = 10;
    c.solver.azimuth_step_deg = Some(5.0);
    c.solver.revolutions = Some(3.0);
    c.solver.wake_revolutions = Some(3.0);
    c.solver.convergence_tolerance = None;
    c.solver.wake = WakeKind::Free;
    c.solver.free_wake_revolutions = Some(1.0);
    // The full lattice (the reference; the rolled-up wake is the default since session 19).
    c.solver.free_wake_roll_up = Some(false);
    let full = run_rotor(&c, Model::Usll).mean_last_rev;
    c.solver.free_wake_roll_up = Some(true);
    let rolled = run_rotor(&c, Model::Usll).mean_last_rev;
    let (dt, dq) = (rolled.thrust_n / full.thrust_n - 1.0, rolled.torque_nm / full.torque_nm - 1.0);
    println!(
        "full lattice {:.3} N {:.3} N m, rolled up {:.3} N {:.3} N m ({dt:+.1e}, {dq:+.1e})",
        full.thrust_n, full.torque_nm, rolled.thrust_n, rolled.torque_nm
    );
    assert!(dt.abs() < 1e-3 && dq.abs() < 1e-3, "thrust {dt:+e}, torque {dq:+e}");
    assert!(dt != 0.0 || dq != 0.0, "the roll-up changed nothing: is it on?");
}

#[test]
fn the_roll_up_is_a_rotors_time_marched_setting() {
    let mut c = rotor_preset("bo105-hover");
    c.solver.free_wake_roll_up = Some(true);
    let e = validate::validate(&Case::Rotor(c.clone())).expect_err("a prescribed wake has no roll-up setting");
    assert!(format!("{e:?}").contains("solver.free_wake_roll_up"), "{e:?}");
    c.solver.wake = WakeKind::Free;
    assert!(validate::validate(&Case::Rotor(c.clone())).is_ok());
    c.solver.free_wake_method = Some(FreeWakeMethod::Relaxation);
    assert!(validate::validate(&Case::Rotor(c.clone())).is_ok(), "the relaxation rolls up anyway");
    c.solver.free_wake_roll_up = Some(false);
    let e = validate::validate(&Case::Rotor(c)).expect_err("the relaxation cannot keep the full lattice");
    assert!(format!("{e:?}").contains("always rolls"), "{e:?}");
    let mut w = wing_preset("wing-heave");
    w.solver.wake = WakeKind::Free;
    w.solver.free_wake_roll_up = Some(true);
    let e = validate::validate(&Case::Wing(w)).expect_err("a wing keeps its lattice");
    assert!(format!("{e:?}").contains("solver.free_wake_roll_up"), "{e:?}");
}
