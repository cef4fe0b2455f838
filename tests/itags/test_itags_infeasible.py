"""Domains and foils with no solution give infeasible plans with their reasons, never errors."""

from __future__ import annotations

import pytest
from itags_support import domain

from cemrs_core.plugin import Allocation, EmptyCoalition, PrecedenceViolation, TraitDeficit
from cemrs_core.scenarios.loader import load_scenario
from cemrs_itags.planner import ItagsPlanner

TYPES = {"truck": {"speed": 2, "traits": {"cap": 10}}, "crane": {"speed": 1, "traits": {"arm": 1}}}


def _two_tasks(cap: float = 15):  # type: ignore[no-untyped-def]
    return domain(robots=[("t1", "truck", (0, 0)), ("t2", "truck", (0, 10)), ("c1", "crane", (5, 5))],
                  types=TYPES, traits=["cap", "arm"],
                  tasks=[{"name": "A", "origin": (10, 10), "requires": {"cap": cap}, "duration": 1},
                         {"name": "B", "origin": (20, 20), "requires": {"arm": 1}, "duration": 1}])


def test_a_requirement_beyond_the_whole_team_is_reported_before_any_search() -> None:
    s = ItagsPlanner().plan(_two_tasks(cap=25))
    assert not s.feasible and s.makespan is None
    assert s.causes == [TraitDeficit(task="A", trait="cap", required=25, provided=20,
                                            coalition=["t1", "t2", "c1"])]
    assert s.stats["plan_seconds"] >= 0 and s.stats["nodes_expanded"] == 0


def test_the_whole_team_covering_a_task_is_found() -> None:
    s = ItagsPlanner().plan(_two_tasks(cap=15))
    assert s.feasible and s.allocation == {"A": ["t1", "t2"], "B": ["c1"]}


def test_complete_lists_every_uncovered_task_and_short_trait() -> None:
    d = _two_tasks()
    s = ItagsPlanner().complete(d, Allocation({"A": ["t1", "c1"]}, d))
    assert not s.feasible
    assert s.causes == [
        TraitDeficit(task="A", trait="cap", required=15, provided=10, coalition=["t1", "c1"]),
        EmptyCoalition(task="B"),
    ]
    assert s.allocation == {"A": ["t1", "c1"], "B": []}


def test_an_order_against_the_task_network_names_the_broken_requirement() -> None:
    d = load_scenario("sar-1")  # C1 must finish before H1 starts
    planner = ItagsPlanner()
    system = planner.plan(d)
    s = planner.complete(d, system.alloc(d), orders=[("H1", "C1")])
    assert not s.feasible
    assert s.causes == [PrecedenceViolation(before="C1", after="H1")]


def test_orders_that_close_a_cycle_name_it() -> None:
    d = load_scenario("sar-1")
    planner = ItagsPlanner()
    system = planner.plan(d)
    s = planner.complete(d, system.alloc(d), orders=[("H1", "D1"), ("D1", "C1")])
    assert not s.feasible
    kinds = {(r.before, r.after, tuple(r.cycle or ())) for r in s.causes
             if isinstance(r, PrecedenceViolation)}
    assert ("C1", "D1", ("C1", "H1", "D1")) in kinds


def test_an_order_that_fits_is_kept_in_the_foil_schedule() -> None:
    d = load_scenario("sar-1")
    planner = ItagsPlanner()
    system = planner.plan(d)
    first, second = "D2", "D1"
    s = planner.complete(d, system.alloc(d), orders=[(first, second)])
    assert s.feasible
    assert s.tasks[first].finish <= s.tasks[second].start + 1e-9
    assert s.makespan >= system.makespan - 1e-6  # S was already best for its allocation


@pytest.mark.parametrize("name", ["sar-1", "sar-4"])
def test_completing_the_system_allocation_gives_back_the_system_solution(name: str) -> None:
    d = load_scenario(name)
    planner = ItagsPlanner()
    system = planner.plan(d)
    again = planner.complete(d, system.alloc(d))
    assert again.to_json() == system.to_json()
