// How the page shows a number to people: one rule per kind of quantity, applied by one
// function (`formatQuantity`), so a row of the summary, a legend, a hint and a note show the
// same quantity the same way. The exact double is never changed: exports and share links
// write every digit (CSV the shortest text that reads back to the same double, String(x);
// a float32 as the shortest text that reads back to the same float32, `shortestFloat32`).
// The unit system (units.js) is applied here too: `formatQuantity(v, kind, si)` shows an SI
// value `v` of unit `si` in the unit chosen, by the same rule. No DOM.

import { shownValue } from "./units.js";

/**
 * Significant figures by kind of quantity (`sig`), or a fixed resolution (`decimals`) for
 * angles, whose 0.01° means the same at 5° and at 175°.
 */
export const QUANTITY_RULES = {
  load: { sig: 4 }, // thrust, torque, power, lift, a harmonic's amplitude: N, N·m, W, kW
  coefficient: { sig: 4 }, // C_T, C_Q, C_P, C_T/σ, propeller C_T and C_P, C_L
  ratio: { sig: 3 }, // figure of merit, efficiency η, advance ratio J, tip Mach number
  angle: { decimals: 2 }, // deg: collective, phase
  azimuth: { decimals: 1 }, // deg: where in the revolution a sample is (a step of the azimuth grid)
  revolution: { sig: 4, trim: true }, // the history plots' x axis (ψ / 360°): 6, 6.5, 6.972
  speed: { sig: 4 }, // m/s, rad/s
  time: { sig: 3 }, // s: compute and wall time
  percent: { sig: 2 }, // a change per revolution
  difference: { decimals: 1 }, // %: a run against its measured reference (−19.9, 4.1)
  position: { sig: 3 }, // r/R, y (m)
  circulation: { sig: 3 }, // Γ (m²/s), lift per metre, induced angle and inflow
  field: { sig: 6 }, // a value of the case as the form shows it (what a person types)
};

/**
 * `v` as text by its kind's rule: `sig` significant figures with their trailing zeros (the
 * same count for every value of the quantity: 0.6570 beside 0.6568), no exponent between
 * 1e-6 and 10^sig (12350, not 1.235e+4), "0" for zero, "–" for no number. With `si`, the
 * SI unit of `v`, the value is first converted to the unit shown for it (units.js).
 */
export function formatQuantity(v, kind, si) {
  if (typeof v !== "number" || !Number.isFinite(v)) return "–";
  if (si) v = shownValue(v, si);
  const rule = QUANTITY_RULES[kind];
  if (!rule) throw new Error(`no display rule for '${kind}'`);
  if (rule.decimals !== undefined) return v.toFixed(rule.decimals).replace(/^-(0\.?0*)$/, "$1");
  if (v === 0) return "0";
  const a = Math.abs(v);
  if (a >= 10 ** rule.sig) return String(Number(v.toPrecision(rule.sig)));
  if (a < 1e-6) return v.toExponential(rule.sig - 1);
  return rule.trim ? String(Number(v.toPrecision(rule.sig))) : v.toPrecision(rule.sig);
}

/** The shortest decimal text that reads back to the same float32 as `x` (a Float32Array's value): 0.3, not 0.30000001192092896. */
export function shortestFloat32(x) {
  if (!Number.isFinite(x) || x === 0) return String(x);
  const f = Math.fround(x);
  for (let p = 1; p <= 9; p++) {
    const t = String(Number(f.toPrecision(p)));
    if (Math.fround(Number(t)) === f) return t;
  }
  return String(f);
}
