// The page's plots of a run: their axes per case kind, the histories against revolutions (redrawn at most every REDRAW_MS while running) with each model's analysis window shaded, and the spanwise curves at the end; uses plots.js and the run objects of run-controller.js.
import { LinePlot } from "./plots.js";
import { modelLabel } from "./catalog.js";
import { formatQuantity } from "./numbers.js";
import { shownUnitText, shownValue, unitSystem, withUnit } from "./units.js";

/** A rotor's history plots run in revolutions, ψ / 360° (the results keep ψ in degrees). */
const REV_LABEL = "revolutions (ψ / 360°)";
/** The spanwise plots' legend rules (numbers.js). */
const SPAN = { xKind: "position", yKind: "circulation" };
/** A rotor's azimuths (deg) as the history plots' x: revolutions. */
const toRevolutions = (azimuthDeg) => Float64Array.from(azimuthDeg ?? [], (a) => a / 360);
/** SI values of unit `si` in the unit shown (units.js); the same array in SI. */
export const shown = (values, si) => (unitSystem() === "si" || !values ? values : Array.from(values, (v) => shownValue(v, si)));

/**
 * Titles, axis labels (in the unit system shown: units.js), legend rules and PNG file names
 * of the plots, for a case kind; `quantity` the result's key of a spanwise plot's values
 * (what a measured column of that name is drawn on).
 */
export function plotSpecs(kind) {
  if (kind === "wing") {
    return {
      a: { title: "Lift vs time", xLabel: "time (s)", yLabel: withUnit("lift L", "N"), file: "lift-vs-time", xKind: "time", yKind: "load" },
      b: { title: "Lift coefficient vs time", xLabel: "time (s)", yLabel: "CL", file: "cl-vs-time", xKind: "time", yKind: "coefficient" },
      spanA: { title: "Circulation along the span", xLabel: withUnit("y", "m"), yLabel: withUnit("Γ", "m²/s"), file: "circulation-vs-y", quantity: "circulation_m2_s", ...SPAN },
      spanB: { title: "Sectional lift along the span", xLabel: withUnit("y", "m"), yLabel: withUnit("lift", "N/m"), file: "lift-vs-y", quantity: "lift_n_per_m", ...SPAN },
      spanC: null,
      spanD: null,
    };
  }
  return {
    a: { title: "Thrust vs revolutions", xLabel: REV_LABEL, yLabel: withUnit("thrust T", "N"), file: "thrust-vs-revolutions", xKind: "revolution", yKind: "load" },
    b: { title: "Torque vs revolutions", xLabel: REV_LABEL, yLabel: withUnit("torque Q", "N·m"), file: "torque-vs-revolutions", xKind: "revolution", yKind: "load" },
    spanA: { title: "Circulation vs r/R (mean over the last revolution)", xLabel: "r/R", yLabel: withUnit("Γ", "m²/s"), file: "circulation-vs-r", quantity: "circulation_m2_s", ...SPAN },
    spanB: { title: "Sectional lift vs r/R (mean over the last revolution)", xLabel: "r/R", yLabel: withUnit("lift", "N/m"), file: "lift-vs-r", quantity: "lift_n_per_m", ...SPAN },
    spanC: { title: "Induced angle vs r/R (mean over the last revolution)", xLabel: "r/R", yLabel: "induced angle ε (deg, + down)", file: "induced-angle-vs-r", quantity: "induced_angle_deg", ...SPAN },
    spanD: { title: "Induced inflow vs r/R (mean over the last revolution)", xLabel: "r/R", yLabel: `induced inflow v (${shownUnitText("m/s")}, + down)`, file: "induced-inflow-vs-r", quantity: "induced_inflow_m_s", ...SPAN },
  };
}

/** The SI unit of each spanwise quantity the plots draw (result keys). */
const SPAN_UNITS = { circulation_m2_s: "m²/s", lift_n_per_m: "N/m", induced_angle_deg: "deg", induced_inflow_m_s: "m/s" };

/**
 * The shaded ranges of the history plots (their x: revolutions, or a wing's time): each
 * finished model's analysis window, the samples its summary means are taken over (a rotor's
 * last `window_revolutions` revolutions up to its own last azimuth, so a model that stopped
 * early at convergence has its window where it stopped; a wing's last quarter of its time).
 * Models with the same window share one band: [{ x0, x1, models: [key, ...], revolutions }],
 * in the run's model order.
 */
