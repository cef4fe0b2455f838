"""The CE-MRS explainer: foil solution, feasibility, comparison, critical factors, text.

It works only through the context's planner, comparator, filter and renderer, so each
of them can be swapped for another plugin. ``time_limit`` bounds the whole answer, the
planner calls for the foil and for the nearest plan included (``timelimit.py``): out of
time before S' is known, the answer is a refusal naming the limit; during the nearest
plan's search, the answer stands with the nearest plan found so far (``exact`` false).
"""

from __future__ import annotations

import time
from collections.abc import Sequence
from dataclasses import replace
from typing import Any, Literal

from cemrs_core.plugin import (
    BUILTIN_FACTOR_KINDS,
    CemrsError,
    Domain,
    Entry,
    ExplainContext,
    Explanation,
    Factor,
    Question,
    Revealed,
    Solution,
    binary_traits,
    render_segments,
    reveal,
    task_entries,
    type_entries,
)
from cemrs_explain.claims import claims_of
from cemrs_explain.construct import FoilSolution, construct
from cemrs_explain.lead import lead_view
from cemrs_explain.nearest import Nearest, nearest_plan
from cemrs_explain.nearest_view import compare, nearest_details, nearest_values
from cemrs_explain.plugin import TEMPLATE
from cemrs_explain.revealed import detailed_revealed
from cemrs_explain.timelimit import TIME_LIMIT, Deadline, OutOfTime, TimedPlanner
from cemrs_explain.values import (
    CapabilityView,
    EmptyCoalitionView,
    InfeasibilityView,
    RobotView,
    TemplateValues,
    TraitDeficitView,
)
from cemrs_explain.views import (
    capability_view,
    infeasibility_views,
    other_view,
    robot_views,
    task_lines,
    task_time_view,
    timed_view,
)

BETTER_EPS = 1e-6  # seconds: S' shorter than S by more than this is better than S


class CemrsExplainer:
    """Answers foil questions about S the CE-MRS way (paper Section V).

    ``style="detailed"`` (the default) also splits a critical robot makespan into travel,
    work and waiting, with the speed and distance when travel changed beyond Z, and says
    what held a task whose start moved beyond Z; ``style="paper"`` words only what the
    paper's Table III does. ``nearest`` searches, for an infeasible A', the nearest
    feasible allocation that keeps the questions and compares it with S (the detailed
    text words it; the JSON carries it in both styles). ``time_limit``: wall-clock seconds
    for the whole answer (see the module docstring).
    """

    def __init__(self, style: str = "detailed", nearest: bool = True, time_limit: float = TIME_LIMIT) -> None:
        self.style = style
        self.nearest = nearest
        self.time_limit = time_limit

    def explain(self, domain: Domain, system: Solution, questions: Sequence[Question],
                context: ExplainContext) -> Explanation:
        if not system.feasible or system.makespan is None:
            raise CemrsError("the system's solution is infeasible: nothing to contrast a foil with")
        deadline = Deadline(self.time_limit)
        planner = TimedPlanner(context.planner, deadline)
        try:
            built = construct(domain, system, questions, planner)
        except OutOfTime as exc:  # no S', no answer: a refusal (exit status 2 from the CLI)
            raise CemrsError(f"cemrs {exc} before the planner completed the foil's allocation A' "
                             "into S'") from None
        factors: list[Factor] = []
        if built.solution is not None and not built.application.changes_nothing:
            found = context.comparator.compare(domain, system, built.solution)
            factors = context.filter.select(found, context.threshold)
        values = template_values(domain, system, questions, built, factors, context.threshold, self.style)
        stats: dict[str, Any] = {}
        near: Nearest | None = None
        near_factors: list[Factor] = []
        if self.nearest and values.case == "infeasible":
            start = time.perf_counter()
            near = nearest_plan(domain, system, questions, built.application, planner, deadline=deadline)
            near_factors = compare(domain, system, near, context)
            stats = {"nearest_completes": near.completes, "nearest_seconds": time.perf_counter() - start}
            if self.style != "paper":  # Table III's wording stays the paper's
                values = replace(values, nearest=nearest_values(domain, system, near, near_factors,
                                                                context.threshold, questions))
        text, segments = render_segments(context.renderer, TEMPLATE, **values.template_kwargs())
        revealed = revealed_entries(domain, values)
        return Explanation(
            explainer="cemrs",
            foil=list(questions),
            system=system,
            foil_solution=built.solution,
            feasible=built.feasible,
            causes=built.causes,
            factors=factors,
            text=text,
            segments=segments,
            revealed=revealed,
            claims=claims_of(domain, values, revealed),
            notes=list(built.application.already),
            details={
                "case": values.case,
                "trait_order": list(domain.traits),
                "foil_allocation": built.application.allocation.as_dict(),
                "orders": [list(o) for o in built.application.orders],
                "better_than_system": values.better,
                "equivalent_within_threshold": values.equivalent,
                "nearest": nearest_details(near, near_factors) if near is not None else None,
            },
            stats=stats,
        )


