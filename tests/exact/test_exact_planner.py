"""The exact planner as a user sees it: never worse than its hint, an honest gap, foils kept,
the same plan for the same seed, a note instead of a hint when itags is missing, and a
time limit that holds for the whole call. It is made as cemrs makes it, by the plugin
manager (which hands it the hint planner), unless a test says otherwise."""

from __future__ import annotations

import json

import pytest

from cemrs_core.app import Plugins
from cemrs_core.plugin import Allocation, OptionError, TraitDeficit
from cemrs_core.scenarios.generate import sar_problem
from cemrs_core.scenarios.loader import load_scenario
from cemrs_core.testing import check_solution
from cemrs_exact.options import ExactOptions
from cemrs_exact.planner import ExactPlanner

PLUGINS = Plugins.load()


def exact(seed: int = 0, **options: object) -> ExactPlanner:
    made = PLUGINS.planner("exact", {k: str(v) for k, v in options.items()}, seed)
    assert isinstance(made, ExactPlanner)
    return made


def test_on_sar_1_it_proves_its_plan_optimal_and_no_worse_than_itags() -> None:
    d = load_scenario("sar-1")
    s = exact().plan(d)
    assert s.feasible and check_solution(d, s) == []
    itags = PLUGINS.planner("itags").plan(d)
    assert s.makespan is not None and itags.makespan is not None
    assert s.makespan <= itags.makespan + 1e-6
    assert s.stats["hint"] == "itags" and s.stats["optimal"] is True
    assert s.stats["lower_bound"] <= s.makespan
    assert 0 <= s.stats["gap"] < 1e-3  # 0 but for the model's rounding of times to 0.01 s


def test_its_incumbents_over_time_start_with_the_hint_and_end_with_the_bound(capsys: pytest.CaptureFixture[str]
                                                                            ) -> None:
    s = exact(hint="itags").plan(sar_problem(6, 12, 0))
    trace = s.stats["incumbent_seconds"]
    assert trace[0][1] == s.stats["hint_makespan"] and len(trace) >= 2
    times, makespans = [t for t, _ in trace], [m for _, m in trace]
    assert times == sorted(times) and times[-1] <= s.stats["plan_seconds"]
    assert makespans[1:] == sorted(makespans[1:], reverse=True)  # CP-SAT reports each better plan
    assert min(makespans) >= s.stats["lower_bound"] - 1e-6 and s.makespan <= makespans[0] + 1e-6
    from cemrs_core.cli.main import main

    main(["plan", "sar-1", "--planner", "exact", "--format", "json", "--no-timings"])
    assert "incumbent_seconds" not in json.loads(capsys.readouterr().out)["stats"]  # a timing


def test_alone_within_a_small_effort_the_gap_is_what_the_bound_leaves() -> None:
    d = load_scenario("sar-4")
    s = ExactPlanner(ExactOptions(hint="", deterministic_time=0.05)).plan(d)
    assert s.feasible and check_solution(d, s) == []
    assert s.stats["hint"] == "none"
    assert s.makespan is not None
    assert s.stats["gap"] == pytest.approx(1 - s.stats["lower_bound"] / s.makespan)
    assert 0 <= s.stats["gap"] < 1


