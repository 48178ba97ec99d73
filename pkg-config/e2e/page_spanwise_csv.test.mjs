//! Issue 26 item 6: the spanwise CSV (Export, Spanwise (CSV)). One row per model and section,
//! the units in the header; every column is the result JSON's own numbers, written in full
//! (String(x), which reads back to the same double): a rotor's means over each model's
//! analysis window (span_mean_last_rev: r/R, circulation, lift, induced angle and inflow,
//! dT/dr and dQ/dr of all blades) with
//! the section's radius r_m; a wing's last step (y_m, circulation, lift).
import { test } from "node:test";
import assert from "node:assert/strict";
import { readFile } from "node:fs/promises";
import { choosePreset, fillField, lightenRotorCase, waitRunEnd, withPresetPage } from "./page_harness.mjs";

async function download(p, button) {
  const [dl] = await Promise.all([p.waitForEvent("download"), p.click(button)]);
  return { name: dl.suggestedFilename(), text: await readFile(await dl.path(), "utf8") };
}

/** The CSV's header and rows (the `#` lines apart). */
function parse(text) {
  const lines = text.trimEnd().split("\n");
  const comments = lines.filter((l) => l.startsWith("#"));
  const [head, ...rows] = lines.filter((l) => !l.startsWith("#"));
  return { comments, head: head.split(","), rows: rows.map((r) => r.split(",")) };
}

/** Checks every cell against the JSON: the column's values of each model, by the column's result key. */
function checkColumns(csv, json, columns) {
  const models = Object.keys(json.models);
  let cells = 0;
  for (const m of models) {
    const rows = csv.rows.filter((r) => r[0] === m);
    const entry = json.models[m];
    for (const [col, values] of Object.entries(columns(entry))) {
      const k = csv.head.indexOf(col);
      assert.ok(k > 0, `a column ${col}: ${csv.head}`);
      assert.equal(rows.length, values.length, `${m}: one row per section`);
      rows.forEach((r, i) => {
        assert.equal(r[k], String(values[i]), `${m} ${col} row ${i}: the JSON's number in full`);
        cells++;
      });
    }
  }
  return cells;
}

test("the spanwise CSV is the result JSON's spanwise numbers, units in the header", { timeout: 300_000 }, async () => {
  await withPresetPage("bo105-hover", async (p) => {
    await lightenRotorCase(p, { sections: "8", revolutions: "2", azimuthStepDeg: "15", wakeRevolutions: "1" });
    await p.click("#run-btn");
    assert.equal(await waitRunEnd(p), "done");
    assert.equal(await p.locator("#export-span-csv-btn").isEnabled(), true);
    const json = JSON.parse((await download(p, "#export-json-btn")).text);
    const { name, text } = await download(p, "#export-span-csv-btn");
    assert.equal(name, "bo105-hover-spanwise.csv");
    const csv = parse(text);
    assert.deepEqual(csv.head, ["model", "r_over_radius", "r_m", "circulation_m2_s", "lift_n_per_m", "induced_angle_deg", "induced_inflow_m_s", "thrust_n_per_m", "torque_nm_per_m"]);
    assert.match(csv.comments[0], /^# case "bo105-hover": spanwise means over each model's analysis window \(the result's span_mean_last_rev\)/);
    assert.deepEqual([...new Set(csv.rows.map((r) => r[0]))], Object.keys(json.models), "every model, in the result's order");
    const cells = checkColumns(csv, json, (e) => ({
      r_over_radius: e.span_mean_last_rev.r_over_radius,
      r_m: e.r_m,
      circulation_m2_s: e.span_mean_last_rev.circulation_m2_s,
      lift_n_per_m: e.span_mean_last_rev.lift_n_per_m,
      induced_angle_deg: e.span_mean_last_rev.induced_angle_deg,
      induced_inflow_m_s: e.span_mean_last_rev.induced_inflow_m_s,
      thrust_n_per_m: e.span_mean_last_rev.thrust_n_per_m,
      torque_nm_per_m: e.span_mean_last_rev.torque_nm_per_m,
    }));
    assert.equal(cells, Object.keys(json.models).length * 8 * 8);

    // A wing: its last step against y.
    await choosePreset(p, "wing-elliptic");
    await fillField(p, "solver.sections", "8");
    await fillField(p, "solver.steps", "20");
    await p.waitForFunction(() => !document.querySelector("#run-btn").disabled);
    await p.click("#run-btn");
    assert.equal(await waitRunEnd(p), "done");
    const wjson = JSON.parse((await download(p, "#export-json-btn")).text);
    const wcsv = parse((await download(p, "#export-span-csv-btn")).text);
    assert.deepEqual(wcsv.head, ["model", "y_m", "circulation_m2_s", "lift_n_per_m"]);
    checkColumns(wcsv, wjson, (e) => ({ y_m: e.y_m, circulation_m2_s: e.circulation_m2_s, lift_n_per_m: e.lift_n_per_m }));
    assert.deepEqual(p.problems, []);
  });
});
