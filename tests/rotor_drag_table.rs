//! The measured drag polar of the BO-105 presets (NACA Report 824, NACA 23012 at
//! R = 3 × 10⁶, smooth): the preset carries the cited points unchanged, the rotor's drag
//! is the table linearly interpolated at the section's quasi-steady `c_l = a₀ (α − α_L0)`
//! and held at the ends (exact: linear interpolation of the cited points), and the case
//! checks refuse a table that mixes with the polynomial or does not increase.

use ullt::case::presets::NACA_23012_DRAG_RE_3E6 as T;
use ullt::case::{presets, validate, Airfoil, Case, Drag};
use ullt::section::airfoil::table_drag;
use ullt::solver::LiftingSystem;

#[test]
fn bo105_drag_is_the_cited_23012_polar() {
    let Some(Case::Rotor(c)) = presets::preset("bo105-hover") else { panic!() };
    let Airfoil::Linear { drag: Drag::TableClCd(table), .. } = &c.rotor.airfoil else { panic!("a drag table") };
    assert_eq!(table, &T[..]);
    assert_eq!(T.len(), 14);
    assert!(T.windows(2).all(|w| w[1][0] > w[0][0]));
    // Two digitized points quoted from the source: the bucket's floor and the highest c_l.
    assert_eq!(T[6], [0.127037, 0.00639765]);
    assert_eq!(T[13], [1.506370, 0.021573]);
    let rotor = ullt::driver::setup::rotor(&c).unwrap();
    let a0 = c.rotor.airfoil.lift_slope_per_rad();
    let al0 = rotor.airfoil.zero_lift_angle();
    for &[cl, cd] in &T {
        let alpha = cl / a0 + al0;
        assert!((rotor.drag_coefficient(0, alpha) - cd).abs() < 1e-12, "at the point c_l = {cl}");
    }
    // Midway between two points: their mean; beyond the ends: the end values.
    let mid = 0.5 * (T[8][0] + T[9][0]);
    assert!((table_drag(&T, mid) - 0.5 * (T[8][1] + T[9][1])).abs() < 1e-15);
    assert_eq!(table_drag(&T, 2.5), T[13][1]);
    assert_eq!(table_drag(&T, -2.0), T[0][1]);
    // The proprotor keeps Bailey's 0012 polynomial.
    let Some(Case::Rotor(p)) = presets::preset("proprotor-axial") else { panic!() };
    assert!(matches!(p.rotor.airfoil, Airfoil::Linear { drag: Drag::Polynomial { cd0: 0.0087, .. }, .. }));
}

#[test]
fn bad_drag_tables_are_refused() {
    let Some(Case::Rotor(mut c)) = presets::preset("bo105-hover") else { panic!() };
    let Airfoil::Linear { drag, .. } = &mut c.rotor.airfoil else { panic!("a linear airfoil") };
    *drag = Drag::TableClCd(vec![[0.5, 0.01], [0.2, 0.01], [0.8, -0.1]]);
    let errs = validate::validate(&Case::Rotor(c.clone())).unwrap_err();
    let text = format!("{errs:?}");
    for want in ["drag_table_cl_cd[1][0]", "drag_table_cl_cd[2][1]"] {
        assert!(text.contains(want), "{want} missing from {text}");
    }
    // A polynomial term beside the table cannot be read: the error is on the term.
    let mut v = serde_json::to_value(Case::Rotor(c)).unwrap();
    v["rotor"]["airfoil"]["cd0"] = serde_json::json!(0.01);
    let errs = validate::parse_case(&v.to_string()).unwrap_err();
    assert!(
        errs.iter().any(|e| e.field == "rotor.airfoil.cd0"
            && e.value == "0.01"
            && e.message.starts_with("must be 0 (or absent) with drag_table_cl_cd")),
        "{errs:?}"
    );
}
