// Small helpers shared by every view: elements, SVG, colours, numbers, the API.

import { t } from "./words.js";

const SVG = "http://www.w3.org/2000/svg";

// One colour per robot, in D's robot order, the same on the map, the Gantt chart and the matrix;
// each at least 4.5:1 against white, as a robot's name in its colour and white text on its bars need.
export const PALETTE = ["#1f6fb2", "#c0392b", "#267a4c", "#8e44ad", "#b34700", "#0f7a7d", "#7f5539",
  "#c2185b", "#5d6d7e", "#786c00"];

export function robotColours(domain) {
  const out = {};
  domain.robots.forEach((r, i) => { out[r.name] = PALETTE[i % PALETTE.length]; });
  return out;
}

export function h(tag, attrs = {}, ...children) {
  const node = document.createElement(tag);
  setAttrs(node, attrs);
  for (const c of children.flat()) if (c !== null && c !== undefined && c !== false) node.append(c);
  return node;
}

export function s(tag, attrs = {}, ...children) {
  const node = document.createElementNS(SVG, tag);
  setAttrs(node, attrs);
  for (const c of children.flat()) if (c !== null && c !== undefined && c !== false) node.append(c);
  return node;
}

function setAttrs(node, attrs) {
  for (const [k, v] of Object.entries(attrs)) {
    if (v === null || v === undefined || v === false) continue;
    if (k.startsWith("on") && typeof v === "function") node.addEventListener(k.slice(2), v);
    else if (k === "text") node.textContent = v;
    else if (k === "dataset") Object.assign(node.dataset, v);
    else node.setAttribute(k, v === true ? "" : String(v));
  }
}

export function clear(node) {
  while (node.firstChild) node.firstChild.remove();
  return node;
}

export function minutes(seconds) {
  return (seconds / 60).toFixed(1);
}

export function num(x) {
  // Values of D as the scenario holds them: whole numbers without a decimal point.
  return Number.isInteger(x) ? String(x) : String(Number(x.toPrecision(6)));
}

export function vector(values) {
  return "[" + values.map(num).join(", ") + "]";
}

export function clock(epochSeconds) {
  return new Date(epochSeconds * 1000).toLocaleTimeString([], { hour: "2-digit", minute: "2-digit", second: "2-digit" });
}

// --- the API --------------------------------------------------------------------------
export class ApiError extends Error {
  constructor(status, detail, extra) {
    super(detail);
    this.status = status;
    this.extra = extra;
  }
}

export async function api(method, path, body) {
  const init = { method, headers: {} };
  if (body !== undefined) {
    init.headers["Content-Type"] = "application/json";
    init.body = JSON.stringify(body);
  }
  let response;
  try {
    response = await fetch(path, init);
  } catch (err) {
    throw new ApiError(0, t("msg.no_server"), {});
  }
  const data = await response.json().catch(() => ({ detail: response.statusText }));
  if (!response.ok) {
    const { detail, ...extra } = data;
    throw new ApiError(response.status, typeof detail === "string" ? detail : JSON.stringify(detail), extra);
  }
  return data;
}

// --- questions ------------------------------------------------------------------------
// The short syntax parse_question reads, and the question in words, for a question built by clicking.
export function questionText(q) {
  if (q.kind === "why_not") return t("question.why_not", q);
  if (q.kind === "why") return t("question.why", q);
  if (q.kind === "instead") return t("question.instead", q);
  return t("question.order", q);
}

export function shortOf(q) {
  if (q.kind === "why_not") return `${q.robot} -> ${q.task}`;
  if (q.kind === "why") return `${q.robot} -/-> ${q.task}`;
  if (q.kind === "instead") return `${q.task}: ${q.replaced} => ${q.by}`;
  return `${q.second} < ${q.first}`;
}

// A' and the asked orders: the questions applied in order to S's allocation, as the core does.
export function applyFoil(allocation, questions) {
  const a = {};
  for (const [t, c] of Object.entries(allocation)) a[t] = [...c];
  const orders = [];
  for (const q of questions) {
    if (q.kind === "why_not" && !a[q.task].includes(q.robot)) a[q.task].push(q.robot);
    else if (q.kind === "why") a[q.task] = a[q.task].filter((r) => r !== q.robot);
    else if (q.kind === "instead") {
      a[q.task] = a[q.task].filter((r) => r !== q.replaced);
      if (!a[q.task].includes(q.by)) a[q.task].push(q.by);
    } else if (q.kind === "order") orders.push([q.first, q.second]);
  }
  return { allocation: a, orders };
}

