"""Model reconciliation (``cemrs diagnose``): which changes of D would make the operator's foil win.

Changes of D's entries (a type's speed or trait, a task's requirement), one value at a time
and then in pairs, are searched for those under which the foil is feasible and no longer
than the system's plan: S'(D') = complete(D', A', orders) against S(D') = complete(D', A_S),
the system's allocation re-timed, not replanned; the best few are checked with plan(D').
For an infeasible S, the single values under which plan(D') is feasible. The candidate
values, the ranking and what "exact within budget" means are documented in
docs/reference/cli.md (``cemrs diagnose``).
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Iterator, Sequence
from typing import TYPE_CHECKING, Any

from cemrs_core.budgets import CHECKS, DEFAULT_BUDGET
from cemrs_core.causes import TraitDeficit
from cemrs_core.diagnosis import Candidate, Change, Diagnosis, distinct
from cemrs_core.domain import Domain
from cemrs_core.entries import Entry, all_entries, binary_traits, value_of, with_value
from cemrs_core.errors import CemrsError, FoilError
from cemrs_core.foil import Instead, Order, Why, WhyNot, apply_foils
from cemrs_core.rules import coverage_causes, precedence_causes
from cemrs_core.solution import Allocation, Solution, task_order

if TYPE_CHECKING:  # the front door imports this module, and the session lives behind it
    from cemrs_core.plugin.session import Session

Question = WhyNot | Why | Instead | Order
FACTORS = (0.25, 1 / 3, 0.5, 2.0, 3.0, 4.0)  # the inverses of the study's error factors, and more
BISECT_RATIO = 1.01  # a bisected speed is within 1 % of the smallest successful one
TOL = 1e-6  # seconds: a foil this much longer than S still counts as no longer
EPS = 1e-6  # seconds: one task before another in S, as the explainer reads S
# At equal size a requirement (one task) goes before a type's trait or speed (every robot of the type).
_SCOPE = {"requirement": 0, "trait": 1, "speed": 1}
Effect = Callable[[tuple["Change", ...]], "Candidate | None"]


class _Spent(Exception):
    """The budget is used up (not StopIteration: it must pass through generators)."""


class _Search:
    """Evaluates D' within the budget; planner calls are counted and schedules reused."""

    def __init__(self, session: Session, budget: int) -> None:
        self.planner, self.limit = session.planner, budget
        self.completes = self.plans = self.evaluated = 0
        self.exhausted = False
        self._schedules: dict[tuple[Any, ...], float | None] = {}

    def _spend(self) -> None:
        if self.completes + self.plans >= self.limit:
            self.exhausted = True
            raise _Spent

    def makespan(self, d: Domain, alloc: Allocation, orders: Sequence[tuple[str, str]]) -> float | None:
        """complete(d, alloc, orders)'s makespan (None when infeasible); raises _Spent at the budget."""
        names = [t.name for t in d.tasks]
        if coverage_causes(d, alloc) or precedence_causes(names, d.precedence, orders):
            return None
        key = (tuple(rt.speed for rt in d.robot_types.values()), alloc, tuple(orders))
        if key not in self._schedules:
            self._spend()
            self.completes += 1
            s = self.planner.complete(d, alloc, list(orders) or None)
            self._schedules[key] = s.makespan if s.feasible else None
        return self._schedules[key]

    def plan(self, d: Domain) -> Solution:
        self._spend()
        self.plans += 1
        return self.planner.plan(d)


def _apply(domain: Domain, changes: Sequence[Change]) -> Domain | None:
    d = domain
    try:
        for c in changes:
            d = with_value(d, c.entry, c.new)
    except ValueError:  # the domain's own rules refuse the value
        return None
    return d


def _closers(domain: Domain, alloc: Allocation) -> dict[Entry, list[float]]:
    """The exact values that close each coverage shortfall of ``alloc``."""
    out: dict[Entry, list[float]] = {}
    for cause in coverage_causes(domain, alloc):
        if not isinstance(cause, TraitDeficit):
            continue
        out.setdefault(Entry("requirement", cause.task, cause.trait), []).append(cause.provided)
        types = [domain.robot(r).type for r in cause.coalition]
        for t in dict.fromkeys(types):
            e = Entry("trait", t, cause.trait)
            out.setdefault(e, []).append(value_of(domain, e) + (cause.required - cause.provided) / types.count(t))
    return out


def _changes(domain: Domain, entry: Entry, values: Sequence[float]) -> list[Change]:
    old = value_of(domain, entry)
    news = sorted({v for v in values if v >= 0 and math.isfinite(v) and abs(v - old) > 1e-9 * max(1.0, old)})
    return sorted((Change(entry, old, v) for v in news), key=lambda c: (c.size, c.new))


