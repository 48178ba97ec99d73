//! A lightly loaded hovering rotor's mean induced inflow, computed by Biot-Savart from its
//! helical vortex lattice at the blades, agrees with momentum theory's `λ = √(C_T/2)`
//! (Glauert; Leishman, *Principles of Helicopter Aerodynamics*, Eq. 2.15): the area-weighted
//! mean inflow over the blade is within 8% of `√(T/(2ρA))` for the thrust the rotor makes.
//! The remaining deficit is expected and one-sided: Prandtl's tip loss (4 blades) and the
//! finite wake (12 revolutions, ≈ 3 R deep, whose end lowers the inflow at the disk by
//! ≈ 1 − L/√(L² + R²) ≈ 4%) both reduce the inflow at the blades below the ideal value.

mod common;
use common::*;
use ullt::case::Model;
use ullt::solver::LiftingSystem;

#[test]
fn mean_inflow_follows_momentum_theory() {
    let mut c = rotor_preset("bo105-hover");
    c.operation.collective_deg = 3.0;
    c.solver.sections = 20;
    c.solver.azimuth_step_deg = Some(5.0);
    c.solver.revolutions = Some(12.0);
    c.solver.wake_revolutions = Some(12.0);
    let setup = ullt::driver::setup::rotor(&c).unwrap();
    let width = setup.sections().width.clone();
    let r = run_rotor(&c, Model::Usll);
    let (mut num, mut den) = (0.0, 0.0);
    for ((&rj, &eps), &w) in r.r_m.iter().zip(&r.induced_angle_deg).zip(&width) {
        let v = setup.omega * rj * eps.to_radians();
        num += v * rj * w;
        den += rj * w;
    }
    let mean = num / den;
    let t = r.mean_last_rev.thrust_n;
    let area = std::f64::consts::PI * c.rotor.radius_m * c.rotor.radius_m;
    let momentum = (t / (2.0 * c.operation.air_density_kg_m3 * area)).sqrt();
    let ct = t / (c.operation.air_density_kg_m3 * area * (setup.omega * c.rotor.radius_m).powi(2));
    println!(
        "T = {t:.1} N, C_T = {ct:.5}: lattice mean inflow {mean:.3} m/s, momentum {momentum:.3} m/s (λ = {:.5} vs √(C_T/2) = {:.5}), ratio {:.3}",
        mean / (setup.omega * c.rotor.radius_m),
        (ct / 2.0).sqrt(),
        mean / momentum
    );
    assert!(ct < 0.004, "lightly loaded");
    assert!(mean / momentum > 0.92 && mean / momentum <= 1.0, "ratio {}", mean / momentum);
}
