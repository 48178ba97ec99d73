//! Numbers an engineer can read (issue 27 item 10): one display rule per quantity, the same in every cell of a row (FM 0.657 beside 0.6568 was two rules), no J row in hover, the tip Mach number from the first load, 6 digits for a converted speed (17.7028 kn, not 17.7028399568 kn), legends with values before the cursor comes, the history plots in revolutions, power in W for a model propeller, and exports in the shortest text that reads back to the same number (the wake's float32s too).
//
// The rules the test expects are written here, apart from the page's numbers.js: loads and
// coefficients 4 significant figures, FM / η / J 3, angles 0.01°, times 3, a change per
// revolution 2. Every exported number is checked to read back to the same bits, and each
// VTK value to be the shortest decimal that gives its float32 (the page before wrote a
// float32 as its double's 17 digits). Screenshot: target/e2e/number-display.png.
import { test } from "node:test";
import assert from "node:assert/strict";
import path from "node:path";
import { readFile } from "node:fs/promises";
import { choosePreset, fillField, launchBrowser, lightenRotorCase, newPage, outDir, pageUrl, servePage, waitReady, waitRunEnd, withPresetPage } from "./page_harness.mjs";

const SIG = { mean_thrust_n: 4, mean_torque_nm: 4, mean_power_kw: 4, mean_power_w: 4, ct: 4, cq: 4, cp: 4, ct_over_solidity: 4, figure_of_merit: 3, advance_ratio_j: 3, ct_propeller: 4, cp_propeller: 4, efficiency: 3, thrust_range_n: 4, compute_time_s: 3 };
// A preset's measured rows: each model's difference from the measurement in %, to 0.1.
const DECIMALS = { collective_075r_deg: 2, ...Object.fromEntries(["mean_thrust_n", "mean_torque_nm", "ct_propeller", "cp_propeller", "efficiency"].map((q) => [`measured_${q}`, 1])) };

/** The text a summary cell should hold for `v` in row `q`. */
function expectedText(q, v) {
  if (q in DECIMALS) return v.toFixed(DECIMALS[q]);
  if (v === 0) return "0";
  return v.toPrecision(SIG[q]);
}

/** The summary's cells: [{ q, model, text, value }] (numbers only). */
const summaryCells = (p) => p.evaluate(() => [...document.querySelectorAll("#summary-table tbody tr")].flatMap((tr) =>
  [...tr.querySelectorAll("td[data-value]")].map((td) => ({ q: tr.dataset.quantity, model: td.dataset.model, text: td.textContent, value: Number(td.dataset.value) }))));

/** The download a button gives: { name, text }. */
async function download(p, selector) {
  const [dl] = await Promise.all([p.waitForEvent("download"), p.click(selector)]);
  return { name: dl.suggestedFilename(), text: await readFile(await dl.path(), "utf8") };
}

/** True when `t` is the shortest decimal that reads back to the float32 it reads as. */
function shortestForFloat32(t) {
  const f = Math.fround(Number(t));
  if (f === 0) return t === "0";
  const digits = t.replace(/^-/, "").replace(/e.*$/, "").replace(".", "").replace(/^0+/, "").length;
  for (let p = 1; p < digits; p++) if (Math.fround(Number(f.toPrecision(p))) === f) return false;
  return true;
}

