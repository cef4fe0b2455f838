"""Which scenarios a session may open, how one is kept in the database, and saving D.

A page can open the built-in scenarios and the scenario files of the server's folder
(the served scenario's folder, or the working directory): format-1 files, and files an
installed scenario reader understands (an ITAGS problem), as ``cemrs plan`` opens them;
nothing else: the console reads and writes files on the operator's machine, so a page
never names a path itself. Saving D never writes over a file of another format: it goes
to ``NAME.cemrs.yaml`` beside it.
"""

from __future__ import annotations

import functools
import shutil
import threading
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml

from cemrs_console.config import ConsoleConfig
from cemrs_core.app import Plugins, Truth, builtin_names, is_format_1, load_with_truth, open_scenario, parse_truth
from cemrs_core.plugin import (
    CemrsError,
    Domain,
    ScenarioError,
    load_scenario,
    parse_scenario,
    save_scenario,
    scenario_yaml,
)

SUFFIXES = (".yaml", ".yml", ".json")


@dataclass(frozen=True)
class Loaded:
    """A scenario as a session starts from it."""

    ref: str  # a built-in name, or the file's absolute path
    domain: Domain
    truth: Truth | None
    base_dir: Path | None

    @property
    def source(self) -> str:
        """The scenario in YAML, truth block included: what the database keeps."""
        return scenario_yaml(self.domain, self.base_dir, self.truth)


def restore(ref: str, source: str, base_dir: str | None) -> tuple[Domain, Truth | None]:
    """The domain and truth a session was created with, from the database's copy (the file
    itself may have been saved over since)."""
    data = yaml.safe_load(source)
    raw = data.pop("truth", None)
    domain = parse_scenario(data, ref, base_dir)
    return domain, (parse_truth(raw, domain, ref) if raw is not None else None)


class Scenarios:
    def __init__(self, config: ConsoleConfig, plugins: Plugins | None = None) -> None:
        self.config = config
        self.plugins = plugins if plugins is not None else Plugins.load()
        self._files: dict[Path, tuple[int, dict[str, Any] | None]] = {}  # path -> (mtime, summary)
        self._save_lock = threading.Lock()

    def _summary(self, path: Path) -> dict[str, Any] | None:
        """A file's listing, or None when it is no format-1 scenario (cached while unchanged)."""
        mtime = path.stat().st_mtime_ns
        cached = self._files.get(path)
        if cached is not None and cached[0] == mtime:
            return cached[1]
        try:
            domain, truth = self._read(path)
            summary: dict[str, Any] | None = {
                "ref": str(path), "name": path.name, "title": domain.name, "robots": len(domain.robots),
                "tasks": len(domain.tasks), "study": truth is not None}
        except CemrsError:
            summary = None
        self._files[path] = (mtime, summary)
        return summary

    def available(self) -> list[dict[str, Any]]:
        """The files of the folder that load, then the built-in scenarios."""
        out = []
        folder = self.config.folder
        for path in sorted(p for p in folder.iterdir() if p.suffix.lower() in SUFFIXES and p.is_file()):
            summary = self._summary(path.resolve())
            if summary is not None:
                out.append(summary)
        return out + self._builtins()

    @functools.cache  # noqa: B019 - one Scenarios per server; the built-in files never change
    def _builtins(self) -> list[dict[str, Any]]:
        out = []
        for name in builtin_names():
            d = load_scenario(name)
            out.append({"ref": name, "name": name, "title": d.name, "robots": len(d.robots), "tasks": len(d.tasks),
                        "builtin": True, "study": False})
        return out

    def resolve(self, ref: str) -> str:
        """The session's name for ``ref``: a built-in name, or the absolute path of a file of
        the folder (given by its name or its path)."""
        if ref in builtin_names():
            return ref
        path = Path(ref) if Path(ref).is_absolute() else self.config.folder / ref
        path = path.resolve()
        if path.parent == self.config.folder.resolve() and path.is_file() and path.suffix.lower() in SUFFIXES:
            return str(path)
        raise CemrsError(f"scenario '{ref}': not a built-in scenario nor a scenario file of {self.config.folder}; "
                         f"built-in: {', '.join(builtin_names())}")

    def _read(self, path: Path) -> tuple[Domain, Truth | None]:
        """A format-1 file with its truth, or another format through the scenario readers."""
        if is_format_1(path):
            return load_with_truth(path)
        return open_scenario(str(path), self.plugins), None

    def load(self, ref: str) -> Loaded:
        name = self.resolve(ref)
        domain, truth = load_with_truth(name) if name in builtin_names() else self._read(Path(name))
        return Loaded(name, domain, truth, None if name in builtin_names() else Path(name).parent)

    def target(self, ref: str) -> Path:
        """Where saving a session's D writes: over its file, NAME.cemrs.yaml beside a file of
        another format (an ITAGS problem is never overwritten with format 1), or NAME.yaml
        beside the database for a built-in scenario."""
        if ref in builtin_names():
            return self.config.save_folder / f"{ref}.yaml"
        path = Path(ref)
        return path if is_format_1(path) else path.with_name(f"{path.stem}.cemrs.yaml")

    def save(self, domain: Domain, target: Path, backup: bool) -> Path | None:
        """Write D to ``target`` through a temporary file and a rename; with ``backup``, the
        file as it was is first kept as ``target.bak`` (itself written the same way)."""
        kept: Path | None = None
        with self._save_lock:
            try:
                if backup and target.exists():
                    kept = target.with_name(target.name + ".bak")
                    tmp = kept.with_name(kept.name + ".tmp")
                    shutil.copy2(target, tmp)
                    tmp.replace(kept)
                save_scenario(domain, target)
            except OSError as exc:
                raise ScenarioError(f"{target}: cannot write: {exc.strerror or exc}") from None
        return kept
