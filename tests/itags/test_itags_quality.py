"""Plan quality: the default plan behind NSQ, and the opt-in search past the first goal."""

from __future__ import annotations

import pytest
from itags_support import tables_of

from cemrs_core.scenarios.generate import sar_problem
from cemrs_core.scenarios.loader import load_scenario
from cemrs_core.testing import check_solution
from cemrs_itags.options import ItagsOptions
from cemrs_itags.planner import ItagsPlanner
from cemrs_itags.scheduling.reference import optimum
from cemrs_itags.search.best_first import AllocationSearch
from cemrs_itags.search.fill import Filler

PLAIN = ItagsOptions(goal_nodes=0, improve_seconds=0)  # the paper's ITAGS: the first goal, as it is


def test_plain_itags_stops_at_the_first_goal() -> None:
    assert ItagsOptions().goal_nodes == 50  # the default searches on past the first goal
    assert (ItagsOptions().w_apr, ItagsOptions().w_nsq) == (0.5, 0.5)
    d = load_scenario("sar-5")
    plain = ItagsPlanner(PLAIN).plan(d)
    # TETAQ's APR counts raw capacity, so the greedy search sends the dump truck to the
    # camp; the first goal popped is returned as it is.
    assert plain.allocation["C1"] == ["dumptruck1", "firetruck1"]


@pytest.mark.parametrize("name", ["sar-2", "sar-5"])
def test_searching_past_the_first_goal_finds_the_shorter_plan(name: str) -> None:
    d = load_scenario(name)
    plain = ItagsPlanner(PLAIN).plan(d)
    better = ItagsPlanner(ItagsOptions(improve_seconds=0)).plan(d)  # goal_nodes=50, the search alone
    assert better.feasible and check_solution(d, better) == []
    assert plain.makespan is not None and better.makespan is not None
    assert better.makespan < plain.makespan
    tables = tables_of(d)
    best = optimum(tables, ItagsOptions(), 20.0)
    assert best.optimal and best.schedule is not None
    assert better.makespan <= best.schedule.makespan * 1.05
    assert better.stats["nodes_expanded"] > plain.stats["nodes_expanded"]


def test_the_solver_default_plan_is_never_worse_than_local_search_alone() -> None:
    for d in (load_scenario("sar-3"), sar_problem(4, 7, 6), sar_problem(6, 12, 1)):
        tables = tables_of(d)
        search = AllocationSearch(tables, ItagsOptions())
        local = Filler(tables, search.coverage, search.prec, 20)
        solved = search.filler
        assert all(solved.default) and all(local.default)
        a, b = solved.evaluate(solved.default), local.evaluate(local.default)
        assert a is not None and b is not None and a <= b
        if d.name.startswith("sar-3"):  # local search is stuck 12% above the optimum there
            assert a[0] < b[0] * 0.95


@pytest.mark.parametrize("seed", [0, 3, 6])
def test_the_lean_solver_proves_the_same_optimum_as_the_full_one(seed: int) -> None:
    # the default plan's CP-SAT runs without presolve and LP (5-9x faster on small models):
    # it must still prove the optimum, and the same one
    tables = tables_of(sar_problem(4, 7, seed))
    full = optimum(tables, ItagsOptions(), 20.0)
    lean = optimum(tables, ItagsOptions(), 20.0, lean=True)
    assert full.optimal and lean.optimal and full.schedule is not None and lean.schedule is not None
    assert lean.schedule.makespan == pytest.approx(full.schedule.makespan, abs=ItagsOptions().scheduler_resolution)
    search = AllocationSearch(tables, ItagsOptions())
    assert search.filler.optimum == pytest.approx(full.schedule.makespan, abs=ItagsOptions().scheduler_resolution)
