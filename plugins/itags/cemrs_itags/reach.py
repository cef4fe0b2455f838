"""A quick test of unreachability: free space rasterised and split into components.

Before OMPL is asked for a path between two points whose straight segment is blocked,
the map's free space is sampled at the centres of a grid of about ``cells`` cells (with
``map.is_free`` only) and the free cells are labelled into 8-connected components with
``scipy.ndimage.label``. Two points whose cells lie in different components are taken as
unreachable at once, so a point walled in by obstacles costs no OMPL time-out per query.
A passage narrower than about one cell may be missed (the points then look unreachable):
raise ``raster_cells`` for maps with narrow corridors.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np
from scipy import ndimage

XY = tuple[float, float]


class FreeSpaceComponents:
    """Connected components of the rasterised free space of one map."""

    def __init__(
        self,
        bounds: tuple[float, float, float, float],
        is_free: Callable[[XY], bool],
        segment_free: Callable[[XY, XY], bool],
        cells: int,
    ) -> None:
        x0, y0, x1, y1 = bounds
        self._origin = (x0, y0)
        self.cell = math.sqrt((x1 - x0) * (y1 - y0) / cells)
        self._nx = max(1, math.ceil((x1 - x0) / self.cell))
        self._ny = max(1, math.ceil((y1 - y0) / self.cell))
        self._segment_free = segment_free
        free = np.zeros((self._nx, self._ny), dtype=bool)
        for i in range(self._nx):
            for j in range(self._ny):
                free[i, j] = is_free(self._centre(i, j))
        labels, _ = ndimage.label(free, structure=np.ones((3, 3), dtype=int))
        self._labels = labels

    def _centre(self, i: int, j: int) -> XY:
        return (self._origin[0] + (i + 0.5) * self.cell, self._origin[1] + (j + 0.5) * self.cell)

    def component(self, p: XY) -> int | None:
        """The component of a free point: of its cell, else of a neighbouring cell it sees.

        None when no nearby cell centre is free and in sight (the test then says nothing).
        """
        i = min(self._nx - 1, max(0, int((p[0] - self._origin[0]) / self.cell)))
        j = min(self._ny - 1, max(0, int((p[1] - self._origin[1]) / self.cell)))
        if self._labels[i, j] and self._segment_free(p, self._centre(i, j)):
            return int(self._labels[i, j])
        near = sorted(
            ((a, b) for a in range(i - 1, i + 2) for b in range(j - 1, j + 2)
             if 0 <= a < self._nx and 0 <= b < self._ny and self._labels[a, b]),
            key=lambda c: (math.dist(p, self._centre(*c)), c),
        )
        for a, b in near:
            if self._segment_free(p, self._centre(a, b)):
                return int(self._labels[a, b])
        return None

    def separated(self, a: XY, b: XY) -> bool:
        """True when a and b lie in different known components (so b is unreachable)."""
        ca, cb = self.component(a), self.component(b)
        return ca is not None and cb is not None and ca != cb
