"""What ``cemrs diagnose`` finds: each change of D tried (``Change``), its effect
(``Candidate``, with the range of values over which a single change succeeds: a ``Span``)
and the whole search's result (``Diagnosis``), with the JSON and the template values made
from it. The search itself is ``cemrs_core.app.diagnosis.search``."""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field, replace
from typing import TYPE_CHECKING, Any, Literal

from cemrs_core.app.diagnosis.spans import Span
from cemrs_core.model.entries import Entry, binary_traits, value_of
from cemrs_core.model.solution import Allocation

if TYPE_CHECKING:
    from cemrs_core.model.domain import Domain
    from cemrs_core.model.questions import Instead, Order, Why, WhyNot
    from cemrs_core.model.solution import Solution

    Question = WhyNot | Why | Instead | Order

Mode = Literal["foil", "feasibility"]
TIMING_SUFFIX = "_seconds"  # stats left out with --no-timings
ZERO_SIZE = math.log(2)  # a flip weighs as much as halving or doubling a value
SHOWN = 3  # best successes a text shows (``Diagnosis.shown``: what a reader learns of D)


@dataclass(frozen=True)
class Change:
    """One entry of D set from ``old`` to ``new``."""

    entry: Entry
    old: float
    new: float

    @property
    def size(self) -> float:
        if self.old > 0 and self.new > 0:
            return abs(math.log(self.new / self.old))
        return ZERO_SIZE

    def to_json(self) -> dict[str, Any]:
        return {"entry": self.entry.path, "kind": self.entry.kind, "owner": self.entry.owner,
                "trait": self.entry.trait, "old": self.old, "new": self.new, "size": self.size}


@dataclass(frozen=True)
class Candidate:
    """A change of D (none for the base) and its effect: S'(D')'s and S(D')'s makespans (plan(D')'s
    in feasibility mode; None when infeasible) and whether plan(D') gives A' (None: not asked)."""

    changes: tuple[Change, ...]
    feasible: bool
    foil_makespan: float | None
    system_makespan: float | None
    success: bool
    shortfalls: int = 0  # coverage deficits of A' under D'
    chosen: bool | None = None
    span: Span | None = None  # a single change: the values of its entry that succeed, ``new`` one inside
    keeps: bool | None = None  # plan(D') does what every question asks (None: not asked)
    answers: int | None = None  # the operator's questions this change explains (``explains``; None: not counted)
    answered: tuple[int, ...] = ()  # which of ``Diagnosis.also`` win under D' too (their indices)

    @property
    def size(self) -> float:
        return math.fsum(c.size for c in self.changes)

    @property
    def least(self) -> float:
        """The size of the smallest change that succeeds: a span's near end, else ``size``."""
        if self.span is None:
            return self.size
        ch = self.changes[0]
        return Change(ch.entry, ch.old, self.span.near).size

    @property
    def relative_difference(self) -> float | None:
        """(S'(D') - S(D')) / S(D'): -0.04 is a foil 4 % shorter than the system's plan."""
        if self.foil_makespan is None or not self.system_makespan:
            return None
        return (self.foil_makespan - self.system_makespan) / self.system_makespan

    @property
    def gap(self) -> float:  # for ranking: an infeasible foil is infinitely behind, an infeasible S ahead
        rel = self.relative_difference
        return math.inf if self.foil_makespan is None else -math.inf if rel is None else rel

    def to_json(self) -> dict[str, Any]:
        return {"changes": [c.to_json() for c in self.changes], "size": self.size, "feasible": self.feasible,
                "foil_makespan": self.foil_makespan, "system_makespan": self.system_makespan,
                "relative_difference": self.relative_difference, "shortfalls": self.shortfalls,
                "success": self.success, "chosen": self.chosen, "keeps": self.keeps,
                "range": self.span.to_json() if self.span is not None else None,
                "answers": self.answers, "answered": list(self.answered)}


@dataclass(frozen=True)
class AlsoFoil:
    """An earlier foil of the operator (a console session's, a trial's): ``used`` when a change of D could make it win
    (it asks something of S and does not win already), else ``note`` says why not."""

    questions: tuple[Question, ...]
    used: bool
    note: str | None = None

    def to_json(self) -> dict[str, Any]:
        return {"foil": [q.model_dump(mode="json") for q in self.questions], "used": self.used, "note": self.note}


