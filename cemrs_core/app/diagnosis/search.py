"""Model reconciliation (``cemrs diagnose``): which changes of D would make the operator's foil win.

Changes of D's entries (a type's speed or trait, a task's requirement), one value at a time
and then in pairs, are searched for those under which the foil is feasible and no longer
than the system's plan: S'(D') = complete(D', A', orders) against S(D') = complete(D', A_S),
the system's allocation re-timed, not replanned. An entry that succeeds alone gets the range
of values over which it does and a round value inside it (``cemrs_core.app.diagnosis.spans``); the
operator's other foils (``also``) that each change would make win too are counted, and the best few
are checked with plan(D'). For an infeasible S, the single values under which plan(D') is
feasible. The candidate values, the ranges, the ranking and what "exact within budget"
mean are documented in docs/reference/cli.md (``cemrs diagnose``).
"""

from __future__ import annotations

import math
import time
from collections.abc import Sequence
from dataclasses import replace
from typing import TYPE_CHECKING, Any

from cemrs_core.app.diagnosis.budgets import CHECKS, DEFAULT_BUDGET
from cemrs_core.app.diagnosis.probes import Seen, bisect, ranges
from cemrs_core.app.diagnosis.results import AlsoFoil, Candidate, Change, Diagnosis, distinct, explains, merged
from cemrs_core.app.diagnosis.spans import Span, offer
from cemrs_core.base.errors import CemrsError, FoilError
from cemrs_core.model.causes import TraitDeficit
from cemrs_core.model.domain import Domain
from cemrs_core.model.entries import Entry, all_entries, binary_traits, value_of, with_value
from cemrs_core.model.questions import Instead, Order, Question, Why, WhyNot, apply_foil
from cemrs_core.model.rules import coverage_causes, precedence_causes, unmeetable
from cemrs_core.model.solution import Allocation, Solution, task_order

if TYPE_CHECKING:  # the applications' door imports this module, and the pipeline lives behind it
    from cemrs_core.app.pipeline import Pipeline

FACTORS = (0.25, 1 / 3, 0.5, 2.0, 3.0, 4.0)  # the inverses of the study's error factors, and more
TOL = 1e-6  # seconds: a foil this much longer than S still counts as no longer
EPS = 1e-6  # seconds: one task before another in S, as the explainer reads S
# At equal size a requirement (one task) goes before a type's trait or speed (every robot of the type).
_SCOPE = {"requirement": 0, "trait": 1, "speed": 1}
Asked = tuple[Allocation, list[tuple[str, str]]]  # A' and the orders a foil asks for


class _Spent(Exception):
    """The budget is used up (not StopIteration: it must pass through generators)."""


class _Search:
    """Evaluates D' within the budget; planner calls are counted and schedules reused."""

    def __init__(self, pipeline: Pipeline, budget: int) -> None:
        self.planner, self.limit = pipeline.planner, budget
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
    """Successes first: those the planner would choose, then those whose plan(D') does what was
    asked, then the rest (those that merely make the foil no longer); each by fewest changes,
    the operator's questions explained (most first), the smallest change that succeeds (a
    range's near end, relative to the value), a range before a point, the narrowest entry.
    The other candidates by fewest changes, shortfalls, gap and size."""
    where = tuple((_SCOPE[ch.entry.kind], order[ch.entry], ch.new) for ch in c.changes)
    if c.success:
        tier = 0 if c.chosen else 1 if c.keeps else 2
        offered = c.span is not None and offer(c.span) == c.changes[0].new
        return (0, tier, len(c.changes), -(c.answers or 0), round(c.least, 9), c.span is None, not offered, where)
    return (1, len(c.changes), c.shortfalls, c.gap, round(c.size, 9), where)


