//! The influence kernels of a rigid wake (`solver/kernels.rs`) give the direct Biot-Savart
//! sums' numbers: the known wake's normal velocity at every probe agrees to 1e-10 relative
//! (of the largest sample) on the same geometry, while the wake grows, once it is full and
//! after the rotor's inflow changed (a new epoch); and whole runs agree to 1e-9 relative
//! in thrust (wing: lift). Both paths evaluate the same filaments with the same function
//! (`Solver::sample_known`), so only the summation order differs: rounding.
//! Shrunk cases (12 sections, 10° steps) keep the direct sums short. The semi-empirical
//! shapes (`solver.prescribed_wake: "landgrebe"` and `"kocurek-tangler"`, re-laid every
//! revolution from the rotor's `C_T`) are checked alike, and so is a wake sampling that
//! keeps the shed filaments of one blade class only (`WakeSampling::own_shed`,
//! `other_shed`: blade 0's own, or the other blades'). So is the relaxed free wake, whose
//! far rows lay every trailed filament of a band on one line (the kernels evaluate each
//! distinct filament once and skip the zero rows of a column: both exact).

mod common;
use common::*;
use ullt::case::{Case, FreeWakeMethod, Model, PrescribedShape, RotorCase, WakeKind};
use ullt::driver::{setup, Simulation};
use ullt::rotor::Rotor;
use ullt::solver::{Influence, LiftingSystem, SectionModel, Solver, WakeSampling};

fn relative_gap(a: &[f64], b: &[f64]) -> f64 {
    let scale = b.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    let gap = a.iter().zip(b).fold(0.0f64, |m, (x, y)| m.max((x - y).abs()));
    gap / scale
}

fn small_rotor(name: &str) -> Case {
    let mut c = rotor_preset(name);
    c.solver.sections = 12;
    c.solver.azimuth_step_deg = Some(10.0);
    c.solver.revolutions = Some(4.0);
    c.solver.wake_revolutions = Some(3.0);
    Case::Rotor(c)
}

fn small_shaped(name: &str, shape: &str) -> Case {
    let Case::Rotor(mut c) = small_rotor(name) else { unreachable!() };
    c.solver.prescribed_wake = Some(PrescribedShape::new(shape));
    Case::Rotor(c)
}

fn small_landgrebe(name: &str) -> Case {
    small_shaped(name, "landgrebe")
}

fn small_kocurek_tangler(name: &str) -> Case {
    small_shaped(name, "kocurek-tangler")
}

/// The rotor of `name`, shrunk, on the relaxed free wake (its bands rolled up from the
/// near wake's end: most far-wake filaments coincide). The wake's velocities are summed
/// exactly (`tree_theta` 0): the tree code's choice to open a cell or not is a step in
/// the nodes' places, and a rounding's difference between the two paths flipped one at
/// the third update (bo105-hover: thrust 1.2e-6 apart from there on, the samples on one
/// geometry still 1e-13).
fn small_relaxed(name: &str) -> Case {
    let Case::Rotor(mut c) = small_rotor(name) else { unreachable!() };
    c.solver.wake = WakeKind::Free;
    c.solver.free_wake_method = Some(FreeWakeMethod::Relaxation);
    c.solver.free_wake_revolutions = Some(2.0);
    c.solver.tree_theta = Some(0.0);
    Case::Rotor(c)
}

#[test]
fn kernel_samples_equal_direct_sums() {
    for (name, case) in [
        ("bo105-pitch-2p", small_rotor("bo105-pitch-2p")),
        ("proprotor-axial", small_rotor("proprotor-axial")),
        ("bo105-pitch-2p landgrebe", small_landgrebe("bo105-pitch-2p")),
        ("proprotor-axial landgrebe", small_landgrebe("proprotor-axial")),
        ("bo105-pitch-2p kocurek-tangler", small_kocurek_tangler("bo105-pitch-2p")),
        ("proprotor-axial kocurek-tangler", small_kocurek_tangler("proprotor-axial")),
        ("bo105-hover relaxed", small_relaxed("bo105-hover")),
        ("proprotor-axial relaxed", small_relaxed("proprotor-axial")),
    ] {
        for model in [Model::Usll, Model::Ll] {
            let mut sim = Simulation::new(&case, model).unwrap();
            let mut worst: f64 = 0.0;
            // Steps 1 (empty wake), 20 (growing, cut group), 36, 37 (an inflow update:
            // a new epoch), 110 (full wake, 3 revolutions kept).
            for stop in [0, 19, 35, 36, 109] {
                sim.advance(stop - sim.steps_done()).unwrap();
                let k = sim.known_wake_influence(Influence::Kernels);
                let d = sim.known_wake_influence(Influence::Direct);
                if d.iter().all(|x| *x == 0.0) {
                    assert!(k.iter().all(|x| *x == 0.0), "{name} {model:?}: empty wake");
                    continue;
                }
                let gap = relative_gap(&k, &d);
                worst = worst.max(gap);
                assert!(gap < 1e-10, "{name} {model:?} after {stop} steps: kernels differ by {gap:e}");
            }
            if let ullt::case::result::ModelResult::Rotor(r) = sim.result() {
                // Landgrebe's and Kocurek & Tangler's shapes split between two sections
                // here: the lattice is laid twice (`WakeLattice::share`).
                if let Some(t) =
                    r.tip_vortex.as_deref().filter(|_| name.contains("landgrebe") || name.contains("kocurek"))
                {
                    assert!(t.split_share > 0.0 && t.split_share < 1.0, "{name}: split share {}", t.split_share);
                }
            }
            println!("{name} {model:?}: largest relative gap kernels vs direct {worst:.2e}");
        }
    }
}

