"""Descriptors the hooks return: a normalised name, a description, a factory, options."""

from __future__ import annotations

import importlib
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

from cemrs_core.base.errors import PluginError

if TYPE_CHECKING:  # this module is imported by every hook module: it loads nothing heavy
    import click
    from pydantic import BaseModel

    from cemrs_core.model.domain import Domain
    from cemrs_core.plugin.protocols import Comparator, Explainer, Filter, Operator, Planner

NO_OPTIONS = "cemrs_core.plugin.nooptions:NoOptions"


def _normalise(name: str) -> str:
    n = name.strip().lower()
    if not n:
        raise ValueError("a plugin descriptor needs a non-empty name")
    return n


@dataclass(frozen=True)
class _Spec:
    name: str
    description: str

    def __post_init__(self) -> None:
        object.__setattr__(self, "name", _normalise(self.name))


def resolve(ref: str, what: str) -> Any:
    """The object a ``"package.module:attribute"`` reference names, imported now."""
    module, sep, attr = ref.partition(":")
    if not sep or not module or not attr:
        raise PluginError(f"{what}: {ref!r} is not a 'package.module:attribute' reference")
    try:
        return getattr(importlib.import_module(module), attr)
    except (ImportError, AttributeError) as exc:
        raise PluginError(f"{what}: cannot import {ref!r}: {type(exc).__name__}: {exc}") from exc


@dataclass(frozen=True)
class _Optioned(_Spec):
    """``options`` is the pydantic model of the options, or a ``"module:Model"`` reference
    imported only when options are validated or listed (listing commands stay fast)."""

    def options_model(self) -> type[BaseModel]:
        options: Any = getattr(self, "options")  # noqa: B009 - a field of each subclass
        if isinstance(options, str):
            options = resolve(options, f"options of '{self.name}'")
            object.__setattr__(self, "options", options)
        return options


PlannerMaker = Callable[[str, int], "Planner"]  # planners(name, seed): another installed planner


@dataclass(frozen=True)
class PlannerSpec(_Optioned):
    """``factory(options, seed)`` makes a Planner; ``options`` validates ``--planner-opt``.

    ``uses_planners``: the planner asks another installed planner for plans (the exact
    planner's hint). Its factory is then called as ``factory(options, seed, planners)``,
    where the ``PlannerMaker`` ``planners(name, seed)`` makes planner ``name`` with its
    default options through the plugin manager that makes this one (raising
    ``PluginError`` when no plugin it loaded provides it), so a plugin never builds a
    manager of its own and what the user disabled stays disabled."""

    factory: Callable[..., Planner] = field(repr=False)
    options: type[BaseModel] | str = NO_OPTIONS
    uses_planners: bool = False


@dataclass(frozen=True)
class ExplainerSpec(_Optioned):
    """``factory(options)`` makes an Explainer; ``templates`` it renders from a pack.

    ``pack`` is the explainer's own wording: templates the chosen pack (``--templates``)
    lacks are looked up there, so a third-party explainer works with any pack.
    """

    factory: Callable[[Any], Explainer] = field(repr=False)
    options: type[BaseModel] | str = NO_OPTIONS
    templates: tuple[str, ...] = ()
    pack: TemplatePackSpec | None = None


@dataclass(frozen=True)
class OperatorSpec(_Optioned):
    """``factory(options, seed)`` makes an Operator; ``options`` validates ``--operator NAME:key=value,...``."""

    factory: Callable[[Any, int], Operator] = field(repr=False)
    options: type[BaseModel] | str = NO_OPTIONS


@dataclass(frozen=True)
class ComparatorSpec(_Spec):
    """``factory()`` makes a Comparator (``--comparator`` picks it by name)."""

    factory: Callable[[], Comparator] = field(repr=False)


@dataclass(frozen=True)
class FilterSpec(_Spec):
    """``factory()`` makes a Filter (``--filter`` picks it by name)."""

    factory: Callable[[], Filter] = field(repr=False)


@dataclass(frozen=True)
class TemplatePackSpec(_Spec):
    """jinja2 templates shipped as package data: ``package``/``directory``/NAME.j2."""

    package: str
    directory: str = "templates"


@dataclass(frozen=True)
class ReaderResult:
    """What a scenario reader gives back: the domain and notes for the user.

    ``notes`` are one line each (a renamed task, a point moved off an obstacle, the map
    used); the CLI prints them on stderr as ``cemrs: NOTE``.
    """

    domain: Domain
    notes: tuple[str, ...] = ()


@dataclass(frozen=True)
class ScenarioReaderSpec(_Spec):
    """Reads a problem file of another format into a Domain.

    ``accepts(path, head)`` gets the first 4 KiB of the file and says whether this
    reader understands it; ``read(path, options)`` returns a ``ReaderResult`` (a bare
    ``Domain`` is accepted too, with no notes).
    """

    accepts: Callable[[Path, bytes], bool] = field(repr=False)
    read: Callable[[Path, dict[str, Any]], ReaderResult | Domain] = field(repr=False)

    def load(self, path: Path, options: dict[str, Any]) -> ReaderResult:
        """Call ``read`` inside the error boundary and always return a ReaderResult."""
        from cemrs_core.model.domain import Domain
        from cemrs_core.plugin.boundary import guard

        with guard("scenario reader", self.name):
            result = self.read(path, options)
        if isinstance(result, Domain):
            return ReaderResult(result)
        if not isinstance(result, ReaderResult):
            raise PluginError(f"scenario reader '{self.name}' returned {type(result).__name__}, "
                              "not a ReaderResult or a Domain")
        return result


@dataclass(frozen=True)
class SubcommandSpec(_Spec):
    """A command a plugin adds to ``cemrs``: ``command`` is a click command, or a
    ``"package.module:command"`` reference imported only when the command runs (``cemrs
    --help`` then shows ``description``), so a plugin's command costs nothing to the others.

    The core adds the global options (``--format``, ``--debug`` and the rest) to it, except
    any whose flag it defines itself; ``listed_options`` names those its ``--help`` shows
    (default: all), for a command that refuses the others. Errors it raises as
    ``CemrsError`` become one line and exit status 2, like the core's own commands'.
    """

    command: click.Command | str = field(repr=False)
    listed_options: tuple[str, ...] | None = None

    def load_command(self) -> click.Command:
        """The click command, imported now when it was given as a reference."""
        import click

        command: Any = self.command
        if isinstance(command, str):
            command = resolve(command, f"command '{self.name}'")
            if not isinstance(command, click.Command):
                raise PluginError(f"command '{self.name}': {self.command!r} is a {type(command).__name__}, "
                                  "not a click command")
            object.__setattr__(self, "command", command)
        return command
