// The page's labels in the words of the session's template pack (its console_labels template,
// served at /api/labels/PACK with the English pack's text for what it lacks). ``t(key, vars)``
// is a label with its {name} placeholders filled; index.html marks its own texts with data-t
// (the element's text), data-t-aria-label, data-t-title and data-t-placeholder (an attribute).

let words = {};
let current = null; // the pack whose labels are loaded

export function t(key, vars = {}) {
  const text = key in words ? words[key] : key; // an unknown key shows as itself: a test names it
  return text.replace(/\{(\w+)\}/g, (all, name) => (name in vars ? String(vars[name]) : all));
}

export function wordsPack() {
  return current;
}

// Loads a pack's labels and puts them on the page's own texts; gives the problems of the pack's
// template (each a line naming the pack and the template; its texts are then the English ones).
export async function loadWords(pack) {
  // fetch itself, not util.js's api: util.js words its own texts with t()
  const response = await fetch(`/api/labels/${encodeURIComponent(pack)}`);
  const doc = await response.json();
  if (!response.ok) throw new Error(doc.detail || response.statusText);
  words = doc.labels;
  current = pack;
  applyWords(document);
  return doc.problems;
}

const ATTRIBUTES = ["aria-label", "title", "placeholder"];

export function applyWords(root) {
  document.documentElement.lang = t("page.lang");
  for (const node of root.querySelectorAll("[data-t]")) node.textContent = t(node.dataset.t);
  for (const attr of ATTRIBUTES) {
    for (const node of root.querySelectorAll(`[data-t-${attr}]`)) node.setAttribute(attr, t(node.getAttribute(`data-t-${attr}`)));
  }
}
