// The Gantt chart of a plan: per robot, its travel legs, its waiting at each task and its work.

import { clear, minutes, s } from "./util.js";
import { attachTip } from "./tooltip.js";
import { t } from "./words.js";

const WIDTH = 600;
const ROW = 22;
const LABEL = 92;
const AXIS = 20;
const LEGEND = 18;

function step(spanMinutes) {
  for (const m of [1, 2, 5, 10, 15, 20, 30, 60, 120, 240]) if (spanMinutes / m <= 8) return m;
  return Math.ceil(spanMinutes / 8 / 60) * 60;
}

// ``span`` (seconds) fixes the time scale, so S and S' can be drawn to the same one;
// ``reference`` draws another makespan (S's, on the chart of S') as a dashed line.
export function renderGantt(figure, view) {
  const { domain, solution, colours, span, reference, caption } = view;
  const height = domain.robots.length * ROW + AXIS + LEGEND + 6;
  const svg = s("svg", { viewBox: `0 0 ${WIDTH} ${height}`, class: "gantt-svg", role: "group",
    "aria-label": t("gantt.label", { caption }) });
  const total = Math.max(span || 0, solution.makespan || 0, 1);
  const x = (at) => LABEL + (at / total) * (WIDTH - LABEL - 8);
  const chartBottom = domain.robots.length * ROW + 4;

  const tick = step(total / 60) * 60;
  for (let at = 0; at <= total + 1e-9; at += tick) {
    svg.append(s("line", { x1: x(at), x2: x(at), y1: 2, y2: chartBottom, class: "tick" }));
    svg.append(s("text", { x: x(at), y: chartBottom + 13, class: "axis", "text-anchor": "middle",
      text: `${Math.round(at / 60)}` }));
  }
  svg.append(s("text", { x: LABEL - 6, y: chartBottom + 13, class: "axis", "text-anchor": "end", text: t("gantt.minutes") }));

  domain.robots.forEach((robot, i) => {
    const top = 4 + i * ROW;
    const colour = colours[robot.name];
    svg.append(s("text", { x: LABEL - 6, y: top + ROW / 2 + 4, class: "row-label", "text-anchor": "end",
      fill: colour, text: robot.name }));
    svg.append(s("line", { x1: LABEL, x2: WIDTH - 8, y1: top + ROW - 1, y2: top + ROW - 1, class: "row-line" }));
    const plan = solution.robots[robot.name];
    if (!plan) return;
    const robotName = robot.name;
    for (const leg of plan.legs) {
      const task = solution.tasks[leg.to_task];
      const to = leg.to_task;
      bar(svg, x, top, leg.depart, leg.arrive, "travel", colour,
        t("gantt.travel", { robot: robotName, task: to, from: minutes(leg.depart), to: minutes(leg.arrive) }),
        t("gantt.travel_detail", { robot: robotName, task: to, km: (leg.length / 1000).toFixed(1),
          minutes: minutes(leg.arrive - leg.depart) }));
      if (task.start - leg.arrive > 1e-6) {
        bar(svg, x, top, leg.arrive, task.start, "waiting", colour,
          t("gantt.wait", { robot: robotName, task: to, from: minutes(leg.arrive), to: minutes(task.start) }),
          t("gantt.wait_detail", { robot: robotName, task: to, minutes: minutes(task.start - leg.arrive) }));
      }
      const work = bar(svg, x, top, task.start, task.finish, "work", colour,
        t("gantt.work", { robot: robotName, task: to, from: minutes(task.start), to: minutes(task.finish) }),
        t("gantt.work_detail", { task: to, team: solution.allocation[to].join(", "), minutes: minutes(task.duration) }));
      if (x(task.finish) - x(task.start) > 22) {
        svg.append(s("text", { x: (x(task.start) + x(task.finish)) / 2, y: top + ROW / 2 + 4, class: "bar-label",
          "text-anchor": "middle", text: leg.to_task, "pointer-events": "none", "aria-hidden": "true" }));
      }
      work.dataset.task = leg.to_task;
    }
  });

  if (reference !== undefined && reference !== null) {
    svg.append(s("line", { x1: x(reference), x2: x(reference), y1: 0, y2: chartBottom, class: "makespan reference" }));
  }
  if (solution.makespan !== null) {
    svg.append(s("line", { x1: x(solution.makespan), x2: x(solution.makespan), y1: 0, y2: chartBottom,
      class: "makespan" }));
  }
  legend(svg, chartBottom + AXIS + 2, reference !== undefined && reference !== null);
  rove(svg);
  clear(figure).append(svg);
}

