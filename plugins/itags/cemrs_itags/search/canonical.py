"""The last step of ``plan``: among equally short plans, one that does not depend on the path
the search took.

Two robots of one type are interchangeable in every coverage test, so swapping them between
two tasks gives another plan of the same allocation quality; which of those the search ends
on depends on everything it looked at first, so a value of D that touches neither task can
tip it (two fire trucks trade D1 and D2 at the same makespan). Here every such swap is tried
and taken while it lowers (makespan, then sum of finish times) of the list schedule, or at
equal values puts the lower-numbered robot on the earlier task (the smaller coalitions in
domain order: the same answer whatever the search did); the exact schedule of the result
replaces the plan's only when it is no longer. At most ``PASSES`` sweeps.
"""

from __future__ import annotations

from collections.abc import Sequence

from cemrs_itags.scheduling.listsched import fast_schedule
from cemrs_itags.search.fill import Coalitions, Filler
from cemrs_itags.tables import Tables

PASSES = 3
TOL = 1e-6  # seconds: a swap must shorten the flow by more than this


def _value(tables: Tables, filler: Filler, plan: Sequence[tuple[int, ...]]) -> tuple[float, float] | None:
    found = fast_schedule(tables, plan, [filler.duration(m, c) for m, c in enumerate(plan)], filler.prec)
    return None if found is None else (found.makespan, found.flow)


def canonical(tables: Tables, filler: Filler, coalitions: Coalitions) -> tuple[Coalitions, int]:
    """The plan after same-type swaps, and how many plans were evaluated."""
    types = [r.type for r in tables.domain.robots]
    plan = [tuple(c) for c in coalitions]
    best = _value(tables, filler, plan)
    evaluations = 1
    if best is None:
        return coalitions, evaluations
    for _ in range(PASSES):
        improved = False
        for a in range(len(plan)):
            for b in range(a + 1, len(plan)):
                for r1 in plan[a]:
                    for r2 in plan[b]:
                        if types[r1] != types[r2] or r1 in plan[b] or r2 in plan[a]:
                            continue
                        trial = list(plan)
                        trial[a] = tuple(sorted((*(r for r in plan[a] if r != r1), r2)))
                        trial[b] = tuple(sorted((*(r for r in plan[b] if r != r2), r1)))
                        value = _value(tables, filler, trial)
                        evaluations += 1
                        if value is not None and value[0] <= best[0] + TOL and (
                                value[1] < best[1] - TOL or (value[1] <= best[1] + TOL and trial < plan)):
                            plan, best, improved = trial, value, True
                            break
                    else:
                        continue
                    break
        if not improved:
            break
    return tuple(plan), evaluations
