// Small DOM helpers shared by the page's modules: query, table cells, the message bar and the run state on <body>; uses the DOM only.

export const $ = (sel) => document.querySelector(sel);

/** A table cell (or any element) holding `text`, with the given attributes. */
export function cell(tag, text, attrs = {}) {
  const c = document.createElement(tag);
  c.textContent = text;
  for (const [k, v] of Object.entries(attrs)) c.setAttribute(k, v);
  return c;
}

export function showMessage(text, kind = "error") {
  const m = $("#message");
  $("#message-text").textContent = text; // text only, never HTML: names come from links and files
  m.classList.toggle("info", kind === "info");
  m.hidden = false;
}

export function hideMessage() {
  $("#message").hidden = true;
}

/** The page's run state, `<body data-run-state>`: loading, idle, running, done, error, cancelled. */
export function setRunState(s) {
  document.body.dataset.runState = s;
}
