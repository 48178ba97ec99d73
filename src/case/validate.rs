//! Case parsing and range checks: the gate between what a user wrote and the solvers.
//!
//! [`parse_case`] reads a JSON case (serde, `schema_version`, then [`validate`]);
//! [`validate`] checks a [`Case`] built in code (the web form, tests) and returns *every*
//! error at once. Each [`CaseError`] names the field by its path (`rotor.airfoil.cd0`,
//! `motion.pitch[0].per_rev`), the value read and the accepted range, so a user can fix a
//! case in one pass. Nothing is defaulted here: a value out of range is an error, never
//! clamped.
//!
//! The accepted ranges are the `pub const` [`Interval`]s below, each with the reason for
//! its bounds. They are physical plausibility limits (a rotor of radius 50 m, a 20000 rpm
//! model rotor), not the limits of the theory; where the theory breaks down first (tip
//! Mach number with the Prandtl-Glauert factor) the check says so.
//!
//! Rules that are not plain ranges:
//! * exactly one of `chord_m` / `chord_table_m`, and of `twist_deg_per_m` /
//!   `twist_table_deg`; `twist_zero_station_m` only with the linear twist;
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
//!   it is ignored and may be 0 (see `wake::biot_savart`);
//! * with `compressibility` on, the rotor's tip Mach number `√((ΩR)² + V∞²)/a` must be
//!   below [`MAX_TIP_MACH`], where the Prandtl-Glauert factor `1/√(1−M²)` still means
//!   something;
//! * NaN or infinity anywhere is an error.

use super::schema::*;
use crate::section::mean_line::MeanLine;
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
        Self { field: field.into(), value: value.into(), message: message.into() }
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
// Accepted ranges
// ---------------------------------------------------------------------------------------

/// A real interval with open or closed ends and a unit, printed as `(0, 50] m`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Interval {
    pub lo: f64,
    pub hi: f64,
    pub lo_open: bool,
    pub hi_open: bool,
    pub unit: &'static str,
}

impl Interval {
    /// `[lo, hi]`.
    pub const fn closed(lo: f64, hi: f64, unit: &'static str) -> Self {
        Self { lo, hi, lo_open: false, hi_open: false, unit }
    }
    /// `(lo, hi]`.
    pub const fn open_closed(lo: f64, hi: f64, unit: &'static str) -> Self {
        Self { lo, hi, lo_open: true, hi_open: false, unit }
    }
    /// `[lo, hi)`.
    pub const fn closed_open(lo: f64, hi: f64, unit: &'static str) -> Self {
        Self { lo, hi, lo_open: false, hi_open: true, unit }
    }
    /// True when `x` (finite) lies in the interval.
    pub fn contains(&self, x: f64) -> bool {
        let above = if self.lo_open { x > self.lo } else { x >= self.lo };
        let below = if self.hi_open { x < self.hi } else { x <= self.hi };
        above && below
    }
}

impl fmt::Display for Interval {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let l = if self.lo_open { '(' } else { '[' };
        let r = if self.hi_open { ')' } else { ']' };
        write!(f, "{l}{}, {}{r}", fmt_f64(self.lo), fmt_f64(self.hi))?;
        if !self.unit.is_empty() {
            write!(f, " {}", self.unit)?;
        }
        Ok(())
    }
}

/// An inclusive integer range, printed as `an integer in [1, 12]`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct IntRange {
    pub lo: u32,
    pub hi: u32,
}

impl fmt::Display for IntRange {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "an integer in [{}, {}]", self.lo, self.hi)
    }
}

