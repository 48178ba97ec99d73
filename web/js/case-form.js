// The case form: one control per field of the case schema (src/case/schema.rs), grouped
// as rotor / operation / motion / solver (or wing / operation / motion / solver).
//
// The form edits a case object in place of the JSON: `setCase(c)` fills the controls,
// `readCase()` builds the case back. Round trips are exact: a number is shown rounded to
// what a person needs (`displayNumber`: 6 significant digits, so 2π reads 6.28319, not
// 6.283185307179586; the exact value in the tooltip) while the exact double stays in the
// case until the person types in that field; optional fields left blank are omitted (the
// engine applies its default), and fields the form does not know are carried through from
// the loaded case untouched.
//
// Units: each control shows its quantity in the unit system chosen (units.js, from the
// engine's SI unit of the field: catalog.js `fieldUnits`); a speed can be typed in knots
// and the rotor speed in rad/s too. The value kept is always the case's SI value: a number
// typed in another unit is converted once (`fromTyped`: the double nearest to the exact
// product), and a value shown converted keeps its SI double until someone types there.
//
// The layout (which fields, in which groups) is case-layout.js, built from the engine's
// catalog; each field kind's control is form-fields.js. This file is the form itself:
// filling it from a case, reading the case back, the engine's errors at their fields.
//
// Overrides: a field that something the case gives overrides (the drag polynomial beside a
// drag table, the mean line beside a polar: the layout's `overrides`) is disabled, its hint
// the note of what overrides it; its text is kept, so removing the polar or the table gives
// the fields back as they were. Reading the case, an overridden field writes nothing of its
// own: a 0 the loaded case holds there stays (the engine writes the polynomial's unused
// terms as 0, so a case reads back the same), any other value is left out.

import { layoutFor } from "./case-layout.js";
import { fieldUnits } from "./catalog.js";
import { formatQuantity } from "./numbers.js";
import { fromTyped, shownUnit, shownUnitText, toUnit, unitChoices, unitText } from "./units.js";
import { FIELD_KINDS, deletePath, el, errorText, fieldMessage, formatConverted, getPath, idFor, normalizePath, parseNumber, readNumber, setPath, showNumber } from "./form-fields.js";

export { KNOT_M_S } from "./case-layout.js";
export { displayNumber, errorText, fieldMessage, normalizePath, parseNumber } from "./form-fields.js";

/** A table's unit text ("r (m), c (m)") with each column's SI unit in the unit shown ("r (ft), c (ft)"). */
function tableUnitText(text, siUnits) {
  let t = String(text ?? "");
  for (const u of new Set(siUnits)) if (u && shownUnit(u) !== u) t = t.replaceAll(`(${u})`, `(${shownUnitText(u)})`);
  return t;
}

// ---------- the form ----------

/** deletePath, and the object that held the field when it is left empty (an option's
 * block such as `operation.trim`: absent, not `{}`, when its option is not chosen). */
function deleteWithEmptyParent(obj, path) {
  deletePath(obj, path);
  const parent = path.split(".").slice(0, -1).join(".");
  const p = parent ? getPath(obj, parent) : undefined;
  if (p && typeof p === "object" && !Array.isArray(p) && Object.keys(p).length === 0) deletePath(obj, parent);
}

export class CaseForm {
  /**
   * @param {HTMLFormElement} form the form element to fill
   * @param {() => void} onChange called after any edit (debounce it yourself)
   * @param {{ slots?: Object<string, HTMLElement> }} [o] parts of the page the layout's
   *   "slot" items put into the form (the airfoil polar control)
   */
  constructor(form, onChange, { slots = {} } = {}) {
    this.form = form;
    this.slots = slots;
    this.onChange = () => {
      this.applyOverrides();
      onChange();
    };
    this.fields = new Map(); // normalized path → field record
    this.choices = [];
    this.harmonicLists = [];
    this.base = null; // the loaded case: fields the form does not know come from here
    this.kind = null;
  }

