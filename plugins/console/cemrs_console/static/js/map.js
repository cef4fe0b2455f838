// The map of a plan: bounds, obstacles or the occupancy grid, task origins and drop-offs, robot
// starts, each robot's route along its real legs (and the tasks' own motion), and a legend.
// Drawn in screen pixels at the figure's width (and again when that width changes), so that
// markers and labels keep one readable size whatever the window; labels are placed so that
// none covers another or a marker. On the map of S′, the legs S does not have stand out and
// the legs of S that S′ drops are drawn as faint dashes.

import { placeLabels } from "./labels.js";
import { compareLegs, offsetPath } from "./routes.js";
import { attachTip } from "./tooltip.js";
import { clear, h, robotTip, s, taskTip } from "./util.js";
import { t } from "./words.js";

const PX = {
  pad: 7, // room around the bounds for the markers on the border
  origin: 5.5, // radius of a task's origin
  drop: 5, // half the side of a drop-off square
  robot: 7, // half the size of a robot's triangle
  spread: 15, // between the triangles of robots starting together
  apart: 3, // between routes sharing a road
  font: 12,
  small: 11,
};

let systemPlan = null; // the plan on the map of S, drawn first
const views = new WeakMap(); // figure -> {view, width} last drawn
const resized = typeof ResizeObserver === "function" ? new ResizeObserver(redrawResized) : null;

function redrawResized(entries) {
  for (const entry of entries) {
    const figure = entry.target;
    const last = views.get(figure);
    if (last && Math.abs(figure.clientWidth - last.width) >= 1) {
      requestAnimationFrame(() => renderMap(figure, last.view));
    }
  }
}