def diagnose(pipeline: Pipeline, domain: Domain, system: Solution, questions: Sequence[Question],
             *, budget: int = DEFAULT_BUDGET, checks: int = CHECKS,
             also: Sequence[Sequence[Question]] = ()) -> Diagnosis:
    """The changes of D under which the foil wins (or, for an infeasible S, D is feasible), best first.

    Needs questions when S is feasible (a FoilError otherwise, or when they ask nothing
    new); with an infeasible S the questions are not used. ``also``: the operator's other
    foils (a console session's, a trial's), each a list of questions; a change that makes more of them win
    ranks first. Deterministic for a deterministic planner: the same input gives the same
    Diagnosis.
    """
    start = time.perf_counter()
    search = _Search(pipeline, budget)
    if system.feasible:
        diagnosis = _foil_mode(search, domain, system, list(questions), checks, [list(f) for f in also])
    else:
        diagnosis = _feasibility_mode(search, domain, list(questions))
    diagnosis.checks = checks if system.feasible else 0
    diagnosis.completes, diagnosis.plans, diagnosis.exhausted = search.completes, search.plans, search.exhausted
    diagnosis.stats = {**diagnosis.stats, "evaluated": search.evaluated,
                       "diagnose_seconds": time.perf_counter() - start}
    return diagnosis


def _foil_mode(search: _Search, domain: Domain, system: Solution, questions: list[Question],
               checks: int, also: list[list[Question]]) -> Diagnosis:
    if not questions:
        raise FoilError("the system's plan is feasible: give the foil to diagnose (at least one --foil)")
    app = apply_foil(domain, system.alloc(domain), questions, task_order(system, EPS))
    if app.changes_nothing:
        raise FoilError(f"the foil asks nothing new ({'; '.join(app.already)}): your plan is the system's")
    foil_allocation, orders, a_s = app.allocation, list(app.orders), system.alloc(domain)
    seen: Seen = {}
    log: list[Candidate] = []  # every change evaluated, in order: the JSON keeps them all

    def effect(changes: tuple[Change, ...]) -> Candidate | None:  # None: D' is no valid domain
        d = _apply(domain, changes)
        if d is None:
            return None
        search.evaluated += 1
        fo, sy = search.makespan(d, foil_allocation, orders), search.makespan(d, a_s, ())
        short = sum(isinstance(c, TraitDeficit) for c in coverage_causes(d, foil_allocation))
        won = fo is not None and (sy is None or fo <= sy + TOL)
        if len(changes) == 1:
            seen.setdefault(changes[0].entry, {})[changes[0].new] = won
        got = Candidate(changes, fo is not None, fo, sy, won, short)
        if changes:
            log.append(got)
        return got

    try:
        base = effect(())
    except _Spent:
        raise CemrsError(f"a budget of {search.limit} planner calls cannot even compare the foil with S "
                         "(that takes 2)") from None
    assert base is not None
    made = Diagnosis("foil", questions, foil_allocation, orders, list(app.already), base, [], search.limit,
                     stats={"singles": 0, "pairs": 0, "bisection_steps": 0, "range_steps": 0})
    if base.success:
        return made
    order = {e: i for i, e in enumerate(all_entries(domain))}
    spanned: list[Candidate] = []  # the round values offered inside ranges, each with its range
    used: list[tuple[int, Asked]] = []
    reserve, search.limit = search.limit, max(0, search.limit - checks)  # keep calls for the checks
    try:
        used = _other_foils(search, domain, system, (foil_allocation, orders), also, made.also)
        for ch in _singles(domain, _closers(domain, foil_allocation), speeds=True):
            effect((ch,))
        probed, before = list(log), search.evaluated  # what pairs are made of: no probe inside a range
        singles = list(probed)
        for entry in [e for e in all_entries(domain) if e.kind == "speed"]:
            probed += bisect(entry, [c for c in singles if c.changes[0].entry == entry], effect)
        made.stats["bisection_steps"] = search.evaluated - before
        before = search.evaluated
        spanned = ranges(domain, probed, effect, seen, (foil_allocation, a_s))
        made.stats["range_steps"] = search.evaluated - before
        improving = [c for c in sorted(merged(probed + spanned), key=lambda c: _rank(c, order))
                     if not c.success and (c.shortfalls, c.gap) < (base.shortfalls, base.gap - 1e-9)]
        for i, a in enumerate(improving):
            for b in improving[i + 1:]:
                if a.changes[0].entry != b.changes[0].entry:
                    effect(tuple(sorted(a.changes + b.changes, key=lambda ch: order[ch.entry])))
    except _Spent:
        pass
    tried = merged(log + spanned)
    ranked = _counted(search, domain, sorted(tried, key=lambda c: _rank(c, order)), used, a_s,
                      questions, made.also)
    search.limit = reserve
    ranked.sort(key=lambda c: _rank(c, order))
    made.candidates = _checked(search, domain, ranked, (foil_allocation, orders), questions, checks, order)
    made.stats.update(singles=sum(len(c.changes) == 1 for c in tried), pairs=sum(len(c.changes) == 2 for c in tried))
    return made


