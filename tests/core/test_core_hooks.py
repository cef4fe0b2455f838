"""Each hook exercised through the real pipeline with an inline plugin."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from cemrs_core.app.manager import Plugins
from cemrs_core.app.pipeline import explain
from cemrs_core.app.sources import open_scenario
from cemrs_core.base.errors import ScenarioError
from cemrs_core.plugin import (
    ComparatorSpec,
    Domain,
    ExplainContext,
    ExplainerSpec,
    Explanation,
    Factor,
    FilterSpec,
    ScenarioReaderSpec,
    hookimpl,
    parse_question,
)
from cemrs_core.plugin.boundary import CheckedPlanner
from cemrs_core.scenarios.loader import load_scenario


class MakespanOnly:
    """A comparator that looks at the makespan alone."""

    def compare(self, domain, system, foil):
        return [Factor(kind="makespan", subject=None, system=system.makespan, foil=foil.makespan,
                       change=(foil.makespan - system.makespan) / system.makespan)]


class KeepAll:
    def select(self, factors, threshold):
        return [f.model_copy(update={"critical": True}) for f in factors]


class Components:
    @hookimpl
    def cemrs_comparators(self):
        return [ComparatorSpec(name="makespan-only", description="lambda only", factory=MakespanOnly)]

    @hookimpl
    def cemrs_filters(self):
        return [FilterSpec(name="all", description="every factor is critical", factory=KeepAll)]


class Terse:
    """An explainer that reports the makespans only, through the context's parts."""

    def explain(self, domain, system, foils, context: ExplainContext) -> Explanation:
        from cemrs_core.model.questions import apply_foil

        applied = apply_foil(domain, system.alloc(domain), foils)
        foil = context.planner.complete(domain, applied.allocation, applied.orders)
        factors = context.filter.select(context.comparator.compare(domain, system, foil), context.threshold)
        return Explanation(explainer="terse", foil=list(foils), system=system, foil_solution=foil,
                           feasible=foil.feasible, factors=factors,
                           text=f"{system.makespan:.0f} s -> {foil.makespan:.0f} s")


class TersePlugin:
    @hookimpl
    def cemrs_explainers(self):
        return [ExplainerSpec(name="terse", description="makespans only", factory=lambda options: Terse())]


@pytest.fixture(scope="module")
def builtins():
    return Plugins.load(strict=True)


def test_inline_explainer_comparator_and_filter_through_the_pipeline(builtins):
    builtins.register(Components(), "components")
    builtins.register(TersePlugin(), "terse")
    try:
        domain = load_scenario("sar-2")
        planner = builtins.planner("itags")
        system = CheckedPlanner(planner, "itags").plan(domain)
        spare = next(r.name for r in domain.robots if r.name not in system.allocation["D1"])
        context = ExplainContext(planner=planner, planner_name="itags",
                                 comparator=builtins.comparator("makespan-only"),
                                 filter=builtins.filter("all"), renderer=builtins.renderer("en"), threshold=0.1)
        foil = [parse_question(f"{spare} -> D1", domain)]  # adding a robot keeps D1 covered
        result = explain(domain, system, foil, builtins.explainer("terse"), "terse", context)
        assert [f.kind for f in result.factors] == ["makespan"] and result.factors[0].critical
        assert result.stats["explain_seconds"] > 0
        assert result.text.startswith(f"{system.makespan:.0f} s")
    finally:
        builtins.unregister("components")
        builtins.unregister("terse")


def test_swapped_comparator_reaches_the_cemrs_explainer(builtins):
    builtins.register(Components(), "components")
    try:
        domain = load_scenario("sar-1")
        planner = builtins.planner("itags")
        system = CheckedPlanner(planner, "itags").plan(domain)
        context = ExplainContext(planner=planner, planner_name="itags",
                                 comparator=builtins.comparator("makespan-only"),
                                 filter=builtins.filter("threshold"), renderer=builtins.renderer("en"), threshold=0.1)
        task = "D1"
        spare = next(r.name for r in domain.robots if r.name not in system.allocation[task])
        result = explain(domain, system, [parse_question(f"{spare} -> {task}", domain)],
                         builtins.explainer("cemrs"), "cemrs", context)
        if result.feasible:
            assert {f.kind for f in result.factors} == {"makespan"}  # only what our comparator found
    finally:
        builtins.unregister("components")


def read_robots_json(path: Path, options: dict) -> Domain:
    """A toy format: {"robots": {...}, "tasks": {...}} on a free 1 km square."""
    raw = json.loads(path.read_text())
    return Domain.model_validate({
        "traits": ["arm"], "map": {"bounds": [0, 0, 1000, 1000]},
        "robot_types": {"bot": {"speed": 2, "traits": {"arm": 1}}},
        "robots": [{"name": n, "type": "bot", "start": xy} for n, xy in raw["robots"].items()],
        "tasks": [{"name": n, "origin": xy, "duration": 60, "requires": {"arm": 1}} for n, xy in raw["tasks"].items()],
    })


class ToyReader:
    @hookimpl
    def cemrs_scenario_readers(self):
        return [ScenarioReaderSpec(name="toy", description="robots and tasks by name",
                                   accepts=lambda path, head: b'"robots"' in head and b'"format"' not in head,
                                   read=read_robots_json)]


def test_inline_scenario_reader_is_asked_for_non_format_1_files(tmp_path):
    plugins = Plugins.empty()
    plugins.register(ToyReader(), "toy")
    path = tmp_path / "toy.json"
    path.write_text(json.dumps({"robots": {"r1": [10, 10]}, "tasks": {"t1": [500, 500]}}))
    domain = open_scenario(str(path), plugins)
    assert [r.name for r in domain.robots] == ["r1"] and domain.task("t1").origin == (500, 500)
    other = tmp_path / "other.json"
    other.write_text(json.dumps({"species": []}))
    with pytest.raises(ScenarioError, match="no scenario reader accepts it \\(readers: toy\\)"):
        open_scenario(str(other), plugins)