/// Blades per rotor: from a single-bladed (counterweighted) rotor to the 12 of large
/// contra-rotating propellers.
pub const BLADES: IntRange = IntRange { lo: 1, hi: 12 };
/// Tip radius (m): model rotors to the largest helicopter rotors (Mi-26: 16 m), with
/// room for wind-turbine-sized blades.
pub const RADIUS_M: Interval = Interval::open_closed(0.0, 50.0, "m");
/// Root cutout as a fraction of R, `[0, 0.9)`: at least the outer 10% of the radius lifts.
pub const ROOT_CUTOUT_FRACTION: f64 = 0.9;
/// Chord as a fraction of R, `(0, 1/2]`: a lifting line needs a slender blade; at
/// c = R/2 the aspect ratio is already 2.
pub const CHORD_FRACTION_OF_RADIUS: f64 = 0.5;
/// Total twist over the lifting blade, `|twist rate|·(R − cutout)` or any table entry
/// (deg): 90° would turn the section flat to the flow.
pub const MAX_TOTAL_TWIST_DEG: f64 = 90.0;
/// Pitch (feathering) axis as a fraction of the chord from the leading edge.
pub const PITCH_AXIS_CHORD_FRACTION: Interval = Interval::closed(0.0, 1.0, "");
/// Lift-curve slope (1/rad): thin-airfoil theory gives 2π ≈ 6.28; measured slopes are
/// lower; above 10 is no airfoil.
pub const LIFT_SLOPE_PER_RAD: Interval = Interval::open_closed(0.0, 10.0, "1/rad");
/// Zero-lift angle (deg): NACA sections lie within about ±5° (Abbott & von Doenhoff).
pub const ZERO_LIFT_ANGLE_DEG: Interval = Interval::closed(-10.0, 10.0, "deg");
/// Profile drag at zero angle: smooth airfoils ≈ 0.005, rough or thick ≈ 0.02.
pub const CD0: Interval = Interval::closed(0.0, 0.2, "");
/// Linear drag term (1/rad) of `cd0 + cd1 α + cd2 α²`.
pub const CD1_PER_RAD: Interval = Interval::closed(-1.0, 1.0, "1/rad");
/// Quadratic drag term (1/rad²).
pub const CD2_PER_RAD2: Interval = Interval::closed(0.0, 10.0, "1/rad^2");
/// Rotor speed (rev/min): from slow wind turbines to small model rotors.
pub const RPM: Interval = Interval::open_closed(0.0, 20000.0, "rpm");
/// Axial flight speed (m/s), hover (0) to fast propeller flight (≈ Mach 1.2 at sea level
/// would be 400 m/s: excluded).
pub const AXIAL_SPEED_M_S: Interval = Interval::closed_open(0.0, 400.0, "m/s");
/// Air density (kg/m³): sea level is 1.225; 2 is far beyond any flight condition.
pub const AIR_DENSITY_KG_M3: Interval = Interval::open_closed(0.0, 2.0, "kg/m^3");
/// Speed of sound (m/s): 295 m/s at the tropopause, 340.3 at ISA sea level, 500 would be
/// air at about 350 °C.
pub const SPEED_OF_SOUND_M_S: Interval = Interval::open_closed(100.0, 500.0, "m/s");
/// Collective pitch at the zero-twist station (deg): negative for windmilling, 55° for
/// a proprotor in cruise (seed Table 2), 80° for a feathering propeller.
pub const COLLECTIVE_DEG: Interval = Interval::closed(-30.0, 80.0, "deg");
/// The tip Mach number must stay below this when `compressibility` is on (the
/// Prandtl-Glauert factor `1/√(1−M²)` diverges at 1 and is wrong well before).
pub const MAX_TIP_MACH: f64 = 0.95;
/// Harmonic pitch amplitude (deg): small-amplitude theory; 20° is already large.
pub const PITCH_AMPLITUDE_DEG: Interval = Interval::closed(0.0, 20.0, "deg");
/// Flap tip amplitude as a fraction of R, `[0, 0.2]`.
pub const FLAP_TIP_FRACTION_OF_RADIUS: f64 = 0.2;
/// Harmonic frequency (/rev).
pub const PER_REV: Interval = Interval::open_closed(0.0, 24.0, "/rev");
/// Harmonics per motion list.
pub const MAX_HARMONICS: usize = 8;
/// Spanwise sections per blade (wing: across the span).
pub const SECTIONS: IntRange = IntRange { lo: 2, hi: 200 };
/// Chord probes per section.
pub const CHORD_PROBES: IntRange = IntRange { lo: 1, hi: 128 };
/// Rotor azimuth step (deg): the seed converges at 2.5°.
pub const AZIMUTH_STEP_DEG: Interval = Interval::open_closed(0.0, 30.0, "deg");
/// Relative slack on `360 / azimuth_step_deg` being a whole number (the rotor solver
/// takes a whole number of steps per revolution; a step that does not divide 360° would
/// be silently changed).
const STEPS_PER_REV_SLACK: f64 = 1e-9;
/// Revolutions to run.
pub const REVOLUTIONS: Interval = Interval::open_closed(0.0, 200.0, "rev");
/// Revolutions of wake kept.
pub const WAKE_REVOLUTIONS: Interval = Interval::open_closed(0.0, 50.0, "rev");
/// Normalized change in circulation that ends a step's iteration.
pub const TOLERANCE: Interval = Interval::open_closed(0.0, 0.1, "");
/// Iteration limit per step.
pub const MAX_ITERATIONS: IntRange = IntRange { lo: 1, hi: 1000 };
/// Vortex core radius (chords) with a core model; with `"none"` 0 is also accepted.
pub const CORE_RADIUS_CHORDS: Interval = Interval::open_closed(0.0, 2.0, "chords");
/// Core radius (chords) accepted with core model `"none"` (ignored by the kernel).
pub const CORE_RADIUS_CHORDS_NO_CORE: Interval = Interval::closed(0.0, 2.0, "chords");
/// Wing span (m).
pub const SPAN_M: Interval = Interval::open_closed(0.0, 1000.0, "m");
/// Wing freestream speed (m/s).
pub const FREESTREAM_M_S: Interval = Interval::open_closed(0.0, 400.0, "m/s");
/// Wing angle of attack (deg): attached flow, where a potential-flow model holds.
pub const ALPHA_DEG: Interval = Interval::closed(-20.0, 20.0, "deg");
/// Heave frequency (Hz) (wing pitch too).
pub const FREQUENCY_HZ: Interval = Interval::open_closed(0.0, 1000.0, "Hz");
/// Wing time steps.
pub const STEPS: IntRange = IntRange { lo: 1, hi: 200_000 };
/// Wing time step (s): any positive finite value.
pub const TIME_STEP_S: Interval = Interval::open_closed(0.0, f64::MAX, "s");

