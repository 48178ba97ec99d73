//! The history plots shade each model's own analysis window (issue 27 item 2): with BEMT on, bo105-hover's BEMT stops at convergence revolutions before USLL and LL, and each model's shading sits at its own last revolution (where its summary means are taken), not all of them at the shortest model's.
//
// Expectation: for every model, the band is [ψ_end − 360° × window_revolutions, ψ_end] of its
// own result (the engine's window: src/driver/simulation/revolutions.rs), on the plots' x in
// revolutions (ψ / 360°), and the plot's canvas is shaded a third of the way into it (off the grid lines). (The page
// before this test drew one band, the last model's: 720–1080° for all.) Screenshot:
// target/e2e/analysis-bands.png.
import { test } from "node:test";
import assert from "node:assert/strict";
import path from "node:path";
import { fillField, lightenRotorCase, outDir, waitRunEnd, withPresetPage } from "./page_harness.mjs";

/** Share of the pixels of the plot's canvas column at x (data units) that carry the band's shade, over its plotting area. */
function shadedShare(page, plot, x) {
  return page.evaluate(({ plot, x }) => {
    const u = window.ulltPage.runPlots.plots[plot].u;
    const px = Math.round(u.valToPos(x, "x", true));
    const top = Math.round(u.bbox.top + 12);
    const h = Math.round(u.bbox.height - 24);
    const d = u.ctx.getImageData(px, top, 1, h).data;
    let shaded = 0;
    // The shade, on uPlot's transparent canvas: rgba(255, 196, 0, 0.16), alpha about 41/255.
    for (let i = 0; i < d.length; i += 4) if (d[i] > 240 && Math.abs(d[i + 1] - 196) < 12 && d[i + 2] < 12 && Math.abs(d[i + 3] - 41) < 8) shaded++;
    return shaded / h;
  }, { plot, x });
}

test("each model's analysis window is shaded where that model ends", { timeout: 600_000 }, async () => {
  await withPresetPage("bo105-hover", async (page) => {
    await page.locator('.field[data-path="solver.models"] input[value="bemt"]').setChecked(true);
    await lightenRotorCase(page, { revolutions: "7", wakeRevolutions: "2", sections: "12", azimuthStepDeg: "10" });
    await fillField(page, "solver.convergence_tolerance", "0.0001");
    await page.waitForFunction(() => !document.querySelector("#run-btn").disabled, null, { timeout: 10_000 });
    await page.click("#run-btn");
    assert.equal(await waitRunEnd(page), "done", await page.locator("#message").textContent());

    const ends = await page.evaluate(() => Object.fromEntries(Object.entries(window.ulltPage.run.results).map(([m, r]) => [m, {
      end: r.azimuth_deg[r.azimuth_deg.length - 1],
      window: r.convergence.window_revolutions ?? 1,
      revs: r.convergence.revolutions_run,
    }])));
    console.log(JSON.stringify(ends));
    const distinct = new Set(Object.values(ends).map((e) => e.end));
    assert.ok(distinct.size >= 2, `the models should end at different azimuths for this test to mean anything: ${JSON.stringify(ends)}`);

    for (const [m, e] of Object.entries(ends)) {
      for (const plot of ["a", "b"]) {
        // A third of the way into the window, not its middle: with the runs 2 and 3
        // revolutions long the x ticks (and grid lines) fall every half revolution, on the
        // middles.
        const share = await shadedShare(page, plot, (e.end - 240 * e.window) / 360);
        assert.ok(share > 0.5, `${m}: plot ${plot} is shaded a third into its window (${(100 * share).toFixed(0)}% of the column)`);
      }
    }
    const bands = (await page.locator("#plot-history-a").getAttribute("data-bands")) ?? "";
    const byModel = {};
    for (const b of bands.trim().split(/\s+/).filter(Boolean)) {
      const [models, x0, x1] = b.split(":");
      for (const m of models.split("+")) byModel[m] = [Number(x0), Number(x1)];
    }
    for (const [m, e] of Object.entries(ends)) {
      const want = [(e.end - 360 * e.window) / 360, e.end / 360];
      assert.ok(byModel[m] && byModel[m].every((x, k) => Math.abs(x - want[k]) <= 1e-12), `${m}: its band ${byModel[m]} is its own last window ${want}`);
    }
    const note = await page.locator("#plot-history-a .plot-note").textContent();
    console.log(note);
    const rev = (x) => String(Number(x.toPrecision(4)));
    for (const [m, [x0, x1]] of Object.entries(byModel)) assert.ok(note.includes(`rev ${rev(x0)}–${rev(x1)}`), `${m}: the note names its window`);
    await page.locator("#plot-history-a").screenshot({ path: path.join(outDir(), "analysis-bands.png") });
    assert.deepEqual(page.problems, []);
  });
});
