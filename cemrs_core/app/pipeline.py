"""The pipeline: plan S, then hand S and the foil to the chosen explainer.

Every call into a plugin goes through ``guard`` so an exception inside a plugin reaches
the user as one line naming the plugin (the CLI shows the traceback with ``--debug``).
With ``CEMRS_VERIFY`` set (``1`` for every explainer, or a comma-separated list of
explainer names) every explanation is verified (``cemrs_core.app.verify``) and one that does
not verify is a ``PluginError``: the test suite runs this way for the built-in explainers.
"""

from __future__ import annotations

import os
import time
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

from cemrs_core.app.verify import verify
from cemrs_core.base.errors import CemrsError, FoilError, PluginError
from cemrs_core.base.limits import MAX_QUESTIONS
from cemrs_core.model.causes import describe_cause
from cemrs_core.model.domain import Domain
from cemrs_core.model.explanation import Explanation
from cemrs_core.model.questions import Question
from cemrs_core.model.solution import Solution
from cemrs_core.plugin.boundary import CheckedPlanner, guard
from cemrs_core.plugin.protocols import ExplainContext, Explainer


@dataclass
class Pipeline:
    """The plugins one command works with: plan S with the planner, then answer a foil about S
    with the explainer.

    ``Plugins.pipeline(...)`` builds it. Its planner is a ``CheckedPlanner``: every call to
    ``plan`` or ``complete`` runs inside the planner's error boundary (so a planner that fails
    inside an explainer is named as the planner), must return a ``Solution``, and the solution
    is checked against the timing semantics (``cemrs_core.model.check``) unless ``check`` is
    off (``--no-check``)."""

    planner: CheckedPlanner
    explainer: Explainer | None
    explainer_name: str
    context: ExplainContext | None
    stats: dict[str, Any] = field(default_factory=dict)

    @property
    def planner_name(self) -> str:
        return self.planner.name

    def plan(self, domain: Domain) -> Solution:
        return self.planner.plan(domain)

    def explain(self, domain: Domain, system: Solution, questions: Sequence[Question]) -> Explanation:
        """Answer the foil; ``stats.explain_seconds`` covers the foil alone, not S."""
        if self.explainer is None or self.context is None:
            raise PluginError("this pipeline was built without an explainer")
        return explain(domain, system, questions, self.explainer, self.explainer_name, self.context)


def check_size(questions: Sequence[object]) -> None:
    """A foil of more than ``MAX_QUESTIONS`` questions is refused before any work (checking
    their orders grows with their square); the CLI asks before it plans S."""
    if len(questions) > MAX_QUESTIONS:
        raise FoilError(f"a foil of {len(questions)} questions; at most {MAX_QUESTIONS} are answered together")


def require_feasible(system: Solution) -> None:
    """An infeasible S leaves no plan to contrast a foil with: a CemrsError saying why."""
    if not system.feasible:
        why = "; ".join(describe_cause(r) for r in system.causes) or "the planner named no cause"
        raise CemrsError(f"the system's solution is infeasible ({why}), so there is no plan to contrast a foil with")


def explain(
    domain: Domain,
    system: Solution,
    questions: Sequence[Question],
    explainer: Explainer,
    explainer_name: str,
    context: ExplainContext,
) -> Explanation:
    """Answer the foil; ``stats.explain_seconds`` covers the foil alone, not S."""
    check_size(questions)
    require_feasible(system)
    start = time.perf_counter()
    with guard("explainer", explainer_name):
        result = explainer.explain(domain, system, questions, context)
    if not isinstance(result, Explanation):
        raise PluginError(f"explainer '{explainer_name}' returned {type(result).__name__}, not an Explanation")
    result.stats["explain_seconds"] = time.perf_counter() - start
    result.stats.setdefault("plan_seconds", system.stats.get("plan_seconds", 0.0))
    if verify_requested(explainer_name):
        mismatches = verify(domain, system, result, context.threshold)
        if mismatches:
            raise PluginError(f"explainer '{explainer_name}' states what D, S and S' do not give "
                              f"({len(mismatches)} mismatches; CEMRS_VERIFY is set): {mismatches[0]}")
    return result


def verify_requested(explainer_name: str) -> bool:
    """Whether ``CEMRS_VERIFY`` asks for this explainer's answers to be verified."""
    value = os.environ.get("CEMRS_VERIFY", "").strip()
    if value.lower() in ("", "0", "false", "no"):
        return False
    if value.lower() in ("1", "all", "true", "yes"):
        return True
    return explainer_name in {n.strip() for n in value.split(",")}
