// The calculator page: case form, runs in one module worker per model, plots, wake
// view, share links and exports. The engine is the wasm build of the ullt crate
// (./pkg/ullt.js, made by wasm-bindgen --target web); the main thread uses it only for
// presets and validation, the workers run the simulations.
//
// This file is the page's wiring: its state, the modules of js/ hooked to the DOM and to
// each other, and start-up. What each concern does lives in its module:
//   js/case-panel.js   validation, loading a case, presets    js/case-io.js   files, share links
//   js/run-controller.js  workers, progress/ETA, cancel, completion (no DOM)
//   js/progress-view.js   progress rows    js/run-plots.js   plots    js/summary.js   summary table
//   js/wake-switch.js     wake model switch    js/result-exports.js   export buttons
//   js/main-thread-monitor.js   long tasks, frame gaps    js/dom.js   DOM helpers, messages
//   js/cost-gate.js   the estimate next to Run, when Run asks first, when a link waits
//   js/sweep.js   sweep points in workers, CSV, links (no DOM)    js/sweep-panel.js   the sweep panel
//   js/catalog.js   the engine's catalog: models, defaults, limits, sweep inputs (set at start-up)
//   js/case-form.js   the form    js/case-layout.js   its fields    js/form-fields.js   its controls
//   js/collective.js   the collective carried between its two references (the engine's twist at 0.75 R)
//   js/stale.js   results marked out of date the moment the form leaves the case they ran
//   js/numbers.js   how a number is shown: significant figures by quantity, one function
//   js/eta.js   time left from the cost model's work curve and the progress (no DOM)
//   js/units.js   SI or US customary units, chosen once, for what people read and type (the case stays SI)
//   js/measured.js   measured points (a CSV read by the engine, or a preset's shipped set) on the plots
import { CaseForm, normalizePath } from "./js/case-form.js";
import { decodeCaseHash, isShareHash } from "./js/share.js";
import { modelLabel, models, setCatalog } from "./js/catalog.js";
import { WakeView } from "./js/wake-view.js";
import { LinePlot } from "./js/plots.js";
import { $, cell, hideMessage, setRunState, showMessage } from "./js/dom.js";
import { watchMainThread } from "./js/main-thread-monitor.js";
import { RunController } from "./js/run-controller.js";
import { ProgressView } from "./js/progress-view.js";
import { RunPlots } from "./js/run-plots.js";
import { renderSummary } from "./js/summary.js";
import { WakeSwitch } from "./js/wake-switch.js";
import { ResultExports } from "./js/result-exports.js";
import { CasePanel } from "./js/case-panel.js";
import { CaseIO } from "./js/case-io.js";
import { confirmQuestion, costPolicy, estimateCase, linkWaitReason } from "./js/cost-gate.js";
import { workCurve } from "./js/eta.js";
import { pinnedNote } from "./js/pinned.js";
import { SweepPanel } from "./js/sweep-panel.js";
import { PolarInput } from "./js/polar-input.js";
import { sweepSpecFromHash } from "./js/sweep.js";
import { carryCollective } from "./js/collective.js";
import { StaleMarks, caseChanges } from "./js/stale.js";
import { formatQuantity } from "./js/numbers.js";
import { UNIT_SYSTEMS, setUnitSystem, unitSystem } from "./js/units.js";
import { MeasuredPanel } from "./js/measured.js";

/** The wasm engine's JS glue; the workers import it too. */
const ENGINE_URL = new URL("./pkg/ullt.js", import.meta.url).href;
/** The threaded engine's glue (a free wake's workers on a cross-origin isolated page). */
const ENGINE_THREADS_URL = new URL("./pkg-threads/ullt.js", import.meta.url).href;

const runPlots = new RunPlots({
  a: $("#plot-history-a"),
  b: $("#plot-history-b"),
  spanA: $("#plot-span-a"),
  spanB: $("#plot-span-b"),
  spanC: $("#plot-span-c"),
  spanD: $("#plot-span-d"),
});
const wakeView = new WakeView($("#wake-host"), $("#wake-legend"));
const progressView = new ProgressView($("#progress"));

