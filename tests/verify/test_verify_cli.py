"""``cemrs explain --verify`` as a user runs it: the JSON says whether the answer verifies."""

from __future__ import annotations

import json
import re
from pathlib import Path

from conftest import run_cli

OFF = {"CEMRS_VERIFY": "0"}  # the suite verifies every answer itself; here the command must report


def test_verify_says_true_for_both_built_in_explainers() -> None:
    for explainer in ("cemrs", "cmaoe"):
        result = run_cli("--explainer", explainer, "explain", "sar-1", "--foil", "dumptruck1 -> D1", "--verify",
                         "--format", "json", env=OFF)
        assert result.returncode == 0, result.stderr
        data = json.loads(result.stdout)
        assert data["verified"] is True and "mismatches" not in data
        assert data["claims"] and data["stats"]["verify_seconds"] >= 0
    text = run_cli("explain", "sar-1", "--foil", "D3: dumptruck1 => ambulance1", "--verify", env=OFF)
    assert text.returncode == 0
    (said,) = text.stderr.splitlines()  # it says so when it verifies, and stdout stays the answer
    assert re.fullmatch(r"cemrs: the explanation verifies: \d+ claims re-derived from D, S and S', and every "
                        r"number in the text is one of them", said), said
    assert "verifies" not in text.stdout


def _wrong_schedule(tmp_path: Path) -> Path:
    """A template that states S' a minute longer than it is."""
    (tmp_path / "cemrs_schedule.j2").write_text(
        "User's solution takes {{ (makespan.foil + 60)|minutes }} minutes\n", encoding="utf-8")
    return tmp_path


def test_verify_lists_each_mismatch_of_a_wrong_template(tmp_path: Path) -> None:
    args = ("--template-dir", str(_wrong_schedule(tmp_path)), "explain", "sar-1", "--foil", "dumptruck1 -> D1",
            "--verify")
    result = run_cli(*args, "--format", "json", "--no-timings", env=OFF)
    assert result.returncode == 0, result.stderr
    data = json.loads(result.stdout)
    shown = f"{(data['foil_solution']['makespan'] + 60) / 60:.2f}"
    assert data["verified"] is False
    assert data["mismatches"] == [f"the text shows {shown} and no claim states it: "
                                  f"\"User's solution takes {shown} minutes\""]
    assert "verify_seconds" not in data["stats"]  # --no-timings
    text = run_cli(*args, env=OFF)
    assert text.returncode == 0
    assert text.stderr.strip() == f"cemrs: the explanation does not verify: {data['mismatches'][0]}"


def test_with_cemrs_verify_set_a_wrong_answer_is_an_error(tmp_path: Path) -> None:
    result = run_cli("--template-dir", str(_wrong_schedule(tmp_path)), "explain", "sar-1", "--foil",
                     "dumptruck1 -> D1", env={"CEMRS_VERIFY": "1"})
    assert result.returncode == 2 and "Traceback" not in result.stderr
    assert "explainer 'cemrs' states what D, S and S' do not give" in result.stderr


def test_without_verify_the_json_has_no_verdict() -> None:
    result = run_cli("explain", "sar-1", "--foil", "dumptruck1 -> D1", "--format", "json", env=OFF)
    data = json.loads(result.stdout)
    assert "verified" not in data and "mismatches" not in data
    assert {c["quantity"] for c in data["claims"]} >= {"makespan", "makespan_change", "entry"}
