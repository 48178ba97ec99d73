//! `ullt sweep CASE.json|NAME --vary PARAM[=START:STOP:STEP] [--models M1,M2] [--csv FILE]
//! [--force] [--cold]`: runs a rotor case at every value of one input (see `case::sweep`
//! for what may vary; without a range, the case's default range,
//! `driver::sweep::default_range`; one `--vary` only, a second is refused; repeated `--models` are
//! joined) and prints a JSON table of each point's means, coefficients, harmonics and
//! (trimmed) trim per model; `--csv` writes the same table one row per point and model.
//! The points run in chains side by side, each point started from its neighbour's
//! converged run (`driver::sweep::run_sweep`); `--cold` runs every point as the single run
//! of its case, one after another (`driver::sweep::run_point`, the path before chains).
//! The whole sweep is priced by the cost model first and refused above [`RUN_LIMIT_S`]
//! unless `--force`; progress and the time left go to stderr after every point.

use super::run::{load_case, RUN_LIMIT_S};
use super::CliError;
use crate::case::sweep::{parse_vary, Parameter};
use crate::case::validate::{fmt_f64, shown_input};
use crate::case::{Case, Model, SCHEMA_VERSION};
use crate::driver::coefficients::definitions;
use crate::driver::cost::human_seconds;
use crate::driver::sweep::{chains, default_range, estimate_sweep, point_cases, run_point, run_sweep, SweepPoint};

/// The usage line.
pub const USAGE: &str =
    "usage: ullt sweep CASE.json|NAME --vary PARAM[=START:STOP:STEP|V1,V2,..] [--models usll,ll,bemt,uvlm] [--csv FILE] [--force] [--cold]";

/// The sweep's table as CSV: `#` lines stating each coefficient's formula, then one row per
/// point and model.
pub fn sweep_csv(parameter: &Parameter, points: &[SweepPoint]) -> String {
    let mut out = String::new();
    for (k, v) in definitions() {
        out.push_str(&format!("# {k} = {v}\n"));
    }
    let per_revs: Vec<f64> = points
        .iter()
        .flat_map(|p| p.models.values().flat_map(|m| m.harmonics.iter().map(|h| h.per_rev)))
        .fold(Vec::new(), |mut acc, n| {
            if !acc.contains(&n) {
                acc.push(n);
            }
            acc
        });
    let mut header = vec![
        parameter.name(),
        "model".into(),
        "thrust_n".into(),
        "torque_nm".into(),
        "power_w".into(),
        "ct".into(),
        "cq".into(),
        "cp".into(),
        "ct_over_solidity".into(),
        "figure_of_merit".into(),
        "advance_ratio_j".into(),
        "ct_propeller".into(),
        "cp_propeller".into(),
        "efficiency".into(),
        "collective_075r_deg".into(),
        "converged".into(),
        "trim_control".into(),
        "trim_residual".into(),
        "trim_iterations".into(),
    ];
    for (i, _) in per_revs.iter().enumerate() {
        header.extend([format!("h{i}_per_rev"), format!("h{i}_thrust_amplitude_n"), format!("h{i}_thrust_phase_deg")]);
    }
    out.push_str(&header.join(","));
    out.push('\n');
    let f = |x: f64| format!("{x:.10e}");
    let opt = |x: Option<f64>| x.map(f).unwrap_or_default();
    for p in points {
        for (key, m) in &p.models {
            let c = &m.coefficients;
            let mut row = vec![
                f(p.value),
                key.clone(),
                f(m.mean_last_rev.thrust_n),
                f(m.mean_last_rev.torque_nm),
                f(m.mean_last_rev.power_w),
                f(c.ct),
                f(c.cq),
                f(c.cp),
                f(c.ct_over_solidity),
                opt(c.figure_of_merit),
                f(c.advance_ratio_j),
                f(c.ct_propeller),
                f(c.cp_propeller),
                opt(c.efficiency),
                f(c.collective_075r_deg),
                m.convergence.converged.to_string(),
                opt(m.trim.as_ref().map(|t| t.control)),
                opt(m.trim.as_ref().map(|t| t.residual)),
                m.trim.as_ref().map(|t| t.iterations.to_string()).unwrap_or_default(),
            ];
            for n in &per_revs {
                match m.harmonics.iter().find(|h| h.per_rev == *n) {
                    Some(h) => row.extend([f(h.per_rev), f(h.thrust_amplitude_n), f(h.thrust_phase_deg)]),
                    None => row.extend([String::new(), String::new(), String::new()]),
                }
            }
            out.push_str(&row.join(","));
            out.push('\n');
        }
    }
    out
}

