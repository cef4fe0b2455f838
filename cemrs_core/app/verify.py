"""``--verify``: re-derive every number an explanation states from D, S and S'.

An explainer declares the numbers its text states as ``Explanation.claims``. ``verify``
checks two things, with code of its own (no explainer view, no comparator):

1. **Each claim** is recomputed from the domain, S and the claim's solution: task times
   from the task's work duration plus its own path at the slowest member's speed, travel
   from each leg's length at the robot's own speed, waiting as the time between arriving
   and starting, relative changes as (x' - x) / x, A' by applying the questions to A, the
   values of D from D. A claim whose solution is missing, whose subject D does not have,
   or whose value differs (beyond 1e-6, relative, or 1e-9 absolute) is a mismatch.
2. **Every number in the text** is one a claim states, in one of the formats below. Names
   of D (robots, tasks, types, traits, kinds) are masked first, so the 1 of ``D1`` is no
   number, and so are settings written ``key=value`` (``max_schedules=200``, an option
   the text names); a decimal comma counts as a point (``40,74`` is 40.74); signs are
   not checked (texts say "more" or "less" in words).

| claim unit | formats the text may use |
|---|---|
| seconds (times, differences) | minutes with 2 or 1 decimals: ``40.74``, ``40.7`` |
| metres (``distance``) | kilometres with 1 or 2 decimals: ``3.8``, ``3.82`` |
| fractions (changes) | percent without decimals: ``42`` (of 0.42) |
| ``threshold`` | percent, ``%g`` or no decimals: ``10`` |
| ``entry`` | ``%g`` (traits, requirements); a speed also with 1 decimal, ``7.0``, and in km/h, ``25`` |
| ``coordinate``, ``provided``, ``factor``, ``cause`` | ``%g`` |
| ``allocation_changes`` | an integer |

A ``factor`` claim (a third-party comparator's own kind) and a ``cause`` claim (a number
of a planner's own kind of cause, such as a search limit) are checked against the
explanation's own factors and causes, since the core does not know how they are computed.
Z is not in D, S or S': a ``threshold`` claim is checked only when ``threshold`` is given.
"""

from __future__ import annotations

import math
import re
from collections.abc import Callable, Iterable

from cemrs_core.base.errors import CemrsError
from cemrs_core.model.domain import Domain
from cemrs_core.model.entries import parse_entry, value_of
from cemrs_core.model.explanation import Claim, Explanation
from cemrs_core.model.questions import Instead, Why, WhyNot
from cemrs_core.model.solution import Leg, Solution

REL, ABS = 1e-6, 1e-9
SECONDS = {"makespan", "task_time", "start", "robot_makespan", "travel", "work", "waiting",
           "makespan_difference", "task_time_difference"}
FRACTIONS = {"makespan_change", "task_time_change", "robot_makespan_change", "factor_change"}
SETTING = re.compile(r"\b[A-Za-z_][A-Za-z0-9_]*=[^\s,;)]+")
NUMBER = re.compile(r"(?<![A-Za-z0-9_])\d+(?:[.,]\d+)?(?:e[+-]?\d+)?")


class _Unknown(Exception):
    """A claim that cannot be recomputed (no such solution, task, robot or entry)."""


def verify(domain: Domain, system: Solution, explanation: Explanation,
           threshold: float | None = None) -> list[str]:
    """Every mismatch between the explanation's claims, D, S, S' and its text; [] when it verifies."""
    out: list[str] = []
    derive = _Derive(domain, system, explanation, threshold)
    for c in explanation.claims:
        try:
            actual = derive.value(c)
        except (_Unknown, CemrsError, KeyError, IndexError, ValueError) as exc:
            out.append(f"{describe(c)}: cannot be re-derived ({exc})")
            continue
        if actual is not None and not math.isclose(c.value, actual, rel_tol=REL, abs_tol=ABS):
            out.append(f"{describe(c)}: stated {c.value:.9g}, D, S and S' give {actual:.9g}")
    out += text_mismatches(domain, explanation.text, explanation.claims)
    return out


def describe(c: Claim) -> str:
    where = f" of {c.subject}" if c.subject else ""
    return f"claim {c.quantity}{where}" + (f" in {c.of}" if c.of else "")


