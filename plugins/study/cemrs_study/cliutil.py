"""Small helpers the study's commands share: global options they redefine, and user errors."""

from __future__ import annotations

import contextlib
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import click

from cemrs_core.plugin import CemrsError


def drop_params(command: click.Command, *names: str) -> click.Command:
    """Remove parameters ``global_options`` added that this command defines itself.

    ``cemrs study`` takes several ``--explainer`` and ``-Z``; with the global single-valued
    ones still on the command, click would see each option twice (it warns, and the last
    one silently wins). Other commands keep the global ones untouched."""
    command.params = [p for p in command.params if p.name not in names]
    return command


def group_value(ctx: click.Context, name: str) -> Any:
    """A global option as given before the command (``cemrs --seed 3 corrupt ...``), or None."""
    root = ctx.find_root()
    return None if root is ctx else root.params.get(name)


@contextlib.contextmanager
def output_folder(path: Path) -> Iterator[None]:
    """Create ``path`` now (an unwritable place is refused before any run), and remove it
    again if the command then fails with the folder still empty, as a scheduler that
    cannot be reached does."""
    made = not path.exists()
    try:
        path.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise CemrsError(f"{path}: cannot create: {exc.strerror or exc}") from None
    try:
        yield
    except BaseException:
        if made and path.is_dir() and not any(path.iterdir()):
            path.rmdir()
        raise
