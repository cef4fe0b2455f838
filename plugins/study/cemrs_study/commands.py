"""``cemrs study``: simulated operators check scenarios with each explainer; runs.csv and a report.

The command takes several ``--explainer`` and ``-Z`` values and a first ``--seed``, so it
defines its own (repeatable) ones and the core adds no global one of those flags; ``cemrs
--explainer X study`` still works and means ``study --explainer X``. The global options a
run cannot honour (each run uses the plugins' default comparator, filter, templates and
options) are refused rather than ignored, and left out of ``--help`` (the ``listed_options``
of its descriptor); ``--format`` and ``--no-timings`` do not apply (the study writes files,
not a result on stdout).
"""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import click

from cemrs_core.app import CommandContext, load_with_truth, output_folder, parse_ref, pass_command_context
from cemrs_core.plugin import DEFAULTS, CemrsError
from cemrs_study.cliutil import check_workers, refuse_unsupported
from cemrs_study.report import write_report
from cemrs_study.runner import BUDGET, RunSpec, run_many, study_specs


def file_specs(scenarios: tuple[str, ...], explainers: list[str], operators: list[str], seeds: range,
               thresholds: list[float], budget: int, planner: str) -> list[RunSpec]:
    """Runs of scenario files as they are: each file's truth block says what is wrong in it."""
    specs = []
    for ref in scenarios:
        load_with_truth(ref)  # a file that does not load is an error now, not a failed run per seed
        kind = Path(ref).stem if Path(ref).exists() else ref
        specs += [RunSpec(ref, None, kind, e, o, s, z, planner, budget)
                  for e in explainers for o in operators for z in thresholds for s in seeds]
    return specs


@click.command("study")
@click.argument("scenarios", nargs=-1, metavar="[SCENARIO]...")
@click.option("--study", "study", is_flag=True,
              help="Run the paper's six study scenario types (type i: sar-i with the i-th error tuple).")
@click.option("--explainer", "explainers", multiple=True, metavar="NAME[:K=V,...]",
              help=f"Explainer to compare (repeatable; default: {DEFAULTS.explainer}), with options: "
                   "cemrs:style=paper.")
@click.option("--operator", "operators", multiple=True, required=True, metavar="NAME[:K=V,...]",
              help="Simulated operator plugin (repeatable), e.g. expectant or expectant:diagnose=false.")
@click.option("--seeds", type=click.IntRange(min=1), default=10, show_default=True,
              help="Seeds per scenario, explainer, operator and Z: 0 .. N-1, or from --seed on.")
@click.option("-Z", "--threshold", "thresholds", type=click.FloatRange(min=0), multiple=True, metavar="Z",
              help=f"Critical-factor threshold Z (repeatable; default: {DEFAULTS.threshold:g}).")
@click.option("--budget", type=click.IntRange(min=1), default=BUDGET, show_default=True,
              help="Foils an operator may ask in one run.")
@click.option("-o", "--output", type=click.Path(file_okay=False, path_type=Path), required=True,
              help="Folder for runs.csv and the report; a study there resumes.")
@click.option("--scheduler", metavar="ADDR", help="Dask scheduler to run on (tcp://HOST:PORT).")
@click.option("--workers", type=click.IntRange(min=1), help="Worker processes of the local cluster (default: CPUs).")
@click.option("--in-process", is_flag=True, help="Run serially in this process, without Dask.")
@click.option("--seed", "first_seed", type=click.IntRange(0, 2**31 - 1), default=None,
              help="First seed (default 0): the runs use seeds S .. S+N-1.")
@pass_command_context
def study_cmd(cc: CommandContext, scenarios: tuple[str, ...], study: bool, explainers: tuple[str, ...],
              operators: tuple[str, ...], seeds: int, thresholds: tuple[float, ...], budget: int, output: Path,
              scheduler: str | None, workers: int | None, in_process: bool, first_seed: int | None) -> None:
    """Simulated operators check scenarios with each explainer's help; writes OUTPUT/runs.csv
    and the report.

    \b
    cemrs study --study --explainer cemrs --explainer cmaoe --operator expectant --seeds 10 -o out/
    cemrs study scenarios/study-2.yaml --operator expectant --seeds 2 -o out/ --in-process
    """
    refuse_unsupported(cc, "study")
    if not study and not scenarios:
        raise CemrsError("give --study or scenario files (with truth: blocks, as cemrs corrupt writes)")
    check_workers(scheduler, workers, in_process)
    given = cc.settings  # the global --explainer, -Z and --seed, given before the command, are defaults here
    chosen = list(dict.fromkeys(explainers or (given.explainer,)))
    zs = list(dict.fromkeys(thresholds or (given.threshold,)))
    planner = given.planner
    first = first_seed if first_seed is not None else given.seed
    plugins = cc.plugins
    # unknown names are one error now, not a failed row in every run
    plugins.planner_spec(planner)
    for e in chosen:  # options are checked too: "cemrs:style=paper" is the explainer with an option
        plugins.explainer(*parse_ref(e, "explainer"))
    for o in dict.fromkeys(operators):
        plugins.operator(*parse_ref(o, "operator"))
    specs = file_specs(scenarios, chosen, list(dict.fromkeys(operators)), range(first, first + seeds), zs,
                       budget, planner)
    if study:
        specs += [replace(s, seed=s.seed + first)
                  for s in study_specs(chosen, dict.fromkeys(operators), seeds, zs, budget, planner)]
    csv_path = output / "runs.csv"
    with output_folder(output):
        rows = run_many(specs, csv_path=csv_path, scheduler=scheduler, workers=workers, in_process=in_process)
    failed = [r for r in rows if r.error]
    click.echo(f"cemrs: wrote {csv_path} ({len(rows)} runs, {len(failed)} failed)", err=True)
    if failed and len(failed) == len(rows):
        raise CemrsError(f"every run failed; the first: {failed[0].error}")
    if failed:
        r = failed[0]
        click.echo(f"cemrs: warning: {len(failed)} runs failed (column error); the first, {r.scenario} "
                   f"{r.explainer} {r.operator} seed {r.seed}: {r.error}", err=True)
    for path in write_report(output, rows):
        click.echo(f"cemrs: wrote {path}", err=True)

