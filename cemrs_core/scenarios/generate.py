"""Generated search-and-rescue problems like the paper's, for benchmarks and tests.

``sar_problem(n_robots, n_tasks, seed)`` lays out a town of rectangular buildings (the
obstacles) on a grid of blocks a few kilometres across, a dump site and a hospital at
two corners, and one or two depots the robots start from. The team mixes dump trucks,
fire trucks and ambulances (one of each at least); the tasks mix large and small
debris (carried to the dump), camps to set up, humans to rescue (carried to the
hospital, each after a camp) and bombs to defuse. Every point lies in free space and
the whole team can always cover every task. The same arguments give the same domain
(``numpy.random.default_rng(seed)``).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from cemrs_core.model.domain import Domain, Map, RectObstacle

ROBOT_TYPES: dict[str, dict[str, Any]] = {
    "dumptruck": {"speed": 4, "traits": {"capacity": 5000, "forklift": 1}},
    "firetruck": {"speed": 7, "traits": {"capacity": 1500, "arm": 1, "forklift": 1}},
    "ambulance": {"speed": 8, "traits": {"capacity": 2500, "stretcher": 1, "arm": 1}},
}
TRAITS = ["capacity", "stretcher", "arm", "forklift"]
BLOCK = 500.0  # metres between street centre lines
STREET = 120.0  # street width
MARGIN = 250.0  # open ground along the map's edges


def sar_problem(n_robots: int, n_tasks: int, seed: int) -> Domain:
    """A search-and-rescue domain with ``n_robots`` robots (3 at least) and ``n_tasks`` tasks,
    like the paper's.

    A town of buildings 2.5 km wide and 125 m more per task, a dump and a hospital at two
    corners. Dump trucks, fire trucks and ambulances (one of each at least) clear debris
    (carried to the dump), set up camps, rescue humans (carried to the hospital, each after
    a camp) and defuse bombs. The family ``sar`` of ``cemrs generate``."""
    if n_robots < 3:
        raise ValueError(f"a search-and-rescue team needs 3 robots at least (one per type), got {n_robots}")
    if n_tasks < 1:
        raise ValueError(f"n_tasks must be >= 1, got {n_tasks}")
    rng = np.random.default_rng(seed)
    width = 2500.0 + 125.0 * n_tasks
    height = round(width * 2 / 3)
    town = Map(bounds=(0.0, 0.0, width, float(height)), obstacles=_buildings(rng, width, height))
    dump = (width - 100.0, 100.0)
    hospital = (100.0, height - 100.0)

    def free_point() -> tuple[float, float]:
        while True:
            p = (float(rng.integers(50, int(width) - 50)), float(rng.integers(50, height - 50)))
            ring = [(p[0] + dx, p[1] + dy) for dx in (-15, 0, 15) for dy in (-15, 0, 15)]
            if all(town.is_free(q) for q in ring):
                return p

    robots = _robots(rng, n_robots, free_point, town)
    tasks, precedence = _tasks(rng, n_tasks, free_point, dump, hospital)
    return Domain.model_validate({
        "name": f"sar-{n_robots}x{n_tasks}-seed{seed}",
        "traits": TRAITS,
        "map": town.model_dump(),
        "robot_types": ROBOT_TYPES,
        "robots": robots,
        "tasks": tasks,
        "precedence": precedence,
    })


def _buildings(rng: np.random.Generator, width: float, height: float) -> list[RectObstacle]:
    out: list[RectObstacle] = []
    nx_, ny_ = int((width - 2 * MARGIN) // BLOCK), int((height - 2 * MARGIN) // BLOCK)
    for i in range(nx_):
        for j in range(ny_):
            if rng.random() < 0.2:
                continue  # an open square
            x0 = MARGIN + i * BLOCK + STREET / 2
            y0 = MARGIN + j * BLOCK + STREET / 2
            room = BLOCK - STREET
            w = float(rng.integers(int(room * 0.5), int(room) + 1))
            h = float(rng.integers(int(room * 0.5), int(room) + 1))
            x = x0 + float(rng.integers(0, int(room - w) + 1))
            y = y0 + float(rng.integers(0, int(room - h) + 1))
            out.append(RectObstacle(rect=(x, y, w, h)))
    return out


def _robots(rng: np.random.Generator, n: int, free_point: Any, town: Map) -> list[dict[str, Any]]:
    kinds = ["dumptruck", "firetruck", "ambulance"]
    extra = rng.choice(kinds, size=n - 3, p=[0.25, 0.4, 0.35]).tolist() if n > 3 else []
    types = [*kinds, *extra]
    depots = [free_point() for _ in range(1 if n <= 5 else 2)]
    count: dict[str, int] = {}
    robots = []
    for i, kind in enumerate(types):
        count[kind] = count.get(kind, 0) + 1
        depot = depots[i % len(depots)]
        slot = i // len(depots)
        start = (depot[0] + 20.0 * (slot % 4), depot[1] + 20.0 * (slot // 4))
        if not town.is_free(start):
            start = free_point()
        robots.append({"name": f"{kind}{count[kind]}", "type": kind, "start": list(start)})
    return robots


def _tasks(
    rng: np.random.Generator, n: int, free_point: Any,
    dump: tuple[float, float], hospital: tuple[float, float],
) -> tuple[list[dict[str, Any]], list[list[str]]]:
    n_rescue = int(round(0.25 * n)) if n >= 2 else 0
    n_camp = max(1, int(round(0.12 * n))) if n_rescue else 0
    n_large = max(1, int(round(0.15 * n))) if n - n_rescue - n_camp > 0 else 0
    n_bomb = int(round(0.12 * n))
    n_small = n - n_rescue - n_camp - n_large - n_bomb
    if n_small < 0:
        n_bomb, n_small = n_bomb + n_small, 0
    tasks: list[dict[str, Any]] = []
    for i in range(n_large + n_small):
        large = i < n_large
        tasks.append({
            "name": f"D{i + 1}", "kind": "large_debris" if large else "small_debris",
            "origin": list(free_point()), "destination": list(dump),
            "duration": 600 if large else 10 * int(rng.integers(24, 43)),
            "requires": ({"capacity": 4200, "forklift": 1} if large else
                         {"capacity": 50 * int(rng.integers(10, 25)), "arm": 1, "forklift": 1}),
        })
    camps = [f"C{i + 1}" for i in range(n_camp)]
    for name in camps:
        tasks.append({"name": name, "kind": "setup_camp", "origin": list(free_point()),
                      "duration": 900, "requires": {"capacity": 2000, "arm": 1}})
    precedence: list[list[str]] = []
    for i in range(n_rescue):
        name = f"H{i + 1}"
        tasks.append({
            "name": name, "kind": "rescue_human", "origin": list(free_point()),
            "destination": list(hospital), "duration": 10 * int(rng.integers(18, 31)),
            "requires": {"capacity": 10 * int(rng.integers(10, 21)), "stretcher": 1},
        })
        precedence.append([camps[int(rng.integers(0, len(camps)))], name])
    for i in range(n_bomb):
        tasks.append({"name": f"B{i + 1}", "kind": "defuse_bomb", "origin": list(free_point()),
                      "duration": 10 * int(rng.integers(30, 61)), "requires": {"arm": 1}})
    assert len(tasks) == n, (len(tasks), n)
    return tasks, precedence
