"""Helpers of the diagnose tests: sar-1 with errors injected by hand, the plans they give, and
the foil an operator who expects the true plan would ask.

(Not a conftest.py: tests elsewhere import ``conftest`` by name, so this folder must not
shadow it.) Plans are cached: each costs as much as many completes.
"""

from __future__ import annotations

from functools import cache
from pathlib import Path

from cemrs_core.app import Diagnosis, diagnose
from cemrs_core.app.manager import Plugins
from cemrs_core.app.pipeline import Pipeline
from cemrs_core.plugin import Domain, Entry, Question, Solution, Why, WhyNot, load_scenario, save_scenario, with_value

FIRETRUCK_SPEED = Entry("speed", "firetruck")  # 7 m/s; halved, the fire trucks lose C1 to the ambulance
FIRETRUCK_ARM = Entry("trait", "firetruck", "arm")  # 1; without it no fire truck can clear debris
D1_CAPACITY = Entry("requirement", "D1", "capacity")  # 1150; at 4600 a fire truck alone cannot carry D1
ERRORS: dict[str, tuple[tuple[Entry, float], ...]] = {
    "speed": ((FIRETRUCK_SPEED, 3.5),),
    "trait": ((FIRETRUCK_ARM, 0.0),),
    "requirement": ((D1_CAPACITY, 4600.0),),
    # two errors on different tasks and traits: no single change can undo both
    "two": ((Entry("requirement", "D1", "stretcher"), 1.0), (Entry("requirement", "H1", "forklift"), 1.0)),
    # a crawling dump truck: S changes, yet the expected plan is no longer than S under this D
    "slow": ((Entry("speed", "dumptruck"), 1.0),),
    # three stretchers for D1: the whole team has one, so no plan exists
    "infeasible": ((Entry("requirement", "D1", "stretcher"), 3.0),),
}


@cache
def plugins() -> Plugins:
    return Plugins.load(strict=True)


def fresh_pipeline() -> Pipeline:
    """A pipeline of its own: a planner with an empty path cache."""
    return plugins().pipeline("itags", None)


@cache
def sar1() -> Domain:
    return load_scenario("sar-1")


@cache
def true_plan() -> Solution:
    return fresh_pipeline().plan(sar1())


@cache
def corrupted(name: str) -> Domain:
    out = sar1()
    for entry, wrong in ERRORS[name]:
        out = with_value(out, entry, wrong)
    return out


@cache
def system(name: str) -> tuple[Pipeline, Solution]:
    """S for the corrupted domain, with the pipeline that planned it (its paths cached)."""
    work = fresh_pipeline()
    return work, work.plan(corrupted(name))


def expecting_the_true_plan(s: Solution) -> list[Question]:
    """The questions that turn S's coalitions into those of the true plan, task by task."""
    out: list[Question] = []
    for task, want in true_plan().allocation.items():
        have = s.allocation[task]
        out += [WhyNot(robot=r, task=task) for r in want if r not in have]
        out += [Why(robot=r, task=task) for r in have if r not in want]
    return out


def short_form(q: Question) -> str:
    """The question as ``--foil`` reads it."""
    if isinstance(q, WhyNot):
        return f"{q.robot} -> {q.task}"
    assert isinstance(q, Why)
    return f"{q.robot} -/-> {q.task}"


@cache
def diagnosed(name: str) -> Diagnosis:
    """The diagnosis of the foil expecting the true plan, as ``cemrs diagnose`` makes it by
    default: the best few asked of plan(D') (whether the planner would choose the foil)."""
    work, s = system(name)
    questions = expecting_the_true_plan(s) if s.feasible else []
    return diagnose(work, corrupted(name), s, questions)


def write(name: str, folder: Path) -> Path:
    path = folder / f"{name}.yaml"
    save_scenario(corrupted(name), path)
    return path