// ``view``: domain, solution (null: the scene alone), reference (S, on the map of S′), colours,
// onPick(kind, name), selected {robot, task}, sessionId, caption.
export function renderMap(figure, view) {
  const { domain, solution, colours, onPick, selected, sessionId, caption } = view;
  if (figure.id === "map-s") systemPlan = solution;
  // S′ is compared with S: the plan on the map of S unless the caller names another
  const reference = view.reference !== undefined ? view.reference : figure.id === "map-f" ? systemPlan : null;
  const [x0, y0, x1, y1] = domain.map.bounds;
  const width = Math.round(figure.clientWidth) || 420; // a hidden figure: drawn again once shown
  if (!views.has(figure) && resized) resized.observe(figure);
  views.set(figure, { view, width });
  const k = (width - 2 * PX.pad) / (x1 - x0);
  const height = Math.round((y1 - y0) * k + 2 * PX.pad);
  const X = (p) => PX.pad + (p[0] - x0) * k;
  const Y = (p) => PX.pad + (y1 - p[1]) * k; // world y points up, SVG y down
  const pts = (path) => path.map((p) => `${p[0].toFixed(1)},${p[1].toFixed(1)}`).join(" ");
  const screen = (path) => path.map((p) => [X(p), Y(p)]);

  const svg = s("svg", { viewBox: `0 0 ${width} ${height}`, width, height, role: "group", "aria-label": caption,
    class: "map-svg", dataset: selected && selected.robot ? { pinned: selected.robot } : {} });
  const [bx, by, bw, bh] = [PX.pad, PX.pad, width - 2 * PX.pad, height - 2 * PX.pad];
  svg.append(s("rect", { x: bx, y: by, width: bw, height: bh, class: "free" }));
  if (domain.map.kind === "grid") {
    svg.append(s("image", { href: `/api/sessions/${sessionId}/map.png`, x: bx, y: by, width: bw, height: bh,
      preserveAspectRatio: "none", class: "grid" }));
  }
  for (const poly of domain.map.obstacles) svg.append(s("polygon", { points: pts(screen(poly)), class: "obstacle" }));
  svg.append(s("rect", { x: bx, y: by, width: bw, height: bh, class: "bounds" }));

  const feasible = Boolean(solution && solution.feasible);
  const diff = feasible && reference && reference.feasible;
  svg.append(drawRoutes(domain, feasible ? solution : null, diff ? reference : null, colours, screen, pts));

  // the tasks' own motion, origin to drop-off, under every marker
  const motion = s("g", { class: "motions" });
  for (const task of domain.tasks) {
    if (!task.destination) continue;
    const path = feasible ? solution.tasks[task.name].path : [task.origin, task.destination];
    motion.append(s("polyline", { points: pts(screen(path)), class: "task-motion", dataset: { task: task.name } }));
  }
  svg.append(motion);

  // markers, then the labels placed around them
  const markers = [];
  const labels = [];
  const font = fontOf(figure);
  const label = (id, anchor, text, size) => {
    const w = measure(text, size, font) + 2;
    labels.push({ id, anchor, w, h: Math.ceil(size * 1.3), text, size });
  };
  const box = (x, y, r) => ({ x: x - r, y: y - r, w: 2 * r, h: 2 * r });

  const drops = dropOffs(domain);
  for (const d of drops) {
    const [x, y] = [X(d.at), Y(d.at)];
    markers.push(box(x, y, PX.drop + 1));
    label(d.id, { x, y, r: PX.drop + 1 }, t("map.drop", { tasks: d.tasks.join(", ") }), PX.small);
  }
  for (const task of domain.tasks) {
    const [x, y] = [X(task.origin), Y(task.origin)];
    markers.push(box(x, y, PX.origin + 1));
    label(`t:${task.name}`, { x, y, r: PX.origin + 1 }, task.name, PX.font);
  }
  const starts = spread(domain.robots, X, Y, bx + PX.robot, bx + bw - PX.robot);
  for (const robot of domain.robots) {
    const [x, y] = starts[robot.name];
    markers.push(box(x, y, PX.robot));
    label(`r:${robot.name}`, { x, y, r: PX.robot }, robot.name, PX.small);
  }
  // robots first (they crowd where they start), then the long drop-off names (placed late they
  // end up far from their square), then the tasks' short names, which fit in any gap
  const order = [...labels.filter((l) => l.id.startsWith("r:")), ...labels.filter((l) => l.id.startsWith("d:")),
    ...labels.filter((l) => l.id.startsWith("t:"))];
  const place = placeLabels(order, markers, { x: 1, y: 1, w: width - 2, h: height - 2 });
  const text = (l, cls, fill) => {
    const at = place[l.id];
    const parts = [s("text", { x: (at.x + 1).toFixed(1), y: (at.y + l.size * 1.02).toFixed(1), "font-size": l.size,
      class: `label ${cls}`, fill, text: l.text })];
    if (at.leader) {
      const { x1: lx1, y1: ly1, x2, y2 } = at.leader;
      parts.unshift(s("line", { x1: lx1.toFixed(1), y1: ly1.toFixed(1), x2: x2.toFixed(1), y2: y2.toFixed(1), class: "leader",
        stroke: fill || null }));
    }
    return parts;
  };
  const byId = Object.fromEntries(labels.map((l) => [l.id, l]));

  for (const d of drops) {
    const [x, y] = [X(d.at), Y(d.at)];
    const g = s("g", { class: "drop-off", dataset: { tasks: d.tasks.join(" ") } });
    g.append(s("rect", { x: x - PX.drop, y: y - PX.drop, width: 2 * PX.drop, height: 2 * PX.drop, class: "destination" }),
      ...text(byId[d.id], "drop-label"));
    attachTip(g, t(d.tasks.length > 1 ? "map.drop_tip_many" : "map.drop_tip", { tasks: d.tasks.join(", ") }));
    svg.append(g);
  }
  for (const task of domain.tasks) {
    const g = s("g", { class: "task", tabindex: 0, role: "button", "aria-label": t("map.task", { name: task.name }),
      dataset: { task: task.name } });
    g.append(s("circle", { cx: X(task.origin), cy: Y(task.origin), r: PX.origin, class: "origin" }),
      ...text(byId[`t:${task.name}`], "task-label"));
    if (selected && selected.task === task.name) g.classList.add("selected");
    attachTip(g, () => taskTip(domain, task.name, solution));
    if (onPick) bindPick(g, () => onPick("task", task.name));
    svg.append(g);
  }
  for (const robot of domain.robots) {
    const [cx, cy] = starts[robot.name];
    const r = PX.robot;
    const g = s("g", { class: "robot", tabindex: 0, role: "button", "aria-label": t("map.robot", { name: robot.name }),
      dataset: { robot: robot.name } });
    g.append(s("polygon", { points: `${cx},${cy - r} ${cx + r * 0.95},${cy + r * 0.75} ${cx - r * 0.95},${cy + r * 0.75}`,
      fill: colours[robot.name], class: "start" }), ...text(byId[`r:${robot.name}`], "robot-label", colours[robot.name]));
    if (selected && selected.robot === robot.name) g.classList.add("selected");
    attachTip(g, () => robotTip(domain, robot.name));
    if (onPick) bindPick(g, () => onPick("robot", robot.name));
    svg.append(g);
  }

  if (solution && !solution.feasible) {
    svg.append(s("text", { x: bx + 8, y: by + 22, "font-size": 16, class: "infeasible", text: t("map.infeasible") }));
  }
  clear(figure).append(svg, legend());
  highlight();
}

