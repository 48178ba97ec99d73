//! Measured data for the page's plots: the one reader of a CSV of measured points (the page
//! passes a dropped file's text through `wasm::parse_measured` and only draws what comes
//! back), and the measured sets shipped with the presets (the data files of `tests/data/`,
//! compiled in with `include_str!` and read by the same reader).
//!
//! A file is a header line naming its columns, then one row of numbers per point. Lines
//! starting with `#` and blank lines are skipped. Cells are separated by commas when the
//! header line holds one, else by whitespace, semicolons or tabs (the UIUC Propeller
//! Database's `J CT CP eta`). The first column the reader knows among the header's names
//! says what the points are plotted against (the *abscissa*), and so which plot they go on:
//!
//! | abscissa | names read (any case) | ordinates | plots |
//! |---|---|---|---|
//! | advance ratio | `J`, `advance_ratio_j` | `CT`, `CP`, `eta` (`η`, `efficiency`) in the propeller convention, `T/(ρn²D⁴)`, `P/(ρn³D⁵)`; `ct_propeller`, `cp_propeller` | a sweep of `j` |
//! | collective | `collective_deg`, `collective`, `theta_deg` (at the zero-twist station); `collective_075r_deg` | `CT`, `CP` in the rotorcraft convention, `T/(ρA(ΩR)²)`, `P/(ρA(ΩR)³)`; `ct_over_sigma` (`ct_over_solidity`), `figure_of_merit` (`FM`) | a sweep of that collective |
//! | r/R | `r/R`, `r_over_radius` | the result's spanwise means by their names: `circulation_m2_s`, `lift_n_per_m`, `induced_angle_deg`, `induced_inflow_m_s` | the spanwise plots |
//!
//! The ordinates are named as the result names the quantity (`ct_propeller`, `ct`, …), so
//! the page puts a measured column beside the computed one without a table of its own.
//! Columns the reader does not know (a test's Reynolds number, a note) are kept out and
//! listed; their cells are not read. A known column must hold a number on every row. Errors
//! name the line (1-based) and, for a cell, its column.

use super::validate::shown_input;
use serde::Serialize;

/// The most bytes a measured-data file may hold (as a polar file).
pub const MAX_MEASURED_FILE_BYTES: usize = 1 << 20;
/// The most points a file may hold.
pub const MAX_MEASURED_ROWS: usize = 10_000;

/// A file that could not be read as measured data.
pub type MeasuredFileError = super::polar_file::LineError;

/// Measured points, by the result's names.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct MeasuredData {
    /// What the points are plotted against: `"j"`, `"collective_deg"`, `"collective_075r_deg"`
    /// (the sweep inputs of those names) or `"r_over_radius"` (the spanwise plots).
    pub abscissa: &'static str,
    /// The abscissa of each point.
    pub x: Vec<f64>,
    /// Each ordinate column, by the result's name of its quantity (`ct_propeller`, `ct`,
    /// `circulation_m2_s`), in the file's order; one value per point.
    pub columns: Vec<(&'static str, Vec<f64>)>,
    /// The header's names of the columns left out (not known to the reader).
    pub ignored: Vec<String>,
    /// Where the points come from (a shipped set's citation; empty for a file).
    pub source: String,
}

fn err(line: usize, message: impl Into<String>) -> MeasuredFileError {
    MeasuredFileError { line, message: message.into() }
}

fn quoted(t: &str) -> String {
    format!("'{}'", shown_input(t))
}

/// The abscissa a header name is, if it is one.
fn abscissa_of(name: &str) -> Option<&'static str> {
    match name {
        "j" | "advance_ratio_j" => Some("j"),
        "collective_deg" | "collective" | "theta_deg" => Some("collective_deg"),
        "collective_075r_deg" => Some("collective_075r_deg"),
        "r/r" | "r_over_radius" => Some("r_over_radius"),
        _ => None,
    }
}

