"""Checks for plugin authors: does a plugin keep the contract (docs/reference/problem.md)?

The contract suites run in one line from a plugin's pytest tests, each returning a test
class (``cemrs_core.testing.planners``, ``cemrs_core.testing.explainers``)::

    from cemrs_core.testing import explainer_contract, planner_contract, template_pack_contract
    TestGreedyContract = planner_contract("greedy")   # an installed name, or a factory seed -> Planner
    TestTerseContract = explainer_contract("terse")
    TestFrenchContract = template_pack_contract("fr")

The functions below them: ``check_solution(domain, solution)`` recomputes a solution from
the domain, its allocation and its routes alone and lists every way it breaks the timing
semantics (coverage, precedence, routes, legs, paths, times). ``check_planner(planner,
domain)`` plans, checks the solution, then completes the solution's own allocation and
checks that too. Both return a list of problems (empty when all is well);
``assert_planner`` raises them::

    from cemrs_core.testing import assert_planner
    assert_planner(MyPlanner(), load_scenario("sar-1"))
"""

from __future__ import annotations

from cemrs_core.model.check import check_solution
from cemrs_core.model.domain import Domain
from cemrs_core.plugin.protocols import Planner
from cemrs_core.testing.explainers import explainer_contract, template_pack_contract
from cemrs_core.testing.planners import planner_contract

__all__ = [
    "assert_planner", "check_planner", "check_solution", "explainer_contract", "planner_contract",
    "template_pack_contract",
]


def check_planner(planner: Planner, domain: Domain) -> list[str]:
    """Plan ``domain``, check S, then complete S's allocation and check S' as well."""
    system = planner.plan(domain)
    out = [f"plan: {p}" for p in check_solution(domain, system)]
    if "plan_seconds" not in system.stats:
        out.append("plan: stats carry no plan_seconds")
    if system.feasible:
        again = planner.complete(domain, system.alloc(domain))
        out += [f"complete(S's allocation): {p}" for p in check_solution(domain, again)]
        if not again.feasible:
            out.append("complete(S's allocation): infeasible although S is feasible")
    return out


def assert_planner(planner: Planner, domain: Domain) -> None:
    """``check_planner``, raising AssertionError with every problem found."""
    problems = check_planner(planner, domain)
    if problems:
        raise AssertionError("planner breaks the contract:\n  " + "\n  ".join(problems))
