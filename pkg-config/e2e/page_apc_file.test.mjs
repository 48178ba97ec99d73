//! An APC propeller geometry file on the page (issue 26 item 1): the polar box's "APC geometry file (PE0)…" reads tests/data/apc-geometry/10x7SF-PERF.PE0 with the engine's reader (wasm parse_apc_geometry) and puts its blade and its polar set into the form's case, the rest kept; the rotor the page then holds is the rotor of `ullt propeller FILE` (deep equal), the case is valid and a run of it on the page equals `ullt run` of the same case; a bad file is refused naming its line, the case unchanged. Screenshot: target/e2e/apc-file.png.
import { test } from "node:test";
import assert from "node:assert/strict";
import { readFile } from "node:fs/promises";
import path from "node:path";
import { REPO_ROOT, formCaseJson, lightenRotorCase, native, nativeRun, outDir, summaryValues, waitRunEnd, withPresetPage } from "./page_harness.mjs";

const PE0 = path.join(REPO_ROOT, "tests", "data", "apc-geometry", "10x7SF-PERF.PE0");

test("APC geometry file: its blade and polar set into the case, a run equal to native, a bad file refused", { timeout: 300_000 }, async () => {
  await withPresetPage("bo105-hover", async (p) => {
    const before = JSON.parse(await formCaseJson(p));
    await p.setInputFiles("#apc-file-input", { name: "10x7SF-PERF.PE0", mimeType: "text/plain", buffer: await readFile(PE0) });
    await p.waitForFunction(() => /10x7SF, 2 blades/.test(document.querySelector("#polar-status").textContent));
    await p.waitForFunction(() => document.querySelector("#form-summary").classList.contains("ok"));
    const c = JSON.parse(await formCaseJson(p));
    const want = JSON.parse(native(["propeller", PE0]));
    // The engine writes the linear airfoil's unused members at their defaults (0); the page leaves them out: the same airfoil.
    for (const k of ["zero_lift_angle_deg", "cd0", "cd1_per_rad", "cd2_per_rad2"]) if (want.rotor.airfoil[k] === 0) delete want.rotor.airfoil[k];
    assert.deepEqual(c.rotor, want.rotor, "the form's rotor is the one `ullt propeller` prints");
    assert.equal(c.name, "apc-10x7sf");
    assert.deepEqual(c.solver, before.solver, "the solver settings kept");
    assert.equal(c.operation.rpm, before.operation.rpm, "the operation kept");
    assert.equal(c.operation.collective_deg, undefined, "β as tabulated");
    assert.equal(await p.locator("#polar-select").inputValue(), "naca4412-xflr5-ncrit6");
    await p.locator("#case-form fieldset:has(#polar-select)").screenshot({ path: path.join(outDir(), "apc-file.png") });

    // A bad file: refused with its line; the case keeps the blade it had.
    const bad = (await readFile(PE0, "utf8")).replace("0.6500", "0.65oo");
    await p.setInputFiles("#apc-file-input", { name: "bad.PE0", mimeType: "text/plain", buffer: Buffer.from(bad) });
    await p.waitForFunction(() => !document.querySelector("#message").hidden);
    assert.match(await p.locator("#message-text").textContent(), /bad\.PE0.*line 29: expected a number in column 2 \(CHORD\), found "0\.65oo"/);
    assert.deepEqual(JSON.parse(await formCaseJson(p)).rotor, want.rotor);

    // The page's run of the case equals the native run of the same case.
    await lightenRotorCase(p, { sections: "10", revolutions: "2", wakeRevolutions: "1", azimuthStepDeg: "15" });
    const caseJson = await formCaseJson(p);
    await p.click("#run-btn");
    assert.equal(await waitRunEnd(p), "done");
    const shown = await summaryValues(p);
    const { result } = nativeRun(caseJson, "apc-file");
    for (const m of Object.keys(result.models)) {
      const w = result.models[m].mean_last_rev.thrust_n;
      const got = shown.mean_thrust_n[m];
      assert.ok(Math.abs(got - w) <= 1e-6 * Math.abs(w), `${m}: page ${got} vs native ${w}`);
    }
    assert.deepEqual(p.problems, []);
  });
});
