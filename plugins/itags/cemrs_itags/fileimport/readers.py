"""The ``itags`` scenario reader: grstapse (C++ ITAGS) problem files, read directly.

Options (all optional): ``map`` (a map_server YAML, or a folder to find it in by name),
``traits`` (names by position, a list or "a,b,c"), ``move_points`` (default true: move
points off occupied cells; false makes such a point an error). The ``ReaderResult`` it
returns carries the notes: renamed tasks, moved points, tasks left out, the map used.
"""

from __future__ import annotations

import logging
from pathlib import Path
from typing import Any

from cemrs_core.plugin import ReaderResult, ScenarioError, ScenarioReaderSpec

log = logging.getLogger("cemrs")

_KNOWN = {"map", "traits", "move_points"}


def _traits(value: Any) -> list[str] | None:
    if value is None:
        return None
    if isinstance(value, str):
        return [t for t in (s.strip() for s in value.split(",")) if t]
    if isinstance(value, list | tuple) and all(isinstance(t, str) for t in value):
        return list(value)
    raise ScenarioError(f"itags reader: option traits: expected names a,b,c, got {value!r}")


def accepts(path: Path, head: bytes) -> bool:
    # the importer (and the models it builds) loads when a file is looked at, not with the plugin
    from cemrs_itags.fileimport.importer import accepts as accepts_file

    return accepts_file(path, head)


def read(path: Path, options: dict[str, Any]) -> ReaderResult:
    from cemrs_itags.fileimport.importer import import_itags

    unknown = sorted(set(options) - _KNOWN)
    if unknown:
        raise ScenarioError(f"itags reader: unknown option(s) {', '.join(unknown)}; known: {', '.join(sorted(_KNOWN))}")
    map_path = options.get("map")
    if map_path is not None and not isinstance(map_path, str | Path):
        raise ScenarioError(f"itags reader: option map: expected a path, got {map_path!r}")
    move = options.get("move_points", True)
    if not isinstance(move, bool):
        raise ScenarioError(f"itags reader: option move_points: expected true or false, got {move!r}")
    result = import_itags(path, map_path, _traits(options.get("traits")), move)
    if result.moved:
        log.warning("%s: %d point(s) lay in occupied cells and were moved to the nearest free cell "
                    "(up to %.2f m)", path, len(result.moved), max(m.distance for m in result.moved))
    return ReaderResult(result.domain, tuple(result.lines()))


SPEC = ScenarioReaderSpec(
    name="itags",
    description="grstapse (C++ ITAGS) problem JSON: species, robots, tasks, precedence, maps",
    accepts=accepts,
    read=read,
)
