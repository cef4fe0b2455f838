"""`cemrs import-itags`, and `plan` / `explain` reading ITAGS problem files directly,
as a user runs them (a fresh process, the real ITAGS planner)."""

from __future__ import annotations

import json
import subprocess
from collections.abc import Callable
from pathlib import Path
from typing import Any

import pytest
import yaml
from import_problems import fresh_problem, peers_or_skip, write_problem

from cemrs_core.scenarios.loader import load_scenario
from cemrs_itags.fileimport.importer import import_itags

Cli = Callable[..., subprocess.CompletedProcess[str]]
SURVIVOR_TRAITS = "aerial,speed,payload,water,construction"


def test_import_writes_a_scenario_that_loads_back_the_same(tmp_path: Path, cli: Cli) -> None:
    problem = fresh_problem()
    path = write_problem(tmp_path, problem)
    out = tmp_path / "out" / "scenario.yaml"
    out.parent.mkdir()
    proc = cli("import-itags", str(path), "-o", str(out), "--traits", "aerial,speed,payload")
    assert proc.returncode == 0, proc.stderr
    assert "tasks[0] lift -> lift_1" in proc.stderr and "tasks[2] lift -> lift_2" in proc.stderr
    saved = yaml.safe_load(out.read_text())
    assert saved["format"] == 1 and saved["traits"] == ["aerial", "speed", "payload"]
    assert saved["robot_types"]["Drone"]["aerial"] is True
    assert load_scenario(out) == import_itags(path, traits=["aerial", "speed", "payload"]).domain


def test_import_to_stdout(tmp_path: Path, cli: Cli) -> None:
    problem = fresh_problem()
    proc = cli("import-itags", str(write_problem(tmp_path, problem)))
    assert proc.returncode == 0, proc.stderr
    data = yaml.safe_load(proc.stdout)
    assert data["map"] == {"grid": str((tmp_path / "maps" / "block.yaml").resolve())}
    assert [t["name"] for t in data["tasks"]] == ["lift_1", "scan", "lift_2"]


def test_import_errors_are_one_line_with_status_2(tmp_path: Path, cli: Cli) -> None:
    problem = fresh_problem()
    problem["species"][1]["mp_index"] = 4
    proc = cli("import-itags", str(write_problem(tmp_path, problem)))
    assert proc.returncode == 2
    assert proc.stderr.strip().count("\n") == 0
    assert "species[1] (Drone).mp_index: index 4 does not exist: motion_planners has 2 entries" in proc.stderr


def test_plan_reads_the_problem_file_directly(tmp_path: Path, cli: Cli) -> None:
    problem = fresh_problem()
    proc = cli("--format", "json", "plan", str(write_problem(tmp_path, problem)))
    assert proc.returncode == 0, proc.stderr
    solution = json.loads(proc.stdout)["solution"]
    assert solution["feasible"]
    assert set(solution["allocation"]) == {"lift_1", "scan", "lift_2"}
    assert solution["allocation"]["scan"] == ["drone0"]  # only the drone has trait 0
    # lift_2 follows scan and lift_1
    tasks = solution["tasks"]
    assert tasks["lift_2"]["start"] >= max(tasks["scan"]["finish"], tasks["lift_1"]["finish"]) - 1e-6


def _plan_and_explain(cli: Cli, path: Path, *extra: str) -> tuple[dict[str, Any], dict[str, Any]]:
    proc = cli("--format", "json", "plan", str(path), *extra)
    assert proc.returncode == 0, proc.stderr
    plan = json.loads(proc.stdout)
    solution = plan["solution"]
    assert solution["feasible"]
    task, coalition = next(iter(solution["allocation"].items()))
    robot = next(r for r in solution["robots"] if r not in coalition)
    proc = cli("--format", "json", "explain", str(path), "--foil", f"{robot} -> {task}", *extra)
    assert proc.returncode == 0, proc.stderr
    explained = json.loads(proc.stdout)
    assert explained["foil"] == [{"kind": "why_not", "robot": robot, "task": task}]
    assert explained["system"]["makespan"] == pytest.approx(solution["makespan"])
    assert explained["text"].strip()
    return plan, explained


def test_survivor_6r20t_plans_and_explains(cli: Cli) -> None:
    peers = peers_or_skip()
    plan, explained = _plan_and_explain(cli, peers / "itags-survivor-6r20t.json")
    solution = plan["solution"]
    assert len(solution["robots"]) == 6 and len(solution["tasks"]) == 20
    for before, after in [("exstinguishFire_1", "repairBuilding_1"), ("exstinguishFire_2", "repairBuilding_5"),
                          ("exstinguishFire_3", "repairBuilding_10")]:
        assert solution["tasks"][after]["start"] >= solution["tasks"][before]["finish"] - 1e-6
    assert any(f["kind"] == "makespan" for f in explained["factors"])


def test_polypixel_10r20t_plans_and_explains(cli: Cli) -> None:
    peers = peers_or_skip()
    plan, _ = _plan_and_explain(cli, peers / "qitags-polypixel-10r20t.json")
    solution = plan["solution"]
    assert len(solution["robots"]) == 10 and len(solution["tasks"]) == 20
    assert all(solution["allocation"][t] for t in solution["tasks"])  # every task, task0 (no requirement) too
    legs = [leg for r in solution["robots"].values() for leg in r["legs"]]
    assert all(len(leg["path"]) <= 2 for leg in legs)  # free space: straight lines


def test_import_never_overwrites_a_file_without_force(tmp_path: Path, cli: Cli) -> None:
    path = write_problem(tmp_path, fresh_problem())
    out = tmp_path / "mine.yaml"
    out.write_text("# the user's own scenario\n")
    proc = cli("import-itags", str(path), "-o", str(out))
    assert proc.returncode == 2 and "exists; give --force to overwrite it" in proc.stderr
    assert out.read_text() == "# the user's own scenario\n"  # nothing the user had is lost
    forced = cli("import-itags", str(path), "-o", str(out), "--force")
    assert forced.returncode == 0, forced.stderr
    assert load_scenario(out).robots
