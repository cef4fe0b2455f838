"""Motion plans: free paths, straight when possible, cached, and unreachable points named."""

from __future__ import annotations

import math

import pytest
from itags_support import domain

from cemrs_core.plugin import Allocation, NoMotionPlan
from cemrs_core.scenarios.generate import sar_problem
from cemrs_core.testing import check_solution
from cemrs_itags.motion.planner import MotionPlanner
from cemrs_itags.options import ItagsOptions
from cemrs_itags.planner import ItagsPlanner

WALL = [{"rect": [40, 0, 20, 80]}]  # a wall from the bottom edge; the way round is at the top


def _segments_free(d, path) -> bool:  # type: ignore[no-untyped-def]
    return all(d.map.segment_free(tuple(a), tuple(b)) for a, b in zip(path, path[1:], strict=False))


def test_every_path_of_a_town_plan_is_free_and_no_shorter_than_the_straight_line() -> None:
    d = sar_problem(4, 7, seed=3)
    s = ItagsPlanner().plan(d)
    assert s.feasible and check_solution(d, s) == []
    detours = 0
    for plan in s.robots.values():
        for leg in plan.legs:
            assert _segments_free(d, leg.path)
            straight = math.dist(leg.from_, leg.to)
            assert leg.length >= straight - 1e-9
            if d.map.segment_free(tuple(leg.from_), tuple(leg.to)):
                assert [tuple(p) for p in leg.path] == [tuple(leg.from_), tuple(leg.to)]
            else:
                detours += 1
    for t in s.tasks.values():
        assert _segments_free(d, t.path)
    assert detours > 0  # the town's buildings are in the way somewhere


def test_a_path_around_a_wall_goes_over_its_top() -> None:
    d = domain(robots=[("f1", "fast", (10, 10))],
               tasks=[{"name": "A", "origin": (90, 10), "duration": 1}], obstacles=WALL)
    leg = ItagsPlanner().plan(d).robots["f1"].legs[0]
    assert _segments_free(d, leg.path)
    assert max(p[1] for p in leg.path) >= 80
    shortest = math.dist((10, 10), (40, 80)) + 20 + math.dist((60, 80), (90, 10))
    assert shortest - 1e-6 <= leg.length <= shortest * 1.05


def test_aerial_robots_fly_straight_over_obstacles() -> None:
    types = {"drone": {"speed": 5, "traits": {"a": 1}, "aerial": True}}
    d = domain(robots=[("d1", "drone", (10, 10))], types=types,
               tasks=[{"name": "A", "origin": (90, 10), "duration": 1}], obstacles=WALL)
    leg = ItagsPlanner().plan(d).robots["d1"].legs[0]
    assert [tuple(p) for p in leg.path] == [(10, 10), (90, 10)] and leg.length == 80


def test_editing_a_speed_replans_no_path() -> None:
    d = sar_problem(4, 7, seed=5)
    planner = ItagsPlanner()
    first = planner.plan(d)
    edited = d.with_speed("dumptruck", 6.0)
    again = planner.plan(edited)
    assert again.stats["motion_cache_hits"] == again.stats["motion_queries"] > 0
    for name, plan in first.tasks.items():
        assert again.tasks[name].path == plan.path


def test_the_same_query_gives_the_same_path_whatever_was_asked_before() -> None:
    d = sar_problem(4, 7, seed=8)
    blocked = next((r.start, t.origin) for r in d.robots for t in d.tasks
                   if not d.map.segment_free(r.start, t.origin))
    options = ItagsOptions(roadmap_milestones=120)  # a roadmap no other test has built
    fresh = MotionPlanner(d.map, 11, options).plan("ground", *blocked)
    assert fresh is not None
    other = MotionPlanner(d.map, 11, options)
    assert other.plan("ground", blocked[1], blocked[0]) == fresh.reversed()
    assert other.cache_hits == 1


ENCLOSED = [{"rect": [60, 60, 30, 4]}, {"rect": [60, 86, 30, 4]},
            {"rect": [60, 60, 4, 30]}, {"rect": [86, 60, 4, 30]}]  # a closed box around (75, 75)


def test_an_unreachable_task_makes_the_plan_infeasible_with_no_motion_plan() -> None:
    d = domain(robots=[("f1", "fast", (10, 10))],
               tasks=[{"name": "A", "origin": (75, 75), "duration": 1},
                      {"name": "B", "origin": (20, 20), "duration": 1}],
               obstacles=ENCLOSED)
    s = ItagsPlanner().plan(d)
    assert not s.feasible and s.makespan is None
    reasons = [r for r in s.causes if isinstance(r, NoMotionPlan)]
    assert [(r.robot, tuple(r.from_), tuple(r.to), r.task) for r in reasons] == [
        ("f1", (10, 10), (75, 75), "A")]


def test_complete_names_the_robot_that_cannot_reach_its_task() -> None:
    types = {"slow": {"speed": 1, "traits": {"a": 1}},
             "drone": {"speed": 3, "traits": {"a": 1}, "aerial": True}}
    d = domain(robots=[("s1", "slow", (10, 10)), ("d1", "drone", (10, 20))], types=types,
               tasks=[{"name": "A", "origin": (75, 75), "duration": 1}], obstacles=ENCLOSED)
    planner = ItagsPlanner()
    assert planner.plan(d).allocation == {"A": ["d1"]}  # only the drone gets there
    s = planner.complete(d, Allocation({"A": ["s1"]}, d))
    assert not s.feasible
    assert [r.model_dump(by_alias=True) for r in s.causes] == [
        {"kind": "no_motion_plan", "robot": "s1", "from": (10.0, 10.0), "to": (75.0, 75.0), "task": "A"}]


@pytest.mark.parametrize("mobility", ["ground", "aerial"])
def test_a_zero_length_query_is_a_single_spot(mobility: str) -> None:
    d = domain(robots=[("f1", "fast", (10, 10))], tasks=[{"name": "A", "origin": (10, 10)}])
    plan = MotionPlanner(d.map, 0, ItagsOptions()).plan(mobility, (10, 10), (10, 10))  # type: ignore[arg-type]
    assert plan is not None and plan.length == 0 and plan.path == ((10, 10), (10, 10))
