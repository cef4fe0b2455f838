"""``ExactPlanner``: S by one CP-SAT model started from a hint plan, and S' of a given allocation.

``plan`` asks the hint planner (``itags`` by default) for its plan through the
``PlannerMaker`` the plugin manager hands the factory (``PlannerSpec.uses_planners``),
times it with the core's exact paths, hands it to CP-SAT as its first solution and lets
the solver improve it and raise its lower bound until it proves the optimum, uses
its ``deterministic_time`` or the ``time_limit`` runs out. The best plan found (the hint
when CP-SAT finds nothing better) is timed by ``schedule_allocation`` from its allocation
and each robot's order, so it keeps the core's timing semantics exactly; ``stats.gap`` is
(makespan - lower bound) / makespan: with the optimum proven, only the model's rounding of
times to ``resolution`` (about 1e-5). Without a hint and with no plan from CP-SAT within its
limits, S is infeasible with a ``search_limit`` cause naming the limit; ``time_limit_reached``
says the wall clock, not the input, shaped the answer (as ITAGS says it).

``time_limit`` bounds the whole call (issue 14): the map's shortest paths are found under
the core's ``paths_deadline``, the hint planner runs under that same deadline (it cannot
extend it; ITAGS stops its search and its solver there), and CP-SAT gets what the hint
leaves. When the paths (or the hint) take
all of it before any plan exists, the answer is infeasible with a ``search_limit`` cause
of kind ``time``; with a plan in hand it is the best plan so far.
"""

from __future__ import annotations

import math
import time
from collections.abc import Sequence

from cemrs_core.plugin import (
    Allocation,
    Domain,
    OptionError,
    PathsTimeout,
    PlannerMaker,
    PlanStats,
    PluginError,
    SearchLimit,
    ShortestPaths,
    Solution,
    coalitions_of,
    covers,
    cp_model,
    paths_deadline,
    routes_of,
    schedule_allocation,
)
from cemrs_exact.model import JointModel, add_hint, arc_count, build, candidates
from cemrs_exact.options import ExactOptions
from cemrs_exact.travel import Travel, travel_of

BUILD_SECONDS_PER_ARC = 40e-6  # building the joint model, per robot-task arc (development machine)


class ExactStats(PlanStats, total=False):
    """The exact planner's ``stats`` (docs/planner-exact.md), beside the core's keys."""

    hint: str  # the hint planner, or "none (why)"
    hint_seconds: float
    hint_makespan: float  # the hint timed on the core's paths
    solver_status: str  # CP-SAT's, lower case
    deterministic_time_used: float
    lower_bound: float  # seconds: the lesser of CP-SAT's bound and the makespan
    gap: float  # 1 - lower_bound / makespan
    optimal: bool  # CP-SAT proved its model's optimum
    # [seconds since the call began, makespan] of the hint and of each plan CP-SAT found, in
    # order (CP-SAT's in its model's times, rounded down to resolution): a timing, so
    # --no-timings leaves it out with the other *_seconds keys
    incumbent_seconds: list[list[float]]


