//! The catalog: what the engine offers, as plain data the page builds itself from (the
//! wasm call `catalog_json`): the models (key, label, what they run on), the defaults the
//! engine applies to fields a case leaves out, the accepted range of each field, the inputs
//! a sweep may vary, and where the presets' drag tables come from. The values are read
//! from the engine's own definitions ([`Model::ALL`], the schema's serde defaults, found
//! by parsing the least JSON of each struct, and its `DEFAULT_*` constants, the `validate`
//! ranges, [`Parameter`]), so the page names no model, default or limit the engine does
//! not give it. The few the run
//! driver applies where it reads an absent option (the schema's `DEFAULT_*` constants: the
//! zero-twist station at 0.75 R, far-wake coarsening on, a wing's
//! free wake updated every step; the helix) and
//! the bounds the validator scales by the radius or the span are written here once more;
//! `tests/catalog.rs` checks every entry against what validation and a run do.
//!
//! Conventions: a field is named by its path in the case (`solver.tree_theta`); a harmonic
//! list's entries by `[]` (`motion.pitch[].per_rev`). A default or a limit with a `scale`
//! is a multiple of that field's value (`rotor.twist_zero_station_m` defaults to 0.75 ×
//! `rotor.radius_m`). Defaults and limits are given per kind of case (`rotor`, `wing`).

use super::schema::*;
use super::sweep::Parameter;
use super::validate::*;
use serde::de::DeserializeOwned;
use serde::Serialize;
use serde_json::{json, Value};
use std::collections::BTreeMap;

/// Everything the page needs to know about the engine's models and fields.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Catalog {
    /// Every model, in [`Model::ALL`]'s order (the order the page lists and colours them).
    pub models: Vec<ModelEntry>,
    /// Rotor cases: defaults and limits.
    pub rotor: KindEntry,
    /// Wing cases: defaults and limits.
    pub wing: KindEntry,
    /// The inputs a sweep may vary (rotor cases), in the order the page offers them.
    pub sweep: Vec<SweepInput>,
    /// When a run is refused, asked about or started by itself, by the cost model.
    pub costs: CostPolicy,
    /// The shapes a rotor's prescribed wake may take (`solver.prescribed_wake`), in the
    /// engine's order.
    pub wake_shapes: Vec<WakeShapeEntry>,
    /// The values a field of named values may take, by field: `[value, label]` as the case
    /// file spells the value (`solver.wake`, `solver.core_model`, `solver.probe_spacing`,
    /// `wing.planform`).
    pub choices: BTreeMap<&'static str, Vec<(Value, &'static str)>>,
    /// The drag tables (`rotor.airfoil.drag_table_cl_cd`) the presets carry, each with its
    /// source, so the page can say where a case's table comes from (a case whose table is
    /// row for row one of these).
    pub drag_tables: Vec<DragTableEntry>,
    /// The SI unit of each dimensional quantity a case or a result holds, so the page can
    /// show it in another system (`web/js/units.js`) without naming an SI unit of its own.
    pub units: UnitsEntry,
}

/// SI units, by case field and by result key.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct UnitsEntry {
    /// By field path (a harmonic list's entries as `[]`); a table field has one unit per
    /// column (`""` for a number without one: r/R, c/R).
    pub fields: BTreeMap<&'static str, Vec<&'static str>>,
    /// By the key of a result's number or list (a model's entry, its `mean_last_rev`,
    /// `harmonics`, `span_mean_last_rev`), the same key wherever it appears.
    pub results: BTreeMap<&'static str, &'static str>,
}

