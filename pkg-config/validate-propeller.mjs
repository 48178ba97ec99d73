#!/usr/bin/env node
// The README's propeller validation tables: the APC presets (apc-10x7sf, apc-16x8e and
// apc-4.2x4 from APC's geometry files, apc-10x7sf-uiuc from the UIUC database's measured
// blade; polars by Reynolds number) against the UIUC measurements shipped in
// tests/data/uiuc-propeller-db/: `ullt sweep --vary j=...` at the measured J values of each
// wind-tunnel run (each at its own rpm) and `--vary rpm=...` of the static tests (J = 0),
// USLL, LL and BEMT; then the worst error of each model over the issue's range (every
// measured J from 0.1 to 0.8 of the measured zero-thrust J, and static) and a few
// sensitivity rows. Errors are (model − measured) / |measured|, as they are. A run's rows
// repeated verbatim in the UIUC file (the 16x8E's last J, five times) are taken once.
// Usage: node pkg-config/validate-propeller.mjs   (after `cargo build --release`)
// Timings are not measured here (see `ullt bench`).
import { execFileSync } from "node:child_process";
import { mkdtempSync, readFileSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { join, dirname } from "node:path";
import { fileURLToPath } from "node:url";

const root = join(dirname(fileURLToPath(import.meta.url)), "..");
const bin = process.env.ULLT_BIN || join(root, "target/release/ullt");
const dir = mkdtempSync(join(tmpdir(), "ullt-validate-propeller-"));
const ullt = (...args) => execFileSync(bin, args, { encoding: "utf8", maxBuffer: 1 << 30 });
const MODELS = ["usll", "ll", "bemt"];
const LABEL = { usll: "USLL", ll: "LL", bemt: "BEMT" };
let n = 0;
const caseFile = (c) => {
  const f = join(dir, `case${n++}.json`);
  writeFileSync(f, JSON.stringify(c));
  return f;
};
/** The UIUC file's rows as numbers (one header line), rows repeated verbatim taken once. */
const uiuc = (file) => {
  const seen = new Set();
  return readFileSync(join(root, "tests/data/uiuc-propeller-db", file), "utf8")
    .split("\n")
    .slice(1)
    .filter((l) => l.trim() && !seen.has(l.trim()) && seen.add(l.trim()))
    .map((l) => l.trim().split(/\s+/).map(Number));
};
const sweep = (c, vary) => JSON.parse(ullt("sweep", caseFile(c), "--vary", vary, "--models", MODELS.join(","))).points;
const preset = (name) => JSON.parse(ullt("preset", name));
const pct = (got, want) => (100 * (got - want)) / Math.abs(want);
const err = (got, want) => `${got >= want ? "+" : "−"}${Math.abs(pct(got, want)).toFixed(1)}%`;
const cell = (got, want, d) => (got == null ? "—" : `${got.toFixed(d)} (${err(got, want)})`);

/** The measured zero-thrust J: where the runs' C_T, in J order, first turns ≤ 0 (linear between the two rows), else the line through the last two rows. */
function zeroThrustJ(rows) {
  const r = [...rows].sort((a, b) => a[0] - b[0]);
  for (let i = 1; i < r.length; i++) {
    if (r[i][1] <= 0 && r[i - 1][1] > 0) return r[i - 1][0] + (r[i - 1][1] * (r[i][0] - r[i - 1][0])) / (r[i - 1][1] - r[i][1]);
  }
  const distinct = r.filter((x, i) => i === 0 || x[0] !== r[i - 1][0]);
  const [a, b] = distinct.slice(-2);
  return b[0] + (b[1] * (b[0] - a[0])) / (a[1] - b[1]);
}

const PROPELLERS = [
  { preset: "apc-10x7sf", title: "APC 10x7 SF, APC's geometry (`apc-10x7sf`)", runs: [["apcsf_10x7_kt0831_5003.txt", 5003], ["apcsf_10x7_kt0832_5006.txt", 5006]], statik: "apcsf_10x7_static_kt0827.txt" },
  { preset: "apc-10x7sf-uiuc", title: "APC 10x7 SF, UIUC's measured blade (`apc-10x7sf-uiuc`)", runs: [["apcsf_10x7_kt0831_5003.txt", 5003], ["apcsf_10x7_kt0832_5006.txt", 5006]], statik: "apcsf_10x7_static_kt0827.txt" },
  { preset: "apc-16x8e", title: "APC 16x8 E, APC's geometry (`apc-16x8e`)", runs: [["apce_16x8_2154od_4968.txt", 4968], ["apce_16x8_2155od_5027.txt", 5027]], statik: "apce_16x8_static_2150od.txt" },
  { preset: "apc-4.2x4", title: "APC 4.2x4 (Free Flight), APC's geometry (`apc-4.2x4`)", runs: [["apcff_4.2x4_0620rd_10042.txt", 10042], ["apcff_4.2x4_0621rd_10071.txt", 10071]], statik: "apcff_4.2x4_static_0615rd.txt" },
];

const summary = [];
for (const prop of PROPELLERS) {
  const worst = Object.fromEntries(MODELS.map((m) => [m, { ct: [0, null], cp: [0, null], sct: [0, null], scp: [0, null] }]));
  const note = (m, key, e, where) => { if (Math.abs(e) > Math.abs(worst[m][key][0])) worst[m][key] = [e, where]; };
  const all = prop.runs.flatMap(([f]) => uiuc(f));
  const j0 = zeroThrustJ(all);
  const jMax = 0.8 * j0;
  console.log(`#### ${prop.title} in the wind tunnel (UIUC runs; measured zero thrust at J = ${j0.toFixed(3)}, the issue's range J 0.1 to ${jMax.toFixed(3)})\n`);
  console.log("| rpm | J | C_T meas. | C_T USLL | C_T LL | C_T BEMT | C_P meas. | C_P USLL | C_P LL | C_P BEMT |");
  console.log("|---|---|---|---|---|---|---|---|---|---|");
  for (const [file, rpm] of prop.runs) {
    const rows = uiuc(file);
    const c = preset(prop.preset);
    c.operation.rpm = rpm;
    const points = sweep(c, `j=${rows.map((r) => r[0]).join(",")}`);
    rows.forEach(([j, ct, cp], i) => {
      const co = (m) => points[i].models[m].coefficients;
      const inRange = j >= 0.1 && j <= jMax;
      for (const m of MODELS) {
        if (inRange) {
          note(m, "ct", pct(co(m).ct_propeller, ct), `J ${j.toFixed(3)}`);
          note(m, "cp", pct(co(m).cp_propeller, cp), `J ${j.toFixed(3)}`);
        }
      }
      const cts = MODELS.map((m) => cell(co(m).ct_propeller, ct, 4));
      const cps = MODELS.map((m) => cell(co(m).cp_propeller, cp, 4));
      console.log(`| ${rpm} | ${inRange ? j.toFixed(3) : `(${j.toFixed(3)})`} | ${ct.toFixed(4)} | ${cts.join(" | ")} | ${cp.toFixed(4)} | ${cps.join(" | ")} |`);
    });
  }
  console.log(`\nStatic (J = 0; UIUC \`${prop.statik}\`):\n`);
  console.log("| rpm | C_T meas. | C_T USLL | C_T LL | C_T BEMT | C_P meas. | C_P USLL | C_P LL | C_P BEMT |");
  console.log("|---|---|---|---|---|---|---|---|---|");
  {
    const rows = uiuc(prop.statik);
    const c = preset(prop.preset);
    c.operation.axial_speed_m_s = 0;
    const points = sweep(c, `rpm=${rows.map((r) => r[0]).join(",")}`);
    rows.forEach(([rpm, ct, cp], i) => {
      const co = (m) => points[i].models[m].coefficients;
      for (const m of MODELS) {
        note(m, "sct", pct(co(m).ct_propeller, ct), `${rpm} rpm`);
        note(m, "scp", pct(co(m).cp_propeller, cp), `${rpm} rpm`);
      }
      const cts = MODELS.map((m) => cell(co(m).ct_propeller, ct, 4));
      const cps = MODELS.map((m) => cell(co(m).cp_propeller, cp, 4));
      console.log(`| ${rpm} | ${ct.toFixed(4)} | ${cts.join(" | ")} | ${cp.toFixed(4)} | ${cps.join(" | ")} |`);
    });
  }
  console.log("");
  for (const m of MODELS) summary.push([prop.preset, m, worst[m], jMax]);
}

console.log("#### Worst error of each model (every measured J from 0.1 to 0.8 of the measured zero-thrust J; static: every rpm)\n");
console.log("| preset | model | C_T, J 0.1 … 0.8 J₀ | C_P, J 0.1 … 0.8 J₀ | C_T static | C_P static | within 10% |");
console.log("|---|---|---|---|---|---|---|");
const w = ([e, where]) => `${e >= 0 ? "+" : "−"}${Math.abs(e).toFixed(1)}% (${where})`;
for (const [name, m, x] of summary) {
  const ok = [x.ct, x.cp, x.sct, x.scp].every(([e]) => Math.abs(e) <= 10);
  console.log(`| ${name} | ${LABEL[m]} | ${w(x.ct)} | ${w(x.cp)} | ${w(x.sct)} | ${w(x.scp)} | ${ok ? "yes" : "no"} |`);
}

console.log("\n#### Sensitivity (apc-10x7sf at 5003 rpm, J = 0.430 and static; USLL, LL, BEMT C_T / C_P; measured 0.0968 / 0.0648 and 0.1564 / 0.0763 at 5015 rpm)\n");
console.log("| varied | J | C_T USLL | C_T LL | C_T BEMT | C_P USLL | C_P LL | C_P BEMT | revolutions run (USLL) |");
console.log("|---|---|---|---|---|---|---|---|---|");
const variants = [
  ["the preset", "apc-10x7sf", (c) => c],
  ["UIUC's measured blade (apc-10x7sf-uiuc)", "apc-10x7sf-uiuc", (c) => c],
  ["the Eppler E63 set (e63-xflr5-ncrit6), which APC's file names inboard of 4.90 in", "apc-10x7sf", (c) => { c.rotor.airfoil = { lift_slope_per_rad: 2 * Math.PI, polar_name: "e63-xflr5-ncrit6" }; }],
  ["one NACA 4412 polar, Re 1e5 (the set's 5th file)", "apc-10x7sf", (c) => { const p = JSON.parse(ullt("polar", join(root, "tests/data/polars/naca4412_Ncrit=6/NACA 4412_T1_Re0.100_M0.00_N6.0.txt"))); c.rotor.airfoil = { lift_slope_per_rad: 2 * Math.PI, polar_alpha_deg_cl_cd: p.polar_alpha_deg_cl_cd }; }],
  ["sections 40", "apc-10x7sf", (c) => { c.solver.sections = 40; }],
  ["azimuth step 2.5°", "apc-10x7sf", (c) => { c.solver.azimuth_step_deg = 2.5; }],
  ["wake kept 20 revolutions", "apc-10x7sf", (c) => { c.solver.wake_revolutions = 20; }],
  ["every β + 1° (collective_deg = 1)", "apc-10x7sf", (c) => { c.operation.collective_deg = 1; }],
];
for (const [label, name, edit] of variants) {
  const c = preset(name);
  edit(c);
  for (const j of [0.43, 0]) {
    const p = sweep(c, `j=${j}`)[0].models;
    const f = (m, k) => p[m].coefficients[k].toFixed(4);
    console.log(`| ${label} | ${j} | ${MODELS.map((m) => f(m, "ct_propeller")).join(" | ")} | ${MODELS.map((m) => f(m, "cp_propeller")).join(" | ")} | ${p.usll.convergence.revolutions_run} |`);
  }
}
