// Sweeps on the page, no DOM: the points of a sweep (their cases from the engine's
// `sweep_point_case`, the very cases `ullt sweep` runs), split into the engine's chains
// (`sweep_chains`: neighbouring points, each started from the point before, the chains
// `ullt sweep` runs, so the numbers are its numbers to the bit); each chain and model one
// worker.js, a few at a time, with progress and time left from the cost model; the rows of
// the table as they arrive; the CSV and the share-link part of a sweep.
//
// A sweep spec: { parameter: "collective_deg", range: "0:12:1", models: ["usll", "ll", "bemt"] }.
// What may vary and the models are the engine's catalog (catalog.js).

import { catalog, modelKeysFor, sweepInputs } from "./catalog.js";
import { timeLeft } from "./eta.js";
import { csvColumn } from "./export.js";

/** What may vary (the engine's catalog: src/case/sweep.rs), with labels for people: [{ id, short, label }]. */
export function sweepParameters() {
  return sweepInputs().map((p) => ({ id: p.name, short: p.short, label: p.label, unit: p.unit }));
}

/** The models a sweep may run: those of the catalog that run on rotors. */
export function sweepModels() {
  return modelKeysFor("rotor");
}

/** The quantities of a sweep row, each with the formula shown beside it (and its SI unit, `unit`, where it has one: units.js shows it). */
export const SWEEP_QUANTITIES = [
  { id: "thrust_n", short: "T", label: "mean thrust T (N)", unit: "N", get: (m) => m.mean_last_rev.thrust_n },
  { id: "power_w", short: "P", label: "mean power P (W)", unit: "W", get: (m) => m.mean_last_rev.power_w },
  { id: "ct", short: "C_T", label: "C_T = T/(ρπR²(ΩR)²)", get: (m) => m.coefficients.ct },
  { id: "cp", short: "C_P", label: "C_P = P/(ρπR²(ΩR)³)", get: (m) => m.coefficients.cp },
  { id: "ct_over_solidity", short: "C_T/σ", label: "C_T/σ", get: (m) => m.coefficients.ct_over_solidity },
  { id: "figure_of_merit", short: "FM", label: "FM = C_T^1.5/(√2 C_P) (hover)", get: (m) => m.coefficients.figure_of_merit },
  { id: "advance_ratio_j", short: "J", label: "J = V/(nD)", get: (m) => m.coefficients.advance_ratio_j },
  { id: "ct_propeller", short: "C_T (propeller)", label: "propeller C_T = T/(ρn²D⁴)", get: (m) => m.coefficients.ct_propeller },
  { id: "cp_propeller", short: "C_P (propeller)", label: "propeller C_P = P/(ρn³D⁵)", get: (m) => m.coefficients.cp_propeller },
  { id: "efficiency", short: "η", label: "η = J C_T/C_P (axial flight)", get: (m) => m.coefficients.efficiency },
  { id: "h_amplitude", short: "thrust harmonic amplitude", label: "thrust harmonic amplitude (N)", unit: "N", get: (m) => m.harmonics?.[0]?.thrust_amplitude_n },
  { id: "h_phase", short: "thrust harmonic phase", label: "thrust harmonic phase (deg)", get: (m) => m.harmonics?.[0]?.thrust_phase_deg },
];

/** The default plots of a sweep of `parameter` in `caseObj`: [{x, y}] by quantity id ("value" = the parameter). */
export function defaultPlots(parameter, caseObj) {
  if (/per_rev|amplitude/.test(parameter)) return [{ x: "value", y: "h_amplitude" }, { x: "value", y: "h_phase" }, { x: "value", y: "ct" }];
  if (parameter === "j" || parameter === "axial_speed_m_s") return [{ x: "value", y: "ct_propeller" }, { x: "value", y: "cp_propeller" }, { x: "value", y: "efficiency" }];
  const hover = Number(caseObj?.operation?.axial_speed_m_s) === 0;
  return [{ x: "value", y: "ct" }, hover ? { x: "ct", y: "figure_of_merit" } : { x: "value", y: "efficiency" }, { x: "value", y: "cp" }];
}