/// The units of [`UnitsEntry`]: those of the limits where a field has one (`tests/catalog.rs`
/// checks both, and that every key's unit suffix says the same).
fn units() -> UnitsEntry {
    let one = |u: &'static str| vec![u];
    let fields = BTreeMap::from([
        ("rotor.radius_m", one("m")),
        ("rotor.root_cutout_m", one("m")),
        ("rotor.chord_m", one("m")),
        ("rotor.chord_table_m", vec!["m", "m"]),
        ("rotor.twist_deg_per_m", one("deg/m")),
        ("rotor.twist_zero_station_m", one("m")),
        ("rotor.twist_table_deg", vec!["m", "deg"]),
        ("rotor.geometry_table", vec!["", "", "deg"]),
        ("operation.rpm", one("rpm")),
        ("operation.axial_speed_m_s", one("m/s")),
        ("operation.air_density_kg_m3", one("kg/m^3")),
        ("operation.speed_of_sound_m_s", one("m/s")),
        ("operation.freestream_m_s", one("m/s")),
        ("motion.flap[].tip_amplitude_m", one("m")),
        ("motion.heave[].amplitude_m", one("m")),
        ("motion.heave[].frequency_hz", one("Hz")),
        ("motion.pitch[].frequency_hz", one("Hz")),
        ("solver.kinematic_viscosity_m2_s", one("m²/s")),
        ("solver.time_step_s", one("s")),
        ("wing.span_m", one("m")),
        ("wing.root_chord_m", one("m")),
        ("wing.chord_table_m", vec!["m", "m"]),
    ]);
    let results = BTreeMap::from([
        ("time_s", "s"),
        ("thrust_n", "N"),
        ("torque_nm", "N·m"),
        ("power_w", "W"),
        ("lift_n", "N"),
        ("thrust_amplitude_n", "N"),
        ("r_m", "m"),
        ("y_m", "m"),
        ("circulation_m2_s", "m²/s"),
        ("lift_n_per_m", "N/m"),
        ("induced_angle_deg", "deg"),
        ("induced_inflow_m_s", "m/s"),
        ("thrust_n_per_m", "N/m"),
        ("torque_nm_per_m", "N·m/m"),
        ("wake_inflow_m_s", "m/s"),
    ]);
    UnitsEntry { fields, results }
}

/// A drag table of the presets and where it comes from.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct DragTableEntry {
    /// One line: airfoil, Reynolds number, measured or computed, and the source.
    pub description: &'static str,
    /// `[c_l, c_d]` rows, as the case writes them.
    pub rows: Vec<[f64; 2]>,
}

/// The presets' drag tables ([`super::presets`]' constants; `tests/catalog.rs` checks that
/// every preset's table is one of them).
fn drag_tables() -> Vec<DragTableEntry> {
    use super::polars::NACA_0012_XFLR5_RE_1E6;
    use super::presets::{polar_drag, NACA_0015_DRAG_XFOIL_RE_2E5, NACA_23012_DRAG_RE_3E6, NACA_4412_RE_80K};
    vec![
        DragTableEntry {
            description: "NACA 23012, Re 3e6, smooth: measured, NACA Report 824 (Siemens' digitization)",
            rows: NACA_23012_DRAG_RE_3E6.to_vec(),
        },
        DragTableEntry {
            description: "NACA 4412, Re 8e4, Ncrit 6: computed (XFLR5 v6.61), its polar's c_d by c_l; qprop.c (MIT)",
            rows: polar_drag(&NACA_4412_RE_80K),
        },
        DragTableEntry {
            description: "NACA 0015, Re 2e5, Ncrit 9: computed (XFOIL 6.99), its polar's c_d by c_l, |alpha| <= 15 deg",
            rows: NACA_0015_DRAG_XFOIL_RE_2E5.to_vec(),
        },
        DragTableEntry {
            description: "NACA 0012, Re 1e6, Ncrit 6: computed (XFLR5 v6.61), its polar's c_d by c_l; qprop.c (MIT)",
            rows: polar_drag(&NACA_0012_XFLR5_RE_1E6),
        },
    ]
}

/// A field's `[value, label]` pairs, the value as the case file writes it.
fn choices_of<T: Serialize + Copy>(list: &[(T, &'static str)]) -> Vec<(Value, &'static str)> {
    list.iter().map(|(v, label)| (serde_json::to_value(v).expect("a named value serializes"), *label)).collect()
}

/// One shape of a rotor's prescribed wake.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct WakeShapeEntry {
    /// The name a case gives it.
    pub name: &'static str,
    /// A short label.
    pub label: &'static str,
    /// What it is, in one line.
    pub description: &'static str,
}

/// When a run is refused, asked about or started by itself (seconds by the cost model;
/// `validate`'s constants).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct CostPolicy {
    /// Refused above this (s natively), whatever is asked.
    pub max_run_s: f64,
    /// Refused above this peak memory (bytes).
    pub max_memory_bytes: f64,
    /// The command line (`ullt run`, `ullt sweep`) asks for `--force` above this (s natively).
    pub command_line_asks_above_s: f64,
    /// The page asks before a run above this (s on the page).
    pub page_asks_above_s: f64,
    /// A share link starts its run by itself up to this (s on the page).
    pub link_autorun_max_s: f64,
    /// The page's time over the cost model's native seconds.
    pub page_slowdown: f64,
}

