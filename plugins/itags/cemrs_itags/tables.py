"""The numbers every scheduler reads: path lengths, travel times and task times of a domain.

Built once per plan: every motion query the domain can need (robot start -> task origin,
task destination -> task origin for every ordered pair of tasks, task origin -> task
destination) is asked in one canonical order, for each mobility present in the team.
An unreachable query has length ``inf``. Speeds only divide lengths here, so a domain
whose speeds were edited gets the same paths back from the motion cache.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

from cemrs_core.plugin import Domain
from cemrs_itags.motion.paths import MotionPlan
from cemrs_itags.motion.planner import Mobility, MotionPlanner

XY = tuple[float, float]
INF = math.inf


@dataclass
class Tables:
    domain: Domain
    speed: list[float]  # per robot, m/s
    mobility: list[Mobility]  # per robot
    work: list[float]  # per task: the static duration w
    origin: list[XY]
    end: list[XY]
    start: list[XY]  # per robot
    precedence: list[tuple[int, int]]  # T, by task index
    plans: dict[tuple[Mobility, XY, XY], MotionPlan | None] = field(default_factory=dict)
    start_time: list[list[float]] = field(default_factory=list)  # [n][m] start_n -> origin_m
    move_time: list[list[list[float]]] = field(default_factory=list)  # [n][a][b] end_a -> origin_b
    task_len: dict[Mobility, list[float]] = field(default_factory=dict)  # origin_m -> end_m

    @property
    def n_robots(self) -> int:
        return len(self.speed)

    @property
    def n_tasks(self) -> int:
        return len(self.work)

    def length(self, mobility: Mobility, a: XY, b: XY) -> float:
        plan = self.plans[(mobility, a, b)]
        return INF if plan is None else plan.length

    def coalition_mobility(self, members: Sequence[int]) -> Mobility:
        """A coalition moves on the ground when any member does."""
        return "ground" if any(self.mobility[n] == "ground" for n in members) else "aerial"

    def task_time(self, m: int, members: Sequence[int]) -> float:
        """beta_m = w_m + dist(origin_m, destination_m) / slowest member's speed."""
        if not members:
            return self.work[m]
        length = self.task_len[self.coalition_mobility(members)][m]
        if length == 0:
            return self.work[m]
        return self.work[m] + length / min(self.speed[n] for n in members)

    def can_work(self, n: int, m: int) -> bool:
        """Robot n can reach task m's origin and, with its own mobility, its destination."""
        return math.isfinite(self.start_time[n][m]) and math.isfinite(
            self.task_len[self.mobility[n]][m]
        )


def build_tables(domain: Domain, motion: MotionPlanner) -> Tables:
    mobility: list[Mobility] = [
        "aerial" if domain.robot_types[r.type].aerial else "ground" for r in domain.robots
    ]
    t = Tables(
        domain=domain,
        speed=[float(v) for v in domain.phi],
        mobility=mobility,
        work=[float(task.duration) for task in domain.tasks],
        origin=[task.origin for task in domain.tasks],
        end=[task.end for task in domain.tasks],
        start=[r.start for r in domain.robots],
        precedence=[(domain.task_index[a], domain.task_index[b]) for a, b in domain.precedence],
    )
    mobilities = sorted(set(mobility))
    queries: set[tuple[Mobility, XY, XY]] = set()
    for mob in mobilities:
        queries.update((mob, s, o) for s in {t.start[n] for n in range(t.n_robots)
                                             if mobility[n] == mob} for o in t.origin)
        queries.update((mob, e, o) for e in t.end for o in t.origin)
        # A task's own motion: on the ground when any member is, so ask both when both exist.
        queries.update((mob, o, e) for o, e in zip(t.origin, t.end, strict=True))
    for q in sorted(queries):
        t.plans[q] = motion.plan(*q)
    t.start_time = [
        [t.length(mobility[n], t.start[n], o) / t.speed[n] for o in t.origin]
        for n in range(t.n_robots)
    ]
    # end_a -> origin_b lengths once per mobility, then per robot a division: N x M x M
    # length look-ups took minutes at the scenario limits (200 robots x 200 tasks).
    lengths = {mob: np.array([[t.length(mob, e, o) for o in t.origin] for e in t.end], dtype=float)
               for mob in mobilities}
    t.move_time = [(lengths[mobility[n]] / t.speed[n]).tolist() for n in range(t.n_robots)]
    for mob in mobilities:
        t.task_len[mob] = [t.length(mob, o, e) for o, e in zip(t.origin, t.end, strict=True)]
    return t
