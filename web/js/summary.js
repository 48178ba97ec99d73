// The summary table of a run: mean loads, harmonics, convergence and compute time per
// model; uses the DOM and catalog.js's model labels. The analysis is the engine's: the
// means, the harmonics (one per excitation frequency of the result's `harmonics`), the
// convergence and a wing's last-quarter mean are the result's own values, never computed
// here from the histories, so the page shows what `ullt run` writes.
import { $, cell } from "./dom.js";
import { modelLabel } from "./catalog.js";
import { formatQuantity } from "./numbers.js";
import { shownUnitText, shownValue, unitSystem, withUnit } from "./units.js";

/** The excitation frequencies (/rev) the results give harmonics at, each once, in the engine's order. */
export function harmonicFrequencies(results) {
  const f = [];
  for (const r of Object.values(results ?? {})) for (const h of r?.harmonics ?? []) if (!f.includes(h.per_rev)) f.push(h.per_rev);
  return f;
}

/**
 * The thrust's range over the last revolution: the samples of the engine's window (the
 * last `steps per revolution` steps, as its means), from the case's azimuth step.
 */
export function lastRevolutionRange(r, caseObj) {
  const spr = Math.round(360 / caseObj?.solver?.azimuth_step_deg);
  const n = r.thrust_n?.length ?? 0;
  if (!(spr > 0) || n < spr) return NaN;
  const v = r.thrust_n.slice(n - spr);
  return Math.max(...v) - Math.min(...v);
}

/** A wing's mean lift over the last quarter: the engine's mean C_L times q S (every step's lift over its C_L). */
export function meanLiftLastQuarter(r) {
  let k = -1;
  (r.cl ?? []).forEach((c, i) => { if (k < 0 || Math.abs(c) > Math.abs(r.cl[k])) k = i; });
  if (k < 0) return NaN;
  return r.cl[k] === 0 ? 0 : r.mean_cl_last_quarter * (r.lift_n[k] / r.cl[k]);
}

/**
 * The table's rows: { label, key (data-quantity), fn(result, model), kind, result, unit }
 * with `kind` the display rule of numbers.js (one per quantity, the same for every model's
 * cell), `result` the result entry's path where the row shows one as it is (what a
 * preset's measured reference names) and `unit` the SI unit of what `fn` gives, shown in
 * the unit system chosen (units.js; the label names the unit shown).
 */
