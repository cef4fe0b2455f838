"""The operator, comparator and filter contracts catch broken plugins, each defect by the
test that names it, and pass the built-in ones (test_authoring_contracts.py)."""

from __future__ import annotations

import random
import sys
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import pytest
from conftest import install_dist

from cemrs_core.plugin import Answer, Consult, Domain, Planner, Question, Repair, Sight, WhyNot
from cemrs_core.testing import comparator_contract, filter_contract, operator_contract


def run(contract: type, test: str) -> None:
    getattr(contract(), test)()


class Asker:
    """A correct operator: one foil about the first robot that is not on the first task, then none."""

    def __init__(self, seed: int = 0) -> None:
        self.seed = seed

    def begin(self, truth: Domain, sight: Sight, planner: Planner) -> bool:
        self.asked = False
        return True

    def ask(self, sight: Sight) -> Sequence[Question] | Consult | None:
        if self.asked:
            return None
        self.asked = True
        task = sight.tasks[0]
        robot = next(r for r in sight.robots if r not in sight.system.allocation.get(task, ()))
        return [WhyNot(robot=robot, task=task)]

    def read(self, sight: Sight, answer: Answer) -> Sequence[Repair]:
        return []

    def verdict(self, sight: Sight) -> bool:
        return True


class AsksNothing(Asker):
    def ask(self, sight: Sight) -> Sequence[Question] | Consult | None:
        return [] if not self.asked else super().ask(sight)


class AsksAStranger(Asker):
    def ask(self, sight: Sight) -> Sequence[Question] | Consult | None:
        if self.asked:
            return None
        self.asked = True
        return [WhyNot(robot="robot_nobody_has", task=sight.tasks[0])]


class RepairsNothingReal(Asker):
    def read(self, sight: Sight, answer: Answer) -> Sequence[Repair]:
        return [Repair("robot_types.hovercraft.speed", 3.0), Repair("tasks.D1.requires.capacity", float("nan"))]


class SaysMaybe(Asker):
    def verdict(self, sight: Sight) -> Any:
        return "maybe"


class Dice(Asker):
    """Draws from a generator it never seeds: two operators of one seed differ."""

    def ask(self, sight: Sight) -> Sequence[Question] | Consult | None:
        if self.asked:
            return None
        self.asked = True
        pairs = [(r, t) for t in sight.tasks for r in sight.robots if r not in sight.system.allocation.get(t, ())]
        robot, task = random.choice(pairs)
        return [WhyNot(robot=robot, task=task)]


class Remembers(Asker):
    """Asks only in the first scenario it is handed: begin does not start afresh."""

    def __init__(self, seed: int = 0) -> None:
        super().__init__(seed)
        self.asked = False

    def begin(self, truth: Domain, sight: Sight, planner: Planner) -> bool:
        return True


def test_a_correct_operator_passes() -> None:
    contract = operator_contract(lambda seed: Asker(seed))
    for test in [n for n in dir(contract) if n.startswith("test_")]:
        run(contract, test)


@pytest.mark.parametrize(("operator", "test", "message"), [
    (AsksNothing, "test_keeps_the_protocol_with_every_kind_of_error",
     "call 2 (ask): returned no questions; return None to stop asking"),
    (AsksAStranger, "test_keeps_the_protocol_with_every_kind_of_error",
     "names robot 'robot_nobody_has', which the Sight does not have"),
    (RepairsNothingReal, "test_keeps_the_protocol_with_every_kind_of_error",
     "names no entry of D: entry 'robot_types.hovercraft.speed': unknown robot type 'hovercraft'"),
    (RepairsNothingReal, "test_keeps_the_protocol_with_every_kind_of_error", "the value is not a finite number"),
    (SaysMaybe, "test_keeps_the_protocol_with_every_kind_of_error", "(verdict): returned 'maybe', not True or False"),
    (Dice, "test_the_same_seed_plays_the_same_run", "two operators made with seed 1 played the same scenario"),
    (Remembers, "test_begin_starts_afresh", "begun again on the same operator, played differently"),
])
def test_a_broken_operator_fails_the_test_that_names_its_defect(operator: type, test: str, message: str) -> None:
    random.seed(0)
    with pytest.raises(AssertionError) as failed:
        run(operator_contract(lambda seed: operator(seed)), test)
    assert message in str(failed.value), str(failed.value)


# --- comparators and filters: installed, as the suites find them ------------------------
COMPONENTS = """
    from cemrs_core.plugin import ComparatorSpec, Factor, FilterSpec, hookimpl, relative_change

    class Loud:
        '''Marks its own factors critical, and finds S different from itself.'''

        def compare(self, domain, system, foil):
            return [Factor(kind="allocation", subject=t.name, system=system.allocation[t.name],
                           foil=foil.allocation[t.name], change=None, critical=True) for t in domain.tasks]

    class Backwards:
        '''Marks a time critical only when its change is below Z: more marks for a larger Z.'''

        def select(self, factors, threshold):
            return [f.model_copy(update={"critical": f.change is not None and abs(f.change) < threshold})
                    for f in factors]

    class Eats:
        '''Drops every factor it does not mark.'''

        def select(self, factors, threshold):
            return [f.model_copy(update={"critical": True}) for f in factors if f.change is None]

    @hookimpl
    def cemrs_comparators():
        return [ComparatorSpec(name="loud", description="broken", factory=Loud)]

    @hookimpl
    def cemrs_filters():
        return [FilterSpec(name="backwards", description="broken", factory=Backwards),
                FilterSpec(name="eats", description="broken", factory=Eats)]
"""


@pytest.fixture
def broken(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    site = install_dist(tmp_path / "site", "cemrs-broken", {"cemrs_broken.py": COMPONENTS},
                        {"broken": "cemrs_broken"})
    monkeypatch.syspath_prepend(str(site))
    yield
    sys.modules.pop("cemrs_broken", None)


@pytest.mark.parametrize(("contract", "test", "message"), [
    (lambda: comparator_contract("loud"), "test_finds_nothing_between_a_solution_and_itself",
     "loud: S differs from itself in [('allocation', 'D1')"),
    (lambda: comparator_contract("loud"), "test_lists_factors_none_critical_and_each_coalition_that_differs",
     "marks factors critical"),
    (lambda: filter_contract("backwards"), "test_a_larger_threshold_marks_no_more_factors",
     "backwards: why_not: Z=0.05 marks factors Z=0.0 does not"),
    (lambda: filter_contract("eats"), "test_returns_the_same_factors_marking_only_critical",
     "the factors differ in more than critical, or in order or number"),
])
def test_a_broken_comparator_or_filter_fails_the_test_that_names_its_defect(broken: None, contract: Any,
                                                                            test: str, message: str) -> None:
    with pytest.raises(AssertionError) as failed:
        run(contract(), test)
    assert message in str(failed.value), str(failed.value)
