//! `ullt polar FILE` (a polar file read into the case's table) and `ullt polars` (the
//! shipped polars of [`crate::case::polars`]).

use super::CliError;
use crate::case::polar_file::{linear_fit, parse_polar, MAX_POLAR_FILE_BYTES};
use crate::case::polars::{shipped_polar, shipped_polar_sets, shipped_polars};
use crate::case::validate::shown_input;

/// Read an airfoil polar file (CSV `alpha_deg,cl,cd[,cm]`, or XFOIL's / XFLR5's polar text)
/// and print JSON: `polar_alpha_deg_cl_cd` (rows `[alpha_deg, c_l, c_d]`, sorted by alpha)
/// to paste into a case's `rotor.airfoil`, the file's airfoil, Reynolds and Mach numbers
/// and Ncrit where it gives them (absent where not), and `linear_fit`: the least-squares
/// lift slope (1/rad) and zero-lift angle (deg) of the rows with |alpha| <= 5 deg, for
/// `lift_slope_per_rad`; `"linear_fit": null` (exit 0) when fewer than two rows lie within
/// |alpha| <= 5 deg or their c_l does not change (no line to fit: give lift_slope_per_rad
/// yourself). No other field is ever null. With a shipped polar's name instead of a file,
/// prints that polar. A bad file is refused naming the line and what was expected there,
/// quoting at most 60 characters of it (exit 2).
#[derive(clap::Args, Debug)]
pub struct PolarArgs {
    /// The polar file (CSV, XFOIL or XFLR5 polar text), or a shipped polar's name (see
    /// `ullt polars`).
    #[arg(value_name = "FILE|NAME")]
    pub file: String,
}

/// One line per shipped polar, then per shipped polar set: the name, padded, then its
/// description.
pub fn list() -> String {
    let all: Vec<(&str, &str)> = shipped_polars()
        .iter()
        .map(|p| (p.name, p.description))
        .chain(shipped_polar_sets().iter().map(|p| (p.name, p.description)))
        .collect();
    let width = all.iter().map(|p| p.0.len()).max().unwrap_or(0);
    let mut out = String::new();
    for (name, description) in &all {
        out.push_str(&format!("{name:<width$}  {description}\n"));
    }
    out
}

/// `ullt polar FILE|NAME`.
pub fn run(args: PolarArgs) -> Result<String, CliError> {
    let shown = shown_input(&args.file);
    let value = match shipped_polar(&args.file) {
        Some(p) => serde_json::json!({
            "polar_name": p.name,
            "description": p.description,
            "polar_alpha_deg_cl_cd": p.rows,
            "linear_fit": linear_fit(p.rows),
        }),
        None => {
            let path = &args.file;
            let meta = std::fs::metadata(path).map_err(|e| {
                CliError::usage(format!(
                    "cannot read polar file '{shown}': {e} (nor is it a shipped polar: see 'ullt polars')"
                ))
            })?;
            if meta.len() > MAX_POLAR_FILE_BYTES as u64 {
                return Err(CliError::usage(format!(
                    "polar file '{shown}' holds {} bytes; a polar file may hold at most {MAX_POLAR_FILE_BYTES}",
                    meta.len()
                )));
            }
            let bytes =
                std::fs::read(path).map_err(|e| CliError::usage(format!("cannot read polar file '{shown}': {e}")))?;
            let text = String::from_utf8_lossy(&bytes);
            let polar = parse_polar(&text).map_err(|e| CliError::usage(format!("polar file '{shown}': {e}")))?;
            let fit = linear_fit(&polar.polar_alpha_deg_cl_cd);
            let mut v = serde_json::to_value(&polar).map_err(|e| CliError::failure(e.to_string()))?;
            v["linear_fit"] = serde_json::to_value(fit).map_err(|e| CliError::failure(e.to_string()))?;
            v
        }
    };
    compact_rows(&value).map_err(|e| CliError::failure(format!("cannot write the polar as JSON: {e}")))
}

/// Pretty JSON with each table row on one line (a polar is read by eye and pasted).
fn compact_rows(value: &serde_json::Value) -> Result<String, serde_json::Error> {
    let serde_json::Value::Object(map) = value else {
        return serde_json::to_string_pretty(value);
    };
    let mut out = String::from("{\n");
    let n = map.len();
    for (i, (k, v)) in map.iter().enumerate() {
        let sep = if i + 1 < n { "," } else { "" };
        match v {
            serde_json::Value::Array(rows) if k == "polar_alpha_deg_cl_cd" => {
                out.push_str(&format!("  {}: [\n", serde_json::to_string(k)?));
                for (j, r) in rows.iter().enumerate() {
                    let rsep = if j + 1 < rows.len() { "," } else { "" };
                    out.push_str(&format!("    {}{rsep}\n", serde_json::to_string(r)?));
                }
                out.push_str(&format!("  ]{sep}\n"));
            }
            _ => {
                let text = serde_json::to_string_pretty(v)?.replace('\n', "\n  ");
                out.push_str(&format!("  {}: {text}{sep}\n", serde_json::to_string(k)?));
            }
        }
    }
    out.push_str("}\n");
    Ok(out)
}
