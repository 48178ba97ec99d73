//! Built-in cases: the seed paper's rotors (Tables 1 and 2) and the fixed wings that
//! check the 3D machinery against theory. `ullt presets` lists them, `ullt preset NAME`
//! prints one, `ullt run NAME` runs one; the web page offers them as starting points.
//!
//! Sources of the numbers:
//! * **BO-105 40% model rotor** (seed Table 1, corrected per DESIGN.md): 4 blades,
//!   R = 2.0 m, c = 0.121 m, cutout 0.25 R, twist −4 deg/m (nose down outboard) zero at
//!   0.75 R, NACA 23012 (the seed's text; Table 1's "NACA0012" is a slip), 1041 rpm,
//!   θ75 = 5°, hover, ISA sea level (ρ = 1.225 kg/m³, a = 340.3 m/s).
//! * **Proprotor** (seed Table 2): R = 3.6 m, c = 0.25 m, twist −7.64 deg/m zero at
//!   0.75 R, cutout 0.25 R, NACA 0012, 300 rpm, θ75 = 55°, 200 keas at sea level, where
//!   equivalent and true airspeed agree: 200 × 1852/3600 = 102.889 m/s. The seed gives no
//!   blade count; **3 blades is an assumption** (XV-15-class proprotors have 3).
//! * **Airfoils**: lift slope 2π /rad (thin-airfoil theory, the same theory as the
//!   section model). The proprotor's NACA 0012: drag polar `cd = 0.0087 − 0.0216 α +
//!   0.400 α²` (α in rad), Bailey's polar, NACA Report 716 (1941), as used in rotor texts
//!   since (Gessow & Myers). The BO-105's NACA 23012: its camber is in the mean line
//!   `"naca23012"` (thin-airfoil zero-lift angle about −1.09°) and its drag is the measured
//!   23012 polar of NACA Report 824 at R = 3 × 10⁶ ([`NACA_23012_DRAG_RE_3E6`]), looked up
//!   at the section's quasi-steady lift coefficient.
//! * **Elliptic wing** (OpenFAST r-test `EllipticalWing_OLAF`, after van Garrel,
//!   ECN-C-03-079): span 5 m, root chord 1 m, wind (1.0, 0, 0.1) m/s, so
//!   U = √1.01 = 1.00499 m/s and α = atan(0.1) = 5.7106°; AR = 4b/(πc0) = 6.366 and
//!   Prandtl's C_L = 2πα·AR/(AR+2) = 0.4765.
//! * **Heaving elliptic wing, AR 4**: span 4 m, root chord 4/π m (AR = 4b/(πc0) = 4),
//!   U = 10 m/s, heave 0.04 m (1% of the span; peak ḣ/U = 0.02) at ω = 5 rad/s, i.e. a
//!   span-based reduced frequency ω(b/2)/U = 1 (chord-based at the root k = ωc0/(2U) =
//!   0.318), inside the range of Sclavounos (1987).
//!
//! Rotor solver defaults (seed "Numerical results"): both models, prescribed
//! wake, 30 sections, 4 chord probes on Gauss-Jacobi nodes, 2.5° azimuth step, tolerance
//! 1e-6, 50 iterations, Prandtl-Glauert on, Vatistas core of 0.1 local chords growing with
//! age (δ = 100, OpenFAST OLAF's default; ISA sea-level ν); pitch axis at the
//! quarter chord. Runs go on until the mean thrust of a revolution changes by less than
//! 0.1% (`convergence_tolerance` 1e-3, at most 30 revolutions). The wake kept comes from
//! the convergence study in the README: the BO-105 in hover needs
//! [`BO105_WAKE_REVOLUTIONS`] (20 revolutions: +1.0% thrust against 40), the proprotor,
//! whose wake leaves at 103 m/s, [`PROPROTOR_WAKE_REVOLUTIONS`] (5: within 0.01% of 40).
//! Nothing here is tuned to hit a measured value.

use super::schema::*;

/// A named built-in case.
#[derive(Clone, Debug, PartialEq)]
pub struct Preset {
    /// The name `ullt run NAME` takes.
    pub name: &'static str,
    /// One line: what the case is and where its numbers come from.
    pub description: &'static str,
    pub case: Case,
    /// What was measured on the real rotor at this case's operating point, when it was
    /// (the page shows the run beside it); empty for a case without a measurement.
    pub measured: &'static [Measured],
}

/// One measured value of a preset's operating point.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Measured {
    /// The result entry it compares with, by its path in a model's result
    /// (`mean_last_rev.thrust_n`, `coefficients.ct_propeller`).
    pub result: &'static str,
    /// The measured value, in that entry's unit.
    pub value: f64,
    /// Where it was measured.
    pub source: &'static str,
}

/// The BO-105 40% model rotor in hover at θ75 = 5° (HELINOISE, as the seed quotes it).
pub const BO105_HOVER_MEASURED: [Measured; 2] = [
    Measured { result: "mean_last_rev.thrust_n", value: 3254.0, source: "HELINOISE (seed Table 1)" },
    Measured { result: "mean_last_rev.torque_nm", value: 457.0, source: "HELINOISE (seed Table 1)" },
];

