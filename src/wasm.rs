//! The browser binding: the only file that knows wasm-bindgen. Cases and results cross as
//! JSON text, wake geometry as `Float32Array`s; the engine underneath is the same code as
//! the native build, so a run in the browser gives the native run's numbers.
//!
//! Layer rule: a top layer, beside `cli`; it talks to the run driver and the case files,
//! and times `wake::workload`'s Biot-Savart workload, as `ullt bench` does, so that both
//! builds time the same sums.

use crate::case::presets;
use crate::case::Model;
use crate::driver::accept_case;
use crate::driver::trim::TrimmedRun;
use wasm_bindgen::prelude::*;

/// Starts the pool of Web Workers of the threaded engine (`await initThreadPool(n)` in
/// JavaScript, before [`set_engine_threads`]); only in the build with `wasm-threads`.
#[cfg(feature = "wasm-threads")]
pub use wasm_bindgen_rayon::init_thread_pool;

/// Lets the tree code of the free wake share its points over `n` threads (the pool the
/// page started; the plain build always runs one). Results do not depend on it.
#[wasm_bindgen]
pub fn set_engine_threads(n: u32) {
    crate::wake::tree::set_threads(n as usize);
}

/// The threads the tree code runs on now (1 in the plain build).
#[wasm_bindgen]
pub fn engine_threads() -> u32 {
    crate::wake::tree::threads() as u32
}

/// The engine version.
#[wasm_bindgen]
pub fn engine_version() -> String {
    crate::ENGINE_VERSION.to_string()
}

/// Theodorsen's `C(k)` for each reduced frequency, as JSON `[{"k":..,"re":..,"im":..}, ...]`.
#[wasm_bindgen]
pub fn theodorsen_table(ks: Vec<f64>) -> String {
    let rows: Vec<serde_json::Value> = ks
        .iter()
        .map(|&k| {
            let c = crate::section::theodorsen::theodorsen(k);
            serde_json::json!({ "k": k, "re": c.re, "im": c.im })
        })
        .collect();
    serde_json::Value::Array(rows).to_string()
}

/// The Biot-Savart benchmark: builds the deterministic helical-wake layout of
/// `ullt bench` (`points` chord points, `segments` filaments, Vatistas core), sums the
/// velocity (m/s) every segment induces at every point, and returns the checksum (the
/// native bench prints the same bits). JavaScript times it with `performance.now()`.
#[wasm_bindgen]
pub fn biot_savart_workload(points: u32, segments: u32) -> f64 {
    crate::wake::workload::biot_savart_workload(points, segments)
}

/// The engine's catalog (`case::catalog`): the models, the defaults, the limits and the
/// sweepable inputs the page builds its form, plots and sweep panel from, JSON.
#[wasm_bindgen]
pub fn catalog_json() -> String {
    crate::case::catalog::catalog_json()
}

/// The built-in cases as JSON `[{"name", "description", "case", "measured", "measured_data"}, ...]`,
/// `measured` the preset's measured references `[{"result", "value", "source"}]` (`result`
/// the path of the result entry each compares with; empty where nothing was measured),
/// `measured_data` the measured sets shipped for it (`case::measured::shipped_for`: the
/// data files compiled in, read by the one reader of [`parse_measured`]).
#[wasm_bindgen]
pub fn presets_json() -> String {
    let list: Vec<serde_json::Value> = presets::presets()
        .into_iter()
        .map(|p| {
            let measured: Vec<serde_json::Value> = p
                .measured
                .iter()
                .map(|m| serde_json::json!({ "result": m.result, "value": m.value, "source": m.source }))
                .collect();
            let data = crate::case::measured::shipped_for(p.name);
            serde_json::json!({
                "name": p.name, "description": p.description, "case": p.case, "measured": measured, "measured_data": data,
            })
        })
        .collect();
    serde_json::Value::Array(list).to_string()
}

fn errors_json(errors: &[crate::case::validate::CaseError]) -> serde_json::Value {
    errors.iter().map(|e| serde_json::json!({ "field": e.field, "value": e.value, "message": e.to_string() })).collect()
}

/// Checks a case: JSON `{"ok": bool, "errors": [{"field", "value", "message"}]}`.
#[wasm_bindgen]
pub fn validate_case(case_json: &str) -> String {
    let verdict = match accept_case(case_json) {
        Ok(_) => serde_json::json!({ "ok": true, "errors": [] }),
        Err(e) => serde_json::json!({ "ok": false, "errors": errors_json(&e) }),
    };
    verdict.to_string()
}

/// The cost model's prediction for a case (see `driver::cost::estimate_json`), JSON;
/// throws with the case's errors.
#[wasm_bindgen]
pub fn estimate_json(case_json: &str) -> Result<String, JsError> {
    let case = accept_case(case_json)
        .map_err(|e| JsError::new(&e.iter().map(|e| e.to_string()).collect::<Vec<_>>().join("; ")))?;
    crate::driver::cost::estimate_json(&case).map(|v| v.to_string()).map_err(|e| JsError::new(&e))
}

