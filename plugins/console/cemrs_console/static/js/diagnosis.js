// The core's diagnosis (cemrs diagnose) under the answer: its text in the session's pack, each
// value of D a chip, and the best changes of D, each value one click from being set (still one
// edit at a time). Every Set button carries the revision of D and the plan S the diagnosis was
// computed on (data-revision, data-solution), so that the page can turn it off once D moved on.

import { chipMaker, prose } from "./answer.js";
import { clear, entryName, entryValue, h, shortOf } from "./util.js";
import { t } from "./words.js";

const SHOWN = 5;

// The range of values over which a single change succeeds, as the text words it.
function rangeText(entry, range) {
  if (!range || (range.low === null && range.high === 0)) return null; // down to 0 and ending there: the value 0
  const low = range.low_shown === null ? null
    : t(range.low_strict ? "diagnosis.more_than" : "diagnosis.at_least", { value: entryValue(entry, range.low_shown) });
  const high = range.high_shown === null ? null
    : t(range.high_strict ? "diagnosis.less_than" : "diagnosis.at_most", { value: entryValue(entry, range.high_shown) });
  return low && high ? t("diagnosis.between", { low, high }) : low || high;
}

// The best candidate of each set of entries, in rank order, as the text shows them (the JSON
// keeps every value tried; the state's last diagnosis keeps only these).
function distinct(candidates) {
  const seen = new Set();
  return candidates.filter((c) => {
    const key = c.changes.map((ch) => ch.entry).join(" ");
    if (seen.has(key)) return false;
    seen.add(key);
    return true;
  });
}

function effectText(candidate) {
  if (candidate.chosen) return t("diagnosis.chosen");
  if (candidate.keeps) return t("diagnosis.keeps");
  const rel = candidate.relative_difference;
  let out = candidate.system_makespan === null ? t("diagnosis.feasible") : null;
  if (out === null && rel !== null && rel !== undefined) {
    const pct = Math.abs(rel * 100);
    out = pct < 0.5 ? t("diagnosis.as_long") : t("diagnosis.shorter", { percent: pct.toFixed(0) });
  }
  if (candidate.chosen === false) out = out ? t("diagnosis.but_other", { effect: out }) : t("diagnosis.other");
  return out;
}

// ``doc`` is the diagnose JSON, or the session's last diagnosis as the state keeps it; hooks:
// edit(entry, value), blocked (a reason the Set buttons are off, or null), revision (D's
// revision now, used when the doc has none), openEntry (a chip's editor).
export function renderDiagnosis(node, doc, hooks) {
  clear(node);
  node.hidden = !doc;
  if (!doc) return;
  const asked = doc.asked || (doc.foil || []).map(shortOf);
  node.append(h("h3", { text: asked.length ? t("diagnosis.title", { foil: asked.join("; ") }) : t("diagnosis.title_infeasible") }));
  const revision = doc.revision ?? hooks.revision;
  if (doc.segments && doc.segments.length && hooks.openEntry) {
    node.append(prose(doc.segments, chipMaker(hooks.openEntry), { class: "prose text" }));
  } else if (doc.text) {
    node.append(h("pre", { class: "text", text: doc.text }));
  }
  const best = doc.best || distinct((doc.candidates || []).filter((c) => c.success));
  if (!best.length) return;
  const list = h("ol", { class: "candidates", "aria-label": t("diagnosis.list") });
  for (const candidate of best.slice(0, SHOWN)) {
    const item = h("li");
    for (const change of candidate.changes) {
      const name = entryName(change.entry);
      const to = entryValue(change.entry, change.new); // exactly what the button sets
      const range = candidate.changes.length === 1 ? rangeText(change.entry, candidate.range) : null;
      item.append(h("span", { class: "change", text: `${name}: ${entryValue(change.entry, change.old)} → ${to}` }),
        ...(range ? [h("span", { class: "note", text: ` ${t("diagnosis.range", { range })}` })] : []), " ",
        h("button", {
          type: "button", class: "set", disabled: Boolean(hooks.blocked), title: hooks.blocked || null,
          dataset: { entry: change.entry, value: String(change.new), revision: revision ?? "",
            solution: doc.solution ?? "" },
          onclick: () => hooks.edit(change.entry, change.new),
        }, t("diagnosis.set", { name, value: to })), " ");
    }
    const effect = effectText(candidate);
    if (effect) item.append(h("span", { class: "note", text: effect }));
    list.append(item);
  }
  node.append(list);
}
