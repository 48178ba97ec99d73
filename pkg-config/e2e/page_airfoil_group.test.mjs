//! The form's Airfoil group holds everything that sets the section's lift and drag (the polar menu and file, lift slope, zero-lift angle, mean line, drag polynomial, drag table) and says what the case uses (issue 27, item 5): bo105-hover's drag is its 14-point NACA 23012 table (NACA Report 824), the APC's its NACA 4412 table, the drag polynomial disabled beside them with a note; a polar disables what it overrides and "none" gives the fields back; a case file with a drag table of its own keeps it; form → case equals the loaded case throughout.
//
// Expectation: the presets' own cases (presets_json) and the engine's catalog (drag_tables),
// compared as JSON text (the same keys in the same order, the same doubles).
import { test } from "node:test";
import assert from "node:assert/strict";
import path from "node:path";
import { choosePreset, fillField, formCaseJson, outDir, withPresetPage } from "./page_harness.mjs";

const AIRFOIL_FIELDS = ["lift_slope_per_rad", "zero_lift_angle_deg", "mean_line", "cd0", "cd1_per_rad", "cd2_per_rad2", "drag_table_cl_cd"].map((k) => `rotor.airfoil.${k}`);
const DRAG_POLYNOMIAL = ["cd0", "cd1_per_rad", "cd2_per_rad2"].map((k) => `rotor.airfoil.${k}`);

/** The group's state: which fieldset holds the polar menu and each field, in order; each field's disabled flag and hint. */
function airfoilGroup(p) {
  return p.evaluate((paths) => {
    const sets = [...document.querySelectorAll("#case-form > fieldset")];
    const legendOf = (node) => node?.closest("fieldset")?.querySelector("legend")?.textContent ?? null;
    const fields = Object.fromEntries(paths.map((path) => {
      const row = document.querySelector(`#case-form .field[data-path="${path}"]`);
      const input = row?.querySelector(".control input, .control textarea");
      return [path, row && { group: legendOf(row), disabled: input.disabled, hint: row.querySelector(".hint").textContent, value: input.value }];
    }));
    const select = document.querySelector("#polar-select");
    return {
      legends: sets.map((s) => s.querySelector("legend").textContent),
      polarGroup: legendOf(select),
      fileGroup: legendOf(document.querySelector("#polar-file-btn")),
      polarFirst: sets.find((s) => s.contains(select))?.querySelector(".polar-box, .field") === document.querySelector("#polar-box"),
      polarChosen: select.selectedOptions[0]?.textContent ?? "",
      uses: document.querySelector("#airfoil-uses")?.textContent ?? "",
      fields,
    };
  }, AIRFOIL_FIELDS);
}

/** The preset's case as the engine gives it, JSON text. */
function presetJson(p, name) {
  return p.evaluate((n) => JSON.stringify(window.ulltPage.presets.find((x) => x.name === n).case), name);
}