  /** Fills the form from a case object (rotor or wing). */
  setCase(caseObj) {
    this.base = structuredClone(caseObj);
    const kind = caseObj.kind === "wing" ? "wing" : "rotor";
    if (kind !== this.kind) this.build(kind);
    for (const f of this.fields.values()) if (!f.dynamic) f.set(getPath(caseObj, f.path));
    for (const ch of this.choices) {
      const present = ch.options.find((o) => [...o.items.map((it) => it.path), o.marker].some((p) => p && getPath(caseObj, p) !== undefined));
      ch.select(present ? present.id : ch.absent ?? ch.options[0].id);
    }
    for (const h of this.harmonicLists) h.set(getPath(caseObj, h.path) ?? []);
    this.applyOverrides();
    // Hints that read other fields (M_tip needs the speed of sound, set after the rpm).
    this.refreshDerived();
    this.clearEngineErrors();
  }

  /**
   * Builds the case from the controls.
   * @returns {{ caseObj: object, errors: {path: string, message: string}[] }} errors are
   *   the values that do not parse (the engine's range checks come separately).
   */
  readCase() {
    const c = structuredClone(this.base ?? {});
    c.kind = this.kind;
    const errors = [];
    const active = new Set();
    for (const ch of this.choices) {
      for (const o of ch.options) {
        for (const it of o.items) {
          if (o.id === ch.selected) active.add(it.path);
          else deleteWithEmptyParent(c, it.path);
        }
      }
    }
    this.applyOverrides();
    for (const f of this.fields.values()) {
      if (f.dynamic) continue;
      if (f.inChoice && !active.has(f.path)) continue;
      if (f.overriddenBy) {
        if (getPath(c, f.path) !== 0) deletePath(c, f.path);
        continue;
      }
      const r = f.get();
      if (r.error) errors.push({ path: f.path, message: r.error });
      else if (r.present) setPath(c, f.path, r.value);
      else deletePath(c, f.path);
    }
    for (const h of this.harmonicLists) {
      const r = h.get();
      errors.push(...r.errors);
      const motion = c.motion ?? (c.motion = {});
      motion[h.path.split(".")[1]] = r.value;
    }
    for (const f of this.fields.values()) {
      if (!f.dynamic) f.showClientError(errors.find((e) => e.path === f.path)?.message ?? "");
    }
    return { caseObj: c, errors };
  }

  /**
   * Puts a polar (`{polar_name}` or `{polar_alpha_deg_cl_cd}`, null for none) into the case
   * in place of the one it had; the fields it overrides are disabled, their text kept.
   */
  setPolar(polar) {
    const a = this.base?.rotor?.airfoil;
    if (!a) return;
    delete a.polar_name;
    delete a.polar_alpha_deg_cl_cd;
    delete a.polars_by_reynolds;
    if (polar) Object.assign(a, polar);
    this.onChange();
  }

  /**
   * Disables each field that something the case gives overrides (the layout's `overrides`),
   * its hint the note of the first that does; a `keep` entry only changes the hint. Of a
   * run of fields with the same note (cd0, cd1, cd2) the first shows it.
   */
  applyOverrides() {
    const memo = new Map();
    // Whether the case gives `path`: a field's own reading (none while it is overridden), else the loaded case's member.
    const gives = (path) => {
      const f = this.fields.get(path);
      if (!f || f.dynamic) return getPath(this.base ?? {}, path) !== undefined;
      if (f.inChoice && !f.isActive()) return false;
      if (state(f).disabled) return false;
      const r = f.get();
      return r.present === true || !!r.error; // a table being typed overrides already
    };
    const state = (f) => {
      if (memo.has(f)) return memo.get(f);
      memo.set(f, { disabled: false, note: "" }); // a cycle reads as not overridden
      const hit = (f.item.overrides ?? []).find((o) => o.paths.some(gives));
      const s = hit ? { disabled: !hit.keep, note: hit.note } : { disabled: false, note: "" };
      memo.set(f, s);
      return s;
    };
    let previous = null;
    for (const f of this.fields.values()) {
      if (f.dynamic || !f.item?.overrides) { previous = null; continue; }
      const s = state(f);
      f.overriddenBy = s.disabled ? s.note : null;
      f.input.disabled = s.disabled;
      f.row.classList.toggle("overridden", s.disabled);
      const repeated = s.disabled && previous?.overriddenBy === s.note && f.row.previousElementSibling === previous.row;
      f.hintEl.textContent = repeated ? "" : s.note || (f.item.hint ?? "");
      f.hintEl.classList.toggle("override-note", !!s.note && !repeated);
      if (s.disabled) f.showClientError("");
      previous = f;
    }
  }

