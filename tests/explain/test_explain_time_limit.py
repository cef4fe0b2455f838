"""The explainer's time limit bounds the whole answer: out of time before S' is a refusal
naming the limit; during the nearest plan's search, the best found so far, said so."""

from __future__ import annotations

import json
import time

import pytest
from conftest import SlowPlanner
from explain_support import PLANNER, context, plan, scenario

from cemrs_core.app import pipeline
from cemrs_core.base.errors import CemrsError
from cemrs_core.model.explanation import Explanation
from cemrs_core.model.questions import parse_question
from cemrs_core.plugin.protocols import ExplainContext
from cemrs_explain.explainer import CemrsExplainer
from cemrs_explain.timelimit import TIME_LIMIT

LIMIT = 1.5  # s; a slow call sleeps longer than this, a quick one (sar-1) takes milliseconds




def slow_context(quick: int) -> ExplainContext:
    real = context()
    return ExplainContext(planner=SlowPlanner(PLANNER, quick, LIMIT + 0.3), planner_name="slow",
                          comparator=real.comparator, filter=real.filter, renderer=real.renderer,
                          threshold=real.threshold)


def answer(foil: str, quick: int, limit: float = LIMIT) -> Explanation:
    domain = scenario("sar-1")
    return pipeline.explain(domain, plan(domain), [parse_question(foil, domain)], CemrsExplainer(time_limit=limit),
                            "cemrs", slow_context(quick))


def test_out_of_time_before_the_foil_is_completed_is_a_refusal_naming_the_limit() -> None:
    start = time.perf_counter()
    with pytest.raises(CemrsError, match=r"at its time limit \(time_limit=1.5 s\) before the planner completed"):
        answer("D3: dumptruck1 => ambulance1", quick=0)
    assert time.perf_counter() - start < LIMIT + 5


def test_out_of_time_in_the_nearest_search_keeps_the_answer_and_says_why_it_has_no_nearest_plan() -> None:
    e = answer("D3: dumptruck1 => ambulance1", quick=1)  # S' is infeasible; the nearest search is slow
    assert not e.feasible and e.causes  # the answer to the question itself is whole
    near = e.details["nearest"]
    assert not near["found"] and not near["exact"]
    assert near["reason"] == "the search stopped at its time limit (time_limit=1.5 s) before it found one"
    assert ("The search for the nearest feasible plan that keeps your questions stopped at its time "
            "limit (time_limit=1.5 s) before it found one.") in e.text


def test_out_of_time_after_a_feasible_candidate_answers_with_the_closest_found() -> None:
    e = answer("why is ambulance1 assigned to B1", quick=2)  # two candidates; the first is feasible
    near = e.details["nearest"]
    assert near["found"] and not near["exact"]
    assert near["reason"] == ("the search stopped at its time limit (time_limit=1.5 s) before it could prove "
                              "this plan the nearest")
    assert "(the closest found before the search stopped at its time limit (time_limit=1.5 s))" in e.text


def test_within_the_limit_the_answer_is_the_same_as_with_no_limit_to_speak_of() -> None:
    domain = scenario("sar-1")
    s = plan(domain)
    for foil in ["D3: dumptruck1 => ambulance1", "firetruck1 -> H1", "C1 < H1"]:
        q = [parse_question(foil, domain)]
        a, b = (pipeline.explain(domain, s, q, CemrsExplainer(time_limit=t), "cemrs", context())
                for t in (TIME_LIMIT, 86_400))
        a.stats.clear()
        b.stats.clear()
        assert json.dumps(a.model_dump(mode="json")) == json.dumps(b.model_dump(mode="json"))


@pytest.mark.parametrize("value", ["0", "-1", "nan", "86401"])
def test_the_command_line_option_is_range_checked(value: str) -> None:
    from conftest import run_cli

    bad = run_cli("--explainer-opt", f"time_limit={value}", "explain", "sar-1", "--foil", "firetruck1 -> D3")
    assert bad.returncode == 2 and "time_limit" in bad.stderr and len(bad.stderr.strip().splitlines()) == 1


def test_a_time_limit_too_short_for_s_prime_is_one_line_from_the_command_line() -> None:
    from conftest import run_cli

    out = run_cli("--explainer-opt", "time_limit=0.001", "explain", "sar-1", "--foil", "dumptruck1 -/-> D3")
    assert out.returncode == 2 and out.stdout == ""
    line = out.stderr.strip()
    assert line.startswith("cemrs: error: cemrs stopped at its time limit (time_limit=0.001 s)") and "\n" not in line
