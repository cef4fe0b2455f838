"""One console session: D as repaired so far, S, the questions asked and their answers.

Every action checks what the session can take, writes one event to the store and only
then changes the state, through the same ``_apply`` that replays the events when a
server reopens the session: what a restarted server shows is what was acknowledged.
"""

from __future__ import annotations

import json
import threading
from typing import Any

from cemrs_console.config import Choices
from cemrs_console.engines import Engines
from cemrs_console.errors import Conflict, ConsoleError, NotFound, one_line
from cemrs_console.revisions import EditMade, Kept, Revisions, solution_id
from cemrs_console.scenarios import Scenarios
from cemrs_console.store import Event, SessionRow, Store
from cemrs_core.app import RepairMade, Truth, diagnosis_json, explain_json, plan_json
from cemrs_core.plugin import (
    CemrsError,
    Domain,
    Explanation,
    FoilError,
    Question,
    Solution,
    parse_entry,
    parse_question,
    short_form,
    value_of,
    with_value,
)

ASSESS_FIRST = "answer 'Does this plan look correct?' first"


class Workspace:
    """The state of one session, guarded by its own lock (several tabs may share it)."""

    def __init__(self, row: SessionRow, domain: Domain, truth: Truth | None, store: Store,
                 engines: Engines) -> None:
        self.row = row
        self.original = domain
        self.truth = truth
        self.store = store
        self.engines = engines
        self.lock = threading.RLock()
        self.domain = domain
        self.choices = Choices.of(row.choices)
        self.done: list[EditMade] = []
        self.undone: list[EditMade] = []
        self.repairs: list[RepairMade] = []  # every change to D, undo and redo included
        self.system: Solution | None = None
        self.planned_for: Domain | None = None
        self.planned_with: tuple[str, int] | None = None
        self.history: list[dict[str, Any]] = []
        self.assessed: bool | None = None  # study: "does this plan look correct?" before (IDP)
        self.verdict: bool | None = None  # and at the end (IDA)
        self.saved_to: set[str] = set()
        self.diagnosis: dict[str, Any] | None = None
        self.version = 0
        self.revisions = Revisions()
        self.revision = self.revisions.number(domain)  # of D as it is now; 0 as loaded
        self.solution_id: str | None = None  # of S as it is now
        self.adopted: int | None = None  # S is the S' of this answer (its event number, n in the history)

    @property
    def id(self) -> str:
        return self.row.id

    @property
    def study(self) -> bool:
        return self.truth is not None

    @property
    def finished(self) -> bool:
        return self.verdict is not None

    @property
    def stale(self) -> bool:
        """D or the planner changed since S was planned."""
        return (self.system is None or self.planned_with != (self.choices.planner, self.choices.seed)
                or self.planned_for != self.domain)

    # --- replay -------------------------------------------------------------------
    def replay(self, events: list[Event]) -> None:
        for event in events:
            self._apply(event)

    def _apply(self, event: Event) -> None:
        d = event.data
        kind = event.kind
        if kind in ("plan", "adopt"):
            solution = Solution.model_validate({**d["solution"], "stats": d.get("stats", {})})
            self._set_plan(Kept(solution, d["planner"], int(d.get("seed", 0)), d.get("answer")))
        elif kind in ("edit", "undo", "redo"):
            made = EditMade(d["entry"], float(d["before"]), float(d["after"]), event.at)
            entry = parse_entry(made.entry, self.domain)
            self.domain = with_value(self.domain, entry, made.after)
            self.repairs.append(RepairMade(entry, made.before, made.after))
            if kind == "edit":
                self.done.append(made)
                self.undone.clear()
            elif kind == "undo":
                self.undone.append(self.done.pop())
            else:
                self.done.append(self.undone.pop())
            self.revision = self.revisions.number(self.domain)
            self._restore()
        elif kind == "foil":
            # asked on a current S only: the revision and plan now are the ones it was computed on
            self.history.append({"n": event.seq, "at": event.at, "revision": self.revision,
                                 "solution": self.solution_id, **{k: v for k, v in d.items() if k != "answer"}})
        elif kind == "choices":
            self.choices = Choices.of(d)
            self._restore()
        elif kind == "assess":
            self.assessed = bool(d["looks_correct"])
        elif kind == "verdict":
            self.verdict = bool(d["looks_correct"])
        elif kind == "save":
            self.saved_to.add(d["path"])
        elif kind == "diagnose":
            self.diagnosis = {"n": event.seq, "at": event.at, "revision": self.revision, "solution": self.solution_id,
                              **d}
        self.version = event.seq

    def _set_plan(self, kept: Kept) -> None:
        self.system = kept.solution
        self.planned_for = self.domain
        self.planned_with = (kept.planner, kept.seed)
        self.adopted = kept.adopted
        self.solution_id = solution_id(kept.solution)
        self.revisions.keep(self.revision, kept)

    def _restore(self) -> None:
        """Back at a D already planned with the session's planner and seed: its S again, no replan."""
        kept = self.revisions.planned(self.revision, self.choices.planner, self.choices.seed)
        if kept is not None:
            self._set_plan(kept)

    def _record(self, kind: str, data: dict[str, Any], text: str | None = None) -> Event:
        event = self.store.append(self.id, kind, data, text)
        self._apply(event)
        return event

    # --- what a session can take ------------------------------------------------------
    def _open(self) -> None:
        if self.finished:
            raise Conflict("this study session is finished; start a new session to go on")

    def _working(self) -> None:
        """Foils and repairs: in study mode only once the first question is answered."""
        self._open()
        if self.study and self.assessed is None:
            raise Conflict(ASSESS_FIRST)

    # --- S ------------------------------------------------------------------------
    def plan(self) -> None:
        """Plan S for D as it is now, with the session's planner (a new session's first step)."""
        with self.lock:
            solution = self.engines.plan(self.choices, self.domain)
            doc = plan_json(self.row.scenario, self.choices.planner, solution, False, self.domain)
            self._record("plan", {**doc, "seed": self.choices.seed})

    def replan(self) -> None:
        with self.lock:
            self._working()
            self.plan()

    def plan_doc(self, no_timings: bool = False) -> dict[str, Any]:
        """S as ``cemrs plan --format json`` prints it."""
        assert self.system is not None and self.planned_with is not None and self.planned_for is not None
        return plan_json(self.row.scenario, self.system_planner, self.system, no_timings, self.planned_for)

    # --- foils --------------------------------------------------------------------
    def parse(self, text: str) -> Question:
        try:
            return parse_question(text, self.domain)
        except FoilError as exc:
            raise ConsoleError(one_line(exc)) from None

    def ask(self, texts: list[str], no_timings: bool = False) -> str:
        """Answer a foil (questions in the short or the question form); the CLI's JSON, as text."""
        with self.lock:
            self._working()
            if not texts:
                raise ConsoleError("a foil needs at least one question, e.g. 'firetruck1 -> D1'")
            questions = [self.parse(t) for t in texts]
            if self.stale or self.system is None:
                raise Conflict("D or the planner changed since S was planned; replan before asking")
            record: dict[str, Any] = {"foil": [short_form(q) for q in questions],
                                      "questions": [q.model_dump(mode="json") for q in questions]}
            try:
                e = self.engines.explain(self.choices, self.domain, self.system, questions)
            except CemrsError as exc:  # a question the explainer refuses still counts, as in the study
                message = one_line(exc)
                self._record("foil", {**record, "error": message, "explainer": self.choices.explainer})
                raise ConsoleError(message) from None
            doc = explain_json(self.row.scenario, self.system_planner, self.choices.threshold, e, False)
            text = json.dumps(doc, allow_nan=False)
            summary = {**record, **self._summary(e)}
            # the answer is serialised once, for the page and (inside the event) for the database
            self._record("foil", {**summary, "answer": doc}, json.dumps(summary)[:-1] + ', "answer": ' + text + "}")
            if no_timings:
                text = json.dumps(explain_json(self.row.scenario, self.system_planner, self.choices.threshold, e, True))
            return text

    @property
    def system_planner(self) -> str:
        """Who made S, as the JSON's ``planner`` names it: an adopted S' says so."""
        name = self.planned_with[0] if self.planned_with else self.choices.planner
        if self.adopted is None:
            return name
        number = next(i + 1 for i, h in enumerate(self.history) if h["n"] == self.adopted)
        return f"{name} (S′ of answer {number} adopted)"

    def _summary(self, e: Explanation) -> dict[str, Any]:
        """What the history shows of an answer without loading it whole."""
        system_makespan = e.system.makespan
        foil_makespan = e.foil_solution.makespan if e.foil_solution is not None else None
        try:
            worded = self.engines.question_lines(self.choices, e.foil)
        except CemrsError:  # a pack without a questions template: the plain English form
            worded = "\n".join(q.question() for q in e.foil)
        return {"explainer": e.explainer, "threshold": self.choices.threshold, "templates": self.choices.templates,
                "feasible": e.feasible, "text": e.text, "worded": worded, "makespans": [system_makespan, foil_makespan],
                "words": len(e.text.split()), "critical": len(e.critical), "error": None}

    def answer(self, n: int) -> dict[str, Any] | None:
        event = self.store.event(self.id, n)
        if event is None or event.kind != "foil" or event.data.get("answer") is None:
            return None
        answer: dict[str, Any] = event.data["answer"]
        return answer

    def adopt(self, n: int) -> None:
        """Make the S' of answer ``n`` the session's S: only an S' the answer found better than
        the S it was computed on, while D and S are still those (the planner missed it)."""
        with self.lock:
            self._working()
            if self.study:
                raise Conflict("a study session keeps the planner's plan S: the study compares explanations")
            at = next((i for i, h in enumerate(self.history) if h["n"] == n), None)
            doc = self.answer(n)
            if at is None or doc is None:
                raise NotFound(f"session '{self.id}' has no answer {n}")
            item = self.history[at]
            if item["revision"] != self.revision or item["solution"] != self.solution_id or self.stale:
                raise Conflict(f"answer {at + 1} was computed for another D or S; ask again before adopting its S′")
            if not (doc.get("details") or {}).get("better_than_system") or not doc["feasible"]:
                raise Conflict(f"answer {at + 1} does not find S′ better than S; only a better S′ is adopted")
            assert self.planned_with is not None
            self._record("adopt", {"answer": n, "planner": self.planned_with[0],
                                   "seed": self.planned_with[1], "solution": doc["foil_solution"]})

    # --- repairing D, one value at a time ---------------------------------------------
    def edit(self, path: str, value: float) -> None:
        with self.lock:
            self._working()
            try:
                entry = parse_entry(path, self.domain)
            except CemrsError as exc:
                raise ConsoleError(one_line(exc)) from None
            before = value_of(self.domain, entry)
            if before == value:
                raise ConsoleError(f"{entry.path} is already {value:g}")
            try:
                with_value(self.domain, entry, value)  # D's own rules: a speed > 0, amounts >= 0
            except ValueError as exc:
                raise ConsoleError(f"{entry.path} = {value:g}: {one_line(exc, where=False)}") from None
            self._record("edit", {"entry": entry.path, "before": before, "after": value})

    def undo(self) -> None:
        with self.lock:
            self._working()
            if not self.done:
                raise Conflict("nothing to undo")
            last = self.done[-1]
            self._record("undo", {"entry": last.entry, "before": last.after, "after": last.before})

    def redo(self) -> None:
        with self.lock:
            self._working()
            if not self.undone:
                raise Conflict("nothing to redo")
            last = self.undone[-1]
            self._record("redo", {"entry": last.entry, "before": last.before, "after": last.after})

    # --- choices ------------------------------------------------------------------
    def choose(self, **changes: Any) -> None:
        """Another planner, explainer, pack, Z or seed (a new planner or seed makes S out of date)."""
        with self.lock:
            self._open()
            if self.study:
                raise Conflict("a study session keeps the planner, explainer, pack and Z it started with")
            new = self.choices.updated(**changes)
            if new == self.choices:
                return
            try:
                self.engines.engine(new)  # an unknown name or a bad option: refused before it is kept
            except CemrsError as exc:
                raise ConsoleError(one_line(exc)) from None
            self._record("choices", new.to_json())

    # --- study ----------------------------------------------------------------------
    def assess(self, looks_correct: bool) -> None:
        with self.lock:
            self._open()
            if not self.study:
                raise Conflict("not a study session: the scenario has no truth block")
            if self.assessed is not None:
                raise Conflict("'Does this plan look correct?' is answered once, before any explanation")
            self._record("assess", {"looks_correct": looks_correct})

    def can_conclude(self) -> None:
        self._open()
        if not self.study:
            raise Conflict("not a study session: the scenario has no truth block")
        if self.assessed is None:
            raise Conflict(ASSESS_FIRST)

    def conclude(self, looks_correct: bool) -> None:
        """The last answer (IDA); ``cemrs_console.study.finish`` writes the row before it."""
        with self.lock:
            self.can_conclude()
            self._record("verdict", {"looks_correct": looks_correct})

    # --- saving ---------------------------------------------------------------------
    def save(self, scenarios: Scenarios, confirm: bool) -> dict[str, str | None]:
        """Write D over the scenario file (a built-in one: NAME.yaml beside the database).

        An existing file is overwritten only with ``confirm``; the first time this session
        overwrites it, the file as it was is kept as ``.bak``, so the .bak always holds the
        file from before the session's repairs."""
        with self.lock:
            if self.study:
                raise Conflict("study mode does not write the scenario file: the next participant gets it as it "
                               "is; the repairs are in the database and the study's CSV")
            target = scenarios.target(self.row.scenario)
            backup = str(target) not in self.saved_to
            if target.exists() and not confirm:
                bak = f"{target.name}.bak"
                kept = f"the file as it is now is kept as {bak}" if backup else "it holds this session's last save"
                raise Conflict(f"{target} exists; confirm to overwrite it ({kept})", confirm=True,
                               path=str(target))
            made = scenarios.save(self.domain, target, backup)
            result = {"path": str(target), "backup": str(made) if made is not None else None}
            self._record("save", result)
            return result

    # --- the core's diagnosis ---------------------------------------------------------
    def diagnose(self, texts: list[str], budget: int) -> dict[str, Any]:
        """Which values of D would make the foil win (for an infeasible S: make D feasible),
        as ``cemrs diagnose --format json`` gives it, with every other foil asked in this
        session as ``--also-foil`` (a change that answers more of them ranks first), and the
        revision of D and the plan S it was computed on. Not in study mode: the paper's
        operators had no such help, and a study compares explanations."""
        with self.lock:
            self._open()
            if self.study:
                raise Conflict("study mode has no diagnosis: the study compares explanations alone")
            questions = [self.parse(t) for t in texts]
            if self.stale or self.system is None:
                raise Conflict("D or the planner changed since S was planned; replan before a diagnosis")
            asked = [short_form(q) for q in questions]
            earlier: list[list[str]] = []
            for item in self.history:  # each foil once, the one diagnosed left out
                foil = list(item.get("foil") or [])
                if foil and not item.get("error") and foil != asked and foil not in earlier:
                    earlier.append(foil)
            also = [[self.parse(t) for t in foil] for foil in earlier]
            try:
                result, text, segments = self.engines.diagnose(self.choices, self.domain, self.system, questions,
                                                               budget, also)
            except CemrsError as exc:
                raise ConsoleError(one_line(exc)) from None
            doc = diagnosis_json(self.row.scenario, self.system_planner, self.system, result, text, False, segments)
            basis = {"revision": self.revision, "solution": self.solution_id}
            self._record("diagnose", {"asked": asked, "mode": doc["mode"], "text": text, "segments": doc["segments"],
                                      "best": [c.to_json() for c in result.best], **basis})
            return {**doc, **basis}
