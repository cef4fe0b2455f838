"""How diagnose ranks the changes it finds, and how it words them, as an operator reads them:
those the planner would choose first, then by the session's questions each explains, then by
size; a single change as the range of values that succeed."""

from __future__ import annotations

import json
from functools import cache
from pathlib import Path

from conftest import run_cli
from diagnose_support import corrupted, diagnosed, fresh_pipeline, plugins

from cemrs_core.app import Diagnosis, diagnose
from cemrs_core.app.pipeline import Pipeline
from cemrs_core.plugin import (
    Domain,
    Entry,
    Question,
    Solution,
    Why,
    WhyNot,
    load_scenario,
    parse_question,
    save_scenario,
    with_value,
)

FIRETRUCK_SPEED = Entry("speed", "firetruck")
AMBULANCE_SPEED = Entry("speed", "ambulance")


@cache
def fast_firetrucks() -> Domain:
    """sar-3 with the fire trucks' speed entered as 21 m/s; truly 7 (the issue's injected error)."""
    return with_value(load_scenario("sar-3"), FIRETRUCK_SPEED, 21.0)


@cache
def sar3_pipeline() -> tuple[Pipeline, Solution]:
    work = fresh_pipeline()
    return work, work.plan(fast_firetrucks())


def expected_questions() -> list[Question]:
    """What an operator who knows sar-3's true plan asks about S under the wrong speed."""
    _, s = sar3_pipeline()
    truth = fresh_pipeline().plan(load_scenario("sar-3"))
    out: list[Question] = []
    for task, want in truth.allocation.items():
        have = s.allocation[task]
        out += [WhyNot(robot=r, task=task) for r in want if r not in have]
        out += [Why(robot=r, task=task) for r in have if r not in want]
    return out


@cache
def sar3(also: tuple[str, ...] = ()) -> Diagnosis:
    work, s = sar3_pipeline()
    domain = fast_firetrucks()
    return diagnose(work, domain, s, expected_questions(),
                    also=[[parse_question(q, domain) for q in foil.split(";")] for foil in also])


def words(d: Diagnosis, domain: Domain) -> list[str]:
    return plugins().renderer("en").render("diagnosis", **d.values(domain)).splitlines()


def test_the_wrong_speed_ranks_first_as_a_range_that_holds_the_true_speed() -> None:
    d = sar3()
    best = d.best[0]
    assert [ch.entry for ch in best.changes] == [FIRETRUCK_SPEED] and best.chosen is True
    assert best.span is not None and best.span.low is None and best.span.contains(7.0)
    # the ambulance a little faster would do too, a smaller change, but it bears on fewer questions
    ambulance = next(c for c in d.best if [ch.entry for ch in c.changes] == [AMBULANCE_SPEED])
    assert ambulance.least < best.least and (ambulance.answers or 0) < (best.answers or 0)
    high = best.span.to_json()["high_shown"]
    assert high is not None and best.span.high is not None and high <= best.span.high
    lines = words(d, fast_firetrucks())
    assert lines[0] == (f"1. If firetruck's speed were at most {high:g} m/s instead of 21 m/s, your plan would take "
                        f"no longer than the system's; at {best.changes[0].new:g} m/s the planner would choose your "
                        f"plan. It explains {best.answers} of your {len(expected_questions())} questions.")
    text = "\n".join(lines)
    assert "robot_types" not in text and "--" not in text and "rather than" not in text


def test_a_change_that_makes_another_question_of_the_session_win_explains_it_too() -> None:
    alone, together = sar3(), sar3(("B1: firetruck1 => ambulance1", "dumptruck1 -> D3"))
    assert [a.used for a in together.also] == [True, False]  # dumptruck1 does D3 in S: nothing to ask
    assert together.also[1].note == "asks nothing new of S"
    best = together.best[0]
    assert [ch.entry for ch in best.changes] == [FIRETRUCK_SPEED] and best.answered == (0,)
    assert best.answers == (alone.best[0].answers or 0) + 1
    asked = len(expected_questions()) + 1
    assert words(together, fast_firetrucks())[0].endswith(f" It explains {best.answers} of your {asked} questions.")


def test_the_planner_choosing_your_plan_ranks_before_a_change_that_explains_more() -> None:
    d = diagnosed("requirement")
    lowered, raised = d.best[0], d.best[1]
    assert lowered.chosen is True and raised.chosen is False
    assert (lowered.answers or 0) < (raised.answers or 0)


def test_among_changes_the_planner_would_not_choose_more_questions_rank_before_a_smaller_change() -> None:
    d = diagnosed("speed")
    unchosen = [c for c in d.best if c.chosen is False]
    assert [c.answers for c in unchosen] == sorted((c.answers for c in unchosen), reverse=True)
    capacity = next(c for c in unchosen if c.changes[0].entry == Entry("trait", "ambulance", "capacity"))
    assert any(c.least > capacity.least and (c.answers or 0) > (capacity.answers or 0)
               for c in unchosen[:unchosen.index(capacity)])


def test_amount_ranges_are_exact_and_keep_their_strict_ends() -> None:
    d = diagnosed("speed")
    capacity = next(c for c in d.best if c.changes[0].entry == Entry("trait", "ambulance", "capacity"))
    span = capacity.span
    assert span is not None and span.exact and span.high == 2000 and span.high_strict and not span.contains(2000)
    shown = next(c["range"] for c in d.values(corrupted("speed"))["best"]
                 if c["changes"][0]["entry"] == "robot_types.ambulance.traits.capacity")
    assert (shown["low_shown"], shown["high_shown"], shown["high_strict"]) == (span.low, 2000, True)


def test_cemrs_diagnose_takes_the_session_s_other_foils(tmp_path: Path) -> None:
    path = tmp_path / "fast.yaml"
    save_scenario(fast_firetrucks(), path)
    foils = [a for q in expected_questions() for a in ("--foil", _short(q))]
    got = run_cli("diagnose", str(path), *foils, "--also-foil", "B1: firetruck1 => ambulance1",
                  "--format", "json", "--no-timings")
    assert got.returncode == 0, got.stderr
    data = json.loads(got.stdout)
    assert [a["used"] for a in data["also"]] == [True]
    best = next(c for c in data["candidates"] if c["success"])
    assert best["changes"][0]["entry"] == "robot_types.firetruck.speed" and best["answered"] == [0]
    assert best["range"]["high_shown"] is not None and best["range"]["low"] is None
    assert "robot_types" not in data["text"]


def _short(q: Question) -> str:
    assert isinstance(q, WhyNot | Why)
    return f"{q.robot} -> {q.task}" if isinstance(q, WhyNot) else f"{q.robot} -/-> {q.task}"
