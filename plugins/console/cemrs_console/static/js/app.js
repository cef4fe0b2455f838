// The console page: one session's System Solution panel (S) beside its User Sandbox (S').
// The session lives on the server; this page draws its state and sends one action at a time.

import { renderAnswer, renderHistory } from "./answer.js";
import { Builder } from "./builder.js";
import { renderDiagnosis } from "./diagnosis.js";
import { renderGantt } from "./gantt.js";
import { answerBasis, askBlocked, diagnosisShown, editBlocked, outdated } from "./holds.js";
import { bindKeys } from "./keys.js";
import { renderMap } from "./map.js";
import { currentToast, message, near, onPlaced, placeToast } from "./messages.js";
import { alignRows } from "./rows.js";
import { fill, hashSession, listSessions, newSessionDialog } from "./sessions.js";
import { showGate } from "./study.js";
import { bindTabs, renderEdits, renderTasks, renderTypes, selectTab } from "./tables.js";
import { api, clear, entryName, entryTab, entryValue, h, keepFocus, minutes, num, robotColours, traitList } from "./util.js";
import { loadWords, t, wordsPack } from "./words.js";

const $ = (id) => document.getElementById(id);

const app = {
  state: null,
  installed: null,
  answer: null, // the explanation shown in the sandbox (the CLI's explain JSON) and its history number
  answerN: null,
  answerBasis: null, // the revision of D and the S it was computed on, until the history has it
  diagnosis: null, // the last diagnosis this tab asked for (the CLI's diagnose JSON), and its basis
  diagnosisBasis: null,
  finishing: false,
  builder: null,
  busy: false,
};

// --- talking to the server ------------------------------------------------------------
// ``reword`` puts a refusal in the tables' words (an entry's path as its name).
async function act(work, where = null, reword = (text) => text) {
  if (app.busy) return null;
  app.busy = true;
  document.body.classList.add("busy");
  if (currentToast()?.kind === "error") message(""); // the next action takes an error away
  try {
    return await work();
  } catch (err) {
    message(reword(err.message), "error", where);
    return null;
  } finally {
    app.busy = false;
    document.body.classList.remove("busy");
  }
}

const path = (tail = "") => `/api/sessions/${app.state.id}${tail}`;

async function post(tail, body, okText, where = near.system, reword = undefined) {
  const state = await act(() => api("POST", path(tail), body ?? {}), where, reword);
  if (state) {
    render(state);
    if (okText) message(typeof okText === "function" ? okText(state) : okText, "ok", where);
  }
  return state;
}

const colours = () => robotColours(app.state.domain);

// --- the page's words ----------------------------------------------------------------
// The labels of the session's pack, loaded once it changes (another session, the Pack
// selector, another tab's choice); gives the pack's problems (each one line), [] if none.
let wanted = null;

async function wordsFor(state, background = false) {
  const pack = state.choices.templates;
  if (pack === wordsPack() || (background && pack === wanted)) return [];
  wanted = pack;
  try {
    const problems = await loadWords(pack);
    if (background && app.state) {
      render(app.state); // drawn in the words of before: again in the pack's
      if (problems.length) message(problems.join(" "), "error", near.system);
    }
    return problems;
  } catch (err) {
    return [err.message];
  } finally {
    if (wanted === pack) wanted = null;
  }
}

// --- drawing ------------------------------------------------------------------------
function render(state) {
  const switched = !app.state || app.state.id !== state.id;
  app.state = state;
  if (switched) {
    app.answer = null;
    app.answerN = null;
    app.answerBasis = null;
    app.diagnosis = null;
    app.diagnosisBasis = null;
    app.finishing = false;
    message(""); // a message never outlives its session
  }
  wordsFor(state, true);
  document.title = t("page.title_scenario", { scenario: state.domain.name });
  keepFocus(() => {
    renderHeader(state);
    renderSystem(state);
    renderSandbox(state);
    alignRows();
  });
  placeToast();
}

function renderHeader(st) {
  const c = st.choices;
  for (const key of ["planner", "explainer", "templates"]) {
    $(`choice-${key}`).value = c[key];
    $(`choice-${key}`).disabled = Boolean(st.study);
  }
  $("choice-threshold").value = c.threshold;
  $("choice-threshold").disabled = Boolean(st.study);
  const blocked = Boolean(editBlocked(app));
  $("undo").disabled = blocked || !st.edits.done.length;
  $("redo").disabled = blocked || !st.edits.undone.length;
  $("replan").disabled = blocked || !st.stale;
  $("replan").classList.toggle("primary", st.stale && !blocked);
  $("save").hidden = !st.save.allowed;
  $("diagnose").hidden = !st.diagnose.available;
  $("diagnose").disabled = blocked || st.stale;
  $("finish").hidden = !st.study || st.study.finished || st.study.assessed === null;
  $("edit-count").textContent = st.edits.done.length ? String(st.edits.done.length) : "";
}

