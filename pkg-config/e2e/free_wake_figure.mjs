// The README's Fig. 7-like picture (not a test; run by hand):
//   node pkg-config/e2e/free_wake_figure.mjs [SECTIONS] [STEP_DEG] [OUT.png] [METHOD]
// Runs bo105-pitch-2p with the free wake for 5 revolutions from rest (METHOD
// "time-marching", the default), or relaxed to its periodic fixed point (METHOD
// "relaxation": to the preset's convergence tolerance, at most 30 revolutions), on the page (headless
// Chromium, the wasm engine, USLL and LL in two workers), at SECTIONS sections (default
// 15) and STEP_DEG azimuth steps (default 5; the presets' are 30 and 2.5), and saves the
// page's wake view of USLL (coloured by circulation) to OUT.png (default
// target/e2e/free-wake-fig7.png). Prints the page's wall time.
import path from "node:path";
import { fillField, lightenRotorCase, outDir, waitRunEnd, withPresetPage } from "./page_harness.mjs";

const [sections = "15", step = "5", out = path.join(outDir(), "free-wake-fig7.png"), method = "time-marching"] =
  process.argv.slice(2);
const relaxed = method === "relaxation";

await withPresetPage("bo105-pitch-2p", async (p) => {
  await p.selectOption('.field[data-path="solver.wake"] select', "free");
  await p.selectOption('.field[data-path="solver.free_wake_method"] select', method);
  if (!relaxed) await fillField(p, "solver.convergence_tolerance", "");
  await lightenRotorCase(p, { revolutions: relaxed ? "30" : "5", wakeRevolutions: "5", sections, azimuthStepDeg: step });
  await p.click("#run-btn");
  const state = await waitRunEnd(p, 3_600_000);
  const wall = await p.evaluate(() => window.ulltPage.run.wallTimeS);
  await p.waitForFunction(() => !document.querySelector("#wake-legend").hidden);
  await p.check('input[name="wake-model"][value="usll"]');
  await p.waitForTimeout(500);
  await p.locator("#wake-host").screenshot({ path: out });
  const revs = await p.evaluate(() => window.ulltPage.run.results.usll.convergence.revolutions_run);
  console.log(`bo105-pitch-2p, free wake (${method}), ${revs} rev, ${sections} sections, ${step} deg: page ${state} in ${wall.toFixed(1)} s (both models, two workers); ${await p.locator("#wake-info").textContent()}; saved ${out}`);
});
