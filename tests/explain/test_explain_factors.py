"""Solution comparison (F_A, F_sigma) and the threshold filter, on hand-made solutions."""

from __future__ import annotations

import math

import pytest

from cemrs_core.model.explanation import Factor
from cemrs_core.model.solution import RobotPlan, Solution, TaskPlan
from cemrs_core.scenarios.loader import load_scenario
from cemrs_explain.comparator import CemrsComparator
from cemrs_explain.threshold import ThresholdFilter

DOMAIN = load_scenario("sar-1")


def solution(allocation: dict[str, list[str]], durations: dict[str, float],
             routes: dict[str, list[str]]) -> Solution:
    """A sequential schedule in route order (enough for comparing values)."""
    finish: dict[str, float] = {}
    tasks = {}
    clock = 0.0
    for name in [t.name for t in DOMAIN.tasks]:
        tasks[name] = TaskPlan(start=clock, finish=clock + durations[name], duration=durations[name],
                               path=[(0.0, 0.0)], length=0.0)
        clock += durations[name]
        finish[name] = clock
    robots = {r: RobotPlan(route=route, makespan=max((finish[t] for t in route), default=0.0), legs=[])
              for r, route in routes.items()}
    return Solution(feasible=True, makespan=clock, allocation=allocation, tasks=tasks, robots=robots)


ALLOC = {"D1": ["firetruck1"], "D2": ["firetruck2"], "D3": ["dumptruck1"], "H1": ["ambulance1"],
         "H2": ["ambulance1"], "C1": ["ambulance1"], "B1": ["firetruck1"]}
DUR = {"D1": 600.0, "D2": 500.0, "D3": 900.0, "H1": 300.0, "H2": 300.0, "C1": 1000.0, "B1": 480.0}
ROUTES = {"dumptruck1": ["D3"], "firetruck1": ["D1", "B1"], "firetruck2": ["D2"],
          "ambulance1": ["C1", "H1", "H2"]}


def by(factors: list[Factor], kind: str, subject: str | None = None) -> Factor:
    return next(f for f in factors if f.kind == kind and f.subject == subject)


def test_allocation_factors_name_each_changed_task_with_both_coalitions() -> None:
    system = solution(ALLOC, DUR, ROUTES)
    foil_alloc = {**ALLOC, "D1": ["dumptruck1", "firetruck1"], "B1": ["ambulance1"]}
    routes = {**ROUTES, "dumptruck1": ["D1", "D3"], "firetruck1": ["D1"], "ambulance1": ["C1", "H1", "H2", "B1"]}
    foil = solution(foil_alloc, DUR, routes)
    factors = CemrsComparator().compare(DOMAIN, system, foil)
    alloc = [f for f in factors if f.kind == "allocation"]
    assert [(f.subject, f.system, f.foil) for f in alloc] == [
        ("D1", ["firetruck1"], ["dumptruck1", "firetruck1"]),
        ("B1", ["firetruck1"], ["ambulance1"]),
    ]
    assert all(f.change is None and not f.critical for f in alloc)


def test_schedule_factors_cover_makespan_every_task_and_every_robot() -> None:
    system = solution(ALLOC, DUR, ROUTES)
    foil = solution(ALLOC, {**DUR, "D1": 1524.0}, ROUTES)
    factors = CemrsComparator().compare(DOMAIN, system, foil)
    assert [f.subject for f in factors if f.kind == "task_time"] == [t.name for t in DOMAIN.tasks]
    assert [f.subject for f in factors if f.kind == "robot_makespan"] == [r.name for r in DOMAIN.robots]
    d1 = by(factors, "task_time", "D1")
    assert (d1.system, d1.foil) == (600.0, 1524.0)
    assert d1.change == pytest.approx(1.54)
    assert by(factors, "task_time", "D2").change == 0.0
    span = by(factors, "makespan")
    assert span.system == system.makespan and span.foil == foil.makespan
    assert span.change == pytest.approx((foil.makespan - system.makespan) / system.makespan)


def test_idle_and_busy_robots_are_minus_one_and_infinite() -> None:
    system = solution(ALLOC, DUR, {**ROUTES, "firetruck2": []})
    foil = solution(ALLOC, DUR, {**ROUTES, "firetruck2": ["D2"], "dumptruck1": []})
    factors = CemrsComparator().compare(DOMAIN, system, foil)
    busy, idle = by(factors, "robot_makespan", "firetruck2"), by(factors, "robot_makespan", "dumptruck1")
    assert busy.system == 0.0 and busy.foil > 0 and math.isinf(busy.change or 0.0)
    assert busy.to_json()["change"] is None and busy.to_json()["infinite"] is True
    assert idle.foil == 0.0 and idle.change == -1.0


@pytest.mark.parametrize(("change", "critical"), [(0.0999, False), (0.1, False), (0.1001, True),
                                                  (-0.1001, True), (-0.0999, False)])
def test_threshold_is_strict_on_the_absolute_change(change: float, critical: bool) -> None:
    f = Factor(kind="task_time", subject="D1", system=1000.0, foil=1000.0 * (1 + change), change=change)
    (out,) = ThresholdFilter().select([f], 0.1)
    assert out.critical is critical
    assert f.critical is False  # the input is not modified


def test_every_allocation_factor_and_every_infinite_change_is_critical() -> None:
    alloc = Factor(kind="allocation", subject="D1", system=["a"], foil=["b"], change=None)
    busy = Factor(kind="robot_makespan", subject="r", system=0.0, foil=5.0, change=math.inf)
    out = ThresholdFilter().select([alloc, busy], 1e6)
    assert [f.critical for f in out] == [True, True]


def test_threshold_must_be_a_number_at_least_zero() -> None:
    with pytest.raises(ValueError, match="threshold"):
        ThresholdFilter().select([], -0.1)