test("numbers on the page: one rule per quantity, in rows, hints, legends, axes and files", { timeout: 600_000 }, async () => {
  await withPresetPage("bo105-hover", async (p) => {
    await p.locator('.field[data-path="solver.models"] input[value="bemt"]').setChecked(true);
    await lightenRotorCase(p, { revolutions: "4" });
    await p.click("#run-btn");
    assert.equal(await waitRunEnd(p), "done");

    const cells = await summaryCells(p);
    for (const c of cells) {
      assert.ok(c.q in SIG || c.q in DECIMALS, `a rule for the row ${c.q}`);
      assert.equal(c.text, expectedText(c.q, c.value), `${c.q} ${c.model}: ${c.value}`);
    }
    const rows = new Set(cells.map((c) => c.q));
    assert.ok(rows.has("figure_of_merit") && rows.has("mean_thrust_n"), [...rows].join(" "));
    assert.ok(!rows.has("advance_ratio_j"), "no J row in hover (J = 0 by definition)");
    const convergence = await p.locator('#summary-table tr[data-quantity="convergence"] td[data-model="bemt"]').textContent();
    assert.doesNotMatch(convergence, /0\.0%/, `BEMT: ${convergence}`);

    // Legends before the cursor comes: each curve's last value, by the thrust's rule.
    const legend = await p.evaluate(() => {
      const u = window.ulltPage.runPlots.plots.a.u;
      const values = [...document.querySelectorAll("#plot-history-a .u-legend .u-series .u-value")].map((e) => e.textContent);
      return { values, x: Array.from(u.data[0]), label: u.axes[0].label };
    });
    console.log(JSON.stringify({ values: legend.values, label: legend.label }));
    const results = await p.evaluate(() => Object.fromEntries(Object.entries(window.ulltPage.run.results).map(([m, r]) => [m, { thrust: r.thrust_n.at(-1), azimuth: r.azimuth_deg.at(-1) }])));
    const order = await p.evaluate(() => window.ulltPage.run.models);
    assert.deepEqual(legend.values.slice(1), order.map((m) => results[m].thrust.toPrecision(4)));
    assert.doesNotMatch(legend.values.join(" "), /--|–/);
    // The history plots run in revolutions (ψ / 360°).
    assert.match(legend.label, /revolutions/);
    assert.equal(Math.max(...legend.x), Math.max(...Object.values(results).map((r) => r.azimuth)) / 360);
    await p.evaluate(() => window.scrollTo(0, 0));
    await p.screenshot({ path: path.join(outDir(), "number-display.png") });

    // Files: every CSV number reads back to the result's double; every VTK value is the shortest text of its float32.
    const csv = await download(p, "#export-csv-btn");
    const lines = csv.text.trim().split("\n");
    const head = lines[0].split(",");
    const col = head.indexOf(`${order[0]}_thrust_n`);
    const thrust = await p.evaluate((m) => window.ulltPage.run.results[m].thrust_n, order[0]);
    // Rows past a model's last step (its run converged before another's) leave its cells empty.
    lines.slice(1).forEach((l, i) => {
      const cell = l.split(",")[col];
      if (i < thrust.length) assert.equal(Number(cell), thrust[i], `CSV row ${i + 1}`);
      else assert.equal(cell, "", `CSV row ${i + 1}: past ${order[0]}'s last step`);
    });
    const vtk = await download(p, "#export-vtk-btn");
    const vl = vtk.text.split("\n");
    const n = Number(/^POINTS (\d+) float/m.exec(vtk.text)[1]);
    const start = vl.findIndex((l) => l.startsWith("POINTS")) + 1;
    const tokens = vl.slice(start, start + n).flatMap((l) => l.split(" "));
    const long = tokens.filter((t) => !shortestForFloat32(t));
    console.log(`VTK: ${tokens.length} coordinates, ${long.length} not in their shortest form (e.g. ${long.slice(0, 3).join(", ")})`);
    assert.equal(long.length, 0);

    // A converted speed: 6 significant figures, as a loaded value.
    await choosePreset(p, "apc-10x7sf");
    const speedHint = await p.locator('.field[data-path="operation.axial_speed_m_s"] .hint').textContent();
    assert.equal(speedHint, "= 17.7028 kn");

    // A model propeller in axial flight: power in W, J shown by its rule.
    for (const m of ["usll", "ll"]) await p.locator(`.field[data-path="solver.models"] input[value="${m}"]`).setChecked(false);
    await p.locator('.field[data-path="solver.models"] input[value="bemt"]').setChecked(true);
    await p.waitForFunction(() => !document.querySelector("#run-btn").disabled);
    await p.click("#run-btn");
    assert.equal(await waitRunEnd(p), "done");
    const apc = await summaryCells(p);
    const power = apc.find((c) => c.q === "mean_power_w");
    assert.ok(power, `a power row in W: ${apc.map((c) => c.q).join(" ")}`);
    assert.ok(power.value > 1 && power.value < 1000, `${power.value} W`);
    for (const c of apc) assert.equal(c.text, expectedText(c.q, c.value), `${c.q}: ${c.value}`);
    assert.ok(apc.some((c) => c.q === "advance_ratio_j"));
    assert.deepEqual(p.problems, []);
  });
});

test("the rotor speed's hint gives the tip Mach number from the first load, with the loaded case's speed of sound", { timeout: 120_000 }, async () => {
  const server = await servePage();
  const browser = await launchBrowser();
  try {
    const p = await newPage(browser);
    await p.goto(pageUrl(server.url));
    await waitReady(p);
    const hint = () => p.locator('.field[data-path="operation.rpm"] .hint').textContent();
    const first = await hint();
    console.log(`first load (bo105-hover): ${first}`);
    // Ω R / a = (1041 · 2π/60 rad/s)(2 m) / 340.3 m/s = 0.6406.
    assert.match(first, /M_tip 0\.641/);
    // A case with another speed of sound: its own, not the one the form held before.
    await fillField(p, "operation.speed_of_sound_m_s", "200");
    await choosePreset(p, "apc-10x7sf");
    const apc = await p.evaluate(() => JSON.parse(JSON.stringify(window.ulltPage.form.readCase().caseObj)));
    const mach = ((apc.operation.rpm * 2 * Math.PI) / 60) * apc.rotor.radius_m / apc.operation.speed_of_sound_m_s;
    const after = await hint();
    console.log(`apc-10x7sf after a = 200 m/s in bo105-hover: ${after} (Ω R / a = ${mach})`);
    assert.ok(after.includes(`M_tip ${mach.toPrecision(3)}`), after);
    assert.deepEqual(p.problems, []);
  } finally {
    await browser.close();
    await server.close();
  }
});
