// The form's controls, one entry per field kind (select, bool, table, models, text,
// number, int), and the small helpers the form shares: paths in a case object, the number
// shown in a field against the exact number kept, the engine's error texts. Uses the DOM
// and the engine's catalog (model labels); no page state.
//
// A field kind is { make(item, id, onChange) → the control, set(input, value, f) → shows
// a case value, get(input, item, f, base) → { present, value } | { present: false } |
// { error }, event: the DOM event that means "edited" (null: the kind listens itself) }.

import { modelLabel, models as catalogModels } from "./catalog.js";
import { fromTyped, shownUnit, toUnit, unitText } from "./units.js";

const NUMBER_RE = /^[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?$/;

/** Parses a decimal number typed by a person; `null` when it is not one. */
export function parseNumber(text) {
  const t = text.trim();
  if (!NUMBER_RE.test(t)) return null;
  const v = Number(t);
  return Number.isFinite(v) ? v : null;
}

/** Normalizes a field path: `motion.pitch[0].per_rev` → `motion.pitch.0.per_rev`. */
export function normalizePath(path) {
  return String(path).replace(/\[(\d+)\]/g, ".$1").replace(/^\./, "");
}

export function getPath(obj, path) {
  let o = obj;
  for (const k of path.split(".")) {
    if (o == null || typeof o !== "object") return undefined;
    o = o[k];
  }
  return o;
}

export function setPath(obj, path, value) {
  const keys = path.split(".");
  let o = obj;
  for (const k of keys.slice(0, -1)) {
    if (o[k] == null || typeof o[k] !== "object") o[k] = {};
    o = o[k];
  }
  o[keys[keys.length - 1]] = value;
}

export function deletePath(obj, path) {
  const keys = path.split(".");
  let o = obj;
  for (const k of keys.slice(0, -1)) {
    if (o == null || typeof o !== "object") return;
    o = o[k];
  }
  if (o && typeof o === "object") delete o[keys[keys.length - 1]];
}

export function el(tag, attrs = {}, children = []) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (v === undefined || v === null || v === false) continue;
    if (k === "text") e.textContent = v;
    else if (k === "className") e.className = v;
    else e.setAttribute(k, v === true ? "" : v);
  }
  for (const c of children) if (c) e.append(c);
  return e;
}

/** An engine error as one line naming its field once: `rotor.radius_m = -2: must be in [0.01, 50] m`. */
export function errorText(e) {
  const msg = String(e.message ?? "");
  if (!e.field || msg.startsWith(e.field)) return msg;
  return e.value ? `${e.field} = ${e.value}: ${msg}` : `${e.field}: ${msg}`;
}

/** An engine error shown at its own field: the field name dropped, the value kept. */
export function fieldMessage(e) {
  const msg = String(e.message ?? "");
  const prefix = e.value ? `${e.field} = ${e.value}: ` : `${e.field}: `;
  if (e.field && msg.startsWith(prefix)) return e.value ? `${msg.slice(prefix.length)} (is ${e.value})` : msg.slice(prefix.length);
  return e.value && !msg.includes(e.value) ? `${msg} (is ${e.value})` : msg;
}

export const idFor = (path) => "f-" + path.replace(/[^A-Za-z0-9_]/g, "-");

/** A loaded number as shown in a field: 6 significant digits (what a person types), or the shortest exact text when that is as short. */
export function displayNumber(v) {
  const exact = String(v);
  const rounded = String(Number(v.toPrecision(6)));
  return rounded.length < exact.length ? rounded : exact;
}

/**
 * Shows the loaded number `v` (SI) in `input`, rounded (displayNumber), in `unit` when one
 * is given (an id of units.js: "ft", "kn"), remembering the exact SI value: `readNumber`
 * gives it back as long as the text is what was shown.
 */
export function showNumber(input, v, unit = null, si = null) {
  const text = typeof v === "number" ? displayNumber(unit ? toUnit(v, unit) : v) : "";
  input.value = text;
  input.dataset.shown = text;
  input.dataset.exact = typeof v === "number" ? String(v) : "";
  const converted = unit && si && unit !== si;
  input.title = typeof v === "number" && (converted || text !== String(v)) ? `exact value kept in the case: ${v}${converted ? ` ${unitText(si)}` : ""}` : "";
}

/**
 * The number in `input` (SI): the exact loaded value while its rounded text is untouched,
 * else what was typed, in `unit` when one is given, converted once (units.js `fromTyped`);
 * null when not a number.
 */
export function readNumber(input, unit = null) {
  if (input.dataset.exact && input.value === input.dataset.shown) return Number(input.dataset.exact);
  return unit ? fromTyped(input.value, unit) : parseNumber(input.value);
}

/** The unit a column of SI unit `si` is shown in (null for a number without a unit). */
function columnShown(si) {
  return si ? shownUnit(si) : null;
}

/**
 * A number converted to another unit, as the form shows it: the same 6 significant digits
 * as a loaded value (`displayNumber`: 17.7028 kn, not 17.7028399568 kn); the exact value in
 * the case's unit stays in the field.
 */
export function formatConverted(v) {
  return displayNumber(v);
}

/**
 * The table of a `table` field: rows of `item.columns` (2 or 3) numbers, one row a line,
 * each column in the unit shown for its SI unit (`item.si`); the rows shown are given back
 * exactly while the text is what was shown (`f.tableShown`).
 */
