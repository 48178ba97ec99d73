//! The `bo105-hover` preset (seed Table 1 with the NACA 23012 mean line, θ75 = 5°, the
//! HELINOISE 40% BO-105 model rotor): USLL and LL give the same steady thrust within 2%
//! (the seed: "same values achieved with the LL model (which is to be expected in steady
//! conditions)"); the thrust and torque are printed against the measured 3254 N / 457 Nm.
//!
//! The physically sourced inputs (thin-airfoil lift slope and zero-lift angle, the NACA
//! Rep. 716 drag polar) are known to fall short of the measured thrust: DESIGN.md's
//! blade-element estimate is about 15% under. This test only bounds the gap by 20%
//! (a sanity band, not an accuracy claim); the README reports the numbers and their
//! convergence.

mod common;
use common::*;
use ullt::case::result::ModelResult;
use ullt::case::Case;

#[test]
fn bo105_hover_usll_equals_ll() {
    let case = Case::Rotor(rotor_preset("bo105-hover"));
    let (result, error) = ullt::driver::run_case(&case).unwrap();
    assert!(error.is_none());
    let mean = |k: &str| match &result.models[k] {
        ModelResult::Rotor(r) => (r.mean_last_rev.thrust_n, r.mean_last_rev.torque_nm),
        ModelResult::Wing(_) => unreachable!(),
    };
    let (tu, qu) = mean("usll");
    let (tl, ql) = mean("ll");
    println!("USLL T = {tu:.1} N, Q = {qu:.1} Nm; LL T = {tl:.1} N, Q = {ql:.1} Nm; measured 3254 N, 457 Nm");
    println!("USLL vs measured: T {:+.1}%, Q {:+.1}%", 100.0 * (tu / 3254.0 - 1.0), 100.0 * (qu / 457.0 - 1.0));
    assert!((tu / tl - 1.0).abs() < 0.02, "USLL {tu} vs LL {tl}");
    assert!((qu / ql - 1.0).abs() < 0.02, "USLL {qu} vs LL {ql}");
    assert!((tu / 3254.0 - 1.0).abs() < 0.20, "thrust {tu} outside the sanity band");
}
