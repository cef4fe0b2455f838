"""The search for S': the feasible solution that satisfies P and differs least from S.

Distance is the number of changed entries of the allocation matrix (Hamming distance
between A and A'); among the closest feasible allocations the shortest makespan wins,
ties broken by the added (task, robot) entries in domain order. Every candidate is
completed by the planner's own ``complete`` (the scheduler that built S).

Why the search below is exact (the full argument is in docs/explainer-cmaoe.md).
Let A0 be A with P's entries set (the direct application); its distance d0 is the
least any allocation satisfying P can have. The planner's feasibility (problem.md) is
coverage, precedence and motion. Precedence does not depend on the allocation, and the
problem.md semantics give two monotonicity properties of a per-(robot, task) motion
model:

(M1) adding to a feasible allocation a (task, robot) pair S itself uses keeps it feasible;
(M2) removing a robot from a coalition that stays covered keeps an allocation feasible.

Take a feasible X satisfying P at the least distance. A free entry that X turns from 1
to 0 could be set back (M1) to get a closer feasible X; a free entry it turns from 0 to
1 whose task stays covered without it could be dropped (M2). So X is A0 plus, for each
task A0 leaves uncovered, an *irredundant* set of added robots (each one needed for
coverage), and nothing else. The search enumerates exactly those candidates by
increasing number of additions, schedules each, and stops at the first number with a
feasible candidate after scheduling all candidates of that number. With a motion failure
of robot r on task t it bans the pair (M3: no feasible allocation puts r on t; this only
skips candidates, and ends the search when P itself puts r on t).

``time_limit`` stops the search like the other bounds (the best S' found so far, ``bound``
``time_limit=N s reached``); when not even the direct application was completed in time
there is no answer, and the search raises ``CemrsError`` naming the limit.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from itertools import product

import numpy as np

from cemrs_cmaoe.coverage import Coverage
from cemrs_cmaoe.options import CmaoeOptions
from cemrs_cmaoe.property import Property
from cemrs_cmaoe.timelimit import Deadline, OutOfTime, bound
from cemrs_core.plugin import (
    Allocation,
    CemrsError,
    Domain,
    NoMotionPlan,
    Planner,
    Solution,
    compositions,
    deficits,
)

Pair = tuple[int, int]  # (task index, robot index)


@dataclass
class SearchResult:
    """S' (or None), its distance to S, and how far the search went and what it proved."""

    solution: Solution | None
    distance: int | None
    direct: Solution  # the planner's answer for the direct application A0
    direct_distance: int
    exact: bool  # proven: nothing closer is feasible, and S' is the shortest of the closest
    distance_proven: bool  # proven: nothing closer is feasible (true whenever exact)
    reason: str | None = None  # why no allocation satisfies P (None otherwise)
    uncovered: str | None = None  # the task no team P allows covers, when that is the reason
    bound: str | None = None  # why the search stopped before it could prove its answer
    scheduled: int = 0  # candidates handed to the scheduler (the direct application included)
    examined: int = 0  # coalitions tested for coverage
    repairs: int = 0  # most free entries changed in a scheduled candidate
    banned: list[tuple[str, str]] = field(default_factory=list)  # (task, robot) with no motion plan
    caveats: list[str] = field(default_factory=list)
    changes: list[tuple[str, str, int, int, str]] = field(default_factory=list)
    # (task, robot, in S, in S', "property" | "repair") for every entry S' changes


