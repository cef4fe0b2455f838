"""Helpers of the CMAoE tests: the real ITAGS planner and an explain context from the
installed plugins, and a brute force over every allocation for small problems.

(Not a conftest.py: tests elsewhere import ``conftest`` by name, so this folder must not
shadow it.)"""

from __future__ import annotations

import itertools

import numpy as np

from cemrs_cmaoe.property import Property
from cemrs_core.app.manager import Plugins
from cemrs_core.model.domain import Domain
from cemrs_core.model.questions import Instead
from cemrs_core.model.solution import Allocation, Solution
from cemrs_core.plugin.protocols import ExplainContext, Planner


def real_planner() -> Planner:
    return Plugins.load(strict=True).planner("itags", seed=0)


def explain_context(planner: Planner) -> ExplainContext:
    plugins = Plugins.load(strict=True)
    return ExplainContext(planner=planner, planner_name="itags", comparator=plugins.comparator("cemrs"),
                          filter=plugins.filter("threshold"), renderer=plugins.renderer("en"),
                          threshold=0.1)


def brute_force(domain: Domain, system: Solution, prop: Property,
                planner: Planner) -> tuple[int, float, np.ndarray] | None:
    """(distance, makespan, matrix) of the closest, then shortest, feasible allocation that
    satisfies P, found by completing every allocation with P's entries (no pruning)."""
    a = system.alloc(domain).matrix(domain)
    fixed = prop.fixed_map()
    free = [(m, n) for m, t in enumerate(domain.tasks) for n, r in enumerate(domain.robots)
            if (t.name, r.name) not in fixed]
    base = prop.apply(domain, a)
    best: tuple[int, float, np.ndarray] | None = None
    for bits in itertools.product((0, 1), repeat=len(free)):
        x = base.copy()
        for (m, n), b in zip(free, bits, strict=True):
            x[m, n] = b
        s = planner.complete(domain, Allocation.from_matrix(x, domain), list(prop.orders) or None)
        if not s.feasible or s.makespan is None:
            continue
        key = (int(np.sum(x != a)), round(s.makespan, 6))
        if best is None or key < best[:2]:
            best = (key[0], key[1], x)
    return best


def covered(domain: Domain, task: str, robots: list[str]) -> bool:
    """Coverage computed here from Q and Y*, independently of the package."""
    team = [domain.robot_index[r] for r in robots]
    return bool(team) and bool(np.all(domain.Q[team].sum(axis=0) >= domain.Y[domain.task_index[task]]))


def uncovering_instead(domain: Domain, system: Solution) -> Instead:
    """An "instead" question on S whose direct application leaves its task uncovered while
    some other team could still cover it (so CMAoE has to repair it)."""
    robots = [r.name for r in domain.robots]
    for t in domain.tasks:
        team = system.allocation[t.name]
        for r1 in team:
            for r2 in robots:
                if r2 in team:
                    continue
                after = [r for r in team if r != r1] + [r2]
                if not covered(domain, t.name, after) and covered(domain, t.name, [r for r in robots if r != r1]):
                    return Instead(task=t.name, replaced=r1, by=r2)
    raise AssertionError("S has no task where replacing a robot uncovers it")
