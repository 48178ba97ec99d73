//! A steady rotor's lifting lines start at their solved fixed point (`driver::steady`,
//! `solver/step/steady.rs`): the blades' steady state on the prescribed wake with every
//! kept row carrying the bound circulation, the wake laid where that state's thrust lays
//! it. The expectations are the definition of the fixed point, and the march from the
//! estimate (`Simulation::new_estimated`, the path before) as the reference:
//!
//! * a march started at the solution stays there: run for 4 revolutions without a
//!   convergence test, every revolution's mean thrust within 1e-8 of the last (the solve
//!   stops within `HELD/4` of the inflow, `INFLOW_TOLERANCE`, so the march's own inflow
//!   moves by less than `HELD` and the wake is held: the march repeats the solved state
//!   to rounding; were it laid again, the residual would move the thrust by about
//!   2 × 2.5e-7 relative); with the presets' tolerance the run converges after its first
//!   revolution, measured against the solved thrust;
//! * the march from the estimate, run to a tight tolerance (1e-6 a revolution), lands on
//!   the same thrust within 1e-4 (it approaches geometrically; what it still has to go
//!   is a few times its last change, summed over the revolutions it did not run);
//! * a semi-empirical shape started at its solution has its last laying's `C_T` equal to
//!   the rotor's `C_T` (the shape's fixed point, `tests/semi_empirical_fixed_point.rs`)
//!   within 1e-6.

mod common;
use common::*;
use ullt::case::result::RotorModelResult;
use ullt::case::{Model, PrescribedShape, RotorCase};

/// Shrunk `bo105-hover` at `collective` (deg): 15 sections, 10° steps, 8 wake revolutions.
fn shrunk(collective: f64) -> RotorCase {
    let mut c = rotor_preset("bo105-hover");
    c.operation.collective_deg = Some(collective);
    c.solver.sections = 15;
    c.solver.azimuth_step_deg = Some(10.0);
    c.solver.wake_revolutions = Some(8.0);
    c
}

/// `model` on `case`, from the solved state or (`estimated`) from the estimate alone.
fn run(case: &RotorCase, model: Model, estimated: bool) -> RotorModelResult {
    if estimated {
        run_rotor_estimated(case, model)
    } else {
        run_rotor(case, model)
    }
}

/// The relative change of every revolution's mean thrust over the last (the result's
/// thrust history in whole revolutions).
fn revolution_changes(r: &RotorModelResult) -> Vec<f64> {
    let per_rev = (r.thrust_n.len() as f64 / r.convergence.revolutions_run).round() as usize;
    let means: Vec<f64> = r.thrust_n.chunks_exact(per_rev).map(|c| c.iter().sum::<f64>() / per_rev as f64).collect();
    means.windows(2).map(|w| (w[1] - w[0]).abs() / w[1].abs()).collect()
}

#[test]
fn a_march_from_the_solved_state_stays_there() {
    for collective in [0.0, 8.0] {
        let case = shrunk(collective);
        let mut long = case.clone();
        long.solver.convergence_tolerance = None;
        long.solver.revolutions = Some(4.0);
        for model in [Model::Ll, Model::Usll, Model::Uvlm] {
            let r = run(&case, model, false);
            assert!(r.convergence.converged, "{collective}° {model:?} did not converge");
            assert_eq!(r.convergence.revolutions_run, 1.0, "{collective}° {model:?}: one revolution from the solution");
            assert!(r.convergence.last_relative_change.is_some_and(|c| c < 1e-8), "{:?}", r.convergence);
            let l = run(&long, model, false);
            let changes = revolution_changes(&l);
            println!("{collective}° {model:?}: {:.3} N, changes {changes:?}", l.mean_last_rev.thrust_n);
            assert!(l.mean_last_rev.thrust_n > 0.0);
            assert_eq!(changes.len(), 3, "4 revolutions run");
            assert!(changes.iter().all(|&c| c < 1e-8), "{collective}° {model:?}: {changes:?}");
            assert!((l.mean_last_rev.thrust_n - r.mean_last_rev.thrust_n).abs() < 1e-8 * r.mean_last_rev.thrust_n);
        }
    }
}

#[test]
fn the_solved_state_is_where_the_march_from_the_estimate_converges() {
    let mut case = shrunk(8.0);
    case.solver.convergence_tolerance = Some(1e-6);
    case.solver.revolutions = Some(80.0);
    for model in [Model::Ll, Model::Usll, Model::Uvlm] {
        let solved = run(&case, model, false);
        let marched = run(&case, model, true);
        let (ts, tm) = (solved.mean_last_rev.thrust_n, marched.mean_last_rev.thrust_n);
        let gap = (ts - tm).abs() / tm;
        println!(
            "{model:?}: solved {ts:.4} N in {} revolutions, marched {tm:.4} N in {}, gap {gap:.1e}",
            solved.convergence.revolutions_run, marched.convergence.revolutions_run
        );
        assert!(marched.convergence.converged, "{model:?}: the march did not converge");
        assert!(gap < 1e-4, "{model:?}: solved {ts} N against marched {tm} N");
        assert!(solved.convergence.revolutions_run < marched.convergence.revolutions_run);
    }
}

#[test]
fn a_semi_empirical_shape_started_at_its_solution_is_at_its_fixed_point() {
    for shape in ["landgrebe", "kocurek-tangler"] {
        let mut case = shrunk(8.0);
        case.solver.prescribed_wake = Some(PrescribedShape::new(shape));
        let r = run(&case, Model::Ll, false);
        let cts = r.wake_shape_ct.as_deref().expect("a semi-empirical run reports its layings");
        let revolutions = r.convergence.revolutions_run as usize;
        let laid = cts[revolutions - 1];
        let gap = (laid - r.coefficients.ct).abs() / r.coefficients.ct;
        println!(
            "{shape}: laid {laid:.6e}, returned {:.6e}, gap {gap:.1e}, {revolutions} revolutions",
            r.coefficients.ct
        );
        assert!(r.convergence.converged, "{shape}: not converged");
        assert!(gap < 1e-6, "{shape}: laid {laid} against the rotor's {}", r.coefficients.ct);
    }
}