/// The APC 10x7 SF at 5003 rpm, J = 0.430 (UIUC `apcsf_10x7_kt0831_5003.txt`).
pub const APC_10X7SF_MEASURED: [Measured; 3] = [
    Measured { result: "coefficients.ct_propeller", value: 0.0968, source: "UIUC Propeller Database" },
    Measured { result: "coefficients.cp_propeller", value: 0.0648, source: "UIUC Propeller Database" },
    Measured { result: "coefficients.efficiency", value: 0.642, source: "UIUC Propeller Database" },
];

/// The APC 16x8 E at 5027 rpm, J = 0.406 (UIUC `apce_16x8_2155od_5027.txt`).
pub const APC_16X8E_MEASURED: [Measured; 3] = [
    Measured { result: "coefficients.ct_propeller", value: 0.047845, source: "UIUC Propeller Database" },
    Measured { result: "coefficients.cp_propeller", value: 0.025409, source: "UIUC Propeller Database" },
    Measured { result: "coefficients.efficiency", value: 0.7648, source: "UIUC Propeller Database" },
];

/// The APC 4.2x4 (Free Flight) at 10042 rpm, J = 0.409 (UIUC `apcff_4.2x4_0620rd_10042.txt`).
pub const APC_42X4_MEASURED: [Measured; 3] = [
    Measured { result: "coefficients.ct_propeller", value: 0.110272, source: "UIUC Propeller Database" },
    Measured { result: "coefficients.cp_propeller", value: 0.098839, source: "UIUC Propeller Database" },
    Measured { result: "coefficients.efficiency", value: 0.456059, source: "UIUC Propeller Database" },
];

/// 1 knot in m/s: one nautical mile (1852 m, exact by definition) per hour, 0.514444….
pub const KNOT_M_S: f64 = 1852.0 / 3600.0;
/// ISA sea-level density (kg/m³).
pub const ISA_SEA_LEVEL_DENSITY: f64 = 1.225;
/// ISA sea-level speed of sound (m/s).
pub const ISA_SEA_LEVEL_SPEED_OF_SOUND: f64 = 340.3;

/// Bailey's NACA 0012 polar (NACA Report 716): `cd = 0.0087 − 0.0216 α + 0.400 α²`.
fn bailey_polar(lift_slope_per_rad: f64) -> Airfoil {
    Airfoil::Linear {
        lift_slope_per_rad,
        camber: Camber::ZeroLiftAngleDeg(0.0),
        drag: Drag::Polynomial { cd0: 0.0087, cd1_per_rad: -0.0216, cd2_per_rad2: 0.400 },
    }
}

/// The NACA 23012 section drag polar, `[c_l, c_d]`, smooth, R = 3.0 × 10⁶: Abbott,
/// von Doenhoff & Stivers, *Summary of Airfoil Data*, NACA Report 824 (1945), the NACA 23012
/// data sheet (report p. 146; the same sheet in Abbott & von Doenhoff, *Theory of Wing
/// Sections*, Appendix IV), the lowest of its three Reynolds numbers (3, 6, 9 × 10⁶) and
/// the nearest to the BO-105 40% model's (about 1.3–1.8 × 10⁶ outboard). The points are
/// the public-domain digitization of TR 824 by G. P. D. Siemens (1994; file `146.ALL`,
/// section "Cl, Cd", data set 1, as distributed in github.com/enritoomey/Perfiles2D,
/// `TR824-Digitized/`), every point as digitized, sorted by `c_l`.
pub const NACA_23012_DRAG_RE_3E6: [[f64; 2]; 14] = [
    [-0.968436, 0.0144383],
    [-0.700240, 0.0106708],
    [-0.495243, 0.00888837],
    [-0.288793, 0.00815605],
    [-0.080856, 0.00789943],
    [0.038376, 0.00785352],
    [0.127037, 0.00639765],
    [0.302548, 0.00669761],
    [0.516611, 0.00703131],
    [0.753070, 0.00785668],
    [0.999039, 0.00904202],
    [1.174120, 0.0123855],
    [1.382850, 0.0163341],
    [1.506370, 0.021573],
];

/// The BO-105's NACA 23012: lift slope 2π, the NACA 230 mean line, the measured 23012 drag
/// polar ([`NACA_23012_DRAG_RE_3E6`]).
fn naca_23012(lift_slope_per_rad: f64) -> Airfoil {
    Airfoil::Linear {
        lift_slope_per_rad,
        camber: Camber::MeanLine("naca23012".to_string()),
        drag: Drag::TableClCd(NACA_23012_DRAG_RE_3E6.to_vec()),
    }
}

/// Wake revolutions kept for the BO-105 presets (README convergence study).
pub const BO105_WAKE_REVOLUTIONS: f64 = 20.0;
/// Wake revolutions kept for the proprotor presets (README convergence study).
pub const PROPROTOR_WAKE_REVOLUTIONS: f64 = 5.0;

