"""Helpers for the bench tests: the cemrs command in this process, and planners a test installs."""

from __future__ import annotations

import csv
from dataclasses import dataclass
from pathlib import Path

import pytest

from cemrs_core.cli.main import main


@dataclass
class Ran:
    code: int
    out: str
    err: str


def cemrs(capsys: pytest.CaptureFixture[str], *args: str) -> Ran:
    """``cemrs ARGS`` through the real entry point (errors become one line and exit 2)."""
    capsys.readouterr()
    try:
        main(list(args))
        code = 0
    except SystemExit as exc:
        code = int(exc.code or 0)
    captured = capsys.readouterr()
    return Ran(code, captured.out, captured.err)


def error_line(ran: Ran) -> str:
    """The error a user reads: exactly one line on stderr starting with 'cemrs: error:'."""
    lines = [ln for ln in ran.err.splitlines() if ln.startswith("cemrs: error:")]
    assert ran.code == 2 and len(lines) == 1 and "Traceback" not in ran.err, ran
    return lines[0]


def rows(folder: Path) -> list[dict[str, str]]:
    with (folder / "runs.csv").open(encoding="utf-8") as f:
        return list(csv.DictReader(f))


# Planners that misbehave, installed as a third party's would be (conftest.install_dist):
# one whose plan claims half its makespan, one that raises, one that never answers.
BAD_PLANNERS = '''
import time
from cemrs_core.plugin import Allocation, PlannerSpec, hookimpl, schedule_allocation


class Team:
    """Every robot on every task, one task after another: a real plan."""

    def __init__(self, mode):
        self.mode = mode

    def plan(self, domain):
        if self.mode == "raises":
            raise RuntimeError("the planner fell over")
        if self.mode == "waits" and domain.name != "cemrs-bench-warm-up":  # it hangs on every real problem
            time.sleep(600)
        team = Allocation({t.name: [r.name for r in domain.robots] for t in domain.tasks}, domain)
        s = schedule_allocation(domain, team)
        return s.model_copy(update={"makespan": s.makespan / 2}) if self.mode == "halves" else s

    def complete(self, domain, allocation, orders=None):
        return schedule_allocation(domain, allocation, orders or ())


@hookimpl
def cemrs_planners():
    return [PlannerSpec(name=mode, description=f"team planner that {mode}", factory=lambda o, s, m=mode: Team(m))
            for mode in ("team", "halves", "raises", "waits")]
'''
