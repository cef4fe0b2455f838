// The problem description D as tables whose values are edited one at a time, and the edit log.

import { clear, clock, entryName, entryValue, h, minutes, num, robotTip, taskTip } from "./util.js";
import { attachTip } from "./tooltip.js";

// One value of D as a button; clicking it opens an input in its place (one editor at a time).
// ``hooks.revealed`` holds the entries the answer on screen shows: their cells are marked.
function value(entry, current, hooks, disabled) {
  const shown = hooks.revealed.has(entry);
  const cell = h("td", { class: `value${shown ? " revealed" : ""}` });
  const changed = hooks.changed(entry);
  const name = entryName(entry);
  const show = () => {
    const words = `Edit ${name}, ${entryValue(entry, current)}${changed ? ", changed" : ""}${shown ? ", shown in the answer" : ""}`;
    clear(cell).append(h("button", { type: "button", class: `edit${changed ? " changed" : ""}`, disabled, dataset: { entry },
      "aria-label": words, onclick: open }, num(current)));
  };
  const open = () => {
    hooks.closeEditors();
    const unit = entry.endsWith(".speed") ? " (m/s)" : "";
    const input = h("input", { type: "number", step: "any", value: String(current), class: "editor",
      "aria-label": `New ${name}${unit}`, dataset: { entry } });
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
  const top = h("tr", {}, ...single.map((t) => h("th", { scope: "col", rowspan: 2, text: t })),
    h("th", { scope: "colgroup", colspan: traits.length, class: "group", text: group }),
    ...after.map((t) => h("th", { scope: "col", rowspan: 2, text: t })));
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
  clear(pane).append(h("table", { class: "data" }, h("caption", { class: "sr-only",
    text: "Tasks: schedule of S and what each task requires (a requirement's button edits it)" }),
  head(["task", "coalition", "start (min)", "finish (min)", "duration (min)"], "requires", domain.traits), body),
  h("p", { class: "note", text: "Times in minutes from the start; a duration is the work at the site and any carrying to " +
    "the destination. Click a requirement to correct it." }));
}

export function renderTypes(pane, state, hooks) {
  const { domain } = state;
  const solution = state.plan ? state.plan.solution : null;
  const colours = hooks.colours();
  const disabled = Boolean(hooks.blocked());
  const body = h("tbody");
  for (const [name, type] of Object.entries(domain.robot_types)) {
    const robots = domain.robots.filter((r) => r.type === name);
    body.append(h("tr", { dataset: { type: name } }, h("th", { scope: "row", text: name + (type.aerial ? " (aerial)" : "") }),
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
      h("td", { text: plan && plan.route.length ? plan.route.join(" → ") : "idle" }),
      h("td", { class: "num", text: plan ? minutes(plan.makespan) : "–" })));
  }
  clear(pane).append(
    h("table", { class: "data" }, h("caption", { class: "sr-only", text: "Robot types: speed and traits (a value's button edits it)" }),
      head(["type", "speed (m/s)"], "traits", domain.traits, ["robots"]), body),
    h("table", { class: "data" }, h("caption", { class: "sr-only", text: "Robots and their routes in S" }),
      h("thead", {}, h("tr", {}, ...["robot", "type", "route in S", "done at (min)"].map((t) => h("th", { scope: "col", text: t })))), robots),
    h("p", { class: "note", text: "Click a speed or a trait to correct it." }));
}

export function renderEdits(pane, state, hooks) {
  const { done, undone } = state.edits;
  const list = h("ol", { class: "edit-log", "aria-label": "Edits of D, oldest first" });
  const line = (e) => [h("time", { text: clock(e.at) }), " ", h("span", { class: "entry", text: entryName(e.entry) }),
    ` ${entryValue(e.entry, e.before)} → ${entryValue(e.entry, e.after)}`];
  for (const e of done) list.append(h("li", {}, ...line(e)));
  for (const e of [...undone].reverse()) list.append(h("li", { class: "undone" }, ...line(e), " (undone)"));
  if (!done.length && !undone.length) list.append(h("li", { class: "empty", text: "No edit yet: click a value of D to correct it." }));
  const blocked = Boolean(hooks.blocked());
  clear(pane).append(h("p", { class: "note", text: `D as it is now: D rev ${state.revision}.` }), list, h("div", { class: "actions" },
    h("button", { type: "button", disabled: blocked || !done.length, onclick: hooks.undo }, "Undo"),
    h("button", { type: "button", disabled: blocked || !undone.length, onclick: hooks.redo }, "Redo"),
    h("button", { type: "button", disabled: blocked || !state.stale, onclick: hooks.replan }, "Replan")));
}

// The tabs of D: ``name`` is tasks, types or edits; ``shown`` runs once the tab is shown.
let tabShown = () => {};

export function selectTab(name, focus = true) {
  for (const t of document.querySelectorAll('[role="tab"]')) {
    const on = t.id === `tab-${name}`;
    t.setAttribute("aria-selected", String(on));
    t.tabIndex = on ? 0 : -1;
    document.getElementById(t.getAttribute("aria-controls")).hidden = !on;
    if (on && focus) t.focus();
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
