"""Shared by the explain tests: answer a foil with the real planner and installed plugins."""

from __future__ import annotations

import re
from collections.abc import Sequence
from functools import lru_cache

from cemrs_core.app import CheckedPlanner, pipeline
from cemrs_core.app.manager import Plugins
from cemrs_core.model.domain import Domain
from cemrs_core.model.explanation import Explanation, Factor
from cemrs_core.model.questions import parse_question
from cemrs_core.model.solution import Solution
from cemrs_core.plugin.protocols import Comparator, ExplainContext, Filter
from cemrs_core.scenarios.loader import load_scenario

PLUGINS = Plugins.load()
PLANNER = PLUGINS.planner("itags")
SCENARIOS = [f"sar-{i}" for i in range(1, 7)]


@lru_cache(maxsize=64)
def _plan(domain_json: str) -> Solution:
    return CheckedPlanner(PLANNER, "itags").plan(Domain.model_validate_json(domain_json))


def plan(domain: Domain) -> Solution:
    return _plan(domain.model_dump_json())


def scenario(name: str) -> Domain:
    return load_scenario(name)


def context(threshold: float = 0.1, comparator: Comparator | None = None,
            filter_: Filter | None = None) -> ExplainContext:
    return ExplainContext(
        planner=PLANNER, planner_name="itags",
        comparator=comparator or PLUGINS.comparator("cemrs"),
        filter=filter_ or PLUGINS.filter("threshold"),
        renderer=PLUGINS.renderer("en"), threshold=threshold,
    )


def explain(domain: Domain, foils: Sequence[str], threshold: float = 0.1,
            comparator: Comparator | None = None, filter_: Filter | None = None,
            style: str = "detailed") -> Explanation:
    questions = [parse_question(f, domain) for f in foils]
    explainer = PLUGINS.explainer("cemrs", {"style": style})
    return pipeline.explain(domain, plan(domain), questions, explainer, "cemrs",
                            context(threshold, comparator, filter_))


def factor(e: Explanation, kind: str, subject: str | None = None) -> Factor:
    return next(f for f in e.factors if f.kind == kind and f.subject == subject)


def pct(change: float) -> str:
    """How the English pack prints a relative change."""
    return f"{abs(change) * 100:.0f}%"


def lines(text: str, pattern: str) -> list[re.Match[str]]:
    return [m for line in text.splitlines() if (m := re.search(pattern, line))]


def single_tasks(domain: Domain, system: Solution) -> list[tuple[str, str]]:
    """(task, robot) where the robot alone does the task in S."""
    return [(t.name, system.allocation[t.name][0]) for t in domain.tasks if len(system.allocation[t.name]) == 1]
