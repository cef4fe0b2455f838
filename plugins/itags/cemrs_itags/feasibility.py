"""Why a domain or an allocation has no solution, as the reasons of ``cemrs_core``.

- coverage: every uncovered task, one ``TraitDeficit`` per short trait (``EmptyCoalition``
  when no robot is assigned);
- precedence: an asked order (first, second) contradicted by T (or by T and the other
  orders together) is a ``PrecedenceViolation`` naming the requirement it breaks:
  ``before`` must finish before ``after`` (= the asked ``first``) starts; ``cycle`` lists
  the tasks from ``before`` round to ``after`` when more than that one pair of T is
  involved;
- motion: a robot that cannot reach a point its tasks take it to is a ``NoMotionPlan``.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import networkx as nx

from cemrs_core import (
    Allocation,
    Domain,
    EmptyCoalition,
    NoMotionPlan,
    PrecedenceViolation,
    TraitDeficit,
)
from cemrs_core.solution import Infeasibility
from cemrs_itags.tables import EPS, Tables


def deficits(domain: Domain, task: int, robots: Sequence[int]) -> list[TraitDeficit]:
    """One entry per trait the robots together provide less of than the task requires."""
    provided = domain.Q[list(robots)].sum(axis=0) if robots else domain.Q[:0].sum(axis=0)
    names = [domain.robots[n].name for n in robots]
    return [
        TraitDeficit(task=domain.tasks[task].name, trait=trait, required=float(domain.Y[task, u]),
                     provided=float(provided[u]), coalition=names)
        for u, trait in enumerate(domain.traits)
        if provided[u] + EPS < domain.Y[task, u]
    ]


def coverage_reasons(domain: Domain, allocation: Allocation) -> list[Infeasibility]:
    out: list[Infeasibility] = []
    for m, task in enumerate(domain.tasks):
        coalition = [domain.robot_index[r] for r in allocation.coalition(task.name)]
        if not coalition:
            out.append(EmptyCoalition(task=task.name))
        else:
            out.extend(deficits(domain, m, coalition))
    return out


def team_reasons(tables: Tables) -> list[Infeasibility]:
    """What no allocation can fix: requirements beyond the whole team, or beyond the
    robots that can reach the task (those that cannot are named as well)."""
    domain = tables.domain
    everyone = list(range(tables.n_robots))
    out: list[Infeasibility] = []
    for m in range(tables.n_tasks):
        short = deficits(domain, m, everyone)
        if short:
            out.extend(short)
            continue
        able = [n for n in everyone if tables.can_work(n, m)]
        short = deficits(domain, m, able) if able else []
        if able and not short:
            continue
        out.extend(short or [EmptyCoalition(task=domain.tasks[m].name)])
        out.extend(_unreachable(tables, n, m) for n in everyone if not tables.can_work(n, m))
    return out


def _unreachable(tables: Tables, n: int, m: int) -> NoMotionPlan:
    """Robot n cannot get to task m's origin or, failing that, cannot move it to its end."""
    if not math.isfinite(tables.start_time[n][m]):
        return NoMotionPlan(robot=tables.domain.robots[n].name, to=tables.origin[m],
                            task=tables.domain.tasks[m].name, from_=tables.start[n])
    return _unreachable_motion(tables, n, m)


def motion_reasons(tables: Tables, coalitions: Sequence[Sequence[int]]) -> list[Infeasibility]:
    """Members that cannot reach their task's origin, or cannot move it to its destination."""
    out: list[Infeasibility] = []
    for m, members in enumerate(coalitions):
        if not members:
            continue
        for n in members:
            if not math.isfinite(tables.start_time[n][m]):
                out.append(_unreachable(tables, n, m))
        mobility = tables.coalition_mobility(members)
        if not math.isfinite(tables.task_len[mobility][m]):
            mover = next(n for n in members if tables.mobility[n] == mobility)
            out.append(_unreachable_motion(tables, mover, m))
    return out


def _unreachable_motion(tables: Tables, n: int, m: int) -> NoMotionPlan:
    return NoMotionPlan(robot=tables.domain.robots[n].name, to=tables.end[m],
                        task=tables.domain.tasks[m].name, from_=tables.origin[m])


def transfer_reasons(tables: Tables, coalitions: Sequence[Sequence[int]]) -> list[Infeasibility]:
    """Pairs of a robot's tasks it cannot travel between (named when no schedule exists)."""
    out: list[Infeasibility] = []
    for n in range(tables.n_robots):
        mine = [m for m, c in enumerate(coalitions) if n in c]
        for a in mine:
            for b in mine:
                if a != b and not math.isfinite(tables.move_time[n][a][b]):
                    out.append(NoMotionPlan(robot=tables.domain.robots[n].name, to=tables.origin[b],
                                            task=tables.domain.tasks[b].name,
                                            from_=tables.end[a]))
    return out


def precedence_reasons(domain: Domain, orders: Sequence[tuple[str, str]]) -> list[Infeasibility]:
    """Each asked order that T and the other asked orders contradict."""
    out: list[Infeasibility] = []
    network = set(domain.precedence)
    for i, (first, second) in enumerate(orders):
        if first == second:
            out.append(PrecedenceViolation(before=first, after=first, cycle=[first]))
            continue
        graph = nx.DiGraph()
        graph.add_nodes_from(t.name for t in domain.tasks)
        graph.add_edges_from(domain.precedence)
        graph.add_edges_from(o for j, o in enumerate(orders) if j != i)
        if not nx.has_path(graph, second, first):
            continue
        path = [str(t) for t in nx.shortest_path(graph, second, first)]
        direct = len(path) == 2 and (second, first) in network
        out.append(PrecedenceViolation(before=second, after=first, cycle=None if direct else path))
    return out