export function analysisBands(run) {
  const bands = [];
  for (const m of run.models) {
    const r = run.results[m];
    let x0, x1, revolutions = null;
    if (run.kind === "rotor") {
      const n = r?.azimuth_deg?.length ?? 0;
      if (!n) continue;
      revolutions = r.convergence?.window_revolutions ?? 1;
      x1 = r.azimuth_deg[n - 1] / 360;
      x0 = x1 - revolutions;
      if (x0 < -1e-9) continue; // not one whole window yet: the engine gives no means over one
    } else {
      const n = r?.time_s?.length ?? 0;
      if (!n) continue;
      x1 = r.time_s[n - 1];
      x0 = x1 - (x1 - r.time_s[0]) / 4;
    }
    const same = bands.find((b) => b.x0 === x0 && b.x1 === x1);
    if (same) same.models.push(m);
    else bands.push({ x0, x1, models: [m], revolutions });
  }
  return bands;
}

/**
 * What the shading says, for people: "Shaded: the last revolution (the summary's means)",
 * or where each model's window is when they differ ("USLL, LL rev 6–7; BEMT rev 2–3").
 */
export function bandNote(kind, bands) {
  if (!bands.length) return "";
  const what = kind === "wing" ? "the last quarter of the run" : bands.some((b) => b.revolutions > 1) ? "each model's analysis window (whole periods of the motion)" : "the last revolution";
  const head = `Shaded: ${what}, where the summary's means are taken`;
  if (bands.length === 1) return `${head}.`;
  const range = (b) => (kind === "wing" ? `t ${formatQuantity(b.x0, "time")}–${formatQuantity(b.x1, "time")} s` : `rev ${formatQuantity(b.x0, "revolution")}–${formatQuantity(b.x1, "revolution")}`);
  return `${head}; each model's own (its colour on top): ${bands.map((b) => `${b.models.map(modelLabel).join(", ")} ${range(b)}`).join("; ")}.`;
}

/** Points (x, y) sorted by x, as a plot's data takes them. */
export function sortedPoints(x, y) {
  const pts = x.map((v, i) => [v, y[i]]).sort((a, b) => a[0] - b[0]);
  return [pts.map((p) => p[0]), pts.map((p) => p[1])];
}

// Partial histories are redrawn at most every REDRAW_MS: each redraw rasterizes two
// canvases, CPU time the workers could use on a small machine.
const REDRAW_MS = 250;

export class RunPlots {
  /** @param {{a: HTMLElement, b: HTMLElement, spanA: HTMLElement, spanB: HTMLElement}} hosts */
  constructor(hosts) {
    this.plots = Object.fromEntries(Object.entries(hosts).map(([k, el]) => [k, new LinePlot(el)]));
    this.redrawPending = false;
    this.lastRedraw = 0;
  }

  /** Empty plots with the axes of a case kind, one series per model (and per pinned model, and per measured set on its plot). */
  configure(kind, models) {
    const specs = plotSpecs(kind);
    this.kind = kind;
    const all = [...models, ...this.#pinnedKeys(kind)];
    for (const [k, p] of Object.entries(this.plots)) {
      // A plot a kind does not have (a wing's induced angle and inflow) is hidden.
      p.card.hidden = !specs[k];
      const measured = kind === "rotor" && specs[k]?.quantity ? (this.measured ?? []).filter((s) => s.abscissa === "r_over_radius" && s.columns.some(([q]) => q === specs[k].quantity)).map((s) => s.key) : [];
      if (specs[k]) p.configure(specs[k], [...all, ...measured]);
    }
  }

  /** The measured sets to draw (measured.js: `{ key: "meas:…", label, abscissa, x, columns }`). */
  setMeasured(sets) {
    this.measured = sets;
  }

  /** Keeps `run`'s case and results (copied) as dashed curves on every plot until `unpin`. */
  pin(run) {
    // Its models in the run's order (results arrive in the order the models finish).
    const models = run.models.filter((m) => m in run.results);
    this.pinned = { kind: run.kind, models, caseObj: structuredClone(run.caseObj), results: structuredClone(run.results), status: structuredClone(run.status) };
  }

  unpin() {
    this.pinned = null;
  }

  #pinnedKeys(kind) {
    return this.pinned && this.pinned.kind === kind ? this.pinned.models.map((m) => `pin:${m}`) : [];
  }

