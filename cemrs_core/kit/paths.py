"""Shortest collision-free paths on a scenario's map, for planner authors.

``ShortestPaths(map)`` answers ``between(a, b, aerial=False) -> PathPlan | None`` and
``length(a, b, aerial=False) -> float`` (``math.inf`` when b cannot be reached from a):

- **polygon maps** (``visibility.PolygonPaths``): a visibility graph over the convex obstacle vertices, each pushed
  outward by a tiny margin so that no path segment touches an obstacle (``Map.segment_free``
  counts touching as blocked). Exact up to that margin: the shortest path among polygons
  bends only at convex vertices, along lines tangent to the obstacles there, so only
  those edges are tested. Every test is vectorised (numpy, the same float operations as
  ``segment_free``), the corner-to-corner distances are computed once per map (Dijkstra
  from every corner), and each query point once gets its distances to every corner, so
  a query costs a vector minimum: a 20-robot, 40-task town's ~1300 queries take about a
  second, where a Dijkstra per query took minutes.
- **grid maps**: Dijkstra on the 8-connected graph of free cells (a diagonal move only
  when both corner cells are free too, as ``segment_free`` demands), then pulled tight
  with straight shortcuts checked by ``segment_free``. Near-shortest: an any-angle
  tightening of the shortest grid path, never longer than it.
- **free maps** and **aerial** robots: straight lines.

Answers are deterministic and kept in a process-wide cache keyed by the map's content
(not its file path) and the two end points, so every planner of the process shares them.
"""

from __future__ import annotations

import hashlib
import math
from collections import OrderedDict
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from cemrs_core.kit.deadline import check_deadline
from cemrs_core.kit.polyline import XY, PathPlan, shortcut
from cemrs_core.kit.visibility import PolygonPaths
from cemrs_core.space.grid import OccupancyGrid
from cemrs_core.space.maps import Map

__all__ = ["PathPlan", "ShortestPaths", "map_fingerprint"]

_MAPS = 16  # maps kept in the process-wide cache (least recently used dropped first)
_SOURCES = 64  # single-source grid searches kept per grid map


def map_fingerprint(world: Map) -> str:
    """Names a map by its content: a grid by its cells, shape, resolution and origin (so
    two copies of one image share their paths, and an edited image re-plans); any other
    map by every field."""
    grid = world.occupancy
    text = (f"grid:{grid.digest}:{grid.occupied.shape}:{grid.resolution!r}:{grid.origin!r}"
            if grid is not None else f"{world.kind}:{world.model_dump_json()}")
    return hashlib.sha256(text.encode()).hexdigest()


def _point(p: Sequence[float]) -> XY:
    return (float(p[0]), float(p[1]))


@dataclass
class _Grid:
    """The 8-connected free-cell graph of one grid map, and its single-source searches."""

    world: Map
    grid: OccupancyGrid
    matrix: Any = field(init=False)  # a scipy.sparse csr_matrix
    searches: OrderedDict[int, np.ndarray] = field(default_factory=OrderedDict)

    def __post_init__(self) -> None:
        free = ~self.grid.occupied
        h, w = free.shape
        index = np.arange(h * w).reshape(h, w)
        res = self.grid.resolution
        rows: list[np.ndarray] = []
        cols: list[np.ndarray] = []
        weights: list[np.ndarray] = []

        def link(ok: np.ndarray, a: np.ndarray, b: np.ndarray, cost: float) -> None:
            rows.append(a[ok])
            cols.append(b[ok])
            weights.append(np.full(int(ok.sum()), cost))

        link(free[:, :-1] & free[:, 1:], index[:, :-1], index[:, 1:], res)
        link(free[:-1, :] & free[1:, :], index[:-1, :], index[1:, :], res)
        square = free[:-1, :-1] & free[:-1, 1:] & free[1:, :-1] & free[1:, 1:]  # corners free too
        link(square, index[:-1, :-1], index[1:, 1:], res * math.sqrt(2))
        link(square, index[:-1, 1:], index[1:, :-1], res * math.sqrt(2))
        r, c, d = np.concatenate(rows), np.concatenate(cols), np.concatenate(weights)
        from scipy.sparse import coo_matrix

        self.matrix = coo_matrix((np.concatenate([d, d]), (np.concatenate([r, c]), np.concatenate([c, r]))),
                                 shape=(h * w, h * w)).tocsr()

    def _predecessors(self, source: int) -> np.ndarray:
        if source in self.searches:
            self.searches.move_to_end(source)
            return self.searches[source]
        check_deadline()
        from scipy.sparse.csgraph import dijkstra

        _, pred = dijkstra(self.matrix, directed=False, indices=source, return_predecessors=True)
        self.searches[source] = pred
        if len(self.searches) > _SOURCES:
            self.searches.popitem(last=False)
        return pred

    def between(self, a: XY, b: XY) -> PathPlan | None:
        world, grid = self.world, self.grid
        if not (world.is_free(a) and world.is_free(b)):
            return None
        if world.segment_free(a, b):
            return PathPlan.through((a, b))
        w = grid.width
        ra, ca = grid.cell(a)
        rb, cb = grid.cell(b)
        source, target = ra * w + ca, rb * w + cb
        pred = self._predecessors(source)
        if target != source and pred[target] < 0:
            return None
        cells = [target]
        while cells[-1] != source:
            cells.append(int(pred[cells[-1]]))
        centres = [grid.centre(k // w, k % w) for k in reversed(cells)]
        return PathPlan.through(shortcut([a, *centres, b], world.segment_free))


@dataclass
class _Entry:
    """What the cache keeps per map: the ground solver (built on first use) and answers."""

    solver: PolygonPaths | _Grid | None = None
    answers: dict[tuple[XY, XY], PathPlan | None] = field(default_factory=dict)


_CACHE: OrderedDict[str, _Entry] = OrderedDict()


class ShortestPaths:
    """Shortest collision-free paths on one map, shared through a process-wide cache."""

    def __init__(self, world: Map) -> None:
        self.map = world
        key = map_fingerprint(world)
        if key in _CACHE:
            _CACHE.move_to_end(key)
        else:
            _CACHE[key] = _Entry()
            if len(_CACHE) > _MAPS:
                _CACHE.popitem(last=False)
        self._entry = _CACHE[key]

    def _ground(self) -> PolygonPaths | _Grid:
        entry = self._entry
        if entry.solver is None:
            grid = self.map.occupancy
            entry.solver = _Grid(self.map, grid) if grid is not None else PolygonPaths(self.map)
        return entry.solver

    def between(self, a: Sequence[float], b: Sequence[float], aerial: bool = False) -> PathPlan | None:
        """The shortest free path from a to b (a straight line when aerial or in sight), or
        None when b cannot be reached from a."""
        p, q = _point(a), _point(b)
        if aerial or self.map.kind == "free" or p == q:
            return PathPlan.through((p, q))
        key, flip = ((p, q), False) if p <= q else ((q, p), True)  # one search serves both ways
        answers = self._entry.answers
        if key not in answers:
            answers[key] = self._ground().between(*key)
        plan = answers[key]
        return plan.reversed() if plan is not None and flip else plan

    def length(self, a: Sequence[float], b: Sequence[float], aerial: bool = False) -> float:
        """The length of ``between(a, b, aerial)`` in metres, ``math.inf`` when unreachable."""
        plan = self.between(a, b, aerial)
        return math.inf if plan is None else plan.length
