"""The output check: does a solution keep the timing semantics of the problem?

``check_solution(domain, solution, orders)`` recomputes a solution from the domain, its
allocation and its routes alone and lists every way it breaks the semantics (see the
problem reference): coverage, precedence and asked orders, routes that do not match the
allocation, legs that do not join the robot's locations or do not fit between its tasks,
paths that enter an obstacle or are shorter than the straight line, and start, finish,
task and robot times that are not what the semantics give for the returned path lengths.
An infeasible solution must name at least one cause. The pipeline runs it on every
planner's output (``--no-check`` skips it); planner authors call it from their tests.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

from cemrs_core.model import rules
from cemrs_core.model.causes import describe_cause
from cemrs_core.model.cycles import find_cycle
from cemrs_core.model.domain import Domain
from cemrs_core.model.solution import Solution
from cemrs_core.space.geometry import polyline_length

XY = tuple[float, float]


def _close(a: float, b: float, tol: float) -> bool:
    return abs(a - b) <= tol * max(1.0, abs(a), abs(b))


def _path_problems(domain: Domain, what: str, path: Sequence[XY], a: XY, b: XY, length: float,
                   ground: bool, tol: float) -> list[str]:
    out: list[str] = []
    pts: list[XY] = [(float(p[0]), float(p[1])) for p in path]
    if not pts or not _same(pts[0], a) or not _same(pts[-1], b):
        out.append(f"{what}: path runs {pts[:1]}..{pts[-1:]}, not from {list(a)} to {list(b)}")
        return out
    if not _close(polyline_length(pts), length, tol):
        out.append(f"{what}: length {length} but the path is {polyline_length(pts)} long")
    if length + tol * max(1.0, length) < math.dist(a, b):
        out.append(f"{what}: length {length} is shorter than the straight line {math.dist(a, b)}")
    if ground:
        for i in range(len(pts) - 1):
            if not domain.map.segment_free(pts[i], pts[i + 1]):
                out.append(f"{what}: segment {list(pts[i])} -> {list(pts[i + 1])} enters an obstacle")
    return out


def _same(p: Sequence[float], q: Sequence[float]) -> bool:
    return abs(p[0] - q[0]) <= 1e-6 and abs(p[1] - q[1]) <= 1e-6


def check_solution(
    domain: Domain, solution: Solution, orders: Sequence[tuple[str, str]] = (), tol: float = 1e-6
) -> list[str]:
    """Every way ``solution`` breaks the contract for ``domain`` (plus asked ``orders``)."""
    if not solution.feasible:
        out = [] if solution.causes else ["infeasible solution names no cause"]
        out += _cause_problems(domain, solution)
        if solution.makespan is not None:
            out.append("infeasible solution has a makespan")
        return out
    out = []
    tasks = {t.name: t for t in domain.tasks}
    if set(solution.allocation) != set(tasks):
        out.append(f"allocation names tasks {sorted(solution.allocation)}, domain has {sorted(tasks)}")
        return out
    if set(solution.tasks) != set(tasks):
        out.append(f"schedule names tasks {sorted(solution.tasks)}, domain has {sorted(tasks)}")
        return out
    aerial = {r.name: domain.robot_types[r.type].aerial for r in domain.robots}
    speed = {r.name: domain.robot_types[r.type].speed for r in domain.robots}
    for m, task in enumerate(domain.tasks):
        coalition = solution.allocation[task.name]
        unknown = [r for r in coalition if r not in speed]
        if unknown or not coalition:
            out.append(f"{task.name}: coalition {coalition} is empty or names unknown robots")
            continue
        for cause in rules.deficits(domain, m, [domain.robot_index[r] for r in coalition]):
            out.append(f"{task.name} is not covered: {describe_cause(cause)}")
        plan = solution.tasks[task.name]
        ground = not all(aerial[r] for r in coalition)
        out += _path_problems(domain, f"{task.name} motion", plan.path, task.origin, task.end,
                              plan.length, ground, tol)
        beta = task.duration + (plan.length / min(speed[r] for r in coalition) if plan.length else 0.0)
        if not _close(plan.duration, beta, tol):
            out.append(f"{task.name}: task time {plan.duration}, the semantics give {beta}")
        if not _close(plan.finish, plan.start + plan.duration, tol):
            out.append(f"{task.name}: finish {plan.finish} is not start {plan.start} + {plan.duration}")
    if out:
        return out
    cycle = find_cycle([*domain.precedence, *orders])
    if cycle:
        return [f"feasible, but the precedence and asked orders form a cycle {' -> '.join(cycle)}"]
    earliest = {t: 0.0 for t in tasks}  # latest predecessor finish and member arrival
    for a, b in [*domain.precedence, *orders]:
        fa, sb = solution.tasks[a].finish, solution.tasks[b].start
        if fa > sb + tol * max(1.0, fa):
            out.append(f"precedence {a} -> {b}: {a} finishes at {fa}, {b} starts at {sb}")
        earliest[b] = max(earliest[b], fa)
    for r in domain.robots:
        plan_r = solution.robots.get(r.name)
        mine = [t for t, c in solution.allocation.items() if r.name in c]
        if plan_r is None:
            if mine:
                out.append(f"{r.name}: has tasks {mine} but no route")
            continue
        if sorted(plan_r.route) != sorted(mine) or len(set(plan_r.route)) != len(plan_r.route):
            out.append(f"{r.name}: route {plan_r.route} is not its tasks {mine}")
            continue
        if len(plan_r.legs) != len(plan_r.route):
            out.append(f"{r.name}: {len(plan_r.legs)} legs for {len(plan_r.route)} tasks")
            continue
        here, free_at = r.start, 0.0
        for leg, name in zip(plan_r.legs, plan_r.route, strict=True):
            what = f"{r.name} leg to {name}"
            if leg.to_task != name:
                out.append(f"{what}: leg goes to {leg.to_task}")
            out += _path_problems(domain, what, leg.path, here, tasks[name].origin, leg.length,
                                  not aerial[r.name], tol)
            arrive = free_at + leg.length / speed[r.name]
            if not _close(leg.depart, free_at, tol) or not _close(leg.arrive, arrive, tol):
                out.append(f"{what}: departs {leg.depart} arrives {leg.arrive}, "
                           f"the semantics give {free_at} and {arrive}")
            start = solution.tasks[name].start
            if arrive > start + tol * max(1.0, start):
                out.append(f"{what}: arrives at {arrive}, after the task starts at {start}")
            earliest[name] = max(earliest[name], arrive)
            here, free_at = tasks[name].end, solution.tasks[name].finish
        last = solution.tasks[plan_r.route[-1]].finish if plan_r.route else 0.0
        if not _close(plan_r.makespan, last, tol):
            out.append(f"{r.name}: robot makespan {plan_r.makespan}, its last task ends at {last}")
    for name, plan in solution.tasks.items():
        if not _close(plan.start, earliest[name], tol):
            out.append(f"{name}: starts at {plan.start}, the semantics give {earliest[name]}")
    makespan = max((p.finish for p in solution.tasks.values()), default=0.0)
    if solution.makespan is None or not _close(solution.makespan, makespan, tol):
        out.append(f"makespan {solution.makespan}, the last task ends at {makespan}")
    return out


def _cause_problems(domain: Domain, solution: Solution) -> list[str]:
    """Causes must name tasks and robots of the domain (a user acts on them)."""
    out: list[str] = []
    for cause in solution.causes:
        for attr, index in (("task", domain.task_index), ("before", domain.task_index),
                            ("after", domain.task_index), ("robot", domain.robot_index)):
            name = getattr(cause, attr, None)
            if name is not None and name not in index:
                out.append(f"cause {cause.kind} names unknown {attr} '{name}'")
    return out
