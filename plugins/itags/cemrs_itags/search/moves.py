"""The improvement phase's moves: the neighbours of an allocation worth scheduling.

Only tasks on the critical chain (the chain of tasks, waits and legs that ends last) can
shorten a plan, so the neighbours of a plan are: a critical task given another minimal
coalition (of at most ``LARGEST`` robots) or one member swapped; another task moved off
a robot of the chain; a critical task trading coalitions with another task; a robot of
the chain trading every task with another robot (jumps no single re-allocation makes);
and a member any task can do without.
"""

from __future__ import annotations

import math
from collections.abc import Iterator

from cemrs_itags.scheduling.listsched import FastSchedule
from cemrs_itags.scheduling.timing import forward_pass
from cemrs_itags.search.fill import Coalitions, Filler
from cemrs_itags.tables import Tables

LARGEST = 3  # robots in the largest coalition a move gives a task (three trucks may do one dumptruck's work)


class Moves:
    def __init__(self, tables: Tables, filler: Filler) -> None:
        self.t = tables
        self.filler = filler
        self.options = [filler.alternatives(m, LARGEST) for m in range(tables.n_tasks)]

    def neighbours(self, plan: Coalitions, found: FastSchedule) -> Iterator[Coalitions]:
        chain, robots = self.critical(plan, found)
        for m in chain:
            yield from self.recoalitions(plan, m)
        for n in sorted(robots):
            for k in found.routes[n]:
                if k not in chain:
                    yield from (c for c in self.recoalitions(plan, k) if n not in c[k])
        yield from self.exchanges(plan, chain, robots)
        for m in range(self.t.n_tasks):  # members a task can do without
            for n in plan[m]:
                rest = tuple(x for x in plan[m] if x != n)
                if rest and self.filler.covers(m, rest):
                    yield plan[:m] + (rest,) + plan[m + 1:]

    def exchanges(self, plan: Coalitions, chain: list[int], robots: set[int]) -> Iterator[Coalitions]:
        """A critical task trades coalitions with another task, or a robot of the chain trades
        every task with another robot: jumps no single re-allocation makes."""
        for m in chain:
            for k in range(self.t.n_tasks):
                if k != m and plan[k] != plan[m] and self.fits(m, plan[k]) and self.fits(k, plan[m]):
                    out = list(plan)
                    out[m], out[k] = plan[k], plan[m]
                    yield tuple(out)
        holds = [{m for m, c in enumerate(plan) if n in c} for n in range(self.t.n_robots)]
        for n in sorted(robots):
            for o in range(self.t.n_robots):
                if o == n:
                    continue
                trade = {n: o, o: n}
                out = list(plan)
                for m in holds[n] ^ holds[o]:  # a task with both or neither stays as it is
                    out[m] = tuple(sorted(trade.get(x, x) for x in plan[m]))
                    if not self.fits(m, out[m]):
                        break
                else:
                    yield tuple(out)

    def fits(self, m: int, members: tuple[int, ...]) -> bool:
        able = self.filler.coverage.able[m]
        return all(n in able for n in members) and self.filler.covers(m, members)

    def recoalitions(self, plan: Coalitions, m: int) -> Iterator[Coalitions]:
        """``plan`` with task m given another minimal coalition or one member swapped."""
        for alt in self.options[m]:
            if alt != plan[m]:
                yield plan[:m] + (alt,) + plan[m + 1:]
        for n in plan[m]:
            for other in self.filler.coverage.able[m]:
                if other in plan[m]:
                    continue
                swapped = tuple(sorted([*(x for x in plan[m] if x != n), other]))
                if self.filler.covers(m, swapped):
                    yield plan[:m] + (swapped,) + plan[m + 1:]

    def critical(self, plan: Coalitions, found: FastSchedule) -> tuple[list[int], set[int]]:
        """The tasks of the chain that ends last, and the robots that link them."""
        timed = forward_pass(self.t, plan, found.routes, self.t.precedence)
        if timed is None:
            return [], set()
        prev = {(n, b): a for n, r in enumerate(found.routes) for a, b in zip(r, r[1:], strict=False)}
        preds: dict[int, list[int]] = {m: [] for m in range(self.t.n_tasks)}
        for a, b in self.t.precedence:
            preds[b].append(a)
        m = max(range(self.t.n_tasks), key=lambda k: (timed.finish[k], -k))
        chain, robots = [m], set(plan[m])
        while True:
            s = timed.start[m]
            nxt: int | None = None
            for p in preds[m]:
                if math.isclose(timed.finish[p], s, rel_tol=1e-12, abs_tol=1e-9):
                    nxt = p
            for n in plan[m]:
                before = prev.get((n, m))
                if before is not None and math.isclose(timed.finish[before] + self.t.move_time[n][before][m], s,
                                                       rel_tol=1e-12, abs_tol=1e-9):
                    nxt = before
                    robots.add(n)
            if nxt is None or nxt in chain:
                return chain, robots
            chain.append(nxt)
            robots |= set(plan[nxt])
            m = nxt
