// The page's unit systems: SI, or US customary with lengths in feet or in inches, chosen
// once (the Units menu; kept in localStorage) and applied to every field, plot axis,
// summary cell and CSV header. The case, the result JSON and the share link stay SI: the
// engine's SI unit of each quantity comes from its catalog (`units`, catalog.js), and only
// what people read or type is converted here. No DOM.
//
// Conversion factors are exact by definition (NIST Special Publication 811, 2008 edition,
// Appendix B: 1 in = 0.0254 m, 1 ft = 0.3048 m, 1 lbf = 4.4482216152605 N (the pound-force
// of the avoirdupois pound, 0.45359237 kg, and standard gravity, 9.80665 m/s²), 1 hp (550
// ft·lbf/s) = 745.69987158227022 W, 1 kn = 1852 m / 3600 s, 1 slug = 1 lbf·s²/ft), so each
// is a rational number, kept as one (a numerator and a denominator of decimal products).
// Rounding, the page's one rule: a number typed in a unit is converted to SI once, to the
// double nearest to the exact product of the decimal typed and the exact factor (`fromTyped`:
// 3 in gives 0.0762 m, where 3 × 0.0254 in doubles gives 0.07619999999999999); a value shown
// in a unit is the SI double divided by the factor, rounded for display only, and the SI
// double stays in the case until someone types in that field. rad/s against rpm is the one
// irrational factor (30/π): typed rad/s are multiplied by the double nearest to 30/π, one
// rounding more.

/** The unit systems, in the menu's order. */
export const UNIT_SYSTEMS = [
  { id: "si", label: "SI (m, N, W, m/s)" },
  { id: "us-ft", label: "US customary (ft, lbf, hp, ft/s)" },
  { id: "us-in", label: "US customary, lengths in inches (in, lbf, hp, ft/s)" },
];

/** A factor as a rational: the product of `num` over the product of `den` (decimal strings). */
const F = (num, den = []) => ({ num, den });
const IN = "0.0254";
const FT = "0.3048";
const LBF = "4.4482216152605";

/** Every unit shown beside an SI one: its SI unit and the factor (SI value = shown value × factor). */
export const UNITS = {
  in: { si: "m", factor: F([IN]) },
  ft: { si: "m", factor: F([FT]) },
  lbf: { si: "N", factor: F([LBF]) },
  "lbf·ft": { si: "N·m", factor: F([LBF, FT]) },
  "lbf·in": { si: "N·m", factor: F([LBF, IN]) },
  hp: { si: "W", factor: F(["745.69987158227022"]) },
  "ft/s": { si: "m/s", factor: F([FT]) },
  kn: { si: "m/s", factor: F(["1852"], ["3600"]) },
  // slug/ft³ = (lbf·s²/ft)/ft³ = lbf / ft⁴ · s²
  "slug/ft³": { si: "kg/m^3", factor: F([LBF], [FT, FT, FT, FT]) },
  "ft²/s": { si: "m²/s", factor: F([FT, FT]) },
  "lbf/ft": { si: "N/m", factor: F([LBF], [FT]) },
  "lbf/in": { si: "N/m", factor: F([LBF], [IN]) },
  // torque per unit radius: N·m/m (a force, written as what it is)
  "lbf·ft/ft": { si: "N·m/m", factor: F([LBF]) },
  "lbf·in/in": { si: "N·m/m", factor: F([LBF]) },
  "deg/ft": { si: "deg/m", factor: F([], [FT]) },
  "deg/in": { si: "deg/m", factor: F([], [IN]) },
  "rad/s": { si: "rpm", irrational: 30 / Math.PI },
};

/** The unit each system shows for an SI unit (absent: shown as it is). */
const SYSTEM_UNITS = {
  si: {},
  "us-ft": { m: "ft", N: "lbf", "N·m": "lbf·ft", W: "hp", "m/s": "ft/s", "kg/m^3": "slug/ft³", "m²/s": "ft²/s", "N/m": "lbf/ft", "N·m/m": "lbf·ft/ft", "deg/m": "deg/ft" },
  "us-in": { m: "in", N: "lbf", "N·m": "lbf·in", W: "hp", "m/s": "ft/s", "kg/m^3": "slug/ft³", "m²/s": "ft²/s", "N/m": "lbf/in", "N·m/m": "lbf·in/in", "deg/m": "deg/in" },
};

/** How an SI unit is written for people (the catalog writes kg/m^3). */
const SI_TEXT = { "kg/m^3": "kg/m³" };

const STORE_KEY = "ullt.units";
let system = "si";
try {
  const saved = globalThis.localStorage?.getItem(STORE_KEY);
  if (saved && SYSTEM_UNITS[saved]) system = saved;
} catch {
  // no storage (a sandboxed frame): SI
}

/** The unit system shown now ("si", "us-ft", "us-in"). */
export function unitSystem() {
  return system;
}

/** Chooses the unit system (kept for the next visit); an unknown id is refused. */
export function setUnitSystem(id) {
  if (!SYSTEM_UNITS[id]) throw new Error(`unknown unit system '${id}'`);
  system = id;
  try {
    globalThis.localStorage?.setItem(STORE_KEY, id);
  } catch {
    // not kept
  }
}

/** The unit shown for a quantity whose SI unit is `si` ("m" → "ft"); SI itself in SI. */
export function shownUnit(si) {
  return SYSTEM_UNITS[system][si] ?? si;
}

