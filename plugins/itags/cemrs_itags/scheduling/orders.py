"""Order descent: better robot orders for a fixed allocation, without a solver.

A list schedule places tasks greedily and can start a task of several robots too early,
leaving its members waiting for one another; the exact scheduler (CP-SAT) finds such
orders but costs a model. This descent starts from given routes and moves one task at a
time: a task of several robots a few places earlier or later (or first or last) in every
member's route at once, or any task to any other place in one robot's route. Each move is
timed by ``timing.forward_pass`` (exact for its orders) and the first that shortens the
makespan (then the sum of finishes) is taken, until a full sweep finds none or the
``passes`` budget of forward passes is spent. The result is a valid schedule for the
allocation, never longer than the one it started from. The moves are timed by
``timing.Timer``, the forward pass with what the orders do not change computed once.
"""

from __future__ import annotations

from collections.abc import Iterator, Sequence
from dataclasses import dataclass

from cemrs_itags.scheduling.timing import Schedule, Timer
from cemrs_itags.tables import Tables

SHIFTS = (-2, -1, 1, 2, -(10**6), 10**6)  # a shared task's moves in its members' routes (last two: first, last)


@dataclass(frozen=True)
class Ordered:
    schedule: Schedule
    passes: int  # forward passes spent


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
    best = timer.schedule(current)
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
