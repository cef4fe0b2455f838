"""What one console server is set up with, and what one session chose."""

from __future__ import annotations

from dataclasses import asdict, dataclass, field, replace
from pathlib import Path
from typing import Any

from cemrs_core.plugin import DEFAULTS

STUDY_OPERATOR = "person"  # the CSV's operator column for a study run by a person


@dataclass(frozen=True)
class Choices:
    """The plugins and Z a session plans and explains with (each from what is installed)."""

    planner: str = DEFAULTS.planner
    explainer: str = DEFAULTS.explainer
    templates: str = DEFAULTS.templates
    threshold: float = DEFAULTS.threshold
    seed: int = DEFAULTS.seed

    def to_json(self) -> dict[str, Any]:
        return asdict(self)

    @classmethod
    def of(cls, data: dict[str, Any]) -> Choices:
        return cls(**{k: data[k] for k in ("planner", "explainer", "templates", "threshold", "seed") if k in data})

    def updated(self, **changes: Any) -> Choices:
        return replace(self, **{k: v for k, v in changes.items() if v is not None})


@dataclass(frozen=True)
class ConsoleConfig:
    """One server: its database, the scenario it serves and where scenarios come from.

    ``scenario`` is the SCENARIO of ``cemrs serve`` (a built-in name or a path), None when
    none was given. Sessions open built-in scenarios and the format-1 files of ``folder``
    only, so a page cannot read or write anywhere else. ``options`` hold the server-wide
    plugin settings (``--planner-opt``, ``--comparator``, ...) every session shares.
    """

    db: Path
    scenario: str | None = None
    folder: Path = field(default_factory=Path.cwd)
    defaults: Choices = field(default_factory=Choices)
    planner_options: dict[str, str] = field(default_factory=dict)
    explainer_options: dict[str, str] = field(default_factory=dict)
    comparator: str = DEFAULTS.comparator
    filter: str = DEFAULTS.filter
    template_dir: Path | None = None
    check: bool = True
    allowed_hosts: tuple[str, ...] = ("*",)

    @property
    def csv(self) -> Path:
        """Where study mode appends its rows: beside the database."""
        return self.db.with_name(self.db.stem + ".runs.csv")

    @property
    def save_folder(self) -> Path:
        """Where a repaired built-in scenario is saved (it has no file of its own to replace)."""
        return self.db.parent


def default_db(scenario: str | None) -> Path:
    """One database beside the scenario file, or in the working directory for a built-in one."""
    if scenario is not None and Path(scenario).is_file():
        path = Path(scenario).resolve()
        return path.with_name(path.stem + ".console.db")
    return Path.cwd() / "cemrs-console.db"