def test_without_itags_it_starts_alone_and_says_so(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("CEMRS_DISABLE_PLUGINS", "itags")
    d = load_scenario("sar-2")
    s = Plugins.load().planner("exact").plan(d)
    assert s.feasible and check_solution(d, s) == []
    assert s.stats["hint"].startswith("none (unknown planner 'itags'; installed: ")


def test_made_without_the_plugin_manager_it_starts_alone_and_says_so() -> None:
    d = load_scenario("sar-1")
    s = ExactPlanner().plan(d)
    assert s.feasible and check_solution(d, s) == []
    assert s.stats["hint"] == "none (no planner to ask: exact was not made by the plugin manager)"
    assert "hint_makespan" not in s.stats


def test_a_hint_of_itself_is_refused() -> None:
    with pytest.raises(OptionError, match="hint"):
        ExactPlanner(ExactOptions(hint="exact")).plan(load_scenario("sar-1"))


def test_complete_keeps_the_allocation_and_an_asked_order() -> None:
    d = load_scenario("sar-3")
    planner = exact()
    s = planner.plan(d)
    first, second = "D2", "D1"
    foil = planner.complete(d, s.alloc(d), [(first, second)])
    assert foil.feasible and check_solution(d, foil, [(first, second)]) == []
    assert foil.alloc(d) == s.alloc(d)
    assert foil.tasks[first].finish <= foil.tasks[second].start + 1e-9
    assert foil.makespan is not None and s.makespan is not None and foil.makespan >= s.makespan - 1e-6


def test_a_foil_team_that_cannot_cover_its_task_is_a_trait_deficit() -> None:
    d = load_scenario("sar-1")
    s = exact().plan(d)
    weak = Allocation({**s.allocation, "D1": ["ambulance1"]}, d)
    foil = exact().complete(d, weak)
    assert not foil.feasible
    assert any(isinstance(c, TraitDeficit) and c.task == "D1" for c in foil.causes)


def test_the_same_seed_and_a_deterministic_budget_give_the_same_plan() -> None:
    d = load_scenario("sar-6")
    a, b = (exact(3, time_limit=600, deterministic_time=0.2).plan(d) for _ in range(2))
    assert json.dumps(a.to_json()) == json.dumps(b.to_json())


def test_time_limit_bounds_the_paths_of_a_huge_map_too() -> None:
    # 437 obstacles (1,748 corners), as ITAGS's test: their visibility graph alone takes
    # minutes on two cores. The limit holds for the whole call, and the cause names it.
    domain = sar_problem(50, 100, 11)
    planner = exact(time_limit=1.0)
    s = planner.plan(domain)
    assert not s.feasible and [c.model_dump() for c in s.causes] == [
        {"kind": "search_limit", "what": "time", "limit": 1.0}]
    assert s.stats["search_limit"] == "time" and s.stats["plan_seconds"] < 1.0 + 5  # near the limit
    everyone = Allocation({t.name: [r.name for r in domain.robots] for t in domain.tasks}, domain)
    again = planner.complete(domain, everyone)  # a foil's completion: the same limit, A' kept
    assert again.causes == s.causes and again.alloc(domain) == everyone
    assert again.stats["plan_seconds"] < 1.0 + 5


def test_no_plan_from_the_solver_alone_is_an_answer_naming_the_limit_not_a_made_up_plan() -> None:
    # it used to plan every robot on every task: feasible, ten times too long, unmarked
    d = sar_problem(10, 20, 0)
    s = ExactPlanner(ExactOptions(hint="", deterministic_time=0.01, time_limit=600)).plan(d)
    assert not s.feasible and s.makespan is None
    assert [c.model_dump() for c in s.causes] == [{"kind": "search_limit", "what": "deterministic_time", "limit": 0.01}]
    assert s.stats["search_limit"] == "deterministic_time" and "time_limit_reached" not in s.stats


def test_a_plan_the_wall_clock_cut_says_so_and_a_proven_one_does_not() -> None:
    cut = exact(time_limit=4, deterministic_time=1000).plan(sar_problem(10, 20, 0))
    assert cut.feasible and check_solution(sar_problem(10, 20, 0), cut) == []
    assert cut.stats["time_limit_reached"] is True and cut.stats["optimal"] is False
    proven = exact().plan(load_scenario("sar-1"))
    assert proven.stats["optimal"] is True and "time_limit_reached" not in proven.stats


def test_the_options_have_upper_limits() -> None:
    assert ExactOptions.model_validate({"time_limit": "86400", "resolution": "1e-6"}).time_limit == 86400
    for key, value in [("time_limit", "86401"), ("resolution", "1e-300"), ("complete_time_limit", "3601")]:
        with pytest.raises(OptionError, match=key):
            PLUGINS.planner("exact", {key: value})
