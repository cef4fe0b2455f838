"""``cemrs bench``: planners side by side on problems; runs.csv, summary.json, report.md, figures.

The command has its own repeatable ``--planner`` (``[LABEL=]NAME[:K=V,...]``), so the core adds
no global one; ``cemrs --planner X bench`` still works and means ``bench --planner X``. A
planner's options go after its name, so ``--planner-opt`` is refused, and so is every other
global option a run could not honour; ``--seed`` seeds every planner, ``--no-timings`` leaves
the seconds out (the same problems, planners and seed then give the same bytes, when every
planner's budgets are work, not wall clock).
"""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import click

from cemrs_bench.problems import load_problems
from cemrs_bench.report import write_report
from cemrs_bench.rows import read_rows, write_rows
from cemrs_bench.runner import TIMEOUT, PlannerRef, RunSpec, parse_planner, run_many
from cemrs_bench.summary import load_bounds, with_gaps
from cemrs_core.app import CommandContext, output_folder, pass_command_context
from cemrs_core.plugin import CemrsError

# The global options a bench takes; --planner as the default of its own, --format does not apply
TAKEN = ("planner", "seed", "debug", "format", "no_timings")


def _refuse_unsupported(cc: CommandContext) -> None:
    for name in cc.given:
        if name == "planner_opt":
            raise CemrsError("bench: --planner-opt is not supported; give a planner's options after its name: "
                             "--planner itags:goal_nodes=0,improve_seconds=0")
        if name not in TAKEN:
            raise CemrsError(f"bench: {cc.flag(name)} is not supported; a bench runs planners, with their defaults "
                             "but for the options after their names")


def _check_workers(scheduler: str | None, workers: int | None, in_process: bool) -> None:
    if scheduler is not None and (in_process or workers is not None):
        raise CemrsError("--scheduler runs on that scheduler's workers; give no --in-process or --workers with it")
    if in_process and workers is not None:
        raise CemrsError("--workers is for the local Dask cluster; give no --in-process with it")


def _planners(texts: tuple[str, ...], cc: CommandContext) -> list[PlannerRef]:
    given = list(dict.fromkeys(texts))
    refs = [parse_planner(t, cc.plugins) for t in given]
    for attr, what in (("ref", "planner and options"), ("label", "label")):
        seen: dict[str, str] = {}
        for text, r in zip(given, refs, strict=True):
            value = getattr(r, attr)
            if value in seen:
                raise CemrsError(f"--planner '{seen[value]}' and '{text}' have the same {what} ({value}); "
                                 "a bench tells planners apart by both")
            seen[value] = text
    return refs


@click.command("bench")
@click.argument("problems", nargs=-1, required=True, metavar="PROBLEM...")
@click.option("--planner", "planners", multiple=True, metavar="[LABEL=]NAME[:K=V,...]",
              help="Planner to run (repeatable), with options and an optional label for the report: "
                   "exact:time_limit=30, paper=itags:goal_nodes=0,improve_seconds=0.")
@click.option("-o", "--output", type=click.Path(file_okay=False, path_type=Path), required=True,
              help="Folder for runs.csv, summary.json, report.md and the figures; a bench there resumes.")
@click.option("--bounds", "bounds_file", type=click.Path(dir_okay=False, path_type=Path), metavar="FILE",
              help='Proven lower bounds: JSON {"PROBLEM": {"optimum": S} or {"bound": S}}.')
@click.option("--timeout", type=click.FloatRange(min=0, min_open=True), default=TIMEOUT, show_default=True,
              metavar="SECONDS",
              help="Seconds a run may take before it is stopped and recorded as failed.")
@click.option("--scheduler", metavar="ADDR", help="Dask scheduler to run on (tcp://HOST:PORT).")
@click.option("--workers", type=click.IntRange(min=1), help="Worker processes of the local cluster (default: CPUs).")
@click.option("--in-process", is_flag=True, help="Run one after another from this process, without Dask.")
@pass_command_context
def bench_cmd(cc: CommandContext, problems: tuple[str, ...], planners: tuple[str, ...], output: Path,
              bounds_file: Path | None, timeout: float, scheduler: str | None, workers: int | None,
              in_process: bool) -> None:
    """Run every planner on every PROBLEM (a scenario file, a folder of them, or a built-in
    name), check each plan, and write OUTPUT/runs.csv with summary.json, report.md, a
    performance profile and a time-to-gap plot.

    \b
    cemrs bench --planner itags --planner exact:time_limit=30 benchmarks/reference -o out/
    cemrs bench --planner paper=itags:goal_nodes=0,improve_seconds=0 --planner itags sar-1 sar-2 -o out/
    """
    _refuse_unsupported(cc)
    _check_workers(scheduler, workers, in_process)
    texts = planners or ((cc.settings.planner,) if "planner" in cc.given else ())
    if not texts:
        raise CemrsError("give --planner NAME[:K=V,...] at least once (cemrs plugins lists the planners)")
    refs = _planners(texts, cc)
    bounds, optima = load_bounds(bounds_file) if bounds_file is not None else ({}, {})
    chosen = load_problems(problems, cc.plugins)
    timings = not cc.settings.no_timings
    specs = [RunSpec(p, r, cc.settings.seed, timings, timeout) for p in chosen for r in refs]
    csv_path = output / "runs.csv"
    with output_folder(output):
        rows = with_gaps(run_many(specs, csv_path=csv_path, scheduler=scheduler, workers=workers,
                                  in_process=in_process), bounds)
    # the gaps are among this bench's runs: its rows get them, rows of other planners kept in the file none
    asked = {r.key: r for r in rows}
    write_rows(csv_path, [asked.get(r.key, replace(r, gap_best=None, gap_bound=None)) for r in read_rows(csv_path)])
    failed = [r for r in rows if r.status == "failed"]
    invalid = [r for r in rows if r.status == "invalid"]
    click.echo(f"cemrs: wrote {csv_path} ({len(rows)} runs, {len(failed)} failed, {len(invalid)} invalid)", err=True)
    if failed and len(failed) == len(rows):
        raise CemrsError(f"every run failed; the first, {failed[0].problem} {failed[0].planner}: {failed[0].error}")
    for what, bad in (("failed", failed), ("made a plan the check refused", invalid)):
        if bad:
            r = bad[0]
            click.echo(f"cemrs: warning: {len(bad)} runs {what} (column error); the first, {r.problem} "
                       f"{r.planner}: {r.error}", err=True)
    for path in write_report(output, rows, [r.label for r in refs], bounds, timings, optima):
        click.echo(f"cemrs: wrote {path}", err=True)
