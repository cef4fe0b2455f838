"""A path answer: a collision-free polyline and its length (``paths``, ``visibility``)."""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

XY = tuple[float, float]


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
