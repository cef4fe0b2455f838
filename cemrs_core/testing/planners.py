"""The planner contract suite: one line in a plugin's tests runs every check on a planner.

    from cemrs_core.testing import planner_contract
    TestGreedyContract = planner_contract("greedy")

``planner_contract`` takes an installed planner's name or a factory ``seed -> Planner``
and returns a pytest test class. Its tests call the planner directly (not through the
pipeline's checked wrapper), so a broken contract fails with the planner's own output.
"""

from __future__ import annotations

import json
from collections.abc import Callable, Sequence
from typing import Any

import cemrs_core.testing.picks as picks
from cemrs_core.app.manager import Plugins
from cemrs_core.model import rules
from cemrs_core.model.causes import EmptyCoalition, PrecedenceViolation, TraitDeficit, describe_cause
from cemrs_core.model.check import check_solution
from cemrs_core.model.domain import Domain
from cemrs_core.model.solution import Allocation, Solution
from cemrs_core.plugin.protocols import Planner
from cemrs_core.scenarios.loader import load_scenario

SCENARIOS = tuple(f"sar-{i}" for i in range(1, 7))
PlannerFactory = Callable[[int], Planner]


def _factory(planner: str | PlannerFactory) -> tuple[str, PlannerFactory]:
    if not isinstance(planner, str):
        return getattr(planner, "__name__", "planner"), planner
    return planner, lambda seed: Plugins.load().planner(planner, seed=seed)


def _problems(what: str, domain: Domain, solution: Any, orders: Sequence[tuple[str, str]] = ()) -> list[str]:
    if not isinstance(solution, Solution):
        return [f"{what}: returned {type(solution).__name__}, not a Solution"]
    return [f"{what}: {p}" for p in check_solution(domain, solution, orders)]


def _fail(problems: list[str]) -> None:
    if problems:
        raise AssertionError("the planner breaks the contract:\n  " + "\n  ".join(problems))


def _kinds(solution: Solution) -> str:
    return ", ".join(describe_cause(c) for c in solution.causes) or "no cause"


