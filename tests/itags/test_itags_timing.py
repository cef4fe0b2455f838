"""The timing semantics on cases computed by hand (free map: paths are straight lines)."""

from __future__ import annotations

import pytest
from itags_support import domain

from cemrs_core.plugin import Allocation
from cemrs_core.testing import check_solution
from cemrs_itags.planner import ItagsPlanner


def test_a_coalition_waits_for_its_last_member_and_moves_at_its_slowest_speed() -> None:
    d = domain(
        robots=[("s1", "slow", (15, 0)), ("f1", "fast", (0, 0))],
        tasks=[{"name": "T", "origin": (20, 0), "destination": (20, 30), "duration": 5,
                "requires": {"a": 2}}],
    )
    s = ItagsPlanner().plan(d)
    assert s.feasible and s.allocation == {"T": ["s1", "f1"]}
    t = s.tasks["T"]
    # s1 arrives at 5 s (5 m at 1 m/s), f1 at 10 s (20 m at 2 m/s): T starts when f1 is there.
    assert t.start == pytest.approx(10.0)
    # 5 s of work plus 30 m carried at the slow member's 1 m/s.
    assert t.duration == pytest.approx(35.0)
    assert t.finish == pytest.approx(45.0) and s.makespan == pytest.approx(45.0)
    assert s.robots["s1"].legs[0].arrive == pytest.approx(5.0)
    assert s.robots["f1"].legs[0].arrive == pytest.approx(10.0)
    assert s.robots["s1"].makespan == pytest.approx(45.0)
    assert check_solution(d, s) == []


def test_precedence_delays_the_successor_until_the_predecessor_finishes() -> None:
    d = domain(
        robots=[("f1", "fast", (0, 0)), ("f2", "fast", (0, 10))],
        tasks=[{"name": "A", "origin": (10, 0), "duration": 50},
               {"name": "B", "origin": (0, 20), "duration": 7}],
        precedence=[("A", "B")],
    )
    s = ItagsPlanner().complete(d, Allocation({"A": ["f1"], "B": ["f2"]}, d))
    assert s.feasible
    assert s.tasks["A"].start == pytest.approx(5.0) and s.tasks["A"].finish == pytest.approx(55.0)
    # f2 is at B's origin at 5 s, but B waits for A.
    assert s.robots["f2"].legs[0].arrive == pytest.approx(5.0)
    assert s.tasks["B"].start == pytest.approx(55.0) and s.makespan == pytest.approx(62.0)
    assert check_solution(d, s) == []


def test_travel_legs_depart_at_the_previous_finish_from_the_previous_destination() -> None:
    d = domain(
        robots=[("f1", "fast", (0, 0))],
        tasks=[{"name": "A", "origin": (10, 0), "destination": (10, 40), "duration": 3},
               {"name": "B", "origin": (40, 80), "duration": 2}],
        precedence=[("A", "B")],
    )
    s = ItagsPlanner().plan(d)
    assert s.robots["f1"].route == ["A", "B"]
    first, second = s.robots["f1"].legs
    assert (first.depart, first.arrive, first.length) == pytest.approx((0.0, 5.0, 10.0))
    assert s.tasks["A"].finish == pytest.approx(5.0 + 3.0 + 40.0 / 2)  # 28
    assert tuple(second.from_) == (10, 40) and tuple(second.to) == (40, 80)
    assert second.length == pytest.approx(50.0)
    assert (second.depart, second.arrive) == pytest.approx((28.0, 53.0))
    assert s.tasks["B"].finish == pytest.approx(55.0) and s.robots["f1"].makespan == pytest.approx(55.0)


def test_a_leg_to_where_the_robot_already_is_has_length_zero() -> None:
    d = domain(robots=[("f1", "fast", (10, 10))],
               tasks=[{"name": "A", "origin": (10, 10), "duration": 4}])
    s = ItagsPlanner().plan(d)
    leg = s.robots["f1"].legs[0]
    assert leg.length == 0 and leg.arrive == 0 and s.tasks["A"].start == 0 and s.makespan == 4


def test_a_robot_without_tasks_has_makespan_zero_and_an_empty_route() -> None:
    d = domain(robots=[("f1", "fast", (0, 0)), ("s1", "slow", (90, 90))],
               tasks=[{"name": "A", "origin": (10, 0), "duration": 1}])
    s = ItagsPlanner().plan(d)
    assert s.allocation == {"A": ["f1"]}
    assert s.robots["s1"].route == [] and s.robots["s1"].legs == [] and s.robots["s1"].makespan == 0


def test_the_planner_prefers_the_coalition_that_finishes_first() -> None:
    # Either robot covers T alone; the fast one is farther but still arrives first.
    d = domain(robots=[("s1", "slow", (30, 0)), ("f1", "fast", (0, 0))],
               tasks=[{"name": "T", "origin": (40, 0), "destination": (40, 60), "duration": 1}])
    s = ItagsPlanner().plan(d)
    assert s.allocation == {"T": ["f1"]}
    assert s.makespan == pytest.approx(40 / 2 + 1 + 60 / 2)


def test_a_task_that_requires_nothing_still_gets_a_robot() -> None:
    d = domain(robots=[("s1", "slow", (0, 0)), ("f1", "fast", (50, 0))],
               tasks=[{"name": "A", "origin": (60, 0), "duration": 2, "requires": {}},
                      {"name": "B", "origin": (0, 10), "duration": 2}])
    s = ItagsPlanner().plan(d)
    assert s.feasible and all(s.allocation.values()) and check_solution(d, s) == []
    assert s.allocation["A"] == ["f1"]  # 10 m at 2 m/s beats 60 m at 1 m/s
