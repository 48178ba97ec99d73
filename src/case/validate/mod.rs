//! Case parsing and range checks: the gate between what a user wrote and the solvers.
//!
//! [`parse_case`] reads a JSON case (serde, `schema_version`, then [`validate`]);
//! [`validate`] checks a [`Case`] built in code (the web form, tests) and returns *every*
//! error at once. Each [`CaseError`] names the field by its path (`rotor.airfoil.cd0`,
//! `motion.pitch[0].per_rev`), the value read and the accepted range, so a user can fix a
//! case in one pass. Nothing is defaulted here: a value out of range is an error, never
//! clamped.
//!
//! The accepted ranges are the `pub const` [`Interval`]s re-exported here (they live in
//! `ranges.rs`), each with the reason for its bounds. They are physical plausibility
//! limits (a rotor of radius 50 m, a 20000 rpm model rotor), not the limits of the theory;
//! where the theory breaks down first (tip Mach number with the Prandtl-Glauert factor)
//! the check says so.
//!
//! Rules that are not plain ranges:
//! * exactly one of `chord_m` / `chord_table_m`, and of `twist_deg_per_m` /
//!   `twist_table_deg`; `twist_zero_station_m` only with the linear twist; or instead of
//!   all of them a `geometry_table` `[[r/R, c/R, β_deg], ...]` (r/R strictly increasing in
//!   (0, 1], the last at least 0.9, c/R in [0.001, 0.5], β in [−90, 90] deg): then
//!   `root_cutout_m` may be absent (the first row) but not inboard of the first row, and
//!   the collective is optional (an offset on β), at most one of its two forms;
//! * `zero_lift_angle_deg` must be 0 (or absent) when a `mean_line` is given, because the
//!   mean line sets the zero-lift angle and the number written would be ignored;
//! * tables `[[r_m, value], ...]` have ≥ 2 rows, r strictly increasing, no row beyond the
//!   tip (or the wing's half span), and must cover the lifting blade `[root_cutout_m, R]`
//!   (wing: `[0, span/2]`) so that the solver never extrapolates; rows inboard of the
//!   cutout are allowed (a table measured from the hub);
//! * a rotor needs `azimuth_step_deg`, `revolutions`, `wake_revolutions` and rejects the
//!   wing's `time_step_s`, `steps`, `wake_rows`; a wing the other way round;
//! * a wing case has no speed of sound, so `compressibility` must be `false` there;
//! * the azimuth step must divide 360° into a whole number of steps;
//! * `core_radius_chords` must be > 0 for a core model other than `"none"`; with `"none"`
//!   it is ignored and may be 0 (see `wake::biot_savart`); `core_growth_delta` is in
//!   [0, 1e5] and `kinematic_viscosity_m2_s` in (0, 1e-3];
//! * with `compressibility` on, the rotor's tip Mach number `√((ΩR)² + V∞²)/a` must be
//!   below [`MAX_TIP_MACH`], where the Prandtl-Glauert factor `1/√(1−M²)` still means
//!   something;
//! * NaN or infinity anywhere is an error.
//!
//! Where things are:
//! * this file: [`CaseError`] and the two entry points, [`parse_case`] and [`validate`];
//! * `ranges.rs`: [`Interval`], [`IntRange`], every accepted range (`pub const`,
//!   re-exported here) and the number format of the messages;
//! * `parse.rs`: a serde error turned into a field path, with a minimal JSON span tree;
//! * `checker.rs`: the `Checker` that collects the errors, and the rules both kinds of case
//!   share (finite, in range, integer range, required, tables, schema version, harmonics);
//! * `rotor.rs`: the rotor case: blade, airfoil and mean line, operation (tip Mach), motion;
//! * `wing.rs`: the wing case;
//! * `solver.rs`: the solver settings: those of every case, then the rotor's and the wing's.

mod checker;
mod parse;
pub mod ranges;
mod rotor;
mod solver;
mod wing;

pub use ranges::*;

use super::schema::*;
use checker::Checker;
use parse::{json_tree, serde_error, short_message};
use std::fmt;

// ---------------------------------------------------------------------------------------
// Errors
// ---------------------------------------------------------------------------------------

/// One problem in a case: which field, what it held, and what would be accepted.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct CaseError {
    /// Path of the field, e.g. `rotor.radius_m`, `motion.pitch[0].per_rev`, `kind`, or
    /// `json` for a file that is not JSON at all.
    pub field: String,
    /// The value read, as written (empty when the field is missing).
    pub value: String,
    /// What is wrong and what is accepted, e.g. `must be in (0, 50] m`.
    pub message: String,
}

