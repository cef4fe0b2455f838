"""Coverage with the domain's Q and Y* alone (no planner): the cheap test of a candidate.

A task m is covered by a coalition C when C is non-empty and, for every trait u,
sum over n in C of Q[n, u] >= Y*[m, u]. Coverage is necessary for feasibility, so a
candidate allocation with an uncovered task is discarded without scheduling it.
"""

from __future__ import annotations

from collections.abc import Iterator, Sequence
from itertools import combinations

import numpy as np

from cemrs_core.domain import Domain

TOL = 1e-9  # trait sums within this of the requirement meet it (as Domain.unmeetable)


class Coverage:
    """Coverage tests for one domain, with a count of the coalitions examined."""

    def __init__(self, domain: Domain) -> None:
        self.domain = domain
        self._q = np.asarray(domain.Q, dtype=float)
        self._y = np.asarray(domain.Y, dtype=float)
        self.examined = 0  # coalitions whose coverage was tested

    def covers(self, task: int, robots: Sequence[int]) -> bool:
        self.examined += 1
        if not robots:
            return False
        provided = self._q[list(robots)].sum(axis=0)
        return bool(np.all(provided >= self._y[task] - TOL))

    def uncovered(self, matrix: np.ndarray) -> list[int]:
        """Indices of the tasks the allocation matrix leaves uncovered, in domain order."""
        return [m for m in range(len(self.domain.tasks))
                if not self.covers(m, [int(n) for n in np.flatnonzero(matrix[m])])]

    def shortfall(self, task: int, robots: Sequence[int]) -> list[tuple[str, float, float]]:
        """(trait, required, provided) for every trait the coalition falls short of."""
        provided = self._q[list(robots)].sum(axis=0) if robots else np.zeros(len(self.domain.traits))
        return [(u, float(self._y[task, i]), float(provided[i]))
                for i, u in enumerate(self.domain.traits) if provided[i] < self._y[task, i] - TOL]

    def irredundant_additions(
        self, task: int, base: Sequence[int], allowed: Sequence[int], size: int
    ) -> Iterator[tuple[int, ...]]:
        """Every set X of ``size`` robots from ``allowed`` such that base + X covers the
        task and base + X - {x} does not, for each x in X; in lexicographic order."""
        for extra in combinations(sorted(allowed), size):
            team = [*base, *extra]
            if not self.covers(task, team):
                continue
            if all(not self.covers(task, [n for n in team if n != x]) for x in extra):
                yield extra
