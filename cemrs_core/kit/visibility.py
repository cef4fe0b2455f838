"""The exact shortest paths of a polygon map: its visibility graph (``paths`` for the rest).

The convex obstacle corners, each pushed outward by a tiny margin, are the graph's nodes;
only lines tangent to the obstacles at both ends can carry a shortest path, so only those
edges are tested, all at once with numpy and the float operations of ``Map.segment_free``.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

from cemrs_core.kit.deadline import check_deadline
from cemrs_core.kit.dijkstra import all_pairs
from cemrs_core.kit.polyline import XY, PathPlan
from cemrs_core.space.geometry import point_in_polygon
from cemrs_core.space.maps import Map

SMALL_GRAPH = 100  # corners up to which the visibility graph is searched without scipy (~20 ms)
BOX_SLACK = 1e-6  # metres: a point this far outside an obstacle's box neither lies in it nor on its boundary


@dataclass
class PolygonPaths:
    """The visibility graph of one polygon map: corners, their shortest distances, and
    each query point's distances to every corner (all built on first use, with numpy).

    ``_blocked`` is ``Map.segment_free`` for many segments at once, with the same float
    operations in the same order (bounding-box test per obstacle, then the orientation
    tests of ``geometry.segments_intersect`` per edge), so a segment it lets through is
    exactly one ``segment_free`` accepts."""

    world: Map
    corners: np.ndarray = field(init=False)  # V x 2
    dist: np.ndarray = field(init=False)  # V x V shortest corner-to-corner lengths (inf: none)
    pred: np.ndarray = field(init=False)  # V x V Dijkstra predecessors (-9999: none)
    reach: dict[XY, tuple[np.ndarray, np.ndarray, np.ndarray]] = field(default_factory=dict)
    free: dict[XY, bool] = field(default_factory=dict)  # is_free of the query ends (they recur)

    def __post_init__(self) -> None:
        world = self.world
        x0, y0, x1, y1 = world.bounds
        margin = 1e-6 * max(1.0, x1 - x0, y1 - y0)
        widest = max((len(poly) for poly in world.polygons), default=1)
        # each obstacle's edges, padded with copies of its last edge (a repeat changes no answer)
        self._edges = np.array([[(*poly[i], *poly[(i + 1) % len(poly)]) for i in range(len(poly))]
                                + [(*poly[-1], *poly[0])] * (widest - len(poly)) for poly in world.polygons],
                               dtype=float).reshape(-1, widest, 4)
        self._boxes = np.array(world._boxes, dtype=float).reshape(-1, 4)
        found: dict[XY, tuple[float, float, float, float]] = {}
        for poly in world.polygons:
            for v, sides in _pushed_corners(poly, margin):
                found.setdefault(v, sides)
        nodes = [v for v in found if world.is_free(v)]
        self.corners = np.array(nodes, dtype=float).reshape(-1, 2)
        self._sides = np.array([found[v] for v in nodes], dtype=float).reshape(-1, 4)
        n = len(nodes)
        i, j, w = self.visible_edges()
        if n <= SMALL_GRAPH:
            self.dist, self.pred = all_pairs(n, i, j, w)
            return
        from scipy.sparse import csr_matrix  # scipy on first use: the CLI starts without it
        from scipy.sparse.csgraph import shortest_path

        graph = csr_matrix((w, (i, j)), shape=(n, n))
        self.dist, self.pred = shortest_path(graph, method="D", directed=False, return_predecessors=True)

    def visible_edges(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """The visibility graph's edges between corners (i < j) and their lengths."""
        i, j = np.triu_indices(len(self.corners), k=1)
        keep = self._tangent(i, self.corners[j]) & self._tangent(j, self.corners[i])
        i, j = i[keep], j[keep]
        ok = ~self._blocked(self.corners[i], self.corners[j])
        i, j = i[ok], j[ok]
        return i, j, np.hypot(*(self.corners[i] - self.corners[j]).T)

    def _tangent(self, k: np.ndarray, p: np.ndarray) -> np.ndarray:
        """Whether the line from corner k[r] to p[r] leaves both obstacle edges at that corner
        on one side: only such lines can carry a shortest path bending there."""
        c, s = self.corners[k], self._sides[k]
        dx, dy = p[:, 0] - c[:, 0], p[:, 1] - c[:, 1]
        one = dx * (s[:, 1] - c[:, 1]) - dy * (s[:, 0] - c[:, 0])
        two = dx * (s[:, 3] - c[:, 1]) - dy * (s[:, 2] - c[:, 0])
        return one * two >= 0

    def _blocked(self, a: np.ndarray, b: np.ndarray, touched: Sequence[int] = ()) -> np.ndarray:
        """Per segment a[k] b[k] (both ends free), whether ``Map.segment_free`` refuses it;
        ``touched``: obstacles whose boundary every a[k] lies on (within ``geometry``'s eps)."""
        out = ~(self._in_bounds(a) & self._in_bounds(b))
        box, widest = self._boxes, self._edges.shape[1]
        step = max(1, 1_000_000 // max(1, len(box)))
        for lo in range(0, len(a), step):
            check_deadline()
            sa, sb = a[lo:lo + step], b[lo:lo + step]
            # segment_free skips an obstacle whose box the segment's box misses
            near = ~((box[:, 2] < np.minimum(sa[:, :1], sb[:, :1])) | (box[:, 0] > np.maximum(sa[:, :1], sb[:, :1]))
                     | (box[:, 3] < np.minimum(sa[:, 1:], sb[:, 1:])) | (box[:, 1] > np.maximum(sa[:, 1:], sb[:, 1:])))
            rows, polys = np.nonzero(near)
            crosses = _meets_box(sa[rows], sb[rows], box[polys])  # no edge is near a box the segment misses
            rows, polys = rows[crosses], polys[crosses]
            if not len(rows):
                continue
            edges = self._edges[polys].reshape(-1, 4)
            seg = np.repeat(rows, widest)
            hit = _crossing(sa[seg], sb[seg], edges[:, :2], edges[:, 2:]).reshape(-1, widest).any(axis=1)
            if touched:
                hit |= np.isin(polys, touched)
            out[lo + np.unique(rows[hit])] = True
        return out

    def _in_bounds(self, p: np.ndarray) -> np.ndarray:
        x0, y0, x1, y1 = self.world.bounds
        return (x0 <= p[:, 0]) & (p[:, 0] <= x1) & (y0 <= p[:, 1]) & (p[:, 1] <= y1)

    def _reach(self, p: XY) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """For a free point p, per corner j: the length from p to j through the graph, the
        corner i it leaves p by on that way, and the straight length p -> j (inf: not in sight)."""
        if p not in self.reach:
            n = len(self.corners)
            # segment_free also refuses a segment from a point on an obstacle's boundary
            # (only an obstacle whose box holds p, to far more than geometry's eps, can touch it)
            x, y = p
            near = np.flatnonzero((self._boxes[:, 0] - BOX_SLACK <= x) & (x <= self._boxes[:, 2] + BOX_SLACK)
                                  & (self._boxes[:, 1] - BOX_SLACK <= y) & (y <= self._boxes[:, 3] + BOX_SLACK))
            touched = [int(k) for k in near if point_in_polygon(p, self.world.polygons[k])]
            ends = np.repeat([p], n, axis=0)
            seen = self._tangent(np.arange(n), ends)
            seen[seen] = ~self._blocked(ends[seen], self.corners[seen], touched)
            first = np.where(seen, np.hypot(self.corners[:, 0] - p[0], self.corners[:, 1] - p[1]), np.inf)
            total = first[:, None] + self.dist  # [i, j]: in sight to corner i, then on to j
            leave = np.argmin(total, axis=0)
            self.reach[p] = (total[leave, np.arange(n)], leave, first)
        return self.reach[p]

    def _free(self, p: XY) -> bool:
        if p not in self.free:
            self.free[p] = self.world.is_free(p)
        return self.free[p]

    def between(self, a: XY, b: XY) -> PathPlan | None:
        world = self.world
        if not (self._free(a) and self._free(b)):
            return None
        if world.segment_free(a, b):
            return PathPlan.through((a, b))
        via_a, leave_a, _ = self._reach(a)
        total = via_a + self._reach(b)[2]
        if not len(total) or not np.isfinite(total.min()):
            return None
        last = int(np.argmin(total))  # the first of equals: deterministic
        start = int(leave_a[last])
        chain = [last]
        while chain[-1] != start:
            chain.append(int(self.pred[start, chain[-1]]))
        return PathPlan.through([a, *(tuple(self.corners[k]) for k in reversed(chain)), b])


def _meets_box(a: np.ndarray, b: np.ndarray, box: np.ndarray) -> np.ndarray:
    """Whether segment a[r] b[r] meets box[r] (x0, y0, x1, y1) grown by far more than the
    eps of ``geometry`` (a slab test): a segment that misses it touches none of its edges."""
    grow = 1e-6 * (1.0 + np.abs(box).max(axis=1))
    lo, hi = np.zeros(len(a)), np.ones(len(a))
    for axis in (0, 1):
        d = b[:, axis] - a[:, axis]
        low, high = box[:, axis] - grow - a[:, axis], box[:, axis + 2] + grow - a[:, axis]
        flat = d == 0
        with np.errstate(divide="ignore", invalid="ignore"):
            t1, t2 = low / d, high / d
        lo = np.where(flat, np.where((low <= 0) & (high >= 0), lo, 2.0), np.maximum(lo, np.minimum(t1, t2)))
        hi = np.where(flat, hi, np.minimum(hi, np.maximum(t1, t2)))
    return lo <= hi


def _crossing(a: np.ndarray, b: np.ndarray, c: np.ndarray, d: np.ndarray) -> np.ndarray:
    """``geometry.segments_intersect`` row by row, with its float operations."""
    def orient(p: np.ndarray, q: np.ndarray, r: np.ndarray) -> np.ndarray:
        return (q[:, 0] - p[:, 0]) * (r[:, 1] - p[:, 1]) - (q[:, 1] - p[:, 1]) * (r[:, 0] - p[:, 0])

    o1, o2, o3, o4 = orient(a, b, c), orient(a, b, d), orient(c, d, a), orient(c, d, b)
    hit = ((o1 > 0) != (o2 > 0)) & ((o3 > 0) != (o4 > 0)) & (o1 * o2 != 0) & (o3 * o4 != 0)
    for o, p, s, t in ((o1, c, a, b), (o2, d, a, b), (o3, a, c, d), (o4, b, c, d)):
        zero = o == 0
        if zero.any():
            hit |= zero & _on_segment(p, s, t)
    return hit


def _on_segment(p: np.ndarray, a: np.ndarray, b: np.ndarray, eps: float = 1e-9) -> np.ndarray:
    """``geometry._on_segment`` row by row."""
    cross = (b[:, 0] - a[:, 0]) * (p[:, 1] - a[:, 1]) - (b[:, 1] - a[:, 1]) * (p[:, 0] - a[:, 0])
    ok = np.abs(cross) <= eps * np.maximum(1.0, np.abs(b[:, 0] - a[:, 0]) + np.abs(b[:, 1] - a[:, 1]))
    return (ok & (np.minimum(a[:, 0], b[:, 0]) - eps <= p[:, 0]) & (p[:, 0] <= np.maximum(a[:, 0], b[:, 0]) + eps)
            & (np.minimum(a[:, 1], b[:, 1]) - eps <= p[:, 1]) & (p[:, 1] <= np.maximum(a[:, 1], b[:, 1]) + eps))


def _pushed_corners(poly: Sequence[XY], margin: float) -> list[tuple[XY, tuple[float, float, float, float]]]:
    """The polygon's convex corners, each moved ``margin`` clear of both its edges, with the
    corner's two neighbours (x, y, x, y)."""
    n = len(poly)
    area2 = sum(poly[i][0] * poly[(i + 1) % n][1] - poly[(i + 1) % n][0] * poly[i][1] for i in range(n))
    sign = 1.0 if area2 > 0 else -1.0  # counter-clockwise: outward normals point right of edges
    out: list[tuple[XY, tuple[float, float, float, float]]] = []
    for i in range(n):
        p, v, q = poly[i - 1], poly[i], poly[(i + 1) % n]
        e1, e2 = (v[0] - p[0], v[1] - p[1]), (q[0] - v[0], q[1] - v[1])
        cross = e1[0] * e2[1] - e1[1] * e2[0]
        l1, l2 = math.hypot(*e1), math.hypot(*e2)
        if sign * cross <= 0 or l1 == 0 or l2 == 0:
            continue  # reflex or straight corner: a shortest path never bends there
        n1 = (sign * e1[1] / l1, -sign * e1[0] / l1)
        n2 = (sign * e2[1] / l2, -sign * e2[0] / l2)
        # v + t (n1 + n2) lies t (1 + n1.n2) from both edge lines; sharp corners capped
        t = margin / max(1.0 + n1[0] * n2[0] + n1[1] * n2[1], 0.1)
        out.append(((v[0] + t * (n1[0] + n2[0]), v[1] + t * (n1[1] + n2[1])), (*p, *q)))
    return out
