"""Small grstapse ITAGS problems and maps written by the tests, and the peers' folder."""

from __future__ import annotations

import copy
import json
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from PIL import Image

PEERS = Path(__file__).resolve().parents[3] / "shared" / "peers"


def _conf(x: float, y: float) -> dict[str, Any]:
    return {"configuration_type": "ompl", "goal_type": "state", "state_space_type": "se2", "x": x, "y": y,
            "yaw": 0.0}


PGM_PLANNER = {"environment_parameters": {"configuration_type": "ompl", "environment_type": "pgm",
                                          "yaml_filepath": "data/geometric_planning/maps/block.yaml"},
               "mp_parameters": {"timeout": 0.1, "configuration_type": "ompl"}, "mp_type": "prm"}
GRAPH_PLANNER = {"environment_parameters": {"configuration_type": "graph", "graph_type": "euclidean",
                                            "is_complete": True, "graph_filepath": "/maps/g.json"},
                 "algorithm_parameters": {"configuration_type": "graph", "is_complete": True},
                 "config_type": "CompleteSampledEuclideanGraphMotionPlanner"}

PROBLEM: dict[str, Any] = {
    "motion_planners": [PGM_PLANNER, GRAPH_PLANNER],
    "species": [
        {"name": "Rover", "traits": [0, 3, 5], "bounding_radius": 0.01, "speed": 2.0, "mp_index": 0},
        {"name": "Drone", "traits": [1, 6, 0], "bounding_radius": 0.01, "speed": 6.0, "mp_index": 1},
    ],
    "robots": [
        {"name": "rover0", "species": "Rover", "initial_configuration": _conf(1.5, 1.5)},
        {"name": "drone0", "species": "Drone", "initial_configuration": _conf(2.5, 1.5)},
    ],
    "tasks": [
        {"name": "lift", "duration": 10.5, "desired_traits": [0, 0.1, 4], "initial_configuration": _conf(3.5, 8.5),
         "terminal_configuration": _conf(16.5, 8.5), "mp_index": 0},
        {"name": "scan", "duration": 2, "desired_traits": [1, 0, 0], "initial_configuration": _conf(16.5, 1.5),
         "terminal_configuration": _conf(16.5, 1.5), "mp_index": 1},
        {"name": "lift", "duration": 0, "desired_traits": [0, 0, 5], "initial_configuration": _conf(9.5, 5.5),
         "terminal_configuration": _conf(9.5, 5.5), "mp_index": 0},
    ],
    "precedence_constraints": [[1, 2], [0, 2]],
    "itags_parameters": {"timeout": 600},
}


def block_pixels() -> np.ndarray:
    """20 x 10 cells, white, with a black block over columns 8..12 of rows 2..6
    (world x in [8, 13), y in [3, 8) at 1 m cells, origin 0, 0)."""
    px = np.full((10, 20), 255, dtype=np.uint8)
    px[2:7, 8:13] = 0
    return px


def write_block_map(folder: Path, name: str = "block") -> Path:
    folder.mkdir(parents=True, exist_ok=True)
    Image.fromarray(block_pixels()).save(folder / f"{name}.pgm")
    yml = folder / f"{name}.yaml"
    yml.write_text(f"image: {name}.pgm\nresolution: 1.0\norigin: [0.0, 0.0, 0.0]\nnegate: 0\n"
                   "occupied_thresh: 0.65\nfree_thresh: 0.196\n")
    return yml


def write_problem(folder: Path, data: dict[str, Any], name: str = "problem.json", with_map: bool = True) -> Path:
    folder.mkdir(parents=True, exist_ok=True)
    if with_map:
        write_block_map(folder / "maps")
    path = folder / name
    path.write_text(json.dumps(data, indent=1))
    return path


def fresh_problem() -> dict[str, Any]:
    """A copy of the small problem, free to edit."""
    return copy.deepcopy(PROBLEM)


def peers_or_skip() -> Path:
    """The peers' folder, or skip the test saying why."""
    if not (PEERS / "itags-survivor-6r20t.json").is_file():
        pytest.skip(f"the peers' ITAGS problem files are not here ({PEERS}); they are never copied into the repository")
    return PEERS
