// Line plots with uPlot: one plot = one quantity, one series per model, shaded x-ranges
// (each model's analysis window, with a strip of the models' colours on top), and Save PNG.
// Models' labels and colours come from the engine's catalog (catalog.js).
//
// A series is keyed by its model, or by a prefix and its model: "pin:usll" a pinned run's
// USLL (dashed, in a lighter tint of USLL's colour, its legend marker dashed), "nc:usll" the
// points of USLL's runs that did not converge (hollow markers, no line: a sweep's), "meas:0"
// a measured set (measured.js: dark filled markers, no line; its label `LinePlot.measuredLabel`).
import uPlot from "uplot";
import { modelColor, modelLabel } from "./catalog.js";
import { formatQuantity } from "./numbers.js";
import { download, safeName } from "./export.js";

/** Save PNG's least width in pixels (print resolution: a column of a printed page at 300 dpi is about 1800 px). */
export const PNG_MIN_WIDTH = 1800;

/** Tick labels: plain numbers, or exponent form for very large or small magnitudes. */
function tickValues(u, splits) {
  const big = Math.max(...splits.map((v) => Math.abs(v)));
  if (big >= 1e6 || (big > 0 && big < 1e-3)) return splits.map((v) => (v === 0 ? "0" : v.toExponential(1)));
  return splits.map((v) => String(Number(v.toPrecision(6))));
}

/** The last number of a series (null where it has none). */
function lastValue(ys) {
  for (let i = (ys?.length ?? 0) - 1; i >= 0; i--) if (ys[i] != null && Number.isFinite(ys[i])) return ys[i];
  return null;
}

/** Axis width from its longest tick label, so labels are never cut. */
function axisSize(u, values, axisIdx, cycleNum) {
  const axis = u.axes[axisIdx];
  if (cycleNum > 1) return axis._size;
  let size = axis.ticks.size + axis.gap;
  const longest = (values ?? []).reduce((a, v) => (String(v).length > a.length ? String(v) : a), "");
  if (longest) {
    u.ctx.font = axis.font[0];
    size += u.ctx.measureText(longest).width / (window.devicePixelRatio || 1);
  }
  return Math.ceil(size) + 4;
}

/** A colour `#rrggbb` mixed with white (`t` = 0 the colour, 1 white). */
export function tint(hex, t) {
  const n = parseInt(hex.slice(1), 16);
  const mix = (c) => Math.round(c + (255 - c) * t);
  return `rgb(${mix(n >> 16)}, ${mix((n >> 8) & 255)}, ${mix(n & 255)})`;
}

/** How much lighter a pinned run's curve is than the live one of its model. */
const PINNED_TINT = 0.5;

/** A series key's parts: { kind: "live" | "pin" | "nc" | "meas", model }. */
export function seriesKey(key) {
  const m = /^(pin|nc|meas):(.*)$/.exec(key);
  return m ? { kind: m[1], model: m[2] } : { kind: "live", model: key };
}

/** The colour of measured points: near black, apart from every model's. */
export const MEASURED_COLOR = "#1d232b";

/** A series' label, colour and dash. */
export function seriesStyle(key) {
  const { kind, model } = seriesKey(key);
  if (kind === "meas") return { label: LinePlot.measuredLabel?.(key) ?? "measured", color: MEASURED_COLOR, measured: true };
  const label = modelLabel(model);
  if (kind === "pin") return { label: `${label} (pinned)`, color: tint(modelColor(model), PINNED_TINT), dash: [6, 4] };
  if (kind === "nc") return { label: `${label} not converged`, color: modelColor(model), hollow: true };
  return { label, color: modelColor(model) };
}

/** The analysis window's shade and its edges. */
const BAND_FILL = "rgba(255, 196, 0, 0.16)";
const BAND_EDGE = "rgba(200, 150, 0, 0.45)";