#[test]
fn kernel_runs_equal_direct_runs() {
    let rotor = small_rotor("bo105-pitch-2p");
    let mut wing = wing_preset("wing-heave");
    wing.solver.sections = 16;
    wing.solver.steps = Some(120);
    for case in [
        rotor,
        small_landgrebe("bo105-pitch-2p"),
        small_kocurek_tangler("bo105-pitch-2p"),
        small_relaxed("bo105-hover"),
        Case::Wing(wing),
    ] {
        for model in [Model::Usll, Model::Ll] {
            let mut fast = Simulation::new(&case, model).unwrap();
            let mut slow = Simulation::new(&case, model).unwrap();
            slow.set_influence(Influence::Direct);
            fast.run().unwrap();
            slow.run().unwrap();
            let h = |s: &Simulation| -> Vec<f64> {
                let j = s.history_json();
                let key = if j.get("thrust_n").is_some() { "thrust_n" } else { "lift_n" };
                j[key].as_array().unwrap().iter().map(|v| v.as_f64().unwrap()).collect()
            };
            let (a, b) = (h(&fast), h(&slow));
            assert_eq!(a.len(), b.len());
            let gap = relative_gap(&a, &b);
            println!("{} {model:?}: {} steps, largest relative gap {gap:.2e}", case.name(), a.len());
            assert!(gap < 1e-9, "{} {model:?}: kernel run differs from direct by {gap:e}", case.name());
        }
    }
}

/// `c`'s rotor on `model` sampling the wake as `sampling`, started on its developed wake.
fn rotor_solver(c: &RotorCase, model: SectionModel, sampling: WakeSampling) -> Solver<Rotor> {
    let rotor = setup::rotor(c).unwrap();
    let st = setup::rotor_stepping(c, rotor.omega);
    let num = setup::numerics(&c.solver, st.dt, st.wake_rows, st.merging, &rotor.sections().semichord);
    let wake = setup::rotor_wake(c, &rotor, st.steps_per_rev);
    let (rho, q0) = (rotor.rho, rotor.blade_element_q(wake.inflow()));
    let mut s = Solver::new(rotor, model, num, rho, wake).with_sampling(sampling);
    assert!(s.start_steady(&q0));
    s
}

#[test]
fn kernel_samples_equal_direct_sums_with_one_blade_class_of_shed_filaments() {
    let Case::Rotor(c) = small_rotor("bo105-pitch-2p") else { unreachable!() };
    for (own_shed, other_shed) in [(true, false), (false, true)] {
        for model in [SectionModel::Usll, SectionModel::Ll] {
            let sampling = WakeSampling { own_shed, other_shed, ..model.sampling() };
            let mut s = rotor_solver(&c, model, sampling);
            let mut plain = rotor_solver(&c, model, model.sampling());
            let mut worst: f64 = 0.0;
            // Steps 1, 36, 37 (an inflow update: a new epoch), 60.
            for stop in [0, 35, 36, 59] {
                while s.steps_done() < stop {
                    s.step().unwrap();
                    plain.step().unwrap();
                }
                let k = s.known_wake_influence(Influence::Kernels);
                let d = s.known_wake_influence(Influence::Direct);
                let gap = relative_gap(&k, &d);
                worst = worst.max(gap);
                assert!(gap < 1e-10, "{model:?} {sampling:?} after {stop} steps: kernels differ by {gap:e}");
            }
            // The class sampled or not changes what the blade sees.
            let p = plain.known_wake_influence(Influence::Direct);
            let d = s.known_wake_influence(Influence::Direct);
            let change = relative_gap(&d, &p);
            assert!(change > 1e-6, "{model:?} {sampling:?}: the sampling changed nothing ({change:e})");
            println!("{model:?} own_shed {own_shed} other_shed {other_shed}: kernels vs direct {worst:.2e}, against the model's own sampling {change:.2e}");
        }
    }
}

#[test]
fn a_periodic_wakes_blended_kernels_equal_the_blended_direct_sums() {
    // `bo105-pitch-2p` shrunk on the periodic relaxed wake: 36 steps a revolution, a
    // period of 18, three phases 6 steps apart. The blade sees the phases' fields blended
    // with the step's weights (`WakeModel::rigid_phases`): the kernels blend each phase's
    // kernel sums, the direct path each phase's wake summed alone; equal to rounding
    // (1e-10, as above), at a phase's own instant and between two. (Whole runs are not
    // compared: this shrunk periodic relaxation does not settle, and the two paths'
    // rounding grows to 8e-4 of the thrust within its four revolutions.)
    let case = small_relaxed("bo105-pitch-2p");
    for model in [Model::Usll, Model::Ll] {
        let mut sim = Simulation::new(&case, model).unwrap();
        let (mut at_phases, mut between) = (0.0f64, 0.0f64);
        for stop in [0, 35, 77, 80, 83, 86, 89, 92] {
            sim.advance(stop - sim.steps_done()).unwrap();
            let k = sim.known_wake_influence(Influence::Kernels);
            let d = sim.known_wake_influence(Influence::Direct);
            if d.iter().all(|x| *x == 0.0) {
                continue;
            }
            let gap = relative_gap(&k, &d);
            // The solver poses the blade next at step `stop + 1`.
            if (stop + 1) % 6 == 0 {
                at_phases = at_phases.max(gap);
            } else {
                between = between.max(gap);
            }
        }
        println!("{model:?}: kernels vs direct at the phases {at_phases:.2e}, between {between:.2e}");
        assert!(at_phases < 1e-10 && between < 1e-10, "{model:?}: {at_phases:e}, {between:e}");
    }
}
