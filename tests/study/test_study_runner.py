"""The study runner: one run, many on Dask or in this process, the CSV and resuming it."""

from __future__ import annotations

import shutil

import pytest

import cemrs_study.runner as runner
from cemrs_core.app import COLUMNS, Plugins, RunRow, run_operator
from cemrs_core.plugin import CemrsError, load_scenario
from cemrs_study.corrupt import STUDY_ERRORS, corrupted
from cemrs_study.runner import CSV_COLUMNS, RunSpec, read_rows, run_many, run_one, study_specs

# Cheap runs (the CMAoE baseline explains fast), one of them with no such operator.
SPECS = [
    RunSpec("sar-5", (0, 5, 0), "5", "cmaoe", "expectant", 1),
    RunSpec("sar-1", (0, 0, 0), "1", "cmaoe", "nobody", 0),
    RunSpec("sar-2", (3, 1, 1), "2", "cmaoe", "expectant", 0),
    RunSpec("sar-1", (0, 0, 0), "1", "cmaoe", "expectant", 0),
    RunSpec("sar-5", (0, 5, 0), "5", "cmaoe", "expectant", 0),
]


@pytest.fixture(scope="module")
def serial(tmp_path_factory):
    """The specs run serially in this process: (rows, csv path)."""
    path = tmp_path_factory.mktemp("serial") / "runs.csv"
    return run_many(SPECS, csv_path=path, in_process=True, progress=False), path


def test_run_one_scores_the_run_as_the_harness_does_and_again_the_same_with_warm_caches():
    spec = RunSpec("sar-5", (0, 5, 0), "5", "cemrs", "expectant", 3)
    row = run_one(spec)
    assert row.error == "" and (row.robot_errors, row.task_errors, row.speed_errors) == (0, 5, 0)
    assert (row.scenario, row.kind, row.explainer, row.operator, row.seed, row.threshold) == \
        ("sar-5", "5", "cemrs", "expectant", 3, 0.1)
    plugins = Plugins.load()
    domain, truth = corrupted("sar-5", (0, 5, 0), 3)
    result = run_operator(plugins.pipeline("itags", "cemrs"), plugins.operator("expectant", seed=3), domain, truth)
    assert row == RunRow.of(result.score, scenario="sar-5", kind="5", explainer="cemrs", operator="expectant",
                            seed=3, threshold=0.1, foils=result.foils, words=result.words, critical=result.critical,
                            fixed_after=result.fixed_after)
    assert row.foils >= 1 and row.TRE is not None and row.TRE < 100  # the operator fixed something
    assert run_one(spec) == row


def test_a_run_that_fails_is_a_row_saying_why_and_the_others_finish(serial):
    rows, _ = serial
    failed = [r for r in rows if r.error]
    assert [(r.operator, r.scenario) for r in failed] == [("nobody", "sar-1")]
    assert failed[0].error.startswith("unknown operator 'nobody'; installed: ") and "expectant" in failed[0].error
    assert failed[0].RTE is None and failed[0].IDP is None and failed[0].foils == 0
    ok = [r for r in rows if not r.error]
    assert len(ok) == 4 and all(r.IDP is not None and r.IDA is not None for r in ok)
    assert {(r.kind, r.robot_errors, r.task_errors, r.speed_errors) for r in ok} == \
        {("1", 0, 0, 0), ("2", 3, 1, 1), ("5", 0, 5, 0)}


def test_a_missing_scenario_is_a_failed_run_not_an_exception():
    row = run_one(RunSpec("no-such.yaml", None, "no-such", "cmaoe", "expectant", 0))
    assert row.error.startswith("no-such.yaml: no such file or built-in scenario")


def test_rows_come_back_and_are_written_sorted_by_spec(serial):
    rows, path = serial
    keys = [(r.scenario, r.kind, r.explainer, r.operator, r.seed) for r in rows]
    assert keys == sorted(keys) and len(rows) == len(SPECS)
    lines = path.read_text().splitlines()
    assert lines[0].split(",") == list(CSV_COLUMNS) and CSV_COLUMNS[: len(COLUMNS)] == COLUMNS
    assert len(lines) == 1 + len(SPECS)
    assert read_rows(path) == rows  # what the runs returned is what the CSV holds


def test_two_local_workers_write_the_same_csv_bytes_as_one_process(serial, tmp_path):
    rows, path = serial
    other = tmp_path / "runs.csv"
    dask_rows = run_many(list(reversed(SPECS)), csv_path=other, workers=2, progress=False)
    assert other.read_bytes() == path.read_bytes()
    assert dask_rows == rows