function span() {
  const s = app.state.plan.solution.makespan || 0;
  const doc = app.answer;
  const nearest = doc && doc.details && doc.details.nearest && doc.details.nearest.found ? doc.details.nearest.makespan : 0;
  const f = doc && doc.foil_solution ? doc.foil_solution.makespan || 0 : 0;
  return Math.max(s, f, nearest || 0);
}

// The entries the answer on screen reveals, while it holds: their cells are marked in the tables.
function revealed() {
  if (!app.answer || outdated(app, answerBasis(app), app.answerN)) return new Set();
  return new Set((app.answer.revealed || []).map((r) => r.entry));
}

function renderSystem(st) {
  const solution = st.plan.solution;
  $("makespan").textContent = `${solution.feasible ? t("system.makespan", { minutes: minutes(solution.makespan) }) : t("system.infeasible")}` +
    ` · ${t("answer.revision", { revision: st.revision })}`;
  $("stale").hidden = !st.stale;
  renderMap($("map-s"), { domain: st.domain, solution, colours: colours(), sessionId: st.id,
    caption: t("system.map"), onPick: (kind, name) => app.builder.mapPick(kind, name), selected: app.builder?.selected });
  const side = clear($("s-side"));
  side.append(h("p", { class: "scenario", text: st.domain.name }));
  if (!solution.feasible) {
    side.append(h("p", { class: "warn", text: t("system.no_plan") }),
      h("ul", { class: "causes" }, ...st.causes.map((c) => h("li", { text: c }))));
  }
  // the robots' colours, with their type's speed and traits: what S rests on
  const who = h("ul", { class: "legend", "aria-label": t("system.robots") });
  for (const r of st.domain.robots) {
    const type = st.domain.robot_types[r.type];
    who.append(h("li", { dataset: { robot: r.name } }, h("span", { class: "swatch", style: `background:${colours()[r.name]}` }),
      h("span", { text: r.name }), h("span", { class: "type",
        text: `${r.type} · ${entryValue(".speed", type.speed)} · ${traitList(st.domain, type.traits)}` })));
  }
  side.append(who);
  if (st.domain.precedence.length) {
    const pairs = st.domain.precedence.map(([a, b]) => t("builder.order", { first: a, second: b })).join(", ");
    side.append(h("p", { class: "note", text: t("system.network", { pairs }) }));
  }
  side.append(h("p", { class: "note", text: t(st.study ? "system.planned_study" : "system.planned", { planner: st.plan.planner }) }));
  if (solution.feasible) {
    renderGantt($("gantt-s"), { domain: st.domain, solution, colours: colours(), span: span(), caption: t("system.gantt") });
  } else {
    clear($("gantt-s"));
  }
  // A value differs from the scenario's when its last edit leaves it other than its first edit found it.
  const original = {};
  const current = {};
  for (const e of st.edits.done) {
    if (!(e.entry in original)) original[e.entry] = e.before;
    current[e.entry] = e.after;
  }
  const changed = (entry) => entry in current && current[entry] !== original[entry];
  const hooks = { colours, blocked: () => editBlocked(app), edit, undo, redo, replan, closeEditors, changed, revealed: revealed() };
  renderTasks($("pane-tasks"), st, hooks);
  renderTypes($("pane-types"), st, hooks);
  renderEdits($("pane-edits"), st, hooks);
}

// The map of S shows what the foil builder has picked: S's side is drawn again, the message kept.
function redrawSystem() {
  keepFocus(() => { renderSystem(app.state); alignRows(); });
  placeToast();
}

function closeEditors() {
  for (const cell of document.querySelectorAll("td.value")) if (cell.querySelector("input")) cell.close();
}

