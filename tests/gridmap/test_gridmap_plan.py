"""Planning on a grid map with the real ITAGS planner, through the CLI: ground robots go
around occupied cells, aerial robots and free segments go straight."""

from __future__ import annotations

import json
import math
import subprocess
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
import yaml
from gridmap_files import write_map

from cemrs_core.scenarios.loader import load_scenario

Cli = Callable[..., subprocess.CompletedProcess[str]]


def _block_map(folder: Path) -> Path:
    px = np.full((10, 20), 255, dtype=np.uint8)
    px[2:7, 8:13] = 0  # occupied: x in [8, 13), y in [3, 8)
    return write_map(folder, px, name="block")


def _scenario(tmp_path: Path) -> Path:
    _block_map(tmp_path / "maps")
    data: dict[str, Any] = {
        "format": 1, "name": "block", "traits": ["arm", "eye"],
        "map": {"grid": "maps/block.yaml"},
        "robot_types": {"rover": {"speed": 1, "traits": {"arm": 1}},
                        "drone": {"speed": 1, "traits": {"eye": 1}, "aerial": True}},
        "robots": [{"name": "rover1", "type": "rover", "start": [6.5, 5.5]},
                   {"name": "drone1", "type": "drone", "start": [6.5, 5.5]}],
        "tasks": [{"name": "fix", "origin": [14.5, 5.5], "duration": 1, "requires": {"arm": 1}},
                  {"name": "look", "origin": [14.5, 6.5], "duration": 1, "requires": {"eye": 1}}],
    }
    path = tmp_path / "block.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    return path


def _leg(plan: dict[str, Any], robot: str) -> dict[str, Any]:
    legs = plan["solution"]["robots"][robot]["legs"]
    assert len(legs) == 1
    return legs[0]


def test_ground_robot_goes_around_the_block_and_the_drone_flies_over(tmp_path: Path, cli: Cli) -> None:
    path = _scenario(tmp_path)
    proc = cli("--format", "json", "plan", str(path))
    assert proc.returncode == 0, proc.stderr
    plan = json.loads(proc.stdout)
    assert plan["solution"]["feasible"]
    assert plan["solution"]["allocation"] == {"fix": ["rover1"], "look": ["drone1"]}
    rover, drone = _leg(plan, "rover1"), _leg(plan, "drone1")
    grid = load_scenario(path).map
    assert rover["length"] > 8.0 + 0.5  # the straight line (8 m) crosses the block
    assert all(grid.segment_free(tuple(a), tuple(b)) for a, b in zip(rover["path"], rover["path"][1:], strict=False))
    assert drone["path"] == [[6.5, 5.5], [14.5, 6.5]]
    assert math.isclose(drone["length"], math.hypot(8, 1))


def test_a_segment_over_free_cells_only_is_the_straight_line(tmp_path: Path, cli: Cli) -> None:
    path = _scenario(tmp_path)
    data = yaml.safe_load(path.read_text())
    data["robots"][0]["start"] = [6.5, 1.5]
    data["tasks"][0]["origin"] = [14.5, 1.5]  # below the block: every cell on the way is free
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    proc = cli("--format", "json", "plan", str(path))
    assert proc.returncode == 0, proc.stderr
    rover = _leg(json.loads(proc.stdout), "rover1")
    assert rover["path"] == [[6.5, 1.5], [14.5, 1.5]] and math.isclose(rover["length"], 8.0)


def test_a_missing_map_file_is_one_line_and_status_2(tmp_path: Path, cli: Cli) -> None:
    path = _scenario(tmp_path)
    (tmp_path / "maps" / "block.yaml").unlink()
    proc = cli("plan", str(path))
    assert proc.returncode == 2
    assert proc.stderr.strip().count("\n") == 0
    assert "map: grid maps/block.yaml" in proc.stderr and "map file not found" in proc.stderr
