//! Issue 26 item 6: measured data drawn as markers on the plots. A preset with shipped
//! measurements is offered them (the engine's presets_json `measured_data`, its data files
//! compiled in): apc-10x7sf's UIUC points on the J sweep's C_T, C_P and η plots, before and
//! after a sweep; Knight & Hefner's on the collective sweep's C_T and C_P. A CSV of one's own
//! (r/R and circulation) dropped on the card goes on the spanwise circulation plot; a bad one
//! is refused with its line, as the engine's reader says.
import { test } from "node:test";
import assert from "node:assert/strict";
import path from "node:path";
import { choosePreset, lightenRotorCase, outDir, setSweep, waitRunEnd, withPresetPage } from "./page_harness.mjs";

/** Sweep plot `i`'s measured series: { key, label, points: [[x, y]] } (the points uPlot holds, nulls dropped). */
const sweepMeasured = (p, i) => p.evaluate((i) => {
  const plot = window.ulltPage.sweepPanel.plots[i];
  return plot.models.map((key, j) => ({ key, j })).filter(({ key }) => key.startsWith("meas:")).map(({ key, j }) => ({
    key,
    label: plot.u.series[j + 1].label,
    points: Array.from(plot.u.data[0]).map((x, k) => [x, plot.u.data[j + 1][k]]).filter(([, y]) => y != null),
  }));
}, i);

/** The engine's shipped set of a preset. */
const shipped = (p, name) => p.evaluate((n) => JSON.parse(window.ulltPage.engine.presets_json()).find((x) => x.name === n).measured_data, name);

/** Drops a file with `text` on the Measured data card. */
const dropOnCard = (p, name, text) => p.evaluate(([name, text]) => {
  const dt = new DataTransfer();
  dt.items.add(new File([text], name, { type: "text/csv" }));
  const card = document.querySelector("#measured-card");
  for (const type of ["dragenter", "dragover", "drop"]) card.dispatchEvent(new DragEvent(type, { dataTransfer: dt, bubbles: true, cancelable: true }));
}, [name, text]);

