"""The improvement phase's chains side by side: forked jobs, and the plans they give."""

from __future__ import annotations

import os
import time

import pytest

from cemrs_core.scenarios.generate import sar_problem
from cemrs_core.testing import check_solution
from cemrs_itags.options import ItagsOptions
from cemrs_itags.planner import ItagsPlanner
from cemrs_itags.search.chains import Forked

PARENT = os.getpid()


def _where() -> tuple[str, int]:
    return "done", os.getpid()


def _fails_in_a_child() -> int:
    if os.getpid() != PARENT:
        raise RuntimeError("a child that breaks")
    return 42


def test_a_forked_job_runs_in_a_child_and_returns_its_result() -> None:
    what, pid = Forked(_where).result()
    assert what == "done" and pid != os.getpid()


def test_a_job_runs_here_when_the_child_fails_or_fork_is_missing(monkeypatch: pytest.MonkeyPatch) -> None:
    assert Forked(_fails_in_a_child).result() == 42
    monkeypatch.delattr(os, "fork")
    assert Forked(_where).result() == ("done", os.getpid())


def test_cancel_stops_a_running_child() -> None:
    fork = Forked(lambda: time.sleep(60))
    pid = fork._child[0] if fork._child else None
    assert pid is not None
    started = time.perf_counter()
    fork.cancel()
    assert time.perf_counter() - started < 5
    with pytest.raises(ChildProcessError):
        os.waitpid(pid, os.WNOHANG)  # reaped: no zombie left behind


def test_two_chains_give_the_same_plan_forked_or_not_and_beat_one(monkeypatch: pytest.MonkeyPatch) -> None:
    # on this 10x20 problem the chain from the default plan ends 1.8 % shorter than the
    # chain from the searched allocation, which is all one chain has
    d = sar_problem(10, 20, 2)
    forked = ItagsPlanner(ItagsOptions()).plan(d)
    one = ItagsPlanner(ItagsOptions(improve_chains=1)).plan(d)
    monkeypatch.delattr(os, "fork")
    here = ItagsPlanner(ItagsOptions()).plan(d)
    assert forked.allocation == here.allocation and forked.makespan == here.makespan
    assert forked.stats["improve_chains"] == 2 and forked.stats["improve_best_chain"] == 1
    assert check_solution(d, forked) == []
    assert forked.makespan is not None and one.makespan is not None
    assert forked.makespan < one.makespan * 0.99
    assert "improve_chains" not in one.stats


def test_a_small_problem_runs_one_chain() -> None:
    # CP-SAT takes problems of at most ten tasks whole: a second chain would add nothing
    sol = ItagsPlanner(ItagsOptions()).plan(sar_problem(4, 7, 0))
    assert "improve_chains" not in sol.stats
