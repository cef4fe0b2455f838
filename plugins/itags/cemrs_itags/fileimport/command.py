"""``cemrs import-itags``: the itags reader's own command (registered by ``cemrs_subcommands``;
the core adds the global options, which it does not read)."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import click

from cemrs_itags.fileimport.readers import SPEC


@click.command("import-itags")
@click.argument("problem", type=click.Path(path_type=Path))
@click.option("-o", "--output", type=click.Path(path_type=Path), help="Scenario file to write (.yaml or .json).")
@click.option("--map", "map_", type=click.Path(path_type=Path), help="ROS map_server YAML for the problem's pgm map.")
@click.option("--traits", default=None, help="Names for the traits, by position: a,b,c.")
@click.option("--force", is_flag=True, help="Overwrite OUTPUT when it exists.")
def import_itags_cmd(problem: Path, output: Path | None, map_: Path | None, traits: str | None, force: bool) -> None:
    """Convert an ITAGS (grstapse) problem file into a cemrs scenario."""
    from cemrs_core.plugin import check_target, save_scenario, scenario_yaml

    if output is not None:
        check_target(output, force)  # a missing folder, a directory, a file kept: before any work
    options: dict[str, Any] = {"map": map_, "traits": traits.split(",") if traits else None}
    result = SPEC.load(problem, options)
    # The reader's notes: renamed tasks, moved points, tasks left out, the map it used.
    for line in result.notes:
        click.echo(f"cemrs: {line}", err=True)
    domain = result.domain
    if output is None:
        click.echo(scenario_yaml(domain), nl=False)
    else:
        save_scenario(domain, output, force=force)  # atomic; never replaces a file without --force
        click.echo(f"cemrs: wrote {output} ({len(domain.robots)} robots, {len(domain.tasks)} tasks)", err=True)
