"""CP-SAT for planners: OR-tools' ``cp_model`` without pandas, and what every model of
coalitions and robot circuits shares (coverage as integer constraints, and reading the
coalitions and routes back from the solver).

cemrs-core does not depend on OR-tools: no module of the core imports this one, and the
providers' door (``cemrs_core.plugin``) imports it only when a planner first asks for one
of its names. A planner that does declares ``ortools`` itself (itags and exact do), and
``cemrs --help``, the listing commands and every planner without CP-SAT never load it.

``cp_model`` imports pandas (0.3 s, a quarter of a small plan's wall time) for its pandas
helpers alone, which cemrs never calls; they still work, importing pandas on first use.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from cemrs_core.base.lazy import deferred_module

with deferred_module("pandas", "Index", "Series"):
    from ortools.sat.python import cp_model

__all__ = ["TRAIT_SCALE", "Arcs", "Membership", "add_coverage", "coalitions_of", "cp_model", "routes_of"]

Membership = bool | cp_model.IntVar  # robot n on task m: decided (True, False) or left to the solver
Arcs = dict[tuple[int, int], cp_model.IntVar]  # one robot's circuit: (task, next task) -> literal; -1 the depot
TRAIT_SCALE = 10**6  # traits and requirements become integers of 1e-6


def add_coverage(model: cp_model.CpModel, row: Sequence[Membership], q: np.ndarray, y: np.ndarray) -> None:
    """Task coverage over the free memberships ``row`` (one per robot): a robot at least and,
    per trait, the members' traits (rows of ``q``) at least the requirement ``y``, both
    scaled to integers (requirements rounded up, within a hair, against float noise)."""
    free = [(n, x) for n, x in enumerate(row) if not isinstance(x, bool)]
    model.add_bool_or([x for _, x in free])
    for u in range(len(y)):
        need = math.ceil(float(y[u]) * TRAIT_SCALE - 1e-6)
        if need > 0:
            model.add(sum(round(float(q[n, u]) * TRAIT_SCALE) * x for n, x in free if q[n, u] > 0) >= need)


def coalitions_of(member: Sequence[Sequence[Membership]], solver: cp_model.CpSolver) -> list[tuple[int, ...]]:
    """Each task's robots (``member[m][n]``) in the solver's solution."""
    return [tuple(n for n, x in enumerate(row) if x is True or (not isinstance(x, bool) and solver.boolean_value(x)))
            for row in member]


def routes_of(arcs: Sequence[Arcs], solver: cp_model.CpSolver) -> list[list[int]]:
    """Each robot's tasks in the order of its circuit (``arcs[n]``) in the solver's solution."""
    routes: list[list[int]] = []
    for mine in arcs:
        nxt = {a: b for (a, b), lit in mine.items() if solver.boolean_value(lit)}
        route: list[int] = []
        here = nxt.get(-1, -1)
        while here != -1:
            route.append(here)
            here = nxt[here]
        routes.append(route)
    return routes
