"""The built-in scenarios: their names, files and a summary read without the models.

``cemrs scenarios`` lists them from here, so the listing parses YAML but builds no model
(a test checks that every summary agrees with the loaded domain).
"""

from __future__ import annotations

from dataclasses import dataclass
from importlib import resources
from pathlib import Path

import yaml


@dataclass(frozen=True)
class Summary:
    name: str
    title: str
    robots: int
    tasks: int


def builtin_names() -> list[str]:
    """Names of the scenarios shipped with cemrs, in natural order (sar-1, sar-2, ...)."""
    folder = resources.files("cemrs_core.scenarios")
    names = [p.name[: -len(".yaml")] for p in folder.iterdir() if p.name.endswith(".yaml")]
    return sorted(names, key=lambda n: (n.rstrip("0123456789"), int("0" + n[len(n.rstrip("0123456789")):])))


def builtin_path(name: str) -> Path:
    return Path(str(resources.files("cemrs_core.scenarios").joinpath(f"{name}.yaml")))


def summary(name: str) -> Summary:
    """A built-in scenario's title and sizes, from its YAML as it is (a file of ours, so
    libyaml's safe loader reads it: the strict loader is for the files users give)."""
    text = builtin_path(name).read_text(encoding="utf-8")
    data = yaml.load(text, Loader=getattr(yaml, "CSafeLoader", yaml.SafeLoader))  # noqa: S506 - a safe loader
    return Summary(name, str(data["name"]), len(data["robots"]), len(data["tasks"]))
