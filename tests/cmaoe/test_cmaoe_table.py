"""The objective table on two hand-made solutions, and its wording (Table III)."""

from __future__ import annotations

import pytest

from cemrs_cmaoe.table import objective_factors, objective_table
from cemrs_core.app.manager import Plugins
from cemrs_core.model.solution import Solution, TaskPlan
from cemrs_core.scenarios.loader import load_scenario

DOMAIN = load_scenario("sar-1")
BASE = {"D1": ["ambulance1"], "D2": ["dumptruck1"], "D3": ["dumptruck1"], "H1": ["ambulance1"],
        "H2": ["ambulance1"], "C1": ["firetruck1"], "B1": ["firetruck2"]}


def solution(allocation: dict[str, list[str]], durations: dict[str, float], makespan: float) -> Solution:
    tasks = {t: TaskPlan(start=0.0, finish=d, duration=d, path=[], length=0.0) for t, d in durations.items()}
    return Solution(feasible=True, makespan=makespan, allocation=allocation, tasks=tasks)


SYSTEM_TIMES = {"D1": 1000.0, "D2": 500.0, "D3": 2000.0, "H1": 300.0, "H2": 250.0, "C1": 900.0, "B1": 480.0}
SYSTEM = solution(BASE, SYSTEM_TIMES, 45.55 * 60)
# Table III's phi-error row: the dumptruck takes D1 from the ambulance.
FOIL = solution(
    {**BASE, "D1": ["dumptruck1"]},
    {**SYSTEM_TIMES, "D1": 1000.0 + 1173.0, "D2": 500.0 + 300.0, "D3": 2000.0 - 11.07 * 60,
     "H1": 300.0 + 1.68 * 60},
    62.26 * 60,
)


@pytest.fixture(scope="module")
def renderer():
    return Plugins.load().renderer("en")


def render(renderer, table, bound=None, style="paper"):
    """The text of the en pack with the values the explainer passes (Table III's wording
    unless ``style`` says otherwise)."""
    return renderer.render("cmaoe_explanation", table=table, bound=bound, distance=None,
                           proven_minimal=True, foil=[], questions=["Why is H1 done by ambulance1?"], notes=[],
                           style=style, why=None if table is not None else {"kind": "coverage", "task": "H1"},
                           repaired=False)


def test_columns_list_each_robots_tasks_in_the_foil_solution():
    table = objective_table(DOMAIN, SYSTEM, FOIL)
    assert [c.robot for c in table.columns] == ["dumptruck1", "ambulance1"]
    dump, amb = table.columns
    assert dump.decrease.tasks == ("D3",) and dump.decrease.seconds == pytest.approx(11.07 * 60)
    assert dump.increase.tasks == ("D1", "D2") and dump.increase.seconds == pytest.approx(1473.0)
    # the ambulance lost D1: D1 is listed under the robot that works it in S' only
    assert amb.decrease.tasks == () and amb.increase.tasks == ("H1",)
    assert amb.increase.seconds == pytest.approx(1.68 * 60)
    assert table.difference == pytest.approx((62.26 - 45.55) * 60)


def test_text_is_table_iii(renderer):
    text = render(renderer, objective_table(DOMAIN, SYSTEM, FOIL))
    assert text == (
        "User's solution is 16.71 min. longer described by the table:\n"
        "Robot       dumptruck1             ambulance1\n"
        "Decrease    D3 (11.07 min.)        -\n"
        "Increase    D1, D2 (24.55 min.)    H1 (1.68 min.)"
    )


def test_shorter_and_unchanged(renderer):
    back = objective_table(DOMAIN, FOIL, SYSTEM)
    text = render(renderer, back)
    assert text.splitlines()[0] == "User's solution is 16.71 min. shorter described by the table:"
    # reversed: the ambulance works D1 again (1173 s shorter) and H1 is shorter; the
    # dumptruck no longer works D1, so D1 is not in its column
    assert text.splitlines()[1:] == [
        "Robot       dumptruck1         ambulance1",
        "Decrease    D2 (5.00 min.)     D1, H1 (21.23 min.)",
        "Increase    D3 (11.07 min.)    -",
    ]
    same = objective_table(DOMAIN, SYSTEM, SYSTEM)
    assert same.columns == ()
    assert render(renderer, same) == (
        "User's solution takes as long as the system's; no task takes a different time.")


def test_factors_are_the_objective_differences():
    factors = objective_factors(DOMAIN, SYSTEM, FOIL)
    assert [(f.kind, f.subject) for f in factors] == [
        ("makespan", None), ("task_time", "D1"), ("task_time", "D2"), ("task_time", "D3"),
        ("task_time", "H1")]
    assert all(f.critical for f in factors)
    assert factors[1].change == pytest.approx(1173.0 / 1000.0)


def test_cannot_run(renderer):
    assert render(renderer, None) == "Error in foil. Cannot Run"


def test_the_operators_wording_states_both_makespans_and_a_plain_reason(renderer):
    text = render(renderer, objective_table(DOMAIN, SYSTEM, FOIL), style="detailed")
    assert text.splitlines()[:2] == [
        "Your plan takes 16.7 min longer than the system's: 62.3 against 45.5 min.",
        "How much less (Decrease) or more (Increase) time each robot's tasks take in your plan:",
    ]
    assert "min.)" not in text and "(11.07 min)" in text
    assert render(renderer, None, style="detailed") == (
        "No feasible plan answers this question, so CMAoE has nothing to compare with the system's plan: "
        "no team your question allows covers H1.")
