//! A propeller as its data come (issue 13 item 6): the apc-10x7sf-uiuc preset, whose blade is the UIUC table [r/R, c/R, β], loads into the form without losing the table, runs on the page to the native numbers, and comes back exactly from a share link; the chord and twist choices move together.
//
// Expectations: the preset's JSON from `ullt preset apc-10x7sf-uiuc` (the form's case equals it,
// deep); the native `ullt run` of the case the page ran (mean thrust and propeller C_T,
// C_P, η, 1e-6 relative, as page_bo105_native); the sender's page for the link (exact).
import { test } from "node:test";
import assert from "node:assert/strict";
import path from "node:path";
import {
  choosePreset, formCaseJson, launchBrowser, lightenRotorCase, native, nativeRun, newPage, outDir, pageUrl, relDiff,
  servePage, shareHash, summaryValues, waitReady, waitRunEnd,
} from "./page_harness.mjs";

const TOL = 1e-6;

const checked = (page, name) => page.evaluate((n) => document.querySelector(`input[name="choice-${n}"]:checked`)?.value, name);

test("apc-10x7sf-uiuc: the UIUC table in the form, a run equal to native, a link back", { timeout: 900_000 }, async () => {
  const server = await servePage();
  const browser = await launchBrowser();
  try {
    const page = await newPage(browser);
    await page.goto(pageUrl(server.url));
    await waitReady(page);
    await choosePreset(page, "apc-10x7sf-uiuc");
    const preset = JSON.parse(native(["preset", "apc-10x7sf-uiuc"]));
    assert.deepEqual(JSON.parse(await formCaseJson(page)), preset, "the form holds the preset, table and all");
    assert.deepEqual([await checked(page, "chord"), await checked(page, "twist"), await checked(page, "collective")], ["uiuc", "uiuc", "none"]);
    const table = await page.inputValue('.field[data-path="rotor.geometry_table"] textarea');
    assert.equal(table.split("\n")[0], "0.15, 0.109, 34.86", "the table's first row as the UIUC file has it");

    // The chord and the twist choices move together: leaving the table resets both.
    await page.click("#c-chord-constant");
    assert.deepEqual([await checked(page, "chord"), await checked(page, "twist")], ["constant", "linear"]);
    await page.click("#c-twist-uiuc");
    assert.deepEqual([await checked(page, "chord"), await checked(page, "twist")], ["uiuc", "uiuc"]);
    assert.deepEqual(JSON.parse(await formCaseJson(page)), preset, "nothing lost on the way");

    await lightenRotorCase(page, { revolutions: "3", wakeRevolutions: "2", sections: "12", azimuthStepDeg: "10" });
    const caseJson = await formCaseJson(page);
    await page.click("#run-btn");
    assert.equal(await waitRunEnd(page), "done", await page.locator("#message").textContent());
    const shown = await summaryValues(page);
    const { result } = nativeRun(caseJson, "apc-10x7sf-light");
    for (const m of JSON.parse(caseJson).solver.models) {
      const r = result.models[m];
      const pairs = [
        ["mean_thrust_n", r.mean_last_rev.thrust_n],
        ["ct_propeller", r.coefficients.ct_propeller],
        ["cp_propeller", r.coefficients.cp_propeller],
        ["efficiency", r.coefficients.efficiency],
      ];
      for (const [q, want] of pairs) {
        const got = shown[q]?.[m];
        console.log(`${m} ${q}: page ${got}, native ${want}`);
        assert.ok(relDiff(got, want) <= TOL, `${m} ${q}: page ${got} vs native ${want}`);
      }
    }
    // A small propeller's loads keep 4 significant digits in the summary's text (2.64 N
    // would read "2.6" at the table's one decimal for newtons).
    const thrustText = await page.locator('#summary-table tr[data-quantity="mean_thrust_n"] td[data-model="usll"]').textContent();
    assert.equal(thrustText, shown.mean_thrust_n.usll.toPrecision(4));
    await page.screenshot({ path: path.join(outDir(), "page_propeller.png"), fullPage: true });

    // The same case from a share link, in a fresh page: the form comes back exactly and runs.
    const b = await newPage(browser);
    await b.goto(pageUrl(server.url, shareHash(caseJson)));
    assert.equal(await waitRunEnd(b), "done");
    assert.equal(await formCaseJson(b), caseJson, "the link restored the case exactly");
    assert.deepEqual((await summaryValues(b)).ct_propeller, shown.ct_propeller);
    assert.deepEqual(page.problems, []);
    assert.deepEqual(b.problems, []);
  } finally {
    await browser.close();
    await server.close();
  }
});
