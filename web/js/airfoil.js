// What a rotor case's section airfoil (`rotor.airfoil`, src/case/schema/airfoil.rs) uses,
// in words: where its lift and its drag come from, the drag table named by its source when
// it is one the engine's catalog knows (`drag_tables`: the presets' tables), a shipped
// polar by its description. The airfoil group of the form shows it, so the drag fields
// at 0 never read as "no drag" when a table or a polar gives it. No DOM.

import { displayNumber } from "./form-fields.js";

/** True when two tables of numbers hold the same rows (the same doubles). */
function sameRows(a, b) {
  return Array.isArray(a) && Array.isArray(b) && a.length === b.length &&
    a.every((r, i) => r.length === b[i].length && r.every((v, j) => v === b[i][j]));
}

/** The catalog's entry of a drag table (`{ description, rows }`), or undefined when the table is the case's own. */
export function knownDragTable(rows, dragTables = []) {
  return dragTables.find((t) => sameRows(t.rows, rows));
}

/** `cd0 + cd1 α + cd2 α²` as written with the case's numbers: "0.0087 − 0.0216 α + 0.4 α²". */
function polynomialText(a) {
  const terms = [[a.cd0 ?? 0, ""], [a.cd1_per_rad ?? 0, " α"], [a.cd2_per_rad2 ?? 0, " α²"]].filter(([v]) => v !== 0);
  return terms.map(([v, s], i) => {
    const text = displayNumber(Math.abs(v)) + s;
    if (i === 0) return (v < 0 ? "−" : "") + text;
    return (v < 0 ? " − " : " + ") + text;
  }).join("");
}

/** The drag in a few words, for the polar menu's "none" option: "drag table of 14 points", "drag polynomial", "no drag". */
export function dragShort(a) {
  if (!a) return "";
  if (a.polar_name || a.polar_alpha_deg_cl_cd || a.polars_by_reynolds) return "the polar's drag";
  if (Array.isArray(a.drag_table_cl_cd)) return `drag table of ${a.drag_table_cl_cd.length} points`;
  return polynomialText(a) ? "drag polynomial" : "no profile drag";
}

/**
 * What the airfoil uses: `{ lift, drag }`, one line each.
 * @param {object} a the case's `rotor.airfoil`
 * @param {{ dragTables?: {description: string, rows: number[][]}[], polars?: {name: string, description: string}[] }} known
 *   the catalog's drag tables and the engine's shipped polars
 */
export function airfoilUses(a, { dragTables = [], polars = [] } = {}) {
  if (!a) return { lift: "", drag: "" };
  const slope = typeof a.lift_slope_per_rad === "number" ? `${displayNumber(a.lift_slope_per_rad)} /rad` : "?";
  const shipped = a.polar_name ? polars.find((p) => p.name === a.polar_name) : null;
  const polar = a.polar_name
    ? `the shipped polar${shipped?.polars ? " set" : ""} ${a.polar_name}${shipped?.description ? ` (${shipped.description})` : ""}${shipped?.polars ? ", each section at its Reynolds number" : ""}`
    : Array.isArray(a.polars_by_reynolds)
      ? `the case's ${a.polars_by_reynolds.length} polars by Reynolds number, each section at its own`
    : Array.isArray(a.polar_alpha_deg_cl_cd)
      ? `the case's polar table of ${a.polar_alpha_deg_cl_cd.length} (α, c_l, c_d) rows, α ${displayNumber(a.polar_alpha_deg_cl_cd[0][0])}…${displayNumber(a.polar_alpha_deg_cl_cd[a.polar_alpha_deg_cl_cd.length - 1][0])}°`
      : null;
  if (polar) {
    return {
      lift: `lift: ${polar}, stall included, from its own zero-lift angle; the unsteady theory's slope ${slope}, scaled by the polar's secant`,
      drag: "drag: the polar's c_d",
    };
  }
  const camber = a.mean_line
    ? `the zero-lift angle of the mean line ${a.mean_line}`
    : (a.zero_lift_angle_deg ?? 0) !== 0
      ? `α_L0 = ${displayNumber(a.zero_lift_angle_deg)}°`
      : "α_L0 = 0 (symmetric)";
  const lift = `lift: linear, ${slope} from ${camber} (no stall)`;
  let drag;
  if (Array.isArray(a.drag_table_cl_cd)) {
    const rows = a.drag_table_cl_cd;
    const known = knownDragTable(rows, dragTables);
    const range = rows.length ? `, c_l ${displayNumber(rows[0][0])}…${displayNumber(rows[rows.length - 1][0])}` : "";
    drag = `drag: table of ${rows.length} (c_l, c_d) points${range}, ${known ? known.description : "the case's own (not a table the engine ships)"}`;
  } else {
    const p = polynomialText(a);
    drag = p ? `drag: cd0 + cd1 α + cd2 α² = ${p} (α in rad)` : "drag: none (cd0 = cd1 = cd2 = 0: no profile drag)";
  }
  return { lift, drag };
}
