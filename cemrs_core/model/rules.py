"""The domain rules, written once: coverage, precedence and what breaks them.

- **coverage**: task m is covered by coalition C when C is non-empty and, for every trait
  u, the sum over C of Q[n, u] is at least Y*[m, u] - ``EPS`` (one tolerance for every
  planner, explainer and check);
- **precedence**: the task network T must be a DAG; an asked order (first, second)
  contradicted by T and the other orders is a ``PrecedenceViolation``;
- **empty coalitions**: a task with no robot is an ``EmptyCoalition``;
- **repairs of coverage**: ``compositions`` shares k added robots among the uncovered tasks,
  the levels of the searches for the closest covering allocation (CMAoE, the nearest plan).

Planners, explainers, the output check and the domain model all call these functions,
so a rule cannot drift between them.
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator, Mapping, Sequence
from typing import TYPE_CHECKING, Any

import numpy as np

from cemrs_core.model.causes import CauseType, EmptyCoalition, PrecedenceViolation, TraitDeficit

if TYPE_CHECKING:
    from cemrs_core.model.domain import Domain

EPS = 1e-9  # trait sums within this of a requirement meet it


def provided(q: np.ndarray, members: Sequence[int]) -> np.ndarray:
    """The trait vector a coalition (rows of Q) brings: traits add up."""
    return q[list(members)].sum(axis=0) if len(members) else np.zeros(q.shape[1])


def covers(q: np.ndarray | Sequence[Sequence[float]], y: np.ndarray | Sequence[float],
           members: Sequence[int]) -> bool:
    """Whether the robots ``members`` (rows of Q) cover requirement vector ``y``.

    A plain loop, not numpy: planners ask it in their inner loops about vectors of a few
    traits, where numpy's per-call cost is most of the time, and may pass plain lists. The
    sums are numpy's (row after row, in ``members`` order), so ``provided`` agrees."""
    if not len(members):
        return False
    for u, need in enumerate(y):
        got = 0.0
        for n in members:
            got += q[n][u]
        if not got + EPS >= need:
            return False
    return True


def shortfall(q: np.ndarray, y: np.ndarray, members: Sequence[int]) -> np.ndarray:
    """How much of each trait the coalition still lacks (0 where it is met)."""
    short = np.asarray(y, dtype=float) - provided(q, members)
    return np.where(short > EPS, short, 0.0)


def deficits(domain: Domain, task: int, members: Sequence[int]) -> list[TraitDeficit]:
    """One ``TraitDeficit`` per trait the robots together provide less of than task needs."""
    got = provided(domain.Q, members)
    names = [domain.robots[n].name for n in members]
    return [
        TraitDeficit(task=domain.tasks[task].name, trait=trait, required=float(domain.Y[task, u]),
                     provided=float(got[u]), coalition=names)
        for u, trait in enumerate(domain.traits)
        if got[u] + EPS < domain.Y[task, u]
    ]


def coverage_causes(domain: Domain, coalitions: Mapping[str, Iterable[str]] | Any) -> list[CauseType]:
    """Every task its coalition does not cover: ``EmptyCoalition`` or one deficit per trait.

    ``coalitions`` maps task names to robot names (an ``Allocation`` or a solution's
    ``allocation`` dict); a task it does not name has an empty coalition.
    """
    get = coalitions.coalition if hasattr(coalitions, "coalition") else (lambda t: coalitions.get(t, ()))
    out: list[CauseType] = []
    for m, task in enumerate(domain.tasks):
        members = [domain.robot_index[r] for r in get(task.name)]
        if not members:
            out.append(EmptyCoalition(task=task.name))
        else:
            out.extend(deficits(domain, m, members))
    return out


def unmeetable(domain: Domain) -> list[tuple[str, str, float, float]]:
    """(task, trait, required, whole team provides) for requirements no team can meet."""
    total = provided(domain.Q, range(len(domain.robots)))
    return [(t.name, trait, float(domain.Y[m, u]), float(total[u]))
            for m, t in enumerate(domain.tasks) for u, trait in enumerate(domain.traits)
            if domain.Y[m, u] > total[u] + EPS]


def compositions(total: int, caps: Sequence[int]) -> Iterator[tuple[int, ...]]:
    """Every way to write ``total`` as parts 1 <= part_i <= caps[i], lexicographically: the
    ways to add ``total`` robots to tasks that have caps[i] candidates each, one at least."""
    if not caps:
        if total == 0:
            yield ()
        return
    rest_max = sum(caps[1:])
    for first in range(1, caps[0] + 1):
        rest = total - first
        if rest < len(caps) - 1 or rest > rest_max:
            continue  # the later tasks cannot take what is left: no composition starts so
        for tail in compositions(rest, caps[1:]):
            yield (first, *tail)


def precedence_causes(
    tasks: Sequence[str], network: Sequence[tuple[str, str]], orders: Sequence[tuple[str, str]]
) -> list[CauseType]:
    """Each asked order (first, second) that T and the other asked orders contradict.

    The cause names the requirement it breaks: ``before`` must finish before ``after``
    (the asked ``first``) starts; ``cycle`` lists the tasks from ``before`` round to
    ``after`` unless the contradiction is that single pair of T. An order of a task
    before itself is a cycle of one.
    """
    import networkx as nx

    out: list[CauseType] = []
    direct = set(network)
    for i, (first, second) in enumerate(orders):
        if first == second:
            out.append(PrecedenceViolation(before=first, after=first, cycle=[first]))
            continue
        graph = nx.DiGraph()
        graph.add_nodes_from(tasks)
        graph.add_edges_from(network)
        graph.add_edges_from(o for j, o in enumerate(orders) if j != i)
        if second not in graph or first not in graph or not nx.has_path(graph, second, first):
            continue
        path = [str(t) for t in nx.shortest_path(graph, second, first)]
        single = len(path) == 2 and (second, first) in direct
        out.append(PrecedenceViolation(before=second, after=first, cycle=None if single else path))
    return out
