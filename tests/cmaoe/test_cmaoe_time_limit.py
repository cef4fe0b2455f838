"""CMAoE's time_limit bounds the whole answer: out of time before P's direct application is
completed, a refusal naming the limit; during the search, a bounded answer as at
max_schedules; the option is range-checked like the others."""

from __future__ import annotations

import time

import pytest
from cmaoe_support import explain_context, real_planner
from conftest import SlowPlanner

from cemrs_cmaoe.explainer import CmaoeExplainer
from cemrs_cmaoe.options import CmaoeOptions
from cemrs_core.app import pipeline
from cemrs_core.base.errors import CemrsError
from cemrs_core.model.explanation import Explanation
from cemrs_core.model.questions import Why
from cemrs_core.scenarios.loader import load_scenario

LIMIT = 1.5  # s; a slow call sleeps longer than this, a quick one (sar-1) takes milliseconds
PLANNER = real_planner()




def answer(quick: int) -> Explanation:
    domain = load_scenario("sar-1")
    system = PLANNER.plan(domain)
    assert system.allocation["D3"] == ["dumptruck1"]  # the direct application leaves D3 uncovered
    context = explain_context(SlowPlanner(PLANNER, quick, LIMIT + 0.3))
    return pipeline.explain(domain, system, [Why(robot="dumptruck1", task="D3")],
                            CmaoeExplainer(CmaoeOptions(time_limit=LIMIT)), "cmaoe", context)


def test_out_of_time_before_the_direct_application_is_a_refusal_naming_the_limit() -> None:
    start = time.perf_counter()
    with pytest.raises(CemrsError, match=r"cmaoe stopped at its time limit \(time_limit=1.5 s\) before the planner "
                                         "completed the direct application of P"):
        answer(quick=0)
    assert time.perf_counter() - start < LIMIT + 5


def test_out_of_time_in_the_search_is_a_bounded_answer() -> None:
    e = answer(quick=1)  # the direct application, then a slow repair
    assert e.text == ("CMAoE found no feasible plan that answers this question before its search stopped "
                      "(time_limit=1.5 s reached), so it has nothing to compare with the system's plan.")
    assert e.stats["search"] == "bounded" and e.stats["bound_reason"] == "time_limit=1.5 s reached"
    assert e.details["proven_minimal"] is False and e.stats["candidates_scheduled"] == 2


@pytest.mark.parametrize("value", ["0", "86401", "nan"])
def test_the_option_is_range_checked(cli, value: str) -> None:
    bad = cli("--explainer", "cmaoe", "--explainer-opt", f"time_limit={value}", "explain", "sar-1",
              "--foil", "firetruck1 -> D3")
    assert bad.returncode == 2 and "time_limit" in bad.stderr and len(bad.stderr.strip().splitlines()) == 1


def test_a_refusal_is_one_line_and_exit_status_2_from_the_command_line(cli) -> None:
    # 1 ms: less than any completion takes, so not even the direct application is in time
    out = cli("--explainer", "cmaoe", "--explainer-opt", "time_limit=0.001", "explain", "sar-1",
              "--foil", "dumptruck1 -/-> D3")
    assert out.returncode == 2 and out.stdout == ""
    assert out.stderr.strip() == ("cemrs: error: cmaoe stopped at its time limit (time_limit=0.001 s) before the "
                                  "planner completed the direct application of P")