impl CaseError {
    fn new(field: impl Into<String>, value: impl Into<String>, message: impl Into<String>) -> Self {
        Self {
            field: one_line(field.into()),
            value: one_line(shown_input(&value.into())),
            message: one_line(message.into()),
        }
    }
}

/// `s` with its control characters escaped (`\n`), so an error stays one line whatever a
/// key held (the fuzz test found a key with a newline).
fn one_line(s: String) -> String {
    if s.chars().any(char::is_control) {
        s.chars().map(|c| if c.is_control() { c.escape_debug().to_string() } else { c.to_string() }).collect()
    } else {
        s
    }
}

impl fmt::Display for CaseError {
    /// One line: `rotor.radius_m = -1: must be in (0, 50] m`, or `field: message` when
    /// there is no value.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.value.is_empty() {
            write!(f, "{}: {}", self.field, self.message)
        } else {
            write!(f, "{} = {}: {}", self.field, self.value, self.message)
        }
    }
}

impl std::error::Error for CaseError {}

// ---------------------------------------------------------------------------------------
// Parsing
// ---------------------------------------------------------------------------------------

/// Reads a JSON case: syntax, `schema_version`, `kind`, the schema (unknown fields,
/// missing fields, types, enum names), then every range check of [`validate`].
///
/// A serde error becomes one [`CaseError`] whose `field` is the path recovered from the
/// error's line and column, and whose `message` keeps serde_json's text (with the line
/// and column).
pub fn parse_case(json: &str) -> Result<Case, Vec<CaseError>> {
    if json.len() > MAX_CASE_BYTES {
        return Err(vec![CaseError::new(
            "case",
            format!("{} bytes", json.len()),
            format!("a case file must be at most {MAX_CASE_BYTES} bytes (a preset is about 1000)"),
        )]);
    }
    let depth = json_nesting(json);
    if depth > MAX_CASE_NESTING {
        return Err(vec![CaseError::new(
            "json",
            format!("{depth} levels"),
            format!("a case nests at most {MAX_CASE_NESTING} levels of objects and arrays (a preset nests 4)"),
        )]);
    }
    let value: serde_json::Value =
        serde_json::from_str(json).map_err(|e| vec![CaseError::new("json", "", short_message(e.to_string()))])?;
    let obj = value.as_object().ok_or_else(|| vec![CaseError::new("json", "", "a case must be a JSON object")])?;

    match obj.get("schema_version") {
        None => {
            return Err(vec![CaseError::new(
                "schema_version",
                "",
                format!("missing field; this engine reads schema_version {SCHEMA_VERSION}"),
            )])
        }
        Some(v) if v.as_u64() != Some(u64::from(SCHEMA_VERSION)) => {
            return Err(vec![CaseError::new(
                "schema_version",
                v.to_string(),
                format!("this engine reads schema_version {SCHEMA_VERSION} only"),
            )])
        }
        Some(_) => {}
    }

    let kind = match obj.get("kind") {
        None => return Err(vec![CaseError::new("kind", "", "missing field; must be \"rotor\" or \"wing\"")]),
        Some(serde_json::Value::String(s)) if s == "rotor" || s == "wing" => s.clone(),
        Some(v) => return Err(vec![CaseError::new("kind", v.to_string(), "must be \"rotor\" or \"wing\"")]),
    };

    // The tagged enum buffers its content and loses serde_json's positions, so the variant
    // is read directly from the text with the `kind` member blanked out (same byte
    // offsets, so line and column stay right).
    let tree = json_tree::parse(json).ok_or_else(|| vec![CaseError::new("json", "", "unreadable JSON")])?;
    let blanked = json_tree::blank_member(json, &tree, "kind");
    let typed = if kind == "rotor" {
        serde_json::from_str::<RotorCase>(&blanked).map(Case::Rotor)
    } else {
        serde_json::from_str::<WingCase>(&blanked).map(Case::Wing)
    };
    let case = typed.map_err(|e| vec![serde_error(json, &tree, &e)])?;
    validate(&case)?;
    Ok(case)
}

// ---------------------------------------------------------------------------------------
// Range checks
// ---------------------------------------------------------------------------------------

/// Checks every range and rule of the module docs; returns all errors, in field order.
pub fn validate(case: &Case) -> Result<(), Vec<CaseError>> {
    let mut c = Checker::default();
    match case {
        Case::Rotor(r) => c.rotor_case(r),
        Case::Wing(w) => c.wing_case(w),
    }
    if c.errors.is_empty() {
        Ok(())
    } else {
        Err(c.finish())
    }
}
