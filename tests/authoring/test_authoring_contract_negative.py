"""The planner contract catches broken planners: each defect fails the test that names it."""

from __future__ import annotations

import time
from collections.abc import Sequence

import networkx as nx
import pytest

from cemrs_core.plugin import Allocation, Domain, Solution, schedule_allocation, shortfall
from cemrs_core.scenarios.loader import load_scenario
from cemrs_core.testing import check_planner, planner_contract


class WholeTeam:
    """Every robot on every task, timed by the core: a correct (if slow) planner."""

    def plan(self, domain: Domain) -> Solution:
        began = time.perf_counter()
        team = [r.name for r in domain.robots]
        solution = schedule_allocation(domain, Allocation({t.name: team for t in domain.tasks}, domain))
        solution.stats["plan_seconds"] = time.perf_counter() - began
        return solution

    def complete(self, domain: Domain, allocation: Allocation,
                 orders: Sequence[tuple[str, str]] | None = None) -> Solution:
        return schedule_allocation(domain, allocation, orders or ())


class LateMakespan(WholeTeam):
    def plan(self, domain: Domain) -> Solution:
        s = super().plan(domain)
        return s.model_copy(update={"makespan": (s.makespan or 0.0) + 60.0})


class IgnoresOrders(WholeTeam):
    def complete(self, domain: Domain, allocation: Allocation,
                 orders: Sequence[tuple[str, str]] | None = None) -> Solution:
        return schedule_allocation(domain, allocation)


class RepairsFoils(WholeTeam):
    """Fills an empty or short coalition with the whole team instead of saying why not."""

    def complete(self, domain: Domain, allocation: Allocation,
                 orders: Sequence[tuple[str, str]] | None = None) -> Solution:
        team = [r.name for r in domain.robots]
        fixed = {t: list(c) if c and len(c) > 1 else team for t, c in allocation.items()}
        return schedule_allocation(domain, Allocation(fixed, domain), orders or ())


class Restless(WholeTeam):
    """A different plan on every call: not deterministic."""

    calls = 0

    def plan(self, domain: Domain) -> Solution:
        Restless.calls += 1
        s = super().plan(domain)
        return s if Restless.calls % 2 else s.model_copy(update={"allocation": {**s.allocation}, "tasks": {}})


class OwnRoutes(WholeTeam):
    """The trial's bug: plan() orders each robot's tasks its own way (the network's order,
    latest task first where it allows), complete() by the core's list schedule, which
    finds a shorter schedule for the very same allocation."""

    def plan(self, domain: Domain) -> Solution:
        began = time.perf_counter()
        team = [r.name for r in domain.robots]
        order = list(nx.lexicographical_topological_sort(domain.network, key=lambda t: -domain.task_index[t]))
        solution = schedule_allocation(domain, Allocation({t.name: team for t in domain.tasks}, domain),
                                       routes={r: order for r in team})
        solution.stats["plan_seconds"] = time.perf_counter() - began
        return solution


class FastWithOrders(WholeTeam):
    """A complete() whose own model (say, a CP model with a wrong constraint) reports a minute
    less than the semantics give whenever it is handed orders."""

    def complete(self, domain: Domain, allocation: Allocation,
                 orders: Sequence[tuple[str, str]] | None = None) -> Solution:
        s = schedule_allocation(domain, allocation, orders or ())
        return s.model_copy(update={"makespan": s.makespan - 60.0}) if orders and s.makespan else s


class FirstCover(WholeTeam):
    """Each task gets robots in domain order, each one that still helps, until covered."""

    def plan(self, domain: Domain) -> Solution:
        began = time.perf_counter()
        coalitions: dict[str, list[int]] = {}
        for m, task in enumerate(domain.tasks):
            team = coalitions.setdefault(task.name, [])
            for n in range(len(domain.robots)):
                lacking = shortfall(domain.Q, domain.Y[m], team)
                if team and not lacking.any():
                    break
                if not team or (domain.Q[n][lacking > 0] > 0).any():
                    team.append(n)
        names = {t: [domain.robots[n].name for n in team] for t, team in coalitions.items()}
        solution = schedule_allocation(domain, Allocation(names, domain))
        solution.stats["plan_seconds"] = time.perf_counter() - began
        return solution


