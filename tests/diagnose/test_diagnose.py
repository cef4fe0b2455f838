"""diagnose on sar-1 with injected errors: the change that restores the truth comes first."""

from __future__ import annotations

from typing import Any

import pytest
from diagnose_support import (
    D1_CAPACITY,
    FIRETRUCK_ARM,
    FIRETRUCK_SPEED,
    corrupted,
    diagnosed,
    expecting_the_true_plan,
    fresh_pipeline,
    plugins,
    sar1,
    system,
    true_plan,
)

from cemrs_core.app import Candidate, Diagnosis, diagnose
from cemrs_core.app.pipeline import Pipeline
from cemrs_core.model.rules import unmeetable
from cemrs_core.plugin import CemrsError, Domain, FoilError, Solution, parse_question, with_value


def first(d: Diagnosis) -> Candidate:
    assert d.best, "no change succeeds"
    return d.best[0]


def single(c: Candidate) -> tuple[str, float, float]:
    assert len(c.changes) == 1
    ch = c.changes[0]
    return ch.entry.path, ch.old, ch.new


def test_a_halved_speed_is_raised_back_first() -> None:
    d = diagnosed("speed")
    entry, old, new = single(first(d))
    # a round raise inside the range that makes the expected plan no longer than S: at most the true 7 m/s
    assert (entry, old) == (FIRETRUCK_SPEED.path, 3.5) and 3.5 < new <= 7.0
    best = first(d)
    assert best.feasible and best.foil_makespan is not None and best.system_makespan is not None
    assert best.foil_makespan <= best.system_makespan + 1e-6 and best.chosen is True  # the planner checked it
    # the range runs from the smallest successful raise (bisected to 1 %) up past the true value
    restored = [c for c in d.successes if len(c.changes) == 1 and c.changes[0].entry == FIRETRUCK_SPEED
                and c.changes[0].new > 3.5]
    assert any(c.changes[0].new == 7.0 for c in restored)
    assert best.span is not None and best.span.high is None and best.span.contains(7.0) and best.span.contains(new)
    assert best.span.low == min(c.changes[0].new for c in restored) and new == round(new, 1)
    assert not best.span.contains(best.span.low * 0.99)  # just below it the foil loses


def test_a_missing_trait_is_given_back_first() -> None:
    assert single(first(diagnosed("trait"))) == (FIRETRUCK_ARM.path, 0.0, 1.0)


def test_a_raised_requirement_is_lowered_to_what_the_fire_truck_carries_first() -> None:
    d = diagnosed("requirement")
    # lowered just enough for firetruck1 alone (1500); raising the fire truck's capacity to 4600
    # is as large a change and equivalent for the foil, and comes after the narrower entry
    assert single(first(d)) == (D1_CAPACITY.path, 4600.0, 1500.0)
    assert single(d.best[1]) == ("robot_types.firetruck.traits.capacity", 1500.0, 4600.0)
    assert d.best[1].foil_makespan == first(d).foil_makespan
    # the true value (a quarter) succeeds too, ranked by its larger size
    assert any(single(c) == (D1_CAPACITY.path, 4600.0, 1150.0) for c in d.successes if len(c.changes) == 1)


def test_two_errors_need_a_pair_and_the_pair_that_restores_both_comes_first() -> None:
    d = diagnosed("two")
    assert not any(c.success for c in d.candidates if len(c.changes) == 1)
    best = first(d)
    assert [(ch.entry.path, ch.new) for ch in best.changes] == [
        ("tasks.D1.requires.stretcher", 0.0), ("tasks.H1.requires.forklift", 0.0)]
    assert best.relative_difference is not None and best.relative_difference < 0


def test_a_correct_domain_and_a_worse_foil_find_nothing_and_say_so() -> None:
    d = diagnose(fresh_pipeline(), sar1(), true_plan(), [parse_question("D3: dumptruck1 => ambulance1", sar1())],
                 checks=0)
    assert not d.base.feasible and d.base.shortfalls == 2  # the ambulance lacks capacity and a forklift
    assert d.successes == [] and d.stats["singles"] > 40 and d.stats["pairs"] > 0
    text = plugins().renderer("en").render("diagnosis", **d.values(sar1()))
    assert text.startswith("No single change of D makes your plan feasible and no longer than the system's (")
    assert "Nor does any pair of them" in text


