"""ShortestPaths: exact lengths among polygons, tight free paths on grids, straight flights."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from cemrs_core.kit.paths import PathPlan, ShortestPaths, map_fingerprint
from cemrs_core.model.domain import Map
from cemrs_core.scenarios.loader import load_scenario

BLOCK = {"bounds": [0, 0, 100, 100], "obstacles": [{"rect": [40, 40, 20, 20]}]}


def _free(world: Map, plan: PathPlan) -> bool:
    return all(world.segment_free(plan.path[i], plan.path[i + 1]) for i in range(len(plan.path) - 1))


def _grid_map(folder: Path, pixels: np.ndarray, resolution: float = 1.0) -> Map:
    """A ROS map_server YAML and binary PGM (row 0 at the top; 0 is occupied)."""
    folder.mkdir(parents=True, exist_ok=True)
    h, w = pixels.shape
    (folder / "m.pgm").write_bytes(f"P5\n{w} {h}\n255\n".encode() + pixels.astype(np.uint8).tobytes())
    (folder / "m.yaml").write_text(f"image: m.pgm\nresolution: {resolution}\norigin: [0.0, 0.0, 0.0]\n"
                                   "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n")
    return Map.model_validate({"grid": str(folder / "m.yaml")})


def test_around_a_square_the_path_bends_at_its_two_corners_and_is_exactly_shortest() -> None:
    world = Map.model_validate(BLOCK)
    plan = ShortestPaths(world).between((30, 50), (70, 50))
    assert plan is not None and _free(world, plan)
    assert plan.path[0] == (30.0, 50.0) and plan.path[-1] == (70.0, 50.0) and len(plan.path) == 4
    exact = 2 * math.hypot(10, 10) + 20  # over (40, 60) and (60, 60), or under: the same length
    assert exact <= plan.length < exact + 1e-3


def test_in_sight_the_path_is_the_straight_segment_and_aerial_robots_fly_over() -> None:
    paths = ShortestPaths(Map.model_validate(BLOCK))
    assert paths.between((10, 10), (90, 20)) == PathPlan(((10.0, 10.0), (90.0, 20.0)), math.hypot(80, 10))
    over = paths.between((30, 50), (70, 50), aerial=True)
    assert over == PathPlan(((30.0, 50.0), (70.0, 50.0)), 40.0)
    assert paths.length((30, 50), (70, 50), aerial=True) < paths.length((30, 50), (70, 50))


def test_the_way_back_is_the_same_path_reversed() -> None:
    paths = ShortestPaths(Map.model_validate(BLOCK))
    there, back = paths.between((30, 45), (75, 58)), paths.between((75, 58), (30, 45))
    assert there is not None and back is not None
    assert back.path == tuple(reversed(there.path)) and back.length == there.length


def test_an_enclosed_point_is_unreachable_for_ground_robots_only() -> None:
    walls = [{"rect": [40, 40, 20, 2]}, {"rect": [40, 58, 20, 2]}, {"rect": [40, 40, 2, 20]}, {"rect": [58, 40, 2, 20]}]
    world = Map.model_validate({"bounds": [0, 0, 100, 100], "obstacles": walls})
    paths = ShortestPaths(world)
    assert paths.between((10, 10), (50, 50)) is None
    assert paths.length((10, 10), (50, 50)) == math.inf
    assert paths.length((10, 10), (50, 50), aerial=True) == pytest.approx(math.hypot(40, 40))


def test_every_answer_on_sar_maps_is_free_and_no_shorter_than_the_straight_line() -> None:
    for name in ("sar-1", "sar-4"):
        domain = load_scenario(name)
        paths = ShortestPaths(domain.map)
        points = [r.start for r in domain.robots] + [t.origin for t in domain.tasks] + [t.end for t in domain.tasks]
        for a in points:
            for b in points:
                plan = paths.between(a, b)
                assert plan is not None and _free(domain.map, plan), (name, a, b)
                assert plan.length >= math.dist(a, b) - 1e-9
                steps = zip(plan.path, plan.path[1:], strict=False)
                assert math.isclose(plan.length, sum(math.dist(p, q) for p, q in steps))


def test_equal_maps_share_one_cache_entry_and_answers_repeat() -> None:
    a, b = Map.model_validate(BLOCK), Map.model_validate(BLOCK)
    assert a is not b and map_fingerprint(a) == map_fingerprint(b)
    first = ShortestPaths(a).between((30, 50), (70, 51))
    assert ShortestPaths(b).between((30, 50), (70, 51)) is first  # computed once per process
    moved = Map.model_validate({**BLOCK, "obstacles": [{"rect": [40, 40, 20, 21]}]})
    assert map_fingerprint(moved) != map_fingerprint(a)


def test_a_grid_path_goes_around_occupied_cells_and_is_pulled_tight(tmp_path: Path) -> None:
    px = np.full((10, 20), 255, dtype=np.uint8)
    px[2:7, 8:13] = 0  # occupied: x in [8, 13), y in [3, 8)
    world = _grid_map(tmp_path, px)
    plan = ShortestPaths(world).between((6.5, 5.5), (14.5, 5.5))
    assert plan is not None and _free(world, plan)
    # the any-angle shortest path touches the block's corners (8, 8) and (13, 8):
    corner = 2 * math.hypot(1.5, 2.5) + 5
    assert corner <= plan.length <= corner + 2.0
    assert len(plan.path) <= 5  # a handful of bends, not one per cell


def test_grid_moves_never_squeeze_between_two_occupied_corner_cells(tmp_path: Path) -> None:
    px = np.full((4, 4), 255, dtype=np.uint8)
    px[0:2, 0:2] = 0  # x, y in [0, 2) x [2, 4) occupied ...
    px[2:4, 2:4] = 0  # ... and [2, 4) x [0, 2): the two free squares meet only at the corner (2, 2)
    paths = ShortestPaths(_grid_map(tmp_path, px))
    assert paths.between((0.5, 1.2), (3.5, 2.5)) is None  # not in sight, and no cell move joins them
    assert paths.between((0.5, 0.5), (3.5, 3.5)) == PathPlan(((0.5, 0.5), (3.5, 3.5)), math.hypot(3, 3))


def test_a_wall_across_the_grid_leaves_the_far_side_unreachable(tmp_path: Path) -> None:
    px = np.full((6, 10), 255, dtype=np.uint8)
    px[:, 5] = 0
    paths = ShortestPaths(_grid_map(tmp_path, px))
    assert paths.between((1.5, 1.5), (8.5, 4.5)) is None
    assert paths.length((1.5, 1.5), (8.5, 4.5), aerial=True) == pytest.approx(math.hypot(7, 3))


@pytest.mark.parametrize("seed", range(3))
def test_small_visibility_graphs_get_scipys_shortest_paths_without_scipy(seed: int) -> None:
    # a town map (fewer than SMALL_GRAPH corners) is searched in plain Python: the lengths and
    # the predecessors must be scipy's, so every plan stays the same to the last bit
    from scipy.sparse import csr_matrix
    from scipy.sparse.csgraph import shortest_path

    from cemrs_core.kit.dijkstra import all_pairs
    from cemrs_core.kit.visibility import SMALL_GRAPH, PolygonPaths
    from cemrs_core.scenarios.generate import sar_problem

    for world in (load_scenario(f"sar-{seed + 1}").map, load_scenario(f"sar-{seed + 4}").map,
                  sar_problem(4, 7, seed).map):
        g = PolygonPaths(world)
        n = len(g.corners)
        assert n <= SMALL_GRAPH
        i, j, w = g.visible_edges()
        dist, pred = shortest_path(csr_matrix((w, (i, j)), shape=(n, n)), method="D", directed=False,
                                   return_predecessors=True)
        mine = all_pairs(n, i, j, w)
        assert np.array_equal(mine[0], dist) and np.array_equal(mine[1], pred)
        assert np.array_equal(g.dist, dist)