  /** Marks the engine's verdict at the fields it names; returns the errors no field took. */
  showEngineErrors(errs) {
    this.clearEngineErrors();
    const orphans = [];
    for (const e of errs) {
      let p = normalizePath(e.field ?? "");
      let f = null;
      while (p) {
        f = this.fields.get(p);
        if (f) break;
        p = p.includes(".") ? p.slice(0, p.lastIndexOf(".")) : "";
      }
      // A field deeper than any control (a table row: rotor.chord_table_m[2][0]) keeps
      // its own path in the message so the row can be found.
      const full = normalizePath(e.field ?? "");
      // The engine writes SI; a field shown in another unit adds its range in that unit.
      const inUnit = f?.si && shownUnit(f.si) !== f.si && f.item.range ? ` (${f.item.range})` : "";
      if (f && !(f.inChoice && !f.isActive())) f.showEngineError((p === full ? fieldMessage(e) : errorText(e)) + inUnit);
      else orphans.push(e);
    }
    return orphans;
  }

  clearEngineErrors() {
    for (const f of this.fields.values()) f.showEngineError("");
  }

  // ----- building -----

  build(kind) {
    this.kind = kind;
    this.fields.clear();
    this.choices = [];
    this.harmonicLists = [];
    this.form.replaceChildren();
    this.form.dataset.kind = kind;
    for (const group of layoutFor(kind)) {
      const fs = el("fieldset", { "data-group": group.legend }, [el("legend", { text: group.legend })]);
      for (const item of group.items) {
        const node = this.buildItem(item, false);
        if (node) fs.append(node);
      }
      this.form.append(fs);
    }
  }

  buildItem(item, inChoice) {
    switch (item.kind) {
      case "choice": return this.buildChoice(item);
      case "harmonics": return this.buildHarmonics(item);
      case "slot": return this.slots[item.name] ?? null;
      default: return this.buildField(item, inChoice);
    }
  }

  buildChoice(item) {
    const wrap = el("div", { className: "choice-group" });
    const radios = el("div", { className: "choice", role: "radiogroup", "aria-label": item.label });
    radios.append(el("span", { className: "muted", text: item.label + ":" }));
    const panes = new Map();
    const ch = {
      name: item.name, options: item.options, selected: item.options[0].id, absent: item.absent,
      select: (id) => {
        ch.selected = id;
        for (const [oid, pane] of panes) pane.hidden = oid !== id;
        for (const r of radios.querySelectorAll("input")) r.checked = r.value === id;
      },
    };
    for (const o of item.options) {
      const r = el("input", { type: "radio", name: "choice-" + item.name, value: o.id, id: `c-${item.name}-${o.id}` });
      r.addEventListener("change", () => {
        const from = ch.selected;
        const before = this.readCase().caseObj; // the case as the option left gave it
        this.selectCoupled(ch, o.id);
        this.carryOver(ch, from, o.id, before);
        this.onChange();
      });
      radios.append(el("label", {}, [r, document.createTextNode(" " + o.label)]));
      const pane = el("div", { className: "choice-pane" });
      for (const it of o.items) {
        pane.append(this.buildItem(it, true));
        const f = this.fields.get(it.path);
        if (f) f.isActive = () => ch.selected === o.id;
      }
      panes.set(o.id, pane);
    }
    wrap.append(radios, ...panes.values());
    this.choices.push(ch);
    ch.select(ch.selected);
    return wrap;
  }

