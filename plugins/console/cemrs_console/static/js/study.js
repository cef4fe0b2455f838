// Study mode's questions in the sandbox: "Does this plan look correct?" before any
// explanation (IDP) and when the participant ends the scenario (IDA).

import { clear, h } from "./util.js";
import { t } from "./words.js";

// Draws the gate when one is due and says whether it is shown (the sandbox then hides).
export function showGate(node, state, finishing, hooks) {
  const appearing = node.hidden; // focus the question only when it first shows, not at each redraw
  clear(node);
  const study = state.study;
  if (!study) {
    node.hidden = true;
    return false;
  }
  if (study.finished) {
    node.append(h("h3", { text: t("study.finished") }),
      h("p", { text: t("study.recorded") }),
      h("p", { text: t("study.next") }));
  } else if (study.assessed === null) {
    node.append(h("h3", { text: t("study.assess") }),
      h("p", { text: t("study.assess_how") }),
      h("div", { class: "actions" },
        h("button", { type: "button", class: "primary", id: "assess-yes", onclick: () => hooks.assess(true) }, t("study.yes")),
        h("button", { type: "button", id: "assess-no", onclick: () => hooks.assess(false) }, t("study.no"))));
  } else if (finishing) {
    node.append(h("h3", { text: t("study.finish") }),
      h("p", { text: t("study.finish_how") }),
      h("div", { class: "actions" },
        h("button", { type: "button", class: "primary", id: "finish-yes", onclick: () => hooks.finish(true) }, t("study.finish_yes")),
        h("button", { type: "button", id: "finish-no", onclick: () => hooks.finish(false) }, t("study.finish_no")),
        h("button", { type: "button", onclick: hooks.back }, t("study.back"))));
  } else {
    node.hidden = true;
    return false;
  }
  node.hidden = false;
  if (appearing) node.querySelector("button")?.focus();
  return true;
}
