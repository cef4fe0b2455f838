"""Solution comparison: F_A (allocation) and F_sigma (schedule) between S and S'."""

from __future__ import annotations

from cemrs_core.plugin import Domain, Factor, Solution, relative_change


class CemrsComparator:
    """Every factor in which S and S' differ, in a fixed order, none marked critical.

    F_A holds one ``allocation`` factor per task whose coalition differs (robot names in
    the domain's robot order). F_sigma holds every schedule entry, changed or not: the
    ``makespan``, each task's time ``task_time`` (domain task order) and each robot's
    makespan ``robot_makespan`` (domain robot order), all in seconds with the relative
    change ``(x' - x) / x``.
    """

    def compare(self, domain: Domain, system: Solution, foil_solution: Solution) -> list[Factor]:
        factors = allocation_factors(domain, system, foil_solution)
        if not (system.feasible and foil_solution.feasible):
            return factors
        if system.makespan is None or foil_solution.makespan is None:
            return factors
        factors.append(_timed("makespan", None, system.makespan, foil_solution.makespan))
        for task in domain.tasks:
            if task.name in system.tasks and task.name in foil_solution.tasks:
                factors.append(_timed("task_time", task.name, system.task_time(task.name),
                                      foil_solution.task_time(task.name)))
        for robot in domain.robots:
            factors.append(_timed("robot_makespan", robot.name, system.robot_makespan(robot.name),
                                  foil_solution.robot_makespan(robot.name)))
        return factors


def allocation_factors(domain: Domain, system: Solution, foil_solution: Solution) -> list[Factor]:
    a, b = system.alloc(domain), foil_solution.alloc(domain)
    return [
        Factor(kind="allocation", subject=t.name, system=list(a.coalition(t.name)),
               foil=list(b.coalition(t.name)), change=None)
        for t in domain.tasks
        if a.coalition(t.name) != b.coalition(t.name)
    ]


def _timed(kind: str, subject: str | None, system: float, foil: float) -> Factor:
    return Factor(kind=kind, subject=subject, system=float(system), foil=float(foil),
                  change=relative_change(float(system), float(foil)))