function renderSandbox(st) {
  const gate = showGate($("study-gate"), st, app.finishing, {
    assess: (yes) => post("/assess", { looks_correct: yes }, t("msg.assessed"), near.ask),
    finish: (yes) => post("/finish", { looks_correct: yes }, t("msg.finished"), near.gate),
    back: () => { app.finishing = false; render(app.state); },
  });
  $("sandbox-body").hidden = gate;
  app.builder.setState(st, askBlocked(app));
  const reason = outdated(app, answerBasis(app), app.answerN);
  renderAnswer({ state: st, answer: app.answer, answerN: app.answerN, basis: answerBasis(app), outdated: reason,
    colours: colours(), span: span(), onPick: (kind, name) => app.builder.mapPick(kind, name),
    selected: app.builder.selected, openEntry, adopt, blocked: editBlocked(app) });
  renderHistory(st, app.answerN, showAnswer);
  const { doc, basis } = diagnosisShown(app);
  const late = doc ? outdated(app, basis) : null;
  const node = $("diagnosis");
  // diagnosis.js: ``blocked`` (a reason, or null) turns its Set buttons off; ``outdated`` says why it no
  // longer holds; ``openEntry`` makes a chip of its segments open a value's editor, as the answer's do
  renderDiagnosis(node, doc, { edit, blocked: editBlocked(app) || (late ? t("diagnosis.set_off", { why: late }) : null), outdated: late,
    revision: st.revision, openEntry: late ? null : openEntry });
  if (late && !node.querySelector(".outdated")) {
    node.prepend(h("p", { class: "outdated" }, h("span", { class: "badge warn", text: t("outdated.badge") }),
      " ", t("diagnosis.outdated", { why: late })));
  }
}

async function showAnswer(n) {
  const doc = await act(() => api("GET", path(`/history/${n}`)), near.answer);
  if (!doc) return;
  app.answer = doc;
  app.answerN = n;
  render(app.state);
  const late = outdated(app, answerBasis(app), n);
  if (late) message(t("msg.read_only", { why: late }), "info", near.answer);
}

// A chip of the answer: the tab that holds the value, its editor open, its input focused.
function openEntry(entry) {
  selectTab(entryTab(entry), false);
  const button = document.querySelector(`button.edit[data-entry="${CSS.escape(entry)}"]`);
  if (!button) return;
  button.scrollIntoView({ block: "center" });
  if (button.disabled) {
    message(t("msg.not_editable", { name: entryName(entry), why: editBlocked(app) || t("msg.busy") }), "info", near.entry(entry));
    return;
  }
  button.click();
}

// --- actions ----------------------------------------------------------------------
async function ask(shorts) {
  const basis = { revision: app.state.revision, solution: app.state.solution_id };
  const doc = await act(() => api("POST", path("/foils"), { foil: shorts }), near.ask);
  if (!doc) {
    const keep = currentToast();
    await reload();
    if (keep) message(keep.text, keep.kind, keep.where); // a refused question keeps its message by the Ask button
    return;
  }
  app.answer = doc;
  app.answerN = null;
  app.answerBasis = basis;
  render(app.state); // the answer shows at once; the history follows with the session's state
  const state = await act(() => api("GET", path()), near.ask);
  if (state) {
    app.answerN = state.history.length ? state.history[state.history.length - 1].n : null;
    render(state);
  }
  const foil = doc.foil_solution;
  message(doc.feasible && foil ? t("msg.answered", { foil: minutes(foil.makespan), system: minutes(doc.system.makespan) })
    : t("msg.answered_infeasible"), "ok", near.ask);
}

const edit = (entry, value) => post("/edits", { entry, value },
  () => t("msg.set", { name: entryName(entry), value: entryValue(entry, value) }), near.entry(entry),
  (text) => t("msg.not_set", { name: entryName(entry), value: num(value),
    why: text.replace(`${entry} = ${num(value)}: `, "").replace(`, got ${num(value)}`, "") }));
const undo = () => post("/undo", {}, (st) => t(st.stale ? "msg.undone_stale" : "msg.undone_planned", { revision: st.revision }));
const redo = () => post("/redo", {}, (st) => t(st.stale ? "msg.redone_stale" : "msg.redone_planned", { revision: st.revision }));
const replan = () => post("/replan", {}, () => t("msg.replanned"));
const adopt = (n) => post("/adopt", { answer: n }, () => t("msg.adopted"), near.system);

// The foil being built, else the last one asked; an infeasible S needs none.
async function runDiagnosis() {
  const st = app.state;
  const asked = st.history.filter((x) => !x.error);
  const foil = app.builder.draft.length ? app.builder.draft.map((d) => d.short)
    : asked.length ? asked[asked.length - 1].foil : [];
  if (!foil.length && st.plan.solution.feasible) {
    message(t("msg.diagnose_foil"), "error", near.ask);
    return;
  }
  message(t("msg.diagnosing"), "progress", near.diagnosis);
  const basis = { revision: st.revision, solution: st.solution_id };
  const doc = await act(() => api("POST", path("/diagnose"), { foil }), near.diagnosis);
  if (!doc) return; // act showed the error in the progress message's place
  app.diagnosis = doc;
  app.diagnosisBasis = basis;
  await reload();
  message(t("msg.diagnosed"), "ok", near.diagnosis);
  $("diagnosis").scrollIntoView({ block: "nearest" });
}

