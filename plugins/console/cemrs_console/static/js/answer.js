// The sandbox's answer: S' on its own map and Gantt chart beside S, the explanation as
// readable lines whose values of D are chips, and the history of questions asked (each one
// can be shown again, marked when it was computed for another D or S).

import { renderGantt } from "./gantt.js";
import { renderMap } from "./map.js";
import { clear, clock, entryName, h, minutes } from "./util.js";
import { t } from "./words.js";

const $ = (id) => document.getElementById(id);

// --- the explanation as prose ------------------------------------------------------------
// The text's lines, each with its indentation, whether it is a bullet, and its parts (a
// part with an ``entry`` shows a value of D). ``segments`` joined are the text.
function lines(segments) {
  const out = [[]];
  for (const seg of segments) {
    seg.text.split("\n").forEach((piece, i) => {
      if (i) out.push([]);
      if (piece) out[out.length - 1].push({ text: piece, entry: seg.entry });
    });
  }
  return out.map((parts) => {
    let depth = 0;
    let bullet = false;
    if (parts.length && !parts[0].entry) {
      const m = /^(\s*)([*•-]\s+)?/.exec(parts[0].text);
      depth = m[1].length;
      bullet = Boolean(m[2]);
      parts[0] = { text: parts[0].text.slice(m[0].length) };
      if (!parts[0].text) parts.shift();
    }
    return { depth, bullet, parts };
  }).filter((line) => line.parts.length);
}

// Lines without a bullet at the margin are paragraphs; bullets are list items, nested by
// their indentation, as the terminal shows them.
export function prose(segments, chip, attrs = {}) {
  const root = h("div", { class: "prose", ...attrs });
  const stack = []; // the open lists: {depth, list}
  const lastItem = () => (stack.length ? stack[stack.length - 1].list.lastElementChild : null);
  for (const line of lines(segments)) {
    const content = line.parts.map((p) => (p.entry ? chip(p) : p.text));
    if (!line.bullet) {
      if (line.depth === 0) {
        stack.length = 0;
        root.append(h("p", {}, ...content));
      } else {
        // a line indented under the one above, as deep as the terminal shows it (2 spaces, 1em)
        const item = lastItem();
        (item || root).append(h("p", { class: "more", style: item ? null : `padding-left:${line.depth / 2}em` }, ...content));
      }
      continue;
    }
    while (stack.length && stack[stack.length - 1].depth > line.depth) stack.pop();
    if (!stack.length || stack[stack.length - 1].depth < line.depth) {
      const list = h("ul");
      (lastItem() || root).append(list);
      stack.push({ depth: line.depth, list });
    }
    stack[stack.length - 1].list.append(h("li", {}, ...content));
  }
  return root;
}

// A value of D in a sentence: a button that opens that value's editor in the tables.
export function chipMaker(openEntry) {
  return (part) => h("button", { type: "button", class: "chip", dataset: { chip: part.entry },
    "aria-label": t("chip.edit", { name: entryName(part.entry), value: part.text.trim() }),
    title: t("chip.edit_title", { name: entryName(part.entry) }),
    onclick: () => openEntry(part.entry) }, part.text);
}

function oldValue(part) {
  return h("span", { class: "chip old", title: t("chip.old") }, part.text);
}

// A visible line above a figure's drawing, saying what it shows.
function caption(figure, text) {
  figure.prepend(h("p", { class: "plan-caption", text }));
}

function percent(value, reference) {
  const change = reference ? ((value - reference) / reference) * 100 : 0;
  return `${change >= 0 ? "+" : ""}${change.toFixed(0)}%`;
}

function placeholder(view, text, mapCaption) {
  const st = view.state;
  // the scene without routes: its robots and tasks can be picked already
  renderMap($("map-f"), { domain: st.domain, solution: null, colours: view.colours, sessionId: st.id,
    caption: mapCaption, onPick: view.onPick, selected: view.selected });
  clear($("gantt-f")).append(h("p", { class: "placeholder", text }));
}

