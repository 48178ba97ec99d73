// The sweep panel: what to vary and its range, the models, Run/Cancel, the curves drawn as
// the points arrive (uPlot, one series per model), Save PNG, the CSV and a share link that
// reproduces the sweep; uses the DOM, sweep.js, plots.js, catalog.js and share.js. Its
// inputs and models come from the engine's catalog, so they are built in `ready`.
//
// A sweep is priced before it starts (the cost model through sweep.js `sweepEstimate`,
// shown beside Run sweep) and asks first by Run's rule (cost-gate.js); a sweep link waits
// above a link's budget. Points whose run did not converge are drawn hollow, listed under
// the plots and counted when the sweep is done.
import { $, showMessage, hideMessage } from "./dom.js";
import { LinePlot } from "./plots.js";
import { modelLabel } from "./catalog.js";
import { confirmQuestion, estimateLine, linkWaitReason } from "./cost-gate.js";
import { fmtEta } from "./run-controller.js";
import { encodeCaseHash } from "./share.js";
import { download, safeName } from "./export.js";
import { SWEEP_QUANTITIES, SweepRunner, defaultPlots, notConverged, quantity, sweepCsv, sweepEstimate, sweepHashPart, sweepModels, sweepParameters } from "./sweep.js";
import { sweepPoints } from "./measured.js";
import { fromTyped, shownUnit, shownUnitText, shownValue, unitSystem } from "./units.js";

// Units (units.js): the varied input's range is typed in the unit shown and sent to the
// engine (and the sweep link) as the list of its SI values, each converted once; the
// curves and the CSV are in the units shown. Measured sets (measured.js, `this.measured`)
// are drawn as markers on the plots of their quantities.

/** A sweep quantity's or input's label in the unit shown: "(N)" → "(lbf)". */
function labelIn(label, si) {
  return si && shownUnit(si) !== si ? label.replace(`(${si})`, `(${shownUnitText(si)})`) : label;
}

/** SI values of unit `si` in the unit shown. */
const shownAll = (values, si) => (si && unitSystem() !== "si" ? values.map((v) => shownValue(v, si)) : values);

/**
 * Start, stop and step a parameter's range opens with: the engine's default range for the
 * case (`sweep_default_range`, driver::sweep::default_range: J past the windmill point for
 * a propeller, 0-12 deg of collective in hover), or 0:1:0.1 where it has none (a case the
 * engine does not accept yet).
 */
function defaultRange(engine, parameter, caseObj) {
  try {
    return engine.sweep_default_range(JSON.stringify(caseObj), parameter).split(":");
  } catch {
    return ["0", "1", "0.1"];
  }
}