/// Relative slack when a table's end must meet the cutout or the tip (a user writing
/// `0.5` for `0.25 × 2.0` must not be refused for rounding).
const TABLE_END_SLACK: f64 = 1e-9;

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
    let value: serde_json::Value =
        serde_json::from_str(json).map_err(|e| vec![CaseError::new("json", "", e.to_string())])?;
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

/// Turns a serde_json error into a [`CaseError`] naming the field at its position.
fn serde_error(json: &str, tree: &json_tree::Node, e: &serde_json::Error) -> CaseError {
    let message = e.to_string();
    let Some(idx) = json_tree::offset(json, e.line(), e.column()) else {
        return CaseError::new("json", "", message);
    };
    let (mut path, leaf) = json_tree::path_at(tree, idx);
    let mut value = String::new();
    if let Some(missing) = between(&message, "missing field `", "`") {
        path = join(&path, missing);
    } else if let Some((s, t)) = leaf {
        let text = &json[s..t];
        if text.len() <= 60 && !message.starts_with("unknown field") {
            value = text.to_string();
        }
    }
    if path.is_empty() {
        path = "case".to_string();
    }
    CaseError::new(path, value, message)
}

fn between<'a>(s: &'a str, open: &str, close: &str) -> Option<&'a str> {
    let start = s.find(open)? + open.len();
    let len = s[start..].find(close)?;
    Some(&s[start..start + len])
}

fn join(path: &str, key: &str) -> String {
    if path.is_empty() {
        key.to_string()
    } else {
        format!("{path}.{key}")
    }
}

/// A minimal JSON span tree over text that serde_json has already accepted: enough to
/// find the field path at a byte offset and to blank out one member.
mod json_tree {
    /// A JSON value and its byte span `[start, end)` in the text.
    pub struct Node {
        pub start: usize,
        pub end: usize,
        pub kind: Kind,
    }

    pub enum Kind {
        Leaf,
        /// Members: key text (unescaped only for plain keys), key span, value.
        Object(Vec<(String, usize, usize, Node)>),
        Array(Vec<Node>),
    }

    /// Parses `text` (valid JSON) into a span tree; `None` if it is not valid after all.
    pub fn parse(text: &str) -> Option<Node> {
        let b = text.as_bytes();
        let mut i = skip_ws(b, 0);
        let n = value(b, &mut i)?;
        Some(n)
    }

    fn skip_ws(b: &[u8], mut i: usize) -> usize {
        while i < b.len() && matches!(b[i], b' ' | b'\t' | b'\n' | b'\r') {
            i += 1;
        }
        i
    }

    /// Parses a string starting at `b[*i] == '"'`; returns its end (exclusive).
    fn string(b: &[u8], i: &mut usize) -> Option<usize> {
        if b.get(*i) != Some(&b'"') {
            return None;
        }
        *i += 1;
        while *i < b.len() {
            match b[*i] {
                b'\\' => *i += 2,
                b'"' => {
                    *i += 1;
                    return Some(*i);
                }
                _ => *i += 1,
            }
        }
        None
    }

