// Sessions: which one this tab shows (the URL's #s=ID), the list of all, and the New dialog.

import { api, clear, h } from "./util.js";
import { t } from "./words.js";

const $ = (id) => document.getElementById(id);

export function hashSession() {
  const m = /s=([0-9a-f]+)/.exec(location.hash);
  return m ? m[1] : null;
}

export async function listSessions(current) {
  const { sessions } = await api("GET", "/api/sessions");
  const select = clear($("session-select"));
  for (const s of sessions) {
    const name = s.scenario.split("/").pop();
    const parts = [s.label || t("sessions.unnamed"), name, new Date(s.created * 1000).toLocaleString()];
    if (s.study) parts.push(t("sessions.study"));
    if (s.finished) parts.push(t("sessions.finished"));
    const text = parts.join(" · ");
    select.append(h("option", { value: s.id, selected: s.id === current, text }));
  }
}

// The dialog starts with the scenario and choices of the session shown (``state``).
export async function newSessionDialog(state) {
  const { scenarios, served } = await api("GET", "/api/scenarios");
  const select = clear($("new-scenario"));
  for (const sc of scenarios) {
    const text = `${sc.name}${sc.title && sc.title !== sc.name ? ` — ${sc.title}` : ""}${sc.study ? ` ${t("sessions.scenario_study")}` : ""}`;
    select.append(h("option", { value: sc.ref, selected: sc.ref === (state?.scenario ?? served), text }));
  }
  if (state) {
    for (const key of ["planner", "explainer", "templates"]) $(`new-${key}`).value = state.choices[key];
    $("new-threshold").value = state.choices.threshold;
  }
  $("new-dialog").showModal();
}

export function fill(select, names) {
  clear(select);
  for (const n of names) select.append(h("option", { value: n, text: n }));
}
