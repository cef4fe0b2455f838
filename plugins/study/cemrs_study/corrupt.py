"""``cemrs corrupt``: inject errors into a problem description D, as the paper's study did.

Three kinds of error (the study's tuple (robot, task, speed)):

- robot errors change a robot type's trait amount, ``robot_types.T.traits.U`` (a column of Q);
- task errors change a task's requirement, ``tasks.M.requires.U`` (a row of Y*);
- speed errors change a robot type's speed, ``robot_types.T.speed`` (phi).

A binary trait (every amount and requirement 0 or 1: a robot has it or not) is flipped,
0 <-> 1. Any other amount, and a speed, is multiplied by a factor drawn from ``FACTORS``;
an amount of 0 is never a candidate, since scaling it changes nothing. Entries are drawn
without replacement, so no entry is changed twice, and every change is re-validated. The
file written holds the corrupted D and a ``truth:`` block with each changed entry's true
value, which ``plan`` and ``explain`` ignore and the study reads to know D*.
"""

from __future__ import annotations

import random
from collections.abc import Sequence
from pathlib import Path

import click

from cemrs_core.app import CommandContext, Truth, load_with_truth, pass_command_context
from cemrs_core.plugin import (
    CemrsError,
    Domain,
    Entry,
    all_entries,
    binary_traits,
    save_scenario,
    scenario_yaml,
    value_of,
    with_value,
)

# The factors a wrong amount or speed is scaled by: halves and quarters, doubles and triples,
# large enough that the changed value matters to a plan and none of them leaves it as it was.
FACTORS = (0.25, 0.5, 2.0, 3.0)
GROUPS = ("robot", "task", "speed")
# The six study scenarios' errors (robot, task, speed); type i is built on scenario sar-i.
STUDY_ERRORS: tuple[tuple[int, int, int], ...] = ((0, 0, 0), (3, 1, 1), (0, 0, 0), (2, 2, 1), (0, 5, 0), (3, 2, 0))
SUFFIXES = (".yaml", ".yml", ".json")
_WHAT = {"robot": "robot-trait entries (robot_types.T.traits.U)",
         "task": "task-requirement entries (tasks.M.requires.U)",
         "speed": "robot-type speeds (robot_types.T.speed)"}


def study_base(kind: int) -> str:
    """The built-in scenario study type ``kind`` (1..6) is made from."""
    return f"sar-{kind}"


def candidates(domain: Domain, group: str) -> list[Entry]:
    """The entries of one group whose change would be a real change, in D's entry order."""
    binary = binary_traits(domain)
    return [e for e in all_entries(domain) if e.group == group
            and (e.kind == "speed" or e.trait in binary or value_of(domain, e) != 0.0)]


def inject(domain: Domain, errors: Sequence[int], seed: int, source: str = "") -> tuple[Domain, Truth]:
    """D with ``errors`` = (robot, task, speed) entries changed, and the truth that undoes it.

    The same domain, errors and seed always give the same result."""
    if len(errors) != 3 or any(n < 0 for n in errors):
        raise CemrsError(f"errors must be three counts >= 0 (robot, task, speed), got {tuple(errors)}")
    rng = random.Random(seed)
    binary = binary_traits(domain)  # of the given D: a flipped trait stays binary, so this holds throughout
    order = {e: i for i, e in enumerate(all_entries(domain))}
    out = domain
    truth: list[tuple[Entry, float]] = []
    for group, n in zip(GROUPS, errors, strict=True):
        pool = candidates(domain, group)
        if n > len(pool):
            where = f"{source}: " if source else ""
            raise CemrsError(f"{where}{n} {group} errors asked for, but only {len(pool)} {_WHAT[group]} can change")
        for entry in sorted(rng.sample(pool, n), key=order.__getitem__):
            true = value_of(domain, entry)
            wrong = 1.0 - true if entry.trait in binary else true * rng.choice(FACTORS)
            try:
                out = with_value(out, entry, wrong)
            except ValueError as exc:  # the domain's own rules refuse the value
                raise CemrsError(f"{source}: {entry} = {wrong:g} is not a valid domain: {exc}") from None
            truth.append((entry, true))
    return out, Truth(tuple(truth))


def corrupted(ref: str, errors: Sequence[int], seed: int) -> tuple[Domain, Truth]:
    """Load scenario ``ref`` (a path or a built-in name) and inject ``errors`` with ``seed``."""
    domain, truth = load_with_truth(ref)
    if truth is not None:
        raise CemrsError(f"{ref}: already has injected errors (a truth: block); corrupt the scenario it came from")
    return inject(domain, errors, seed, source=str(ref))


