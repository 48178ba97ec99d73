//! Trim and chained sweeps on the page (issue 26 items 4, 7, 8): a light bo105-hover trimmed
//! to 3254 N by collective and a light apc-10x7sf trimmed to a thrust by rpm, set in the
//! form, reach the target within the trim's tolerance (5e-4 < 0.1%) and equal `ullt run` of
//! the same case to the bit (trimmed control, residual, runs, mean thrust); a collective
//! sweep of 8 points (4 chains of 2: every second point continued from its neighbour)
//! equals `ullt sweep` to the bit; the sweep panel opens apc-10x7sf's J at the engine's
//! default range, 0 to past the windmill point (0:0.9:0.1).
import { test } from "node:test";
import assert from "node:assert/strict";
import path from "node:path";
import { writeFileSync } from "node:fs";
import { choosePreset, fillField, formCaseJson, launchBrowser, lightenRotorCase, native, nativeRun, newPage, outDir, pageUrl, servePage, setSweep, waitReady, waitRunEnd } from "./page_harness.mjs";

const waitSweep = (p) => p.waitForFunction(() => ["done", "cancelled"].includes(document.body.dataset.sweepState), null, { timeout: 600_000, polling: 100 });

/** Checks exactly `models` in the form. */
async function setModels(page, models) {
  for (const m of ["usll", "ll", "bemt", "uvlm"]) {
    const box = page.locator(`.field[data-path="solver.models"] input[value="${m}"]`);
    if (await box.count()) await box.setChecked(models.includes(m));
  }
}

/** Sets the form's trim. */
async function setTrim(page, { target, value, by }) {
  await page.click("#c-trim-target");
  await page.selectOption('.field[data-path="operation.trim.target"] select', target);
  await fillField(page, "operation.trim.value", value);
  await page.selectOption('.field[data-path="operation.trim.by"] select', by);
  await page.waitForFunction(() => !document.querySelector("#run-btn").disabled, null, { timeout: 10_000 });
}

/** Runs the form's case on the page and natively; checks the trims are the same bits. */
async function runBoth(page, name, target, value) {
  const caseJson = await formCaseJson(page);
  assert.deepEqual(JSON.parse(caseJson).operation.trim, { target, value: Number(value), by: JSON.parse(caseJson).operation.trim.by });
  await page.click("#run-btn");
  assert.equal(await waitRunEnd(page), "done", await page.locator("#message").textContent());
  const results = await page.evaluate(() => window.ulltPage.run.results);
  const { result } = nativeRun(caseJson, name);
  for (const m of JSON.parse(caseJson).solver.models) {
    const [a, b] = [results[m], result.models[m]];
    console.log(`${name} ${m}: page ${JSON.stringify(a.trim)}`);
    assert.ok(a.trim.reached && Math.abs(a.trim.residual) <= 5e-4, `${m}: ${JSON.stringify(a.trim)}`);
    assert.deepEqual(a.trim, b.trim, `${m}: the trim, page = native`);
    assert.equal(a.mean_last_rev.thrust_n, b.mean_last_rev.thrust_n, `${m}: thrust`);
    assert.equal(a.mean_last_rev.torque_nm, b.mean_last_rev.torque_nm, `${m}: torque`);
  }
}

test("trim on the page equals ullt run; chained sweep equals ullt sweep; default J range", { timeout: 1_200_000 }, async () => {
  const server = await servePage();
  const browser = await launchBrowser();
  try {
    const p = await newPage(browser);
    await p.goto(pageUrl(server.url));
    await waitReady(p);

    // BO-105 to the measured 3254 N by collective.
    await choosePreset(p, "bo105-hover");
    await lightenRotorCase(p, { revolutions: "12", wakeRevolutions: "3", sections: "12", azimuthStepDeg: "10" });
    await setModels(p, ["ll", "bemt"]);
    await setTrim(p, { target: "thrust_n", value: "3254", by: "collective_deg" });
    await runBoth(p, "trim-bo105", "thrust_n", "3254");
    await p.screenshot({ path: path.join(outDir(), "page_trim_bo105.png"), fullPage: true });

    // A chained collective sweep of the light BO-105, untrimmed.
    await p.click("#c-trim-none");
    const spec = { parameter: "collective_deg", start: "5", stop: "12", step: "1", models: ["ll"] };
    await setSweep(p, spec);
    await p.click("#sweep-run-btn");
    await waitSweep(p);
    assert.equal(await p.evaluate(() => document.body.dataset.sweepState), "done");
    const rows = await p.evaluate(() => window.ulltPage.sweep().rows.map((r) => ({ value: r.value, model: r.model, thrust: r.result.mean_last_rev.thrust_n, revs: r.result.convergence.revolutions_run })));
    assert.equal(rows.length, 8);
    const file = path.join(outDir(), "trim-sweep-case.json");
    writeFileSync(file, await formCaseJson(p));
    const nat = JSON.parse(native(["sweep", file, "--vary", "collective_deg=5:12:1", "--models", "ll"]));
    assert.equal(nat.stats.chains, 4);
    for (const pt of nat.points) {
      const row = rows.find((r) => r.value === pt.value && r.model === "ll");
      assert.ok(row, `page has ${pt.value}`);
      assert.equal(row.thrust, pt.models.ll.mean_last_rev.thrust_n, `T at ${pt.value}: page = native`);
      assert.equal(row.revs, pt.models.ll.convergence.revolutions_run, `revolutions at ${pt.value}`);
    }
    console.log(`sweep revolutions: ${rows.map((r) => `${r.value}:${r.revs}`).join(" ")}`);

    // The propeller: the sweep panel's J opens at the engine's default; a trim by rpm.
    await choosePreset(p, "apc-10x7sf");
    await p.selectOption("#sweep-param", "j");
    const range = await p.evaluate(() => ["start", "stop", "step"].map((k) => document.querySelector(`#sweep-${k}`).value).join(":"));
    assert.equal(range, "0:0.9:0.1");
    await lightenRotorCase(p, { revolutions: "12", wakeRevolutions: "3", sections: "12", azimuthStepDeg: "10" });
    await setModels(p, ["ll", "bemt"]);
    await setTrim(p, { target: "thrust_n", value: "8", by: "rpm" });
    await runBoth(p, "trim-apc", "thrust_n", "8");
    await p.screenshot({ path: path.join(outDir(), "page_trim_apc.png"), fullPage: true });
    assert.deepEqual(p.problems, []);
  } finally {
    await browser.close();
    await server.close();
  }
});
