"""``cemrs_core.app.verify``: a correct explanation verifies, a tampered one is caught.

Each answer is made by the real planner and the built-in explainers; the tampering is what
a buggy explainer or template would do: a number in the text changed, a claim that D, S
and S' do not give, a number the explainer never declared.
"""

from __future__ import annotations

import re
from functools import lru_cache

import pytest

from cemrs_core.app import pipeline
from cemrs_core.app.manager import Plugins
from cemrs_core.app.pipeline import Pipeline
from cemrs_core.app.verify import formats, verify
from cemrs_core.base.errors import PluginError
from cemrs_core.model.domain import Domain
from cemrs_core.model.explanation import Claim, Explanation
from cemrs_core.model.questions import parse_question
from cemrs_core.model.solution import Solution
from cemrs_core.scenarios.loader import load_scenario

PLUGINS = Plugins.load()


@lru_cache(maxsize=4)
def pipeline_for(explainer: str, style: str = "detailed") -> Pipeline:
    options = {"style": style} if explainer == "cemrs" else {}
    return PLUGINS.pipeline("itags", explainer, explainer_options=options)


@lru_cache(maxsize=2)
def sar1() -> tuple[Domain, Solution]:
    domain = load_scenario("sar-1")
    return domain, pipeline_for("cemrs").plan(domain)


def answer(explainer: str, *foils: str, style: str = "detailed") -> Explanation:
    domain, system = sar1()
    return pipeline_for(explainer, style).explain(domain, system, [parse_question(f, domain) for f in foils])


def check(e: Explanation, threshold: float | None = 0.1) -> list[str]:
    domain, system = sar1()
    return verify(domain, system, e, threshold)


@pytest.mark.parametrize("foils, style", [
    (["dumptruck1 -> D1", "ambulance1 -> D1", "firetruck1 -/-> D1"], "detailed"),  # the README's answer
    (["dumptruck1 -> D1"], "paper"),
    (["D3: dumptruck1 => ambulance1", "why is C1 before H1"], "detailed"),  # infeasible, with its nearest plan
    (["why is ambulance1 assigned to H1"], "detailed"),  # only the ambulance has a stretcher
    (["C1 < H1"], "detailed"),
])
def test_a_cemrs_answer_verifies_and_states_its_numbers(foils: list[str], style: str) -> None:
    e = answer("cemrs", *foils, style=style)
    assert e.claims, "a CE-MRS answer with numbers declares them"
    assert check(e) == []
    quantities = {c.quantity for c in e.claims}
    if e.feasible:
        assert {"makespan", "makespan_change"} <= quantities
    else:
        assert "entry" in quantities or "makespan" in quantities


def test_a_cmaoe_answer_verifies_and_states_its_table() -> None:
    e = answer("cmaoe", "dumptruck1 -> D1")
    assert check(e) == []
    cells = [c for c in e.claims if c.quantity == "task_time_difference"]
    assert cells and all(c.of == "foil" for c in cells)
    headline = next(c for c in e.claims if c.quantity == "makespan_difference")
    assert f"Your plan takes {abs(headline.value) / 60:.1f} min longer than the system's" in e.text


def test_a_changed_number_in_the_text_is_caught() -> None:
    e = answer("cemrs", "dumptruck1 -> D1")
    span = next(c for c in e.claims if c.quantity == "makespan" and c.of == "foil")
    shown = f"{span.value / 60:.1f}"
    assert shown in e.text
    wrong = f"{span.value / 60 + 1.11:.1f}"
    tampered = e.model_copy(update={"text": e.text.replace(shown, wrong)})
    problems = check(tampered)
    assert problems and any(f"the text shows {wrong} and no claim states it" in p for p in problems), problems


def test_a_wrong_claim_is_caught_with_both_values() -> None:
    e = answer("cemrs", "dumptruck1 -> D1")
    claims = [c.model_copy(update={"value": c.value + 60}) if (c.quantity, c.of) == ("makespan", "foil") else c
              for c in e.claims]
    (problem,) = [p for p in check(e.model_copy(update={"claims": claims})) if p.startswith("claim makespan in foil")]
    true = e.foil_solution.makespan if e.foil_solution else 0.0
    assert problem == f"claim makespan in foil: stated {true + 60:.9g}, D, S and S' give {true:.9g}"


def test_a_wrong_revealed_entry_is_caught() -> None:
    e = answer("cemrs", "dumptruck1 -> D1")
    wrong = [Claim(quantity="entry", subject="robot_types.dumptruck.speed", value=9.0), *e.claims]
    problems = check(e.model_copy(update={"claims": wrong}))
    assert problems == ["claim entry of robot_types.dumptruck.speed: stated 9, D, S and S' give 4"]


