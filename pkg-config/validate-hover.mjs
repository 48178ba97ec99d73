#!/usr/bin/env node
// The README's hover-wake validation table: public hover tests (tests/data/hover/, with
// their sources) and bo105-hover, every prescribed hover wake (helix, Landgrebe,
// Kocurek-Tangler) × USLL, LL and BEMT, against the measured C_T (and C_P at the same C_T
// where the test measured power). Errors are (model − measured) / |measured|, as they are;
// * marks a run that did not converge in the 30 revolutions, "stopped" one that stopped
// (a semi-empirical C_T out of its formulas' range, or no fixed point by the cap), left out of the worst-error summary.
// BEMT has no wake: it runs once and its column repeats under each wake.
//
// The rotors, built from the cited geometry (tests/data/hover/README.md):
//  * Knight & Hefner (NACA TN-626, 1937; tabulated by Harris, NASA CR-20205001147, 2020):
//    R = 0.762 m, c = 0.0508 m, untwisted, root cutout 0.15 R, NACA 0015, tip speed
//    76.6 m/s; 2, 3, 4 and 5 blades, C_T and C_P against collective.
//  * Caradonna & Tung (NASA TM-81232, 1981): 2 blades, R = 1.143 m, c = 0.1905 m,
//    untwisted NACA 0012, 1250 rpm; C_T at 5, 8, 12° (no power measured); root cutout
//    not in the report, 0.167 R taken (a modeller's choice, said so).
//  * Castles & Gray (NACA TN-2474, 1951, Table I's hover rows; tests/data/hover/
//    castles_gray_1951_naca_tn2474_hover_rows.csv, its header the source and caveats):
//    3 blades, R = 0.9144 m, c = 0.048 m, untwisted NACA 0015, root cutout 0.169 R (the
//    true contour's start), 1200 and 1600 rpm; each run flown at a nominal C_T (0.002,
//    0.004, 0.005) with the collective at 0.75 R that held it; no power compared. The
//    NACA 0015 drag table as Knight & Hefner's (its 0.75 R Re is 2.8e5 and 3.8e5).
// Airfoils: the sections' own thin-airfoil lift (2π per rad, symmetric) with the profile
// drag of a computed polar looked up by c_l, as bo105-hover takes its drag table: NACA 0015
// by XFOIL 6.99 at Re 2e5 (the 0.75 R Reynolds number), Ncrit 9 (tests/data/polars/);
// NACA 0012 by XFLR5 at Re 1e6, Ncrit 6 (the file of the shipped naca0012-xflr5-re1e6;
// Caradonna-Tung's 0.75 R Re is 1.5e6). C_P at the measured C_T: each model's C_P interpolated linearly in C_T
// between its sweep points.
//  * Landgrebe (USAAMRDL TR 71-24, 1971; tabulated by Harris 2020, App. A), with
//    --landgrebe-rotor only (instead of the rotors above): the model rotor behind
//    Landgrebe's wake formulas, untwisted NACA 0012, c = 0.037338 m, R = 0.6795 m (= N_b c/(πσ)
//    from Harris's σ), root cutout 0.148 R, 2, 4, 6 and 8 blades, at the 600 ft/s tip speed
//    (182.88 m/s; tip Mach 0.537, tip Re 4.7e5); the rows Harris notes "STALL" are shown,
//    marked, and left out of the worst errors (the sections here have linear lift).
// Usage: node pkg-config/validate-hover.mjs [--quick] [--free] [--uvlm] [--landgrebe-rotor]
// (after `cargo build --release`; --quick: 2 and 4 blades of Knight & Hefner only; --free:
// the helix and the relaxed free wake instead of the three prescribed wakes; --uvlm:
// instead, the lifting surface beside LL and USLL on each wake at 4, 8 and 12° (Knight &
// Hefner 2 and 4 blades, Caradonna & Tung, bo105-hover); --landgrebe-rotor: Landgrebe's
// model rotor instead of the other rotors)
// Timings are not measured here (see `ullt bench`).
import { execFileSync } from "node:child_process";
import { mkdtempSync, readFileSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { join, dirname } from "node:path";
import { fileURLToPath } from "node:url";

const root = join(dirname(fileURLToPath(import.meta.url)), "..");
const bin = process.env.ULLT_BIN || join(root, "target/release/ullt");
const dir = mkdtempSync(join(tmpdir(), "ullt-validate-hover-"));
/** `ullt ARGS`'s stdout; a sweep whose points stopped exits 1 with its points printed. */
const ullt = (...args) => {
  try {
    return execFileSync(bin, args, { encoding: "utf8", maxBuffer: 1 << 30, stdio: ["ignore", "pipe", "ignore"] });
  } catch (e) {
    if (e.status === 1 && e.stdout) return e.stdout;
    throw e;
  }
};
const MODELS = ["usll", "ll", "bemt"];
/** The presets' revolution cap (bo105-hover's solver settings, which every case here takes). */
const REVOLUTIONS = 30;
const quick = process.argv.includes("--quick");
// --free: the helix beside the relaxed free wake (`solver.wake` "free",
// `free_wake_method` "relaxation") instead of the semi-empirical shapes.
const WAKES = process.argv.includes("--free") ? ["helix", "free"] : ["helix", "landgrebe", "kocurek-tangler"];
const uvlm = process.argv.includes("--uvlm");
const landgrebeRotor = process.argv.includes("--landgrebe-rotor");
let n = 0;
const caseFile = (c) => {
  const f = join(dir, `case${n++}.json`);
  writeFileSync(f, JSON.stringify(c));
  return f;
};
/** A CSV's rows as objects (lines starting with # are comments). */
const csv = (file) => {
  const lines = readFileSync(join(root, "tests/data/hover", file), "utf8")
    .split("\n")
    .filter((l) => l.trim() && !l.startsWith("#"));
  const head = lines[0].split(",");
  return lines.slice(1).map((l) => Object.fromEntries(l.split(",").map((v, i) => [head[i], v])));
};
/** c_l → c_d rows of a polar file over its attached range (|α| ≤ 15°). */
const dragTable = (file) =>
  JSON.parse(ullt("polar", join(root, "tests/data/polars", file)))
    .polar_alpha_deg_cl_cd.filter(([a]) => Math.abs(a) <= 15)
    .map(([, cl, cd]) => [cl, cd]);
const err = (got, want) => `${got >= want ? "+" : "−"}${Math.abs((100 * (got - want)) / Math.abs(want)).toFixed(1)}%`;

/** A hover rotor case on bo105-hover's solver settings. */
function rotorCase({ name, blades, radius, chord, cutout, rpm, drag }) {
  const c = JSON.parse(ullt("preset", "bo105-hover"));
  c.name = name;
  Object.assign(c.rotor, {
    blades,
    radius_m: radius,
    root_cutout_m: cutout * radius,
    chord_m: chord,
    twist_deg_per_m: 0,
    twist_zero_station_m: 0.75 * radius,
  });
  c.rotor.airfoil = { lift_slope_per_rad: 2 * Math.PI, zero_lift_angle_deg: 0, drag_table_cl_cd: drag };
  Object.assign(c.operation, { rpm, speed_of_sound_m_s: 340.3 });
  return c;
}
/** Every model's coefficients at each collective, on each wake: [wake][model] → points. */
function sweepWakes(c, collectives) {
  const out = {};
  let bemt = null;
  for (const w of WAKES) {
    if (w === "free") Object.assign(c.solver, { wake: "free", free_wake_method: "relaxation" });
    else Object.assign(c.solver, { wake: "prescribed", prescribed_wake: w });
    // BEMT has no wake: it runs once, on the helix, and its column repeats.
    const models = bemt ? MODELS.filter((m) => m !== "bemt") : MODELS;
    const points = JSON.parse(
      ullt("sweep", caseFile(c), "--vary", `collective_deg=${collectives.join(",")}`, "--models", models.join(","), ...(w === "free" ? ["--force"] : []))
    ).points;
    // A point that stopped (its `error`) keeps the model that stopped only.
    const entry = (p, m) => (p.error && p.models[m] ? { ...p.models[m], stopped: true } : p.models[m]);
    out[w] = Object.fromEntries(models.map((m) => [m, points.map((p) => entry(p, m))]));
    bemt ??= out[w].bemt;
    out[w].bemt = bemt;
  }
  return out;
}
const ctOf = (r) => r?.coefficients?.ct;
const cpOf = (r) => r?.coefficients?.cp ?? r?.coefficients?.cq;
/** C_P at `ct` by linear interpolation in C_T over a model's points (null outside). */
function cpAt(points, ct) {
  const xy = points.filter((p) => p && ctOf(p) != null).map((p) => [ctOf(p), cpOf(p)]).sort((a, b) => a[0] - b[0]);
  for (let i = 1; i < xy.length; i++) {
    const [[x0, y0], [x1, y1]] = [xy[i - 1], xy[i]];
    if (ct >= x0 && ct <= x1) return y0 + ((y1 - y0) * (ct - x0)) / (x1 - x0);
  }
  return null;
}
/** A run that stopped with an error (a semi-empirical C_T out of its formulas' range, or no
 * fixed point by the cap: the point keeps that model only). */
const stopped = (r) => r?.stopped === true || (r?.convergence && !r.convergence.converged && r.convergence.revolutions_run < REVOLUTIONS - 1e-9);
const cell = (r, want, d = 5) => {
  const ct = ctOf(r);
  if (ct == null) return "—";
  if (stopped(r)) return `stopped (rev ${r.convergence.revolutions_run.toFixed(0)})`;
  const mark = r.convergence?.converged === false ? "*" : "";
  return `${ct.toFixed(d)}${mark} (${err(ct, want)})`;
};

const summary = [];
function table(title, rows, res, withPower) {
  console.log(`\n#### ${title}\n`);
  const cols = WAKES.flatMap((w) => MODELS.map((m) => `${m.toUpperCase()} ${w}`));
  console.log(`| collective | C_T meas. | ${cols.join(" | ")} |`);
  console.log(`|---|---|${cols.map(() => "---").join("|")}|`);
  rows.forEach((row, i) => {
    const cells = WAKES.flatMap((w) => MODELS.map((m) => cell(res[w][m][i], row.ct)));
    console.log(`| ${row.coll}°${row.stall ? " (stall)" : ""} | ${row.ct.toFixed(5)} | ${cells.join(" | ")} |`);
    for (const w of WAKES)
      for (const m of MODELS) {
        const ct = ctOf(res[w][m][i]);
        if (ct != null && row.ct > 0 && !row.stall && !stopped(res[w][m][i]))
          summary.push({ title, w, m, kind: "C_T", e: (ct - row.ct) / row.ct });
      }
  });
  if (!withPower) return;
  console.log(`\n| C_T meas. | C_P meas. | ${cols.map((c) => `C_P ${c}`).join(" | ")} |`);
  console.log(`|---|---|${cols.map(() => "---").join("|")}|`);
  rows
    .filter((r) => r.ct > 0)
    .forEach((row) => {
      const cells = WAKES.flatMap((w) =>
        MODELS.map((m) => {
          const cp = cpAt(res[w][m].filter((r) => !stopped(r)), row.ct);
          if (cp == null) return "—";
          if (!row.stall) summary.push({ title, w, m, kind: "C_P", e: (cp - row.cp) / row.cp });
          return `${cp.toFixed(6)} (${err(cp, row.cp)})`;
        })
      );
      console.log(`| ${row.ct.toFixed(5)}${row.stall ? " (stall)" : ""} | ${row.cp.toFixed(6)} | ${cells.join(" | ")} |`);
    });
}

/** Landgrebe's model-rotor rows at one tip speed (ft/s), sorted by collective: the
 * verbatim file's quirks (tests/data/hover/landgrebe_1971_usaamrdl_tr_71_24.csv, its
 * header) handled as it says — split on commas and whitespace, "- 0.00133" joined. */
function landgrebeRows(blades, tipSpeedFps) {
  const lines = readFileSync(join(root, "tests/data/hover/landgrebe_1971_usaamrdl_tr_71_24.csv"), "utf8")
    .split("\n")
    .filter((l) => l.trim() && !l.startsWith("#") && !l.startsWith("number of blades"));
  return lines
    .map((l) => l.replace(/-\s+(\d)/g, "-$1").split(/[,\s]+/).filter((v) => v !== ""))
    .map((v) => ({ nb: Number(v[0]), tip: Number(v[2]), coll: Number(v[5]), ct: Number(v[6]), cp: Number(v[7]), stall: v[11] === "STALL" }))
    .filter((r) => r.nb === blades && r.tip === tipSpeedFps && r.ct > 0)
    .sort((a, b) => a.coll - b.coll);
}

/** The rotors of the table: title, case, measured rows, whether power was measured. */
function rotors() {
  const out = [];
  if (landgrebeRotor) {
    const drag0012 = dragTable("NACA 0012_T1_Re1.000_M0.00_N6.0.txt");
    const [chord, tip] = [0.037338, 600 * 0.3048];
    for (const nb of [2, 4, 6, 8]) {
      const sigma = { 2: 0.03498, 4: 0.06997, 6: 0.10495, 8: 0.13994 }[nb];
      const radius = (nb * chord) / (Math.PI * sigma);
      const rpm = ((tip / radius) * 60) / (2 * Math.PI);
      const c = rotorCase({ name: `landgrebe-${nb}b`, blades: nb, radius, chord, cutout: 0.148, rpm, drag: drag0012 });
      out.push({ title: `Landgrebe's model rotor, ${nb} blades, 600 ft/s (σ = ${sigma})`, c, rows: landgrebeRows(nb, 600), power: true });
    }
    return out;
  }
  const kh = csv("knight-hefner-1937.csv");
  const drag0015 = dragTable("NACA 0015_XFOIL6.99_Re0.200_M0.00_N9.0.txt");
  for (const nb of quick ? [2, 4] : [2, 3, 4, 5]) {
    const rows = kh
      .filter((r) => Number(r.n_blades) === nb && r.note !== "Questionable" && Number(r.ct) > 0)
      .map((r) => ({ coll: Number(r.collective_deg), ct: Number(r.ct), cp: Number(r.cp) }));
    const c = rotorCase({
      name: `knight-hefner-${nb}b`,
      blades: nb,
      radius: 0.762,
      chord: 0.0508,
      cutout: 0.15,
      rpm: ((76.6 / 0.762) * 60) / (2 * Math.PI),
      drag: drag0015,
    });
    out.push({ title: `Knight & Hefner, ${nb} blades (σ = ${((nb * 0.0508) / (Math.PI * 0.762)).toFixed(4)})`, c, rows, power: true });
  }
  if (!quick) {
    const rows = csv("caradonna-tung-1981.csv")
      .filter((r) => Number(r.rpm) === 1250 && !r.source.includes("Fig.6"))
      .map((r) => ({ coll: Number(r.collective_deg), ct: Number(r.ct) }));
    const drag0012 = dragTable("NACA 0012_T1_Re1.000_M0.00_N6.0.txt");
    const c = rotorCase({ name: "caradonna-tung", blades: 2, radius: 1.143, chord: 0.1905, cutout: 0.167, rpm: 1250, drag: drag0012 });
    out.push({ title: "Caradonna & Tung, 1250 rpm (C_T only: no power measured)", c, rows, power: false });
    // Castles & Gray: the hover rows of Table I, flown at a nominal C_T each, the
    // collective that held it measured (the file's header: ΔC_Q's definition is not
    // verified, so no power is compared).
    const cg = csv("castles_gray_1951_naca_tn2474_hover_rows.csv");
    for (const rpm of [1200, 1600]) {
      const rows = cg
        .filter((r) => Number(r.rpm) === rpm)
        .map((r) => ({ coll: Number(r.theta_075R_deg), ct: Number(r.CT_nominal) }))
        .sort((a, b) => a.coll - b.coll);
      const c = rotorCase({ name: `castles-gray-${rpm}`, blades: 3, radius: 0.9144, chord: 0.048, cutout: 0.169, rpm, drag: drag0015 });
      out.push({ title: `Castles & Gray, 3 blades, ${rpm} rpm (σ = 0.0501; nominal C_T, no power compared)`, c, rows, power: false });
    }
  }
  // bo105-hover: the seed's case, against its measured 3254 N (README). (Zero-thrust
  // points are left out everywhere: no error in % there.)
  const c = JSON.parse(ullt("preset", "bo105-hover"));
  const q = 1.225 * Math.PI * 4 * (((1041 * 2 * Math.PI) / 60) * 2) ** 2;
  out.push({ title: "bo105-hover (3254 N measured)", c, rows: [{ coll: 5, ct: 3254 / q }], power: false });
  return out;
}

if (uvlm) {
  // The lifting surface on the same wakes, at a few collectives (its runs take 20–150 s):
  // UVLM beside LL and USLL, each against the measurement.
  const picks = [4, 8, 12];
  console.log("#### The lifting surface (UVLM, 6 chordwise panels) on each wake, beside LL and USLL\n");
  console.log("| rotor | collective | C_T meas. | " + WAKES.flatMap((w) => ["UVLM", "LL", "USLL"].map((m) => `${m} ${w}`)).join(" | ") + " |");
  console.log("|---|---|---|" + WAKES.flatMap(() => ["---", "---", "---"]).join("|") + "|");
  for (const r of rotors().filter((r) => !r.title.startsWith("Knight & Hefner, 3") && !r.title.startsWith("Knight & Hefner, 5"))) {
    const rows = r.rows.filter((row) => picks.includes(row.coll) || r.rows.length === 1 || r.title.startsWith("Caradonna"));
    const cells = rows.map(() => []);
    for (const w of WAKES) {
      r.c.solver.prescribed_wake = w;
      const points = JSON.parse(
        ullt("sweep", caseFile(r.c), "--vary", `collective_deg=${rows.map((x) => x.coll).join(",")}`, "--models", "uvlm,ll,usll", "--force")
      ).points;
      points.forEach((p, i) => cells[i].push(...["uvlm", "ll", "usll"].map((m) => cell(p.models[m], rows[i].ct))));
    }
    rows.forEach((row, i) => console.log(`| ${r.title.split(" (")[0]} | ${row.coll}° | ${row.ct.toFixed(5)} | ${cells[i].join(" | ")} |`));
  }
  process.exit(0);
}
for (const r of rotors()) table(r.title, r.rows, sweepWakes(r.c, r.rows.map((x) => x.coll)), r.power);
console.log("\n##### Worst error per wake and model (every row of the tables)\n");
console.log(`| wake | model | C_T worst | C_T mean abs. | C_P worst | C_P mean abs. |`);
console.log("|---|---|---|---|---|---|");
for (const w of WAKES)
  for (const m of MODELS) {
    const pick = (k) => summary.filter((s) => s.w === w && s.m === m && s.kind === k).map((s) => s.e);
    const worst = (v) => (v.length ? v.reduce((a, b) => (Math.abs(b) > Math.abs(a) ? b : a)) : null);
    const mean = (v) => (v.length ? v.reduce((a, b) => a + Math.abs(b), 0) / v.length : null);
    const f = (x) => (x == null ? "—" : `${x >= 0 ? "+" : "−"}${Math.abs(100 * x).toFixed(1)}%`);
    const g = (x) => (x == null ? "—" : `${(100 * x).toFixed(1)}%`);
    const [ct, cp] = [pick("C_T"), pick("C_P")];
    console.log(`| ${w} | ${m.toUpperCase()} | ${f(worst(ct))} | ${g(mean(ct))} | ${f(worst(cp))} | ${g(mean(cp))} |`);
  }