def _singles(domain: Domain, closers: dict[Entry, list[float]], speeds: bool) -> list[Change]:
    binary = binary_traits(domain)
    out: list[Change] = []
    for e in all_entries(domain):
        old = value_of(domain, e)
        scaled = [old * f for f in FACTORS] if old > 0 else []
        if e.kind == "speed":
            values = scaled if speeds else []
        else:
            values = [1.0 - old] if e.trait in binary else [*closers.get(e, []), *scaled]
        out += _changes(domain, e, values)
    return out


def _rank(c: Candidate, order: dict[Entry, int]) -> tuple[Any, ...]:
    """Successes first: fewest changes, those the planner would choose, smallest size, narrowest entry."""
    where = tuple((_SCOPE[ch.entry.kind], order[ch.entry], ch.new) for ch in c.changes)
    if c.success:
        return (0, len(c.changes), c.chosen is not True, round(c.size, 9), where)
    return (1, len(c.changes), c.shortfalls, c.gap, round(c.size, 9), where)


def _short_decimal(near: float, far: float) -> float:
    """The shortest decimal beyond ``near`` up to ``far`` (the bracket a bisection left)."""
    for digits in range(-3, 7):
        step = 10.0 ** -digits
        v = round((math.floor(far / step) if far > near else math.ceil(far / step)) * step, max(digits, 0))
        if (near < v <= far) if far > near else (far <= v < near):
            return v
    return far


def diagnose(session: Session, domain: Domain, system: Solution, questions: Sequence[Question],
             *, budget: int = DEFAULT_BUDGET, checks: int = CHECKS) -> Diagnosis:
    """The changes of D under which the foil wins (or, for an infeasible S, D is feasible), best first.

    Needs questions when S is feasible (a FoilError otherwise, or when they ask nothing
    new); with an infeasible S the questions are not used. Deterministic for a
    deterministic planner: the same input gives the same Diagnosis.
    """
    start = time.perf_counter()
    search = _Search(session, budget)
    if system.feasible:
        diagnosis = _foil_mode(search, domain, system, list(questions), checks)
    else:
        diagnosis = _feasibility_mode(search, domain, list(questions))
    diagnosis.checks = checks if system.feasible else 0
    diagnosis.completes, diagnosis.plans, diagnosis.exhausted = search.completes, search.plans, search.exhausted
    diagnosis.stats = {**diagnosis.stats, "evaluated": search.evaluated,
                       "diagnose_seconds": time.perf_counter() - start}
    return diagnosis


def _foil_mode(search: _Search, domain: Domain, system: Solution, questions: list[Question],
               checks: int) -> Diagnosis:
    if not questions:
        raise FoilError("the system's plan is feasible: give the foil to diagnose (at least one --foil)")
    app = apply_foils(domain, system.alloc(domain), questions, task_order(system, EPS))
    if app.changes_nothing:
        raise FoilError(f"the foil asks nothing new ({'; '.join(app.already)}): your plan is the system's")
    foil, orders, a_s = app.allocation, list(app.orders), system.alloc(domain)

    def effect(changes: tuple[Change, ...]) -> Candidate | None:  # None: D' is no valid domain
        d = _apply(domain, changes)
        if d is None:
            return None
        search.evaluated += 1
        fo, sy = search.makespan(d, foil, orders), search.makespan(d, a_s, ())
        short = sum(isinstance(c, TraitDeficit) for c in coverage_causes(d, foil))
        won = fo is not None and (sy is None or fo <= sy + TOL)
        return Candidate(changes, fo is not None, fo, sy, won, short)

    try:
        base = effect(())
    except _Spent:
        raise CemrsError(f"a budget of {search.limit} planner calls cannot even compare the foil with S "
                         "(that takes 2)") from None
    assert base is not None
    made = Diagnosis("foil", questions, foil, orders, list(app.already), base, [], search.limit,
                     stats={"singles": 0, "pairs": 0, "bisection_steps": 0})
    if base.success:
        return made
    order = {e: i for i, e in enumerate(all_entries(domain))}
    tried: list[Candidate] = []
    reserve, search.limit = search.limit, max(0, search.limit - checks)  # keep calls for the checks
    try:
        for ch in _singles(domain, _closers(domain, foil), speeds=True):
            got = effect((ch,))
            if got is not None:
                tried.append(got)
        singles, before = len(tried), search.evaluated
        for entry in [e for e in all_entries(domain) if e.kind == "speed"]:
            tried += _bisect(entry, [c for c in tried[:singles] if c.changes[0].entry == entry], effect)
        made.stats["bisection_steps"] = search.evaluated - before
        improving = [c for c in sorted(tried, key=lambda c: _rank(c, order))
                     if not c.success and (c.shortfalls, c.gap) < (base.shortfalls, base.gap - 1e-9)]
        for i, a in enumerate(improving):
            for b in improving[i + 1:]:
                if a.changes[0].entry != b.changes[0].entry:
                    pair = tuple(sorted(a.changes + b.changes, key=lambda ch: order[ch.entry]))
                    got = effect(pair)
                    if got is not None:
                        tried.append(got)
    except _Spent:
        pass
    search.limit = reserve
    ranked = sorted(tried, key=lambda c: _rank(c, order))
    made.candidates = _checked(search, domain, ranked, foil, orders, checks, order)
    made.stats.update(singles=sum(len(c.changes) == 1 for c in tried), pairs=sum(len(c.changes) == 2 for c in tried))
    return made


