// The problem description D as tables whose values are edited one at a time, and the edit log.

import { clear, clock, entryName, entryValue, h, minutes, num, robotTip, taskTip } from "./util.js";
import { attachTip } from "./tooltip.js";
import { t } from "./words.js";

// One value of D as a button; clicking it opens an input in its place (one editor at a time).
// ``hooks.revealed`` holds the entries the answer on screen shows: their cells are marked.
function value(entry, current, hooks, disabled) {
  const shown = hooks.revealed.has(entry);
  const cell = h("td", { class: `value${shown ? " revealed" : ""}` });
  const changed = hooks.changed(entry);
  const name = entryName(entry);
  const show = () => {
    const words = t("tables.edit", { name, value: entryValue(entry, current) }) + (changed ? t("tables.edit_changed") : "") +
      (shown ? t("tables.edit_revealed") : "");
    clear(cell).append(h("button", { type: "button", class: `edit${changed ? " changed" : ""}`, disabled, dataset: { entry },
      "aria-label": words, onclick: open }, num(current)));
  };
  const open = () => {
    hooks.closeEditors();
    const speed = entry.endsWith(".speed");
    const input = h("input", { type: "number", step: "any", value: String(current), class: "editor",
      "aria-label": t(speed ? "tables.new_speed" : "tables.new_value", { name }), dataset: { entry } });
    const done = async (commit) => {
      if (!input.isConnected) return;
      const text = input.value.trim();
      if (commit && text !== "" && Number(text) !== current) await hooks.edit(entry, Number(text));
      else { show(); cell.querySelector("button").focus(); }
    };
    input.addEventListener("keydown", (e) => {
      if (e.key === "Enter") { e.preventDefault(); done(true); }
      if (e.key === "Escape") { e.preventDefault(); show(); cell.querySelector("button").focus(); }
    });
    input.addEventListener("blur", () => setTimeout(() => { if (input.isConnected && document.activeElement !== input) show(); }, 150));
    clear(cell).append(input);
    input.focus();
    input.select();
  };
  cell.close = show;
  show();
  return cell;
}

// Two header rows: the columns of their own, then the traits under what they are (requirements or traits).
function head(single, group, traits, after = []) {
  const top = h("tr", {}, ...single.map((text) => h("th", { scope: "col", rowspan: 2, text })),
    h("th", { scope: "colgroup", colspan: traits.length, class: "group", text: group }),
    ...after.map((text) => h("th", { scope: "col", rowspan: 2, text })));
  const names = h("tr", {}, ...traits.map((u) => h("th", { scope: "col", class: "trait", text: u })));
  return h("thead", {}, top, names);
}

export function renderTasks(pane, state, hooks) {
  const { domain } = state;
  const solution = state.plan ? state.plan.solution : null;
  const colours = hooks.colours();
  const disabled = Boolean(hooks.blocked());
  const body = h("tbody");
  const order = [...domain.tasks];
  if (solution && solution.feasible) order.sort((a, b) => solution.tasks[a.name].start - solution.tasks[b.name].start);
  for (const task of order) {
    const plan = solution && solution.feasible ? solution.tasks[task.name] : null;
    const team = solution ? solution.allocation[task.name] : [];
    const name = h("th", { scope: "row", tabindex: 0, class: "name", text: task.name });
    attachTip(name, () => taskTip(domain, task.name, solution));
    body.append(h("tr", { dataset: { task: task.name } }, name,
      h("td", { class: "team" }, ...team.map((r, i) => h("span", { style: `color:${colours[r]}`, text: (i ? ", " : "") + r }))),
      h("td", { class: "num", text: plan ? minutes(plan.start) : "–" }),
      h("td", { class: "num", text: plan ? minutes(plan.finish) : "–" }),
      h("td", { class: "num", text: plan ? minutes(plan.duration) : "–" }),
      ...domain.traits.map((u, i) => value(`tasks.${task.name}.requires.${u}`, task.requires[i], hooks, disabled))));
  }
  clear(pane).append(h("table", { class: "data" }, h("caption", { class: "sr-only", text: t("tables.tasks_caption") }),
    head([t("tables.task"), t("tables.coalition"), t("tables.start"), t("tables.finish"), t("tables.duration")],
      t("tables.requires"), domain.traits), body),
  h("p", { class: "note", text: t("tables.tasks_note") }));
}

