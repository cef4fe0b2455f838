"""Greedy best-first search over allocations (ITAGS), guided by TETAQ.

A node is an allocation; the root is the empty one and each edge adds one robot to one
task. A child is generated only when the robot brings some trait the task still lacks
(so the shortfall drops), or is the first robot of a task that requires nothing (a task
is covered only with a robot), and the robot can reach the task. Each child is scored with
TETAQ = w_apr * APR + w_nsq * NSQ. Its makespan is the list schedule's of the
allocation with every task it does not cover yet (empty coalitions included) filled
by ``fill.Filler``, so NSQ judges a partial allocation by the full plan it
leads to. The open list pops the lowest score; ties go to the lower sum
of task finish times, then to the earlier generated node, so the search is
deterministic. The goal is the first popped node with APR 0, a robot on every task and a
valid schedule. Opt-in (``goal_nodes`` > 0): the search then goes on for that many more
expansions, shortest filled makespan first, and returns the shortest goal it met.

The search stops at ``node_budget`` expansions or at the call's deadline (``time_limit``
from the start of the call, under the core's ``paths_deadline``, or an earlier one of a
caller); it then returns the best goal node generated so far (lowest score) or, when there
is none, fills the best popped node (lowest APR, then score): greedily, each step taking
the child of lowest score, or at the deadline with the default plan's coalitions at once.
The result says which limit stopped it (``exhausted`` when the open list ran empty first).
"""

from __future__ import annotations

import heapq
import math
from dataclasses import dataclass

import numpy as np

from cemrs_core.plugin import EPS
from cemrs_itags.options import ItagsOptions
from cemrs_itags.scheduling.listsched import Coverage, Precedence
from cemrs_itags.search.fill import Coalitions, Filler, out_of_time
from cemrs_itags.search.heuristics import apr, lambda_best, lambda_worst, nsq, tetaq
from cemrs_itags.tables import Tables


@dataclass
class _Node:
    coalitions: Coalitions
    shortfall: np.ndarray  # M x U, max(Y - A Q, 0)
    apr: float
    score: float
    makespan: float
    flow: float

    def key(self) -> tuple[float, float]:
        return (self.score, self.flow)

    def refine_key(self) -> tuple[float, float, float]:
        """The order after the first goal: makespan, then APR (a plateau of equal makespans
        is followed down to a goal, not across), then the sum of finishes."""
        return (self.makespan, self.apr, self.flow)


@dataclass(frozen=True)
class SearchResult:
    coalitions: Coalitions | None  # None: no allocation found
    nodes_expanded: int
    nodes_generated: int
    scheduler_calls: int
    limit: str | None  # "nodes", "time" or "exhausted" when no goal was popped


def _better_goal(a: _Node, b: _Node) -> bool:
    """Goal a beats goal b: a shorter list-schedule makespan, then a lower sum of finishes."""
    return (a.makespan, a.flow) < (b.makespan, b.flow)


