"""Foils a contract suite asks, chosen from S itself, so they fit any planner's answer.

Each pick is deterministic (domain order) and asks something S does not already do.
"""

from __future__ import annotations

import networkx as nx

from cemrs_core.model import rules
from cemrs_core.model.domain import Domain
from cemrs_core.model.questions import Instead, Order, Why, WhyNot
from cemrs_core.model.solution import Solution

Pair = tuple[str, str]


def unrelated_pair(domain: Domain, system: Solution) -> Pair | None:
    """(first, second): two tasks the network leaves unordered, where S does not already
    finish ``first`` before ``second`` starts."""
    closure = nx.transitive_closure_dag(domain.network)
    for a in domain.tasks:
        for b in domain.tasks:
            if a.name == b.name or closure.has_edge(a.name, b.name) or closure.has_edge(b.name, a.name):
                continue
            if not system.tasks or system.tasks[a.name].finish > system.tasks[b.name].start:
                return a.name, b.name
    return None


def against_network(domain: Domain) -> Pair | None:
    """An order that contradicts a precedence pair of the network: (second, first)."""
    return (domain.precedence[0][1], domain.precedence[0][0]) if domain.precedence else None


def why_not(domain: Domain, system: Solution) -> WhyNot:
    """The first robot, in domain order, not working the first task it could join."""
    for task in domain.tasks:
        for robot in domain.robots:
            if robot.name not in system.allocation[task.name]:
                return WhyNot(robot=robot.name, task=task.name)
    raise AssertionError("every robot works every task: no why-not question to ask")


def why(domain: Domain, system: Solution) -> Why:
    """A robot S uses, preferably one whose task stays covered without it."""
    pairs = [(t, r) for t in domain.tasks for r in system.allocation[t.name]]
    for task, robot in pairs:
        rest = [domain.robot_index[r] for r in system.allocation[task.name] if r != robot]
        if rules.covers(domain.Q, domain.Y[domain.task_index[task.name]], rest):
            return Why(robot=robot, task=task.name)
    task, robot = pairs[0]
    return Why(robot=robot, task=task.name)


def instead(domain: Domain, system: Solution) -> Instead:
    """Replace the first member of the first task by the first robot not in its coalition."""
    for task in domain.tasks:
        team = system.allocation[task.name]
        others = [r.name for r in domain.robots if r.name not in team]
        if team and others:
            return Instead(task=task.name, replaced=team[0], by=others[0])
    raise AssertionError("no task has both a member and an outsider: no instead question to ask")


def infeasible(domain: Domain, system: Solution) -> WhyNot | Why | Instead | Order:
    """A question S' cannot meet: an order against the network, else a task left with no robot."""
    pair = against_network(domain)
    if pair is not None:
        return Order(first=pair[0], second=pair[1])
    task = domain.tasks[0].name
    team = system.allocation[task]
    if len(team) == 1:
        return Why(robot=team[0], task=task)
    raise AssertionError(f"{domain.name}: no precedence and no single-robot task: no infeasible foil to ask")


def every_kind(domain: Domain, system: Solution) -> list[WhyNot | Why | Instead | Order]:
    """One question of each kind S leaves room for (why-not, why, instead, order), in that order.

    A kind S cannot be asked (every robot on every task leaves no why-not) is left out."""
    out: list[WhyNot | Why | Instead | Order] = []
    for pick in (why_not, why, instead):
        try:
            out.append(pick(domain, system))
        except AssertionError:
            continue
    pair = unrelated_pair(domain, system)
    if pair is not None:
        out.append(Order(first=pair[0], second=pair[1]))
    return out
