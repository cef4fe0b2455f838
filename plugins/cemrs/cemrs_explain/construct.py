"""Foil Solution Constructor: A' exactly as asked, completed into S' by the same planner."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

from cemrs_core.domain import Domain
from cemrs_core.foil import FoilApplication, apply_foils
from cemrs_core.protocols import Planner, Question
from cemrs_core.solution import Infeasibility, Solution, task_order
from cemrs_explain.feasibility import coverage_causes, merge, precedence_causes

EPS = 1e-6  # seconds: a task that finishes this close to another's start is before it


@dataclass
class FoilSolution:
    """The foil applied to A, and S' (None when infeasible, with every cause)."""

    application: FoilApplication
    solution: Solution | None
    attempt: Solution | None  # what the planner returned, feasible or not
    causes: list[Infeasibility] = field(default_factory=list)
    unchanged: list[Question] = field(default_factory=list)  # questions that asked nothing new

    @property
    def feasible(self) -> bool:
        return self.solution is not None


def construct(domain: Domain, system: Solution, foils: Sequence[Question],
              planner: Planner) -> FoilSolution:
    """Apply the questions to A in order and complete A' into S' with ``planner``.

    A foil that changes nothing gives S' = S without asking the planner again.
    """
    application = apply_foils(domain, system.alloc(domain), foils, task_order(system, EPS))
    unchanged = application.unchanged
    if application.changes_nothing:
        return FoilSolution(application, system, None, unchanged=unchanged)
    own = merge(coverage_causes(domain, application.allocation),
                precedence_causes(domain, application.orders))
    attempt = planner.complete(domain, application.allocation, list(application.orders) or None)
    if not isinstance(attempt, Solution):
        raise TypeError(f"complete() returned {type(attempt).__name__}, not a Solution")
    if attempt.feasible and attempt.alloc(domain) != application.allocation:
        raise ValueError(f"complete() changed the foil allocation A' {application.allocation!r} "
                         f"into {attempt.alloc(domain)!r}; S' must keep A' exactly as asked")
    if attempt.feasible:
        for first, second in application.orders:
            a, b = attempt.tasks[first], attempt.tasks[second]
            if a.finish > b.start + EPS:
                raise ValueError(f"complete() ignored the asked order: {first} finishes at {a.finish:.1f} s, "
                                 f"after {second} starts at {b.start:.1f} s")
    causes = merge(own, attempt.infeasibility)
    if attempt.feasible and not causes:
        return FoilSolution(application, attempt, attempt, unchanged=unchanged)
    return FoilSolution(application, None, attempt, causes, unchanged)