// The run controller's hooks: what the page shows as a run starts, goes on and ends.
const runs = new RunController({
  workerUrl: new URL("./worker.js", import.meta.url),
  engineUrl: ENGINE_URL,
  engineThreadsUrl: ENGINE_THREADS_URL,
  // The cost model's work curve and seconds on this page, per entry: its time left (eta.js).
  costOf(entry) {
    const curve = workCurve(state.engine, entry.caseObj, entry.model);
    const native = curve?.seconds.at(-1);
    return curve ? { curve, pageSeconds: native * costPolicy().page_slowdown } : null;
  },
  hooks: {
    onStart(run) {
      hideMessage();
      document.body.dataset.runsStarted = String(run.id);
      setRunState("running");
      $("#cancel-btn").disabled = false;
      $("#pin-btn").disabled = true;
      $("#run-status").textContent = `Running ${run.models.map(modelLabel).join(" and ")}…`;
      exportButtons.disableAll();
      runPlots.configure(run.kind, run.models);
      wakeSwitch.clear();
      renderSummary(run, runPlots.pinned, measuredFor(run.caseObj));
      progressView.reset(run);
      staleMarks.update();
    },
    onStatus: (run, key, s) => progressView.update(key, s),
    onProgress: (run) => runPlots.scheduleHistories(run, () => state.run === run && run.active),
    // Every model that stops keeps its line, in the run's model order (two models can stop
    // in either order: the last one must not hide the first).
    onEntryError(run, entry, message) {
      run.stops = { ...(run.stops ?? {}), [entry.key]: `${modelLabel(entry.model)} stopped: ${message}` };
      showMessage(run.models.filter((k) => k in run.stops).map((k) => run.stops[k]).join("\n"));
    },
    onFinish: finishRun,
    // A free wake's shape while it runs (every revolution): redraw the wake view.
    onWake(run, key, stepsDone) {
      if (state.run !== run || !run.active) return;
      document.body.dataset.wakeRefreshes = String(Number(document.body.dataset.wakeRefreshes ?? 0) + 1);
      wakeSwitch.show(run, Object.keys(run.wakes));
      wakeSwitch.note(key, run.caseObj.kind === "rotor" ? `after ${(stepsDone / (360 / run.caseObj.solver.azimuth_step_deg)).toFixed(0)} rev, running` : `after ${stepsDone} steps, running`);
    },
    onCancel(run, why) {
      $("#cancel-btn").disabled = true;
      // What the workers had posted stays exportable, marked partial (result-exports.js).
      const partial = run.models.some((m) => (run.hist[m]?.time_s?.length ?? 0) > 0 || run.results[m]);
      exportButtons.resultsReady(partial);
      $("#run-status").textContent = why === "cancelled" ? (partial ? "Cancelled. The histories so far can be exported (marked partial)." : "Cancelled.") : "";
      setRunState("cancelled");
    },
  },
});

/** Page state; `run` is the run in progress or the last one (the run controller's). */
const state = {
  engine: null,
  presets: [],
  form: null,
  caseValid: false,
  get run() { return runs.run; },
  get runsStarted() { return runs.runsStarted; },
  // Main-thread responsiveness: long tasks (> 50 ms) with their start times, and the
  // longest gap between animation frames while a run was going on.
  perf: { longTasks: [], maxLongTaskMs: 0, maxFrameGapRunningMs: 0 },
  wakeView,
  runPlots,
  fullResult: () => (state.run ? exportButtons.fullResult(state.run) : null),
};
window.ulltPage = state; // for the e2e tests and for people poking at the console
// Save PNG names the case a run plot is of: the run's, else the form's.
LinePlot.caseName = () => state.run?.caseObj?.name ?? state.form?.readCase().caseObj.name ?? "";

watchMainThread(state.perf, () => runs.active);

