"""The nearest feasible foil for the templates and the JSON: what it changed and dropped,
and its comparison with S (the context's comparator and filter, as for a feasible S')."""

from __future__ import annotations

from typing import Any

from cemrs_core.plugin import Domain, ExplainContext, Factor, Solution
from cemrs_explain.nearest import Dropped, Nearest
from cemrs_explain.views import capability_view, robot_views, timed_view

BETTER_EPS = 1e-6  # seconds: shorter than S by more than this is better than S


def compare(domain: Domain, system: Solution, nearest: Nearest, context: ExplainContext) -> list[Factor]:
    """The critical factors between S and the nearest plan (none when it is S itself)."""
    if nearest.solution is None or nearest.solution is system:
        return []
    return context.filter.select(context.comparator.compare(domain, system, nearest.solution), context.threshold)


def nearest_values(domain: Domain, system: Solution, nearest: Nearest, factors: list[Factor],
                   threshold: float) -> dict[str, Any]:
    """What ``cemrs_nearest`` receives as ``nearest`` (docs/template-packs.md)."""
    sol = nearest.solution
    same = sol is system
    compared = sol is not None and not same
    critical = [f for f in factors if f.critical]
    span = next((timed_view(f) for f in factors if f.kind == "makespan"), None)
    return {
        "found": sol is not None,
        "reason": nearest.reason,
        "exact": nearest.exact,
        "stopped": nearest.stopped,  # "stopped at its time limit (N s)", or None
        "same_as_system": same,
        "solution": sol,
        "added": _by_task(nearest.added),  # [{task, robots}], the robots it adds to each task
        "removed": _by_task(nearest.removed),
        "distance": nearest.distance,
        "dropped": [dropped_view(d) for d in nearest.dropped],
        "orders": list(nearest.orders),
        "factors": factors,
        "critical": critical,
        "capabilities": [capability_view(domain, f) for f in factors if f.kind == "allocation"],
        "makespan": span,
        "robots": (robot_views(domain, factors, system, sol, threshold, nearest.orders)
                   if compared and sol is not None else []),
        "better": (compared and sol is not None and sol.makespan is not None and system.makespan is not None
                   and sol.makespan < system.makespan - BETTER_EPS),
        "equivalent": compared and not critical,
    }


def _by_task(pairs: list[tuple[str, str]]) -> list[dict[str, Any]]:
    out: dict[str, list[str]] = {}
    for task, robot in pairs:
        out.setdefault(task, []).append(robot)
    return [{"task": t, "robots": rs} for t, rs in out.items()]


def dropped_view(d: Dropped) -> dict[str, Any]:
    cause = d.cause
    return {
        "question": d.question, "kind": d.question.kind, "text": d.question.question(), "reason": d.reason,
        "task": d.task, "robot": d.robot,
        "before": cause.before if cause else None, "after": cause.after if cause else None,
        "cycle": cause.cycle if cause else None,
    }


def nearest_details(nearest: Nearest, factors: list[Factor]) -> dict[str, Any]:
    """``details.nearest`` of the JSON (docs/explainer-cemrs.md)."""
    sol = nearest.solution
    return {
        "found": sol is not None,
        "allocation": sol.allocation if sol is not None else None,
        "added": [[t, r] for t, r in nearest.added],
        "removed": [[t, r] for t, r in nearest.removed],
        "distance": nearest.distance if sol is not None else None,
        "dropped": [{"question": d.question.model_dump(mode="json"), "reason": d.reason, "task": d.task,
                     "robot": d.robot} for d in nearest.dropped],
        "orders": [list(o) for o in nearest.orders],
        "makespan": sol.makespan if sol is not None else None,
        "factors": [f.to_json() for f in factors],
        "exact": nearest.exact,
        "reason": nearest.reason,
        "solution": sol.to_json() if sol is not None else None,
    }
