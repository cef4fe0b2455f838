"""How the search judges a partial allocation: by a full plan it can grow into.

NSQ needs a makespan for allocations that do not cover every task yet. Each task that
its coalition does not cover (an empty coalition included) is filled, for the
schedule only, with robots of a *default plan*: a full allocation built once per
search, and then with the able robot that covers the largest share of what is still
short (ties to the faster robot, then the lower index). Because every node is filled
the same way, two siblings differ in their makespan only by what their own edge
changed.

The default plan starts from the list scheduler's own filling of the empty
allocation (robots join each task as it is placed, the one finishing it earliest each
time) and is then improved by local search: each task's coalition in turn is replaced
by every other minimal coalition of one or two able robots that covers it, alone or
together with moving one task of the robots it takes to another of its coalitions,
keeping the first change that makes the list schedule's makespan (then its sum of finish
times) drop, until a pass changes nothing, ``PASSES`` passes are done or the list
schedules tried reach ``effort`` per task and robot (a count, so the same on any machine;
at most ``EFFORT_ROBOTS`` robots count, so a large fleet does not square the cost).
Then, with ``solver_seconds`` > 0 and a model of at most ``default_plan_solver_arcs``
arcs, CP-SAT gets the whole allocation problem (the model of ``reference``) hinted with
that plan (when it proves that allocation optimal, ``optimum`` says so); its allocation,
with members a task can do without dropped, replaces the plan when its list schedule is
shorter, and list schedules from then on may also follow the orders of CP-SAT's schedule
(``listsched``, rule ``given``).
"""

from __future__ import annotations

import itertools
from collections.abc import Sequence

import numpy as np

from cemrs_core.plugin import EPS, covers, time_left
from cemrs_itags.options import ItagsOptions
from cemrs_itags.scheduling.batch import BatchScheduler
from cemrs_itags.scheduling.listsched import Coverage, FastSchedule, Precedence, fast_schedule
from cemrs_itags.scheduling.reference import optimum
from cemrs_itags.scheduling.timing import forward_pass
from cemrs_itags.tables import Tables

PASSES = 3  # local-search passes over the tasks, at most
BATCH = 12  # fewer plans than this are scheduled one by one
EFFORT_ROBOTS = 4  # robots the effort counts, at most: beyond, the improvement phase uses the time better
Coalitions = tuple[tuple[int, ...], ...]
Value = tuple[float, float]  # (makespan, sum of finishes) of a list schedule


def out_of_time() -> bool:
    """The call's time limit (``paths_deadline``) has passed: stop with what there is."""
    left = time_left()
    return left is not None and left <= 0


