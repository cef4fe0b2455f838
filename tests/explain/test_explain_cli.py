"""``cemrs explain`` with the CE-MRS explainer as a user runs it: text, JSON, options."""

from __future__ import annotations

import json

from conftest import run_cli


def explain_json(*args: str) -> dict:
    result = run_cli(*args, "--format", "json", "--no-timings")
    assert result.returncode == 0, result.stderr
    return json.loads(result.stdout)


def test_json_carries_every_factor_both_solutions_and_the_text() -> None:
    data = explain_json("explain", "sar-1", "--foil", "dumptruck1 -> D1", "--foil", "firetruck2 -> H1")
    assert data["explainer"] == "cemrs" and data["planner"] == "itags" and data["threshold"] == 0.1
    assert data["foil"] == [{"kind": "why_not", "robot": "dumptruck1", "task": "D1"},
                            {"kind": "why_not", "robot": "firetruck2", "task": "H1"}]
    assert data["feasible"] is True and data["infeasibility"] == []
    assert data["system"]["feasible"] and data["foil_solution"]["feasible"]
    assert "dumptruck1" in data["foil_solution"]["allocation"]["D1"]
    kinds = [f["kind"] for f in data["factors"]]
    assert kinds.count("makespan") == 1 and kinds.count("task_time") == 7 and kinds.count("robot_makespan") == 4
    assert {f["subject"] for f in data["factors"] if f["kind"] == "allocation"} == {"D1", "H1"}
    assert any(not f["critical"] for f in data["factors"])  # non-critical factors are carried too
    span = next(f for f in data["factors"] if f["kind"] == "makespan")
    assert span["system"] == data["system"]["makespan"] and span["foil"] == data["foil_solution"]["makespan"]
    assert "D1 needs capacity 1150, an arm and a forklift." in data["text"].splitlines()
    # the segments are the text, each value of D marked with its entry (the console's chips)
    assert "".join(seg["text"] for seg in data["segments"]) == data["text"]
    assert {"text": "capacity 1150", "entry": "tasks.D1.requires.capacity"} in data["segments"]
    assert data["details"]["trait_order"] == ["capacity", "stretcher", "arm", "forklift"]


def test_json_of_an_infeasible_foil_names_each_cause() -> None:
    data = explain_json("explain", "sar-1", "--foil", "D3: dumptruck1 => ambulance1", "--foil", "why is C1 before H1")
    assert data["feasible"] is False and data["foil_solution"] is None and data["factors"] == []
    assert data["infeasibility"] == [
        {"kind": "trait_deficit", "task": "D3", "trait": "capacity", "required": 4200.0, "provided": 2500.0,
         "coalition": ["ambulance1"]},
        {"kind": "trait_deficit", "task": "D3", "trait": "forklift", "required": 1.0, "provided": 0.0,
         "coalition": ["ambulance1"]},
        {"kind": "precedence", "before": "C1", "after": "H1", "cycle": None},
    ]
    assert data["details"]["foil_allocation"]["D3"] == ["ambulance1"]
    assert data["details"]["orders"] == [["H1", "C1"]]


def test_explain_seconds_is_reported_for_the_foil_alone() -> None:
    result = run_cli("explain", "sar-1", "--foil", "dumptruck1 -> D1", "--format", "json")
    stats = json.loads(result.stdout)["stats"]
    assert 0 < stats["explain_seconds"] and 0 < stats["plan_seconds"]


def test_threshold_option_changes_what_is_critical() -> None:
    loose = explain_json("-Z", "10", "explain", "sar-1", "--foil", "dumptruck1 -> D1")
    assert [f["kind"] for f in loose["factors"] if f["critical"]] == ["allocation"]
    assert loose["threshold"] == 10.0
    assert loose["text"].startswith("Your plan takes about as long as the system's: ")
    assert ", within the 1000% threshold." in loose["text"]
    assert not [x for x in loose["text"].splitlines()
                if x.startswith("  ") and (" is done " in x or " takes " in x or " starts " in x)]  # no time line


def test_same_input_gives_byte_identical_output() -> None:
    args = ("explain", "sar-2", "--foil", "firetruck2 -> D3", "--foil", "D2 < D1", "--format", "json",
            "--no-timings")
    first, second = run_cli(*args), run_cli(*args)
    assert first.returncode == 0 and first.stdout == second.stdout


def test_text_output_states_the_questions_then_the_explanation() -> None:
    result = run_cli("explain", "sar-1", "--foil", "why is dumptruck1 not assigned to D1")
    assert result.returncode == 0, result.stderr
    out = result.stdout.splitlines()
    assert out[0] == "Q: Why is dumptruck1 not assigned to D1?"
    assert out[1].startswith("Your plan takes ")
    assert out[1].endswith(" longer than the system's: 48.6 against 40.4 min.")


def test_a_false_premise_is_a_one_line_error() -> None:
    result = run_cli("explain", "sar-1", "--foil", "D3: ambulance1 => firetruck1")
    assert result.returncode == 2 and "Traceback" not in result.stderr
    assert "ambulance1 is not assigned to D3" in result.stderr


def test_a_foil_of_more_than_100_questions_is_refused_with_the_numbers() -> None:
    # checking the asked orders grows with their square: 5000 took 42 s before any planner call
    asks = [a for _ in range(101) for a in ("--foil", "dumptruck1 -> D1")]
    for explainer in ("cemrs", "cmaoe"):
        result = run_cli("--explainer", explainer, "explain", "sar-1", *asks)
        assert result.returncode == 2 and result.stdout == ""
        assert result.stderr.strip() == "cemrs: error: a foil of 101 questions; at most 100 are answered together"
    assert run_cli("explain", "sar-1", *asks[:200]).returncode == 0  # 100 are answered
