// Speed of a sweep on the page (not a test; run by hand):
//   node pkg-config/e2e/page_sweep_speed.mjs [PRESET] [--range 0:12:1] [--models usll,ll]
// Runs PRESET's (default bo105-hover) collective sweep over RANGE (default 0:12:1) with
// MODELS (default usll,ll) in headless Chromium (the page's workers, its chains), then
// `ullt sweep` on the same case natively, and prints both wall times, the page's runs and
// whether every page point equals the native one to the bit (mean thrust).
import { writeFileSync } from "node:fs";
import path from "node:path";
import { formCaseJson, native, outDir, setSweep, withPresetPage } from "./page_harness.mjs";

const args = process.argv.slice(2);
const opt = (name, dflt) => {
  const i = args.indexOf(name);
  return i >= 0 ? args[i + 1] : dflt;
};
const preset = args.find((a, i) => !a.startsWith("--") && !args[i - 1]?.startsWith("--")) ?? "bo105-hover";
const [start, stop, step] = opt("--range", "0:12:1").split(":");
const models = opt("--models", "usll,ll").split(",");

await withPresetPage(preset, async (p) => {
  await setSweep(p, { parameter: "collective_deg", start, stop, step, models });
  const t0 = Date.now();
  await p.click("#sweep-run-btn");
  await p.waitForFunction(() => ["done", "cancelled"].includes(document.body.dataset.sweepState), null, { timeout: 3_600_000, polling: 100 });
  const pageS = (Date.now() - t0) / 1000;
  const out = await p.evaluate(() => ({
    state: document.body.dataset.sweepState,
    status: document.querySelector("#sweep-status").textContent,
    rows: window.ulltPage.sweep().rows.map((r) => ({ value: r.value, model: r.model, thrust: r.result.mean_last_rev.thrust_n, converged: r.result.convergence?.converged })),
    cores: navigator.hardwareConcurrency,
  }));
  const file = path.join(outDir(), "sweep-speed-case.json");
  writeFileSync(file, await formCaseJson(p));
  const n0 = Date.now();
  const nat = JSON.parse(native(["sweep", file, "--vary", `collective_deg=${start}:${stop}:${step}`, "--models", models.join(","), "--force"]));
  const nativeS = (Date.now() - n0) / 1000;
  let same = 0;
  for (const pt of nat.points) for (const m of models) same += out.rows.some((r) => r.value === pt.value && r.model === m && r.thrust === pt.models[m].mean_last_rev.thrust_n);
  console.log(JSON.stringify({ preset, range: `${start}:${stop}:${step}`, models, state: out.state, status: out.status, pageS, nativeS, runs: out.rows.length, converged: out.rows.filter((r) => r.converged).length, equalToNative: same, cores: out.cores }));
});