function readTable(input, item, f) {
  if (f?.tableShown !== undefined && input.value === f.tableShown) return { present: true, value: structuredClone(f.tableExact) };
  const n = item.columns ?? 2;
  const shape = item.shape ?? (n === 3 ? "r/R, c/R, β" : "r, value");
  const lines = input.value.split("\n").map((l) => l.trim()).filter((l) => l !== "");
  if (lines.length === 0) return item.optional ? { present: false } : { error: `enter at least two rows: ${shape}` };
  const rows = [];
  for (const [i, l] of lines.entries()) {
    const parts = l.split(/[\s,;]+/).filter(Boolean).map((t, j) => {
      const u = columnShown(item.si?.[j]);
      return u ? fromTyped(t, u) : parseNumber(t);
    });
    if (parts.length !== n || parts.some((p) => p === null)) return { error: `line ${i + 1}: expected ${n === 3 ? "three" : "two"} numbers "${shape}"` };
    rows.push(parts);
  }
  return { present: true, value: rows };
}

/** A number typed in a field (number or int): its exact value in the case's unit is `f.exact`. */
function readNumberField(input, item, f) {
  if (input.value.trim() === "") return item.optional ? { present: false } : { error: "required" };
  if (typeof f.exact !== "number") return { error: item.kind === "int" ? "enter a whole number" : "enter a number" };
  if (item.kind === "int" && !Number.isInteger(f.exact)) return { error: "enter a whole number" };
  return { present: true, value: f.exact };
}

const NUMBER_KIND = {
  make: (item, id) => el("input", { type: "text", id, inputmode: "decimal", placeholder: item.placeholder, spellcheck: "false" }),
  set: (input, v, f) => {
    f.exact = typeof v === "number" ? v : undefined;
    if (f.unitSelect) f.unitSelect.value = f.choices[0]; // the unit system's own unit
    showNumber(input, v, f.unitId?.(), f.si);
  },
  get: readNumberField,
  event: null, // the form follows the typed number itself (units, derived hints)
};

/** The field kinds: how each makes its control, shows a value and reads it back. */
export const FIELD_KINDS = {
  select: {
    make: (item, id) => {
      const input = el("select", { id });
      for (const [v, t] of item.options) input.append(el("option", { value: v, text: t }));
      return input;
    },
    set: (input, v) => { input.value = v === undefined || v === null ? "" : String(v); },
    // `item.json`: the options' values are JSON (true/false), not strings.
    get: (input, item) => (input.value === "" && item.optional ? { present: false } : { present: true, value: item.json ? JSON.parse(input.value) : input.value }),
    event: "change",
  },
  bool: {
    make: (item, id) => el("input", { type: "checkbox", id }),
    set: (input, v) => { input.checked = !!v; },
    get: (input) => ({ present: true, value: input.checked }),
    event: "change",
  },
  table: {
    // A three-column table keeps each row on one line (it scrolls sideways rather than wrap).
    make: (item, id) => el("textarea", { id, rows: item.rows ?? (item.columns === 3 ? 8 : 4), wrap: item.columns === 3 || item.wide ? "off" : undefined, placeholder: item.placeholder ?? "one pair per line: r, value", spellcheck: "false" }),
    set: (input, v, f) => {
      const converted = (f?.item.si ?? []).some((u) => u && shownUnit(u) !== u);
      const cellText = (x, j) => (converted && f.item.si[j] ? displayNumber(toUnit(x, shownUnit(f.item.si[j]))) : String(x));
      input.value = Array.isArray(v) ? v.map((p) => p.map(cellText).join(", ")).join("\n") : "";
      // Rows shown in another unit are rounded: the exact SI rows are kept while the text is untouched.
      if (f) {
        f.tableShown = converted && Array.isArray(v) ? input.value : undefined;
        f.tableExact = converted && Array.isArray(v) ? structuredClone(v) : undefined;
      }
    },
    get: readTable,
    event: "input",
  },
  models: {
    // One checkbox per model of the catalog that runs on this kind of case.
    make: (item, id, onChange) => {
      const input = el("span", { id, className: "models" });
      for (const m of item.models) {
        const cb = el("input", { type: "checkbox", value: m, id: `${id}-${m}` });
        cb.addEventListener("change", onChange);
        const title = catalogModels().find((x) => x.key === m)?.description;
        input.append(el("label", { title }, [cb, document.createTextNode(" " + modelLabel(m) + " ")]));
      }
      return input;
    },
    set: (input, v) => { for (const cb of input.querySelectorAll("input")) cb.checked = Array.isArray(v) && v.includes(cb.value); },
    get: (input, item, f, base) => {
      const chosen = [...input.querySelectorAll("input")].filter((cb) => cb.checked).map((cb) => cb.value);
      const before = getPath(base ?? {}, item.path);
      const same = Array.isArray(before) && before.length === chosen.length && chosen.every((m) => before.includes(m));
      if (chosen.length === 0) return { error: "choose at least one model" };
      return { present: true, value: same ? before.slice() : chosen };
    },
    event: null, // each checkbox listens
  },
  text: {
    make: (item, id) => el("input", { type: "text", id, placeholder: item.placeholder, spellcheck: "false" }),
    set: (input, v) => { input.value = v ?? ""; },
    get: (input, item) => {
      const t = input.value;
      if (t.trim() === "") return item.optional ? { present: false } : { error: "required" };
      return { present: true, value: item.optional ? t.trim() : t };
    },
    event: "input",
  },
  number: NUMBER_KIND,
  int: NUMBER_KIND,
};
