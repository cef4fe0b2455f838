"""The operator contract suite: one line in a plugin's tests runs every check on an operator.

    from cemrs_core.testing import operator_contract
    TestCuriousContract = operator_contract("curious")

``operator_contract`` takes an installed operator's name (with its options, as
``cemrs study --operator NAME:key=value`` gives them) or a factory ``seed -> Operator``,
and returns a pytest test class. Each test plays the study's trial (``run_operator``) on
a scenario with errors the suite injects itself, through a recorder that keeps every
call and what the operator returned, so a broken contract fails naming the call.
"""

from __future__ import annotations

import json
import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any

from cemrs_core.app.manager import Plugins
from cemrs_core.app.pipeline import Pipeline
from cemrs_core.app.trial import RunResult, run_operator
from cemrs_core.base.defaults import DEFAULTS
from cemrs_core.base.errors import CemrsError
from cemrs_core.model.domain import Domain
from cemrs_core.model.entries import all_entries, parse_entry, value_of, with_value
from cemrs_core.model.observe import Answer, Consult, Repair, Sight
from cemrs_core.model.questions import Instead, Order, Question, Why, WhyNot
from cemrs_core.model.truth import Truth
from cemrs_core.plugin.protocols import Operator, Planner
from cemrs_core.scenarios.loader import load_scenario

OperatorFactory = Callable[[int], Operator]
BUDGET = 8  # foils per run: enough to repair what the suite injects, few enough to stay quick


def _factory(operator: str | OperatorFactory, options: dict[str, str] | None) -> tuple[str, OperatorFactory]:
    if not isinstance(operator, str):
        return getattr(operator, "__name__", "operator"), operator
    return operator, lambda seed: Plugins.load().operator(operator, options, seed=seed)


def corruptions(domain: Domain) -> dict[str, Truth]:
    """The errors the suite injects, by name: none, one of each kind (the first trait amount
    that is not zero set to zero, the first speed halved, the first requirement that is not
    zero doubled) and the three together. Each Truth holds the true values; ``inject``
    makes the corrupted D from it."""
    entries = all_entries(domain)
    speed = next(e for e in entries if e.kind == "speed")
    trait = next((e for e in entries if e.kind == "trait" and value_of(domain, e) > 0), None)
    need = next((e for e in entries if e.kind == "requirement" and value_of(domain, e) > 0), None)
    one = {f"a wrong {e.kind}": e for e in (trait, speed, need) if e is not None}
    out = {"no error": Truth(())}
    out.update({name: Truth(((e, value_of(domain, e)),)) for name, e in one.items()})
    out["three errors"] = Truth(tuple((e, value_of(domain, e)) for e in one.values()))
    return out


def inject(domain: Domain, truth: Truth) -> Domain:
    """D with each entry of ``truth`` wrong: a zero for a trait, half a speed, twice a requirement."""
    wrong = {"trait": lambda v: 0.0, "speed": lambda v: v / 2, "requirement": lambda v: 2 * v}
    for entry, value in truth.entries:
        domain = with_value(domain, entry, wrong[entry.kind](value))
    return domain


@dataclass
class Recorder:
    """The operator under test, with every call it answered and what it returned."""

    inner: Operator
    calls: list[tuple[str, Any, Sight | None]] = field(default_factory=list)  # (call, returned, its Sight)

    def begin(self, truth: Domain, sight: Sight, planner: Planner) -> bool:
        return self._keep("begin", self.inner.begin(truth, sight, planner))

    def ask(self, sight: Sight) -> Sequence[Question] | Consult | None:
        return self._keep("ask", self.inner.ask(sight), sight)

    def read(self, sight: Sight, answer: Answer) -> Sequence[Repair]:
        repairs = self.inner.read(sight, answer)
        if repairs is not None and not isinstance(repairs, str | bytes):
            repairs = list(repairs)  # a generator is read once: keep what the harness reads
        return self._keep("read", repairs, sight)

    def verdict(self, sight: Sight) -> bool:
        return self._keep("verdict", self.inner.verdict(sight))

    def _keep(self, call: str, value: Any, sight: Sight | None = None) -> Any:
        self.calls.append((call, value, sight))
        return value


def _question_problems(question: Any, sight: Sight) -> list[str]:
    if not isinstance(question, WhyNot | Why | Instead | Order):
        return [f"{question!r} is a {type(question).__name__}, not a question (WhyNot, Why, Instead, Order)"]
    robots = [getattr(question, a) for a in ("robot", "replaced", "by") if hasattr(question, a)]
    tasks = [getattr(question, a) for a in ("task", "first", "second") if hasattr(question, a)]
    return ([f"{question!r} names robot '{r}', which the Sight does not have" for r in robots
             if r not in sight.robots] +
            [f"{question!r} names task '{t}', which the Sight does not have" for t in tasks if t not in sight.tasks])


def call_problems(calls: list[tuple[str, Any, Sight | None]], domain: Domain) -> list[str]:
    """Every way the recorded calls break the protocol: what ``ask`` may return (questions,
    a Consult or None), what ``read`` may return (Repairs naming entries of D with finite
    values), and that ``begin`` and ``verdict`` say yes or no."""
    out: list[str] = []
    for n, (call, value, sight) in enumerate(calls, 1):
        where = f"call {n} ({call})"
        if call in ("begin", "verdict") and not isinstance(value, bool):
            out.append(f"{where}: returned {value!r}, not True or False")
        elif call == "ask" and value is not None:
            assert sight is not None
            asked = value.questions if isinstance(value, Consult) else value
            if isinstance(asked, str | bytes) or not isinstance(asked, Sequence):
                out.append(f"{where}: returned a {type(value).__name__}, not a list of questions, a Consult or None")
            elif not asked and not isinstance(value, Consult):
                out.append(f"{where}: returned no questions; return None to stop asking")
            else:
                out += [f"{where}: {p}" for q in asked for p in _question_problems(q, sight)]
        elif call == "read":
            if isinstance(value, str | bytes) or not isinstance(value, Sequence):
                out.append(f"{where}: returned a {type(value).__name__}, not a list of Repairs")
                continue
            for repair in value:
                out += [f"{where}: {p}" for p in _repair_problems(repair, domain)]
    return out