    fn value(b: &[u8], i: &mut usize) -> Option<Node> {
        let start = *i;
        match *b.get(*i)? {
            b'{' => {
                *i += 1;
                let mut members = Vec::new();
                loop {
                    *i = skip_ws(b, *i);
                    match *b.get(*i)? {
                        b'}' => {
                            *i += 1;
                            break;
                        }
                        b',' => {
                            *i += 1;
                            continue;
                        }
                        b'"' => {
                            let ks = *i;
                            let ke = string(b, i)?;
                            let key = String::from_utf8_lossy(&b[ks + 1..ke - 1]).into_owned();
                            *i = skip_ws(b, *i);
                            if b.get(*i) != Some(&b':') {
                                return None;
                            }
                            *i = skip_ws(b, *i + 1);
                            let v = value(b, i)?;
                            members.push((key, ks, ke, v));
                        }
                        _ => return None,
                    }
                }
                Some(Node { start, end: *i, kind: Kind::Object(members) })
            }
            b'[' => {
                *i += 1;
                let mut items = Vec::new();
                loop {
                    *i = skip_ws(b, *i);
                    match *b.get(*i)? {
                        b']' => {
                            *i += 1;
                            break;
                        }
                        b',' => {
                            *i += 1;
                            continue;
                        }
                        _ => items.push(value(b, i)?),
                    }
                }
                Some(Node { start, end: *i, kind: Kind::Array(items) })
            }
            b'"' => {
                string(b, i)?;
                Some(Node { start, end: *i, kind: Kind::Leaf })
            }
            _ => {
                while *i < b.len() && !matches!(b[*i], b',' | b'}' | b']' | b' ' | b'\t' | b'\n' | b'\r') {
                    *i += 1;
                }
                (*i > start).then_some(Node { start, end: *i, kind: Kind::Leaf })
            }
        }
    }

    /// Byte offset of serde_json's (1-based line, 1-based column of the last byte read).
    pub fn offset(text: &str, line: usize, column: usize) -> Option<usize> {
        if line == 0 {
            return None;
        }
        let mut start = 0;
        for _ in 1..line {
            start += text[start..].find('\n')? + 1;
        }
        let idx = start + column.saturating_sub(1);
        (idx < text.len()).then_some(idx)
    }

    /// The field path at byte `idx` (`rotor.chord_table_m[2][0]`) and, when `idx` falls in
    /// a leaf value or a key, that leaf's span.
    pub fn path_at(root: &Node, idx: usize) -> (String, Option<(usize, usize)>) {
        let mut path = String::new();
        let mut node = root;
        loop {
            match &node.kind {
                Kind::Leaf => return (path, Some((node.start, node.end))),
                Kind::Object(members) => {
                    let mut next = None;
                    for (key, ks, ke, v) in members {
                        if (*ks..*ke).contains(&idx) {
                            return (super::join(&path, key), Some((*ks, *ke)));
                        }
                        if (v.start..v.end).contains(&idx) {
                            next = Some((key, v));
                            break;
                        }
                    }
                    match next {
                        Some((key, v)) => {
                            path = super::join(&path, key);
                            node = v;
                        }
                        None => return (path, None),
                    }
                }
                Kind::Array(items) => match items.iter().position(|v| (v.start..v.end).contains(&idx)) {
                    Some(k) => {
                        path = format!("{path}[{k}]");
                        node = &items[k];
                    }
                    None => return (path, None),
                },
            }
        }
    }

    /// `text` with the top-level member `key` (and one comma next to it) replaced by
    /// spaces, newlines kept, so every other byte keeps its line and column.
    pub fn blank_member(text: &str, root: &Node, key: &str) -> String {
        let mut bytes = text.as_bytes().to_vec();
        if let Kind::Object(members) = &root.kind {
            if let Some((_, ks, _, v)) = members.iter().find(|m| m.0 == key) {
                let (mut s, mut e) = (*ks, v.end);
                let after = skip_ws(&bytes, e);
                if bytes.get(after) == Some(&b',') {
                    e = after + 1;
                } else {
                    let mut j = s;
                    while j > 0 && matches!(bytes[j - 1], b' ' | b'\t' | b'\n' | b'\r') {
                        j -= 1;
                    }
                    if j > 0 && bytes[j - 1] == b',' {
                        s = j - 1;
                    }
                }
                for c in &mut bytes[s..e] {
                    if *c != b'\n' && *c != b'\r' {
                        *c = b' ';
                    }
                }
            }
        }
        // Only ASCII bytes were written over whole members, so the text stays UTF-8.
        String::from_utf8(bytes).unwrap_or_else(|_| text.to_string())
    }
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
        Err(c.errors)
    }
}

/// Shortest text that reads back as the same `f64` (`-1`, `0.121`, `NaN`, `inf`).
fn fmt_f64(x: f64) -> String {
    if x == f64::MAX {
        "∞".to_string()
    } else {
        format!("{x}")
    }
}

#[derive(Default)]
struct Checker {
    errors: Vec<CaseError>,
}

impl Checker {
    fn err(&mut self, field: impl Into<String>, value: impl Into<String>, message: impl Into<String>) {
        self.errors.push(CaseError::new(field, value, message));
    }

    /// Finite and in `range`; returns true when it passed.
    fn real(&mut self, field: &str, x: f64, range: Interval) -> bool {
        if !x.is_finite() {
            self.err(field, fmt_f64(x), format!("must be a finite number in {range}"));
            false
        } else if !range.contains(x) {
            self.err(field, fmt_f64(x), format!("must be in {range}"));
            false
        } else {
            true
        }
    }

