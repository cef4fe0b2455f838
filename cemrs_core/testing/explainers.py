"""The explainer and template-pack contract suites, one line each in a plugin's tests.

    from cemrs_core.testing import explainer_contract, template_pack_contract
    TestTerseContract = explainer_contract("terse")
    TestFrenchContract = template_pack_contract("fr")

Both work with what is installed: the ``itags`` planner, comparator ``cemrs``, filter
``threshold`` and (for explainers) pack ``en`` unless told otherwise, through
``Plugins.load().pipeline(...)`` exactly as the command line builds them.
"""

from __future__ import annotations

import json
import warnings
from collections.abc import Sequence
from typing import Any

import cemrs_core.testing.picks as picks
from cemrs_core.app.manager import Plugins
from cemrs_core.app.output import explain_json, question_lines
from cemrs_core.app.pipeline import Pipeline
from cemrs_core.base.defaults import DEFAULTS
from cemrs_core.model.domain import Domain
from cemrs_core.model.explanation import Explanation
from cemrs_core.model.questions import Order, Question
from cemrs_core.model.solution import Solution
from cemrs_core.plugin.templates import JinjaRenderer
from cemrs_core.scenarios.loader import load_scenario

SCENARIO = "sar-1"


def _pipeline(explainer: str, planner: str, templates: str) -> Pipeline:
    return Plugins.load().pipeline(planner=planner, explainer=explainer, templates=templates)


def _questions(domain: Domain, system: Solution) -> dict[str, Question]:
    pair = picks.unrelated_pair(domain, system)
    assert pair is not None, f"{domain.name}: no two tasks the network leaves unordered"
    return {"why_not": picks.why_not(domain, system), "why": picks.why(domain, system),
            "instead": picks.instead(domain, system), "order": Order(first=pair[0], second=pair[1]),
            "infeasible": picks.infeasible(domain, system)}


def _answer(pipeline: Pipeline, domain: Domain, system: Solution, question: Question, what: str) -> dict[str, Any]:
    """Explain a foil of one question; the explanation's JSON document (without wall-clock times)."""
    result = pipeline.explain(domain, system, [question])
    assert isinstance(result, Explanation), f"{what}: returned {type(result).__name__}, not an Explanation"
    assert isinstance(result.text, str) and result.text.strip(), f"{what}: the explanation has no text"
    threshold = pipeline.context.threshold if pipeline.context is not None else DEFAULTS.threshold
    document = explain_json(SCENARIO, pipeline.planner_name, threshold, result, True)
    json.dumps(document, allow_nan=False)  # raises for anything a JSON reader cannot take
    return document


class _Shared:
    """One pipeline and S per contract class, made on first use."""

    def __init__(self, explainer: str, planner: str, templates: str) -> None:
        self.args = (explainer, planner, templates)
        self.made: tuple[Pipeline, Domain, Solution] | None = None

    def get(self) -> tuple[Pipeline, Domain, Solution]:
        if self.made is None:
            pipeline = _pipeline(*self.args)
            domain = load_scenario(SCENARIO)
            self.made = (pipeline, domain, pipeline.plan(domain))
        return self.made


def explainer_contract(explainer: str, *, planner: str = DEFAULTS.planner,
                       templates: str = DEFAULTS.templates) -> type:
    """A pytest test class checking an installed explainer on foils of every kind."""
    shared = _Shared(explainer, planner, templates)

    class ExplainerContract:
        __test__ = True

        def test_answers_every_kind_of_foil_with_text(self) -> None:
            pipeline, domain, system = shared.get()
            for kind, question in _questions(domain, system).items():
                document = _answer(pipeline, domain, system, question, f"{explainer} on {kind} foil {question!r}")
                if kind == "infeasible":
                    assert document["feasible"] is False, f"{explainer}: {question!r} cannot be met, yet feasible"

        def test_the_same_foil_gives_the_same_answer(self) -> None:
            pipeline, domain, system = shared.get()
            for kind, question in _questions(domain, system).items():
                if kind in ("why_not", "infeasible"):
                    once = _answer(pipeline, domain, system, question, kind)
                    fresh = _pipeline(explainer, planner, templates)
                    again = _answer(fresh, domain, fresh.plan(domain), question, kind)
                    # stats say how the planner got there (its process-wide path cache hits
                    # differ in one process); the answer itself must not differ
                    once.pop("stats"), again.pop("stats")
                    assert json.dumps(once) == json.dumps(again), f"{explainer}: {kind} foil answered twice differently"

    ExplainerContract.__doc__ = f"The explainer contract, for explainer {explainer!r}."
    return ExplainerContract


def template_pack_contract(pack: str, *, explainers: Sequence[str] | None = None,
                           planner: str = DEFAULTS.planner) -> type:
    """A pytest test class checking an installed template pack.

    The pack must word ``questions`` and, for every installed explainer whose entry
    templates it provides (or every one of ``explainers``, when given), real
    explanations of a feasible and an infeasible foil. An installed explainer the pack
    does not support is named in a warning; a pack that supports none fails."""

    def renderer() -> JinjaRenderer:
        return Plugins.load().renderer(pack)  # the pack alone: no explainer's own wording

    class TemplatePackContract:
        __test__ = True

        def test_words_the_questions(self) -> None:
            domain = load_scenario(SCENARIO)
            system = Plugins.load().planner(planner).plan(domain)
            questions = list(_questions(domain, system).values())
            text = question_lines(renderer(), questions)
            assert text.strip(), f"pack {pack!r}: template 'questions' renders no text"
            assert len(text.strip().splitlines()) >= len(questions), f"pack {pack!r}: fewer lines than questions"

        def test_words_real_explanations_of_the_explainers_it_supports(self) -> None:
            plugins, words = Plugins.load(), renderer()
            wanted = list(explainers) if explainers is not None else plugins.names("explainer")
            missing = {name: [t for t in plugins.explainer_spec(name).templates if not words.has(t)]
                       for name in wanted}
            supported = [name for name in wanted if not missing[name]]
            lacks = "; ".join(f"{n} needs {', '.join(t)}" for n, t in missing.items() if t)
            if explainers is not None:
                assert not lacks, f"pack {pack!r} lacks entry templates: {lacks}"
            assert supported, f"pack {pack!r} supports no installed explainer: {lacks or 'none installed'}"
            if lacks:
                warnings.warn(f"pack {pack!r} does not support: {lacks}", stacklevel=1)
            for name in supported:
                pipeline = plugins.pipeline(planner=planner, explainer=name, templates=pack)
                domain = load_scenario(SCENARIO)
                system = pipeline.plan(domain)
                questions = _questions(domain, system)
                for kind, feasible in (("why_not", True), ("infeasible", False)):
                    what = f"pack {pack!r} with explainer {name} ({kind} foil {questions[kind]!r})"
                    document = _answer(pipeline, domain, system, questions[kind], what)
                    assert document["feasible"] is feasible, f"{what}: expected feasible={feasible}"

    TemplatePackContract.__doc__ = f"The template pack contract, for pack {pack!r}."
    return TemplatePackContract
