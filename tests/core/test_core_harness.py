"""The study loop with operators registered inline: what they see, and how a run is scored."""

from __future__ import annotations

import pytest

from cemrs_core.app import Truth, run_operator
from cemrs_core.app.manager import Plugins
from cemrs_core.model.entries import Entry, value_of
from cemrs_core.plugin import OperatorSpec, Repair, WhyNot, hookimpl, parse_entry, with_value
from cemrs_core.scenarios.loader import load_scenario


class Trusting:
    """Believes every plan and asks nothing."""

    def begin(self, truth, sight, planner):
        return True

    def ask(self, sight):
        return None

    def read(self, sight, answer):
        return []

    def verdict(self, sight):
        return True


class Fixer:
    """Asks the same foil until it learns nothing new; repairs what the text shows wrong."""

    def __init__(self) -> None:
        self.truth = None
        self.seen: list = []

    def begin(self, truth, sight, planner):
        self.truth = truth
        assert not hasattr(sight, "domain") and "speed" not in repr(sight.robots)  # names, not values
        return False

    def ask(self, sight):
        return None if len(self.seen) >= 2 else [WhyNot(robot="dumptruck1", task="D1")]

    def read(self, sight, answer):
        self.seen.append(answer)
        fixes = []
        for r in answer.revealed:
            true = value_of(self.truth, parse_entry(r.entry, self.truth))
            if true != r.value:
                fixes.append(Repair(r.entry, true))
        return fixes

    def verdict(self, sight):
        return True


@hookimpl
def cemrs_operators():
    return [OperatorSpec(name="trusting", description="believes all", factory=lambda o, s: Trusting()),
            OperatorSpec(name="fixer", description="fixes what it sees", factory=lambda o, s: Fixer())]


@pytest.fixture(scope="module")
def plugins():
    import sys

    found = Plugins.load()
    found.register(sys.modules[__name__], "test_operators")
    return found


def test_an_operator_registered_by_the_hook_is_found_with_its_options(plugins):
    assert {"trusting", "fixer"} <= set(plugins.names("operator"))
    assert isinstance(plugins.operator("fixer"), Fixer)


def test_a_trusting_operator_on_a_correct_domain_scores_right_both_times(plugins):
    d = load_scenario("sar-1")
    result = run_operator(plugins.pipeline("itags", "cemrs"), plugins.operator("trusting"), d, Truth(()))
    s = result.score
    assert (s.idp, s.ida, s.repairs, s.remaining, result.foils) == (1, 1, 0, 0, 0)


def test_the_fixer_repairs_a_wrong_trait_the_explanation_reveals(plugins):
    truth_d = load_scenario("sar-1")
    wrong = Entry("trait", "dumptruck", "forklift")
    corrupted = with_value(truth_d, wrong, 0.0)  # the dump truck "has no forklift"
    truth = Truth(((wrong, 1.0),))
    result = run_operator(plugins.pipeline("itags", "cemrs"), plugins.operator("fixer"), corrupted, truth)
    s = result.score
    assert s.injected == {"robot": 1, "task": 0, "speed": 0} and s.still_wrong["robot"] == 0
    assert s.percent("robot") == 0.0 and s.percent("task") is None
    assert (s.repairs, s.extraneous, s.ue, s.remaining) == (1, 0, 1.0, 0)
    assert s.idp == 1 and s.ida == 1  # said "wrong" when it was wrong, "right" once it was
    assert [step["step"] for step in result.log][:3] == ["assess", "foil", "repair"]


def test_the_explainer_revealing_nothing_leaves_the_error(plugins):
    truth_d = load_scenario("sar-1")
    wrong = Entry("trait", "dumptruck", "forklift")
    truth = Truth(((wrong, 1.0),))
    session = plugins.pipeline("itags", "cmaoe")
    result = run_operator(session, plugins.operator("fixer"), with_value(truth_d, wrong, 0.0), truth)
    assert result.score.percent("robot") == 100.0 and result.score.repairs == 0 and result.score.ida == 0