test("the airfoil group: everything that sets the lift and drag, what the case uses, overrides", { timeout: 300_000 }, async () => {
  await withPresetPage("bo105-hover", async (p) => {
    // bo105-hover: the mean line and the 14-point NACA 23012 table (NACA Report 824).
    let g = await airfoilGroup(p);
    assert.equal(g.polarGroup, "Airfoil", "the polar menu is in the Airfoil group");
    assert.equal(g.fileGroup, "Airfoil", "so is the polar file input");
    assert.ok(g.polarFirst, "the polar menu opens the group");
    assert.ok(g.legends.indexOf("Airfoil") < g.legends.indexOf("Solver"), `groups: ${g.legends}`);
    for (const f of AIRFOIL_FIELDS) assert.equal(g.fields[f]?.group, "Airfoil", `${f} is in the Airfoil group`);
    assert.match(g.uses, /drag: table of 14 \(c_l, c_d\) points.*NACA 23012.*NACA Report 824/, g.uses);
    assert.match(g.uses, /lift: linear, 6\.28319 \/rad from the zero-lift angle of the mean line naca23012/, g.uses);
    assert.match(g.polarChosen, /^none \(.*drag table of 14 points\)$/, `the menu: ${g.polarChosen}`);
    assert.equal(g.fields["rotor.airfoil.drag_table_cl_cd"].value.split("\n").length, 14, "the drag table is in the form");
    assert.equal(g.fields["rotor.airfoil.drag_table_cl_cd"].disabled, false);
    for (const f of DRAG_POLYNOMIAL) assert.equal(g.fields[f].disabled, true, `${f} is disabled beside the drag table`);
    assert.match(g.fields["rotor.airfoil.cd0"].hint, /drag table/, "one note says what overrides the polynomial");
    assert.equal(g.fields["rotor.airfoil.zero_lift_angle_deg"].disabled, true, "the mean line sets the zero-lift angle");
    assert.match(g.fields["rotor.airfoil.zero_lift_angle_deg"].hint, /mean line/);
    assert.equal(g.fields["rotor.airfoil.lift_slope_per_rad"].disabled, false);
    assert.equal(await formCaseJson(p), await presetJson(p, "bo105-hover"), "form → case is the preset's case");
    await p.locator('#case-form fieldset:has(#polar-select)').screenshot({ path: path.join(outDir(), "airfoil-group-bo105.png") });

    // A polar overrides the camber and the drag (disabled, left out of the case); the lift slope stays, with its note.
    await p.selectOption("#polar-select", "naca23012-tr824-re3e6");
    await p.waitForFunction(() => document.querySelector("#form-summary").classList.contains("ok"));
    g = await airfoilGroup(p);
    for (const f of ["rotor.airfoil.zero_lift_angle_deg", "rotor.airfoil.mean_line", ...DRAG_POLYNOMIAL, "rotor.airfoil.drag_table_cl_cd"]) {
      assert.equal(g.fields[f].disabled, true, `${f} is disabled with a polar`);
    }
    assert.match(g.fields["rotor.airfoil.mean_line"].hint, /polar/);
    assert.match(g.fields["rotor.airfoil.cd0"].hint, /polar/);
    assert.equal(g.fields["rotor.airfoil.lift_slope_per_rad"].disabled, false);
    assert.match(g.fields["rotor.airfoil.lift_slope_per_rad"].hint, /polar's secant/);
    assert.match(g.uses, /drag: the polar's c_d/);
    let c = JSON.parse(await formCaseJson(p));
    assert.equal(c.rotor.airfoil.polar_name, "naca23012-tr824-re3e6");
    assert.equal(c.rotor.airfoil.mean_line, undefined);
    assert.equal(c.rotor.airfoil.drag_table_cl_cd, undefined);
    await p.locator('#case-form fieldset:has(#polar-select)').screenshot({ path: path.join(outDir(), "airfoil-group-polar.png") });

    // "none" gives the case's own lift and drag back, exactly.
    await p.selectOption("#polar-select", "");
    await p.waitForFunction(() => document.querySelector("#form-summary").classList.contains("ok"));
    assert.equal(await formCaseJson(p), await presetJson(p, "bo105-hover"), "no polar: the preset's case again");

    // Emptying the drag table gives the polynomial its fields back.
    await p.locator('.field[data-path="rotor.airfoil.drag_table_cl_cd"] textarea').fill("");
    await fillField(p, "rotor.airfoil.cd0", "0.01");
    await p.waitForFunction(() => /drag: cd0 \+ cd1 α \+ cd2 α² = 0\.01 \(α in rad\)/.test(document.querySelector("#airfoil-uses").textContent));
    g = await airfoilGroup(p);
    for (const f of DRAG_POLYNOMIAL) assert.equal(g.fields[f].disabled, false, `${f} is editable without a table`);
    c = JSON.parse(await formCaseJson(p));
    assert.equal(c.rotor.airfoil.cd0, 0.01);
    assert.equal(c.rotor.airfoil.drag_table_cl_cd, undefined);

    // A case file with a drag table of its own keeps it, named as the case's own.
    const own = JSON.parse(await presetJson(p, "bo105-hover"));
    own.name = "bo105 own drag";
    own.rotor.airfoil.drag_table_cl_cd = [[-0.5, 0.012], [0.4, 0.008], [1.2, 0.015]];
    const text = JSON.stringify(own);
    await p.setInputFiles("#case-file-input", { name: "own-drag.json", mimeType: "application/json", buffer: Buffer.from(text) });
    await p.waitForFunction(() => document.querySelector('.field[data-path="name"] input').value === "bo105 own drag");
    g = await airfoilGroup(p);
    assert.match(g.uses, /drag: table of 3 \(c_l, c_d\) points, c_l -0\.5…1\.2, the case's own/, g.uses);
    assert.equal(g.fields["rotor.airfoil.drag_table_cl_cd"].value, "-0.5, 0.012\n0.4, 0.008\n1.2, 0.015");
    for (const f of DRAG_POLYNOMIAL) assert.equal(g.fields[f].disabled, true);
    assert.equal(await formCaseJson(p), text, "form → case is the file's case");

    // apc-10x7sf: the NACA 4412 polar set by Reynolds number (issue 26), chosen in the menu; camber and drag fields overridden.
    await choosePreset(p, "apc-10x7sf");
    g = await airfoilGroup(p);
    assert.match(g.uses, /lift: the shipped polar set naca4412-xflr5-ncrit6 \(NACA 4412, Re 3e4\.\.5e5.*each section at its Reynolds number/, g.uses);
    assert.equal(await p.locator("#polar-select").inputValue(), "naca4412-xflr5-ncrit6");
    assert.equal(g.fields["rotor.airfoil.zero_lift_angle_deg"].disabled, true);
    for (const f of DRAG_POLYNOMIAL) assert.equal(g.fields[f].disabled, true);
    assert.equal(await formCaseJson(p), await presetJson(p, "apc-10x7sf"), "form → case is the preset's case");
    await p.locator('#case-form fieldset:has(#polar-select)').screenshot({ path: path.join(outDir(), "airfoil-group-apc.png") });
    assert.deepEqual(p.problems, []);
  });
});
