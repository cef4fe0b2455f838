"""Where a robot's time goes, and what held a task back: the views behind the default text.

A robot's makespan is its travel (legs at its own speed), its work (the task times of its
route) and its waiting (the rest: arriving early, or waiting for a coalition partner or a
predecessor). A task starts at the latest of its predecessors' finishes and its members'
arrivals; ``held_by`` names that latest one, so the text can say whether precedence or a
busy robot held the task.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

from cemrs_core.plugin import Domain, Solution, exceeds, relative_change

EPS = 1e-6  # seconds: a start this close to a finish or an arrival is held by it


@dataclass(frozen=True, kw_only=True)
class RobotTime:
    """Travel, work and waiting seconds and travelled metres of one robot in one solution."""

    travel: float
    work: float
    waiting: float
    distance: float


@dataclass(frozen=True, kw_only=True)
class Part:
    """A time in S and S'; ``shown``: critical and printing differently in minutes."""

    system: float
    foil: float
    change: float
    critical: bool
    more: bool
    less: bool
    shown: bool


@dataclass(frozen=True, kw_only=True)
class TravelPart(Part):
    distance_system: float
    distance_foil: float
    type: str
    speed: float


@dataclass(frozen=True, kw_only=True)
class Parts:
    travel: TravelPart
    work: Part
    waiting: Part

    def all(self) -> tuple[Part, Part, Part]:
        return self.travel, self.work, self.waiting


@dataclass(frozen=True, kw_only=True)
class HeldBy:
    """What a task's start waited for: a predecessor ``task`` (precedence), a ``robot``
    coming from ``task`` (busy), or a ``robot`` coming from its start (travel)."""

    kind: Literal["precedence", "busy", "travel"]
    task: str | None = None
    robot: str | None = None


@dataclass(frozen=True, kw_only=True)
class StartView(Part):
    """A task whose start moved later by more than Z, and what held it there."""

    task: str
    held_by: HeldBy | None


def robot_parts(solution: Solution, robot: str) -> RobotTime:
    """Travel, work and waiting seconds and travelled metres of one robot in a solution."""
    plan = solution.robots.get(robot)
    if plan is None or not plan.route:
        return RobotTime(travel=0.0, work=0.0, waiting=0.0, distance=0.0)
    travel = sum(leg.arrive - leg.depart for leg in plan.legs)
    work = sum(solution.tasks[t].duration for t in plan.route)
    return RobotTime(travel=travel, work=work, waiting=max(0.0, plan.makespan - travel - work),
                     distance=sum(leg.length for leg in plan.legs))


def _part(system: float, foil: float, threshold: float) -> Part:
    """A time in S and S'; ``shown``: critical and printing differently in minutes (0.1)."""
    change = relative_change(system, foil)
    critical = exceeds(change, threshold)
    return Part(system=system, foil=foil, change=change, critical=critical, more=change > 0, less=change < 0,
                shown=critical and f"{system / 60:.1f}" != f"{foil / 60:.1f}")


def breakdown(domain: Domain, robot: str, system: Solution, foil_solution: Solution, threshold: float) -> Parts:
    """The robot's travel, work and waiting in S and S' with their changes; its speed."""
    a, b = robot_parts(system, robot), robot_parts(foil_solution, robot)
    rtype = domain.robot(robot).type
    travel = TravelPart(**vars(_part(a.travel, b.travel, threshold)), distance_system=a.distance,
                        distance_foil=b.distance, type=rtype, speed=domain.robot_types[rtype].speed)
    return Parts(travel=travel, work=_part(a.work, b.work, threshold),
                 waiting=_part(a.waiting, b.waiting, threshold))


def held_by(domain: Domain, solution: Solution, task: str, orders: list[tuple[str, str]]) -> HeldBy | None:
    """What the task's start waited for in this solution: a predecessor, or a robot."""
    start = solution.tasks[task].start
    if start <= EPS:
        return None
    for a, b in [*domain.precedence, *orders]:
        if b == task and abs(solution.tasks[a].finish - start) <= EPS:
            return HeldBy(kind="precedence", task=a)
    for robot in solution.allocation[task]:
        plan = solution.robots[robot]
        i = plan.route.index(task)
        leg = plan.legs[i]
        if abs(leg.arrive - start) <= EPS:
            if i > 0:
                return HeldBy(kind="busy", robot=robot, task=plan.route[i - 1])
            return HeldBy(kind="travel", robot=robot)
    return None


def start_view(domain: Domain, task: str, system: Solution, foil_solution: Solution,
               orders: list[tuple[str, str]], threshold: float) -> StartView | None:
    """A task whose start moved later by more than Z in S', and what held it there."""
    if task not in system.tasks or task not in foil_solution.tasks:
        return None
    part = _part(system.tasks[task].start, foil_solution.tasks[task].start, threshold)
    if not (part.critical and part.more):  # an earlier start held nothing back
        return None
    return StartView(**vars(part), task=task, held_by=held_by(domain, foil_solution, task, orders))
