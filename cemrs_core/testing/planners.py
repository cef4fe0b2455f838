"""The planner contract suite: one line in a plugin's tests runs every check on a planner.

    from cemrs_core.testing import planner_contract
    TestGreedyContract = planner_contract("greedy")

``planner_contract`` takes an installed planner's name or a factory ``seed -> Planner``
and returns a pytest test class. Its tests call the planner directly (not through the
pipeline's checked wrapper), so a broken contract fails with the planner's own output.
"""

from __future__ import annotations

import itertools
import json
from collections.abc import Callable, Sequence
from typing import Any

import cemrs_core.testing.picks as picks
from cemrs_core.app.manager import Plugins
from cemrs_core.model import rules
from cemrs_core.model.causes import EmptyCoalition, PrecedenceViolation, TraitDeficit, describe_cause
from cemrs_core.model.check import check_solution
from cemrs_core.model.domain import Domain
from cemrs_core.model.questions import Question, apply_foil, short_form
from cemrs_core.model.solution import Allocation, Solution, task_order
from cemrs_core.plugin.protocols import Planner
from cemrs_core.scenarios.loader import load_scenario

SCENARIOS = tuple(f"sar-{i}" for i in range(1, 7))
PlannerFactory = Callable[[int], Planner]
Complete = Callable[[Domain, Allocation, Sequence[tuple[str, str]]], Any]
# How much shorter than S a completion of S's own plan may come out before the suite calls it
# a disagreement: 1 ms, or one part in a million of S's makespan when that is larger. Sums of
# path lengths computed in another order differ by far less; a better schedule by far more.
SHORTER_ABS_S = 1e-3
SHORTER_REL = 1e-6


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


def robot_orders(solution: Solution) -> list[tuple[str, str]]:
    """S's own orders as ``complete`` takes them: (a, b) for each task b that follows task a
    on some robot's route in S, in robot order, each pair once. With them the timing
    semantics fix every time, so a planner that keeps them completes A_S back into S."""
    pairs = (pair for plan in solution.robots.values() for pair in itertools.pairwise(plan.route))
    return list(dict.fromkeys(pairs))


def _minutes(a: float, b: float) -> tuple[str, str]:
    """Both makespans in minutes, with as many decimals as it takes to tell them apart."""
    digits = next((d for d in range(2, 7) if f"{a / 60:.{d}f}" != f"{b / 60:.{d}f}"), 6)
    return f"{a / 60:.{digits}f} min", f"{b / 60:.{digits}f} min"


def self_consistency(label: str, domain: Domain, system: Solution, complete: Complete) -> list[str]:
    """Complete S's own allocation, alone and with S's robot orders: neither may be shorter
    than S (beyond ``SHORTER_ABS_S`` or ``SHORTER_REL``), or the explainers would tell an
    operator that their foil beats the system's plan when only ``complete`` schedules better.
    Messages start with ``label`` (a scenario's name) when it is given."""
    if not system.feasible or system.makespan is None:
        return []
    out: list[str] = []
    for what, orders in (("allocation", []), ("allocation and robot orders", robot_orders(system))):
        again = complete(domain, system.alloc(domain), orders)
        asked = f"{label}: completing S's own {what}" if label else f"completing S's own {what}"
        if not isinstance(again, Solution) or not again.feasible or again.makespan is None:
            kinds = _kinds(again) if isinstance(again, Solution) else f"returned {type(again).__name__}"
            out.append(f"{asked} is infeasible ({kinds}) although S is feasible")
        elif again.makespan < system.makespan - max(SHORTER_ABS_S, SHORTER_REL * system.makespan):
            theirs, ours = _minutes(again.makespan, system.makespan)
            limit = " (S's search stopped at its time limit)" if system.stats.get("time_limit_reached") else ""
            out.append(f"{asked} gives {theirs}, shorter than S's {ours}: plan() and complete() disagree{limit}")
    return out


def honours_question(label: str, domain: Domain, system: Solution, question: Question,
                     complete: Complete) -> list[str]:
    """Ask one question of S as the explainers do (``apply_foil``, then ``complete``): S' must
    keep the foil's allocation A' and every order it asks (or be infeasible, with causes)."""
    application = apply_foil(domain, system.alloc(domain), [question], task_order(system))
    got = complete(domain, application.allocation, list(application.orders))
    what = f"{label} complete('{short_form(question)}')".strip()
    out = _problems(what, domain, got, application.orders)
    if not isinstance(got, Solution) or out:
        return out  # an allocation naming unknown robots or tasks is among the problems already
    try:
        given, asked = got.alloc(domain), application.allocation
    except KeyError as e:
        return [f"{what}: its allocation names {e}"]
    return [f"{what}: {t} has [{', '.join(given.coalition(t))}], the foil's A' [{', '.join(team)}]"
            for t, team in asked.items() if given.coalition(t) != team]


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

        def test_completing_its_own_plan_is_never_shorter_than_it(self) -> None:
            problems: list[str] = []
            for scenario in scenarios:
                domain, s = feasible(scenario)
                problems += self_consistency(scenario, domain, s, complete)
            _fail(problems)

        def test_honours_every_kind_of_question(self) -> None:
            problems: list[str] = []
            for scenario in scenarios:
                domain, s = feasible(scenario)
                for question in picks.every_kind(domain, s):
                    problems += honours_question(scenario, domain, s, question, complete)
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
