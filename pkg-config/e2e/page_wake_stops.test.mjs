//! A semi-empirical wake whose C_T iteration leaves its formulas stops with the reason on
//! the page (issue 12): `bo105-hover` with Kocurek & Tangler's shape at 0° collective,
//! shrunk (12 sections, 10°, 8 wake revolutions, up to 30 revolutions) as
//! `wake_kocurek_tangler` runs it natively: the first revolution's C_T is under the
//! formulas' C_T0 = 0.00084 and the run stops there (at 5° the shape now converges: issue
//! 24 holds the tip-vortex split at the peak of the rotor's BEMT loading). The
//! page shows the engine's reason for each model that stops (USLL and LL both stop, in
//! either order: each keeps its line; the revolution, the C_T and the edge, no section: it
//! concerns the whole rotor), keeps the summary of the revolutions run, and writes the
//! revolutions run with two decimals.
import { test } from "node:test";
import assert from "node:assert/strict";
import { fillField, lightenRotorCase, summaryValues, waitRunEnd, withPresetPage } from "./page_harness.mjs";

test("a semi-empirical wake that leaves its formulas stops with the reason", { timeout: 300_000 }, async () => {
  await withPresetPage("bo105-hover", async (p) => {
    await p.selectOption('.field[data-path="solver.prescribed_wake"] select', "kocurek-tangler");
    await fillField(p, "solver.convergence_tolerance", "");
    await fillField(p, "operation.collective_deg", "0");
    await lightenRotorCase(p, { revolutions: "30", wakeRevolutions: "8", sections: "12", azimuthStepDeg: "10" });
    await p.click("#run-btn");
    await waitRunEnd(p, 240_000);
    const message = await p.locator("#message").textContent();
    console.log(message.trim());
    assert.match(message, /USLL stopped: step \d+: Kocurek & Tangler's prescribed wake left its range: the mean thrust coefficient of revolution \d+, -?[\d.]+, is at or below 0\.00084/);
    assert.match(message, /(^|\s)LL stopped: step \d+: Kocurek & Tangler's prescribed wake left its range: the mean thrust coefficient of revolution \d+, -?[\d.]+, is at or below 0\.00084/);
    assert.doesNotMatch(message, /section/);
    const shown = await summaryValues(p);
    const convergence = await p.locator('#summary-table tbody tr[data-quantity="convergence"] td').allTextContents();
    console.log(`wake convergence: ${JSON.stringify(convergence)}`);
    for (const m of ["usll", "ll"]) assert.ok(Number.isFinite(shown.mean_thrust_n[m]), `${m}: the summary keeps the revolutions run`);
    const cells = convergence.filter((c) => /rev/.test(c));
    assert.equal(cells.length, 2, JSON.stringify(convergence));
    // It stops in its first revolution: "0.97 rev: too short to tell" (two decimals).
    for (const c of cells) assert.match(c, /(after )?\d+(\.\d\d)? rev/, c);
    assert.deepEqual(p.problems, []);
  });
});
