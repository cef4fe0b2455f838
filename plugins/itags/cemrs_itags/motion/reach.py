"""Which points can reach which: free space split into components, decided before OMPL.

A ground query the roadmap cannot answer is first put to this test, so that a point
walled in by obstacles costs no OMPL time-out:

- **grid maps**: the grid's own cells. Free cells are labelled into 8-connected
  components (``scipy.ndimage.label``); the grid's ``segment_free`` lets a segment pass
  where two occupied cells meet only at a corner, so two points are connected exactly when
  their cells share a component, and no passage is ever cut.
- **other maps**: a raster of about ``cells`` cells. A cell is free when its centre is
  (``is_free``); two neighbouring free cells are joined only when the segment between
  their centres is free (``segment_free``; a diagonal is checked only when neither way
  round the corner joins them), so a wall thinner than a cell still separates, and two
  cells of one component are joined by a free polyline through their centres. A passage
  narrower than about one cell may be cut (raise ``raster_cells`` then). A point belongs
  to the component of the nearest cell centre (within two cells) it sees in a straight
  line; a point that sees none is not decided by the raster.

``Reachability`` adds what the planner learnt: a path found joins two classes of points,
a search that failed separates them, so no pair already known to be unreachable (or in
the same class as one) is planned again. ``path`` gives a free polyline through the
raster between two points of one component: on a grid map the path itself (exact, and no
OMPL time limit), elsewhere the fallback when RRT-Connect finds none.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Protocol

import numpy as np
from scipy import ndimage
from scipy.sparse import coo_matrix, csr_matrix
from scipy.sparse.csgraph import connected_components, dijkstra

XY = tuple[float, float]
EIGHT = np.ones((3, 3), dtype=int)


class Grid(Protocol):
    """The part of ``cemrs_core.space.grid.OccupancyGrid`` read here."""

    occupied: np.ndarray
    height: int
    width: int

    def cell(self, p: XY) -> tuple[int, int]: ...
    def centre(self, row: int, col: int) -> XY: ...
    def is_free(self, p: XY) -> bool: ...


class FreeSpaceComponents:
    """Connected components of the free space of one map (see the module docstring)."""

    def __init__(
        self,
        bounds: tuple[float, float, float, float],
        is_free: Callable[[XY], bool],
        segment_free: Callable[[XY, XY], bool],
        cells: int,
        grid: Grid | None = None,
    ) -> None:
        self._is_free = is_free
        self._segment_free = segment_free
        self._grid = grid
        self._graph: csr_matrix | None = None
        self._trees: dict[int, np.ndarray] = {}  # source cell -> Dijkstra predecessors
        self.exact = grid is not None  # components (and paths) are those of the map itself
        if grid is not None:
            free = ~np.asarray(grid.occupied, dtype=bool)
            self._labels = ndimage.label(free, structure=EIGHT)[0]
            self.cell = 0.0
            return
        x0, y0, x1, y1 = bounds
        self._origin = (x0, y0)
        self.cell = math.sqrt((x1 - x0) * (y1 - y0) / cells)
        self._nx = max(1, math.ceil((x1 - x0) / self.cell))
        self._ny = max(1, math.ceil((y1 - y0) / self.cell))
        free = np.array([[is_free(self._centre(i, j)) for j in range(self._ny)]
                         for i in range(self._nx)], dtype=bool).reshape(self._nx, self._ny)
        self._edges = self._raster_edges(free)
        n = self._nx * self._ny
        graph = coo_matrix((np.ones(len(self._edges)), (self._edges[:, 0], self._edges[:, 1])),
                           shape=(n, n)) if len(self._edges) else coo_matrix((n, n))
        _, comp = connected_components(graph, directed=False)
        self._labels = np.where(free.ravel(), comp + 1, 0).reshape(self._nx, self._ny)

    def _centre(self, i: int, j: int) -> XY:
        return (self._origin[0] + (i + 0.5) * self.cell, self._origin[1] + (j + 0.5) * self.cell)

    def _raster_edges(self, free: np.ndarray) -> np.ndarray:
        """Pairs of flat cell indices (i * ny + j) whose centres see each other."""
        nx, ny = self._nx, self._ny
        sees = self._segment_free
        right = np.zeros((nx, ny), dtype=bool)  # (i, j) - (i + 1, j)
        up = np.zeros((nx, ny), dtype=bool)  # (i, j) - (i, j + 1)
        edges: list[tuple[int, int]] = []
        for i in range(nx):
            for j in range(ny):
                if not free[i, j]:
                    continue
                c = self._centre(i, j)
                if i + 1 < nx and free[i + 1, j] and sees(c, self._centre(i + 1, j)):
                    right[i, j] = True
                    edges.append((i * ny + j, (i + 1) * ny + j))
                if j + 1 < ny and free[i, j + 1] and sees(c, self._centre(i, j + 1)):
                    up[i, j] = True
                    edges.append((i * ny + j, i * ny + j + 1))
        for i in range(nx - 1):
            for j in range(ny - 1):
                # (i, j) - (i + 1, j + 1), unless joined round the corner already
                if (free[i, j] and free[i + 1, j + 1]
                        and not (right[i, j] and up[i + 1, j]) and not (up[i, j] and right[i, j + 1])
                        and sees(self._centre(i, j), self._centre(i + 1, j + 1))):
                    edges.append((i * ny + j, (i + 1) * ny + j + 1))
                # (i + 1, j) - (i, j + 1)
                if (free[i + 1, j] and free[i, j + 1]
                        and not (right[i, j] and up[i, j]) and not (up[i + 1, j] and right[i, j + 1])
                        and sees(self._centre(i + 1, j), self._centre(i, j + 1))):
                    edges.append(((i + 1) * ny + j, i * ny + j + 1))
        return np.array(edges, dtype=np.int64).reshape(-1, 2)

    def _cell_of(self, p: XY) -> tuple[int, int] | None:
        """The raster cell p belongs to (see the module docstring), or None."""
        if self._grid is not None:
            if not self._grid.is_free(p):
                return None
            return self._grid.cell(p)
        i = min(self._nx - 1, max(0, int((p[0] - self._origin[0]) / self.cell)))
        j = min(self._ny - 1, max(0, int((p[1] - self._origin[1]) / self.cell)))
        near = sorted(
            ((a, b) for a in range(i - 2, i + 3) for b in range(j - 2, j + 3)
             if 0 <= a < self._nx and 0 <= b < self._ny and self._labels[a, b]),
            key=lambda c: (math.dist(p, self._centre(*c)), c),
        )
        for a, b in near:
            if self._segment_free(p, self._centre(a, b)):
                return (a, b)
        return None

    def component(self, p: XY) -> int | None:
        """The component of a free point, or None when the raster cannot tell."""
        cell = self._cell_of(p)
        return None if cell is None else int(self._labels[cell])

    def pocket(self, p: XY) -> tuple[float, float, float, float] | None:
        """For a point the raster cannot place: a window of a few cells around it, rastered
        100 times finer, when p's component there touches none of its borders (p is walled
        in, within the window); else None."""
        if self._grid is not None or self._cell_of(p) is not None:
            return None
        x0, y0 = self._origin
        x1, y1 = x0 + self._nx * self.cell, y0 + self._ny * self.cell
        r = 2.5 * self.cell
        window = (max(x0, p[0] - r), max(y0, p[1] - r), min(x1, p[0] + r), min(y1, p[1] + r))
        local = FreeSpaceComponents(window, self._is_free, self._segment_free, 900)
        mine = local.component(p)
        if mine is None:
            return None
        lab = local._labels
        border = {*lab[0, :].tolist(), *lab[-1, :].tolist(), *lab[:, 0].tolist(), *lab[:, -1].tolist()}
        return None if mine in border else window

    def separated(self, a: XY, b: XY) -> bool:
        """True when a and b lie in different known components (so b is unreachable)."""
        ca, cb = self.component(a), self.component(b)
        return ca is not None and cb is not None and ca != cb

    def path(self, a: XY, b: XY) -> list[XY] | None:
        """A free polyline a -> cell centres -> b when both lie in one component."""
        ca, cb = self._cell_of(a), self._cell_of(b)
        if ca is None or cb is None or self._labels[ca] != self._labels[cb]:
            return None
        shape = self._labels.shape
        graph = self._cell_graph()
        src, dst = int(np.ravel_multi_index(ca, shape)), int(np.ravel_multi_index(cb, shape))
        if src not in self._trees:
            self._trees[src] = dijkstra(graph, directed=False, indices=src,
                                        return_predecessors=True)[1]
        pred = self._trees[src]
        chain = [dst]
        while chain[-1] != src:
            chain.append(int(pred[chain[-1]]))
        cells = (np.unravel_index(k, shape) for k in reversed(chain))
        centre = self._grid.centre if self._grid is not None else self._centre
        return [a, *(centre(int(r), int(c)) for r, c in cells), b]

    def _cell_graph(self) -> csr_matrix:
        """The weighted graph of the cells whose centres see each other (built on first use)."""
        if self._graph is None:
            shape = self._labels.shape
            if self._grid is None:
                edges = self._edges
            else:  # 8-neighbours in one component of the grid see each other
                pairs = []
                flat = np.arange(self._labels.size).reshape(shape)
                for dr, dc in ((0, 1), (1, 0), (1, 1), (1, -1)):
                    r0, r1 = max(0, -dr), shape[0] - max(0, dr)
                    c0, c1 = max(0, -dc), shape[1] - max(0, dc)
                    here = self._labels[r0:r1, c0:c1]
                    there = self._labels[r0 + dr:r1 + dr, c0 + dc:c1 + dc]
                    keep = (here > 0) & (here == there)
                    pairs.append(np.stack([flat[r0:r1, c0:c1][keep],
                                           flat[r0 + dr:r1 + dr, c0 + dc:c1 + dc][keep]], axis=1))
                edges = np.concatenate(pairs)
            rc = np.stack(np.unravel_index(edges.ravel(), shape), axis=1).reshape(-1, 2, 2)
            weights = np.hypot(*(rc[:, 0] - rc[:, 1]).T.astype(float)) if len(edges) else []
            n = self._labels.size
            self._graph = coo_matrix((weights, (edges[:, 0], edges[:, 1])), shape=(n, n)).tocsr()
        return self._graph


class Reachability:
    """The raster's components, refined by what the planner found (joins and failures).

    A point's class is its raster component, or the point itself when the raster cannot
    place it. Classes are kept in a union-find: a path found joins two classes, a failed
    search records that they are separated."""

    def __init__(self, components: FreeSpaceComponents) -> None:
        self.components = components
        self._parent: dict[tuple[object, ...], tuple[object, ...]] = {}
        self._apart: list[tuple[tuple[object, ...], tuple[object, ...]]] = []
        self._pockets: dict[XY, tuple[float, float, float, float] | None] = {}

    def _key(self, p: XY) -> tuple[object, ...]:
        c = self.components.component(p)
        return self._root(("point", p) if c is None else ("component", c))

    def decide(self, a: XY, b: XY) -> bool | None:
        """True: a reaches b; False: it cannot; None: not known yet."""
        if self.components.separated(a, b):
            return False
        for p, q in ((a, b), (b, a)):
            if p not in self._pockets:
                self._pockets[p] = self.components.pocket(p)
            w = self._pockets[p]
            if w is not None and not (w[0] <= q[0] <= w[2] and w[1] <= q[1] <= w[3]):
                return False  # p is walled in, and q lies outside its walls
        ka, kb = self._key(a), self._key(b)
        if ka == kb:
            return True
        for x, y in self._apart:
            if {self._root(x), self._root(y)} == {ka, kb}:
                return False
        return None

    def record(self, a: XY, b: XY, found: bool) -> None:
        ka, kb = self._key(a), self._key(b)
        if found and ka != kb:
            self._parent[ka] = kb
        elif not found:
            self._apart.append((ka, kb))

    def _root(self, key: tuple[object, ...]) -> tuple[object, ...]:
        while key in self._parent:
            key = self._parent[key]
        return key