/** The number a sweep row gives for quantity `id` ("value": the parameter's value). */
export function quantity(row, id) {
  if (id === "value") return row.value;
  const q = SWEEP_QUANTITIES.find((x) => x.id === id);
  const v = q ? q.get(row.result) : undefined;
  return typeof v === "number" && Number.isFinite(v) ? v : null;
}

/**
 * A planned sweep's cost on this page, in the form cost-gate.js reads a run's: its chains'
 * cost-model seconds run `sweepConcurrency()` at a time (the page's slowdown on each), the
 * memory of that many of the dearest at once; `bounded` when the points may stop at
 * convergence.
 * @returns {{pageSeconds: number, nativeSeconds: number, memoryBytes: number, bounded: boolean, runs: number, points: number}}
 */
export function sweepEstimate(planned, caseObj) {
  // The workers run the engine's chains (each chain's points one after another).
  const lanes = Math.max(1, Math.min(sweepConcurrency(), (planned.chains ?? planned.jobs).length));
  const slowdown = catalog().costs.page_slowdown;
  const longest = Math.max(0, ...(planned.chains ? planned.chains.map((c) => c.points.reduce((a, j) => a + j.seconds, 0)) : planned.jobs.map((j) => j.seconds)));
  const memory = Math.max(0, ...planned.jobs.map((j) => j.memoryBytes ?? 0));
  return {
    pageSeconds: slowdown * Math.max(longest, planned.seconds / lanes),
    nativeSeconds: planned.seconds,
    memoryBytes: lanes * memory,
    bounded: caseObj?.solver?.convergence_tolerance != null,
    runs: planned.jobs.length,
    points: planned.values.length,
  };
}

/** A sweep row's run did not converge (the engine's `convergence.converged`; a result without the block counts as converged). */
export function notConverged(row) {
  return row?.result?.convergence?.converged === false;
}

/** Worker runs going on at once: the cores the browser reports, 2 to 4. */
export function sweepConcurrency() {
  return Math.max(2, Math.min(4, Number(globalThis.navigator?.hardwareConcurrency) || 2));
}

/**
 * The sweep's table as CSV: `#` lines with the formulas (the engine's `definitions`), then one
 * row per point and model (the columns of `ullt sweep --csv`, in SI; in another unit system
 * the dimensional columns are in its units, named so: `thrust_lbf`, `axial_speed_ft_s`).
 * `unit`: the SI unit of the input varied (catalog), "" for none.
 */
export function sweepCsv(spec, rows, unit = "") {
  const defs = rows.find((r) => r.result?.coefficients?.definitions)?.result.coefficients.definitions ?? {};
  const lines = Object.keys(defs).sort().map((k) => `# ${k} = ${defs[k]}`);
  const cols = [["thrust_n", "thrust", "N"], ["torque_nm", "torque", "N·m"], ["power_w", "power", "W"]].map(([key, base, si]) => ({ key, ...csvColumn(base, si) }));
  const coef = ["ct", "cq", "cp", "ct_over_solidity", "figure_of_merit", "advance_ratio_j", "ct_propeller", "cp_propeller", "efficiency", "collective_075r_deg"];
  // The input's column: its name with its unit suffix in the unit shown (`axial_speed_m_s` → `axial_speed_ft_s`).
  const suffix = { m: "_m", "m/s": "_m_s" }[unit];
  const input = suffix && spec.parameter.endsWith(suffix) ? csvColumn(spec.parameter.slice(0, -suffix.length), unit) : csvColumn(spec.parameter, null);
  const amplitude = csvColumn("h0_thrust_amplitude", "N");
  lines.push([input.name, "model", ...cols.map((c) => c.name), ...coef, "converged", "h0_per_rev", amplitude.name, "h0_thrust_phase_deg"].join(","));
  const num = (v) => (typeof v === "number" && Number.isFinite(v) ? String(v) : "");
  const sorted = [...rows].sort((a, b) => a.index - b.index || (a.model < b.model ? -1 : 1));
  for (const r of sorted) {
    const m = r.result;
    const h = m.harmonics?.[0];
    lines.push([num(input.value(r.value)), r.model, ...cols.map((c) => num(c.value(m.mean_last_rev[c.key]))), ...coef.map((c) => num(m.coefficients[c])), String(!!m.convergence?.converged), num(h?.per_rev), num(amplitude.value(h?.thrust_amplitude_n)), num(h?.thrust_phase_deg)].join(","));
  }
  return lines.join("\n") + "\n";
}