  /** The pinned run's results under their "pin:" keys (same kind only). */
  #pinnedResults(kind) {
    if (!this.pinned || this.pinned.kind !== kind) return [];
    return this.pinned.models.map((m) => [`pin:${m}`, this.pinned.results[m]]);
  }

  /** Redraws the histories of `run` soon (throttled), if `stillLive()` holds then. */
  scheduleHistories(run, stillLive) {
    if (this.redrawPending) return;
    this.redrawPending = true;
    const wait = Math.max(0, this.lastRedraw + REDRAW_MS - performance.now());
    setTimeout(() => requestAnimationFrame(() => {
      this.redrawPending = false;
      this.lastRedraw = performance.now();
      if (stillLive()) this.drawHistories(run);
    }), wait);
  }

  /** Thrust/torque (or lift/CL) histories: the results where in, else the partial histories; each finished model's analysis window shaded. */
  drawHistories(run) {
    const data = { a: {}, b: {} };
    const put = (m, src) => {
      const x = run.kind === "rotor" ? toRevolutions(src.azimuth_deg) : src.time_s;
      data.a[m] = [x, shown(run.kind === "rotor" ? src.thrust_n : src.lift_n, "N")];
      data.b[m] = [x, run.kind === "rotor" ? shown(src.torque_nm, "N·m") : src.cl];
    };
    for (const [m, r] of this.#pinnedResults(run.kind)) put(m, r);
    for (const m of run.models) put(m, run.results[m] ?? run.hist[m]);
    const bands = analysisBands(run);
    this.plots.a.setData(data.a, bands);
    this.plots.b.setData(data.b, bands);
    const note = bandNote(run.kind, bands);
    this.plots.a.setNote(note);
    this.plots.b.setNote(note);
  }

  /**
   * Along the blade (span), from the results: a rotor's means over the last revolution
   * against r/R (circulation, lift, induced angle and inflow; the last step before a full
   * revolution has run), a wing's last step against y; with the pinned run's curves.
   */
  drawSpan(run) {
    const d = { spanA: {}, spanB: {}, spanC: {}, spanD: {} };
    // `spanView`: "mean" (the last revolution's mean) or the index of a kept azimuth.
    const k = this.spanView === undefined || this.spanView === "mean" ? null : Number(this.spanView);
    let psi = null;
    for (const [m, r] of [...this.#pinnedResults(run.kind), ...Object.entries(run.results)]) {
      if (run.kind === "rotor") {
        const mean = r.span_mean_last_rev;
        const at = k === null ? null : mean?.at_azimuth?.[k];
        if (at) psi = at.azimuth_deg;
        const s = at ? { ...at, r_over_radius: mean.r_over_radius } : mean;
        const radius = run.caseObj?.rotor?.radius_m ?? 1;
        const x = s ? s.r_over_radius : (r.r_m ?? []).map((v) => v / radius);
        if (!x.length) continue;
        d.spanA[m] = [x, shown(s ? s.circulation_m2_s : r.circulation_m2_s, "m²/s")];
        d.spanB[m] = [x, shown(s ? s.lift_n_per_m : r.lift_n_per_m, "N/m")];
        if (s) {
          d.spanC[m] = [x, s.induced_angle_deg];
          d.spanD[m] = [x, shown(s.induced_inflow_m_s, "m/s")];
        } else if (r.induced_angle_deg) d.spanC[m] = [x, r.induced_angle_deg];
      } else {
        if (!r.y_m) continue;
        const y = shown(r.y_m, "m");
        d.spanA[m] = [y, shown(r.circulation_m2_s, "m²/s")];
        d.spanB[m] = [y, shown(r.lift_n_per_m, "N/m")];
      }
    }
    // Measured points (measured.js): markers on the plot of their quantity, against r/R.
    if (run.kind === "rotor") {
      const specs = plotSpecs("rotor");
      for (const set of this.measured ?? []) {
        if (set.abscissa !== "r_over_radius") continue;
        for (const [q, values] of set.columns) {
          const key = Object.keys(specs).find((k) => specs[k]?.quantity === q);
          if (key) d[key][set.key] = sortedPoints(set.x, shown(values, SPAN_UNITS[q]));
        }
      }
    }
    if (run.kind === "rotor") {
      const specs = plotSpecs("rotor");
      const where = psi === null ? "(mean over the last revolution)" : `(blade 1 at ψ = ${formatQuantity(psi, "azimuth")}°, last revolution)`;
      for (const key of ["spanA", "spanB", "spanC", "spanD"]) this.plots[key].titleEl.textContent = specs[key].title.replace("(mean over the last revolution)", where);
    }
    for (const [key, data] of Object.entries(d)) if (!this.plots[key].card.hidden) this.plots[key].setData(data);
  }

  /** The azimuths (deg) a run's results keep spanwise loads at (the first rotor model's). */
  static spanAzimuths(run) {
    if (run?.kind !== "rotor") return [];
    const r = Object.values(run.results).find((x) => x.span_mean_last_rev?.at_azimuth?.length);
    return r ? r.span_mean_last_rev.at_azimuth.map((a) => a.azimuth_deg) : [];
  }
}