test("measured points on the sweep and spanwise plots; a bad CSV refused with its line", { timeout: 300_000 }, async () => {
  await withPresetPage("knight-hefner-4b", async (p) => {
    // Knight & Hefner: the collective sweep's C_T and C_P plots get the 4-bladed rotor's 13 rows.
    const [kh] = await shipped(p, "knight-hefner-4b");
    await p.selectOption("#sweep-param", "collective_deg");
    const khAxes = await p.evaluate(() => window.ulltPage.sweepPanel.axes.map((a) => a.y.value));
    assert.deepEqual(khAxes, ["ct", "figure_of_merit", "cp"]);
    const ct = await sweepMeasured(p, 0);
    assert.equal(ct.length, 1, "one shipped set");
    assert.deepEqual(ct[0].points.map(([x]) => x), kh.x);
    assert.equal(ct[0].points[8][1], 0.004905, "8 deg: the preset's measured C_T");
    assert.equal((await sweepMeasured(p, 2))[0].points[8][1], 0.00046);
    assert.deepEqual(await sweepMeasured(p, 1), [], "no measured FM against C_T");

    await choosePreset(p, "apc-10x7sf");
    const [apc] = await shipped(p, "apc-10x7sf");
    assert.equal(apc.abscissa, "j");
    assert.equal(apc.x.length, 17);
    // Offered, ticked, on the J sweep's plots before any sweep.
    await p.selectOption("#sweep-param", "j");
    const offered = p.locator('#measured-list li[data-origin="shipped"] input');
    assert.equal(await offered.isChecked(), true);
    const want = (q) => apc.x.map((x, k) => [x, apc.columns.find(([n]) => n === q)[1][k]]).sort((a, b) => a[0] - b[0]);
    const axes = await p.evaluate(() => window.ulltPage.sweepPanel.axes.map((a) => a.y.value));
    assert.deepEqual(axes, ["ct_propeller", "cp_propeller", "efficiency"]);
    for (const [i, q] of axes.entries()) {
      const [m] = await sweepMeasured(p, i);
      assert.ok(m, `plot ${i} (${q}) has the measured set`);
      assert.deepEqual(m.points, want(q), `plot ${i}: the engine's ${q} points`);
      assert.match(m.label, /UIUC Propeller Database/);
    }

    // A sweep over part of the range: the markers stay beside the curves.
    await lightenRotorCase(p, { sections: "8", revolutions: "2", azimuthStepDeg: "15", wakeRevolutions: "1" });
    await setSweep(p, { parameter: "j", start: "0.2", stop: "0.5", step: "0.15", models: ["bemt", "usll"] });
    await p.click("#sweep-run-btn");
    await p.waitForFunction(() => ["done", "cancelled"].includes(document.body.dataset.sweepState), null, { timeout: 240_000 });
    const after = await sweepMeasured(p, 0);
    assert.deepEqual(after[0].points, want("ct_propeller"));
    const curve = await p.evaluate(() => {
      const plot = window.ulltPage.sweepPanel.plots[0];
      const j = plot.models.indexOf("bemt") + 1;
      return plot.u.data[j].filter((y) => y != null).length;
    });
    assert.equal(curve, 3, "BEMT's three points");
    await p.locator("#sweep-plot-a").screenshot({ path: path.join(outDir(), "page-measured-sweep-apc.png") });

    // Unticked: gone from the plots.
    await offered.uncheck();
    assert.deepEqual(await sweepMeasured(p, 0), []);
    await offered.check();

    // A bad file: refused with the engine's line and column; nothing drawn from it.
    await dropOnCard(p, "bad.csv", "J,CT,CP\n0.1,0.14,0.07\n0.2,x,0.07\n");
    await p.waitForFunction(() => document.querySelector("#measured-status").dataset.state === "error");
    assert.equal(await p.locator("#measured-status").textContent(), "bad.csv was not read: line 3: expected a number in column 2 (ct), found 'x'");
    assert.equal(await p.locator("#measured-status").getAttribute("data-line"), "3");
    assert.equal(await p.locator('#measured-list li[data-origin="file"]').count(), 0);
    assert.equal(await p.locator("#message").isHidden(), true, "the page did not take it for a case file");

    // A spanwise CSV of one's own: on the circulation plot after a run.
    await p.click("#run-btn");
    assert.equal(await waitRunEnd(p), "done");
    const csv = "# my measurement\nr/R,circulation_m2_s\n0.4,0.06\n0.6,0.09\n0.8,0.1\n0.95,0.07\n";
    await dropOnCard(p, "mine.csv", csv);
    await p.waitForFunction(() => document.querySelector("#measured-status").dataset.state === "ok");
    assert.match(await p.locator("#measured-status").textContent(), /^mine\.csv: 4 points against r\/R: circulation_m2_s/);
    const span = await p.evaluate(() => {
      const plot = window.ulltPage.runPlots.plots.spanA;
      const j = plot.models.indexOf("meas:file-1") + 1;
      return { j, label: plot.u.series[j]?.label, points: Array.from(plot.u.data[0]).map((x, k) => [x, plot.u.data[j][k]]).filter(([, y]) => y != null) };
    });
    assert.ok(span.j > 0, "the circulation plot has the file's series");
    assert.equal(span.label, "measured: mine.csv");
    assert.deepEqual(span.points, [[0.4, 0.06], [0.6, 0.09], [0.8, 0.1], [0.95, 0.07]]);
    assert.equal(await p.evaluate(() => window.ulltPage.runPlots.plots.spanB.models.some((m) => m.startsWith("meas:"))), false, "not on the lift plot");
    await p.locator("#plot-span-a").screenshot({ path: path.join(outDir(), "page-measured-span.png") });

    assert.deepEqual(p.problems, []);
  });
});
