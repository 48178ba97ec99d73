//! Results are marked out of date the moment the form leaves the case they ran, and what keeps Run off is listed next to it with links to the fields (issue 27 item 7).
//
// bo105-hover (light) runs; an edit marks the summary, plots and wake out of date and names
// the field; undoing it takes the mark away; the next run clears it. With invalid fields, the
// box next to Run lists each one in the form's order, and its link puts the cursor in the
// field (scrolled into view, 1,000 px and more down the form). (The page before this test kept
// the old results unmarked and said why Run was off only below the form.) Screenshots:
// target/e2e/stale-results.png, target/e2e/run-errors.png.
import { test } from "node:test";
import assert from "node:assert/strict";
import path from "node:path";
import { fillField, lightenRotorCase, outDir, waitRunEnd, withPresetPage } from "./page_harness.mjs";

const stale = (p) => p.evaluate(() => ({
  body: document.body.dataset.resultsStale,
  note: document.querySelector("#stale-note")?.hidden === false ? document.querySelector("#stale-note").textContent : null,
  cards: [...document.querySelectorAll("#summary-table, #plot-history-a, #wake-host")].map((e) => !!e.closest(".stale")),
}));

test("results out of date after an edit; Run's reasons next to it, linked", { timeout: 300_000 }, async () => {
  await withPresetPage("bo105-hover", async (p) => {
    await lightenRotorCase(p);
    await p.click("#run-btn");
    assert.equal(await waitRunEnd(p), "done");
    let s = await stale(p);
    assert.equal(s.note, null, "fresh results are not out of date");
    assert.deepEqual(s.cards, [false, false, false]);

    // One edit: marked at once (the form's own validation delay, 120 ms), naming the field.
    await fillField(p, "solver.sections", "14");
    await p.waitForFunction(() => document.body.dataset.resultsStale === "true", null, { timeout: 1000 });
    s = await stale(p);
    assert.match(s.note ?? "", /Out of date.*\(Sections\)/);
    assert.deepEqual(s.cards, [true, true, true], "summary, plots and wake marked");
    await p.evaluate(() => window.scrollTo(0, 0));
    await p.screenshot({ path: path.join(outDir(), "stale-results.png") });

    // Undone: the form holds the case that ran again.
    await fillField(p, "solver.sections", "12");
    await p.waitForFunction(() => document.body.dataset.resultsStale === "false", null, { timeout: 1000 });
    assert.deepEqual((await stale(p)).cards, [false, false, false]);

    // Invalid fields: the reasons sit next to Run, in the form's order, each a link.
    await fillField(p, "rotor.radius_m", "-2");
    await fillField(p, "solver.tolerance", "abc");
    // The form validates 120 ms after the last input, so it may have seen the first field
    // alone: wait for both reasons (under load it read "1 value to fix" once).
    await p.waitForFunction(
      () => !document.querySelector("#run-errors").hidden && /2 values to fix/.test(document.querySelector("#run-errors").textContent),
      null,
      { timeout: 3000 },
    );
    assert.equal(await p.isDisabled("#run-btn"), true);
    const box = await p.evaluate(() => {
      const run = document.querySelector("#run-btn").getBoundingClientRect();
      const errs = document.querySelector("#run-errors").getBoundingClientRect();
      return {
        text: document.querySelector("#run-errors").textContent,
        links: [...document.querySelectorAll("#run-errors a")].map((a) => ({ text: a.textContent, href: a.getAttribute("href") })),
        below: errs.top - run.bottom,
      };
    });
    console.log(box);
    assert.match(box.text, /Run is off: 2 values to fix/);
    assert.deepEqual(box.links.map((l) => l.text), ["Radius R", "Tolerance"]);
    assert.ok(box.below >= 0 && box.below < 40, `the box is right under Run (${box.below} px)`);
    assert.match(box.text, /Radius R: must be in \[0\.01, 50\] m/);
    await p.evaluate(() => window.scrollTo(0, 0));
    await p.locator(".run-card").screenshot({ path: path.join(outDir(), "run-errors.png") });

    // The second link goes to the solver's tolerance, far down the form: focused and in view.
    const hashBefore = await p.evaluate(() => location.hash);
    await p.locator("#run-errors a").nth(1).click();
    const focus = await p.evaluate(() => {
      const a = document.activeElement;
      const r = a.getBoundingClientRect();
      return { path: a.closest(".field")?.dataset.path, top: r.top, bottom: r.bottom, vh: innerHeight, scrollY, hash: location.hash };
    });
    console.log(focus);
    assert.equal(focus.path, "solver.tolerance");
    assert.ok(focus.top >= 0 && focus.bottom <= focus.vh, "the field is in view");
    assert.ok(focus.scrollY > 500, "the page scrolled down to it");
    assert.equal(focus.hash, hashBefore, "the link leaves the page's hash (a share link's) alone");

    // Fixed: the box goes, Run comes back; a new run clears the out-of-date mark.
    await fillField(p, "rotor.radius_m", "2");
    await fillField(p, "solver.tolerance", "1e-5");
    await p.waitForFunction(() => document.querySelector("#run-errors").hidden && !document.querySelector("#run-btn").disabled, null, { timeout: 1000 });
    assert.equal((await stale(p)).body, "true", "tolerance 1e-5 is not the preset's: still out of date");
    await p.click("#run-btn");
    assert.equal(await waitRunEnd(p), "done");
    s = await stale(p);
    assert.equal(s.note, null);
    assert.deepEqual(s.cards, [false, false, false]);
    assert.deepEqual(p.problems, []);
  });
});

test("a sweep's curves are out of date when the form changes other than the input it varies", { timeout: 300_000 }, async () => {
  await withPresetPage("bo105-hover", async (p) => {
    await lightenRotorCase(p);
    await p.selectOption("#sweep-param", "collective_deg");
    await p.fill("#sweep-start", "4");
    await p.fill("#sweep-stop", "5");
    await p.fill("#sweep-step", "1");
    await p.click("#sweep-run-btn");
    await p.waitForFunction(() => document.body.dataset.sweepState === "done", null, { timeout: 120_000 });
    assert.equal(await p.isHidden("#sweep-stale-note"), true);
    // The collective is the sweep's own input: changing it leaves the curves as they are.
    await fillField(p, "operation.collective_deg", "6");
    await p.waitForTimeout(300);
    assert.equal(await p.evaluate(() => document.body.dataset.sweepStale), "false");
    await fillField(p, "operation.rpm", "1000");
    await p.waitForFunction(() => document.body.dataset.sweepStale === "true", null, { timeout: 1000 });
    assert.equal(await p.isVisible("#sweep-stale-note"), true);
    assert.equal(await p.evaluate(() => document.querySelector("#sweep-panel").classList.contains("stale")), true);
    assert.deepEqual(p.problems, []);
  });
});
