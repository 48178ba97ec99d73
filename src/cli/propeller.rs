//! `ullt propeller FILE`: an APC propeller geometry file (`*-PERF.PE0`, read by
//! [`crate::case::apc_file`]) as a rotor case.

use super::CliError;
use crate::case::apc_file::{parse_apc_geometry, polar_set_for_airfoil, MAX_APC_FILE_BYTES};
use crate::case::polars::{shipped_polar, shipped_polar_names, shipped_polar_set};
use crate::case::presets::{polar_set_airfoil, propeller_case};
use crate::case::validate::{parse_case, shown_input};
use crate::case::Case;

/// Read an APC propeller geometry file (the `*-PERF.PE0` text APC publishes for each
/// propeller) and print a rotor case (JSON) to run or edit: its blade as
/// `rotor.geometry_table` rows [r/R, c/R, beta_deg] (beta the file's TWIST column, the
/// LE-TE chord line's angle to the plane of rotation; the cutout at its first station), its
/// blade count and radius, the airfoil a shipped polar set by Reynolds number, at --rpm
/// and advance ratio --j (V = J n D), ISA sea level, USLL, LL and BEMT with the propeller
/// presets' solver settings (20 sections, 5 deg steps). The polar set: --polar NAME, or by
/// the file's tip airfoil (its last AIRFOILn line: APC12, which APC says is the NACA 4412,
/// gives naca4412-xflr5-ncrit6; CLARK-Y clarky-xflr5-ncrit7; E63 e63-xflr5-ncrit6). A c/R
/// under the case's least, 0.001 (only a rounded-off tip is that thin), is raised to it. A bad
/// file is refused naming the line and what was expected there (exit 2).
#[derive(clap::Args, Debug)]
pub struct PropellerArgs {
    /// The APC geometry file (`*-PERF.PE0`).
    #[arg(value_name = "FILE")]
    pub file: String,
    /// Rotor speed (rpm).
    #[arg(long, default_value_t = 5000.0)]
    pub rpm: f64,
    /// Advance ratio J = V / (n D); 0 is static.
    #[arg(long, default_value_t = 0.0)]
    pub j: f64,
    /// The airfoil's shipped polar or polar set (`ullt polars`); default: by the file's tip
    /// airfoil.
    #[arg(long, value_name = "NAME")]
    pub polar: Option<String>,
}

/// `ullt propeller FILE`.
pub fn run(args: PropellerArgs) -> Result<String, CliError> {
    let shown = shown_input(&args.file);
    let meta = std::fs::metadata(&args.file)
        .map_err(|e| CliError::usage(format!("cannot read APC geometry file '{shown}': {e}")))?;
    if meta.len() > MAX_APC_FILE_BYTES as u64 {
        return Err(CliError::usage(format!(
            "APC geometry file '{shown}' holds {} bytes; one may hold at most {MAX_APC_FILE_BYTES}",
            meta.len()
        )));
    }
    let bytes = std::fs::read(&args.file)
        .map_err(|e| CliError::usage(format!("cannot read APC geometry file '{shown}': {e}")))?;
    let g = parse_apc_geometry(&String::from_utf8_lossy(&bytes))
        .map_err(|e| CliError::usage(format!("APC geometry file '{shown}': {e}")))?;
    let polar = match args.polar {
        Some(name) if shipped_polar(&name).is_some() || shipped_polar_set(&name).is_some() => name,
        Some(name) => {
            return Err(CliError::usage(format!(
                "--polar {}: not a shipped polar (one of: {})",
                shown_input(&name),
                shipped_polar_names().join(", ")
            )))
        }
        None => {
            let tip = g.airfoils.last().map(|a| a.name.as_str());
            match tip.and_then(polar_set_for_airfoil) {
                Some(name) => name.to_string(),
                None => {
                    return Err(CliError::usage(format!(
                        "APC geometry file '{shown}': no shipped polar set for its airfoil {}; give --polar NAME (one \
                         of: {})",
                        tip.map_or("(none named)".to_string(), |t| format!("{t:?}")),
                        shipped_polar_names().join(", ")
                    )))
                }
            }
        }
    };
    let case = propeller_case(
        &format!("apc-{}", g.name.to_ascii_lowercase()),
        (g.blades, g.radius_m(), g.case_table().0),
        polar_set_airfoil(&polar),
        args.rpm,
        args.j,
    );
    let text = serde_json::to_string_pretty(&case).map_err(|e| CliError::failure(e.to_string()))?;
    // The case's own rules (rpm, J, the table's c/R and tip rules) with their messages.
    match parse_case(&text) {
        Ok(Case::Rotor(_)) => Ok(text + "\n"),
        Ok(_) => Err(CliError::failure("the propeller's case is not a rotor case")),
        Err(errors) => Err(CliError::usage(format!(
            "the propeller of '{shown}' is not a valid case: {}",
            errors.iter().map(|e| e.to_string()).collect::<Vec<_>>().join("; ")
        ))),
    }
}
