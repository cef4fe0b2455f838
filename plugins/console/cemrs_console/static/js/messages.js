// Messages beside what they report. ``where`` gives the element a message is about, looked
// up again after each redraw; the message goes into the flow right after it (after its table
// row, for a value of D), so it covers nothing. It leaves after a few seconds (an error, to be
// read, after a few more, or when dismissed, or at the next action); "progress" stays until the
// work it reports ends. #message, a live region, says the same to a screen reader.

import { h } from "./util.js";
import { t } from "./words.js";

const TOAST_MS = { info: 5000, ok: 5000, error: 12000, progress: null };
let toast = null; // the message on screen: {text, kind, where}
let toastTimer = null;
let placed = () => {}; // called when a message came, went or moved (the panels' rows align again)

export function onPlaced(fn) {
  placed = fn;
}

export function currentToast() {
  return toast;
}

export function message(text, kind = "info", where = null) {
  document.getElementById("message").textContent = text || "";
  toast = text ? { text, kind, where } : null;
  clearTimeout(toastTimer);
  const ms = TOAST_MS[kind];
  if (text && ms) toastTimer = setTimeout(() => { toast = null; placeToast(); }, ms);
  placeToast();
}

const shown = (node) => node && node.isConnected && node.getClientRects().length > 0;
const first = (...selectors) => () => selectors.map((q) => document.querySelector(q)).find(shown) || null;
export const near = {
  system: first("#bar-message"), // beside the header's buttons: Undo, Redo, Replan, Save, the choices
  ask: first("#builder form.typed", "#sandbox-title"),
  answer: first("#answer h3", "#sandbox-title"),
  diagnosis: first("#diagnosis h3", "#answer", "#sandbox-title"),
  gate: first("#study-gate h3", "#sandbox-title"),
  entry: (entry) => first(`input.editor[data-entry="${CSS.escape(entry)}"]`, `button.edit[data-entry="${CSS.escape(entry)}"]`,
    "#diagnosis h3", "#bar-message"),
};

export function placeToast() {
  const had = document.querySelector(".toast");
  for (const old of document.querySelectorAll(".toast-row, .toast")) old.remove();
  const now = toast;
  if (!now) {
    if (had) placed();
    return;
  }
  const anchor = (now.where && now.where()) || near.system();
  if (!anchor) return;
  const node = h("div", { class: `toast ${now.kind}` }, h("span", { text: now.text }),
    now.kind === "error" ? h("button", { type: "button", class: "dismiss", "aria-label": t("msg.dismiss"),
      onclick: () => message("") }, "×") : null);
  const row = anchor.closest("tr");
  if (anchor.classList.contains("slot")) {
    anchor.append(node);
  } else if (row) {
    const columns = [...row.children].reduce((n, c) => n + (c.colSpan || 1), 0);
    row.after(h("tr", { class: "toast-row" }, h("td", { colspan: columns }, node)));
  } else {
    anchor.after(node);
  }
  placed(); // a message under the Ask button makes that panel's first row taller: S keeps beside S'
}
