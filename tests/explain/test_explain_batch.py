"""``cemrs explain --foils FILE``: many foils against one S, answered as JSON Lines."""

from __future__ import annotations

import json
import subprocess
from pathlib import Path

import pytest
from conftest import CEMRS, run_cli

FOILS = """\
# sar-1, as an operator's session might ask it
dumptruck1 -> D1

why is ambulance1 assigned to H1; D1 < D2
{"kind": "instead", "task": "D3", "replaced": "dumptruck1", "by": "ambulance1"}
["firetruck2 -> H1", {"kind": "order", "first": "H1", "second": "C1"}]
"""
# The same foils as --foil arguments, in the file's order (lines 2, 4, 5, 6).
SINGLE = [["dumptruck1 -> D1"], ["why is ambulance1 assigned to H1", "D1 < D2"],
          ["D3: dumptruck1 => ambulance1"], ["firetruck2 -> H1", "why is C1 before H1"]]


def _batch(tmp_path: Path, text: str, *args: str) -> subprocess.CompletedProcess[str]:
    path = tmp_path / "foils.txt"
    path.write_text(text)
    return run_cli("explain", "sar-1", "--foils", str(path), *args)


@pytest.mark.parametrize("explainer", ["cemrs", "cmaoe"])
def test_each_line_is_the_document_a_single_run_prints(tmp_path: Path, explainer: str) -> None:
    result = _batch(tmp_path, FOILS, "--explainer", explainer, "--no-timings")
    assert result.returncode == 0 and result.stderr == "", result.stderr
    lines = result.stdout.splitlines()
    assert len(lines) == len(SINGLE)
    for line, foil in zip(lines, SINGLE, strict=True):
        args = [a for q in foil for a in ("--foil", q)]
        single = run_cli("--explainer", explainer, "explain", "sar-1", *args, "--format", "json", "--no-timings")
        assert single.returncode == 0, single.stderr
        assert line == json.dumps(json.loads(single.stdout))  # the same document, on one line
        assert json.dumps(json.loads(line), indent=2) + "\n" == single.stdout  # byte for byte, re-indented
    answers = [json.loads(line) for line in lines]
    assert [a["explainer"] for a in answers] == [explainer] * 4
    if explainer == "cemrs":  # H1 without ambulance1 lacks a stretcher, D3 by ambulance1 capacity; C1 is before H1
        assert [a["feasible"] for a in answers] == [True, False, False, False]
    assert answers[2]["foil"] == [{"kind": "instead", "task": "D3", "replaced": "dumptruck1", "by": "ambulance1"}]


def test_s_is_planned_once_for_every_foil(tmp_path: Path) -> None:
    result = _batch(tmp_path, FOILS)
    assert result.returncode == 0, result.stderr
    answers = [json.loads(line) for line in result.stdout.splitlines()]
    assert len({a["stats"]["plan_seconds"] for a in answers}) == 1  # one S, timed once
    assert all(a["stats"]["explain_seconds"] > 0 for a in answers)
    assert all(a["system"] == answers[0]["system"] for a in answers)


def test_a_foil_that_fails_is_an_error_line_and_the_run_goes_on(tmp_path: Path) -> None:
    text = ("firetruck9 -> D1\n"            # no such robot
            "dumptruck1 -> D1\n"
            "D3: firetruck1 => ambulance1\n"  # firetruck1 does not do D3 in S
            '{"kind": "why", "robot": "dumptruck1"}\n'
            "# the last one is fine\n"
            "firetruck2 -> H1\n")
    result = _batch(tmp_path, text, "--no-timings")
    assert result.returncode == 2
    assert result.stderr == ("cemrs: error: 3 of 5 foils failed (lines 1, 3, 4); their lines on stdout carry "
                             "the error\n")
    lines = [json.loads(line) for line in result.stdout.splitlines()]
    assert [("error" in a, a.get("line")) for a in lines] == [(True, 1), (False, None), (True, 3), (True, 4),
                                                             (False, None)]
    assert lines[0] == {"scenario": "sar-1", "line": 1, "input": "firetruck9 -> D1",
                        "error": "foil 'firetruck9 -> D1': unknown robot 'firetruck9' (did you mean 'firetruck2'?); "
                                 "robots: dumptruck1, firetruck1, firetruck2, ambulance1"}
    assert lines[2]["error"] == ("foil 'D3: firetruck1 => ambulance1': firetruck1 is not assigned to D3; "
                                 "its coalition is [dumptruck1]")
    assert lines[3]["error"].startswith("the JSON question: it has no 'task'; kinds: why_not, why (robot, task)")
    assert lines[4]["foil"] == [{"kind": "why_not", "robot": "firetruck2", "task": "H1"}]


