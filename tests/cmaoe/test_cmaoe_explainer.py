"""CMAoE through the pipeline: the Explanation, and its table against the two solutions."""

from __future__ import annotations

import re

import pytest
from cmaoe_support import explain_context, real_planner, uncovering_instead

from cemrs_cmaoe.explainer import CmaoeExplainer
from cemrs_cmaoe.options import CmaoeOptions
from cemrs_core.app import pipeline
from cemrs_core.base.errors import CemrsError
from cemrs_core.model.questions import Order, Why, WhyNot
from cemrs_core.model.solution import Solution
from cemrs_core.scenarios.loader import load_scenario


@pytest.fixture(scope="module")
def planner():
    return real_planner()


@pytest.fixture(scope="module")
def context(planner):
    return explain_context(planner)


@pytest.fixture(scope="module")
def sar1(planner):
    domain = load_scenario("sar-1")
    return domain, planner.plan(domain)


def explain(sar1, context, questions, options=None):
    domain, system = sar1
    return pipeline.explain(domain, system, questions, CmaoeExplainer(options), "cmaoe", context)


def test_repair_explanation(sar1, context):
    domain, system = sar1
    assert system.allocation["D3"] == ["dumptruck1"]  # ITAGS' choice, the premise of this test
    e = explain(sar1, context, [Why(robot="dumptruck1", task="D3")])
    assert e.explainer == "cmaoe" and e.feasible and e.causes == []
    foil = e.foil_solution
    assert foil is not None and "dumptruck1" not in foil.allocation["D3"]
    assert e.details["distance"] == 4 and e.details["proven_minimal"]
    assert [c["by"] for c in e.details["changes"]] == ["property", "repair", "repair", "repair"]
    assert e.details["direct"]["feasible"] is False
    assert e.stats["search"] == "exact" and e.stats["candidates_scheduled"] == 2
    makespan = e.factors[0]
    assert makespan.kind == "makespan" and makespan.foil == foil.makespan and makespan.system == system.makespan


def parse_table(text: str) -> tuple[str, list[dict[str, tuple[list[str], str]]], list[str]]:
    head, caption, *lines = text.splitlines()
    assert caption in ("How much less (Decrease) or more (Increase) time each robot's tasks take in your plan:",
                       "How much less (Decrease) or more (Increase) time each robot's tasks take in it:")
    lines = [head, *lines]
    robots = lines[1].split()[1:]
    cells = []
    for line in lines[2:4]:
        parts = re.split(r" {2,}", line)[1:]
        cells.append(parts)
    columns = []
    for i in range(len(robots)):
        col = {}
        for row, cell in zip(("decrease", "increase"), (cells[0][i], cells[1][i]), strict=True):
            m = re.fullmatch(r"(.+) \((\d+\.\d\d) min\)", cell)
            col[row] = ([t.strip() for t in m.group(1).split(",")], m.group(2)) if m else ([], "-")
        columns.append(col)
    return lines[0], columns, robots


def slow_robot_on_h2(domain, system):
    """The slow dumptruck on H2 (it carries a human to the hospital), and H2 before H1."""
    assert "dumptruck1" not in system.allocation["H2"]
    return [WhyNot(robot="dumptruck1", task="H2"), Order(first="H2", second="H1")]


@pytest.mark.parametrize("make", [
    lambda domain, system: [Why(robot=system.allocation["D3"][0], task="D3")],
    lambda domain, system: [uncovering_instead(domain, system)],
    slow_robot_on_h2,
])
def test_table_numbers_are_the_differences_of_the_two_solutions(sar1, context, make):
    domain, system = sar1
    e = explain(sar1, context, make(domain, system))
    foil: Solution | None = e.foil_solution
    assert foil is not None and foil.makespan is not None and system.makespan is not None
    diff = foil.makespan - system.makespan
    head, columns, robots = parse_table(e.text)
    word = "longer" if diff > 0 else "less"
    # S' is "your plan" only when the search did not repair the question's allocation
    repaired = any(c["by"] == "repair" for c in e.details["changes"])
    subject = "The closest feasible plan that answers your question" if repaired else "Your plan"
    assert head == (f"{subject} takes {abs(diff) / 60:.1f} min {word} than the system's: "
                    f"{foil.makespan / 60:.1f} against {system.makespan / 60:.1f} min.")
    assert e.text.splitlines()[1].endswith("take in it:" if repaired else "take in your plan:")
    delta = {t: foil.task_time(t) - system.task_time(t) for t in foil.tasks}
    expected_robots = [r.name for r in domain.robots
                       if any(abs(delta[t]) > 1e-6 for t in foil.allocation if r.name in foil.allocation[t])]
    assert robots == expected_robots
    for robot, col in zip(robots, columns, strict=True):
        mine = [t.name for t in domain.tasks if robot in foil.allocation[t.name]]
        down = [t for t in mine if delta[t] < -1e-6]
        up = [t for t in mine if delta[t] > 1e-6]
        assert col["decrease"][0] == down and col["increase"][0] == up
        if down:
            assert col["decrease"][1] == f"{-sum(delta[t] for t in down) / 60:.2f}"
        if up:
            assert col["increase"][1] == f"{sum(delta[t] for t in up) / 60:.2f}"


def test_nothing_of_the_domain_is_revealed(sar1, context):
    domain, system = sar1
    e = explain(sar1, context, [uncovering_instead(domain, system)])
    assert e.details["distance"] > e.details["direct"]["distance"]  # repaired
    assert "m/s" not in e.text and "[" not in e.text and "capacity" not in e.text


def test_cannot_run(sar1, context):
    e = explain(sar1, context, [Why(robot="ambulance1", task="H1")])
    assert e.text == ("No feasible plan answers this question, so CMAoE has nothing to compare with the system's "
                      "plan: no team your question allows covers H1.")
    assert e.foil_solution is None and not e.feasible and e.factors == []
    assert e.details["distance"] is None and e.details["table"] is None
    assert any(r.kind in ("trait_deficit", "empty_coalition") and r.task == "H1" for r in e.causes)
    assert "stretcher" in e.details["no_solution_reason"]
    order = explain(sar1, context, [Order(first="H2", second="C1")])
    assert order.text.startswith("No feasible plan answers this question, so CMAoE has nothing to compare with the "
                                 "system's plan: the orders you ask for and the task network form a cycle, ")


def test_bounded_search_says_so(sar1, context):
    e = explain(sar1, context, [Why(robot="dumptruck1", task="D3")], CmaoeOptions(max_schedules=1))
    assert e.text == ("CMAoE found no feasible plan that answers this question before its search stopped "
                      "(max_schedules=1 reached), so it has nothing to compare with the system's plan.")
    assert e.stats["search"] == "bounded" and e.details["proven_minimal"] is False


def test_notes_and_nothing_new(sar1, context):
    domain, system = sar1
    assert "ambulance1" not in system.allocation["D3"]
    e = explain(sar1, context, [Why(robot="ambulance1", task="D3")])
    assert e.notes == ["ambulance1 is not assigned to D3"]
    assert e.details["distance"] == 0 and e.foil_solution is not None
    assert e.foil_solution.allocation == system.allocation
    assert e.text == (f"Your plan takes as long as the system's ({system.makespan / 60:.1f} min).\n"
                      "No task takes a different time.")


def test_infeasible_system_is_an_error(sar1, context):
    domain, _ = sar1
    bad = Solution(feasible=False, makespan=None, allocation={})
    with pytest.raises(CemrsError, match="infeasible"):
        CmaoeExplainer().explain(domain, bad, [Why(robot="ambulance1", task="H1")], context)
