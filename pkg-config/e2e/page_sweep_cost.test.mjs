//! Issue 27, item 1: a sweep on first use. Before it starts the sweep is priced by the
//! engine's cost model (every point's case through `estimate_json`, beside Run sweep); it
//! asks first by Run's rule (above the catalog's `page_asks_above_s` on this page, where
//! it used to ask only above `ullt sweep`'s 600 s natively); its progress shows a time left
//! from the start (it sat at "0/33 runs done" with none); and the points whose run did not
//! converge (the engine's `convergence.converged`) are drawn as hollow markers, listed in a
//! note and counted when the sweep is done. A single run that did not converge has its
//! summary column marked and a note under the table.
import { test } from "node:test";
import assert from "node:assert/strict";
import path from "node:path";
import { choosePreset, lightenRotorCase, outDir, setSweep, waitRunEnd, withPresetPage } from "./page_harness.mjs";

const waitSweep = (p) => p.waitForFunction(() => ["done", "cancelled"].includes(document.body.dataset.sweepState), null, { timeout: 600_000, polling: 100 });

/** The sweep's estimate as the page shows it, and the engine's own sum over the points (natively). */
async function sweepPrice(p, spec) {
  return p.evaluate((sp) => {
    const page = window.ulltPage;
    const base = page.form.readCase().caseObj;
    base.solver.models = sp.models;
    let native = 0;
    for (const v of Array.from(page.engine.sweep_values(`${sp.start}:${sp.stop}:${sp.step}`))) {
      const e = JSON.parse(page.engine.estimate_json(page.engine.sweep_point_case(JSON.stringify(base), sp.parameter, v)));
      for (const m of sp.models) native += e.models[m].seconds;
    }
    const costs = JSON.parse(page.engine.catalog_json()).costs;
    return { shown: document.querySelector("#sweep-estimate")?.textContent ?? "", native, costs };
  }, spec);
}

