//! Issue 26 item 5: units chosen once (the Units menu: SI, US customary in feet or inches).
//! Every field, plot axis, summary cell and CSV header shows the unit chosen; the case stays
//! SI: switching units leaves it bit for bit, a value typed in a US unit is the double
//! nearest to the exact SI product (expectations: Python's `float(Fraction(...))`, correctly
//! rounded, of the NIST SP 811 factors), and the share link, SI, reproduces the run to the bit.
import { test } from "node:test";
import assert from "node:assert/strict";
import path from "node:path";
import { readFile } from "node:fs/promises";
import { choosePreset, fillField, formCaseJson, launchBrowser, lightenRotorCase, newPage, outDir, pageUrl, sameBits, servePage, summaryValues, waitReady, waitRunEnd } from "./page_harness.mjs";

const LBF = 4.4482216152605; // N (NIST SP 811)
const IN = 0.0254; // m
const HP = 745.69987158227022; // W
/** 1 lbf·in in N·m: the double nearest to the exact product (Python: float(Fraction("4.4482216152605") * Fraction("0.0254"))); 4.4482216152605 * 0.0254 in doubles is 0.11298482902761668. */
const LBF_IN = 0.1129848290276167;

/** Every field's unit as shown: { path: text of its unit (the select's value for a menu) }. */
const fieldUnits = (p) => p.evaluate(() => Object.fromEntries([...document.querySelectorAll("#case-form .field")].map((f) => {
  const sel = f.querySelector(".unit select");
  return [f.dataset.path, sel ? sel.value : f.querySelector(".unit")?.textContent ?? ""];
})));

async function download(p, button) {
  const [dl] = await Promise.all([p.waitForEvent("download"), p.click(button)]);
  return readFile(await dl.path(), "utf8");
}

