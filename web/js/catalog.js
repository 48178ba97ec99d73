// The engine's catalog on the page (src/case/catalog.rs through the wasm call
// `catalog_json`): the models (key, label, what they run on, whether they leave a wake),
// the defaults of the fields a case may leave out, the accepted range of each field, the
// inputs a sweep may vary and the presets' drag tables with their sources. The page names no model, default or limit of its own:
// the form, the plots, the sweep panel, the wake switch and the summary read them here.
// Set once at start-up (`setCatalog`), before anything is built; no DOM.
//
// The SI unit of each field and result quantity is the catalog's too (`units`): the page's
// unit systems (units.js) convert from it, so limits and defaults read in the unit shown.
//
// Conventions (the catalog's): fields by case path, a harmonic list's entries as `[]`
// (`motion.pitch[].per_rev`); a default or limit with `scale` is a multiple of that field.

import { shownUnit, toUnit, unitText } from "./units.js";

/** Model colours, by the model's place in the catalog (the engine's order). */
export const PALETTE = ["#d1495b", "#2e86ab", "#3b8b3b", "#7b4fa3", "#e09f3e", "#5c6b73", "#a4508b", "#2a9d8f"];

let current = null;

/** Keeps the engine's catalog (the parsed `catalog_json()`). */
export function setCatalog(c) {
  current = c;
}

/** The shapes a rotor's prescribed wake may take: [{ name, label, description }], the engine's order. */
export function wakeShapes() {
  return catalog().wake_shapes;
}

/** The `[value, label]` pairs a field of named values may take (`solver.core_model`, …), the engine's order. */
export function choicesOf(path) {
  return catalog().choices[path] ?? [];
}

/** The catalog; throws when the engine has not given it yet. */
export function catalog() {
  if (!current) throw new Error("the engine's catalog is not loaded");
  return current;
}

/** Every model, in the engine's order: [{ key, label, description, runs_on, wake }]. */
export function models() {
  return catalog().models;
}

/** The models that run on a case of `kind` ("rotor" or "wing"). */
export function modelsFor(kind) {
  return models().filter((m) => m.runs_on.includes(kind));
}

/** The keys of the models that run on `kind`. */
export function modelKeysFor(kind) {
  return modelsFor(kind).map((m) => m.key);
}

/** A model's label ("USLL"); an unknown key is shown as it is. */
export function modelLabel(key) {
  return current?.models.find((m) => m.key === key)?.label ?? key;
}

/** A model's colour: the palette entry of its place in the catalog. */
export function modelColor(key) {
  const i = current?.models.findIndex((m) => m.key === key) ?? -1;
  return i < 0 ? "#444" : PALETTE[i % PALETTE.length];
}

/** The catalog's field key of a path: `motion.pitch.0.per_rev` or `motion.pitch[0].per_rev` → `motion.pitch[].per_rev`. */
export function fieldKey(path) {
  return String(path).replace(/\[\d+\]/g, "[]").replace(/\.(\d+)(?=\.|$)/g, "[]");
}

/** The engine's default of a field of a `kind` case: { value, scale?, unit? } or undefined. */
export function defaultOf(kind, path) {
  return catalog()[kind]?.defaults[fieldKey(path)];
}

/** The accepted range of a field: { min, max, min_open, max_open, unit, integer, scale? } or undefined. */
export function limitOf(kind, path) {
  return catalog()[kind]?.limits[fieldKey(path)];
}

/** The inputs a sweep may vary: [{ name, field, short, label }]. */
export function sweepInputs() {
  return catalog().sweep;
}

/** The SI units of a field (one per column of a table), the engine's (`units.fields`); undefined for a number without one. */
export function fieldUnits(path) {
  return current?.units?.fields[fieldKey(path)];
}

/** The SI unit of a result's number or list by its key (`thrust_n` → "N"), the engine's (`units.results`). */
export function resultUnit(key) {
  return current?.units?.results[key];
}

/** A number of the catalog as a person reads it (6 significant digits, ∞ for the largest double). */
export function catalogNumber(v) {
  if (v === Number.MAX_VALUE) return "∞";
  if (typeof v !== "number") return String(v);
  if (v !== 0 && Math.abs(v) < 1e-3) return v.toExponential(4).replace(/\.?0+e/, "e");
  return String(Number(v.toPrecision(6)));
}

/**
 * The placeholder text of a default: "0.25", "0.75 R", "every 5°", "vatistas"; a number of
 * a field of SI unit `si` in the unit shown (units.js).
 */
export function defaultText(d, si) {
  if (!d) return undefined;
  const plain = si && !d.scale && !d.unit && typeof d.value === "number";
  const v = typeof d.value === "number" ? catalogNumber(plain ? toUnit(d.value, shownUnit(si)) : d.value) : String(d.value);
  if (d.unit === "deg") return `every ${v}°`;
  if (d.scale === "rotor.radius_m") return `${v} R`;
  if (d.scale) return `${v} × ${d.scale}`;
  return v;
}

/** A range as text: "[0.01, 50] m", "(0, 24] /rev", "an integer in [3, 200]", "[0, 0.9) R"; in the unit shown (units.js). */
export function limitText(l) {
  if (!l) return "";
  const shown = l.scale || !l.unit ? l.unit : shownUnit(l.unit);
  const bound = (v) => catalogNumber(v === Number.MAX_VALUE ? v : toUnit(v, shown));
  const lo = bound(l.min);
  const hi = bound(l.max);
  if (l.integer) return `an integer in [${lo}, ${hi}]`;
  const scale = l.scale === "rotor.radius_m" ? " R" : l.scale === "wing.span_m" ? " × span" : "";
  const unit = scale || (l.unit ? ` ${unitText(shown)}` : "");
  return `${l.min_open ? "(" : "["}${lo}, ${hi}${l.max_open ? ")" : "]"}${unit}`;
}
