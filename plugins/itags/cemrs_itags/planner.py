"""``ItagsPlanner``: the system solution S of a domain, and S' of a given allocation."""

from __future__ import annotations

import math
import time
from collections.abc import Sequence
from typing import Any

from cemrs_core.plugin import (
    Allocation,
    Domain,
    PathsTimeout,
    SearchLimit,
    Solution,
    coverage_causes,
    paths_deadline,
    precedence_causes,
)
from cemrs_itags.build import ItagsStats, feasible_solution, infeasible_solution
from cemrs_itags.feasibility import motion_causes, team_causes, transfer_causes
from cemrs_itags.motion.planner import MotionPlanner
from cemrs_itags.options import ItagsOptions
from cemrs_itags.scheduling.scheduler import schedule
from cemrs_itags.scheduling.timing import Schedule
from cemrs_itags.search.best_first import AllocationSearch
from cemrs_itags.search.canonical import canonical
from cemrs_itags.search.chains import Chains
from cemrs_itags.search.fill import Coalitions, out_of_time
from cemrs_itags.tables import Tables, build_tables


class ItagsPlanner:
    """ITAGS: greedy best-first allocation search, CP-SAT schedules, OMPL motion plans.

    ``seed`` seeds OMPL (and CP-SAT); the same domain, options and seed always give the
    same solution.
    """

    def __init__(self, options: ItagsOptions | None = None, seed: int = 0) -> None:
        self.options = options if options is not None else ItagsOptions()
        self.seed = seed

    def plan(self, domain: Domain) -> Solution:
        """S for D: the allocation ITAGS finds, its exact schedule and its motion plans."""
        clock = time.perf_counter()
        # time_limit bounds the whole call: the paths of a huge map, the search, the solver
        with paths_deadline(clock + self.options.time_limit):
            return self._plan(domain, clock)

    def _plan(self, domain: Domain, clock: float) -> Solution:
        try:
            tables, stats = self._tables(domain)
        except PathsTimeout:
            return self._out_of_time(domain, clock)
        empty: list[tuple[int, ...]] = [() for _ in domain.tasks]
        causes = team_causes(tables)
        if causes:
            return infeasible_solution(tables, empty, causes, self._done(stats, clock))
        search = AllocationSearch(tables, self.options, self.seed)
        chains = Chains(tables, search, self.options, self.seed)
        try:
            return self._searched(tables, search, chains, stats, clock)
        finally:
            chains.cancel()

    def _searched(self, tables: Tables, search: AllocationSearch, chains: Chains, stats: ItagsStats,
                  clock: float) -> Solution:
        empty: list[tuple[int, ...]] = [() for _ in range(tables.n_tasks)]
        result = search.run()
        stats.update({"nodes_expanded": result.nodes_expanded, "nodes_generated": result.nodes_generated,
                      "scheduler_calls": result.scheduler_calls})
        if result.limit is not None:
            stats["search_limit"] = result.limit
            stats["search_limit_value"] = {"time": self.options.time_limit, "nodes": self.options.node_budget}.get(
                result.limit, result.nodes_expanded)
        if result.coalitions is None:
            causes = transfer_causes(tables, [range(tables.n_robots)] * tables.n_tasks)
            return infeasible_solution(tables, empty, causes, self._done(stats, clock))
        coalitions, hint = result.coalitions, None
        if self.options.improve_seconds > 0 and result.limit != "time":
            coalitions, hint = self._improved(chains, coalitions, stats)
            coalitions, hint = self._canonical(tables, search, coalitions, hint, stats)
        return self._scheduled(tables, coalitions, tables.precedence, stats, clock, hint)

    @staticmethod
    def _improved(chains: Chains, coalitions: Coalitions, stats: ItagsStats
                  ) -> tuple[Coalitions, Schedule | None]:
        """The improvement phase, ``improve_chains`` chains of it side by side
        (``search/chains.py``): the shortest plan wins, ties to the lower chain."""
        done = chains.run(coalitions)
        best = min(range(len(done)), key=lambda i: (done[i].after, i))
        evaluations = sum(d.evaluations for d in done)
        polishes = sum(d.polishes for d in done)
        stats.update({"improve_evaluations": evaluations, "improve_polishes": polishes,
                      "searched_makespan": done[0].before})
        if len(done) > 1:
            stats.update({"improve_chains": len(done), "improve_best_chain": best})
        stats["scheduler_calls"] += evaluations + polishes
        return done[best].coalitions, done[best].schedule

    def _canonical(self, tables: Tables, search: AllocationSearch, coalitions: Any, hint: Schedule | None,
                   stats: ItagsStats) -> tuple[Any, Schedule | None]:
        """Same-type swaps to the plan of least flow (``search/canonical.py``), kept when its
        exact schedule is no longer than the plan's."""
        fixed, evaluations = canonical(tables, search.filler, coalitions)
        stats["scheduler_calls"] += evaluations
        if fixed == tuple(tuple(c) for c in coalitions):
            return coalitions, hint
        before = schedule(tables, coalitions, tables.precedence, self.options, self.seed, hint=hint).schedule
        after = schedule(tables, fixed, tables.precedence, self.options, self.seed).schedule
        stats["scheduler_calls"] += 2
        if after is None or before is None or after.makespan > before.makespan + 1e-9:
            return coalitions, hint
        return fixed, after

    def complete(
        self,
        domain: Domain,
        allocation: Allocation,
        orders: Sequence[tuple[str, str]] | None = None,
    ) -> Solution:
        """S' for A' exactly as given (plus ``orders``: (first, second) pairs), or why not."""
        clock = time.perf_counter()
        with paths_deadline(clock + self.options.time_limit):
            return self._complete(domain, allocation, orders, clock)

    def _complete(self, domain: Domain, allocation: Allocation, orders: Sequence[tuple[str, str]] | None,
                  clock: float) -> Solution:
        try:
            tables, stats = self._tables(domain)
        except PathsTimeout:
            return self._out_of_time(domain, clock)
        coalitions = [tuple(domain.robot_index[r] for r in allocation.coalition(t.name))
                      for t in domain.tasks]
        asked = list(orders or [])
        names = [t.name for t in domain.tasks]
        causes = [*coverage_causes(domain, allocation), *precedence_causes(names, domain.precedence, asked),
                   *motion_causes(tables, coalitions)]
        if causes:
            return infeasible_solution(tables, coalitions, causes, self._done(stats, clock))
        precedence = sorted({*tables.precedence,
                             *((domain.task_index[a], domain.task_index[b]) for a, b in asked)})
        return self._scheduled(tables, coalitions, precedence, stats, clock)

    # --- shared steps ---------------------------------------------------------------
    def _tables(self, domain: Domain) -> tuple[Tables, ItagsStats]:
        motion = MotionPlanner(domain.map, self.seed, self.options)
        tables = build_tables(domain, motion)
        return tables, {"motion_queries": motion.queries, "motion_cache_hits": motion.cache_hits,
                        "nodes_expanded": 0, "scheduler_calls": 0}

    def _scheduled(
        self,
        tables: Tables,
        coalitions: Sequence[Sequence[int]],
        precedence: Sequence[tuple[int, int]],
        stats: ItagsStats,
        clock: float,
        hint: Schedule | None = None,
    ) -> Solution:
        exact = schedule(tables, coalitions, precedence, self.options, self.seed, hint=hint)
        stats["scheduler_calls"] += 1
        stats["schedule_optimal"] = exact.optimal
        if not exact.optimal:
            stats["schedule_gap"] = exact.gap
        if exact.schedule is None or not math.isfinite(exact.schedule.makespan):
            causes = transfer_causes(tables, coalitions)
            return infeasible_solution(tables, coalitions, causes, self._done(stats, clock))
        return feasible_solution(tables, coalitions, exact.schedule, self._done(stats, clock))

    def _out_of_time(self, domain: Domain, clock: float) -> Solution:
        """No plan: the paths alone took the whole time limit."""
        stats = self._done({"search_limit": "time", "search_limit_value": self.options.time_limit}, clock)
        return Solution(feasible=False, makespan=None, allocation={t.name: [] for t in domain.tasks},
                        causes=[SearchLimit(what="time", limit=self.options.time_limit)], stats=stats)

    @staticmethod
    def _done(stats: ItagsStats, clock: float) -> ItagsStats:
        stats["plan_seconds"] = time.perf_counter() - clock
        if out_of_time():  # time, not the input alone, decided this plan
            stats["time_limit_reached"] = True
        return stats