test("units: shown everywhere, typed exactly, the case and the link SI", { timeout: 600_000 }, async () => {
  const server = await servePage();
  const browser = await launchBrowser();
  try {
    const a = await newPage(browser);
    await a.goto(pageUrl(server.url));
    await waitReady(a);
    await choosePreset(a, "apc-10x7sf");
    const si = await formCaseJson(a);
    assert.deepEqual((await fieldUnits(a))["rotor.radius_m"], "m");

    // US customary, inches: the case is the same bits; every dimensional field says so.
    await a.selectOption("#units-select", "us-in");
    await a.waitForFunction(() => document.querySelector('.field[data-path="rotor.radius_m"] .unit')?.textContent === "in");
    assert.equal(await formCaseJson(a), si, "switching units leaves the case as it was");
    const u = await fieldUnits(a);
    const want = {
      "rotor.radius_m": "in", "rotor.root_cutout_m": "in", "rotor.chord_m": "in", "rotor.twist_deg_per_m": "deg/in", "rotor.twist_zero_station_m": "in",
      "rotor.chord_table_m": "r (in), c (in)", "rotor.twist_table_deg": "r (in), θ (deg)", "operation.axial_speed_m_s": "ft/s",
      "operation.air_density_kg_m3": "slug/ft³", "operation.speed_of_sound_m_s": "ft/s", "solver.kinematic_viscosity_m2_s": "ft²/s", "operation.rpm": "rpm",
    };
    for (const [k, v] of Object.entries(want)) assert.equal(u[k], v, k);
    const si_left = Object.entries(u).filter(([, t]) => /(^|[ (])(m|m\/s|kg\/m³|m²\/s|deg\/m)([ )]|$)/.test(t));
    assert.deepEqual(si_left, [], "no field shows an SI unit");
    assert.equal(await a.inputValue('.field[data-path="rotor.radius_m"] input'), "5", "R = 0.127 m shows as 5 in");
    assert.match(await a.locator('.field[data-path="rotor.radius_m"] label').getAttribute("title"), /\[0\.393701, 1968\.5\] in/, "the accepted range in inches");
    assert.match(await a.locator('.harmonics[data-path="motion.flap"] h4').textContent(), /Flap/);
    await a.click('.harmonics[data-path="motion.flap"] h4 button');
    assert.equal(await a.locator('.harmonics[data-path="motion.flap"] input').first().getAttribute("aria-label"), "tip amplitude (in)");
    await a.click('.harmonics[data-path="motion.flap"] .harmonic-row button[aria-label="remove"]');

    // Typed in US units: the double nearest to the exact SI product, converted once.
    await fillField(a, "rotor.radius_m", "3");
    await fillField(a, "operation.air_density_kg_m3", "0.0023769");
    await fillField(a, "operation.speed_of_sound_m_s", "1116.4");
    let c = JSON.parse(await formCaseJson(a));
    assert.equal(c.rotor.radius_m, 0.0762, "3 in = 0.0762 m exactly (3 × 0.0254 in doubles is 0.07619999999999999)");
    assert.notEqual(3 * IN, 0.0762);
    assert.equal(c.operation.air_density_kg_m3, 1.225003913438788, "0.0023769 slug/ft³ (Python: float(Fraction('0.0023769') * lbf / ft**4))");
    assert.equal(c.operation.speed_of_sound_m_s, 340.27872, "1116.4 ft/s");
    await a.selectOption('.field[data-path="operation.axial_speed_m_s"] select', "kn");
    await fillField(a, "operation.axial_speed_m_s", "200");
    c = JSON.parse(await formCaseJson(a));
    assert.equal(c.operation.axial_speed_m_s, 102.88888888888889, "200 kn: the nearest double to 200 × 1852/3600 (200 × (1852/3600) in doubles is 1 ulp off)");
    await a.selectOption('.field[data-path="operation.axial_speed_m_s"] select', "ft/s");
    await fillField(a, "operation.axial_speed_m_s", "50");
    await a.selectOption('.field[data-path="operation.rpm"] select', "rad/s");
    await fillField(a, "operation.rpm", "500");
    c = JSON.parse(await formCaseJson(a));
    assert.equal(c.operation.axial_speed_m_s, 15.24);
    assert.equal(c.operation.rpm, 500 * (30 / Math.PI), "rad/s: times the double nearest 30/π");

    // The engine's range error at a field shown in inches adds the range in inches.
    await fillField(a, "rotor.radius_m", "0.1");
    await a.waitForFunction(() => document.querySelector('.field[data-path="rotor.radius_m"] .field-error').textContent !== "");
    assert.match(await a.locator('.field[data-path="rotor.radius_m"] .field-error').textContent(), /\(accepted: \[0\.393701, 1968\.5\] in\)$/);

    // The sweep: its range typed in ft/s goes to the engine (and the link) as SI values; its axes in US units.
    await a.selectOption("#sweep-param", "axial_speed_m_s");
    assert.equal(await a.locator("#sweep-unit").textContent(), "ft/s");
    await a.fill("#sweep-start", "0");
    await a.fill("#sweep-stop", "100");
    await a.fill("#sweep-step", "50");
    assert.equal(await a.evaluate(() => window.ulltPage.sweepPanel.spec().range), "0,15.24,30.48");
    const sweepAxes = await a.evaluate(() => window.ulltPage.sweepPanel.plots.map((p) => [p.spec.xLabel, p.spec.yLabel]));
    assert.equal(sweepAxes[0][0], "Axial speed V∞ (ft/s)");
    await a.selectOption("#sweep-plot-a .sweep-y", "thrust_n");
    assert.equal(await a.evaluate(() => window.ulltPage.sweepPanel.plots[0].spec.yLabel), "mean thrust T (lbf)");

    // Back to the preset, a light run, in US units (inches).
    await choosePreset(a, "apc-10x7sf");
    await lightenRotorCase(a, { sections: "8", revolutions: "2", azimuthStepDeg: "15", wakeRevolutions: "1" });
    await a.click("#run-btn");
    assert.equal(await waitRunEnd(a), "done");
    const caseRun = await formCaseJson(a);
    const res = await a.evaluate(() => window.ulltPage.run.results);
    const models = Object.keys(res);

    // Plot axes.
    const yLabels = await a.evaluate(() => Object.fromEntries(Object.entries(window.ulltPage.runPlots.plots).map(([k, p]) => [k, p.spec?.yLabel])));
    assert.deepEqual(yLabels, { a: "thrust T (lbf)", b: "torque Q (lbf·in)", spanA: "Γ (ft²/s)", spanB: "lift (lbf/in)", spanC: "induced angle ε (deg, + down)", spanD: "induced inflow v (ft/s, + down)" });
    const plotted = await a.evaluate((m) => Array.from(window.ulltPage.runPlots.plots.a.u.data[1 + window.ulltPage.runPlots.plots.a.models.indexOf(m)]), models[0]);
    // The models' histories end where each converged (a lifting line started at its solved
    // steady state after one revolution): past its end a curve has no points.
    assert.equal(plotted.filter((y) => y != null).at(-1), res[models[0]].thrust_n.at(-1) / LBF, "the thrust curve in lbf");

    // Summary cells: the labels name the unit, each cell the SI value over the factor.
    const labels = await a.evaluate(() => Object.fromEntries([...document.querySelectorAll("#summary-table tbody tr")].map((tr) => [tr.dataset.quantity, tr.cells[0].textContent])));
    assert.equal(labels.mean_thrust_n, "Mean thrust T (lbf)");
    assert.equal(labels.mean_torque_nm, "Mean torque Q (lbf·in)");
    assert.equal(labels.mean_power_w, "Mean power P (hp)");
    assert.match(labels.measured_ct_propeller, /^measured 0\.09680 \(UIUC/);
    const v = await summaryValues(a);
    for (const m of models) {
      assert.equal(v.mean_thrust_n[m], res[m].mean_last_rev.thrust_n / LBF, `${m} thrust in lbf`);
      assert.equal(v.mean_torque_nm[m], res[m].mean_last_rev.torque_nm / LBF_IN, `${m} torque in lbf·in`);
      assert.equal(v.mean_power_w[m], res[m].mean_last_rev.power_w / HP, `${m} power in hp`);
    }
    await a.locator("#summary-table").screenshot({ path: path.join(outDir(), "page-units-summary-us.png") });

    // Export headers: the unit chosen; values in it. The result JSON stays SI.
    const hist = (await download(a, "#export-csv-btn")).split("\n");
    const head = hist[0].split(",");
    assert.ok(head.includes(`${models[0]}_thrust_lbf`) && head.includes(`${models[0]}_torque_lbf_in`) && head.includes(`${models[0]}_power_hp`), hist[0]);
    assert.ok(!head.some((h) => /_(n|nm|w)$/.test(h)), `no SI column: ${hist[0]}`);
    // The last row that has this model's cell (a history that ends before the others' leaves
    // its cells empty past its end).
    const col = head.indexOf(`${models[0]}_thrust_lbf`);
    const last = hist.slice(1).map((l) => l.split(",")).filter((r) => r[col] !== undefined && r[col] !== "").at(-1);
    assert.equal(Number(last[col]), res[models[0]].thrust_n.at(-1) / LBF);
    const span = (await download(a, "#export-span-csv-btn")).split("\n");
    assert.equal(span[1], "model,r_over_radius,r_in,circulation_ft2_s,lift_lbf_per_in,induced_angle_deg,induced_inflow_ft_s,thrust_lbf_per_in,torque_lbf_in_per_in");
    const json = JSON.parse(await download(a, "#export-json-btn"));
    assert.equal(json.models[models[0]].mean_last_rev.thrust_n, res[models[0]].mean_last_rev.thrust_n, "the result JSON is SI");

    // The link is SI and reproduces the run to the bit, in a page that shows SI.
    await a.click("#copy-link-btn");
    await a.waitForFunction(() => document.querySelector("#share-url").value.includes("#v=1&c="));
    const link = await a.inputValue("#share-url");
    const b = await newPage(browser);
    await b.goto(link);
    assert.equal(await waitRunEnd(b), "done");
    assert.equal(await b.inputValue("#units-select"), "si", "a fresh browser shows SI");
    assert.equal(await formCaseJson(b), caseRun, "the link's case is the SI case");
    const resB = await b.evaluate(() => window.ulltPage.run.results);
    for (const m of models) {
      sameBits(resB[m].thrust_n, res[m].thrust_n, `${m} thrust`);
      sameBits(resB[m].torque_nm, res[m].torque_nm, `${m} torque`);
    }
    const vb = await summaryValues(b);
    for (const m of models) assert.equal(vb.mean_thrust_n[m], res[m].mean_last_rev.thrust_n, "SI cells in SI");

    // The choice is kept for the next visit (this browser context), in feet too.
    await a.selectOption("#units-select", "us-ft");
    await a.waitForFunction(() => document.querySelector("#summary-table tbody tr")?.cells[0].textContent === "Mean thrust T (lbf)");
    assert.equal(await a.evaluate(() => window.ulltPage.runPlots.plots.b.spec.yLabel), "torque Q (lbf·ft)");
    assert.equal((await fieldUnits(a))["rotor.radius_m"], "ft");
    await a.reload();
    await waitReady(a);
    assert.equal(await a.inputValue("#units-select"), "us-ft");
    assert.deepEqual(a.problems, []);
    assert.deepEqual(b.problems, []);
  } finally {
    await browser.close();
    await server.close();
  }
});
