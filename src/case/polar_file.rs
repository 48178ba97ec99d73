//! Airfoil polar files: the one reader used by `ullt polar FILE` and by the page (through
//! `wasm::parse_polar`). It turns a file's text into the case's
//! `polar_alpha_deg_cl_cd` rows `[α_deg, c_l, c_d]`.
//!
//! Two formats, told apart by their content:
//!
//! * **XFOIL / XFLR5 polar text**: XFOIL's polar save file (`PACC`) and XFLR5's
//!   "T1_Re…_M…_N….txt" export. Header lines (the airfoil after `Calculated polar for:`,
//!   `Mach = … Re = … e 6 Ncrit = …`), then a column line starting with `alpha` that names
//!   `CL` and `CD` (and `CDp`, `CM`, transition columns…), a line of dashes, and one row of
//!   numbers per angle. Columns are found by their names, so extra columns do not matter.
//! * **CSV**: comma- (or semicolon- or tab-) separated `alpha_deg, cl, cd[, cm]`, with or
//!   without a header line naming those columns (`alpha`, `alpha_deg`, `cl`, `cd`, `cm`, any
//!   case, in any order); lines starting with `#` and blank lines are skipped.
//!
//! Rows are sorted by α (XFOIL appends to a polar in the order it ran the angles); two rows
//! at the same α are an error naming both lines. `c_m` is read and checked when present but
//! not kept: the engine has no use for it yet. Errors name the line (1-based) and what was
//! expected there; a word or number of the file is quoted by the case's one rule
//! ([`shown_input`]: at most 60 characters, numbers as `1e300`).

use super::validate::{fmt_f64, shown_input};
use serde::Serialize;

/// The most bytes a polar file may hold (a polar is a few kB; 1 MB like a case file).
pub const MAX_POLAR_FILE_BYTES: usize = 1 << 20;
/// The most rows a polar may hold (the case's table limit).
pub const MAX_POLAR_ROWS: usize = 1000;

/// A text file that could not be read, and where: what every reader of the case's files
/// returns (polar files, measured data, APC geometry files), shown as `line N: message`.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct LineError {
    /// The line (1-based), 0 for the whole file.
    pub line: usize,
    /// What was wrong and what was expected.
    pub message: String,
}

impl std::fmt::Display for LineError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        if self.line == 0 {
            write!(f, "{}", self.message)
        } else {
            write!(f, "line {}: {}", self.line, self.message)
        }
    }
}

/// A file that could not be read as a polar.
pub type PolarFileError = LineError;

/// A polar read from a file.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct PolarFile {
    /// `"xfoil"` (XFOIL or XFLR5 polar text) or `"csv"`.
    pub format: &'static str,
    /// The airfoil's name, where the file gives one (`Calculated polar for:`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub airfoil: Option<String>,
    /// The Reynolds number, where the file gives one.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub reynolds: Option<f64>,
    /// The Mach number, where the file gives one.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub mach: Option<f64>,
    /// XFOIL's transition parameter `Ncrit`, where the file gives one.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub ncrit: Option<f64>,
    /// `[α_deg, c_l, c_d]`, α strictly increasing.
    pub polar_alpha_deg_cl_cd: Vec<[f64; 3]>,
}

/// A least-squares line `c_l = a₀ (α − α_L0)` through the rows with |α| ≤ 5°: the linear
/// theory a case pairs with the polar (`lift_slope_per_rad`, `zero_lift_angle_deg`).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct LinearFit {
    /// `a₀` (1/rad).
    pub lift_slope_per_rad: f64,
    /// `α_L0` (deg).
    pub zero_lift_angle_deg: f64,
    /// Rows used.
    pub rows: usize,
}

/// The half-width of the α window of [`linear_fit`] (deg).
pub const FIT_WINDOW_DEG: f64 = 5.0;

/// The linear fit of `rows` ([`LinearFit`]); `None` with fewer than two rows in the window.
pub fn linear_fit(rows: &[[f64; 3]]) -> Option<LinearFit> {
    let pts: Vec<(f64, f64)> =
        rows.iter().filter(|r| r[0].abs() <= FIT_WINDOW_DEG).map(|r| (r[0].to_radians(), r[1])).collect();
    if pts.len() < 2 {
        return None;
    }
    let n = pts.len() as f64;
    let (sx, sy) = pts.iter().fold((0.0, 0.0), |(a, b), (x, y)| (a + x, b + y));
    let (mx, my) = (sx / n, sy / n);
    let (sxx, sxy) = pts.iter().fold((0.0, 0.0), |(a, b), (x, y)| (a + (x - mx) * (x - mx), b + (x - mx) * (y - my)));
    if sxx <= 0.0 || sxy == 0.0 {
        return None;
    }
    let slope = sxy / sxx;
    Some(LinearFit { lift_slope_per_rad: slope, zero_lift_angle_deg: (mx - my / slope).to_degrees(), rows: pts.len() })
}

