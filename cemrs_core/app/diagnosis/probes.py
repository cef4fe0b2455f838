"""Probing one entry of D for ``cemrs diagnose``: a speed bisected towards its value in D, an
amount at the edges where its coalitions start or stop covering, and on each side of the
value the span of values that succeed, with the candidate of a round value inside it
(``cemrs_core.app.diagnosis.spans``). ``effect`` is the search's: it evaluates one D' within the budget.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterator, Sequence
from dataclasses import replace

from cemrs_core.app.diagnosis.results import Candidate, Change
from cemrs_core.app.diagnosis.spans import Probe, Span, offer, side
from cemrs_core.base.limits import MAX_AMOUNT, MAX_SPEED, MIN_SPEED
from cemrs_core.model.domain import Domain
from cemrs_core.model.entries import Entry, binary_traits, value_of
from cemrs_core.model.rules import provided
from cemrs_core.model.solution import Allocation

BISECT_RATIO = 1.01  # a bisected speed is within 1 % of the smallest successful one
OFFERS = 3  # tries at a round value inside a speed's span (a failing one narrows the span)
Effect = Callable[[tuple[Change, ...]], Candidate | None]
Seen = dict[Entry, dict[float, bool]]  # every single value evaluated, and whether it succeeded


def bisect(entry: Entry, tried: list[Candidate], effect: Effect) -> Iterator[Candidate]:
    """Per direction, the smallest successful speed near the successful factor closest to 1."""
    if not tried:
        return
    old = tried[0].changes[0].old
    for up in (True, False):
        side_ = sorted((c for c in tried if (c.changes[0].new > old) == up), key=lambda c: c.size)
        far = next((c for c in side_ if c.success), None)
        if far is None:
            continue
        fails = [c.changes[0].new for c in side_ if not c.success and c.size < far.size]
        near, best = (fails[-1] if fails else old), far
        while abs(math.log(best.changes[0].new / near)) > math.log(BISECT_RATIO):
            mid = math.sqrt(near * best.changes[0].new)
            got = effect((Change(entry, old, mid),))
            if got is None:
                break
            best, near = (got, near) if got.success else (best, mid)
        if best is not far:
            yield best


def amount_edges(domain: Domain, entry: Entry, allocations: Sequence[Allocation]) -> set[float]:
    """The values of an amount at which some coalition of ``allocations`` starts or stops
    covering its task (and the ends, 0 and the largest amount): between two of them
    coverage, and so the effect of the change, stays the same."""
    u = domain.trait_index[entry.trait or ""]
    q, y = domain.Q, domain.Y
    out = {0.0, MAX_AMOUNT}
    for alloc in allocations:
        for m, task in enumerate(domain.tasks):
            members = [domain.robot_index[r] for r in alloc.coalition(task.name)]
            if not members:
                continue
            if entry.kind == "requirement":
                if task.name == entry.owner:
                    out.add(float(provided(q, members)[u]))
                continue
            mine = [n for n in members if domain.robots[n].type == entry.owner]
            if mine:
                others = float(provided(q, [n for n in members if n not in mine])[u])
                out.add((float(y[m, u]) - others) / len(mine))
    return {v for v in out if 0.0 <= v <= MAX_AMOUNT}


def ranges(domain: Domain, tried: list[Candidate], effect: Effect, seen: Seen,
           allocations: Sequence[Allocation]) -> list[Candidate]:
    """For each entry that succeeds alone (a binary flip aside), per side of its value: the
    span of values that succeed, and the candidate of a round value inside it."""
    binary = binary_traits(domain)
    out: list[Candidate] = []
    for entry in dict.fromkeys(c.changes[0].entry for c in tried if len(c.changes) == 1 and c.success):
        if entry.kind != "speed" and entry.trait in binary:
            continue
        old, exact = value_of(domain, entry), entry.kind != "speed"
        edges: set[float] = set()
        if exact:  # probe every edge and one value between each two: exact spans
            edges = amount_edges(domain, entry, allocations)
            points = sorted(edges | {old})
            for v in sorted(edges | {(a + b) / 2 for a, b in zip(points, points[1:], strict=False)}):
                if v != old and v not in seen.get(entry, {}):
                    effect((Change(entry, old, v),))
        for down in (True, False):
            got = offered(entry, old, down, exact, edges, seen, effect)
            if got is not None:
                out.append(got)
    return out


def offered(entry: Entry, old: float, down: bool, exact: bool, edges: set[float], seen: Seen,
             effect: Effect) -> Candidate | None:
    """The candidate of the round value inside the span on one side, the span attached."""

    def span() -> Span | None:
        probes = [Probe(v, ok, v in edges) for v, ok in seen.get(entry, {}).items()]
        return side(old, probes, exact, down)

    found = span()
    if found is None:
        return None
    if not exact and found.deepest == found.near:  # nothing tried beyond the near end: one value deep inside
        deep = max(MIN_SPEED, found.near / 2) if down else min(MAX_SPEED, found.near * 2)
        if deep != found.near:
            effect((Change(entry, old, deep),))
            found = span() or found
    for _ in range(OFFERS):
        v = offer(found)
        got = effect((Change(entry, old, v),))
        again = span()
        if got is not None and got.success and again is not None and again.contains(v):
            return replace(got, span=again)
        if again is None:
            return None
        found = again  # a failing value inside a speed's span narrows it: offer again
    got = effect((Change(entry, old, found.near),)) if not found.near_strict else None
    return replace(got, span=found) if got is not None and got.success else None
