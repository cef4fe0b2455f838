"""The comparator and filter contract suites, one line each in a plugin's tests.

    from cemrs_core.testing import comparator_contract, filter_contract
    TestTravelContract = comparator_contract("travel")
    TestMinuteContract = filter_contract("minute")

Each takes an installed plugin's name and returns a pytest test class. The solutions
compared are the planner's S for sar-1 and the foil solutions S' of the foils the other
suites ask (``picks``), completed as the explainers complete them; the factors filtered
are the default comparator's for those pairs. Last, the default explainer answers every
foil with the plugin in its pipeline, as ``--comparator`` or ``--filter`` puts it there.
"""

from __future__ import annotations

import json
from typing import Any

from cemrs_core.app.manager import Plugins
from cemrs_core.app.output import explain_json
from cemrs_core.base.defaults import DEFAULTS
from cemrs_core.model.domain import Domain
from cemrs_core.model.explanation import Explanation, Factor
from cemrs_core.model.questions import apply_foil
from cemrs_core.model.solution import Solution, task_order
from cemrs_core.scenarios.loader import load_scenario
from cemrs_core.testing.explainers import _questions

SCENARIO = "sar-1"
THRESHOLDS = (0.0, 0.05, 0.1, 0.25, 0.5, 1.0, 10.0)


class _Pairs:
    """S and each feasible S' of the suites' foils for one scenario, made on first use."""

    def __init__(self, planner: str) -> None:
        self.planner = planner
        self.made: tuple[Domain, Solution, dict[str, Solution]] | None = None

    def get(self) -> tuple[Domain, Solution, dict[str, Solution]]:
        if self.made is None:
            planner = Plugins.load().planner(self.planner)
            domain = load_scenario(SCENARIO)
            system = planner.plan(domain)
            foils: dict[str, Solution] = {}
            for kind, question in _questions(domain, system).items():
                applied = apply_foil(domain, system.alloc(domain), [question], task_order(system))
                got = planner.complete(domain, applied.allocation, list(applied.orders) or None)
                if got.feasible:
                    foils[kind] = got
            assert foils, f"{SCENARIO}: no foil the suites ask has a feasible S'"
            self.made = (domain, system, foils)
        return self.made


def _dumped(items: Any) -> str:
    return json.dumps([i.model_dump(mode="json") for i in items], sort_keys=True)


def _explains_every_foil(what: str, planner: str, comparator: str = DEFAULTS.comparator,
                         filter_: str = DEFAULTS.filter) -> None:
    """The default explainer, with the plugin in its pipeline, answers each kind of foil
    with text, and the JSON document holds only what a JSON reader takes."""
    pipeline = Plugins.load().pipeline(planner, DEFAULTS.explainer, comparator=comparator, filter=filter_)
    domain = load_scenario(SCENARIO)
    system = pipeline.plan(domain)
    for kind, question in _questions(domain, system).items():
        result = pipeline.explain(domain, system, [question])
        assert isinstance(result, Explanation) and result.text.strip(), f"{what}: {kind} foil: no text"
        document = explain_json(SCENARIO, pipeline.planner_name, DEFAULTS.threshold, result, True)
        json.dumps(document, allow_nan=False)


