//! A trimmed run (`operation.trim`, `driver::trim`) reaches its target within its
//! tolerance by collective (BO-105 in hover, thrust 3254 N: HELINOISE's measured thrust,
//! seed Table 1) and by rpm (the APC 10x7 SF propeller), reports the trimmed control, the
//! residual and the runs, and is the run of its case at that control; a target out of
//! reach is refused with numbers. Shrunk cases (fewer sections, coarser steps) keep it
//! quick; the trim's logic does not depend on the resolution.

mod common;

use common::rotor_preset;
use ullt::case::result::ModelResult;
use ullt::case::{Case, Model, RotorCase, Trim, TrimControl, TrimTarget};
use ullt::driver::{check_case, run_case};

fn shrunk_bo105(models: Vec<Model>) -> RotorCase {
    let mut c = rotor_preset("bo105-hover");
    c.solver.models = models;
    c.solver.sections = 10;
    c.solver.azimuth_step_deg = Some(10.0);
    c.solver.wake_revolutions = Some(5.0);
    c
}

fn trimmed(mut c: RotorCase, target: TrimTarget, value: f64, by: TrimControl) -> Case {
    c.operation.trim = Some(Trim { target, value, by, tolerance: None, max_iterations: None });
    let case = Case::Rotor(c);
    check_case(&case).expect("a valid case");
    case
}

/// The thrust of the single run of `case` with `control` set as the trim set it.
fn single_run_thrust(mut c: RotorCase, model: Model, by: TrimControl, control: f64) -> f64 {
    c.operation.trim = None;
    c.solver.models = vec![model];
    match by {
        TrimControl::CollectiveDeg => c.operation.collective_deg = Some(control),
        TrimControl::Rpm => c.operation.rpm = control,
    }
    let (r, e) = run_case(&Case::Rotor(c)).unwrap();
    assert!(e.is_none(), "{e:?}");
    let ModelResult::Rotor(m) = &r.models[model.key()] else { unreachable!() };
    m.mean_last_rev.thrust_n
}

/// BO-105 to 3254 N by collective, lifting line and BEMT: each model's residual within the
/// default tolerance (5e-4, inside the issue's 0.1%), its entry's thrust the achieved one,
/// and the single run at the trimmed collective (started cold, not from the trim's
/// previous run) within the run's convergence tolerance (1e-3) of the target.
#[test]
fn bo105_trims_to_the_measured_thrust_by_collective() {
    let base = shrunk_bo105(vec![Model::Ll, Model::Bemt]);
    let case = trimmed(base.clone(), TrimTarget::ThrustN, 3254.0, TrimControl::CollectiveDeg);
    let (r, e) = run_case(&case).unwrap();
    assert!(e.is_none(), "{e:?}");
    for model in [Model::Ll, Model::Bemt] {
        let ModelResult::Rotor(m) = &r.models[model.key()] else { unreachable!() };
        let t = m.trim.as_ref().expect("a trim outcome");
        assert!(t.reached && t.residual.abs() <= 5e-4, "{model:?}: {t:?}");
        assert_eq!(t.achieved, m.mean_last_rev.thrust_n);
        assert_eq!(t.residual, (m.mean_last_rev.thrust_n - 3254.0) / 3254.0);
        assert!((2..=8).contains(&t.iterations), "{model:?}: {t:?}");
        assert_eq!(t.history.len(), t.iterations as usize);
        assert_eq!(t.history[0][0], 5.0, "the search starts at the case's collective");
        // The case gives 5 deg, under 3254 N; the trim raised it.
        assert!(t.control > 5.0 && t.control < 9.0, "{model:?}: {t:?}");
        let single = single_run_thrust(base.clone(), model, TrimControl::CollectiveDeg, t.control);
        assert!((single - 3254.0).abs() <= 1e-3 * 3254.0 + 5e-4 * 3254.0, "{model:?}: single run {single}");
    }
}

/// The APC 10x7 SF (the preset's J = 0.43 flight speed) held at the thrust its own run
/// gives at 10% more rpm: the trim by rpm lands near that rpm, within its tolerance.
#[test]
fn a_propeller_trims_its_thrust_by_rpm() {
    let mut c = rotor_preset("apc-10x7sf");
    c.solver.models = vec![Model::Bemt];
    let rpm = c.operation.rpm;
    let target = single_run_thrust(c.clone(), Model::Bemt, TrimControl::Rpm, 1.1 * rpm);
    let case = trimmed(c, TrimTarget::ThrustN, target, TrimControl::Rpm);
    let (r, e) = run_case(&case).unwrap();
    assert!(e.is_none(), "{e:?}");
    let ModelResult::Rotor(m) = &r.models["bemt"] else { unreachable!() };
    let t = m.trim.as_ref().unwrap();
    assert!(t.reached && t.residual.abs() <= 5e-4, "{t:?}");
    assert!((t.control / (1.1 * rpm) - 1.0).abs() < 2e-3, "trimmed rpm {} against {}", t.control, 1.1 * rpm);
}

