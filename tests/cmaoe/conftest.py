"""Fixtures of the CMAoE tests: the real ITAGS planner, the English pack, a context, and
a brute force over every allocation for small problems."""

from __future__ import annotations

import itertools
from collections.abc import Callable
from typing import Any

import numpy as np
import pytest

from cemrs_cmaoe.property import Property
from cemrs_core.domain import Domain
from cemrs_core.plugins import Plugins
from cemrs_core.protocols import ExplainContext, Planner
from cemrs_core.solution import Allocation, Solution


@pytest.fixture(scope="session")
def plugins() -> Plugins:
    return Plugins.load(strict=True)


@pytest.fixture(scope="session")
def planner(plugins: Plugins) -> Planner:
    return plugins.planner("itags", seed=0)


@pytest.fixture(scope="session")
def context(plugins: Plugins, planner: Planner) -> ExplainContext:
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


@pytest.fixture(scope="session")
def brute() -> Callable[[Domain, Solution, Property, Planner], Any]:
    return brute_force
