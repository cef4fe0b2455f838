"""A path answer: a collision-free polyline and its length (``paths``, ``visibility``), and
pulling a free polyline tight by straight shortcuts (the grid maps' paths, ITAGS' motion plans)."""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass

XY = tuple[float, float]
SegmentFree = Callable[[XY, XY], bool]  # whether the straight segment between two points is free


@dataclass(frozen=True)
class PathPlan:
    """A collision-free polyline from its first point to its last, and its length (m)."""

    path: tuple[XY, ...]
    length: float

    @classmethod
    def through(cls, points: Sequence[XY]) -> PathPlan:
        pts = tuple((float(p[0]), float(p[1])) for p in points)
        return cls(pts, sum(math.dist(pts[i], pts[i + 1]) for i in range(len(pts) - 1)))

    def reversed(self) -> PathPlan:
        return PathPlan(tuple(reversed(self.path)), self.length)


def shortcut(points: Sequence[XY], segment_free: SegmentFree) -> list[XY]:
    """From each kept vertex, jump to the farthest later vertex in straight sight.

    Each jump replaces a free sub-polyline by a free chord, so the result is free wherever
    the input was and, by the triangle inequality, never longer."""
    out = [points[0]]
    i = 0
    while i < len(points) - 1:
        j = len(points) - 1
        while j > i + 1 and not segment_free(points[i], points[j]):
            j -= 1
        out.append(points[j])
        i = j
    return out
