// Measured data on the plots: a CSV of measured points, dropped on the Measured data card or
// chosen with its button, read by the engine (`parse_measured`, src/case/measured.rs: the
// page reads nothing itself), and the measured sets the engine ships for the preset loaded
// (presets_json's `measured_data`, its data files compiled in). Each set is drawn as dark
// markers on the plots of its quantities: points against J or a collective on the sweep
// plots whose x is that input and whose y is that quantity, points against r/R on the
// spanwise plots. Uses the DOM.
//
// A set: { key: "meas:file-1", label, origin: "file" | "shipped", abscissa, x, columns:
// [[result key, values]], source, ignored }.
import { $ } from "./dom.js";

/** The points of `set` for a sweep plot of `yId` against `xId` (a sweep of `parameter`); null when the set has none there. */
export function sweepPoints(set, xId, yId, parameter) {
  const onX = (xId === "value" && parameter === set.abscissa) || (xId === "advance_ratio_j" && set.abscissa === "j");
  const col = onX && set.columns.find(([q]) => q === yId);
  if (!col) return null;
  const pts = set.x.map((v, i) => [v, col[1][i]]).sort((a, b) => a[0] - b[0]);
  return [pts.map((p) => p[0]), pts.map((p) => p[1])];
}

/** What a set holds, in words: "J: ct_propeller, cp_propeller, efficiency (17 points)". */
function contents(set) {
  const x = { j: "J", collective_deg: "collective θ", collective_075r_deg: "collective θ₀.₇₅", r_over_radius: "r/R" }[set.abscissa] ?? set.abscissa;
  return `${set.x.length} points against ${x}: ${set.columns.map(([q]) => q).join(", ")}`;
}

export class MeasuredPanel {
  /**
   * @param {{ state: object, onChange: () => void }} o the page state (engine, presets) and
   *   what to call when the sets drawn change (the page redraws its plots)
   */
  constructor({ state, onChange }) {
    this.state = state;
    this.onChange = onChange;
    this.files = []; // sets read from files
    this.shipped = []; // the preset's shipped sets, each with `shown`
    this.count = 0;
    $("#measured-file-btn").addEventListener("click", () => $("#measured-file-input").click());
    $("#measured-file-input").addEventListener("change", async (e) => {
      const file = e.target.files?.[0];
      e.target.value = "";
      if (file) this.addFile(file.name, await file.text());
    });
    const card = $("#measured-card");
    card.addEventListener("dragover", (e) => {
      e.preventDefault();
      card.classList.add("drop-target");
    });
    card.addEventListener("dragleave", () => card.classList.remove("drop-target"));
    // Taken here (the page's own drop, which loads a case file, sees it prevented: case-io.js).
    card.addEventListener("drop", async (e) => {
      e.preventDefault();
      card.classList.remove("drop-target");
      const file = e.dataTransfer?.files?.[0];
      if (file) this.addFile(file.name, await file.text());
    });
  }

  /** Every set drawn now: the shipped ones ticked, then the files'. */
  sets() {
    return [...this.shipped.filter((s) => s.shown), ...this.files];
  }

  /** A set's legend label, by its series key. */
  label(key) {
    return this.sets().find((s) => s.key === key)?.label ?? "measured";
  }

  /** Reads a file's text through the engine; a bad file is refused with the engine's line and message. */
  addFile(name, text) {
    const r = JSON.parse(this.state.engine.parse_measured(text));
    const status = $("#measured-status");
    if (!r.ok) {
      status.textContent = `${name} was not read: ${r.message}`;
      status.dataset.state = "error";
      status.dataset.line = String(r.line);
      return false;
    }
    const set = { ...r.data, key: `meas:file-${++this.count}`, origin: "file", name, label: `measured: ${name}` };
    this.files.push(set);
    status.textContent = `${name}: ${contents(set)}${set.ignored.length ? ` (columns left out: ${set.ignored.join(", ")})` : ""}.`;
    status.dataset.state = "ok";
    delete status.dataset.line;
    this.render();
    this.onChange();
    return true;
  }

  /** A case was loaded: the engine's measured sets of its preset (same name) are offered, ticked. */
  caseLoaded(caseObj) {
    const p = this.state.presets.find((x) => x.name === caseObj?.name);
    const data = p?.measured_data ?? [];
    const same = this.shipped.length === data.length && this.shipped.every((s) => s.preset === p?.name);
    if (!same) {
      this.shipped = data.map((d, i) => ({ ...d, key: `meas:${p.name}-${i}`, origin: "shipped", preset: p.name, label: `measured: ${d.source.split(",")[0]}`, shown: true }));
      this.render();
      this.onChange();
    }
  }

  render() {
    const list = $("#measured-list");
    list.replaceChildren();
    for (const s of this.shipped) {
      const cb = Object.assign(document.createElement("input"), { type: "checkbox", checked: s.shown });
      cb.dataset.key = s.key;
      cb.addEventListener("change", () => {
        s.shown = cb.checked;
        this.onChange();
      });
      const li = document.createElement("li");
      li.dataset.origin = "shipped";
      const label = document.createElement("label");
      label.append(cb, ` shipped with ${s.preset}: ${s.source} (${contents(s)})`);
      li.append(label);
      list.append(li);
    }
    for (const s of this.files) {
      const li = document.createElement("li");
      li.dataset.origin = "file";
      li.dataset.key = s.key;
      const rm = Object.assign(document.createElement("button"), { type: "button", className: "small-btn", textContent: "×", title: "remove" });
      rm.setAttribute("aria-label", `remove ${s.name}`);
      rm.addEventListener("click", () => {
        this.files = this.files.filter((x) => x !== s);
        this.render();
        this.onChange();
      });
      li.append(`${s.name}: ${contents(s)} `, rm);
      list.append(li);
    }
    $("#measured-empty").hidden = this.shipped.length + this.files.length > 0;
  }
}
