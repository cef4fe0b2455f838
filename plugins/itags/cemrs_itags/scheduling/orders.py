"""Order descent: better robot orders for a fixed allocation, without a solver.

A list schedule places tasks greedily and can start a task of several robots too early,
leaving its members waiting for one another; the exact scheduler (CP-SAT) finds such
orders but costs a model. This descent starts from given routes and moves one task at a
time: a task of several robots a few places earlier or later (or first or last) in every
member's route at once, or any task to any other place in one robot's route. Each move is
timed by ``timing.forward_pass`` (exact for its orders) and the first that shortens the
makespan (then the sum of finishes) is taken, until a full sweep finds none or the
``passes`` budget of forward passes is spent. The result is a valid schedule for the
allocation, never longer than the one it started from. The moves are timed by ``Timer``,
the forward pass with what the orders do not change (durations, precedence) computed once
per allocation: the same floats for a third of the work.
"""

from __future__ import annotations

from collections.abc import Iterator, Sequence
from dataclasses import dataclass

from cemrs_itags.scheduling.timing import Schedule, forward_pass
from cemrs_itags.tables import Tables

SHIFTS = (-2, -1, 1, 2, -(10**6), 10**6)  # a shared task's moves in its members' routes (last two: first, last)


@dataclass(frozen=True)
class Ordered:
    schedule: Schedule
    passes: int  # forward passes spent


Value = tuple[float, float]  # (makespan, sum of finishes)


class Timer:
    """``forward_pass``'s (makespan, sum of finishes) of one allocation under many orders.

    The same float operations as the forward pass: a task starts at the latest of its
    predecessors' finishes and its members' arrivals (a maximum, so the order it is taken
    in does not matter) and finishes its duration later."""

    def __init__(self, tables: Tables, coalitions: Sequence[Sequence[int]],
                 precedence: Sequence[tuple[int, int]]) -> None:
        self.m_count = tables.n_tasks
        self.duration = [tables.task_time(m, coalitions[m]) for m in range(self.m_count)]
        self.succ: list[list[int]] = [[] for _ in range(self.m_count)]
        self.indeg = [0] * self.m_count
        for a, b in precedence:
            self.succ[a].append(b)
            self.indeg[b] += 1
        self.start_time = tables.start_time
        self.move_time = tables.move_time

    def value(self, routes: Sequence[Sequence[int]]) -> Value | None:
        """None when the orders form a cycle."""
        m_count, start_time, move_time, duration = self.m_count, self.start_time, self.move_time, self.duration
        succ = [list(s) for s in self.succ]
        indeg = list(self.indeg)
        first = [0.0] * m_count  # the latest arrival of a member that starts with the task
        legs: list[list[tuple[int, int]]] = [[] for _ in range(m_count)]  # (robot, previous task)
        for n, route in enumerate(routes):
            if not route:
                continue
            m = route[0]
            first[m] = max(first[m], start_time[n][m])
            for p, m in zip(route, route[1:], strict=False):
                legs[m].append((n, p))
                succ[p].append(m)
                indeg[m] += 1
        finish = [0.0] * m_count
        ready_at = first  # latest predecessor finish or first arrival seen so far
        stack = [m for m in range(m_count) if indeg[m] == 0]
        done = 0
        while stack:
            m = stack.pop()
            done += 1
            s = ready_at[m]
            for n, p in legs[m]:
                s = max(s, finish[p] + move_time[n][p][m])
            finish[m] = f = s + duration[m]
            for b in succ[m]:
                if f > ready_at[b]:
                    ready_at[b] = f
                indeg[b] -= 1
                if indeg[b] == 0:
                    stack.append(b)
        if done < m_count:
            return None
        return (max(finish, default=0.0), sum(finish))


def descend_orders(
    tables: Tables,
    coalitions: Sequence[Sequence[int]],
    routes: Sequence[Sequence[int]],
    precedence: Sequence[tuple[int, int]],
    passes: int,
) -> Ordered | None:
    """The descent from ``routes`` (None when they are not a valid schedule)."""
    timer = Timer(tables, coalitions, precedence)
    value = timer.value(routes)
    if value is None:
        return None
    current = [list(r) for r in routes]
    spent = 1
    improved = True
    while improved and spent < passes:
        improved = False
        for moved in _moves(coalitions, current):
            if spent >= passes:
                break
            spent += 1
            got = timer.value(moved)
            if got is not None and got < value:
                value, improved = got, True
                current[:] = moved  # in place: the moves go on from here
    best = forward_pass(tables, coalitions, current, precedence)
    assert best is not None  # the routes were timed
    return Ordered(best, spent)


def _moves(coalitions: Sequence[Sequence[int]], routes: list[list[int]]) -> Iterator[list[list[int]]]:
    """Every move from ``routes`` as they stand when it is asked for (first improvement)."""
    for m, members in enumerate(coalitions):
        if len(members) < 2:
            continue
        for shift in SHIFTS:
            moved = [list(r) for r in routes]
            for n in members:
                route = moved[n]
                i = route.index(m)
                route.pop(i)
                route.insert(max(0, min(len(route), i + shift)), m)
            if moved != routes:
                yield moved
    for n in range(len(routes)):
        size = len(routes[n])
        for i in range(size):
            for j in range(size):
                if i != j:
                    route = list(routes[n])
                    route.insert(j, route.pop(i))
                    yield [*routes[:n], route, *routes[n + 1:]]