fn rotor_solver(wake_revolutions: f64) -> SolverSettings {
    SolverSettings {
        models: vec![Model::Usll, Model::Ll],
        wake: WakeKind::Prescribed,
        prescribed_wake: None,
        sections: 30,
        chord_probes: 4,
        probe_spacing: ProbeSpacingSpec::GaussJacobi,
        azimuth_step_deg: Some(2.5),
        revolutions: Some(30.0),
        wake_revolutions: Some(wake_revolutions),
        convergence_tolerance: Some(1e-3),
        time_step_s: None,
        steps: None,
        wake_rows: None,
        far_wake_coarsening: None,
        free_wake_revolutions: None,
        free_wake_rows: None,
        free_wake_method: None,
        free_wake_roll_up: None,
        chordwise_panels: None,
        tree_theta: None,
        free_wake_update_steps: None,
        tolerance: 1e-6,
        max_iterations: 50,
        compressibility: true,
        core_model: CoreModel::Vatistas,
        core_radius_chords: 0.1,
        core_growth_delta: DEFAULT_CORE_GROWTH_DELTA,
        kinematic_viscosity_m2_s: ISA_SEA_LEVEL_KINEMATIC_VISCOSITY,
    }
}

fn wing_solver(time_step_s: f64, steps: u32) -> SolverSettings {
    SolverSettings {
        azimuth_step_deg: None,
        revolutions: None,
        wake_revolutions: None,
        time_step_s: Some(time_step_s),
        steps: Some(steps),
        sections: 40,
        // A wing case has no speed of sound (see `validate`).
        compressibility: false,
        convergence_tolerance: None,
        ..rotor_solver(PROPROTOR_WAKE_REVOLUTIONS)
    }
}

/// The BO-105 40% model rotor in hover (seed Table 1 as corrected in DESIGN.md).
fn bo105(name: &str, motion: Motion) -> Case {
    let radius_m = 2.0;
    Case::Rotor(RotorCase {
        schema_version: SCHEMA_VERSION,
        name: name.to_string(),
        rotor: RotorSpec {
            blades: 4,
            radius_m,
            root_cutout_m: Some(0.25 * radius_m),
            geometry_table: None,
            chord_m: Some(0.121),
            chord_table_m: None,
            twist_deg_per_m: Some(-4.0),
            twist_zero_station_m: Some(0.75 * radius_m),
            twist_table_deg: None,
            pitch_axis_chord_fraction: 0.25,
            airfoil: naca_23012(2.0 * std::f64::consts::PI),
        },
        operation: Operation {
            rpm: 1041.0,
            axial_speed_m_s: 0.0,
            air_density_kg_m3: ISA_SEA_LEVEL_DENSITY,
            speed_of_sound_m_s: ISA_SEA_LEVEL_SPEED_OF_SOUND,
            dynamic_viscosity_pa_s: None,
            collective_deg: Some(5.0),
            collective_075r_deg: None,
            trim: None,
        },
        motion,
        solver: rotor_solver(BO105_WAKE_REVOLUTIONS),
    })
}

/// The seed's Table 2 proprotor at 200 keas (3 blades assumed).
fn proprotor(name: &str, motion: Motion) -> Case {
    let radius_m = 3.6;
    Case::Rotor(RotorCase {
        schema_version: SCHEMA_VERSION,
        name: name.to_string(),
        rotor: RotorSpec {
            blades: 3,
            radius_m,
            root_cutout_m: Some(0.25 * radius_m),
            geometry_table: None,
            chord_m: Some(0.25),
            chord_table_m: None,
            twist_deg_per_m: Some(-7.64),
            twist_zero_station_m: Some(0.75 * radius_m),
            twist_table_deg: None,
            pitch_axis_chord_fraction: 0.25,
            // NACA 0012: symmetric, no mean line, zero-lift angle 0.
            airfoil: bailey_polar(2.0 * std::f64::consts::PI),
        },
        operation: Operation {
            rpm: 300.0,
            axial_speed_m_s: 200.0 * KNOT_M_S,
            air_density_kg_m3: ISA_SEA_LEVEL_DENSITY,
            speed_of_sound_m_s: ISA_SEA_LEVEL_SPEED_OF_SOUND,
            dynamic_viscosity_pa_s: None,
            collective_deg: Some(55.0),
            collective_075r_deg: None,
            trim: None,
        },
        motion,
        solver: rotor_solver(PROPROTOR_WAKE_REVOLUTIONS),
    })
}

