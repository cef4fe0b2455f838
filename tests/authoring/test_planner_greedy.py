"""The greedy example in docs/ is a real planner plugin: installed, discovered, used by name."""

from __future__ import annotations

import ast
import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
from conftest import ROOT, run_cli

EXAMPLE = ROOT / "docs" / "examples" / "planner_greedy"
PACKAGE = EXAMPLE / "cemrs_greedy"


@pytest.fixture(scope="module")
def greedy(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, dict[str, str]]:
    """pip-install the example (from a copy, so the repo stays clean) into a folder:
    the copied sources and the environment that puts the folder on the path."""
    work = tmp_path_factory.mktemp("greedy")
    source = work / "src"
    shutil.copytree(EXAMPLE, source, ignore=shutil.ignore_patterns("build", "*.egg-info", "__pycache__"))
    site = work / "site"
    result = subprocess.run(
        [sys.executable, "-m", "pip", "install", "--no-deps", "--no-input",
         "--target", str(site), str(source)],
        capture_output=True, text=True, timeout=600, cwd=work,
    )
    assert result.returncode == 0, result.stdout + result.stderr
    noise = [ln for ln in (result.stdout + result.stderr).splitlines()
             if "warn" in ln.lower() and "Location 'file:" not in ln]  # the machine's pip index config
    assert noise == [], "\n".join(noise)
    assert (site / "cemrs_greedy" / "planner.py").is_file()
    return source, {"PYTHONPATH": os.pathsep.join([str(site), os.environ.get("PYTHONPATH", "")])}


def test_cemrs_plugins_lists_greedy_from_its_distribution(greedy: tuple[Path, dict[str, str]]) -> None:
    result = run_cli("plugins", "--format", "json", env=greedy[1])
    assert result.returncode == 0, result.stderr
    plugins = {p["name"]: p for p in json.loads(result.stdout)["plugins"]}
    entry = plugins["greedy"]
    assert entry["distribution"] == "cemrs-planner-greedy" and entry["error"] is None
    assert [(p["kind"], p["name"]) for p in entry["provides"]] == [("planner", "greedy")]


def test_greedy_plans_sar_1_with_a_makespan_near_itags(greedy: tuple[Path, dict[str, str]]) -> None:
    mine = run_cli("--planner", "greedy", "plan", "sar-1", "--format", "json", env=greedy[1])
    theirs = run_cli("plan", "sar-1", "--format", "json", env=greedy[1])
    assert mine.returncode == 0 and theirs.returncode == 0, mine.stderr + theirs.stderr
    a, b = json.loads(mine.stdout), json.loads(theirs.stdout)
    assert a["planner"] == "greedy" and a["solution"]["feasible"]
    assert all(a["solution"]["allocation"][t] for t in a["solution"]["allocation"])
    assert b["solution"]["makespan"] <= a["solution"]["makespan"] < 1.5 * b["solution"]["makespan"]
    text = run_cli("--planner", "greedy", "plan", "sar-1", env=greedy[1])
    assert text.returncode == 0 and "Routes:" in text.stdout and "done at" in text.stdout
    said = (f"(makespan {a['solution']['makespan'] / 60:.2f} minutes, where\n"
            f"ITAGS finds {b['solution']['makespan'] / 60:.2f})")
    assert said in (ROOT / "docs" / "write-a-planner.md").read_text()  # the tutorial's numbers are today's


def test_the_tutorials_sample_answer_is_what_greedy_answers_today(greedy: tuple[Path, dict[str, str]]) -> None:
    said = run_cli("--planner", "greedy", "explain", "sar-1", "--foil", "dumptruck1 -> D1", env=greedy[1])
    assert said.returncode == 0, said.stderr
    assert f"```text\n{said.stdout}```" in (ROOT / "docs" / "write-a-planner.md").read_text()


def test_an_editable_install_as_the_tutorial_does_it_prints_no_warning(tmp_path: Path) -> None:
    source = tmp_path / "src"
    shutil.copytree(EXAMPLE, source, ignore=shutil.ignore_patterns("build", "*.egg-info", "__pycache__"))
    result = subprocess.run(
        [sys.executable, "-m", "pip", "install", "--no-deps", "--no-input", "--prefix", str(tmp_path / "env"),
         "-e", str(source)], capture_output=True, text=True, timeout=600, cwd=tmp_path)
    assert result.returncode == 0, result.stdout + result.stderr
    noise = [ln for ln in (result.stdout + result.stderr).splitlines()
             if "warn" in ln.lower() and "Location 'file:" not in ln]
    assert noise == [], "\n".join(noise)


@pytest.mark.parametrize("explainer", ["cemrs", "cmaoe"])
def test_both_explainers_answer_foils_with_greedy_plans(greedy: tuple[Path, dict[str, str]], explainer: str) -> None:
    plan = json.loads(run_cli("--planner", "greedy", "plan", "sar-1", "--format", "json", env=greedy[1]).stdout)
    team = plan["solution"]["allocation"]["D1"]
    outsider = next(r for r in ("dumptruck1", "firetruck1", "firetruck2", "ambulance1") if r not in team)
    for foil in (f"{outsider} -> D1", "C1 < H1"):  # why C1 before H1: the network demands it
        result = run_cli("--planner", "greedy", "--explainer", explainer, "explain", "sar-1", "--foil", foil,
                         "--format", "json", "--no-timings", env=greedy[1])
        assert result.returncode == 0, result.stderr
        answer = json.loads(result.stdout)
        assert answer["planner"] == "greedy" and answer["explainer"] == explainer
        assert answer["system"] == plan["solution"] and answer["text"].strip()
        assert answer["feasible"] is (foil != "C1 < H1")
    words = run_cli("--planner", "greedy", "--explainer", explainer, "explain", "sar-1",
                    "--foil", f"{outsider} -> D1", env=greedy[1])
    assert words.returncode == 0 and f"{outsider} not assigned to D1" in words.stdout


def test_the_installed_example_passes_its_own_contract_suite(greedy: tuple[Path, dict[str, str]]) -> None:
    source, env = greedy
    result = subprocess.run([sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider", "tests"],
                            capture_output=True, text=True, timeout=600, cwd=source, env={**os.environ, **env})
    assert result.returncode == 0, result.stdout + result.stderr
    assert "11 passed" in result.stdout


def test_the_example_is_small_and_imports_only_the_front_door() -> None:
    files = sorted(PACKAGE.glob("*.py"))
    assert sum(len(f.read_text().splitlines()) for f in files) <= 120
    for f in files:
        for node in ast.walk(ast.parse(f.read_text())):
            if isinstance(node, ast.ImportFrom) and node.module and node.module.startswith("cemrs_core"):
                assert node.module == "cemrs_core.plugin", f"{f.name} imports {node.module}"
    assert (EXAMPLE / "tests" / "test_contract.py").read_text().count("planner_contract(") == 1
    guide = (ROOT / "docs" / "write-a-planner.md").read_text()
    assert "examples/planner_greedy" in guide and "planner_contract" in guide
