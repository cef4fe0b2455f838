"""Traits by name and amount, for the operator's wording: what a task needs, what each robot
type of a team brings, and what the team brings together.

A trait whose every amount and requirement in D is 0 or 1 is ``binary``: a pack words it as
a noun ("an arm"); the others by amount ("capacity 1500"). Lists are complete (every trait
with a non-zero amount, in D's trait order), so a list shows the whole vector of its type or
task and reveals it, zeros included (``revealed_by_lists``).
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from typing import Any

from cemrs_core.plugin import Domain, Entry, Revealed, provided, reveal, task_entries, type_entries


def trait_items(domain: Domain, binary: set[str], owner: str, task: bool = False) -> list[dict[str, Any]]:
    """The non-zero traits of a robot type (or, ``task``, the requirements of a task)."""
    out = []
    for u in domain.traits:
        entry = Entry("requirement", owner, u) if task else Entry("trait", owner, u)
        values = domain.task(owner).requires if task else domain.robot_types[owner].traits
        amount = float(values.get(u, 0.0))
        if amount:
            out.append({"trait": u, "amount": amount, "binary": u in binary, "entry": entry.path})
    return out


def needs_view(domain: Domain, binary: set[str], task: str) -> dict[str, Any]:
    """A task with its complete list of requirements."""
    return {"name": task, "needs": trait_items(domain, binary, task, task=True)}


def team_view(domain: Domain, binary: set[str], task: str, coalition: Sequence[str]) -> dict[str, Any]:
    """A coalition by robot type (first-seen order), each type with its traits, and the
    team's sum of each non-binary trait the task needs (stated only for two robots or more)."""
    groups: dict[str, dict[str, Any]] = {}
    for name in coalition:
        rtype = domain.robot(name).type
        if rtype not in groups:
            groups[rtype] = {"type": rtype, "robots": [], "traits": trait_items(domain, binary, rtype),
                             "speed": domain.robot_types[rtype].speed,
                             "speed_entry": Entry("speed", rtype).path}
        groups[rtype]["robots"].append(name)
    sums = []
    if len(coalition) > 1:
        brought = brings(domain, coalition)
        for u in domain.traits:
            need = float(domain.task(task).requires.get(u, 0.0))
            if need and u not in binary:
                sums.append({"trait": u, "amount": brought[u], "required": need})
    return {"task": task, "robots": list(coalition), "groups": list(groups.values()), "sums": sums}


def brings(domain: Domain, robots: Sequence[str]) -> dict[str, float]:
    """What ``robots`` bring together, trait by trait (the coverage rule's sum)."""
    total = provided(domain.Q, [domain.robot_index[r] for r in robots])
    return {u: float(total[domain.trait_index[u]]) for u in domain.traits}


def shortfalls(domain: Domain, binary: set[str], task: str, short: Iterable[dict[str, Any]]) -> list[dict[str, Any]]:
    """A deficit's short traits, each with whether it is binary and its requirement's entry."""
    return [{**s, "binary": s["trait"] in binary, "entry": Entry("requirement", task, s["trait"]).path}
            for s in short]


def coverage_gap(domain: Domain, binary: set[str], task: str, kept_off: Sequence[str]) -> list[dict[str, Any]]:
    """The traits the task needs that the robots not kept off it fall short of, together."""
    others = [r.name for r in domain.robots if r.name not in kept_off]
    brought = brings(domain, others)
    out = []
    for u in domain.traits:
        need = float(domain.task(task).requires.get(u, 0.0))
        if need and brought[u] < need:
            holders = sorted({domain.robot(r).type for r in others}, key=list(domain.robot_types).index)
            out.append({"trait": u, "binary": u in binary, "required": need,
                        "entry": Entry("requirement", task, u).path, "others": others, "other_types": holders})
    return out


def revealed_by_lists(domain: Domain, needs: Iterable[dict[str, Any]], teams: Iterable[dict[str, Any]],
                      out: list[Revealed]) -> None:
    """A complete list shows its whole vector: each task's requirements, each type's traits."""
    for n in needs:
        reveal(domain, task_entries(domain, n["name"]), out)
    for team in teams:
        for g in team["groups"]:
            reveal(domain, type_entries(domain, g["type"]), out)
