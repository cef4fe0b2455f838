"""P read from the foil questions: fixed entries, orders, and the direct application."""

from __future__ import annotations

import pytest

from cemrs_cmaoe.property import property_of
from cemrs_core.base.errors import FoilError
from cemrs_core.model.questions import Instead, Order, Why, WhyNot
from cemrs_core.model.solution import Solution, TaskPlan
from cemrs_core.scenarios.loader import load_scenario

DOMAIN = load_scenario("sar-1")
ALLOC = {"D1": ["firetruck1"], "D2": ["firetruck2"], "D3": ["dumptruck1"], "H1": ["ambulance1"],
         "H2": ["ambulance1"], "C1": ["ambulance1"], "B1": ["firetruck1"]}
# C1 0-900, H1 900-1200, H2 1200-1500, the rest in parallel from 0
TIMES = {"D1": (0, 500), "D2": (0, 400), "D3": (0, 700), "C1": (0, 900), "H1": (900, 1200),
         "H2": (1200, 1500), "B1": (500, 1000)}


def system() -> Solution:
    tasks = {t: TaskPlan(start=s, finish=f, duration=f - s, path=[], length=0.0)
             for t, (s, f) in TIMES.items()}
    return Solution(feasible=True, makespan=1500.0, allocation=ALLOC, tasks=tasks)


def test_each_question_fixes_its_entries():
    prop, _ = property_of(DOMAIN, system(), [
        WhyNot(robot="firetruck1", task="D3"), Why(robot="ambulance1", task="H2"),
        Instead(task="D1", replaced="firetruck1", by="dumptruck1"),
    ])
    assert prop.fixed_map() == {
        ("D3", "firetruck1"): 1, ("H2", "ambulance1"): 0,
        ("D1", "firetruck1"): 0, ("D1", "dumptruck1"): 1,
    }
    assert prop.orders == ()
    assert prop.to_json()["assigned"] == [["D3", "firetruck1"], ["D1", "dumptruck1"]]


def test_questions_about_one_entry_that_contradict_each_other_are_a_foil_error():
    # "why not firetruck1 on D3" with "why firetruck1 on D3" asks two opposite things of one entry
    from cemrs_core.plugin import FoilError

    questions = [WhyNot(robot="firetruck1", task="D3"), Why(robot="firetruck1", task="D3")]
    with pytest.raises(FoilError, match="contradict each other"):
        property_of(DOMAIN, system(), questions)


def test_direct_application_is_the_foil_allocation_of_cemrs():
    s = system()
    questions = [Instead(task="D3", replaced="dumptruck1", by="firetruck2"),
                 WhyNot(robot="ambulance1", task="B1")]
    prop, application = property_of(DOMAIN, s, questions)
    a0 = prop.apply(DOMAIN, s.alloc(DOMAIN).matrix(DOMAIN))
    assert application.allocation.as_dict()["D3"] == ["firetruck2"]
    assert (a0 == application.allocation.matrix(DOMAIN)).all()


def test_orders_are_all_kept_even_those_s_already_satisfies():
    # D2 finishes (400) before H1 starts (900) in S: the question asks nothing new, but
    # P still requires it of S'.
    prop, application = property_of(DOMAIN, system(), [Order(first="D2", second="H1"),
                                                        Order(first="H2", second="H1")])
    assert prop.orders == (("D2", "H1"), ("H2", "H1"))
    assert application.already == ["D2 already comes before H1"]
    assert prop.precedence_conflict(DOMAIN) is None


def test_order_against_the_task_network_is_a_cycle():
    prop, _ = property_of(DOMAIN, system(), [Order(first="H1", second="C1")])
    cycle = prop.precedence_conflict(DOMAIN)
    assert cycle is not None and set(cycle) == {"C1", "H1"}


def test_holds_checks_entries_and_orders():
    s = system()
    assert property_of(DOMAIN, s, [Why(robot="ambulance1", task="D3")])[0].holds(DOMAIN, s)
    assert not property_of(DOMAIN, s, [WhyNot(robot="ambulance1", task="D3")])[0].holds(DOMAIN, s)
    assert property_of(DOMAIN, s, [Order(first="D2", second="H1")])[0].holds(DOMAIN, s)
    assert not property_of(DOMAIN, s, [Order(first="H1", second="D2")])[0].holds(DOMAIN, s)


def test_false_premise_and_unknown_names_are_foil_errors():
    with pytest.raises(FoilError, match="ambulance1 is not assigned to D3"):
        property_of(DOMAIN, system(), [Instead(task="D3", replaced="ambulance1", by="firetruck1")])
    with pytest.raises(FoilError, match="unknown robot 'robot9'.*dumptruck1"):
        property_of(DOMAIN, system(), [WhyNot(robot="robot9", task="D3")])
    with pytest.raises(FoilError, match="unknown task 'X1'"):
        property_of(DOMAIN, system(), [Order(first="X1", second="D3")])