class _Search:
    def __init__(self, domain: Domain, system: Solution, prop: Property, planner: Planner,
                 options: CmaoeOptions) -> None:
        self.domain = domain
        self.planner = planner
        self.options = options
        self.prop = prop
        self.orders = list(prop.orders) or None
        self.deadline = Deadline(options.time_limit)
        self.cov = Coverage(domain, self.deadline.check)
        self.a = system.alloc(domain).matrix(domain)
        self.a0 = prop.apply(domain, self.a)
        self.fixed = prop.fixed_mask(domain)
        self.d0 = int(np.sum(self.a != self.a0))
        self.scheduled = 0
        self.repairs = 0
        self.banned: set[Pair] = set()
        self.caveats: list[str] = []
        self.direct: Solution | None = None
        self.found: list[tuple[float, tuple[Pair, ...], Solution]] = []

    # --- the planner --------------------------------------------------------------
    def schedule(self, matrix: np.ndarray) -> Solution:
        self.scheduled += 1
        allocation = Allocation.from_matrix(matrix, self.domain)
        solution = self.deadline.run(lambda: self.planner.complete(self.domain, allocation, self.orders))
        if not isinstance(solution, Solution):
            raise TypeError(f"complete() returned {type(solution).__name__}, not a Solution")
        return solution

    def _motion_pair(self, matrix: np.ndarray, cause: NoMotionPlan) -> tuple[Pair | None, bool]:
        """The (task, robot) a motion failure names, and whether it is a per-pair failure
        (start -> origin, or origin -> destination) rather than a leg between two tasks."""
        d = self.domain
        if cause.robot not in d.robot_index:
            return None, False
        n = d.robot_index[cause.robot]
        frm, to = tuple(cause.from_), tuple(cause.to)
        if cause.task is not None and cause.task in d.task_index:
            tasks = [d.task_index[cause.task]]
        else:  # the task the failing leg leads to
            tasks = [m for m, t in enumerate(d.tasks)
                     if matrix[m, n] and to in (tuple(t.origin), tuple(t.end))]
        if not tasks:
            return None, False
        m, task = tasks[0], d.tasks[tasks[0]]
        per_pair = ((frm == tuple(d.robots[n].start) and to == tuple(task.origin))
                    or (frm == tuple(task.origin) and to == tuple(task.end)))
        return (m, n), per_pair

    def learn(self, additions: Sequence[Pair], matrix: np.ndarray, solution: Solution) -> str | None:
        """Ban the added pairs that have no motion plan; say so when P's own pair has none."""
        if not solution.causes:
            self._caveat("the planner found no schedule for a covered candidate without naming "
                         "a cause (a scheduler limit): that candidate counts as infeasible")
        for cause in solution.causes:
            if not isinstance(cause, NoMotionPlan):
                continue
            pair, per_pair = self._motion_pair(matrix, cause)
            if pair is None:
                continue
            task, robot = self.domain.tasks[pair[0]].name, self.domain.robots[pair[1]].name
            if not per_pair:
                self._caveat(f"the planner found no path for {robot} between two of its tasks "
                             f"(to {task}): the per-pair motion model of the proof does not hold")
            elif pair in additions:
                self.banned.add(pair)
            elif self.fixed[pair] and self.a0[pair]:
                return f"{robot} has no motion plan to {task}, and P assigns {robot} to {task}"
            elif self.a[pair]:
                self._caveat(f"the planner found no motion plan for {robot} to {task}, which S "
                             "itself uses: the per-pair motion model of the proof does not hold")
        return None

    def _check_optimal(self, solutions: Iterable[Solution]) -> None:
        if any(s.stats.get("schedule_optimal", True) is False for s in solutions):
            self._caveat("the scheduler did not prove every compared makespan optimal (its effort "
                         "bound stopped it): the makespan tie-break is over the schedules found")

    def _caveat(self, text: str) -> None:
        if text not in self.caveats:
            self.caveats.append(text)

    # --- results ------------------------------------------------------------------
    def _result(self, solution: Solution | None, matrix: np.ndarray | None, *, exact: bool,
                distance_proven: bool, reason: str | None = None,
                bound: str | None = None, uncovered: str | None = None) -> SearchResult:
        assert self.direct is not None
        exact = exact and not self.caveats and bound is None
        changes: list[tuple[str, str, int, int, str]] = []
        if matrix is not None:
            for m, n in zip(*np.nonzero(matrix != self.a), strict=True):
                changes.append((self.domain.tasks[m].name, self.domain.robots[n].name,
                                int(self.a[m, n]), int(matrix[m, n]),
                                "property" if self.fixed[m, n] else "repair"))
        return SearchResult(
            solution=solution,
            distance=None if matrix is None else int(np.sum(matrix != self.a)),
            direct=self.direct, direct_distance=self.d0, exact=exact,
            distance_proven=(distance_proven or exact) and not self.caveats,
            reason=reason, uncovered=uncovered, bound=bound, scheduled=self.scheduled,
            examined=self.cov.examined,
            repairs=self.repairs,
            banned=sorted((self.domain.tasks[m].name, self.domain.robots[n].name)
                          for m, n in self.banned),
            caveats=list(self.caveats), changes=changes,
        )

    def _none(self, reason: str, uncovered: str | None = None) -> SearchResult:
        return self._result(None, None, exact=True, distance_proven=True, reason=reason, uncovered=uncovered)

    def _bounded(self, bound: str, best: tuple[float, tuple[Pair, ...], Solution] | None,
                 distance_proven: bool) -> SearchResult:
        if best is None:
            return self._result(None, None, exact=False, distance_proven=False, bound=bound)
        return self._result(best[2], self._with(best[1]), exact=False,
                            distance_proven=distance_proven, bound=bound)

    def _with(self, additions: Sequence[Pair]) -> np.ndarray:
        matrix = self.a0.copy()
        for m, n in additions:
            matrix[m, n] = 1
        return matrix

    # --- the search ---------------------------------------------------------------
    def run(self) -> SearchResult:
        try:
            self.direct = self.schedule(self.a0)
        except OutOfTime:  # nothing to answer with: a refusal (exit status 2 from the CLI)
            raise CemrsError(f"cmaoe stopped at its time limit (time_limit={self.options.time_limit:g} s) "
                             "before the planner completed the direct application of P") from None
        try:
            return self._search()
        except OutOfTime:  # as at max_schedules: the best of the level being searched, if any
            return self._bounded(bound(self.deadline), min(self.found, default=None, key=_key), True)

    def _search(self) -> SearchResult:
        d = self.domain
        assert self.direct is not None
        cycle = self.prop.precedence_conflict(d)
        if cycle is not None:
            path = " -> ".join([*cycle, cycle[0]])
            return self._none(f"the orders asked for close the cycle {path} with the task network")
        if self.direct.feasible:
            self._check_optimal([self.direct])
            return self._result(self.direct, self.a0, exact=True, distance_proven=True)
        stop = self.learn((), self.a0, self.direct)
        if stop is not None:
            return self._none(stop)
        uncovered = self.cov.uncovered(self.a0)
        if not uncovered:
            return self._none("the direct application of P covers every task but cannot be "
                              "scheduled, and no change of the free entries can repair that")
        bases: list[list[int]] = []
        allowed: list[list[int]] = []
        for m in uncovered:
            bases.append([int(n) for n in np.flatnonzero(self.a0[m])])
            allowed.append([n for n in range(len(d.robots))
                            if not self.a0[m, n] and not self.fixed[m, n]
                            and (m, n) not in self.banned])
            team = bases[-1] + allowed[-1]
            if not self.cov.covers(m, team):
                short = "; ".join(f"{x.trait} {x.required:g} required, {x.provided:g} available"
                                  for x in deficits(d, m, team))
                return self._none(f"no team P allows covers {d.tasks[m].name} ({short or 'no robot allowed'})",
                                  uncovered=d.tasks[m].name)
        return self._levels(uncovered, bases, allowed)

    def _levels(self, uncovered: list[int], bases: list[list[int]],
                allowed: list[list[int]]) -> SearchResult:
        opts = self.options
        covers: dict[tuple[int, int], list[tuple[int, ...]]] = {}
        caps = [len(a) for a in allowed]
        for k in range(len(uncovered), sum(caps) + 1):
            if opts.max_repairs is not None and k > opts.max_repairs:
                return self._bounded(f"max_repairs={opts.max_repairs} reached before a feasible "
                                     "candidate was found", None, False)
            found = self.found = []  # the feasible candidates of this level (kept for the time limit)
            for parts in compositions(k, caps):
                lists = []
                for i, size in enumerate(parts):
                    if (i, size) not in covers:
                        if self.cov.examined > opts.max_allocations:
                            return self._bounded(f"max_allocations={opts.max_allocations} reached",
                                                 min(found, default=None, key=_key), False)
                        covers[(i, size)] = list(self.cov.irredundant_additions(
                            uncovered[i], bases[i], allowed[i], size))
                    lists.append(covers[(i, size)])
                for combo in product(*lists):
                    additions = tuple(sorted((uncovered[i], n) for i, extra in enumerate(combo)
                                             for n in extra))
                    if any(p in self.banned for p in additions):
                        continue
                    if self.scheduled >= opts.max_schedules:
                        return self._bounded(f"max_schedules={opts.max_schedules} reached",
                                             min(found, default=None, key=_key), True)
                    self.repairs = max(self.repairs, len(additions))
                    matrix = self._with(additions)
                    solution = self.schedule(matrix)
                    if solution.feasible and solution.makespan is not None:
                        found.append((round(solution.makespan, 6), additions, solution))
                        continue
                    stop = self.learn(additions, matrix, solution)
                    if stop is not None:
                        return self._none(stop)
            if found:
                self._check_optimal(entry[2] for entry in found)
                best = min(found, key=_key)
                return self._result(best[2], self._with(best[1]), exact=True, distance_proven=True)
        return self._none("every repair of the direct application (each combination of robots "
                          "that covers its uncovered tasks) was scheduled and is infeasible")


def _key(entry: tuple[float, tuple[Pair, ...], Solution]) -> tuple[float, tuple[Pair, ...]]:
    return entry[0], entry[1]


def closest_solution(domain: Domain, system: Solution, prop: Property, planner: Planner,
                     options: CmaoeOptions | None = None) -> SearchResult:
    """The feasible solution closest to S that satisfies P, found by ``planner.complete``."""
    return _Search(domain, system, prop, planner, options or CmaoeOptions()).run()
