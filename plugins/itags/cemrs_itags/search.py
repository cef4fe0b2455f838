"""Greedy best-first search over allocations (ITAGS), guided by TETAQ.

A node is an allocation; the root is the empty one and each edge adds one robot to one
task. A child is generated only when the robot brings some trait the task still lacks
(so the shortfall drops) and the robot can reach the task. Each child is scored with
TETAQ = w_apr * APR + w_nsq * NSQ, its makespan taken from the list scheduler (tasks
still without robots keep their shortest possible duration, the static one plus their
own motion at the team's top speed, and need no travel). The open list pops the lowest
score, ties to the earlier generated node, so the search is deterministic. The goal is
the first popped node with APR 0 and a valid schedule.

The search stops at ``node_budget`` expansions or ``time_limit`` seconds; it then
completes the allocation of the best node it popped (lowest APR, then score) greedily,
each step taking the child of lowest score, and says so in its result.
"""

from __future__ import annotations

import heapq
import math
import time
from dataclasses import dataclass

import numpy as np

from cemrs_itags.fastsched import Precedence, list_schedule
from cemrs_itags.heuristics import apr, lambda_best, lambda_worst, nsq, tetaq
from cemrs_itags.options import ItagsOptions
from cemrs_itags.tables import Tables

EPS = 1e-9


@dataclass
class _Node:
    coalitions: tuple[tuple[int, ...], ...]
    shortfall: np.ndarray  # M x U, max(Y - A Q, 0)
    durations: list[float]
    apr: float
    score: float
    makespan: float


@dataclass(frozen=True)
class SearchResult:
    coalitions: tuple[tuple[int, ...], ...] | None  # None: no allocation found
    nodes_expanded: int
    nodes_generated: int
    scheduler_calls: int
    limit: str | None  # "nodes" or "time" when the search stopped early


class AllocationSearch:
    def __init__(self, tables: Tables, options: ItagsOptions) -> None:
        self.t = tables
        self.opts = options
        domain = tables.domain
        self.Q = np.asarray(domain.Q, dtype=float)
        self.Y = np.asarray(domain.Y, dtype=float)
        self.total = float(self.Y.sum())
        self.best, self.worst = lambda_best(tables), lambda_worst(tables)
        self.prec = Precedence.of(tables.n_tasks, tables.precedence)
        top = max(tables.speed)
        self.placeholder = [
            tables.work[m] + min(v[m] for v in tables.task_len.values()) / top
            for m in range(tables.n_tasks)
        ]
        self.able = [[n for n in range(tables.n_robots) if tables.can_work(n, m)]
                     for m in range(tables.n_tasks)]
        self.scheduler_calls = 0
        self._counter = 0

    def run(self) -> SearchResult:
        deadline = time.perf_counter() + self.opts.time_limit
        root = self._node(tuple(() for _ in range(self.t.n_tasks)), self.Y.copy(),
                          list(self.placeholder))
        heap: list[tuple[float, int, _Node]] = [(root.score, self._tick(), root)]
        seen = {root.coalitions}
        expanded = 0
        best_popped = root
        limit: str | None = None
        while heap:
            if expanded >= self.opts.node_budget:
                limit = "nodes"
                break
            if time.perf_counter() > deadline:
                limit = "time"
                break
            _, _, node = heapq.heappop(heap)
            if node.apr <= EPS and math.isfinite(node.makespan):
                return self._result(node.coalitions, expanded, len(seen), None)
            expanded += 1
            if (node.apr, node.score) < (best_popped.apr, best_popped.score):
                best_popped = node
            for child in self._children(node):
                if child.coalitions in seen or math.isinf(child.score):
                    continue
                seen.add(child.coalitions)
                heapq.heappush(heap, (child.score, self._tick(), child))
        found = self._complete_greedily(best_popped)
        return self._result(found, expanded, len(seen), limit or "exhausted")

    def _result(self, found: tuple[tuple[int, ...], ...] | None, expanded: int, generated: int,
                limit: str | None) -> SearchResult:
        return SearchResult(found, expanded, generated, self.scheduler_calls, limit)

    def _tick(self) -> int:
        self._counter += 1
        return self._counter

    def _node(self, coalitions: tuple[tuple[int, ...], ...], shortfall: np.ndarray,
              durations: list[float]) -> _Node:
        self.scheduler_calls += 1
        result = list_schedule(self.t, coalitions, durations, self.prec)
        makespan = math.inf if result is None else result[0]
        a = apr(self.Y, self.Y - shortfall) if self.total > 0 else 0.0
        score = tetaq(a, nsq(makespan, self.best, self.worst), self.opts.w_apr, self.opts.w_nsq)
        return _Node(coalitions, shortfall, durations, a, score, makespan)

    def _children(self, node: _Node) -> list[_Node]:
        out: list[_Node] = []
        for m in range(self.t.n_tasks):
            lacking = node.shortfall[m] > EPS
            if not lacking.any():
                continue
            current = node.coalitions[m]
            for n in self.able[m]:
                if n in current or not (self.Q[n][lacking] > 0).any():
                    continue
                members = tuple(sorted((*current, n)))
                coalitions = node.coalitions[:m] + (members,) + node.coalitions[m + 1:]
                shortfall = node.shortfall.copy()
                shortfall[m] = np.maximum(shortfall[m] - self.Q[n], 0.0)
                durations = list(node.durations)
                durations[m] = self.t.task_time(m, members)
                out.append(self._node(coalitions, shortfall, durations))
        return out

    def _complete_greedily(self, node: _Node) -> tuple[tuple[int, ...], ...] | None:
        while node.apr > EPS or math.isinf(node.makespan):
            children = [c for c in self._children(node) if math.isfinite(c.score)]
            if not children:
                return None
            node = min(children, key=lambda c: (c.score, c.apr))
        return node.coalitions