def _bisect(entry: Entry, tried: list[Candidate], effect: Effect) -> Iterator[Candidate]:
    """Per direction, the smallest successful speed near the successful factor closest to 1."""
    if not tried:
        return
    old = tried[0].changes[0].old
    for up in (True, False):
        side = sorted((c for c in tried if (c.changes[0].new > old) == up), key=lambda c: c.size)
        far = next((c for c in side if c.success), None)
        if far is None:
            continue
        fails = [c.changes[0].new for c in side if not c.success and c.size < far.size]
        near, best = (fails[-1] if fails else old), far
        while abs(math.log(best.changes[0].new / near)) > math.log(BISECT_RATIO):
            mid = math.sqrt(near * best.changes[0].new)
            got = effect((Change(entry, old, mid),))
            if got is None:
                break
            best, near = (got, near) if got.success else (best, mid)
        short = _short_decimal(near, best.changes[0].new)
        got = effect((Change(entry, old, short),)) if short != best.changes[0].new else None
        best = got if got is not None and got.success else best
        if best is not far:
            yield best


def _checked(search: _Search, domain: Domain, ranked: list[Candidate], foil: Allocation,
             orders: list[tuple[str, str]], checks: int, order: dict[Entry, int]) -> list[Candidate]:
    """Ask plan(D') for the best ``checks`` successes (one per set of entries), then re-rank."""
    out = list(ranked)
    for c in distinct([c for c in ranked if c.success])[:checks]:
        d = _apply(domain, c.changes)
        assert d is not None
        try:
            s = search.plan(d)
        except _Spent:
            break
        chosen = s.feasible and s.alloc(d) == foil and set(orders) <= set(task_order(s, EPS))
        out[out.index(c)] = Candidate(c.changes, c.feasible, c.foil_makespan, c.system_makespan, c.success,
                                      c.shortfalls, chosen)
    return sorted(out, key=lambda c: _rank(c, order))


def _feasibility_mode(search: _Search, domain: Domain, questions: list[Question]) -> Diagnosis:
    """Single values under which plan(D') is feasible; speeds cannot help (there are no deadlines)."""
    order = {e: i for i, e in enumerate(all_entries(domain))}
    closers: dict[Entry, list[float]] = {}
    for task, trait, required, total in domain.unmeetable():
        closers.setdefault(Entry("requirement", task, trait), []).append(total)
        for t in domain.robot_types:
            count = sum(r.type == t for r in domain.robots)
            e = Entry("trait", t, trait)
            if count:  # a type without robots adds nothing to the team
                closers.setdefault(e, []).append(value_of(domain, e) + (required - total) / count)
    tried: list[Candidate] = []
    done: set[tuple[Entry, bool]] = set()  # (entry, raised) that already made D feasible
    try:
        for ch in _singles(domain, closers, speeds=False):
            way = (ch.entry, ch.new > ch.old)
            # a bigger change the same way keeps every covering coalition covering: feasible too
            if ch.entry not in closers or way in done:
                continue
            d = _apply(domain, (ch,))
            if d is None:
                continue
            search.evaluated += 1
            if d.unmeetable():  # no plan can exist: no planner call needed
                tried.append(Candidate((ch,), False, None, None, False))
                continue
            s = search.plan(d)
            tried.append(Candidate((ch,), s.feasible, None, s.makespan if s.feasible else None, s.feasible))
            if s.feasible:
                done.add(way)
    except _Spent:
        pass
    ranked = sorted(tried, key=lambda c: _rank(c, order))
    base = Candidate((), False, None, None, False)
    return Diagnosis("feasibility", questions, None, [], [], base, ranked, search.limit,
                     stats={"singles": len(tried), "pairs": 0, "bisection_steps": 0})