// --- values of D in the tables' words ------------------------------------------------
// An entry path as a person names it: "ambulance speed", "ambulance arm", "D1 capacity requirement".
export function entryName(entry) {
  const p = entry.split(".");
  if (p[0] === "robot_types" && p[2] === "speed") return t("entry.speed", { type: p[1] });
  if (p[0] === "robot_types" && p[2] === "traits") return t("entry.trait", { type: p[1], trait: p[3] });
  if (p[0] === "tasks" && p[2] === "requires") return t("entry.requirement", { task: p[1], trait: p[3] });
  return entry;
}

// A value of D with its unit: a speed in m/s, trait amounts and requirements as plain numbers.
export function entryValue(entry, value) {
  return entry.endsWith(".speed") ? t("unit.speed", { value: num(value) }) : num(value);
}

// Which tab of D holds an entry's editor.
export function entryTab(entry) {
  return entry.startsWith("tasks.") ? "tasks" : "types";
}

export function kmh(speed) {
  return t("unit.kmh", { value: num(Number((speed * 3.6).toFixed(1))) });
}

// A trait vector as the tables read it: every trait by name with its amount (zeros left out).
export function traitList(domain, values) {
  const parts = domain.traits.map((u, i) => [u, values[i]]).filter(([, v]) => v !== 0).map(([u, v]) => `${u} ${num(v)}`);
  return parts.length ? parts.join(", ") : t("traits.none");
}

// --- focus that survives a redraw -------------------------------------------------------
// What the focused element is, so that the element drawn in its place can take the focus
// back (a redraw replaces the nodes, and focus would fall to the top of the page).
function focusKey() {
  const el = document.activeElement;
  if (!el || el === document.body) return null;
  const d = el.dataset || {};
  if (el.id) return `#${CSS.escape(el.id)}`;
  if (d.entry) return `button.edit[data-entry="${CSS.escape(d.entry)}"], input.editor[data-entry="${CSS.escape(d.entry)}"]`;
  if (d.bar) return `[data-bar="${CSS.escape(d.bar)}"]`;
  if (d.task && d.robot) return `button.cell[data-task="${CSS.escape(d.task)}"][data-robot="${CSS.escape(d.robot)}"]`;
  if (d.task && el.classList.contains("task-btn")) return `button.task-btn[data-task="${CSS.escape(d.task)}"]`;
  if (d.n) return `[data-n="${CSS.escape(d.n)}"]`;
  return null;
}

export function keepFocus(draw) {
  const key = focusKey();
  draw();
  const now = document.activeElement;
  if (!key || (now && now !== document.body && now.isConnected && !now.disabled)) return;
  const found = [...document.querySelectorAll(key)].find((n) => n.offsetParent !== null || n instanceof SVGElement);
  if (found) usable(found).focus({ preventScroll: true });
}

// A control the action turned off (Undo with nothing left to undo, Replan once planned) cannot
// hold the focus: its nearest enabled neighbour takes it, not the top of the page.
function usable(node) {
  if (!node.disabled) return node;
  const ok = (n) => n && n.matches("button, input, select") && !n.disabled && !n.hidden;
  for (let n = node.nextElementSibling; n; n = n.nextElementSibling) if (ok(n)) return n;
  for (let n = node.previousElementSibling; n; n = n.previousElementSibling) if (ok(n)) return n;
  return node;
}

// Tooltips for what a robot or a task is in D, in the tables' words and units.
export function robotTip(domain, name) {
  const robot = domain.robots.find((r) => r.name === name);
  const type = domain.robot_types[robot.type];
  return [t(type.aerial ? "tip.robot_aerial" : "tip.robot", { name, type: robot.type }),
    t("tip.speed", { speed: entryValue(".speed", type.speed), kmh: kmh(type.speed) }),
    t("tip.traits", { traits: traitList(domain, type.traits) })].join("\n");
}

export function taskTip(domain, name, solution) {
  const task = domain.tasks.find((t) => t.name === name);
  const plan = solution && solution.feasible ? solution.tasks[name] : null;
  const lines = [t("tip.task", { name, kind: task.kind.replaceAll("_", " ") }),
    t("tip.requires", { traits: traitList(domain, task.requires) })];
  if (plan) {
    lines.push(t("tip.in_s", { team: solution.allocation[name].join(", ") || t("tip.nobody"), start: minutes(plan.start),
      finish: minutes(plan.finish), duration: minutes(plan.duration) }));
  }
  // what the duration is made of, in the words of the map's legend (no coordinates)
  const work = t("tip.work", { minutes: minutes(task.duration) });
  if (task.destination) {
    const km = plan ? plan.length / 1000 : Math.hypot(task.destination[0] - task.origin[0], task.destination[1] - task.origin[1]) / 1000;
    lines.push(t(plan ? "tip.carry_planned" : "tip.carry", { work, km: km.toFixed(1) }));
  } else if (!plan) {
    lines.push(work);
  }
  return lines.join("\n");
}
