"""The explanation pipeline: plan S, then hand S and the foil to the chosen explainer.

Every call into a plugin goes through ``guard`` so an exception inside a plugin reaches
the user as one line naming the plugin (the CLI shows the traceback with ``--debug``).
"""

from __future__ import annotations

import time
from collections.abc import Iterator, Sequence
from contextlib import contextmanager

from cemrs_core.domain import Domain
from cemrs_core.errors import CemrsError, PluginError
from cemrs_core.explanation import Explanation
from cemrs_core.protocols import ExplainContext, Explainer, Planner, Question
from cemrs_core.solution import Solution, describe_reason


@contextmanager
def guard(kind: str, name: str) -> Iterator[None]:
    """Re-raise anything but a CemrsError as ``PluginError("planner 'x' failed: ...")``."""
    try:
        yield
    except CemrsError:
        raise
    except (KeyboardInterrupt, SystemExit):
        raise
    except Exception as exc:  # the plugin boundary: any failure becomes one clear line
        raise PluginError(f"{kind} '{name}' failed: {type(exc).__name__}: {exc}") from exc


def plan(domain: Domain, planner: Planner, planner_name: str) -> Solution:
    start = time.perf_counter()
    with guard("planner", planner_name):
        solution = planner.plan(domain)
    if not isinstance(solution, Solution):
        raise PluginError(f"planner '{planner_name}' returned {type(solution).__name__}, not a Solution")
    solution.stats.setdefault("plan_seconds", time.perf_counter() - start)
    return solution


def explain(
    domain: Domain,
    system: Solution,
    foils: Sequence[Question],
    explainer: Explainer,
    explainer_name: str,
    context: ExplainContext,
) -> Explanation:
    """Answer the foil; ``stats.explain_seconds`` covers the foil alone, not S."""
    if not system.feasible:
        why = "; ".join(describe_reason(r) for r in system.infeasibility) or "no reason given by the planner"
        raise CemrsError(f"the system's solution is infeasible ({why}), so there is no plan to contrast a foil with")
    start = time.perf_counter()
    with guard("explainer", explainer_name):
        result = explainer.explain(domain, system, foils, context)
    if not isinstance(result, Explanation):
        raise PluginError(f"explainer '{explainer_name}' returned {type(result).__name__}, not an Explanation")
    result.stats["explain_seconds"] = time.perf_counter() - start
    result.stats.setdefault("plan_seconds", system.stats.get("plan_seconds", 0.0))
    return result