def write(domain: Domain, truth: Truth, path: Path) -> None:
    """Save through a temporary file and a rename (``save_scenario``), with its truth block."""
    try:
        save_scenario(domain, path, truth)
    except OSError as exc:
        raise CemrsError(f"{path}: cannot write: {exc.strerror or exc}") from None


def _refuse_existing(paths: Sequence[Path], force: bool) -> None:
    existing = [p for p in paths if p.exists()]
    if existing and not force:
        more = f" (and {len(existing) - 1} more)" if len(existing) > 1 else ""
        raise CemrsError(f"{existing[0]} exists{more}; give --force to overwrite")


def write_study(folder: Path, seed: int, force: bool = False) -> list[Path]:
    """The six study scenario types as ``folder/study-1.yaml`` ... ``study-6.yaml``."""
    paths = [folder / f"study-{i}.yaml" for i in range(1, len(STUDY_ERRORS) + 1)]
    _refuse_existing(paths, force)
    made = [corrupted(study_base(i), errors, seed) for i, errors in enumerate(STUDY_ERRORS, 1)]
    try:
        folder.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise CemrsError(f"{folder}: cannot create: {exc.strerror or exc}") from None
    for path, (domain, truth) in zip(paths, made, strict=True):
        write(domain, truth, path)
    return paths


def _counts(truth: Truth) -> str:
    groups = [e.group for e in truth.injected()]
    return ", ".join(f"{groups.count(g)} {g}" for g in GROUPS) + " errors"


@click.command("corrupt")
@click.argument("scenario", required=False)
@click.option("--robot-errors", type=click.IntRange(min=0), default=0, show_default=True,
              help="Robot-trait entries to change (robot_types.T.traits.U).")
@click.option("--task-errors", type=click.IntRange(min=0), default=0, show_default=True,
              help="Task-requirement entries to change (tasks.M.requires.U).")
@click.option("--speed-errors", type=click.IntRange(min=0), default=0, show_default=True,
              help="Robot-type speeds to change (robot_types.T.speed).")
@click.option("--seed", "seed_", type=click.IntRange(0, 2**31 - 1), default=None,
              help="Seed of the injection, 0 to 2147483647 (default 0): the same seed writes the same file.")
@click.option("-o", "--output", type=click.Path(path_type=Path), help="Scenario file to write (.yaml or .json).")
@click.option("--study", "study_dir", type=click.Path(file_okay=False, path_type=Path), metavar="DIR",
              help="Write the six study scenario types to DIR/study-1.yaml ... study-6.yaml.")
@click.option("--force", is_flag=True, help="Overwrite files that exist.")
@pass_command_context
def corrupt_cmd(cc: CommandContext, scenario: str | None, robot_errors: int, task_errors: int, speed_errors: int,
                seed_: int | None, output: Path | None, study_dir: Path | None, force: bool) -> None:
    """Inject errors into SCENARIO (a file or a built-in name), recording the true values.

    \b
    cemrs corrupt sar-2 --robot-errors 3 --task-errors 1 --speed-errors 1 --seed 7 -o wrong.yaml
    cemrs corrupt --study scenarios/ --seed 7
    """
    # this command's --seed seeds the injection; the global one, given before the command, too
    seed = seed_ if seed_ is not None else cc.settings.seed
    if study_dir is not None:
        if scenario is not None or output is not None or robot_errors or task_errors or speed_errors:
            raise CemrsError("--study writes the six study scenarios; give no SCENARIO, -o or error counts with it")
        for path in write_study(study_dir, seed, force):
            click.echo(f"cemrs: wrote {path}", err=True)
        return
    if scenario is None:
        raise CemrsError("give a SCENARIO to corrupt, or --study DIR")
    if output is not None:
        if output.suffix.lower() not in SUFFIXES:
            raise CemrsError(f"{output}: unsupported file type '{output.suffix}'; use .yaml, .yml or .json")
        _refuse_existing([output], force)
    domain, truth = corrupted(scenario, (robot_errors, task_errors, speed_errors), seed)
    if output is None:
        click.echo(scenario_yaml(domain, truth=truth), nl=False)
        return
    write(domain, truth, output)
    click.echo(f"cemrs: wrote {output} ({_counts(truth)}, seed {seed})", err=True)