    /// Finite, any value.
    fn finite(&mut self, field: &str, x: f64) -> bool {
        if x.is_finite() {
            true
        } else {
            self.err(field, fmt_f64(x), "must be a finite number");
            false
        }
    }

    fn int(&mut self, field: &str, n: u32, range: IntRange) -> bool {
        if n < range.lo || n > range.hi {
            self.err(field, n.to_string(), format!("must be {range}"));
            false
        } else {
            true
        }
    }

    fn schema_version(&mut self, v: u32) {
        if v != SCHEMA_VERSION {
            self.err(
                "schema_version",
                v.to_string(),
                format!("this engine reads schema_version {SCHEMA_VERSION} only"),
            );
        }
    }

    /// A `[[r, value], ...]` table: ≥ 2 rows, finite, r strictly increasing, r in
    /// `[0, r_max]`, covering `[r_from, r_max]`, every value in `values`.
    fn table(&mut self, field: &str, rows: &[[f64; 2]], r_from: f64, r_max: f64, r_what: &str, values: Interval) {
        if rows.len() < 2 {
            self.err(field, format!("{} rows", rows.len()), "a table needs at least 2 rows [r_m, value]");
            return;
        }
        let slack = TABLE_END_SLACK * r_max.abs().max(1.0);
        let r_range = Interval::closed(0.0, r_max, "m");
        let mut all_ok = true;
        for (i, row) in rows.iter().enumerate() {
            let f = format!("{field}[{i}]");
            let shown = format!("[{}, {}]", fmt_f64(row[0]), fmt_f64(row[1]));
            if !row[0].is_finite() || !row[1].is_finite() {
                self.err(&f, shown, "a row must hold finite numbers [r_m, value]");
                all_ok = false;
                continue;
            }
            if row[0] < -slack || row[0] > r_max + slack {
                self.err(format!("{f}[0]"), fmt_f64(row[0]), format!("r must be in {r_range} ({r_what})"));
                all_ok = false;
            }
            if i > 0 && rows[i - 1][0].is_finite() && row[0] <= rows[i - 1][0] {
                self.err(
                    format!("{f}[0]"),
                    fmt_f64(row[0]),
                    format!(
                        "r must increase strictly down the table (row {} has r = {})",
                        i - 1,
                        fmt_f64(rows[i - 1][0])
                    ),
                );
                all_ok = false;
            }
            if !values.contains(row[1]) {
                self.err(format!("{f}[1]"), fmt_f64(row[1]), format!("must be in {values}"));
            }
        }
        if all_ok {
            let (first, last) = (rows[0][0], rows[rows.len() - 1][0]);
            if first > r_from + slack {
                self.err(
                    format!("{field}[0][0]"),
                    fmt_f64(first),
                    format!(
                        "the table must start at or before r = {} m so that it covers [{}, {}] m without extrapolation",
                        fmt_f64(r_from),
                        fmt_f64(r_from),
                        fmt_f64(r_max)
                    ),
                );
            }
            if last < r_max - slack {
                self.err(
                    format!("{field}[{}][0]", rows.len() - 1),
                    fmt_f64(last),
                    format!(
                        "the table must end at r = {} m ({r_what}) so that it covers [{}, {}] m without extrapolation",
                        fmt_f64(r_max),
                        fmt_f64(r_from),
                        fmt_f64(r_max)
                    ),
                );
            }
        }
    }

    fn rotor_case(&mut self, case: &RotorCase) {
        self.schema_version(case.schema_version);
        let radius_ok = self.rotor_spec(&case.rotor);
        self.operation(&case.operation, &case.rotor, radius_ok, case.solver.compressibility);
        self.motion(&case.motion, &case.rotor, radius_ok);
        self.solver_common(&case.solver);
        self.solver_rotor(&case.solver);
    }

