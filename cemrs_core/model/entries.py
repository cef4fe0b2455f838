"""The entries of a problem description D that an operator can get wrong and repair.

An entry is one value of D, named by its path in the scenario file:

- ``robot_types.TYPE.speed``: a robot type's speed (phi, m/s);
- ``robot_types.TYPE.traits.TRAIT``: a robot type's trait amount (a column of Q);
- ``tasks.TASK.requires.TRAIT``: a task's requirement (a row of Y*).

Explanations say which entries their text reveals (``Explanation.revealed``), error
injection records the true value of each entry it changed (a scenario's ``truth:``
block), and repairs set one entry at a time, as in the paper's study.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

from cemrs_core.base.errors import ScenarioError
from cemrs_core.model.domain import Domain

EntryKind = Literal["speed", "trait", "requirement"]
# The study's names for the three kinds: robot (trait) errors, task errors, speed errors.
KIND_GROUP: dict[str, str] = {"trait": "robot", "requirement": "task", "speed": "speed"}


@dataclass(frozen=True, order=True)
class Entry:
    """One value of D: ``kind`` of ``owner`` (a robot type or a task), and its ``trait``."""

    kind: EntryKind
    owner: str
    trait: str | None = None

    @property
    def path(self) -> str:
        if self.kind == "speed":
            return f"robot_types.{self.owner}.speed"
        if self.kind == "trait":
            return f"robot_types.{self.owner}.traits.{self.trait}"
        return f"tasks.{self.owner}.requires.{self.trait}"

    @property
    def group(self) -> str:
        """``robot``, ``task`` or ``speed``: the study's three kinds of error."""
        return KIND_GROUP[self.kind]

    def __str__(self) -> str:
        return self.path


def parse_entry(path: str, domain: Domain) -> Entry:
    """The entry a path names, checked against the domain (one-line error naming it)."""
    parts = path.strip().split(".")
    if len(parts) == 3 and parts[0] == "robot_types" and parts[2] == "speed":
        entry = Entry("speed", parts[1])
    elif len(parts) == 4 and parts[0] == "robot_types" and parts[2] == "traits":
        entry = Entry("trait", parts[1], parts[3])
    elif len(parts) == 4 and parts[0] == "tasks" and parts[2] == "requires":
        entry = Entry("requirement", parts[1], parts[3])
    else:
        raise ScenarioError(f"entry '{path}': expected robot_types.TYPE.speed, robot_types.TYPE.traits.TRAIT "
                            "or tasks.TASK.requires.TRAIT")
    owners = domain.robot_types if entry.kind != "requirement" else domain.task_index
    if entry.owner not in owners:
        what = "robot type" if entry.kind != "requirement" else "task"
        raise ScenarioError(f"entry '{path}': unknown {what} '{entry.owner}'; {what}s: {', '.join(owners)}")
    if entry.trait is not None and entry.trait not in domain.trait_index:
        raise ScenarioError(f"entry '{path}': unknown trait '{entry.trait}'; traits: {', '.join(domain.traits)}")
    return entry


def value_of(domain: Domain, entry: Entry) -> float:
    """The entry's value in ``domain`` (a trait a type or task leaves out is 0)."""
    if entry.kind == "speed":
        return float(domain.robot_types[entry.owner].speed)
    if entry.kind == "trait":
        assert entry.trait is not None
        return float(domain.robot_types[entry.owner].traits.get(entry.trait, 0.0))
    assert entry.trait is not None
    return float(domain.task(entry.owner).requires.get(entry.trait, 0.0))


def with_value(domain: Domain, entry: Entry, value: float) -> Domain:
    """A new, re-validated domain with this one entry changed."""
    if entry.kind == "speed":
        return domain.with_speed(entry.owner, value)
    assert entry.trait is not None
    if entry.kind == "trait":
        return domain.with_trait(entry.owner, entry.trait, value)
    return domain.with_requirement(entry.owner, entry.trait, value)


def all_entries(domain: Domain) -> list[Entry]:
    """Every entry of D in a fixed order: speeds, then traits by type, then requirements by task."""
    out = [Entry("speed", t) for t in domain.robot_types]
    out += [Entry("trait", t, u) for t in domain.robot_types for u in domain.traits]
    out += [Entry("requirement", m.name, u) for m in domain.tasks for u in domain.traits]
    return out


def binary_traits(domain: Domain) -> set[str]:
    """Traits whose every amount and requirement is 0 or 1 (a robot has it or not)."""
    out = set()
    for u in domain.traits:
        values = [rt.traits.get(u, 0.0) for rt in domain.robot_types.values()]
        values += [t.requires.get(u, 0.0) for t in domain.tasks]
        if all(v in (0.0, 1.0) for v in values):
            out.add(u)
    return out


def differences(domain: Domain, truth: Domain) -> list[tuple[Entry, float, float]]:
    """(entry, value in domain, true value) for every entry where the two disagree."""
    return [(e, value_of(domain, e), value_of(truth, e)) for e in all_entries(truth)
            if abs(value_of(domain, e) - value_of(truth, e)) > 1e-9 * max(1.0, abs(value_of(truth, e)))]


def type_entries(domain: Domain, type_name: str) -> list[Entry]:
    """A robot type's trait vector as entries (what ``type([..])`` in a text shows)."""
    return [Entry("trait", type_name, u) for u in domain.traits]


def task_entries(domain: Domain, task: str) -> list[Entry]:
    """A task's requirement vector as entries (what ``task([..])`` in a text shows)."""
    return [Entry("requirement", task, u) for u in domain.traits]