function drawRoutes(domain, solution, reference, colours, screen, pts) {
  const layer = s("g", { class: "routes" });
  if (!solution) return layer;
  const n = domain.robots.length;
  const ghosts = [];
  const lines = [];
  domain.robots.forEach((robot, i) => {
    const d = (i - (n - 1) / 2) * PX.apart;
    for (const leg of compareLegs(solution, reference, robot.name)) {
      const points = pts(offsetPath(screen(leg.path), d));
      const data = { robot: robot.name, task: leg.task };
      if (leg.state === "ghost") {
        ghosts.push(s("polyline", { points, class: "route ghost", stroke: colours[robot.name], dataset: data }));
      } else {
        // a white casing under each line: where routes cross or share a road, each stays whole
        lines.push(s("polyline", { points, class: "casing", dataset: data }),
          s("polyline", { points, class: `route ${leg.state}`, stroke: colours[robot.name], dataset: data }));
      }
    }
  });
  layer.append(...ghosts, ...lines);
  return layer;
}

// One drop-off per place, naming every task whose load goes there.
function dropOffs(domain) {
  const out = [];
  for (const task of domain.tasks) {
    if (!task.destination) continue;
    const same = out.find((d) => d.at[0] === task.destination[0] && d.at[1] === task.destination[1]);
    if (same) same.tasks.push(task.name);
    else out.push({ id: `d:${out.length}`, at: task.destination, tasks: [task.name] });
  }
  return out;
}

// Robots that start (nearly) together on the screen: their triangles side by side.
function spread(robots, X, Y, left, right) {
  const groups = [];
  for (const r of robots) {
    const [x, y] = [X(r.start), Y(r.start)];
    const near = groups.find((g) => Math.hypot(g.x - x, g.y - y) < PX.spread);
    if (near) near.members.push(r.name);
    else groups.push({ x, y, members: [r.name] });
  }
  const out = {};
  for (const g of groups) {
    // the row of triangles kept inside the bounds
    const half = ((g.members.length - 1) / 2) * PX.spread;
    const x = Math.min(Math.max(g.x, left + half), right - half);
    g.members.forEach((name, i) => { out[name] = [x + (i - (g.members.length - 1) / 2) * PX.spread, g.y]; });
  }
  return out;
}

// --- text sizes ---------------------------------------------------------------------
let canvas = null;
function measure(text, size, family) {
  canvas = canvas || document.createElement("canvas").getContext("2d");
  canvas.font = `600 ${size}px ${family}`;
  return Math.ceil(canvas.measureText(text).width);
}

function fontOf(node) {
  return getComputedStyle(node).fontFamily || "sans-serif";
}

