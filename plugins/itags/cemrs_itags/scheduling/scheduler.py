"""The exact scheduler: the makespan-optimal orders for a fixed allocation, by CP-SAT.

The list schedule hints the solver; CP-SAT decides every robot's order with one worker,
a fixed seed and a deterministic effort bound (``scheduler_time_limit`` deterministic
seconds), so the same input always gives the same schedule. The chosen orders are then
timed exactly by ``timing.forward_pass``. When the bound stops the solver before it
proves optimality, ``gap`` is the relative distance to its best lower bound. The system
solution S and every foil solution S' go through this same function.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from cemrs_core.plugin import cp_model, routes_of
from cemrs_itags.options import ItagsOptions
from cemrs_itags.scheduling.cpmodel import LEAN_TASKS, add_schedule_hint, build_model, solver_for
from cemrs_itags.scheduling.listsched import Precedence, fast_schedule
from cemrs_itags.scheduling.timing import Schedule, forward_pass
from cemrs_itags.search.heuristics import lambda_worst
from cemrs_itags.tables import Tables


@dataclass(frozen=True)
class ExactSchedule:
    schedule: Schedule | None  # None: no valid schedule exists
    optimal: bool
    gap: float  # relative gap to the proven lower bound (0 when optimal)
    deterministic_time: float = 0.0  # CP-SAT's effort spent, in its deterministic seconds


def schedule(
    tables: Tables,
    coalitions: Sequence[Sequence[int]],
    precedence: Sequence[tuple[int, int]],
    options: ItagsOptions,
    seed: int,
    hint: Schedule | None = None,
) -> ExactSchedule:
    """The best schedule of ``coalitions`` (each non-empty) under ``precedence``; ``hint``, a
    schedule of them known already, replaces the list schedule as CP-SAT's start when shorter."""
    durations = [tables.task_time(m, c) for m, c in enumerate(coalitions)]
    order = Precedence.of(tables.n_tasks, precedence)
    listed = fast_schedule(tables, coalitions, durations, order)
    hinted = None if listed is None else forward_pass(tables, coalitions, listed.routes, precedence)
    if hint is not None and (hinted is None or hint.makespan < hinted.makespan):
        hinted = hint
    members = {(m, n) for m, c in enumerate(coalitions) for n in c}
    member = [[(m, n) in members for n in range(tables.n_robots)] for m in range(tables.n_tasks)]
    sm = build_model(tables, member, precedence, options.scheduler_resolution, lambda_worst(tables))
    if hinted is not None:
        add_schedule_hint(sm, hinted)
    solver = solver_for(options.scheduler_time_limit, seed, lean=tables.n_tasks <= LEAN_TASKS)
    status = solver.solve(sm.model)
    spent = solver.response_proto.deterministic_time
    chain = max(order.tails(durations), default=0.0)  # no schedule beats its longest chain
    bound = max(solver.best_objective_bound, sm.units(chain))
    if status not in (cp_model.OPTIMAL, cp_model.FEASIBLE):
        if status == cp_model.INFEASIBLE or hinted is None:
            return ExactSchedule(None, status == cp_model.INFEASIBLE, 0.0, spent)
        return ExactSchedule(hinted, False, _gap(sm.units(hinted.makespan), bound), spent)
    best = forward_pass(tables, coalitions, routes_of(sm.arcs, solver), precedence)
    if best is None or (hinted is not None and hinted.makespan < best.makespan):
        best = hinted
    if status == cp_model.OPTIMAL:
        return ExactSchedule(best, True, 0.0, spent)
    return ExactSchedule(best, False, _gap(solver.objective_value, bound), spent)


def _gap(objective: float, bound: float) -> float:
    """(objective - bound) / objective, the relative distance to the proven lower bound."""
    return 0.0 if objective <= 0 else max(0.0, (objective - bound) / objective)
