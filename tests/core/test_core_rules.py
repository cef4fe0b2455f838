"""The domain rules of the core: coverage and precedence causes (every cause, no repeats), and the
ways to share added robots among uncovered tasks."""

from __future__ import annotations

import numpy as np

from cemrs_core.plugin import (
    EPS,
    Allocation,
    EmptyCoalition,
    NoMotionPlan,
    PrecedenceViolation,
    TraitDeficit,
    compositions,
    coverage_causes,
    covers,
    find_cycle,
    merge_causes,
    shortfall,
)
from cemrs_core.plugin import precedence_causes as _precedence_causes
from cemrs_core.scenarios.loader import load_scenario

DOMAIN = load_scenario("sar-1")
TASKS = [t.name for t in DOMAIN.tasks]


def precedence_causes(domain, orders):
    return _precedence_causes(TASKS, domain.precedence, orders)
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
    assert merge_causes(own, planner) == [own[0], planner[1]]


def test_one_tolerance_decides_coverage_at_the_boundary() -> None:
    q = np.array([[1.0, 0.0], [0.0, 1.0]])
    assert covers(q, np.array([1.0, 1.0]), [0, 1])
    assert covers(q, np.array([1.0 + EPS / 2, 1.0]), [0, 1])  # within EPS: met
    assert not covers(q, np.array([1.0 + 10 * EPS, 1.0]), [0, 1])
    assert not covers(q, np.array([0.0, 0.0]), [])  # a task needs a robot, even one that requires nothing
    assert shortfall(q, np.array([2.0, 1.0]), [0]).tolist() == [1.0, 1.0]


def test_find_cycle_names_a_cycle_with_its_first_task_repeated() -> None:
    assert find_cycle([("a", "b"), ("b", "c")]) is None
    cycle = find_cycle([("a", "b"), ("b", "c"), ("c", "a")])
    assert cycle is not None and cycle[0] == cycle[-1] and set(cycle) == {"a", "b", "c"}


def test_the_domain_model_uses_the_same_cycle_rule(tiny) -> None:
    import pytest

    from cemrs_core.plugin import ScenarioError
    from cemrs_core.scenarios.loader import parse_scenario

    tiny["precedence"] = [["A", "B"], ["B", "A"]]
    with pytest.raises(ScenarioError, match="cycle A -> B -> A"):
        parse_scenario(tiny, "tiny.yaml")


def test_compositions_enumerate_every_split_once_in_order() -> None:
    assert list(compositions(3, [2, 2])) == [(1, 2), (2, 1)]
    assert list(compositions(2, [3])) == [(2,)]
    assert list(compositions(1, [1, 1])) == []  # every task gets one robot at least
    assert list(compositions(0, [])) == [()]
    assert list(compositions(4, [3, 1, 2])) == [(1, 1, 2), (2, 1, 1)]
    assert list(compositions(7, [3, 1, 2])) == []  # more than the candidates can take