def test_foils_are_read_from_stdin_with_a_dash() -> None:
    result = subprocess.run([*CEMRS, "--format", "json", "explain", "sar-1", "--foils", "-", "--no-timings"],
                            input="  # one foil\n\n  dumptruck1 -> D1  \n", capture_output=True, text=True,
                            timeout=600)
    assert result.returncode == 0, result.stderr
    [answer] = [json.loads(line) for line in result.stdout.splitlines()]
    assert answer["foil"] == [{"kind": "why_not", "robot": "dumptruck1", "task": "D1"}]


def test_verify_checks_each_answer(tmp_path: Path) -> None:
    result = _batch(tmp_path, "dumptruck1 -> D1\nfiretruck2 -> H1\n", "--verify", "--no-timings")
    assert result.returncode == 0, result.stderr
    assert [json.loads(line)["verified"] for line in result.stdout.splitlines()] == [True, True]


@pytest.mark.parametrize(("text", "args", "error"), [
    ("dumptruck1 -> D1\n", ("--foil", "dumptruck1 -> D1"),
     "cemrs: error: give --foil or --foils, not both (see 'cemrs explain --help')"),
    ("dumptruck1 -> D1\n", ("--format", "text"),
     "cemrs: error: --foils answers in JSON Lines: leave out --format text (see 'cemrs explain --help')"),
    ("# nothing but a comment\n\n", (), "no foil in it (one per line; '#' starts a comment)"),
])
def test_bad_use_is_one_line_and_status_2(tmp_path: Path, text: str, args: tuple[str, ...], error: str) -> None:
    result = _batch(tmp_path, text, *args)
    assert result.returncode == 2 and result.stdout == ""
    assert result.stderr.endswith(error + "\n") and result.stderr.count("\n") == 1


def test_a_missing_file_or_no_foil_at_all_is_named(tmp_path: Path) -> None:
    missing = run_cli("explain", "sar-1", "--foils", str(tmp_path / "nope.txt"))
    assert missing.returncode == 2
    assert missing.stderr == f"cemrs: error: {tmp_path / 'nope.txt'}: foils file not found (no such file)\n"
    folder = run_cli("explain", "sar-1", "--foils", str(tmp_path))
    assert folder.returncode == 2 and folder.stderr.endswith("is a directory; the foils file must be a regular file\n")
    none = run_cli("explain", "sar-1")
    assert none.returncode == 2 and none.stderr == ("cemrs: error: give the foil: --foil FOIL (repeatable), or "
                                                    "--foils FILE of one foil per line (see 'cemrs explain --help')\n")


def test_an_infeasible_s_is_one_error_for_the_whole_run(tmp_path: Path) -> None:
    from cemrs_core.scenarios.loader import load_scenario, save_scenario

    scenario = tmp_path / "impossible.yaml"
    save_scenario(load_scenario("sar-2").with_requirement("D3", "capacity", 99999), scenario)
    (tmp_path / "foils.txt").write_text("firetruck1 -> D1\nfiretruck2 -> D1\n")
    result = run_cli("explain", str(scenario), "--foils", str(tmp_path / "foils.txt"))
    assert result.returncode == 2 and result.stdout == ""
    assert result.stderr.splitlines()[-1].startswith("cemrs: error: the system's solution is infeasible (D3 needs")


def test_the_user_guides_batch_session_is_what_cemrs_prints(tmp_path: Path) -> None:
    from conftest import ROOT

    guide = (ROOT / "docs" / "user-guide.md").read_text()
    block = guide.split("$ cat questions.txt\n", 1)[1].split("```", 1)[0]
    questions, rest = block.split("$ cemrs explain sar-1 --foils questions.txt --no-timings > answers.jsonl\n")
    error, _, shown = rest.partition("\n$ jq ")
    (tmp_path / "questions.txt").write_text(questions)
    result = run_cli("explain", "sar-1", "--foils", "questions.txt", "--no-timings", cwd=tmp_path)
    assert result.returncode == 2 and result.stderr == error + "\n"
    summary = [f"line {a['line']}: {a['error']}" if "error" in a else
               f"feasible={str(a['feasible']).lower()}: {a['text'].splitlines()[0]}"
               for a in map(json.loads, result.stdout.splitlines())]
    assert summary == shown.splitlines()[1:]
