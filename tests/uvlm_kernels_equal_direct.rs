//! The lifting surface's per-row wake kernels (the prescribed wake's fast path) give the
//! direct Biot-Savart sums' numbers: the known wake's normal velocity at every collocation
//! point agrees to 1e-12 relative (of the largest sample) while the wake grows, and after
//! it has dropped rows (the oldest ring's closing filament then comes out of the kernel
//! sum); whole runs agree to 1e-10 in lift. The two paths sum the same filaments grouped
//! differently (a ring's four sides against the lattice's merged filaments): rounding.
//! And the LU solve of the surface equals Gaussian elimination on the same system.

mod common;
use common::*;
use ullt::case::{Case, Model};
use ullt::driver::Simulation;
use ullt::solver::{solve_dense, Influence, LuFactors};

fn relative_gap(a: &[f64], b: &[f64]) -> f64 {
    let scale = b.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    let gap = a.iter().zip(b).fold(0.0f64, |m, (x, y)| m.max((x - y).abs()));
    gap / scale
}

fn heave_case(wake_rows: Option<u32>) -> Case {
    let mut c = wing_preset("wing-heave");
    c.solver.sections = 10;
    c.solver.chordwise_panels = Some(4);
    c.solver.steps = Some(60);
    c.solver.wake_rows = wake_rows;
    c.solver.models = vec![Model::Uvlm];
    c.motion.pitch = vec![ullt::case::WingPitchHarmonic { amplitude_deg: 1.0, frequency_hz: 0.5, phase_deg: 30.0 }];
    Case::Wing(c)
}

#[test]
fn kernels_equal_direct_sums_at_every_step() {
    for rows in [None, Some(25)] {
        let case = heave_case(rows);
        let mut sim = Simulation::new(&case, Model::Uvlm).unwrap();
        let mut worst: f64 = 0.0;
        for _ in 0..60 {
            let k = sim.known_wake_influence(Influence::Kernels);
            let d = sim.known_wake_influence(Influence::Direct);
            if d.iter().any(|x| *x != 0.0) {
                worst = worst.max(relative_gap(&k, &d));
            }
            sim.advance(1).unwrap();
        }
        println!("wake rows {rows:?}: kernels vs direct, worst {worst:.2e}");
        assert!(worst < 1e-12, "{worst}");
    }
}

#[test]
fn whole_runs_agree() {
    let case = heave_case(Some(25));
    let run = |influence| {
        let mut sim = Simulation::new(&case, Model::Uvlm).unwrap();
        sim.set_influence(influence);
        sim.run().unwrap();
        match sim.result() {
            ullt::case::result::ModelResult::Wing(r) => r.lift_n,
            _ => unreachable!(),
        }
    };
    let (k, d) = (run(Influence::Kernels), run(Influence::Direct));
    let gap = relative_gap(&k, &d);
    println!("lift histories, kernels vs direct: {gap:.2e}");
    assert!(gap < 1e-10);
}

#[test]
fn lu_solve_solves_the_system() {
    let n = 37;
    // A seeded, diagonally weak matrix (pivoting matters).
    let mut x: u64 = 12345;
    let mut rnd = || {
        x = x.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        (x >> 11) as f64 / (1u64 << 53) as f64 - 0.5
    };
    let a: Vec<f64> = (0..n * n).map(|_| rnd()).collect();
    let r: Vec<f64> = (0..n).map(|_| rnd()).collect();
    let lu = LuFactors::new(a.clone(), n).unwrap();
    let x1 = lu.solve(&r);
    // solve_dense is one factorization and one solve: the same bits.
    assert_eq!(x1, solve_dense(&a, &r, n).unwrap());
    // The residual of the factored solve.
    let res = (0..n).map(|i| ((0..n).map(|k| a[i * n + k] * x1[k]).sum::<f64>() - r[i]).abs()).fold(0.0, f64::max);
    println!("LU residual {res:.2e}");
    assert!(res < 1e-12);
    assert!(LuFactors::new(vec![1.0, 2.0, 2.0, 4.0], 2).is_none(), "singular");
}

/// A rotor on Landgrebe's shape split between two sections (`SemiEmpiricalShape::share`:
/// the lattice laid twice, the rings with a corner on the split node blended in the
/// kernels, the filaments doubled in the direct sums): the kernels still give the direct
/// sums' numbers, the developed wake's closing filaments taken out on both layings.
#[test]
fn kernels_equal_direct_sums_on_a_split_shared_between_two_sections() {
    let mut c = rotor_preset("bo105-hover");
    c.solver.sections = 8;
    c.solver.chordwise_panels = Some(2);
    c.solver.azimuth_step_deg = Some(10.0);
    c.solver.wake_revolutions = Some(2.0);
    c.solver.revolutions = Some(2.0);
    c.solver.models = vec![Model::Uvlm];
    c.solver.prescribed_wake = Some(ullt::case::PrescribedShape::new("landgrebe"));
    let case = Case::Rotor(c);
    let mut sim = Simulation::new(&case, Model::Uvlm).unwrap();
    let mut worst: f64 = 0.0;
    for _ in 0..40 {
        let k = sim.known_wake_influence(Influence::Kernels);
        let d = sim.known_wake_influence(Influence::Direct);
        worst = worst.max(relative_gap(&k, &d));
        sim.advance(1).unwrap();
    }
    let ullt::case::result::ModelResult::Rotor(r) = sim.result() else { panic!("a rotor result") };
    let share = r.tip_vortex.as_ref().expect("Landgrebe's shape splits").split_share;
    println!("split share {share:.3}: kernels vs direct, worst {worst:.2e}");
    assert!(share > 0.0 && share < 1.0, "the split lies between two sections: {share}");
    assert!(worst < 1e-12, "{worst}");
}
