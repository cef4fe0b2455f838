"""``cemrs generate`` as a user runs it: files named by family, size and seed, the same bytes
from the same seed in another process, nothing overwritten without --force, one line for
every mistake."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from conftest import run_cli

from cemrs_core.app import FAMILIES
from cemrs_core.plugin import load_scenario


def files_in(folder: Path) -> dict[str, bytes]:
    return {str(p.relative_to(folder)): p.read_bytes() for p in sorted(folder.rglob("*")) if p.is_file()}


def test_it_writes_n_problems_with_consecutive_seeds_and_lists_them_on_stderr(tmp_path) -> None:
    out = tmp_path / "made" / "here"  # made, parents too
    r = run_cli("generate", "chains", "-n", "3", "--robots", "5", "--tasks", "9", "--seed", "7", "-o", str(out))
    assert r.returncode == 0, r.stderr
    names = [f"chains-5x9-seed{s}.yaml" for s in (7, 8, 9)]
    assert sorted(files_in(out)) == names
    assert r.stdout == ""
    assert [line for line in r.stderr.splitlines() if "wrote" in line] == [f"cemrs: wrote {out / n}" for n in names]
    assert "3 chains problems of 5 robots and 9 tasks, seeds 7..9" in r.stderr
    for seed, name in zip((7, 8, 9), names, strict=True):
        d = load_scenario(out / name)
        assert d == FAMILIES["chains"].make(5, 9, seed)
        assert (len(d.robots), len(d.tasks), d.name) == (5, 9, name.removesuffix(".yaml"))


@pytest.mark.parametrize("family", ["grid", "dag"])
def test_the_same_seed_writes_the_same_bytes_in_another_process(tmp_path, family) -> None:
    args = ["generate", family, "-n", "2", "--robots", "6", "--tasks", "11", "--seed", "3"]
    for where in ("a", "b"):
        assert run_cli(*args, "-o", str(tmp_path / where)).returncode == 0
    a, b = files_in(tmp_path / "a"), files_in(tmp_path / "b")
    assert a == b and len(a) == (6 if family == "grid" else 2)  # the grid's map and image too
    assert run_cli(*args[:-1], "4", "-o", str(tmp_path / "c")).returncode == 0
    c = files_in(tmp_path / "c")
    assert a[f"{family}-6x11-seed4.yaml"] == c[f"{family}-6x11-seed4.yaml"]  # seed 4 alike either way
    assert a[f"{family}-6x11-seed3.yaml"] != c[f"{family}-6x11-seed5.yaml"]


def test_nothing_is_overwritten_without_force_and_nothing_written_when_refused(tmp_path) -> None:
    out = tmp_path / "p"
    out.mkdir()
    (out / "rare-4x7-seed2.yaml").write_text("mine\n")
    r = run_cli("generate", "rare", "-n", "3", "--robots", "4", "--tasks", "7", "-o", str(out))
    assert r.returncode == 2
    assert r.stderr.strip() == f"cemrs: error: {out / 'rare-4x7-seed2.yaml'} exists; give --force to overwrite"
    assert files_in(out) == {"rare-4x7-seed2.yaml": b"mine\n"}  # the others were not written either
    r = run_cli("generate", "rare", "-n", "3", "--robots", "4", "--tasks", "7", "-o", str(out), "--force")
    assert r.returncode == 0, r.stderr
    assert load_scenario(out / "rare-4x7-seed2.yaml") == FAMILIES["rare"].make(4, 7, 2)


def test_a_grid_map_file_in_the_way_is_refused_too(tmp_path) -> None:
    (tmp_path / "maps").mkdir()
    (tmp_path / "maps" / "grid-4x7-seed0.pgm").write_bytes(b"P5 mine")
    r = run_cli("generate", "grid", "--robots", "4", "--tasks", "7", "-o", str(tmp_path))
    assert r.returncode == 2 and "grid-4x7-seed0.pgm exists; give --force" in r.stderr
    assert files_in(tmp_path) == {"maps/grid-4x7-seed0.pgm": b"P5 mine"}


@pytest.mark.parametrize("args", [["--list"], []])
def test_list_or_no_family_lists_every_family_with_its_summary(args) -> None:
    r = run_cli("generate", *args)
    assert r.returncode == 0 and r.stderr == ""
    lines = r.stdout.splitlines()
    assert lines[0].split() == ["family", "smallest", "what", "it", "is"]
    assert [line.split()[0] for line in lines[1:]] == list(FAMILIES)
    for line, family in zip(lines[1:], FAMILIES.values(), strict=True):
        assert line.endswith(family.summary) and f"{family.min_robots}x{family.min_tasks}" in line


@pytest.mark.parametrize(("args", "message"), [
    (["nope", "-o", "x"], "unknown problem family 'nope'; families: sar, districts, chains, dag, rare, speeds, grid"),
    (["rare", "--robots", "3", "-o", "x"], "rare: needs 4 robots at least, got 3"),
    (["dag", "--tasks", "2", "-o", "x"], "dag: needs 3 tasks at least, got 2"),
    (["sar"], "generate: give -o DIR, the folder to write the problems in"),
    (["sar", "--seed", "2147483647", "-n", "2", "-o", "x"], "--seed 2147483647 with -n 2 goes past the last seed"),
    (["sar", "--planner", "exact", "-o", "x"], "generate: --planner is not supported"),
    (["sar", "--robots", "201", "-o", "x"], "'--robots': 201 is not in the range 1<=x<=200"),
])
def test_a_mistake_is_one_line_and_exit_status_2_with_nothing_written(tmp_path, args, message) -> None:
    r = run_cli("generate", *args, cwd=tmp_path)
    assert r.returncode == 2
    assert message in r.stderr and "Traceback" not in r.stderr
    assert list(tmp_path.iterdir()) == []


def test_an_output_that_is_a_file_is_refused(tmp_path) -> None:
    (tmp_path / "f").write_text("x")
    r = run_cli("generate", "sar", "-o", str(tmp_path / "f"))
    assert r.returncode == 2 and r.stderr.strip() == f"cemrs: error: {tmp_path / 'f'}: not a folder"


def test_the_global_seed_is_the_first_seed_when_generate_gets_none(tmp_path) -> None:
    r = run_cli("--seed", "5", "generate", "speeds", "--robots", "4", "--tasks", "7", "-o", str(tmp_path))
    assert r.returncode == 0, r.stderr
    assert sorted(files_in(tmp_path)) == ["speeds-4x7-seed5.yaml"]


def test_a_generated_grid_problem_plans_from_another_folder(tmp_path) -> None:
    assert run_cli("generate", "grid", "--robots", "4", "--tasks", "7", "-o", str(tmp_path / "p")).returncode == 0
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    r = run_cli("--format", "json", "plan", str(tmp_path / "p" / "grid-4x7-seed0.yaml"), cwd=elsewhere)
    assert r.returncode == 0, r.stderr
    solution = json.loads(r.stdout)["solution"]
    assert solution["feasible"] and len(solution["tasks"]) == 7