fn parse_models(text: &str) -> Result<Vec<Model>, CliError> {
    text.split(',')
        .map(|m| {
            Model::from_key(m.trim()).ok_or_else(|| {
                CliError::usage(format!("--models: unknown model '{}' (usll, ll, bemt, uvlm)", shown_input(m.trim())))
            })
        })
        .collect()
}

/// What `ullt sweep` was asked: the case, the one `--vary`, the models of every
/// `--models` joined in order, the CSV path and `--force`.
struct SweepArgs {
    case: String,
    vary: String,
    models: Option<Vec<Model>>,
    csv: Option<String>,
    force: bool,
    cold: bool,
}

/// Reads the command line. A second `--vary` is refused (a sweep varies one input: never
/// the last one silently); repeated `--models` are joined (`--models ll --models bemt` is
/// `--models ll,bemt`; a model named twice is then refused by the case's own rule).
fn parse_args(args: &[String]) -> Result<SweepArgs, CliError> {
    let (mut case, mut vary, mut models, mut csv, mut force) = (None, None::<String>, None::<Vec<Model>>, None, false);
    let mut cold = false;
    let mut it = args.iter();
    while let Some(a) = it.next() {
        let mut value =
            |name: &str| it.next().cloned().ok_or_else(|| CliError::usage(format!("{name} needs a value; {USAGE}")));
        match a.as_str() {
            "--vary" => {
                let v = value("--vary")?;
                if let Some(first) = &vary {
                    return Err(CliError::usage(format!(
                        "--vary given twice ('{}' and '{}'): a sweep varies one input; run one sweep per input",
                        shown_input(first),
                        shown_input(&v)
                    )));
                }
                vary = Some(v);
            }
            "--models" => models.get_or_insert_with(Vec::new).extend(parse_models(&value("--models")?)?),
            "--csv" => csv = Some(value("--csv")?),
            "--force" => force = true,
            "--cold" => cold = true,
            s if s.starts_with("--") => {
                return Err(CliError::usage(format!("unknown option '{}' for sweep; {USAGE}", shown_input(s))))
            }
            s if case.is_none() => case = Some(s.to_string()),
            s => return Err(CliError::usage(format!("unexpected argument '{}'; {USAGE}", shown_input(s)))),
        }
    }
    let case = case.ok_or_else(|| CliError::usage(USAGE))?;
    let vary = vary.ok_or_else(|| CliError::usage(format!("--vary is required; {USAGE}")))?;
    Ok(SweepArgs { case, vary, models, csv, force, cold })
}

/// The progress line of a point that finished (`finished` of `total` so far, `elapsed`
/// seconds into the sweep), and its error line if a model stopped early.
fn progress(parameter: &Parameter, p: &SweepPoint, finished: usize, total: usize, elapsed: f64) -> Option<String> {
    let left = elapsed / finished as f64 * (total - finished) as f64;
    let unconverged: Vec<&str> =
        p.models.iter().filter(|(_, m)| !m.convergence.converged).map(|(k, _)| k.as_str()).collect();
    let note =
        if unconverged.is_empty() { String::new() } else { format!(" (not converged: {})", unconverged.join(", ")) };
    let trims: Vec<String> = p
        .models
        .iter()
        .filter_map(|(k, m)| {
            m.trim.as_ref().map(|t| format!("{k} {} = {} in {} runs", t.by, fmt_f64(t.control), t.iterations))
        })
        .collect();
    let trim = if trims.is_empty() { String::new() } else { format!(", trimmed: {}", trims.join(", ")) };
    eprintln!(
        "point {finished}/{total}: {} = {} done in {:.2} s{note}{trim}, about {} left",
        parameter.name(),
        fmt_f64(p.value),
        p.wall_time_s,
        human_seconds(left)
    );
    p.error.as_ref().map(|e| format!("{} = {}: {e}", parameter.name(), fmt_f64(p.value)))
}