    /// Returns true when radius and cutout are usable for the dependent checks.
    fn rotor_spec(&mut self, r: &RotorSpec) -> bool {
        self.int("rotor.blades", r.blades, BLADES);
        let radius_ok = self.real("rotor.radius_m", r.radius_m, RADIUS_M);
        let big_r = r.radius_m;
        let cutout_ok = if radius_ok {
            let range = Interval::closed_open(0.0, ROOT_CUTOUT_FRACTION * big_r, "m");
            let ok = self.real("rotor.root_cutout_m", r.root_cutout_m, range);
            if !ok && r.root_cutout_m.is_finite() {
                if let Some(e) = self.errors.last_mut() {
                    e.message.push_str(&format!(" (0.9 R, R = {} m)", fmt_f64(big_r)));
                }
            }
            ok
        } else {
            self.finite("rotor.root_cutout_m", r.root_cutout_m)
        };
        let usable = radius_ok && cutout_ok;

        // Chord: one form, within (0, R/2].
        let chord_range = Interval::open_closed(0.0, CHORD_FRACTION_OF_RADIUS * big_r, "m");
        match (&r.chord_m, &r.chord_table_m) {
            (Some(_), Some(_)) => self.err("rotor.chord_m", "", "give chord_m or chord_table_m, not both"),
            (None, None) => self.err("rotor.chord_m", "", "missing: give chord_m (constant) or chord_table_m"),
            (Some(c), None) => {
                if usable {
                    if !self.real("rotor.chord_m", *c, chord_range) && c.is_finite() {
                        self.note_last(" (R/2)");
                    }
                } else {
                    self.real("rotor.chord_m", *c, Interval::open_closed(0.0, f64::MAX, "m"));
                }
            }
            (None, Some(t)) => {
                if usable {
                    self.table("rotor.chord_table_m", t, r.root_cutout_m, big_r, "the tip radius", chord_range);
                }
            }
        }

        // Twist: one form.
        match (&r.twist_deg_per_m, &r.twist_table_deg) {
            (Some(_), Some(_)) => {
                self.err("rotor.twist_deg_per_m", "", "give twist_deg_per_m or twist_table_deg, not both")
            }
            (None, None) => {
                self.err("rotor.twist_deg_per_m", "", "missing: give twist_deg_per_m (linear) or twist_table_deg")
            }
            (Some(rate), None) => {
                if self.finite("rotor.twist_deg_per_m", *rate) && usable {
                    let total = rate.abs() * (big_r - r.root_cutout_m);
                    if total > MAX_TOTAL_TWIST_DEG {
                        self.err(
                            "rotor.twist_deg_per_m",
                            fmt_f64(*rate),
                            format!(
                                "total twist |rate|·(R − cutout) = {:.1} deg must be at most {} deg",
                                total,
                                fmt_f64(MAX_TOTAL_TWIST_DEG)
                            ),
                        );
                    }
                }
                if let Some(z) = r.twist_zero_station_m {
                    if radius_ok {
                        self.real("rotor.twist_zero_station_m", z, Interval::closed(0.0, big_r, "m"));
                    } else {
                        self.finite("rotor.twist_zero_station_m", z);
                    }
                }
            }
            (None, Some(t)) => {
                if r.twist_zero_station_m.is_some() {
                    self.err(
                        "rotor.twist_zero_station_m",
                        fmt_f64(r.twist_zero_station_m.unwrap_or(f64::NAN)),
                        "only with twist_deg_per_m: a twist table is relative to the collective as written",
                    );
                }
                if usable {
                    let range = Interval::closed(-MAX_TOTAL_TWIST_DEG, MAX_TOTAL_TWIST_DEG, "deg");
                    self.table("rotor.twist_table_deg", t, r.root_cutout_m, big_r, "the tip radius", range);
                }
            }
        }

        self.real("rotor.pitch_axis_chord_fraction", r.pitch_axis_chord_fraction, PITCH_AXIS_CHORD_FRACTION);
        self.airfoil("rotor.airfoil", &r.airfoil);
        usable
    }

    fn note_last(&mut self, note: &str) {
        if let Some(e) = self.errors.last_mut() {
            e.message.push_str(note);
        }
    }

    fn airfoil(&mut self, path: &str, a: &Airfoil) {
        self.real(&format!("{path}.lift_slope_per_rad"), a.lift_slope_per_rad, LIFT_SLOPE_PER_RAD);
        self.real(&format!("{path}.zero_lift_angle_deg"), a.zero_lift_angle_deg, ZERO_LIFT_ANGLE_DEG);
        if let Some(name) = &a.mean_line {
            if let Err(why) = check_mean_line(name) {
                self.err(format!("{path}.mean_line"), format!("{name:?}"), why);
            } else if a.zero_lift_angle_deg != 0.0 && a.zero_lift_angle_deg.is_finite() {
                self.err(
                    format!("{path}.zero_lift_angle_deg"),
                    fmt_f64(a.zero_lift_angle_deg),
                    "must be 0 (or absent) with a mean_line: the mean line sets the zero-lift angle",
                );
            }
        }
        self.real(&format!("{path}.cd0"), a.cd0, CD0);
        self.real(&format!("{path}.cd1_per_rad"), a.cd1_per_rad, CD1_PER_RAD);
        self.real(&format!("{path}.cd2_per_rad2"), a.cd2_per_rad2, CD2_PER_RAD2);
    }

