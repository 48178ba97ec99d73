// The run controller: one module Web Worker (worker.js) per run entry, progress and ETA, cancel and completion; no DOM and no page state (of the page's modules it imports numbers.js, the display rule, and eta.js, the time left): it reports through the hooks the page passes in.
//
// The time left is the cost model's and the progress's (eta.js): the page passes `costOf(entry)`,
// `{ curve, pageSeconds }` (the cost model's work curve and its seconds on this page), and
// the label counts down every second between the worker's messages, so a free wake, whose
// steps take seconds each, never shows a time left that stands still.
//
// A run is a list of entries, each one worker and one Simulation(case_json, model):
//   { key, model, caseObj, caseJson }
// `key` names the entry in the run's maps (workers, status, hist, results, wakes); by
// default there is one entry per model of the case and the key is the model's name, so a
// third model is one more name in `solver.models`, and a sweep passes its own entries
// (one per point and model, keys of its choosing) to `start`.
//
// Hooks (all optional), called in this order over a run's life:
//   onStart(run)                 the run object exists, no worker yet (draw empty views)
//   onStatus(run, key, status)   an entry's status changed (progress bar and label)
//   onProgress(run, key)         new history samples arrived in run.hist[key]
//   onEntryError(run, entry, message)  an entry stopped early
//   onFinish(run)                every entry is done or stopped; run.t1, run.wallTimeS set
//   onCancel(run, why)           the run was cancelled (`cancel(why)`)

import { formatQuantity } from "./numbers.js";
import { timeLeft, workFraction } from "./eta.js";

/** How often (ms) a running entry's label is redrawn between the worker's messages. */
export const LABEL_TICK_MS = 1000;

/** The history fields a worker sends for a case kind (worker.js posts the same ones). */
export function historyFields(kind) {
  return kind === "wing" ? ["time_s", "lift_n", "cl"] : ["time_s", "azimuth_deg", "thrust_n", "torque_nm", "power_w"];
}

/** The default entries of a case: one per model of `solver.models` (each once, in order). */
export function modelEntries(caseObj, caseJson = JSON.stringify(caseObj)) {
  return [...new Set(caseObj.solver.models)].map((model) => ({ key: model, model, caseObj, caseJson }));
}

/** A time left for people, a few characters at most (found by the mutated-input campaign: "566003 min 46 s left" overflowed its card). */
export function fmtEta(s) {
  if (!Number.isFinite(s)) return "…";
  const r = Math.round(s);
  if (r < 60) return `${r} s`;
  if (r < 3600) return `${Math.floor(r / 60)} min ${r % 60} s`;
  const m = Math.round(s / 60);
  if (m < 24 * 60) return `${Math.floor(m / 60)} h ${m % 60} min`;
  if (s < 365 * 86400) return `${(s / 86400).toFixed(1)} days`;
  return `${(s / (365 * 86400)).toFixed(1)} years`;
}

/**
 * An entry's progress for people: revolutions (rotors), steps, then the time taken or
 * left (`s.leftS`, the controller's, from the cost model and the progress: eta.js).
 */
export function progressText(caseObj, s, elapsedMs) {
  const parts = [];
  if (caseObj.kind === "rotor") {
    const stepsPerRev = 360 / caseObj.solver.azimuth_step_deg;
    // A trimmed run counts the revolutions of all its runs against its runs at most.
    const cap = caseObj.operation?.trim && s.totalSteps ? Math.round(s.totalSteps / stepsPerRev) : caseObj.solver.revolutions;
    parts.push(`rev ${(s.stepsDone / stepsPerRev).toFixed(1)}/${cap}`);
  }
  parts.push(`step ${s.stepsDone}/${s.totalSteps}`);
  if (s.threads > 1) parts.push(`${s.threads} threads`);
  if (s.state === "done") parts.push(`done in ${formatQuantity(elapsedMs / 1000, "time")} s`);
  else if (Number.isFinite(s.leftS)) {
    // A run that stops at convergence ends before its cap.
    const bound = caseObj.kind === "rotor" && caseObj.solver.convergence_tolerance ? "at most " : "";
    parts.push(`${bound}${fmtEta(Math.max(1, s.leftS))} left`);
  }
  return parts.join(" · ");
}

/**
 * A trimmed run's outcome for people (the result's `trim`, driver::trim): the trimmed
 * control, what it gave, the residual and the runs; "" without a trim.
 */
