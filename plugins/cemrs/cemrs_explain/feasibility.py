"""Why S' cannot exist: uncovered tasks and precedence conflicts, checked on A' itself.

The planner reports what it finds while completing A' (notably the motion plans it
could not make); these checks make sure every coverage and precedence cause is named,
whatever the planner stopped at, and ``merge`` joins both lists without repeats.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import networkx as nx

from cemrs_core.domain import Domain
from cemrs_core.solution import (
    Allocation,
    EmptyCoalition,
    Infeasibility,
    PrecedenceViolation,
    TraitDeficit,
)

EPS = 1e-9


def coverage_causes(domain: Domain, allocation: Allocation) -> list[Infeasibility]:
    """Every task not covered by its coalition, one entry per trait that falls short."""
    out: list[Infeasibility] = []
    for m, task in enumerate(domain.tasks):
        coalition = allocation.coalition(task.name)
        if not coalition:
            out.append(EmptyCoalition(task=task.name))
            continue
        provided = domain.Q[[domain.robot_index[r] for r in coalition]].sum(axis=0)
        for u, trait in enumerate(domain.traits):
            if provided[u] + EPS < domain.Y[m, u]:
                out.append(TraitDeficit(task=task.name, trait=trait, required=float(domain.Y[m, u]),
                                        provided=float(provided[u]), coalition=list(coalition)))
    return out


def precedence_causes(domain: Domain, orders: Sequence[tuple[str, str]]) -> list[Infeasibility]:
    """Each asked order (first, second) that the task network and the other orders contradict.

    The entry names the requirement it breaks: ``before`` must finish before ``after``
    starts, where after = the asked ``first``. ``cycle`` lists the tasks of the cycle
    (from ``before`` round to ``after``) when it runs through more than that one pair or
    through another asked order.
    """
    out: list[Infeasibility] = []
    network = set(domain.precedence)
    for i, (first, second) in enumerate(orders):
        graph = nx.DiGraph()
        graph.add_edges_from(domain.precedence)
        graph.add_edges_from(o for j, o in enumerate(orders) if j != i)
        if second not in graph or first not in graph or not nx.has_path(graph, second, first):
            continue
        path = [str(n) for n in nx.shortest_path(graph, second, first)]
        direct = len(path) == 2 and (second, first) in network
        out.append(PrecedenceViolation(before=second, after=first, cycle=None if direct else path))
    return out


def _key(cause: Infeasibility) -> tuple[Any, ...]:
    if isinstance(cause, TraitDeficit):
        return (cause.kind, cause.task, cause.trait)
    if isinstance(cause, EmptyCoalition):
        return (cause.kind, cause.task)
    if isinstance(cause, PrecedenceViolation):
        return (cause.kind, cause.before, cause.after)
    return (cause.kind, cause.robot, tuple(cause.from_), tuple(cause.to))


def merge(*lists: Sequence[Infeasibility]) -> list[Infeasibility]:
    """The causes of every list in order, the first of equal causes kept."""
    seen: set[tuple[Any, ...]] = set()
    out: list[Infeasibility] = []
    for causes in lists:
        for cause in causes:
            key = _key(cause)
            if key not in seen:
                seen.add(key)
                out.append(cause)
    return out