    fn operation(&mut self, o: &Operation, r: &RotorSpec, radius_ok: bool, compressibility: bool) {
        let rpm_ok = self.real("operation.rpm", o.rpm, RPM);
        let v_ok = self.real("operation.axial_speed_m_s", o.axial_speed_m_s, AXIAL_SPEED_M_S);
        self.real("operation.air_density_kg_m3", o.air_density_kg_m3, AIR_DENSITY_KG_M3);
        let a_ok = self.real("operation.speed_of_sound_m_s", o.speed_of_sound_m_s, SPEED_OF_SOUND_M_S);
        self.real("operation.collective_deg", o.collective_deg, COLLECTIVE_DEG);
        if compressibility && rpm_ok && v_ok && a_ok && radius_ok {
            let omega_r = o.rpm * std::f64::consts::PI / 30.0 * r.radius_m;
            let mach = libm::sqrt(omega_r * omega_r + o.axial_speed_m_s * o.axial_speed_m_s) / o.speed_of_sound_m_s;
            if mach >= MAX_TIP_MACH {
                self.err(
                    "operation.rpm",
                    fmt_f64(o.rpm),
                    format!("tip Mach number √((ΩR)² + V∞²)/a = {mach:.3} must be below {MAX_TIP_MACH} with compressibility on"),
                );
            }
        }
    }

    fn harmonic_count(&mut self, field: &str, n: usize) {
        if n > MAX_HARMONICS {
            self.err(field, format!("{n} harmonics"), format!("at most {MAX_HARMONICS} harmonics"));
        }
    }

    fn motion(&mut self, m: &Motion, r: &RotorSpec, radius_ok: bool) {
        self.harmonic_count("motion.pitch", m.pitch.len());
        for (i, h) in m.pitch.iter().enumerate() {
            self.real(&format!("motion.pitch[{i}].amplitude_deg"), h.amplitude_deg, PITCH_AMPLITUDE_DEG);
            self.real(&format!("motion.pitch[{i}].per_rev"), h.per_rev, PER_REV);
            self.finite(&format!("motion.pitch[{i}].phase_deg"), h.phase_deg);
        }
        self.harmonic_count("motion.flap", m.flap.len());
        for (i, h) in m.flap.iter().enumerate() {
            let f = format!("motion.flap[{i}].tip_amplitude_m");
            if radius_ok {
                let range = Interval::closed(0.0, FLAP_TIP_FRACTION_OF_RADIUS * r.radius_m, "m");
                if !self.real(&f, h.tip_amplitude_m, range) && h.tip_amplitude_m.is_finite() {
                    self.note_last(" (0.2 R)");
                }
            } else {
                self.finite(&f, h.tip_amplitude_m);
            }
            self.real(&format!("motion.flap[{i}].per_rev"), h.per_rev, PER_REV);
            self.finite(&format!("motion.flap[{i}].phase_deg"), h.phase_deg);
        }
    }

    fn solver_common(&mut self, s: &SolverSettings) {
        if s.models.is_empty() {
            self.err("solver.models", "[]", "name at least one model: \"usll\", \"ll\"");
        }
        for (i, m) in s.models.iter().enumerate() {
            if s.models[..i].contains(m) {
                self.err(format!("solver.models[{i}]"), format!("\"{}\"", m.key()), "is listed twice");
            }
        }
        self.int("solver.sections", s.sections, SECTIONS);
        self.int("solver.chord_probes", s.chord_probes, CHORD_PROBES);
        self.real("solver.tolerance", s.tolerance, TOLERANCE);
        self.int("solver.max_iterations", s.max_iterations, MAX_ITERATIONS);
        let range = if s.core_model == CoreModel::None { CORE_RADIUS_CHORDS_NO_CORE } else { CORE_RADIUS_CHORDS };
        self.real("solver.core_radius_chords", s.core_radius_chords, range);
    }

    fn solver_rotor(&mut self, s: &SolverSettings) {
        self.required("solver.azimuth_step_deg", s.azimuth_step_deg, AZIMUTH_STEP_DEG, "rotors");
        if let Some(step) = s.azimuth_step_deg.filter(|x| AZIMUTH_STEP_DEG.contains(*x)) {
            let per_rev = 360.0 / step;
            if (per_rev - per_rev.round()).abs() > STEPS_PER_REV_SLACK * per_rev {
                self.err(
                    "solver.azimuth_step_deg",
                    fmt_f64(step),
                    format!(
                        "must divide a revolution into whole steps (360/{} = {per_rev:.3}); e.g. 1, 2, 2.5, 3, 5",
                        fmt_f64(step)
                    ),
                );
            }
        }
        self.required("solver.revolutions", s.revolutions, REVOLUTIONS, "rotors");
        self.required("solver.wake_revolutions", s.wake_revolutions, WAKE_REVOLUTIONS, "rotors");
        let wing_only = "a wing setting; a rotor uses azimuth_step_deg, revolutions and wake_revolutions";
        if let Some(v) = s.time_step_s {
            self.err("solver.time_step_s", fmt_f64(v), wing_only);
        }
        if let Some(v) = s.steps {
            self.err("solver.steps", v.to_string(), wing_only);
        }
        if let Some(v) = s.wake_rows {
            self.err("solver.wake_rows", v.to_string(), wing_only);
        }
    }

