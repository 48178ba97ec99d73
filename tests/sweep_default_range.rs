//! A sweep's default range (`driver::sweep::default_range`) is the one a user would choose
//! from the case: J from 0 to past the windmill point for a propeller, the collective
//! 0°–12° for a hovering rotor. Regression: the page opened `apc-10x7sf` at J = 0.5–3,
//! where 9 of 11 points windmilled (C_T −0.86 at J = 3).

use ullt::case::presets::preset;
use ullt::case::result::ModelResult;
use ullt::case::sweep::{parse_range, Parameter};
use ullt::case::{Case, Model};
use ullt::driver::sweep::{default_range, windmill_advance_ratio};

fn values(case: &Case, p: &str) -> Vec<f64> {
    let range = default_range(case, &Parameter::parse(p).unwrap()).expect("a range");
    parse_range(&range).unwrap_or_else(|e| panic!("{p}: {range}: {e}"))
}

/// The APC 10x7 SF: pitch 7 in on a 10 in diameter, so its blade-element windmill point is
/// near the geometric `P/D` = 0.7 (above it by the camber's zero-lift angle). The range
/// starts at 0, ends past the windmill point by 5 to 40%, and most points give thrust.
#[test]
fn a_propeller_sweeps_j_from_zero_past_its_windmill_point() {
    let case = preset("apc-10x7sf").unwrap();
    let jw = windmill_advance_ratio(&case).expect("a windmill point");
    eprintln!("apc-10x7sf: windmill J {jw}, default range {:?}", default_range(&case, &Parameter::AdvanceRatio));
    assert!((0.6..1.1).contains(&jw), "windmill J = {jw}, geometric P/D = 0.7");
    let j = values(&case, "j");
    assert_eq!(
        default_range(&case, &Parameter::AdvanceRatio).as_deref(),
        Some("0:0.9:0.1"),
        "the page's e2e test expects it"
    );
    assert_eq!(j[0], 0.0);
    let last = *j.last().unwrap();
    assert!(last > 1.05 * jw && last < 1.4 * jw, "last J {last} against windmill {jw}");
    assert!((8..=16).contains(&j.len()), "{j:?}");
    // The windmill point by the engine: BEMT's thrust changes sign between the last two
    // points' neighbourhood, i.e. the range holds it (BEMT is quick and shares the sections).
    let Case::Rotor(mut c) = case.clone() else { unreachable!() };
    c.solver.models = vec![Model::Bemt];
    c.solver.revolutions = Some(1.0);
    c.solver.convergence_tolerance = None;
    let thrust = |jv: f64| {
        let point = Parameter::AdvanceRatio.apply(&Case::Rotor(c.clone()), jv).unwrap();
        let (r, e) = ullt::driver::run_case(&point).unwrap();
        assert!(e.is_none(), "{e:?}");
        let ModelResult::Rotor(m) = &r.models["bemt"] else { unreachable!() };
        m.mean_last_rev.thrust_n
    };
    assert!(thrust(0.0) > 0.0);
    assert!(thrust(last) < 0.0, "the range ends past the engine's windmill point");
    let positive = j.iter().filter(|&&x| x < jw).count();
    assert!(positive * 10 >= j.len() * 7, "most points give thrust: {positive} of {}", j.len());
    // Its speed range is the same J range in m/s.
    let v = values(&case, "axial_speed_m_s");
    assert_eq!(v[0], 0.0);
    let Case::Rotor(c) = &case else { unreachable!() };
    let n_d = c.operation.rpm / 60.0 * 2.0 * c.rotor.radius_m;
    assert!(*v.last().unwrap() / n_d > 1.05 * jw, "{v:?}");
}

/// A hovering rotor sweeps its collective 0° to 12° by 1° (13 points), as the issue's
/// `ullt sweep bo105-hover --vary collective_deg=0:12:1`; the rpm 60% to 100% of the case's.
#[test]
fn a_hovering_rotor_sweeps_its_collective_and_rpm() {
    let case = preset("bo105-hover").unwrap();
    let expected: Vec<f64> = (0..=12).map(f64::from).collect();
    assert_eq!(values(&case, "collective_deg"), expected);
    assert_eq!(values(&case, "collective_075r_deg"), expected);
    let rpm = values(&case, "rpm");
    assert_eq!((rpm[0], *rpm.last().unwrap()), (625.0, 1041.0));
    // Every default range of every sweepable input gives valid points.
    for p in ["pitch[0].amplitude_deg", "pitch[0].per_rev", "flap[0].tip_amplitude_m", "flap[0].per_rev"] {
        assert!(values(&case, p).len() >= 5, "{p}");
    }
}

/// A rotor at negative pitch has no windmill point: the J range falls back to 0 to about
/// 1.5 (1.6, the nice step 0.2's multiple past it).
#[test]
fn no_windmill_point_falls_back() {
    let Case::Rotor(mut c) = preset("bo105-hover").unwrap() else { unreachable!() };
    c.operation.collective_deg = Some(-20.0);
    let case = Case::Rotor(c);
    assert_eq!(windmill_advance_ratio(&case), None);
    let j = values(&case, "j");
    assert_eq!(j[0], 0.0);
    assert!((1.5..1.8).contains(j.last().unwrap()), "{j:?}");
}