export class LinePlot {
  /**
   * @param {HTMLElement} card the figure element (holds .plot-title, .plot-host, .save-png)
   */
  constructor(card) {
    this.card = card;
    this.host = card.querySelector(".plot-host");
    this.titleEl = card.querySelector(".plot-title");
    this.u = null;
    this.bands = []; // shaded ranges: [{ x0, x1, models: [key, ...] }]
    this.spec = null;
    this.models = [];
    /** The case the plot is of, for Save PNG (set by its owner; else `LinePlot.caseName()`). */
    this.caseName = null;
    card.querySelector(".save-png").addEventListener("click", () => this.savePng());
    new ResizeObserver(() => this.resize()).observe(this.host);
  }

  /**
   * Sets the axes and the models this plot shows; clears the data.
   * @param {{title: string, xLabel: string, yLabel: string, file: string, xKind?: string, yKind?: string}} spec
   *   (`xKind`, `yKind`: the legend's display rules, numbers.js; "load" when not given)
   * @param {string[]} models model keys, e.g. ["usll", "ll"]
   */
  configure(spec, models) {
    this.spec = spec;
    this.models = models.slice();
    this.titleEl.textContent = spec.title;
    this.bands = [];
    if (this.note) this.note.hidden = true;
    this.u?.destroy();
    this.u = new uPlot(this.#options(this.width(), 1), [[], ...models.map(() => [])], this.host);
    this.#styleLegend();
    this.empty?.remove();
    this.empty = document.createElement("p");
    this.empty.className = "plot-empty muted";
    this.empty.textContent = spec.empty ?? "Run the case to draw this plot.";
    this.host.append(this.empty);
  }

  /**
   * uPlot's options for this plot at `width` CSS px, every size (fonts, lines, markers,
   * axes, the plot's height) `k` times the screen's: Save PNG draws the plot again at k > 1.
   */
  #options(width, k) {
    const self = this;
    const spec = this.spec;
    const models = this.models;
    const font = `${12 * k}px system-ui, sans-serif`;
    const labelFont = `bold ${12 * k}px system-ui, sans-serif`;
    const axis = { font, labelFont, gap: 5 * k, ticks: { size: 10 * k, width: k }, grid: { width: k } };
    return {
      width,
      height: 260 * k,
      scales: { x: { time: false } },
      legend: { live: true },
      cursor: { drag: { x: true, y: false } },
      axes: [
        // uPlot's least tick spacings (50 and 30 px), scaled with the rest.
        { ...axis, label: spec.xLabel, labelSize: 22 * k, size: 40 * k, space: 50 * k, values: tickValues },
        { ...axis, label: spec.yLabel, labelSize: 22 * k, size: axisSize, space: 30 * k, values: tickValues },
      ],
      series: [
        // Off the plot, the legend gives each curve's last value ("end"), not "--".
        { label: spec.xLabel, value: (u, v, sidx, idx) => (idx == null ? "end" : formatQuantity(v, spec.xKind ?? "load")) },
        ...models.map((m) => {
          const st = seriesStyle(m);
          return {
            label: st.label,
            stroke: st.color,
            width: 1.6 * k,
            dash: st.dash?.map((x) => x * k),
            // Hollow markers and no line for points that did not converge; a sweep's curves mark their points.
            points: st.hollow ? { show: true, size: 10 * k, width: 2 * k, stroke: st.color, fill: "#fff" } : st.measured ? { show: true, size: 8 * k, width: 1.5 * k, stroke: st.color, fill: st.color } : { show: !!spec.points, size: 6 * k, fill: st.color },
            paths: st.hollow || st.measured ? () => null : undefined,
            spanGaps: true,
            value: (u, v, sidx, idx) => formatQuantity(idx == null ? lastValue(u.data[sidx]) : v, spec.yKind ?? "load"),
          };
        }),
      ],
      hooks: {
        drawAxes: [
          (u) => {
            const ctx = u.ctx;
            const left = u.bbox.left;
            const right = u.bbox.left + u.bbox.width;
            const strip = Math.max(3, Math.round(4 * k * (window.devicePixelRatio || 1)));
            for (const b of self.bands) {
              const l = Math.max(u.valToPos(b.x0, "x", true), left);
              const r = Math.min(u.valToPos(b.x1, "x", true), right);
              if (!(r > l)) continue;
              ctx.save();
              ctx.fillStyle = BAND_FILL;
              ctx.fillRect(l, u.bbox.top, r - l, u.bbox.height);
              // Its edges, so that two windows side by side stay two.
              ctx.fillStyle = BAND_EDGE;
              ctx.fillRect(l, u.bbox.top, 1, u.bbox.height);
              ctx.fillRect(r - 1, u.bbox.top, 1, u.bbox.height);
              // Whose window it is: the models' colours side by side along its top edge.
              const w = (r - l) / b.models.length;
              b.models.forEach((m, j) => {
                ctx.fillStyle = modelColor(m);
                ctx.fillRect(l + j * w, u.bbox.top, w, strip);
              });
              ctx.restore();
            }
          },
        ],
      },
    };
  }

