"""The nearest feasible plan for the templates and the JSON: what it changed and dropped,
and its comparison with S (the context's comparator and filter, as for a feasible S')."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from cemrs_core.plugin import Domain, ExplainContext, Factor, Instead, Question, Solution, Why, binary_traits
from cemrs_explain.lead import lead_view
from cemrs_explain.nearest import Dropped, Nearest
from cemrs_explain.teams import coverage_gap
from cemrs_explain.values import DroppedView, NearestValues, TaskRobots
from cemrs_explain.views import capability_view, robot_views, task_lines, task_time_view, timed_view

BETTER_EPS = 1e-6  # seconds: shorter than S by more than this is better than S


def compare(domain: Domain, system: Solution, nearest: Nearest, context: ExplainContext) -> list[Factor]:
    """The critical factors between S and the nearest plan (none when it is S itself)."""
    if nearest.solution is None or nearest.solution is system:
        return []
    return context.filter.select(context.comparator.compare(domain, system, nearest.solution), context.threshold)


def nearest_values(domain: Domain, system: Solution, nearest: Nearest, factors: list[Factor],
                   threshold: float, questions: Sequence[Question] = ()) -> NearestValues:
    """What ``cemrs_nearest`` receives as ``nearest`` (docs/template-packs.md)."""
    sol = nearest.solution
    same = sol is system
    compared = sol is not None and not same
    critical = [f for f in factors if f.critical]
    span = next((timed_view(f) for f in factors if f.kind == "makespan"), None)
    binary = binary_traits(domain)
    better = (compared and sol is not None and sol.makespan is not None and system.makespan is not None
              and sol.makespan < system.makespan - BETTER_EPS)
    task_views = ([task_time_view(domain, f, system, sol) for f in factors if f.kind == "task_time"]
                  if compared and sol is not None else [])
    dropped = [dropped_view(d, domain, questions, binary) for d in nearest.dropped]
    return NearestValues(
        questions_count=len(questions),
        kept_all=not dropped,
        dropped_all=bool(dropped) and len(dropped) == len(questions),
        lead=(lead_view(domain, system, sol, questions, task_views, threshold, better, span)
              if compared and sol is not None else None),
        task_lines=(task_lines(domain, factors, system, sol, threshold, nearest.orders)
                    if compared and sol is not None else []),
        found=sol is not None,
        reason=nearest.reason,
        exact=nearest.exact,
        stopped=nearest.stopped,
        same_as_system=same,
        solution=sol,
        added=_by_task(nearest.added),
        removed=_by_task(nearest.removed),
        distance=nearest.distance,
        dropped=dropped,
        orders=list(nearest.orders),
        factors=factors,
        critical=critical,
        capabilities=[capability_view(domain, f, binary) for f in factors if f.kind == "allocation"],
        makespan=span,
        robots=(robot_views(domain, factors, system, sol, threshold, nearest.orders)
                if compared and sol is not None else []),
        better=better,
        equivalent=compared and not critical,
    )


def _by_task(pairs: list[tuple[str, str]]) -> list[TaskRobots]:
    out: dict[str, list[str]] = {}
    for task, robot in pairs:
        out.setdefault(task, []).append(robot)
    return [TaskRobots(task=t, robots=rs) for t, rs in out.items()]


def dropped_view(d: Dropped, domain: Domain | None = None, questions: Sequence[Question] = (),
                 binary: set[str] | None = None) -> DroppedView:
    """A dropped question; for ``coverage``, also the robots the questions keep off the task
    (``kept_off``) and what the others lack of its needs together (``gap``, teams.py)."""
    cause = d.cause
    kept_off = [r for q in questions for r in _keeps_off(q, d.task)]
    kept_off = list(dict.fromkeys(kept_off))
    gap = (coverage_gap(domain, binary if binary is not None else binary_traits(domain), d.task, kept_off)
           if d.reason == "coverage" and domain is not None and d.task is not None else [])
    return DroppedView(question=d.question, kind=d.question.kind, text=d.question.question(), reason=d.reason,
                       task=d.task, robot=d.robot, before=cause.before if cause else None,
                       after=cause.after if cause else None, cycle=cause.cycle if cause else None,
                       kept_off=kept_off, gap=gap)


def _keeps_off(q: Question, task: str | None) -> list[str]:
    if isinstance(q, Why) and q.task == task:
        return [q.robot]
    if isinstance(q, Instead) and q.task == task:
        return [q.replaced]
    return []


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
