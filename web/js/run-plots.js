// The page's four plots of a run: their axes per case kind, the histories (redrawn at most every REDRAW_MS while running) and the spanwise curves at the end; uses plots.js and the run objects of run-controller.js.
import { LinePlot } from "./plots.js";

/** Titles, axis labels and PNG file names of the four plots, for a case kind. */
export function plotSpecs(kind) {
  if (kind === "wing") {
    return {
      a: { title: "Lift vs time", xLabel: "time (s)", yLabel: "lift L (N)", file: "lift-vs-time" },
      b: { title: "Lift coefficient vs time", xLabel: "time (s)", yLabel: "CL", file: "cl-vs-time" },
      spanA: { title: "Circulation along the span", xLabel: "y (m)", yLabel: "Γ (m²/s)", file: "circulation-vs-y" },
      spanB: { title: "Sectional lift along the span", xLabel: "y (m)", yLabel: "lift (N/m)", file: "lift-vs-y" },
    };
  }
  return {
    a: { title: "Thrust vs azimuth", xLabel: "azimuth ψ (deg)", yLabel: "thrust T (N)", file: "thrust-vs-azimuth" },
    b: { title: "Torque vs azimuth", xLabel: "azimuth ψ (deg)", yLabel: "torque Q (N·m)", file: "torque-vs-azimuth" },
    spanA: { title: "Circulation vs radius (last step)", xLabel: "r (m)", yLabel: "Γ (m²/s)", file: "circulation-vs-r" },
    spanB: { title: "Sectional lift vs radius (last step)", xLabel: "r (m)", yLabel: "lift (N/m)", file: "lift-vs-r" },
  };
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

  /** Empty plots with the axes of a case kind, one series per model. */
  configure(kind, models) {
    const specs = plotSpecs(kind);
    for (const [k, p] of Object.entries(this.plots)) p.configure(specs[k], models);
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

  /** Thrust/torque (or lift/CL) histories: the results where in, else the partial histories. */
  drawHistories(run) {
    const data = { a: {}, b: {} };
    let band = null;
    for (const m of run.models) {
      const r = run.results[m];
      if (run.kind === "rotor") {
        const src = r ?? run.hist[m];
        data.a[m] = [src.azimuth_deg, src.thrust_n];
        data.b[m] = [src.azimuth_deg, src.torque_nm];
        if (r && r.azimuth_deg.length) {
          const end = r.azimuth_deg[r.azimuth_deg.length - 1];
          if (end >= 360 - 1e-9) band = [end - 360, end];
        }
      } else {
        const src = r ?? run.hist[m];
        data.a[m] = [src.time_s, src.lift_n];
        data.b[m] = [src.time_s, src.cl];
        if (r && r.time_s.length) {
          const t1 = r.time_s[r.time_s.length - 1];
          band = [t1 - (t1 - r.time_s[0]) / 4, t1];
        }
      }
    }
    this.plots.a.setData(data.a, band);
    this.plots.b.setData(data.b, band);
  }

  /** Circulation and sectional lift along the blade (span), from the results. */
  drawSpan(run) {
    const a = {};
    const b = {};
    for (const [m, r] of Object.entries(run.results)) {
      const x = run.kind === "rotor" ? r.r_m : r.y_m;
      if (!x) continue;
      a[m] = [x, r.circulation_m2_s];
      b[m] = [x, r.lift_n_per_m];
    }
    this.plots.spanA.setData(a);
    this.plots.spanB.setData(b);
  }
}
