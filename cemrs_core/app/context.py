"""The context every ``cemrs`` command is handed, the core's own and each plugin's alike.

The core adds the global options (``--format``, ``--debug``, ...) to every command except
those whose flags the command defines itself (``cemrs study`` has its own repeatable
``--explainer``); what the user gives them, before or after the command name, goes into the
context's ``Settings``, not to the command's function. A command asks for the context the
click way::

    @click.command("hello")
    @click.argument("who")
    @pass_command_context
    def hello(cc: CommandContext, who: str) -> None:
        click.echo(f"hello {who}: {cc.settings.planner} plans, {len(cc.plugins.names('planner'))} installed")
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, field, fields
from typing import TYPE_CHECKING, Any, TypeVar

import click

from cemrs_core.app.manager import Plugins
from cemrs_core.app.options import Settings, flag, make_options, parse_pairs

if TYPE_CHECKING:
    from cemrs_core.app.pipeline import Pipeline

C = TypeVar("C", bound=click.Command)


@dataclass
class CommandContext:
    """One run of ``cemrs``: its global settings, which of them the user gave, and the
    plugins (loaded on first use, so ``cemrs scenarios`` loads none). It is the click
    context's ``obj``; ``pass_command_context`` hands it to a command."""

    settings: Settings = field(default_factory=Settings)
    load: Callable[[], Plugins] = Plugins.load  # the cemrs group sets its own: one load per run
    _given: set[str] = field(default_factory=set, repr=False)
    _plugins: Plugins | None = field(default=None, repr=False)

    @property
    def plugins(self) -> Plugins:
        if self._plugins is None:
            self._plugins = self.load()
        return self._plugins

    @property
    def given(self) -> tuple[str, ...]:
        """The global options the user gave, before or after the command name: their
        ``Settings`` names, in the options' order."""
        return tuple(f.name for f in fields(Settings) if f.name in self._given)

    @staticmethod
    def flag(name: str) -> str:
        """The flag of global option ``name`` for a message (``planner_opt``: ``--planner-opt``)."""
        return flag(name)

    def keep(self, name: str, value: Any) -> None:
        """A global option's value as parsed at one level: the cemrs group's first, then the
        command's, so the later one wins and repeatable ones add up. None: not given there."""
        if value is None or value == ():
            return
        if isinstance(value, tuple):
            value = getattr(self.settings, name) + value
        setattr(self.settings, name, value)
        self._given.add(name)

    @property
    def planner_options(self) -> dict[str, str]:
        return parse_pairs(self.settings.planner_opt, "--planner-opt")

    @property
    def explainer_options(self) -> dict[str, str]:
        return parse_pairs(self.settings.explainer_opt, "--explainer-opt")

    def pipeline(self, explainer: bool = True) -> Pipeline:
        """The planner and (unless ``explainer`` is False) the explainer the settings name,
        with their options, comparator, filter, pack, Z and seed."""
        s = self.settings
        return self.plugins.pipeline(
            s.planner, s.explainer if explainer else None,
            planner_options=self.planner_options, explainer_options=self.explainer_options,
            comparator=s.comparator, filter=s.filter, templates=s.templates, template_dir=s.template_dir,
            threshold=s.threshold, seed=s.seed, check=not s.no_check,
        )


pass_command_context = click.make_pass_decorator(CommandContext)


def command_context(ctx: click.Context) -> CommandContext:
    """The run's context: the root click context's ``obj``, made there on first need (when
    ``cemrs`` runs without ``main``, as a test's ``make_cli(...).main()``)."""
    root = ctx.find_root()
    if not isinstance(root.obj, CommandContext):
        root.obj = CommandContext()
    return root.obj


def _keep(ctx: click.Context, name: str, value: Any) -> None:
    command_context(ctx).keep(name, value)


def global_params() -> list[click.Option]:
    """The global options, new objects for one command, their values kept in its context."""
    return make_options(_keep)


def add_global_options(command: C, listed: Sequence[str] | None = None) -> C:
    """Add the global options to ``command`` after its own, except any whose flag it has
    (its own ``--seed``, or the global ones added before: adding twice adds nothing).
    ``listed``: the ones its ``--help`` shows (default: all); the others still work."""
    taken = {opt for p in command.params for opt in (*p.opts, *p.secondary_opts)}
    for option in global_params():
        if taken.isdisjoint(option.opts):
            option.hidden = listed is not None and option.name not in listed
            command.params.append(option)
    return command
