"""Where a SCENARIO argument comes from: a format-1 file, a built-in name, or a file
in another format that an installed scenario reader understands (an ITAGS problem)."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from cemrs_core.app.manager import Plugins
from cemrs_core.base.errors import ScenarioError
from cemrs_core.base.safeio import check_path, load_json, read_bytes
from cemrs_core.model.domain import Domain
from cemrs_core.plugin.boundary import guard
from cemrs_core.scenarios.loader import load_scenario


def is_format_1(path: Path) -> bool:
    """Whether ``path`` is read as a format-1 scenario (YAML, or JSON with a ``format`` key)
    rather than offered to the scenario readers; an unreadable file counts as format 1, so
    that the format-1 loader says what is wrong with it."""
    if path.suffix.lower() in (".yaml", ".yml"):
        return True
    try:
        return _is_format_1(path, read_bytes(path, "scenario"))
    except ScenarioError:
        return True


def _is_format_1(path: Path, data: bytes) -> bool:
    if path.suffix.lower() in (".yaml", ".yml"):
        return True
    try:
        doc = load_json(data.decode("utf-8"), str(path))
    except (UnicodeDecodeError, ScenarioError):
        return True  # let the format-1 loader report what is wrong with it
    return not isinstance(doc, dict) or "format" in doc


def open_scenario(ref: str, plugins: Plugins, options: dict[str, Any] | None = None) -> Domain:
    """D from a SCENARIO argument: a built-in name, a format-1 file, or a file one of the
    installed scenario readers takes (``options`` go to that reader)."""
    check_path(ref, "scenario")
    path = Path(ref)
    if not path.is_file():
        return load_scenario(ref)
    data = read_bytes(path, "scenario")  # a regular file, bounded: never a FIFO's endless wait
    head = data[:4096]
    if _is_format_1(path, data):
        return load_scenario(path)
    for reader in plugins.scenario_readers():
        with guard("scenario reader", reader.name):
            accepted = reader.accepts(path, head)
        if accepted:
            return reader.load(path, dict(options or {})).domain
    names = ", ".join(r.name for r in plugins.scenario_readers()) or "none installed"
    raise ScenarioError(
        f"{path}: not a format-1 scenario (no 'format' key) and no scenario reader accepts it (readers: {names})"
    )
