// A pinned run beside the current one: what differs between their cases, for the note
// under Run (the plots draw the pinned curves dashed and lighter: plots.js; the summary
// gives them a column each: summary.js); no DOM.
import { caseChanges } from "./stale.js";
import { fieldUnits } from "./catalog.js";
import { shownUnit, shownUnitText, shownValue } from "./units.js";

/** A leaf of a case object by its path (`operation.collective_deg`, `motion.pitch.0.per_rev`). */
function at(obj, path) {
  return path.split(".").reduce((o, k) => (o == null ? undefined : o[k]), obj);
}

/** A value in a few characters: numbers as written (in the unit system shown, with its unit, where that is not SI: units.js), a table as "table", nothing as "–". */
function shown(v, path) {
  if (v === undefined || v === null) return "–";
  const si = typeof v === "number" ? fieldUnits(path)?.[0] : undefined;
  if (si && shownUnit(si) !== si) return `${Number(shownValue(v, si).toPrecision(6))} ${shownUnitText(si)}`;
  if (Array.isArray(v)) return v.length && v.some(Array.isArray) ? `table of ${v.length} rows` : v.join(", ");
  if (typeof v === "object") return "set";
  return String(v);
}

/**
 * The fields at which the pinned case differs from the current one, each
 * `{ path, label, pinned, current }` (values as text), in the case's order.
 * @param {(path: string) => string} label a field's label for people
 */
export function pinnedChanges(pinnedCase, currentCase, label) {
  return caseChanges(pinnedCase, currentCase).map((path) => ({ path, label: label(path), pinned: shown(at(pinnedCase, path), path), current: shown(at(currentCase, path), path) }));
}

/** The note: which run is pinned and what differs ("Collective θ: 5 pinned, 7 now"). */
export function pinnedNote(pinnedCase, currentCase, label) {
  const changes = pinnedChanges(pinnedCase, currentCase, label);
  const head = `Pinned “${pinnedCase.name}”: dashed, lighter curves and the “pinned” columns.`;
  if (changes.length === 0) return `${head} Its case is the current one.`;
  const list = changes.slice(0, 6).map((c) => `${c.label}: ${c.pinned} pinned, ${c.current} now`);
  return `${head} It differs from the current run in ${list.join("; ")}${changes.length > 6 ? ` and ${changes.length - 6} more` : ""}.`;
}
