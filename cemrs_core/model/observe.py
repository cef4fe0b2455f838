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
    """The entry's path, as ``parse_entry`` reads it; a path naming no entry of D is an error."""
    value: float
    """The new value (a speed in m/s, a trait amount, a requirement); one D's rules refuse is
    not made, and the trial logs it as refused."""


@dataclass(frozen=True)
class Consult:
    """Ask ``cemrs diagnose`` about these questions (with an infeasible S, about D itself)
    instead of asking the explainer; it costs a foil, as a question does."""

    questions: tuple[Question, ...] = ()
    """The foil to diagnose (empty: why S is infeasible). The answer is an ``Answer`` whose
    ``explainer`` is ``diagnose`` and whose ``revealed`` entries are the values it names."""


@dataclass(frozen=True)
class Sight:
    """The problem as an operator sees it: names and structure, and S."""

    robots: dict[str, str]
    """Each robot's name and its type's, in domain order."""
    tasks: tuple[str, ...]
    """The task names, in domain order."""
    traits: tuple[str, ...]
    """The trait names, the order of every vector."""
    precedence: tuple[tuple[str, str], ...]
    """The task network: (first, second) pairs, first finishing before second starts."""
    system: Solution
    """S, the system's plan for D: allocation, schedule, routes, and causes when infeasible."""
    revealed: tuple[Revealed, ...] = ()
    """The entries of D the causes of an infeasible S show (``cemrs plan`` prints them), each
    with the value D holds."""

    @classmethod
    def of(cls, domain: Domain, system: Solution) -> Sight:
        """What an operator sees of D and its plan S (the trial makes one after every replan)."""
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
    """Who answered: the explainer's name, ``diagnose`` for a ``Consult``, or ``plan`` when S is
    infeasible (nothing to contrast: the answer is S's causes)."""
    questions: tuple[Question, ...]
    """The foil answered."""
    text: str
    """The answer as the operator reads it (empty for ``plan``)."""
    feasible: bool
    """Whether S' exists (for a diagnosis: whether it found a change)."""
    foil_solution: Solution | None
    """S', or None when infeasible."""
    causes: tuple[CauseType, ...]
    """Why S' (or S, for ``plan``) cannot exist."""
    revealed: tuple[Revealed, ...] = field(default=())
    """The entries of D the text shows, each with the value D holds: the only values of D an
    operator learns."""
    critical: int = 0
    """How many critical factors the answer rests on."""

    @classmethod
    def of(cls, e: Explanation) -> Answer:
        """An explanation as the operator reads it."""
        return cls(e.explainer, tuple(e.foil), e.text, e.feasible, e.foil_solution, tuple(e.causes),
                   tuple(e.revealed), len(e.critical))