/// Power by collective works the same way (a target on the torque side).
#[test]
fn power_trims_by_collective() {
    let case = trimmed(shrunk_bo105(vec![Model::Bemt]), TrimTarget::PowerW, 40_000.0, TrimControl::CollectiveDeg);
    let (r, e) = run_case(&case).unwrap();
    assert!(e.is_none(), "{e:?}");
    let ModelResult::Rotor(m) = &r.models["bemt"] else { unreachable!() };
    let t = m.trim.as_ref().unwrap();
    assert!(t.reached && (m.mean_last_rev.power_w / 40_000.0 - 1.0).abs() <= 5e-4, "{t:?}");
}

/// 20 kN by rpm is out of reach of the BO-105 model rotor: its rpm stops at the tip Mach
/// limit (0.95 with compressibility on, about 1540 rpm), where it gives about 2.2 times its
/// 1041-rpm thrust. The run stops with a message naming the target, the control, the limit
/// and the nearest run; the result keeps the nearest run with `reached: false`.
#[test]
fn a_target_out_of_reach_is_refused_with_numbers() {
    let mut c = shrunk_bo105(vec![Model::Bemt]);
    c.operation.trim = Some(Trim {
        target: TrimTarget::ThrustN,
        value: 20_000.0,
        by: TrimControl::Rpm,
        tolerance: None,
        max_iterations: Some(20),
    });
    let (r, e) = run_case(&Case::Rotor(c)).unwrap();
    let e = e.expect("refused");
    let text = e.to_string();
    assert!(text.contains("out of reach") && text.contains("20000 N") && text.contains("rpm"), "{text}");
    assert!(text.contains("tip Mach"), "{text}");
    let ModelResult::Rotor(m) = &r.models["bemt"] else { unreachable!() };
    let t = m.trim.as_ref().unwrap();
    assert!(!t.reached && t.message.as_deref() == Some(text.split_once(": ").map_or(&*text, |x| x.1)), "{t:?}");
    assert!(t.control > 1400.0 && t.control < 1545.0, "{t:?}");
    assert!(t.achieved < 20_000.0);
    assert!(r.error.as_deref().is_some_and(|s| s.contains("out of reach")));
}

