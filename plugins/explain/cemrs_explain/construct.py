"""Foil Solution Constructor: A' exactly as asked, completed into S' by the same planner."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

from cemrs_core.plugin import (
    Cause,
    Domain,
    FoilApplication,
    Planner,
    Question,
    Solution,
    apply_foil,
    coverage_causes,
    merge_causes,
    precedence_causes,
    task_order,
)

EPS = 1e-6  # seconds: a task that finishes this close to another's start is before it


@dataclass
class FoilSolution:
    """The foil applied to A, and S' (None when infeasible, with every cause)."""

    application: FoilApplication
    solution: Solution | None
    attempt: Solution | None  # what the planner returned, feasible or not
    causes: list[Cause] = field(default_factory=list)
    unchanged: list[Question] = field(default_factory=list)  # questions that asked nothing new

    @property
    def feasible(self) -> bool:
        return self.solution is not None


def construct(domain: Domain, system: Solution, questions: Sequence[Question],
              planner: Planner) -> FoilSolution:
    """Apply the questions to A in order and complete A' into S' with ``planner``.

    A foil that changes nothing gives S' = S without asking the planner again.
    """
    application = apply_foil(domain, system.alloc(domain), questions, task_order(system, EPS))
    unchanged = application.unchanged
    if application.changes_nothing:
        return FoilSolution(application, system, None, unchanged=unchanged)
    names = [t.name for t in domain.tasks]
    own = merge_causes(coverage_causes(domain, application.allocation),
                       precedence_causes(names, domain.precedence, application.orders))
    # The pipeline's planner is checked: S' keeps A' and the asked orders, or says why not.
    attempt = planner.complete(domain, application.allocation, list(application.orders) or None)
    causes = merge_causes(own, attempt.causes)
    if attempt.feasible and not causes:
        return FoilSolution(application, attempt, attempt, unchanged=unchanged)
    return FoilSolution(application, None, attempt, causes, unchanged)
