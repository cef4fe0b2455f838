"""The ``cemrs`` command: errors become one line on stderr and exit status 2.

The core's own commands (``cemrs_core.cli.commands``, registered like a plugin) and every
plugin's ``cemrs_subcommands`` are one click group; each command gets the global options
and is handed the run's ``CommandContext``. The plugins are loaded once, when first needed:
to list the commands, to find a plugin's command, or by a command that uses them (``cemrs
scenarios`` needs none).
"""

from __future__ import annotations

import logging
import sys
import traceback
import warnings
from collections.abc import Callable
from typing import Any

import click

from cemrs_core import __version__
from cemrs_core.app.context import CommandContext, add_global_options, command_context, global_params
from cemrs_core.app.manager import Plugins
from cemrs_core.app.options import Settings
from cemrs_core.base.errors import CemrsError, PluginError
from cemrs_core.cli import commands
from cemrs_core.plugin.boundary import guard
from cemrs_core.plugin.descriptors import SubcommandSpec

CORE = "cemrs_core"  # the name the core's own commands are registered under, as a plugin's name


def core_plugins() -> Plugins:
    """A plugin manager holding the core's own plugin (its commands) and no installed one."""
    plugins = Plugins.empty()
    plugins.register(commands, CORE, distribution="cemrs", version=__version__)
    return plugins


class CemrsGroup(click.Group):
    """A group whose plugin commands given as references are imported only when used:
    ``cemrs --help`` lists them by their descriptors' descriptions."""

    def __init__(self, *args: Any, **kwargs: Any) -> None:
        super().__init__(*args, **kwargs)
        self.lazy: dict[str, tuple[SubcommandSpec, str]] = {}  # name -> (spec, owning plugin)
        self.loader: Callable[[], Plugins] = Plugins.load  # set by make_cli
        self.loaded: Plugins | None = None

    def add_lazy(self, spec: SubcommandSpec, owner: str) -> None:
        self.lazy[spec.name] = (spec, owner)

    def plugins(self) -> Plugins:
        """The plugins (loaded now, on first need) with their commands added to the group."""
        if self.loaded is None:
            self.loaded = self.loader()
            add_subcommands(self, self.loaded)
        return self.loaded

    def invoke(self, ctx: click.Context) -> Any:
        command_context(ctx).load = self.plugins  # the run's commands use the group's plugins
        return super().invoke(ctx)

    def list_commands(self, ctx: click.Context) -> list[str]:
        self.plugins()
        return sorted(set(self.commands) | set(self.lazy))

    def get_command(self, ctx: click.Context, cmd_name: str) -> click.Command | None:
        if cmd_name not in self.commands:  # a plugin's command, or none
            self.plugins()
        if cmd_name not in self.commands and cmd_name in self.lazy:
            spec, owner = self.lazy[cmd_name]
            with guard("plugin", owner):
                self.commands[cmd_name] = add_global_options(spec.load_command(), spec.listed_options)
        return super().get_command(ctx, cmd_name)

    def format_commands(self, ctx: click.Context, formatter: click.HelpFormatter) -> None:
        rows: list[tuple[str, str]] = []
        limit = formatter.width - 6 - max((len(n) for n in self.list_commands(ctx)), default=0)
        for name in self.list_commands(ctx):
            command = self.commands.get(name)
            if command is None:  # a descriptor's description, worded like a docstring's first line
                text = self.lazy[name][0].description
                rows.append((name, text[:1].upper() + text[1:]))
            elif not command.hidden:
                rows.append((name, command.get_short_help_str(limit)))
        if rows:
            with formatter.section("Commands"):
                formatter.write_dl(rows)


def make_cli(plugins: Plugins | Callable[[], Plugins]) -> CemrsGroup:
    """The ``cemrs`` group: the core's own commands and the installed plugins' commands
    (``plugins``, or a function that loads them when first needed)."""

    @click.group(cls=CemrsGroup, context_settings={"help_option_names": ["-h", "--help"]})
    @click.version_option(__version__, prog_name="cemrs")
    def cli() -> None:
        """Contrastive explanations of multi-robot plans (CE-MRS).

        Plan a scenario, then ask why the plan is as it is:

          cemrs plan sar-1

          cemrs explain sar-1 --foil "firetruck1 -> D1"
        """

    cli.params[:0] = global_params()  # as given before the command name
    add_subcommands(cli, core_plugins())
    if isinstance(plugins, Plugins):
        cli.loaded = plugins
        add_subcommands(cli, plugins)
    else:
        cli.loader = plugins
    return cli


def add_subcommands(group: CemrsGroup, plugins: Plugins) -> None:
    """Every plugin command, named by its descriptor, with the global options; a clash with
    another command is an error."""
    for spec in plugins.subcommands():
        owner = plugins.owner("subcommand", spec.name)
        if spec.name in group.commands or spec.name in group.lazy:
            raise PluginError(f"plugin '{owner}' adds command '{spec.name}', which cemrs already has")
        if isinstance(spec.command, str):
            group.add_lazy(spec, owner)
        else:
            group.add_command(add_global_options(spec.command, spec.listed_options), spec.name)


def main(argv: list[str] | None = None) -> None:
    logging.basicConfig(stream=sys.stderr, level=logging.WARNING, format="cemrs: %(levelname)s: %(message)s")
    # numpy's overflow and invalid-value warnings are about numbers the models already
    # bound; a user reads cemrs's own lines, not a library's second line.
    warnings.filterwarnings("ignore", category=RuntimeWarning)
    context = CommandContext()  # filled in as click parses: _report reads --debug from it
    settings = context.settings
    try:
        make_cli(Plugins.load).main(args=argv, prog_name="cemrs", standalone_mode=False, obj=context)
    except click.exceptions.Abort:
        click.echo("cemrs: aborted", err=True)
        sys.exit(130)
    except click.UsageError as exc:  # one line, as every other error (the usage is in --help)
        command = exc.ctx.command_path if exc.ctx is not None else "cemrs"
        click.echo(f"cemrs: error: {' '.join(exc.format_message().split())} (see '{command} --help')", err=True)
        sys.exit(2)
    except click.ClickException as exc:
        click.echo(f"cemrs: error: {' '.join(exc.format_message().split())}", err=True)
        sys.exit(exc.exit_code if exc.exit_code else 2)
    except click.exceptions.Exit as exc:
        sys.exit(exc.exit_code)
    except CemrsError as exc:
        _report(exc, settings)
        sys.exit(2)
    except Exception as exc:  # a bug of ours: still one line, with --debug for the trace
        _report(exc, settings, prefix=f"internal error ({type(exc).__name__}): ")
        sys.exit(2)


def _report(exc: BaseException, settings: Settings, prefix: str = "") -> None:
    # --debug as click parsed it: the word inside a foil or a path is not the option.
    if settings.debug:
        traceback.print_exception(exc, file=sys.stderr)
    message = " ".join(str(exc).split())  # one line, whatever a library put in its message
    click.echo(f"cemrs: error: {prefix}{message}", err=True)
