"""Deep precedence: long chains of tasks, and a wide layered network of them.

Both families share one town and one fleet; only the task network T differs, so a
planner's result on the two shows what the shape of T costs it.
"""

from __future__ import annotations

import math
import string
from typing import Any

import numpy as np

from cemrs_core.model.domain import Domain, Map
from cemrs_core.scenarios.families.layout import (
    XY,
    FreePoints,
    buildings,
    check_size,
    fleet,
    make_domain,
    place_robots,
    within_team,
)

TRAITS = ["capacity", "forklift", "arm", "sensor"]
ROBOT_TYPES: dict[str, dict[str, Any]] = {
    "loader": {"speed": 4, "traits": {"capacity": 3000, "forklift": 1}},
    "rover": {"speed": 7, "traits": {"capacity": 800, "arm": 1}},
    "scout": {"speed": 10, "traits": {"arm": 1, "sensor": 1}},
}
KINDS = ["lift", "fix", "scan", "haul"]


def _site(rng: np.random.Generator, n_robots: int, n_tasks: int) -> tuple[Map, FreePoints, list[dict[str, Any]],
                                                                         list[str]]:
    """The town, its free points and the fleet at one depot near a corner."""
    width = 2500.0 + 100.0 * n_tasks
    height = float(round(width * 2 / 3))
    world = Map(bounds=(0.0, 0.0, width, height),
                obstacles=buildings(rng, (200.0, 200.0, width - 200.0, height - 200.0), block=400.0, street=100.0))
    points = FreePoints(rng, world)
    types = fleet(rng, n_robots, list(ROBOT_TYPES), list(ROBOT_TYPES), [0.3, 0.4, 0.3])
    robots = place_robots(types, [points.within((0.0, 0.0, width / 4, height / 4))], points)
    return world, points, robots, types


def _work(rng: np.random.Generator, name: str, at: XY, points: FreePoints) -> dict[str, Any]:
    """One task at ``at``: a lift (a loader's forklift), a fix (an arm), a scan (a scout's
    sensor) or a haul to a point up to 600 m away (capacity: a loader, or rovers together)."""
    kind = str(rng.choice(KINDS, p=[0.25, 0.3, 0.2, 0.25]))
    task: dict[str, Any] = {"name": name, "kind": kind, "origin": list(at)}
    if kind == "lift":
        task |= {"duration": 10 * int(rng.integers(20, 41)),
                 "requires": {"capacity": 100 * int(rng.integers(10, 29)), "forklift": 1}}
    elif kind == "fix":
        task |= {"duration": 10 * int(rng.integers(12, 31)), "requires": {"arm": 1}}
    elif kind == "scan":
        task |= {"duration": 10 * int(rng.integers(6, 19)), "requires": {"sensor": 1}}
    else:
        task |= {"destination": list(points.near(at, 600.0)), "duration": 10 * int(rng.integers(6, 13)),
                 "requires": {"capacity": 100 * int(rng.integers(6, 16))}}
    return task


def chain_problem(n_robots: int, n_tasks: int, seed: int) -> Domain:
    """Tasks in a few long chains (about sqrt(n_tasks / 3) of them: 2 at 7 tasks, 4 at 40),
    each task of a chain after the one before it.

    A chain wanders through a town of buildings, each task within 700 m of the last, and
    mixes lifts (loaders), fixes (arms), scans (scouts) and hauls (capacity). It stresses
    the critical path: the makespan is at least the longest chain's work and travel, so
    a plan must keep each chain moving, handing it between robot kinds with little wait.
    """
    check_size("chains", n_robots, n_tasks, min_robots=3, min_tasks=2)
    rng = np.random.default_rng(seed)
    world, points, robots, types = _site(rng, n_robots, n_tasks)
    k = max(1, round(math.sqrt(n_tasks / 3)))
    lengths = [n_tasks // k + (1 if c < n_tasks % k else 0) for c in range(k)]
    tasks: list[dict[str, Any]] = []
    precedence: list[tuple[str, str]] = []
    for c, length in enumerate(lengths):
        at = points.anywhere()
        for depth in range(length):
            name = f"{string.ascii_uppercase[c]}{depth + 1}"
            if depth:
                at = points.near(at, 700.0)
                precedence.append((tasks[-1]["name"], name))
            tasks.append(_work(rng, name, at, points))
    return make_domain(f"chains-{n_robots}x{n_tasks}-seed{seed}", TRAITS, world, ROBOT_TYPES, robots,
                       within_team(tasks, ROBOT_TYPES, types), precedence)


def dag_problem(n_robots: int, n_tasks: int, seed: int) -> Domain:
    """A wide layered task network: 3 layers up to 11 tasks, 4 beyond, the tasks spread evenly
    over them, each task after one to three of the layer before and sometimes one further back.

    Tasks lie anywhere in the town (the same town, fleet and task kinds as ``chain_problem``).
    It stresses synchronisation: a task waits for the last of its parents, so a planner
    must balance each layer's work across the team, where a chain only asks it to hurry.
    """
    check_size("dag", n_robots, n_tasks, min_robots=3, min_tasks=3)
    rng = np.random.default_rng(seed)
    world, points, robots, types = _site(rng, n_robots, n_tasks)
    depth = 3 if n_tasks < 12 else 4
    sizes = [n_tasks // depth + (1 if i < n_tasks % depth else 0) for i in range(depth)]
    layers: list[list[str]] = []
    tasks: list[dict[str, Any]] = []
    precedence: list[tuple[str, str]] = []
    for level, size in enumerate(sizes):
        layer = [f"L{level + 1}-{i + 1}" for i in range(size)]
        for name in layer:
            tasks.append(_work(rng, name, points.anywhere(), points))
            if level == 0:
                continue
            before = layers[-1]
            n_parents = int(rng.integers(1, min(3, len(before)) + 1))
            parents = [before[int(p)] for p in sorted(rng.choice(len(before), size=n_parents, replace=False))]
            if level >= 2 and rng.random() < 0.3:
                earlier = [t for layer_ in layers[:-1] for t in layer_]
                parents.append(earlier[int(rng.integers(0, len(earlier)))])
            precedence += [(p, name) for p in parents]
        layers.append(layer)
    return make_domain(f"dag-{n_robots}x{n_tasks}-seed{seed}", TRAITS, world, ROBOT_TYPES, robots,
                       within_team(tasks, ROBOT_TYPES, types), precedence)
