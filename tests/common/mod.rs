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
    run_rotor_with(case, model, Simulation::new)
}

/// [`run_rotor`] from the blade-element estimate alone (`Simulation::new_estimated`): the
/// march, without the solved steady start of a steady rotor (`driver::steady`).
pub fn run_rotor_estimated(case: &RotorCase, model: Model) -> RotorModelResult {
    run_rotor_with(case, model, Simulation::new_estimated)
}

/// Runs one model of a rotor case, built by `build`, to the end.
fn run_rotor_with(
    case: &RotorCase,
    model: Model,
    build: fn(&Case, Model) -> Result<Simulation, String>,
) -> RotorModelResult {
    let case = Case::Rotor(case.clone());
    validate::validate(&case).expect("valid case");
    let mut sim = build(&case, model).unwrap();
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

/// `wing-heave` (the AR-4 elliptic wing) in harmonic heave at the span-based reduced
/// frequency `ν = ω (s/2)/U`, 30 sections, 48 steps a period, 4 periods (8 above ν = 0.5),
/// run with `model` alone: the lift per unit heave rate, `|C_L|/(ω h₀/U)`, from the first
/// harmonic of the last period (Sclavounos' quantity; `wing_heave_sclavounos`,
/// `uvlm_heave_sclavounos`).
pub fn ar4_lift_per_heave_rate(nu: f64, model: Model) -> f64 {
    let mut c = wing_preset("wing-heave");
    let s = c.wing.span_m;
    let u = c.operation.freestream_m_s;
    assert!((4.0 * s / (PI * c.wing.root_chord_m) - 4.0).abs() < 1e-12, "AR 4");
    let omega = nu * u / (0.5 * s);
    let h0 = 0.01;
    c.motion.heave[0].frequency_hz = omega / (2.0 * PI);
    c.motion.heave[0].amplitude_m = h0;
    let (per_period, periods) = (48u32, if nu < 0.5 { 4 } else { 8 });
    c.solver.sections = 30;
    c.solver.models = vec![model];
    c.solver.time_step_s = Some(2.0 * PI / omega / per_period as f64);
    c.solver.steps = Some(per_period * periods);
    let r = run_wing(&c, model);
    let (a, b) = first_harmonic(&r.time_s, &r.cl, omega, per_period as usize);
    let v = (a * a + b * b).sqrt() / (omega * h0 / u);
    println!("nu {nu} {model:?}: |C_L|/(hdot/U) = {v:.3}");
    v
}

/// An induced field that induces nothing (a prescribed wake never samples it).
pub struct NoField;

impl ullt::wake::model::InducedField for NoField {
    fn sampler<'a>(
        &'a self,
        _wake: &'a ullt::wake::lattice::WakeLattice,
    ) -> Box<dyn Fn(glam::DVec3) -> glam::DVec3 + 'a> {
        Box::new(|_| glam::DVec3::ZERO)
    }
}

/// `bo105-hover` shrunk (12 sections, 10°, 40 revolutions, 8 kept, no stop rule) on the
/// prescribed shape `shape`: the semi-empirical wakes' iteration check.
pub fn small_shaped_hover(shape: &str) -> Case {
    let mut c = rotor_preset("bo105-hover");
    c.solver.sections = 12;
    c.solver.azimuth_step_deg = Some(10.0);
    c.solver.revolutions = Some(40.0);
    c.solver.wake_revolutions = Some(8.0);
    c.solver.convergence_tolerance = None;
    c.solver.prescribed_wake = Some(PrescribedShape::new(shape));
    Case::Rotor(c)
}

/// The semi-empirical wakes' laying check: a 4-blade rotor of R = 2 m at Ω = 100 rad/s,
/// 5° steps, σ = 0.077, θ_tw = −8°, axial speed `v_climb` (m/s), start inflow 8 m/s; a
/// trailing edge of 6 nodes along x (root 0.5 m … tip 2 m, 0.02 m above the disk), peak
/// circulation at section 3 (nodes 4 and 5 follow the tip vortex); 150 rows released.
pub struct LaidWake {
    pub radius: f64,
    pub omega: f64,
    pub v_climb: f64,
    pub dt: f64,
    pub r0: [f64; 6],
    /// The thrust coefficient of the start inflow, `2ρA v (v + V∞)/(ρA(ΩR)²)`.
    pub ct_start: f64,
    pub wake: ullt::wake::model::PrescribedWake,
    pub lattice: ullt::wake::lattice::WakeLattice,
}