const wakeSwitch = new WakeSwitch(wakeView, () => state.run);
const exportButtons = new ResultExports(state, wakeView);
const casePanel = new CasePanel(state, runPlots);
const caseIO = new CaseIO({ state, casePanel, requestRun });
const sweepPanel = new SweepPanel({
  state,
  validCase: () => casePanel.validate(),
  workerUrl: new URL("./worker.js", import.meta.url),
  engineUrl: ENGINE_URL,
});
const polarInput = new PolarInput(state);
polarInput.onCase = (c) => casePanel.loadForeign(c); // an APC geometry file's case
// A field's label for the out-of-date note: the form's, a harmonic row by its list, else the path.
const fieldLabel = (p) => {
  const path = normalizePath(p);
  const f = state.form?.fields.get(path);
  if (f?.item?.label) return f.item.label;
  const h = /^motion\.(\w+)\.(\d+)/.exec(path);
  return h ? `${h[1]} harmonic ${Number(h[2]) + 1}` : path;
};
const staleMarks = new StaleMarks(state, fieldLabel);
casePanel.onRead = (read) => {
  staleMarks.update(read);
  polarInput.show(read.caseObj); // the airfoil group says what the section uses
  sweepPanel.scheduleEstimate(); // the sweep's price follows the form
};
sweepPanel.onStart = () => staleMarks.update();
casePanel.onLoad = (c) => {
  sweepPanel.caseLoaded(c);
  polarInput.caseLoaded(c);
  measuredPanel.caseLoaded(c);
};
// Measured points on the plots: the sweep plots and, with a run, the spanwise plots.
const measuredPanel = new MeasuredPanel({ state, onChange: redrawMeasured });
LinePlot.measuredLabel = (key) => measuredPanel.label(key);
sweepPanel.measured = () => measuredPanel.sets();
runPlots.setMeasured([]);
state.measured = measuredPanel;

/** The measured sets changed: every plot that draws them again. */
function redrawMeasured() {
  runPlots.setMeasured(measuredPanel.sets());
  sweepPanel.redraw();
  const run = state.run;
  if (run && !run.active) {
    runPlots.configure(run.kind, run.models);
    runPlots.drawHistories(run);
    runPlots.drawSpan(run);
  }
}

/**
 * The unit system changed (the Units menu): the form again from its case (the SI values
 * kept exactly), and every plot, the summary and the sweep in the new units.
 */
function unitsChanged() {
  const form = state.form;
  if (form?.kind) {
    const { caseObj } = form.readCase();
    form.kind = null; // rebuilt with the new units
    form.setCase(caseObj);
    casePanel.scheduleValidate();
  }
  sweepPanel.redraw();
  const run = state.run;
  if (run) {
    runPlots.configure(run.kind, run.models);
    runPlots.drawHistories(run);
    runPlots.drawSpan(run);
    renderSummary(run, runPlots.pinned, measuredFor(run.caseObj));
  }
}
state.sweep = () => sweepPanel.sweep ?? null;
state.sweepPanel = sweepPanel;

/** Opens a sweep link: loads its case and runs its sweep (not the single run). */
async function openSweepLink(hash) {
  const spec = sweepSpecFromHash(hash);
  let obj;
  try {
    obj = await decodeCaseHash(hash);
  } catch (e) {
    showMessage(`Cannot open the sweep link: ${e?.message ?? e}. Nothing was loaded or run.`);
    return false;
  }
  const bad = casePanel.problems(obj);
  if (bad) {
    showMessage(`Cannot open the sweep link: its case is not valid.\n${bad}\nNothing was loaded or run.`);
    return false;
  }
  const valid = casePanel.loadForeign(obj);
  if (!valid) return false;
  sweepPanel.setSpec(spec, valid);
  // The link is about the sweep: the page opens on its panel, not 2,000 px above it.
  $("#sweep-panel").scrollIntoView({ block: "start" });
  const started = sweepPanel.start(valid, spec, { fromLink: true });
  requestAnimationFrame(() => $("#sweep-panel").scrollIntoView({ block: "start" }));
  return started;
}
window.addEventListener("hashchange", () => {
  if (sweepSpecFromHash(location.hash)) openSweepLink(location.hash);
});

