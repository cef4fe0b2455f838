"""``cemrs bench`` as a planner author uses it: planners side by side, checked, gaps, resumable."""

from __future__ import annotations

import json
import os
import shutil
import signal
import subprocess
import time
from pathlib import Path

import pytest
import yaml
from bench_support import BAD_PLANNERS, cemrs, error_line, rows
from conftest import CEMRS, install_dist, run_cli

from cemrs_core.scenarios.catalog import builtin_path

PAPER = "paper=itags:goal_nodes=0,improve_seconds=0"


@pytest.fixture(scope="module")
def benched(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """itags and exact on sar-1 and sar-2, one after another from this process."""
    out = tmp_path_factory.mktemp("bench") / "out"
    ran = run_cli("bench", "--planner", "itags", "--planner", "exact:time_limit=20", "sar-1", "sar-2",
                  "-o", str(out), "--in-process")
    assert ran.returncode == 0, ran.stderr
    assert f"wrote {out / 'runs.csv'} (4 runs, 0 failed, 0 invalid)" in ran.stderr
    return out


def test_every_planner_runs_on_every_problem_and_each_plan_is_checked(benched: Path) -> None:
    got = rows(benched)
    assert sorted((r["problem"], r["planner"]) for r in got) == [
        ("sar-1", "exact:time_limit=20"), ("sar-1", "itags"), ("sar-2", "exact:time_limit=20"), ("sar-2", "itags")]
    for r in got:
        assert r["status"] == "solved" and r["family"] == "sar" and r["size"] == "4x7" and r["seed"] == "0"
        assert float(r["makespan"]) > 0 and float(r["seconds"]) > 0 and r["time_limit_reached"] == "false"
    for problem in ("sar-1", "sar-2"):
        mine = {r["planner"]: r for r in got if r["problem"] == problem}
        best = min(float(r["makespan"]) for r in mine.values())
        exact = mine["exact:time_limit=20"]
        # exact proves sar-1 and sar-2 at once: its bound is the optimum (but for its model's rounding)
        assert exact["optimal"] == "true" and float(exact["lower_bound"]) <= best
        for r in mine.values():
            assert float(r["gap_best"]) == pytest.approx(float(r["makespan"]) / best - 1, abs=1e-6)
            assert float(r["gap_bound"]) == pytest.approx(float(r["makespan"]) / float(exact["lower_bound"]) - 1,
                                                          abs=1e-6)
            assert 0 <= float(r["gap_bound"]) < 1e-4
        assert exact["incumbents"]  # the hint and CP-SAT's plans, with their times
        assert mine["itags"]["incumbents"] == "" and mine["itags"]["lower_bound"] == ""


def test_the_report_the_summary_and_both_figures(benched: Path) -> None:
    summary = json.loads((benched / "summary.json").read_text())
    assert summary["planners"] == ["itags", "exact:time_limit=20"] and summary["problems"] == 2
    overall = {g["planner"]: g for g in summary["overall"]}
    assert overall["itags"]["solved"] == 2 and overall["exact:time_limit=20"]["gap_best"]["worst"] == 0
    assert [p["optimum_proven"] for p in summary["per_problem"]] == [True, True]
    assert summary["profile"]["ratios"]["exact:time_limit=20"] == [1.0, 1.0]
    report = (benched / "report.md").read_text()
    assert "| sar | 4x7 | itags | 2/2 |" in report and "![performance profile](performance_profile.png)" in report
    assert "![time to gap](time_to_gap.png)" in report  # exact reports its incumbents
    for name in ("performance_profile", "time_to_gap"):
        assert (benched / f"{name}.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
        assert (benched / f"{name}.pdf").read_bytes()[:5] == b"%PDF-"


def test_a_rerun_skips_the_runs_done_and_runs_what_is_missing(tmp_path: Path, capsys: pytest.CaptureFixture[str]
                                                              ) -> None:
    out = tmp_path / "out"
    args = ("bench", "--planner", "itags", "--planner", PAPER, "sar-1", "sar-2", "-o", str(out), "--in-process")
    assert cemrs(capsys, *args).code == 0
    lines = (out / "runs.csv").read_text().splitlines()
    paper_sar2 = next(i for i, ln in enumerate(lines) if ln.startswith("sar-2,sar,4x7,paper,"))
    marked = [ln.replace(ln.split(",")[7], "9999.0000", 1) if ln.startswith("sar-1,sar,4x7,itags,") else ln
              for i, ln in enumerate(lines) if i != paper_sar2]
    (out / "runs.csv").write_text("\n".join(marked) + "\n")
    ran = cemrs(capsys, *args)
    assert ran.code == 0 and "(4 runs, 0 failed, 0 invalid)" in ran.err
    again = {(r["problem"], r["planner"]): r for r in rows(out)}
    assert again[("sar-1", "itags")]["makespan"] == "9999.0000"  # done: not run again
    assert again[("sar-2", "paper")]["status"] == "solved"  # missing: run
    assert float(again[("sar-2", "paper")]["gap_best"]) > 0  # the paper's ITAGS is 9.8 % longer on sar-2


def test_no_timings_gives_the_same_bytes_twice(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    made = []
    for name in ("a", "b"):
        out = tmp_path / name
        ran = cemrs(capsys, "bench", "--planner", "itags", "--planner", PAPER, "sar-1", "sar-3", "-o", str(out),
                    "--in-process", "--no-timings")
        assert ran.code == 0, ran.err
        made.append(out)
    files = sorted(p.name for p in made[0].iterdir())
    assert files == ["performance_profile.pdf", "performance_profile.png", "report.md", "runs.csv", "summary.json"]
    for f in files:
        assert (made[0] / f).read_bytes() == (made[1] / f).read_bytes(), f
    assert all(r["seconds"] == "" for r in rows(made[0]))
    assert "No time-to-gap plot: it is made of wall-clock times" in (made[0] / "report.md").read_text()


def test_a_plan_the_check_refuses_a_planner_that_raises_and_one_that_hangs(tmp_path: Path) -> None:
    site = install_dist(tmp_path / "site", "bad-planners", {"bad_planners.py": BAD_PLANNERS},
                        {"bad": "bad_planners"})
    env = {"PYTHONPATH": os.pathsep.join([str(site), os.environ.get("PYTHONPATH", "")])}
    out = tmp_path / "out"
    ran = run_cli("bench", *(f"--planner={p}" for p in ("team", "halves", "raises", "waits")), "sar-1",
                  "-o", str(out), "--in-process", "--timeout", "3", env=env)
    assert ran.returncode == 0, ran.stderr
    got = {r["planner"]: r for r in rows(out)}
    assert got["team"]["status"] == "solved"
    assert got["halves"]["status"] == "invalid" and got["halves"]["error"].startswith("the check: ")
    assert "makespan" in got["halves"]["error"] and got["halves"]["gap_best"] == ""
    assert got["raises"]["status"] == "failed"
    assert "planner 'raises' failed in plan: RuntimeError: the planner fell over" in got["raises"]["error"]
    assert got["waits"] == {**got["waits"], "status": "failed", "error": "no answer within 3 s (--timeout)"}
    assert "1 runs made a plan the check refused (column error); the first, sar-1 halves: the check:" in ran.stderr
    report = (out / "report.md").read_text()
    assert "- sar-1, halves (invalid): the check: " in report and "| sar | 4x7 | waits | 0/1 (1 failed) |" in report


def test_folders_labels_and_bounds(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    problems = tmp_path / "problems"
    (problems / "maps").mkdir(parents=True)
    (problems / "maps" / "floor.yaml").write_text("image: floor.pgm\nresolution: 0.5\n")  # a map, not a problem
    for name in ("sar-2", "sar-4"):
        shutil.copy(builtin_path(name), problems / f"town-{name[-1]}.yaml")
    bounds = tmp_path / "optima.json"
    bounds.write_text(json.dumps({"town-2": {"optimum": 2000.0}}))
    out = tmp_path / "out"
    ran = cemrs(capsys, "bench", "--planner", "mine=itags", str(problems), "-o", str(out), "--in-process",
                "--bounds", str(bounds))
    assert ran.code == 0, ran.err
    got = rows(out)
    assert [(r["problem"], r["family"], r["planner"], r["ref"]) for r in got] == [
        ("town-2", "town", "mine", "itags"), ("town-4", "town", "mine", "itags")]
    assert float(got[0]["gap_bound"]) == pytest.approx(float(got[0]["makespan"]) / 2000 - 1, abs=1e-6)
    assert got[1]["gap_bound"] == ""
    assert yaml.safe_load((problems / "maps" / "floor.yaml").read_text())["image"] == "floor.pgm"


@pytest.mark.parametrize(("args", "says"), [
    (("--planner", "nosuch", "sar-1"), "unknown planner 'nosuch'"),
    (("--planner", "itags:bogus=1", "sar-1"), "planner 'itags': unknown option 'bogus'"),
    (("--planner", "itags", "--planner", "itags:", "sar-1"), "have the same planner and options (itags)"),
    (("--planner", "a=itags", "--planner", "a=exact", "sar-1"), "have the same label (a)"),
    (("sar-1",), "give --planner NAME[:K=V,...] at least once"),
    (("--planner", "itags", "sar-1", "--planner-opt", "goal_nodes=0"), "--planner-opt is not supported"),
    (("--planner", "itags", "sar-1", "--explainer", "cmaoe"), "bench: --explainer is not supported"),
    (("--planner", "itags", "sar-1", "--workers", "2"), "--workers is for the local Dask cluster"),
    (("--planner", "itags", "nosuch.yaml"), "nosuch.yaml"),
    (("--planner", "itags", "sar-1", "--bounds", "missing.json"), "missing.json"),
])
def test_bad_input_is_one_line_before_any_run(tmp_path: Path, capsys: pytest.CaptureFixture[str],
                                              args: tuple[str, ...], says: str) -> None:
    out = tmp_path / "out"
    line = error_line(cemrs(capsys, "bench", *args, "-o", str(out), "--in-process"))
    assert says in line
    assert not out.exists()  # nothing written, no empty folder left


def test_an_empty_folder_and_two_problems_of_one_name(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    (tmp_path / "empty").mkdir()
    line = error_line(cemrs(capsys, "bench", "--planner", "itags", str(tmp_path / "empty"), "-o", str(tmp_path / "o")))
    assert "a folder with no scenario file" in line
    for sub in ("a", "b"):
        (tmp_path / sub).mkdir()
        shutil.copy(builtin_path("sar-1"), tmp_path / sub / "p.yaml")
    line = error_line(cemrs(capsys, "bench", "--planner", "itags", str(tmp_path / "a"), str(tmp_path / "b"),
                            "-o", str(tmp_path / "o")))
    assert "two problems named 'p'" in line


def test_on_a_local_dask_cluster(tmp_path: Path) -> None:
    out = tmp_path / "out"
    ran = run_cli("bench", "--planner", "itags", "sar-1", "-o", str(out), "--workers", "1")
    assert ran.returncode == 0, ran.stderr
    assert [r["status"] for r in rows(out)] == ["solved"]


def test_ctrl_c_stops_the_bench_and_its_run_at_once_keeping_the_runs_done(tmp_path: Path) -> None:
    site = install_dist(tmp_path / "site", "bad-planners", {"bad_planners.py": BAD_PLANNERS},
                        {"bad": "bad_planners"})
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(site), os.environ.get("PYTHONPATH", "")])}
    out = tmp_path / "out"

    def interactive() -> None:  # as a terminal starts it: SIGINT at its default, a group of its own
        signal.signal(signal.SIGINT, signal.SIG_DFL)
        os.setsid()

    bench = subprocess.Popen([*CEMRS, "bench", "--planner", "team", "--planner", "waits", "sar-1", "-o", str(out),
                              "--in-process"], env=env, preexec_fn=interactive,
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    while not (out / "runs.csv").exists() or "team" not in (out / "runs.csv").read_text():
        time.sleep(0.1)  # the team's run is done, and the waiting planner's has begun
    time.sleep(2)
    os.killpg(bench.pid, signal.SIGINT)  # Ctrl-C: the terminal signals the whole foreground group
    began = time.monotonic()
    _, err = bench.communicate(timeout=60)
    assert bench.returncode == 130 and "cemrs: aborted" in err and time.monotonic() - began < 2
    assert [r["planner"] for r in rows(out)] == ["team"]  # the finished run is kept, the stopped one not
