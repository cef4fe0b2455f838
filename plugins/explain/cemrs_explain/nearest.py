"""The nearest feasible plan: when A' is infeasible, the closest feasible allocation that
keeps what the questions asked, so an infeasible question still teaches something.

Among the allocations X the planner's ``complete`` schedules feasibly, it minimises, in
this order:

1. what it drops of the questions. A question's own change is kept (the robot a why_not
   adds stays on its task, the robot a why removes stays off, an instead's swap stays)
   unless no feasible allocation can keep it: no team its entries allow covers the task,
   or its robot has no motion plan to the task. An asked order is dropped only when the
   task network and the other kept orders contradict it. The fewest are dropped; among
   as few, the later questions go first;
2. the number of other entries of A' it changes (Hamming distance to A');
3. its makespan (compared at 1e-6 s); then the changed entries in domain order.

The search is CMAoE's argument with A' in place of A (docs/explainer-cemrs.md): under the
planner contract, adding back a pair that A' has keeps a feasible X feasible (S uses it,
or it is banned once the planner names it unreachable) and removing a robot its task does
not need does too, so a closest X is A' plus, per task A' leaves uncovered, an irredundant
set of added robots. Those candidates are completed by increasing number of additions
until one is feasible, within ``budget`` completes and the answer's ``deadline`` (then the
best found so far, ``exact`` false, ``reason`` naming the time limit).
"""

from __future__ import annotations

from collections.abc import Iterator, Sequence
from dataclasses import dataclass, field
from itertools import combinations, product

import numpy as np

from cemrs_core.plugin import (
    Allocation,
    Domain,
    FoilApplication,
    Instead,
    NoMotionPlan,
    Order,
    Planner,
    PrecedenceViolation,
    Question,
    Solution,
    Why,
    WhyNot,
    compositions,
    covers,
    find_cycle,
    precedence_causes,
)
from cemrs_explain.timelimit import Deadline, OutOfTime

BUDGET = 300  # completes; a 4 x 7 search needs a handful (docs/explainer-cemrs.md)
EPS = 1e-6  # seconds: makespans this close tie; a finish this close to a start is before it
Pair = tuple[int, int]  # (task index, robot index)


@dataclass(frozen=True)
class Dropped:
    """A question the nearest plan cannot keep, and why: ``precedence`` (with the cause),
    ``coverage`` (no allowed team covers ``task``) or ``motion`` (``robot`` cannot reach ``task``)."""

    question: Question
    reason: str
    task: str | None = None
    robot: str | None = None
    cause: PrecedenceViolation | None = None


@dataclass
class Nearest:
    """The nearest feasible plan (``solution`` None when there is none, with ``reason``)."""

    solution: Solution | None
    added: list[tuple[str, str]] = field(default_factory=list)  # (task, robot) A' lacks
    removed: list[tuple[str, str]] = field(default_factory=list)  # (task, robot) A' has
    orders: list[tuple[str, str]] = field(default_factory=list)  # the asked orders it keeps
    dropped: list[Dropped] = field(default_factory=list)
    completes: int = 0
    exact: bool = True  # False when the budget or the time limit stopped the search
    reason: str | None = None  # why there is none; or, found, that the time limit stopped it
    stopped: str | None = None  # "stopped at its time limit (N s)" when it did

    @property
    def distance(self) -> int:
        return len(self.added) + len(self.removed)


def nearest_plan(domain: Domain, system: Solution, questions: Sequence[Question],
                 application: FoilApplication, planner: Planner, budget: int = BUDGET,
                 deadline: Deadline | None = None) -> Nearest:
    """The nearest feasible plan to A' (see the module docstring)."""
    return _Search(domain, system, questions, application, planner, budget, deadline).run()


def keep_orders(domain: Domain, orders: Sequence[tuple[str, str]]) -> list[int]:
    """Indices of the most orders T can take together (earlier ones kept on ties)."""
    if len(orders) > 16:  # 2^n subsets: keep greedily in question order instead
        kept: list[int] = []
        for i in range(len(orders)):
            if find_cycle([*domain.precedence, *(orders[j] for j in [*kept, i])]) is None:
                kept.append(i)
        return kept
    for size in range(len(orders), -1, -1):
        for subset in combinations(range(len(orders)), size):
            if find_cycle([*domain.precedence, *(orders[i] for i in subset)]) is None:
                return list(subset)
    return []


class _Restart(Exception):
    """The search learned something (a banned pair, a dropped question): start again."""