class ExactPlanner:
    """The joint CP-SAT model, anytime; the same options and seed give the same plan as long
    as ``deterministic_time`` (not ``time_limit``) stops the solver. ``planners`` makes the
    hint planner (the plugin manager's, when it makes this one); without it CP-SAT starts
    alone and ``stats.hint`` says why."""

    def __init__(self, options: ExactOptions | None = None, seed: int = 0, *,
                 planners: PlannerMaker | None = None) -> None:
        self.options = options if options is not None else ExactOptions()
        self.seed = seed
        self.planners = planners

    def plan(self, domain: Domain) -> Solution:
        clock = time.perf_counter()
        opts = self.options
        deadline = clock + opts.time_limit
        stats: ExactStats = {}
        team = Allocation({t.name: [r.name for r in domain.robots] for t in domain.tasks}, domain)
        try:  # time_limit bounds the whole call: the paths of a huge map and the hint too
            with paths_deadline(deadline):
                paths = ShortestPaths(domain.map)
                travel = travel_of(domain, paths)
                if any(not covers(domain.Q, domain.Y[m], candidates(domain, travel, m))
                       for m in range(travel.n_tasks)):
                    return _done(schedule_allocation(domain, team, paths=paths), stats, clock)  # the team's causes
                hint = self._hint(domain, paths, stats, deadline - time.perf_counter())
        except PathsTimeout:
            return self._out_of_time(domain, stats, clock)
        trace = [[round(time.perf_counter() - clock, 4), hint.makespan]] \
            if hint is not None and hint.makespan is not None else []
        stats["incumbent_seconds"] = trace  # CP-SAT's plans join the hint's as they come
        left = deadline - time.perf_counter()
        # the hint took it all, or too much to build the model in what is left (at 20x40 that
        # takes seconds): the hint is the plan, or there is none
        if left <= BUILD_SECONDS_PER_ARC * arc_count(domain, travel):
            return _done(hint, _limited(stats, opts.time_limit), clock) if hint is not None else \
                self._out_of_time(domain, stats, clock)
        precedence = [(domain.task_index[a], domain.task_index[b]) for a, b in domain.precedence]
        horizon = hint.makespan if hint is not None and hint.makespan is not None else _horizon(travel)
        jm = build(domain, travel, None, precedence, opts.resolution, horizon)
        if hint is not None:
            add_hint(jm, *_indexed(domain, hint))
        left = deadline - time.perf_counter()
        best = self._solve(domain, jm, paths, (), hint, opts.deterministic_time, left, stats, (clock, trace))
        if best is None:  # no hint, and CP-SAT found no plan within its limits
            return self._none_found(domain, stats, clock)
        return _done(best, stats, clock)

    def _none_found(self, domain: Domain, stats: ExactStats, clock: float) -> Solution:
        """No plan from CP-SAT alone: infeasible, with the limit that stopped it as the cause."""
        budget = self.options.deterministic_time
        if stats.get("deterministic_time_used", 0.0) >= budget:
            return self._out_of_time(domain, stats, clock, what="deterministic_time", limit=budget)
        return self._out_of_time(domain, stats, clock)

    def complete(self, domain: Domain, allocation: Allocation,
                 orders: Sequence[tuple[str, str]] | None = None) -> Solution:
        """S' for ``allocation`` exactly as given, its robots' orders chosen by CP-SAT.

        ``time_limit`` bounds this call too (the paths); CP-SAT gets ``complete_time_limit``
        or what is left of it, whichever is less."""
        clock = time.perf_counter()
        deadline = clock + self.options.time_limit
        asked = list(orders or [])
        stats: ExactStats = {}
        try:
            with paths_deadline(deadline):
                paths = ShortestPaths(domain.map)
                listed = schedule_allocation(domain, allocation, asked, paths=paths)  # the causes, or a first plan
                if not listed.feasible or listed.makespan is None:
                    return _done(listed, stats, clock)
                travel = travel_of(domain, paths)
        except PathsTimeout:
            return self._out_of_time(domain, stats, clock, allocation)
        wall = min(self.options.complete_time_limit, deadline - time.perf_counter())
        if wall <= 0:  # the list schedule is the best plan so far
            return _done(listed, _limited(stats, self.options.time_limit), clock)
        coalitions, routes, starts = _indexed(domain, listed)
        precedence = [(domain.task_index[a], domain.task_index[b]) for a, b in [*domain.precedence, *asked]]
        jm = build(domain, travel, coalitions, precedence, self.options.resolution, listed.makespan)
        add_hint(jm, coalitions, routes, starts)
        wall = min(wall, deadline - time.perf_counter())  # building the model took some too
        best = self._solve(domain, jm, paths, asked, listed, self.options.complete_deterministic_time, wall, stats)
        return _done(best or listed, stats, clock)

    def _hint(self, domain: Domain, paths: ShortestPaths, stats: ExactStats,
              seconds: float) -> Solution | None:
        """The hint planner's plan within ``seconds``, timed on the exact paths (None: no hint)."""
        name = self.options.hint.strip().lower()
        if not name:
            stats["hint"] = "none"
            return None
        if name == "exact":
            raise OptionError("exact: hint must name another planner (or '' for none), not exact itself")
        if seconds <= 0:
            stats["hint"] = "none (no time left)"
            return None
        if self.planners is None:
            stats["hint"] = "none (no planner to ask: exact was not made by the plugin manager)"
            return None
        try:
            planner = self.planners(name, self.seed)
        except PluginError as exc:  # not installed (or disabled): CP-SAT starts alone
            stats["hint"] = f"none ({' '.join(str(exc).split())})"
            return None
        began = time.perf_counter()
        found = planner.plan(domain)  # under the caller's paths_deadline: it cannot extend it
        stats["hint"], stats["hint_seconds"] = name, time.perf_counter() - began
        if found.stats.get("time_limit_reached"):
            stats["time_limit_reached"] = True  # time shaped the hint, so the plan too
        if not found.feasible:
            return None
        routes = {r: list(p.route) for r, p in found.robots.items()}
        timed = schedule_allocation(domain, found.alloc(domain), routes=routes, paths=paths)
        if timed.makespan is not None:
            stats["hint_makespan"] = timed.makespan
        return timed if timed.feasible else None

    def _out_of_time(self, domain: Domain, stats: ExactStats, clock: float,
                     asked: Allocation | None = None, what: str = "time", limit: float | None = None) -> Solution:
        """No plan: a limit (by default the time limit, which the paths and the hint took)
        stopped the call first; a completion keeps the allocation it was asked for."""
        limit = self.options.time_limit if limit is None else limit
        shown = asked.as_dict() if asked is not None else {t.name: [] for t in domain.tasks}
        out = Solution(feasible=False, makespan=None, allocation=shown, causes=[SearchLimit(what=what, limit=limit)])
        return _done(out, _limited(stats, limit, what), clock)

    def _solve(self, domain: Domain, jm: JointModel, paths: ShortestPaths, orders: Sequence[tuple[str, str]],
               fallback: Solution | None, deterministic: float, wall: float, stats: ExactStats,
               trace: tuple[float, list[list[float]]] | None = None) -> Solution | None:
        """The better of ``fallback`` and CP-SAT's best plan, timed exactly; the bound in stats.
        With ``trace`` (the call's start, a list), each plan CP-SAT finds is appended to it."""
        solver = cp_model.CpSolver()
        params = solver.parameters
        params.num_workers = self.options.workers
        params.interleave_search = self.options.workers > 1  # one thread: deterministic
        params.random_seed = self.seed
        params.max_deterministic_time = deterministic
        params.max_time_in_seconds = max(wall, 0.05)
        params.catch_sigint_signal = False  # Ctrl-C stops cemrs (CP-SAT's handler aborts the process after)
        status = solver.solve(jm.model, _incumbents(*trace, jm.resolution) if trace is not None else None)
        stats["solver_status"] = solver.status_name(status).lower()
        stats["deterministic_time_used"] = round(solver.response_proto.deterministic_time, 3)
        if status not in (cp_model.OPTIMAL, cp_model.INFEASIBLE) and \
                solver.response_proto.deterministic_time < deterministic:
            stats["time_limit_reached"] = True  # the wall clock, not the effort bound, stopped it
        best = fallback
        if status in (cp_model.OPTIMAL, cp_model.FEASIBLE):
            coalitions, routes = coalitions_of(jm.member, solver), routes_of(jm.arcs, solver)
            allocation = Allocation({t.name: [domain.robots[n].name for n in coalitions[m]]
                                     for m, t in enumerate(domain.tasks)}, domain)
            named = {r.name: [domain.tasks[m].name for m in routes[n]] for n, r in enumerate(domain.robots)}
            found = schedule_allocation(domain, allocation, orders, routes=named, paths=paths)
            if found.feasible and found.makespan is not None and (
                    best is None or best.makespan is None or found.makespan < best.makespan):
                best = found
        bound = solver.best_objective_bound * jm.resolution if status != cp_model.INFEASIBLE else math.inf
        if best is not None and best.makespan is not None:
            stats["lower_bound"] = min(bound, best.makespan)
            stats["gap"] = 0.0 if best.makespan <= 0 else max(0.0, 1 - stats["lower_bound"] / best.makespan)
            stats["optimal"] = status == cp_model.OPTIMAL
        return best