def _other_foils(search: _Search, domain: Domain, system: Solution, asked: Asked, also: list[list[Question]],
                 out: list[AlsoFoil]) -> list[tuple[int, Asked]]:
    """The operator's other foils a change could make win (by their index in ``out``): those that
    ask something of S, are not the foil diagnosed, and do not win under D already."""
    used: list[tuple[int, Asked]] = []
    a_s, before = system.alloc(domain), task_order(system, EPS)
    known = [asked]
    for questions in also:
        try:
            app = apply_foil(domain, a_s, questions, before)
        except FoilError as exc:
            out.append(AlsoFoil(tuple(questions), False, str(exc)))
            continue
        wants: Asked = (app.allocation, list(app.orders))
        if app.changes_nothing or wants in known:
            out.append(AlsoFoil(tuple(questions), False, "asks nothing new of S" if app.changes_nothing
                                else "asks for the same plan as the foil diagnosed or an earlier one"))
            continue
        known.append(wants)
        fo, sy = search.makespan(domain, *wants), search.makespan(domain, a_s, ())
        if fo is not None and (sy is None or fo <= sy + TOL):
            out.append(AlsoFoil(tuple(questions), False, "already feasible and no longer than S"))
            continue
        used.append((len(out), wants))
        out.append(AlsoFoil(tuple(questions), True))
    return used


def _counted(search: _Search, domain: Domain, ranked: list[Candidate], used: list[tuple[int, Asked]],
             a_s: Allocation, questions: Sequence[Question], also: Sequence[AlsoFoil]) -> list[Candidate]:
    """The best success of each set of entries with the operator's other foils it makes win too, and
    the questions of those foils and of the one diagnosed it explains (``explains``)."""
    out = list(ranked)
    for c in distinct([c for c in ranked if c.success]):
        d = _apply(domain, c.changes)
        assert d is not None
        hit: list[int] = []
        try:
            sy = search.makespan(d, a_s, ())
            for i, (alloc, orders) in used:
                fo = search.makespan(d, alloc, orders)
                if fo is not None and (sy is None or fo <= sy + TOL):
                    hit.append(i)
        except _Spent:
            break
        asked = [*questions, *(q for i in hit for q in also[i].questions)]
        out[out.index(c)] = replace(c, answers=sum(explains(q, c.changes, domain) for q in asked),
                                    answered=tuple(hit))
    return out


def _keeps(s: Solution, questions: Sequence[Question]) -> bool:
    """Whether plan ``s`` does what every question asks (the robots on or off their tasks, the orders)."""
    if not s.feasible:
        return False
    before = set(task_order(s, EPS))
    for q in questions:
        on = s.allocation.get(q.task, []) if not isinstance(q, Order) else []
        if isinstance(q, WhyNot):
            ok = q.robot in on
        elif isinstance(q, Why):
            ok = q.robot not in on
        elif isinstance(q, Instead):
            ok = q.by in on and q.replaced not in on
        else:
            ok = (q.first, q.second) in before
        if not ok:
            return False
    return True