def planner_contract(planner: str | PlannerFactory, *, seed: int = 0,
                     scenarios: Sequence[str] = SCENARIOS) -> type:
    """A pytest test class checking ``planner`` (a name, or ``seed -> Planner``)."""
    name, make = _factory(planner)
    shared: dict[str, Any] = {}

    def the_planner() -> Planner:
        if "planner" not in shared:
            shared["planner"] = make(seed)
        planner_: Planner = shared["planner"]
        return planner_

    def system(scenario: str) -> tuple[Domain, Solution]:
        """S of one scenario, planned once for the whole class."""
        if scenario not in shared:
            domain = load_scenario(scenario)
            shared[scenario] = (domain, the_planner().plan(domain))
        found: tuple[Domain, Solution] = shared[scenario]
        return found

    def feasible(scenario: str) -> tuple[Domain, Solution]:
        domain, s = system(scenario)
        _fail(_problems(f"{scenario} plan", domain, s))
        if not s.feasible:
            raise AssertionError(f"{scenario}: S is infeasible ({_kinds(s)}); this check needs a feasible S")
        return domain, s

    def complete(domain: Domain, allocation: Allocation, orders: Sequence[tuple[str, str]] = ()) -> Solution:
        return the_planner().complete(domain, allocation, list(orders))

    def infeasible_because(what: str, solution: Solution, kind: type, domain: Domain) -> None:
        _fail(_problems(what, domain, solution))
        if solution.feasible or not any(isinstance(c, kind) for c in solution.causes):
            raise AssertionError(f"{what}: expected an infeasible solution with a {kind.__name__} cause, got "
                                 f"feasible={solution.feasible} ({_kinds(solution)})")

    class PlannerContract:
        __test__ = True

        def test_plans_every_builtin_scenario_within_the_timing_semantics(self) -> None:
            problems: list[str] = []
            for scenario in scenarios:
                domain, s = system(scenario)
                problems += _problems(f"{scenario} plan", domain, s)
                if isinstance(s, Solution) and "plan_seconds" not in s.stats:
                    problems.append(f"{scenario} plan: stats carry no plan_seconds (found {sorted(s.stats)})")
            _fail(problems)

        def test_completes_its_own_allocation(self) -> None:
            problems: list[str] = []
            for scenario in scenarios:
                domain, s = feasible(scenario)
                again = complete(domain, s.alloc(domain))
                problems += _problems(f"{scenario} complete(S's allocation)", domain, again)
                if isinstance(again, Solution) and not again.feasible:
                    problems.append(f"{scenario} complete(S's allocation): infeasible ({_kinds(again)})")
                elif isinstance(again, Solution) and again.alloc(domain) != s.alloc(domain):
                    problems.append(f"{scenario} complete(S's allocation): changed it to {again.allocation}")
            _fail(problems)

        def test_honours_a_valid_asked_order(self) -> None:
            domain, s = feasible(scenarios[0])
            pair = picks.unrelated_pair(domain, s)
            assert pair is not None, f"{scenarios[0]}: no two tasks left unordered by the network and by S"
            foil_solution = complete(domain, s.alloc(domain), [pair])
            _fail(_problems(f"complete with order {list(pair)}", domain, foil_solution, [pair]))
            assert foil_solution.feasible, f"order {list(pair)} is valid but S' is infeasible ({_kinds(foil_solution)})"
            first, second = foil_solution.tasks[pair[0]], foil_solution.tasks[pair[1]]
            assert first.finish <= second.start + 1e-6, (
                f"asked {pair[0]} before {pair[1]}: {pair[0]} finishes at {first.finish}, "
                f"{pair[1]} starts at {second.start}")

        def test_an_order_against_the_task_network_is_a_precedence_violation(self) -> None:
            scenario = next((n for n in scenarios if load_scenario(n).precedence), None)
            assert scenario is not None, "no scenario has a task network to ask against"
            domain, s = feasible(scenario)
            pair = picks.against_network(domain)
            assert pair is not None
            infeasible_because(f"{scenario} order {list(pair)} against the network",
                               complete(domain, s.alloc(domain), [pair]), PrecedenceViolation, domain)

        def test_orders_in_a_cycle_are_a_precedence_violation(self) -> None:
            domain, s = feasible(scenarios[0])
            pair = picks.unrelated_pair(domain, s)
            assert pair is not None
            orders = [pair, (pair[1], pair[0])]
            infeasible_because(f"orders {orders} in a cycle", complete(domain, s.alloc(domain), orders),
                               PrecedenceViolation, domain)

        def test_an_empty_coalition_is_named(self) -> None:
            domain, s = feasible(scenarios[0])
            task = domain.tasks[0].name
            foil_solution = complete(domain, Allocation({**s.allocation, task: []}, domain))
            infeasible_because(f"{task} with no robot", foil_solution, EmptyCoalition, domain)
            assert EmptyCoalition(task=task) in foil_solution.causes, (
                f"no EmptyCoalition names {task}: {_kinds(foil_solution)}")

        def test_an_uncovered_task_is_a_trait_deficit(self) -> None:
            domain, s = feasible(scenarios[0])
            short = next(((t.name, r.name) for m, t in enumerate(domain.tasks) for n, r in enumerate(domain.robots)
                          if domain.Y[m].any() and not _covers(domain, m, n)), None)
            assert short is not None, f"{scenarios[0]}: every robot covers every task alone"
            task, robot = short
            foil_solution = complete(domain, Allocation({**s.allocation, task: [robot]}, domain))
            infeasible_because(f"{task} by {robot} alone", foil_solution, TraitDeficit, domain)
            assert any(isinstance(c, TraitDeficit) and c.task == task for c in foil_solution.causes), (
                _kinds(foil_solution))

        def test_the_same_seed_gives_the_same_json(self) -> None:
            domain = load_scenario(scenarios[0])
            first, second = make(seed).plan(domain), make(seed).plan(domain)
            assert json.dumps(first.to_json()) == json.dumps(second.to_json()), "two planners, one seed, two plans"
            _, s = feasible(scenarios[0])
            again = [json.dumps(complete(domain, s.alloc(domain)).to_json()) for _ in range(2)]
            assert again[0] == again[1], "complete(S's allocation) differs between two calls"

        def test_solutions_survive_a_json_round_trip(self) -> None:
            domain, s = feasible(scenarios[0])
            bad = complete(domain, Allocation({**s.allocation, domain.tasks[0].name: []}, domain))
            for what, solution in (("S", s), ("an infeasible S'", bad)):
                dumped = solution.to_json()
                restored = Solution.model_validate(json.loads(json.dumps(dumped)))
                assert restored.model_dump() == solution.model_dump(), f"{what} changes in a JSON round trip"
                assert json.dumps(restored.to_json()) == json.dumps(dumped), f"{what} re-dumps differently"

    PlannerContract.__doc__ = f"The planner contract, for planner {name!r}."
    return PlannerContract


def _covers(domain: Domain, task: int, robot: int) -> bool:
    return rules.covers(domain.Q, domain.Y[task], [robot])