fn err(line: usize, message: impl Into<String>) -> PolarFileError {
    PolarFileError { line, message: message.into() }
}

/// Reads a polar file's text (format detected: see the module docs).
pub fn parse_polar(text: &str) -> Result<PolarFile, PolarFileError> {
    if text.len() > MAX_POLAR_FILE_BYTES {
        return Err(err(
            0,
            format!("the file holds {} bytes; a polar file may hold at most {MAX_POLAR_FILE_BYTES}", text.len()),
        ));
    }
    let lines: Vec<&str> = text.lines().collect();
    let header = lines.iter().position(|l| {
        let t: Vec<String> = l.split_whitespace().map(|w| w.to_ascii_lowercase()).collect();
        t.first().is_some_and(|w| w == "alpha") && t.iter().any(|w| w == "cl") && t.iter().any(|w| w == "cd")
    });
    match header {
        Some(h) => parse_xfoil(&lines, h),
        None => parse_csv(&lines),
    }
}

/// The number after `key =` on a header line (`Re = 1.000 e 6` reads 1e6).
fn header_value(line: &str, key: &str) -> Option<f64> {
    let at = line.find(key)?;
    let rest = line[at + key.len()..].trim_start().strip_prefix('=')?;
    let words: Vec<&str> = rest.split_whitespace().collect();
    let mantissa: f64 = words.first()?.parse().ok()?;
    // XFOIL writes "1.000 e 6": a separate exponent.
    if words.len() >= 3 && words[1].eq_ignore_ascii_case("e") {
        if let Ok(e) = words[2].parse::<i32>() {
            return Some(mantissa * libm::pow(10.0, e as f64));
        }
    }
    Some(mantissa)
}

fn parse_xfoil(lines: &[&str], header: usize) -> Result<PolarFile, PolarFileError> {
    let mut airfoil = None;
    let (mut reynolds, mut mach, mut ncrit) = (None, None, None);
    for l in &lines[..header] {
        if let Some(at) = l.find("Calculated polar for:") {
            let name = l[at + "Calculated polar for:".len()..].trim();
            if !name.is_empty() {
                airfoil = Some(name.chars().take(100).collect());
            }
        }
        if l.contains("Re =") {
            reynolds = header_value(l, "Re");
            mach = header_value(l, "Mach");
            ncrit = header_value(l, "Ncrit");
        }
    }
    let names: Vec<String> = lines[header].split_whitespace().map(|w| w.to_ascii_lowercase()).collect();
    let col = |n: &str| names.iter().position(|w| w == n);
    let (ia, il, id) = (0, col("cl").unwrap_or(1), col("cd").unwrap_or(2));
    let im = col("cm");
    let need = [ia, il, id].into_iter().chain(im).max().unwrap_or(2) + 1;
    let mut rows = Vec::new();
    for (k, l) in lines.iter().enumerate().skip(header + 1) {
        let t = l.trim();
        if t.is_empty() || t.chars().all(|c| c == '-' || c.is_whitespace()) {
            continue;
        }
        let line = k + 1;
        let words: Vec<&str> = t.split_whitespace().collect();
        if words.len() < need {
            return Err(err(
                line,
                format!("expected {need} columns ({}), found {}: {}", names[..need].join(" "), words.len(), quoted(t)),
            ));
        }
        let num = |i: usize| -> Result<f64, PolarFileError> {
            words[i].parse::<f64>().map_err(|_| {
                err(line, format!("expected a number in column {} ({}), found {}", i + 1, names[i], quoted(words[i])))
            })
        };
        let row = [num(ia)?, num(il)?, num(id)?];
        if let Some(m) = im {
            num(m)?;
        }
        rows.push((line, row));
    }
    let rows = finish(rows, header + 1)?;
    Ok(PolarFile { format: "xfoil", airfoil, reynolds, mach, ncrit, polar_alpha_deg_cl_cd: rows })
}

