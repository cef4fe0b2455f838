"""What the problem families share: towns of buildings, free points, fleets, and the domain.

Every family draws from one ``numpy.random.default_rng(seed)`` in a fixed order and writes
whole numbers of metres and seconds, so the same arguments give the same domain and the
same file, byte for byte.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from cemrs_core.model.domain import Domain, Map, RectObstacle

Box = tuple[float, float, float, float]  # xmin, ymin, xmax, ymax
XY = tuple[float, float]


def check_size(family: str, n_robots: int, n_tasks: int, min_robots: int = 1, min_tasks: int = 1) -> None:
    """A size a family cannot build is a ValueError naming the family and the bound."""
    if n_robots < min_robots:
        raise ValueError(f"{family}: needs {min_robots} robots at least, got {n_robots}")
    if n_tasks < min_tasks:
        raise ValueError(f"{family}: needs {min_tasks} tasks at least, got {n_tasks}")


def buildings(rng: np.random.Generator, area: Box, block: float, street: float,
              keep: float = 0.8) -> list[RectObstacle]:
    """One building on each kept lot of a lattice ``block`` metres apart over ``area``.

    Each building lies inside its lot at least ``street / 2`` from the lot's edges, so the
    streets between lots join up and every free point can reach every other."""
    x0, y0, x1, y1 = area
    out: list[RectObstacle] = []
    room = block - street
    for i in range(int((x1 - x0) // block)):
        for j in range(int((y1 - y0) // block)):
            if rng.random() >= keep:
                continue  # an open square
            w = float(rng.integers(int(room * 0.5), int(room) + 1))
            h = float(rng.integers(int(room * 0.5), int(room) + 1))
            x = x0 + i * block + street / 2 + float(rng.integers(0, int(room - w) + 1))
            y = y0 + j * block + street / 2 + float(rng.integers(0, int(room - h) + 1))
            out.append(RectObstacle(rect=(x, y, w, h)))
    return out


class FreePoints:
    """Whole-metre points in a map's free space, each with ``clearance`` metres of free
    ground around it (so a start a few metres off is free too)."""

    def __init__(self, rng: np.random.Generator, world: Map, clearance: float = 15.0) -> None:
        self.rng, self.world, self.clearance = rng, world, clearance

    def _clear(self, p: XY) -> bool:
        c = self.clearance
        return all(self.world.is_free((p[0] + dx, p[1] + dy)) for dx in (-c, 0.0, c) for dy in (-c, 0.0, c))

    def within(self, box: Box) -> XY:
        """A free point drawn uniformly inside ``box`` (clipped to the map)."""
        bx0, by0, bx1, by1 = self.world.bounds
        m = self.clearance + 1
        lo_x, hi_x = int(max(box[0], bx0 + m)), int(min(box[2], bx1 - m))
        lo_y, hi_y = int(max(box[1], by0 + m)), int(min(box[3], by1 - m))
        for _ in range(10_000):
            p = (float(self.rng.integers(lo_x, hi_x + 1)), float(self.rng.integers(lo_y, hi_y + 1)))
            if self._clear(p):
                return p
        raise RuntimeError(f"no free point in {box}")  # a family's layout leaves open ground: never here

    def anywhere(self) -> XY:
        return self.within(self.world.bounds)

    def near(self, centre: XY, radius: float) -> XY:
        """A free point within ``radius`` of ``centre`` along each axis."""
        return self.within((centre[0] - radius, centre[1] - radius, centre[0] + radius, centre[1] + radius))


def fleet(rng: np.random.Generator, n: int, first: Sequence[str], kinds: Sequence[str],
          weights: Sequence[float]) -> list[str]:
    """``n`` robot types: ``first`` once each (so every kind a task needs is there), the
    rest drawn from ``kinds`` with ``weights``."""
    extra = rng.choice(list(kinds), size=n - len(first), p=list(weights)).tolist() if n > len(first) else []
    return [*first, *extra][:n]


def place_robots(types: Sequence[str], depots: Sequence[XY], points: FreePoints) -> list[dict[str, Any]]:
    """Robots named by kind and count (``truck1``, ``truck2``, ...), parked 20 m apart in
    rows of four at the depots in turn; a parking spot in an obstacle is moved to a free point."""
    count: dict[str, int] = {}
    robots = []
    for i, kind in enumerate(types):
        count[kind] = count.get(kind, 0) + 1
        depot = depots[i % len(depots)]
        slot = i // len(depots)
        start = (depot[0] + 20.0 * (slot % 4), depot[1] + 20.0 * (slot // 4))
        if not points.world.is_free(start):
            start = points.anywhere()
        robots.append({"name": f"{kind}{count[kind]}", "type": kind, "start": list(start)})
    return robots


def team_total(robot_types: Mapping[str, Mapping[str, Any]], types: Sequence[str], trait: str) -> float:
    """How much of ``trait`` the whole team has."""
    return sum(robot_types[t]["traits"].get(trait, 0) for t in types)


def within_team(tasks: list[dict[str, Any]], robot_types: Mapping[str, Mapping[str, Any]],
                types: Sequence[str]) -> list[dict[str, Any]]:
    """Each requirement cut to what the whole team has: every task stays coverable however
    few robots of a kind were drawn."""
    for task in tasks:
        task["requires"] = {u: min(v, team_total(robot_types, types, u)) for u, v in task["requires"].items()}
    return tasks


def make_domain(name: str, traits: Sequence[str], world: Map | Mapping[str, Any],
                robot_types: Mapping[str, Mapping[str, Any]], robots: list[dict[str, Any]],
                tasks: list[dict[str, Any]], precedence: Sequence[tuple[str, str]] = (),
                base_dir: Path | None = None) -> Domain:
    """The validated domain (``base_dir``: the folder a grid map's path starts from)."""
    data = {
        "name": name,
        "traits": list(traits),
        "map": world.model_dump() if isinstance(world, Map) else dict(world),
        "robot_types": {k: dict(v) for k, v in robot_types.items()},
        "robots": robots,
        "tasks": tasks,
        "precedence": [list(p) for p in precedence],
    }
    return Domain.model_validate(data, context={"base_dir": base_dir} if base_dir is not None else None)