def formats(c: Claim) -> set[str]:
    """How a template may print this claim's value (see the module's table)."""
    v = abs(c.value)
    if c.quantity in SECONDS:
        return {f"{v / 60:.2f}", f"{v / 60:.1f}"}
    if c.quantity == "distance":
        return {f"{v / 1000:.1f}", f"{v / 1000:.2f}"}
    if c.quantity in FRACTIONS:
        return {f"{v * 100:.0f}"}
    if c.quantity == "threshold":
        return {f"{v * 100:g}", f"{v * 100:.0f}"}
    if c.quantity == "entry":
        return {f"{v:g}", f"{v:.1f}", f"{v * 3.6:.0f}"} if (c.subject or "").endswith(".speed") else {f"{v:g}"}
    if c.quantity == "allocation_changes":
        return {f"{v:.0f}"}
    return {f"{v:g}"}


def text_mismatches(domain: Domain, text: str, claims: Iterable[Claim]) -> list[str]:
    """Each number of the text that no claim states in a known format."""
    allowed = set().union(*(formats(c) for c in claims))
    out = []
    for line, masked in zip(text.splitlines(), _masked(domain, text).splitlines(), strict=True):
        for m in NUMBER.finditer(masked):
            token = m.group(0).replace(",", ".")
            if token not in allowed:
                out.append(f"the text shows {m.group(0)} and no claim states it: {line.strip()!r}")
    return out


def _masked(domain: Domain, text: str) -> str:
    names = {r.name for r in domain.robots} | {t.name for t in domain.tasks} | set(domain.robot_types)
    names |= set(domain.traits) | {t.kind for t in domain.tasks} | {domain.name}
    alternatives = "|".join(re.escape(n) for n in sorted(names, key=len, reverse=True))
    text = re.sub(rf"(?<![A-Za-z0-9_-])(?:{alternatives})(?![A-Za-z0-9_-])", "NAME", text)
    return SETTING.sub("SETTING", text)