/// The result's name of an ordinate header name for points against `abscissa`.
fn ordinate_of(abscissa: &str, name: &str) -> Option<&'static str> {
    match abscissa {
        "j" => match name {
            "ct" | "c_t" | "ct_propeller" => Some("ct_propeller"),
            "cp" | "c_p" | "cp_propeller" => Some("cp_propeller"),
            "eta" | "η" | "efficiency" => Some("efficiency"),
            _ => None,
        },
        "collective_deg" | "collective_075r_deg" => match name {
            "ct" | "c_t" => Some("ct"),
            "cp" | "c_p" => Some("cp"),
            "ct_over_sigma" | "ct_over_solidity" => Some("ct_over_solidity"),
            "fm" | "figure_of_merit" => Some("figure_of_merit"),
            _ => None,
        },
        _ => match name {
            "circulation_m2_s" => Some("circulation_m2_s"),
            "lift_n_per_m" => Some("lift_n_per_m"),
            "induced_angle_deg" => Some("induced_angle_deg"),
            "induced_inflow_m_s" => Some("induced_inflow_m_s"),
            _ => None,
        },
    }
}

/// What the reader knows, for an error message.
const KNOWN: &str = "J with CT, CP, eta (propeller); collective_deg or collective_075r_deg with CT, CP, ct_over_sigma, FM (rotorcraft); r/R with circulation_m2_s, lift_n_per_m, induced_angle_deg, induced_inflow_m_s";

/// A file's rows: every cell of each row, as text, with its line; and the header.
struct Table<'a> {
    header_line: usize,
    names: Vec<String>,
    rows: Vec<(usize, Vec<&'a str>)>,
}

fn table(text: &str) -> Result<Table<'_>, MeasuredFileError> {
    if text.len() > MAX_MEASURED_FILE_BYTES {
        return Err(err(
            0,
            format!(
                "the file holds {} bytes; a measured-data file may hold at most {MAX_MEASURED_FILE_BYTES}",
                text.len()
            ),
        ));
    }
    let mut lines = text.lines().enumerate().filter(|(_, l)| {
        let t = l.trim();
        !t.is_empty() && !t.starts_with('#')
    });
    let Some((h, header)) = lines.next() else {
        return Err(err(0, format!("no header line: name the columns on the first line ({KNOWN})")));
    };
    let comma = header.contains(',');
    let names: Vec<String> = split_cells(header, comma).iter().map(|w| w.trim().to_lowercase()).collect();
    let mut rows = Vec::new();
    for (k, l) in lines {
        let cells = split_cells(l, comma);
        if cells.len() != names.len() {
            return Err(err(
                k + 1,
                format!(
                    "expected {} cells as the header names, found {}: {}",
                    names.len(),
                    cells.len(),
                    quoted(l.trim())
                ),
            ));
        }
        rows.push((k + 1, cells));
        if rows.len() > MAX_MEASURED_ROWS {
            return Err(err(k + 1, format!("more than {MAX_MEASURED_ROWS} points")));
        }
    }
    Ok(Table { header_line: h + 1, names, rows })
}

fn split_cells(l: &str, comma: bool) -> Vec<&str> {
    if comma {
        l.split(',').map(str::trim).collect()
    } else {
        l.split(|c: char| c.is_whitespace() || c == ';').filter(|w| !w.is_empty()).collect()
    }
}

/// Reads a measured-data file's text (see the module docs).
pub fn parse_measured(text: &str) -> Result<MeasuredData, MeasuredFileError> {
    parse_rows(text, None)
}