/// The NACA 0015's drag against lift, `[c_l, c_d]`, computed with XFOIL 6.99 at
/// Re = 2 × 10⁵ (the Knight & Hefner rotors' 0.75 R Reynolds number), M = 0, Ncrit = 9:
/// the rows of `tests/data/polars/NACA 0015_XFOIL6.99_Re0.200_M0.00_N9.0.txt` with
/// |α| ≤ 15° (c_l rising through them), in α's order (the file's README says how it was
/// computed; `tests/rotor_hover_presets.rs` compares the two).
pub const NACA_0015_DRAG_XFOIL_RE_2E5: [[f64; 2]; 61] = [
    [-1.2072, 0.05151],
    [-1.1946, 0.04707],
    [-1.1856, 0.04341],
    [-1.1842, 0.0397],
    [-1.157, 0.03669],
    [-1.1396, 0.03415],
    [-1.1132, 0.03163],
    [-1.0905, 0.02969],
    [-1.0621, 0.02765],
    [-1.0344, 0.02583],
    [-1.0051, 0.02439],
    [-0.9761, 0.02281],
    [-0.9482, 0.02142],
    [-0.92, 0.02018],
    [-0.8909, 0.01909],
    [-0.8635, 0.01792],
    [-0.8325, 0.01704],
    [-0.8007, 0.0162],
    [-0.7668, 0.01549],
    [-0.7307, 0.01489],
    [-0.6927, 0.01444],
    [-0.6225, 0.01404],
    [-0.5394, 0.01364],
    [-0.458, 0.01322],
    [-0.378, 0.01279],
    [-0.2992, 0.01232],
    [-0.2274, 0.01183],
    [-0.1624, 0.01137],
    [-0.1078, 0.01104],
    [-0.0529, 0.0108],
    [0.0, 0.01071],
    [0.0529, 0.0108],
    [0.1078, 0.01104],
    [0.1623, 0.01137],
    [0.2273, 0.01183],
    [0.2992, 0.01231],
    [0.378, 0.01279],
    [0.458, 0.01322],
    [0.5394, 0.01363],
    [0.6225, 0.01403],
    [0.6925, 0.01443],
    [0.7305, 0.01488],
    [0.7666, 0.01548],
    [0.8005, 0.01619],
    [0.8323, 0.01703],
    [0.8633, 0.01792],
    [0.8908, 0.01909],
    [0.92, 0.02018],
    [0.9482, 0.02142],
    [0.9762, 0.02281],
    [1.0053, 0.02439],
    [1.0347, 0.02583],
    [1.0626, 0.02765],
    [1.091, 0.0297],
    [1.114, 0.03164],
    [1.1404, 0.03416],
    [1.158, 0.0367],
    [1.185, 0.03971],
    [1.1868, 0.04342],
    [1.1962, 0.04705],
    [1.2081, 0.05154],
];

/// A polar's drag against lift, `[c_l, c_d]` of its `[α_deg, c_l, c_d]` rows (the drag
/// tables the presets take from computed polars, and the catalog lists).
pub fn polar_drag(rows: &[[f64; 3]]) -> Vec<[f64; 2]> {
    rows.iter().map(|r| [r[1], r[2]]).collect()
}

/// A symmetric section with thin-airfoil lift (2π per rad: the sections' own theory; a
/// computed polar's lift slope at these Reynolds numbers is its laminar bubbles') and the
/// drag table `drag`.
fn symmetric_with_drag(drag: &[[f64; 2]]) -> Airfoil {
    Airfoil::Linear {
        lift_slope_per_rad: 2.0 * std::f64::consts::PI,
        camber: Camber::ZeroLiftAngleDeg(0.0),
        drag: Drag::TableClCd(drag.to_vec()),
    }
}

/// An untwisted hover rotor of constant chord on the BO-105 presets' solver (the table
/// `pkg-config/validate-hover.mjs` writes runs the same): `blades` blades of radius
/// `radius_m`, chord `chord_m`, root cutout `cutout` R, at `rpm` and `collective_deg`.
fn untwisted_hover(
    name: &str,
    (blades, radius_m, chord_m, cutout): (u32, f64, f64, f64),
    airfoil: Airfoil,
    rpm: f64,
    collective_deg: f64,
) -> Case {
    Case::Rotor(RotorCase {
        schema_version: SCHEMA_VERSION,
        name: name.to_string(),
        rotor: RotorSpec {
            blades,
            radius_m,
            root_cutout_m: Some(cutout * radius_m),
            geometry_table: None,
            chord_m: Some(chord_m),
            chord_table_m: None,
            twist_deg_per_m: Some(0.0),
            twist_zero_station_m: Some(0.75 * radius_m),
            twist_table_deg: None,
            pitch_axis_chord_fraction: 0.25,
            airfoil,
        },
        operation: Operation {
            rpm,
            axial_speed_m_s: 0.0,
            air_density_kg_m3: ISA_SEA_LEVEL_DENSITY,
            speed_of_sound_m_s: ISA_SEA_LEVEL_SPEED_OF_SOUND,
            dynamic_viscosity_pa_s: None,
            collective_deg: Some(collective_deg),
            collective_075r_deg: None,
            trim: None,
        },
        motion: Motion::default(),
        solver: rotor_solver(BO105_WAKE_REVOLUTIONS),
    })
}

/// Knight & Hefner's rotors (NACA TN-626, 1937, as tabulated by Harris, NASA
/// CR-20205001147, 2020, Appendix A): R = 30 in, chord 2 in, untwisted NACA 0015, root
/// cutout 0.150 R (Harris's appendix), tip speed 251.3 ft/s (76.6 m/s to the digits the
/// validation table takes).
pub const KNIGHT_HEFNER_RADIUS_M: f64 = 0.762;
pub const KNIGHT_HEFNER_CHORD_M: f64 = 0.0508;
pub const KNIGHT_HEFNER_CUTOUT: f64 = 0.150;
pub const KNIGHT_HEFNER_TIP_SPEED_M_S: f64 = 76.6;