export function renderTypes(pane, state, hooks) {
  const { domain } = state;
  const solution = state.plan ? state.plan.solution : null;
  const colours = hooks.colours();
  const disabled = Boolean(hooks.blocked());
  const body = h("tbody");
  for (const [name, type] of Object.entries(domain.robot_types)) {
    const robots = domain.robots.filter((r) => r.type === name);
    body.append(h("tr", { dataset: { type: name } }, h("th", { scope: "row", text: type.aerial ? t("tables.aerial", { type: name }) : name }),
      value(`robot_types.${name}.speed`, type.speed, hooks, disabled),
      ...domain.traits.map((u, i) => value(`robot_types.${name}.traits.${u}`, type.traits[i], hooks, disabled)),
      h("td", {}, ...robots.map((r, i) => h("span", { style: `color:${colours[r.name]}`, text: (i ? ", " : "") + r.name })))));
  }
  const robots = h("tbody");
  for (const r of domain.robots) {
    const plan = solution && solution.feasible ? solution.robots[r.name] : null;
    const name = h("th", { scope: "row", tabindex: 0, style: `color:${colours[r.name]}`, text: r.name });
    attachTip(name, () => robotTip(domain, r.name));
    robots.append(h("tr", {}, name, h("td", { text: r.type }),
      h("td", { text: plan && plan.route.length ? plan.route.join(" → ") : t("tables.idle") }),
      h("td", { class: "num", text: plan ? minutes(plan.makespan) : "–" })));
  }
  clear(pane).append(
    h("table", { class: "data" }, h("caption", { class: "sr-only", text: t("tables.types_caption") }),
      head([t("tables.type"), t("tables.speed")], t("tables.traits"), domain.traits, [t("tables.robots")]), body),
    h("table", { class: "data" }, h("caption", { class: "sr-only", text: t("tables.robots_caption") }),
      h("thead", {}, h("tr", {}, ...[t("tables.robot"), t("tables.type"), t("tables.route"), t("tables.done_at")]
        .map((text) => h("th", { scope: "col", text })))), robots),
    h("p", { class: "note", text: t("tables.types_note") }));
}

export function renderEdits(pane, state, hooks) {
  const { done, undone } = state.edits;
  const list = h("ol", { class: "edit-log", "aria-label": t("edits.label") });
  const line = (e) => [h("time", { text: clock(e.at) }), " ", h("span", { class: "entry", text: entryName(e.entry) }),
    ` ${entryValue(e.entry, e.before)} → ${entryValue(e.entry, e.after)}`];
  for (const e of done) list.append(h("li", {}, ...line(e)));
  for (const e of [...undone].reverse()) list.append(h("li", { class: "undone" }, ...line(e), " ", t("edits.undone")));
  if (!done.length && !undone.length) list.append(h("li", { class: "empty", text: t("edits.none") }));
  const blocked = Boolean(hooks.blocked());
  clear(pane).append(h("p", { class: "note", text: t("edits.now", { revision: state.revision }) }), list, h("div", { class: "actions" },
    h("button", { type: "button", disabled: blocked || !done.length, onclick: hooks.undo }, t("header.undo")),
    h("button", { type: "button", disabled: blocked || !undone.length, onclick: hooks.redo }, t("header.redo")),
    h("button", { type: "button", disabled: blocked || !state.stale, onclick: hooks.replan }, t("header.replan"))));
}

// The tabs of D: ``name`` is tasks, types or edits; ``shown`` runs once the tab is shown.
let tabShown = () => {};

export function selectTab(name, focus = true) {
  for (const tab of document.querySelectorAll('[role="tab"]')) {
    const on = tab.id === `tab-${name}`;
    tab.setAttribute("aria-selected", String(on));
    tab.tabIndex = on ? 0 : -1;
    document.getElementById(tab.getAttribute("aria-controls")).hidden = !on;
    if (on && focus) tab.focus();
  }
  tabShown();
}

export function bindTabs(shown) {
  tabShown = shown;
  const tabs = [...document.querySelectorAll('[role="tab"]')];
  const select = (tab) => selectTab(tab.id.slice(4));
  tabs.forEach((tab, i) => {
    tab.tabIndex = i === 0 ? 0 : -1;
    tab.addEventListener("click", () => select(tab));
    tab.addEventListener("keydown", (e) => {
      if (e.key === "ArrowRight") select(tabs[(i + 1) % tabs.length]);
      if (e.key === "ArrowLeft") select(tabs[(i + tabs.length - 1) % tabs.length]);
    });
  });
}