/// Bad trims are refused when the case is read, naming the field.
#[test]
fn bad_trims_are_refused() {
    let mut c = shrunk_bo105(vec![Model::Bemt]);
    c.operation.trim = Some(Trim {
        target: TrimTarget::ThrustN,
        value: 0.0,
        by: TrimControl::CollectiveDeg,
        tolerance: Some(0.5),
        max_iterations: Some(1),
    });
    let errors = check_case(&Case::Rotor(c)).unwrap_err();
    let fields: Vec<&str> = errors.iter().map(|e| e.field.as_str()).collect();
    assert_eq!(
        fields,
        ["operation.trim.value", "operation.trim.tolerance", "operation.trim.max_iterations"],
        "{errors:?}"
    );
    // In a case file: the keys the schema names, an unknown one refused.
    let json = r#"{"target": "thrust_n", "value": 3254, "by": "collective_deg"}"#;
    let t: Trim = serde_json::from_str(json).unwrap();
    assert_eq!((t.target, t.by), (TrimTarget::ThrustN, TrimControl::CollectiveDeg));
    assert!(serde_json::from_str::<Trim>(r#"{"target": "lift", "value": 1, "by": "rpm"}"#).is_err());
    // A sweep may not vary what the trim moves.
    let case = trimmed(shrunk_bo105(vec![Model::Bemt]), TrimTarget::ThrustN, 3254.0, TrimControl::CollectiveDeg);
    let p = ullt::case::sweep::Parameter::CollectiveDeg;
    let err = ullt::driver::sweep::point_cases(&case, &p, &[4.0]).unwrap_err();
    assert!(err.contains("cannot vary collective_deg"), "{err}");
}

/// The cost model prices a trimmed run as its runs at most.
#[test]
fn a_trim_is_priced_as_its_runs() {
    let plain = Case::Rotor(shrunk_bo105(vec![Model::Ll]));
    let case = trimmed(shrunk_bo105(vec![Model::Ll]), TrimTarget::ThrustN, 3254.0, TrimControl::CollectiveDeg);
    let (a, b) = (ullt::driver::cost::estimate_run(&plain).unwrap(), ullt::driver::cost::estimate_run(&case).unwrap());
    assert_eq!(b.seconds, 8.0 * a.seconds);
    assert_eq!(b.memory_bytes, a.memory_bytes);
}

/// `ullt run` of a trimmed case: each run of the trim on stderr, the outcome in the JSON;
/// a target out of reach exits 1 with the reason on stderr and the result on stdout.
#[test]
fn ullt_run_reports_the_trim() {
    let dir = std::env::temp_dir().join(format!("ullt-trim-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    for (value, ok) in [(3254.0, true), (1e6, false)] {
        let mut c = shrunk_bo105(vec![Model::Bemt]);
        c.operation.trim = Some(Trim {
            target: TrimTarget::ThrustN,
            value,
            by: TrimControl::Rpm,
            tolerance: None,
            max_iterations: Some(12),
        });
        let path = dir.join(format!("trim-{value}.json"));
        std::fs::write(&path, serde_json::to_string(&Case::Rotor(c)).unwrap()).unwrap();
        let out = std::process::Command::new(env!("CARGO_BIN_EXE_ullt"))
            .args(["run", path.to_str().unwrap()])
            .output()
            .unwrap();
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert!(stderr.contains("bemt trim run 1: rpm = 1041 gave thrust_n"), "{stderr}");
        let json: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
        let trim = &json["models"]["bemt"]["trim"];
        assert_eq!(trim["reached"], ok, "{trim}");
        assert_eq!(out.status.success(), ok, "{stderr}");
        if !ok {
            assert!(stderr.contains("out of reach"), "{stderr}");
        }
    }
}

/// A sweep trims every point: apc-10x7sf (BEMT) held at 4 N by rpm over its flight speed,
/// 8 points in 4 chains; a continued point starts at its neighbour's trimmed rpm and slope
/// and needs fewer runs than a chain's first point.
#[test]
fn a_sweep_trims_every_point() {
    let mut c = rotor_preset("apc-10x7sf");
    c.solver.models = vec![Model::Bemt];
    let case = trimmed(c, TrimTarget::ThrustN, 4.0, TrimControl::Rpm);
    let values: Vec<f64> = (1..=8).map(|k| 2.0 * k as f64).collect();
    let p = ullt::case::sweep::Parameter::AxialSpeed;
    let points = ullt::driver::sweep::point_cases(&case, &p, &values).unwrap();
    let swept = ullt::driver::sweep::run_sweep(&points, &values, &|_, _| {}).unwrap();
    let runs: Vec<u32> = swept
        .iter()
        .map(|pt| {
            let t = pt.models["bemt"].trim.as_ref().expect("trimmed");
            assert!(t.reached && t.residual.abs() <= 5e-4, "{} m/s: {t:?}", pt.value);
            t.iterations
        })
        .collect();
    let (first, continued): (Vec<_>, Vec<_>) = runs.iter().enumerate().partition(|(k, _)| k % 2 == 0);
    let sum = |v: Vec<(usize, &u32)>| v.into_iter().map(|(_, n)| *n).sum::<u32>();
    let (a, b) = (sum(first), sum(continued));
    assert!(b < a, "runs: chain starts {a}, continued {b} ({runs:?})");
}

/// Past stall (the NACA 23012 polar of NACA Report 824, c_l,max at 16.2°) the BO-105 model
/// rotor's thrust stops rising with collective: 30 kN is out of reach, and the refusal
/// says so with the nearest run (below 30 kN) and names the collective.
#[test]
fn a_thrust_past_stall_is_refused() {
    let mut c = shrunk_bo105(vec![Model::Bemt]);
    c.rotor.airfoil = ullt::case::Airfoil::Polar {
        lift_slope_per_rad: c.rotor.airfoil.lift_slope_per_rad(),
        polar: ullt::case::PolarSource::Shipped("naca23012-tr824-re3e6".into()),
    };
    c.operation.trim = Some(Trim {
        target: TrimTarget::ThrustN,
        value: 30_000.0,
        by: TrimControl::CollectiveDeg,
        tolerance: None,
        max_iterations: Some(30),
    });
    let (r, e) = run_case(&Case::Rotor(c)).unwrap();
    let text = e.expect("refused").to_string();
    eprintln!("{text}");
    assert!(
        text.contains("out of reach by collective_deg") && text.contains("30000 N") && text.contains("stall"),
        "{text}"
    );
    let ModelResult::Rotor(m) = &r.models["bemt"] else { unreachable!() };
    let t = m.trim.as_ref().unwrap();
    assert!(!t.reached && t.achieved < 30_000.0, "{t:?}");
    eprintln!("{:?}", t.history);
}
