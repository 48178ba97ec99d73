// Speed of the page's relaxed free wake on the presets' resolution (not a test; run by hand):
//   node pkg-config/e2e/page_relaxed_speed.mjs [PRESET]
// Runs `bo105-hover` (or PRESET: `bo105-pitch-2p` for the periodic relaxed wake) as the preset sets it (30 sections, 2.5°, 20 revolutions of wake, to
// its convergence tolerance) with the form's wake set to free and its free-wake method to
// relaxation, USLL alone, on the cross-origin isolated page in headless Chromium (the
// threaded engine), and prints the run's seconds, revolutions and mean thrust beside
// `ullt run`'s of the same case (the same bits are checked by page_relaxed_wake.test.mjs);
// the wake view at the end is target/e2e/relaxed-full-PRESET.png.
import path from "node:path";
import { formCaseJson, nativeRun, outDir, waitRunEnd, withPresetPage } from "./page_harness.mjs";

const preset = process.argv[2] ?? "bo105-hover";
await withPresetPage(preset, async (p) => {
  await p.selectOption('.field[data-path="solver.wake"] select', "free");
  await p.selectOption('.field[data-path="solver.free_wake_method"] select', "relaxation");
  await p.locator('.field[data-path="solver.models"] input[value="ll"]').setChecked(false);
  const caseJson = await formCaseJson(p);
  await p.click("#run-btn");
  const state = await waitRunEnd(p, 600_000);
  if (state !== "done") throw new Error(`the run ended ${state}`);
  const page = await p.evaluate(() => {
    const r = window.ulltPage.run;
    const u = r.results.usll;
    return { seconds: r.status.usll.elapsedMs / 1000, threads: r.status.usll.threads, revolutions: u.convergence.revolutions_run, thrust_n: u.mean_last_rev.thrust_n };
  });
  await p.waitForFunction(() => !document.querySelector("#wake-legend").hidden);
  await p.locator("#wake-host").screenshot({ path: path.join(outDir(), `relaxed-full-${preset}.png`) });
  const nat = nativeRun(caseJson, `relaxed-full-${preset}`);
  const u = nat.result.models.usll;
  console.log(`page: ${page.seconds.toFixed(1)} s on ${page.threads} threads, ${page.revolutions} revolutions, ${page.thrust_n} N`);
  console.log(`native: ${nat.wallS.toFixed(1)} s, ${u.convergence.revolutions_run} revolutions, ${u.mean_last_rev.thrust_n} N`);
});
