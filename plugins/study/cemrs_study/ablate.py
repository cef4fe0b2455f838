"""``cemrs ablate-z``: the ablation the paper chose its threshold Z = 0.1 from.

One explainer and one operator play the study's scenarios at each Z of a sweep. Per Z we
report the mean critical factors per explanation, the mean words per explanation, how well
the operator did (errors fixed %) and its extraneous repairs, and mark the knee.

Which curve the knee is taken on: words per explanation against Z. Z decides only which
schedule factors an explanation states, and the words are what a reader pays for them:
while Z climbs over the small differences the words fall fast, and once only the large
differences are left they barely move. Past that knee, a higher Z saves few words and only
hides factors the operator might need. The words are measured exactly on every
explanation, while the operator's success is a noisy mean over a few seeds, so a ratio
such as success per word would move the knee with the noise. The critical-factor curve
has the same shape (the words follow it) and is plotted beside it. The knee itself is
found by Kneedle (``cemrs_study.knee``).
"""

from __future__ import annotations

import json
import math
import statistics
from collections.abc import Callable, Sequence
from dataclasses import replace
from pathlib import Path
from typing import Any

import click

from cemrs_core.app import CommandContext, RunRow, output_folder, pass_command_context
from cemrs_core.plugin import DEFAULTS, CemrsError, write_atomic
from cemrs_study import runner
from cemrs_study.cliutil import check_workers, refuse_unsupported
from cemrs_study.commands import file_specs
from cemrs_study.knee import find_knee
from cemrs_study.summary import fixed_pct, injected, rnd

DEFAULT_ZS = (0.0, 0.025, 0.05, 0.1, 0.15, 0.2, 0.3, 0.5)
KNEE_CURVE = "words"
KNEE_METHOD = ("Kneedle: the point furthest below the chord of the normalised words-per-explanation "
               "against Z curve")
# Rows hold Z with 4 decimals (the CSV's), so a requested Z finds its rows within half of that.
_Z_TOL = 5e-5

RunMany = Callable[..., list[RunRow]]


def _mean(xs: Sequence[float]) -> float | None:
    return rnd(statistics.fmean(sorted(xs))) if xs else None


def point(z: float, rows: Sequence[RunRow]) -> dict[str, Any]:
    """The numbers of one Z: over its runs, failed ones left out."""
    ok = [r for r in rows if not r.error]
    with_errors = [r for r in ok if injected(r) > 0]
    return {
        "z": z, "runs": len(ok), "failed": len(rows) - len(ok),
        "critical": _mean([r.critical for r in ok if r.critical is not None]),
        "words": _mean([r.words for r in ok if r.words is not None]),
        "explained_runs": sum(1 for r in ok if r.words is not None),
        "fixed_pct": _mean([v for v in (fixed_pct(r) for r in with_errors) if v is not None]),
        "extraneous": _mean([float(r.extraneous) for r in with_errors]),
        "runs_with_errors": len(with_errors),
    }


def ablation(rows: Sequence[RunRow], zs: Sequence[float], *, explainer: str, operator: str,
             seeds: int) -> dict[str, Any]:
    """The ``ablation.json`` document: one point per Z (ascending) and the knee."""
    points = [point(z, [r for r in rows if math.isclose(r.threshold, z, abs_tol=_Z_TOL)]) for z in sorted(zs)]
    curve = [p for p in points if p[KNEE_CURVE] is not None]
    knee = find_knee([p["z"] for p in curve], [p[KNEE_CURVE] for p in curve])
    at = None if knee.index is None else curve[knee.index]
    return {
        "format": 1, "explainer": explainer, "operator": operator, "seeds": seeds,
        "points": points,
        "knee": {"curve": KNEE_CURVE, "method": KNEE_METHOD, "z": None if at is None else at["z"],
                 "distance": rnd(knee.distance) if at is not None else None,
                 "note": knee.note if at is None else ""},
    }


def table(doc: dict[str, Any]) -> str:
    """The sweep as a small fixed-width table, the knee's row marked."""
    def cell(x: float | None, digits: int) -> str:
        return "-" if x is None else f"{x:.{digits}f}"

    knee_z = doc["knee"]["z"]
    lines = [f"{'Z':>6}  {'runs':>4}  {'critical':>8}  {'words':>6}  {'fixed %':>7}  {'extraneous':>10}"]
    for p in doc["points"]:
        lines.append(f"{p['z']:>6.3f}  {p['runs']:>4}  {cell(p['critical'], 2):>8}  {cell(p['words'], 1):>6}  "
                     f"{cell(p['fixed_pct'], 1):>7}  {cell(p['extraneous'], 2):>10}"
                     + ("  <- knee" if knee_z is not None and p["z"] == knee_z else ""))
    knee = doc["knee"]
    lines.append(f"knee: Z = {knee_z:g} ({knee['method']})" if knee_z is not None
                 else f"knee: none ({knee['note']})")
    return "\n".join(lines)