  /**
   * Switching between two options of one quantity (the collective at the zero-twist station
   * or at 0.75 R) keeps the quantity: the option chosen gets the value of the one left, as
   * `this.carry(fromPath, toPath, value, caseObj)` gives it (the page's hook: collective.js,
   * through the engine; `fromPath` null for an option without a field). Nothing is carried
   * when the hook gives nothing (the field stays as it was), and switching back to an option
   * whose carried value was not touched keeps that option's own exact value.
   */
  carryOver(ch, fromId, toId, caseObj) {
    if (!this.carry) return;
    // An option's one number field; null when it has none; undefined when it has others.
    const numberField = (id) => {
      const items = ch.options.find((x) => x.id === id)?.items ?? [];
      if (items.length === 0) return null;
      return items.length === 1 && items[0].kind === "number" ? this.fields.get(items[0].path) : undefined;
    };
    const from = numberField(fromId);
    const to = numberField(toId);
    if (!to || from === undefined) return;
    const back = from?.carried;
    if (from && back && back.from === to.path && from.exact === back.value && to.exact === back.fromExact) return;
    const v = this.carry(from ? from.path : null, to.path, from ? from.exact : undefined, caseObj);
    if (typeof v !== "number" || !Number.isFinite(v)) return;
    to.set(v);
    to.carried = { from: from ? from.path : null, fromExact: from?.exact, value: v };
  }

  /**
   * The field an engine error on `path` belongs at: a field of a choice's option that is not
   * selected (the engine names `collective_deg` when the collective is missing, whichever
   * option the person chose) is the selected option's field; else `path` itself.
   */
  activePath(path) {
    const f = this.fields.get(path);
    if (!f || !f.inChoice || f.isActive()) return path;
    const ch = this.choices.find((c) => c.options.some((o) => o.items.some((it) => it.path === path)));
    const items = ch?.options.find((o) => o.id === ch.selected)?.items ?? [];
    return items.length === 1 && this.fields.has(items[0].path) ? items[0].path : path;
  }

  /**
   * Selects option `id` of choice `ch`, and keeps coupled options together: options that
   * share a `couple` key (the r/R table gives both the chord and the twist) are selected
   * in every choice at once, and leaving one sends the others back to their first option.
   */
  selectCoupled(ch, id) {
    const was = ch.options.find((o) => o.id === ch.selected)?.couple;
    const now = ch.options.find((o) => o.id === id)?.couple;
    ch.select(id);
    for (const other of this.choices) {
      if (other === ch) continue;
      const mate = now && other.options.find((o) => o.couple === now);
      if (mate) other.select(mate.id);
      else if (was && other.options.find((o) => o.id === other.selected)?.couple === was) other.select(other.options[0].id);
    }
  }

  buildField(item, inChoice) {
    const id = idFor(item.path);
    const kind = FIELD_KINDS[item.kind];
    // A blade table (r/R, c/R, β), or a table marked wide (the drag table), takes the panel's whole width under its label, so every column shows.
    const wide = item.kind === "table" && (item.columns === 3 || item.wide);
    const row = el("div", { className: wide ? "field wide" : "field", "data-path": item.path });
    const label = el("label", { for: id, text: item.label, title: item.range });
    const control = el("div", { className: "control" });
    const errEl = el("div", { className: "field-error", id: id + "-error", "aria-live": "polite" });
    // The engine's SI unit(s) of the field; a table's per column.
    const siUnits = fieldUnits(item.path);
    if (siUnits) item = { ...item, si: siUnits };
    const isNumber = item.kind === "number" || item.kind === "int";
    const si = isNumber && siUnits?.length === 1 ? siUnits[0] : null;
    const f = { path: item.path, item, inChoice, row, exact: undefined, clientError: "", engineError: "", isActive: () => true, unitSelect: null, si };
    // The speeds people also type in other units (kn, rad/s): a menu; any other field shows the system's unit.
    f.choices = si ? (item.derived ? unitChoices(si) : [shownUnit(si)]) : [];
    f.unitId = () => (f.unitSelect ? f.unitSelect.value : si ? shownUnit(si) : null);
    const input = kind.make(item, id, () => this.onChange());
    input.setAttribute("aria-describedby", errEl.id);
    control.append(input);

    // Units: fixed text, or a select for quantities people type in several units.
    const unitShown = si ? shownUnitText(si) : item.kind === "table" && siUnits ? tableUnitText(item.unit, siUnits) : item.unit;
    if (f.choices.length > 1) {
      f.unitSelect = el("select", { "aria-label": item.label + " unit", id: id + "-unit" });
      for (const u of f.choices) f.unitSelect.append(el("option", { value: u, text: unitText(u) }));
      control.append(el("span", { className: "unit" }, [f.unitSelect]));
    } else if (unitShown !== undefined && unitShown !== null && unitShown !== "") {
      control.append(el("span", { className: "unit", text: unitShown }));
    }
    const hintEl = el("div", { className: "hint", text: item.hint ?? "" });
    row.append(label, control, hintEl, errEl);
    f.hintEl = hintEl;
    f.updateDerived = () => this.showDerived(f, hintEl);

    f.set = (v) => {
      kind.set(input, v, f);
      f.showClientError("");
      f.updateDerived();
    };
    f.get = () => kind.get(input, item, f, this.base);
    f.showClientError = (msg) => { f.clientError = msg; f.render(); };
    f.showEngineError = (msg) => { f.engineError = msg; f.render(); };
    f.render = () => {
      const msg = f.clientError || f.engineError;
      errEl.textContent = msg;
      row.classList.toggle("invalid", !!msg);
      if (input.setAttribute) input.setAttribute("aria-invalid", msg ? "true" : "false");
    };
    if (kind.event) input.addEventListener(kind.event, () => this.onChange());
    if (item.kind === "number" || item.kind === "int") this.followNumber(f, input);
    f.input = input;
    this.fields.set(item.path, f);
    return row;
  }