export function trimText(t) {
  if (!t) return "";
  const unit = t.by === "rpm" ? " rpm" : " deg";
  const pct = (100 * t.residual).toFixed(3);
  return `trimmed ${t.by} = ${Number(t.control.toPrecision(6))}${unit}: ${t.target} ${Number(t.achieved.toPrecision(6))} (residual ${t.residual >= 0 ? "+" : ""}${pct}%, ${t.iterations} runs)`;
}

/** The steps of one revolution of a rotor case (0 for a wing). */
function stepsPerRev(caseObj) {
  return caseObj.kind === "rotor" ? 360 / caseObj.solver.azimuth_step_deg : 0;
}

/** Most threads of one model's free wake (the engine's own cap, wake::tree::MAX_THREADS). */
const MAX_THREADS = 8;

export class RunController {
  /**
   * @param {object} o
   * @param {URL|string} o.workerUrl the module worker script (worker.js)
   * @param {string} o.engineUrl the wasm engine's JS glue, which the workers import
   * @param {string} [o.engineThreadsUrl] the threaded engine's glue (a free wake on a
   *     cross-origin isolated page: see worker.js)
   * @param {object} [o.hooks] see the header
   * @param {(entry: object) => ({curve: object|null, pageSeconds: number}|null)} [o.costOf]
   *     the cost model's work curve and page seconds of an entry (eta.js); without it the
   *     time left is the rate so far
   */
  constructor({ workerUrl, engineUrl, engineThreadsUrl, hooks = {}, costOf = () => null }) {
    this.workerUrl = workerUrl;
    this.engineUrl = engineUrl;
    this.engineThreadsUrl = engineThreadsUrl;
    this.hooks = hooks;
    this.costOf = costOf;
    /** The run in progress or the last one; null before the first. */
    this.run = null;
    this.runsStarted = 0;
  }

  /** True while a run is going on. */
  get active() {
    return !!this.run?.active;
  }

  /**
   * Starts a run of `caseObj` (the caller stops the one going on first, see `cancel`).
   * @param {object[]} [entries] default: one per model of the case
   */
  start(caseObj, entries) {
    const caseJson = JSON.stringify(caseObj);
    entries ??= modelEntries(caseObj, caseJson);
    const run = {
      id: ++this.runsStarted,
      caseObj,
      caseJson,
      kind: caseObj.kind,
      models: entries.map((e) => e.key), // the entry keys: by default the models' names
      entries,
      active: true,
      t0: performance.now(),
      t1: null,
      workers: {},
      hist: {},
      status: {},
      results: {},
      wakes: {},
      wallTimeS: null,
    };
    for (const e of entries) {
      run.status[e.key] = { model: e.model, stepsDone: 0, totalSteps: null, state: "starting", progress: 0, text: "starting…", cost: this.costOf(e) };
      run.hist[e.key] = Object.fromEntries(historyFields(e.caseObj.kind).map((f) => [f, []]));
    }
    this.run = run;
    this.hooks.onStart?.(run);
    // The cores shared among the models that run side by side: a free wake's tree code
    // takes a pool of that many threads when it is more than one (worker.js).
    const threads = Math.max(1, Math.min(MAX_THREADS, Math.floor((navigator.hardwareConcurrency || 1) / entries.length)));
    for (const e of entries) {
      const w = new Worker(this.workerUrl, { type: "module" });
      run.workers[e.key] = w;
      w.onmessage = (ev) => this.#onMessage(run, e, ev.data);
      w.onerror = (ev) => this.#onMessage(run, e, { type: "error", model: e.model, message: ev.message || "the worker failed to start" });
      w.postMessage({ type: "run", engineUrl: this.engineUrl, engineThreadsUrl: this.engineThreadsUrl, threads, caseJson: e.caseJson, model: e.model, kind: e.caseObj.kind, freeWake: e.caseObj.solver?.wake === "free" });
    }
    run.ticker = setInterval(() => this.#tick(run), LABEL_TICK_MS);
    return run;
  }

  /**
   * An entry's time left after a message of the worker: `frac` of the work done (the cost
   * model's curve) in `elapsedMs`; kept with the time it was said, to count down from.
   */
  #estimate(entry, s, elapsedMs) {
    const spr = stepsPerRev(entry.caseObj);
    s.workFrac = workFraction(s.cost?.curve, s.stepsDone, s.totalSteps, spr);
    s.leftAtMsg = timeLeft({ frac: s.workFrac, elapsedS: elapsedMs / 1000, modelS: s.cost?.pageSeconds });
    s.msgAt = performance.now();
    s.leftS = s.leftAtMsg;
  }

