"""The ``Solution`` S = <A, sigma, M> of a schedule: task times, routes and travel legs."""

from __future__ import annotations

from collections.abc import Sequence

from cemrs_core.plugin import Allocation, Cause, Leg, PlanStats, RobotPlan, SearchLimit, Solution, TaskPlan
from cemrs_itags.motion.paths import MotionPlan
from cemrs_itags.motion.planner import Mobility
from cemrs_itags.scheduling.timing import Schedule
from cemrs_itags.tables import Tables


class ItagsStats(PlanStats, total=False):
    """ITAGS' ``stats`` (docs/planner-itags.md, "What stats holds"), beside the core's keys."""

    motion_queries: int  # distinct motion queries the domain needed
    motion_cache_hits: int  # of those, already in the process cache
    nodes_expanded: int
    nodes_generated: int
    scheduler_calls: int  # list schedules in the search plus exact schedules
    improve_evaluations: int  # allocations the improvement phase scheduled, over all chains
    improve_polishes: int  # exact re-schedules of its incumbents
    searched_makespan: float  # what the search alone reached, before improving
    improve_chains: int  # with more than one chain
    improve_best_chain: int  # the chain whose plan won
    schedule_gap: float  # only when the exact scheduler stopped before proving optimality


def _plan(tables: Tables, mobility: Mobility, a: tuple[float, float], b: tuple[float, float]) -> MotionPlan:
    plan = tables.plans[(mobility, a, b)]
    assert plan is not None, "a schedule only uses paths that exist"
    return plan


def feasible_solution(
    tables: Tables, coalitions: Sequence[Sequence[int]], sched: Schedule, stats: ItagsStats
) -> Solution:
    domain = tables.domain
    tasks: dict[str, TaskPlan] = {}
    for m, task in enumerate(domain.tasks):
        motion = _plan(tables, tables.coalition_mobility(coalitions[m]), tables.origin[m], tables.end[m])
        tasks[task.name] = TaskPlan(start=sched.start[m], finish=sched.finish[m],
                                    duration=sched.duration[m], path=list(motion.path),
                                    length=motion.length)
    robots: dict[str, RobotPlan] = {}
    for n, robot in enumerate(domain.robots):
        legs: list[Leg] = []
        here, depart = tables.start[n], 0.0
        for m in sched.routes[n]:
            motion = _plan(tables, tables.mobility[n], here, tables.origin[m])
            legs.append(Leg(to_task=domain.tasks[m].name, to=tables.origin[m], path=list(motion.path),
                            length=motion.length, depart=depart,
                            arrive=depart + motion.length / tables.speed[n], from_=here))
            here, depart = tables.end[m], sched.finish[m]
        robots[robot.name] = RobotPlan(route=[domain.tasks[m].name for m in sched.routes[n]],
                                       makespan=sched.robot_makespan(n), legs=legs)
    allocation = _allocation(tables, coalitions)
    return Solution(feasible=True, makespan=sched.makespan, allocation=allocation.as_dict(),
                    tasks=tasks, robots=robots, stats=stats)


def infeasible_solution(
    tables: Tables, coalitions: Sequence[Sequence[int]], causes: Sequence[Cause],
    stats: ItagsStats,
) -> Solution:
    if not causes:  # no cause in the problem: the planner's own limit stopped it; say which
        causes = [SearchLimit(what=str(stats.get("search_limit") or "search"),
                              limit=float(stats.get("search_limit_value", 0.0)))]
    return Solution(feasible=False, makespan=None,
                    allocation=_allocation(tables, coalitions).as_dict(),
                    causes=list(causes), stats=stats)


def _allocation(tables: Tables, coalitions: Sequence[Sequence[int]]) -> Allocation:
    domain = tables.domain
    return Allocation({domain.tasks[m].name: [domain.robots[n].name for n in c]
                       for m, c in enumerate(coalitions)}, domain)