def test_a_number_no_claim_states_is_caught_and_names_its_line() -> None:
    e = answer("cemrs", "dumptruck1 -> D1")
    tampered = e.model_copy(update={"text": e.text + "\nThe dumptruck carries 1234 tonnes more."})
    assert check(tampered) == ["the text shows 1234 and no claim states it: 'The dumptruck carries 1234 tonnes more.'"]
    # ... and one without any claims at all says nothing it can stand behind
    bare = e.model_copy(update={"claims": []})
    assert len(check(bare)) >= 3


def test_a_claim_about_a_solution_the_answer_lacks_cannot_be_re_derived() -> None:
    e = answer("cemrs", "dumptruck1 -> D1")
    ghost = Claim(quantity="makespan", of="nearest", value=e.claims[0].value)
    (problem,) = check(e.model_copy(update={"claims": [*e.claims, ghost]}))
    assert problem == "claim makespan in nearest: cannot be re-derived (the explanation carries no solution 'nearest')"


def test_claims_about_the_nearest_plan_are_re_derived_from_the_solution_its_details_carry() -> None:
    e = answer("cemrs", "D3: dumptruck1 => ambulance1")
    carried = e.carried("nearest")
    assert carried is not None and carried.solution is not None
    assert carried.solution.allocation == e.details["nearest"]["allocation"]
    about = [c for c in e.claims if c.of == "nearest"]
    assert about and check(e) == []
    # without the solution, every claim about the nearest plan is one verify cannot re-derive
    bare = e.model_copy(update={"details": {**e.details, "nearest": {**e.details["nearest"], "solution": None}}})
    problems = check(bare)
    assert len(problems) == len(about)
    assert all(p.endswith("cannot be re-derived (the explanation carries no solution 'nearest')") for p in problems)


def test_names_decimal_commas_and_settings_are_read_as_their_formats_say() -> None:
    domain, system = sar1()
    base = answer("cemrs", "dumptruck1 -> D1")
    span = next(c for c in base.claims if c.quantity == "makespan" and c.of == "foil")
    german = f"Die Lösung von D1 braucht {span.value / 60:.2f} Minuten".replace(".", ",")
    e = base.model_copy(update={"text": german + " (max_schedules=5000)", "claims": [span]})
    assert check(e) == []
    assert formats(Claim(quantity="distance", value=3812.0)) == {"3.8", "3.81"}
    assert formats(Claim(quantity="makespan_change", value=-0.514)) == {"51"}
    # a speed in m/s as the paper and the operator's wording print it, and in km/h beside it
    assert formats(Claim(quantity="entry", subject="robot_types.firetruck.speed", value=7)) == {"7", "7.0", "25"}


def test_the_threshold_is_checked_against_the_one_given() -> None:
    e = answer("cemrs", "dumptruck1 -> D1")
    z = Claim(quantity="threshold", value=0.2)
    e = e.model_copy(update={"claims": [*e.claims, z]})
    assert check(e, threshold=0.2) == [] and check(e, threshold=None) == []
    assert check(e, threshold=0.1) == ["claim threshold: stated 0.2, D, S and S' give 0.1"]


class Tampering:
    """An explainer whose answers add a minute to the first number of the text."""

    def __init__(self) -> None:
        self.inner = PLUGINS.explainer("cemrs")

    def explain(self, domain, system, questions, context):
        e = self.inner.explain(domain, system, questions, context)
        return e.model_copy(update={"text": re.sub(r"\d+\.\d", lambda m: f"{float(m.group()) + 1.11:.1f}",
                                                   e.text, count=1)})


def test_cemrs_verify_makes_the_pipeline_refuse_an_answer_that_does_not_verify(monkeypatch) -> None:
    domain, system = sar1()
    work = pipeline_for("cemrs")
    assert work.context is not None
    questions = [parse_question("dumptruck1 -> D1", domain)]
    monkeypatch.setenv("CEMRS_VERIFY", "tampering")
    with pytest.raises(PluginError, match=r"explainer 'tampering' states what D, S and S' do not give .*"
                                          r"the text shows \d+\.\d and no claim states it"):
        pipeline.explain(domain, system, questions, Tampering(), "tampering", work.context)
    monkeypatch.setenv("CEMRS_VERIFY", "cemrs")  # another explainer's answers are not checked
    assert pipeline.explain(domain, system, questions, Tampering(), "tampering", work.context)