    fn required(&mut self, field: &str, v: Option<f64>, range: Interval, who: &str) {
        match v {
            Some(x) => {
                self.real(field, x, range);
            }
            None => self.err(field, "", format!("required for {who}: a value in {range}")),
        }
    }

    fn solver_wing(&mut self, s: &SolverSettings) {
        self.required("solver.time_step_s", s.time_step_s, TIME_STEP_S, "wings");
        match s.steps {
            Some(n) => {
                self.int("solver.steps", n, STEPS);
            }
            None => self.err("solver.steps", "", format!("required for wings: {STEPS}")),
        }
        if let Some(v) = s.far_wake_coarsening {
            self.err(
                "solver.far_wake_coarsening",
                v.to_string(),
                "a rotor setting; a wing keeps its whole wake at full resolution",
            );
        }
        if let Some(n) = s.wake_rows {
            self.int("solver.wake_rows", n, STEPS);
        }
        let rotor_only = "a rotor setting; a wing uses time_step_s, steps and wake_rows";
        if let Some(v) = s.azimuth_step_deg {
            self.err("solver.azimuth_step_deg", fmt_f64(v), rotor_only);
        }
        if let Some(v) = s.revolutions {
            self.err("solver.revolutions", fmt_f64(v), rotor_only);
        }
        if let Some(v) = s.wake_revolutions {
            self.err("solver.wake_revolutions", fmt_f64(v), rotor_only);
        }
        if s.compressibility {
            self.err("solver.compressibility", "true", "must be false for a wing: a wing case has no speed of sound");
        }
    }

    fn wing_case(&mut self, case: &WingCase) {
        self.schema_version(case.schema_version);
        let w = &case.wing;
        let span_ok = self.real("wing.span_m", w.span_m, SPAN_M);
        if span_ok {
            self.real("wing.root_chord_m", w.root_chord_m, Interval::open_closed(0.0, w.span_m, "m"));
        } else {
            self.finite("wing.root_chord_m", w.root_chord_m);
        }
        if let Some(t) = &w.chord_table_m {
            if span_ok {
                let half = 0.5 * w.span_m;
                self.table(
                    "wing.chord_table_m",
                    t,
                    0.0,
                    half,
                    "the half span",
                    Interval::open_closed(0.0, w.span_m, "m"),
                );
            }
        }
        self.real("wing.pitch_axis_chord_fraction", w.pitch_axis_chord_fraction, PITCH_AXIS_CHORD_FRACTION);

        let o = &case.operation;
        self.real("operation.freestream_m_s", o.freestream_m_s, FREESTREAM_M_S);
        self.real("operation.alpha_deg", o.alpha_deg, ALPHA_DEG);
        self.real("operation.air_density_kg_m3", o.air_density_kg_m3, AIR_DENSITY_KG_M3);

        let m = &case.motion;
        self.harmonic_count("motion.heave", m.heave.len());
        for (i, h) in m.heave.iter().enumerate() {
            let f = format!("motion.heave[{i}].amplitude_m");
            if span_ok {
                self.real(&f, h.amplitude_m, Interval::closed(0.0, w.span_m, "m"));
            } else {
                self.finite(&f, h.amplitude_m);
            }
            self.real(&format!("motion.heave[{i}].frequency_hz"), h.frequency_hz, FREQUENCY_HZ);
            self.finite(&format!("motion.heave[{i}].phase_deg"), h.phase_deg);
        }
        self.harmonic_count("motion.pitch", m.pitch.len());
        for (i, h) in m.pitch.iter().enumerate() {
            self.real(&format!("motion.pitch[{i}].amplitude_deg"), h.amplitude_deg, PITCH_AMPLITUDE_DEG);
            self.real(&format!("motion.pitch[{i}].frequency_hz"), h.frequency_hz, FREQUENCY_HZ);
            self.finite(&format!("motion.pitch[{i}].phase_deg"), h.phase_deg);
        }
        self.solver_common(&case.solver);
        self.solver_wing(&case.solver);
    }
}

/// Accepts exactly the mean-line names the section model reads
/// ([`MeanLine::from_name`]: `"naca23012"`, `"naca230"`, 4-digit `"nacaMPXX"`, `"flat"`),
/// so that validation and the solver cannot drift apart.
fn check_mean_line(name: &str) -> Result<(), String> {
    MeanLine::from_name(name).map(|_| ()).map_err(|why| format!("not a mean line the section model knows: {why}"))
}