// ``view``: state, answer (the CLI's explain JSON or null), answerN, basis, outdated (why the
// answer no longer holds, or null), colours, span, onPick, selected, openEntry, adopt, blocked.
export function renderAnswer(view) {
  const { state: st, answer: doc } = view;
  const box = clear($("answer"));
  if (!doc) {
    $("foil-makespan").textContent = "";
    placeholder(view, t("answer.none_gantt"), t("answer.none_map"));
    box.append(h("p", { class: "placeholder", text: t("answer.none") }));
    return;
  }
  const foil = doc.foil_solution;
  const system = doc.system.makespan;
  const details = doc.details || {};
  const nearest = !doc.feasible && details.nearest && details.nearest.found && details.nearest.solution ? details.nearest : null;
  if (view.outdated) {
    $("foil-makespan").textContent = "";
    placeholder(view, t("answer.outdated_gantt"), t("answer.outdated_map"));
  } else if (foil && foil.feasible) {
    $("foil-makespan").textContent = t("answer.makespan", { minutes: minutes(foil.makespan), change: percent(foil.makespan, system) });
    renderMap($("map-f"), { domain: st.domain, solution: foil, colours: view.colours, sessionId: st.id,
      caption: t("answer.map"), onPick: view.onPick, selected: view.selected });
    renderGantt($("gantt-f"), { domain: st.domain, solution: foil, colours: view.colours, span: view.span, reference: system,
      caption: t("answer.gantt") });
  } else if (nearest) {
    // S' is infeasible; the plan drawn is the nearest feasible one the answer names
    const what = t("answer.nearest");
    $("foil-makespan").textContent = t("answer.nearest_makespan", { minutes: minutes(nearest.makespan),
      change: percent(nearest.makespan, system) });
    renderMap($("map-f"), { domain: st.domain, solution: nearest.solution, colours: view.colours, sessionId: st.id,
      caption: t("answer.nearest_map"), onPick: view.onPick, selected: view.selected });
    caption($("map-f"), what);
    renderGantt($("gantt-f"), { domain: st.domain, solution: nearest.solution, colours: view.colours, span: view.span,
      reference: system, caption: t("answer.nearest_gantt") });
    caption($("gantt-f"), t("answer.nearest_caption", { what, minutes: minutes(nearest.makespan) }));
  } else {
    $("foil-makespan").textContent = t("answer.infeasible");
    // an infeasible foil has no routes: its map still shows where everything is
    renderMap($("map-f"), { domain: st.domain, solution: foil || { feasible: false }, colours: view.colours, sessionId: st.id,
      caption: t("answer.map"), onPick: view.onPick, selected: view.selected });
    clear($("gantt-f")).append(h("p", { class: "placeholder", text: t("answer.infeasible_gantt") }));
  }

  const at = st.history.findIndex((x) => x.n === view.answerN);
  const item = st.history[at];
  const revision = view.basis ? ` · ${t("answer.revision", { revision: view.basis.revision })}` : "";
  box.append(h("h3", { id: "answer-title", tabindex: -1 }, at >= 0 ? t("answer.title_n", { n: at + 1 }) : t("answer.title"),
    h("span", { class: "meta", text: ` ${doc.explainer} · Z ${doc.threshold}${item ? ` · ${item.templates}` : ""}${revision}` })));
  if (view.outdated) {
    box.append(h("p", { class: "outdated", id: "answer-outdated" }, h("span", { class: "badge warn", text: t("outdated.badge") }),
      " ", t(details.better_than_system ? "answer.outdated_better" : "answer.outdated", { why: view.outdated })));
  }
  if (item && item.worded) {
    box.append(h("ul", { class: "questions", "aria-label": t("answer.questions") },
      ...item.worded.split("\n").filter(Boolean).map((q) => h("li", { text: unprefixed(q, t("answer.question_prefix")) }))));
  }
  const segments = doc.segments && doc.segments.length ? doc.segments : [{ text: doc.text }];
  // an answer out of date shows D's values of then: plain text, not editors of today's values
  box.append(prose(segments, view.outdated ? oldValue : chipMaker(view.openEntry), { id: "explanation" }));
  if (details.better_than_system && foil && foil.feasible && !st.study) box.append(adoptOffer(view, foil, system));
  for (const note of doc.notes) box.append(h("p", { class: "note", text: note }));
}

// The pack's questions template starts each line with its "Q:"; the list shows the questions alone.
function unprefixed(line, prefix) {
  return line.startsWith(prefix) ? line.slice(prefix.length).trimStart() : line;
}

// S' better than S: the planner missed it, and S' can become the session's plan.
function adoptOffer(view, foil, system) {
  const why = view.outdated ? t("adopt.outdated")
    : view.state.stale ? t("adopt.stale")
    : view.answerN === null ? t("adopt.saving")
    : view.blocked || null;
  const offer = h("div", { class: "adopt" }, h("p", {
    text: t("adopt.offer", { minutes: minutes(foil.makespan), less: minutes(system - foil.makespan) }) }));
  const button = h("button", { type: "button", id: "adopt", class: "primary", disabled: Boolean(why),
    "aria-describedby": why ? "adopt-why" : null, onclick: () => view.adopt(view.answerN) }, t("adopt.button"));
  offer.append(button);
  if (why) offer.append(h("span", { id: "adopt-why", class: "note", text: ` ${why}` }));
  return offer;
}

export function renderHistory(st, current, show) {
  const list = clear($("history"));
  if (!st.history.length) list.append(h("li", { class: "empty", text: t("history.none") }));
  st.history.forEach((item, i) => {
    const [s, f] = item.makespans || [null, null];
    const outcome = item.error ? t("history.refused", { error: item.error })
      : item.feasible ? t("history.feasible", { minutes: minutes(f), system: minutes(s) }) : t("history.infeasible");
    const earlier = item.revision !== st.revision ? ` ${t("history.earlier_d")}`
      : item.solution !== st.solution_id ? ` ${t("history.another_s")}` : "";
    const text = `${i + 1}. ${clock(item.at)} · ${item.foil.join("; ")} · ${outcome}`;
    const button = h("button", { type: "button", class: `history-item${item.n === current ? " current" : ""}${earlier ? " earlier" : ""}`,
      disabled: Boolean(item.error), "aria-current": item.n === current ? "true" : null, dataset: { n: item.n },
      onclick: () => show(item.n) }, text, " ", h("span", { class: "revision",
        text: `${t("answer.revision", { revision: item.revision })}${earlier}` }));
    list.prepend(h("li", {}, button)); // newest first
  });
}