test("a sweep is priced before it starts, asks by Run's rule, shows time left, marks points that did not converge", { timeout: 900_000 }, async () => {
  await withPresetPage("bo105-hover", async (p) => {
    // A light case of half a revolution: too short for the convergence test (a change of
    // the mean over a revolution; the lifting lines start at their solved steady state
    // and converge in 1), so the engine says the points did not converge.
    await lightenRotorCase(p, { revolutions: "0.5" });
    const spec = { parameter: "collective_deg", start: "0", stop: "8", step: "4", models: ["ll", "bemt"] };
    await setSweep(p, spec);
    // The estimate follows the controls: 3 points × 2 models.
    await p.waitForFunction(() => /^6 runs · estimate: /.test(document.querySelector("#sweep-estimate")?.textContent ?? ""), null, { timeout: 10_000 });

    await p.click("#sweep-run-btn");
    await waitSweep(p);
    const out = await p.evaluate(() => {
      const s = window.ulltPage.sweep();
      return {
        rows: s.rows.map((r) => ({ value: r.value, model: r.model, converged: r.result.convergence?.converged })),
        status: document.querySelector("#sweep-status").textContent,
        note: document.querySelector("#sweep-converged-note").hidden ? "" : document.querySelector("#sweep-converged-note").textContent,
        hollow: [...document.querySelectorAll("#sweep-panel .plot-card")].map((c) => c.dataset.hollow ?? ""),
        legend: [...document.querySelectorAll("#sweep-plot-a .u-legend .u-series")].map((e) => e.textContent.trim()),
      };
    });
    const bad = out.rows.filter((r) => r.converged === false);
    console.log(`not converged: ${JSON.stringify(bad)}; status: ${out.status}`);
    assert.ok(bad.length > 0, "the light case leaves some points unconverged (the check is not empty)");
    assert.match(out.status, new RegExp(`${bad.length} of ${out.rows.length} did not converge`), out.status);
    assert.match(out.note, /Hollow markers/);
    // Each plot's hollow series holds exactly the engine's unconverged points, by model (x = the collective on plot a).
    const expected = ["ll", "bemt"]
      .map((m) => [m, bad.filter((r) => r.model === m).map((r) => r.value).sort((a, b) => a - b)])
      .filter(([, v]) => v.length)
      .map(([m, v]) => `${m}:${v.join("/")}`)
      .join(" ");
    assert.equal(out.hollow[0], expected, "plot a's hollow markers are the unconverged points");
    assert.ok(out.legend.some((t) => /not converged/.test(t)), `legend: ${out.legend}`);
    await p.locator("#sweep-panel").screenshot({ path: path.join(outDir(), "page-sweep-cost.png") });

    // Run's rule: a sweep over page_asks_above_s on this page asks, even far below ullt sweep's 600 s natively.
    // The preset at its own resolution: 13 points of USLL and LL.
    await choosePreset(p, "apc-10x7sf");
    await choosePreset(p, "bo105-hover");
    const heavy = { parameter: "collective_deg", start: "0", stop: "12", step: "1", models: ["usll", "ll"] };
    await setSweep(p, heavy);
    await p.waitForFunction(() => /^26 runs · estimate: /.test(document.querySelector("#sweep-estimate")?.textContent ?? ""), null, { timeout: 10_000 });
    const hp = await sweepPrice(p, heavy);
    const pageSeconds = (hp.native * hp.costs.page_slowdown) / Math.min(4, Math.max(2, await p.evaluate(() => navigator.hardwareConcurrency)));
    console.log(`heavy sweep: ${hp.native.toFixed(1)} s natively by the cost model, shown "${hp.shown}"`);
    assert.ok(pageSeconds > hp.costs.page_asks_above_s, `the heavy sweep is over ${hp.costs.page_asks_above_s} s on the page (${pageSeconds})`);
    assert.ok(hp.native < hp.costs.command_line_asks_above_s, "and under ullt sweep's threshold (which the page used to apply)");
    const asked = p.dialogs.length;
    await p.click("#sweep-run-btn");
    await p.waitForFunction(() => document.body.dataset.sweepState === "running");
    assert.equal(p.dialogs.length, asked + 1, "Run sweep asked first");
    assert.match(p.dialogs[asked], /This sweep of 13 points \(26 runs\) is estimated at .* on this page by the cost model/);
    // Time left from the start: before any run of the sweep has finished (polled: a
    // point's LL run, started at its solved steady state, takes about a second here).
    const early = /0\/26 runs done, \d running \(\d+% of the work by the cost model, about .+ left\)/;
    await p.waitForFunction((re) => new RegExp(re).test(document.querySelector("#sweep-status").textContent), early.source, { timeout: 10_000, polling: 50 });
    console.log(`early status: ${await p.locator("#sweep-status").textContent()}`);
    await p.click("#sweep-cancel-btn");
    await waitSweep(p);

    // A single run that did not converge: its column marked, a note under the summary.
    await lightenRotorCase(p, { revolutions: "0.5" });
    await p.click("#run-btn");
    assert.equal(await waitRunEnd(p), "done");
    const single = await p.evaluate(() => ({
      nc: Object.entries(window.ulltPage.run.results).filter(([, r]) => r.convergence?.converged === false).map(([m]) => m),
      heads: [...document.querySelectorAll("#summary-table thead th.not-converged")].map((t) => `${t.textContent} ${getComputedStyle(t, "::after").content}`),
      note: document.querySelector("#summary-converged-note").hidden ? "" : document.querySelector("#summary-converged-note").textContent,
    }));
    assert.ok(single.nc.length > 0, "half a revolution leaves the run unconverged");
    assert.equal(single.heads.length, single.nc.length, `one marked column per unconverged model: ${single.heads}`);
    for (const m of single.nc) assert.ok(single.heads.includes(`${m.toUpperCase()} "not converged"`), `${m}'s column is marked: ${single.heads}`);
    assert.match(single.note, /did not converge/);
    assert.deepEqual(p.problems, []);
  });
});
