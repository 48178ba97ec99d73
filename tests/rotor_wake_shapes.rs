//! The table of a rotor's prescribed wake shapes (`wake::model::ROTOR_WAKE_SHAPES`) is what
//! the case accepts and what the driver builds: every name in it parses and runs, the wake
//! the driver builds for a name is the one the table's constructor builds, and a name not
//! in it is refused by validation with the list of the known ones.

mod common;

use common::*;
use ullt::case::validate::{parse_case, CaseError};
use ullt::case::{Case, Model, PrescribedShape, RotorCase, WakeKind};
use ullt::driver::setup;
use ullt::wake::model::{
    rotor_wake_shape, MomentumInflow, RotorWakeInputs, DEFAULT_ROTOR_WAKE_SHAPE, ROTOR_WAKE_SHAPES,
};

/// `bo105-hover` shrunk (8 sections, 10°, 1 revolution, 2 kept) on the shape `name`.
fn shrunk_hover(name: Option<&str>) -> RotorCase {
    let mut c = rotor_preset("bo105-hover");
    c.solver.sections = 8;
    c.solver.azimuth_step_deg = Some(10.0);
    c.solver.revolutions = Some(1.0);
    c.solver.wake_revolutions = Some(2.0);
    c.solver.prescribed_wake = name.map(PrescribedShape::new);
    c
}

/// The case file of `c`, read back as a user's file is.
fn parsed(c: &RotorCase) -> Result<RotorCase, Vec<CaseError>> {
    match parse_case(&serde_json::to_string(&Case::Rotor(c.clone())).unwrap())? {
        Case::Rotor(r) => Ok(r),
        Case::Wing(_) => unreachable!(),
    }
}

#[test]
fn every_shape_in_the_table_parses_and_runs() {
    assert!(!ROTOR_WAKE_SHAPES.is_empty());
    for shape in ROTOR_WAKE_SHAPES {
        let case = parsed(&shrunk_hover(Some(shape.name))).unwrap_or_else(|e| panic!("{} refused: {e:?}", shape.name));
        assert_eq!(case.solver.prescribed_wake.as_ref().map(|s| s.name()), Some(shape.name));
        let r = run_rotor(&case, Model::Usll);
        let thrust = r.mean_last_rev.thrust_n;
        println!("{}: thrust {thrust:.1} N", shape.name);
        assert!(thrust.is_finite() && thrust > 0.0, "{}: thrust {thrust}", shape.name);
    }
}

#[test]
fn the_driver_builds_the_shape_the_table_names() {
    let geometry = |c: &RotorCase| {
        let rotor = setup::rotor(c).unwrap();
        let st = setup::rotor_stepping(c, rotor.omega);
        let wake = setup::rotor_wake(c, &rotor, st.steps_per_rev);
        let inputs = RotorWakeInputs {
            freestream: rotor.freestream(),
            axis: rotor.axis(),
            omega: rotor.omega,
            momentum: MomentumInflow::new(
                rotor.rho,
                rotor.disk_area(),
                rotor.axial_speed,
                st.steps_per_rev,
                rotor.initial_inflow(),
            ),
            rotor: setup::landgrebe_rotor(c, &rotor),
        };
        (wake.rigid(), inputs)
    };
    let mut laid = Vec::new();
    for shape in ROTOR_WAKE_SHAPES {
        let (built, inputs) = geometry(&shrunk_hover(Some(shape.name)));
        let own = (shape.build)(inputs).rigid();
        assert!(built.is_some(), "{}: a prescribed wake is rigid", shape.name);
        assert_eq!(built, own, "{}: the driver's wake is not the table's", shape.name);
        laid.push(built);
    }
    // The comparison tells the shapes apart: no two rows lay the same start wake.
    for i in 0..laid.len() {
        for j in 0..i {
            assert_ne!(laid[i], laid[j], "{} and {}", ROTOR_WAKE_SHAPES[i].name, ROTOR_WAKE_SHAPES[j].name);
        }
    }
    // A case without a shape runs the default row.
    let (none, _) = geometry(&shrunk_hover(None));
    let (default, _) = geometry(&shrunk_hover(Some(DEFAULT_ROTOR_WAKE_SHAPE)));
    assert!(rotor_wake_shape(DEFAULT_ROTOR_WAKE_SHAPE).is_some());
    assert_eq!(none, default);
}

