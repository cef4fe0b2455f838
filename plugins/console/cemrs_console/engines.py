"""Warm pipelines (planner, explainer and pack), shared by every console session of the process.

Building a pipeline loads the plugins' objects; the planner then keeps its motion-plan
cache from one call to the next, which is what makes a foil answer take tens of
milliseconds rather than a fresh process's second. Planners and their caches are not
made for threads, so every call into a plugin holds one lock (the GIL would serialise
most of that work anyway).
"""

from __future__ import annotations

import threading
from collections import OrderedDict
from collections.abc import Sequence
from typing import Any, Protocol

from cemrs_console.config import Choices, ConsoleConfig
from cemrs_console.revisions import domain_key
from cemrs_core.app import Diagnosis, Plugins, diagnose
from cemrs_core.plugin import (
    CemrsError,
    Domain,
    ExplainContext,
    Explanation,
    Planner,
    Question,
    Segment,
    Solution,
    render_segments,
)

KEEP = 8  # pipelines kept warm; each differs in planner, explainer, pack, Z or seed
PLANS = 64  # system solutions kept, by planner, seed and D


class Engine(Protocol):
    """What ``Plugins.pipeline`` returns, as far as the console uses it."""

    context: ExplainContext | None
    planner: Planner

    @property
    def planner_name(self) -> str: ...

    def plan(self, domain: Domain) -> Solution: ...

    def explain(self, domain: Domain, system: Solution, questions: Sequence[Question]) -> Explanation: ...


class Engines:
    """Pipelines by their choices, least recently used dropped first."""

    def __init__(self, plugins: Plugins, config: ConsoleConfig) -> None:
        self.plugins = plugins
        self.config = config
        self.lock = threading.RLock()
        self._warm: OrderedDict[Choices, Any] = OrderedDict()  # what Plugins.pipeline made (an Engine)
        self._plans: OrderedDict[tuple[str, int, str], Solution] = OrderedDict()

    def installed(self) -> dict[str, list[str]]:
        """The names a page may choose from, as ``cemrs plugins`` lists them."""
        return {"planners": self.plugins.names("planner"), "explainers": self.plugins.names("explainer"),
                "template_packs": self.plugins.names("template pack")}

    def engine(self, choices: Choices) -> Engine:
        """The warm pipeline for these choices (an unknown name is a CemrsError naming the choices)."""
        made: Engine = self._pipeline(choices)
        return made

    def _pipeline(self, choices: Choices) -> Any:
        with self.lock:
            found = self._warm.get(choices)
            if found is not None:
                self._warm.move_to_end(choices)
                return found
            c = self.config
            made = self.plugins.pipeline(
                choices.planner, choices.explainer, planner_options=c.planner_options,
                explainer_options=c.explainer_options, comparator=c.comparator, filter=c.filter,
                templates=choices.templates, template_dir=c.template_dir, threshold=choices.threshold,
                seed=choices.seed, check=c.check)
            self._warm[choices] = made
            while len(self._warm) > KEEP:
                self._warm.popitem(last=False)
            return made

    def plan(self, choices: Choices, domain: Domain) -> Solution:
        """S for D. A planner gives the same plan for the same D and seed (the CLI's promise),
        so console sessions on one scenario, and an undo back to a D planned before, share it."""
        key = (choices.planner, choices.seed, domain_key(domain))
        with self.lock:
            found = self._plans.get(key)
            if found is None:
                found = self._plans[key] = self.engine(choices).plan(domain)
                while len(self._plans) > PLANS:
                    self._plans.popitem(last=False)
            self._plans.move_to_end(key)
            return found

    def explain(self, choices: Choices, domain: Domain, system: Solution,
                questions: Sequence[Question]) -> Explanation:
        with self.lock:
            return self.engine(choices).explain(domain, system, questions)

    def diagnose(self, choices: Choices, domain: Domain, system: Solution, questions: Sequence[Question],
                 budget: int, also: Sequence[Sequence[Question]] = ()) -> tuple[Diagnosis, str | None, list[Segment]]:
        """The core's diagnosis with these choices' planner (``also``: the console session's other
        foils), and its text in their pack with the values of D marked (None and no segments
        when the pack has no ``diagnosis`` template)."""
        with self.lock:
            pipeline = self._pipeline(choices)
            result = diagnose(pipeline, domain, system, questions, budget=budget, also=also)
            try:
                text, segments = render_segments(pipeline.context.renderer, "diagnosis", **result.values(domain))
            except CemrsError:
                return result, None, []
            return result, text, segments

    def question_lines(self, choices: Choices, questions: Sequence[Question]) -> str:
        """The questions in the pack's words (the CLI's ``Q: ...`` lines)."""
        with self.lock:
            context = self.engine(choices).context
            assert context is not None  # every engine here has an explainer
            data: list[dict[str, Any]] = [q.model_dump(mode="json") for q in questions]
            return context.renderer.render("questions", questions=data)
