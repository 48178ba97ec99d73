// Files the page writes: histories and spanwise means as CSV, the result as JSON, the wake
// as legacy VTK. The CSV files are in the unit system shown (units.js), each column's unit
// in its name (`usll_thrust_n`, `usll_thrust_lbf`); the JSON is the result as the engine
// writes it, SI.
// Numbers are written in full: a double as String(x), the shortest text that reads back to
// the same double (as `ullt` writes them); the wake's float32 values as the shortest text
// that reads back to the same float32 (0.3, not the double's 0.30000001192092896).

import { shortestFloat32 } from "./numbers.js";
import { columnUnit, shownUnit, shownValue, unitSystem } from "./units.js";

/** A CSV column of quantity `base` of SI unit `si`: its name with the unit shown (`thrust_n`, `thrust_lbf`) and its values' conversion. */
export function csvColumn(base, si) {
  const unit = si ? shownUnit(si) : null;
  return {
    name: unit ? `${base}_${columnUnit(unit)}` : base,
    value: (v) => (typeof v !== "number" ? (v ?? "") : unitSystem() === "si" || !si ? v : shownValue(v, si)),
  };
}

/** Offers `content` (string or Blob) as a download named `filename`. */
export function download(filename, content, type = "text/plain") {
  const blob = content instanceof Blob ? content : new Blob([content], { type });
  const url = URL.createObjectURL(blob);
  const a = document.createElement("a");
  a.href = url;
  a.download = filename;
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 10_000);
}

/** A file-name-safe version of a case name. */
export function safeName(name) {
  return String(name || "case").replace(/[^A-Za-z0-9._-]+/g, "_").slice(0, 80) || "case";
}

/**
 * The histories of every model as one CSV table, one row per step: the time and azimuth
 * columns, then `<model>_<quantity>_<unit>` for each model (the unit shown in the names).
 * @param {Record<string, object>} models model key → result object
 */
export function historiesCsv(models) {
  const keys = Object.keys(models);
  if (keys.length === 0) return "";
  const first = models[keys[0]];
  const rotor = Array.isArray(first.thrust_n);
  // [result key, column base, SI unit]
  const qty = rotor ? [["thrust_n", "thrust", "N"], ["torque_nm", "torque", "N·m"], ["power_w", "power", "W"]] : [["lift_n", "lift", "N"], ["cl", "cl", null]];
  const cols = qty.map(([key, base, si]) => ({ key, ...csvColumn(base, si) }));
  const lead = rotor ? ["time_s", "azimuth_deg"] : ["time_s"];
  const header = ["step", ...lead, ...keys.flatMap((k) => cols.map((c) => `${k}_${c.name}`))];
  const n = Math.max(...keys.map((k) => models[k].time_s.length));
  const lines = [header.join(",")];
  for (let i = 0; i < n; i++) {
    const row = [i + 1, ...lead.map((c) => first[c]?.[i] ?? "")];
    for (const k of keys) for (const c of cols) row.push(c.value(models[k][c.key]?.[i]));
    lines.push(row.join(","));
  }
  return lines.join("\n") + "\n";
}

/** The spanwise columns of a rotor's `span_mean_last_rev` and a wing's last step: [result key, column base, SI unit]. */
const SPAN_COLUMNS = [
  ["circulation_m2_s", "circulation", "m²/s"],
  ["lift_n_per_m", "lift", "N/m"],
  ["induced_angle_deg", "induced_angle_deg", null],
  ["induced_inflow_m_s", "induced_inflow", "m/s"],
  ["thrust_n_per_m", "thrust", "N/m"], // dT/dr, all blades
  ["torque_nm_per_m", "torque", "N·m/m"], // dQ/dr, all blades
];

/**
 * The spanwise results of every model as one CSV table, one row per model and section: a
 * rotor's means over the model's analysis window (the result's `span_mean_last_rev`: r/R,
 * the section's radius `r_m`, circulation, lift, induced angle and inflow, dT/dr and dQ/dr
 * of all blades), a wing's last step (`y_m`, circulation, lift); the unit shown in each
 * column's name. A model without
 * spanwise means (a run shorter than its window) is named in a `#` line.
 * @param {Record<string, object>} models model key → result object
 * @param {string} caseName the case's name, for the first line
 */
export function spanwiseCsv(models, caseName) {
  const keys = Object.keys(models);
  if (keys.length === 0) return "";
  const rotor = keys.some((k) => Array.isArray(models[k].r_m));
  const lines = [
    rotor
      ? `# case "${String(caseName).replace(/[\r\n"]+/g, " ")}": spanwise means over each model's analysis window (the result's span_mean_last_rev), one row per model and section`
      : `# case "${String(caseName).replace(/[\r\n"]+/g, " ")}": spanwise loads at the last step, one row per model and section`,
  ];
  const where = rotor ? csvColumn("r", "m") : csvColumn("y", "m");
  const cols = (rotor ? SPAN_COLUMNS : SPAN_COLUMNS.slice(0, 2)).map(([key, base, si]) => ({ key, ...csvColumn(base, si) }));
  lines.push(["model", ...(rotor ? ["r_over_radius"] : []), where.name, ...cols.map((c) => c.name)].join(","));
  for (const k of keys) {
    const r = models[k];
    const s = rotor ? r.span_mean_last_rev : r;
    if (!s || !Array.isArray(s.circulation_m2_s)) {
      lines.push(`# ${k}: no spanwise means (the run ended before one analysis window)`);
      continue;
    }
    const at = rotor ? r.r_m : r.y_m;
    for (let i = 0; i < s.circulation_m2_s.length; i++) {
      const row = [k, ...(rotor ? [s.r_over_radius[i]] : []), where.value(at?.[i]), ...cols.map((c) => c.value(s[c.key]?.[i]))];
      lines.push(row.join(","));
    }
  }
  return lines.join("\n") + "\n";
}

/**
 * The wake (and bound) vortex segments as a legacy VTK POLYDATA file (ASCII), which
 * ParaView reads: each segment a two-point LINE, its circulation as CELL_DATA (float32).
 * @param {Float32Array} segments [ax, ay, az, bx, by, bz]* (m)
 * @param {Float32Array} circulation one Γ (m²/s) per segment
 * @param {string} title one line, written into the file header
 */
export function wakeVtk(segments, circulation, title) {
  const n = Math.floor(segments.length / 6);
  const out = [
    "# vtk DataFile Version 3.0",
    String(title).replace(/[\r\n]+/g, " ").slice(0, 250),
    "ASCII",
    "DATASET POLYDATA",
    `POINTS ${2 * n} float`,
  ];
  for (let i = 0; i < n; i++) {
    const o = 6 * i;
    const f = (k) => shortestFloat32(segments[o + k]);
    out.push(`${f(0)} ${f(1)} ${f(2)}`, `${f(3)} ${f(4)} ${f(5)}`);
  }
  out.push(`LINES ${n} ${3 * n}`);
  for (let i = 0; i < n; i++) out.push(`2 ${2 * i} ${2 * i + 1}`);
  out.push(`CELL_DATA ${n}`, "SCALARS circulation_m2_s float 1", "LOOKUP_TABLE default");
  for (let i = 0; i < n; i++) out.push(shortestFloat32(circulation[i] ?? 0));
  return out.join("\n") + "\n";
}
