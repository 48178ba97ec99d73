// The airfoil polar control, at the top of the form's Airfoil group (the form's "polar"
// slot): a menu of the shipped polars and a polar file input (CSV alpha_deg,cl,cd[,cm] or
// XFOIL / XFLR5 polar text) read by the engine's own parser (wasm `parse_polar`, the one
// `ullt polar` uses), and a line saying what the case's section uses for its lift and its
// drag (airfoil.js: a drag table named by its source). Choosing a polar puts it into the
// case's rotor.airfoil (CaseForm.setPolar): the fields it overrides (zero-lift angle, mean
// line, drag polynomial, drag table) are disabled and left out of the case, their text
// kept for "none". A bad file is refused with its line and what was expected there; the
// case is unchanged. Beside it, an APC propeller geometry file (*-PERF.PE0, read by the
// engine's `parse_apc_geometry`, the reader of `ullt propeller`) puts its blade (blades,
// radius, the [r/R, c/R, β] table, the cutout at its first station, β as tabulated) and its
// tip airfoil's polar set into the case, the rest of the case kept (`onCase` loads it).
import { $, hideMessage, showMessage } from "./dom.js";
import { formatQuantity } from "./numbers.js";
import { airfoilUses, dragShort } from "./airfoil.js";
import { catalog } from "./catalog.js";

/** The most bytes a polar file may hold: the engine's MAX_POLAR_FILE_BYTES (tests/web_limits.rs holds them equal). */
const MAX_POLAR_BYTES = 1 << 20;
/** The most bytes an APC geometry file may hold: the engine's MAX_APC_FILE_BYTES (tests/web_limits.rs). */
const MAX_APC_BYTES = 1 << 20;

export class PolarInput {
  /**
   * @param {object} state the page state (engine, form)
   */
  constructor(state) {
    this.state = state;
    this.box = $("#polar-box"); // the form moves it into its Airfoil group (kept here: a wing's form has none)
    this.select = $("#polar-select");
    this.file = $("#polar-file-input");
    this.status = $("#polar-status");
    this.uses = $("#airfoil-uses");
    this.select.addEventListener("change", () => this.choose(this.select.value));
    $("#polar-file-btn").addEventListener("click", () => this.file.click());
    this.file.addEventListener("change", async () => {
      const f = this.file.files?.[0];
      this.file.value = "";
      if (f) await this.loadFile(f);
    });
    this.apcFile = $("#apc-file-input");
    $("#apc-file-btn").addEventListener("click", () => this.apcFile.click());
    this.apcFile.addEventListener("change", async () => {
      const f = this.apcFile.files?.[0];
      this.apcFile.value = "";
      if (f) await this.loadApcFile(f);
    });
    /** Loads a case into the form (the page sets it: the case panel's loadForeign). */
    this.onCase = null;
  }

  /** Reads an APC geometry file with the engine's reader and puts its blade and polar set into the case. */
  async loadApcFile(file) {
    if (file.size > MAX_APC_BYTES) {
      showMessage(`Cannot read the APC geometry file "${file.name}": it is ${file.size} bytes; one is at most ${MAX_APC_BYTES} bytes. The case is unchanged.`);
      return;
    }
    const verdict = JSON.parse(this.state.engine.parse_apc_geometry(await file.text()));
    if (!verdict.ok) {
      showMessage(`Cannot read the APC geometry file "${file.name}": ${verdict.message}. The case is unchanged.`);
      return;
    }
    const c = structuredClone(this.state.form.readCase().caseObj);
    if (c.kind !== "rotor") return;
    const r = c.rotor;
    for (const k of ["root_cutout_m", "chord_m", "chord_table_m", "twist_deg_per_m", "twist_zero_station_m", "twist_table_deg"]) delete r[k];
    Object.assign(r, { blades: verdict.blades, radius_m: verdict.radius_m, geometry_table: verdict.geometry_table });
    delete c.operation.collective_deg;
    delete c.operation.collective_075r_deg;
    if (verdict.polar_name) r.airfoil = { lift_slope_per_rad: 2 * Math.PI, polar_name: verdict.polar_name };
    c.name = `apc-${verdict.name.toLowerCase()}`;
    hideMessage();
    this.onCase?.(c);
    const airfoils = verdict.airfoils.map((a) => `${a.name} at ${a.station_in} in`).join(", ");
    this.status.textContent = `${file.name}: ${verdict.name}, ${verdict.blades} blades, R ${formatQuantity(verdict.radius_m, "position")} m, ${verdict.stations} stations` +
      (airfoils ? ` (airfoils ${airfoils})` : "") +
      (verdict.polar_name ? `; polars ${verdict.polar_name}` : "; no shipped polar set for its airfoil: the case's airfoil kept");
  }

