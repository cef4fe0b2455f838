// The foil builder: the foil allocation A' as a matrix of tasks by robots, built by clicking
// (put a robot on a task, take one off, swap two, order two tasks) or by typing questions.

import { applyFoil, clear, h, keepFocus, questionText, shortOf, taskTip } from "./util.js";
import { attachTip } from "./tooltip.js";
import { t } from "./words.js";

// read when drawn, so that they are in the words of the pack loaded then
const HINTS = {
  assign: () => t("builder.hint_assign"),
  swap: () => t("builder.hint_swap"),
  order: () => t("builder.hint_order"),
};

export class Builder {
  constructor(root, hooks) {
    this.root = root;
    this.hooks = hooks; // parse(text) -> {question, short, text}; ask(shorts); changed()
    this.draft = [];
    this.mode = "assign";
    this.pending = null; // {robot} or {task} from the map, {task, robot} in swap, {task} in order
    this.state = null;
    this.blocked = null; // why asking is not possible now, or null
  }

  setState(state, blocked) {
    const names = (st) => (st ? JSON.stringify([st.domain.robots.map((r) => r.name), st.domain.tasks.map((task) => task.name)]) : "");
    // the questions are about S: a new S (a replan, an undo back to a planned D, an adoption) empties the foil
    if (!this.state || names(this.state) !== names(state) || this.state.id !== state.id
        || this.state.solution_id !== state.solution_id) {
      this.draft = [];
      this.pending = null;
    }
    this.state = state;
    this.blocked = blocked;
    this.render();
  }

  get questions() {
    return this.draft.map((d) => d.question);
  }

  get selected() {
    return this.pending ? { robot: this.pending.robot, task: this.pending.task } : null;
  }

  preview() {
    const solution = this.state.plan.solution;
    return applyFoil(solution.allocation, this.questions);
  }

  add(question, text) {
    const short = shortOf(question);
    const at = this.draft.findIndex((d) => d.short === short);
    if (at >= 0) this.draft.splice(at, 1); // the same question again takes it back
    else this.draft.push({ question, short, text: text || questionText(question) });
    this.pending = null;
    this.render();
    this.hooks.changed();
  }

  hint(text) {
    const node = this.root.querySelector(".hint");
    if (node) node.textContent = text;
  }

  // --- picks ----------------------------------------------------------------------
  cell(task, robot) {
    const inS = this.state.plan.solution.allocation[task].includes(robot);
    if (this.mode === "assign") {
      this.add(inS ? { kind: "why", robot, task } : { kind: "why_not", robot, task });
    } else if (this.mode === "swap") {
      const now = this.preview().allocation[task];
      if (this.pending && this.pending.task === task && this.pending.robot && !now.includes(robot)) {
        this.add({ kind: "instead", task, replaced: this.pending.robot, by: robot });
      } else if (now.includes(robot)) {
        this.pending = { task, robot };
        this.render();
        this.hint(t("builder.swap_then", { task, robot }));
        this.hooks.changed();
      } else {
        this.hint(t("builder.swap_not", { task, robot }));
      }
    } else {
      this.taskPick(task);
    }
  }

  taskPick(task) {
    if (this.mode !== "order") {
      this.hint(t("builder.choose_order"));
      return;
    }
    if (this.pending && this.pending.task && this.pending.task !== task) {
      this.add({ kind: "order", first: task, second: this.pending.task });
    } else {
      this.pending = { task };
      this.render();
      this.hint(t("builder.order_then", { task }));
      this.hooks.changed();
    }
  }

  // A robot or a task clicked on a map: in assign mode a robot and a task make one cell.
  mapPick(kind, name) {
    if (this.blocked) return;
    if (this.mode === "order") {
      if (kind === "task") this.taskPick(name);
      return;
    }
    if (this.mode === "swap") {
      this.hint(t("builder.swap_matrix"));
      return;
    }
    const p = this.pending || {};
    if (kind === "robot" && p.task) this.cell(p.task, name);
    else if (kind === "task" && p.robot) this.cell(name, p.robot);
    else {
      this.pending = kind === "robot" ? { robot: name } : { task: name };
      this.render();
      this.hint(t(kind === "robot" ? "builder.robot_then" : "builder.task_then", { name }));
      this.hooks.changed();
    }
  }

  // --- drawing ----------------------------------------------------------------------
  render() {
    keepFocus(() => this.draw()); // a click on a cell keeps the focus on that cell
  }

