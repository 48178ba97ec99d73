//! `ullt estimate CASE.json|NAME`: the cost model's prediction for every model of a case
//! ([`crate::driver::cost::estimate_json`]): per model the steps, kernel builds and
//! evaluations, multiply-adds, memory and seconds on one core; and the run as `ullt run`
//! runs it (the models in parallel): the longest model's time and the summed memory.

use super::run::load_case;
use super::CliError;
use crate::driver::cost::estimate_json;

/// The `estimate` command.
pub fn run(args: &[String]) -> Result<String, CliError> {
    let [arg] = args else {
        return Err(CliError::usage("usage: ullt estimate CASE.json|NAME"));
    };
    let case = load_case(arg)?;
    let out = estimate_json(&case).map_err(CliError::usage)?;
    Ok(serde_json::to_string_pretty(&out).expect("estimate serializes"))
}
