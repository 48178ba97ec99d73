// Case I/O: case files (Load case…, drag and drop, Save case) and share links (Copy link, opening one, hashchange); uses the DOM, share.js, export.js and the page state, CasePanel and run request it is given.
import { $, hideMessage, setRunState, showMessage } from "./dom.js";
import { MAX_CASE_BYTES, SCHEMA_VERSION, ShareLinkError, decodeCaseHash, encodeCaseHash, isShareHash, shown } from "./share.js";
import { download, safeName } from "./export.js";

/** Why an object read from a file is not a case this page reads, or null. */
export function checkCaseShape(obj) {
  if (obj === null || typeof obj !== "object" || Array.isArray(obj)) return "it does not hold a JSON object";
  if (obj.schema_version !== SCHEMA_VERSION) return `its schema_version is ${shown(obj.schema_version)}; this page reads version ${SCHEMA_VERSION}`;
  if (obj.kind !== "rotor" && obj.kind !== "wing") return `its kind is ${shown(obj.kind)}; expected "rotor" or "wing"`;
  return null;
}

export class CaseIO {
  /**
   * @param {object} o
   * @param {object} o.state the page state (form, run)
   * @param {import("./case-panel.js").CasePanel} o.casePanel validation and loading
   * @param {(caseObj: object, o?: {fromLink?: boolean}) => void} o.requestRun runs a case (asks first if one is running or it is costly; a link's costly case waits)
   */
  constructor({ state, casePanel, requestRun }) {
    this.state = state;
    this.casePanel = casePanel;
    this.requestRun = requestRun;
    this.#wireFiles();
    this.#wireLinks();
  }

  /** Loads a case file; a bad one leaves the current case as it is, with a message. */
  async loadFile(file) {
    if (file.size > MAX_CASE_BYTES) {
      showMessage(`Cannot load "${file.name}": it is ${file.size} bytes; a case file is at most ${MAX_CASE_BYTES} bytes (a preset is about 1 kB). The current case is unchanged.`);
      return;
    }
    let obj;
    try {
      const bytes = new Uint8Array(await file.arrayBuffer());
      let text;
      try {
        text = new TextDecoder("utf-8", { fatal: true }).decode(bytes);
      } catch {
        showMessage(`Cannot load "${file.name}": it is not UTF-8 text (a case file is JSON text). The current case is unchanged.`);
        return;
      }
      obj = JSON.parse(text);
    } catch (e) {
      showMessage(`Cannot load "${file.name}": it is not valid JSON (${e.message}). The current case is unchanged.`);
      return;
    }
    const shape = checkCaseShape(obj);
    if (shape) {
      showMessage(`Cannot load "${file.name}": ${shape}. The current case is unchanged.`);
      return;
    }
    const bad = this.casePanel.problems(obj);
    if (bad) {
      showMessage(`Cannot load "${file.name}": the case is not valid.\n${bad}\nThe current case is unchanged.`);
      return;
    }
    hideMessage();
    this.casePanel.loadForeign(obj);
    showMessage(`Loaded "${file.name}".`, "info");
  }

  /** Opens a share link: restores the case and runs it (if cheap, see cost-gate.js); a bad link loads and runs nothing. */
  async openShareLink(hash) {
    let obj;
    try {
      obj = await decodeCaseHash(hash);
    } catch (e) {
      const why = e instanceof ShareLinkError ? e.message : String(e?.message ?? e);
      showMessage(`Cannot open the share link: ${why}. Nothing was loaded or run.`);
      setRunState(this.state.run ? document.body.dataset.runState : "idle");
      return false;
    }
    const bad = this.casePanel.problems(obj);
    if (bad) {
      showMessage(`Cannot open the share link: its case is not valid.\n${bad}\nNothing was loaded or run.`);
      return false;
    }
    hideMessage();
    const valid = this.casePanel.loadForeign(obj);
    if (valid) this.requestRun(valid, { fromLink: true });
    return true;
  }

  #wireFiles() {
    $("#load-case-btn").addEventListener("click", () => $("#case-file-input").click());
    $("#case-file-input").addEventListener("change", (e) => {
      const f = e.target.files?.[0];
      if (f) this.loadFile(f);
      e.target.value = "";
    });
    let depth = 0;
    const overlay = $("#drop-overlay");
    const hasFiles = (e) => [...(e.dataTransfer?.types ?? [])].includes("Files");
    window.addEventListener("dragenter", (e) => { if (hasFiles(e)) { depth++; overlay.hidden = false; } });
    window.addEventListener("dragleave", () => { depth = Math.max(0, depth - 1); if (depth === 0) overlay.hidden = true; });
    window.addEventListener("dragover", (e) => { if (hasFiles(e)) e.preventDefault(); });
    window.addEventListener("drop", (e) => {
      if (!hasFiles(e)) return;
      depth = 0;
      overlay.hidden = true;
      if (e.defaultPrevented) return; // taken by a drop zone of its own (the measured-data card)
      e.preventDefault();
      const f = e.dataTransfer.files?.[0];
      if (f) this.loadFile(f);
    });
    $("#save-case-btn").addEventListener("click", () => {
      const { caseObj, errors } = this.state.form.readCase();
      if (errors.length) {
        showMessage("Some values do not parse yet (marked in the form); fix them to save the case.");
        return;
      }
      download(`${safeName(caseObj.name)}.json`, JSON.stringify(caseObj, null, 2) + "\n", "application/json");
    });
  }

  #wireLinks() {
    $("#copy-link-btn").addEventListener("click", async () => {
      const caseObj = this.casePanel.validate();
      if (!caseObj) {
        showMessage("The case has values to fix (marked in the form); a link is made of a valid case only.");
        return;
      }
      const hash = await encodeCaseHash(caseObj);
      const url = `${location.origin}${location.pathname}${location.search}#${hash}`;
      history.replaceState(null, "", "#" + hash);
      $("#share-box").hidden = false;
      const input = $("#share-url");
      input.value = url;
      input.select();
      try {
        await navigator.clipboard.writeText(url);
        $("#share-status").textContent = "Copied to the clipboard.";
      } catch {
        $("#share-status").textContent = "Copy it from the box (the clipboard was not available).";
      }
    });
    window.addEventListener("hashchange", () => {
      // A sweep link (sweep=...) is opened by the sweep panel (main.js), not run as one case.
      if (isShareHash(location.hash) && !new URLSearchParams(location.hash.slice(1)).has("sweep")) this.openShareLink(location.hash);
    });
  }
}
