//! The cost check before a run (issue 14): the estimate next to Run; a link never starts a run above the page's small budget by itself (it loads the case and says why it waits; Run then asks, with the estimate); a link whose case cannot fit a tab is refused with its memory; a link that inflates past the case cap is stopped at the cap.
//
// Links are made without the page (the harness's zlib), so the page's decoder is what is checked.
import { test } from "node:test";
import assert from "node:assert/strict";
import { choosePreset, formCaseJson, launchBrowser, newPage, pageUrl, servePage, shareHash, waitReady } from "./page_harness.mjs";

async function messageText(page) {
  await page.locator("#message").waitFor({ state: "visible", timeout: 30_000 });
  return page.locator("#message-text").textContent();
}

test("links and runs meet the cost check", { timeout: 300_000 }, async (t) => {
  const server = await servePage();
  const browser = await launchBrowser();
  let preset;
  try {
    {
      const p = await newPage(browser);
      await p.goto(pageUrl(server.url));
      await waitReady(p);
      await choosePreset(p, "bo105-hover");
      preset = JSON.parse(await formCaseJson(p));
      // bo105-hover: 14 s natively by the cost model (USLL, which samples every shed
      // filament at 4 probes since issue 23, and the solved steady start's 12 layings at
      // most, session 17; 12 s before, 10 s before issue 23), 19 s here, converging earlier.
      assert.match(await p.locator("#run-estimate").textContent(), /^estimate: at most 19 s · 50 MB$/);
      await p.context().close();
    }
    await t.test("a costly link loads and waits for Run", async () => {
      // 1° steps for 30 revolutions, no convergence stop: about a minute on the page.
      const heavy = structuredClone(preset);
      heavy.solver.azimuth_step_deg = 1;
      heavy.solver.revolutions = 30;
      delete heavy.solver.convergence_tolerance;
      const p = await newPage(browser);
      await p.goto(pageUrl(server.url, shareHash(JSON.stringify(heavy))));
      const msg = await messageText(p);
      assert.match(msg, /loaded but not started: its run is estimated at 1 min \d+ s on this page, and a link starts runs of at most 15 s by itself/);
      assert.equal(JSON.parse(await formCaseJson(p)).solver.azimuth_step_deg, 1, "the link's case is in the form");
      assert.equal(await p.evaluate(() => document.body.dataset.runsStarted ?? "0"), "0", "no run started");
      assert.equal(await p.evaluate(() => window.__workers.created), 0);
      assert.equal(p.dialogs.length, 0, "a link asks nothing: it waits");
      await p.click("#run-btn");
      await p.waitForFunction(() => document.body.dataset.runsStarted === "1");
      assert.equal(p.dialogs.length, 1);
      assert.match(p.dialogs[0], /estimated at 1 min \d+ s on this page/);
      await p.click("#cancel-btn");
      assert.deepEqual(p.problems, []);
      await p.context().close();
    });

    await t.test("a cheap link starts by itself", async () => {
      const light = structuredClone(preset);
      Object.assign(light.solver, { sections: 8, azimuth_step_deg: 15, revolutions: 1, wake_revolutions: 1 });
      const p = await newPage(browser);
      await p.goto(pageUrl(server.url, shareHash(JSON.stringify(light))));
      await p.waitForFunction(() => document.body.dataset.runsStarted === "1", null, { timeout: 60_000 });
      assert.equal(p.dialogs.length, 0);
      await p.context().close();
    });

    await t.test("a link that cannot fit a tab is refused with its memory", async () => {
      const big = structuredClone(preset);
      Object.assign(big.solver, { sections: 200, chord_probes: 128 });
      const p = await newPage(browser);
      await p.goto(pageUrl(server.url, shareHash(JSON.stringify(big))));
      const msg = await messageText(p);
      assert.match(msg, /Cannot open the share link: its case is not valid/);
      assert.match(msg, /solver = \d+\.\d GB: the run's peak memory by the cost model must be at most 2\.0 GB \(what a browser tab can hold\)/);
      assert.equal(await p.evaluate(() => window.__workers.created), 0);
      await p.context().close();
    });

    await t.test("a link that inflates past the cap is stopped at the cap", async () => {
      // 40 MB of name compresses to about 40 kB: the decoder stops at 1 MB.
      const bomb = { ...preset, name: "x".repeat(40_000_000) };
      const p = await newPage(browser);
      const t0 = Date.now();
      await p.goto(pageUrl(server.url, shareHash(JSON.stringify(bomb))));
      const msg = await messageText(p);
      assert.match(msg, /Cannot open the share link: the case in the link is over 1000000 bytes once decompressed/);
      console.log(`40 MB bomb refused in ${Date.now() - t0} ms (page load included)`);
      assert.deepEqual(p.problems, []);
      await p.context().close();
    });
  } finally {
    await browser.close();
    await server.close();
  }
});