  draw() {
    const root = clear(this.root);
    if (!this.state || !this.state.plan) return;
    const { domain } = this.state;
    const solution = this.state.plan.solution;
    const disabled = Boolean(this.blocked);

    const modes = h("div", { class: "modes", role: "radiogroup", "aria-label": t("builder.modes") });
    for (const [value, text] of [["assign", t("builder.mode_assign")], ["swap", t("builder.mode_swap")], ["order", t("builder.mode_order")]]) {
      const input = h("input", { type: "radio", name: "mode", value, checked: this.mode === value, disabled,
        onchange: () => { this.mode = value; this.pending = null; this.render(); this.hooks.changed(); } });
      modes.append(h("label", {}, input, " ", text));
    }
    root.append(modes, h("p", { class: "hint", text: this.blocked || HINTS[this.mode]() }));

    if (solution.feasible) root.append(this.matrix(domain, solution, disabled));

    // the foil's questions as chips, in the order they apply; the words are the chip's tooltip
    const list = h("ol", { class: "draft", "aria-label": t("builder.draft") });
    this.draft.forEach((d, i) => {
      list.append(h("li", { title: d.text }, h("code", { text: d.short }),
        h("button", { type: "button", class: "remove", "aria-label": t("builder.remove", { question: d.text }), title: t("builder.remove_short"),
          onclick: () => { this.draft.splice(i, 1); this.render(); this.hooks.changed(); } }, "×")));
    });
    if (!this.draft.length) list.append(h("li", { class: "empty", text: t("builder.none") }));
    root.append(list);

    const input = h("input", { id: "foil-text", type: "text", autocomplete: "off", spellcheck: "false", disabled,
      placeholder: t("builder.typed_example"), "aria-label": t("builder.typed") });
    const error = h("div", { class: "typed-error", role: "alert" });
    const form = h("form", { class: "typed", onsubmit: async (e) => {
      e.preventDefault();
      const text = input.value.trim();
      if (!text) return;
      try {
        const parsed = await this.hooks.parse(text);
        input.value = "";
        this.add(parsed.question, parsed.text);
        document.getElementById("foil-text")?.focus();
      } catch (err) {
        error.textContent = err.message;
      }
    } }, input, h("button", { type: "submit", disabled, title: t("builder.add_title") }, t("builder.add")));
    const ask = h("button", { type: "button", id: "ask", class: "primary", disabled: disabled || !this.draft.length,
      title: t("builder.ask_title"), onclick: () => this.ask() }, t("builder.ask"));
    const clearAll = h("button", { type: "button", disabled: !this.draft.length, title: t("builder.clear_title"),
      onclick: () => { this.draft = []; this.pending = null; this.render(); this.hooks.changed(); } }, t("builder.clear"));
    form.append(ask, clearAll);
    root.append(form, error);
  }

  matrix(domain, solution, disabled) {
    const { allocation, orders } = this.preview();
    const colours = this.hooks.colours();
    const table = h("table", { class: "matrix" },
      h("caption", { class: "sr-only", text: t("builder.matrix") }));
    const head = h("tr", {}, h("th", { scope: "col", text: "A′" }));
    for (const r of domain.robots) head.append(h("th", { scope: "col", style: `color:${colours[r.name]}`, text: r.name }));
    table.append(h("thead", {}, head));
    const body = h("tbody");
    for (const task of domain.tasks) {
      const pendingTask = this.pending && this.pending.task === task.name && !this.pending.robot;
      const name = h("button", { type: "button", class: `task-btn${pendingTask ? " pending" : ""}`, disabled,
        dataset: { task: task.name }, onclick: () => this.taskPick(task.name) }, task.name);
      attachTip(name, () => taskTip(domain, task.name, solution));
      const row = h("tr", {}, h("th", { scope: "row" }, name));
      for (const r of domain.robots) {
        const inS = solution.allocation[task.name].includes(r.name);
        const inFoil = allocation[task.name].includes(r.name);
        const state = inS && inFoil ? "kept" : inS ? "removed" : inFoil ? "added" : "none";
        const mark = { kept: "●", removed: "✕", added: "+", none: "·" }[state];
        const pend = this.pending && this.pending.task === task.name && this.pending.robot === r.name;
        const words = { kept: t("builder.cell_kept"), removed: t("builder.cell_removed"), added: t("builder.cell_added"),
          none: t("builder.cell_none") }[state];
        row.append(h("td", {}, h("button", { type: "button", class: `cell ${state}${pend ? " pending" : ""}`, disabled,
          "aria-label": t("builder.cell", { robot: r.name, task: task.name, state: words }), dataset: { task: task.name, robot: r.name },
          style: state === "kept" ? `color:${colours[r.name]}` : null,
          onclick: () => this.cell(task.name, r.name) }, mark)));
      }
      body.append(row);
    }
    table.append(body);
    const wrap = h("div", { class: "matrix-wrap" }, table);
    if (orders.length) {
      const pairs = orders.map(([a, b]) => t("builder.order", { first: a, second: b })).join(", ");
      wrap.append(h("p", { class: "orders", text: t("builder.orders", { orders: pairs }) }));
    }
    return wrap;
  }

  ask() {
    if (this.blocked || !this.draft.length) return;
    this.hooks.ask(this.draft.map((d) => d.short));
  }
}