class KeepsItsTeams(FirstCover):
    """complete() quietly drops every robot plan() did not put on a task: a foil that adds
    one is answered about S's own team."""

    def complete(self, domain: Domain, allocation: Allocation,
                 orders: Sequence[tuple[str, str]] | None = None) -> Solution:
        own = self.plan(domain).allocation
        kept = {t: [r for r in team if r in own[t]] or list(team) for t, team in allocation.items()}
        return schedule_allocation(domain, Allocation(kept, domain), orders or ())


def _run(planner: type, test: str) -> None:
    suite = planner_contract(lambda seed: planner(), scenarios=("sar-1", "sar-2"))
    getattr(suite(), test)()


def test_a_correct_planner_passes_every_test_of_the_suite() -> None:
    suite = planner_contract(lambda seed: WholeTeam())
    assert suite.__test__ is True
    tests = [name for name in dir(suite) if name.startswith("test_")]
    assert len(tests) >= 9
    for name in tests:
        getattr(suite(), name)()


def test_a_wrong_makespan_fails_the_scenario_test() -> None:
    with pytest.raises(AssertionError, match=r"sar-1 plan: makespan .* the last task ends at"):
        _run(LateMakespan, "test_plans_every_builtin_scenario_within_the_timing_semantics")


def test_ignoring_an_asked_order_fails_the_order_tests() -> None:
    with pytest.raises(AssertionError, match="precedence"):
        _run(IgnoresOrders, "test_honours_a_valid_asked_order")
    with pytest.raises(AssertionError, match="PrecedenceViolation"):
        _run(IgnoresOrders, "test_an_order_against_the_task_network_is_a_precedence_violation")
    with pytest.raises(AssertionError, match="PrecedenceViolation"):
        _run(IgnoresOrders, "test_orders_in_a_cycle_are_a_precedence_violation")


def test_repairing_a_foil_fails_the_cause_tests() -> None:
    with pytest.raises(AssertionError, match="EmptyCoalition"):
        _run(RepairsFoils, "test_an_empty_coalition_is_named")
    with pytest.raises(AssertionError, match="TraitDeficit"):
        _run(RepairsFoils, "test_an_uncovered_task_is_a_trait_deficit")


def test_a_planner_without_plan_seconds_fails() -> None:
    class Mute(WholeTeam):
        def plan(self, domain: Domain) -> Solution:
            return super().plan(domain).model_copy(update={"stats": {}})

    with pytest.raises(AssertionError, match="no plan_seconds"):
        _run(Mute, "test_plans_every_builtin_scenario_within_the_timing_semantics")


def test_a_planner_that_answers_differently_each_time_fails_determinism() -> None:
    with pytest.raises(AssertionError, match="two plans"):
        _run(Restless, "test_the_same_seed_gives_the_same_json")


def test_a_plan_beaten_by_completing_its_own_allocation_fails_with_both_makespans() -> None:
    """The trial's planner: CE-MRS told its operator "the user's solution is better" about S itself."""
    message = (r"sar-1: completing S's own allocation gives 138\.10 min, shorter than S's 164\.10 min: "
               r"plan\(\) and complete\(\) disagree\n  sar-2: completing S's own allocation gives 128\.77 min, "
               r"shorter than S's 144\.47 min")
    with pytest.raises(AssertionError, match=message):
        _run(OwnRoutes, "test_completing_its_own_plan_is_never_shorter_than_it")
    problems = check_planner(OwnRoutes(), load_scenario("sar-1"))
    assert problems == ["completing S's own allocation gives 138.10 min, shorter than S's 164.10 min: "
                        "plan() and complete() disagree"]
    _run(OwnRoutes, "test_plans_every_builtin_scenario_within_the_timing_semantics")  # S itself is valid


def test_a_completion_with_s_own_robot_orders_may_not_beat_s() -> None:
    with pytest.raises(AssertionError, match=r"sar-1: completing S's own allocation and robot orders gives "
                                             r"137\.10 min, shorter than S's 138\.10 min"):
        _run(FastWithOrders, "test_completing_its_own_plan_is_never_shorter_than_it")


def test_a_complete_that_answers_another_question_fails_the_question_test() -> None:
    _run(FirstCover, "test_honours_every_kind_of_question")  # the honest version passes
    with pytest.raises(AssertionError, match=r"sar-1 complete\('firetruck2 -> D1'\): D1 has \[dumptruck1, "
                                             r"firetruck1\], the foil's A' \[dumptruck1, firetruck1, firetruck2\]"):
        _run(KeepsItsTeams, "test_honours_every_kind_of_question")