/// Runs the points (in chains, or `cold`: one after another, each a single run), with
/// progress and the time left on stderr; returns them and a line for each point where a
/// model stopped early.
fn run_points(
    parameter: &Parameter,
    points: &[Case],
    values: &[f64],
    cold: bool,
) -> Result<(Vec<SweepPoint>, Vec<String>), CliError> {
    let start = std::time::Instant::now();
    let errors = std::sync::Mutex::new(Vec::new());
    let finished = std::sync::atomic::AtomicUsize::new(0);
    let report = |_: usize, p: &SweepPoint| {
        let k = finished.fetch_add(1, std::sync::atomic::Ordering::SeqCst) + 1;
        if let Some(e) = progress(parameter, p, k, points.len(), start.elapsed().as_secs_f64()) {
            errors.lock().expect("errors lock").push(e);
        }
    };
    let done = if cold {
        let mut done = Vec::with_capacity(points.len());
        for (k, (c, &v)) in points.iter().zip(values).enumerate() {
            let p = run_point(c, v).map_err(CliError::usage)?;
            report(k, &p);
            done.push(p);
        }
        done
    } else {
        run_sweep(points, values, &report).map_err(CliError::usage)?
    };
    Ok((done, errors.into_inner().expect("errors lock")))
}

/// The `sweep` command.
pub fn run(args: &[String]) -> Result<String, CliError> {
    let a = parse_args(args)?;
    let mut case = load_case(&a.case)?;
    // `--vary PARAM` alone: the range the page opens with (`driver::sweep::default_range`).
    let vary = match a.vary.contains('=') {
        true => a.vary.clone(),
        false => {
            let p = Parameter::parse(a.vary.trim()).map_err(CliError::usage)?;
            let range = default_range(&case, &p).ok_or_else(|| CliError::usage("a sweep varies a rotor case"))?;
            eprintln!("sweep of {} over its default range {range}", p.name());
            format!("{}={range}", p.name())
        }
    };
    let (parameter, values) = parse_vary(&vary).map_err(CliError::usage)?;
    if let (Some(m), Case::Rotor(c)) = (&a.models, &mut case) {
        c.solver.models = m.clone();
    }
    let points = point_cases(&case, &parameter, &values).map_err(CliError::usage)?;
    let seconds = estimate_sweep(&points).map_err(CliError::usage)?;
    if seconds > RUN_LIMIT_S && !a.force {
        return Err(CliError::usage(format!(
            "this sweep of {} points would take up to {} by the cost model, over the {} s this command runs \
             unasked; add --force to run it anyway",
            points.len(),
            human_seconds(seconds),
            RUN_LIMIT_S
        )));
    }
    let start = std::time::Instant::now();
    let (done, errors) = run_points(&parameter, &points, &values, a.cold)?;
    if let Some(path) = &a.csv {
        std::fs::write(path, sweep_csv(&parameter, &done))
            .map_err(|e| CliError::failure(format!("cannot write '{path}': {e}")))?;
    }
    let json = serde_json::json!({
        "schema_version": SCHEMA_VERSION,
        "engine_version": crate::ENGINE_VERSION,
        "case": case,
        "vary": { "parameter": parameter.name(), "values": values },
        "definitions": definitions(),
        "points": done,
        "stats": {
            "wall_time_s": start.elapsed().as_secs_f64(),
            "estimate_s": seconds,
            "chains": if a.cold { 0 } else { chains(points.len()).len() },
        },
    });
    let text = serde_json::to_string_pretty(&json).expect("sweep serializes");
    if errors.is_empty() {
        Ok(text)
    } else {
        println!("{text}");
        Err(CliError::failure(format!("sweep points stopped early: {}", errors.join("; "))))
    }
}
