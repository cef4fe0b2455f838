"""Global options, accepted before or after the command (``cemrs --planner x plan`` and
``cemrs plan --planner x`` mean the same); the one given after the command wins, and the
repeatable ones add up. Their values go into the ``Settings`` of the command context
(``cemrs_core.app.context``), not to a command's function."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import click

from cemrs_core.base.defaults import DEFAULTS
from cemrs_core.base.limits import DECIMAL, MAX_NUMBER


@dataclass
class Settings:
    """The global options of one run, as merged from both sides of the command name."""

    planner: str = DEFAULTS.planner
    explainer: str = DEFAULTS.explainer
    comparator: str = DEFAULTS.comparator
    filter: str = DEFAULTS.filter
    templates: str = DEFAULTS.templates
    template_dir: Path | None = None
    threshold: float = DEFAULTS.threshold
    format: str = "text"
    seed: int = DEFAULTS.seed
    planner_opt: tuple[str, ...] = field(default_factory=tuple)
    explainer_opt: tuple[str, ...] = field(default_factory=tuple)
    no_timings: bool = False
    no_check: bool = False
    debug: bool = False
    verify: bool = False


class _Plain:
    """A number as a user types it (``DECIMAL``), checked when the option is parsed."""

    def convert(self, value: Any, param: click.Parameter | None, ctx: click.Context | None) -> Any:
        if isinstance(value, str) and (not DECIMAL.match(value.strip()) or len(value) > MAX_NUMBER):
            self.fail(f"{value[:MAX_NUMBER]!r} is not a plain decimal number", param, ctx)  # type: ignore[attr-defined]
        return super().convert(value, param, ctx)  # type: ignore[misc]


class Finite(_Plain, click.FloatRange):
    name = "number"


class Whole(_Plain, click.IntRange):
    name = "integer"


def _path_given(ctx: click.Context, param: click.Parameter, value: str | None) -> Path | None:
    if value is not None and not value.strip():  # Path("") would be the working directory
        raise click.BadParameter("an empty path; give the folder of NAME.j2 files", ctx, param)
    return None if value is None else Path(value)


# Each global option: its flags and click attributes. The parameter name is the Settings field.
OPTIONS: tuple[tuple[tuple[str, ...], dict[str, Any]], ...] = (
    (("--planner",), {"help": f"Planner plugin (default: {DEFAULTS.planner})."}),
    (("--explainer",), {"help": f"Explainer plugin (default: {DEFAULTS.explainer}; cmaoe is the baseline)."}),
    (("--comparator",), {"help": f"Comparator plugin used by cemrs (default: {DEFAULTS.comparator})."}),
    (("--filter",), {"help": f"Critical-factor filter plugin (default: {DEFAULTS.filter})."}),
    (("--templates",), {"help": f"Template pack (default: {DEFAULTS.templates})."}),
    (("--template-dir",), {"callback": _path_given,
                           "help": "Folder of NAME.j2 files overriding single templates of the pack."}),
    (("-Z", "--threshold"), {"type": Finite(min=0),
                             "help": f"Critical-factor threshold Z, >= 0 (default: {DEFAULTS.threshold:g})."}),
    (("--format",), {"type": click.Choice(["text", "json"]), "help": "Output format (default: text)."}),
    (("--seed",), {"type": Whole(0, 2**31 - 1),
                   "help": f"Random seed for motion planning, 0 to 2147483647 (default: {DEFAULTS.seed})."}),
    (("--planner-opt",), {"multiple": True, "metavar": "KEY=VALUE", "help": "Planner option (repeatable)."}),
    (("--explainer-opt",), {"multiple": True, "metavar": "KEY=VALUE", "help": "Explainer option (repeatable)."}),
    (("--no-timings",), {"is_flag": True, "help": "Leave wall-clock times out of JSON stats (byte-identical output)."}),
    (("--no-check",), {"is_flag": True, "help": "Do not check the planner's solutions against the timing semantics."}),
    (("--debug",), {"is_flag": True, "help": "Show the traceback of an error."}),
    (("--verify",), {"is_flag": True,
                     "help": "Re-derive every number the explanation states from D, S and S' (explain)."}),
)

Keep = Callable[[click.Context, str, Any], None]


def make_options(keep: Keep) -> list[click.Option]:
    """The global options, new objects for one command: each hands its parsed value (None
    when not given) to ``keep(ctx, name, value)`` instead of to the command's function."""

    def option(decls: tuple[str, ...], attrs: dict[str, Any]) -> click.Option:
        convert = attrs.get("callback")

        def kept(ctx: click.Context, param: click.Parameter, value: Any) -> None:
            keep(ctx, param.name or "", convert(ctx, param, value) if convert is not None else value)

        made: dict[str, Any] = {**attrs, "expose_value": False, "callback": kept}
        if not attrs.get("multiple"):
            made["default"] = None  # not given at this level (a repeatable one's is ())
        return click.Option(decls, **made)

    return [option(decls, attrs) for decls, attrs in OPTIONS]


def flag(name: str) -> str:
    """A global option's long flag, as a message names it (``planner_opt``: ``--planner-opt``)."""
    return next(max(decls, key=len) for decls, _ in OPTIONS if max(decls, key=len)[2:].replace("-", "_") == name)


def parse_pairs(pairs: tuple[str, ...], flag: str) -> dict[str, str]:
    out: dict[str, str] = {}
    for pair in pairs:
        key, sep, value = pair.partition("=")
        if not sep or not key.strip():
            raise click.UsageError(f"{flag} '{pair}': expected KEY=VALUE")
        out[key.strip()] = value.strip()
    return out
