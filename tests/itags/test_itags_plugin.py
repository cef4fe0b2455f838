"""The plugin as the CLI sees it, its options, and the contract checks of cemrs_core.testing."""

from __future__ import annotations

import itertools
import math
from pathlib import Path

import pytest
from itags_support import tables_of
from pydantic import ValidationError

from cemrs_core.model.rules import unmeetable
from cemrs_core.plugin import Allocation, PlannerSpec
from cemrs_core.scenarios.generate import sar_problem
from cemrs_core.scenarios.loader import load_scenario
from cemrs_core.testing import assert_planner, check_planner, check_solution
from cemrs_itags import plugin
from cemrs_itags.options import ItagsOptions
from cemrs_itags.planner import ItagsPlanner
from cemrs_itags.scheduling.reference import optimum


def test_the_plugin_registers_planner_itags_with_its_options() -> None:
    [spec] = plugin.cemrs_planners()
    assert isinstance(spec, PlannerSpec) and spec.name == "itags" and spec.options_model() is ItagsOptions
    planner = spec.factory(ItagsOptions(), 7)
    assert isinstance(planner, ItagsPlanner) and planner.seed == 7


def test_options_read_strings_and_refuse_unknown_keys() -> None:
    opts = ItagsOptions.model_validate({"w_apr": "0.7", "node_budget": "50", "time_limit": "2.5"})
    assert (opts.w_apr, opts.w_nsq, opts.node_budget, opts.time_limit) == (0.7, 0.5, 50, 2.5)
    with pytest.raises(ValidationError):
        ItagsOptions.model_validate({"w_aprr": "1"})
    with pytest.raises(ValidationError):
        ItagsOptions.model_validate({"node_budget": "0"})


@pytest.mark.parametrize("name", [f"sar-{i}" for i in range(1, 7)])
def test_every_built_in_scenario_keeps_the_contract(name: str) -> None:
    assert_planner(ItagsPlanner(), load_scenario(name))


def test_generated_problems_keep_the_contract() -> None:
    assert check_planner(ItagsPlanner(), sar_problem(6, 12, seed=4)) == []


def test_check_solution_catches_a_broken_schedule() -> None:
    d = load_scenario("sar-1")
    s = ItagsPlanner().plan(d)
    task = next(iter(s.tasks))
    late = s.model_copy(update={"tasks": {**s.tasks, task: s.tasks[task].model_copy(
        update={"start": s.tasks[task].start + 5})}})
    assert any(task in p for p in check_solution(d, late))
    robot = next(r for r, p in s.robots.items() if p.legs)
    legs = s.robots[robot].legs
    short = legs[0].model_copy(update={"length": legs[0].length / 2})
    bad = s.model_copy(update={"robots": {**s.robots, robot: s.robots[robot].model_copy(
        update={"legs": [short, *legs[1:]]})}})
    assert check_solution(d, bad)


def test_a_node_budget_of_one_still_returns_a_covering_plan() -> None:
    d = load_scenario("sar-2")
    s = ItagsPlanner(ItagsOptions(node_budget=1)).plan(d)
    assert s.feasible and s.stats["search_limit"] == "nodes" and check_solution(d, s) == []


def test_the_reference_optimum_matches_brute_force_over_allocations() -> None:
    d = sar_problem(3, 3, seed=1)
    tables = tables_of(d)
    ref = optimum(tables, ItagsOptions(), 30.0)
    assert ref.optimal and ref.schedule is not None
    planner = ItagsPlanner()
    names = [r.name for r in d.robots]
    best = math.inf
    subsets = [c for k in (1, 2, 3) for c in itertools.combinations(names, k)]
    for choice in itertools.product(subsets, repeat=len(d.tasks)):
        s = planner.complete(d, Allocation(dict(zip([t.name for t in d.tasks], choice, strict=True)), d))
        if s.feasible and s.makespan is not None:
            best = min(best, s.makespan)
    assert ref.schedule.makespan == pytest.approx(best, rel=1e-4)
    assert planner.plan(d).makespan >= best - 1e-6


def test_generated_problems_are_deterministic_coverable_and_in_free_space() -> None:
    d = sar_problem(10, 20, seed=7)
    assert d == sar_problem(10, 20, seed=7) and d != sar_problem(10, 20, seed=8)
    assert (len(d.robots), len(d.tasks)) == (10, 20) and d.map.obstacles
    assert unmeetable(d) == []
    kinds = {t.kind for t in d.tasks}
    assert {"large_debris", "small_debris", "setup_camp", "rescue_human", "defuse_bomb"} <= kinds
    rescues = {t.name for t in d.tasks if t.kind == "rescue_human"}
    assert rescues == {b for a, b in d.precedence}
    with pytest.raises(ValueError):
        sar_problem(2, 5, seed=0)


def test_every_option_is_in_the_documented_table() -> None:
    page = (Path(__file__).parents[2] / "docs" / "planner-itags.md").read_text(encoding="utf-8")
    table = page.split("## Options", 1)[1].split("\n## ", 1)[0]
    missing = [k for k in ItagsOptions.model_fields if f"| `{k}` |" not in table]
    assert not missing, f"docs/planner-itags.md#options lacks {missing}"


def test_time_limit_bounds_the_paths_of_a_huge_map_too() -> None:
    # 437 obstacles (1,748 corners): their visibility graph alone takes minutes on two cores.
    # The limit must hold for the whole call, and say which limit stopped it.
    domain = sar_problem(50, 100, 11)
    planner = ItagsPlanner(ItagsOptions(time_limit=1.0), seed=0)
    s = planner.plan(domain)
    assert not s.feasible and [c.model_dump() for c in s.causes] == [
        {"kind": "search_limit", "what": "time", "limit": 1.0}]
    assert s.stats["plan_seconds"] < 1.0 + 10  # stopped near the limit, not minutes later
    again = planner.complete(domain, Allocation({t.name: [] for t in domain.tasks}, domain))
    assert again.causes == s.causes  # nothing half-built was kept: the next call stops the same way


def test_time_limit_bounds_the_search_and_the_schedules_with_the_best_plan_so_far() -> None:
    # 20 robots x 40 tasks: the greedy completion after the search stopped once took another
    # 4 s (8.3 s for time_limit=3). The whole default plan now takes about 3 s on an idle
    # machine, so a limit of 3 s was not always reached (and under load it was overrun):
    # a 1 s limit stops the allocation search itself, whatever the load
    domain = sar_problem(20, 40, 0)
    s = ItagsPlanner(ItagsOptions(time_limit=1.0), seed=0).plan(domain)
    assert s.feasible and s.stats["search_limit"] == "time" and s.stats["time_limit_reached"]
    assert check_solution(domain, s) == []
    assert s.stats["plan_seconds"] < 1.0 + 2  # the last exact schedule is capped by the time left too
    unhurried = ItagsPlanner(seed=0).plan(sar_problem(4, 7, 0))
    assert "time_limit_reached" not in unhurried.stats  # within the limit the plan is the deterministic one


def test_an_entry_that_touches_no_task_of_a_tie_does_not_swap_its_robots() -> None:
    # sar-2 with D3 needing 1050 instead of 4200 used to end with the two fire trucks traded
    # between two other tasks at the very same makespan; the canonical last step gives both
    # domains one plan (search/canonical.py)
    from cemrs_core.plugin import parse_entry, plan_shape, with_value

    true = load_scenario("sar-2")
    wrong = with_value(true, parse_entry("tasks.D3.requires.capacity", true), 1050.0)
    planner = ItagsPlanner(seed=0)
    assert plan_shape(planner.plan(wrong)) == plan_shape(planner.plan(true))