/// The 4-bladed Knight & Hefner rotor at 8° (`tests/data/hover/knight-hefner-1937.csv`).
pub const KNIGHT_HEFNER_4B_MEASURED: [Measured; 2] = [
    Measured { result: "coefficients.ct", value: 0.004905, source: "Knight & Hefner, NACA TN-626 (Harris 2020)" },
    Measured { result: "coefficients.cp", value: 0.000460, source: "Knight & Hefner, NACA TN-626 (Harris 2020)" },
];

/// Caradonna & Tung's rotor (NASA TM-81232, 1981): 2 blades, R = 1.143 m, chord
/// 0.1905 m, untwisted NACA 0012; root cutout not in the report: 0.167 R taken (about
/// one chord, as the Rotare configuration `caradonna1981.m` takes it). Its 8° collective at 1250 rpm, C_T from the legend of its Fig. 4.
pub const CARADONNA_TUNG_MEASURED: [Measured; 1] =
    [Measured { result: "coefficients.ct", value: 0.00459, source: "Caradonna & Tung, NASA TM-81232, Fig. 4" }];

/// The APC 10x7 Slow Flyer's blade as the UIUC Propeller Database gives it, rows
/// `[r/R, c/R, β_deg]` (β the absolute pitch): J. B. Brandt, R. W. Deters, G. K. Ananda,
/// O. D. Dantsker and M. S. Selig, *UIUC Propeller Database*, Vols 1-3, University of
/// Illinois at Urbana-Champaign, <https://m-selig.ae.illinois.edu/props/propDB.html>, file
/// `apcsf_10x7_geom.txt` (as redistributed in github.com/pavanandrea/qprop.c,
/// `validation/apc_10x7sf/uiuc_data/`, commit 242decd; a verbatim copy is
/// `tests/data/uiuc-propeller-db/apcsf_10x7_geom.txt`, which `tests/rotor_propeller.rs` compares
/// with this table). Every row as published.
pub const APC_10X7SF_GEOMETRY: [[f64; 3]; 18] = [
    [0.15, 0.109, 34.86],
    [0.20, 0.132, 37.60],
    [0.25, 0.155, 36.15],
    [0.30, 0.175, 33.87],
    [0.35, 0.192, 31.25],
    [0.40, 0.206, 28.48],
    [0.45, 0.216, 25.60],
    [0.50, 0.222, 22.79],
    [0.55, 0.225, 20.49],
    [0.60, 0.224, 18.70],
    [0.65, 0.219, 17.14],
    [0.70, 0.210, 15.64],
    [0.75, 0.197, 14.38],
    [0.80, 0.180, 13.11],
    [0.85, 0.159, 11.83],
    [0.90, 0.133, 10.65],
    [0.95, 0.092, 9.53],
    [1.00, 0.049, 8.43],
];

/// The APC 10x7 SF's diameter, 10 in (m).
pub const APC_10X7SF_DIAMETER_M: f64 = 10.0 * 0.0254;
/// The rotor speed of the preset's measured J sweep (UIUC `apcsf_10x7_kt0831_5003.txt`).
pub const APC_10X7SF_RPM: f64 = 5003.0;
/// The preset's advance ratio J = V∞/(nD): a measured point of that sweep (C_T 0.0968,
/// C_P 0.0648, η 0.642), mid-way between static and zero thrust.
pub const APC_10X7SF_J: f64 = 0.430;

/// NACA 4412 at Re = 80 000 (the APC 10x7 SF's at 0.75 R and 5000 rpm: 50 m/s on a
/// 25 mm chord, 8.6 × 10⁴), rows `[α_deg, c_l, c_d]` for α from −6° to 10° (where c_l rises
/// monotonically; it peaks at 10.0°): an XFLR5 v6.61 (XFOIL) polar, Ncrit = 6, free
/// transition, file `webgui/airfoil_polars/naca4412_Ncrit=6/NACA 4412_T1_Re0.080_M0.00_N6.0.txt`
/// of github.com/pavanandrea/qprop.c (MIT licence, commit 242decd), the polar set that
/// repository uses for the same propeller. Every row as published, none left out between.
/// The `apc-10x7sf` preset's drag table before its polars by Reynolds number; kept so that
/// the catalog still names that table in the cases and links that carry it.
pub const NACA_4412_RE_80K: [[f64; 3]; 33] = [
    [-6.000, -0.3740, 0.03780],
    [-5.500, -0.3070, 0.03236],
    [-5.000, -0.2348, 0.02918],
    [-4.500, -0.1633, 0.02690],
    [-4.000, -0.0952, 0.02519],
    [-3.500, -0.0239, 0.02376],
    [-3.000, 0.0474, 0.02252],
    [-2.500, 0.1165, 0.02141],
    [-2.000, 0.1756, 0.02056],
    [-1.500, 0.2392, 0.01951],
    [-1.000, 0.2949, 0.01787],
    [-0.500, 0.3736, 0.01713],
    [0.000, 0.4341, 0.01703],
    [0.500, 0.4896, 0.01710],
    [1.000, 0.5486, 0.01713],
    [1.500, 0.6020, 0.01738],
    [2.000, 0.6591, 0.01758],
    [2.500, 0.7110, 0.01801],
    [3.000, 0.7655, 0.01840],
    [3.500, 0.8185, 0.01890],
    [4.000, 0.8696, 0.01950],
    [4.500, 0.9220, 0.02008],
    [5.000, 0.9744, 0.02070],
    [5.500, 1.0220, 0.02148],
    [6.000, 1.0718, 0.02216],
    [6.500, 1.1199, 0.02288],
    [7.000, 1.1660, 0.02355],
    [7.500, 1.2079, 0.02419],
    [8.000, 1.2469, 0.02476],
    [8.500, 1.2777, 0.02555],
    [9.000, 1.3034, 0.02647],
    [9.500, 1.3198, 0.02776],
    [10.000, 1.3244, 0.02980],
];