def _incumbents(clock: float, out: list[list[float]], resolution: float) -> cp_model.CpSolverSolutionCallback:
    """A callback appending [seconds since ``clock``, makespan] of each plan CP-SAT finds to
    ``out``; it only reads the solution, so the search and its plans are the same without it.
    (Defined here, not at import, since ``cp_model`` loads OR-tools on first use.)"""

    class Incumbents(cp_model.CpSolverSolutionCallback):
        def on_solution_callback(self) -> None:
            out.append([round(time.perf_counter() - clock, 4), self.objective_value * resolution])

    return Incumbents()


def _indexed(domain: Domain, s: Solution) -> tuple[list[tuple[int, ...]], list[list[int]], list[float]]:
    """(coalitions, routes, starts) of a feasible solution, by index."""
    coalitions = [tuple(domain.robot_index[r] for r in s.allocation[t.name]) for t in domain.tasks]
    routes = [[domain.task_index[t] for t in s.robots[r.name].route] if r.name in s.robots else []
              for r in domain.robots]
    return coalitions, routes, [s.tasks[t.name].start for t in domain.tasks]


def _horizon(travel: Travel) -> float:
    """No sensible plan is longer: the tasks one after another, each after the longest travel
    any robot could make to it and taking its longest time."""
    total = 0.0
    for m in range(travel.n_tasks):
        hops = [t for n in range(travel.n_robots) for t in [travel.start[n][m], *(row[m] for row in travel.move[n])]
                if math.isfinite(t)]
        own = [travel.task_time(m, [n]) for n in range(travel.n_robots) if math.isfinite(travel.own_len(n, m))]
        slow = [travel.work[m] + travel.ground_len[m] / v for v in travel.speed if math.isfinite(travel.ground_len[m])]
        total += max(hops, default=0.0) + max([*own, *slow], default=travel.work[m])
    return total


def _limited(stats: ExactStats, limit: float, what: str = "time") -> ExactStats:
    """The stats of a call a limit stopped (by default the time limit), as ITAGS words them."""
    stats.update({"search_limit": what, "search_limit_value": limit})
    if what == "time":
        stats["time_limit_reached"] = True
    return stats


def _done(solution: Solution, stats: ExactStats, clock: float) -> Solution:
    solution.stats.update(stats)
    solution.stats["plan_seconds"] = time.perf_counter() - clock
    return solution
