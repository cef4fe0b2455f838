"""A large-neighbourhood move: a few tasks' coalitions and every robot's order, by CP-SAT.

The improvement phase's list-schedule moves change one coalition at a time and keep the
orders the list rules choose; a plan whose better neighbour needs two coalitions changed
together, or the orders changed with them, looks locally optimal to them. Here the
coalitions of a handful of tasks (``free``) are left to CP-SAT, every other one is kept,
and every robot's order is free: the model of ``cpmodel`` with a Boolean per free task
and able robot, coverage for those tasks (as in ``reference``), the incumbent as the
hint and its makespan as the horizon. The solver's orders are timed exactly by the
forward pass; the move counts only when that exact makespan is shorter.

The improvement phase frees every task of a small problem. On larger ones, neighbourhoods
of ten tasks took about 0.12 s each at 10x20 and rarely shortened the plan: the same
time spent on descents and order descents gives shorter plans (issue 13's measurements).
"""

from __future__ import annotations

from collections.abc import Collection
from dataclasses import dataclass

from cemrs_core.plugin import Membership, add_coverage, coalitions_of, cp_model, routes_of
from cemrs_itags.options import ItagsOptions
from cemrs_itags.scheduling.cpmodel import add_schedule_hint, build_model, solver_for
from cemrs_itags.scheduling.timing import Schedule, forward_pass
from cemrs_itags.tables import Tables

Coalitions = tuple[tuple[int, ...], ...]


@dataclass(frozen=True)
class Repair:
    coalitions: Coalitions
    schedule: Schedule | None  # None: nothing shorter than the incumbent was found
    deterministic_time: float
    arcs: int  # the model's size: what building it cost
    proven: bool = False  # every task was free and CP-SAT proved nothing shorter exists


def repair(tables: Tables, options: ItagsOptions, plan: Coalitions, incumbent: Schedule,
           free: Collection[int], deterministic_seconds: float, seed: int) -> Repair:
    """The best plan CP-SAT finds with the coalitions of ``free`` chosen anew."""
    model = cp_model.CpModel()
    q, y = tables.domain.Q, tables.domain.Y
    member: list[list[Membership]] = []
    for m in range(tables.n_tasks):
        if m not in free:
            member.append([n in plan[m] for n in range(tables.n_robots)])
            continue
        need = y[m] > 0
        member.append([model.new_bool_var(f"x{m},{n}") if tables.can_work(n, m)
                       and (not need.any() or bool((q[n][need] > 0).any())) else False
                       for n in range(tables.n_robots)])
    for m in free:
        add_coverage(model, member[m], q, y[m])
        for n, x in enumerate(member[m]):
            if not isinstance(x, bool):
                model.add_hint(x, n in plan[m])
    sm = build_model(tables, member, tables.precedence, options.scheduler_resolution, incumbent.makespan, model)
    add_schedule_hint(sm, incumbent)
    solver = solver_for(deterministic_seconds, seed)
    status = solver.solve(model)
    spent = solver.response_proto.deterministic_time
    arcs = sum(len(a) for a in sm.arcs)
    whole = len(set(free)) == tables.n_tasks and status in (cp_model.OPTIMAL, cp_model.INFEASIBLE)
    if status not in (cp_model.OPTIMAL, cp_model.FEASIBLE):
        return Repair(plan, None, spent, arcs, whole)
    found = tuple(coalitions_of(member, solver))
    timed = forward_pass(tables, found, routes_of(sm.arcs, solver), tables.precedence)
    if timed is None or timed.makespan >= incumbent.makespan - 1e-9:
        return Repair(plan, None, spent, arcs, whole)
    return Repair(found, timed, spent, arcs)