def _repair_problems(repair: Any, domain: Domain) -> list[str]:
    if not isinstance(repair, Repair):
        return [f"{repair!r} is a {type(repair).__name__}, not a Repair"]
    out = []
    try:
        parse_entry(repair.entry, domain)
    except (CemrsError, AttributeError, TypeError) as exc:
        out.append(f"{repair!r} names no entry of D: {exc}")
    value = repair.value
    if isinstance(value, bool) or not isinstance(value, int | float) or not math.isfinite(value):
        out.append(f"{repair!r}: the value is not a finite number")
    return out


def _log(result: RunResult) -> str:
    return json.dumps({"log": result.log, "final": result.final.model_dump(mode="json"),
                       "texts": [a.text for a in result.answers]}, sort_keys=True, default=str)


def operator_contract(operator: str | OperatorFactory, *, options: dict[str, str] | None = None,
                      scenario: str = "sar-1", planner: str = DEFAULTS.planner,
                      explainer: str = DEFAULTS.explainer, seed: int = 1) -> type:
    """A pytest test class checking an operator in the study's trial on ``scenario``.

    ``operator``: an installed operator's name (``options`` as ``--operator NAME:k=v`` gives
    them) or a factory ``seed -> Operator``. The runs use ``planner`` and ``explainer``
    and a budget of ``BUDGET`` foils, on the errors ``corruptions`` injects."""
    name, make = _factory(operator, options)
    made: dict[str, tuple[Pipeline, Domain]] = {}

    def setting() -> tuple[Pipeline, Domain]:
        if not made:
            made["it"] = (Plugins.load().pipeline(planner, explainer), load_scenario(scenario))
        return made["it"]

    def attempt(truth: Truth, who: Operator | None = None) -> tuple[RunResult | None, Recorder, list[str]]:
        """The run, the calls, and what stopped the trial (a repair naming no entry of D, an
        exception of the operator's): the calls up to there still tell what went wrong."""
        pipeline, domain = setting()
        recorder = Recorder(who if who is not None else make(seed))
        try:
            result = run_operator(pipeline, recorder, inject(domain, truth), truth, budget=BUDGET,
                                  count_changing=False)
        except Exception as exc:  # reported with the calls, below
            return None, recorder, [f"the trial stopped: {type(exc).__name__}: {exc}"]
        return result, recorder, []

    def play(truth: Truth, who: Operator | None = None) -> tuple[RunResult, Recorder]:
        result, recorder, stopped = attempt(truth, who)
        if stopped:
            fail("stops the trial", [*call_problems(recorder.calls, setting()[1]), *stopped])
        assert result is not None
        return result, recorder

    def fail(what: str, problems: list[str]) -> None:
        if problems:
            raise AssertionError(f"operator {name!r} {what}:\n  " + "\n  ".join(problems))

    class OperatorContract:
        __test__ = True

        def test_is_an_operator(self) -> None:
            made_one = make(seed)
            missing = [m for m in ("begin", "ask", "read", "verdict") if not callable(getattr(made_one, m, None))]
            assert not missing and isinstance(made_one, Operator), f"{name}: no method {', '.join(missing)}"

        def test_keeps_the_protocol_with_every_kind_of_error(self) -> None:
            _, domain = setting()
            for label, truth in corruptions(domain).items():
                result, recorder, stopped = attempt(truth)
                fail(f"with {label} in {scenario}", [*call_problems(recorder.calls, domain), *stopped])
                assert result is not None and result.foils <= BUDGET

        def test_repairs_reach_the_domain(self) -> None:
            # the harness makes every repair the operator returns; each is an entry it logged
            _, domain = setting()
            for label, truth in corruptions(domain).items():
                result, recorder = play(truth)
                asked = [r for call, value, _ in recorder.calls if call == "read" for r in value]
                logged = [step for step in result.log if step["step"] == "repair"]
                assert len(logged) == len(asked), f"{label}: {len(asked)} repairs returned, {len(logged)} logged"
                for repair, step in zip(asked, logged, strict=True):
                    assert step["entry"] == parse_entry(repair.entry, domain).path, (label, repair, step)

        def test_the_same_seed_plays_the_same_run(self) -> None:
            _, domain = setting()
            truth = corruptions(domain)["three errors"]
            first, second = _log(play(truth)[0]), _log(play(truth)[0])
            assert first == second, f"{name}: two operators made with seed {seed} played the same scenario differently"

        def test_begin_starts_afresh(self) -> None:
            # a harness may hand one operator several scenarios: begin must forget the last one
            _, domain = setting()
            errors = corruptions(domain)
            one = make(seed)
            first = _log(play(errors["three errors"], one)[0])
            play(errors["a wrong speed"], one)
            again = _log(play(errors["three errors"], one)[0])
            assert first == again, f"{name}: the same scenario, begun again on the same operator, played differently"

    OperatorContract.__doc__ = f"The operator contract, for operator {name!r}."
    return OperatorContract


__all__ = ["BUDGET", "Recorder", "call_problems", "corruptions", "inject", "operator_contract"]