class Filler:
    def __init__(self, tables: Tables, coverage: Coverage, precedence: Precedence,
                 effort: int, solver_seconds: float = 0.0,
                 options: ItagsOptions | None = None, seed: int = 0) -> None:
        self.t = tables
        self.coverage = coverage
        self.prec = precedence
        self.Q = np.asarray(tables.domain.Q, dtype=float)
        self.Y = np.asarray(tables.domain.Y, dtype=float)
        self._durations: dict[tuple[int, tuple[int, ...]], float] = {}
        self._filled: dict[tuple[int, tuple[int, ...]], tuple[int, ...]] = {}
        self._covers: dict[tuple[int, tuple[int, ...]], bool] = {}
        self.scheduler_calls = 0
        self._priority: list[float] | None = None
        self._memo: dict[Coalitions, Value | None] = {}  # siblings often fill to one plan
        self.batch = BatchScheduler(tables, precedence)
        self.default: Coalitions = tuple(() for _ in range(tables.n_tasks))
        self.optimum: float | None = None  # the least makespan of any allocation, when CP-SAT proved it
        empty = [() for _ in range(tables.n_tasks)]
        self.scheduler_calls += 1
        start = fast_schedule(tables, empty, [0.0] * tables.n_tasks, precedence, coverage)
        if start is not None:
            budget = effort * tables.n_tasks * min(tables.n_robots, EFFORT_ROBOTS)
            self.default = self._improve(tuple(start.coalitions), budget)
            opts = options or ItagsOptions()
            arcs = sum(sum(tables.can_work(n, m) for m in range(tables.n_tasks)) ** 2
                       for n in range(tables.n_robots))
            if solver_seconds > 0 and arcs <= opts.default_plan_solver_arcs:
                self.default = self._solved(self.default, solver_seconds, opts, seed)

    @property
    def priority(self) -> list[float] | None:
        """The solver's starts, when its plan is kept: list schedules may follow its orders."""
        return self._priority

    @priority.setter
    def priority(self, value: list[float] | None) -> None:
        if value != self._priority:
            self._memo.clear()
        self._priority = value

    def duration(self, m: int, members: tuple[int, ...]) -> float:
        key = (m, members)
        if key not in self._durations:
            self._durations[key] = self.t.task_time(m, members) if members else self.t.work[m]
        return self._durations[key]

    def evaluate(self, coalitions: Sequence[tuple[int, ...]]) -> Value | None:
        """(makespan, sum of finishes) of the list schedule of the completed allocation."""
        return self._plain(self.fill(coalitions))

    def fill(self, coalitions: Sequence[tuple[int, ...]]) -> Coalitions:
        """The allocation with every coalition completed to cover its task."""
        return tuple(self.complete(m, c) for m, c in enumerate(coalitions))

    def values(self, plans: Sequence[Coalitions], count: bool = True,
               rows: Sequence[Sequence[float]] | None = None) -> list[Value | None]:
        """(makespan, sum of finishes) of each plan's list schedule, as ``fast_schedule``
        gives it; the plans not seen before are scheduled side by side (``batch``). Each
        plan counts as one scheduler call unless ``count`` is false. ``rows``, when given,
        holds each plan's durations (``duration`` of its coalitions), known to the caller."""
        if count:
            self.scheduler_calls += len(plans)
        return self.scored(plans, self._memo, self.priority, rows)

    def scored(self, plans: Sequence[Coalitions], memo: dict[Coalitions, Value | None],
               priority: Sequence[float] | None, rows: Sequence[Sequence[float]] | None = None
               ) -> list[Value | None]:
        """``values`` with the caller's memo and list-schedule priority (nothing counted)."""
        missing = list(dict.fromkeys(p for p in plans if p not in memo))
        known = {} if rows is None else dict(zip(plans, rows, strict=True))
        durations = [known[p] if p in known else [self.duration(m, c) for m, c in enumerate(p)] for p in missing]
        if len(missing) >= BATCH:
            batched = self.batch.values(missing, np.array(durations, dtype=float), priority)
            for plan, value in zip(missing, batched, strict=True):
                memo[plan] = value
        for plan, row in zip(missing, durations, strict=True) if len(missing) < BATCH else ():  # too few for numpy
            found = fast_schedule(self.t, plan, list(row), self.prec, priority=priority)
            memo[plan] = None if found is None else (found.makespan, found.flow)
        return [memo[p] for p in plans]

    def complete(self, m: int, members: tuple[int, ...]) -> tuple[int, ...]:
        """Task m's coalition made to cover it (itself when it already does)."""
        key = (m, members)
        if key not in self._filled:
            need = self.Y[m]
            chosen = list(members)
            short = np.maximum(need - self.Q[chosen].sum(axis=0), 0.0) if chosen else need.copy()
            preferred = [n for n in self.default[m] if n not in chosen]
            while not chosen or (short > EPS).any():
                lacking = short > EPS
                if not lacking.any():  # nothing required: a robot at least
                    able = sorted(self.coverage.able[m], key=lambda n: (-self.t.speed[n], n))
                    pool = (preferred or able)[:1]
                    if not pool:
                        break
                else:
                    pool = [n for n in preferred
                            if n not in chosen and (self.Q[n][lacking] > 0).any()]
                if not pool:
                    gains = [(float((np.minimum(short, self.Q[n])[lacking] / need[lacking]).sum()),
                              self.t.speed[n], -n) for n in self.coverage.able[m] if n not in chosen]
                    best = max(gains, default=(0.0, 0.0, 0))
                    if best[0] <= 0:
                        break
                    pool = [-best[2]]
                chosen.append(pool[0])
                short = np.maximum(short - self.Q[pool[0]], 0.0)
            self._filled[key] = tuple(sorted(chosen))
        return self._filled[key]

    def covers(self, m: int, members: tuple[int, ...]) -> bool:
        """The core's coverage rule, on the plain-float rows of ``coverage`` (remembered: the
        moves and the search ask about the same few coalitions thousands of times)."""
        key = (m, members)
        if key not in self._covers:
            self._covers[key] = covers(self.coverage.traits, self.coverage.required[m], members)
        return self._covers[key]

    def alternatives(self, m: int, largest: int = 2) -> list[tuple[int, ...]]:
        """The minimal coalitions of task m (no member can leave) of at most ``largest`` robots."""
        able = self.coverage.able[m]
        found: list[tuple[int, ...]] = []
        for size in range(1, largest + 1):
            found += [c for c in itertools.combinations(able, size) if self.covers(m, c)
                      and not any(self.covers(m, c[:i] + c[i + 1:]) for i in range(size))]
        return found

    def _improve(self, plan: Coalitions, budget: int) -> Coalitions:
        options = [self.alternatives(m) for m in range(self.t.n_tasks)]
        best = self._plain(plan)
        stop = self.scheduler_calls + budget
        for _ in range(PASSES):
            changed = False
            for m in range(self.t.n_tasks):
                if out_of_time():  # the call's time limit: the plan so far
                    return plan
                first = 0  # the alternatives of m from here on are still to try
                while first < len(options[m]):
                    # every trial of the alternatives left, in order: moving m to the
                    # alternative alone, or also one task off the robots that took m
                    trials = [(i, trial) for i in range(first, len(options[m])) if options[m][i] != plan[m]
                              for trial in self.trials(plan, m, options[m][i], options)]
                    found = self._first_better([t for _, t in trials], best, stop)
                    if found is None:
                        return plan  # the budget ran out
                    if found < 0:
                        break
                    first = trials[found][0] + 1
                    plan, best, changed = trials[found][1], self._plain_uncounted(trials[found][1]), True
            if not changed:
                break
        return plan

    def trials(self, plan: Coalitions, m: int, alt: tuple[int, ...],
                options: Sequence[Sequence[tuple[int, ...]]]) -> list[Coalitions]:
        moved = plan[:m] + (alt,) + plan[m + 1:]
        return [moved] + [moved[:k] + (other,) + moved[k + 1:]
                          for k in range(self.t.n_tasks) if k != m and set(moved[k]) & set(alt)
                          for other in options[k] if other != moved[k]]

    def _first_better(self, trials: Sequence[Coalitions], best: Value | None, stop: int) -> int | None:
        """The index of the first trial better than ``best`` (-1: none; None: the budget ran
        out first). They are scheduled in growing chunks and counted as if one by one up to
        the first better one, so the answer and the count do not depend on the chunks."""
        done, chunk = 0, BATCH
        while done < len(trials):
            allowed = trials[done:done + min(chunk, max(0, stop - self.scheduler_calls))]
            for i, value in enumerate(self.values(allowed, count=False)):
                if value is not None and (best is None or value < best):
                    self.scheduler_calls += i + 1
                    return done + i
            self.scheduler_calls += len(allowed)
            done += len(allowed)
            if done < len(trials) and self.scheduler_calls >= stop:
                return None
            chunk *= 2
        return -1

    def _plain_uncounted(self, plan: Coalitions) -> Value | None:
        return self.values([plan], count=False)[0]

    def _solved(self, plan: Coalitions, seconds: float, options: ItagsOptions,
                seed: int) -> Coalitions:
        """The better (by the list schedule) of ``plan`` and the allocation CP-SAT finds
        over all allocations within ``seconds`` deterministic seconds, hinted with it."""
        listed = self._listed(plan)
        mine = None if listed is None else (listed.makespan, listed.flow)
        hint = None if listed is None else forward_pass(self.t, plan, listed.routes,
                                                        self.t.precedence)
        ref = optimum(self.t, options, seconds, seed, hint, lean=True)  # a small model: see solver_for
        if ref.coalitions is None or ref.schedule is None or any(not c for c in ref.coalitions):
            return plan
        if ref.optimal:
            self.optimum = ref.schedule.makespan
        solved = tuple(tuple(c) for c in ref.coalitions)
        best, value, kept = plan, mine, self.priority
        self.priority = list(ref.schedule.start)  # list schedules may follow its orders
        for trial in (self._lean(solved), solved):  # CP-SAT may add members it does not need
            got = self._plain(trial)
            if got is not None and (value is None or got < value):
                best, value, kept = trial, got, self.priority
        self.priority = kept
        return best

    def _lean(self, plan: Coalitions) -> Coalitions:
        """``plan`` with every member a task can do without dropped (slowest first)."""
        out = []
        for m, members in enumerate(plan):
            keep = list(members)
            for n in sorted(members, key=lambda n: (self.t.speed[n], -n)):
                rest = tuple(k for k in keep if k != n)
                if self.covers(m, rest):
                    keep = list(rest)
            out.append(tuple(keep))
        return tuple(out)

    def _plain(self, plan: Coalitions) -> Value | None:
        """(makespan, sum of finishes) of the list schedule of ``plan`` as it is."""
        return self.values([plan])[0]

    def _listed(self, plan: Coalitions) -> FastSchedule | None:
        """The list schedule of ``plan`` with its routes."""
        self.scheduler_calls += 1
        return fast_schedule(self.t, plan, [self.duration(m, c) for m, c in enumerate(plan)],
                             self.prec, priority=self.priority)
