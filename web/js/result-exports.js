// The Export buttons (histories CSV, result JSON, wake VTK) and the full result shaped like `ullt run`'s output; uses the DOM, share.js's schema version, export.js and the page state it is given.
import { $ } from "./dom.js";
import { SCHEMA_VERSION } from "./share.js";
import { download, historiesCsv, safeName, wakeVtk } from "./export.js";

const BUTTONS = ["#export-csv-btn", "#export-json-btn", "#export-vtk-btn"];

/** The full result of `run`, shaped like `ullt run`'s output. */
export function fullResult(run, engineVersion) {
  const models = {};
  for (const m of run.models) if (run.results[m]) models[m] = run.results[m];
  return {
    schema_version: SCHEMA_VERSION,
    engine_version: engineVersion,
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
      if (run) download(`${safeName(run.caseObj.name)}-result.json`, JSON.stringify(this.fullResult(run), null, 2) + "\n", "application/json");
    });
    $("#export-csv-btn").addEventListener("click", () => {
      const run = state.run;
      if (!run) return;
      const ordered = {}; // columns in the case's model order, whatever finished first
      for (const m of run.models) if (run.results[m]) ordered[m] = run.results[m];
      download(`${safeName(run.caseObj.name)}-histories.csv`, historiesCsv(ordered), "text/csv");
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
    $("#export-json-btn").disabled = !any;
  }

  /** The wakes are in the view: VTK when there is one. */
  wakeReady(any) {
    $("#export-vtk-btn").disabled = !any;
  }
}