export class SweepPanel {
  /**
   * @param {object} o
   * @param {object} o.state the page state (engine, form)
   * @param {() => object|null} o.validCase the form's case when valid (else null, with the errors shown)
   * @param {URL} o.workerUrl worker.js
   * @param {string} o.engineUrl the engine's JS glue
   */
  constructor({ state, validCase, workerUrl, engineUrl }) {
    this.state = state;
    this.validCase = validCase;
    this.workerUrl = workerUrl;
    this.engineUrl = engineUrl;
    this.runner = null;
    this.models = [];
    this.parameters = [];
    this.plots = ["a", "b", "c"].map((k) => new LinePlot($(`#sweep-plot-${k}`)));
    this.axes = ["a", "b", "c"].map((k) => ({ x: $(`#sweep-plot-${k} .sweep-x`), y: $(`#sweep-plot-${k} .sweep-y`) }));
    $("#sweep-param").addEventListener("change", () => {
      this.#resetRange();
      this.redraw();
    });
    for (const id of ["#sweep-start", "#sweep-stop", "#sweep-step", "#sweep-models"]) $(id).addEventListener("input", () => this.scheduleEstimate());
    for (const [i, a] of this.axes.entries()) {
      a.x.append(new Option("the varied input", "value"), ...SWEEP_QUANTITIES.map((q) => new Option(labelIn(q.label, q.unit), q.id)));
      a.y.append(...SWEEP_QUANTITIES.map((q) => new Option(labelIn(q.label, q.unit), q.id)));
      a.x.addEventListener("change", () => this.#configure(i));
      a.y.addEventListener("change", () => this.#configure(i));
    }
    $("#sweep-run-btn").addEventListener("click", () => this.runFromForm());
    $("#sweep-cancel-btn").addEventListener("click", () => this.cancel());
    $("#sweep-csv-btn").addEventListener("click", () => this.exportCsv());
    $("#sweep-link-btn").addEventListener("click", () => this.copyLink());
  }

  /** The engine is loaded: the inputs and models of its catalog, the runner, the buttons. */
  ready(engine) {
    this.parameters = sweepParameters();
    this.models = sweepModels();
    $("#sweep-param").replaceChildren(...this.parameters.map((p) => new Option(p.label, p.id)));
    $("#sweep-models").replaceChildren(...this.models.map((m) => {
      const cb = document.createElement("input");
      Object.assign(cb, { type: "checkbox", value: m, id: `sweep-model-${m}`, checked: true });
      const label = document.createElement("label");
      label.append(cb, ` ${modelLabel(m)} `);
      return label;
    }));
    this.runner = new SweepRunner({
      workerUrl: this.workerUrl, engineUrl: this.engineUrl, engine,
      hooks: {
        onRow: (s) => this.#draw(s),
        onProgress: (s) => this.#status(s),
        onFinish: (s) => this.#finish(s),
        onCancel: (s) => this.#finish(s, "cancelled"),
      },
    });
    $("#sweep-run-btn").disabled = false;
    $("#sweep-link-btn").disabled = false;
    this.redraw();
  }

  /** Prices the sweep the controls describe a moment after the last change (the form's too). */
  scheduleEstimate() {
    clearTimeout(this.estimateTimer);
    this.estimateTimer = setTimeout(() => this.showEstimate(), 150);
  }

  /** The sweep's estimate beside Run sweep (empty while the case or the range is not valid). */
  showEstimate() {
    clearTimeout(this.estimateTimer);
    const el = $("#sweep-estimate");
    const caseObj = this.state.caseValid ? this.state.form?.readCase().caseObj : null;
    const spec = this.spec();
    if (!this.runner || !caseObj || caseObj.kind !== "rotor" || spec.models.length === 0) {
      el.textContent = "";
      return null;
    }
    try {
      const est = sweepEstimate(this.runner.plan(caseObj, spec), caseObj);
      el.textContent = `${est.runs} runs · ${estimateLine(est)}`;
      return est;
    } catch (e) {
      el.textContent = `range: ${e?.message ?? e}`;
      return null;
    }
  }

  /** A new case was loaded: its kind decides whether sweeps apply; ranges follow its values. */
  caseLoaded(caseObj) {
    const rotor = caseObj?.kind === "rotor";
    $("#sweep-panel").hidden = !rotor;
    if (!rotor) return;
    for (const m of this.models) $(`#sweep-model-${m}`).checked = (caseObj.solver?.models ?? this.models).includes(m);
    this.#resetRange(caseObj);
    this.scheduleEstimate();
  }

  #resetRange(caseObj = this.state.form?.readCase().caseObj) {
    const p = $("#sweep-param").value;
    const [a, b, h] = defaultRange(this.runner?.engine, p, caseObj ?? {});
    $("#sweep-start").value = a;
    $("#sweep-stop").value = b;
    $("#sweep-step").value = h;
    this.#setPlots(defaultPlots(p, caseObj));
    // Empty curves with their axes until a sweep runs (a finished sweep keeps its curves).
    if (!this.sweep) for (let i = 0; i < this.plots.length; i++) this.#configure(i);
    this.scheduleEstimate();
  }

  #setPlots(specs) {
    specs.forEach((sp, i) => {
      this.axes[i].x.value = sp.x;
      this.axes[i].y.value = sp.y;
    });
  }

