"""Occupancy-grid maps: a floor plan of rooms and doors, written as PGM + map_server YAML.

The plan is drawn by recursive division: a room is split by a wall with one door, and
each side split again until rooms are small. Every wall keeps its door, so the free cells
form one connected region (``floor_plan`` checks it).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from cemrs_core.base.safeio import write_atomic
from cemrs_core.model.domain import Domain
from cemrs_core.scenarios.families.layout import XY, check_size, fleet, make_domain, within_team

RESOLUTION = 0.5  # metres per cell
DOOR = 1.5  # metres: a door's width
ROOM = 7.0  # metres: no room narrower is split further
SIDE, SIDE_PER_TASK = 60.0, 2.0  # metres: the floor's width at no task, and what each task adds
LONG_WALL = 25.0  # metres of wall per door beyond the first
MAPS = "maps"  # the folder beside the scenario the map files go in
TRAITS = ["capacity", "arm", "sensor"]
ROBOT_TYPES: dict[str, dict[str, Any]] = {
    "cart": {"speed": 1.0, "traits": {"capacity": 100}},
    "manipulator": {"speed": 0.8, "traits": {"capacity": 30, "arm": 1}},
    "legged": {"speed": 1.5, "traits": {"capacity": 20, "sensor": 1}},
}


def floor_plan(rng: np.random.Generator, width: int, height: int) -> np.ndarray:
    """Occupied cells (True) of a ``height`` x ``width`` floor plan; row 0 is the top."""
    # two cells at least: a wall ending beside a door then blocks one of its cells, never all
    door, room = max(2, round(DOOR / RESOLUTION)), round(ROOM / RESOLUTION)
    occ = np.zeros((height, width), dtype=bool)
    occ[0, :] = occ[-1, :] = occ[:, 0] = occ[:, -1] = True
    rooms = [(1, 1, height - 1, width - 1)]  # rows r0..r1-1, columns c0..c1-1, all free
    while rooms:
        r0, c0, r1, c1 = rooms.pop()
        h, w = r1 - r0, c1 - c0
        can_v, can_h = w >= 2 * room + 1, h >= 2 * room + 1
        if not (can_v or can_h):
            continue
        vertical = can_v and (not can_h or w > h or (w == h and rng.random() < 0.5))
        if vertical:
            c = int(rng.integers(c0 + room, c1 - room))
            occ[r0:r1, c] = True
            for d in _doors(rng, r0, r1, door):
                occ[d:d + door, c] = False
            rooms += [(r0, c0, r1, c), (r0, c + 1, r1, c1)]
        else:
            r = int(rng.integers(r0 + room, r1 - room))
            occ[r, c0:c1] = True
            for d in _doors(rng, c0, c1, door):
                occ[r, d:d + door] = False
            rooms += [(r0, c0, r, c1), (r + 1, c0, r1, c1)]
    from scipy import ndimage

    _, count = ndimage.label(~occ)
    assert count == 1, f"a floor plan split into {count} regions"  # recursive division never does
    return occ


def _doors(rng: np.random.Generator, lo: int, hi: int, door: int) -> list[int]:
    """Where a wall's doors start: one, and one more in each further stretch of LONG_WALL
    metres, so long walls have several ways through and paths need not go round them."""
    count = 1 + int((hi - lo) * RESOLUTION // LONG_WALL)
    return sorted(int(d) for d in rng.integers(lo, hi - door + 1, size=count))


def pgm_bytes(occupied: np.ndarray) -> bytes:
    """A binary (P5) 8-bit PGM: free cells white (255), occupied black (0)."""
    h, w = occupied.shape
    return f"P5\n{w} {h}\n255\n".encode() + np.where(occupied, 0, 255).astype(np.uint8).tobytes()


def map_yaml(image: str) -> str:
    """The map_server YAML naming ``image`` (beside it), origin at (0, 0)."""
    return (f"image: {image}\nresolution: {RESOLUTION}\norigin: [0.0, 0.0, 0.0]\nnegate: 0\n"
            "occupied_thresh: 0.65\nfree_thresh: 0.196\n")


def map_files(name: str) -> list[str]:
    """The files ``grid_problem`` writes for domain ``name``, relative to its folder."""
    return [f"{MAPS}/{name}.yaml", f"{MAPS}/{name}.pgm"]


def grid_problem(n_robots: int, n_tasks: int, seed: int, folder: str | Path) -> Domain:
    """A building's floor plan as an occupancy grid (0.5 m cells), with indoor robots.

    The floor is 74 m by 49 m at 7 tasks, 2 m wider a task (its height two thirds of its
    width), cut into rooms 7 m across or more by walls with 1.5 m doors, one more door for
    each 25 m of a wall. Carts (1 m/s, capacity 100), manipulators (0.8 m/s, an arm) and
    legged robots (1.5 m/s, a sensor) start at one dock, at least one of each; tasks fetch
    a load across the floor (capacity: a cart, or several robots together), open a valve
    (an arm) or inspect a room (a sensor). It stresses motion: paths wind through doors, so
    straight-line distance misleads a planner, and every path is a search of the grid.

    The map is written beside the scenario: ``folder/maps/NAME.pgm`` and the map_server
    ``folder/maps/NAME.yaml`` (``map_files``), replaced if there; the domain's map names
    ``maps/NAME.yaml``, so a scenario saved in ``folder`` finds it.
    """
    check_size("grid", n_robots, n_tasks, min_robots=3)
    rng = np.random.default_rng(seed)
    name = f"grid-{n_robots}x{n_tasks}-seed{seed}"
    side = SIDE + SIDE_PER_TASK * n_tasks  # metres: the floor's width; its height is two thirds of it
    occ = floor_plan(rng, round(side / RESOLUTION), round(side * 2 / 3 / RESOLUTION))
    height = occ.shape[0]
    yaml_ref, image_ref = map_files(name)
    root = Path(folder)
    (root / MAPS).mkdir(parents=True, exist_ok=True)
    write_atomic(root / image_ref, pgm_bytes(occ), force=True)
    write_atomic(root / yaml_ref, map_yaml(Path(image_ref).name), force=True)

    from scipy import ndimage

    # cells whose eight neighbours are free too: a point there is a cell's width from any wall
    roomy = ndimage.binary_erosion(~occ, structure=np.ones((3, 3), dtype=bool))
    rows, cols = np.nonzero(roomy)

    def point(index: int) -> XY:
        return (float((cols[index] + 0.5) * RESOLUTION), float((height - 1 - rows[index] + 0.5) * RESOLUTION))

    def anywhere() -> XY:
        return point(int(rng.integers(0, rows.size)))

    types = fleet(rng, n_robots, list(ROBOT_TYPES), list(ROBOT_TYPES), [0.4, 0.3, 0.3])
    dock = int(rng.integers(0, rows.size))
    # the dock's nearest roomy cells, one robot on each
    near = np.argsort(np.abs(rows - rows[dock]) + np.abs(cols - cols[dock]), kind="stable")[:len(types)]
    count: dict[str, int] = {}
    robots = []
    for kind, index in zip(types, near, strict=True):
        count[kind] = count.get(kind, 0) + 1
        robots.append({"name": f"{kind}{count[kind]}", "type": kind, "start": list(point(int(index)))})
    tasks = []
    for i in range(n_tasks):
        kind = str(rng.choice(["fetch", "open", "inspect"], p=[0.4, 0.3, 0.3]))
        task: dict[str, Any] = {"name": f"{kind[0].upper()}{i + 1}", "kind": kind, "origin": list(anywhere())}
        if kind == "fetch":
            task |= {"destination": list(anywhere()), "duration": 10 * int(rng.integers(3, 10)),
                     "requires": {"capacity": 10 * int(rng.integers(2, 16))}}
        elif kind == "open":
            task |= {"duration": 10 * int(rng.integers(6, 19)), "requires": {"arm": 1}}
        else:
            task |= {"duration": 10 * int(rng.integers(3, 13)), "requires": {"sensor": 1}}
        tasks.append(task)
    return make_domain(name, TRAITS, {"grid": yaml_ref}, ROBOT_TYPES, robots,
                       within_team(tasks, ROBOT_TYPES, types), base_dir=root)
