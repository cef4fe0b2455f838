"""Grid maps: the motion cache knows a grid by its cells, and reachability uses the grid's
own cells (so a passage one cell wide stays open)."""

from __future__ import annotations

import math
import os
import shutil
from pathlib import Path
from typing import Any

import numpy as np

from cemrs_core.plugin import Domain
from cemrs_core.testing import check_solution
from cemrs_itags.motion.planner import map_fingerprint
from cemrs_itags.motion.reach import FreeSpaceComponents
from cemrs_itags.planner import ItagsPlanner


def write_grid(folder: Path, pixels: np.ndarray, resolution: float, name: str = "map") -> Path:
    """A ROS map_server YAML and its binary PGM (255 free, 0 occupied)."""
    folder.mkdir(parents=True, exist_ok=True)
    h, w = pixels.shape
    pgm = folder / f"{name}.pgm"
    before = pgm.stat().st_mtime_ns if pgm.exists() else None
    pgm.write_bytes(f"P5\n{w} {h}\n255\n".encode() + pixels.astype(np.uint8).tobytes())
    if before is not None:  # an edit: make sure the file's stamp moves on
        os.utime(pgm, ns=(before + 10**9, before + 10**9))
    yml = folder / f"{name}.yaml"
    yml.write_text(f"image: {name}.pgm\nresolution: {resolution}\norigin: [0.0, 0.0, 0.0]\n"
                   "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n")
    return yml


def grid_domain(folder: Path, start: tuple[float, float], goal: tuple[float, float],
                yaml_name: str = "map.yaml") -> Domain:
    data: dict[str, Any] = {
        "traits": ["a"], "map": {"grid": yaml_name},
        "robot_types": {"rover": {"speed": 1, "traits": {"a": 1}}},
        "robots": [{"name": "r1", "type": "rover", "start": list(start)}],
        "tasks": [{"name": "T", "origin": list(goal), "duration": 1, "requires": {"a": 1}}],
    }
    return Domain.model_validate(data, context={"base_dir": folder})


def _leg(d: Domain) -> tuple[Any, dict[str, Any]]:
    s = ItagsPlanner().plan(d)
    assert s.feasible and check_solution(d, s) == []
    (leg,) = s.robots["r1"].legs
    return leg, s.stats


def test_editing_the_image_replans_and_a_copy_of_the_grid_shares_the_cache(tmp_path: Path) -> None:
    px = np.full((20, 40), 255, dtype=np.uint8)  # 40 m x 20 m, 1 m cells, all free
    write_grid(tmp_path, px, 1.0)
    start, goal = (5.5, 10.5), (34.5, 10.5)
    before = grid_domain(tmp_path, start, goal)
    leg, _ = _leg(before)
    assert [tuple(p) for p in leg.path] == [start, goal]

    px[4:20, 20] = 0  # a wall across the straight line (y < 16); the way round is at the top
    write_grid(tmp_path, px, 1.0)
    after = grid_domain(tmp_path, start, goal)
    assert after.map.grid == before.map.grid  # the same file name ...
    assert map_fingerprint(after.map) != map_fingerprint(before.map)  # ... new content
    leg, stats = _leg(after)
    assert stats["motion_cache_hits"] < stats["motion_queries"]
    assert len(leg.path) > 2 and leg.length > math.dist(start, goal)
    assert max(p[1] for p in leg.path) >= 16
    assert all(after.map.segment_free(tuple(a), tuple(b))
               for a, b in zip(leg.path, leg.path[1:], strict=False))

    shutil.copy(tmp_path / "map.pgm", tmp_path / "copy.pgm")
    (tmp_path / "copy.yaml").write_text((tmp_path / "map.yaml").read_text().replace("map.pgm", "copy.pgm"))
    copy = grid_domain(tmp_path, start, goal, "copy.yaml")
    assert map_fingerprint(copy.map) == map_fingerprint(after.map)
    again, stats = _leg(copy)
    assert stats["motion_cache_hits"] == stats["motion_queries"]
    assert again.path == leg.path


def test_a_passage_one_cell_wide_stays_open(tmp_path: Path) -> None:
    # 300 m x 200 m in 0.5 m cells, cut in two by a wall 5.5 m thick with a corridor one
    # cell wide through it (y in [138, 138.5)); a raster of about 20000 cells (1.7 m)
    # sampling cell centres closes the corridor, and no roadmap edge runs along it
    px = np.full((400, 600), 255, dtype=np.uint8)
    px[:, 295:306] = 0
    px[123, 295:306] = 255
    write_grid(tmp_path, px, 0.5)
    start, goal = (60.25, 30.25), (240.25, 170.25)
    d = grid_domain(tmp_path, start, goal)
    grid = d.map.occupancy
    assert grid is not None
    coarse = FreeSpaceComponents(d.map.bounds, d.map.is_free, d.map.segment_free, 20000)
    assert coarse.separated(start, goal)  # what the coarse raster alone would say
    exact = FreeSpaceComponents(d.map.bounds, d.map.is_free, d.map.segment_free, 20000, grid)
    assert not exact.separated(start, goal)

    leg, _ = _leg(d)
    assert all(d.map.segment_free(tuple(a), tuple(b))
               for a, b in zip(leg.path, leg.path[1:], strict=False))
    entry, exit_ = (147.5, 138.25), (153.0, 138.25)
    through = math.dist(start, entry) + 5.5 + math.dist(exit_, goal)
    assert through - 1.0 <= leg.length <= through * 1.05
    inside = [p for p in leg.path if 147.5 <= p[0] <= 153.0]
    assert inside and all(138.0 <= p[1] < 138.5 for p in inside)


def test_a_region_closed_off_on_the_grid_is_unreachable(tmp_path: Path) -> None:
    px = np.full((400, 600), 255, dtype=np.uint8)
    px[:, 300] = 0  # no gap
    write_grid(tmp_path, px, 0.5)
    d = grid_domain(tmp_path, (60.25, 30.25), (240.25, 170.25))
    s = ItagsPlanner().plan(d)
    assert not s.feasible
    assert [(r.robot, tuple(r.from_), tuple(r.to)) for r in s.causes
            if r.kind == "no_motion_plan"] == [("r1", (60.25, 30.25), (240.25, 170.25))]