/// One model.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ModelEntry {
    /// The key of `solver.models` and of the result's `models`.
    pub key: &'static str,
    /// The name people read.
    pub label: &'static str,
    /// What it is, in one line.
    pub description: &'static str,
    /// The kinds of case it runs on (`"rotor"`, `"wing"`).
    pub runs_on: Vec<&'static str>,
    /// True when it leaves a vortex wake to draw (BEMT has none).
    pub wake: bool,
}

/// Defaults and limits of one kind of case, by field path.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct KindEntry {
    pub defaults: BTreeMap<String, FieldDefault>,
    pub limits: BTreeMap<String, Limit>,
}

/// The value the engine uses for a field a case leaves out.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct FieldDefault {
    /// The value (number, string or bool), in the field's unit unless `unit` says otherwise.
    pub value: Value,
    /// A field path: the default is `value` times that field's value.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub scale: Option<&'static str>,
    /// The unit of `value` when it is not the field's own (a rotor's free-wake update
    /// interval defaults to an azimuth in `"deg"`, rounded to whole steps).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub unit: Option<&'static str>,
}

/// The accepted range of a field.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Limit {
    pub min: f64,
    pub max: f64,
    /// True when `min` itself is refused.
    pub min_open: bool,
    /// True when `max` itself is refused.
    pub max_open: bool,
    pub unit: &'static str,
    /// True for a whole number.
    pub integer: bool,
    /// A field path: the bounds are `min`, `max` times that field's value.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub scale: Option<&'static str>,
}

/// An input a sweep may vary.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SweepInput {
    /// The name `ullt sweep --vary` and `sweep_point_case` read.
    pub name: String,
    /// The case field it sets (the advance ratio `j` sets `operation.axial_speed_m_s`).
    pub field: &'static str,
    /// A short symbol for plot titles.
    pub short: &'static str,
    /// The label people read, with the unit.
    pub label: &'static str,
    /// The SI unit of the value varied (`""` for the advance ratio, a number without one).
    pub unit: &'static str,
}

/// The catalog.
pub fn catalog() -> Catalog {
    Catalog {
        models: Model::ALL.into_iter().map(model_entry).collect(),
        choices: BTreeMap::from([
            ("solver.wake", choices_of(&WakeKind::CHOICES)),
            ("solver.free_wake_method", choices_of(&FreeWakeMethod::CHOICES)),
            ("solver.core_model", choices_of(&CoreModel::CHOICES)),
            ("solver.probe_spacing", choices_of(&ProbeSpacingSpec::CHOICES)),
            ("wing.planform", choices_of(&Planform::CHOICES)),
            ("operation.trim.target", choices_of(&TrimTarget::CHOICES.map(|(t, _, label)| (t, label)))),
            ("operation.trim.by", choices_of(&TrimControl::CHOICES.map(|(c, _, label)| (c, label)))),
        ]),
        wake_shapes: crate::wake::model::rotor_wake_shape_texts()
            .map(|(name, label, description)| WakeShapeEntry { name, label, description })
            .collect(),
        costs: CostPolicy {
            max_run_s: MAX_RUN_SECONDS,
            max_memory_bytes: MAX_MEMORY_BYTES,
            command_line_asks_above_s: COMMAND_LINE_ASKS_ABOVE_S,
            page_asks_above_s: PAGE_ASKS_ABOVE_S,
            link_autorun_max_s: LINK_AUTORUN_MAX_S,
            page_slowdown: PAGE_SLOWDOWN,
        },
        rotor: KindEntry { defaults: rotor_defaults(), limits: rotor_limits() },
        wing: KindEntry { defaults: wing_defaults(), limits: wing_limits() },
        sweep: sweep_inputs(),
        drag_tables: drag_tables(),
        units: units(),
    }
}

