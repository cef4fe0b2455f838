"""Motion plans as polylines, a deterministic way to pull a free polyline tight (the core's
straight ``shortcut`` and a pull towards each chord), the map protocol and seed derivation
(nothing here imports OMPL)."""

from __future__ import annotations

import hashlib
import math
import struct
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Protocol

from cemrs_core.plugin import shortcut

XY = tuple[float, float]
SegmentFree = Callable[[XY, XY], bool]


class FreeSpace(Protocol):
    """The two questions a map answers: the only geometry the planner uses."""

    @property
    def bounds(self) -> tuple[float, float, float, float]: ...

    def is_free(self, p: XY) -> bool: ...

    def segment_free(self, a: XY, b: XY) -> bool: ...


def derive_seed(seed: int, *values: float) -> int:
    """A positive 31-bit seed from the planner seed and the numbers naming a computation."""
    raw = struct.pack(f"<q{len(values)}d", seed, *values)
    return int.from_bytes(hashlib.blake2b(raw, digest_size=4).digest(), "little") % (2**31 - 2) + 1


@dataclass(frozen=True)
class MotionPlan:
    """A polyline from its first point to its last, and its length in metres."""

    path: tuple[XY, ...]
    length: float

    @classmethod
    def straight(cls, a: XY, b: XY) -> MotionPlan:
        return cls((a, b), math.dist(a, b))

    @classmethod
    def through(cls, points: Sequence[XY]) -> MotionPlan:
        return cls(tuple(points), polyline_length(points))

    def reversed(self) -> MotionPlan:
        return MotionPlan(tuple(reversed(self.path)), self.length)


def polyline_length(points: Sequence[XY]) -> float:
    return sum(math.dist(points[i], points[i + 1]) for i in range(len(points) - 1))


def all_free(points: Sequence[XY], segment_free: SegmentFree) -> bool:
    return all(segment_free(points[i], points[i + 1]) for i in range(len(points) - 1))


def tighten(points: Sequence[XY], segment_free: SegmentFree, rounds: int = 3, steps: int = 8) -> list[XY]:
    """Shorten a free polyline, keeping its ends and every segment free.

    Greedy shortcuts (from each vertex to the farthest one in sight), then rounds of
    pulling each inner vertex towards the chord of its neighbours (bisection on how far it
    may move), each followed by shortcuts. Only ``segment_free`` is consulted, so the
    result is free wherever the input was.
    """
    pts = shortcut(points, segment_free)
    for _ in range(rounds):
        moved = False
        for i in range(1, len(pts) - 1):
            u, v, w = pts[i - 1], pts[i], pts[i + 1]
            target = _closest_on_segment(v, u, w)
            lo, hi = 0.0, 1.0
            for _ in range(steps):
                mid = (lo + hi) / 2
                p = _lerp(v, target, mid)
                if segment_free(u, p) and segment_free(p, w):
                    lo = mid
                else:
                    hi = mid
            if lo > 0:
                pts[i] = _lerp(v, target, lo)
                moved = True
        pts = shortcut(pts, segment_free)
        if not moved:
            break
    return pts


def _lerp(a: XY, b: XY, t: float) -> XY:
    return (a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]))


def _closest_on_segment(p: XY, a: XY, b: XY) -> XY:
    dx, dy = b[0] - a[0], b[1] - a[1]
    den = dx * dx + dy * dy
    t = 0.0 if den == 0 else max(0.0, min(1.0, ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / den))
    return (a[0] + t * dx, a[1] + t * dy)