  /** Fills the menu from the engine's shipped polars. */
  ready(engine) {
    this.polars = JSON.parse(engine.shipped_polars_json());
    this.none = new Option("none", "");
    this.select.replaceChildren(this.none);
    for (const p of this.polars) {
      const o = new Option(p.name, p.name);
      o.title = p.description;
      this.select.append(o);
    }
    this.select.append(new Option("from a file…", "file"));
  }

  /** Follows a case put into the form: the menu and the line show its airfoil; hidden for wings. */
  caseLoaded(caseObj) {
    this.box.hidden = caseObj.kind === "wing";
    this.status.textContent = "";
    this.show(caseObj);
  }

  /** Shows what the form's case uses (after every reading of the form, and a load). */
  show(caseObj) {
    const a = caseObj.rotor?.airfoil;
    if (!a || !this.none) return;
    const polar = a.polar_name || a.polar_alpha_deg_cl_cd || a.polars_by_reynolds;
    // "none" says what the section has without a polar: a drag table, the polynomial, no drag.
    this.none.textContent = polar ? "none (linear lift, the fields below)" : `none (${dragShort(a)})`;
    if (a.polar_name) this.select.value = a.polar_name;
    else if (a.polar_alpha_deg_cl_cd || a.polars_by_reynolds) this.select.value = "file";
    else this.select.value = "";
    const { lift, drag } = airfoilUses(a, { dragTables: catalog().drag_tables ?? [], polars: this.polars ?? [] });
    this.uses.replaceChildren(...[lift, drag].map((t) => Object.assign(document.createElement("span"), { textContent: t })));
  }

  choose(value) {
    if (value === "file") {
      this.file.click();
      this.show(this.state.form.readCase().caseObj); // the menu stays at the case's polar until a file is read
      return;
    }
    hideMessage();
    this.state.form.setPolar(value ? { polar_name: value } : null);
    this.show(this.state.form.readCase().caseObj);
    this.status.textContent = value ? "" : "no polar: the lift and drag fields below are the case's again";
  }

  /** Reads a polar file with the engine's parser and puts its rows into the case. */
  async loadFile(file) {
    const restore = () => this.show(this.state.form.readCase().caseObj);
    if (file.size > MAX_POLAR_BYTES) {
      showMessage(`Cannot read the polar "${file.name}": it is ${file.size} bytes; a polar file is at most ${MAX_POLAR_BYTES} bytes. The case is unchanged.`);
      restore();
      return;
    }
    const text = await file.text();
    const verdict = JSON.parse(this.state.engine.parse_polar(text));
    if (!verdict.ok) {
      showMessage(`Cannot read the polar "${file.name}": ${verdict.message}. The case is unchanged.`);
      restore();
      return;
    }
    hideMessage();
    const rows = verdict.polar.polar_alpha_deg_cl_cd;
    this.state.form.setPolar({ polar_alpha_deg_cl_cd: rows });
    this.show(this.state.form.readCase().caseObj);
    const p = verdict.polar;
    const fit = verdict.linear_fit;
    const about = [p.airfoil, p.reynolds ? `Re ${p.reynolds.toExponential(2)}` : null, p.ncrit != null ? `Ncrit ${p.ncrit}` : null].filter(Boolean).join(", ");
    this.status.textContent = `${file.name}: ${rows.length} rows, α ${rows[0][0]}…${rows[rows.length - 1][0]} deg${about ? ` (${about})` : ""}` +
      (fit ? `; its linear fit: ${formatQuantity(fit.lift_slope_per_rad, "coefficient")} /rad (the lift slope field keeps the linear theory's slope)` : "");
  }
}