// ``name``: what a screen reader says of the bar ("firetruck1, D2, 29.6 to 38.0 min"); the
// tooltip, on hover and on focus alike, says it and what the bar is made of.
function bar(svg, x, top, from, to, kind, colour, name, detail) {
  const rect = s("rect", { x: x(from), y: top + 3, width: Math.max(x(to) - x(from), 0.8), height: ROW - 7,
    class: `bar ${kind}`, fill: kind === "waiting" ? null : colour, stroke: colour, tabindex: -1, role: "img",
    "aria-label": name, dataset: { bar: name } });
  attachTip(rect, `${name}\n${detail}`);
  svg.append(rect);
  return rect;
}

// One tab stop per chart (roving focus): the arrow keys go along a robot's bars and to the
// robots above and below, Home and End to the first and the last bar.
function rove(svg) {
  const bars = [...svg.querySelectorAll("rect.bar[data-bar]")];
  if (!bars.length) return;
  bars[0].setAttribute("tabindex", "0");
  const rowOf = (b) => Number(b.getAttribute("y"));
  const go = (from, to) => {
    if (!to || to === from) return;
    from.setAttribute("tabindex", "-1");
    to.setAttribute("tabindex", "0");
    to.focus();
  };
  bars.forEach((b, i) => b.addEventListener("keydown", (e) => {
    const across = (dir) => {
      const rows = [...new Set(bars.map(rowOf))].sort((p, q) => p - q);
      const row = rows[rows.indexOf(rowOf(b)) + dir];
      const mid = Number(b.getAttribute("x")) + Number(b.getAttribute("width")) / 2;
      const near = (c) => Math.abs(Number(c.getAttribute("x")) + Number(c.getAttribute("width")) / 2 - mid);
      return bars.filter((c) => rowOf(c) === row).sort((p, q) => near(p) - near(q))[0];
    };
    const to = { ArrowRight: bars[i + 1], ArrowLeft: bars[i - 1], ArrowDown: across(1), ArrowUp: across(-1),
      Home: bars[0], End: bars[bars.length - 1] }[e.key];
    if (e.key in { ArrowRight: 1, ArrowLeft: 1, ArrowDown: 1, ArrowUp: 1, Home: 1, End: 1 }) {
      e.preventDefault();
      go(b, to);
    }
  }));
}

function legend(svg, y, withReference) {
  const items = [["travel", t("gantt.key_travel")], ["work", t("gantt.key_work")], ["waiting", t("gantt.key_waiting")]];
  let left = LABEL;
  for (const [kind, text] of items) {
    svg.append(s("rect", { x: left, y: y + 2, width: 16, height: 10, class: `bar ${kind}`, fill: "#5d6d7e",
      stroke: "#5d6d7e" }));
    svg.append(s("text", { x: left + 21, y: y + 11, class: "axis", text }));
    left += 80;
  }
  svg.append(s("line", { x1: left, x2: left, y1: y, y2: y + 14, class: "makespan" }));
  svg.append(s("text", { x: left + 6, y: y + 11, class: "axis", text: t("gantt.key_makespan") }));
  if (withReference) {
    left += 90;
    svg.append(s("line", { x1: left, x2: left, y1: y, y2: y + 14, class: "makespan reference" }));
    svg.append(s("text", { x: left + 6, y: y + 11, class: "axis", text: t("gantt.key_reference") }));
  }
}