/// The catalog as JSON text (what the wasm call returns).
pub fn catalog_json() -> String {
    serde_json::to_string(&catalog()).expect("the catalog serializes")
}

fn model_entry(m: Model) -> ModelEntry {
    let runs_on = if m.runs_on_wings() { vec!["rotor", "wing"] } else { vec!["rotor"] };
    ModelEntry { key: m.key(), label: m.label(), description: m.description(), runs_on, wake: m.leaves_wake() }
}

// ---------------------------------------------------------------------------------------
// Defaults
// ---------------------------------------------------------------------------------------

/// The serde defaults of `T`: the fields its serialization holds that `required` (the
/// least JSON `T` parses from) did not give, under `prefix`.
fn serde_defaults<T: DeserializeOwned + Serialize>(prefix: &str, required: Value) -> Vec<(String, FieldDefault)> {
    let given: Vec<String> = required.as_object().expect("an object").keys().cloned().collect();
    let filled: T = serde_json::from_value(required).expect("the least JSON parses");
    let Value::Object(all) = serde_json::to_value(filled).expect("serializes") else {
        unreachable!("a struct serializes to an object")
    };
    all.into_iter()
        .filter(|(k, _)| !given.contains(k))
        .map(|(k, value)| (format!("{prefix}.{k}"), FieldDefault { value, scale: None, unit: None }))
        .collect()
}

fn plain(field: &str, value: Value) -> (String, FieldDefault) {
    (field.to_string(), FieldDefault { value, scale: None, unit: None })
}

/// The least solver settings that parse; everything else has a default.
fn least_solver() -> Value {
    json!({ "models": [], "wake": "prescribed", "sections": 0, "chord_probes": 0, "tolerance": 0.0, "compressibility": false })
}

/// Defaults every case shares: the solver's serde defaults and the `DEFAULT_*` constants.
fn solver_defaults() -> Vec<(String, FieldDefault)> {
    let mut d = serde_defaults::<SolverSettings>("solver", least_solver());
    d.push(plain("solver.chordwise_panels", json!(DEFAULT_CHORDWISE_PANELS)));
    d.push(plain("solver.tree_theta", json!(DEFAULT_TREE_THETA)));
    d
}

fn rotor_defaults() -> BTreeMap<String, FieldDefault> {
    let mut d = solver_defaults();
    d.extend(serde_defaults::<Airfoil>("rotor.airfoil", json!({ "lift_slope_per_rad": 0.0 })));
    d.extend(serde_defaults::<PitchHarmonic>("motion.pitch[]", json!({ "amplitude_deg": 0.0, "per_rev": 0.0 })));
    d.extend(serde_defaults::<FlapHarmonic>("motion.flap[]", json!({ "tip_amplitude_m": 0.0, "per_rev": 0.0 })));
    // What the run driver (`driver::setup`) applies to an absent option.
    d.push((
        "rotor.twist_zero_station_m".into(),
        FieldDefault { value: json!(DEFAULT_TWIST_ZERO_STATION_R), scale: Some("rotor.radius_m"), unit: None },
    ));
    d.push(plain("solver.prescribed_wake", json!(crate::wake::model::DEFAULT_ROTOR_WAKE_SHAPE)));
    d.push(plain("solver.far_wake_coarsening", json!(DEFAULT_FAR_WAKE_COARSENING)));
    d.push(plain("solver.free_wake_revolutions", json!(DEFAULT_FREE_WAKE_REVOLUTIONS)));
    d.push(plain("solver.free_wake_method", json!(FreeWakeMethod::TimeMarching)));
    d.push(plain("solver.free_wake_roll_up", json!(DEFAULT_FREE_WAKE_ROLL_UP)));
    d.push((
        "solver.free_wake_update_steps".into(),
        FieldDefault { value: json!(DEFAULT_FREE_WAKE_UPDATE_DEG), scale: None, unit: Some("deg") },
    ));
    d.into_iter().collect()
}