/** A unit as people read it ("kg/m^3" → "kg/m³"). */
export function unitText(u) {
  return SI_TEXT[u] ?? u;
}

/** The text of the unit shown for `si` ("ft", "kg/m³"). */
export function shownUnitText(si) {
  return unitText(shownUnit(si));
}

// ---------- exact arithmetic: decimals as BigInt rationals ----------

/** A decimal string ("-1.5e3", ".25") as { p, q } BigInts, value p / q; null when not a number. */
function decimal(text) {
  const m = /^([+-]?)(\d*)\.?(\d*)(?:[eE]([+-]?\d+))?$/.exec(String(text).trim());
  if (!m || (m[2] === "" && m[3] === "")) return null;
  const e = Number(m[4] ?? 0) - m[3].length;
  if (!Number.isSafeInteger(e) || Math.abs(e) > 400) return null;
  let p = BigInt((m[2] || "0") + m[3]);
  if (m[1] === "-") p = -p;
  return e >= 0 ? { p: p * 10n ** BigInt(e), q: 1n } : { p, q: 10n ** BigInt(-e) };
}

/** The factor of a unit as { p, q }. */
function factorOf(u) {
  let p = 1n;
  let q = 1n;
  for (const d of u.factor.num) ({ p, q } = { p: p * decimal(d).p, q: q * decimal(d).q });
  for (const d of u.factor.den) ({ p, q } = { p: p * decimal(d).q, q: q * decimal(d).p });
  return { p, q };
}

/** Digits kept when a quotient does not end (enough that rounding them once is rounding the exact value). */
const DIGITS = 120;

/**
 * The double nearest to p / q (q > 0): the quotient to DIGITS significant digits and a
 * sticky last digit for a remainder, read by Number(), which rounds correctly.
 */
export function nearestDouble(p, q) {
  if (p === 0n) return 0;
  const neg = p < 0n;
  const a = neg ? -p : p;
  const k = DIGITS - (a.toString().length - q.toString().length);
  const num = k >= 0 ? a * 10n ** BigInt(k) : a;
  const den = k >= 0 ? q : q * 10n ** BigInt(-k);
  const t = num / den;
  const sticky = num % den !== 0n;
  const v = Number(`${t}${sticky ? "1" : ""}e${-k - (sticky ? 1 : 0)}`);
  return neg ? -v : v;
}

/** A unit's factor as a double (display only). */
function factorDouble(u) {
  if (u.irrational) return u.irrational;
  if (u.double === undefined) {
    const { p, q } = factorOf(u);
    u.double = nearestDouble(p, q);
  }
  return u.double;
}

/**
 * The SI value of a number typed as `text` in unit `unit` (an id of UNITS, or an SI unit:
 * then the number as typed): the double nearest to the exact product; null when the text is
 * not a number.
 */
export function fromTyped(text, unit) {
  const t = String(text).trim();
  if (!/^[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?$/.test(t)) return null;
  const v = Number(t);
  if (!Number.isFinite(v)) return null;
  const u = UNITS[unit];
  if (!u) return v;
  if (u.irrational) return v * u.irrational;
  const d = decimal(t);
  if (!d) return v * factorDouble(u); // an exponent past ±400: as doubles
  if (d.p === 0n) return v; // keeps -0
  const f = factorOf(u);
  return nearestDouble(d.p * f.p, d.q * f.q);
}

/** An SI value in unit `unit` (display only: v / factor in doubles); SI units give v itself. */
export function toUnit(v, unit) {
  const u = UNITS[unit];
  return u && typeof v === "number" ? v / factorDouble(u) : v;
}

/** An SI value of SI unit `si` in the unit shown now. */
export function shownValue(v, si) {
  return toUnit(v, shownUnit(si));
}

/** The SI value of a value in the unit shown for `si` (doubles: for what people read, never a case's). */
export function siOfShown(v, si) {
  const u = UNITS[shownUnit(si)];
  return u && typeof v === "number" ? v * factorDouble(u) : v;
}

/** The units a field of SI unit `si` may be typed in: the system's, then the others people use (kn, rad/s). */
export function unitChoices(si) {
  const own = shownUnit(si);
  if (si === "m/s") return [own, "kn"];
  if (si === "rpm") return ["rpm", "rad/s"];
  return [own];
}

/** `label (unit)` for an SI unit's quantity in the system shown ("thrust T (lbf)"). */
export function withUnit(label, si) {
  return `${label} (${shownUnitText(si)})`;
}

/** A CSV column's unit suffix: "N·m" → "nm", "lbf·ft" → "lbf_ft", "ft/s" → "ft_s", "slug/ft³" → "slug_ft3". */
export function columnUnit(u) {
  const fixed = { "N·m/m": "nm_per_m", "lbf·ft/ft": "lbf_ft_per_ft", "lbf·in/in": "lbf_in_per_in", "N·m": "nm", "m²/s": "m2_s", "ft²/s": "ft2_s", "kg/m^3": "kg_m3", "slug/ft³": "slug_ft3", "N/m": "n_per_m", "lbf/ft": "lbf_per_ft", "lbf/in": "lbf_per_in" };
  return fixed[u] ?? u.replace(/·/g, "_").replace(/\//g, "_").toLowerCase();
}
