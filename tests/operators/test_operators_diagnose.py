"""The expectant operator consulting ``diagnose``, and which injected errors change S."""

from __future__ import annotations

from operators_support import MORE_CAPACITY, NO_FORKLIFT, THREE, corrupt, pipeline, plugins, sar1

from cemrs_core.app import changes_plan, run_operator
from cemrs_core.plugin import Consult, Sight


def test_with_cmaoe_a_quiet_answer_is_followed_by_a_diagnosis_that_finds_the_trait() -> None:
    corrupted, truth = corrupt((NO_FORKLIFT, 0.0))
    operator = plugins().operator("expectant", {"diagnose": "true"})
    result = run_operator(pipeline("cmaoe"), operator, corrupted, truth)
    steps = [step["step"] for step in result.log]
    assert steps[:3] == ["assess", "foil", "diagnose"]  # the foil showed nothing, so it consulted
    assert result.log[1]["revealed"] == [] and result.log[2]["questions"] == result.log[1]["questions"]
    assert NO_FORKLIFT.path in [r["entry"] for r in result.log[2]["revealed"]]
    assert result.score.remaining == 0 and result.score.extraneous == 0 and result.foils == 2
    assert len(result.diagnoses) == 1 and not result.answers[0].revealed
    assert "If dumptruck had a forklift, " in result.diagnoses[0].text


def test_off_by_default_so_a_study_compares_explainers_alone() -> None:
    corrupted, truth = corrupt((NO_FORKLIFT, 0.0))
    result = run_operator(pipeline("cmaoe"), plugins().operator("expectant"), corrupted, truth)
    assert "diagnose" not in [step["step"] for step in result.log] and result.score.remaining == 1


def test_it_consults_once_per_foil_and_plan() -> None:
    corrupted, truth = corrupt((NO_FORKLIFT, 0.0))
    operator = plugins().operator("expectant", {"diagnose": "true"})
    sight = Sight.of(corrupted, pipeline("cmaoe").plan(corrupted))
    operator.begin(truth.domain(corrupted), sight, pipeline("cmaoe").planner)
    foil = operator.ask(sight)
    assert foil is not None and not isinstance(foil, Consult)
    operator._quiet = tuple(foil)  # as read() leaves it after an answer that showed nothing wrong
    assert operator.ask(sight) == Consult(tuple(foil))
    operator._quiet = tuple(foil)
    assert not isinstance(operator.ask(sight), Consult)  # the same foil about the same S: not again


def test_which_injected_errors_change_s() -> None:
    true = sar1()
    planner = pipeline("cemrs").planner
    corrupted, truth = corrupt((NO_FORKLIFT, 0.0), (MORE_CAPACITY, 6000.0))
    changing, costly = changes_plan(planner, true, corrupted, truth.injected())
    assert changing == costly == [NO_FORKLIFT]  # more capacity leaves S as it was
    corrupted, truth = corrupt(*THREE)
    changing, costly = changes_plan(planner, true, corrupted, truth.injected())
    assert changing == [e for e, _ in THREE] and set(costly) <= set(changing)
    result = run_operator(pipeline("cemrs"), plugins().operator("expectant"), corrupted, truth)
    assert (result.score.changing, result.score.changing_wrong) == (3, 0)