def run_ablation(out: Path, *, explainer: str, operator: str, seeds: int, zs: Sequence[float],
                 budget: int = runner.BUDGET, planner: str = DEFAULTS.planner, first_seed: int = 0,
                 scenarios: Sequence[str] = (),
                 study: bool = True, scheduler: str | None = None,
                 workers: int | None = None, in_process: bool = False, progress: bool = True,
                 run_many: RunMany | None = None) -> tuple[dict[str, Any], list[Path]]:
    """Run the sweep (the study's scenario types and/or scenario files with truth blocks) and write
    runs.csv, ablation.json and ablation.png into ``out``; ``run_many`` replaces the runner's (tests)."""
    from cemrs_study.plots import ablation_plot  # matplotlib only when there is something to draw

    specs = file_specs(tuple(scenarios), [explainer], [operator], range(first_seed, first_seed + seeds), list(zs),
                       budget, planner)
    if study:
        specs += [replace(s, seed=s.seed + first_seed) for s in
                  runner.study_specs([explainer], [operator], seeds, thresholds=zs, budget=budget, planner=planner)]
    csv_path = out / "runs.csv"
    with output_folder(out):
        rows = (run_many or runner.run_many)(specs, csv_path=csv_path, scheduler=scheduler, workers=workers,
                                              in_process=in_process, progress=progress)
    doc = ablation(rows, zs, explainer=explainer, operator=operator, seeds=seeds)
    json_path = out / "ablation.json"
    write_atomic(json_path, json.dumps(doc, sort_keys=True, indent=2) + "\n", force=True)  # derived: rewritten
    return doc, [csv_path, json_path, ablation_plot(out / "ablation.png", doc)]


def check_zs(zs: Sequence[float]) -> tuple[float, ...]:
    """The sweep, ascending; two values the CSV cannot tell apart are a user error."""
    out = tuple(sorted(zs)) if zs else DEFAULT_ZS
    for a, b in zip(out, out[1:], strict=False):
        if f"{a:.4f}" == f"{b:.4f}":
            raise CemrsError(f"--z {a:g} and --z {b:g} are the same Z to 4 decimals; give distinct values")
    return out


@click.command("ablate-z")
@click.argument("scenarios", nargs=-1, metavar="[SCENARIO]...")
@click.option("--study", "study", is_flag=True,
              help="Play the paper's six study scenario types (the default when no SCENARIO is given).")
@click.option("--explainer", "explainer_", default=None, metavar="NAME", help="Explainer whose Z is swept "
              f"(default: {DEFAULTS.explainer}).")
@click.option("--operator", default="expectant", show_default=True, metavar="NAME", help="Simulated operator plugin.")
@click.option("--seeds", default=3, show_default=True, type=click.IntRange(min=1),
              help="Seeds per scenario type and Z: 0 .. N-1, or from --seed on.")
@click.option("-Z", "--z", "zs", multiple=True, type=click.FloatRange(min=0), metavar="Z",
              help=f"A value of Z to try (repeatable; default {', '.join(f'{z:g}' for z in DEFAULT_ZS)}).")
@click.option("--budget", default=runner.BUDGET, show_default=True, type=click.IntRange(min=1),
              help="Foils an operator may ask in one run.")
@click.option("-o", "--output", "out", required=True, type=click.Path(file_okay=False, path_type=Path),
              help="Folder for runs.csv, ablation.json and ablation.png; a sweep there resumes.")
@click.option("--scheduler", default=None, metavar="ADDR", help="Dask scheduler to run on (tcp://HOST:PORT).")
@click.option("--workers", default=None, type=click.IntRange(min=1),
              help="Worker processes of the local cluster (default: CPUs).")
@click.option("--in-process", is_flag=True, help="Run serially in this process, without Dask.")
@pass_command_context
def ablate_z_cmd(cc: CommandContext, scenarios: tuple[str, ...], study: bool, explainer_: str | None,
                 operator: str, seeds: int, zs: tuple[float, ...], budget: int, out: Path, scheduler: str | None,
                 workers: int | None, in_process: bool) -> None:
    """Sweep the critical-factor threshold Z and find the knee of the explanations' length;
    writes OUTPUT/runs.csv, ablation.json and ablation.png and prints the sweep.

    \b
    cemrs ablate-z --study --explainer cemrs --operator expectant --seeds 5 -o ablation/
    cemrs ablate-z scenarios/study-2.yaml --seeds 1 --z 0 --z 0.1 --z 0.3 -o ablation/ --in-process
    """
    refuse_unsupported(cc, "ablate-z")
    if "threshold" in cc.given:  # before the command: after it, -Z is this command's own --z
        raise CemrsError("ablate-z sweeps Z itself: give the values after the command, --z 0 --z 0.1 ...")
    check_workers(scheduler, workers, in_process)
    s = cc.settings
    explainer = explainer_ or s.explainer
    planner = s.planner
    plugins = cc.plugins
    # unknown names are one error now, not a failed row in every run
    plugins.planner_spec(planner)
    plugins.explainer_spec(explainer)
    plugins.operator_spec(operator)
    doc, paths = run_ablation(out, explainer=explainer, operator=operator, seeds=seeds, zs=check_zs(zs),
                              budget=budget, planner=planner, first_seed=s.seed,
                              scenarios=scenarios, study=study or not scenarios, scheduler=scheduler,
                              workers=workers, in_process=in_process)
    failed = sum(p["failed"] for p in doc["points"])
    if failed:
        click.echo(f"cemrs: warning: {failed} runs failed (column error of runs.csv)", err=True)
    if s.format == "json":
        click.echo(json.dumps(doc, sort_keys=True, indent=2))
    else:
        click.echo(table(doc))
    for path in paths:
        click.echo(f"cemrs: wrote {path}", err=True)

