"""A task walled in by obstacles: only an aerial robot can do it, and ground robots are told why."""

from __future__ import annotations

from typing import Any

import pytest

from cemrs_core.plugin import Domain, EmptyCoalition, NoMotionPlan
from cemrs_core.scenarios.loader import load_scenario
from cemrs_core.testing import check_solution
from cemrs_itags.motion.planner import MotionPlanner
from cemrs_itags.options import ItagsOptions
from cemrs_itags.planner import ItagsPlanner

B1 = (766.0, 1127.0)  # sar-1's bomb: it requires only an arm


def ring(centre: tuple[float, float], radius: float, wall: float) -> list[dict[str, Any]]:
    """Four walls forming a closed square ring around ``centre``."""
    x, y, r, t = *centre, radius, wall
    return [{"rect": (x - r, y - r, 2 * r, t)}, {"rect": (x - r, y + r - t, 2 * r, t)},
            {"rect": (x - r, y - r, t, 2 * r)}, {"rect": (x + r - t, y - r, t, 2 * r)}]


def walled_sar1(drone: bool, radius: float = 40.0, wall: float = 10.0) -> Domain:
    data = load_scenario("sar-1").model_dump()
    data["map"]["obstacles"] = [*data["map"]["obstacles"], *ring(B1, radius, wall)]
    if drone:
        data["robot_types"]["drone"] = {"speed": 10.0, "traits": {"arm": 1.0}, "aerial": True}
        data["robots"].append({"name": "drone1", "type": "drone", "start": (2700.0, 1900.0)})
    return Domain.model_validate(data)


# walls thinner than the reachability raster's cells, and a ring smaller than one cell
SHAPES = [(40.0, 10.0), (40.0, 1.0), (6.0, 1.0)]


@pytest.mark.parametrize(("radius", "wall"), SHAPES)
def test_the_walled_task_is_done_by_the_drone(radius: float, wall: float) -> None:
    d = walled_sar1(drone=True, radius=radius, wall=wall)
    s = ItagsPlanner().plan(d)
    assert s.feasible and check_solution(d, s) == []
    assert s.allocation["B1"] == ["drone1"]
    leg = next(leg for leg in s.robots["drone1"].legs if tuple(leg.to) == B1)
    assert len(leg.path) == 2  # flown straight over the walls


@pytest.mark.parametrize(("radius", "wall"), SHAPES)
def test_a_ground_team_is_told_which_robot_cannot_get_from_where_to_where(
        radius: float, wall: float) -> None:
    d = walled_sar1(drone=False, radius=radius, wall=wall)
    s = ItagsPlanner().plan(d)
    assert not s.feasible and s.makespan is None
    assert EmptyCoalition(task="B1") in s.causes
    reasons = [(r.robot, tuple(r.from_), tuple(r.to), r.task)
               for r in s.causes if isinstance(r, NoMotionPlan)]
    assert reasons == [(r.name, tuple(r.start), B1, "B1") for r in d.robots]


def test_no_ground_path_leads_into_the_ring_but_the_town_outside_stays_reachable() -> None:
    walled = walled_sar1(drone=False)
    motion = MotionPlanner(walled.map, 0, ItagsOptions())
    points = sorted({t.end for t in walled.tasks if t.name != "B1"} | {r.start for r in walled.robots})
    for p in points:
        assert motion.plan("ground", p, B1) is None
        assert motion.plan("aerial", p, B1) is not None
    for a, b in zip(points, points[1:], strict=False):
        path = motion.plan("ground", a, b)
        assert path is not None
        assert all(walled.map.segment_free(u, v) for u, v in zip(path.path, path.path[1:], strict=False))
