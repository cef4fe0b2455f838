"""The explainer's own coverage and precedence checks on A' (every cause, no repeats)."""

from __future__ import annotations

from cemrs_core.loader import load_scenario
from cemrs_core.solution import (
    Allocation,
    EmptyCoalition,
    NoMotionPlan,
    PrecedenceViolation,
    TraitDeficit,
)
from cemrs_explain.feasibility import coverage_causes, merge, precedence_causes

DOMAIN = load_scenario("sar-1")
FULL = {"D1": ["firetruck1"], "D2": ["firetruck2"], "D3": ["dumptruck1"], "H1": ["ambulance1"],
        "H2": ["ambulance1"], "C1": ["ambulance1"], "B1": ["firetruck1"]}


def test_a_covered_allocation_has_no_coverage_cause() -> None:
    assert coverage_causes(DOMAIN, Allocation(FULL, DOMAIN)) == []


def test_each_short_trait_of_each_task_and_each_empty_task_is_named() -> None:
    alloc = Allocation({**FULL, "D1": ["ambulance1"], "D3": ["firetruck2"], "B1": []}, DOMAIN)
    causes = coverage_causes(DOMAIN, alloc)
    assert causes == [
        TraitDeficit(task="D1", trait="forklift", required=1, provided=0, coalition=["ambulance1"]),
        TraitDeficit(task="D3", trait="capacity", required=4200, provided=1500, coalition=["firetruck2"]),
        EmptyCoalition(task="B1"),
    ]


def test_traits_add_up_across_a_coalition() -> None:
    # two firetrucks give 3000 capacity: still short of D3's 4200, but forklift is met
    alloc = Allocation({**FULL, "D3": ["firetruck1", "firetruck2"]}, DOMAIN)
    assert coverage_causes(DOMAIN, alloc) == [
        TraitDeficit(task="D3", trait="capacity", required=4200, provided=3000,
                     coalition=["firetruck1", "firetruck2"]),
    ]


def test_an_order_against_the_network_names_the_pair_it_breaks() -> None:
    assert precedence_causes(DOMAIN, [("H1", "C1")]) == [PrecedenceViolation(before="C1", after="H1")]
    assert precedence_causes(DOMAIN, [("D1", "B1")]) == []


def test_orders_that_close_a_cycle_are_each_named_with_the_cycle() -> None:
    causes = precedence_causes(DOMAIN, [("H1", "B1"), ("B1", "C1")])
    assert causes == [
        PrecedenceViolation(before="B1", after="H1", cycle=["B1", "C1", "H1"]),
        PrecedenceViolation(before="C1", after="B1", cycle=["C1", "H1", "B1"]),
    ]
    assert precedence_causes(DOMAIN, [("D1", "D2"), ("D2", "D1")]) == [
        PrecedenceViolation(before="D2", after="D1", cycle=["D2", "D1"]),
        PrecedenceViolation(before="D1", after="D2", cycle=["D1", "D2"]),
    ]


def test_merge_keeps_the_first_of_equal_causes_in_order() -> None:
    own = [TraitDeficit(task="D1", trait="forklift", required=1, provided=0, coalition=["ambulance1"])]
    planner = [
        TraitDeficit(task="D1", trait="forklift", required=1.0, provided=0.0, coalition=["ambulance1"]),
        NoMotionPlan.model_validate({"robot": "dumptruck1", "from": (1, 2), "to": (3, 4), "task": "D1"}),
    ]
    assert merge(own, planner) == [own[0], planner[1]]