@dataclass
class Diagnosis:
    """Every candidate tried, the best first, with what the search spent."""

    mode: Mode
    questions: list[Question]
    foil_allocation: Allocation | None
    orders: list[tuple[str, str]]
    notes: list[str]
    base: Candidate
    candidates: list[Candidate]
    budget: int
    checks: int = 0
    completes: int = 0
    plans: int = 0
    exhausted: bool = False
    stats: dict[str, Any] = field(default_factory=dict)
    also: list[AlsoFoil] = field(default_factory=list)

    @property
    def already(self) -> bool:
        """The foil already wins under D: nothing to change."""
        return self.mode == "foil" and self.base.success

    @property
    def successes(self) -> list[Candidate]:
        return [c for c in self.candidates if c.success]

    @property
    def best(self) -> list[Candidate]:
        """The best success for each set of entries, in rank order (what a text shows)."""
        return distinct(self.successes)

    @property
    def shown(self) -> list[Candidate]:
        """The best successes a text shows; their changes name the values of D it reveals."""
        return self.best[:SHOWN]

    def to_json(self) -> dict[str, Any]:
        return {
            "mode": self.mode,
            "foil": [q.model_dump(mode="json") for q in self.questions],
            "foil_allocation": self.foil_allocation.as_dict() if self.foil_allocation is not None else None,
            "orders": [list(o) for o in self.orders],
            "notes": list(self.notes),
            "already": self.already,
            "base": self.base.to_json(),
            "candidates": [c.to_json() for c in self.candidates],
            "also": [a.to_json() for a in self.also],
            "budget": {"limit": self.budget, "used": self.completes + self.plans, "completes": self.completes,
                       "plans": self.plans, "checks": self.checks, "exhausted": self.exhausted},
        }

    def values(self, domain: Domain) -> dict[str, Any]:
        """What the pack's ``diagnosis`` template receives (structured values only)."""
        singles = [c for c in self.candidates if len(c.changes) == 1]
        data = self.to_json()
        return {**data, "questions": data["foil"], "traits": list(domain.traits),
                "binary": sorted(binary_traits(domain)),
                "best": [c.to_json() for c in self.best], "shown": [c.to_json() for c in self.shown],
                "single_success": any(c.success for c in singles), "tried": len(singles),
                "pairs_tried": len(self.candidates) - len(singles),
                "asked": len(self.questions) + sum(len(a.questions) for a in self.also if a.used)}


def distinct(candidates: Sequence[Candidate]) -> list[Candidate]:
    """The first candidate of each set of entries, in order."""
    seen: set[tuple[Entry, ...]] = set()
    out = []
    for c in candidates:
        key = tuple(ch.entry for ch in c.changes)
        if key not in seen:
            seen.add(key)
            out.append(c)
    return out


def merged(tried: list[Candidate]) -> list[Candidate]:
    """Each change tried once, and each success of one value inside a range with that range
    (it ranks by the range's near end, after the value offered in it)."""
    out: dict[tuple[Change, ...], Candidate] = {}
    for c in tried:
        if c.changes not in out or c.span is not None:
            out[c.changes] = c
    spans = [(c.changes[0].entry, c.span) for c in out.values() if c.span is not None]
    for key, c in out.items():
        if c.success and c.span is None and len(c.changes) == 1:
            inside = [s for e, s in spans if e == c.changes[0].entry and s.contains(c.changes[0].new)]
            if inside:
                out[key] = replace(c, span=inside[0])
    return list(out.values())


def explains(question: Question, changes: Sequence[Change], domain: Domain) -> bool:
    """Whether a change that makes ``question``'s foil win explains it: it changes a value of
    what the question names, its task's requirement, the speed of a robot's type it names, or
    a trait of that type that its task requires (a slower fire truck explains "why is
    firetruck1 on B1?", a slower dump truck does not, nor a fire truck's stretcher when B1
    needs none)."""
    tasks = {question.first, question.second} if question.kind == "order" else {question.task}
    robots = {question.replaced, question.by} if question.kind == "instead" else \
        set() if question.kind == "order" else {question.robot}
    types = {domain.robot(r).type for r in robots}

    def bears(ch: Change) -> bool:
        if ch.entry.kind == "requirement":
            return ch.entry.owner in tasks
        if ch.entry.owner not in types:
            return False
        return ch.entry.kind == "speed" or any(
            value_of(domain, Entry("requirement", t, ch.entry.trait)) > 0 for t in tasks)

    return any(bears(ch) for ch in changes)


def diagnosis_json(scenario: str, planner: str, system: Solution, d: Diagnosis, text: str | None,
                   no_timings: bool, segments: Sequence[Any] = ()) -> dict[str, Any]:
    """The diagnose object of docs/reference/json.md (``cemrs diagnose --format json``, and the
    console's diagnosis); stats: S's planner stats, then the search's. ``segments``: the text
    with the values of D it shows marked (``cemrs_core.plugin.templates.d``), as ``Segment``s or dicts."""
    stats = {**system.stats, **d.stats}
    if no_timings:
        stats = {k: v for k, v in stats.items() if not k.endswith(TIMING_SUFFIX)}
    data = d.to_json()
    marked = [s if isinstance(s, dict) else s.to_json() for s in segments]
    return {"scenario": scenario, "planner": planner, "mode": data.pop("mode"), "foil": data.pop("foil"),
            "system": system.to_json(), **data, "text": text, "segments": marked, "stats": stats}
