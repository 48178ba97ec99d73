//! Helpers shared by the integration tests: building shrunk cases, running one model,
//! first harmonics.

#![allow(dead_code)]

use std::f64::consts::PI;
use ullt::case::result::{ModelResult, RotorModelResult, WingModelResult};
use ullt::case::*;
use ullt::driver::Simulation;

/// A preset as a wing case.
pub fn wing_preset(name: &str) -> WingCase {
    match presets::preset(name).expect("preset exists") {
        Case::Wing(c) => c,
        Case::Rotor(_) => panic!("{name} is a rotor"),
    }
}

/// A preset as a rotor case.
pub fn rotor_preset(name: &str) -> RotorCase {
    match presets::preset(name).expect("preset exists") {
        Case::Rotor(c) => c,
        Case::Wing(_) => panic!("{name} is a wing"),
    }
}

/// Runs one model of a wing case to the end.
pub fn run_wing(case: &WingCase, model: Model) -> WingModelResult {
    validate::validate(&Case::Wing(case.clone())).expect("valid case");
    let mut sim = Simulation::new(&Case::Wing(case.clone()), model).unwrap();
    sim.run().unwrap();
    match sim.result() {
        ModelResult::Wing(r) => r,
        ModelResult::Rotor(_) => unreachable!(),
    }
}

/// Runs one model of a rotor case to the end.
pub fn run_rotor(case: &RotorCase, model: Model) -> RotorModelResult {
    validate::validate(&Case::Rotor(case.clone())).expect("valid case");
    let mut sim = Simulation::new(&Case::Rotor(case.clone()), model).unwrap();
    sim.run().unwrap();
    match sim.result() {
        ModelResult::Rotor(r) => r,
        ModelResult::Wing(_) => unreachable!(),
    }
}

/// First harmonic `(a, b)` of `x(t) ≈ x̄ + a sin ωt + b cos ωt` over the last `n` samples
/// (which must span whole periods).
pub fn first_harmonic(t: &[f64], x: &[f64], omega: f64, n: usize) -> (f64, f64) {
    let from = x.len() - n;
    let (mut a, mut b) = (0.0, 0.0);
    for i in from..x.len() {
        a += x[i] * (omega * t[i]).sin();
        b += x[i] * (omega * t[i]).cos();
    }
    (2.0 * a / n as f64, 2.0 * b / n as f64)
}

/// Prandtl's lift-curve slope of an elliptic wing, `2π AR/(AR + 2)` (1/rad).
pub fn prandtl_slope(aspect_ratio: f64) -> f64 {
    2.0 * PI * aspect_ratio / (aspect_ratio + 2.0)
}