def revealed_entries(domain: Domain, values: TemplateValues) -> list[Revealed]:
    """The entries of D the template values ask a pack to show. Paper style: the trait
    vectors of the robot types and the requirement vectors of the tasks in capability and
    infeasibility lines, both speeds where a critical task time's slowest member changed
    type, and a robot type's speed on a travel part; the same for the nearest feasible
    plan. The detailed style: ``revealed.detailed_revealed``."""
    if values.style != "paper":
        return detailed_revealed(domain, values)
    out: list[Revealed] = []
    _reveal(domain, [*values.capabilities, *values.infeasibility], values.robots, values.style, out)
    near = values.nearest
    if near is not None and near.found:
        _reveal(domain, list(near.capabilities), near.robots, values.style, out)
    return out


def _reveal(domain: Domain, lines: Sequence[CapabilityView | InfeasibilityView], robots: Sequence[RobotView],
            style: str, out: list[Revealed]) -> None:
    for c in lines:
        if isinstance(c, CapabilityView | TraitDeficitView):
            for g in c.groups:
                reveal(domain, type_entries(domain, g.type), out)
        if isinstance(c, CapabilityView | TraitDeficitView | EmptyCoalitionView):
            reveal(domain, task_entries(domain, c.task.name), out)
    for r in robots:
        for t in r.critical_tasks if r.shown else []:
            if t.slowest_changed:
                for s in (t.slowest_system, t.slowest_foil):
                    if s is not None:
                        reveal(domain, [Entry("speed", s.type)], out)
        if style != "paper" and r.shown and r.critical and r.parts.travel.critical:
            reveal(domain, [Entry("speed", r.type)], out)


def template_values(domain: Domain, system: Solution, questions: Sequence[Question],
                    built: FoilSolution, factors: Sequence[Factor],
                    threshold: float, style: str = "detailed") -> TemplateValues:
    """What every ``cemrs_*`` template receives (values.py; docs/template-packs.md)."""
    foil_solution = built.solution
    case: Literal["feasible", "infeasible", "nothing_new"]
    if built.application.changes_nothing:
        case = "nothing_new"
    elif foil_solution is None:
        case = "infeasible"
    else:
        case = "feasible"
    critical = [f for f in factors if f.critical]
    makespan = next((timed_view(f) for f in factors if f.kind == "makespan"), None)
    better = (case == "feasible" and foil_solution is not None and foil_solution.makespan is not None
              and system.makespan is not None and foil_solution.makespan < system.makespan - BETTER_EPS)
    binary = binary_traits(domain)
    task_views = ([task_time_view(domain, f, system, foil_solution) for f in factors if f.kind == "task_time"]
                  if foil_solution is not None else [])
    orders = list(built.application.orders)
    return TemplateValues(
        case=case,
        questions=[q.question() for q in questions],
        foil=list(questions),
        notes=list(built.application.already),
        unchanged=list(built.unchanged),
        orders=orders,
        threshold=threshold,
        traits=list(domain.traits),
        domain=domain,
        system=system,
        foil_solution=foil_solution,
        factors=list(factors),
        critical=critical,
        infeasibility=infeasibility_views(domain, built.causes, system),
        causes=list(built.causes),
        capabilities=[capability_view(domain, f, binary) for f in factors if f.kind == "allocation"],
        makespan=makespan,
        tasks=task_views,
        binary=[u for u in domain.traits if u in binary],
        # the operator's wording (the detailed style): the lead, and each task's changes once
        lead=(lead_view(domain, system, foil_solution, questions, task_views, threshold, better, makespan)
              if case == "feasible" and foil_solution is not None else None),
        task_lines=(task_lines(domain, factors, system, foil_solution, threshold, orders)
                    if foil_solution is not None else []),
        robots=(robot_views(domain, factors, system, foil_solution, threshold, orders)
                if foil_solution is not None else []),
        style=style,
        # kinds a third-party comparator added: worded generically from label and unit
        others=[other_view(f) for f in critical if f.kind not in BUILTIN_FACTOR_KINDS],
        better=better,
        equivalent=case == "feasible" and not critical,
    )