/// [`parse_measured`], keeping only the rows whose column `filter.0` holds `filter.1` (a
/// column the reader may not know: a test's blade count).
fn parse_rows(text: &str, filter: Option<(&str, f64)>) -> Result<MeasuredData, MeasuredFileError> {
    let t = table(text)?;
    let h = t.header_line;
    let Some((ix, abscissa)) = t.names.iter().enumerate().find_map(|(i, n)| abscissa_of(n).map(|a| (i, a))) else {
        return Err(err(
            h,
            format!(
                "no column to plot the points against in the header {}: expected {KNOWN}",
                quoted(&t.names.join(", "))
            ),
        ));
    };
    let mut ordinates: Vec<(usize, &'static str)> = Vec::new();
    let mut ignored = Vec::new();
    for (i, n) in t.names.iter().enumerate() {
        if i == ix {
            continue;
        }
        match ordinate_of(abscissa, n) {
            Some(q) if ordinates.iter().any(|(_, o)| *o == q) => {
                return Err(err(h, format!("two columns give {q} (column {}, {})", i + 1, quoted(n))));
            }
            Some(q) => ordinates.push((i, q)),
            None => ignored.push(n.clone()),
        }
    }
    if ordinates.is_empty() {
        return Err(err(
            h,
            format!("no measured quantity beside {} in the header: expected {KNOWN}", quoted(&t.names[ix])),
        ));
    }
    let keep = match filter {
        Some((name, _)) => {
            Some(t.names.iter().position(|n| n == name).ok_or_else(|| err(h, format!("no column {name}")))?)
        }
        None => None,
    };
    let mut x = Vec::new();
    let mut columns: Vec<(&'static str, Vec<f64>)> = ordinates.iter().map(|(_, q)| (*q, Vec::new())).collect();
    for (line, cells) in &t.rows {
        let num = |i: usize| -> Result<f64, MeasuredFileError> {
            let c = cells[i];
            match c.parse::<f64>() {
                Ok(v) if v.is_finite() => Ok(v),
                _ => Err(err(
                    *line,
                    format!("expected a number in column {} ({}), found {}", i + 1, t.names[i], quoted(c)),
                )),
            }
        };
        if let (Some(k), Some((_, want))) = (keep, filter) {
            if cells[k].parse::<f64>().ok() != Some(want) {
                continue;
            }
        }
        x.push(num(ix)?);
        for ((i, _), (_, col)) in ordinates.iter().zip(columns.iter_mut()) {
            col.push(num(*i)?);
        }
    }
    if x.is_empty() {
        return Err(err(0, "no points: the file has a header but no row of numbers"));
    }
    Ok(MeasuredData { abscissa, x, columns, ignored, source: String::new() })
}

/// A measured set shipped for a preset.
#[derive(Clone, Copy, Debug)]
pub struct ShippedSet {
    /// The preset it belongs to.
    pub preset: &'static str,
    /// The data file, as shipped in `tests/data/`.
    pub file: &'static str,
    /// Its text.
    pub text: &'static str,
    /// The rows kept: those whose column holds this value (the preset's rotor among a
    /// table of several), or all.
    pub rows_where: Option<(&'static str, f64)>,
    /// Where the points come from.
    pub source: &'static str,
}

/// The measured sets shipped with the presets, each read by [`parse_measured`]'s reader.
pub const SHIPPED: [ShippedSet; 3] = [
    ShippedSet {
        preset: "apc-10x7sf",
        file: "tests/data/uiuc-propeller-db/apcsf_10x7_kt0831_5003.txt",
        text: include_str!("../../tests/data/uiuc-propeller-db/apcsf_10x7_kt0831_5003.txt"),
        rows_where: None,
        source: "UIUC Propeller Database, APC 10x7 SF, wind tunnel at 5003 rpm (apcsf_10x7_kt0831_5003.txt)",
    },
    ShippedSet {
        preset: "knight-hefner-4b",
        file: "tests/data/hover/knight-hefner-1937.csv",
        text: include_str!("../../tests/data/hover/knight-hefner-1937.csv"),
        rows_where: Some(("n_blades", 4.0)),
        source: "Knight & Hefner, NACA TN-626 (1937), 4 blades, as tabulated by Harris (2020)",
    },
    ShippedSet {
        preset: "caradonna-tung",
        file: "tests/data/hover/caradonna-tung-1981.csv",
        text: include_str!("../../tests/data/hover/caradonna-tung-1981.csv"),
        rows_where: Some(("rpm", 1250.0)),
        source: "Caradonna & Tung, NASA TM-81232 (1981), 1250 rpm, C_T from the figure legends",
    },
];

/// The measured sets shipped for `preset`, read (empty for a preset without one).
pub fn shipped_for(preset: &str) -> Vec<MeasuredData> {
    SHIPPED
        .iter()
        .filter(|s| s.preset == preset)
        .map(|s| {
            let mut d = parse_rows(s.text, s.rows_where).expect("a shipped measured set reads");
            d.source = s.source.to_string();
            d
        })
        .collect()
}