  /** Numbers: the exact value (SI, the case's) changes only when the person types, converted once from the unit shown. */
  followNumber(f, input) {
    input.addEventListener("input", () => {
      const v = f.si ? fromTyped(input.value, f.unitId()) : parseNumber(input.value);
      f.exact = v === null ? undefined : v;
      f.updateDerived();
      this.refreshDerived();
      this.onChange();
    });
    f.unitSelect?.addEventListener("change", () => {
      if (typeof f.exact === "number") showNumber(input, f.exact, f.unitId(), f.si);
      f.updateDerived();
    });
  }

  /** A field's hint with what follows from its value (the speed in the other unit; Ω, tip speed and M_tip). */
  showDerived(f, hintEl) {
    const item = f.item;
    if (!item.derived) return;
    const v = f.exact;
    if (typeof v !== "number") { hintEl.textContent = item.hint ?? ""; return; }
    if (item.derived === "speed") {
      const own = shownUnit("m/s");
      const other = f.unitId() === "kn" ? own : "kn";
      hintEl.textContent = `= ${formatConverted(toUnit(v, other))} ${unitText(other)}`;
    } else if (item.derived === "rpm") {
      const omega = (v * 2 * Math.PI) / 60;
      const R = this.fields.get("rotor.radius_m")?.exact;
      const a = this.fields.get("operation.speed_of_sound_m_s")?.exact;
      let t = f.unitId() === "rad/s" ? `= ${formatConverted(v)} rpm` : `Ω = ${formatQuantity(omega, "speed")} rad/s`;
      // Only a radius that can be one (a negative R has its own error; the mutated-input campaign: "tip speed -218.0 m/s").
      const rOk = typeof R === "number" && R > 0 && omega > 0;
      if (rOk) t += `, tip speed ${formatQuantity(omega * R, "speed", "m/s")} ${shownUnitText("m/s")}`;
      if (rOk && typeof a === "number" && a > 0) t += `, M_tip ${formatQuantity((omega * R) / a, "ratio")}`;
      hintEl.textContent = t;
    }
  }

  refreshDerived() {
    for (const f of this.fields.values()) f.updateDerived?.();
  }