/** The share-link part of a sweep: `sweep=PARAM=RANGE&sweep_models=a,b`. */
export function sweepHashPart(spec) {
  const p = new URLSearchParams();
  p.set("sweep", `${spec.parameter}=${spec.range}`);
  p.set("sweep_models", spec.models.join(","));
  return p.toString();
}

/** The sweep spec in a location hash, or null when it has none. */
export function sweepSpecFromHash(hash) {
  const p = new URLSearchParams(String(hash).replace(/^#/, ""));
  const s = p.get("sweep");
  if (!s || !s.includes("=")) return null;
  const at = s.indexOf("=");
  const models = (p.get("sweep_models") ?? "").split(",").filter((m) => sweepModels().includes(m));
  return { parameter: s.slice(0, at), range: s.slice(at + 1), models };
}

/**
 * Runs sweeps. Hooks (all optional): onStart(sweep), onRow(sweep, row), onProgress(sweep),
 * onFinish(sweep), onCancel(sweep). A row: { index, value, model, result } (result: the
 * model's result entry, as `ullt run` writes it).
 */
export class SweepRunner {
  constructor({ workerUrl, engineUrl, engine, hooks = {} }) {
    this.workerUrl = workerUrl;
    this.engineUrl = engineUrl;
    this.engine = engine;
    this.hooks = hooks;
    this.sweep = null;
  }

  get active() {
    return !!this.sweep?.active;
  }

  /**
   * The jobs of a sweep: every point's case (validated by the engine) and cost estimate.
   * @throws {Error} naming the point and field when a point is not a valid case
   */
  plan(caseObj, spec) {
    const values = Array.from(this.engine.sweep_values(spec.range));
    const base = structuredClone(caseObj);
    base.solver.models = spec.models;
    const baseJson = JSON.stringify(base);
    const jobs = [];
    values.forEach((value, index) => {
      const caseJson = this.engine.sweep_point_case(baseJson, spec.parameter, value);
      const est = JSON.parse(this.engine.estimate_json(caseJson));
      for (const model of spec.models) jobs.push({ index, value, model, caseJson, seconds: est.models[model]?.seconds ?? 0, memoryBytes: est.models[model]?.memory_bytes ?? 0, frac: 0 });
    });
    // The engine's chains, one worker per chain and model: { model, points: [job, ...] }.
    const bounds = Array.from(this.engine.sweep_chains(values.length));
    const chains = [];
    for (let c = 0; c < bounds.length; c += 2) {
      for (const model of spec.models) chains.push({ model, points: jobs.filter((j) => j.model === model && j.index >= bounds[c] && j.index < bounds[c + 1]) });
    }
    return { values, jobs, chains, seconds: jobs.reduce((a, j) => a + j.seconds, 0) };
  }

  /** Starts a sweep; `planned`: what `plan` returned for it (planned here when absent). */
  start(caseObj, spec, planned = this.plan(caseObj, spec)) {
    const { values, jobs, chains, seconds } = planned;
    const sweep = {
      spec: { ...spec }, caseObj, values, jobs, chains, seconds, estimate: sweepEstimate(planned, caseObj), rows: [], errors: [],
      active: true, t0: performance.now(), doneSeconds: 0, next: 0, running: new Map(), finished: 0,
    };
    this.sweep = sweep;
    this.hooks.onStart?.(sweep);
    for (let i = 0; i < sweepConcurrency(); i++) this.#launch(sweep);
    return sweep;
  }

  /** Stops the sweep's workers at once; the rows so far stay. */
  cancel() {
    const s = this.sweep;
    if (!s?.active) return;
    for (const w of s.running.values()) w.terminate();
    s.running.clear();
    s.active = false;
    this.hooks.onCancel?.(s);
  }

  /**
   * The work done by the cost model (the finished runs' seconds and the running ones' share
   * by their steps), and the seconds left (eta.js: the cost model's at the start, the rate
   * so far more and more as the work is done).
   */
  static progress(s) {
    const running = [...s.running.keys()].reduce((a, j) => a + j.seconds * j.frac, 0);
    const frac = s.seconds > 0 ? Math.min(1, (s.doneSeconds + running) / s.seconds) : s.finished / Math.max(1, s.jobs.length);
    const elapsed = (performance.now() - s.t0) / 1000;
    const left = timeLeft({ frac, elapsedS: elapsed, modelS: s.estimate?.pageSeconds });
    return { frac, left, finished: s.finished, running: s.running.size, total: s.jobs.length };
  }

  /** Starts the next chain's worker: its points one after another (worker.js, "chain"). */
  #launch(s) {
    if (!s.active || s.next >= s.chains.length) return;
    const chain = s.chains[s.next++];
    const w = new Worker(this.workerUrl, { type: "module" });
    // `running` maps the point going on to its worker (progress reads its seconds and frac).
    let current = chain.points[0];
    s.running.set(current, w);
    const pointDone = (job, row, error) => {
      if (!s.active || this.sweep !== s) return;
      s.running.delete(job);
      s.finished++;
      s.doneSeconds += job.seconds;
      if (row) {
        s.rows.push(row);
        this.hooks.onRow?.(s, row);
      }
      if (error) s.errors.push(`${s.spec.parameter} = ${job.value}, ${job.model}: ${error}`);
      const next = chain.points[chain.points.indexOf(job) + 1];
      if (next) {
        current = next;
        s.running.set(next, w);
      }
      this.hooks.onProgress?.(s);
      if (s.finished === s.jobs.length) {
        s.active = false;
        s.t1 = performance.now();
        this.hooks.onFinish?.(s);
      }
    };
    const chainDone = () => {
      w.terminate();
      for (const job of chain.points) {
        // A worker that died before a point's message: that point and the rest of its chain failed.
        if (s.active && this.sweep === s && !s.rows.some((r) => r.index === job.index && r.model === job.model) && !job.reported) pointDone(job, null, "the worker stopped");
      }
      if (s.active && this.sweep === s) this.#launch(s);
    };
    w.onmessage = (ev) => {
      const msg = ev.data;
      const job = chain.points[msg.k];
      if (msg.type === "progress") {
        job.frac = msg.totalSteps ? msg.stepsDone / msg.totalSteps : 0;
        if (s.active && this.sweep === s) this.hooks.onProgress?.(s);
      } else if (msg.type === "point") {
        job.reported = true;
        pointDone(job, { index: job.index, value: job.value, model: job.model, result: JSON.parse(msg.resultJson) });
      } else if (msg.type === "point-error") {
        job.reported = true;
        pointDone(job, null, msg.message);
      } else if (msg.type === "chain-done") chainDone();
    };
    w.onerror = (ev) => {
      const at = chain.points.find((j) => !j.reported);
      if (at) {
        at.reported = true;
        pointDone(at, null, ev.message || "the worker failed to start");
      }
      chainDone();
    };
    w.postMessage({ type: "chain", engineUrl: this.engineUrl, caseJsons: chain.points.map((j) => j.caseJson), model: chain.model, kind: "rotor" });
  }
}
