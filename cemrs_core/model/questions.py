"""Foil questions, how they are read from text, and how they turn A into A'."""

from __future__ import annotations

import difflib
import re
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Annotated, Literal

from pydantic import BaseModel, ConfigDict, Field

from cemrs_core.base.errors import FoilError
from cemrs_core.model.domain import Domain
from cemrs_core.model.solution import Allocation


class _Q(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class WhyNot(_Q):
    """"Why is robot r not assigned to task t?": adds r to C_t."""

    kind: Literal["why_not"] = "why_not"
    robot: str
    task: str

    def question(self) -> str:
        return f"Why is {self.robot} not assigned to {self.task}?"


class Why(_Q):
    """"Why is robot r assigned to task t?": removes r from C_t."""

    kind: Literal["why"] = "why"
    robot: str
    task: str

    def question(self) -> str:
        return f"Why is {self.robot} assigned to {self.task}?"


class Instead(_Q):
    """"Why does r2 do t instead of r1?" (r1 does t in S): replaces r1 by r2 in C_t."""

    kind: Literal["instead"] = "instead"
    task: str
    replaced: str
    by: str

    def question(self) -> str:
        return f"Why does {self.by} not do {self.task} instead of {self.replaced}?"


class Order(_Q):
    """"Why is a before b?": asks for ``first`` (b) to finish before ``second`` (a) starts."""

    kind: Literal["order"] = "order"
    first: str
    second: str

    def question(self) -> str:
        return f"Why is {self.second} before {self.first}?"


# One question of a foil; the discriminator lets a model field hold any of them.
Question = Annotated[WhyNot | Why | Instead | Order, Field(discriminator="kind")]

_NAME = r"([A-Za-z][A-Za-z0-9_-]*)"
_FORMS: list[tuple[re.Pattern[str], str]] = [
    (re.compile(rf"^{_NAME}\s*-/->\s*{_NAME}$"), "why"),
    (re.compile(rf"^{_NAME}\s*->\s*{_NAME}$"), "why_not"),
    (re.compile(rf"^{_NAME}\s*:\s*{_NAME}\s*=>\s*{_NAME}$"), "instead"),
    (re.compile(rf"^{_NAME}\s*<\s*{_NAME}$"), "order"),
    (re.compile(rf"^why\s+is\s+{_NAME}\s+not\s+assigned\s+to\s+{_NAME}$", re.I), "why_not"),
    (re.compile(rf"^why\s+is\s+{_NAME}\s+assigned\s+to\s+{_NAME}$", re.I), "why"),
    (re.compile(rf"^why\s+does\s+{_NAME}\s+do\s+{_NAME}\s+instead\s+of\s+{_NAME}$", re.I), "instead_q"),
    (re.compile(rf"^why\s+is\s+{_NAME}\s+before\s+{_NAME}$", re.I), "order"),
]

FORMS_HELP = (
    "'r -> t', 'r -/-> t', 't: r1 => r2', 'a < b', or 'why is r not assigned to t', "
    "'why is r assigned to t', 'why does r2 do t instead of r1', 'why is a before b'"
)


def _resolve(name: str, valid: Sequence[str], what: str, text: str) -> str:
    by_lower = {v.lower(): v for v in valid}
    if name.lower() in by_lower:
        return by_lower[name.lower()]
    close = difflib.get_close_matches(name.lower(), list(by_lower), n=1)
    hint = f" (did you mean '{by_lower[close[0]]}'?)" if close else ""
    raise FoilError(f"foil '{text}': unknown {what} '{name}'{hint}; {what}s: {', '.join(valid)}")


def parse_question(text: str, domain: Domain) -> Question:
    """Read one foil in the short or the question form (case-insensitive names)."""
    raw = text.strip().rstrip("?").strip()
    robots = [r.name for r in domain.robots]
    tasks = [t.name for t in domain.tasks]
    for pattern, kind in _FORMS:
        m = pattern.match(raw)
        if not m:
            continue
        g = m.groups()
        if kind == "why_not":
            return WhyNot(robot=_resolve(g[0], robots, "robot", text), task=_resolve(g[1], tasks, "task", text))
        if kind == "why":
            return Why(robot=_resolve(g[0], robots, "robot", text), task=_resolve(g[1], tasks, "task", text))
        if kind == "instead":
            return Instead(
                task=_resolve(g[0], tasks, "task", text),
                replaced=_resolve(g[1], robots, "robot", text),
                by=_resolve(g[2], robots, "robot", text),
            )
        if kind == "instead_q":  # why does r2 do t instead of r1
            return Instead(
                task=_resolve(g[1], tasks, "task", text),
                replaced=_resolve(g[2], robots, "robot", text),
                by=_resolve(g[0], robots, "robot", text),
            )
        a, b = _resolve(g[0], tasks, "task", text), _resolve(g[1], tasks, "task", text)
        if a == b:
            raise FoilError(f"foil '{text}': a task cannot come before itself")
        return Order(first=b, second=a)  # "why is a before b" / "a < b" ask for b first
    raise FoilError(f"cannot read foil '{text}'; use one of {FORMS_HELP}")


@dataclass
class FoilApplication:
    """A' and the orderings a foil asks for, with what was already so in S."""

    original: Allocation
    allocation: Allocation
    orders: list[tuple[str, str]] = field(default_factory=list)  # (first, second)
    already: list[str] = field(default_factory=list)  # why each of ``unchanged`` asks nothing new
    unchanged: list[Question] = field(default_factory=list)

    @property
    def changes_nothing(self) -> bool:
        return self.allocation == self.original and not self.orders


def apply_foil(
    domain: Domain,
    allocation: Allocation,
    questions: Sequence[Question],
    task_order: Sequence[tuple[str, str]] = (),
) -> FoilApplication:
    """Apply the questions in order to A, exactly as asked.

    ``task_order`` holds (a, b) pairs where a finishes before b starts in S; an order
    question already true there asks nothing new. A question naming an unknown robot or
    task, an order of a task before itself, or one whose premise is false ("instead of
    r1" when r1 does not do t) is a FoilError.
    """
    a = allocation
    orders: list[tuple[str, str]] = []
    already: list[str] = []
    unchanged: list[Question] = []
    before_in_s = set(task_order)
    _check_contradictions(questions)

    def nothing_new(q: Question, why: str) -> None:
        already.append(why)
        unchanged.append(q)

    for q in questions:
        _check_names(domain, q)
        if isinstance(q, WhyNot):
            if q.robot in a.coalition(q.task):
                nothing_new(q, f"{q.robot} is already assigned to {q.task}")
            else:
                a = a.with_robot(q.task, q.robot, domain)
        elif isinstance(q, Why):
            if q.robot not in a.coalition(q.task):
                nothing_new(q, f"{q.robot} is not assigned to {q.task}")
            else:
                a = a.without_robot(q.task, q.robot, domain)
        elif isinstance(q, Instead):
            if q.replaced == q.by:
                raise FoilError(f"foil '{q.task}: {q.replaced} => {q.by}' replaces a robot by itself")
            if q.replaced not in a.coalition(q.task):
                raise FoilError(
                    f"foil '{q.task}: {q.replaced} => {q.by}': {q.replaced} is not assigned to "
                    f"{q.task}; its coalition is [{', '.join(a.coalition(q.task))}]"
                )
            if q.by in a.coalition(q.task):
                a = a.without_robot(q.task, q.replaced, domain)
            else:
                a = a.without_robot(q.task, q.replaced, domain).with_robot(q.task, q.by, domain)
        else:
            if q.first == q.second:
                raise FoilError(f"foil {q.question()!r}: a task cannot come before itself")
            if (q.first, q.second) in before_in_s:
                nothing_new(q, f"{q.first} already comes before {q.second}")
            else:
                orders.append((q.first, q.second))
    if a == allocation and not orders and not already and questions:
        # Every question changed A, yet A' is A again: the questions undo each other.
        shown = " and ".join(f"'{short_form(q)}'" for q in questions)
        raise FoilError(f"foils {shown} cancel each other out: together they ask for the system's own plan")
    return FoilApplication(original=allocation, allocation=a, orders=orders, already=already, unchanged=unchanged)


def short_form(q: Question) -> str:
    """A question as typed in the short form: 'r -> t', 'r -/-> t', 't: r1 => r2', 'a < b'."""
    if isinstance(q, WhyNot):
        return f"{q.robot} -> {q.task}"
    if isinstance(q, Why):
        return f"{q.robot} -/-> {q.task}"
    if isinstance(q, Instead):
        return f"{q.task}: {q.replaced} => {q.by}"
    return f"{q.second} < {q.first}"


def _check_contradictions(questions: Sequence[Question]) -> None:
    """Two questions of one foil that want a robot both on and off a task (or both
    orders of two tasks) cannot be asked together: a FoilError naming both."""
    on: dict[tuple[str, str], Question] = {}
    off: dict[tuple[str, str], Question] = {}
    before: dict[tuple[str, str], Order] = {}
    for q in questions:
        if isinstance(q, Order):
            clash: Question | None = before.get((q.second, q.first))
            before[(q.first, q.second)] = q
            if clash is not None:
                raise FoilError(f"foils '{short_form(clash)}' and '{short_form(q)}' contradict each other: "
                                f"{q.first} and {q.second} cannot each come before the other")
            continue
        if isinstance(q, Instead) and q.replaced == q.by:
            continue  # apply_foil says what is wrong with that one
        wants = ([(q.robot, q.task, True)] if isinstance(q, WhyNot) else [(q.robot, q.task, False)]
                 if isinstance(q, Why) else [(q.replaced, q.task, False), (q.by, q.task, True)])
        for robot, task, put_on in wants:
            mine, other = (on, off) if put_on else (off, on)
            clash = other.get((robot, task))
            if clash is not None:
                raise FoilError(f"foils '{short_form(clash)}' and '{short_form(q)}' contradict each other: one puts "
                                f"{robot} on {task}, the other takes it off")
            mine.setdefault((robot, task), q)


def _check_names(domain: Domain, q: Question) -> None:
    """Questions built in code (not parsed) may name what does not exist."""
    if isinstance(q, WhyNot | Why):
        names = [(q.robot, "robot"), (q.task, "task")]
    elif isinstance(q, Instead):
        names = [(q.task, "task"), (q.replaced, "robot"), (q.by, "robot")]
    else:
        names = [(q.first, "task"), (q.second, "task")]
    for name, what in names:
        index = domain.robot_index if what == "robot" else domain.task_index
        if name not in index:
            raise FoilError(f"foil {q.question()!r}: unknown {what} '{name}'; {what}s: {', '.join(index)}")