def test_an_infeasible_system_plan_gets_the_single_values_that_make_D_feasible() -> None:
    d = diagnosed("infeasible")
    assert d.mode == "feasibility" and not system("infeasible")[1].feasible
    found = {single(c)[0]: single(c)[2] for c in d.best}
    # the requirement lowered to the team's one stretcher, or a type given the two that are missing
    assert found == {"tasks.D1.requires.stretcher": 1.0, "robot_types.dumptruck.traits.stretcher": 2.0,
                     "robot_types.firetruck.traits.stretcher": 1.0, "robot_types.ambulance.traits.stretcher": 3.0}
    assert all(c.feasible and c.system_makespan and c.system_makespan > 0 for c in d.best)
    assert all(ch.entry.kind != "speed" for c in d.candidates for ch in c.changes)
    sizes = [c.size for c in d.best]
    assert sizes == sorted(sizes)
    # the planner is asked only about a D' whose every requirement some team can meet
    assert d.plans == sum(not unmeetable(_changed(c)) for c in d.candidates)


def _changed(c: Candidate) -> Domain:
    domain = corrupted("infeasible")
    for ch in c.changes:
        domain = with_value(domain, ch.entry, ch.new)
    return domain


def _comparable(d: Diagnosis) -> dict[str, Any]:
    return {**d.to_json(), "stats": {k: v for k, v in d.stats.items() if not k.endswith("_seconds")}}


def test_the_same_input_gives_the_same_diagnosis() -> None:
    work, s = system("speed")
    again = diagnose(fresh_pipeline(), corrupted("speed"), s, expecting_the_true_plan(s))
    assert _comparable(again) == _comparable(diagnosed("speed"))


class Counting:
    """The session's planner, counting the calls that reach it."""

    def __init__(self, inner: Any) -> None:
        self.inner, self.name, self.calls = inner, inner.name, 0

    def complete(self, *args: Any) -> Solution:
        self.calls += 1
        return self.inner.complete(*args)

    def plan(self, *args: Any) -> Solution:
        self.calls += 1
        return self.inner.plan(*args)


@pytest.mark.parametrize("budget", [2, 12])
def test_the_budget_counts_planner_calls_and_stops_the_search_there(budget: int) -> None:
    work, s = system("speed")
    counting = Counting(work.planner)
    d = diagnose(Pipeline(counting, None, "", None), corrupted("speed"), s,  # type: ignore[arg-type]
                 expecting_the_true_plan(s), budget=budget, checks=0)
    assert counting.calls == d.completes == budget and d.plans == 0 and d.exhausted
    assert d.to_json()["budget"] == {"limit": budget, "used": budget, "completes": budget, "plans": 0,
                                     "checks": 0, "exhausted": True}


def test_a_budget_too_small_to_compare_the_foil_with_S_is_an_error() -> None:
    work, s = system("speed")
    with pytest.raises(CemrsError, match="budget of 1 planner calls cannot even compare"):
        diagnose(work, corrupted("speed"), s, expecting_the_true_plan(s), budget=1)


def test_a_whole_search_stays_within_the_default_budget_and_counts_every_call() -> None:
    d = diagnosed("speed")
    assert not d.exhausted and 0 < d.completes < d.budget and 0 < d.plans <= d.checks
    assert d.completes + d.plans <= d.budget and d.plans == sum(c.chosen is not None for c in d.candidates)
    assert d.stats["bisection_steps"] > 0 and d.stats["singles"] > 40


def test_the_planner_is_asked_about_the_best_success_only() -> None:
    work, s = system("trait")
    counting = Counting(work.planner)
    d = diagnose(Pipeline(counting, None, "", None), corrupted("trait"), s,  # type: ignore[arg-type]
                 expecting_the_true_plan(s), checks=1)
    assert d.plans == 1 and counting.calls == d.completes + 1
    assert first(d).chosen is True  # with the arm back, the planner plans what the operator expects
    assert all(c.chosen is None for c in d.candidates[1:])


def test_without_a_foil_or_with_one_that_asks_nothing_new_it_is_an_error() -> None:
    with pytest.raises(FoilError, match="give the foil"):
        diagnose(fresh_pipeline(), sar1(), true_plan(), [])
    holder = true_plan().allocation["D1"][0]
    with pytest.raises(FoilError, match="asks nothing new"):
        diagnose(fresh_pipeline(), sar1(), true_plan(), [parse_question(f"{holder} -> D1", sar1())])
