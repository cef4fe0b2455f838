"""The ``truth:`` block of a scenario with injected errors: each changed entry's true value.

``cemrs corrupt`` writes it; ``plan`` and ``explain`` ignore it (the domain they see is
the corrupted one); the study harness and the console's study mode read it to know D*,
which no explainer and no operator view ever shows.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

from cemrs_core.base.errors import ScenarioError
from cemrs_core.model.domain import Domain
from cemrs_core.model.entries import Entry, parse_entry, value_of, with_value


@dataclass(frozen=True)
class Truth:
    """The injected entries, in injection order, with their true values."""

    entries: tuple[tuple[Entry, float], ...]

    def domain(self, corrupted: Domain) -> Domain:
        """D*: the corrupted domain with every injected entry set back to its true value."""
        out = corrupted
        for entry, value in self.entries:
            out = with_value(out, entry, value)
        return out

    def injected(self) -> list[Entry]:
        return [e for e, _ in self.entries]

    def to_data(self, corrupted: Domain) -> list[dict[str, Any]]:
        """As written in the file: entry, true value, and the wrong value the file holds."""
        return [{"entry": e.path, "value": _tidy(v), "corrupted": _tidy(value_of(corrupted, e))}
                for e, v in self.entries]


def _tidy(v: float) -> float | int:
    return int(v) if float(v).is_integer() else float(v)


def parse_truth(raw: Any, domain: Domain, source: str) -> Truth:
    """Validate a ``truth:`` block against the domain it belongs to."""
    if not isinstance(raw, list):
        raise ScenarioError(f"{source}: truth: expected a list of {{entry, value}}, got {type(raw).__name__}")
    seen: set[Entry] = set()
    out: list[tuple[Entry, float]] = []
    for i, item in enumerate(raw):
        where = f"{source}: truth[{i}]"
        if not isinstance(item, dict) or "entry" not in item or "value" not in item:
            raise ScenarioError(f"{where}: expected a mapping with 'entry' and 'value'")
        unknown = sorted(set(item) - {"entry", "value", "corrupted"})
        if unknown:
            raise ScenarioError(f"{where}: unknown key '{unknown[0]}'")
        value = item["value"]
        if isinstance(value, bool) or not isinstance(value, int | float) or not math.isfinite(value):
            raise ScenarioError(f"{where}: value must be a finite number, got {value!r}")
        if not isinstance(item["entry"], str):
            raise ScenarioError(f"{where}: entry must be a path such as robot_types.ambulance.speed")
        try:
            entry = parse_entry(item["entry"], domain)
        except ScenarioError as exc:
            raise ScenarioError(f"{where}: {exc}") from None
        if entry in seen:
            raise ScenarioError(f"{where}: entry {entry} appears twice")
        seen.add(entry)
        out.append((entry, float(value)))
    truth = Truth(tuple(out))
    try:
        truth.domain(domain)
    except ValueError as exc:  # a true value the domain's own rules refuse
        raise ScenarioError(f"{source}: truth: {exc}") from None
    return truth
