"""segment_free on a grid: the cells a segment passes through, exactly."""

from __future__ import annotations

import random
from pathlib import Path

import numpy as np
from gridmap_files import wall_pixels, write_map

from cemrs_core.space.geometry import segment_hits_polygon
from cemrs_core.space.grid import OccupancyGrid, load_grid


def test_a_segment_through_the_wall_is_blocked_and_one_below_it_is_not(tmp_path: Path) -> None:
    grid = load_grid(write_map(tmp_path, wall_pixels()))
    assert not grid.segment_free((1.5, 4.5), (8.5, 4.5))
    assert grid.segment_free((1.5, 1.5), (8.5, 1.5))
    assert grid.segment_free((1.5, 1.2), (8.5, 1.9))
    # leaves the free bottom row diagonally, clipping the wall's lowest cell only near its corner
    assert not grid.segment_free((4.0, 1.0), (6.0, 2.2))
    assert grid.segment_free((4.0, 1.0), (6.0, 1.99))


def test_a_segment_ending_in_an_occupied_cell_or_outside_is_blocked(tmp_path: Path) -> None:
    grid = load_grid(write_map(tmp_path, wall_pixels()))
    assert not grid.segment_free((3.5, 3.5), (5.5, 3.5))
    assert not grid.segment_free((3.5, 1.5), (12.0, 1.5))
    assert grid.segment_free((3.5, 1.5), (3.5, 1.5))


def _reference(grid: OccupancyGrid, a: tuple[float, float], b: tuple[float, float]) -> bool:
    """Brute force: the segment against every occupied cell as a polygon."""
    if not (grid.is_free(a) and grid.is_free(b)):
        return False
    res, (x0, y0) = grid.resolution, grid.origin
    eps = 1e-9
    for r, c in zip(*np.nonzero(grid.occupied), strict=True):
        up = grid.height - 1 - int(r)
        cx, cy = x0 + int(c) * res, y0 + up * res
        square = [(cx + eps, cy + eps), (cx + res - eps, cy + eps), (cx + res - eps, cy + res - eps),
                  (cx + eps, cy + res - eps)]
        if segment_hits_polygon(a, b, square):
            return False
    return True


def test_agrees_with_brute_force_on_random_segments() -> None:
    rng = np.random.default_rng(7)
    grid = OccupancyGrid(rng.random((9, 12)) < 0.15, resolution=0.7, origin=(-2.0, 3.0))
    x0, y0, x1, y1 = grid.bounds
    pick = random.Random(3)
    agree = blocked = 0
    for _ in range(1500):
        a = (pick.uniform(x0, x1), pick.uniform(y0, y1))
        b = (pick.uniform(x0, x1), pick.uniform(y0, y1))
        if pick.random() < 0.3:  # short segments too
            b = (a[0] + pick.uniform(-1, 1), a[1] + pick.uniform(-1, 1))
        expected = _reference(grid, a, b)
        assert grid.segment_free(a, b) == expected, (a, b)
        agree += 1
        blocked += not expected
    assert 200 < blocked < agree - 200  # both answers were exercised


def test_nearest_free_stays_in_the_main_free_region() -> None:
    occ = np.zeros((5, 9), dtype=bool)
    occ[:, 3] = True  # a full-height wall: a pocket of 3 columns left, 5 columns right
    occ[2, 1] = True
    grid = OccupancyGrid(occ, resolution=1.0, origin=(0.0, 0.0))
    assert grid.nearest_free((6.5, 2.5)) == (6.5, 2.5)
    assert grid.nearest_free((3.5, 2.5)) == (4.5, 2.5)  # off the wall, into the larger region
    assert grid.nearest_free((1.5, 2.5)) == (4.5, 2.5)  # the small pocket is cut off
