"""Tasks clustered in districts far apart: which robots go where matters more than order."""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from cemrs_core.model.domain import Domain, Map, RectObstacle
from cemrs_core.scenarios.families.layout import (
    FreePoints,
    buildings,
    check_size,
    fleet,
    make_domain,
    place_robots,
    within_team,
)

TRAITS = ["capacity", "arm", "sensor"]
ROBOT_TYPES: dict[str, dict[str, Any]] = {
    "truck": {"speed": 5, "traits": {"capacity": 2500, "arm": 1}},
    "van": {"speed": 9, "traits": {"capacity": 800}},
    "scout": {"speed": 11, "traits": {"capacity": 100, "sensor": 1}},
}
CELL = 2000.0  # metres between district centres before jitter
JITTER = 200  # metres a centre moves along each axis, at most
RADIUS = 300.0  # half the side of a district's square: 1 km of open ground at least between two


def district_problem(n_robots: int, n_tasks: int, seed: int) -> Domain:
    """Tasks clustered in 2 to 6 districts about 2 km apart, the robots at a depot in the middle.

    Each district is a square 600 m across with its own buildings, with 1 km of open ground
    at least to the next: fast to cross, but long. A task is cleared (capacity and an arm:
    trucks), surveyed (a sensor: scouts) or a delivery inside its district (capacity: vans
    or trucks), with no precedence. It stresses the allocation across space: a plan that
    sends each robot to one district beats one that crosses between them.
    """
    check_size("districts", n_robots, n_tasks, min_robots=3)
    rng = np.random.default_rng(seed)
    k = min(6, max(2, round(n_tasks / 6)))
    cols = math.ceil(math.sqrt(k + 1))
    rows = math.ceil((k + 1) / cols)
    # the depot is at the map's centre: a lattice of odd sides keeps its middle cell free of districts
    cells = [(i, j) for j in range(rows) for i in range(cols)
             if not (cols % 2 and rows % 2 and (i, j) == (cols // 2, rows // 2))]
    chosen = sorted(int(v) for v in rng.choice(len(cells), size=k, replace=False))
    centres = [((cells[c][0] + 0.5) * CELL + float(rng.integers(-JITTER, JITTER + 1)),
                (cells[c][1] + 0.5) * CELL + float(rng.integers(-JITTER, JITTER + 1))) for c in chosen]
    obstacles: list[RectObstacle] = []
    for cx, cy in centres:
        obstacles += buildings(rng, (cx - RADIUS, cy - RADIUS, cx + RADIUS, cy + RADIUS), block=200.0,
                               street=70.0, keep=0.6)
    world = Map(bounds=(0.0, 0.0, cols * CELL, rows * CELL), obstacles=obstacles)
    points = FreePoints(rng, world)
    depot = (cols * CELL / 2, rows * CELL / 2)
    types = fleet(rng, n_robots, ["truck", "van", "scout"], list(ROBOT_TYPES), [0.35, 0.35, 0.3])
    robots = place_robots(types, [depot], points)
    # every district gets a task, the rest go by uneven weights: some districts are busier
    weights = rng.dirichlet(np.full(k, 2.0))
    home = [*range(k), *rng.choice(k, size=n_tasks - k, p=weights).tolist()] if n_tasks > k \
        else list(range(n_tasks))
    tasks = []
    for i, d in enumerate(home):
        centre = centres[d]
        kind = str(rng.choice(["clear", "survey", "deliver"], p=[0.4, 0.3, 0.3]))
        task: dict[str, Any] = {"name": f"{'ABCDEF'[d]}{i + 1}", "kind": kind,
                                "origin": list(points.near(centre, RADIUS))}
        if kind == "clear":
            task |= {"duration": 10 * int(rng.integers(30, 61)),
                     "requires": {"capacity": 100 * int(rng.integers(5, 31)), "arm": 1}}
        elif kind == "survey":
            task |= {"duration": 10 * int(rng.integers(12, 41)), "requires": {"sensor": 1}}
        else:
            task |= {"destination": list(points.near(centre, RADIUS)), "duration": 10 * int(rng.integers(6, 19)),
                     "requires": {"capacity": 50 * int(rng.integers(4, 17))}}
        tasks.append(task)
    return make_domain(f"districts-{n_robots}x{n_tasks}-seed{seed}", TRAITS, world, ROBOT_TYPES, robots,
                       within_team(tasks, ROBOT_TYPES, types))
