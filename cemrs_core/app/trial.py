"""One run of the study: an operator checks a problem description with an explainer.

``run_operator`` plays the loop of the paper's study with a simulated operator: the
operator sees S and says whether it looks right (IDP); then, until it stops asking or
its foil budget is spent, it asks a foil (or consults ``diagnose``), reads the answer and
makes repairs (each one entry, each counted), after which S is planned again; at the end it
says whether it believes D is right (IDA). The result carries the score, the injected errors
set right after each question (``fixed_after``) and a log of every step.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from cemrs_core.app.diagnosis.search import diagnose
from cemrs_core.app.pipeline import Pipeline
from cemrs_core.app.scoring import RepairMade, Score, score
from cemrs_core.base.errors import CemrsError
from cemrs_core.model.domain import Domain
from cemrs_core.model.entries import Entry, differences, parse_entry, value_of, with_value
from cemrs_core.model.explanation import reveal
from cemrs_core.model.observe import Answer, Consult, Sight
from cemrs_core.model.solution import Allocation, Solution, plan_shape
from cemrs_core.model.truth import Truth
from cemrs_core.plugin.protocols import Operator, Planner

DIAGNOSE_BUDGET = 300  # planner calls per consultation: a 4x7 foil diagnosis needs about 200


@dataclass
class RunResult:
    score: Score
    foils: int
    final: Domain
    log: list[dict[str, Any]] = field(default_factory=list)
    answers: list[Answer] = field(default_factory=list)  # the explainer's
    diagnoses: list[Answer] = field(default_factory=list)  # the consultations of diagnose
    fixed_after: list[int] = field(default_factory=list)  # injected errors right after 0 .. foils questions

    @property
    def words(self) -> float | None:
        """Mean words per explanation text (None when nothing was explained)."""
        texts = [a.text for a in self.answers if a.text]
        return sum(len(t.split()) for t in texts) / len(texts) if texts else None

    @property
    def critical(self) -> float | None:
        """Mean critical factors per explanation (None when nothing was explained)."""
        shown = [a for a in self.answers if a.text]
        return sum(a.critical for a in shown) / len(shown) if shown else None


REL_TIE = 1e-6  # makespans this close (relative) are one: the planner chose between equals


def changes_plan(planner: Planner, true_domain: Domain, corrupted: Domain,
                 injected: list[Entry]) -> tuple[list[Entry], list[Entry]]:
    """Of the injected entries, those that change S on their own (D* with that one value as
    the corrupted D has it plans to another ``plan_shape`` than D* does; a value the domain's
    rules refuse on its own counts: the operator sees the refusal), and of those, the ones
    that cost something: the plan they give, re-timed under D*, is infeasible or not as long
    as S*. The rest only tip the planner between plans D* finds equally good (two fire
    trucks swapped at the same makespan), which no contrastive answer can expose."""
    expected = planner.plan(true_domain)
    shape = plan_shape(expected)
    changing, costly = [], []
    for entry in injected:
        try:
            alone = with_value(true_domain, entry, value_of(corrupted, entry))
        except ValueError:
            changing.append(entry)
            costly.append(entry)
            continue
        got = planner.plan(alone)
        if plan_shape(got) == shape:
            continue
        changing.append(entry)
        if not (got.feasible and expected.feasible and expected.makespan is not None):
            costly.append(entry)
            continue
        retimed = planner.complete(true_domain, Allocation(got.allocation, true_domain))
        if not retimed.feasible or retimed.makespan is None or \
                abs(retimed.makespan - expected.makespan) > REL_TIE * max(1.0, expected.makespan):
            costly.append(entry)
    return changing, costly


def _fixed(truth: Domain, injected: list[Entry], domain: Domain) -> int:
    """The injected errors ``domain`` has set right now, as ``score`` counts them at the end."""
    wrong = {e for e, _, _ in differences(domain, truth)}
    return sum(1 for e in injected if e not in wrong)


def _consult(pipeline: Pipeline, domain: Domain, system: Solution, ask: Consult) -> Answer:
    """A diagnosis as the operator reads it: the text, and the values of D it names."""
    result = diagnose(pipeline, domain, system, list(ask.questions), budget=DIAGNOSE_BUDGET, checks=0)
    text = pipeline.context.renderer.render("diagnosis", **result.values(domain)) if pipeline.context else ""
    named = [c.entry for k in result.shown for c in k.changes]
    return Answer("diagnose", ask.questions, text, bool(result.shown), None, (), tuple(reveal(domain, named)))


def run_operator(pipeline: Pipeline, operator: Operator, corrupted: Domain, truth: Truth,
                 budget: int = 20, count_changing: bool = True) -> RunResult:
    """Play one scenario to the end; ``budget`` caps the foils asked (the study's patience).
    ``count_changing`` scores which injected errors change S (a plan or two per error)."""
    true_domain = truth.domain(corrupted)
    changing, costly = changes_plan(pipeline.planner, true_domain, corrupted, truth.injected()) \
        if count_changing else (None, None)
    domain = corrupted
    system = pipeline.plan(domain)
    sight = Sight.of(domain, system)
    log: list[dict[str, Any]] = []
    said_right = bool(operator.begin(true_domain, sight, pipeline.planner))
    log.append({"step": "assess", "looks_right": said_right})
    repairs: list[RepairMade] = []
    answers: list[Answer] = []
    diagnoses: list[Answer] = []
    foils = 0
    injected = truth.injected()
    fixed_after = [_fixed(true_domain, injected, domain)]
    while foils < budget:
        # the count after the last question and its repairs (a refused question included: it
        # continues before the end of the body), once per question
        if len(fixed_after) <= foils:
            fixed_after.append(_fixed(true_domain, injected, domain))
        questions = operator.ask(sight)
        if not questions:
            break
        foils += 1
        if isinstance(questions, Consult):
            try:
                answer = _consult(pipeline, domain, system, questions)
            except CemrsError as exc:  # a foil diagnose refuses (it asks nothing new) still costs one
                log.append({"step": "diagnose", "questions": [q.model_dump() for q in questions.questions],
                            "error": str(exc)})
                continue
            diagnoses.append(answer)
            log.append({"step": "diagnose", "questions": [q.model_dump() for q in questions.questions],
                        "revealed": [r.model_dump() for r in answer.revealed]})
        elif not system.feasible:
            # nothing to contrast with: the operator reads the plan's causes instead
            answer = Answer("plan", tuple(questions), "", False, None, tuple(system.causes), sight.revealed)
        else:
            try:
                answer = Answer.of(pipeline.explain(domain, system, list(questions)))
            except CemrsError as exc:  # a question the explainer refuses still costs a foil
                log.append({"step": "foil", "questions": [q.model_dump() for q in questions], "error": str(exc)})
                continue
        if not isinstance(questions, Consult):
            answers.append(answer)
            log.append({"step": "foil", "questions": [q.model_dump() for q in questions],
                        "revealed": [r.model_dump() for r in answer.revealed]})
        changed = False
        for repair in operator.read(sight, answer):
            entry = parse_entry(repair.entry, domain)
            before = value_of(domain, entry)
            try:
                domain = with_value(domain, entry, float(repair.value))
            except ValueError as exc:  # the domain's own rules refuse the value: not made
                log.append({"step": "repair", "entry": entry.path, "value": repair.value, "refused": str(exc)})
                continue
            repairs.append(RepairMade(entry, before, float(repair.value)))
            log.append({"step": "repair", "entry": entry.path, "before": before, "after": float(repair.value)})
            changed = True
        if changed:
            system = pipeline.plan(domain)
            sight = Sight.of(domain, system)
    if len(fixed_after) <= foils:  # the budget ran out: the last question's count
        fixed_after.append(_fixed(true_domain, injected, domain))
    believed = bool(operator.verdict(sight))
    log.append({"step": "verdict", "believes_right": believed})
    right_before = not differences(corrupted, true_domain)
    result = score(true_domain, injected, domain, repairs, said_right, right_before, believed, changing, costly)
    return RunResult(result, foils, domain, log, answers, diagnoses, fixed_after)
