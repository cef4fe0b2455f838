"""The human operator on sar-1: the expectant strategy with misses and slips, seeded."""

from __future__ import annotations

from typing import Any

import pytest
from operators_support import NO_FORKLIFT, THREE, corrupt, pipeline, plugins

from cemrs_core.app import RunResult, run_operator
from cemrs_core.plugin import OptionError
from cemrs_operators import Human, HumanOptions


def run(seed: int, **options: Any) -> RunResult:
    corrupted, truth = corrupt(*THREE)
    operator = plugins().operator("human", {k: str(v) for k, v in options.items()}, seed=seed)
    return run_operator(pipeline("cemrs"), operator, corrupted, truth)


def test_its_defaults_are_the_documented_ones() -> None:
    defaults = HumanOptions()
    assert (defaults.notice, defaults.extraneous, defaults.patience) == (0.8, 0.1, 20)
    human = plugins().operator("human", {"notice": "0.5"}, seed=4)
    assert isinstance(human, Human) and (human.notice, human.extraneous, human.seed) == (0.5, 0.1, 4)


def test_the_same_seed_gives_the_same_run() -> None:
    first, again = run(7), run(7)
    assert first.log == again.log and first.score == again.score


def test_different_seeds_give_different_runs() -> None:
    logs = [run(seed).log for seed in range(4)]
    assert len({repr(log) for log in logs}) > 1


def test_a_human_who_notices_all_and_never_slips_acts_as_the_expectant_operator() -> None:
    corrupted, truth = corrupt(*THREE)
    expectant = run_operator(pipeline("cemrs"), plugins().operator("expectant"), corrupted, truth)
    assert run(5, notice=1, extraneous=0).log == expectant.log


def test_a_slip_is_scored_as_an_extraneous_repair() -> None:
    corrupted, truth = corrupt((NO_FORKLIFT, 0.0))
    operator = plugins().operator("human", {"notice": "1", "extraneous": "1", "patience": "1"}, seed=0)
    result = run_operator(pipeline("cemrs"), operator, corrupted, truth)
    s = result.score
    assert result.foils == 1 and s.repairs == 2 and s.extraneous == 1
    assert s.percent("robot") == 0.0 and s.introduced == 1  # the error fixed, a new one made
    fix, slip = [step for step in result.log if step["step"] == "repair"]
    assert fix["entry"] == NO_FORKLIFT.path and fix["after"] == 1.0
    shown = {r["entry"]: r["value"] for r in result.log[1]["revealed"]}
    assert shown[slip["entry"]] == slip["before"] != slip["after"]  # a right value it was shown, spoiled


@pytest.mark.parametrize(("options", "named"), [
    ({"attention": "0.5"}, "attention"),
    ({"notice": "1.5"}, "notice"),
    ({"extraneous": "-0.1"}, "extraneous"),
])
def test_bad_options_are_refused_naming_the_option(options: dict[str, str], named: str) -> None:
    with pytest.raises(OptionError, match=f"operator 'human'.*'{named}'"):
        plugins().operator("human", options)