/// APC's geometry file of the 10x7 SF, verbatim (`tests/data/apc-geometry/`; APC
/// Propellers, *Propeller Geometry Data*, as redistributed in github.com/pavanandrea/qprop.c,
/// `validation/apc_10x7sf/`, commit 242decd).
pub const APC_10X7SF_PE0: &str = include_str!("../../tests/data/apc-geometry/10x7SF-PERF.PE0");
/// APC's geometry file of the 16x8 E (the same source, `validation/apc_16x8e/`).
pub const APC_16X8E_PE0: &str = include_str!("../../tests/data/apc-geometry/16x8E-PERF.PE0");
/// APC's geometry file of the 4.2x4 (the same source, `validation/apc_4.2x4/`).
pub const APC_42X4_PE0: &str = include_str!("../../tests/data/apc-geometry/42x4-PERF.PE0");

/// The polar set the APC presets' sections take by Reynolds number: NACA 4412 (APC's
/// geometry files: "APC12 airfoil is equivalent to NACA 4412"), XFLR5, Ncrit 6, the set
/// qprop.c's validation runs these propellers with (`case::polars`).
pub const APC_POLAR_SET: &str = "naca4412-xflr5-ncrit6";
/// The 4.2x4's polar set: Clark Y (its geometry file: CLARK-Y from root to tip), XFLR5,
/// Ncrit 7, as qprop.c's validation of it.
pub const APC_42X4_POLAR_SET: &str = "clarky-xflr5-ncrit7";

/// A propeller case: `geometry_table` rows `[r/R, c/R, β_deg]` (cutout at the first row, β
/// as tabulated), its airfoil, at `rpm` and advance ratio `j` (V∞ = J n D), ISA sea level;
/// USLL, LL and BEMT with 20 sections, a 5° azimuth step and [`APC_10X7SF_WAKE_REVOLUTIONS`]
/// of wake, to convergence. The one builder of every propeller preset and of
/// `ullt propeller FILE`.
pub fn propeller_case(
    name: &str,
    (blades, radius_m, geometry_table): (u32, f64, Vec<[f64; 3]>),
    airfoil: Airfoil,
    rpm: f64,
    j: f64,
) -> Case {
    Case::Rotor(RotorCase {
        schema_version: SCHEMA_VERSION,
        name: name.to_string(),
        rotor: RotorSpec {
            blades,
            radius_m,
            root_cutout_m: None,
            geometry_table: Some(geometry_table),
            chord_m: None,
            chord_table_m: None,
            twist_deg_per_m: None,
            twist_zero_station_m: None,
            twist_table_deg: None,
            pitch_axis_chord_fraction: 0.25,
            airfoil,
        },
        operation: Operation {
            rpm,
            axial_speed_m_s: j * rpm / 60.0 * 2.0 * radius_m,
            air_density_kg_m3: ISA_SEA_LEVEL_DENSITY,
            speed_of_sound_m_s: ISA_SEA_LEVEL_SPEED_OF_SOUND,
            dynamic_viscosity_pa_s: None,
            collective_deg: None,
            collective_075r_deg: None,
            trim: None,
        },
        motion: Motion::default(),
        solver: SolverSettings {
            models: vec![Model::Usll, Model::Ll, Model::Bemt],
            sections: 20,
            azimuth_step_deg: Some(5.0),
            ..rotor_solver(APC_10X7SF_WAKE_REVOLUTIONS)
        },
    })
}

/// A shipped polar set as the airfoil: the linear unsteady theory's slope thin-airfoil 2π
/// (in steady flow the polar's secant ratio makes each section's lift its polar's, whatever
/// this slope; it sets only the unsteady response's scale).
pub fn polar_set_airfoil(name: &str) -> Airfoil {
    Airfoil::Polar { lift_slope_per_rad: 2.0 * std::f64::consts::PI, polar: PolarSource::Shipped(name.to_string()) }
}

/// The blade of one of the shipped APC geometry files: blades, radius (m), table.
pub fn apc_blade(pe0: &str) -> (u32, f64, Vec<[f64; 3]>) {
    let g = super::apc_file::parse_apc_geometry(pe0).expect("the shipped APC geometry files read");
    (g.blades, g.radius_m(), g.case_table().0)
}

/// Wake revolutions kept for the APC 10x7 SF preset.
pub const APC_10X7SF_WAKE_REVOLUTIONS: f64 = 10.0;