fn wing_defaults() -> BTreeMap<String, FieldDefault> {
    let mut d = solver_defaults();
    d.extend(serde_defaults::<WingSpec>(
        "wing",
        json!({ "span_m": 0.0, "root_chord_m": 0.0, "planform": Planform::Rectangular }),
    ));
    d.extend(serde_defaults::<WingOperation>("operation", json!({ "freestream_m_s": 0.0, "alpha_deg": 0.0 })));
    d.extend(serde_defaults::<HeaveHarmonic>("motion.heave[]", json!({ "amplitude_m": 0.0, "frequency_hz": 0.0 })));
    d.extend(serde_defaults::<WingPitchHarmonic>(
        "motion.pitch[]",
        json!({ "amplitude_deg": 0.0, "frequency_hz": 0.0 }),
    ));
    // A wing's free wake is re-evaluated every step (`driver::setup::free_wake_update_steps`).
    d.push(plain("solver.free_wake_update_steps", json!(DEFAULT_WING_FREE_WAKE_UPDATE_STEPS)));
    d.into_iter().collect()
}

// ---------------------------------------------------------------------------------------
// Limits
// ---------------------------------------------------------------------------------------

fn real(field: &str, i: Interval) -> (String, Limit) {
    let limit = Limit {
        min: i.lo,
        max: i.hi,
        min_open: i.lo_open,
        max_open: i.hi_open,
        unit: i.unit,
        integer: false,
        scale: None,
    };
    (field.to_string(), limit)
}

fn scaled(field: &str, i: Interval, scale: &'static str) -> (String, Limit) {
    let (f, l) = real(field, i);
    (f, Limit { scale: Some(scale), ..l })
}

fn int(field: &str, r: IntRange) -> (String, Limit) {
    let limit = Limit {
        min: r.lo as f64,
        max: r.hi as f64,
        min_open: false,
        max_open: false,
        unit: "",
        integer: true,
        scale: None,
    };
    (field.to_string(), limit)
}

/// The ranges every case shares (the solver's).
fn solver_limits() -> Vec<(String, Limit)> {
    vec![
        int("solver.sections", SECTIONS),
        int("solver.chord_probes", CHORD_PROBES),
        int("solver.chordwise_panels", CHORDWISE_PANELS),
        real("solver.tolerance", TOLERANCE),
        int("solver.max_iterations", MAX_ITERATIONS),
        int("solver.free_wake_update_steps", FREE_WAKE_UPDATE_STEPS),
        real("solver.tree_theta", TREE_THETA),
        real("solver.core_radius_chords", CORE_RADIUS_CHORDS),
        real("solver.core_growth_delta", CORE_GROWTH_DELTA),
        real("solver.kinematic_viscosity_m2_s", KINEMATIC_VISCOSITY_M2_S),
    ]
}

fn rotor_limits() -> BTreeMap<String, Limit> {
    const R: &str = "rotor.radius_m";
    let mut l = solver_limits();
    l.extend([
        int("rotor.blades", BLADES),
        real("rotor.radius_m", RADIUS_M),
        scaled("rotor.root_cutout_m", Interval::closed_open(0.0, ROOT_CUTOUT_FRACTION, "m"), R),
        scaled("rotor.chord_m", Interval::closed(MIN_CHORD_FRACTION, CHORD_FRACTION_OF_RADIUS, "m"), R),
        scaled("rotor.twist_zero_station_m", Interval::closed(0.0, 1.0, "m"), R),
        real("rotor.pitch_axis_chord_fraction", PITCH_AXIS_CHORD_FRACTION),
        real("rotor.airfoil.lift_slope_per_rad", LIFT_SLOPE_PER_RAD),
        real("rotor.airfoil.zero_lift_angle_deg", ZERO_LIFT_ANGLE_DEG),
        real("rotor.airfoil.cd0", CD0),
        real("rotor.airfoil.cd1_per_rad", CD1_PER_RAD),
        real("rotor.airfoil.cd2_per_rad2", CD2_PER_RAD2),
        real("operation.rpm", RPM),
        real("operation.axial_speed_m_s", AXIAL_SPEED_M_S),
        real("operation.air_density_kg_m3", AIR_DENSITY_KG_M3),
        real("operation.speed_of_sound_m_s", SPEED_OF_SOUND_M_S),
        real("operation.collective_deg", COLLECTIVE_DEG),
        real("operation.collective_075r_deg", COLLECTIVE_DEG),
        real("motion.pitch[].amplitude_deg", PITCH_AMPLITUDE_DEG),
        real("motion.pitch[].per_rev", PER_REV),
        scaled("motion.flap[].tip_amplitude_m", Interval::closed(0.0, FLAP_TIP_FRACTION_OF_RADIUS, "m"), R),
        real("motion.flap[].per_rev", PER_REV),
        real("solver.azimuth_step_deg", AZIMUTH_STEP_DEG),
        real("solver.revolutions", REVOLUTIONS),
        real("solver.wake_revolutions", WAKE_REVOLUTIONS),
        real("solver.convergence_tolerance", CONVERGENCE_TOLERANCE),
        real("solver.free_wake_revolutions", FREE_WAKE_REVOLUTIONS),
    ]);
    l.into_iter().collect()
}

