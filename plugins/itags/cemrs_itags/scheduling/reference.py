"""The optimum over all allocations, by one CP-SAT model: the yardstick of the benchmarks.

The schedule model of ``cpmodel`` with every coalition free (a Boolean per robot and
task), plus coverage: every task gets at least one robot and, per trait, at least what
it requires. Small problems are solved to proven optimality; the result also says
when the effort bound stopped the solver first (then ``bound`` is its proven lower
bound on the optimum).
"""

from __future__ import annotations

from dataclasses import dataclass

from cemrs_core.plugin import Membership, add_coverage, coalitions_of, cp_model, routes_of
from cemrs_itags.options import ItagsOptions
from cemrs_itags.scheduling.cpmodel import add_schedule_hint, build_model, solver_for
from cemrs_itags.scheduling.timing import Schedule, forward_pass
from cemrs_itags.search.heuristics import lambda_worst
from cemrs_itags.tables import Tables


@dataclass(frozen=True)
class Reference:
    coalitions: list[tuple[int, ...]] | None
    schedule: Schedule | None
    optimal: bool
    bound: float  # seconds: no allocation has a smaller makespan


def optimum(tables: Tables, options: ItagsOptions, deterministic_seconds: float, seed: int = 0,
            hint: Schedule | None = None, lean: bool = False) -> Reference:
    """The makespan-optimal allocation and schedule (or the best found and a bound).

    ``hint``, a valid schedule of some full allocation, is given to CP-SAT as its first
    solution (its coalitions, starts and robot orders); ``lean``, CP-SAT without presolve
    and linear relaxation (``cpmodel.solver_for``), for small models."""
    model = cp_model.CpModel()
    member: list[list[Membership]] = [
        [model.new_bool_var(f"x{m},{n}") if tables.can_work(n, m) else False
         for n in range(tables.n_robots)]
        for m in range(tables.n_tasks)
    ]
    sm = build_model(tables, member, tables.precedence, options.scheduler_resolution,
                     lambda_worst(tables), model)
    for m, row in enumerate(member):
        add_coverage(model, row, tables.domain.Q, tables.domain.Y[m])
    if hint is not None:
        for m, row in enumerate(member):
            for n, x in enumerate(row):
                if not isinstance(x, bool):
                    model.add_hint(x, m in hint.routes[n])
        add_schedule_hint(sm, hint)
    solver = solver_for(deterministic_seconds, seed, lean)
    status = solver.solve(model)
    bound = solver.best_objective_bound * sm.resolution
    if status not in (cp_model.OPTIMAL, cp_model.FEASIBLE):
        return Reference(None, None, False, bound)
    coalitions = coalitions_of(member, solver)  # every membership is free here, or False
    sched = forward_pass(tables, coalitions, routes_of(sm.arcs, solver), tables.precedence)
    return Reference(coalitions, sched, status == cp_model.OPTIMAL, bound)
