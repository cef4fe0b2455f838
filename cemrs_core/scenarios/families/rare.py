"""Rare traits: tasks that only one mix of robot types can cover, and few robots of each."""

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

TRAITS = ["capacity", "arm", "weld", "scan", "lift"]
COMMON: dict[str, dict[str, Any]] = {
    "rover": {"speed": 6, "traits": {"capacity": 600, "arm": 1}},
    "hauler": {"speed": 4, "traits": {"capacity": 2000}},
}
# each rare trait belongs to one type alone, and that type has nothing else
RARE: dict[str, dict[str, Any]] = {
    "welder": {"speed": 3, "traits": {"weld": 1}},
    "scanner": {"speed": 8, "traits": {"scan": 1}},
    "crane": {"speed": 2, "traits": {"lift": 1}},
}
ROBOT_TYPES = {**COMMON, **RARE}
RARE_TRAITS = {"welder": "weld", "scanner": "scan", "crane": "lift"}
# the mixes a rare task needs, and how often each is drawn
MIXES: list[tuple[tuple[str, ...], float]] = [
    (("welder", "crane"), 0.3), (("scanner", "welder"), 0.3), (("scanner", "crane"), 0.3),
    (("scanner", "welder", "crane"), 0.1),
]
KIND = {("welder", "crane"): "girder", ("scanner", "welder"): "seam", ("scanner", "crane"): "survey_lift",
        ("scanner", "welder", "crane"): "bridge"}


def rare_trait_problem(n_robots: int, n_tasks: int, seed: int) -> Domain:
    """About 45% of the tasks need rare traits that only one mix of robot types can bring.

    Three rare types each hold one trait no other type has (a welder's ``weld``, a scanner's
    ``scan``, a crane's ``lift``): one robot of each below 10 robots, two from 10 on. A rare
    task needs two or all three of those traits, so every coalition covering it holds one
    robot of each type of its mix, whatever else it holds. The rest are common: carrying
    (capacity) and repairs (an arm and some capacity) that rovers and haulers share. It
    stresses scarce robots: the rare ones are a bottleneck every rare task queues for, in
    pairs that move at the slower one's speed (the crane's 2 m/s).
    """
    check_size("rare", n_robots, n_tasks, min_robots=4)
    rng = np.random.default_rng(seed)
    width = 2500.0 + 100.0 * n_tasks
    height = float(round(width * 2 / 3))
    world = Map(bounds=(0.0, 0.0, width, height),
                obstacles=buildings(rng, (200.0, 200.0, width - 200.0, height - 200.0), block=400.0, street=100.0))
    points = FreePoints(rng, world)
    per_rare = 1 if n_robots < 10 else 2
    rare = [kind for kind in RARE for _ in range(per_rare)]
    types = [*rare, *fleet(rng, n_robots - len(rare), ["rover"], list(COMMON), [0.6, 0.4])]
    depots = [points.anywhere() for _ in range(2)]
    robots = place_robots(types, depots, points)
    mixes = [m for m, _ in MIXES]
    p = [w for _, w in MIXES]
    n_rare = max(1, round(0.45 * n_tasks))
    kinds = ["rare"] * n_rare + ["common"] * (n_tasks - n_rare)
    order = rng.permutation(n_tasks).tolist()
    tasks: list[dict[str, Any]] = []
    for i in order:
        origin = points.anywhere()
        task: dict[str, Any]
        if kinds[i] == "rare":
            mix = mixes[int(rng.choice(len(mixes), p=p))]
            task = {"kind": KIND[mix], "origin": list(origin), "duration": 10 * int(rng.integers(18, 49)),
                    "requires": {RARE_TRAITS[t]: 1 for t in mix}}
        elif rng.random() < 0.5:
            task = {"kind": "carry", "origin": list(origin), "destination": list(points.anywhere()),
                    "duration": 10 * int(rng.integers(6, 19)), "requires": {"capacity": 100 * int(rng.integers(2, 19))}}
        else:
            task = {"kind": "repair", "origin": list(origin), "duration": 10 * int(rng.integers(12, 37)),
                    "requires": {"arm": 1, "capacity": 50 * int(rng.integers(1, 9))}}
        tasks.append({"name": f"T{len(tasks) + 1}", **task})
    return make_domain(f"rare-{n_robots}x{n_tasks}-seed{seed}", TRAITS, world, ROBOT_TYPES, robots,
                       within_team(tasks, ROBOT_TYPES, types))

