"""The expectant operator on sar-1: it expects the plan D* gives and repairs what it is shown."""

from __future__ import annotations

import pytest
from operators_support import MORE_CAPACITY, NO_FORKLIFT, THREE, corrupt, foils_per_plan, pipeline, plugins, sar1

from cemrs_core.app import Truth, run_operator
from cemrs_core.plugin import OptionError
from cemrs_operators import Expectant, ExpectantOptions


def test_both_operators_are_installed_with_their_options() -> None:
    found = plugins()
    assert {"expectant", "human"} <= set(found.names("operator"))
    assert found.operator_spec("expectant").options_model() is ExpectantOptions
    assert isinstance(found.operator("expectant"), Expectant)


def test_on_a_right_domain_it_says_right_asks_nothing_and_stays_right() -> None:
    result = run_operator(pipeline("cemrs"), plugins().operator("expectant"), sar1(), Truth(()))
    s = result.score
    assert (s.idp, s.ida, result.foils, s.repairs) == (1, 1, 0, 0)
    assert [step["step"] for step in result.log] == ["assess", "verdict"]
    assert result.log[0]["looks_right"] is True


def test_with_cemrs_it_finds_and_fixes_a_missing_trait() -> None:
    corrupted, truth = corrupt((NO_FORKLIFT, 0.0))
    result = run_operator(pipeline("cemrs"), plugins().operator("expectant"), corrupted, truth)
    s = result.score
    assert result.log[0]["looks_right"] is False and s.idp == 1  # S changed, and it saw that
    assert s.percent("robot") == 0.0 and s.remaining == 0
    assert (s.repairs, s.extraneous, s.ida) == (1, 0, 1)
    repair = next(step for step in result.log if step["step"] == "repair")
    assert (repair["entry"], repair["before"], repair["after"]) == (NO_FORKLIFT.path, 0.0, 1.0)
    # its first question asks S's extra fire truck off D3, where S* has the dump truck alone
    first = result.log[1]["questions"]
    assert [(q["kind"], q["task"]) for q in first] == [("why", "D3")]


def test_with_cmaoe_nothing_is_revealed_so_the_error_stays() -> None:
    corrupted, truth = corrupt((NO_FORKLIFT, 0.0))
    result = run_operator(pipeline("cmaoe"), plugins().operator("expectant"), corrupted, truth)
    s = result.score
    assert all(step["revealed"] == [] for step in result.log if step["step"] == "foil")
    assert result.foils > 0 and s.repairs == 0 and s.percent("robot") == 100.0
    assert result.log[-1]["believes_right"] is False and s.ida == 1  # it knows D is still wrong


def test_an_error_that_leaves_s_unchanged_goes_unnoticed() -> None:
    corrupted, truth = corrupt((MORE_CAPACITY, 6000.0))
    result = run_operator(pipeline("cemrs"), plugins().operator("expectant"), corrupted, truth)
    s = result.score
    assert result.log[0]["looks_right"] is True  # S is S*, so S looks right...
    assert s.idp == 0 and s.ida == 0  # ...though D is not D*
    assert result.foils == 0 and s.remaining == 1


def test_it_fixes_errors_of_every_kind_and_never_asks_a_foil_twice_about_one_plan() -> None:
    corrupted, truth = corrupt(*THREE)
    result = run_operator(pipeline("cemrs"), plugins().operator("expectant"), corrupted, truth)
    s = result.score
    assert s.injected == {"robot": 1, "task": 1, "speed": 1} and s.remaining == 0
    assert (s.repairs, s.extraneous, s.ue, s.ida) == (3, 0, 1.0, 1)
    for foils in foils_per_plan(result.log):
        assert len(foils) == len({repr(f) for f in foils})


def test_when_no_answer_helps_it_stops_before_the_budget_without_repeating_itself() -> None:
    corrupted, truth = corrupt((NO_FORKLIFT, 0.0))
    result = run_operator(pipeline("cmaoe"), plugins().operator("expectant"), corrupted, truth, budget=20)
    asked = [step["questions"] for step in result.log if step["step"] == "foil"]
    assert 0 < result.foils == len(asked) < 20  # S never changes: it runs out of questions
    assert len({repr(q) for q in asked}) == len(asked)


def test_patience_caps_the_foils_it_asks() -> None:
    corrupted, truth = corrupt((NO_FORKLIFT, 0.0))
    operator = plugins().operator("expectant", {"patience": "1"})
    result = run_operator(pipeline("cmaoe"), operator, corrupted, truth)
    assert result.foils == 1 and result.log[-1]["believes_right"] is False


def test_patience_zero_only_judges_the_plan() -> None:
    corrupted, truth = corrupt((NO_FORKLIFT, 0.0))
    result = run_operator(pipeline("cemrs"), plugins().operator("expectant", {"patience": "0"}), corrupted, truth)
    assert result.foils == 0 and (result.score.idp, result.score.ida) == (1, 1)


@pytest.mark.parametrize(("options", "named"), [
    ({"notice": "0.5"}, "notice"),  # a human's option, not the expectant's
    ({"patience": "-1"}, "patience"),
    ({"patience": "many"}, "patience"),
])
def test_bad_options_are_refused_naming_the_option(options: dict[str, str], named: str) -> None:
    with pytest.raises(OptionError, match=f"operator 'expectant'.*'{named}'"):
        plugins().operator("expectant", options)