/// The case of one sweep point (`case::sweep`: the same cases `ullt sweep` runs): `case_json`
/// with `parameter` set to `value`, validated; throws naming the point and field.
#[wasm_bindgen]
pub fn sweep_point_case(case_json: &str, parameter: &str, value: f64) -> Result<String, JsError> {
    let case = accept_case(case_json)
        .map_err(|e| JsError::new(&e.iter().map(|e| e.to_string()).collect::<Vec<_>>().join("; ")))?;
    let p = crate::case::sweep::Parameter::parse(parameter).map_err(|e| JsError::new(&e))?;
    let point = crate::driver::sweep::point_cases(&case, &p, &[value]).map_err(|e| JsError::new(&e))?;
    Ok(serde_json::to_string(&point[0]).expect("case serializes"))
}

/// The values of a sweep range `START:STOP:STEP` or `V1,V2,..` (as `ullt sweep --vary`
/// reads it); throws saying what is wrong.
#[wasm_bindgen]
pub fn sweep_values(range: &str) -> Result<Vec<f64>, JsError> {
    crate::case::sweep::parse_range(range).map_err(|e| JsError::new(&e))
}

/// An airfoil polar file's text (CSV or XFOIL / XFLR5 polar text) read by the one parser
/// `ullt polar` uses (`case::polar_file`): JSON `{"ok": true, "polar": {...}, "linear_fit":
/// {...}}` with the case's `polar_alpha_deg_cl_cd` rows, or `{"ok": false, "line", "message"}`.
#[wasm_bindgen]
pub fn parse_polar(text: &str) -> String {
    use crate::case::polar_file;
    match polar_file::parse_polar(text) {
        Ok(p) => {
            let fit = polar_file::linear_fit(&p.polar_alpha_deg_cl_cd);
            serde_json::json!({ "ok": true, "polar": p, "linear_fit": fit }).to_string()
        }
        Err(e) => serde_json::json!({ "ok": false, "line": e.line, "message": e.to_string() }).to_string(),
    }
}

/// A measured-data file's text (CSV of measured points: `case::measured`) read by the
/// engine: JSON `{"ok": true, "data": {"abscissa", "x", "columns", "ignored", "source"}}` or
/// `{"ok": false, "line", "message"}` (the line 1-based, 0 for the whole file).
#[wasm_bindgen]
pub fn parse_measured(text: &str) -> String {
    match crate::case::measured::parse_measured(text) {
        Ok(d) => serde_json::json!({ "ok": true, "data": d }).to_string(),
        Err(e) => serde_json::json!({ "ok": false, "line": e.line, "message": e.to_string() }).to_string(),
    }
}

/// The shipped airfoil polars as JSON `[{"name", "description", "polar_alpha_deg_cl_cd"}]`,
/// then the shipped polar sets (polars by Reynolds number) as `{"name", "description",
/// "polars": N}`.
#[wasm_bindgen]
pub fn shipped_polars_json() -> String {
    let list: Vec<serde_json::Value> = crate::case::polars::shipped_polars()
        .iter()
        .map(|p| serde_json::json!({ "name": p.name, "description": p.description, "polar_alpha_deg_cl_cd": p.rows }))
        .chain(
            crate::case::polars::shipped_polar_sets()
                .iter()
                .map(|p| serde_json::json!({ "name": p.name, "description": p.description, "polars": p.files.len() })),
        )
        .collect();
    serde_json::Value::Array(list).to_string()
}

/// An APC propeller geometry file (`*-PERF.PE0`) read by the engine's one reader
/// (`case::apc_file`, as `ullt propeller`): JSON `{"ok": true, "name", "blades", "radius_m",
/// "geometry_table" (the case's rows [r/R, c/R, β_deg]), "raised_rows" (rows whose c/R was
/// raised to the case's least), "stations", "airfoils", "polar_name" (the shipped set of the
/// file's tip airfoil, null when none)}` or `{"ok": false, "line", "message"}`.
#[wasm_bindgen]
pub fn parse_apc_geometry(text: &str) -> String {
    use crate::case::apc_file;
    match apc_file::parse_apc_geometry(text) {
        Ok(g) => {
            let (table, raised) = g.case_table();
            let polar = g.airfoils.last().and_then(|a| apc_file::polar_set_for_airfoil(&a.name));
            serde_json::json!({
                "ok": true,
                "name": g.name,
                "blades": g.blades,
                "radius_m": g.radius_m(),
                "geometry_table": table,
                "raised_rows": raised,
                "stations": g.stations.len(),
                "airfoils": g.airfoils,
                "polar_name": polar,
            })
            .to_string()
        }
        Err(e) => serde_json::json!({ "ok": false, "line": e.line, "message": e.to_string() }).to_string(),
    }
}

