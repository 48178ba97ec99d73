//! The free wake runs `bo105-pitch-2p` for 5 revolutions without blowing up: every thrust
//! and every wake node stays finite, the last revolution's thrust stays between 0.2 and
//! 1.6 times the prescribed-wake mean (the 2/rev pitch alone swings it by about ±33%), the
//! wake descends below the disk, and the mean thrust is within 25% of the prescribed
//! wake's: a sanity band, not an accuracy claim. Measured: −18.2%, with a last-revolution
//! swing of −51%/+70% about the free wake's own mean. (Until the far wake was merged in chords of at most 20° of azimuth
//! it was merged in 160° chords at this step, and the two wakes agreed within 5%; with a
//! faithful far wake the free wake's tip vortices, which pass closer under the next blade
//! than the helix's, take more thrust. How close is the free-wake issue's study.)
//! Both start impulsively (a free wake always does; the prescribed run is started so with
//! `Simulation::new_impulsive` so that both have built 5 revolutions of wake).
//! Shrunk to 10 sections and 10° steps so that the O(N²) free wake stays short.

mod common;
use common::*;
use ullt::case::{Case, Model, WakeKind};
use ullt::driver::Simulation;

#[test]
fn free_wake_runs_five_revolutions() {
    let mut c = rotor_preset("bo105-pitch-2p");
    c.solver.sections = 10;
    c.solver.azimuth_step_deg = Some(10.0);
    c.solver.revolutions = Some(5.0);
    c.solver.wake_revolutions = Some(5.0);
    c.solver.convergence_tolerance = None;
    let mut reference = Simulation::new_impulsive(&Case::Rotor(c.clone()), Model::Usll).unwrap();
    reference.run().unwrap();
    let prescribed = match reference.result() {
        ullt::case::result::ModelResult::Rotor(r) => r,
        _ => unreachable!(),
    };
    c.solver.wake = WakeKind::Free;
    let mut sim = Simulation::new(&Case::Rotor(c.clone()), Model::Usll).unwrap();
    sim.run().unwrap();
    let free = match sim.result() {
        ullt::case::result::ModelResult::Rotor(r) => r,
        _ => unreachable!(),
    };
    let (xyz, gamma) = sim.wake_segments();
    let lowest = xyz.chunks(3).map(|p| p[2]).fold(0.0f32, f32::min);
    let pm = prescribed.mean_last_rev.thrust_n;
    let fm = free.mean_last_rev.thrust_n;
    println!(
        "prescribed mean T {pm:.1} N, free {fm:.1} N ({:+.1}%), lowest wake node z = {lowest:.2} m",
        100.0 * (fm / pm - 1.0)
    );
    let last_rev = &free.thrust_n[free.thrust_n.len() - 36..];
    let (lo, hi) = last_rev.iter().fold((f64::MAX, f64::MIN), |(a, b), &t| (a.min(t), b.max(t)));
    println!("free wake, last revolution: thrust {lo:.1} … {hi:.1} N");
    assert!(free.thrust_n.iter().all(|t| t.is_finite()));
    assert!(lo > 0.2 * pm && hi < 1.6 * pm, "last revolution {lo} … {hi} N against {pm} N");
    assert!((fm / pm - 1.0).abs() < 0.25, "free-wake mean {fm} vs prescribed {pm}");
    assert!(gamma.iter().all(|g| g.is_finite()) && xyz.iter().all(|v| v.is_finite()));
    assert!(lowest < -0.5, "the free wake descends");
}
