"""What a simulated operator may see: the plan and the answers, never D's values.

An operator knows the true domain D* (it plays a person who knows the scene) and sees,
of the problem description D it is checking, only

- its structure: robot names and types, task names, trait names, the task network
  (a ``Sight``; the values of speeds, traits and requirements are not in it);
- the system solution S for D: allocation, schedule, routes and, when S is infeasible,
  its causes and what they reveal;
- each answer of the explainer: the questions, the text, S' and its causes, and the
  entries of D the text reveals (``Answer.revealed``).

It changes D only through ``Repair``s, one entry at a time, as the paper's study did.
Instead of a foil it may ask for a diagnosis (``Consult``): the changes of D under which its
foil would win (``cemrs diagnose``); the values the diagnosis names are then what it sees.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from cemrs_core.model.causes import CauseType
from cemrs_core.model.domain import Domain
from cemrs_core.model.explanation import Explanation, Revealed, revealed_by_causes
from cemrs_core.model.questions import Question
from cemrs_core.model.solution import Solution


@dataclass(frozen=True)
class Repair:
    """Set one entry of D (``robot_types.ambulance.speed``) to ``value``."""

    entry: str
    value: float


@dataclass(frozen=True)
class Consult:
    """Ask ``cemrs diagnose`` about these questions (with an infeasible S, about D itself)
    instead of asking the explainer; it costs a foil, as a question does."""

    questions: tuple[Question, ...] = ()


@dataclass(frozen=True)
class Sight:
    """The problem as an operator sees it: names and structure, and S."""

    robots: dict[str, str]  # robot -> its type
    tasks: tuple[str, ...]
    traits: tuple[str, ...]
    precedence: tuple[tuple[str, str], ...]
    system: Solution
    revealed: tuple[Revealed, ...] = ()  # what the causes of an infeasible S show

    @classmethod
    def of(cls, domain: Domain, system: Solution) -> Sight:
        return cls(
            robots={r.name: r.type for r in domain.robots},
            tasks=tuple(t.name for t in domain.tasks),
            traits=tuple(domain.traits),
            precedence=tuple(domain.precedence),
            system=system,
            revealed=tuple(revealed_by_causes(domain, system.causes)),
        )


@dataclass(frozen=True)
class Answer:
    """One explanation as an operator reads it."""

    explainer: str
    questions: tuple[Question, ...]
    text: str
    feasible: bool
    foil_solution: Solution | None
    causes: tuple[CauseType, ...]
    revealed: tuple[Revealed, ...] = field(default=())
    critical: int = 0  # how many critical factors the answer rests on

    @classmethod
    def of(cls, e: Explanation) -> Answer:
        return cls(e.explainer, tuple(e.foil), e.text, e.feasible, e.foil_solution, tuple(e.causes),
                   tuple(e.revealed), len(e.critical))
