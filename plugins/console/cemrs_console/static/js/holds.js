// Which answers and diagnoses still hold, and what the operator may do now: functions of the
// page's app (its session state, the answer and diagnosis shown), so that every part asks alike.

import { t } from "./words.js";

// --- which answers and diagnoses still hold -----------------------------------------------
// Each is bound to the revision of D and the plan S it was computed on; once either changed,
// it is out of date: marked so, its S' not drawn, its Set and adopt buttons off.
export function outdated(app, basis, n = null) {
  const st = app.state;
  if (!basis) return null;
  if (basis.revision !== st.revision) {
    return t("outdated.revision", { then: basis.revision, now: st.revision });
  }
  if (basis.solution && basis.solution !== st.solution_id) {
    return n !== null && st.adopted === n ? t("outdated.adopted") : t("outdated.solution");
  }
  return null;
}

export function answerBasis(app) {
  if (!app.answer) return null;
  const item = app.state.history.find((x) => x.n === app.answerN);
  return item ? { revision: item.revision, solution: item.solution } : app.answerBasis;
}

export function diagnosisShown(app) {
  const st = app.state;
  if (app.diagnosis) {
    const basis = { ...app.diagnosisBasis };
    if (app.diagnosis.revision !== undefined) basis.revision = app.diagnosis.revision;
    return { doc: app.diagnosis, basis };
  }
  const last = st.diagnose.last;
  return last ? { doc: last, basis: { revision: last.revision, solution: last.solution } } : { doc: null, basis: null };
}

// --- what can be done now -------------------------------------------------------------
export function editBlocked(app) {
  const st = app.state;
  if (st.study && st.study.finished) return t("blocked.finished");
  if (st.study && st.study.assessed === null) return t("blocked.assess");
  return null;
}

export function askBlocked(app) {
  const st = app.state;
  const blocked = editBlocked(app);
  if (blocked) return blocked;
  if (st.stale) return t("blocked.stale");
  if (!st.plan.solution.feasible) return t("blocked.infeasible");
  return null;
}
