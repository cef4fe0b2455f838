"""``cemrs generate``: write problems of a family, one scenario file per seed.

``cemrs generate FAMILY -n N --robots R --tasks T --seed S -o DIR`` writes
``DIR/FAMILY-RxT-seedK.yaml`` for K = S .. S+N-1 (the domain's own name, which ``cemrs
bench`` reads the family and size back from); the grid family writes its map beside each,
``DIR/maps/FAMILY-RxT-seedK.yaml`` and ``.pgm``. Nothing is overwritten without ``--force``:
every file is checked before the first is written. ``cemrs generate`` alone, or with
``--list``, lists the families. The same arguments write the same bytes.
"""

from __future__ import annotations

from pathlib import Path

import click

from cemrs_core.app import FAMILIES, CommandContext, ProblemFamily, pass_command_context, problem_family
from cemrs_core.plugin import CemrsError, save_scenario

# The global options generate takes: --seed (the default of its own) and --debug; the
# others (planner, explainer, format, ...) have nothing to act on here.
TAKEN = ("seed", "debug")
MAX_SEED = 2**31 - 1
MAX_ROBOTS, MAX_TASKS = 200, 200  # the scenario format's limits (docs/scenario-format.md)


def family_table() -> str:
    """The families, one a line: name, smallest size, what it is."""
    width = max(len(name) for name in FAMILIES)
    lines = [f"{'family':<{width}}  smallest  what it is"]
    for f in FAMILIES.values():
        lines.append(f"{f.name:<{width}}  {f'{f.min_robots}x{f.min_tasks}':<8}  {f.summary}")
    return "\n".join(lines) + "\n"


def targets(family: ProblemFamily, n_robots: int, n_tasks: int, seeds: range, folder: Path) -> list[Path]:
    """Every file the problems of ``seeds`` take in ``folder``, scenarios and maps."""
    return [folder / rel for seed in seeds for rel in family.files(n_robots, n_tasks, seed)]


def write_problems(family: ProblemFamily, n_robots: int, n_tasks: int, seeds: range, folder: Path,
                   force: bool = False) -> list[list[Path]]:
    """Write one problem per seed into ``folder``: for each, its scenario then its map files.

    Without ``force`` a file already there is an error before anything is written."""
    family.check_size(n_robots, n_tasks)
    if folder.exists() and not folder.is_dir():
        raise CemrsError(f"{folder}: not a folder")
    existing = [p for p in targets(family, n_robots, n_tasks, seeds, folder) if p.exists()]
    if existing and not force:
        more = f" (and {len(existing) - 1} more)" if len(existing) > 1 else ""
        raise CemrsError(f"{existing[0]} exists{more}; give --force to overwrite")
    try:
        folder.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise CemrsError(f"{folder}: cannot create: {exc.strerror or exc}") from None
    written = []
    for seed in seeds:
        scenario, *maps = (folder / rel for rel in family.files(n_robots, n_tasks, seed))
        try:
            domain = family.make(n_robots, n_tasks, seed, folder)
        except OSError as exc:  # the grid family's map files
            raise CemrsError(f"{folder}: cannot write a map: {exc.strerror or exc}") from None
        save_scenario(domain, scenario, force=force)
        written.append([scenario, *maps])
    return written


@click.command("generate")
@click.argument("family", required=False)
@click.option("-n", "count", type=click.IntRange(1, 10_000), default=1, show_default=True,
              help="Problems to write, one per seed: S, S+1, ..., S+N-1.")
@click.option("--robots", type=click.IntRange(1, MAX_ROBOTS), default=10, show_default=True,
              help="Robots in each problem.")
@click.option("--tasks", type=click.IntRange(1, MAX_TASKS), default=20, show_default=True,
              help="Tasks in each problem.")
@click.option("--seed", "seed_", type=click.IntRange(0, MAX_SEED), default=None,
              help="First seed, 0 to 2147483647 (default: the global --seed, else 0); the same seed, the same bytes.")
@click.option("-o", "--output", "folder", type=click.Path(path_type=Path), metavar="DIR",
              help="Folder to write the problems in (made if need be).")
@click.option("--force", is_flag=True, help="Overwrite files that exist.")
@click.option("--list", "list_", is_flag=True, help="List the families and stop.")
@pass_command_context
def generate_cmd(cc: CommandContext, family: str | None, count: int, robots: int, tasks: int, seed_: int | None,
                 folder: Path | None, force: bool, list_: bool) -> None:
    """Write N problems of FAMILY into DIR as FAMILY-RxT-seedS.yaml, seeds S to S+N-1.

    Without FAMILY, or with --list, list the families (docs/generate.md says what each
    stresses).

    \b
    cemrs generate --list
    cemrs generate districts -n 5 --robots 10 --tasks 20 --seed 0 -o problems/
    cemrs generate grid --robots 4 --tasks 7 -o problems/   # and problems/maps/*.pgm
    """
    for name in cc.given:
        if name not in TAKEN:
            raise CemrsError(f"generate: {cc.flag(name)} is not supported; generate only writes problems")
    if list_ or family is None:
        click.echo(family_table(), nl=False)
        return
    chosen = problem_family(family)
    if folder is None:
        raise CemrsError("generate: give -o DIR, the folder to write the problems in")
    seed = seed_ if seed_ is not None else cc.settings.seed  # this command's --seed, or the global one
    if seed + count - 1 > MAX_SEED:
        raise CemrsError(f"--seed {seed} with -n {count} goes past the last seed, {MAX_SEED}")
    seeds = range(seed, seed + count)
    for scenario, *maps in write_problems(chosen, robots, tasks, seeds, folder, force):
        extra = f" (map {', '.join(str(m) for m in maps)})" if maps else ""
        click.echo(f"cemrs: wrote {scenario}{extra}", err=True)
    which = f"seeds {seed}..{seed + count - 1}" if count > 1 else f"seed {seed}"
    click.echo(f"cemrs: {count} {chosen.name} problem{'s' if count > 1 else ''} of {robots} robots and {tasks} tasks, "
               f"{which}, in {folder}", err=True)