fn pitch(amplitude_deg: f64, per_rev: f64) -> Motion {
    Motion { pitch: vec![PitchHarmonic { amplitude_deg, per_rev, phase_deg: 0.0 }], flap: vec![] }
}

/// OpenFAST OLAF's elliptic wing (r-test `EllipticalWing_OLAF`), steady, impulsively
/// started: 0.25 s steps move the wake a quarter root chord; 400 steps leave 100 m
/// (20 spans) of wake.
fn wing_elliptic() -> Case {
    Case::Wing(WingCase {
        schema_version: SCHEMA_VERSION,
        name: "wing-elliptic".to_string(),
        wing: WingSpec {
            span_m: 5.0,
            root_chord_m: 1.0,
            planform: Planform::Elliptic,
            chord_table_m: None,
            pitch_axis_chord_fraction: 0.25,
        },
        operation: WingOperation {
            // |(1.0, 0, 0.1)| m/s, the OLAF case's wind vector.
            freestream_m_s: libm::sqrt(1.01),
            alpha_deg: 5.7106,
            air_density_kg_m3: ISA_SEA_LEVEL_DENSITY,
        },
        motion: WingMotion::default(),
        solver: wing_solver(0.25, 400),
    })
}

/// An AR-4 elliptic wing in harmonic heave at span reduced frequency ω(b/2)/U = 1:
/// 80 steps per period (U Δt = 0.157 m ≈ c0/8), 6 periods.
fn wing_heave() -> Case {
    let span_m = 4.0;
    let freestream_m_s = 10.0;
    let omega = freestream_m_s / (0.5 * span_m); // rad/s, ω(b/2)/U = 1
    let period_s = 2.0 * std::f64::consts::PI / omega;
    Case::Wing(WingCase {
        schema_version: SCHEMA_VERSION,
        name: "wing-heave".to_string(),
        wing: WingSpec {
            span_m,
            // AR = b²/S = 4b/(π c0) = 4.
            root_chord_m: span_m / std::f64::consts::PI,
            planform: Planform::Elliptic,
            chord_table_m: None,
            pitch_axis_chord_fraction: 0.25,
        },
        operation: WingOperation { freestream_m_s, alpha_deg: 0.0, air_density_kg_m3: ISA_SEA_LEVEL_DENSITY },
        motion: WingMotion {
            heave: vec![HeaveHarmonic {
                amplitude_m: 0.01 * span_m,
                frequency_hz: omega / (2.0 * std::f64::consts::PI),
                phase_deg: 0.0,
            }],
            pitch: vec![],
        },
        solver: wing_solver(period_s / 80.0, 480),
    })
}

