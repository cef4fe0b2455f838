"""``cemrs new-plugin KIND NAME [DIR]``: a skeleton plugin that installs and passes the contract suite."""

from __future__ import annotations

import shlex
from pathlib import Path
from typing import Any

import click

from cemrs_core.app import CommandContext, pass_command_context
from cemrs_core.plugin import CemrsError
from cemrs_scaffold.generate import KINDS, check_directory, check_name, write
from cemrs_scaffold.plugin import LISTED


class _Kind(click.Choice):
    """A click.Choice whose refusal is one line and exit 2, like every other cemrs error."""

    def convert(self, value: Any, param: click.Parameter | None, ctx: click.Context | None) -> Any:
        try:
            return super().convert(value, param, ctx)
        except click.BadParameter:
            raise CemrsError(f"unknown plugin kind '{value}'; kinds: {', '.join(KINDS)}") from None


@click.command("new-plugin")
@click.argument("kind", type=_Kind(KINDS), metavar="KIND")
@click.argument("name")
@click.argument("directory", metavar="[DIR]", required=False, type=click.Path(path_type=Path))
@click.option("--force", is_flag=True, help="Write into DIR even if it is not empty (replacing the skeleton's files).")
@pass_command_context
def new_plugin_cmd(cc: CommandContext, kind: str, name: str, directory: Path | None, force: bool) -> None:
    """Write a skeleton KIND plugin called NAME into DIR (default ./cemrs-NAME).

    KIND is planner, explainer, templates (a template pack), operator (a simulated
    operator for cemrs study), comparator or filter (a critical-factor filter). NAME
    names the plugin, its entry point and its package cemrs_NAME: lower-case letters,
    digits and _, starting with a letter.
    The skeleton installs with pip, and its tests run cemrs's contract suite.
    """
    unused = [cc.flag(n) for n in cc.given if n not in LISTED]
    if unused:
        raise CemrsError(f"new-plugin takes no {unused[0]}: its options are --force and --debug")
    directory = directory if directory is not None else Path(f"cemrs-{name}")
    check_name(name, directory)
    check_directory(directory, force)
    skeleton = write(kind, name, directory)
    shown = _shell_path(directory)
    what = "template pack" if kind == "templates" else kind
    click.echo(f"cemrs: wrote {what} plugin '{name}' (package {skeleton.package}) in {shown}:", err=True)
    for file in skeleton.files:
        click.echo(f"    {file}", err=True)
    click.echo("cemrs: next, install it and run its tests:", err=True)
    click.echo(f"    pip install -e {shown}", err=True)
    click.echo(f"    pytest {_shell_path(directory / 'tests')}", err=True)


def _shell_path(path: Path) -> str:
    """``path`` as a user pastes it: pip needs ./x, not x, to read a bare name as a folder."""
    text = str(path)
    if not path.is_absolute() and not text.startswith("."):
        text = f"./{text}"
    return shlex.quote(text)