// --- the legend -----------------------------------------------------------------------
const ICONS = {
  origin: () => s("circle", { cx: 9, cy: 7, r: 4.5, class: "origin" }),
  drop: () => s("rect", { x: 5, y: 3, width: 8, height: 8, class: "destination" }),
  start: () => s("polygon", { points: "9,1.5 14.5,11.5 3.5,11.5", class: "start", fill: "#5d6d7e" }),
  route: () => s("polyline", { points: "1,9 8,5 17,7", class: "route plain", stroke: "#5d6d7e" }),
  motion: () => s("polyline", { points: "1,7 17,7", class: "task-motion" }),
  obstacle: () => s("rect", { x: 2, y: 2, width: 14, height: 10, class: "obstacle" }),
  new: () => s("polyline", { points: "1,9 8,5 17,7", class: "route new", stroke: "#5d6d7e" }),
  same: () => s("polyline", { points: "1,9 8,5 17,7", class: "route same", stroke: "#5d6d7e" }),
  ghost: () => s("polyline", { points: "1,9 8,5 17,7", class: "route ghost", stroke: "#5d6d7e" }),
};

// The same on both maps (they share every symbol), so that either explains the other.
function legend() {
  const items = [["origin", t("map.key_task")], ["drop", t("map.key_drop")], ["start", t("map.key_start")],
    ["route", t("map.key_route")], ["motion", t("map.key_motion")], ["obstacle", t("map.key_obstacle")]];
  const foil = [["new", t("map.key_new")], ["same", t("map.key_same")], ["ghost", t("map.key_ghost")]];
  const list = (entries) => h("ul", {}, ...entries.map(([icon, text]) => h("li", {},
    s("svg", { width: 18, height: 14, viewBox: "0 0 18 14", "aria-hidden": "true" }, ICONS[icon]()), text)));
  return h("figcaption", { class: "map-legend" }, list(items),
    h("div", { class: "foil-key" }, h("span", { text: t("map.on_foil") }), list(foil)),
    h("p", { class: "hint", text: t("map.hint") }));
}

// --- one robot's route picked out -------------------------------------------------------
// The robot under the pointer (a marker, a route, a side-list row, a matrix cell, a Gantt row),
// else the one with keyboard focus, else the one selected on the map, is drawn strong on both
// maps and every other route faint.
let pointed = null;
let focused = null;

function robotOf(target) {
  if (!(target instanceof Element)) return null;
  const tagged = target.closest("[data-robot]");
  if (tagged) return tagged.dataset.robot;
  if (target.matches(".gantt-svg .row-label")) return target.textContent;
  const bar = target.closest(".gantt-svg [data-bar]"); // "firetruck1, D2, 29.6 to 38.0 min"
  if (bar) return bar.dataset.bar.split(",")[0];
  return null;
}

function highlight() {
  for (const svg of document.querySelectorAll("svg.map-svg")) {
    const name = pointed || focused || svg.dataset.pinned || null;
    const mine = name ? [...svg.querySelectorAll(".routes [data-robot]")].filter((n) => n.dataset.robot === name) : [];
    svg.classList.toggle("focusing", mine.length > 0);
    for (const node of svg.querySelectorAll(".routes [data-robot], .robot")) {
      node.classList.toggle("focus", mine.length > 0 && node.dataset.robot === name);
    }
  }
}

document.addEventListener("mouseover", (e) => {
  const name = robotOf(e.target);
  if (name !== pointed) { pointed = name; highlight(); }
});
document.documentElement.addEventListener("mouseleave", () => { pointed = null; highlight(); });
document.addEventListener("focusin", (e) => { focused = robotOf(e.target); highlight(); });
document.addEventListener("focusout", () => { focused = null; highlight(); });

function bindPick(node, pick) {
  node.addEventListener("click", pick);
  node.addEventListener("keydown", (e) => {
    if (e.key === "Enter" || e.key === " ") {
      e.preventDefault();
      pick();
    }
  });
}
