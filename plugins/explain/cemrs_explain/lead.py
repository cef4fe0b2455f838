"""The lead of an answer: whether the other plan (S' or the nearest plan) is worse, the same
or better than S, and the value of D behind the largest difference between them.

The largest difference is read off the two plans, per value of D that turns distance into
time: a robot's travel (at its type's speed), or a task's time whose slowest member, the
one that sets the team's pace, is of another type (at the two types' speeds). The one
that moves the most time is named. ``touched`` says whether the questions name its robot
or task: when they do and the plan is worse, the evidence that follows already shows it.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Literal

from cemrs_core.plugin import Domain, Entry, Instead, Order, Question, Solution, Why, WhyNot, relative_change
from cemrs_explain.timeline import robot_parts
from cemrs_explain.values import Driver, Lead, PaceDriver, PaceSlowest, TaskTimeView, TimedView, TravelDriver

SHOWN = 60 * 0.05  # seconds: a difference under this prints as 0.0 min


def printed_equal(a: float, b: float) -> bool:
    """Whether two times print the same in minutes with one decimal."""
    return f"{a / 60:.1f}" == f"{b / 60:.1f}"


def asked(questions: Sequence[Question]) -> tuple[list[str], list[str]]:
    """The tasks and robots the questions name, each once, in question order."""
    tasks: list[str] = []
    robots: list[str] = []
    for q in questions:
        if isinstance(q, WhyNot | Why):
            tasks.append(q.task)
            robots.append(q.robot)
        elif isinstance(q, Instead):
            tasks.append(q.task)
            robots += [q.replaced, q.by]
        elif isinstance(q, Order):
            tasks += [q.first, q.second]
    return list(dict.fromkeys(tasks)), list(dict.fromkeys(robots))


def lead_view(domain: Domain, system: Solution, other: Solution, questions: Sequence[Question],
              task_views: Sequence[TaskTimeView], threshold: float, better: bool,
              span: TimedView | None) -> Lead | None:
    """What the first line or two of an answer say about ``other`` against S, from the
    makespan factor ``span`` (None when the comparator gave none: then no lead). Worse means
    the filter marked the makespan critical; ``within``: the change is within Z."""
    if span is None:
        return None
    a, b = float(span.system), float(span.foil)
    change = relative_change(a, b)
    equal = printed_equal(a, b)
    verdict: Literal["worse", "same", "better"]
    if equal:
        verdict = "same"
    elif better:
        verdict = "better"
    elif span.critical and b > a:
        verdict = "worse"
    else:
        verdict = "same"
    tasks, robots = asked(questions)
    driver = largest_difference(domain, system, other, task_views)
    touched = driver is not None and touches(driver, tasks, robots, system, other)
    coalition_tasks = [t for t in tasks if any(isinstance(q, WhyNot | Why | Instead) and q.task == t
                                               for q in questions)]
    return Lead(verdict=verdict, equal=equal, system=a, foil=b, difference=b - a, change=change,
                longer=b > a, threshold=threshold, within=abs(change) <= threshold, driver=driver,
                touched=touched, asked_tasks=coalition_tasks,
                show_driver=driver is not None and (verdict != "worse" or not touched))


def touches(driver: Driver, tasks: Sequence[str], robots: Sequence[str], system: Solution,
            other: Solution) -> bool:
    """Whether the questions name the driver's robot or task, or a task its robot does."""
    if isinstance(driver, PaceDriver):
        return driver.task in tasks or any(s.robot in robots for s in driver.slowest)
    robot = driver.robot
    routes = [s.robots[robot].route for s in (system, other) if robot in s.robots]
    return robot in robots or any(t in tasks for route in routes for t in route)


def largest_difference(domain: Domain, system: Solution, other: Solution,
                       task_views: Sequence[TaskTimeView]) -> Driver | None:
    """The travel or pace change that moves the most time, if one shows (see the module)."""
    best: Driver | None = None
    for robot in domain.robots:
        x, y = robot_parts(system, robot.name).travel, robot_parts(other, robot.name).travel
        if abs(y - x) >= SHOWN and not printed_equal(x, y) and (best is None or abs(y - x) > best.effect):
            rtype = robot.type
            best = TravelDriver(robot=robot.name, type=rtype, speed=domain.robot_types[rtype].speed,
                                entry=Entry("speed", rtype).path, system=x, foil=y, effect=abs(y - x))
    for t in task_views:
        if not t.slowest_changed or t.slowest_system is None or t.slowest_foil is None or t.subject is None:
            continue
        x, y = t.system, t.foil
        if abs(y - x) >= SHOWN and not printed_equal(x, y) and (best is None or abs(y - x) > best.effect):
            pair = [t.slowest_system, t.slowest_foil]
            best = PaceDriver(task=t.subject, system=x, foil=y, effect=abs(y - x),
                              slowest=[PaceSlowest(**vars(s), entry=Entry("speed", s.type).path) for s in pair])
    return best


def driver_entries(driver: Driver | None) -> list[Entry]:
    """The speeds the lead's largest difference shows."""
    if driver is None:
        return []
    if isinstance(driver, TravelDriver):
        return [Entry("speed", driver.type)]
    return [Entry("speed", s.type) for s in driver.slowest]