impl LaidWake {
    pub const TWIST_DEG: f64 = -8.0;
    pub const SOLIDITY: f64 = 0.077;
    pub const TIP_FROM: usize = 4;

    pub fn new(formulas: ullt::wake::model::SemiEmpirical, v_climb: f64) -> Self {
        Self::split_at(formulas, v_climb, 3.0)
    }

    /// [`Self::new`] with the split at `peak_position` (sections; `LandgrebeRotor::peak_position`).
    pub fn split_at(formulas: ullt::wake::model::SemiEmpirical, v_climb: f64, peak_position: f64) -> Self {
        use ullt::wake::model::{LandgrebeRotor, MomentumInflow, PrescribedWake, Release, WakeModel};
        let (radius, omega) = (2.0, 100.0);
        let dt = (5.0f64).to_radians() / omega;
        let (rho, area) = (1.225, PI * radius * radius);
        let momentum = MomentumInflow::new(rho, area, v_climb, 72, 8.0);
        let rotor = LandgrebeRotor {
            radius,
            blades: 4,
            solidity: Self::SOLIDITY,
            twist_deg: Self::TWIST_DEG,
            tip_speed: omega * radius,
            peak_section: 3,
            peak_position,
        };
        let freestream = -glam::DVec3::Z * v_climb;
        let mut wake = PrescribedWake::semi_empirical(freestream, glam::DVec3::Z, omega, momentum, rotor, formulas);
        let ct_start = 2.0 * rho * area * 8.0 * (8.0 + v_climb) / (rho * area * (omega * radius).powi(2));
        let r0 = [0.5, 1.0, 1.5, 1.8, 1.95, 2.0];
        let te: Vec<glam::DVec3> = r0.iter().map(|&r| glam::DVec3::new(r, 0.0, 0.02)).collect();
        let gamma = [1.0, 2.0, 2.5, 3.0, 1.0];
        let mut lattice = ullt::wake::lattice::WakeLattice::default();
        for _ in 0..150 {
            let release = Release { te: &te, gamma: &gamma, max_rows: 150, dt };
            wake.advance(&mut lattice, &release, &NoField);
        }
        Self { radius, omega, v_climb, dt, r0, ct_start, wake, lattice }
    }

    /// The largest gap (m) of rows 0 (age 1 step), 10, 17 (just before the first blade
    /// passage 2π/N_b = 18 steps), 18, 40, 149 (2 revolutions) from the shape written out
    /// again: tip vortex radius `r(A + (1 − A)e^{−Λψ_w})`, `r` running from the node's `r₀`
    /// to the tip's in the first 20° (the roll-up), and depth `R·two(k₁, k₂)`,
    /// inboard sheet depth `r₀·two(κ₁, κ₂)`, on top of the climb's `V∞ t`, each node on the
    /// helix's azimuth. Asserts radius and depth of every node to `tol` (m) on the way.
    pub fn worst_gap(&self, a: f64, lambda: f64, k: [f64; 2], kappa: [f64; 2], tol: f64) -> f64 {
        let mut worst: f64 = 0.0;
        for i in [0usize, 10, 17, 18, 40, 149] {
            let age = (i + 1) as f64 * self.dt;
            let psi = self.omega * age;
            let turn = -self.omega * i as f64 * self.dt;
            let f = a + (1.0 - a) * (-lambda * psi).exp();
            let passage = PI / 2.0;
            let two = |r: [f64; 2]| if psi <= passage { r[0] * psi } else { r[0] * passage + r[1] * (psi - passage) };
            // The tip side rolls up onto the tip node by 20° of wake age, linearly.
            let w = (psi / 20f64.to_radians()).min(1.0);
            let tip = self.r0[self.r0.len() - 1];
            for (n, &r0) in self.r0.iter().enumerate() {
                let p = self.lattice.rows[i].pos[n];
                let r = if n >= Self::TIP_FROM { r0 + (tip - r0) * w } else { r0 };
                let depth = if n >= Self::TIP_FROM { two(k) } else { r / self.radius * two(kappa) };
                let want = glam::DVec3::new(
                    r * f * turn.cos(),
                    r * f * turn.sin(),
                    0.02 + self.radius * depth - self.v_climb * age,
                );
                worst = worst.max((p - want).length());
                assert!(((p.x * p.x + p.y * p.y).sqrt() - r * f).abs() < tol, "row {i} node {n}: radius");
                assert!((p.z - want.z).abs() < tol, "row {i} node {n}: depth");
            }
        }
        worst
    }
}
