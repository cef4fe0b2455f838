"""What a plugin's objects must do. Structural (``typing.Protocol``): no base class needed."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, Protocol, runtime_checkable

if TYPE_CHECKING:  # annotations only: the protocols load no model
    from cemrs_core.model.domain import Domain
    from cemrs_core.model.explanation import Explanation, Factor
    from cemrs_core.model.observe import Answer, Consult, Repair, Sight
    from cemrs_core.model.questions import Question
    from cemrs_core.model.solution import Allocation, Solution


@runtime_checkable
class Planner(Protocol):
    """Solves a domain, and completes a given allocation into a solution.

    Both return a ``Solution``; an infeasible one carries its causes instead of raising.
    ``stats`` on the returned solution reports the work done (``plan_seconds`` at least).
    """

    def plan(self, domain: Domain) -> Solution:
        """The system solution S for D."""
        ...

    def complete(
        self,
        domain: Domain,
        allocation: Allocation,
        orders: Sequence[tuple[str, str]] | None = None,
    ) -> Solution:
        """S' for A' exactly as given: its best schedule and motion plans, or why none.

        ``orders`` holds (first, second) pairs: ``first`` must finish before ``second``
        starts, in addition to the task network.
        """
        ...


@runtime_checkable
class Comparator(Protocol):
    """Lists the factors F in which the system solution S and a foil solution S' differ."""

    def compare(self, domain: Domain, system: Solution, foil_solution: Solution) -> list[Factor]:
        """Every factor in which the two (feasible) solutions differ, none marked critical."""
        ...


@runtime_checkable
class Filter(Protocol):
    """Marks the critical factors F_C, given the threshold Z."""

    def select(self, factors: Sequence[Factor], threshold: float) -> list[Factor]:
        """The same factors, each with ``critical`` set."""
        ...


@runtime_checkable
class Renderer(Protocol):
    """Words an explanation with the templates of one template pack (``name``)."""

    name: str

    def render(self, template: str, **values: Any) -> str:
        """Render one template of the pack with structured values."""
        ...


@dataclass(frozen=True)
class ExplainContext:
    """What an explainer works with: the chosen planner and the chosen components."""

    planner: Planner
    planner_name: str
    comparator: Comparator
    filter: Filter
    renderer: Renderer
    threshold: float


@runtime_checkable
class Explainer(Protocol):
    """Answers a foil (the questions asked together) about S with an ``Explanation``."""

    def explain(
        self,
        domain: Domain,
        system: Solution,
        questions: Sequence[Question],
        context: ExplainContext,
    ) -> Explanation:
        """Answer the foil (its questions, in the order asked) about S."""
        ...


@runtime_checkable
class Operator(Protocol):
    """A simulated operator: knows D*, sees only what ``Sight`` and ``Answer`` show.

    The study harness calls ``begin`` once, then ``ask`` and ``read`` in turn until
    ``ask`` returns None or the foil budget is spent (repairing D and replanning S after
    every ``read``), then ``verdict``.
    """

    def begin(self, truth: Domain, sight: Sight, planner: Planner) -> bool:
        """Start a scenario; return whether S looks right before any explanation (IDP)."""
        ...

    def ask(self, sight: Sight) -> Sequence[Question] | Consult | None:
        """The next foil for the current S, a ``Consult`` to ask for a diagnosis instead,
        or None to stop asking."""
        ...

    def read(self, sight: Sight, answer: Answer) -> Sequence[Repair]:
        """The repairs to make after reading an answer, one entry each (may be none)."""
        ...

    def verdict(self, sight: Sight) -> bool:
        """At the end: whether it believes D is now right (IDA)."""
        ...
