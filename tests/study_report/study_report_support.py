"""Helpers of the report and ablation tests: hand-made runs (two explainers, three seeds, one
operator), and the cemrs command in this process as a user sees it.

(Not a conftest.py: tests elsewhere import ``conftest`` by name, so this folder must not
shadow it.)"""

from __future__ import annotations

from dataclasses import dataclass

import pytest

from cemrs_core.app import RunRow
from cemrs_core.cli.main import main


def row(explainer: str, seed: int, *, robot: int = 0, task: int = 0, speed: int = 0,
        left: tuple[int, int, int] = (0, 0, 0), introduced: int = 0, repairs: int = 0, extraneous: int = 0,
        idp: int = 1, ida: int = 1, foils: int = 3, scenario: str = "sar-1", kind: str = "mixed",
        operator: str = "expectant", threshold: float = 0.1, words: float | None = 40.0,
        critical: float | None = 2.0, error: str = "", fixed_after: str = "") -> RunRow:
    """A RunRow as cemrs_core.app.scoring would score it: ``left`` is still-wrong robot, task, speed errors;
    ``fixed_after`` the injected errors right after 0 .. foils questions ("0;2;5")."""
    counts = (robot, task, speed)
    pct = [None if n == 0 else 100.0 * k / n for n, k in zip(counts, left, strict=True)]
    fixed = sum(counts) - sum(left)
    return RunRow(scenario, kind, explainer, operator, seed, threshold,
                  robot, task, speed, pct[0], pct[1], pct[2], sum(left) + introduced, introduced, repairs,
                  extraneous, repairs / fixed if fixed > 0 else None, idp, ida, foils, words, critical, error=error,
                  fixed_after=fixed_after)


def sample_rows() -> list[RunRow]:
    """cemrs fixes most errors; cmaoe leaves every robot-trait error and makes wasted repairs.

    Per run (injected 2 robot, 2 task, 1 speed = 5):
      cemrs s0: left (0,0,0)  fixed 100%  repairs 5 extraneous 0
      cemrs s1: left (1,0,0)  fixed  80%  repairs 5 extraneous 1
      cemrs s2: left (0,1,1)  fixed  60%  repairs 4 extraneous 1
      cmaoe s0: left (2,1,0)  fixed  40%  repairs 6 extraneous 4
      cmaoe s1: left (2,2,1)  fixed   0%  repairs 3 extraneous 3
      cmaoe s2: left (2,0,1)  fixed  40%  repairs 5 extraneous 3
    plus one run per explainer on a scenario without errors. Each asks 3 questions; errors right
    after 0, 1, 2, 3 of them: cemrs 0;3;5;5, 0;2;3;4, 0;1;3;3; cmaoe 0;1;1;2, 0;0;1;0, 0;0;2;2.
    """
    out = []
    spec = {"cemrs": [((0, 0, 0), 5, 0, 1, "0;3;5;5"), ((1, 0, 0), 5, 1, 0, "0;2;3;4"),
                      ((0, 1, 1), 4, 1, 0, "0;1;3;3")],
            "cmaoe": [((2, 1, 0), 6, 4, 0, "0;1;1;2"), ((2, 2, 1), 3, 3, 1, "0;0;1;0"),
                      ((2, 0, 1), 5, 3, 0, "0;0;2;2")]}
    for explainer, runs in spec.items():
        for seed, (left, repairs, extraneous, ida, fixed_after) in enumerate(runs):
            out.append(row(explainer, seed, robot=2, task=2, speed=1, left=left, repairs=repairs,
                           extraneous=extraneous, introduced=0, ida=ida, idp=1 if seed else 0, fixed_after=fixed_after))
        out.append(row(explainer, 0, scenario="sar-2", kind="none", idp=1, ida=1, foils=0, words=None,
                       critical=None, fixed_after="0"))
    return out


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
    assert ran.code == 2 and len(lines) == 1, ran
    return lines[0]
