"""cemrs study: the whole command as a user runs it, its options and its one-line errors."""

from __future__ import annotations

import csv
import warnings

import click
from study_support import cemrs, error_line

from cemrs_core.app import Plugins, load_with_truth
from cemrs_core.cli.main import make_cli


def test_a_small_study_writes_runs_csv_and_the_report_and_resumes(tmp_path, capsys):
    out = tmp_path / "out"
    # in this process: the runner's tests check that Dask workers write the same CSV
    args = ("study", "--study", "--explainer", "cmaoe", "--operator", "expectant", "--seeds", "2",
            "-o", str(out), "--in-process")
    ran = cemrs(capsys, *args)
    assert ran.code == 0, ran.err
    assert f"cemrs: wrote {out / 'runs.csv'} (12 runs, 0 failed)" in ran.err
    with (out / "runs.csv").open() as f:
        rows = list(csv.DictReader(f))
    assert sorted((r["kind"], r["seed"]) for r in rows) == [(str(k), str(s)) for k in range(1, 7) for s in (0, 1)]
    assert {(r["explainer"], r["operator"], r["threshold"], r["planner"], r["budget"]) for r in rows} == \
        {("cmaoe", "expectant", "0.1000", "itags", "20")}
    assert {r["kind"]: (r["robot_errors"], r["task_errors"], r["speed_errors"]) for r in rows}["4"] == ("2", "2", "1")
    assert all(r["error"] == "" and r["IDP"] in ("0", "1") for r in rows)
    assert (out / "summary.json").exists() and (out / "report.md").exists()
    before = (out / "runs.csv").read_bytes()
    again = cemrs(capsys, *args)  # everything is in runs.csv already: nothing runs again
    assert again.code == 0 and (out / "runs.csv").read_bytes() == before, again.err
    assert "12/12" in again.err


def test_scenario_files_run_as_they_are_and_the_explainer_given_before_the_command_counts(tmp_path, capsys):
    wrong = tmp_path / "wrong-speed.yaml"
    assert cemrs(capsys, "corrupt", "sar-1", "--speed-errors", "1", "--seed", "5", "-o", str(wrong)).code == 0
    out = tmp_path / "out"
    ran = cemrs(capsys, "--explainer", "cmaoe", "study", str(wrong), "--operator", "expectant", "--seeds", "1",
                "--seed", "3", "-Z", "0.2", "-o", str(out), "--in-process")
    assert ran.code == 0, ran.err
    with (out / "runs.csv").open() as f:
        (row,) = csv.DictReader(f)
    assert (row["scenario"], row["kind"], row["explainer"], row["threshold"], row["seed"]) == \
        (str(wrong), "wrong-speed", "cmaoe", "0.2000", "3")
    assert (row["robot_errors"], row["task_errors"], row["speed_errors"]) == ("0", "0", "1")  # the file's truth block
    assert load_with_truth(wrong)[1] is not None


def test_study_takes_several_explainers_and_zs_and_every_other_command_keeps_the_global_ones():
    cli = make_cli(Plugins.load())
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # click warns about an option defined twice
        import click

        study = cli.get_command(click.Context(cli), "study")  # a reference, imported when asked for
        assert study is not None
        ctx = click.Context(study)
        params = {p.name: p for p in study.get_params(ctx)}
    assert params["explainers"].multiple and params["thresholds"].multiple
    assert "explainer" not in params and "threshold" not in params
    shown = cli.commands["study"].get_help(ctx)
    options = [line.split()[0] for line in shown.splitlines() if line.startswith("  -")]
    assert options.count("--explainer") == 1 and "--comparator" not in options and "First seed" in shown
    for name in ("explain", "plan"):
        assert {"explainer", "threshold"} <= {p.name for p in cli.commands[name].params}


def test_mistakes_are_one_line_and_nothing_runs(tmp_path, capsys):
    out = tmp_path / "out"
    base = ("study", "--study", "--operator", "expectant", "--seeds", "1", "-o", str(out))
    assert error_line(cemrs(capsys, *base, "--operator", "nobody")).startswith(
        "cemrs: error: unknown operator 'nobody'; installed: ")
    assert error_line(cemrs(capsys, *base, "--explainer", "nobody")).startswith(
        "cemrs: error: unknown explainer 'nobody'; installed: ")
    assert error_line(cemrs(capsys, "--comparator", "cemrs", *base)) == \
        "cemrs: error: study: --comparator is not supported; every run uses the plugins' defaults"
    assert "give --study or scenario files" in error_line(cemrs(capsys, *base[:1], *base[2:]))
    assert "--scheduler runs on that scheduler's workers" in error_line(
        cemrs(capsys, *base, "--scheduler", "tcp://127.0.0.1:9", "--in-process"))
    assert "no such file or built-in scenario" in error_line(cemrs(capsys, *base, "missing.yaml"))
    assert not out.exists()


def test_a_scheduler_that_cannot_be_reached_leaves_nothing_behind(tmp_path, capsys):
    out, kept = tmp_path / "new", tmp_path / "kept"
    kept.mkdir()
    for folder in (out, kept):
        line = error_line(cemrs(capsys, "study", "--study", "--operator", "expectant", "--seeds", "1",
                                "-o", str(folder), "--scheduler", "tcp://127.0.0.1:9"))
        assert line.startswith("cemrs: error: cannot reach the Dask scheduler at tcp://127.0.0.1:9")
    assert not out.exists()  # the folder it made is gone again, and no runs.csv was started
    assert kept.is_dir() and not any(kept.iterdir())  # the user's own folder stays


def test_the_study_plugin_adds_corrupt_study_and_ablate_z():
    plugins = Plugins.load()
    ours = {s.name for s in plugins.subcommands() if plugins.owner("subcommand", s.name) == "study"}
    assert ours == {"corrupt", "study", "ablate-z"}
    cli = make_cli(plugins)
    assert {"corrupt", "study", "ablate-z"} <= set(cli.list_commands(click.Context(cli)))