class _Search:
    def __init__(self, domain: Domain, system: Solution, questions: Sequence[Question],
                 application: FoilApplication, planner: Planner, budget: int,
                 deadline: Deadline | None = None) -> None:
        self.d, self.system, self.planner, self.budget = domain, system, planner, budget
        self.deadline = deadline
        self.questions = list(questions)
        self.a = system.alloc(domain).matrix(domain)
        self.target = application.allocation.matrix(domain)  # A', the distance is to it
        # plain floats: ``covers`` loops over a few traits, and numpy's scalars are slow there
        self.q: list[list[float]] = np.asarray(domain.Q, dtype=float).tolist()
        self.y: list[list[float]] = np.asarray(domain.Y, dtype=float).tolist()
        # each entry a question fixes, with its value and the last question that fixes it
        self.fixed: dict[Pair, tuple[int, int]] = {}
        for i, q in enumerate(self.questions):
            for (task, robot), v in _entries(q):
                self.fixed[(domain.task_index[task], domain.robot_index[robot])] = (v, i)
        self.asked_orders = list(application.orders)
        self.dropped: dict[int, Dropped] = {}
        self.banned: set[Pair] = set()  # pairs the planner found no motion plan for
        self.completes = 0

    def run(self) -> Nearest:
        orders = self._orders()
        while True:  # each restart drops a question or bans a pair, so this ends
            try:
                return self._attempt(orders)
            except _Restart:
                continue
            except OutOfTime as exc:  # between candidates (_levels keeps what it found)
                return self._none(f"the search {exc} before it found one", exact=False, stopped=str(exc))

    def _tick(self) -> None:
        if self.deadline is not None:
            self.deadline.check()

    def _orders(self) -> list[tuple[str, str]]:
        kept = keep_orders(self.d, self.asked_orders)
        names = [t.name for t in self.d.tasks]
        for i, order in enumerate(self.asked_orders):
            if i in kept:
                continue
            q = next(j for j, x in enumerate(self.questions)
                     if isinstance(x, Order) and (x.first, x.second) == order and j not in self.dropped)
            kept_orders = [self.asked_orders[k] for k in kept]
            cause = next((c for c in precedence_causes(names, self.d.precedence, [*kept_orders, order])
                          if isinstance(c, PrecedenceViolation) and c.after == order[0]), None)
            self.dropped[q] = Dropped(self.questions[q], "precedence", cause=cause)
        return [self.asked_orders[k] for k in kept]

    # --- one pass with what is known so far -----------------------------------------
    def _live(self) -> dict[Pair, int]:
        return {p: v for p, (v, i) in self.fixed.items() if i not in self.dropped}

    def _attempt(self, orders: list[tuple[str, str]]) -> Nearest:
        fixed = self._live()
        base = self.target.copy()
        for m, n in self.banned:
            if fixed.get((m, n)) == 1:  # a kept question puts a robot where it cannot go
                self._drop((m, n), "motion")
            base[m, n] = 0
        uncovered, allowed = [], []
        for m in range(len(self.d.tasks)):
            team = [int(n) for n in np.flatnonzero(base[m])]
            if covers(self.q, self.y[m], team):
                continue
            free = [n for n in range(len(self.d.robots))
                    if not base[m, n] and fixed.get((m, n)) != 0 and (m, n) not in self.banned]
            if not covers(self.q, self.y[m], team + free):
                self._release(m, team + free, fixed)  # raises _Restart, or there is no nearest
                return self._none(f"no team the map allows covers {self.d.tasks[m].name}")
            uncovered.append(m)
            allowed.append(free)
        return self._levels(base, uncovered, allowed, orders)

    def _release(self, m: int, team: list[int], fixed: dict[Pair, int]) -> None:
        """Drop the fewest questions keeping robots off task m so that a team covers it."""
        owners = sorted({self.fixed[(m, n)][1] for n in range(len(self.d.robots))
                         if fixed.get((m, n)) == 0 and (m, n) not in self.banned})
        for size in range(1, len(owners) + 1):
            for subset in combinations(reversed(owners), size):  # the later questions go first
                self._tick()
                freed = [n for n in range(len(self.d.robots))
                         if (m, n) in self.fixed and self.fixed[(m, n)][1] in subset
                         and fixed.get((m, n)) == 0 and (m, n) not in self.banned]
                if covers(self.q, self.y[m], team + freed):
                    for i in subset:
                        self.dropped[i] = Dropped(self.questions[i], "coverage", task=self.d.tasks[m].name)
                    raise _Restart

    def _drop(self, pair: Pair, reason: str) -> None:
        i = self.fixed[pair][1]
        self.dropped[i] = Dropped(self.questions[i], reason, task=self.d.tasks[pair[0]].name,
                                  robot=self.d.robots[pair[1]].name)
        raise _Restart

    def _levels(self, base: np.ndarray, uncovered: list[int], allowed: list[list[int]],
                orders: list[tuple[str, str]]) -> Nearest:
        caps = [len(a) for a in allowed]
        options: dict[tuple[int, int], list[tuple[int, ...]]] = {}
        for k in range(len(uncovered), sum(caps) + 1):
            found: list[tuple[float, list[Pair], Solution]] = []
            for parts in compositions(k, caps):
                lists = []
                for i, size in enumerate(parts):
                    if (i, size) not in options:
                        options[(i, size)] = list(self._irredundant(uncovered[i], base, allowed[i], size))
                    lists.append(options[(i, size)])
                for combo in product(*lists):
                    additions = sorted((uncovered[i], n) for i, extra in enumerate(combo) for n in extra)
                    if any(p in self.banned for p in additions):
                        continue
                    if self.completes >= self.budget:
                        return self._best(found, base, orders, exact=False)
                    matrix = base.copy()
                    for m, n in additions:
                        matrix[m, n] = 1
                    try:
                        solution = self._complete(matrix, orders)
                    except OutOfTime as exc:  # the best found so far; a late completion is not used
                        return self._best(found, base, orders, exact=False, stopped=str(exc))
                    if solution.feasible and solution.makespan is not None:
                        found.append((round(solution.makespan / EPS) * EPS, additions, solution))
                    else:
                        self._learn(additions, matrix, solution)
            if found:
                return self._best(found, base, orders, exact=True)
        return self._none("every allocation that covers the tasks was scheduled and is infeasible")

    def _irredundant(self, m: int, base: np.ndarray, allowed: list[int], size: int) -> Iterator[tuple[int, ...]]:
        team = [int(n) for n in np.flatnonzero(base[m])]
        for extra in combinations(allowed, size):
            self._tick()  # coverage alone can take long on a large domain
            if covers(self.q, self.y[m], team + list(extra)) and all(
                    not covers(self.q, self.y[m], team + [x for x in extra if x != drop]) for drop in extra):
                yield extra

    def _complete(self, matrix: np.ndarray, orders: list[tuple[str, str]]) -> Solution:
        """S itself when X is A and S keeps the orders (the planner is not asked again)."""
        if np.array_equal(matrix, self.a) and all(
                self.system.tasks[a].finish <= self.system.tasks[b].start + EPS for a, b in orders):
            return self.system
        self.completes += 1
        return self.planner.complete(self.d, Allocation.from_matrix(matrix, self.d), orders or None)

    def _learn(self, additions: list[Pair], matrix: np.ndarray, solution: Solution) -> None:
        """Ban each pair the planner names unreachable; restart when A' itself holds it."""
        for cause in solution.causes:
            if not isinstance(cause, NoMotionPlan) or cause.robot not in self.d.robot_index:
                continue
            n = self.d.robot_index[cause.robot]
            tasks = ([self.d.task_index[cause.task]] if cause.task in self.d.task_index else
                     [m for m, t in enumerate(self.d.tasks) if matrix[m, n] and tuple(cause.to) == tuple(t.origin)])
            if not tasks or (tasks[0], n) in self.banned:
                continue
            pair = (tasks[0], n)
            self.banned.add(pair)
            if pair not in additions:
                if self._live().get(pair) == 1:
                    self._drop(pair, "motion")
                raise _Restart

    # --- answers ------------------------------------------------------------------
    def _best(self, found: list[tuple[float, list[Pair], Solution]], base: np.ndarray,
              orders: list[tuple[str, str]], exact: bool, stopped: str | None = None) -> Nearest:
        if not found and stopped is not None:
            return self._none(f"the search {stopped} before it found one", exact=False, stopped=stopped)
        if not found:
            return self._none("no feasible allocation was found within the search budget", exact=False)
        _, additions, solution = min(found, key=lambda f: (f[0], f[1]))
        matrix = base.copy()
        for m, n in additions:
            matrix[m, n] = 1
        d = self.d
        changed = list(zip(*np.nonzero(matrix != self.target), strict=True))
        return Nearest(
            solution=solution,
            added=[(d.tasks[m].name, d.robots[n].name) for m, n in changed if matrix[m, n]],
            removed=[(d.tasks[m].name, d.robots[n].name) for m, n in changed if not matrix[m, n]],
            orders=orders, dropped=self._dropped(), completes=self.completes, exact=exact,
            reason=None if stopped is None else f"the search {stopped} before it could prove this plan the nearest",
            stopped=stopped)

    def _none(self, reason: str, exact: bool = True, stopped: str | None = None) -> Nearest:
        return Nearest(solution=None, dropped=self._dropped(), completes=self.completes, exact=exact,
                       reason=reason, stopped=stopped)

    def _dropped(self) -> list[Dropped]:
        return [self.dropped[i] for i in sorted(self.dropped)]


def _entries(q: Question) -> list[tuple[tuple[str, str], int]]:
    """The (task, robot) entries a question fixes, with the value it asks for."""
    if isinstance(q, WhyNot):
        return [((q.task, q.robot), 1)]
    if isinstance(q, Why):
        return [((q.task, q.robot), 0)]
    if isinstance(q, Instead):
        return [((q.task, q.replaced), 0), ((q.task, q.by), 1)]
    return []
