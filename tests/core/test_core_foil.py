"""Foil questions in both forms, their errors, and how they turn A into A'."""

from __future__ import annotations

import pytest

from cemrs_core.base.errors import FoilError
from cemrs_core.model.questions import Instead, Order, Why, WhyNot, apply_foil, parse_question
from cemrs_core.model.solution import Allocation
from cemrs_core.scenarios.loader import load_scenario


@pytest.fixture(scope="module")
def sar():
    return load_scenario("sar-1")


@pytest.mark.parametrize(
    "text,expected",
    [
        ("firetruck1 -> D1", WhyNot(robot="firetruck1", task="D1")),
        ("why is FIRETRUCK1 not assigned to d1?", WhyNot(robot="firetruck1", task="D1")),
        ("ambulance1 -/-> H1", Why(robot="ambulance1", task="H1")),
        ("Why is ambulance1 assigned to H1", Why(robot="ambulance1", task="H1")),
        ("D3: dumptruck1 => firetruck2", Instead(task="D3", replaced="dumptruck1", by="firetruck2")),
        ("why does firetruck2 do D3 instead of dumptruck1",
         Instead(task="D3", replaced="dumptruck1", by="firetruck2")),
        ("D1 < D2", Order(first="D2", second="D1")),
        ("why is D1 before D2?", Order(first="D2", second="D1")),
    ],
)
def test_both_forms_of_all_four_kinds(sar, text, expected):
    assert parse_question(text, sar) == expected


def test_unknown_robot_lists_valid_robots(sar):
    with pytest.raises(FoilError) as info:
        parse_question("firetruk1 -> D1", sar)
    msg = str(info.value)
    assert "unknown robot 'firetruk1'" in msg and "did you mean 'firetruck1'" in msg
    assert "robots: dumptruck1, firetruck1, firetruck2, ambulance1" in msg


def test_unknown_task_lists_valid_tasks(sar):
    with pytest.raises(FoilError, match="unknown task 'D9'.*tasks: D1, D2, D3, H1, H2, C1, B1"):
        parse_question("why is D9 before D1", sar)


def test_unreadable_foil_shows_the_forms(sar):
    with pytest.raises(FoilError, match="cannot read foil 'firetruck1 does D1'; use one of 'r -> t'"):
        parse_question("firetruck1 does D1", sar)


def test_order_of_a_task_with_itself(sar):
    with pytest.raises(FoilError, match="cannot come before itself"):
        parse_question("D1 < D1", sar)


def alloc(sar, **coalitions):
    return Allocation(coalitions, sar)


def test_why_not_adds_why_removes_instead_replaces(sar):
    a = alloc(sar, D1=["firetruck1"], D3=["dumptruck1"], H1=["ambulance1"])
    applied = apply_foil(sar, a, [WhyNot(robot="firetruck2", task="D1"), Why(robot="ambulance1", task="H1"),
                                   Instead(task="D3", replaced="dumptruck1", by="firetruck2")])
    assert applied.allocation.coalition("D1") == ("firetruck1", "firetruck2")
    assert applied.allocation.coalition("H1") == ()
    assert applied.allocation.coalition("D3") == ("firetruck2",)
    assert applied.allocation.coalition("D2") == ()
    assert not applied.changes_nothing and applied.already == []


def test_questions_that_contradict_each_other_are_a_foil_error_naming_both(sar):
    # Issue 14: "r -> t" with "r -/-> t" once passed as "asks nothing new: ."
    a = alloc(sar, D1=["firetruck1"])
    with pytest.raises(FoilError, match="'ambulance1 -> D1' and 'ambulance1 -/-> D1' contradict each other"):
        apply_foil(sar, a, [WhyNot(robot="ambulance1", task="D1"), Why(robot="ambulance1", task="D1")])
    with pytest.raises(FoilError, match="'D1: firetruck1 => ambulance1' and 'firetruck1 -> D1' contradict"):
        apply_foil(sar, a, [Instead(task="D1", replaced="firetruck1", by="ambulance1"),
                             WhyNot(robot="firetruck1", task="D1")])


def test_a_foil_that_asks_nothing_new(sar):
    a = alloc(sar, D1=["firetruck1"])
    applied = apply_foil(sar, a, [WhyNot(robot="firetruck1", task="D1")])
    assert applied.changes_nothing and applied.already == ["firetruck1 is already assigned to D1"]


def test_instead_of_a_robot_that_does_not_do_the_task(sar):
    a = alloc(sar, D1=["firetruck1"])
    with pytest.raises(FoilError, match="dumptruck1 is not assigned to D1; its coalition is \\[firetruck1\\]"):
        apply_foil(sar, a, [Instead(task="D1", replaced="dumptruck1", by="ambulance1")])


def test_order_already_true_in_s_asks_nothing(sar):
    a = alloc(sar, D1=["firetruck1"])
    applied = apply_foil(sar, a, [Order(first="D1", second="D2")], task_order=[("D1", "D2")])
    assert applied.changes_nothing and applied.orders == []
    applied = apply_foil(sar, a, [Order(first="D2", second="D1")], task_order=[("D1", "D2")])
    assert applied.orders == [("D2", "D1")] and not applied.changes_nothing


def test_allocation_matrix_round_trip(sar):
    a = alloc(sar, D1=["firetruck1", "dumptruck1"], H2=["ambulance1"])
    m = a.matrix(sar)
    assert m.shape == (7, 4) and m.sum() == 3 and m[0, 0] == 1 and m[0, 1] == 1
    assert Allocation.from_matrix(m, sar) == a
    assert a.coalition("D1") == ("dumptruck1", "firetruck1")  # domain robot order


def test_questions_built_in_code_are_checked_too(sar):
    a = alloc(sar, D1=["firetruck1"])
    with pytest.raises(FoilError, match="unknown robot 'robot9'; robots: dumptruck1"):
        apply_foil(sar, a, [WhyNot(robot="robot9", task="D1")])
    with pytest.raises(FoilError, match="unknown task 'Z1'; tasks: D1"):
        apply_foil(sar, a, [Order(first="Z1", second="D1")])
    with pytest.raises(FoilError, match="cannot come before itself"):
        apply_foil(sar, a, [Order(first="D1", second="D1")])


def test_the_questions_that_ask_nothing_new_are_listed(sar):
    a = alloc(sar, D1=["firetruck1"])
    asked = [WhyNot(robot="firetruck1", task="D1"), WhyNot(robot="ambulance1", task="D1"),
             Why(robot="dumptruck1", task="D2")]
    applied = apply_foil(sar, a, asked)
    assert applied.unchanged == [asked[0], asked[2]]
    assert applied.already == ["firetruck1 is already assigned to D1", "dumptruck1 is not assigned to D2"]