  buildHarmonics(item) {
    const wrap = el("div", { className: "harmonics", "data-path": item.path });
    const addBtn = el("button", { type: "button", className: "small-btn", text: "+ add" });
    wrap.append(el("h4", {}, [el("span", { text: item.label }), addBtn]));
    const list = el("div", { className: "harmonic-rows" });
    const empty = el("p", { className: "empty-note", text: "none" });
    wrap.append(list, empty);
    const rows = []; // { cells: [{col, input, errEl}], row, base }
    const h = { path: item.path };
    // A column with an SI unit (a flap's tip amplitude, m) is shown and typed in the unit system's.
    item = {
      ...item,
      columns: item.columns.map((col) => {
        const si = fieldUnits(`${item.path}[].${col.key}`)?.[0];
        if (!si || shownUnit(si) === si) return col;
        return { ...col, si, shown: shownUnit(si), label: col.label.replace(`(${si})`, `(${shownUnitText(si)})`) };
      }),
    };

    const addRow = (values, baseObj) => {
      const row = el("div", { className: "harmonic-row" });
      const r = { row, cells: [], base: baseObj ?? {} };
      item.columns.forEach((col) => {
        const input = el("input", { type: "text", inputmode: "decimal", placeholder: col.placeholder, "aria-label": col.label, spellcheck: "false" });
        showNumber(input, values?.[col.key], col.shown, col.si);
        input.addEventListener("input", () => this.onChange());
        row.append(el("label", { title: col.range }, [document.createTextNode(col.label), input]));
        r.cells.push({ col, input });
      });
      const rm = el("button", { type: "button", className: "small-btn", text: "×", "aria-label": "remove" });
      rm.addEventListener("click", () => {
        rows.splice(rows.indexOf(r), 1);
        row.remove();
        sync();
        this.onChange();
      });
      r.errEl = el("div", { className: "field-error" });
      row.append(rm, r.errEl);
      list.append(row);
      rows.push(r);
      sync();
    };
    // Row fields register under "motion.pitch.<i>.<key>" so engine errors find them.
    const sync = () => {
      empty.hidden = rows.length > 0;
      for (const key of [...this.fields.keys()]) if (key.startsWith(item.path + ".")) this.fields.delete(key);
      rows.forEach((r, i) => {
        const showErr = () => {
          const msgs = r.cells.map((c) => c.clientError || c.engineError).filter(Boolean);
          r.errEl.textContent = msgs.join("; ");
          r.row.classList.toggle("invalid", msgs.length > 0);
        };
        const rowRec = { path: `${item.path}.${i}`, dynamic: true, isActive: () => true, showEngineError: (m) => { r.rowError = m; r.cells[0].engineError = m; showErr(); }, showClientError: () => {} };
        this.fields.set(rowRec.path, rowRec);
        for (const c of r.cells) {
          c.clientError = c.clientError ?? "";
          c.engineError = "";
          const rec = {
            path: `${item.path}.${i}.${c.col.key}`, dynamic: true, isActive: () => true,
            showEngineError: (m) => { c.engineError = m; c.input.classList.toggle("invalid", !!(m || c.clientError)); showErr(); },
            showClientError: (m) => { c.clientError = m; c.input.classList.toggle("invalid", !!(m || c.engineError)); showErr(); },
          };
          this.fields.set(rec.path, rec);
        }
      });
    };
    addBtn.addEventListener("click", () => {
      addRow(null, null);
      this.onChange();
    });

    h.set = (arr) => {
      rows.splice(0).forEach((r) => r.row.remove());
      for (const v of arr) addRow(v, v);
      sync();
    };
    h.get = () => {
      const errors = [];
      const value = rows.map((r, i) => {
        const o = structuredClone(r.base);
        for (const c of r.cells) {
          const path = `${item.path}.${i}.${c.col.key}`;
          const t = c.input.value.trim();
          if (t === "") {
            if (c.col.optional) delete o[c.col.key];
            else errors.push({ path, message: `${c.col.label}: required` });
            continue;
          }
          const v = readNumber(c.input, c.col.shown);
          if (v === null) errors.push({ path, message: `${c.col.label}: enter a number` });
          else o[c.col.key] = v;
        }
        return o;
      });
      rows.forEach((r, i) => r.cells.forEach((c) => {
        const e = errors.find((x) => x.path === `${item.path}.${i}.${c.col.key}`);
        this.fields.get(`${item.path}.${i}.${c.col.key}`)?.showClientError(e ? e.message : "");
      }));
      return { value, errors };
    };
    this.harmonicLists.push(h);
    return wrap;
  }
}