async function save(confirmed = false) {
  try {
    const result = await api("POST", path("/save"), { confirm: confirmed });
    await reload(); // first, so the page is settled (no editor closed under the user) when the message shows
    message(result.backup ? t("msg.saved_backup", { path: result.path, backup: result.backup }) : t("msg.saved", { path: result.path }),
      "ok", near.system);
  } catch (err) {
    if (err.status === 409 && err.extra.confirm && !confirmed) {
      if (window.confirm(t("msg.overwrite", { why: err.message }))) await save(true);
      else message(t("msg.not_saved"), "info", near.system);
    } else {
      message(err.message, "error", near.system);
    }
  }
}

async function choose(changes) {
  const state = await act(() => api("PUT", path("/choices"), changes));
  if (state) {
    const problems = await wordsFor(state);
    render(state);
    if (problems.length) message(problems.join(" "), "error", near.system);
    else message(t(state.stale ? "msg.chosen_stale" : "msg.chosen"), "ok", near.system);
  } else {
    render(app.state); // put the selects back as the session has them
  }
}

async function reload() {
  const state = await act(() => api("GET", path()));
  if (state) render(state);
}

// --- sessions -----------------------------------------------------------------------
async function open(sid) {
  try {
    const state = await api("GET", `/api/sessions/${sid}`);
    const problems = await wordsFor(state);
    render(state);
    message(problems.join(" "), problems.length ? "error" : "info");
  } catch (err) {
    message(err.message, "error");
    if (err.status === 404) await start({ resume: true });
  }
  await listSessions(app.state?.id);
}

async function start(body) {
  const state = await act(() => api("POST", "/api/sessions", body));
  if (!state) return;
  history.replaceState(null, "", `#s=${state.id}`);
  const problems = await wordsFor(state);
  render(state);
  if (problems.length) message(problems.join(" "), "error", near.system);
  await listSessions(state.id);
}

// --- start ------------------------------------------------------------------------
async function boot() {
  app.installed = await api("GET", "/api/plugins");
  // the session's pack words the page before its first drawing (open and start load it)
  const lists = { planner: app.installed.planners, explainer: app.installed.explainers, templates: app.installed.template_packs };
  for (const [key, names] of Object.entries(lists)) {
    fill($(`choice-${key}`), names);
    fill($(`new-${key}`), names);
    $(`choice-${key}`).addEventListener("change", (e) => choose({ [key]: e.target.value }));
  }
  $("choice-threshold").addEventListener("change", (e) => {
    const z = Number(e.target.value);
    if (e.target.value !== "" && z >= 0) choose({ threshold: z });
    else { message(t("msg.z"), "error", near.system); render(app.state); }
  });
  app.builder = new Builder($("builder"), {
    parse: (text) => api("POST", path("/parse"), { text }),
    ask,
    colours,
    changed: redrawSystem, // the map of S shows what is picked
  });
  $("undo").addEventListener("click", undo);
  $("redo").addEventListener("click", redo);
  $("replan").addEventListener("click", replan);
  $("save").addEventListener("click", () => save(false));
  $("finish").addEventListener("click", () => { app.finishing = true; render(app.state); });
  $("new-session").addEventListener("click", () => newSessionDialog(app.state));
  $("diagnose").addEventListener("click", runDiagnosis);
  $("session-select").addEventListener("change", (e) => { location.hash = `s=${e.target.value}`; });
  $("new-form").addEventListener("submit", (e) => {
    if (e.submitter && e.submitter.value !== "start") return;
    const z = $("new-threshold").value;
    start({ scenario: $("new-scenario").value, label: $("new-label").value, planner: $("new-planner").value,
      explainer: $("new-explainer").value, templates: $("new-templates").value, threshold: z === "" ? null : Number(z) });
  });
  onPlaced(alignRows);
  bindTabs(placeToast); // a message about a value shows again with its tab
  bindKeys({ ask: () => app.builder.ask(), save: () => save(false), undo, redo });
  window.addEventListener("resize", alignRows);
  window.addEventListener("hashchange", () => { const sid = hashSession(); if (sid && sid !== app.state?.id) open(sid); });
  // another tab may have changed the session meanwhile
  document.addEventListener("visibilitychange", () => { if (!document.hidden && app.state) refreshIfChanged(); });
  window.addEventListener("focus", () => { if (app.state) refreshIfChanged(); });
  const sid = hashSession();
  if (sid) await open(sid);
  else await start({ resume: true });
}

async function refreshIfChanged() {
  try {
    const state = await api("GET", path());
    if (state.version !== app.state.version) render(state);
  } catch (err) { /* the next action reports it */ }
}

boot().catch((err) => message(err.message, "error"));