/// Every built-in case, in the order `ullt presets` lists them.
pub fn presets() -> Vec<Preset> {
    vec![
        Preset {
            name: "bo105-hover",
            description: "BO-105 40% model rotor in hover (seed Table 1, NACA 23012 mean line, 1041 rpm, theta75 = 5 deg); measured T = 3254 N, Q = 457 Nm",
            case: bo105("bo105-hover", Motion::default()),
            measured: &BO105_HOVER_MEASURED,
        },
        Preset {
            name: "bo105-pitch-1p",
            description: "BO-105 in hover, 1 deg collective pitch at 1/rev about theta75 = 5 deg (seed Figs. 3-5)",
            case: bo105("bo105-pitch-1p", pitch(1.0, 1.0)),
            measured: &[],
        },
        Preset {
            name: "bo105-pitch-2p",
            description: "BO-105 in hover, 1 deg collective pitch at 2/rev (seed Fig. 3)",
            case: bo105("bo105-pitch-2p", pitch(1.0, 2.0)),
            measured: &[],
        },
        Preset {
            name: "bo105-pitch-4p",
            description: "BO-105 in hover, 1 deg collective pitch at 4/rev (seed Figs. 3-5)",
            case: bo105("bo105-pitch-4p", pitch(1.0, 4.0)),
            measured: &[],
        },
        Preset {
            name: "bo105-flap-2p",
            description: "BO-105 in hover, rigid flap of 0.01 m at the tip at 2/rev (seed Fig. 6)",
            case: bo105(
                "bo105-flap-2p",
                Motion { pitch: vec![], flap: vec![FlapHarmonic { tip_amplitude_m: 0.01, per_rev: 2.0, phase_deg: 0.0 }] },
            ),
            measured: &[],
        },
        Preset {
            name: "proprotor-axial",
            description: "Seed Table 2 proprotor in axial flight, 200 keas = 102.89 m/s, 300 rpm, theta75 = 55 deg; 3 blades ASSUMED (the seed gives no count)",
            case: proprotor("proprotor-axial", Motion::default()),
            measured: &[],
        },
        Preset {
            name: "proprotor-pitch-2p",
            description: "Seed Table 2 proprotor at 200 keas, 1 deg collective pitch at 2/rev (seed Fig. 9); 3 blades ASSUMED",
            case: proprotor("proprotor-pitch-2p", pitch(1.0, 2.0)),
            measured: &[],
        },
        Preset {
            name: "apc-10x7sf",
            description: "APC 10x7 Slow Flyer propeller, APC's geometry file (10x7SF-PERF.PE0: beta 16.5 deg at 0.75 R), 2 blades, D = 10 in, 5003 rpm, J = 0.430; measured C_T = 0.0968, C_P = 0.0648, eta = 0.642 (UIUC); NACA 4412 polars by Reynolds number (XFLR5, Ncrit 6)",
            case: propeller_case(
                "apc-10x7sf",
                apc_blade(APC_10X7SF_PE0),
                polar_set_airfoil(APC_POLAR_SET),
                APC_10X7SF_RPM,
                APC_10X7SF_J,
            ),
            measured: &APC_10X7SF_MEASURED,
        },
        Preset {
            name: "apc-10x7sf-uiuc",
            description: "APC 10x7 Slow Flyer as apc-10x7sf, its blade the UIUC Propeller Database's measured geometry (r/R, c/R, beta: 14.38 deg at 0.75 R) instead of APC's file; the same polars and point (measured C_T = 0.0968, C_P = 0.0648, eta = 0.642)",
            case: propeller_case(
                "apc-10x7sf-uiuc",
                (2, 0.5 * APC_10X7SF_DIAMETER_M, APC_10X7SF_GEOMETRY.to_vec()),
                polar_set_airfoil(APC_POLAR_SET),
                APC_10X7SF_RPM,
                APC_10X7SF_J,
            ),
            measured: &APC_10X7SF_MEASURED,
        },
        Preset {
            name: "apc-16x8e",
            description: "APC 16x8 E (electric) propeller, APC's geometry file (16x8E-PERF.PE0), 2 blades, D = 16 in, 5027 rpm, J = 0.406; measured C_T = 0.047845, C_P = 0.025409, eta = 0.7648 (UIUC); NACA 4412 polars by Reynolds number (XFLR5, Ncrit 6)",
            case: propeller_case("apc-16x8e", apc_blade(APC_16X8E_PE0), polar_set_airfoil(APC_POLAR_SET), 5027.0, 0.406162),
            measured: &APC_16X8E_MEASURED,
        },
        Preset {
            name: "apc-4.2x4",
            description: "APC 4.2x4 (Free Flight) propeller, APC's geometry file (42x4-PERF.PE0), 2 blades, D = 4.2 in, 10042 rpm, J = 0.409; measured C_T = 0.110272, C_P = 0.098839, eta = 0.456059 (UIUC); Clark Y polars by Reynolds number (XFLR5, Ncrit 7)",
            case: propeller_case("apc-4.2x4", apc_blade(APC_42X4_PE0), polar_set_airfoil(APC_42X4_POLAR_SET), 10042.0, 0.408774),
            measured: &APC_42X4_MEASURED,
        },
        Preset {
            name: "knight-hefner-4b",
            description: "Knight & Hefner's 4-bladed rotor in hover (NACA TN-626, 1937): R 0.762 m, c 0.0508 m, untwisted NACA 0015 (2 pi lift, XFOIL drag at Re 2e5), 960 rpm, 8 deg; measured C_T = 0.004905, C_P = 0.000460",
            case: untwisted_hover(
                "knight-hefner-4b",
                (4, KNIGHT_HEFNER_RADIUS_M, KNIGHT_HEFNER_CHORD_M, KNIGHT_HEFNER_CUTOUT),
                symmetric_with_drag(&NACA_0015_DRAG_XFOIL_RE_2E5),
                KNIGHT_HEFNER_TIP_SPEED_M_S / KNIGHT_HEFNER_RADIUS_M * 60.0 / (2.0 * std::f64::consts::PI),
                8.0,
            ),
            measured: &KNIGHT_HEFNER_4B_MEASURED,
        },
        Preset {
            name: "caradonna-tung",
            description: "Caradonna & Tung's model rotor in hover (NASA TM-81232, 1981): 2 blades, R 1.143 m, c 0.1905 m, untwisted NACA 0012 (2 pi lift, XFLR5 drag at Re 1e6), 1250 rpm, 8 deg; measured C_T = 0.00459",
            case: untwisted_hover(
                "caradonna-tung",
                (2, 1.143, 0.1905, 0.167),
                symmetric_with_drag(&polar_drag(&super::polars::NACA_0012_XFLR5_RE_1E6)),
                1250.0,
                8.0,
            ),
            measured: &CARADONNA_TUNG_MEASURED,
        },
        Preset {
            name: "wing-elliptic",
            description: "OpenFAST OLAF elliptic wing: span 5 m, root chord 1 m, alpha = 5.7106 deg, steady; Prandtl C_L = 0.4765",
            case: wing_elliptic(),
            measured: &[],
        },
        Preset {
            name: "wing-heave",
            description: "AR-4 elliptic wing (span 4 m) in harmonic heave, 0.04 m at omega*(b/2)/U = 1, U = 10 m/s (Sclavounos 1987)",
            case: wing_heave(),
            measured: &[],
        },
    ]
}

/// The preset called `name`, if there is one.
pub fn preset(name: &str) -> Option<Case> {
    presets().into_iter().find(|p| p.name == name).map(|p| p.case)
}

/// The preset names, in list order.
pub fn names() -> Vec<&'static str> {
    presets().iter().map(|p| p.name).collect()
}
