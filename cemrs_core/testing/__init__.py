"""Checks for plugin authors: does a plugin keep the contract (docs/reference/problem.md)?

The contract suites run in one line from a plugin's pytest tests, each returning a test
class (``cemrs_core.testing.planners``, ``cemrs_core.testing.explainers``,
``cemrs_core.testing.operators``, ``cemrs_core.testing.components``)::

    from cemrs_core.testing import comparator_contract, explainer_contract, filter_contract, operator_contract
    from cemrs_core.testing import planner_contract, template_pack_contract
    TestGreedyContract = planner_contract("greedy")   # an installed name, or a factory seed -> Planner
    TestTerseContract = explainer_contract("terse")
    TestFrenchContract = template_pack_contract("fr")
    TestCuriousContract = operator_contract("curious")
    TestTravelContract = comparator_contract("travel")
    TestMinuteContract = filter_contract("minute")

The functions below them: ``check_solution(domain, solution)`` recomputes a solution from
the domain, its allocation and its routes alone and lists every way it breaks the timing
semantics (coverage, precedence, routes, legs, paths, times). ``check_planner(planner,
domain)`` plans, checks the solution, then completes the solution's own allocation (alone,
and with S's robot orders), checks that too, and that neither is shorter than S. Both
return a list of problems (empty when all is well); ``assert_planner`` raises them::

    from cemrs_core.testing import assert_planner
    assert_planner(MyPlanner(), load_scenario("sar-1"))
"""

from __future__ import annotations

from cemrs_core.model.check import check_solution
from cemrs_core.model.domain import Domain
from cemrs_core.plugin.protocols import Planner
from cemrs_core.testing.components import comparator_contract, filter_contract
from cemrs_core.testing.explainers import explainer_contract, template_pack_contract
from cemrs_core.testing.operators import operator_contract
from cemrs_core.testing.planners import honours_question, planner_contract, robot_orders, self_consistency

__all__ = [
    "assert_planner", "check_planner", "check_solution", "comparator_contract", "explainer_contract",
    "filter_contract", "honours_question", "operator_contract", "planner_contract", "robot_orders",
    "self_consistency", "template_pack_contract",
]


def check_planner(planner: Planner, domain: Domain) -> list[str]:
    """Plan ``domain``, check S, then complete S's allocation and check S' as well; completing
    S's own allocation (alone, and with S's robot orders) must not come out shorter than S."""
    system = planner.plan(domain)
    out = [f"plan: {p}" for p in check_solution(domain, system)]
    if "plan_seconds" not in system.stats:
        out.append("plan: stats carry no plan_seconds")
    if system.feasible:
        again = planner.complete(domain, system.alloc(domain))
        out += [f"complete(S's allocation): {p}" for p in check_solution(domain, again)]
        out += self_consistency("", domain, system, planner.complete)
    return out


def assert_planner(planner: Planner, domain: Domain) -> None:
    """``check_planner``, raising AssertionError with every problem found."""
    problems = check_planner(planner, domain)
    if problems:
        raise AssertionError("planner breaks the contract:\n  " + "\n  ".join(problems))
