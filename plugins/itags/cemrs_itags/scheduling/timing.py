"""The timing semantics of problem.md: exact start and finish times from per-robot orders.

Given each task's coalition, each robot's route (its tasks in order) and the precedence
pairs (T plus any required orderings), every task starts at the latest of its members'
arrivals at its origin and its predecessors' finishes, and finishes ``beta_m`` later.
Travel legs depart when the robot finishes its previous task (or at 0 from its start)
and take path length / the robot's own speed. The times are exact floats: this forward
pass is what every scheduler's answer is recomputed with.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from cemrs_itags.tables import Tables


@dataclass(frozen=True)
class Schedule:
    """sigma: the earliest times for the given orders."""

    start: list[float]  # per task
    finish: list[float]
    duration: list[float]  # beta_m
    routes: list[list[int]]  # per robot, task indices in order

    @property
    def makespan(self) -> float:
        return max(self.finish, default=0.0)

    def robot_makespan(self, n: int) -> float:
        return self.finish[self.routes[n][-1]] if self.routes[n] else 0.0


class Timer:
    """The forward pass of one allocation under many orders: what the orders do not change
    (durations, precedence) is computed once, so the order descent times a move in 40 µs
    rather than 100 µs at 10x20."""

    def __init__(self, tables: Tables, coalitions: Sequence[Sequence[int]],
                 precedence: Sequence[tuple[int, int]]) -> None:
        self.coalitions = coalitions
        self.m_count = tables.n_tasks
        self.duration = [tables.task_time(m, coalitions[m]) for m in range(self.m_count)]
        self.succ: list[list[int]] = [[] for _ in range(self.m_count)]
        self.indeg = [0] * self.m_count
        for a, b in precedence:
            self.succ[a].append(b)
            self.indeg[b] += 1
        self.start_time = tables.start_time
        self.move_time = tables.move_time

    def times(self, routes: Sequence[Sequence[int]]) -> tuple[list[float], list[float]] | None:
        """(start, finish) per task for these routes, or None when the orders form a cycle.

        Every task needs a non-empty coalition and each member must have it in its route."""
        m_count, duration = self.m_count, self.duration
        succ = [list(s) for s in self.succ]
        indeg = list(self.indeg)
        prev: dict[tuple[int, int], int | None] = {}  # (robot, task) -> previous task
        for n, route in enumerate(routes):
            for i, m in enumerate(route):
                prev[(n, m)] = route[i - 1] if i else None
                if i:
                    succ[route[i - 1]].append(m)
                    indeg[m] += 1
        start = [0.0] * m_count
        finish = [0.0] * m_count
        ready_at = [0.0] * m_count  # latest predecessor finish seen so far
        stack = [m for m in range(m_count) if indeg[m] == 0]  # any topological order: maxima are exact
        done = 0
        while stack:
            m = stack.pop()
            done += 1
            s = ready_at[m]
            for n in self.coalitions[m]:
                p = prev[(n, m)]
                s = max(s, self.start_time[n][m] if p is None else finish[p] + self.move_time[n][p][m])
            start[m] = s
            finish[m] = s + duration[m]
            for b in succ[m]:
                ready_at[b] = max(ready_at[b], finish[m])
                indeg[b] -= 1
                if indeg[b] == 0:
                    stack.append(b)
        return None if done < m_count else (start, finish)

    def value(self, routes: Sequence[Sequence[int]]) -> tuple[float, float] | None:
        """(makespan, sum of finishes) for these routes (None: a cycle)."""
        found = self.times(routes)
        return None if found is None else (max(found[1], default=0.0), sum(found[1]))

    def schedule(self, routes: Sequence[Sequence[int]]) -> Schedule | None:
        found = self.times(routes)
        return None if found is None else Schedule(found[0], found[1], list(self.duration), [list(r) for r in routes])


def forward_pass(
    tables: Tables,
    coalitions: Sequence[Sequence[int]],
    routes: Sequence[Sequence[int]],
    precedence: Sequence[tuple[int, int]],
) -> Schedule | None:
    """The earliest schedule for these routes, or None when the orders form a cycle.

    Every task needs a non-empty coalition and each member must have it in its route.
    """
    return Timer(tables, coalitions, precedence).schedule(routes)