def comparator_contract(comparator: str, *, planner: str = DEFAULTS.planner) -> type:
    """A pytest test class checking an installed comparator on S and the S' of every kind of foil."""
    pairs = _Pairs(planner)

    def compare(domain: Domain, system: Solution, foil: Solution) -> list[Factor]:
        found = Plugins.load().comparator(comparator).compare(domain, system, foil)
        assert isinstance(found, list), f"{comparator}: compare returned {type(found).__name__}, not a list"
        for f in found:
            assert isinstance(f, Factor), f"{comparator}: compare returned a {type(f).__name__}, not a Factor"
        return found

    class ComparatorContract:
        __test__ = True

        def test_finds_nothing_between_a_solution_and_itself(self) -> None:
            domain, system, _ = pairs.get()
            same = [f for f in compare(domain, system, system)
                    if f.kind == "allocation" or (f.change is not None and f.change != 0)]
            assert not same, f"{comparator}: S differs from itself in {[(f.kind, f.subject) for f in same]}"

        def test_lists_factors_none_critical_and_each_coalition_that_differs(self) -> None:
            domain, system, foils = pairs.get()
            for kind, foil in foils.items():
                found = compare(domain, system, foil)
                assert not any(f.critical for f in found), f"{comparator}: {kind}: marks factors critical"
                json.dumps([f.to_json() for f in found], allow_nan=False)
                differ = {t for t, team in system.allocation.items() if set(team) != set(foil.allocation.get(t, ()))}
                named = {str(f.subject) for f in found if f.kind == "allocation"}
                assert named == differ, f"{comparator}: {kind}: allocation factors for {sorted(named)}, " \
                                        f"coalitions differ in {sorted(differ)}"

        def test_the_same_pair_gives_the_same_factors_and_is_left_as_it_was(self) -> None:
            domain, system, foils = pairs.get()
            kind, foil = next(iter(foils.items()))
            before = _dumped([system, foil])
            once, again = _dumped(compare(domain, system, foil)), _dumped(compare(domain, system, foil))
            assert once == again, f"{comparator}: {kind}: the same S and S' compared twice differently"
            assert _dumped([system, foil]) == before, f"{comparator}: compare changed S or S'"

        def test_the_default_explainer_explains_every_foil_with_it(self) -> None:
            _explains_every_foil(f"comparator {comparator}", planner, comparator=comparator)

    ComparatorContract.__doc__ = f"The comparator contract, for comparator {comparator!r}."
    return ComparatorContract


def filter_contract(name: str, *, planner: str = DEFAULTS.planner) -> type:
    """A pytest test class checking an installed filter on the default comparator's factors."""
    pairs = _Pairs(planner)

    def factor_sets() -> dict[str, list[Factor]]:
        domain, system, foils = pairs.get()
        comparator = Plugins.load().comparator(DEFAULTS.comparator)
        return {kind: comparator.compare(domain, system, foil) for kind, foil in foils.items()}

    def select(factors: list[Factor], threshold: float) -> list[Factor]:
        chosen = Plugins.load().filter(name).select(factors, threshold)
        assert isinstance(chosen, list), f"{name}: select returned {type(chosen).__name__}, not a list"
        return chosen

    class FilterContract:
        __test__ = True

        def test_returns_the_same_factors_marking_only_critical(self) -> None:
            for kind, factors in factor_sets().items():
                before = _dumped(factors)
                chosen = select(factors, DEFAULTS.threshold)
                assert _dumped(factors) == before, f"{name}: select changed the factors it was given"
                assert all(isinstance(f, Factor) for f in chosen), f"{name}: {kind}: select returned a non-Factor"
                rest = [f.model_copy(update={"critical": False}) for f in chosen]
                assert _dumped(rest) == _dumped(factors), \
                    f"{name}: {kind}: the factors differ in more than critical, or in order or number"

        def test_a_larger_threshold_marks_no_more_factors(self) -> None:
            for kind, factors in factor_sets().items():
                marked = [{i for i, f in enumerate(select(factors, z)) if f.critical} for z in THRESHOLDS]
                for n in range(1, len(THRESHOLDS)):
                    (z1, low), (z2, high) = (THRESHOLDS[n - 1], marked[n - 1]), (THRESHOLDS[n], marked[n])
                    assert high <= low, f"{name}: {kind}: Z={z2} marks factors Z={z1} does not: " \
                                        f"{sorted((factors[i].kind, factors[i].subject) for i in high - low)}"

        def test_the_same_factors_give_the_same_marks(self) -> None:
            for kind, factors in factor_sets().items():
                assert _dumped(select(factors, 0.1)) == _dumped(select(factors, 0.1)), f"{name}: {kind}"

        def test_the_default_explainer_explains_every_foil_with_it(self) -> None:
            _explains_every_foil(f"filter {name}", planner, filter_=name)

    FilterContract.__doc__ = f"The filter contract, for filter {name!r}."
    return FilterContract