class _Derive:
    """The quantities, each computed from D, S and the claim's solution."""

    def __init__(self, domain: Domain, system: Solution, e: Explanation, threshold: float | None) -> None:
        self.d, self.system, self.e, self.threshold = domain, system, e, threshold
        self._carried: dict[str, Solution] = {}  # each solution of details[of], read once
        self.speed = {r.name: domain.robot_types[r.type].speed for r in domain.robots}
        self._measures: dict[str, Callable[[Solution, str | None], float]] = {
            "makespan": lambda s, _: self.makespan(s),
            "task_time": lambda s, t: self.task_time(s, _need(t)),
            "start": lambda s, t: s.tasks[_need(t)].start,
            "robot_makespan": lambda s, r: self.robot_makespan(s, _need(r)),
            "travel": lambda s, r: sum(leg.length / self.speed[_need(r)] for leg in self._legs(s, r)),
            "work": lambda s, r: sum(self.task_time(s, t) for t in self._route(s, r)),
            "waiting": lambda s, r: self.waiting(s, _need(r)),
            "distance": lambda s, r: sum(leg.length for leg in self._legs(s, r)),
        }

    def value(self, c: Claim) -> float | None:
        q = c.quantity
        if q in self._measures:
            return self._measures[q](self.solution(c.of), c.subject)
        if q.endswith("_change") and q != "factor_change":
            measure = self._measures[q.removesuffix("_change")]
            if c.of == "system":
                raise _Unknown("a change is from S to another solution")
            return _relative(measure(self.system, c.subject), measure(self.solution(c.of), c.subject))
        if q == "makespan_difference":
            return self.makespan(self.solution(c.of)) - self.makespan(self.system)
        if q == "task_time_difference":
            other = self.solution(c.of)
            return sum(self.task_time(other, t) - self.task_time(self.system, t) for t in _need(c.subject).split("+"))
        if q == "entry":
            return value_of(self.d, parse_entry(_need(c.subject), self.d))
        if q == "coordinate":
            return self.coordinate(_need(c.subject))
        if q == "provided":
            task, _, trait = _need(c.subject).rpartition(".")
            u = self.d.trait_index[trait]
            return float(sum(self.d.Q[self.d.robot_index[r], u] for r in self.coalitions(c.of)[task]))
        if q == "allocation_changes":
            asked, got = self.foil_allocation(), self.solution(c.of).allocation
            return float(sum(len(set(asked[t]) ^ set(got.get(t, []))) for t in asked))
        if q == "threshold":
            return self.threshold  # None: Z was not given, nothing to compare with
        if q == "cause":
            return self.cause(c)
        return self.factor(c)

    # --- solutions and allocations ------------------------------------------------
    def solution(self, of: str | None) -> Solution:
        if of == "system":
            return self.system
        if of == "foil":
            if self.e.foil_solution is None:
                raise _Unknown("the explanation has no S'")
            return self.e.foil_solution
        if not of:
            raise _Unknown(f"the explanation carries no solution '{of}'")
        if of not in self._carried:
            carried = self.e.carried(of)
            if carried is None or carried.solution is None:
                raise _Unknown(f"the explanation carries no solution '{of}'")
            self._carried[of] = carried.solution
        return self._carried[of]

    def foil_allocation(self) -> dict[str, list[str]]:
        """A': the questions applied to A in order (orders do not change it)."""
        a = {t: list(c) for t, c in self.system.allocation.items()}
        for q in self.e.foil:
            if isinstance(q, WhyNot) and q.robot not in a[q.task]:
                a[q.task].append(q.robot)
            elif isinstance(q, Why):
                a[q.task] = [r for r in a[q.task] if r != q.robot]
            elif isinstance(q, Instead):
                a[q.task] = [r for r in a[q.task] if r != q.replaced]
                a[q.task] += [] if q.by in a[q.task] else [q.by]
        return a

    def coalitions(self, of: str | None) -> dict[str, list[str]]:
        return self.foil_allocation() if of == "foil" else self.solution(of).allocation

    # --- the timing semantics, from D ----------------------------------------------
    def task_time(self, s: Solution, task: str) -> float:
        plan, team = s.tasks[task], s.allocation[task]
        own = plan.length / min(self.speed[r] for r in team) if plan.length else 0.0
        return self.d.task(task).duration + own

    def makespan(self, s: Solution) -> float:
        return max((s.tasks[t].start + self.task_time(s, t) for t in s.tasks), default=0.0)

    def robot_makespan(self, s: Solution, robot: str) -> float:
        route = self._route(s, robot)
        return s.tasks[route[-1]].start + self.task_time(s, route[-1]) if route else 0.0

    def waiting(self, s: Solution, robot: str) -> float:
        """Time between arriving at each task and starting it, summed over the route."""
        free, total = 0.0, 0.0
        for leg, task in zip(self._legs(s, robot), self._route(s, robot), strict=True):
            start = s.tasks[task].start
            total += max(0.0, start - (free + leg.length / self.speed[robot]))
            free = start + self.task_time(s, task)
        return total

    def _route(self, s: Solution, robot: str | None) -> list[str]:
        plan = s.robots.get(_need(robot))
        if _need(robot) not in self.speed:
            raise _Unknown(f"no robot '{robot}'")
        return list(plan.route) if plan else []

    def _legs(self, s: Solution, robot: str | None) -> list[Leg]:
        plan = s.robots.get(_need(robot))
        if _need(robot) not in self.speed:
            raise _Unknown(f"no robot '{robot}'")
        return list(plan.legs) if plan else []

    # --- values of D and of the explanation ----------------------------------------
    def coordinate(self, path: str) -> float:
        parts = path.split(".")
        if len(parts) != 4 or parts[3] not in ("x", "y"):
            raise _Unknown(f"'{path}' is not robots.R.start.x|y or tasks.T.origin|destination.x|y")
        kind, name, point, axis = parts
        if kind == "robots" and point == "start":
            xy = self.d.robot(name).start
        elif kind == "tasks" and point == "origin":
            xy = self.d.task(name).origin
        elif kind == "tasks" and point == "destination" and self.d.task(name).destination is not None:
            xy = self.d.task(name).end
        else:
            raise _Unknown(f"D has no point '{path}'")
        return float(xy[0] if axis == "x" else xy[1])

    def factor(self, c: Claim) -> float:
        kind, _, subject = _need(c.subject).partition("/")
        for f in self.e.factors:
            if f.kind == kind and (f.subject or "") == subject:
                raw = f.change if c.quantity == "factor_change" else f.system if c.of == "system" else f.foil
                if isinstance(raw, int | float):
                    return float(raw)
                raise _Unknown(f"factor {kind} of {subject} has no number there")
        raise _Unknown(f"the explanation lists no factor {kind} of {subject}")


    def cause(self, c: Claim) -> float:
        kind, _, key = _need(c.subject).partition(".")
        values = [getattr(x, key) for x in self.e.causes if x.kind == kind and hasattr(x, key)]
        numbers = [float(v) for v in values if isinstance(v, int | float)]
        if not numbers:
            raise _Unknown(f"the explanation lists no {kind} cause with a number {key}")
        return min(numbers, key=lambda v: abs(v - c.value))  # the one it states, if any


def _need(name: str | None) -> str:
    if not name:
        raise _Unknown("the claim names no subject")
    return name


def _relative(system: float, foil: float) -> float:
    if system == 0:
        if foil == 0:
            return 0.0
        raise _Unknown("an infinite change is stated in words, not as a number")
    return (foil - system) / system
