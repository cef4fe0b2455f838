"""Traits by name and amount, for the operator's wording: what a task needs, what each robot
type of a team brings, and what the team brings together.

A trait whose every amount and requirement in D is 0 or 1 is ``binary``: a pack words it as
a noun ("an arm"); the others by amount ("capacity 1500"). Lists are complete (every trait
with a non-zero amount, in D's trait order), so a list shows the whole vector of its type or
task and reveals it, zeros included (``revealed_by_lists``).
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass

from cemrs_core.plugin import Domain, Entry, Revealed, provided, reveal, task_entries, type_entries


@dataclass(frozen=True, kw_only=True)
class TraitItem:
    """A non-zero trait of a robot type, or requirement of a task; ``entry`` its path in D."""

    trait: str
    amount: float
    binary: bool
    entry: str


@dataclass(frozen=True, kw_only=True)
class Needs:
    """A task with its complete list of requirements."""

    name: str
    needs: list[TraitItem]


@dataclass(frozen=True, kw_only=True)
class TeamGroup:
    """The robots of one type in a team, with the type's traits and speed."""

    type: str
    robots: list[str]
    traits: list[TraitItem]
    speed: float
    speed_entry: str


@dataclass(frozen=True, kw_only=True)
class TraitSum:
    trait: str
    amount: float
    required: float


@dataclass(frozen=True, kw_only=True)
class Team:
    """A coalition by robot type; ``sums``: its non-binary traits the task needs, together."""

    task: str
    robots: list[str]
    groups: list[TeamGroup]
    sums: list[TraitSum]


@dataclass(frozen=True, kw_only=True)
class Shortfall:
    """One trait a coalition lacks: what the task requires and what the coalition provides."""

    trait: str
    required: float
    provided: float


@dataclass(frozen=True, kw_only=True)
class ShortTrait(Shortfall):
    binary: bool
    entry: str  # the requirement's path


@dataclass(frozen=True, kw_only=True)
class Gap:
    """A need of a task that the robots not kept off it lack, together."""

    trait: str
    binary: bool
    required: float
    entry: str
    others: list[str]
    other_types: list[str]


def trait_items(domain: Domain, binary: set[str], owner: str, task: bool = False) -> list[TraitItem]:
    """The non-zero traits of a robot type (or, ``task``, the requirements of a task)."""
    out = []
    for u in domain.traits:
        entry = Entry("requirement", owner, u) if task else Entry("trait", owner, u)
        values = domain.task(owner).requires if task else domain.robot_types[owner].traits
        amount = float(values.get(u, 0.0))
        if amount:
            out.append(TraitItem(trait=u, amount=amount, binary=u in binary, entry=entry.path))
    return out


def needs_view(domain: Domain, binary: set[str], task: str) -> Needs:
    """A task with its complete list of requirements."""
    return Needs(name=task, needs=trait_items(domain, binary, task, task=True))


def team_view(domain: Domain, binary: set[str], task: str, coalition: Sequence[str]) -> Team:
    """A coalition by robot type (first-seen order), each type with its traits, and the
    team's sum of each non-binary trait the task needs (stated only for two robots or more)."""
    members: dict[str, list[str]] = {}
    for name in coalition:
        members.setdefault(domain.robot(name).type, []).append(name)
    groups = [TeamGroup(type=rtype, robots=robots, traits=trait_items(domain, binary, rtype),
                        speed=domain.robot_types[rtype].speed, speed_entry=Entry("speed", rtype).path)
              for rtype, robots in members.items()]
    sums = []
    if len(coalition) > 1:
        brought = brings(domain, coalition)
        for u in domain.traits:
            need = float(domain.task(task).requires.get(u, 0.0))
            if need and u not in binary:
                sums.append(TraitSum(trait=u, amount=brought[u], required=need))
    return Team(task=task, robots=list(coalition), groups=groups, sums=sums)


def brings(domain: Domain, robots: Sequence[str]) -> dict[str, float]:
    """What ``robots`` bring together, trait by trait (the coverage rule's sum)."""
    total = provided(domain.Q, [domain.robot_index[r] for r in robots])
    return {u: float(total[domain.trait_index[u]]) for u in domain.traits}


def shortfalls(binary: set[str], task: str, short: Iterable[Shortfall]) -> list[ShortTrait]:
    """A deficit's short traits, each with whether it is binary and its requirement's entry."""
    return [ShortTrait(trait=s.trait, required=s.required, provided=s.provided, binary=s.trait in binary,
                       entry=Entry("requirement", task, s.trait).path) for s in short]


def coverage_gap(domain: Domain, binary: set[str], task: str, kept_off: Sequence[str]) -> list[Gap]:
    """The traits the task needs that the robots not kept off it fall short of, together."""
    others = [r.name for r in domain.robots if r.name not in kept_off]
    brought = brings(domain, others)
    out = []
    for u in domain.traits:
        need = float(domain.task(task).requires.get(u, 0.0))
        if need and brought[u] < need:
            holders = sorted({domain.robot(r).type for r in others}, key=list(domain.robot_types).index)
            out.append(Gap(trait=u, binary=u in binary, required=need, entry=Entry("requirement", task, u).path,
                           others=others, other_types=holders))
    return out


def revealed_by_lists(domain: Domain, needs: Iterable[Needs], teams: Iterable[Team], out: list[Revealed]) -> None:
    """A complete list shows its whole vector: each task's requirements, each type's traits."""
    for n in needs:
        reveal(domain, task_entries(domain, n.name), out)
    for team in teams:
        for g in team.groups:
            reveal(domain, type_entries(domain, g.type), out)