#[test]
fn a_shape_not_in_the_table_is_refused_with_the_known_names() {
    let errors = parsed(&shrunk_hover(Some("kocurek"))).expect_err("refused");
    let e = errors.iter().find(|e| e.field == "solver.prescribed_wake").unwrap_or_else(|| panic!("{errors:?}"));
    assert_eq!(e.value, "\"kocurek\"");
    for shape in ROTOR_WAKE_SHAPES {
        assert!(e.message.contains(&format!("\"{}\"", shape.name)), "{} not named: {e}", shape.name);
    }
    // Refused on a free wake too, where a known shape other than the default is refused
    // for being set at all.
    let mut free = shrunk_hover(Some("kocurek"));
    free.solver.wake = WakeKind::Free;
    let errors = parsed(&free).expect_err("refused");
    assert!(errors.iter().any(|e| e.field == "solver.prescribed_wake" && e.message.contains("unknown")), "{errors:?}");
}

/// A shape that rolls its tip side into one tip vortex reports where it splits and what
/// the tip vortex carries (issue 24 item 1): the split is where the rotor's BEMT loading
/// peaks (`driver::setup::split_circulation`, `Γ = L'/(ρW)` per annulus: the BEMT result's
/// circulation) between two sections, the vertex of the parabola through its peak
/// section and their neighbours (`wake::model::peak_position`), held for the run: the
/// section before it and the share toward the next; radius and circulation are the
/// lifting line's at the last step interpolated by the share. The helix and BEMT report
/// none. Exact: the definitions.
#[test]
fn a_tip_split_shape_reports_its_split_and_tip_vortex() {
    for shape in ROTOR_WAKE_SHAPES {
        let mut c = shrunk_hover(Some(shape.name));
        c.solver.models = vec![Model::Ll, Model::Bemt];
        let line = run_rotor(&c, Model::Ll);
        let bemt = run_rotor(&c, Model::Bemt);
        assert!(bemt.tip_vortex.is_none(), "BEMT has no wake to split");
        let Some(tip) = line.tip_vortex.as_deref() else {
            assert!(!shape.tip_split, "{}: splits but reports no tip vortex", shape.name);
            continue;
        };
        assert!(shape.tip_split, "{}: reports a tip vortex it does not roll up", shape.name);
        let g = &bemt.circulation_m2_s;
        let p = (0..g.len()).fold(0, |best, j| if g[j].abs() > g[best].abs() { j } else { best });
        let (a, b, c) = (g[p - 1].abs(), g[p].abs(), g[p + 1].abs());
        let at = p as f64 + 0.5 * (a - c) / (a - 2.0 * b + c);
        let (q, s) = (at.floor() as usize, at - at.floor());
        assert_eq!(tip.split_section as usize, q, "{}", shape.name);
        assert!((tip.split_share - s).abs() < 1e-12, "{}: share {} against {s}", shape.name, tip.split_share);
        assert!(s > 0.0 && s < 1.0, "this rotor's peak lies between two sections: {s}");
        let between = |v: &[f64]| (1.0 - s) * v[q] + s * v[q + 1];
        assert!((tip.split_r_m - between(&line.r_m)).abs() < 1e-12);
        assert!((tip.circulation_m2_s - between(&line.circulation_m2_s)).abs() < 1e-12);
        println!(
            "{}: split {at:.3} sections (r {:.3} m), tip vortex {:.3} m²/s",
            shape.name, tip.split_r_m, tip.circulation_m2_s
        );
    }
}
