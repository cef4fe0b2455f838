"""The explanation pipeline: plan S, then hand S and the foil to the chosen explainer.

Every call into a plugin goes through ``guard`` so an exception inside a plugin reaches
the user as one line naming the plugin (the CLI shows the traceback with ``--debug``).
With ``CEMRS_VERIFY`` set (``1`` for every explainer, or a comma-separated list of
explainer names) every explanation is verified (``cemrs_core.verify``) and one that does
not verify is a ``PluginError``: the test suite runs this way for the built-in explainers.
"""

from __future__ import annotations

import os
import time
from collections.abc import Sequence

from cemrs_core.causes import describe_cause
from cemrs_core.domain import Domain
from cemrs_core.errors import CemrsError, FoilError, PluginError
from cemrs_core.explanation import Explanation
from cemrs_core.limits import MAX_QUESTIONS
from cemrs_core.plugin.boundary import CheckedPlanner, guard
from cemrs_core.plugin.protocols import ExplainContext, Explainer, Planner, Question
from cemrs_core.solution import Solution
from cemrs_core.verify import verify


def plan(domain: Domain, planner: Planner, planner_name: str, check: bool = True) -> Solution:
    """S for D, guarded and checked (see ``CheckedPlanner``)."""
    checked = planner if isinstance(planner, CheckedPlanner) else CheckedPlanner(planner, planner_name, check)
    return checked.plan(domain)


def check_size(questions: Sequence[object]) -> None:
    """A foil of more than ``MAX_QUESTIONS`` questions is refused before any work (checking
    their orders grows with their square); the CLI asks before it plans S."""
    if len(questions) > MAX_QUESTIONS:
        raise FoilError(f"a foil of {len(questions)} questions; at most {MAX_QUESTIONS} are answered together")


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
    if not system.feasible:
        why = "; ".join(describe_cause(r) for r in system.causes) or "the planner named no cause"
        raise CemrsError(f"the system's solution is infeasible ({why}), so there is no plan to contrast a foil with")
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
