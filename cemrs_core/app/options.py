"""Global options, accepted before or after the command (``cemrs --planner x plan`` and
``cemrs plan --planner x`` mean the same); the one given after the command wins."""

from __future__ import annotations

import re
from collections.abc import Callable
from dataclasses import dataclass, field, fields
from pathlib import Path
from typing import Any, TypeVar

import click

F = TypeVar("F", bound=Callable[..., Any])


@dataclass
class Settings:
    planner: str = "itags"
    explainer: str = "cemrs"
    comparator: str = "cemrs"
    filter: str = "threshold"
    templates: str = "en"
    template_dir: Path | None = None
    threshold: float = 0.1
    format: str = "text"
    seed: int = 0
    planner_opt: tuple[str, ...] = field(default_factory=tuple)
    explainer_opt: tuple[str, ...] = field(default_factory=tuple)
    no_timings: bool = False
    no_check: bool = False
    debug: bool = False
    verify: bool = False


_DECIMAL = re.compile(r"^[-+]?([0-9]+\.?[0-9]*|\.[0-9]+)([eE][-+]?[0-9]+)?$")


class _Plain:
    """A number as a user types it: ASCII decimal digits (no '1_0', no other scripts'
    digits, no 'nan' or 'inf'), checked when the option is parsed."""

    def convert(self, value: Any, param: click.Parameter | None, ctx: click.Context | None) -> Any:
        if isinstance(value, str) and (not _DECIMAL.match(value.strip()) or len(value) > 40):
            self.fail(f"{value[:40]!r} is not a plain decimal number", param, ctx)  # type: ignore[attr-defined]
        return super().convert(value, param, ctx)  # type: ignore[misc]


class Finite(_Plain, click.FloatRange):
    name = "number"


class Whole(_Plain, click.IntRange):
    name = "integer"


def _path_given(ctx: click.Context, param: click.Parameter, value: str | None) -> Path | None:
    if value is not None and not value.strip():  # Path("") would be the working directory
        raise click.BadParameter("an empty path; give the folder of NAME.j2 files", ctx, param)
    return None if value is None else Path(value)


_OPTIONS: list[Callable[[F], F]] = [
    click.option("--planner", default=None, help="Planner plugin (default: itags)."),
    click.option("--explainer", default=None, help="Explainer plugin (default: cemrs; cmaoe is the baseline)."),
    click.option("--comparator", default=None, help="Comparator plugin used by cemrs (default: cemrs)."),
    click.option("--filter", "filter_", default=None, help="Critical-factor filter plugin (default: threshold)."),
    click.option("--templates", default=None, help="Template pack (default: en)."),
    click.option("--template-dir", default=None, callback=_path_given,
                 help="Folder of NAME.j2 files overriding single templates of the pack."),
    click.option("-Z", "--threshold", default=None, type=Finite(min=0),
                 help="Critical-factor threshold Z, >= 0 (default: 0.1)."),
    click.option("--format", "format_", default=None, type=click.Choice(["text", "json"]),
                 help="Output format (default: text)."),
    click.option("--seed", default=None, type=Whole(0, 2**31 - 1),
                 help="Random seed for motion planning, 0 to 2147483647 (default: 0)."),
    click.option("--planner-opt", multiple=True, metavar="KEY=VALUE", help="Planner option (repeatable)."),
    click.option("--explainer-opt", multiple=True, metavar="KEY=VALUE", help="Explainer option (repeatable)."),
    click.option("--no-timings", is_flag=True, default=None,
                 help="Leave wall-clock times out of JSON stats (byte-identical output)."),
    click.option("--no-check", is_flag=True, default=None,
                 help="Do not check the planner's solutions against the timing semantics."),
    click.option("--debug", is_flag=True, default=None, help="Show the traceback of an error."),
    click.option("--verify", is_flag=True, default=None,
                 help="Re-derive every number the explanation states from D, S and S' (explain)."),
]

_RENAMES = {"filter_": "filter", "format_": "format"}


def global_options(func: F) -> F:
    for option in reversed(_OPTIONS):
        func = option(func)
    return func


def absorb(ctx: click.Context, values: dict[str, Any]) -> Settings:
    """Merge the options given at this level into the context's settings."""
    root = ctx.find_root()
    settings = root.obj if isinstance(root.obj, Settings) else Settings()
    root.obj = settings
    names = {f.name for f in fields(Settings)}
    for key in list(values):
        name = _RENAMES.get(key, key)
        if name not in names:
            continue
        value = values.pop(key)
        if value is None or value == ():
            continue  # not given at this level: keep what the other level said
        if isinstance(value, tuple):
            value = getattr(settings, name) + value
        setattr(settings, name, value)
    return settings


def parse_pairs(pairs: tuple[str, ...], flag: str) -> dict[str, str]:
    out: dict[str, str] = {}
    for pair in pairs:
        key, sep, value = pair.partition("=")
        if not sep or not key.strip():
            raise click.UsageError(f"{flag} '{pair}': expected KEY=VALUE")
        out[key.strip()] = value.strip()
    return out