def test_an_interrupted_study_resumes_where_it_stopped_and_ends_with_the_same_bytes(serial, tmp_path, monkeypatch):
    rows, path = serial
    cut = tmp_path / "runs.csv"
    lines = path.read_text().splitlines(keepends=True)
    cut.write_text("".join(lines[:4]) + lines[4][: len(lines[4]) // 2])  # 3 rows and half of the 4th
    ran: list[RunSpec] = []

    def counting(spec: RunSpec) -> RunRow:
        ran.append(spec)
        return run_one(spec)

    monkeypatch.setattr(runner, "run_one", counting)
    assert run_many(SPECS, csv_path=cut, in_process=True, progress=False) == rows
    assert cut.read_bytes() == path.read_bytes()
    # the complete rows were kept, except the failed run, which is tried again
    assert sorted(ran) == sorted(s for s in SPECS if s.seed == 1 or s.operator == "nobody" or
                                 (s.kind == "5" and s.seed == 0))
    ran.clear()
    assert run_many(SPECS[2:4], csv_path=cut, in_process=True, progress=False) == \
        [r for r in rows if r.kind in ("1", "2") and r.operator == "expectant"]
    assert ran == [] and cut.read_bytes() == path.read_bytes()  # a study of fewer specs keeps the others' rows


def test_a_csv_that_is_not_a_runs_csv_is_one_error(tmp_path):
    bad = tmp_path / "runs.csv"
    bad.write_text("a,b\n1,2\n")
    with pytest.raises(CemrsError, match=r"runs.csv: not a runs CSV of cemrs study: no column 'scenario'"):
        read_rows(bad)
    shutil.copy(bad, tmp_path / "again.csv")
    with pytest.raises(CemrsError, match="not a runs CSV"):
        run_many(SPECS[:1], csv_path=tmp_path / "again.csv", in_process=True, progress=False)


def test_study_specs_are_the_six_types_for_every_explainer_operator_z_and_seed():
    specs = study_specs(["cemrs", "cmaoe"], ["expectant"], 3, thresholds=(0.1, 0.3), budget=7)
    assert len(specs) == 6 * 2 * 2 * 3 and specs == sorted(specs)
    assert {(s.scenario, s.kind, s.errors) for s in specs} == \
        {(f"sar-{i}", str(i), e) for i, e in enumerate(STUDY_ERRORS, 1)}
    assert {s.seed for s in specs} == {0, 1, 2} and {s.budget for s in specs} == {7}
    assert {(s.planner, s.threshold) for s in specs} == {("itags", 0.1), ("itags", 0.3)}
    for kind, scenario in {(s.kind, s.scenario) for s in specs}:
        assert load_scenario(scenario).name.startswith(f"sar-{kind}:")


def test_a_row_counts_the_errors_that_change_s_and_those_that_cost_something():
    # study type 2, seed 1: three errors change S on their own, but one of them only makes the
    # planner pick another plan of S*'s makespan: two cost something
    spec = RunSpec("sar-2", STUDY_ERRORS[1], "2", "cemrs", "expectant:diagnose=true", 1)
    row = run_one(spec)
    assert (row.changing, row.costly, row.error) == (3, 2, "")
    assert row.changing_wrong is not None and row.costly_wrong == 0


def test_explainer_and_operator_labels_carry_options():
    rows = [run_one(RunSpec("sar-1", (1, 0, 0), "1", e, "expectant", 0)) for e in ("cemrs:style=paper", "cemrs")]
    assert [r.explainer for r in rows] == ["cemrs:style=paper", "cemrs"] and not any(r.error for r in rows)
    bad = run_one(RunSpec("sar-1", (1, 0, 0), "1", "cemrs:styel=paper", "expectant", 0))
    assert "unknown option 'styel'" in bad.error


CTRL_C = """
import os, signal, subprocess, sys, time
from pathlib import Path
csv = Path(sys.argv[1]) / "runs.csv"
cmd = [sys.executable, "-c", "from cemrs_core.cli.main import main; main()",
       "study", "--study", "--operator", "expectant", "--seeds", "10", "-o", sys.argv[1], "--workers", "2"]
# its own process group, as a terminal's foreground job, with Ctrl-C not ignored
p = subprocess.Popen(cmd, start_new_session=True, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                     preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
deadline = time.time() + 240
while time.time() < deadline and p.poll() is None and len(csv.read_text().splitlines() if csv.exists() else []) < 3:
    time.sleep(0.2)
os.killpg(p.pid, signal.SIGINT)  # what Ctrl-C does: every process of the group gets it
out, err = p.communicate(timeout=120)
print(p.returncode)
print(err.decode())
"""


def test_ctrl_c_on_a_local_cluster_stops_the_study_with_one_line(tmp_path):
    import subprocess
    import sys

    done = subprocess.run([sys.executable, "-c", CTRL_C, str(tmp_path / "out")], capture_output=True, text=True,
                          timeout=400, check=True)
    code, *err = done.stdout.splitlines()
    assert code == "130"
    words = [ln for ln in err if ln.strip() and "runs" not in ln]  # the progress bar aside
    assert words == ["cemrs: aborted"]  # no worker's traceback, no C++ abort from CP-SAT's handler
    kept = read_rows(tmp_path / "out" / "runs.csv")
    assert 2 <= len(kept) < 60 and not any(r.error for r in kept)  # finished runs are kept, to resume from
