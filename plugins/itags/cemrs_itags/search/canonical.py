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

import numpy as np

from cemrs_itags.scheduling.listsched import fast_schedule
from cemrs_itags.search.fill import BATCH, Coalitions, Filler
from cemrs_itags.tables import Tables

PASSES = 3
TOL = 1e-6  # seconds: a swap must shorten the flow by more than this


CHUNK = 48  # swaps scheduled side by side; those after the first taken are not counted


def _values(filler: Filler, plans: Sequence[Coalitions]) -> list[tuple[float, float] | None]:
    """``fast_schedule``'s (makespan, flow) of each plan (batched: the same floats)."""
    if len(plans) < BATCH:
        return [_value(filler, p) for p in plans]
    rows = np.array([[filler.duration(m, c) for m, c in enumerate(p)] for p in plans], dtype=float)
    return filler.batch.values(plans, rows, None)


def _value(filler: Filler, plan: Sequence[tuple[int, ...]]) -> tuple[float, float] | None:
    found = fast_schedule(filler.t, plan, [filler.duration(m, c) for m, c in enumerate(plan)], filler.prec)
    return None if found is None else (found.makespan, found.flow)


def _swaps(plan: Sequence[tuple[int, ...]], types: Sequence[str], a: int, b: int) -> list[Coalitions]:
    """Every same-type swap between tasks a and b, in the order the sweep tries them."""
    out = []
    for r1 in plan[a]:
        for r2 in plan[b]:
            if types[r1] != types[r2] or r1 in plan[b] or r2 in plan[a]:
                continue
            trial = list(plan)
            trial[a] = tuple(sorted((*(r for r in plan[a] if r != r1), r2)))
            trial[b] = tuple(sorted((*(r for r in plan[b] if r != r2), r1)))
            out.append(tuple(trial))
    return out


def canonical(tables: Tables, filler: Filler, coalitions: Coalitions) -> tuple[Coalitions, int]:
    """The plan after same-type swaps, and how many plans were evaluated.

    The sweep takes the first acceptable swap of each task pair (a, b) and goes on with the
    next pair; the swaps of the pairs ahead are scheduled ``CHUNK`` at a time from the plan
    as it stands, and only those up to the one taken count, so the plan and the count are
    those of trying them one by one."""
    types = [r.type for r in tables.domain.robots]
    plan: Coalitions = tuple(tuple(c) for c in coalitions)
    best = _value(filler, plan)
    evaluations = 1
    if best is None:
        return coalitions, evaluations
    pairs = [(a, b) for a in range(len(plan)) for b in range(a + 1, len(plan))]
    for _ in range(PASSES):
        improved = False
        at = 0  # the next pair to try
        while at < len(pairs):
            queued: list[tuple[int, Coalitions]] = []  # (pair index, trial)
            while at < len(pairs) and len(queued) < CHUNK:
                queued += [(at, t) for t in _swaps(plan, types, *pairs[at])]
                at += 1
            for i, value in enumerate(_values(filler, [t for _, t in queued])):
                pair, trial = queued[i]
                if value is not None and value[0] <= best[0] + TOL and (
                        value[1] < best[1] - TOL or (value[1] <= best[1] + TOL and trial < plan)):
                    evaluations += i + 1
                    plan, best, improved = trial, value, True
                    at = pair + 1  # the pair's other swaps are skipped, the next pairs start from this plan
                    break
            else:
                evaluations += len(queued)
        if not improved:
            break
    return plan, evaluations