export function summaryRows(run) {
  const rows = [];
  const row = (label, key, fn, kind, unit) => rows.push({ label: unit ? withUnit(label, unit) : label, key, fn, kind, unit });
  const si = unitSystem() === "si";
  if (run.kind === "rotor") {
    row("Mean thrust T", "mean_thrust_n", (r) => r.mean_last_rev?.thrust_n, "load", "N");
    row("Mean torque Q", "mean_torque_nm", (r) => r.mean_last_rev?.torque_nm, "load", "N·m");
    // Power in kW, or in W where every model's is under 1 kW (a model propeller's 34.74 W, not 0.03474 kW); in hp in US units.
    const powers = Object.values(run.results ?? {}).map((r) => Math.abs(r?.mean_last_rev?.power_w)).filter(Number.isFinite);
    if (!si || (powers.length && Math.max(...powers) < 1000)) row("Mean power P", "mean_power_w", (r) => r.mean_last_rev?.power_w, "load", "W");
    else row("Mean power P (kW)", "mean_power_kw", (r) => (r.mean_last_rev?.power_w ?? NaN) / 1000, "load");
    // Coefficients: the engine's (result.coefficients), each label stating its formula,
    // since the rotorcraft and propeller conventions are easy to mix up.
    const co = (k) => (r) => r.coefficients?.[k] ?? NaN;
    const hover = Number(run.caseObj?.operation?.axial_speed_m_s) === 0;
    row("Collective θ at 0.75 R (deg)", "collective_075r_deg", co("collective_075r_deg"), "angle");
    row("C_T = T / (ρ πR² (ΩR)²)", "ct", co("ct"), "coefficient");
    row("C_Q = Q / (ρ πR² (ΩR)² R)", "cq", co("cq"), "coefficient");
    row("C_P = P / (ρ πR² (ΩR)³)", "cp", co("cp"), "coefficient");
    row("C_T / σ, σ = N_b c̄ / (πR)", "ct_over_solidity", co("ct_over_solidity"), "coefficient");
    if (hover) row("Figure of merit C_T^1.5 / (√2 C_P)", "figure_of_merit", co("figure_of_merit"), "ratio");
    // In hover J is 0 by definition: no row for it, and the propeller coefficients say so.
    if (!hover) row("Propeller J = V / (nD)", "advance_ratio_j", co("advance_ratio_j"), "ratio");
    const at = hover ? ", static (J = 0)" : "";
    row(`Propeller C_T = T / (ρ n² D⁴)${at}`, "ct_propeller", co("ct_propeller"), "coefficient");
    row(`Propeller C_P = P / (ρ n³ D⁵)${at}`, "cp_propeller", co("cp_propeller"), "coefficient");
    if (!hover) row("Efficiency η = J C_T / C_P", "efficiency", co("efficiency"), "ratio");
    for (const n of harmonicFrequencies(run.results)) {
      const h = (r) => (r.harmonics ?? []).find((x) => x.per_rev === n);
      row(`Thrust ${n}/rev amplitude`, `thrust_${n}p_amplitude_n`, (r) => h(r)?.thrust_amplitude_n, "load", "N");
      row(`Thrust ${n}/rev phase (deg)`, `thrust_${n}p_phase_deg`, (r) => h(r)?.thrust_phase_deg, "angle");
    }
    row("Wake convergence", "convergence", (r) => convergenceText(r.convergence), null);
    // The relaxed free wake's own convergence: the largest RMS node move of its last update.
    if (Object.values(run.results ?? {}).some((r) => r?.wake_relaxation_rms_r?.length)) {
      row("Free-wake node move, last update (R)", "wake_relaxation_move", (r) => relaxationText(r.wake_relaxation_rms_r, r.wake_relaxations_per_update), null);
    }
    row("Thrust range, last rev", "thrust_range_n", (r) => lastRevolutionRange(r, run.caseObj), "load", "N");
  } else {
    row("Mean CL (last quarter)", "mean_cl_last_quarter", (r) => r.mean_cl_last_quarter, "coefficient");
    row("Final lift", "final_lift_n", (r) => r.lift_n?.[r.lift_n.length - 1], "load", "N");
    row("Mean lift, last quarter", "mean_lift_last_quarter_n", meanLiftLastQuarter, "load", "N");
  }
  row("Compute time (s)", "compute_time_s", (r, m) => (run.status[m]?.elapsedMs ?? NaN) / 1000, "time");
  for (const r of rows) r.result = RESULT_OF_ROW[r.key];
  return rows;
}

/** The result entry a row shows as it is, by the row's key. */
const RESULT_OF_ROW = {
  mean_thrust_n: "mean_last_rev.thrust_n",
  mean_torque_nm: "mean_last_rev.torque_nm",
  mean_power_w: "mean_last_rev.power_w",
  ...Object.fromEntries(["ct", "cq", "cp", "ct_over_solidity", "figure_of_merit", "advance_ratio_j", "ct_propeller", "cp_propeller", "efficiency", "collective_075r_deg"].map((k) => [k, `coefficients.${k}`])),
};

/** A result entry by its path (`coefficients.ct_propeller`). */
function resultAt(res, path) {
  return path.split(".").reduce((o, k) => (o == null ? undefined : o[k]), res);
}

/**
 * The "measured" row under a quantity's row: the preset's measured value in its label, and
 * each model's difference from it in % (of the result's own value, the engine's).
 */
function measuredRow(row, m) {
  return {
    label: `measured ${formatQuantity(m.value, row.kind, row.unit)}${row.unit ? ` ${shownUnitText(row.unit)}` : ""} (${m.source}): difference (%)`,
    key: `measured_${row.key}`,
    fn: (res) => {
      const v = resultAt(res, m.result);
      return typeof v === "number" && Number.isFinite(v) ? 100 * (v / m.value - 1) : undefined;
    },
    kind: "difference",
    measured: m,
  };
}

/**
 * "converged (0.02%/rev)" or "still changing 1.3%/rev" from a rotor result's convergence
 * block: the change of the mean thrust over the last two revolutions.
 */
export function convergenceText(c) {
  if (!c) return undefined;
  // A run that stopped between revolution ends ran a fraction of one (two decimals).
  const n = c.revolutions_run;
  const revs = Number.isInteger(n) ? String(n) : n.toFixed(2);
  const change = c.last_relative_change;
  if (change === null || change === undefined) return `${revs} rev: too short to tell`;
  const pct = `${formatQuantity(100 * change, "percent")}%/rev`;
  return c.converged ? `converged after ${revs} rev (${pct})` : `still changing ${pct} after ${revs} rev`;
}