/// The chains a sweep of `points` points is split into (`driver::sweep::chains`, the
/// chains `ullt sweep` runs): `[start0, end0, start1, end1, ...]`, point indices, ends
/// excluded.
#[wasm_bindgen]
pub fn sweep_chains(points: u32) -> Vec<u32> {
    crate::driver::sweep::chains(points as usize).into_iter().flat_map(|r| [r.start as u32, r.end as u32]).collect()
}

/// The default range of a sweep of `parameter` on a case (`driver::sweep::default_range`),
/// `START:STOP:STEP`; throws when there is none.
#[wasm_bindgen]
pub fn sweep_default_range(case_json: &str, parameter: &str) -> Result<String, JsError> {
    let case = accept_case(case_json)
        .map_err(|e| JsError::new(&e.iter().map(|e| e.to_string()).collect::<Vec<_>>().join("; ")))?;
    let p = crate::case::sweep::Parameter::parse(parameter).map_err(|e| JsError::new(&e))?;
    crate::driver::sweep::default_range(&case, &p).ok_or_else(|| JsError::new("no default range for this input"))
}

/// One model's run of a case (trimmed when the case asks: `driver::trim`), stepped from
/// JavaScript (a worker calls `advance` in chunks and posts progress between them).
#[wasm_bindgen]
pub struct Simulation(TrimmedRun);

#[wasm_bindgen]
impl Simulation {
    /// Sets up `model` (a key of [`catalog_json`]'s models) on a case; throws with the
    /// case's errors.
    #[wasm_bindgen(constructor)]
    pub fn new(case_json: &str, model: &str) -> Result<Simulation, JsError> {
        let case = accept_case(case_json)
            .map_err(|e| JsError::new(&e.iter().map(|e| e.to_string()).collect::<Vec<_>>().join("; ")))?;
        let model = Model::from_key(model).ok_or_else(|| {
            JsError::new(&format!("unknown model '{model}' (one of {})", Model::ALL.map(Model::key).join(", ")))
        })?;
        TrimmedRun::new(&case, model).map(Simulation).map_err(|e| JsError::new(&e))
    }

    /// [`Self::new`], started from what `previous` (the same model's run at the sweep
    /// point before, finished) hands on (`driver::continuation`, `driver::trim`): the run
    /// `ullt sweep` makes at that point of its chain.
    pub fn continued(case_json: &str, model: &str, previous: &Simulation) -> Result<Simulation, JsError> {
        let case = accept_case(case_json)
            .map_err(|e| JsError::new(&e.iter().map(|e| e.to_string()).collect::<Vec<_>>().join("; ")))?;
        let model = Model::from_key(model).ok_or_else(|| JsError::new(&format!("unknown model '{model}'")))?;
        let (from, seed) = previous.0.hand_on();
        TrimmedRun::continued(&case, model, from.as_ref(), seed).map(Simulation).map_err(|e| JsError::new(&e))
    }

    /// A trim's runs finished so far (0 without a trim).
    pub fn trim_iterations(&self) -> u32 {
        self.0.iterations() as u32
    }

    /// Steps the run will take: a JavaScript number, exact to 2^53 (an accepted case
    /// takes at most `MAX_STEPS`; it was cast `as u32`, which wraps above 2^32).
    pub fn total_steps(&self) -> f64 {
        self.0.total_steps() as f64
    }

    /// Rotor: steps per revolution (0 for a wing).
    pub fn steps_per_rev(&self) -> u32 {
        self.0.simulation().steps_per_rev() as u32
    }

    /// Steps taken.
    pub fn steps_done(&self) -> f64 {
        self.0.steps_done() as f64
    }

    /// True when finished (or stopped by an error).
    pub fn done(&self) -> bool {
        self.0.done()
    }

    /// Runs up to `max_steps` more steps; returns the steps done. Throws when the run
    /// diverges (the message names step and section); the histories keep what was computed.
    pub fn advance(&mut self, max_steps: u32) -> Result<u32, JsError> {
        self.0.advance(max_steps as usize).map(|n| n as u32).map_err(|e| JsError::new(&e.to_string()))
    }

    /// The histories so far, JSON.
    pub fn history_json(&self) -> String {
        self.0.simulation().history_json().to_string()
    }

    /// This model's entry of the result file, JSON.
    pub fn result_json(&self) -> String {
        serde_json::to_string(&self.0.result()).expect("result serializes")
    }

    /// Wake and bound filaments, all blades, the far wake merged as the blades see it:
    /// `[ax, ay, az, bx, by, bz]*` (m).
    pub fn wake_segments(&self) -> Vec<f32> {
        self.0.simulation().wake_segments().0
    }

    /// Circulation of each filament of [`Self::wake_segments`] (m²/s).
    pub fn wake_circulation(&self) -> Vec<f32> {
        self.0.simulation().wake_segments().1
    }

    /// Blade outlines as line segments `[ax, ay, az, bx, by, bz]*` (m).
    pub fn blade_outline(&self) -> Vec<f32> {
        self.0.simulation().blade_outline()
    }
}