$("#message-close").addEventListener("click", hideMessage);
$("#run-btn").addEventListener("click", () => {
  const c = casePanel.validate();
  if (c) requestRun(c);
});
$("#cancel-btn").addEventListener("click", () => runs.cancel("cancelled"));
// Pin a run: its curves stay on every plot, dashed, under the next runs (same kind of case).
$("#pin-btn").addEventListener("click", () => {
  const run = state.run;
  if (!run || !Object.keys(run.results).length) return;
  runPlots.pin(run);
  runPlots.configure(run.kind, run.models);
  runPlots.drawHistories(run);
  runPlots.drawSpan(run);
  renderSummary(run, runPlots.pinned, measuredFor(run.caseObj));
  showPinNote(run);
  $("#unpin-btn").hidden = false;
  $("#run-status").textContent = `Pinned ${run.caseObj.name}: its curves stay on the plots, dashed and lighter.`;
});
$("#unpin-btn").addEventListener("click", () => {
  runPlots.unpin();
  $("#unpin-btn").hidden = true;
  const run = state.run;
  showPinNote(run);
  if (!run) return;
  runPlots.configure(run.kind, run.models);
  runPlots.drawHistories(run);
  runPlots.drawSpan(run);
  renderSummary(run, null, measuredFor(run.caseObj));
});

/**
 * The measured references of the preset `caseObj` is (presets_json's `measured`): only
 * while its rotor, airfoil and operating point are the preset's (the solver's settings may
 * differ: they are how it is computed, not what was measured).
 */
function measuredFor(caseObj) {
  const p = state.presets.find((x) => x.name === caseObj?.name && x.measured?.length);
  if (!p) return [];
  return caseChanges(p.case, caseObj).every((path) => path.startsWith("solver.")) ? p.measured : [];
}

/** The note under Run on the pinned run: what differs between its case and `run`'s. */
function showPinNote(run) {
  const pinned = runPlots.pinned;
  const note = $("#pin-note");
  note.hidden = !(pinned && run && pinned.kind === run.kind);
  note.textContent = note.hidden ? "" : pinnedNote(pinned.caseObj, run.caseObj, fieldLabel);
}

/**
 * Runs `caseObj` (valid): a link's case waits for Run above the link budget, a costly run
 * asks first (cost-gate.js), and a run going on is stopped only when the user says so.
 */
function requestRun(caseObj, { fromLink = false } = {}) {
  const est = estimateCase(state.engine, caseObj);
  if (fromLink) {
    const why = linkWaitReason(est);
    if (why) {
      showMessage(`The link's case is loaded but not started: ${why}. Press Run to start it.`, "info");
      return;
    }
  } else {
    const question = confirmQuestion(est);
    if (question && !window.confirm(question)) return;
  }
  if (runs.active) {
    if (!window.confirm("A run is in progress. Stop it and start the new one?")) return;
    runs.cancel("replaced by a new run");
  }
  runs.start(caseObj);
}

/** Every model is done or stopped: final plots and summary, then the wake in a task of its own. */
function finishRun(run) {
  const failed = Object.values(run.status).some((s) => s.state === "error");
  $("#cancel-btn").disabled = true;
  const ok = Object.keys(run.results);
  $("#run-status").textContent = ok.length
    ? `Finished in ${formatQuantity(run.wallTimeS, "time")} s (wall time, the models in parallel workers).`
    : "The run failed.";
  const f0 = performance.now();
  runPlots.drawHistories(run);
  fillSpanView(run);
  runPlots.drawSpan(run);
  renderSummary(run, runPlots.pinned, measuredFor(run.caseObj));
  showPinNote(run);
  state.perf.finishPlotsMs = performance.now() - f0;
  exportButtons.resultsReady(ok.length > 0);
  $("#pin-btn").disabled = ok.length === 0;
  // The wake goes up in a task of its own, so no single task holds the main thread long.
  setTimeout(() => {
    if (state.run !== run) return;
    const withWake = wakeSwitch.modelsWithWake(run);
    const w0 = performance.now();
    wakeSwitch.show(run, withWake);
    state.perf.finishWakeMs = performance.now() - w0;
    exportButtons.wakeReady(withWake.length > 0);
    setRunState(failed ? "error" : "done");
  }, 0);
}