  /** The legend's markers as the curves are drawn: dashed for a pinned run, a hollow dot for points that did not converge. */
  #styleLegend() {
    const rows = this.u.root.querySelectorAll(".u-legend .u-series");
    this.models.forEach((m, i) => {
      const row = rows[i + 1];
      const mk = row?.querySelector(".u-marker");
      if (!mk) return;
      const st = seriesStyle(m);
      row.dataset.series = m;
      if (st.dash) {
        mk.style.borderStyle = "dashed";
        mk.style.borderWidth = "2px 0 0 0";
        mk.style.background = "transparent";
        mk.style.height = "0";
        mk.style.marginTop = "6px";
      } else if (st.hollow || st.measured) {
        mk.style.borderStyle = "solid";
        mk.style.borderRadius = "50%";
        mk.style.background = st.measured ? st.color : "#fff";
      } else {
        mk.style.borderWidth = "2px 0 0 0";
        mk.style.borderStyle = "solid";
        mk.style.background = "transparent";
        mk.style.height = "0";
        mk.style.marginTop = "6px";
      }
      mk.style.borderColor = st.color;
    });
  }

  /**
   * Sets the data: for each model an [x, y] pair of equal-length arrays (x ascending).
   * Models with different x samples are aligned (gaps where one has no sample).
   * `bands`: the shaded ranges [{ x0, x1, models }] (run-plots.js `analysisBands`).
   */
  setData(byModel, bands = []) {
    if (!this.u) return;
    this.bands = bands ?? [];
    this.card.dataset.bands = this.bands.map((b) => `${b.models.join("+")}:${b.x0}:${b.x1}`).join(" ");
    const tables = this.models.map((m) => {
      const d = byModel[m];
      return d && d[0].length ? [Float64Array.from(d[0]), Float64Array.from(d[1])] : null;
    });
    const present = tables.filter(Boolean);
    if (this.empty) this.empty.hidden = present.length > 0;
    if (present.length === 0) {
      this.u.setData([[], ...this.models.map(() => [])]);
      return;
    }
    let data;
    const sameX = present.every((t) => t[0].length === present[0][0].length && t[0].every((v, i) => v === present[0][0][i]));
    if (sameX) {
      data = [present[0][0], ...tables.map((t) => (t ? t[1] : new Array(present[0][0].length).fill(null)))];
    } else {
      const joined = uPlot.join(present);
      const out = [joined[0]];
      let j = 1;
      for (const t of tables) out.push(t ? joined[j++] : new Array(joined[0].length).fill(null));
      data = out;
    }
    this.u.setData(data);
  }

  /** A line under the plot (what its shading means); empty hides it. */
  setNote(text) {
    if (!this.note) {
      this.note = document.createElement("p");
      this.note.className = "plot-note muted small";
      this.host.after(this.note);
    }
    this.note.textContent = text;
    this.note.hidden = !text;
  }

  width() {
    return Math.max(280, Math.floor(this.host.clientWidth || 480));
  }

  resize() {
    if (this.u) this.u.setSize({ width: this.width(), height: 260 });
  }

  /**
   * The plot as a PNG at print resolution: drawn again by uPlot at `k` times the screen's
   * sizes, so that it is at least `PNG_MIN_WIDTH` px wide, with the title, the case's name,
   * the axes with their units and the legend (the pinned and unconverged keys as drawn).
   * @returns {Promise<{canvas: HTMLCanvasElement, file: string}>|null}
   */
  async renderPng() {
    if (!this.u) return null;
    const dpr = window.devicePixelRatio || 1;
    const w = this.width();
    const k = Math.max(1, Math.ceil(PNG_MIN_WIDTH / (w * dpr)));
    const holder = document.createElement("div");
    holder.style.cssText = `position: fixed; left: -100000px; top: 0; width: ${w * k}px;`;
    document.body.append(holder);
    let big;
    try {
      big = new uPlot(this.#options(w * k, k), this.u.data, holder);
      await new Promise((r) => setTimeout(r, 0)); // uPlot draws in a microtask after it is made
      const src = big.ctx.canvas;
      const s = k * dpr; // pixels per CSS px of the screen plot
      const pad = 14 * s;
      const titleH = 44 * s;
      const legendH = 26 * s;
      const out = document.createElement("canvas");
      out.width = src.width + 2 * pad;
      out.height = src.height + titleH + legendH + 2 * pad;
      const ctx = out.getContext("2d");
      ctx.fillStyle = "#fff";
      ctx.fillRect(0, 0, out.width, out.height);
      ctx.fillStyle = "#1d232b";
      ctx.font = `600 ${15 * s}px system-ui, sans-serif`;
      ctx.fillText(this.spec?.title ?? "", pad, pad + 16 * s);
      const caseName = this.caseName ?? LinePlot.caseName?.() ?? "";
      ctx.fillStyle = "#5d6b78";
      ctx.font = `${12 * s}px system-ui, sans-serif`;
      ctx.fillText(`${caseName ? `case “${caseName}” · ` : ""}${this.spec?.yLabel ?? ""} against ${this.spec?.xLabel ?? ""}`, pad, pad + 36 * s);
      ctx.drawImage(src, pad, pad + titleH);
      let x = pad;
      const y = pad + titleH + src.height + 18 * s;
      ctx.font = `${13 * s}px system-ui, sans-serif`;
      for (const m of this.models) {
        const st = seriesStyle(m);
        ctx.strokeStyle = ctx.fillStyle = st.color;
        ctx.lineWidth = 2 * s;
        if (st.hollow || st.measured) {
          ctx.fillStyle = st.measured ? st.color : "#fff";
          ctx.beginPath();
          ctx.arc(x + 9 * s, y - 5 * s, 4 * s, 0, 2 * Math.PI);
          ctx.fill();
          ctx.stroke();
        } else {
          ctx.setLineDash(st.dash ? st.dash.map((d) => d * s) : []);
          ctx.beginPath();
          ctx.moveTo(x, y - 5 * s);
          ctx.lineTo(x + 18 * s, y - 5 * s);
          ctx.stroke();
          ctx.setLineDash([]);
        }
        ctx.fillStyle = "#1d232b";
        ctx.fillText(st.label, x + 24 * s, y);
        x += 24 * s + ctx.measureText(st.label).width + 16 * s;
      }
      if (this.bands.length) {
        ctx.fillStyle = "rgba(255, 196, 0, 0.35)";
        ctx.fillRect(x, y - 9 * s, 18 * s, 10 * s);
        ctx.fillStyle = "#1d232b";
        const periods = this.bands.some((b) => b.revolutions > 1);
        ctx.fillText(this.bands.length > 1 ? `each model's ${periods ? "window" : "last rev"}` : periods ? "analysis window" : "last revolution", x + 24 * s, y);
      }
      return { canvas: out, file: `${caseName ? `${safeName(caseName)}-` : ""}${this.spec?.file ?? "plot"}.png` };
    } finally {
      big?.destroy();
      holder.remove();
    }
  }

  /** Saves the plot as a PNG file (`renderPng`). */
  async savePng() {
    const r = await this.renderPng();
    if (!r) return;
    const blob = await new Promise((res) => r.canvas.toBlob(res, "image/png"));
    download(r.file, blob);
  }
}