fn wing_limits() -> BTreeMap<String, Limit> {
    const SPAN: &str = "wing.span_m";
    let mut l = solver_limits();
    l.extend([
        real("wing.span_m", SPAN_M),
        scaled("wing.root_chord_m", Interval::closed(MIN_CHORD_FRACTION, 1.0, "m"), SPAN),
        real("wing.pitch_axis_chord_fraction", PITCH_AXIS_CHORD_FRACTION),
        real("operation.freestream_m_s", FREESTREAM_M_S),
        real("operation.alpha_deg", ALPHA_DEG),
        real("operation.air_density_kg_m3", AIR_DENSITY_KG_M3),
        scaled("motion.heave[].amplitude_m", Interval::closed(0.0, 1.0, "m"), SPAN),
        real("motion.heave[].frequency_hz", FREQUENCY_HZ),
        real("motion.pitch[].amplitude_deg", PITCH_AMPLITUDE_DEG),
        real("motion.pitch[].frequency_hz", FREQUENCY_HZ),
        real("solver.time_step_s", TIME_STEP_S),
        int("solver.steps", STEPS),
        int("solver.wake_rows", STEPS),
        int("solver.free_wake_rows", STEPS),
    ]);
    l.into_iter().collect()
}

// ---------------------------------------------------------------------------------------
// Sweeps
// ---------------------------------------------------------------------------------------

/// The sweep inputs the page offers: every [`Parameter`], a harmonic's by its first entry.
pub const SWEEP_PARAMETERS: [Parameter; 9] = [
    Parameter::CollectiveDeg,
    Parameter::Collective075rDeg,
    Parameter::Rpm,
    Parameter::AxialSpeed,
    Parameter::AdvanceRatio,
    Parameter::PitchAmplitude(0),
    Parameter::PitchPerRev(0),
    Parameter::FlapAmplitude(0),
    Parameter::FlapPerRev(0),
];

fn sweep_inputs() -> Vec<SweepInput> {
    SWEEP_PARAMETERS
        .iter()
        .map(|p| {
            let (field, short, label, unit) = match p {
                Parameter::CollectiveDeg => {
                    ("operation.collective_deg", "θ", "Collective θ at the zero-twist station (deg)", "deg")
                }
                Parameter::Collective075rDeg => {
                    ("operation.collective_075r_deg", "θ₀.₇₅", "Collective θ₀.₇₅ at 0.75 R (deg)", "deg")
                }
                Parameter::Rpm => ("operation.rpm", "rpm", "Rotor speed (rpm)", "rpm"),
                Parameter::AxialSpeed => ("operation.axial_speed_m_s", "V∞", "Axial speed V∞ (m/s)", "m/s"),
                Parameter::AdvanceRatio => ("operation.axial_speed_m_s", "J", "Advance ratio J = V∞/(nD)", ""),
                Parameter::PitchAmplitude(_) => {
                    ("motion.pitch[].amplitude_deg", "pitch amplitude", "Pitch harmonic 1: amplitude (deg)", "deg")
                }
                Parameter::PitchPerRev(_) => {
                    ("motion.pitch[].per_rev", "n/rev", "Pitch harmonic 1: frequency (/rev)", "/rev")
                }
                Parameter::FlapAmplitude(_) => {
                    ("motion.flap[].tip_amplitude_m", "flap amplitude", "Flap harmonic 1: tip amplitude (m)", "m")
                }
                Parameter::FlapPerRev(_) => {
                    ("motion.flap[].per_rev", "n/rev", "Flap harmonic 1: frequency (/rev)", "/rev")
                }
            };
            SweepInput { name: p.name(), field, short, label, unit }
        })
        .collect()
}