/** The span-view menu: the last revolution's mean, or blade 1 at one of the kept azimuths. */
function fillSpanView(run) {
  const sel = $("#span-view");
  const azimuths = RunPlots.spanAzimuths(run);
  $("#span-view-bar").hidden = azimuths.length === 0;
  const keep = sel.value;
  sel.replaceChildren(new Option("mean over the last revolution", "mean"), ...azimuths.map((a, k) => new Option(`ψ = ${formatQuantity(a, "azimuth")}°`, String(k))));
  sel.value = [...sel.options].some((o) => o.value === keep) ? keep : "mean";
  runPlots.spanView = sel.value;
}
$("#span-view").addEventListener("change", (e) => {
  runPlots.spanView = e.target.value;
  if (state.run) runPlots.drawSpan(state.run);
});

// ---------------------------------------------------------------- start-up

async function boot() {
  // The polar control sits in the form's Airfoil group, with the fields it overrides.
  state.form = new CaseForm($("#case-form"), casePanel.scheduleValidate, { slots: { polar: $("#polar-box") } });
  // Switching the collective's reference keeps the blade pitch (the engine's twist at 0.75 R).
  state.form.carry = (from, to, value, caseObj) => carryCollective(state.engine, from, to, value, caseObj);
  try {
    const engine = await import(ENGINE_URL);
    await engine.default();
    state.engine = engine;
  } catch (e) {
    $("#engine-check").dataset.state = "error";
    $("#engine-error").hidden = false;
    $("#engine-error").textContent = `Engine error: ${e.message}`;
    showMessage(`The engine did not load (${e.message}). Is the page served with the wasm package in pkg/?`);
    $("#run-status").textContent = "Engine not loaded.";
    setRunState("error");
    return;
  }
  // The models, defaults and limits the form, plots and sweep panel are built from.
  setCatalog(JSON.parse(state.engine.catalog_json()));
  $("#units-select").replaceChildren(...UNIT_SYSTEMS.map((u) => new Option(u.label, u.id)));
  $("#units-select").value = unitSystem();
  $("#units-select").addEventListener("change", (e) => {
    setUnitSystem(e.target.value);
    document.body.dataset.units = unitSystem();
    unitsChanged();
  });
  document.body.dataset.units = unitSystem();
  $("#engine-version").textContent = state.engine.engine_version();
  // Each model's method in About, in the engine's words (its catalog).
  $("#about-models").replaceChildren(...models().map((m) => {
    const li = document.createElement("li");
    li.dataset.model = m.key;
    li.append(cell("strong", m.label), document.createTextNode(`: ${m.description} (runs on ${m.runs_on.join(" and ")} cases)`));
    return li;
  }));
  showEngineCheck();
  state.presets = JSON.parse(state.engine.presets_json());
  casePanel.fillPresets();
  $("#run-status").textContent = "Ready.";
  setRunState("idle");
  setTimeout(() => wakeView.warmUp(), 0);

  sweepPanel.ready(state.engine);
  wakeSwitch.ready();
  polarInput.ready(state.engine);
  if (isShareHash(location.hash) && sweepSpecFromHash(location.hash)) {
    const ok = await openSweepLink(location.hash);
    if (!ok && !state.form.kind) casePanel.loadDefaultPreset();
  } else if (isShareHash(location.hash)) {
    // Keep a usable form under the message if the link is bad.
    const ok = await caseIO.openShareLink(location.hash);
    if (!ok && !state.form.kind) casePanel.loadDefaultPreset();
  } else {
    casePanel.loadDefaultPreset();
  }
}

/** The engine check in "About the engine": Theodorsen's C(k) from the wasm engine. */
function showEngineCheck() {
  const ks = [0.01, 0.05, 0.1, 0.2, 0.5, 1.0, 2.0, 3.0];
  const rows = JSON.parse(state.engine.theodorsen_table(Float64Array.from(ks)));
  $("#engine-check tbody").replaceChildren(...rows.map(({ k, re, im }) => {
    const tr = document.createElement("tr");
    tr.dataset.k = String(k);
    tr.append(cell("td", String(k), { class: "k" }), cell("td", re.toFixed(6), { class: "re" }), cell("td", im.toFixed(6), { class: "im" }));
    return tr;
  }));
  $("#engine-check").dataset.state = "ready";
}

boot();