def _checked(search: _Search, domain: Domain, ranked: list[Candidate], asked: Asked,
             questions: Sequence[Question], checks: int, order: dict[Entry, int]) -> list[Candidate]:
    """Ask plan(D') for the best ``checks`` successes (one per set of entries), then re-rank."""
    foil_allocation, orders = asked
    out = list(ranked)
    for c in distinct([c for c in ranked if c.success])[:checks]:
        d = _apply(domain, c.changes)
        assert d is not None
        try:
            s = search.plan(d)
        except _Spent:
            break
        chosen = s.feasible and s.alloc(d) == foil_allocation and set(orders) <= set(task_order(s, EPS))
        out[out.index(c)] = replace(c, chosen=chosen, keeps=_keeps(s, questions))
    return sorted(out, key=lambda c: _rank(c, order))


def _feasibility_mode(search: _Search, domain: Domain, questions: list[Question]) -> Diagnosis:
    """Single values under which plan(D') is feasible; speeds cannot help (there are no deadlines)."""
    order = {e: i for i, e in enumerate(all_entries(domain))}
    closers: dict[Entry, list[float]] = {}
    for task, trait, required, total in unmeetable(domain):
        closers.setdefault(Entry("requirement", task, trait), []).append(total)
        for t in domain.robot_types:
            count = sum(r.type == t for r in domain.robots)
            e = Entry("trait", t, trait)
            if count:  # a type without robots adds nothing to the team
                closers.setdefault(e, []).append(value_of(domain, e) + (required - total) / count)
    tried: list[Candidate] = []
    done: set[tuple[Entry, bool]] = set()  # (entry, raised) that already made D feasible
    singles: int | None = None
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
            if unmeetable(d):  # no plan can exist: no planner call needed
                tried.append(Candidate((ch,), False, None, None, False))
                continue
            s = search.plan(d)
            tried.append(Candidate((ch,), s.feasible, None, s.makespan if s.feasible else None, s.feasible))
            if s.feasible:
                done.add(way)
        singles = len(tried)
        binary = binary_traits(domain)
        for i, c in enumerate(list(tried)):
            if c.success and c.changes[0].entry.trait not in binary:
                spanned, offered = _feasible_span(search, domain, c)
                tried[i] = spanned
                if offered is not None:
                    tried.append(offered)
    except _Spent:
        pass
    singles = len(tried) if singles is None else singles
    ranked = sorted(tried, key=lambda c: _rank(c, order))
    base = Candidate((), False, None, None, False)
    return Diagnosis("feasibility", questions, None, [], [], base, ranked, search.limit,
                     stats={"singles": len(tried), "pairs": 0, "bisection_steps": 0,
                            "range_steps": len(tried) - singles})


def _feasible_span(search: _Search, domain: Domain, c: Candidate) -> tuple[Candidate, Candidate | None]:
    """A value that makes D feasible, and every bigger change the same way (each coalition that
    covered still covers): ``c`` with the span from it outwards, and plan(D') at a round value
    in the span when that is another value (None when it is not, or no plan is found there)."""
    ch = c.changes[0]
    down = ch.new < ch.old
    span = Span(None if down else ch.new, ch.new if down else None, False, False, True, ch.new, down)
    spanned, v = replace(c, span=span), offer(span)
    d = _apply(domain, (Change(ch.entry, ch.old, v),)) if v != ch.new else None
    if d is None:
        return spanned, None
    search.evaluated += 1
    s = search.plan(d)
    if not s.feasible:  # a planner that misses a plan there: the value found stands
        return spanned, None
    return spanned, Candidate((Change(ch.entry, ch.old, v),), True, None, s.makespan, True, span=span)
