"""The problems of a bench: PROBLEMS arguments (files, folders, built-in names) made into
``Problem``s, each with its family and size.

A folder stands for every scenario file under it (``.yaml``, ``.yml`` or ``.json`` whose
top level has a ``format`` key: format 1), in path order, so a map's own YAML beside its
problems (``maps/NAME.yaml``, as ``cemrs generate grid`` writes) is not taken for one. A
problem is named by its file's stem, or by the built-in name; two problems of one name are
an error, since the name is what a resumed bench finds its rows by. Its family is the name
without ``-RxT-seedS`` (as ``cemrs generate`` names problems) or a trailing ``-N`` (``sar-1``
is of family ``sar``); its size is its robots x tasks.
"""

from __future__ import annotations

import re
from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path

import yaml

from cemrs_core.app import Plugins, open_scenario
from cemrs_core.plugin import CemrsError

SUFFIXES = (".yaml", ".yml", ".json")
_GENERATED = re.compile(r"^(?P<family>.+?)-\d+x\d+-seed\d+$")
_NUMBERED = re.compile(r"^(?P<family>.+?)-\d+$")


@dataclass(frozen=True, order=True)
class Problem:
    """One problem of a bench: ``name`` keys its rows, ``source`` is what opens it."""

    name: str
    source: str
    family: str
    robots: int
    tasks: int

    @property
    def size(self) -> str:
        return f"{self.robots}x{self.tasks}"


def family_of(name: str) -> str:
    """``districts-10x20-seed3`` -> ``districts``; ``sar-2`` -> ``sar``; otherwise the name."""
    for pattern in (_GENERATED, _NUMBERED):
        m = pattern.match(name)
        if m:
            return m.group("family")
    return name


def _is_scenario(path: Path) -> bool:
    """A format-1 file: its top level a mapping with a ``format`` key (YAML reads JSON too)."""
    try:
        doc = yaml.safe_load(path.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, yaml.YAMLError):
        return True  # loading it says what is wrong with it
    return isinstance(doc, dict) and "format" in doc


def sources(refs: Iterable[str]) -> list[str]:
    """Each PROBLEMS argument as the files or built-in names it stands for."""
    out: list[str] = []
    for ref in refs:
        path = Path(ref)
        if path.is_dir():
            found = [str(p) for p in sorted(path.rglob("*")) if p.suffix.lower() in SUFFIXES and p.is_file()
                     and _is_scenario(p)]
            if not found:
                raise CemrsError(f"{ref}: a folder with no scenario file (.yaml, .yml or .json of format 1)")
            out += found
        else:
            out.append(ref)  # a file or a built-in name; opening it says when it is neither
    return out


def load_problems(refs: Iterable[str], plugins: Plugins) -> list[Problem]:
    """Every problem the arguments name, opened now: a file that does not load is one error
    before any run, not a failed row per planner."""
    problems: dict[str, Problem] = {}
    for source in sources(refs):
        domain = open_scenario(source, plugins)
        path = Path(source)
        name = path.stem if path.exists() else source
        if name in problems:
            if problems[name].source == source:
                continue  # the same file named twice (a folder and a file in it)
            raise CemrsError(f"two problems named '{name}': {problems[name].source} and {source}; "
                             "a bench tells problems apart by name")
        problems[name] = Problem(name, source, family_of(name), len(domain.robots), len(domain.tasks))
    if not problems:
        raise CemrsError("give problems: scenario files, folders of them, or built-in names (cemrs scenarios)")
    return sorted(problems.values())
