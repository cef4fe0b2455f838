"""A fast list scheduler, used inside the allocation search (and to hint CP-SAT).

Tasks are placed one at a time: among the tasks whose predecessors are all placed, the
one that can start earliest (its members' arrivals from where they are, its
predecessors' finishes) goes next, ties to the lower task index. Each member then
stands at the task's destination at its finish. Tasks with no robot yet (a partial
allocation) take the ``durations`` given for them and need no travel, so a chain of
precedence through them still counts. The result is a valid schedule for the allocation
(not always the best one); the exact scheduler is ``scheduler.schedule``.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

from cemrs_itags.tables import Tables


@dataclass(frozen=True)
class Precedence:
    """Successor lists and in-degrees of a precedence relation over the tasks."""

    succ: tuple[tuple[int, ...], ...]
    indeg: tuple[int, ...]

    @classmethod
    def of(cls, n_tasks: int, pairs: Sequence[tuple[int, int]]) -> Precedence:
        succ: list[list[int]] = [[] for _ in range(n_tasks)]
        indeg = [0] * n_tasks
        for a, b in sorted(set(pairs)):
            succ[a].append(b)
            indeg[b] += 1
        return cls(tuple(tuple(s) for s in succ), tuple(indeg))


def list_schedule(
    tables: Tables,
    coalitions: Sequence[Sequence[int]],
    durations: Sequence[float],
    precedence: Precedence,
) -> tuple[float, list[list[int]]] | None:
    """(makespan, routes) of the list schedule, or None when no valid one exists.

    None when a needed path is missing (infinite travel) or the precedence has a cycle.
    """
    start_time, move_time = tables.start_time, tables.move_time
    avail = [0.0] * tables.n_robots
    loc = [-1] * tables.n_robots
    routes: list[list[int]] = [[] for _ in range(tables.n_robots)]
    indeg = list(precedence.indeg)
    ready_at = [0.0] * len(durations)
    ready = [m for m, d in enumerate(indeg) if d == 0]
    makespan = 0.0
    placed = 0
    while ready:
        best_i, best_s = -1, math.inf
        for i, m in enumerate(ready):
            s = ready_at[m]
            for n in coalitions[m]:
                where = loc[n]
                t = avail[n] + (start_time[n][m] if where < 0 else move_time[n][where][m])
                if t > s:
                    s = t
            if s < best_s or (s == best_s and m < ready[best_i]):
                best_i, best_s = i, s
        if math.isinf(best_s):  # every ready task needs a path that does not exist
            return None
        m = ready.pop(best_i)
        f = best_s + durations[m]
        makespan = max(makespan, f)
        placed += 1
        for n in coalitions[m]:
            avail[n], loc[n] = f, m
            routes[n].append(m)
        for b in precedence.succ[m]:
            if f > ready_at[b]:
                ready_at[b] = f
            indeg[b] -= 1
            if indeg[b] == 0:
                ready.append(b)
    if placed < len(durations):
        return None
    return makespan, routes
