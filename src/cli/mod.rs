//! The `ullt` command line: argument parsing (clap, derive) and dispatch. Each subcommand
//! returns the text to print or a [`CliError`]; `main` only prints and sets the exit code.
//!
//! Every command answers `--help` and `ullt help COMMAND`, generated from the declarations
//! below (options, their units and defaults). A parse error is one line naming the option
//! (exit 2), with a pointer to the command's help.
//!
//! Layer rule: a top layer. Runs go through the run driver ([`crate::driver`]); the
//! `section` and `bench` commands also call the section theory and the Biot-Savart kernel
//! directly, since that is what they print or time.

pub mod bench;
pub mod bench_free;
pub mod bench_surface;
pub mod estimate;
pub mod fits;
pub mod polar;
pub mod presets;
pub mod propeller;
pub mod run;
pub mod section;
pub mod sweep;

use clap::error::ErrorKind;
use clap::{Parser, Subcommand};

/// A command-line failure: the message (one line) and the exit code.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct CliError {
    pub message: String,
    pub code: i32,
}

impl CliError {
    /// A usage or input error (exit code 2).
    pub fn usage(message: impl Into<String>) -> Self {
        Self { message: message.into(), code: 2 }
    }
    /// A failure while computing (exit code 1).
    pub fn failure(message: impl Into<String>) -> Self {
        Self { message: message.into(), code: 1 }
    }
}

/// Unsteady lifting-line (USLL) and classic lifting-line (LL) rotor and wing aerodynamics.
///
/// Cases are JSON files (units in the field names: m, deg, rpm, m/s, kg/m^3) or the names
/// of built-in presets (`ullt presets`). Results are JSON on stdout in SI units (N, N m,
/// W, s, deg). Exit status: 0 done, 1 a run stopped or a file could not be written,
/// 2 bad arguments or a bad case.
#[derive(Parser, Debug)]
#[command(name = "ullt", version = crate::ENGINE_VERSION, disable_colored_help = true, arg_required_else_help = true)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
}

/// The commands (each one's help is the doc comment of its arguments' struct).
#[derive(Subcommand, Debug)]
pub enum Command {
    Run(run::RunArgs),
    Estimate(estimate::EstimateArgs),
    Section(section::SectionArgs),
    /// List the built-in cases, one line each: name, description.
    Presets,
    Preset(presets::PresetArgs),
    Bench(bench::BenchArgs),
    Sweep(SweepArgs),
    Polar(polar::PolarArgs),
    Propeller(propeller::PropellerArgs),
    /// List the shipped airfoil polars and polar sets (polars by Reynolds number), one line
    /// each: name (for a case's `rotor.airfoil.polar_name`), airfoil, Reynolds number,
    /// measured or computed, source.
    Polars,
    /// Run again the search that made the engine's rational fits of Theodorsen's C(k) and
    /// the unsteady Kutta-Joukowski H(k) (poles by Nelder-Mead, residues by least squares
    /// with F(0) = 1, 601 points k in [0, 3]) and print the poles, residues and largest
    /// errors it finds; takes minutes. The constants in the engine are its output.
    Fits,
}

/// Run a rotor case over a range of one input; print a JSON table of each point's means,
/// coefficients and harmonics per model.
///
/// usage: ullt sweep CASE.json|NAME --vary PARAM=START:STOP:STEP|V1,V2,.. [--models
/// usll,ll,bemt,uvlm] [--csv FILE] [--force]. PARAM: collective_deg, collective_075r_deg (deg),
/// rpm, axial_speed_m_s (m/s), j (advance ratio V/(nD)), or a harmonic's amplitude or
/// per_rev (e.g. pitch[0].amplitude_deg). Coefficients: C_T, C_Q, C_P on ρA(ΩR)ⁿ, C_T/σ,
/// FM; J, C_T, C_P on ρnᵏDᵐ, η — each with its formula. One --vary only (a second is
/// refused: a sweep varies one input); repeated --models are joined (--models ll --models
/// bemt is --models ll,bemt). The whole sweep is priced by the cost model first and refused
/// over 10 minutes unless --force.
#[derive(clap::Args, Debug)]
pub struct SweepArgs {
    /// The sweep's arguments (see above; parsed by the sweep command itself).
    #[arg(trailing_var_arg = true, allow_hyphen_values = true, value_name = "ARGS")]
    pub args: Vec<String>,
}

/// clap's error as one line (`error: ` dropped, the usage block left to `--help`).
fn one_line(e: &clap::Error, command: Option<&str>) -> String {
    let text = e.render().to_string();
    let mut lines = text.lines().map(str::trim).filter(|l| !l.is_empty());
    let mut first = lines.next().unwrap_or("bad arguments").trim_start_matches("error: ").to_string();
    // "the following required arguments were not provided:" names them on the next line.
    if first.ends_with(':') {
        if let Some(next) = lines.next() {
            first = format!("{first} {next}");
        }
    }
    let tip = text.lines().find_map(|l| l.trim().strip_prefix("tip: ")).map(|t| format!("; {t}")).unwrap_or_default();
    let help = match command {
        Some(c) => format!("ullt help {c}"),
        None => "ullt --help".to_string(),
    };
    format!("{first}{tip} (see '{help}')")
}

/// Runs the command line `args` (without the program name).
pub fn run(args: &[String]) -> Result<String, CliError> {
    let argv = std::iter::once("ullt".to_string()).chain(args.iter().cloned());
    let cli = match Cli::try_parse_from(argv) {
        Ok(cli) => cli,
        Err(e) => {
            return match e.kind() {
                ErrorKind::DisplayHelp
                | ErrorKind::DisplayVersion
                | ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand => Ok(e.render().to_string()),
                _ => {
                    let known = [
                        "run",
                        "estimate",
                        "section",
                        "presets",
                        "preset",
                        "bench",
                        "sweep",
                        "polar",
                        "polars",
                        "propeller",
                    ];
                    let command = args.iter().find(|a| known.contains(&a.as_str())).map(String::as_str);
                    Err(CliError::usage(one_line(&e, command)))
                }
            }
        }
    };
    match cli.command {
        Command::Run(a) => run::run(a),
        Command::Estimate(a) => estimate::run(a),
        Command::Section(a) => section::run(a),
        Command::Presets => Ok(presets::list()),
        Command::Preset(a) => presets::show(&a.names),
        Command::Bench(a) => bench::run(a),
        Command::Sweep(a) => sweep::run(&a.args),
        Command::Polar(a) => polar::run(a),
        Command::Propeller(a) => propeller::run(a),
        Command::Polars => Ok(polar::list()),
        Command::Fits => fits::run(),
    }
}
