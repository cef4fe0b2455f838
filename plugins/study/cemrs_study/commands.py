"""``cemrs study``: simulated operators check scenarios with each explainer; runs.csv and a report.

The command takes several ``--explainer`` and ``-Z`` values, so it drops the global
single-valued ones from itself and defines its own (repeatable); ``cemrs --explainer X
study`` still works and means ``study --explainer X``. The global options a run cannot
honour (each run uses the plugins' default comparator, filter, templates and options) are
refused rather than ignored, and left out of ``--help``; ``--format`` and ``--no-timings``
do not apply (the study writes files, not a result on stdout).
"""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path
from typing import Any

import click

from cemrs_core.app import Plugins, global_options, load_with_truth, parse_ref
from cemrs_core.plugin import CemrsError
from cemrs_study.cliutil import drop_params, group_value, output_folder
from cemrs_study.report import write_report
from cemrs_study.runner import RunSpec, run_many, study_specs

# The global options a study takes: its own --explainer, -Z and --seed replace three of them,
# and --format and --no-timings do not apply (it prints no result). Every other one (the
# comparator, filter, templates, plugin options, ...) a run could not honour, so it is refused.
TAKEN = ("planner", "explainer", "threshold", "seed", "debug", "format_", "no_timings")


def _global_params() -> list[click.Parameter]:
    @global_options
    def probe(**_: Any) -> None: ...

    return click.command()(probe).params


# global option (parameter name) -> its flag, for those a study run does not take
UNSUPPORTED = {p.name: max(p.opts, key=len) for p in _global_params() if p.name and p.name not in TAKEN}


def _option(ctx: click.Context, values: dict[str, Any], name: str) -> Any:
    """A global option given after the command, else before it, else None (the later one wins)."""
    value = values.get(name)
    return value if value not in (None, ()) else group_value(ctx, name)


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
              help="Explainer to compare (repeatable; default: cemrs), with options: cemrs:style=paper.")
@click.option("--operator", "operators", multiple=True, required=True, metavar="NAME[:K=V,...]",
              help="Simulated operator plugin (repeatable), e.g. expectant or expectant:diagnose=false.")
@click.option("--seeds", type=click.IntRange(min=1), default=10, show_default=True,
              help="Seeds per scenario, explainer, operator and Z: 0 .. N-1, or from --seed on.")
@click.option("-Z", "--threshold", "thresholds", type=click.FloatRange(min=0), multiple=True, metavar="Z",
              help="Critical-factor threshold Z (repeatable; default: 0.1).")
@click.option("--budget", type=click.IntRange(min=1), default=20, show_default=True,
              help="Foils an operator may ask in one run.")
@click.option("-o", "--output", type=click.Path(file_okay=False, path_type=Path), required=True,
              help="Folder for runs.csv and the report; a study there resumes.")
@click.option("--scheduler", metavar="ADDR", help="Dask scheduler to run on (tcp://HOST:PORT).")
@click.option("--workers", type=click.IntRange(min=1), help="Worker processes of the local cluster (default: CPUs).")
@click.option("--in-process", is_flag=True, help="Run serially in this process, without Dask.")
@click.option("--seed", "first_seed", type=click.IntRange(0, 2**31 - 1), default=None,
              help="First seed (default 0): the runs use seeds S .. S+N-1.")
@global_options
@click.pass_context
def study_cmd(ctx: click.Context, scenarios: tuple[str, ...], study: bool, explainers: tuple[str, ...],
              operators: tuple[str, ...], seeds: int, thresholds: tuple[float, ...], budget: int, output: Path,
              scheduler: str | None, workers: int | None, in_process: bool, first_seed: int | None,
              **values: Any) -> None:
    """Simulated operators check scenarios with each explainer's help; writes OUTPUT/runs.csv
    and the report.

    \b
    cemrs study --study --explainer cemrs --explainer cmaoe --operator expectant --seeds 10 -o out/
    cemrs study scenarios/study-2.yaml --operator expectant --seeds 2 -o out/ --in-process
    """
    for name, flag in UNSUPPORTED.items():
        if _option(ctx, values, name) not in (None, (), False):
            raise CemrsError(f"study: {flag} is not supported; every run uses the plugins' defaults")
    if not study and not scenarios:
        raise CemrsError("give --study or scenario files (with truth: blocks, as cemrs corrupt writes)")
    if scheduler is not None and (in_process or workers is not None):
        raise CemrsError("--scheduler runs on that scheduler's workers; give no --in-process or --workers with it")
    if in_process and workers is not None:
        raise CemrsError("--workers is for the local Dask cluster; give no --in-process with it")
    chosen = list(dict.fromkeys(explainers or (group_value(ctx, "explainer") or "cemrs",)))
    given_z = group_value(ctx, "threshold")
    zs = list(dict.fromkeys(thresholds or (0.1 if given_z is None else given_z,)))
    planner = _option(ctx, values, "planner") or "itags"
    first = first_seed if first_seed is not None else group_value(ctx, "seed") or 0
    plugins = ctx.find_root().meta.get("cemrs.plugins")
    if not isinstance(plugins, Plugins):
        plugins = Plugins.load()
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


drop_params(study_cmd, "explainer", "threshold", "seed")  # this command's own take several values, or a first seed
for _param in study_cmd.params:  # still read (to refuse them in one line), but not offered in --help
    if isinstance(_param, click.Option) and _param.name in UNSUPPORTED.keys() | {"format_", "no_timings"}:
        _param.hidden = True