  /** Every second: the running entries' time left counts down from what was last said. */
  #tick(run) {
    if (this.run !== run || !run.active) {
      clearInterval(run.ticker);
      return;
    }
    for (const e of run.entries) {
      const s = run.status[e.key];
      if (s.state !== "running" || !Number.isFinite(s.leftAtMsg)) continue;
      s.leftS = Math.max(1, s.leftAtMsg - (performance.now() - s.msgAt) / 1000);
      s.text = progressText(e.caseObj, s, performance.now() - s.startedAt);
      this.hooks.onStatus?.(run, e.key, s);
    }
  }

  /** Stops the run going on (its workers at once); `why` goes into the unfinished entries' labels. */
  cancel(why) {
    const run = this.run;
    if (!run?.active) return;
    for (const [k, w] of Object.entries(run.workers)) if (run.status[k].state !== "done") w.terminate();
    run.active = false;
    clearInterval(run.ticker);
    for (const [k, s] of Object.entries(run.status)) {
      if (s.state !== "done") {
        s.state = "cancelled";
        s.text = `${why} at step ${s.stepsDone}`;
        this.hooks.onStatus?.(run, k, s);
      }
    }
    this.hooks.onCancel?.(run, why);
  }

  #onMessage(run, entry, msg) {
    if (this.run !== run || !run.active) return; // a stale message from a stopped run
    const { key } = entry;
    const s = run.status[key];
    switch (msg.type) {
      case "started":
        s.totalSteps = msg.totalSteps;
        s.threads = msg.threads;
        s.state = "running";
        s.startedAt = performance.now();
        this.#estimate(entry, s, 0); // the cost model's alone, before the first step
        s.text = progressText(entry.caseObj, s, 0);
        this.hooks.onStatus?.(run, key, s);
        break;
      case "progress": {
        s.stepsDone = msg.stepsDone;
        s.totalSteps = msg.totalSteps;
        this.#estimate(entry, s, msg.elapsedMs);
        s.progress = s.workFrac; // the bar: the work done, as the cost model prices it
        s.text = progressText(entry.caseObj, s, msg.elapsedMs);
        this.hooks.onStatus?.(run, key, s);
        const h = run.hist[key];
        for (const k of Object.keys(h)) {
          const add = msg.hist[k] ?? [];
          h[k].length = msg.hist.from; // the worker says where its new samples start
          for (const v of add) h[k].push(v);
        }
        this.hooks.onProgress?.(run, key);
        break;
      }
      case "wake":
        run.wakes[key] = msg.wake;
        this.hooks.onWake?.(run, key, msg.stepsDone);
        break;
      case "done": {
        s.stepsDone = msg.stepsDone;
        s.state = "done";
        s.progress = 1;
        s.elapsedMs = msg.elapsedMs;
        run.results[key] = JSON.parse(msg.resultJson);
        s.text = [progressText(entry.caseObj, s, msg.elapsedMs), trimText(run.results[key].trim)].filter(Boolean).join(" · ");
        this.hooks.onStatus?.(run, key, s);
        run.wakes[key] = msg.wake;
        run.workers[key].terminate();
        this.#maybeFinish(run);
        break;
      }
      case "error": {
        s.state = "error";
        s.text = msg.message;
        this.hooks.onStatus?.(run, key, s);
        if (msg.resultJson) {
          try { run.results[key] = JSON.parse(msg.resultJson); } catch { /* keep what the plots have */ }
        }
        run.workers[key]?.terminate();
        this.hooks.onEntryError?.(run, entry, msg.message);
        this.#maybeFinish(run);
        break;
      }
    }
  }

  #maybeFinish(run) {
    if (Object.values(run.status).some((s) => s.state === "starting" || s.state === "running")) return;
    run.active = false;
    clearInterval(run.ticker);
    run.t1 = performance.now();
    run.wallTimeS = (run.t1 - run.t0) / 1000;
    this.hooks.onFinish?.(run);
  }
}
