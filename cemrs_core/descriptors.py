"""Descriptors the hooks return: a normalised name, a description, a factory, options."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from pydantic import BaseModel, ConfigDict

from cemrs_core.domain import Domain
from cemrs_core.protocols import Comparator, Explainer, Filter, Planner


class NoOptions(BaseModel):
    """For a plugin that takes no options."""

    model_config = ConfigDict(extra="forbid")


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


@dataclass(frozen=True)
class PlannerSpec(_Spec):
    """``factory(options, seed)`` makes a Planner; ``options`` validates ``--planner-opt``."""

    factory: Callable[[Any, int], Planner] = field(repr=False)
    options: type[BaseModel] = NoOptions


@dataclass(frozen=True)
class ExplainerSpec(_Spec):
    """``factory(options)`` makes an Explainer; ``templates`` it renders from a pack."""

    factory: Callable[[Any], Explainer] = field(repr=False)
    options: type[BaseModel] = NoOptions
    templates: tuple[str, ...] = ()


@dataclass(frozen=True)
class ComparatorSpec(_Spec):
    factory: Callable[[], Comparator] = field(repr=False)


@dataclass(frozen=True)
class FilterSpec(_Spec):
    factory: Callable[[], Filter] = field(repr=False)


@dataclass(frozen=True)
class TemplatePackSpec(_Spec):
    """jinja2 templates shipped as package data: ``package``/``directory``/NAME.j2."""

    package: str
    directory: str = "templates"


@dataclass(frozen=True)
class ScenarioReaderSpec(_Spec):
    """Reads a problem file of another format into a Domain.

    ``accepts(path, head)`` gets the first 4 KiB of the file and says whether this
    reader understands it; ``read(path, options)`` returns the domain.
    """

    accepts: Callable[[Path, bytes], bool] = field(repr=False)
    read: Callable[[Path, dict[str, Any]], Domain] = field(repr=False)
