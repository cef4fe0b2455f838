"""The CMAoE explainer: P from the foil, the closest feasible S', the objective table.

It uses the context's planner (``complete``, the scheduler that built S) and renderer;
not the comparator or filter, since CMAoE has its own objective table and reveals
nothing of the domain D.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any, Literal

from cemrs_cmaoe.options import CmaoeOptions
from cemrs_cmaoe.plugin import TEMPLATE, TEMPLATES
from cemrs_cmaoe.property import property_of
from cemrs_cmaoe.search import SearchResult, closest_solution
from cemrs_cmaoe.table import ObjectiveTable, objective_factors, objective_table, table_claims
from cemrs_core.plugin import (
    CemrsError,
    Domain,
    ExplainContext,
    Explanation,
    Question,
    Solution,
    render_segments,
)

__all__ = ["TEMPLATE", "TEMPLATES", "CmaoeExplainer"]


class CmaoeExplainer:
    """Answers "why does S not satisfy P?" the CMAoE way (the paper's baseline)."""

    def __init__(self, options: CmaoeOptions | None = None) -> None:
        self.options = options or CmaoeOptions()

    def explain(self, domain: Domain, system: Solution, questions: Sequence[Question],
                context: ExplainContext) -> Explanation:
        if not system.feasible or system.makespan is None:
            raise CemrsError("the system's solution is infeasible: nothing to contrast a foil with")
        prop, application = property_of(domain, system, questions)
        found = closest_solution(domain, system, prop, context.planner, self.options)
        foil_solution = found.solution
        table = objective_table(domain, system, foil_solution) if foil_solution is not None else None
        text, segments = render_segments(
            context.renderer, TEMPLATE, table=table, bound=found.bound, distance=found.distance,
            proven_minimal=found.exact, foil=list(questions), questions=[q.question() for q in questions],
            notes=list(application.already), style=self.options.style, why=_why(domain, prop, found),
            # S' is not the plan asked for when the search had to change more than P fixes
            repaired=any(change[4] == "repair" for change in found.changes),
        )
        return Explanation(
            explainer="cmaoe",
            foil=list(questions),
            system=system,
            foil_solution=foil_solution,
            feasible=foil_solution is not None,
            causes=[] if foil_solution is not None else list(found.direct.causes),
            factors=objective_factors(domain, system, foil_solution) if foil_solution is not None else [],
            text=text,
            segments=segments,
            claims=table_claims(table),
            notes=list(application.already),
            details=_details(prop.to_json(), found, table),
            stats=_stats(found),
        )


@dataclass(frozen=True, kw_only=True)
class NoSolution:
    """The template value ``why``: why no solution satisfies P (docs/explainer-cmaoe.md)."""

    kind: Literal["cycle", "coverage", "stopped", "unscheduled"]
    cycle: list[str] | None = None  # cycle: the tasks round the cycle, the first again at the end
    task: str | None = None  # coverage: the task no team P allows covers


def _why(domain: Domain, prop: Any, found: SearchResult) -> NoSolution | None:
    """Why no solution satisfies P, without a value of D (CMAoE shows only the objective):
    ``cycle`` (the orders close one with T), ``coverage`` (no team P allows covers
    ``task``), ``stopped`` (a bound, see ``bound``) or ``unscheduled``; None when S' exists."""
    if found.solution is not None:
        return None
    cycle = prop.precedence_conflict(domain)
    if cycle is not None:
        return NoSolution(kind="cycle", cycle=[*cycle, cycle[0]])
    if found.uncovered is not None:
        return NoSolution(kind="coverage", task=found.uncovered)
    if found.bound is not None:
        return NoSolution(kind="stopped")
    return NoSolution(kind="unscheduled")


def _details(prop: dict[str, Any], found: SearchResult, table: ObjectiveTable | None) -> dict[str, Any]:
    return {
        "property": prop,
        "distance": found.distance,
        "proven_minimal": found.exact,
        "distance_proven": found.distance_proven,
        "changes": [{"task": t, "robot": r, "system": s, "foil": f, "by": by}
                    for t, r, s, f, by in found.changes],
        "table": table.to_json() if table is not None else None,
        "direct": {
            "distance": found.direct_distance,
            "allocation": found.direct.allocation,
            "feasible": found.direct.feasible,
            "infeasibility": [i.model_dump(mode="json", by_alias=True)
                              for i in found.direct.causes],
        },
        "no_solution_reason": found.reason,
        "caveats": list(found.caveats),
    }


def _stats(found: SearchResult) -> dict[str, Any]:
    return {
        "search": "exact" if found.exact else "bounded",
        "bound_reason": found.bound,
        "candidates_scheduled": found.scheduled,
        "allocations_examined": found.examined,
        "most_repairs_tried": found.repairs,
        "banned_pairs": [list(p) for p in found.banned],
    }
