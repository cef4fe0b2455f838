"""The timing semantics as a part for planner authors: allocation in, ``Solution`` out.

``schedule_allocation(domain, allocation, orders)`` is the forward pass of the problem's
timing semantics. A coalition moves at its slowest member's speed, so task m takes
``beta_m = duration + path length / min speed``; each robot does its tasks one at a time
in route order, travelling at its own speed from its start (or its previous task's
destination) to the next origin; a task starts at the latest of its members' arrivals
and its predecessors' finishes (the task network plus the asked ``orders``).

Without ``routes`` each robot's order comes from a deterministic list schedule: among
the tasks whose predecessors are all scheduled, take the one that can start earliest
(ties by the domain's task order). Infeasible allocations give an infeasible
``Solution`` with the causes of ``cemrs_core.model.rules`` and ``NoMotionPlan`` for points a
robot cannot reach; a feasible one passes ``cemrs_core.model.check.check_solution``.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence

from cemrs_core.kit.paths import PathPlan, ShortestPaths
from cemrs_core.model import rules
from cemrs_core.model.causes import CauseType, NoMotionPlan, PrecedenceViolation
from cemrs_core.model.cycles import find_cycle
from cemrs_core.model.domain import Domain
from cemrs_core.model.solution import Allocation, Leg, RobotPlan, Solution, TaskPlan

XY = tuple[float, float]

__all__ = ["schedule_allocation"]


def _infeasible(allocation: Allocation, causes: Sequence[CauseType]) -> Solution:
    return Solution(feasible=False, makespan=None, allocation=allocation.as_dict(), causes=list(causes))


def schedule_allocation(
    domain: Domain,
    allocation: Allocation,
    orders: Sequence[tuple[str, str]] = (),
    *,
    routes: Mapping[str, Sequence[str]] | None = None,
    paths: ShortestPaths | None = None,
) -> Solution:
    """The earliest-time ``Solution`` for ``allocation`` exactly as given.

    ``orders`` are (first, second) pairs: ``first`` finishes before ``second`` starts.
    ``routes`` (robot -> its tasks in order) fixes robots' orders; a robot it does not
    name is ordered by the list schedule. ``paths`` defaults to
    ``ShortestPaths(domain.map)``. Raises ``ValueError`` for an order or route naming an
    unknown task or robot, or a route that is not exactly its robot's tasks.
    """
    names = [t.name for t in domain.tasks]
    for pair in orders:
        for name in pair:
            if name not in domain.task_index:
                raise ValueError(f"asked order {list(pair)} names unknown task '{name}'")
    fixed = _fixed_routes(domain, allocation, routes or {})
    causes = rules.coverage_causes(domain, allocation) + rules.precedence_causes(
        names, domain.precedence, orders)
    if causes:
        return _infeasible(allocation, causes)
    paths = paths or ShortestPaths(domain.map)
    motion = _motion(domain, allocation, paths)
    if isinstance(motion, list):
        return _infeasible(allocation, motion)
    before: dict[str, list[str]] = {t: [] for t in names}  # lists, not sets: a cycle named is named alike
    for a, b in dict.fromkeys([*domain.precedence, *orders]):
        before[b].append(a)
    return _list_schedule(domain, allocation, paths, motion, before, fixed)


def _fixed_routes(domain: Domain, allocation: Allocation, routes: Mapping[str, Sequence[str]]) -> dict[str, list[str]]:
    fixed: dict[str, list[str]] = {}
    for robot, route in routes.items():
        if robot not in domain.robot_index:
            raise ValueError(f"route for unknown robot '{robot}'")
        mine = allocation.tasks_of(robot)
        if sorted(route) != sorted(mine) or len(set(route)) != len(route):
            raise ValueError(f"route {list(route)} of {robot} is not its tasks {mine}")
        fixed[robot] = list(route)
    return fixed


def _motion(domain: Domain, allocation: Allocation, paths: ShortestPaths) -> dict[str, PathPlan] | list[CauseType]:
    """Each task's coalition path, or a NoMotionPlan for every point a robot cannot reach
    (a task's destination from its origin, a task's origin from a member's start)."""
    aerial = {r.name: domain.robot_types[r.type].aerial for r in domain.robots}
    plans: dict[str, PathPlan] = {}
    causes: list[CauseType] = []
    for task in domain.tasks:
        ground = [r for r in allocation.coalition(task.name) if not aerial[r]]
        plan = paths.between(task.origin, task.end, aerial=not ground)
        if plan is None:
            causes.append(NoMotionPlan(robot=ground[0], from_=task.origin, to=task.end, task=task.name))
        else:
            plans[task.name] = plan
        for r in ground:
            start = domain.robot(r).start
            if paths.between(start, task.origin) is None:
                causes.append(NoMotionPlan(robot=r, from_=start, to=task.origin, task=task.name))
    return causes or plans


def _list_schedule(
    domain: Domain,
    allocation: Allocation,
    paths: ShortestPaths,
    motion: Mapping[str, PathPlan],
    before: Mapping[str, list[str]],
    fixed: Mapping[str, list[str]],
) -> Solution:
    """Schedule ready tasks one at a time, the earliest-starting first.

    A task's times depend only on its predecessors (network, orders, the previous task
    of each member's route), so scheduling in any order that respects them gives the
    forward pass's times; the choice only decides the routes a robot is free to vary."""
    aerial = {r.name: domain.robot_types[r.type].aerial for r in domain.robots}
    speed = {r.name: domain.robot_types[r.type].speed for r in domain.robots}
    where: dict[str, XY] = {r.name: r.start for r in domain.robots}
    free_at = {r.name: 0.0 for r in domain.robots}
    route: dict[str, list[str]] = {r.name: [] for r in domain.robots}
    legs: dict[str, list[Leg]] = {r.name: [] for r in domain.robots}
    tasks: dict[str, TaskPlan] = {}

    def arrive(robot: str, task: str) -> float:
        return free_at[robot] + paths.length(where[robot], domain.task(task).origin, aerial[robot]) / speed[robot]

    def start_of(task: str) -> float:
        ready = max((tasks[p].finish for p in before[task]), default=0.0)
        return max([ready, *(arrive(r, task) for r in allocation.coalition(task))])

    def next_for(task: str, robot: str) -> bool:  # a fixed route admits only its next task
        return robot not in fixed or fixed[robot][len(route[robot])] == task

    waiting = [t.name for t in domain.tasks]  # in domain order: ties go to the first
    while waiting:
        ready = [t for t in waiting if not any(p in waiting for p in before[t])
                 and all(next_for(t, r) for r in allocation.coalition(t))]
        if not ready:  # the fixed routes go against the orders: they wait for each other
            return _infeasible(allocation, [_deadlock(domain, before, fixed)])
        pick, start = min(((t, start_of(t)) for t in ready), key=lambda c: c[1])  # first of equals
        if start == math.inf:  # a leg _motion's checks did not foresee (points joined by sight only)
            robot = next(r for r in allocation.coalition(pick) if arrive(r, pick) == math.inf)
            return _infeasible(allocation, [NoMotionPlan(robot=robot, from_=where[robot],
                                                         to=domain.task(pick).origin, task=pick)])
        coalition = allocation.coalition(pick)
        plan = motion[pick]
        duration = domain.task(pick).duration + (plan.length / min(speed[r] for r in coalition)
                                                 if plan.length else 0.0)
        tasks[pick] = TaskPlan(start=start, finish=start + duration, duration=duration,
                               path=list(plan.path), length=plan.length)
        for r in coalition:
            leg = paths.between(where[r], domain.task(pick).origin, aerial[r])
            assert leg is not None  # its arrival was finite
            legs[r].append(Leg(to_task=pick, from_=where[r], to=domain.task(pick).origin, path=list(leg.path),
                               length=leg.length, depart=free_at[r], arrive=free_at[r] + leg.length / speed[r]))
            route[r].append(pick)
            where[r], free_at[r] = domain.task(pick).end, start + duration
        waiting.remove(pick)
    robots = {r.name: RobotPlan(route=route[r.name], legs=legs[r.name],
                                makespan=tasks[route[r.name][-1]].finish if route[r.name] else 0.0)
              for r in domain.robots}
    return Solution(feasible=True, makespan=max(p.finish for p in tasks.values()),
                    allocation=allocation.as_dict(), tasks={t.name: tasks[t.name] for t in domain.tasks},
                    robots=robots)


def _deadlock(domain: Domain, before: Mapping[str, list[str]], fixed: Mapping[str, list[str]]) -> PrecedenceViolation:
    """The cycle the fixed routes close with the network and the asked orders."""
    edges = [(a, b) for b, preds in before.items() for a in preds]
    edges += [(r[i], r[i + 1]) for r in fixed.values() for i in range(len(r) - 1)]
    cycle = find_cycle(edges) or [domain.tasks[0].name, domain.tasks[0].name]
    return PrecedenceViolation(before=cycle[0], after=cycle[1], cycle=cycle)