  /** The SI unit of the input varied now (the engine's catalog; "" for J). */
  paramUnit(id = $("#sweep-param").value) {
    return this.parameters.find((p) => p.id === id)?.unit ?? "";
  }

  /** Everything drawn again in the units shown and with the measured sets (the unit system or the sets changed). */
  redraw() {
    for (const a of this.axes) {
      for (const o of [...a.x.options, ...a.y.options]) {
        const q = SWEEP_QUANTITIES.find((x) => x.id === o.value);
        if (q) o.text = labelIn(q.label, q.unit);
      }
    }
    const u = this.paramUnit();
    $("#sweep-unit").textContent = u ? shownUnitText(u) : "";
    for (let i = 0; i < this.plots.length; i++) this.#configure(i);
  }

  /** The measured points on plot `i` (measured.js `sweepPoints`): [{ key, x, y }]. */
  #measuredOn(i) {
    const { x, y } = this.axes[i];
    const parameter = this.sweep?.spec.parameter ?? $("#sweep-param").value;
    return (this.measured?.() ?? []).map((set) => ({ key: set.key, pts: sweepPoints(set, x.value, y.value, parameter) })).filter((m) => m.pts);
  }

  /** The spec the controls describe (a range typed in another unit than the SI one: the list of its SI values). */
  spec() {
    let range = `${$("#sweep-start").value.trim()}:${$("#sweep-stop").value.trim()}:${$("#sweep-step").value.trim()}`;
    const u = this.paramUnit();
    if (u && shownUnit(u) !== u && this.state.engine) {
      try {
        range = Array.from(this.state.engine.sweep_values(range), (v) => String(fromTyped(String(v), shownUnit(u)))).join(",");
      } catch {
        // the engine says what is wrong with the range when the sweep is planned
      }
    }
    const models = this.models.filter((m) => $(`#sweep-model-${m}`).checked);
    return { parameter: $("#sweep-param").value, range, models };
  }

  /** Sets the controls from a spec (a share link). */
  setSpec(spec, caseObj) {
    $("#sweep-param").value = spec.parameter;
    const parts = spec.range.split(":");
    if (parts.length === 3) [$("#sweep-start").value, $("#sweep-stop").value, $("#sweep-step").value] = parts;
    for (const m of this.models) $(`#sweep-model-${m}`).checked = spec.models.includes(m);
    this.#setPlots(defaultPlots(spec.parameter, caseObj));
  }

  runFromForm() {
    const caseObj = this.validCase();
    if (!caseObj) {
      showMessage("The case has values to fix (marked in the form); a sweep runs a valid case only.");
      return;
    }
    this.start(caseObj, this.spec());
  }

  /**
   * Starts a sweep of `caseObj`; a bad range or point is refused with the reason. A costly
   * sweep asks first (Run's rule, cost-gate.js); from a link, it waits above a link's budget.
   */
  start(caseObj, spec, { fromLink = false } = {}) {
    if (!this.runner) return false;
    if (spec.models.length === 0) {
      showMessage("Choose at least one model for the sweep.");
      return false;
    }
    let planned;
    try {
      planned = this.runner.plan(caseObj, spec);
    } catch (e) {
      showMessage(`Cannot run the sweep: ${e?.message ?? e}`);
      return false;
    }
    const est = sweepEstimate(planned, caseObj);
    if (fromLink) {
      const why = linkWaitReason(est);
      if (why) {
        $("#sweep-status").textContent = `The link's sweep is set but not started: ${why}. Press Run sweep to start it.`;
        return false;
      }
    } else {
      const question = confirmQuestion(est);
      if (question && !window.confirm(question)) return false;
    }
    if (this.runner.active) this.runner.cancel();
    const sweep = this.runner.start(caseObj, spec, planned);
    hideMessage();
    this.sweep = sweep;
    this.onStart?.(sweep); // the page's hook (its curves are no longer out of date)
    document.body.dataset.sweepState = "running";
    $("#sweep-cancel-btn").disabled = false;
    $("#sweep-csv-btn").disabled = true;
    $("#sweep-converged-note").hidden = true;
    for (let i = 0; i < this.plots.length; i++) this.#configure(i);
    this.#status(sweep);
    // The time left counts down between the runs' messages too.
    clearInterval(this.ticker);
    this.ticker = setInterval(() => (sweep.active && this.sweep === sweep ? this.#status(sweep) : clearInterval(this.ticker)), 1000);
    return true;
  }

  cancel() {
    this.runner?.cancel();
  }

  #configure(i) {
    const s = this.sweep;
    const { x, y } = this.axes[i];
    const param = this.parameters.find((p) => p.id === (s?.spec.parameter ?? $("#sweep-param").value));
    const qx = SWEEP_QUANTITIES.find((q) => q.id === x.value);
    const qy = SWEEP_QUANTITIES.find((q) => q.id === y.value);
    const xl = x.value === "value" ? labelIn(param?.label ?? "value", param?.unit) : labelIn(qx.label, qx.unit);
    const yl = labelIn(qy.label, qy.unit);
    const title = `${qy.short} vs ${x.value === "value" ? (param?.short ?? param?.id) : qx.short}`;
    const models = s?.spec.models ?? this.models;
    // A model's points that did not converge: a series of hollow markers over its curve ("nc:usll").
    const hollow = s ? models.filter((m) => s.rows.some((r) => r.model === m && notConverged(r))).map((m) => `nc:${m}`) : [];
    const measured = this.#measuredOn(i);
    this.plots[i].caseName = s ? `${s.caseObj.name}, sweep of ${s.spec.parameter}` : null;
    this.plots[i].configure({ title, xLabel: xl, yLabel: yl, file: `sweep-${y.value}-vs-${x.value}`, empty: "Run a sweep to draw this curve.", points: true }, [...models, ...hollow, ...measured.map((m) => m.key)]);
    if (s) this.#drawPlot(i, s);
    else if (measured.length) this.plots[i].setData(Object.fromEntries(measured.map((m) => [m.key, m.pts])));
  }

  #drawPlot(i, s) {
    const { x, y } = this.axes[i];
    const hollowNeeded = s.spec.models.filter((m) => s.rows.some((r) => r.model === m && notConverged(r))).map((m) => `nc:${m}`);
    if (hollowNeeded.some((k) => !this.plots[i].models.includes(k))) return this.#configure(i);
    const byModel = {};
    const measured = this.#measuredOn(i);
    if (measured.some((m) => !this.plots[i].models.includes(m.key))) return this.#configure(i);
    const unitOf = (id) => (id === "value" ? this.paramUnit(s.spec.parameter) : SWEEP_QUANTITIES.find((q) => q.id === id)?.unit);
    const points = (rows) => {
      const pts = rows.map((r) => [quantity(r, x.value), quantity(r, y.value)]).filter(([a, b]) => a !== null && b !== null);
      pts.sort((p, q) => p[0] - q[0]);
      return [shownAll(pts.map((p) => p[0]), unitOf(x.value)), shownAll(pts.map((p) => p[1]), unitOf(y.value))];
    };
    for (const m of measured) byModel[m.key] = m.pts;
    for (const m of s.spec.models) {
      const rows = s.rows.filter((r) => r.model === m);
      byModel[m] = points(rows);
      if (hollowNeeded.includes(`nc:${m}`)) byModel[`nc:${m}`] = points(rows.filter(notConverged));
    }
    this.plots[i].setData(byModel);
    this.plots[i].card.dataset.hollow = hollowNeeded.map((k) => `${k.slice(3)}:${byModel[k][0].join("/")}`).join(" ");
  }

  #draw(s) {
    for (let i = 0; i < this.plots.length; i++) this.#drawPlot(i, s);
  }

  #status(s) {
    if (!s.active) return;
    const p = SweepRunner.progress(s);
    const left = Number.isFinite(p.left) ? `, about ${fmtEta(Math.max(1, p.left))} left` : "";
    const running = p.running ? `, ${p.running} running` : "";
    $("#sweep-status").textContent = `${s.values.length} points × ${s.spec.models.length} models: ${p.finished}/${p.total} runs done${running} (${(100 * p.frac).toFixed(0)}% of the work by the cost model${left})`;
    $("#sweep-status").dataset.leftS = Number.isFinite(p.left) ? String(p.left) : "";
  }

  /** "θ = 0, 1 (USLL); θ = 0 (LL)": the points that did not converge, by model. */
  #notConvergedText(s) {
    const param = this.parameters.find((p) => p.id === s.spec.parameter);
    return s.spec.models
      .map((m) => [m, s.rows.filter((r) => r.model === m && notConverged(r)).map((r) => r.value).sort((a, b) => a - b)])
      .filter(([, v]) => v.length)
      .map(([m, v]) => `${param?.short ?? s.spec.parameter} = ${v.join(", ")} (${modelLabel(m)})`)
      .join("; ");
  }

  #finish(s, why) {
    clearInterval(this.ticker);
    $("#sweep-cancel-btn").disabled = true;
    $("#sweep-csv-btn").disabled = s.rows.length === 0;
    const wall = ((performance.now() - s.t0) / 1000).toFixed(2);
    const errors = s.errors.length ? ` ${s.errors.length} run(s) stopped: ${s.errors.join("; ")}` : "";
    const nc = s.rows.filter(notConverged).length;
    const ncText = nc ? ` ${nc} of ${s.rows.length} did not converge (hollow markers): ${this.#notConvergedText(s)}.` : " Every run converged.";
    $("#sweep-status").textContent = why === "cancelled"
      ? `Cancelled after ${s.finished}/${s.jobs.length} runs.${nc ? ` ${nc} did not converge (hollow markers).` : ""}`
      : `Sweep done: ${s.jobs.length} runs in ${wall} s.${ncText}${errors}`;
    $("#sweep-status").dataset.notConverged = String(nc);
    const note = $("#sweep-converged-note");
    note.hidden = nc === 0;
    note.textContent = nc ? `Hollow markers: runs that did not converge within the revolutions allowed (the engine's convergence test); their means are of a wake still changing. ${this.#notConvergedText(s)}.` : "";
    document.body.dataset.sweepState = why === "cancelled" ? "cancelled" : "done";
  }

  exportCsv() {
    const s = this.sweep;
    if (!s?.rows.length) return;
    download(`${safeName(s.caseObj.name)}-sweep-${safeName(s.spec.parameter)}.csv`, sweepCsv(s.spec, s.rows, this.paramUnit(s.spec.parameter)), "text/csv");
  }

  /** A link to the page that loads the case and runs this sweep. */
  async link() {
    const caseObj = this.validCase();
    if (!caseObj) return null;
    const hash = `${await encodeCaseHash(caseObj)}&${sweepHashPart(this.spec())}`;
    return `${location.origin}${location.pathname}${location.search}#${hash}`;
  }

  async copyLink() {
    const url = await this.link();
    if (!url) {
      showMessage("The case has values to fix (marked in the form); a link is made of a valid case only.");
      return;
    }
    history.replaceState(null, "", url.slice(url.indexOf("#")));
    $("#share-box").hidden = false;
    $("#share-url").value = url;
    $("#share-url").select();
    try {
      await navigator.clipboard.writeText(url);
      $("#share-status").textContent = "Sweep link copied to the clipboard.";
    } catch {
      $("#share-status").textContent = "Copy the sweep link from the box (the clipboard was not available).";
    }
  }
}
