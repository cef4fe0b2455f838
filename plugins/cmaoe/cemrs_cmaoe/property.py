"""The property P a user's foil questions define, and what it fixes of the allocation.

P is read from the same questions CE-MRS takes:

- ``why_not(r, t)`` ("why is r not on t?") asks for A'[t, r] = 1;
- ``why(r, t)`` asks for A'[t, r] = 0;
- ``instead(t, r1 -> r2)`` asks for A'[t, r1] = 0 and A'[t, r2] = 1;
- ``order(first, second)`` asks for ``first`` to finish before ``second`` starts.

Questions are read in order, as ``cemrs_core.model.questions.apply_foil`` reads them, so a later
question about the same entry replaces an earlier one; the direct application of P to
A is then exactly the foil allocation A' of CE-MRS. Every entry a question touches is
*fixed*; the others are *free* for CMAoE to change.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from cemrs_core.plugin import (
    Allocation,
    Domain,
    FoilApplication,
    Instead,
    Order,
    Solution,
    Why,
    WhyNot,
    apply_foil,
    find_cycle,
    task_order,
)

Question = WhyNot | Why | Instead | Order
EPS = 1e-6  # seconds: a task finishing this close to another's start comes before it


@dataclass(frozen=True)
class Property:
    """The entries P fixes ((task, robot) -> 0/1, in question order) and its orderings."""

    fixed: tuple[tuple[str, str, int], ...]
    orders: tuple[tuple[str, str], ...]

    def fixed_map(self) -> dict[tuple[str, str], int]:
        return {(t, r): v for t, r, v in self.fixed}

    def fixed_mask(self, domain: Domain) -> np.ndarray:
        """M x N booleans: True where P fixes the entry."""
        mask = np.zeros((len(domain.tasks), len(domain.robots)), dtype=bool)
        for t, r, _ in self.fixed:
            mask[domain.task_index[t], domain.robot_index[r]] = True
        return mask

    def apply(self, domain: Domain, matrix: np.ndarray) -> np.ndarray:
        """A copy of the allocation matrix with every fixed entry set (the direct application)."""
        out = np.array(matrix, dtype=np.int8, copy=True)
        for t, r, v in self.fixed:
            out[domain.task_index[t], domain.robot_index[r]] = v
        return out

    def holds(self, domain: Domain, solution: Solution) -> bool:
        """Whether a (feasible) solution satisfies P: every fixed entry and every order."""
        for t, r, v in self.fixed:
            if (r in solution.allocation.get(t, [])) != bool(v):
                return False
        for first, second in self.orders:
            if solution.tasks[first].finish > solution.tasks[second].start + EPS:
                return False
        return True

    def precedence_conflict(self, domain: Domain) -> list[str] | None:
        """A cycle of T plus P's orders (no allocation can then satisfy P), or None."""
        if not self.orders:
            return None
        cycle = find_cycle([*domain.precedence, *self.orders])
        return cycle[:-1] if cycle else None

    def to_json(self) -> dict[str, Any]:
        fixed = self.fixed_map()
        return {
            "assigned": [[t, r] for (t, r), v in fixed.items() if v == 1],
            "unassigned": [[t, r] for (t, r), v in fixed.items() if v == 0],
            "orders": [list(o) for o in self.orders],
        }


def _entries(q: WhyNot | Why | Instead) -> list[tuple[tuple[str, str], int]]:
    """The (task, robot) entries a question fixes, each with the value it asks for."""
    if isinstance(q, WhyNot):
        return [((q.task, q.robot), 1)]
    if isinstance(q, Why):
        return [((q.task, q.robot), 0)]
    return [((q.task, q.replaced), 0), ((q.task, q.by), 1)]


def property_of(
    domain: Domain, system: Solution, questions: Sequence[Question]
) -> tuple[Property, FoilApplication]:
    """P from the questions, and the questions applied to A (which checks their premises).

    Raises ``FoilError`` as CE-MRS does: unknown names, "instead of r1" when r1 does not
    do t, a robot replaced by itself, an order of a task before itself.
    """
    alloc = system.alloc(domain)
    application = apply_foil(domain, alloc, questions, task_order(system, EPS))  # checks names first
    fixed: dict[tuple[str, str], int] = {}
    orders: list[tuple[str, str]] = []
    for q in questions:
        if isinstance(q, Order):
            if (q.first, q.second) not in orders:
                orders.append((q.first, q.second))
            continue
        for key, value in _entries(q):
            fixed.pop(key, None)  # re-inserted, so ``fixed`` follows the last question on it
            fixed[key] = value
    prop = Property(fixed=tuple((t, r, v) for (t, r), v in fixed.items()), orders=tuple(orders))
    direct = Allocation.from_matrix(prop.apply(domain, alloc.matrix(domain)), domain)
    if direct != application.allocation:  # the two readings of the questions must agree
        raise AssertionError(f"P applied to A gives {direct}, the foil gives {application.allocation}")
    return prop, application