/**
 * "7.4e-5" from a relaxed free wake's RMS node moves over R, one per relaxation,
 * `perUpdate` of them per update of the loads: the largest of the last update's, which the
 * engine's stop compares with its node tolerance (1e-4 R: README, *The relaxed free wake*).
 */
export function relaxationText(moves, perUpdate) {
  if (!Array.isArray(moves) || moves.length === 0 || !(perUpdate > 0)) return undefined;
  return Math.max(...moves.slice(-perUpdate)).toExponential(1);
}

/** One cell of a row for a result (`model` the data-model it is filed under). */
function valueCell(row, res, key, model, extra = {}) {
  const v = res ? row.fn(res, key) : undefined;
  if (typeof v === "string") return cell("td", v, { "data-model": model, "data-text": v, ...extra });
  const ok = typeof v === "number" && Number.isFinite(v);
  // data-value keeps every digit (String(x) round-trips) of the number shown, in the unit
  // shown (data-si: the SI value, where it differs), the text is rounded for people.
  const shown = ok && row.unit ? shownValue(v, row.unit) : v;
  const si = ok && shown !== v ? { "data-si": String(v) } : {};
  return cell("td", ok ? formatQuantity(shown, row.kind) : "–", ok ? { "data-model": model, "data-value": String(shown), ...si, ...extra } : { "data-model": model, ...extra });
}

/**
 * Fills #summary-table for `run` ("–" for a model without a result yet); with `pinned`
 * (run-plots.js's pinned run, same kind), a column per pinned model, "USLL (pinned)",
 * filed under `pin:usll`; with `measured` (the preset's measured references that hold for
 * the run's case: presets_json's `measured`), a "measured" row under each quantity measured.
 */
export function renderSummary(run, pinned = null, measured = []) {
  $("#summary-note").textContent = run.kind === "wing" ? "(last quarter of the run)" : "(last revolution)";
  const table = $("#summary-table");
  const headRow = document.createElement("tr");
  headRow.append(cell("th", "Quantity"));
  // A model whose run did not converge: its column marked, and a note under the table.
  const unconverged = run.models.filter((m) => run.results[m]?.convergence?.converged === false);
  for (const m of run.models) {
    const nc = unconverged.includes(m);
    // The mark is the class (style.css writes "not converged" under the label), so the header stays the model's label.
    headRow.append(cell("th", modelLabel(m), nc ? { class: `${m} not-converged`, title: "did not converge (see the note under the table)" } : { class: m }));
  }
  const note = $("#summary-converged-note");
  note.hidden = unconverged.length === 0;
  note.textContent = unconverged.map((m) => `${modelLabel(m)} did not converge (${convergenceText(run.results[m].convergence)}): its means are of a wake still changing; run more revolutions.`).join(" ");
  const pin = pinned && pinned.kind === run.kind ? { kind: pinned.kind, caseObj: pinned.caseObj, results: pinned.results, status: pinned.status ?? {}, models: pinned.models ?? Object.keys(pinned.results) } : null;
  const pinRows = pin ? Object.fromEntries(summaryRows(pin).map((r) => [r.key, r])) : {};
  for (const m of pin?.models ?? []) headRow.append(cell("th", `${modelLabel(m)} (pinned)`, { class: `${m} pinned` }));
  table.tHead.replaceChildren(headRow);
  const tbody = table.tBodies[0];
  tbody.replaceChildren();
  const rows = [];
  for (const r of summaryRows(run)) {
    rows.push(r);
    for (const m of measured ?? []) if (m.result === r.result) rows.push(measuredRow(r, m));
  }
  for (const r of rows) {
    const tr = document.createElement("tr");
    tr.dataset.quantity = r.key;
    if (r.measured) {
      tr.className = "measured";
      tr.dataset.measured = String(r.measured.value);
    }
    tr.append(cell("td", r.label));
    for (const m of run.models) tr.append(valueCell(r, run.results[m], m, m, unconverged.includes(m) ? { class: "not-converged" } : {}));
    for (const m of pin?.models ?? []) {
      const pr = r.measured ? r : pinRows[r.key];
      tr.append(pr ? valueCell(pr, pin.results[m], m, `pin:${m}`, { class: "pinned" }) : cell("td", "–", { "data-model": `pin:${m}`, class: "pinned" }));
    }
    tbody.append(tr);
  }
}
