"""Foil Solution Constructor: A' exactly as asked, completed into S' by the same planner."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

from cemrs_core.domain import Domain
from cemrs_core.foil import FoilApplication, apply_foils
from cemrs_core.protocols import Planner, Question
from cemrs_core.solution import Infeasibility, Solution
from cemrs_explain.feasibility import coverage_causes, merge, precedence_causes

EPS = 1e-6  # seconds: a task that finishes this close to another's start is before it


def order_in(solution: Solution) -> list[tuple[str, str]]:
    """Every pair (a, b) of tasks where a finishes before b starts in the solution."""
    tasks = sorted(solution.tasks.items())
    return [(a, b) for a, pa in tasks for b, pb in tasks if a != b and pa.finish <= pb.start + EPS]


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
    before = order_in(system)
    application = apply_foils(domain, system.alloc(domain), foils, before)
    unchanged = asked_nothing_new(domain, system, foils, before)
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


def asked_nothing_new(domain: Domain, system: Solution, foils: Sequence[Question],
                      before: Sequence[tuple[str, str]]) -> list[Question]:
    """The questions that change neither A' nor the orders when applied in their turn."""
    out: list[Question] = []
    prev = apply_foils(domain, system.alloc(domain), [], before)
    for i, q in enumerate(foils):
        cur = apply_foils(domain, system.alloc(domain), foils[: i + 1], before)
        if cur.allocation == prev.allocation and cur.orders == prev.orders:
            out.append(q)
        prev = cur
    return out
