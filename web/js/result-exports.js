// The Export buttons (histories CSV, spanwise CSV, result JSON, wake VTK) and the full result shaped like `ullt run`'s output; uses the DOM, share.js's schema version, export.js and the page state it is given.
//
// A run that was cancelled or stopped is exported too, marked partial: the file names say
// `-partial`, the result has `"partial": true` and, per model that did not finish,
// `"partial": {"state", "steps_done", "reason"}`; a cancelled model's entry holds the
// histories the worker had posted (every step up to the last progress message).
import { $ } from "./dom.js";
import { SCHEMA_VERSION } from "./share.js";
import { download, historiesCsv, safeName, spanwiseCsv, wakeVtk } from "./export.js";

const BUTTONS = ["#export-csv-btn", "#export-span-csv-btn", "#export-json-btn", "#export-vtk-btn"];

/**
 * Each model's entry: the worker's result when it finished or stopped, else (cancelled)
 * the histories posted so far; unfinished ones marked partial. Model order as the case's.
 */
export function modelEntries(run) {
  const models = {};
  for (const m of run.models) {
    const s = run.status[m];
    const done = s?.state === "done";
    const partial = done ? null : { state: s?.state ?? "unknown", steps_done: s?.stepsDone ?? 0, reason: s?.text ?? "" };
    if (run.results[m]) models[m] = partial ? { ...run.results[m], partial } : run.results[m];
    else if (partial && (run.hist[m]?.time_s?.length ?? 0) > 0) models[m] = { ...structuredClone(run.hist[m]), partial };
  }
  return models;
}

/** True when some model of `run` did not finish (cancelled or stopped) and has something to export. */
export function isPartial(run) {
  return Object.values(modelEntries(run)).some((e) => e.partial);
}

/** The full result of `run`, shaped like `ullt run`'s output (marked partial when some model did not finish). */
export function fullResult(run, engineVersion) {
  const models = modelEntries(run);
  const partial = Object.values(models).some((e) => e.partial);
  return {
    schema_version: SCHEMA_VERSION,
    engine_version: engineVersion,
    ...(partial ? { partial: true } : {}),
    case: run.caseObj,
    models,
    stats: {
      wall_time_s: run.wallTimeS,
      steps: Math.max(0, ...Object.values(run.status).map((s) => s.stepsDone)),
      // As `ullt run`: per model, the largest.
      wake_segments: Math.max(0, ...Object.values(run.wakes).map((w) => Math.floor(w.segments.length / 6))),
    },
  };
}

export class ResultExports {
  /**
   * @param {{ run: object|null, engine: object }} state the page state (read when a button is pressed)
   * @param {import("./wake-view.js").WakeView} wakeView for the model it shows
   */
  constructor(state, wakeView) {
    this.state = state;
    $("#export-json-btn").addEventListener("click", () => {
      const run = state.run;
      if (run) download(`${safeName(run.caseObj.name)}${isPartial(run) ? "-partial" : ""}-result.json`, JSON.stringify(this.fullResult(run), null, 2) + "\n", "application/json");
    });
    $("#export-csv-btn").addEventListener("click", () => {
      const run = state.run;
      if (!run) return;
      // Columns in the case's model order, whatever finished first; partial ones too.
      download(`${safeName(run.caseObj.name)}${isPartial(run) ? "-partial" : ""}-histories.csv`, historiesCsv(modelEntries(run)), "text/csv");
    });
    $("#export-span-csv-btn").addEventListener("click", () => {
      const run = state.run;
      if (!run) return;
      download(`${safeName(run.caseObj.name)}${isPartial(run) ? "-partial" : ""}-spanwise.csv`, spanwiseCsv(modelEntries(run), run.caseObj.name), "text/csv");
    });
    $("#export-vtk-btn").addEventListener("click", () => {
      const run = state.run;
      const m = wakeView.shown;
      const w = run?.wakes?.[m];
      if (w) download(`${safeName(run.caseObj.name)}-wake-${m}.vtk`, wakeVtk(w.segments, w.circulation, `ullt wake, case ${run.caseObj.name}, model ${m}`));
    });
  }

  fullResult(run) {
    return fullResult(run, this.state.engine.engine_version());
  }

  /** A new run: nothing to export yet. */
  disableAll() {
    for (const b of BUTTONS) $(b).disabled = true;
  }

  /** The run ended: CSV and JSON when some model has a result. */
  resultsReady(any) {
    $("#export-csv-btn").disabled = !any;
    $("#export-span-csv-btn").disabled = !any;
    $("#export-json-btn").disabled = !any;
  }

  /** The wakes are in the view: VTK when there is one. */
  wakeReady(any) {
    $("#export-vtk-btn").disabled = !any;
  }
}
