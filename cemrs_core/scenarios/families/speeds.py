"""Speed-diverse fleets: from a 1.5 m/s crawler to a 15 m/s drone that flies over buildings."""

from __future__ import annotations

from typing import Any

import numpy as np

from cemrs_core.model.domain import Domain, Map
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
# strong robots are slow, fast ones weak: a load is one slow robot's or several quick ones'
ROBOT_TYPES: dict[str, dict[str, Any]] = {
    "crawler": {"speed": 1.5, "traits": {"capacity": 4000, "arm": 1}},
    "truck": {"speed": 4, "traits": {"capacity": 2000, "arm": 1}},
    "van": {"speed": 8, "traits": {"capacity": 700, "arm": 1}},
    "bike": {"speed": 13, "traits": {"capacity": 150, "sensor": 1}},
    "drone": {"speed": 15, "traits": {"sensor": 1}, "aerial": True},
}


def speed_mix_problem(n_robots: int, n_tasks: int, seed: int) -> Domain:
    """A fleet whose speeds span a factor of ten, in a town of buildings.

    Crawlers (1.5 m/s, capacity 4000), trucks (4 m/s, 2000), vans (8 m/s, 700), bikes
    (13 m/s, 150 and a sensor) and drones (15 m/s, a sensor, aerial: straight over the
    buildings); at least one crawler, van and drone. Tasks haul loads of 500 to 3500 over
    up to 2.5 km (one crawler, or trucks and vans together), rig equipment (an arm and some
    capacity) or inspect a site (a sensor). A coalition moves at its slowest member's speed,
    so it stresses coalition choice: the fewest robots is often the slowest team.
    """
    check_size("speeds", n_robots, n_tasks, min_robots=3)
    rng = np.random.default_rng(seed)
    width = 3000.0 + 150.0 * n_tasks
    height = float(round(width * 2 / 3))
    world = Map(bounds=(0.0, 0.0, width, height),
                obstacles=buildings(rng, (250.0, 250.0, width - 250.0, height - 250.0), block=500.0, street=120.0))
    points = FreePoints(rng, world)
    types = fleet(rng, n_robots, ["crawler", "van", "drone"], list(ROBOT_TYPES), [0.15, 0.25, 0.25, 0.15, 0.2])
    robots = place_robots(types, [points.anywhere() for _ in range(1 if n_robots <= 6 else 2)], points)
    tasks = []
    for i in range(n_tasks):
        kind = str(rng.choice(["haul", "rig", "inspect"], p=[0.45, 0.25, 0.3]))
        origin = points.anywhere()
        task: dict[str, Any] = {"name": f"{kind[0].upper()}{i + 1}", "kind": kind, "origin": list(origin)}
        if kind == "haul":
            task |= {"destination": list(points.near(origin, 2500.0)), "duration": 10 * int(rng.integers(6, 19)),
                     "requires": {"capacity": 100 * int(rng.integers(5, 36))}}
        elif kind == "rig":
            task |= {"duration": 10 * int(rng.integers(18, 43)),
                     "requires": {"arm": 1, "capacity": 100 * int(rng.integers(2, 13))}}
        else:
            task |= {"duration": 10 * int(rng.integers(6, 25)), "requires": {"sensor": 1}}
        tasks.append(task)
    return make_domain(f"speeds-{n_robots}x{n_tasks}-seed{seed}", TRAITS, world, ROBOT_TYPES, robots,
                       within_team(tasks, ROBOT_TYPES, types))