class AllocationSearch:
    def __init__(self, tables: Tables, options: ItagsOptions, seed: int = 0) -> None:
        self.t = tables
        self.opts = options
        domain = tables.domain
        self.Q = np.asarray(domain.Q, dtype=float)
        self.Y = np.asarray(domain.Y, dtype=float)
        self.best, self.worst = lambda_best(tables), lambda_worst(tables)
        self.prec = Precedence.of(tables.n_tasks, tables.precedence)
        self.able = tuple(tuple(n for n in range(tables.n_robots) if tables.can_work(n, m))
                          for m in range(tables.n_tasks))
        self.coverage = Coverage(
            traits=tuple(tuple(float(x) for x in row) for row in self.Q),
            required=tuple(tuple(float(x) for x in row) for row in self.Y),
            able=self.able,
        )
        self.filler = Filler(tables, self.coverage, self.prec, options.default_plan_effort,
                                   solver_seconds=options.default_plan_solver, options=options,
                                   seed=seed)
        self._counter = 0

    def run(self) -> SearchResult:
        root = self._node(tuple(() for _ in range(self.t.n_tasks)), self.Y.copy())
        heap: list[tuple[tuple[float, float], int, _Node]] = [(root.key(), self._tick(), root)]
        seen = {root.coalitions}
        expanded = 0
        best_popped = root
        best_goal: _Node | None = None
        limit: str | None = None
        while heap:
            if expanded >= self.opts.node_budget:
                limit = "nodes"
                break
            if out_of_time():  # the call's deadline (ITAGS's time_limit, or an earlier caller's)
                limit = "time"
                break
            _, _, node = heapq.heappop(heap)
            if self._is_goal(node):
                if self.opts.goal_nodes > 0:
                    node, more = self._refine(node, heap, seen)
                    expanded += more
                return self._result(node.coalitions, expanded, len(seen), None)
            expanded += 1
            if (node.apr, node.score) < (best_popped.apr, best_popped.score):
                best_popped = node
            for child in self._new_children(node, seen):
                if self._is_goal(child) and (best_goal is None or child.key() < best_goal.key()):
                    best_goal = child
                heapq.heappush(heap, (child.key(), self._tick(), child))
        if best_goal is not None:
            found: Coalitions | None = best_goal.coalitions
        elif limit == "time":  # no time for a greedy descent: the default plan completes it
            found = self.filler.fill(best_popped.coalitions)
        else:
            found = self._fill_greedily(best_popped)
        return self._result(found, expanded, len(seen), limit or "exhausted")

    def _refine(self, goal: _Node, heap: list[tuple[tuple[float, float], int, _Node]],
                seen: set[Coalitions]) -> tuple[_Node, int]:
        """The opt-in phase after the first goal (``goal_nodes`` > 0): the open nodes are
        re-ordered by ``_Node.refine_key``, nodes not shorter than the best goal are
        dropped, and up to ``goal_nodes`` more are expanded; the goal of least makespan
        wins."""
        best = goal
        ordered = [(n.refine_key(), tick, n) for _, tick, n in heap]
        heapq.heapify(ordered)
        expanded = 0
        while ordered and expanded < self.opts.goal_nodes and not out_of_time():
            _, _, node = heapq.heappop(ordered)
            if not _better_goal(node, best):
                continue
            if self._is_goal(node):
                best = node
                continue
            expanded += 1
            for child in self._new_children(node, seen):
                if _better_goal(child, best):
                    heapq.heappush(ordered, (child.refine_key(), self._tick(), child))
        return best, expanded

    @staticmethod
    def _is_goal(node: _Node) -> bool:
        return (node.apr <= EPS and all(node.coalitions) and math.isfinite(node.makespan))

    def _result(self, found: Coalitions | None, expanded: int, generated: int,
                limit: str | None) -> SearchResult:
        return SearchResult(found, expanded, generated, self.filler.scheduler_calls, limit)

    def _tick(self) -> int:
        self._counter += 1
        return self._counter

    def _node(self, coalitions: Coalitions, shortfall: np.ndarray,
              value: tuple[float, float] | None = None, scored: bool = False) -> _Node:
        if not scored:
            value = self.filler.evaluate(coalitions)
        makespan, flow = (math.inf, math.inf) if value is None else value
        a = apr(self.Y, self.Y - shortfall)
        score = tetaq(a, nsq(makespan, self.best, self.worst), self.opts.w_apr, self.opts.w_nsq)
        return _Node(coalitions, shortfall, a, score, makespan, flow)

    def _children(self, node: _Node) -> list[_Node]:
        made: list[tuple[Coalitions, np.ndarray]] = []
        filled: list[Coalitions] = []
        rows: list[list[float]] = []
        # a child changes one task's coalition: its filling and durations are its parent's but there
        base = self.filler.fill(node.coalitions)
        row = [self.filler.duration(m, c) for m, c in enumerate(base)]
        for m in range(self.t.n_tasks):
            lacking = node.shortfall[m] > EPS
            short = bool(lacking.any())
            current = node.coalitions[m]
            if current and not short:
                continue
            for n in self.able[m]:
                if n in current or (short and not (self.Q[n][lacking] > 0).any()):
                    continue
                members = tuple(sorted((*current, n)))
                coalitions = node.coalitions[:m] + (members,) + node.coalitions[m + 1:]
                shortfall = node.shortfall.copy()
                shortfall[m] = np.maximum(shortfall[m] - self.Q[n], 0.0)
                made.append((coalitions, shortfall))
                own = self.filler.complete(m, members)
                filled.append(base[:m] + (own,) + base[m + 1:])
                rows.append([*row[:m], self.filler.duration(m, own), *row[m + 1:]])
        values = self.filler.values(filled, rows=rows)  # all siblings at once
        return [self._node(c, s, v, scored=True) for (c, s), v in zip(made, values, strict=True)]

    def _new_children(self, node: _Node, seen: set[Coalitions]) -> list[_Node]:
        """The children not generated before that have a schedule, now marked as seen."""
        out = []
        for child in self._children(node):
            if child.coalitions not in seen and not math.isinf(child.score):
                seen.add(child.coalitions)
                out.append(child)
        return out

    def _fill_greedily(self, node: _Node) -> Coalitions | None:
        while not self._is_goal(node):
            children = [c for c in self._children(node) if math.isfinite(c.score)]
            if not children:
                return None
            node = min(children, key=_Node.key)
        return node.coalitions
