//! The rolled-up time-marched free wake on the page (issue 25 item 1): `bo105-pitch-2p` with
//! the wake switched to free and the form's "Free wake roll-up" set to rolled up, USLL
//! alone, lightened (8 sections, 15°, 2 revolutions of wake, 2 revolutions). The case the
//! form makes carries `solver.free_wake_roll_up: true` (a JSON boolean, not the option's
//! text) and leaves it out at the default; the run's thrust and torque histories equal
//! `ullt run`'s of the same case to the bit, its wake drawn; the screenshot
//! `rolled-wake.png` is the wake view at the end.
import { test } from "node:test";
import assert from "node:assert/strict";
import path from "node:path";
import { canvasStats, formCaseJson, nativeRun, outDir, runFreeWake, sameBits, withPresetPage } from "./page_harness.mjs";

test("the rolled-up free wake runs on the page to the bits of the command line, its wake drawn", { timeout: 900_000 }, async () => {
  await withPresetPage("bo105-pitch-2p", async (p) => {
    await p.selectOption('.field[data-path="solver.wake"] select', "free");
    assert.equal(JSON.parse(await formCaseJson(p)).solver.free_wake_roll_up, undefined, "absent at the default");
    await p.selectOption('.field[data-path="solver.free_wake_roll_up"] select', "true");
    assert.equal(JSON.parse(await formCaseJson(p)).solver.free_wake_roll_up, true, "the form writes a boolean");
    const { caseJson, run } = await runFreeWake(p, {
      only: "usll",
      size: { revolutions: "2", wakeRevolutions: "2", sections: "8", azimuthStepDeg: "15" },
    });
    assert.equal(JSON.parse(caseJson).solver.free_wake_roll_up, true);
    const nat = nativeRun(caseJson, "rolled-wake").result.models.usll;
    for (const h of ["thrust_n", "torque_nm"]) sameBits(run.hist.usll[h], nat[h], `usll ${h}`);
    await p.waitForFunction(() => !document.querySelector("#wake-legend").hidden);
    const { pixels, lit } = await canvasStats(p);
    assert.ok(lit / pixels >= 0.01, `only ${((100 * lit) / pixels).toFixed(2)}% of the wake canvas drawn`);
    await p.locator("#wake-host").screenshot({ path: path.join(outDir(), "rolled-wake.png") });
    assert.deepEqual(p.problems, []);
  });
});
