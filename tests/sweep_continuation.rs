//! A sweep's chains (`driver::sweep::run_sweep`): every point started from its
//! neighbour's converged run lands within its convergence tolerance of the point's single
//! run (`run_point`, started from the blade-element estimate), in fewer revolutions; the
//! chains are fixed by the point count, so the numbers do not depend on the threads (two
//! sweeps give the same bits, and a chain rerun by hand, point by point, gives them too —
//! what a page's Web Worker does).

mod common;

use common::rotor_preset;
use std::collections::BTreeMap;
use ullt::case::sweep::Parameter;
use ullt::case::{Case, Model};
use ullt::driver::run_case_continued;
use ullt::driver::sweep::{chains, point_cases, run_point, run_sweep};

/// BO-105 in hover shrunk (10 sections, 10° steps, 5 wake revolutions), LL, collective 5°
/// to 12° by 1°: 8 points, 4 chains of 2.
fn sweep_case() -> (Vec<Case>, Vec<f64>) {
    sweep_of("bo105-hover")
}

/// The preset `name` shrunk and swept as in [`sweep_case`].
fn sweep_of(name: &str) -> (Vec<Case>, Vec<f64>) {
    let mut c = rotor_preset(name);
    c.solver.models = vec![Model::Ll];
    c.solver.sections = 10;
    c.solver.azimuth_step_deg = Some(10.0);
    c.solver.wake_revolutions = Some(5.0);
    let values: Vec<f64> = (5..=12).map(f64::from).collect();
    (point_cases(&Case::Rotor(c), &Parameter::CollectiveDeg, &values).unwrap(), values)
}

#[test]
fn chains_are_fixed_by_the_point_count() {
    assert_eq!(chains(13), vec![0..4, 4..7, 7..10, 10..13]);
    assert_eq!(chains(8), vec![0..2, 2..4, 4..6, 6..8]);
    assert_eq!(chains(2), vec![0..1, 1..2]);
    assert_eq!(chains(1), vec![0..1]);
}

#[test]
fn continued_points_are_their_single_runs_within_tolerance() {
    // In steady hover every point starts at its solved steady state (`driver::steady`),
    // from its neighbour's state or from the estimate alike, and takes the fewest
    // revolutions either way; under a 2/rev pitch harmonic the runs march, and the
    // continued points take fewer revolutions than their single runs.
    let (chain, single) = chain_and_single_revolutions("bo105-hover");
    assert!(chain <= single, "steady hover, revolutions: chain {chain}, single {single}");
    let (chain, single) = chain_and_single_revolutions("bo105-pitch-2p");
    assert!(chain < single, "2/rev pitch, revolutions: chain {chain}, single {single}");
}

/// Checks every point of [`sweep_of`]`(name)`'s sweep against its single run (thrust
/// within the tolerance, torque within twice it, a chain's first point bit for bit);
/// returns the revolutions the chains and the single runs took.
fn chain_and_single_revolutions(name: &str) -> (f64, f64) {
    let (points, values) = sweep_of(name);
    let swept = run_sweep(&points, &values, &|_, _| {}).unwrap();
    let (mut revs_single, mut revs_chain) = (0.0, 0.0);
    for (k, (p, c)) in swept.iter().zip(&points).enumerate() {
        let single = run_point(c, values[k]).unwrap();
        let (a, b) = (&p.models["ll"], &single.models["ll"]);
        assert!(a.convergence.converged && b.convergence.converged, "point {k}");
        let tol = a.convergence.tolerance.unwrap();
        let rel = (a.mean_last_rev.thrust_n - b.mean_last_rev.thrust_n).abs() / b.mean_last_rev.thrust_n;
        assert!(
            rel <= tol,
            "point {k} ({} deg): chain {} N, single {} N",
            values[k],
            a.mean_last_rev.thrust_n,
            b.mean_last_rev.thrust_n
        );
        let relq = (a.mean_last_rev.torque_nm - b.mean_last_rev.torque_nm).abs() / b.mean_last_rev.torque_nm;
        assert!(relq <= 2.0 * tol, "point {k}: torque {relq}");
        revs_chain += a.convergence.revolutions_run;
        revs_single += b.convergence.revolutions_run;
        // A chain's first point is its single run, bit for bit.
        if chains(points.len()).iter().any(|r| r.start == k) {
            assert_eq!(p.models, single.models, "point {k} starts its chain");
        }
    }
    println!("{name}: revolutions, chains {revs_chain}, single runs {revs_single}");
    (revs_chain, revs_single)
}

#[test]
fn a_chain_gives_the_same_bits_however_it_is_run() {
    let (points, values) = sweep_case();
    let a = run_sweep(&points, &values, &|_, _| {}).unwrap();
    let b = run_sweep(&points, &values, &|_, _| {}).unwrap();
    let strip = |v: &[ullt::driver::sweep::SweepPoint]| v.iter().map(|p| p.models.clone()).collect::<Vec<_>>();
    assert_eq!(strip(&a), strip(&b));
    // The second chain by hand, one point after the other, as a page worker runs it.
    let range = chains(points.len())[1].clone();
    let mut from = BTreeMap::new();
    for i in range {
        let (r, e, hand) = run_case_continued(&points[i], &from).unwrap();
        assert!(e.is_none());
        from = hand.into_iter().collect();
        let ullt::case::result::ModelResult::Rotor(m) = &r.models["ll"] else { unreachable!() };
        assert_eq!(m.mean_last_rev, a[i].models["ll"].mean_last_rev, "point {i}");
    }
}
