"""The exact scheduler against brute force over every robot's task order."""

from __future__ import annotations

import itertools
import math
import random

import pytest
from itags_support import domain, tables_of

from cemrs_core.scenarios.generate import sar_problem
from cemrs_core.testing import check_solution
from cemrs_itags.options import ItagsOptions
from cemrs_itags.planner import ItagsPlanner
from cemrs_itags.scheduling.scheduler import schedule
from cemrs_itags.scheduling.timing import forward_pass


def _random_case(seed: int):  # type: ignore[no-untyped-def]
    rng = random.Random(seed)
    robots = [(f"r{i}", rng.choice(["slow", "fast"]), (rng.randint(0, 100), rng.randint(0, 100)))
              for i in range(3)]
    tasks = []
    for m in range(5):
        origin = (rng.randint(0, 100), rng.randint(0, 100))
        dest = origin if rng.random() < 0.5 else (rng.randint(0, 100), rng.randint(0, 100))
        tasks.append({"name": f"T{m}", "origin": origin, "destination": dest,
                      "duration": rng.randint(0, 30)})
    precedence = [("T0", "T3")] if seed % 2 else [("T1", "T2"), ("T2", "T4")]
    d = domain(robots=robots, tasks=tasks, precedence=precedence)
    coalitions = [tuple(sorted(rng.sample(range(3), rng.choice([1, 1, 2])))) for _ in range(5)]
    return d, coalitions


def _brute_force(tables, coalitions, precedence) -> float:  # type: ignore[no-untyped-def]
    mine = [[m for m, c in enumerate(coalitions) if n in c] for n in range(tables.n_robots)]
    best = math.inf
    for routes in itertools.product(*(itertools.permutations(t) for t in mine)):
        s = forward_pass(tables, coalitions, [list(r) for r in routes], precedence)
        if s is not None:
            best = min(best, s.makespan)
    return best


@pytest.mark.parametrize("seed", range(8))
def test_cp_sat_finds_the_best_orders(seed: int) -> None:
    d, coalitions = _random_case(seed)
    tables = tables_of(d)
    exact = schedule(tables, coalitions, tables.precedence, ItagsOptions(), 0)
    assert exact.optimal and exact.schedule is not None
    assert exact.schedule.makespan == pytest.approx(_brute_force(tables, coalitions, tables.precedence),
                                                    abs=0.01)


def test_required_orders_are_kept_and_a_cycle_has_no_schedule() -> None:
    d, coalitions = _random_case(3)
    tables = tables_of(d)
    extra = [*tables.precedence, (4, 1)]
    exact = schedule(tables, coalitions, extra, ItagsOptions(), 0)
    assert exact.schedule is not None
    assert exact.schedule.finish[4] <= exact.schedule.start[1] + 1e-9
    assert exact.schedule.makespan == pytest.approx(_brute_force(tables, coalitions, extra), abs=0.01)
    cyclic = [(0, 1), (1, 0)]
    assert schedule(tables, coalitions, cyclic, ItagsOptions(), 0).schedule is None


def test_a_scheduler_stopped_by_its_effort_bound_reports_the_gap() -> None:
    d = sar_problem(10, 20, seed=1)
    s = ItagsPlanner(ItagsOptions(scheduler_time_limit=1e-6)).plan(d)
    assert s.feasible and check_solution(d, s) == []
    assert s.stats["schedule_optimal"] is False and 0 < s.stats["schedule_gap"] < 1
    full = ItagsPlanner().plan(d)
    assert full.stats["schedule_optimal"] is True and "schedule_gap" not in full.stats
    assert full.makespan <= s.makespan + 1e-6