fn parse_csv(lines: &[&str]) -> Result<PolarFile, PolarFileError> {
    let split = |l: &str| -> Vec<String> {
        let sep = if l.contains(',') {
            ','
        } else if l.contains(';') {
            ';'
        } else {
            '\t'
        };
        l.split(sep).map(|w| w.trim().to_string()).collect()
    };
    let mut cols: Option<[usize; 3]> = None;
    let mut cm: Option<usize> = None;
    let mut rows = Vec::new();
    let mut first_data: Option<usize> = None;
    for (k, l) in lines.iter().enumerate() {
        let line = k + 1;
        let t = l.trim().trim_start_matches('\u{feff}');
        if t.is_empty() || t.starts_with('#') {
            continue;
        }
        let words = split(t);
        let is_number = words.first().is_some_and(|w| w.parse::<f64>().is_ok());
        if !is_number {
            if cols.is_some() || first_data.is_some() {
                return Err(err(line, format!("expected a row of numbers alpha_deg, cl, cd, found {}", quoted(t))));
            }
            let lower: Vec<String> = words.iter().map(|w| w.to_ascii_lowercase()).collect();
            let find = |names: &[&str]| lower.iter().position(|w| names.contains(&w.as_str()));
            let a = find(&["alpha_deg", "alpha", "aoa", "alpha (deg)"]);
            let c = find(&["cl", "c_l"]);
            let d = find(&["cd", "c_d"]);
            match (a, c, d) {
                (Some(a), Some(c), Some(d)) => {
                    cols = Some([a, c, d]);
                    cm = find(&["cm", "c_m"]);
                }
                _ => {
                    return Err(err(
                        line,
                        format!(
                            "not a polar file: expected a header naming alpha_deg, cl, cd (CSV), an XFOIL/XFLR5 \
                             column line 'alpha CL CD ...', or rows of numbers; found {}",
                            quoted(t)
                        ),
                    ))
                }
            }
            continue;
        }
        first_data.get_or_insert(line);
        let [ia, il, id] = cols.unwrap_or([0, 1, 2]);
        let need = [ia, il, id].into_iter().chain(cm).max().unwrap_or(2) + 1;
        if words.len() < need {
            return Err(err(line, format!("expected {need} values (alpha_deg, cl, cd), found {}", words.len())));
        }
        let num = |i: usize, what: &str| -> Result<f64, PolarFileError> {
            words[i].parse::<f64>().map_err(|_| {
                err(line, format!("expected a number for {what} in column {}, found {}", i + 1, quoted(&words[i])))
            })
        };
        let row = [num(ia, "alpha_deg")?, num(il, "cl")?, num(id, "cd")?];
        if let Some(m) = cm {
            num(m, "cm")?;
        }
        rows.push((line, row));
    }
    let rows = finish(rows, lines.len())?;
    Ok(PolarFile { format: "csv", airfoil: None, reynolds: None, mach: None, ncrit: None, polar_alpha_deg_cl_cd: rows })
}

/// Checks the values, sorts by α, refuses repeated angles; `end` is the line reported when
/// there are too few rows.
fn finish(mut rows: Vec<(usize, [f64; 3])>, end: usize) -> Result<Vec<[f64; 3]>, PolarFileError> {
    for (line, r) in &rows {
        if !r.iter().all(|x| x.is_finite()) {
            return Err(err(*line, "alpha, cl and cd must be finite numbers"));
        }
        if !(-180.0..=180.0).contains(&r[0]) {
            return Err(err(*line, format!("alpha = {} deg must be in [-180, 180] deg", fmt_f64(r[0]))));
        }
        if !(r[2] > 0.0 && r[2] <= 3.0) {
            return Err(err(*line, format!("cd = {} must be in (0, 3]", fmt_f64(r[2]))));
        }
        if r[1].abs() > 5.0 {
            return Err(err(*line, format!("cl = {} must be in [-5, 5]", fmt_f64(r[1]))));
        }
    }
    if rows.len() < 2 {
        return Err(err(end, format!("a polar needs at least 2 rows of alpha_deg, cl, cd; found {}", rows.len())));
    }
    if rows.len() > MAX_POLAR_ROWS {
        return Err(err(rows[MAX_POLAR_ROWS].0, format!("a polar holds at most {MAX_POLAR_ROWS} rows")));
    }
    rows.sort_by(|a, b| a.1[0].total_cmp(&b.1[0]));
    for w in rows.windows(2) {
        if w[0].1[0] == w[1].1[0] {
            let (a, b) = (w[0].0.min(w[1].0), w[0].0.max(w[1].0));
            return Err(err(
                b,
                format!("alpha = {} deg appears twice (lines {a} and {b}); keep one", fmt_f64(w[1].1[0])),
            ));
        }
    }
    Ok(rows.into_iter().map(|(_, r)| r).collect())
}

/// A word or line of the file as an error quotes it: in double quotes, cut by the one
/// rule of [`shown_input`].
fn quoted(s: &str) -> String {
    shown_input(&format!("{s:?}"))
}
